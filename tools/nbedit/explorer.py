"""nbedit script of helper "explorer" (issue 11, item 4; issue 18): the live explorers.

Usage: $PY tools/nbedit/explorer.py book/**/*.ipynb   (idempotent; touches only its own cells)

In each chapter notebook's ``## Explorer`` section:
- the section's heading cell becomes ours (role ``explorer-intro``): ``## Explorer`` and a
  paragraph on the live explorer, its featured controls taken from the chapter's ``explorer.py``;
- one code cell per model of the notebook that has an explorer (role
  ``explorer-offline-<model id>``, its name from when the explorers were grids):
  ``live_explorer("<id>")``;
- the section's original text is kept under ``### The live explorer`` (role ``explorer-live``),
  followed by the original ``explorer(...)`` cell(s), which now show a note pointing to ``make lab``.
A notebook without a ``## Explorer`` section (or whose models have no offline explorer) is left
as it is.
"""
from __future__ import annotations

import sys
from pathlib import Path

import nbformat

ROLE = "eme121"
INTRO, LIVE, OFFLINE = "explorer-intro", "explorer-live", "explorer-offline-"
LIVE_HEADING = "### The live explorer"


def role(cell):
    return cell.get("metadata", {}).get(ROLE, {}).get("role", "")


def mark(cell, name):
    cell.metadata[ROLE] = {**cell.metadata.get(ROLE, {}), "role": name}
    return cell


def intro_text(specs, model_ids):
    from eme121.model import registry

    head = ["## Explorer", ""]
    names = ", ".join(f"`{m}`" for m in model_ids)
    featured = []
    for mid in model_ids:
        featured += [f"${s.tex or s.label or s.name}$" for s in specs[mid].sliders]
    featured = ", ".join(dict.fromkeys(featured))
    n = max(len(registry.get(m).param_info) + len(registry.get(m).initial_info) for m in model_ids)
    head.append(
        "The model runs in this page, as the course's MATLAB GUIs did: every parameter and "
        f"initial condition ({n} in all; {featured} first) is a slider with a number box that "
        "takes any value in its valid range, and so is the run length. Each change runs the "
        "equations derived above, printed to JavaScript, with the same integrator and step "
        "control as the Python path (DOP853), and redraws the plots and the animated mechanism "
        "(play, pause, scrub). A run that leaves the model's validity stops there and the "
        "status line says why; a value out of range is refused with its range."
        + (f" One explorer per model: {names}." if len(model_ids) > 1 else ""))
    head += ["", "In the PDF, the figure is the explorer's starting run. With a running kernel "
             "(`make lab`) the kernel explorer further down runs the Python engine itself."]
    return "\n".join(head)


def offline_source(mid):
    return ("from eme121.notebook.explorers import live_explorer\n\n"
            f'live_explorer("{mid}")')


def edit(path: Path, specs) -> bool:
    nb = nbformat.read(path, as_version=4)
    before = nbformat.writes(nb)
    from eme121 import chapters

    doc = path.resolve().with_suffix("").as_posix()
    record = next((c for c in chapters.records() if doc.endswith("/" + c.doc)), None)
    model_ids = [m for m in (record.models if record else ()) if m in specs]
    cells = nb.cells
    # the section's heading: ours from a previous run, or the original "## Explorer" cell
    start = next((i for i, c in enumerate(cells) if role(c) == INTRO), None)
    if start is None:
        start = next((i for i, c in enumerate(cells) if c.cell_type == "markdown"
                      and c.source.startswith("## Explorer") and not role(c)), None)
        if start is None or not model_ids:
            return False
        original = cells[start]
        live = mark(nbformat.v4.new_markdown_cell(
            LIVE_HEADING + original.source[len("## Explorer"):]), LIVE)
        cells[start] = mark(nbformat.v4.new_markdown_cell(""), INTRO)
        cells.insert(start + 1, live)
    # our offline cells: taken out, then put back (the same cells, so their ids stay) right
    # after the heading, one per model, in the notebook's order of models
    existing = {role(c): c for c in cells if role(c).startswith(OFFLINE)}
    cells[:] = [c for c in cells if not role(c).startswith(OFFLINE)]
    start = next(i for i, c in enumerate(cells) if role(c) == INTRO)
    cells[start].source = intro_text(specs, model_ids)
    for k, mid in enumerate(model_ids):
        cell = existing.get(OFFLINE + mid) or mark(nbformat.v4.new_code_cell(), OFFLINE + mid)
        cell.source = offline_source(mid)
        cells.insert(start + 1 + k, cell)
    if nbformat.writes(nb) == before:
        return False
    nbformat.write(nb, path)
    return True


def main(paths):
    from eme121 import chapters

    specs = {m: s for c in chapters.records() if c.part("explorer") for m, s in c.part("explorer").EXPLORERS.items()}
    for p in paths:
        path = Path(p)
        if path.name == "errata.ipynb":
            continue
        print(("edited  " if edit(path, specs) else "as is   ") + str(path))


if __name__ == "__main__":
    main(sys.argv[1:])
