"""One schematic spec per model: the module ``eme121/schematics/<model id>.py`` holds ``SPEC``
(a :class:`eme121.schematic.Spec`), found by the model's id as the errata modules are. Two
models of one chapter that share a drawing get a short module selecting the shared spec (as
``lab3_rigid.py`` does)."""
from __future__ import annotations

from importlib import import_module
from importlib.util import find_spec

from .. import models
from ..schematic import SchematicError, Spec


def ids() -> list[str]:
    """The models that have a schematic, in book order."""
    return [m for m in models.ids() if find_spec(f"{__package__}.{m}") is not None]


def spec(model_id: str) -> Spec:
    models.get(model_id)  # an unknown id is the registry's clear error
    if find_spec(f"{__package__}.{model_id}") is None:
        raise SchematicError(f"model {model_id} has no schematic spec; specs exist for: "
                             f"{', '.join(ids())}")
    return import_module(f"{__package__}.{model_id}").SPEC
