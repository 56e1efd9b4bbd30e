"""Sphinx extension: the live explorers' scripts (see :mod:`eme121.web.live`).

An explorer's HTML is data only (its spec as JSON, the ids of the models it runs in
``data-models``). At the start of an HTML build this extension stages, in a folder of the build
that Sphinx copies into ``_static`` (:func:`_stage`):

- ``eme121-models/<id>.js``: every model printed to JavaScript from its numeric form
  (:mod:`eme121.web.models`, kept in the on-disk cache);
- ``eme121-dop853-tableau.js``: scipy's DOP853 coefficients, printed (:mod:`eme121.web.tableau`);
- ``uplot/``: uPlot, the plotting library, from ``node_modules`` (``npm ci``: the version the
  committed ``package-lock.json`` pins; nothing is copied into the repository by hand).

A page that holds an explorer (an element of class ``eme121-live``), and only such a page, gets
(``html-page-context``), deferred and in this order: uPlot, the tableau, the integrator
(``static/eme121-dop853.js``), the driver (``static/eme121-run.js``: ``eme121.run``), the modules
of the models its explorers name, and the UI (``static/eme121-live.js``), with its style. URLs
are relative to the page (``pathto``), so the site works under any prefix and from ``file://``.
"""
from __future__ import annotations

import re
from pathlib import Path

from ..course.toc import book_root

MARKER = 'class="eme121-live"'
MODELS = re.compile(r'class="eme121-live"[^>]*\bdata-models="([^"]*)"')
#: the package's static files (served from the site's ``_static``)
STATIC = Path(__file__).with_name("static")
#: the page's scripts, in load order, around the model modules
BEFORE = ("uplot/uPlot.iife.min.js", "eme121-dop853-tableau.js", "eme121-dop853.js", "eme121-run.js")
AFTER = ("eme121-live.js",)
STYLES = ("uplot/uPlot.min.css", "eme121-live.css")
#: uPlot's files in the npm package
UPLOT = ("dist/uPlot.iife.min.js", "dist/uPlot.min.css")


def uplot_files(root: Path | None = None) -> list[Path]:
    """uPlot's script and style from ``node_modules`` (a clear error when ``npm ci`` has not run)."""
    base = (root or book_root()) / "node_modules" / "uplot"
    files = [base / f for f in UPLOT]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise FileNotFoundError(f"uPlot is missing ({', '.join(missing)}): run `make node-deps` "
                                f"(npm ci, from package-lock.json)")
    return files


def stage(folder: Path) -> Path:
    """Write the generated and npm files the explorers need into ``folder`` (see the module
    docstring); files already holding the same bytes are left alone."""
    from ..web import models, tableau

    folder.mkdir(parents=True, exist_ok=True)
    models.write_all(folder / models.FOLDER)
    _write(folder / "eme121-dop853-tableau.js", tableau.module_text().encode("utf-8"))
    for source in uplot_files():
        _write(folder / "uplot" / source.name, source.read_bytes())
    return folder


def _write(path: Path, data: bytes) -> None:
    if path.is_file() and path.read_bytes() == data:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)


def _stage(app):
    if app.builder.format != "html":
        return
    folder = stage(Path(app.doctreedir).parent / "eme121-live-static")
    if str(folder) not in app.config.html_static_path:
        app.config.html_static_path.append(str(folder))


def _add_static_path(app, config):
    if str(STATIC) not in config.html_static_path:
        config.html_static_path = [*config.html_static_path, str(STATIC)]


def page_models(body: str) -> list[str]:
    """The model ids the page's explorers run, in order, once each."""
    ids: list[str] = []
    for group in MODELS.findall(body or ""):
        ids += [i for i in group.split() if i not in ids]
    return ids


def _add_to_explorer_pages(app, pagename, templatename, context, doctree):
    from ..web.models import FOLDER

    body = context.get("body") or ""
    if MARKER not in body:
        return
    scripts = [*BEFORE, *(f"{FOLDER}/{i}.js" for i in page_models(body)), *AFTER]
    for name in scripts:  # deferred scripts run in document order, once the page is parsed
        app.add_js_file(name, loading_method="defer")
    for name in STYLES:
        app.add_css_file(name)


def setup(app):
    app.connect("config-inited", _add_static_path)
    app.connect("builder-inited", _stage)
    app.connect("html-page-context", _add_to_explorer_pages)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
