"""nbedit script of helper "course" (issue 11, item 9: consistent chapter titles). Idempotent.

Usage (from the repository root):
    .venv/bin/python tools/nbedit/course.py book/**/*.ipynb

It edits only the first line of each chapter notebook's cell 0 (the "# title" line; the rest of
the cell is kept), giving every chapter a title of one pattern, "<kind> <n>: <subject>"
("Midterm problem 1: ...", "Homework problem 3: ...", "Lab 2: ..."), which the root page's table
of chapters reads back. It also writes "section": "1.2" into the notebook metadata "eme121" of
the one chapter that has no model (the teacher's note), which that table shows. Notebooks it does
not know (book/errata.ipynb) are left as they are. It adds no cells.
"""
from __future__ import annotations

import sys
from pathlib import Path

import nbformat

TITLES = {
    "01-introduction/02-vector-rate": "Teacher's note: the rate of change of a vector in a moving frame",
    "02-exams/01-midterm-p1": "Midterm problem 1: a cart on a semicircular guide with a pendulum",
    "02-exams/02-midterm-p2": "Midterm problems 2 and 3: a rolling cylinder with a spring-mass in a slot",
    "02-exams/03-final-p1": "Final problems 1 and 2: a structure with a hinged rod, a tip mass and a spring",
    "02-exams/04-final-p3": "Final problem 3: the shopping cart going backwards",
    "02-exams/05-final-p4": "Final problem 4: a disk rolling on a circle",
    "03-homework/01-cart-pendulum": "Homework problem 1: a cart on a spring with an inverted pendulum",
    "03-homework/02-cart-bar": "Homework problem 2: a cart on a spring with a pinned rigid bar",
    "03-homework/03-cart-spring-pendulum": "Homework problem 3: a spring pendulum on a moving cart",
    "03-homework/04-guided-block-pendulum":
        "Homework problem 4: a block on a vertical guide carrying an inverted pendulum",
    "03-homework/05-cart-rolling-cylinder":
        "Homework problem 5: a cart with a cylinder rolling on it, a spring and a damper",
    "03-homework/06-spin-stability":
        "Textbook problem 7.2(e): spin about a principal axis, and why the intermediate axis tumbles",
    "04-labs/01-spring-pendulum": "Lab 1: the spring pendulum",
    "04-labs/02-slotted-disk": "Lab 2: the slotted disk and the tachometer",
    "04-labs/03-slider-crank": "Lab 3: the slider-crank with a virtual spring",
    "04-labs/04-half-car": "Lab 4: the half car (bicycle model) and its critical speed",
    "04-labs/05-car-trailer": "Lab 5: the car trailer",
}
SECTIONS = {"01-introduction/02-vector-rate": "1.2"}  # chapters without a model


def key(path: Path) -> str:
    parts = path.resolve().with_suffix("").parts
    return "/".join(parts[parts.index("book") + 1:])


def edit(path: Path) -> bool:
    """Apply the title (and section) of ``path``; True if the file changed."""
    k = key(path)
    if k not in TITLES:
        return False
    nb = nbformat.read(path, as_version=4)
    cell = nb.cells[0]
    lines = cell.source.split("\n")
    if cell.cell_type != "markdown" or not lines[0].startswith("# "):
        raise ValueError(f"{path}: cell 0 is not the chapter's '# title' markdown cell")
    changed = False
    if lines[0] != f"# {TITLES[k]}":
        cell.source = "\n".join([f"# {TITLES[k]}"] + lines[1:])
        changed = True
    if k in SECTIONS:
        meta = nb.metadata.setdefault("eme121", {})
        if meta.get("section") != SECTIONS[k]:
            meta["section"] = SECTIONS[k]
            changed = True
    if changed:
        nbformat.write(nb, path)
    return changed


def main(paths):
    for p in map(Path, paths):
        print(f"{p}: {'retitled' if edit(p) else 'unchanged'}")


if __name__ == "__main__":
    main(sys.argv[1:])
