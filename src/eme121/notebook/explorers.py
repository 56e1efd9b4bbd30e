"""A chapter's live explorer, by model id: its chapter's choice (``EXPLORERS`` in the chapter's
``explorer.py``), run in the reader's browser on the site (:mod:`eme121.web.live`)."""
from __future__ import annotations

from .. import chapters
from ..model import registry
from ..web.live import LiveExplorer


def live_explorer(model_id: str) -> LiveExplorer:
    """The live explorer of ``model_id`` (its chapter's spec)."""
    return LiveExplorer(registry.get(model_id), chapters.explorer(model_id))
