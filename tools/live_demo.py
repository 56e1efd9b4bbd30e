"""A standalone page of live explorers, for working on ``eme121-live.js`` without building the
book: ``python tools/live_demo.py OUT [IDS...] [--link]``.

OUT gets ``_static/`` (what :func:`eme121.sphinxext.live.stage` stages for the site: the model
modules, the tableau, uPlot; and the package's static scripts) and ``index.html`` holding the
explorers of the model ids given (default: lab1, lab3, lab5_slip), each the HTML the site gets
(:class:`eme121.web.live.LiveExplorer`), the scripts in the site's order. Every url is relative,
so the page opens from ``file://``. ``--link`` symlinks the package's static scripts instead of
copying them (edit, reload).
"""
from __future__ import annotations

import argparse
import html
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

DEFAULT = ("lab1", "lab3", "lab5_slip")


def write(out: Path, ids=DEFAULT, *, link=False) -> Path:
    """The page (``out/index.html``) and its files."""
    from eme121 import chapters
    from eme121.model import registry
    from eme121.sphinxext import live as ext
    from eme121.web.live import LiveExplorer
    from eme121.web.models import FOLDER

    static = ext.stage(out / "_static")
    for name in (*ext.BEFORE, *ext.AFTER, "eme121-live.css"):
        source = ext.STATIC / name
        if source.is_file():  # the generated and npm files are staged already
            target = static / name
            target.unlink(missing_ok=True)
            target.symlink_to(source) if link else shutil.copyfile(source, target)
    explorers = "".join(LiveExplorer(registry.get(i), chapters.explorer(i)).html for i in ids)
    scripts = [*ext.BEFORE, *(f"{FOLDER}/{i}.js" for i in ext.page_models(explorers)), *ext.AFTER]
    head = "".join(f'<link rel="stylesheet" href="_static/{s}">' for s in ext.STYLES)
    head += "".join(f'<script defer src="_static/{s}"></script>' for s in scripts)
    page = out / "index.html"
    page.write_text(f'<!doctype html><html lang="en"><head><meta charset="utf-8"><title>live '
                    f'explorers: {html.escape(", ".join(ids))}</title>{head}</head><body><main>'
                    f"{explorers}</main></body></html>", encoding="utf-8")
    return page


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", type=Path)
    p.add_argument("ids", nargs="*", default=list(DEFAULT))
    p.add_argument("--link", action="store_true")
    args = p.parse_args(argv)
    print(write(args.out, args.ids, link=args.link))
    return 0


if __name__ == "__main__":
    sys.exit(main())
