"""The ``Model`` type: parameters with metadata, compiled numerics, energy, outputs, geometry,
and everything it takes to run the model correctly.

A model module supplies a :class:`Derivation` (symbolic, from :mod:`eme121.mechanics`), a
drawing function, and the model's validity declarations:

- :class:`StateLimit`: a state's valid range (r > 0 for the spring pendulum);
- :class:`Condition`: an inequality on outputs, states and parameters that the equations need
  (``"N >= 0"``: the guide can only push; ``"Abs(F_f) <= mu*N"``: rolling without slip);
- ``breakpoints``: times, as expressions in the parameters, where a prescribed input jumps
  (``"t_off"``), so the integrator restarts exactly there;
- :class:`InputSwitch`: an input that changes when a state condition is first reached (the
  torque cut at 5000 rpm);
- ``sample_ranges``: where random states for symbolic-numeric checks are drawn.

:mod:`eme121.simulate` applies them for every caller (the CLI, the explorer, a test, a
notebook); a model module never imports the integrator. :meth:`Model.bind` is the public fast
path: compiled callables on validated parameters.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .errors import ParameterError
from .lazymodule import sympy as sp
from .mechanics import Agreement, EquationsOfMotion, FirstOrder, time_symbol


def __getattr__(name):
    # T_SYMBOL (sympy's time symbol) is made on first use, so importing this module imports no
    # sympy (see eme121.lazymodule); inside the package, mechanics.time_symbol() is called instead
    if name == "T_SYMBOL":
        return time_symbol()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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
_SHOWN_AS = {"deg": ("rad", 180.0 / math.pi), "deg/s": ("rad/s", 180.0 / math.pi),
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


class Model:
    """One system of the document. See DESIGN.md, "The model contract", and the module
    docstring for the validity declarations."""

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
        conditions: tuple[Condition, ...] = (),
        breakpoints: tuple[str, ...] = (),
        switches: tuple[InputSwitch, ...] = (),
        sample_ranges: dict | None = None,
        power: str | None = None,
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
        self.conditions = tuple(conditions)
        self.breakpoints = tuple(breakpoints)
        self.switches = tuple(switches)
        # where random states for the symbolic-numeric checks are drawn (name -> (low, high));
        # a symbol not named here is drawn from [0.3, 2.0]
        self.sample_ranges = dict(sample_ranges or {})
        # the output equal to dE/dt (the power of the prescribed inputs, less any dissipation);
        # None: the energy is conserved
        self.power = power
        self._param_check = param_check
        self._bound: dict = {}

    def __repr__(self):
        return f"<Model {self.id}: {self.title} (document {self.section})>"

    # -- the contract -------------------------------------------------------------------------
    @cached_property
    def derivation(self) -> Derivation:
        """The symbolic derivation: done once per machine for this source (stored pickled in the
        on-disk cache, :mod:`eme121.cache`, keyed like the numerics), then read (milliseconds
        instead of up to ~10 s) by every notebook, test and command that needs it.
        ``_derive()`` derives afresh (the contract tests do, so CI re-proves the agreement)."""
        from . import cache

        stored = cache.load_object("derivation", self.id)
        if isinstance(stored, Derivation):
            return stored
        derived = self._derive()
        cache.store_object("derivation", self.id, derived)
        return derived

    @property
    def states(self) -> tuple:
        return tuple(self._compiled.states)

    @property
    def output_names(self) -> tuple:
        return tuple(self._compiled.outputs)

    def si_unit(self, name: str) -> str:
        """The unit of a state, output, parameter, "t" or "energy" as its values come (SI, or
        what the output is computed in, such as rpm): the unit of its parameter or initial
        condition (``theta0`` for ``theta``), else of its display when that shows it unscaled
        or as a known multiple of SI (deg, mm, ...), else the unit worked out from the
        parameters' units (:mod:`eme121.codegen`); "" for a pure number, an angle no
        declaration names, or a quantity the model does not say."""
        if name == "t":
            return "s"
        if name == "energy":
            return "J"
        for info in (self.param_info.get(name), self.initial_info.get(f"{name}0")):
            if info is not None:
                return info.unit
        shown = self.display.get(name)
        if shown is not None and shown.unit and shown.scale == 1.0:
            return shown.unit
        if shown is not None and shown.unit in _SHOWN_AS:
            si, factor = _SHOWN_AS[shown.unit]
            if math.isclose(shown.scale, factor):
                return si
        return self._compiled.units.get(name, "")

    @property
    def params(self) -> dict:
        return {name: p.default for name, p in self.param_info.items()}

    @property
    def initial(self) -> dict:
        return {name: p.default for name, p in self.initial_info.items()}

    def bind(self, params=None) -> Bound:
        """The compiled numerics on validated parameters: the fast path every caller uses.
        ``params`` is a dict overriding the defaults, or a whole parameter vector in the order
        of ``param_info`` (as :attr:`Bound.p`)."""
        if isinstance(params, np.ndarray):
            if params.shape != (len(self.param_info),):
                raise ParameterError(f"a parameter vector of {self.id} has {len(self.param_info)} "
                                     f"entries ({', '.join(self.param_info)}), got {params.shape}")
            params = dict(zip(self.param_info, params.tolist()))
        checked = self.validate(params)
        key = tuple(checked.values())
        bound = self._bound.get(key)
        if bound is None:
            if len(self._bound) > 64:  # a sweep binds many parameter sets: keep memory bounded
                self._bound.clear()
            bound = self._bound[key] = Bound(self, checked, self._compiled)
        return bound

    def rhs(self, t, y, params=None):
        return self.bind(params).rhs(t, self.check_state(y))

    def jacobian(self, t, y, params=None):
        return self.bind(params).jac(t, self.check_state(y))

    def energy(self, y, params=None):
        """Total mechanical energy; ``y`` is one state or an array (n_states, n_times)."""
        return self.bind(params).energy(y)

    def outputs(self, t, y, params=None) -> dict:
        """Derived outputs (spring tension, ...), for one state or (n_states, n_times)."""
        return self.bind(params).outputs(t, y)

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
        return self.bind(params).p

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

    def check_state(self, y) -> np.ndarray:
        """``y`` as a float array whose first axis is the model's state."""
        y = np.asarray(y, float)
        if y.shape[0] != len(self.states):
            raise ParameterError(
                f"state of model {self.id} has {len(self.states)} entries {self.states}, "
                f"got shape {y.shape}"
            )
        return y

    # -- compiled numerics --------------------------------------------------------------------
    @cached_property
    def _numeric_form(self) -> NumericForm:
        """What the numerics need from the derivation, read from the on-disk cache when this
        source derived it before (:mod:`eme121.cache`), else derived and stored."""
        from . import cache

        stored = cache.load("numeric", self.id)
        if stored is not None:
            try:
                return NumericForm.from_json(stored)
            except (ValueError, TypeError, KeyError, SyntaxError):
                pass  # unreadable: derive again
        form = NumericForm.of(self.derivation, list(self.param_info))
        cache.store("numeric", self.id, form.to_json())
        return form

    @cached_property
    def _compiled(self) -> Numerics:
        return Numerics.compile(self)


