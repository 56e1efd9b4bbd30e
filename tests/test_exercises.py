"""The chapters as exercises (issue 11, item 7): each chapter notebook quotes the course page's
problem statement in one ``{exercise}``, hides our solution behind sphinx-exercise's gated
solutions, and folds its assert cells.

Why one gate per run of cells between headings, not one gate per chapter: sphinx-exercise merges
a ``solution-start``/``solution-end`` pair only when both are siblings in the doctree, and every
MyST heading opens a new section, so a gate across a heading is never merged (the HTML writer
then stops on the unmerged start node). The gates therefore never hold a heading."""
from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from eme121.coursepage import sections
from eme121.errata.document import document_text

BOOK = Path(__file__).resolve().parents[1] / "book"
CHAPTERS = sorted(BOOK.glob("0*/*.ipynb"))
HEADING = re.compile(r"^#{1,6}\s+\S")
REF_TARGET = re.compile(r"\{ref\}`[^`<]*<([^>`]+)>`")


def role(cell) -> str:
    return cell.metadata.get("eme121", {}).get("role", "")


def has_heading(cell) -> bool:
    fenced = False
    for line in cell.source.splitlines():
        if re.match(r"^\s*(```|~~~|:::)", line):
            fenced = not fenced
        elif not fenced and HEADING.match(line):
            return True
    return False


def is_heading_cell(cell) -> bool:
    return cell.cell_type == "markdown" and has_heading(cell)


def exercises(nb):
    return [c for c in nb.cells if c.cell_type == "markdown" and "{exercise}" in c.source]


def quoted_paragraphs(source: str) -> list[str]:
    """The blockquotes' text with the quote marks (the only markup added to it) removed, split
    into paragraphs at the quote's blank lines (not inside a quoted code fence)."""
    paragraphs, current, fenced = [], [], False
    for line in source.splitlines() + [""]:
        if line.startswith(">"):
            text = line[2:] if line.startswith("> ") else line[1:]
            if text.strip().startswith("```"):
                fenced = not fenced
            if text.strip() or fenced:
                current.append(text)
                continue
        if current:
            paragraphs.append("\n".join(current))
            current = []
    return paragraphs


def test_every_chapter_is_here():
    assert len(CHAPTERS) == 17


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_one_exercise_quoting_the_course_page(path):
    nb = nbformat.read(path, as_version=4)
    found = exercises(nb)
    assert len(found) == 1, f"{path.name}: {len(found)} exercises"
    ex = found[0]
    assert nb.cells.index(ex) == 1, "the statement follows the title cell"
    assert role(ex) == "exercise-statement"
    assert not role(nb.cells[0]).startswith("exercise-"), "the title cell is not ours"
    assert re.search(r"^:label: ex-[a-z0-9-]+$", ex.source, re.M)
    page = document_text()
    paragraphs = quoted_paragraphs(ex.source)
    assert paragraphs, "no quoted statement"
    for paragraph in paragraphs:
        assert paragraph in page, f"not verbatim in the course page: {paragraph[:80]!r}"
    # a statement, not a stray sentence: the quote holds the problem's words
    assert sum(len(p) for p in paragraphs) >= 30


def test_exercise_labels_are_unique():
    labels = []
    for path in CHAPTERS:
        (ex,) = exercises(nbformat.read(path, as_version=4))
        labels.append(re.search(r"^:label: (\S+)$", ex.source, re.M).group(1))
    assert len(set(labels)) == len(labels)


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_cited_sections_exist(path):
    nb = nbformat.read(path, as_version=4)
    known = {s.label for s in sections().values()}
    cited = [t for c in nb.cells if role(c).startswith("exercise-")
             for t in REF_TARGET.findall(c.source)]
    assert cited, "the statement cites its section"
    for target in cited:
        assert target in known, f"{target} is not a section of the course page"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_solution_gates_balanced_and_in_order(path):
    nb = nbformat.read(path, as_version=4)
    (ex,) = exercises(nb)
    ex_label = re.search(r"^:label: (\S+)$", ex.source, re.M).group(1)
    cells = nb.cells
    first_section = next(i for i, c in enumerate(cells)
                         if i > 0 and c.cell_type == "markdown" and c.source.startswith("## "))
    explorer = next((i for i, c in enumerate(cells) if c.cell_type == "markdown"
                     and c.source.startswith("## Explorer")), len(cells))
    open_at, gates = None, 0
    for i, c in enumerate(cells):
        r = role(c)
        if r == "exercise-solution-start":
            assert open_at is None, f"cell {i}: a gate opens inside a gate"
            assert first_section < i < explorer, f"cell {i}: gate outside the solution part"
            assert c.source.startswith(f":::{{solution-start}} {ex_label}\n")
            assert ":class: dropdown" in c.source
            open_at = i
        elif r == "exercise-solution-end":
            assert open_at is not None, f"cell {i}: a gate closes that never opened"
            assert i - open_at > 1, f"cell {i}: an empty gate"
            assert i < explorer
            open_at, gates = None, gates + 1
        elif open_at is not None:
            # sphinx-exercise merges a gate only when nothing between its ends opens a section
            assert not is_heading_cell(c), f"cell {i}: a heading inside a gate"
            r_other = role(c)
            assert not r_other or r_other.startswith("exercise-"), \
                f"cell {i}: another helper's cell inside a gate"
    assert open_at is None, "a gate is never closed"
    assert gates >= 3
    # the solution is hidden: every code cell of the solution part is inside a gate
    inside, state = set(), False
    for i, c in enumerate(cells):
        if role(c) == "exercise-solution-start":
            state = True
        elif role(c) == "exercise-solution-end":
            state = False
        elif state:
            inside.add(i)
    for i in range(first_section, explorer):
        if cells[i].cell_type == "code" and not role(cells[i]):
            assert i in inside, f"cell {i}: solution code outside every gate"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_assert_cells_are_folded(path):
    nb = nbformat.read(path, as_version=4)
    asserts = [c for c in nb.cells if c.cell_type == "code" and "assert" in c.source]
    for c in asserts:
        tags = c.metadata.get("tags", [])
        assert ("hide-input" in tags) != ("hide-cell" in tags), f"{c.source[:60]!r}: {tags}"
        if "hide-cell" in tags:
            # the whole cell folds only when its compared output just confirms
            text = "".join(o.get("text", "") for o in c.outputs).strip()
            assert "nbval-check-output" in tags and len(text.splitlines()) <= 1


def test_the_statement_is_cut_from_the_page():
    """The quotes are the page's own text: a known statement arrives whole."""
    nb = nbformat.read(BOOK / "02-exams" / "01-midterm-p1.ipynb", as_version=4)
    (ex,) = exercises(nb)
    text = " ".join(quoted_paragraphs(ex.source))
    assert text.startswith("A cart of mass  $m_c$  rolls without slip on a semi-circular guide")
    assert text.endswith("C. Put your result into first order form suitable for simulation.")
    assert "{ref}`2.1.1 Problem 1 <doc-2-1-1>`" in ex.source
