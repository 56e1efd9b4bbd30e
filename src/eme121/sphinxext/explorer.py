"""Sphinx extension: the offline explorers' JavaScript (see ``eme121.explore_static``).

BokehJS (the core and the widgets bundles, minified, from the installed bokeh package) is copied
into the site's ``_static/eme121-bokeh/`` and added only to the pages that hold an explorer (an
element of class ``eme121-explorer``): nothing is loaded from a CDN, and a page without an
explorer carries none of it.
"""
from __future__ import annotations

import shutil
from pathlib import Path

#: the bundles an explorer needs (plots + sliders), in load order
BUNDLES = ("bokeh", "bokeh-widgets")
FOLDER = "eme121-bokeh"
MARKER = 'class="eme121-explorer"'


def bokeh_files() -> list[Path]:
    """The installed bokeh's minified bundles (the version the notebooks' documents were made by)."""
    import bokeh

    js = Path(bokeh.__file__).parent / "server" / "static" / "js"
    files = [js / f"{name}.min.js" for name in BUNDLES]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise FileNotFoundError(f"BokehJS bundles missing from the bokeh package: {', '.join(missing)}")
    return files


def static_names() -> list[str]:
    """The bundles' paths under ``_static`` (named with bokeh's version, so a new bokeh is never
    served from a reader's stale cache)."""
    import bokeh

    return [f"{FOLDER}/{name}-{bokeh.__version__}.min.js" for name in BUNDLES]


def _stage(app):
    """Put the bundles in a folder of the build added to ``html_static_path``: Sphinx copies it
    into ``_static`` (with its checksums) as any static file."""
    if app.builder.format != "html":
        return
    stage = Path(app.doctreedir).parent / "eme121-explorer-static"
    target = stage / FOLDER
    target.mkdir(parents=True, exist_ok=True)
    for source, name in zip(bokeh_files(), static_names()):
        dest = stage / name
        if not dest.is_file() or dest.stat().st_size != source.stat().st_size:
            shutil.copyfile(source, dest)
    if str(stage) not in app.config.html_static_path:
        app.config.html_static_path.append(str(stage))


def _add_to_explorer_pages(app, pagename, templatename, context, doctree):
    if MARKER in (context.get("body") or ""):
        for name in static_names():
            # called in html-page-context: this page only; loaded before the body's scripts run
            app.add_js_file(name, priority=400)


def setup(app):
    app.connect("builder-inited", _stage)
    app.connect("html-page-context", _add_to_explorer_pages)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