class Bound:
    """A model's compiled numerics on one validated parameter set (:meth:`Model.bind`).

    ``rhs(t, y)``, ``jac(t, y)`` for one state; ``energy(y)``, ``outputs(t, y)`` and
    ``output(name, t, y)`` for one state or an array (n_states, n_times); ``conditions`` the
    model's :class:`Condition` s with their compiled margins ``margin(t, y) -> float``;
    ``breakpoints`` the input jump times (s), sorted.
    """

    def __init__(self, model: Model, params: dict, numerics: Numerics):
        self.model = model
        self.params = dict(params)
        self.p = np.array(list(params.values()), float)
        self._n = numerics
        p = self.p
        self.rhs = lambda t, y: numerics.rhs(t, y, p)
        self.jac = lambda t, y: numerics.jac(t, y, p)
        self.conditions = tuple(
            (cond, (lambda t, y, f=f: f(t, y, p))) for cond, f in numerics.conditions)
        self.switches = tuple(
            (sw, (lambda t, y, f=f: f(t, y, p))) for sw, f in numerics.switches)
        # every terminal check in NumericForm.margins order: (label, margin(t, y), direction)
        self.checks = tuple((label, (lambda t, y, f=f: f(t, y, p)), d)
                            for label, f, d in numerics.checks)
        times = {float(f(p)) for f in numerics.breakpoints}
        self.breakpoints = tuple(sorted(x for x in times if math.isfinite(x)))

    def check_owner(self, index):
        """The declaration behind check ``index``: ("limit", StateLimit), ("condition",
        Condition) or ("input", InputSwitch)."""
        n_lim = 2 * len(self.model.limits)
        if index < n_lim:
            return "limit", self.model.limits[index // 2]
        index -= n_lim
        if index < len(self.model.conditions):
            return "condition", self.model.conditions[index]
        return "input", self.model.switches[index - len(self.model.conditions)]

    @property
    def has_energy(self) -> bool:
        return self._n.energy is not None

    def energy(self, y):
        if self._n.energy is None:
            return None
        return self._n.energy(np.asarray(y, float), self.p)

    def outputs(self, t, y) -> dict:
        y = np.asarray(y, float)
        return {name: f(t, y, self.p) for name, f in self._n.outputs.items()}

    def output(self, name, t, y):
        if name not in self._n.outputs:
            raise KeyError(f"{self.model.id} has no output {name!r}; outputs: "
                           f"{', '.join(self._n.outputs)}")
        return self._n.outputs[name](t, np.asarray(y, float), self.p)


@dataclass(frozen=True)
class NumericForm:
    """The symbolic expressions the numerics are compiled from: the first-order right-hand side,
    the energy and the outputs with the substitutions made, in plain state symbols and the
    parameter symbols (in ``param_info`` order)."""

    states: tuple
    params: tuple
    rhs: tuple
    energy: object
    outputs: dict

    @classmethod
    def of(cls, derivation: Derivation, param_names: list[str]) -> NumericForm:
        fo = derivation.first_order
        subs = derivation.substitutions
        rhs = tuple(sp.sympify(e).subs(subs) for e in fo.rhs)
        energy = None if derivation.energy is None else sp.sympify(derivation.energy).subs(subs)
        outputs = {n: sp.sympify(e).subs(subs) for n, e in derivation.outputs.items()}
        # parameters by name: the derivation may carry assumptions (positive=True)
        by_name = {str(s): s for e in [*rhs, energy, *outputs.values()] if e is not None
                   for s in e.free_symbols}
        params = tuple(by_name.get(n, sp.Symbol(n)) for n in param_names)
        return cls(tuple(fo.states), params, rhs, energy, outputs)

    def namespace(self) -> dict:
        """Names a declaration may use: states, parameters, ``t`` and the outputs."""
        names = {str(s): s for s in (time_symbol(), *self.states, *self.params)}
        names.update(self.outputs)
        return names

    def margins(self, model: Model) -> list:
        """(label, margin, direction) of every terminal check, in a fixed order: each state
        limit's low and high bound (falling through zero), each condition (falling), each
        input switch (rising)."""
        out = []
        index = {str(s): s for s in self.states}
        for lim in model.limits:
            y = index[lim.state]
            out.append((f"limit {lim.state} low", y - (lim.low + lim.guard), -1.0))
            out.append((f"limit {lim.state} high", (lim.high - lim.guard) - y, -1.0))
        names = self.namespace()
        for c in model.conditions:
            out.append((f"condition {c.name}",
                        margin(c.holds, names, f"{model.id} condition {c.name!r}"), -1.0))
        for w in model.switches:
            out.append((f"switch {w.name}",
                        margin(w.when, names, f"{model.id} switch {w.name!r}"), 1.0))
        # an infinite bound never fires; keep its margin finite for the compiled code
        return [(label, sp.Integer(1) if expr.has(sp.oo, -sp.oo) else expr, d)
                for label, expr, d in out]

    def to_json(self) -> dict:
        from .cache import to_text

        return {"states": [to_text(s) for s in self.states],
                "params": [to_text(s) for s in self.params],
                "rhs": [to_text(e) for e in self.rhs],
                "energy": None if self.energy is None else to_text(self.energy),
                "outputs": {n: to_text(e) for n, e in self.outputs.items()}}

    @classmethod
    def from_json(cls, data: dict) -> NumericForm:
        from .cache import from_text

        return cls(tuple(from_text(s) for s in data["states"]),
                   tuple(from_text(s) for s in data["params"]),
                   tuple(from_text(e) for e in data["rhs"]),
                   None if data["energy"] is None else from_text(data["energy"]),
                   {n: from_text(e) for n, e in data["outputs"].items()})


@dataclass
class Numerics:
    """Callables compiled once from a model's derivation: rhs, Jacobian, energy, outputs, and
    the margins of its conditions and switches and its breakpoint times."""

    rhs: Callable
    jac: Callable
    energy: Callable | None
    outputs: dict
    conditions: tuple = ()
    switches: tuple = ()
    breakpoints: tuple = ()
    checks: tuple = ()
    states: tuple = ()
    units: dict = field(default_factory=dict)

    @classmethod
    def compile(cls, model: Model):
        """From the model's generated numerics module (:mod:`eme121.codegen`: printed once per
        source, imported afterwards; no sympy work in a process that finds it)."""
        from . import codegen

        mod = codegen.load(model)
        energy = None
        if mod.HAS_ENERGY:
            energy_at = _vectorized(mod.energy)
            energy = lambda y, p: energy_at(0.0, y, p)  # noqa: E731 (energy is time-free)
        outputs = {name: _vectorized(getattr(mod, f"output_{i}")) for i, name in enumerate(mod.OUTPUTS)}
        checks = tuple((label, _scalar(getattr(mod, f"check_{i}")), d)
                       for i, (label, d) in enumerate(mod.CHECKS))
        first = 2 * len(model.limits)
        n_cond = len(model.conditions)
        conditions = tuple((c, f) for c, (_, f, _) in zip(model.conditions, checks[first:first + n_cond]))
        switches = tuple((w, f) for w, (_, f, _) in zip(model.switches, checks[first + n_cond:]))
        breakpoints = tuple(_of_params(getattr(mod, f"breakpoint_{i}")) for i in range(mod.N_BREAKPOINTS))
        return cls(rhs=mod.rhs, jac=mod.jac, energy=energy, outputs=outputs, conditions=conditions,
                   switches=switches, breakpoints=breakpoints, checks=checks, states=mod.STATES,
                   units=dict(mod.UNITS))


def margin(inequality: str, namespace: dict, what: str) -> sp.Expr:
    """The margin of an inequality ``a >= b`` (or ``a <= b``, ``>``, ``<``): ``a - b`` (or
    ``b - a``), positive where it holds. Names are taken from ``namespace`` (outputs are
    replaced by their expressions)."""
    rel = sp.sympify(inequality, locals=namespace)
    if not isinstance(rel, sp.core.relational.Relational) or isinstance(rel, (sp.Eq, sp.Ne)):
        raise ValueError(f"{what}: {inequality!r} must be an inequality (>=, >, <=, <)")
    if isinstance(rel, (sp.GreaterThan, sp.StrictGreaterThan)):
        out = rel.lhs - rel.rhs
    else:
        out = rel.rhs - rel.lhs
    check_free([out], set(namespace.values()) | {s for v in namespace.values()
                                                  for s in sp.sympify(v).free_symbols}, what)
    return out


def check_free(exprs, allowed, what):
    free = set().union(*(sp.sympify(e).free_symbols for e in exprs)) - allowed
    if free:
        raise ValueError(f"{what} has symbols that are neither states nor parameters: {free}")


def _of_params(f):
    return lambda p: f(0.0, (), p)


def _scalar(f):
    return lambda t, y, p: float(f(t, y, p))


def _vectorized(f):
    """For one state or an array (n_states, n_times): the value broadcast to the times' shape
    (an expression free of the state, a constant, still gives one value per time)."""

    def evaluate(t, y, p):
        y = np.asarray(y, float)
        return np.broadcast_to(np.asarray(f(t, y, p), float), np.shape(y[0])).copy()

    return evaluate
