"""The JavaScript the check runs in the page, by name: ``snippet("liveReady")``.

The snippets live in ``snippets.js`` beside this file, each the body of a named function (the
file says its layout); :func:`snippet` returns a body as selenium's ``execute_script`` takes
it. A name the file does not have is an error that names the ones it has: a renamed snippet
fails the check at once, not as a script error in the page.
"""
from __future__ import annotations

import functools
import re
import textwrap
from pathlib import Path

SOURCE = Path(__file__).with_name("snippets.js")

# "function name() {" at the start of a line, up to the first line that is just "}"
_SNIPPET = re.compile(r"^function (\w+)\(\) \{\n(.*?)^\}[ \t]*$\n?", re.M | re.S)
_BETWEEN = re.compile(r"^[ \t]*(//.*)?$")  # what may stand between snippets: comments, blank lines


class SnippetError(LookupError):
    """A snippet name that ``snippets.js`` does not have, or a file not laid out as it says."""


@functools.cache
def snippets(source: Path = SOURCE) -> dict[str, str]:
    """Every snippet of ``source``, name -> body (dedented, as selenium runs it)."""
    text = source.read_text(encoding="utf-8")
    found: dict[str, str] = {}
    for m in _SNIPPET.finditer(text):
        name, body = m.group(1), textwrap.dedent(m.group(2))
        if name in found:
            raise SnippetError(f"{source}: snippet {name!r} is defined twice")
        if not body.strip():
            raise SnippetError(f"{source}: snippet {name!r} is empty")
        found[name] = body
    stray = [line for line in _SNIPPET.sub("", text).splitlines() if not _BETWEEN.match(line)]
    if stray:
        raise SnippetError(f"{source}: code outside a snippet (a snippet ends at a line that is just "
                           f"'}}'): {stray[0]!r}")
    return found


def snippet(name: str) -> str:
    """The body of the snippet ``name``, for ``driver.execute_script``."""
    known = snippets()
    try:
        return known[name]
    except KeyError:
        raise SnippetError(f"no snippet {name!r} in {SOURCE.name}; it has: {', '.join(sorted(known))}") from None
