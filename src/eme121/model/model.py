"""The ``Model`` type: one system of the document, its parameters with their ranges, its
derivation, its compiled numerics and everything it takes to run it correctly (the declarations
of :mod:`.declarations`), and :class:`Bound`, the numerics on one validated parameter set.

:mod:`eme121.simulation` applies the declarations for every caller (the CLI, the explorer, a
test, a notebook); a model module never imports the integrator. :meth:`Model.bind` is the
public fast path: compiled callables on validated parameters.

The numerics are printed once per machine from the model's numeric form (the derivation's
expressions and the declarations' margins, :mod:`eme121.numerics`) and found again by
:meth:`Model.numeric_key`, a hash computed without sympy: a process that finds them on disk
neither derives, nor prints, nor imports sympy.
"""
from __future__ import annotations

import dataclasses
import hashlib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import ParameterError
from ..lazymodule import sympy as sp
from .declarations import SHOWN_AS, Condition, Derivation, InputSwitch, Param, ParamRule, StateLimit


class Model:
    """One system of the document. See the package's contract (README, "The model contract")
    and :mod:`.declarations` for what a model declares.

    ``geometry(t, y, p)`` draws the mechanism at time ``t`` in state ``y`` for the parameter
    dict ``p`` (primitives of :mod:`eme121.display.geometry`): the time, for a drawing that
    shows a prescribed input (lab 4's steer angle). A drawing that can be traced (an
    :class:`eme121.display.sketch.Sketch`: it has ``trace`` and ``build``) is traced once into
    the numeric form and printed with it, so Python and the site draw the same numbers."""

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
        param_rules: tuple[ParamRule, ...] = (),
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
        self.param_rules = tuple(param_rules)
        self._bound: dict = {}

    def __repr__(self):
        return f"<Model {self.id}: {self.title} (document {self.section})>"

    # -- the contract -------------------------------------------------------------------------
    @cached_property
    def derivation(self) -> Derivation:
        """The symbolic derivation: done once per machine for this source (stored pickled in the
        on-disk cache, :mod:`eme121.numerics.cache`), then read (milliseconds instead of up to
        ~10 s) by every notebook, test and command that needs it. ``_derive()`` derives afresh
        (the contract tests do, so CI re-proves the agreement)."""
        from ..numerics import cache

        stored = cache.load_object("derivation", self.id)
        if isinstance(stored, Derivation):
            return stored
        derived = self._derive()
        cache.store_object("derivation", self.id, derived)
        return derived

    @property
    def states(self) -> tuple:
        return tuple(self._numerics.states)

    @property
    def output_names(self) -> tuple:
        return tuple(self._numerics.outputs)

    def si_unit(self, name: str) -> str:
        """The unit of a state, output, parameter, "t" or "energy" as its values come (SI, or
        what the output is computed in, such as rpm): the unit of its parameter or initial
        condition (``theta0`` for ``theta``), else of its display when that shows it unscaled
        or as a known multiple of SI (deg, mm, ...), else the unit worked out from the
        parameters' units (:func:`eme121.model.checks.units`); "" for a pure number, an angle
        no declaration names, or a quantity the model does not say."""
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
        if shown is not None and shown.unit in SHOWN_AS:
            si, factor = SHOWN_AS[shown.unit]
            if math.isclose(shown.scale, factor):
                return si
        return self._numerics.units.get(name, "")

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
            bound = self._bound[key] = Bound(self, checked, self._numerics)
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

    def geometry(self, t, y, params=None):
        """Drawing primitives (:mod:`eme121.display.geometry`) of the mechanism at time ``t``
        in state ``y``."""
        if self._geometry is None:
            return []
        if hasattr(self._geometry, "build"):  # a traced sketch: its printed numbers
            n, p = self._numerics, self.bind(params).p
            return self._geometry.build(n.drawing, n.geometry(float(t), np.asarray(y, float), p))
        return self._geometry(float(t), np.asarray(y, float), self.validate(params))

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
        if self.param_rules:
            self._check_rules(checked)
        return checked

    def _check_rules(self, checked: dict) -> None:
        """Every :class:`ParamRule` on the checked values (its printed margin: no sympy)."""
        n = self._numerics
        p = np.array(list(checked.values()), float)
        for (holds, why, strict), value in zip(n.rules, n.rule_margins(p)):
            if not (value > 0 if strict else value >= 0):  # NaN breaks it too
                used = [k for k in checked if re.search(rf"\b{re.escape(k)}\b", holds)]
                got = ", ".join(f"{k} = {checked[k]:g}" for k in used)
                raise ParameterError(f"{self.id}: the parameters must satisfy {holds} ({why}); got {got}")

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

    def declaration(self, check):
        """The declaration behind a check of the numerics (a :class:`CheckInfo` or
        :class:`~eme121.numerics.form.Check`): a StateLimit, Condition or InputSwitch."""
        table = {"limit": (self.limits, "state"), "condition": (self.conditions, "name"),
                 "switch": (self.switches, "name")}
        found, attr = table[check.kind]
        return next(d for d in found if getattr(d, attr) == check.name)

    # -- compiled numerics --------------------------------------------------------------------
    def numeric_key(self) -> str:
        """What the printed numerics depend on, hashed without sympy: the derivation's source
        (:func:`eme121.numerics.cache.derivation_key`, which covers this package's model, numerics
        and mechanics modules and the chapters' model modules), the id, and the declarations the
        margins and breakpoints come from. A Model built outside the registry with other
        declarations gets its own code."""
        from ..numerics import cache

        declared = repr((self.id, tuple(self.param_info), tuple(self.initial_info), self.limits,
                         tuple((c.name, c.holds) for c in self.conditions), self.breakpoints,
                         tuple((w.name, w.when) for w in self.switches), self.param_rules))
        text = f"{cache.derivation_key()}\n{declared}"
        return f"{self.id}-{hashlib.sha256(text.encode()).hexdigest()[:20]}"

    @cached_property
    def numeric_form(self):
        """The numeric form (:class:`eme121.numerics.form.NumericForm`): the derivation's
        expressions (read from the on-disk cache when this source derived them before, else
        derived and stored) with the declarations' checks, breakpoints and units."""
        from ..numerics import cache
        from ..numerics.form import NumericForm
        from . import checks

        derived = None
        stored = cache.load("numeric", self.id)
        if stored is not None:
            try:
                derived = NumericForm.from_json(stored)
            except (ValueError, TypeError, KeyError, SyntaxError):
                derived = None  # unreadable: derive again
        if derived is None:
            derived = derived_form(self.derivation, list(self.param_info))
            cache.store("numeric", self.id, derived.to_json())
        s, p, out = derived.states, derived.params, derived.outputs
        geometry, drawing = (), None
        if hasattr(self._geometry, "trace"):
            from ..symbolic.mechanics import time_symbol

            geometry, drawing = self._geometry.trace(time_symbol(), s, {str(x): x for x in p})
        return dataclasses.replace(
            derived, checks=checks.checks(self, s, p, out), breakpoints=checks.breakpoints(self, p),
            units=checks.units(self, s, p, out, derived.energy), geometry=tuple(geometry),
            drawing=drawing, rules=checks.rules(self, p))

    @cached_property
    def _numerics(self):
        from ..numerics import generated, printer
        from ..numerics.callables import Numerics

        module = generated.load("numerics", self.numeric_key(),
                                lambda: printer.module_text(self.numeric_form, "python", title=self.id))
        return Numerics.of(module)

    @cached_property
    def compiled(self):
        """The numba-compiled module of this model's rhs and margins with the DOP853 loop
        (:mod:`eme121.numerics.compiled`), printed and compiled on first use on this machine."""
        from ..numerics import generated, printer

        key = f"{self.numeric_key()}-{printer.template_digest()}"
        return generated.load("compiled", key,
                              lambda: printer.module_text(self.numeric_form, "numba", title=self.id))


