"""Helpers the book's notebooks share: where the site's assets go, and how a recording is
published (written under ``_extra/recordings``, copied to the site root by Sphinx's
``html_extra_path``, and played by the embedded rerun web viewer)."""
from __future__ import annotations

from pathlib import Path

from IPython.display import HTML

RECORDINGS = "recordings"


def site_root(start=None) -> Path:
    """The repository root (the folder holding ``_config.yml``), found upwards from ``start``
    (default: the working directory, which is the notebook's folder when it is executed)."""
    here = Path(start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        if (folder / "_config.yml").is_file() and (folder / "_toc.yml").is_file():
            return folder
    raise FileNotFoundError(f"no _config.yml/_toc.yml above {here}: run the notebook inside the repository")


def publish_recording(result, name, *, n_frames=200) -> Path:
    """Write ``_extra/recordings/<name>.rrd`` (a build product, so it is replaced) and return
    its path."""
    from .record import record

    folder = site_root() / "_extra" / RECORDINGS
    folder.mkdir(parents=True, exist_ok=True)
    return record(result, folder / f"{name}.rrd", n_frames=n_frames, overwrite=True)


def viewer(name, *, height=560) -> HTML:
    """The embedded rerun web viewer playing ``recordings/<name>.rrd``, with a download link."""
    from .viewer import iframe_html

    return HTML(iframe_html(f"{RECORDINGS}/{name}.rrd", height=height))
