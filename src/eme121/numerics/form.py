"""The numeric form of a model: every expression the generated code is printed from, in plain
symbols, with nothing of the model type (this package never imports it).

A :class:`NumericForm` holds the states and parameters (their order is the order of ``y`` and
``p`` in every generated function), the first-order right-hand side, the energy, the outputs,
one :class:`Check` per terminal check the integrator watches (each state limit's low and high
bound, each condition, each input switch, in that order: the one order every engine uses), the
breakpoint times and the SI units worked out for states, outputs and energy; and the drawing
(``geometry``: every number of the mechanism's drawing as an expression, ``drawing``: the
layout that says what each is; :mod:`eme121.display.sketch`), and the parameter rules (each an
inequality among the parameters, as a margin).
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field

from ..lazymodule import sympy as sp

#: the kinds of check, in the order the form lists them
KINDS = ("limit", "condition", "switch")


@dataclass(frozen=True)
class Check:
    """One terminal check: ``margin`` (an expression in t, the states and the parameters) is
    positive while the model is valid, and the run stops (or switches) where it crosses zero in
    ``direction`` (scipy's meaning: -1 falling, +1 rising, 0 either way).

    ``kind`` is "limit" (a state's range; ``side`` "low" or "high"), "condition" (an inequality
    the equations need) or "switch" (an input that changes once); ``name`` is the state for a
    limit, else the declaration's name."""

    kind: str
    name: str
    margin: object
    direction: float
    side: str = ""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"check kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        if self.direction not in (-1.0, 0.0, 1.0):
            raise ValueError(f"check direction must be -1, 0 or +1, got {self.direction!r}")

    @property
    def label(self) -> str:
        """``"limit r low"``, ``"condition slip"``, ``"switch cut-off"``."""
        return " ".join(part for part in (self.kind, self.name, self.side) if part)

    @property
    def info(self) -> tuple:
        """What the generated module records of it (no expression): (kind, name, side, direction)."""
        return (self.kind, self.name, self.side, self.direction)


@dataclass(frozen=True)
class NumericForm:
    """See the module docstring. Expressions are sympy; ``states`` and ``params`` are symbols
    (``y`` and ``p`` of the generated code, in this order), ``t`` the time symbol."""

    states: tuple
    params: tuple
    rhs: tuple
    energy: object
    outputs: dict
    checks: tuple = ()
    breakpoints: tuple = ()
    units: dict = field(default_factory=dict)
    geometry: tuple = ()
    drawing: dict | None = None
    rules: tuple = ()  # (holds, why, strict, margin in the parameters): the parameter rules

    def to_json(self) -> dict:
        def text(e):
            return sp.srepr(sp.sympify(e))

        return {"states": [text(s) for s in self.states], "params": [text(s) for s in self.params],
                "rhs": [text(e) for e in self.rhs],
                "energy": None if self.energy is None else text(self.energy),
                "outputs": {n: text(e) for n, e in self.outputs.items()},
                "checks": [[c.kind, c.name, text(c.margin), c.direction, c.side] for c in self.checks],
                "breakpoints": [text(e) for e in self.breakpoints], "units": dict(self.units),
                "geometry": [text(e) for e in self.geometry], "drawing": self.drawing,
                "rules": [[h, w, strict, text(m)] for h, w, strict, m in self.rules]}

    @classmethod
    def from_json(cls, data: dict) -> NumericForm:
        read = sp.sympify
        return cls(tuple(read(s) for s in data["states"]), tuple(read(s) for s in data["params"]),
                   tuple(read(e) for e in data["rhs"]),
                   None if data["energy"] is None else read(data["energy"]),
                   {n: read(e) for n, e in data["outputs"].items()},
                   tuple(Check(k, n, read(m), float(d), side) for k, n, m, d, side in data.get("checks", ())),
                   tuple(read(e) for e in data.get("breakpoints", ())), dict(data.get("units", {})),
                   tuple(read(e) for e in data.get("geometry", ())), data.get("drawing"),
                   tuple((h, w, bool(strict), read(m)) for h, w, strict, m in data.get("rules", ())))

    def digest(self) -> str:
        """A hash of everything the generated code is printed from."""
        return hashlib.sha256(json.dumps(self.to_json(), sort_keys=True).encode()).hexdigest()[:20]
