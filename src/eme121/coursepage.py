"""The course page's numbered sections (1.1, 2.3.4, 4.3.5, ...): where each one starts, its
title, and the label the book gives it, so the site's copy of the course page has an anchor per
section and every erratum (whose ``where`` starts with a section number) links to its place."""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from .errata.document import document_text

# a heading "### 4.1.3 Mathematical model", "## **Chapter 3**", or a bare numbered line
# "3.1.5 Solution problem 5" (the page has two); code listings are indented, so never match
_NUMBERED = re.compile(r"^(?:#{1,6}\s+)?(?:\*\*)?(\d+(?:\.\d+)+)\s+(\S.*?)\s*(?:\*\*)?$")
_CHAPTER = re.compile(r"^#{1,6}\s+(?:\*\*)?Chapter\s+(\d+)(?:\*\*)?\s*$")
_LEADING_NUMBER = re.compile(r"^\s*(\d+(?:\.\d+)*)")


@dataclass(frozen=True)
class Section:
    number: str  # "4.1.3"
    title: str  # "Mathematical model"
    line: int  # 0-based line of the heading in the course page
    label: str  # "doc-4-1-3": the MyST label (and HTML anchor) of the section in the book


def label(number: str) -> str:
    """The book's label of a section number: ``"4.1.3"`` -> ``"doc-4-1-3"``."""
    return "doc-" + number.replace(".", "-")


@lru_cache(maxsize=1)
def sections() -> dict[str, Section]:
    """Every numbered section of the course page (and the four chapters), in page order, by number.
    The table of contents at the top is skipped: the body starts at "Chapter 1"."""
    lines = document_text().splitlines()
    start = next(i for i, s in enumerate(lines) if _CHAPTER.match(s))
    found: dict[str, Section] = {}
    for i in range(start, len(lines)):
        s = lines[i]
        m = _CHAPTER.match(s) or _NUMBERED.match(s)
        if not m:
            continue
        number = m.group(1)
        title = f"Chapter {number}" if m.re is _CHAPTER else m.group(2).strip("* ")
        found.setdefault(number, Section(number, title, i, label(number)))
    return found


def section_of(where: str) -> Section | None:
    """The section an erratum's ``where`` ("4.3.3, eq. (1)", "2.2 key, ...") points into: its leading
    number if the page has that section, else the nearest enclosing one; None if it names none."""
    m = _LEADING_NUMBER.match(where)
    if not m:
        return None
    parts = m.group(1).split(".")
    known = sections()
    while parts:
        number = ".".join(parts)
        if number in known:
            return known[number]
        parts.pop()
    return None
