"""The printed Python module of a form as callables on ``(t, y, p)``: what every caller of a
model's numerics uses (:class:`eme121.model.Bound` binds ``p``).

Shapes: ``y`` is one state (n,) or, for ``energy`` and the outputs, an array (n, m) of m states
(a value free of the state is broadcast to the m times); ``p`` is the parameter vector (k,).
``rhs`` gives (n,), ``jac`` (n, n), ``margins`` (c,) (one per :class:`CheckInfo`, in the form's
order), ``breakpoints`` (b,) times in s.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class CheckInfo:
    """What a check is, without its expression (as the printed module records it)."""

    kind: str  # "limit", "condition", "switch"
    name: str  # the state of a limit, else the declaration's name
    side: str  # a limit's "low" or "high", else ""
    direction: float  # scipy's: -1 falling, +1 rising, 0 either

    @property
    def label(self) -> str:
        return " ".join(part for part in (self.kind, self.name, self.side) if part)


@dataclass
class Numerics:
    """See the module docstring. ``margin(i)`` is the scalar margin of check ``i``."""

    states: tuple
    params: tuple
    outputs: dict  # name -> f(t, y, p), vectorized
    checks: tuple  # CheckInfo, in the form's order
    rhs: Callable
    jac: Callable
    margins: Callable
    breakpoints: Callable
    energy: Callable | None = None
    units: dict = field(default_factory=dict)
    geometry: Callable | None = None  # f(t, y, p) -> (size,): the drawing's numbers
    drawing: dict | None = None  # their layout (eme121.display.sketch)
    rules: tuple = ()  # (holds, why, strict) of each parameter rule
    rule_margins: Callable | None = None  # f(p) -> (r,): each rule's margin

    @classmethod
    def of(cls, module) -> Numerics:
        energy = None
        if module.HAS_ENERGY:
            at = vectorized(module.energy)
            energy = lambda y, p: at(0.0, y, p)  # noqa: E731 (the energy is time-free)
        outputs = {name: vectorized(getattr(module, f"output_{i}"))
                   for i, name in enumerate(module.OUTPUTS)}
        breakpoints = module.breakpoints
        return cls(states=tuple(module.STATES), params=tuple(module.PARAMS), outputs=outputs,
                   checks=tuple(CheckInfo(*c) for c in module.CHECKS), rhs=module.rhs,
                   jac=module.jac, margins=module.margins,
                   breakpoints=lambda p: breakpoints(0.0, (), p), energy=energy,
                   units=dict(module.UNITS), geometry=getattr(module, "geometry", None),
                   drawing=module.DRAWING, rules=tuple(module.RULES),
                   rule_margins=lambda p: module.param_rules(0.0, (), p))

    def margin(self, i: int) -> Callable:
        """The margin of check ``i`` alone, a float: ``f(t, y, p)``."""
        margins = self.margins
        return lambda t, y, p: float(margins(t, y, p)[i])


def vectorized(f):
    """For one state or an array (n_states, n_times): the value broadcast to the times' shape
    (an expression free of the state, a constant, still gives one value per time)."""

    def evaluate(t, y, p):
        y = np.asarray(y, float)
        return np.broadcast_to(np.asarray(f(t, y, p), float), np.shape(y[0])).copy()

    return evaluate
