"""One entry point over ``scipy.integrate.solve_ivp``.

:func:`simulate` validates the request, picks a stiff method when the linearized system at the
start has widely separated time scales, integrates with dense output, and applies everything the
model declares (:mod:`eme121.model`) for every caller: it restarts at the input breakpoints
(a torque switched off at t_off), stops where a state leaves its range or a condition stops
holding (N >= 0, |F_f| <= mu N), and switches inputs at the model's switches. A caller may add
its own events and switches. It returns a :class:`Result` with named access to states,
outputs and energy.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .errors import ConditionError, ParameterError, SimulationError, StateLimitError
from .model import Model

METHODS = ("auto", "RK45", "DOP853", "Radau", "BDF", "LSODA", "RK23")
ENGINES = ("auto", "compiled", "scipy")
IMPLICIT = ("Radau", "BDF", "LSODA")


@dataclass(frozen=True)
class Event:
    """A zero of ``function(t, y, params) -> float``; ``terminal`` stops the run there."""

    name: str
    function: Callable
    direction: float = 0.0
    terminal: bool = True


@dataclass(frozen=True)
class Switch:
    """An input that switches at an event: the run stops at the event's first zero and restarts
    from that state with ``update(params) -> params`` (e.g. the torque cut at 5000 rpm)."""

    event: Event
    update: Callable


@dataclass
class Segment:
    t0: float
    t1: float
    solution: object  # OdeSolution
    params: dict


@dataclass
class Result:
    """A simulation's samples and its dense solution.

    ``result["theta"]`` is a state, an output ("tension") or "energy", sampled at ``result.t``;
    ``result.at(times)`` evaluates the states anywhere in the run.
    """

    model: Model
    t: np.ndarray
    y: np.ndarray  # (n_states, n_times)
    segments: list
    method: str
    status: str  # "completed", "event:<name>", "limit:<state>", "condition:<name>"
    message: str
    engine: str = "scipy"  # "compiled" (numba DOP853) or "scipy" (solve_ivp)
    events: dict = field(default_factory=dict)  # name -> array of times
    nfev: int = 0
    njev: int = 0

    @property
    def params(self) -> dict:
        """Parameters in force at the end of the run."""
        return self.segments[-1].params

    @property
    def t_end(self) -> float:
        return self.segments[-1].t1

    def at(self, times) -> np.ndarray:
        times = np.atleast_1d(np.asarray(times, float))
        out = np.empty((len(self.model.states), times.size))
        # each time belongs to the first segment that ends at or after it
        ends = np.array([seg.t1 for seg in self.segments])
        which = np.minimum(np.searchsorted(ends, times, side="left"), len(self.segments) - 1)
        for k in np.unique(which):
            mask = which == k
            out[:, mask] = self.segments[k].solution(times[mask])
        return out

    def segment_at(self, ti) -> Segment:
        """The segment of the run that holds time ``ti`` (its parameters were in force then)."""
        for seg in self.segments:
            if ti <= seg.t1:
                return seg
        return self.segments[-1]

    def energy(self):
        """Total energy at the samples, or None where the model defines none."""
        if not self.model.bind(self.segments[0].params).has_energy:
            return None
        return self._by_segment(lambda seg, idx: self.model.bind(seg.params).energy(self.y[:, idx]))

    def outputs(self) -> dict:
        return {n: self.output(n) for n in self.model.output_names}

    def output(self, name):
        """One derived output at the samples."""
        return self._by_segment(lambda seg, idx: self.model.bind(seg.params).output(
            name, self.t[idx], self.y[:, idx]))

    def _by_segment(self, fn):
        out = np.empty(self.t.size)
        lo = 0
        for k, seg in enumerate(self.segments):
            last = k == len(self.segments) - 1
            hi = self.t.size if last else int(np.searchsorted(self.t, seg.t1, side="right"))
            idx = slice(lo, hi)
            if hi > lo:
                out[idx] = fn(seg, idx)
            lo = hi
        return out

    def __getitem__(self, name):
        if name == "t":
            return self.t
        if name in self.model.states:
            return self.y[self.model.states.index(name)]
        if name == "energy":
            return self.energy()
        if name in self.model.output_names:
            return self.output(name)
        raise KeyError(
            f"{name!r} is not a state, output or 'energy' of {self.model.id}; states: "
            f"{', '.join(self.model.states)}; outputs: {', '.join(self.model.derivation.outputs)}"
        )


def choose_method(model: Model, y0, p: dict, t_end) -> str:
    """LSODA when the start is stiff: eigenvalues of the linearization spread over more than
    two decades and the fast motion spans over ~300 of its periods (an explicit method would
    have to follow every one); else DOP853.

    LSODA rather than Radau: on lab1 at 1000 Hz scipy's Radau needed 1.3M evaluations (45 s),
    LSODA 0.17M (4 s) for the same angle accuracy."""
    lam = np.abs(np.linalg.eigvals(model.bind(p).jac(0.0, y0)))
    fast = float(lam.max(initial=0.0))
    nonzero = lam[lam > 1e-9 * max(fast, 1e-300)]
    slow = float(nonzero.min()) if nonzero.size else fast
    if fast * t_end > 2e3 and fast > 100.0 * slow:
        return "LSODA"
    return "DOP853"


def simulate(
    model: Model,
    t_end: float,
    *,
    params: dict | None = None,
    initial: dict | None = None,
    y0=None,
    method: str = "auto",
    rtol: float | None = None,
    atol: float | None = None,
    n_points: int = 2001,
    t_eval=None,
    events=(),
    switches=(),
    on_limit: str = "raise",
    max_evaluations: int = 3_000_000,
    engine: str = "auto",
) -> Result:
    """Integrate ``model`` from t = 0 to ``t_end`` seconds.

    ``params`` override the model's defaults; ``initial`` overrides its initial conditions
    (``{"theta0": 0.5}``), or ``y0`` gives the whole state. The model's own declarations
    (state limits, conditions, breakpoints, switches) always apply; ``events`` and
    ``switches`` add the caller's own. ``on_limit`` says what happens where a state leaves its
    range or a condition stops holding: "raise" (a :class:`StateLimitError` or
    :class:`ConditionError` naming it, the time and the value) or "stop" (the result ends
    there, its ``status`` and ``message`` say why).

    ``engine``: "compiled" integrates with the numba-compiled DOP853 of :mod:`eme121.compiled`
    (the same method as scipy's, step for step), "scipy" with ``solve_ivp`` (the reference),
    "auto" (the default) compiled wherever it applies: method DOP853 (the non-stiff case) and no
    caller-supplied Python events or switches (the model's own declarations are compiled).

    Tolerances default to rtol=1e-9, atol=1e-11 for explicit methods. For a stiff start
    (method="auto" choosing LSODA) they default to rtol=1e-8, atol=1e-7: tight enough for the
    slow motion, loose enough that the solver need not follow a sub-micron fast oscillation
    (resolving it costs DOP853 ~20x more time; measured on lab1 at f = 1000 Hz).
    """
    t_end = _check_positive_finite("t_end", t_end, "s")
    if method not in METHODS:
        raise ParameterError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    if on_limit not in ("raise", "stop"):
        raise ParameterError(f"on_limit must be 'raise' or 'stop', got {on_limit!r}")
    if not (isinstance(n_points, int) and n_points >= 2):
        raise ParameterError(f"n_points must be an integer >= 2, got {n_points!r}")
    current = model.validate(params)
    bound = model.bind(current)
    y_start = model.y0(initial) if y0 is None else model.check_state(np.array(y0, float))
    if not np.all(np.isfinite(y_start)):
        raise ParameterError(f"initial state must be finite, got {y_start}")
    _check_limits_at_start(model, y_start)
    _check_conditions_at_start(model, bound, y_start)
    chosen = choose_method(model, y_start, current, t_end) if method == "auto" else method
    stiff_defaults = method == "auto" and chosen in IMPLICIT
    rtol = (1e-8 if stiff_defaults else 1e-9) if rtol is None else rtol
    atol = (1e-7 if stiff_defaults else 1e-11) if atol is None else atol
    for name, tol in (("rtol", rtol), ("atol", atol)):
        if not (isinstance(tol, (int, float)) and 0 < tol < 1):
            raise ParameterError(f"{name} must be in (0, 1), got {tol!r}")

    pending = list(switches)
    pending_inputs = [w.name for w in model.switches]  # the model's own, each fires once
    segments = []
    event_times = {e.name: [] for e in events}
    event_times.update({s.event.name: [] for s in pending})
    event_times.update({name: [] for name in pending_inputs})
    t0, y_now = 0.0, y_start
    status, message = "completed", "reached t_end"
    counter = _Budget(max_evaluations)
    nfev = njev = 0
    use_compiled = _use_compiled(engine, chosen, events, switches)
    while True:
        bound = model.bind(current)
        # the next input jump ends this piece: the integrator restarts exactly there
        t_stop = next((tb for tb in bound.breakpoints if t0 < tb < t_end), t_end)
        if use_compiled:
            piece = _compiled_piece(model, bound, t0, t_stop, y_now, rtol, atol, counter,
                                    t_end, chosen, pending_inputs)
        else:
            piece = _scipy_piece(model, bound, current, t0, t_stop, y_now, chosen, rtol, atol,
                                 counter, t_end, events, pending, pending_inputs, event_times)
        nfev += piece.nfev
        njev += piece.njev
        segments.append(Segment(t0, piece.t_hit, piece.dense, dict(current)))
        kind, what = piece.fired
        t_hit, y_hit = piece.t_hit, piece.y_hit
        if kind is None:
            if t_stop >= t_end:
                break
            t0, y_now = t_stop, y_hit  # a breakpoint: go on with the same parameters
            continue
        if kind == "limit":
            i = model.states.index(what.state)
            text = (
                f"{model.id}: state {what.state} = {y_hit[i]:.6g} at t = {t_hit:.6g} s left its "
                f"valid range {_range_text(what)}: {what.why}. Choose parameters or initial "
                f"conditions that keep {what.state} in range, or simulate with on_limit='stop'."
            )
            if on_limit == "raise":
                raise StateLimitError(text, state=what.state, time=t_hit, value=float(y_hit[i]))
            status, message = f"limit:{what.state}", text
            break
        if kind == "condition":
            value = next(f for c, f in bound.conditions if c is what)(t_hit, y_hit)
            text = (
                f"{model.id}: condition '{what.name}' ({what.holds}) stops holding at "
                f"t = {t_hit:.6g} s (margin {value:.3g}): {what.why}. The model's equations do "
                f"not describe the motion after this."
            )
            if on_limit == "raise":
                raise ConditionError(text, condition=what.name, time=t_hit, value=value)
            status, message = f"condition:{what.name}", text
            break
        if kind in ("input", "switch"):
            if kind == "input":
                pending_inputs.remove(what.name)
                event_times[what.name].append(t_hit)
                current = model.validate({**current, **what.set})
            elif kind == "switch":
                pending.remove(what)
                current = model.validate(what.update(dict(current)))
            t0, y_now = t_hit, y_hit
            if t0 >= t_end:
                break
            continue
        status, message = f"event:{what.name}", f"stopped at event {what.name} at t = {t_hit:.6g} s"
        break
    t_final = segments[-1].t1
    if t_eval is None:
        t_samples = np.linspace(0.0, t_final, n_points)
    else:
        t_samples = np.asarray(t_eval, float)
        if t_samples.ndim != 1 or np.any(np.diff(t_samples) < 0) or t_samples.size == 0:
            raise ParameterError("t_eval must be a non-empty increasing 1-D array")
        t_samples = t_samples[(t_samples >= 0) & (t_samples <= t_final)]
    result = Result(model=model, t=t_samples, y=np.empty((len(y_start), 0)), segments=segments,
                    method=chosen, status=status, message=message,
                    engine="compiled" if use_compiled else "scipy",
                    events={k: np.array(v) for k, v in event_times.items()}, nfev=nfev, njev=njev)
    result.y = result.at(t_samples) if t_samples.size else np.empty((len(y_start), 0))
    return result


# --- helpers -----------------------------------------------------------------------------------

@dataclass
class _Piece:
    """One integration from t0 to where it stopped: at t_stop (fired = (None, None)), or at the
    first check that fired: ("limit", StateLimit), ("condition", Condition), ("input",
    InputSwitch), ("switch", Switch), ("event", Event)."""

    t_hit: float
    y_hit: np.ndarray
    dense: object
    fired: tuple
    nfev: int
    njev: int = 0


def _use_compiled(engine, chosen, events, switches) -> bool:
    if engine not in ENGINES:
        raise ParameterError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    if engine == "scipy":
        return False
    reasons = []
    if chosen != "DOP853":
        reasons.append(f"method {chosen} (the compiled path is DOP853)")
    if events or switches:
        reasons.append("the caller's own events or switches (Python functions)")
    from . import compiled

    if not compiled.available():
        reasons.append("no writable cache folder or no numba")
    if engine == "compiled" and reasons:
        raise ParameterError(f"engine='compiled' cannot run this: {'; '.join(reasons)}")
    return not reasons


def _scipy_piece(model, bound, current, t0, t_stop, y_now, chosen, rtol, atol, counter, t_end,
                 events, pending, pending_inputs, event_times):
    from scipy.integrate import solve_ivp  # here: the compiled path never needs scipy

    limit_events = _limit_events(model)
    condition_events = _condition_events(bound)
    input_events = [Event(w.name, lambda t, y, p, f=f: f(t, y), direction=1)
                    for w, f in bound.switches if w.name in pending_inputs]
    switch_events = [s.event for s in pending]
    all_events = [*limit_events, *condition_events, *events, *input_events, *switch_events]
    kwargs = {"jac": bound.jac} if chosen in IMPLICIT else {}
    try:
        sol = solve_ivp(_guarded_rhs(model, bound, counter), (t0, t_stop), y_now, method=chosen,
                        rtol=rtol, atol=atol, dense_output=True,
                        events=[_wrap_event(e, current) for e in all_events] or None, **kwargs)
    except _BudgetSpent as spent:
        raise _budget_error(model, counter.limit, spent.t, t_end, chosen) from None
    if sol.status == -1:
        raise SimulationError(f"{model.id}: the solver {chosen} failed: {sol.message}")
    for e, te in zip(all_events, sol.t_events or []):
        if e.name in event_times and e not in input_events:
            event_times[e.name].extend(float(x) for x in te)
    fired = (None, None)
    if sol.status == 1:
        first = next(e for e, te in zip(all_events, sol.t_events) if e.terminal and len(te))
        if first in limit_events:
            fired = ("limit", model.limits[limit_events.index(first) // 2])
        elif first in condition_events:
            fired = ("condition", bound.conditions[condition_events.index(first)][0])
        elif first in input_events:
            fired = ("input", next(w for w in model.switches if w.name == first.name))
        elif first in switch_events:
            fired = ("switch", pending[switch_events.index(first)])
        else:
            fired = ("event", first)
    return _Piece(float(sol.t[-1]), sol.y[:, -1], sol.sol, fired, sol.nfev,
                  getattr(sol, "njev", 0))


def _compiled_piece(model, bound, t0, t_stop, y_now, rtol, atol, counter, t_end, chosen,
                    pending_inputs):
    from . import compiled

    left = counter.limit - counter.used
    # the model's switches fire once: a used one is off for the rest of the run
    active = [bound.check_owner(j)[0] != "input" or bound.check_owner(j)[1].name in pending_inputs
              for j in range(len(bound.checks))]
    status, dense, nfev, fired = compiled.integrate(model, t0, t_stop, y_now, bound.p,
                                                    rtol=rtol, atol=atol, max_evals=left,
                                                    active=active)
    counter.used += nfev
    if status == -2:
        raise _budget_error(model, counter.limit, dense.t_max, t_end, chosen)
    if status == -3:
        y = dense.ys[-1]
        raise SimulationError(
            f"{model.id}: the rates are not finite near t = {dense.t_max:.6g} s (state "
            f"{dict(zip(model.states, np.round(y, 6)))}); check the parameters")
    if status == -1:
        raise SimulationError(f"{model.id}: the compiled DOP853 failed near t = "
                              f"{dense.t_max:.6g} s: the step size fell below the round-off "
                              f"limit (the problem may be stiff or singular there)")
    if status == 0:
        return _Piece(dense.t_max, dense.ys[-1].copy(), dense, (None, None), nfev)
    # a margin crossed zero over the last step: locate the earliest crossing exactly
    from scipy.optimize import brentq  # only here: a run no check stops never imports scipy

    checks = bound.checks
    ta, tb = float(dense.ts[-2]), float(dense.ts[-1])
    best_t, best = tb, None
    for j in np.flatnonzero(fired):
        g = checks[j][1]
        ga, gb = g(ta, dense(ta)), g(tb, dense(tb))
        tj = tb if ga * gb > 0 else brentq(lambda t, g=g: g(t, dense(t)), ta, tb, xtol=1e-14,
                                           rtol=4 * np.finfo(float).eps)
        if best is None or tj < best_t:
            best_t, best = tj, j
    dense.t_max = best_t
    kind, what = bound.check_owner(best)
    return _Piece(best_t, dense(best_t), dense, (kind, what), nfev)


def _budget_error(model, limit, t, t_end, chosen):
    return SimulationError(
        f"{model.id}: more than {limit} right-hand-side evaluations before t = {t:.6g} s of "
        f"t_end = {t_end:g} s with method {chosen}; the problem is probably stiff for this "
        f"method: try method='Radau', or a shorter t_end")


class _BudgetSpent(Exception):
    def __init__(self, t):
        self.t = t


class _Budget:
    def __init__(self, limit):
        self.limit = limit
        self.used = 0


def _guarded_rhs(model, bound, budget):
    rhs = bound.rhs
    states = model.states

    def fun(t, y):
        budget.used += 1
        if budget.used > budget.limit:
            raise _BudgetSpent(t)
        dy = rhs(t, y)
        if not math.isfinite(dy.sum()):  # a NaN or inf anywhere makes the sum non-finite; cheap
            bad = [states[i] for i in np.flatnonzero(~np.isfinite(dy))]
            raise SimulationError(
                f"{model.id}: the rates of {', '.join(bad)} are not finite at t = {t:.6g} s "
                f"(state {dict(zip(states, np.round(y, 6)))}); check the parameters"
            )
        return dy

    return fun


def _wrap_event(event: Event, params: dict):
    def fn(t, y):
        return event.function(t, y, params)

    fn.terminal = event.terminal
    fn.direction = event.direction
    return fn


def _limit_events(model):
    """Two events per limit (low, high); each is terminal and fires when leaving the range."""
    out = []
    for lim in model.limits:
        i = model.states.index(lim.state)
        lo, hi = lim.low + lim.guard, lim.high - lim.guard
        out.append(Event(f"{lim.state} below {lo:g}", lambda t, y, p, i=i, lo=lo: y[i] - lo, -1))
        out.append(Event(f"{lim.state} above {hi:g}", lambda t, y, p, i=i, hi=hi: hi - y[i], -1))
    return out


def _condition_events(bound):
    """One terminal event per declared condition: its margin falling through zero."""
    return [Event(f"condition {c.name}", lambda t, y, p, f=f: f(t, y), -1)
            for c, f in bound.conditions]


def _check_conditions_at_start(model, bound, y):
    for cond, margin in bound.conditions:
        value = margin(0.0, y)
        if not value >= 0:  # also catches NaN
            raise ParameterError(
                f"{model.id}: the initial state violates condition '{cond.name}' "
                f"({cond.holds}; margin {value:.3g}): {cond.why}"
            )


def _range_text(lim):
    if lim.high == math.inf:
        return f"{lim.state} > {lim.low:g}"
    if lim.low == -math.inf:
        return f"{lim.state} < {lim.high:g}"
    return f"{lim.low:g} < {lim.state} < {lim.high:g}"


def _check_limits_at_start(model, y):
    for lim in model.limits:
        v = y[model.states.index(lim.state)]
        if not (lim.low + lim.guard < v < lim.high - lim.guard):
            raise ParameterError(
                f"{model.id}: initial {lim.state} = {v:g} is outside the valid range "
                f"{_range_text(lim)} (guard {lim.guard:g}): {lim.why}"
            )


def _check_positive_finite(name, value, unit):
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number in (0, inf) {unit}, got {value!r}") from None
    if not (math.isfinite(x) and x > 0):
        raise ParameterError(f"{name} must be in (0, inf) {unit}, got {value!r}")
    return x
