"""The site's generated JavaScript modules, written from one template
(``templates/generated-module.js``): a classic browser script that is also a CommonJS module.
A module is a JSON table (``Object.assign``-ed with the printed functions it exports) that
registers as ``window[name]`` or as ``window[collection][table.id]``; the functions come from
the one printer (:mod:`eme121.numerics.printer`, javascript backend). Python writes only JSON
and the names here: the JavaScript is the template's and the printer's."""
from __future__ import annotations

import json
from pathlib import Path

TEMPLATE = Path(__file__).with_name("templates") / "generated-module.js"


def module(header: str, table: dict, *, functions: str = "", exports=(), name=None,
           collection=None) -> str:
    """The module's text: ``header`` (one comment line), ``table`` (JSON), the printed
    ``functions`` with the names in ``exports``, registered as ``name`` or into
    ``collection`` by the table's id."""
    if (name is None) == (collection is None):
        raise ValueError("a generated module registers by name or into a collection, not both")
    for export in exports:
        if not export.isidentifier():
            raise ValueError(f"export {export!r} is not a JavaScript identifier")
    text = TEMPLATE.read_text(encoding="utf-8")
    data = json.dumps(table, separators=(",", ":"), allow_nan=False)
    for marker, value in (("@HEADER@", header.replace("\n", " ")),
                          ("/*@COLLECTION@*/null", json.dumps(collection)),
                          ("/*@NAME@*/null", json.dumps(name)),
                          ("/*@FUNCTIONS@*/", functions),
                          ("/*@TABLE@*/{}", data),
                          ("/*@EXPORTS@*/{}", "{" + ", ".join(exports) + "}")):
        if marker not in text:
            raise ValueError(f"{TEMPLATE.name} lacks the marker {marker}")
        text = text.replace(marker, value, 1)
    return text
