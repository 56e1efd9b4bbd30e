"""One chapter's errata, shown in the chapter (MyST Markdown): each erratum with where, printed,
right, evidence and the check, then every printed item checked and found right, as a list (no
tables: they do not fit the column or the page). The book's errata page, grouped by chapter and
with each erratum labelled for links, is :mod:`.page`; this shares its rendering."""
from __future__ import annotations

from .catalog import entries
from .entry import Check
from .page import agreeing_markdown, counts, entry_markdown


def report(model_id: str | None = None, checks: list[Check] | None = None) -> str:
    """The errata of ``model_id`` (every entry if None): each erratum, then every printed item
    checked and found right. ``checks`` may be given when already computed (some claims re-run
    a simulation); else they come from :func:`eme121.errata.checked` (cached per source)."""
    if checks is None:
        from .results import check

        checks = [check(e) for e in entries(model_id)]
    lines = [counts(checks) + ".", ""]
    for c in checks:
        if c.entry.status == "erratum":
            lines.append(entry_markdown(c, labelled=False))
    lines.append(agreeing_markdown(checks))
    return "\n".join(lines)
