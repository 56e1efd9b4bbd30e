"""The ``Model`` type: parameters with metadata, compiled numerics, energy, outputs, geometry.

A model module supplies a :class:`Derivation` (symbolic, from :mod:`eme121.mechanics`) and a
drawing function; :class:`Model` validates parameters and compiles the symbolic first-order form
once (lambdify with common subexpressions), caching it for every later call.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Callable

import numpy as np
import sympy as sp

from .errors import ParameterError
from .mechanics import Agreement, EquationsOfMotion, FirstOrder

T_SYMBOL = sp.Symbol("t")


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

    def range_text(self) -> str:
        lo = "(" if self.strict_low or self.low == -math.inf else "["
        hi = ")" if self.strict_high or self.high == math.inf else "]"
        unit = f" {self.unit}" if self.unit else ""
        return f"{lo}{_fmt(self.low)}, {_fmt(self.high)}{hi}{unit}"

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


def _fmt(x):
    if x == math.inf:
        return "inf"
    if x == -math.inf:
        return "-inf"
    return f"{x:g}"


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


@dataclass
class Derivation:
    """Everything derived symbolically for one system.

    ``symbols`` maps the document's names to sympy symbols (for errata and the book);
    ``substitutions`` express symbols the document uses (k) through model parameters (m, f).
    """

    newton: EquationsOfMotion
    lagrange: EquationsOfMotion
    agreement: Agreement
    first_order: FirstOrder
    energy: sp.Expr | None
    outputs: dict = field(default_factory=dict)
    symbols: dict = field(default_factory=dict)
    substitutions: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Display:
    """How a state is shown: label, factor from SI to the shown unit, and that unit."""

    label: str
    scale: float = 1.0
    unit: str = ""


class Model:
    """One system of the document. See DESIGN.md, "The model contract"."""

    def __init__(
        self,
        id: str,
        title: str,
        section: str,
        params: list[Param],
        initial: list[Param],
        derive: Callable[[], Derivation],
        geometry: Callable | None = None,
        display: dict | None = None,
        limits: tuple[StateLimit, ...] = (),
        param_check: Callable[[dict], None] | None = None,
    ):
        self.id = id
        self.title = title
        self.section = section
        self.param_info = {p.name: p for p in params}
        self.initial_info = {p.name: p for p in initial}
        self._derive = derive
        self._geometry = geometry
        self.display = display or {}
        self.limits = tuple(limits)
        self._param_check = param_check

    def __repr__(self):
        return f"<Model {self.id}: {self.title} (document {self.section})>"

    # -- the contract -------------------------------------------------------------------------
    @cached_property
    def derivation(self) -> Derivation:
        """The symbolic derivation, done once per process."""
        return self._derive()

    @property
    def states(self) -> tuple:
        return self.derivation.first_order.names

    @property
    def params(self) -> dict:
        return {name: p.default for name, p in self.param_info.items()}

    @property
    def initial(self) -> dict:
        return {name: p.default for name, p in self.initial_info.items()}

    def rhs(self, t, y, params=None):
        p = self.param_vector(params)
        return self._numerics.rhs(t, self._state(y), p)

    def jacobian(self, t, y, params=None):
        p = self.param_vector(params)
        return self._numerics.jac(t, self._state(y), p)

    def energy(self, y, params=None):
        """Total mechanical energy; ``y`` is one state or an array (n_states, n_times)."""
        if self._numerics.energy is None:
            return None
        p = self.param_vector(params)
        y = np.asarray(y, float)
        return self._numerics.energy(y, p)

    def outputs(self, t, y, params=None) -> dict:
        """Derived outputs (spring tension, ...), for one state or (n_states, n_times)."""
        p = self.param_vector(params)
        y = np.asarray(y, float)
        return {name: f(t, y, p) for name, f in self._numerics.outputs.items()}

    def geometry(self, y, params=None):
        """Drawing primitives (:mod:`eme121.geometry`) of the mechanism in state ``y``."""
        if self._geometry is None:
            return []
        return self._geometry(np.asarray(y, float), self.validate(params))

    # -- parameters ---------------------------------------------------------------------------
    def validate(self, params=None) -> dict:
        """Defaults overridden by ``params``, each checked against its range."""
        merged = self.params
        for name, value in (params or {}).items():
            if name not in self.param_info:
                raise ParameterError(
                    f"unknown parameter {name!r} for model {self.id}; "
                    f"valid: {', '.join(self.param_info)}"
                )
            merged[name] = value
        checked = {name: self.param_info[name].check(v) for name, v in merged.items()}
        if self._param_check is not None:
            self._param_check(checked)
        return checked

    def param_vector(self, params=None) -> np.ndarray:
        if isinstance(params, np.ndarray):
            return params
        checked = self.validate(params)
        return np.array([checked[n] for n in self.param_info], float)

    def y0(self, initial=None) -> np.ndarray:
        """Initial state from the model's default initial conditions overridden by ``initial``
        (keys are ``<state>0``, e.g. ``theta0``, or the state names themselves)."""
        merged = self.initial
        for name, value in (initial or {}).items():
            key = name if name in self.initial_info else f"{name}0"
            if key not in self.initial_info:
                raise ParameterError(
                    f"unknown initial condition {name!r} for model {self.id}; "
                    f"valid: {', '.join(self.initial_info)}"
                )
            merged[key] = value
        return np.array([self.initial_info[k].check(v) for k, v in merged.items()], float)

    def split(self, values: dict | None):
        """Split one dict of names into (params, initial conditions), as the command line needs."""
        params, initial = {}, {}
        for name, value in (values or {}).items():
            if name in self.param_info:
                params[name] = value
            elif name in self.initial_info or f"{name}0" in self.initial_info:
                initial[name] = value
            else:
                raise ParameterError(
                    f"unknown name {name!r} for model {self.id}; parameters: "
                    f"{', '.join(self.param_info)}; initial conditions: "
                    f"{', '.join(self.initial_info)}"
                )
        return params, initial

    def _state(self, y):
        y = np.asarray(y, float)
        if y.shape[0] != len(self.states):
            raise ParameterError(
                f"state of model {self.id} has {len(self.states)} entries {self.states}, "
                f"got shape {y.shape}"
            )
        return y

    # -- compiled numerics --------------------------------------------------------------------
    @cached_property
    def _numerics(self):
        return Numerics.compile(self.derivation, list(self.param_info))


@dataclass
class Numerics:
    """Callables compiled once from a derivation: rhs, Jacobian, energy, outputs."""

    rhs: Callable
    jac: Callable
    energy: Callable | None
    outputs: dict

    @classmethod
    def compile(cls, derivation: Derivation, param_names: list[str]):
        fo = derivation.first_order
        subs = derivation.substitutions
        states = list(fo.states)
        rhs_exprs = [sp.sympify(e).subs(subs) for e in fo.rhs]
        # parameters by name: the derivation may carry assumptions (positive=True)
        by_name = {str(s): s for e in [*rhs_exprs, derivation.energy, *derivation.outputs.values()]
                   if e is not None for s in sp.sympify(e).subs(subs).free_symbols}
        psyms = [by_name.get(n, sp.Symbol(n)) for n in param_names]
        jac_exprs = sp.Matrix(rhs_exprs).jacobian(states)
        args = [T_SYMBOL, *states, *psyms]
        _check_free(rhs_exprs, set(args), "right-hand side")

        # math-module scalars are several times faster than numpy for one state at a time
        f_rhs = sp.lambdify(args, rhs_exprs, modules="math", cse=True)
        f_jac = sp.lambdify(args, jac_exprs.tolist(), modules="math", cse=True)

        def rhs(t, y, p):
            return np.array(f_rhs(t, *y, *p), float)

        def jac(t, y, p):
            return np.array(f_jac(t, *y, *p), float)

        energy = None
        if derivation.energy is not None:
            energy = _vectorized(sp.sympify(derivation.energy).subs(subs), args, "energy")
            f_energy = energy
            energy = lambda y, p: f_energy(0.0, y, p)  # noqa: E731 (energy is time-free)
        outputs = {
            name: _vectorized(sp.sympify(expr).subs(subs), args, name)
            for name, expr in derivation.outputs.items()
        }
        return cls(rhs=rhs, jac=jac, energy=energy, outputs=outputs)


def _check_free(exprs, allowed, what):
    free = set().union(*(sp.sympify(e).free_symbols for e in exprs)) - allowed
    if free:
        raise ValueError(f"{what} has symbols that are neither states nor parameters: {free}")


def _vectorized(expr, args, what):
    _check_free([expr], set(args), what)
    f = sp.lambdify(args, expr, modules="numpy", cse=True)

    def evaluate(t, y, p):
        y = np.asarray(y, float)
        value = f(t, *y, *p)
        return np.broadcast_to(np.asarray(value, float), np.shape(y[0])).copy()

    return evaluate
