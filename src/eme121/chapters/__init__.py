"""The book's chapters: one folder each, everything the chapter owns inside it.

A chapter folder ``eme121/chapters/<name>/`` holds

- ``__init__.py``: its record, ``CHAPTER`` (a :class:`Chapter`: the page it is, its title, the
  problem statement quoted from the course page, its model ids);
- one model module per model (``model.py``; ``model_<suffix>.py`` when the chapter has two, the
  model id being ``<name>_<suffix>``), each holding ``MODEL``;
- ``errata.py``: ``ENTRIES``, the document's printed items of this chapter, checked;
- ``figure.py``: ``FIGURES``, the schematic spec of each model (model id -> spec);
- ``explorer.py``: ``EXPLORERS``, the explorer of each model that has one (model id -> spec);
- what only this chapter needs (lab 4's units and GUI panels, the note's kinematics proofs).

:data:`TABLE` lists the folders in book order (the order of ``_toc.yml``, which a test checks).
Adding a chapter is one folder and one line here. The engine (everything outside this package
but the command line and the Sphinx extensions) never imports a chapter: the model registry
(:mod:`eme121.model.registry`) reads this table by name, and import-linter checks the layers.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import import_module
from importlib.util import find_spec

#: the chapter folders, in book order
TABLE = (
    "vector_rate",
    "midterm_p1",
    "midterm_p2",
    "final_p1",
    "final_p3",
    "final_p4",
    "hw_p1",
    "hw_p2",
    "hw_p3",
    "hw_p4",
    "hw_p5",
    "hw_7_2e",
    "lab1",
    "lab2",
    "lab3",
    "lab4",
    "lab5",
)


@dataclass(frozen=True)
class Quote:
    """A part of a problem statement: the course page's text of ``section`` from the words
    ``first`` to the words ``last`` (the line of ``first`` alone when ``last`` is None), led in
    by ``lead`` ("Lab 1's problem description"; None: it continues the previous part's quote)."""

    section: str
    first: str
    last: str | None
    lead: str | None


@dataclass(frozen=True)
class Chapter:
    """One chapter of the book.

    ``name`` is its folder, ``doc`` its page (``_toc.yml``'s docname), ``title`` the page's
    title, ``models`` the ids of its models (book order), ``statement`` the problem as the
    course page states it (its parts, quoted verbatim at build time) and ``after`` the sentence
    that follows the quote. ``section`` is the document section of a chapter without a model
    (a model declares its own, :attr:`eme121.model.Model.section`).
    """

    name: str
    doc: str
    title: str
    models: tuple[str, ...]
    statement: tuple[Quote, ...]
    after: str
    section: str = ""

    def model_module(self, model_id: str) -> str:
        """The module holding ``MODEL`` of ``model_id``: ``model`` for the chapter's own name,
        ``model_<suffix>`` for ``<name>_<suffix>``."""
        if model_id not in self.models:
            raise KeyError(f"chapter {self.name} has no model {model_id!r}; its models: "
                           f"{', '.join(self.models) or 'none'}")
        if model_id == self.name:
            return f"{__name__}.{self.name}.model"
        prefix = f"{self.name}_"
        if not model_id.startswith(prefix):
            raise ValueError(f"chapter {self.name}: a model id is {self.name} or "
                             f"{self.name}_<suffix>, got {model_id!r}")
        return f"{__name__}.{self.name}.model_{model_id[len(prefix):]}"

    def part(self, kind: str):
        """The chapter's module ``kind`` ("errata", "figure", "explorer"), or None if it has none."""
        name = f"{__name__}.{self.name}.{kind}"
        return import_module(name) if find_spec(name) is not None else None


# the two statements every homework problem shares: the first set's one statement for all five
# problems, then the second set's (solve them by Lagrange)
HOMEWORK_SET = (
    Quote("3.1", "Make velocity, acceleration and force diagrams", "Reduce to first order form.",
          "The practice problems of the first homework set, one statement for all five"),
    Quote("3.2", "solve the first practice problems using Lagrangian approach.", None,
          "and the second set's"),
)


@cache
def records() -> tuple[Chapter, ...]:
    """Every chapter's record, in book order."""
    out = []
    for name in TABLE:
        record = import_module(f"{__name__}.{name}").CHAPTER
        if record.name != name:
            raise ValueError(f"chapters/{name}/__init__.py: CHAPTER.name is {record.name!r}")
        out.append(record)
    return tuple(out)


def get(name: str) -> Chapter:
    """The record of chapter ``name`` (a folder of :data:`TABLE`)."""
    if name not in TABLE:
        raise KeyError(f"unknown chapter {name!r}; chapters: {', '.join(TABLE)}")
    return records()[TABLE.index(name)]


def chapter_of(model_id: str) -> Chapter:
    """The chapter that presents ``model_id``."""
    for record in records():
        if model_id in record.models:
            return record
    raise KeyError(f"no chapter presents the model {model_id!r}")


def model_modules() -> dict[str, str]:
    """model id -> the module holding its ``MODEL``, in book order."""
    return {mid: c.model_module(mid) for c in records() for mid in c.models}


def figure(model_id: str):
    """The schematic spec of ``model_id`` (its chapter's ``figure.FIGURES``)."""
    return _part_of(model_id, "figure", "FIGURES", "schematic")


def explorer(model_id: str):
    """The live explorer's spec of ``model_id`` (its chapter's ``explorer.EXPLORERS``)."""
    return _part_of(model_id, "explorer", "EXPLORERS", "live explorer")


def _part_of(model_id, kind, table, what):
    chapter = chapter_of(model_id)
    module = chapter.part(kind)
    specs = getattr(module, table, {}) if module is not None else {}
    if model_id not in specs:
        having = [m for c in records() for m in getattr(c.part(kind), table, {})]
        raise KeyError(f"model {model_id} has no {what}; models with one: {', '.join(having)}")
    return specs[model_id]