def derived_form(derivation: Derivation, param_names: list[str]):
    """The derivation's part of the numeric form: the first-order right-hand side, the energy and
    the outputs with the substitutions made, in plain state symbols and the parameter symbols
    (in ``param_names`` order)."""
    from ..numerics.form import NumericForm

    fo = derivation.first_order
    subs = derivation.substitutions
    rhs = tuple(sp.sympify(e).subs(subs) for e in fo.rhs)
    energy = None if derivation.energy is None else sp.sympify(derivation.energy).subs(subs)
    outputs = {n: sp.sympify(e).subs(subs) for n, e in derivation.outputs.items()}
    # parameters by name: the derivation may carry assumptions (positive=True)
    by_name = {str(s): s for e in [*rhs, energy, *outputs.values()] if e is not None
               for s in e.free_symbols}
    params = tuple(by_name.get(n, sp.Symbol(n)) for n in param_names)
    return NumericForm(tuple(fo.states), params, rhs, energy, outputs)


@dataclass(frozen=True)
class BoundCheck:
    """One check of a bound model: what it is (``info``: kind, name, side, direction), the
    declaration behind it and its margin ``margin(t, y) -> float`` on the bound parameters."""

    info: object
    declaration: object
    margin: Callable


class Bound:
    """A model's compiled numerics on one validated parameter set (:meth:`Model.bind`).

    ``rhs(t, y)``, ``jac(t, y)`` for one state; ``energy(y)``, ``outputs(t, y)`` and
    ``output(name, t, y)`` for one state or an array (n_states, n_times); ``checks`` every
    terminal check (:class:`BoundCheck`) in the one order of the numeric form, ``conditions``
    and ``switches`` the model's :class:`Condition` s and :class:`InputSwitch` es with their
    margins ``margin(t, y) -> float``; ``breakpoints`` the input jump times (s), sorted.
    """

    def __init__(self, model: Model, params: dict, numerics):
        self.model = model
        self.params = dict(params)
        self.p = np.array(list(params.values()), float)
        self._n = numerics
        p = self.p
        self.rhs = lambda t, y: numerics.rhs(t, y, p)
        self.jac = lambda t, y: numerics.jac(t, y, p)
        self.margins = lambda t, y: numerics.margins(t, y, p)
        margins = [numerics.margin(i) for i in range(len(numerics.checks))]
        self.checks = tuple(BoundCheck(info, model.declaration(info), (lambda t, y, f=f: f(t, y, p)))
                            for info, f in zip(numerics.checks, margins))
        self.conditions = tuple((c.declaration, c.margin) for c in self.checks
                                if c.info.kind == "condition")
        self.switches = tuple((c.declaration, c.margin) for c in self.checks
                              if c.info.kind == "switch")
        times = {float(x) for x in numerics.breakpoints(p)}
        self.breakpoints = tuple(sorted(x for x in times if math.isfinite(x)))

    @property
    def directions(self) -> np.ndarray:
        """Each check's direction (scipy's meaning), in order."""
        return np.array([c.info.direction for c in self.checks], float)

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
