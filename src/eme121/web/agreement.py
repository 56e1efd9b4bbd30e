"""The browser's runs against the Python compiled path: the parameter sets both run, the Python
reference, and the comparison (what ``tests/test_js_integrator.py`` asserts under Node and
``make check-site`` in headless Chromium).

For every model: its defaults and :data:`N_RANDOM` random sets (seeded by the model's id, so
every run of the check draws the same): a parameter or initial condition whose quantity is in the
model's sample ranges is drawn from that range, every other one is its default times a factor in
[0.8, 1.25]; a set that Python cannot run (a ParameterError, a failed run) is drawn again. The
reference is ``simulate(..., method="DOP853", engine="compiled", on_limit="stop")`` at the
default tolerances (rtol 1e-9, atol 1e-11): the same method, tableau and step control as the
JavaScript. Agreement: the same status, the stop time to :data:`T_STOP_TOL` s, and every state at
every sample to :data:`REL_TOL` of the larger of its value and the state's largest magnitude over
the run.
"""
from __future__ import annotations

import hashlib
import math

import numpy as np

from ..errors import ParameterError, SimulationError

N_RANDOM = 3
N_TIMES = 50
REL_TOL = 1e-8
T_STOP_TOL = 1e-9
#: the run length of the agreement runs (s): long enough to pass the models' switches and
#: breakpoints at their defaults
T_END = 5.0


def _rng(model_id: str):
    seed = int.from_bytes(hashlib.sha256(model_id.encode()).digest()[:4], "little")
    return np.random.default_rng(seed)


def _draw(model, rng) -> dict:
    values = {}
    for name, info in [*model.param_info.items(), *model.initial_info.items()]:
        key = name if name in model.sample_ranges else None
        if key is None and name in model.initial_info and name.endswith("0"):
            key = name[:-1] if name[:-1] in model.sample_ranges else None  # theta0 -> theta
        if key is not None:
            lo, hi = model.sample_ranges[key]
            x = float(rng.uniform(lo, hi))
        else:
            x = info.default * float(rng.uniform(0.8, 1.25))
        lo = info.low if math.isfinite(info.low) else -math.inf
        hi = info.high if math.isfinite(info.high) else math.inf
        values[name] = float(min(max(x, lo), hi))
    return values


def python_run(model, values: dict, t_end: float = T_END, n_points: int = N_TIMES):
    """The reference run of ``values`` (parameters and initial conditions, SI)."""
    from ..simulation.driver import simulate

    params, initial = model.split(values)
    return simulate(model, t_end, params=params, initial=initial, method="DOP853",
                    engine="compiled", on_limit="stop", n_points=n_points)


def reference_runs(model, n_random: int = N_RANDOM, t_end: float = T_END) -> list[tuple]:
    """(values, Python's run) for the defaults ({}) and ``n_random`` random sets that Python
    runs (see the module docstring): each set is run once, the run kept as the reference."""
    rng = _rng(model.id)
    out = [({}, python_run(model, {}, t_end))]
    tries = 0
    while len(out) < 1 + n_random:
        tries += 1
        if tries > 50 * (1 + n_random):
            raise RuntimeError(f"{model.id}: no runnable random parameter set in {tries} draws")
        values = _draw(model, rng)
        try:
            out.append((values, python_run(model, values, t_end)))
        except (ParameterError, SimulationError):
            continue
    return out


def parameter_sets(model, n_random: int = N_RANDOM, t_end: float = T_END) -> list[dict]:
    """The values of :func:`reference_runs`."""
    return [values for values, _ in reference_runs(model, n_random, t_end)]


def compare(model, py, js: dict) -> dict:
    """How a browser run ``js`` (the page API's result, arrays as lists) agrees with the Python
    run ``py`` (a Result): ``status`` (both), ``t_stop`` difference, ``rel`` (the largest
    relative state difference at the browser's sample times) and ``ok``."""
    t_js = np.asarray(js["t"], float)
    t_stop_py = float(py.t_end)
    out = {"status_py": py.status, "status_js": js["status"], "nfev_py": py.nfev,
           "nfev_js": js.get("nfev"), "t_stop_diff": abs(float(js.get("tStop", np.nan)) - t_stop_py)}
    if js["status"] in ("error", "failed") or t_js.size == 0:
        return {**out, "rel": math.inf, "ok": False}
    ref = py.at(np.minimum(t_js, t_stop_py))
    rel = 0.0
    for i, name in enumerate(model.states):
        a, b = np.asarray(js["states"][name], float), ref[i]
        scale = max(float(np.max(np.abs(b))), 1e-300)
        rel = max(rel, float(np.max(np.abs(a - b) / np.maximum(np.abs(b), scale))))
    ok = (out["status_py"] == out["status_js"] and out["t_stop_diff"] <= T_STOP_TOL
          and rel <= REL_TOL)
    return {**out, "rel": rel, "ok": bool(ok)}
