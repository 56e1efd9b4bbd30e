"""What a model module declares: its parameters and initial conditions (:class:`Param`), how a
state is shown (:class:`Display`), its symbolic derivation (:class:`Derivation`), and what it
takes to run it correctly:

- :class:`StateLimit`: a state's valid range (r > 0 for the spring pendulum);
- :class:`Condition`: an inequality on outputs, states and parameters that the equations need
  (``"N >= 0"``: the guide can only push; ``"Abs(F_f) <= mu*N"``: rolling without slip);
- breakpoints: times, as expressions in the parameters, where a prescribed input jumps
  (``"t_off"``), so the integrator restarts exactly there;
- :class:`InputSwitch`: an input that changes when a state condition is first reached (the
  torque cut at 5000 rpm);
- each with an :class:`Example`, a run that drives the model past it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import ParameterError
from ..lazymodule import sympy as sp
from ..symbolic.mechanics import Agreement, EquationsOfMotion, FirstOrder


@dataclass(frozen=True)
class Param:
    """A parameter or initial condition: default (SI), unit, meaning, and valid range.

    The range is open at an end marked ``strict`` (m > 0), closed otherwise (g >= 0).
    """

    name: str
    default: float
    unit: str
    meaning: str
    low: float = -math.inf
    high: float = math.inf
    strict_low: bool = True
    strict_high: bool = True

    def range_text(self, scale: float = 1.0, unit: str | None = None) -> str:
        """The valid range, "(0, inf) kg"; ``scale`` and ``unit`` show it in another unit
        (``range_text(180 / pi, "deg")`` for an angle typed in degrees)."""
        lo = "(" if self.strict_low or self.low == -math.inf else "["
        hi = ")" if self.strict_high or self.high == math.inf else "]"
        unit = self.unit if unit is None else unit
        unit = f" {unit}" if unit else ""
        return f"{lo}{_fmt(self.low * scale)}, {_fmt(self.high * scale)}{hi}{unit}"

    def check(self, value) -> float:
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise ParameterError(
                f"{self.name} ({self.meaning}) must be a number in {self.range_text()}, "
                f"got {value!r}"
            ) from None
        ok = math.isfinite(x)
        ok = ok and (x > self.low if self.strict_low else x >= self.low)
        ok = ok and (x < self.high if self.strict_high else x <= self.high)
        if not ok:
            raise ParameterError(
                f"{self.name} ({self.meaning}) must be in {self.range_text()}, got {value!r}"
            )
        return x


# units a display may show instead of SI: shown unit -> (SI unit, factor from SI to it)
SHOWN_AS = {"deg": ("rad", 180.0 / math.pi), "deg/s": ("rad/s", 180.0 / math.pi),
             "deg/s^2": ("rad/s^2", 180.0 / math.pi), "mm": ("m", 1000.0), "mm/s": ("m/s", 1000.0),
             "cm": ("m", 100.0), "rpm": ("rad/s", 30.0 / math.pi), "kN": ("N", 1e-3),
             "km/h": ("m/s", 3.6), "mph": ("m/s", 3600.0 / 1609.344)}


def _fmt(x):
    if x == math.inf:
        return "inf"
    if x == -math.inf:
        return "-inf"
    return f"{x:g}"


@dataclass(frozen=True)
class Example:
    """A run that drives a model past one of its validity declarations: the declaration's
    worked example (shown in its documentation and run by the contract test)."""

    t_end: float
    params: dict = field(default_factory=dict)
    initial: dict = field(default_factory=dict)


@dataclass(frozen=True)
class StateLimit:
    """A state's valid range; the simulation stops with a clear error when it is left.

    ``guard`` is how close to the bound the run is stopped (at r = 0 the equations are singular,
    so the event sits just inside).
    """

    state: str
    low: float = -math.inf
    high: float = math.inf
    guard: float = 0.0
    why: str = ""
    example: Example | None = None


@dataclass(frozen=True)
class ParamRule:
    """An inequality the parameters must satisfy together (each one's own range is its
    :class:`Param`'s), e.g. ``"L > R"``: the rod must reach the cylinder axis. ``holds`` is in
    sympy syntax over the parameter names, ``why`` says what breaks otherwise. A parameter set
    that breaks it is a :class:`ParameterError` naming it (``Model.validate``), in Python and,
    printed as a margin with the rest of the numerics, in the site's runs."""

    holds: str
    why: str


@dataclass(frozen=True)
class Condition:
    """An inequality the model's equations need, e.g. ``"N >= 0"`` or ``"Abs(F_f) <= mu*N"``,
    written in sympy syntax over the model's outputs, states, parameters and ``t``.

    The simulation stops (or raises, as the caller chooses) where it stops holding: its
    ``margin`` (left minus right side for >=, the reverse for <=) crosses zero going down.
    """

    name: str
    holds: str
    why: str = ""
    example: Example | None = None


@dataclass(frozen=True)
class InputSwitch:
    """An input that changes once, when the inequality ``when`` first becomes true (a crossing,
    e.g. ``"theta_dot >= omega_cut"``): the run restarts there with the parameters in ``set``."""

    name: str
    when: str
    set: dict
    why: str = ""


@dataclass
class Derivation:
    """Everything derived symbolically for one system.

    ``frames`` are the sympy.physics.mechanics reference frames of the derivation (inertial
    first), ``points`` its named points, ``lagrangian`` the Lagrangian T - V (in q(t)); the
    coordinates are ``q`` (from the Newton-Euler equations).
    ``symbols`` maps the document's names to sympy symbols (for errata and the book);
    ``substitutions`` express symbols the document uses (k) through model parameters (m, f);
    ``extra`` holds what only this system has (a no-slip constraint, an inertia integral).
    """

    newton: EquationsOfMotion
    lagrange: EquationsOfMotion
    agreement: Agreement
    first_order: FirstOrder
    energy: sp.Expr | None
    outputs: dict = field(default_factory=dict)
    symbols: dict = field(default_factory=dict)
    substitutions: dict = field(default_factory=dict)
    frames: tuple = ()
    points: dict = field(default_factory=dict)
    lagrangian: sp.Expr | None = None
    extra: dict = field(default_factory=dict)

    @property
    def q(self) -> tuple:
        return tuple(self.newton.q)


@dataclass(frozen=True)
class Display:
    """How a state is shown: label, factor from SI to the shown unit, and that unit."""

    label: str
    scale: float = 1.0
    unit: str = ""
