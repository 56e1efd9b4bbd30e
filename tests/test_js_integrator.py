"""The browser's integrator (``eme121-dop853.js``, ``eme121-run.js``) against the Python compiled
path, under Node's own test runner (``node --test tests/js/``).

This test writes what the Node tests read (the generated tableau and model modules, and the
Python reference as JSON), runs them, and asserts they pass:

- the agreement of every model (:mod:`eme121.web.agreement`): its defaults and three seeded random
  sets, ``simulate(..., method="DOP853", engine="compiled", on_limit="stop")`` for 5 s (shorter
  where Python's run fails), 50 samples: the same status, the stop time to 1e-9 s, every state to
  1e-8 of the larger of its value and the state's largest magnitude over the run; nfev reported;
- the pieces of the port: the tableau read back bitwise, nextafter, the step factor's 8th root,
  scipy's brentq (root, iterations, calls), and the DOP853 loop itself on ODEs whose right-hand
  sides are the same arithmetic in both languages (van der Pol, Lorenz, a blow-up, a crossing, a
  spent budget), against the loop of :mod:`eme121.numerics.dop853` run as plain Python;
- the words: a value out of range, an unknown name, a start outside a limit or a condition give
  Python's ParameterError message; a spent budget names the time Python's SimulationError names.

It prints the largest relative difference per model and the speed of lab 1's default 10 s run in
Node against Python's compiled ``simulate``.
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
import requires

from eme121.errors import ParameterError, SimulationError

ROOT = Path(__file__).resolve().parents[1]

RTOL, ATOL = 1e-9, 1e-11  # Python's explicit defaults for DOP853
NODE_TESTS = ("tests/js/dop853.test.js", "tests/js/run.test.js")
#: an ill-conditioned run's states agree to this many times Python's own one-ulp sensitivity
SENSITIVITY_FACTOR = 10.0


# --- what the Node tests read ------------------------------------------------------------------

@pytest.fixture(scope="module")
def js_dir(tmp_path_factory):
    """The generated tableau and every model module (written once: ~35 s cold)."""
    from eme121.web import models, tableau

    folder = tmp_path_factory.mktemp("eme121-js")
    tableau.write(folder / tableau.FILE)
    models.write_all(folder / "models")
    return folder


def _plain(values: dict) -> dict:
    """A parameter set as JSON keeps it (a whole float stays a float)."""
    return {k: float(v) for k, v in values.items()}


def _sensitivity(model, values, t_end, py) -> float:
    """How far Python's own run moves when one input moves by one ulp: the largest relative state
    change (as the agreement measures it) over a one-ulp increase of each nonzero parameter and
    initial condition. Where it exceeds the agreement's tolerance the run is ill-conditioned: its
    states are fixed by the inputs only to that, so no other arithmetic (another libm, another
    CPU, the browser's Math.sin) can agree to 1e-8; the Node test then asks for agreement to ten
    times it (and says so)."""
    from eme121.web import agreement

    worst = 0.0
    for name, v in {**model.params, **model.initial, **values}.items():
        if v == 0:
            continue
        try:
            moved = agreement.python_run(model, {**values, name: float(np.nextafter(v, np.inf))},
                                         t_end)
        except (ParameterError, SimulationError):
            continue
        if moved.status != py.status:
            return 1e300  # (JSON has no inf) the status itself turns on the last bit
        y = moved.at(np.minimum(py.t, moved.t_end))
        for i in range(len(model.states)):
            scale = max(float(np.max(np.abs(py.y[i]))), 1e-300)
            worst = max(worst, float(np.max(np.abs(y[i] - py.y[i]))) / scale)
    return worst


def _run_entry(model, label, values, t_end, py) -> dict:
    outputs = py.outputs()
    energy = py.energy()
    return {"label": label, "values": _plain(values), "tEnd": t_end, "nSamples": len(py.t),
            "sensitivity": _sensitivity(model, values, t_end, py),
            "status": py.status, "tStop": float(py.t_end), "nfev": int(py.nfev),
            "message": py.message, "t": py.t.tolist(),
            "states": {s: py[s].tolist() for s in model.states},
            "outputs": {n: np.asarray(v, float).tolist() for n, v in outputs.items()},
            "energy": None if energy is None else np.asarray(energy, float).tolist()}


def _model_runs(model):
    """(entries for the JSON, the Python results) of the agreement runs of ``model``."""
    from eme121.web import agreement

    entries, results = [], []
    for k, values in enumerate(agreement.parameter_sets(model)):
        t_end = agreement.T_END
        for _ in range(6):  # shorter where Python's run fails (the defaults are not pre-checked)
            try:
                py = agreement.python_run(model, values, t_end)
                break
            except SimulationError:
                t_end /= 2
        else:
            continue
        label = "defaults" if k == 0 else f"random {k}"
        entries.append(_run_entry(model, label, values, t_end, py))
        results.append(py)
    return entries, results


# the ODEs of the loop's own test: the same arithmetic as tests/js/dop853.test.js's
def _vdp(t, y, p, out):
    out[0] = y[1]
    out[1] = p[0] * (1 - y[0] * y[0]) * y[1] - y[0]


def _vdp_margins(t, y, p, out):
    if out.size:  # the loop asks for the margins of no check too
        out[0] = y[0] - p[1]
        out[1] = y[1]


def _lorenz(t, y, p, out):
    out[0] = p[0] * (y[1] - y[0])
    out[1] = y[0] * (p[1] - y[2]) - y[1]
    out[2] = y[0] * y[1] - p[2] * y[2]


def _blowup(t, y, p, out):
    out[0] = y[0] * y[0]


def _none(t, y, p, out):
    pass


ODES = {"vdp": (_vdp, _vdp_margins), "lorenz": (_lorenz, _none), "blowup": (_blowup, _none)}

# name, ode, params, y0, t1, max_evals, directions
ODE_CASES = [
    ("van der Pol, 10 s", "vdp", [1.5, -10.0], [2.0, 0.0], 10.0, 3_000_000, []),
    ("van der Pol, stiffer, 3 s", "vdp", [8.0, -10.0], [2.0, 0.0], 3.0, 3_000_000, []),
    ("van der Pol, 60 s", "vdp", [1.5, -10.0], [2.0, 0.0], 60.0, 3_000_000, []),
    ("Lorenz, 2 s", "lorenz", [10.0, 28.0, 8.0 / 3.0], [1.0, 1.0, 1.0], 2.0, 3_000_000, []),
    ("blow-up y' = y^2 through t = 1", "blowup", [], [1.0], 2.0, 3_000_000, []),
    ("van der Pol, y0 falls through 0.3", "vdp", [1.5, 0.3], [2.0, 0.0], 10.0, 3_000_000, [-1.0, 1.0]),
    ("van der Pol, either crossing of y1", "vdp", [1.5, -10.0], [2.0, 0.5], 10.0, 3_000_000, [0.0, 0.0]),
    ("van der Pol, budget spent", "vdp", [1.5, -10.0], [2.0, 0.0], 10.0, 500, []),
]


def _pure_loop(rhs, margins):
    """The loop of eme121.numerics.dop853 (the numba template) as plain Python on ``rhs``."""
    from eme121.numerics import dop853

    namespace = {"__name__": "eme121_dop853_pure"}
    exec(compile(Path(dop853.__file__).read_text(encoding="utf-8"), "dop853_pure", "exec"), namespace)
    namespace["rhs"], namespace["margins"] = rhs, margins
    return namespace


def _ode_entry(name, ode, params, y0, t1, max_evals, directions) -> dict:
    from scipy.optimize import brentq

    from eme121.numerics import compiled

    rhs, margins = ODES[ode]
    loop = _pure_loop(rhs, margins)
    p = np.array(params, float)
    dirs = np.array(directions, float)
    status, ts, ys, fs, nfev, fired = loop["integrate"](
        0.0, t1, np.array(y0, float), p, RTOL, ATOL, max_evals, dirs, np.ones(dirs.size, np.bool_),
        *compiled.coefficients())
    times = np.linspace(ts[0], ts[-1], 23)
    dense = np.empty((ys.shape[1], times.size))
    loop["dense_at"](ts, ys, fs, times, dense)
    entry = {"name": name, "ode": ode, "params": params, "y0": y0, "t0": 0.0, "t1": t1,
             "rtol": RTOL, "atol": ATOL, "maxEvals": max_evals, "directions": directions,
             "status": int(status), "nfev": int(nfev), "ts": ts.tolist(), "ys": ys.ravel().tolist(),
             "fired": [int(x) for x in fired], "denseT": times.tolist(), "denseY": dense.T.ravel().tolist()}
    if status == loop["CROSSED"]:  # located as pieces.compiled_piece locates it
        def at(t):
            out = np.empty((ys.shape[1], 1))
            loop["dense_at"](ts, ys, fs, np.array([t]), out)
            return out[:, 0]

        def g_of(j):
            def g(t):
                out = np.empty(dirs.size)
                margins(t, at(t), p, out)
                return float(out[j])
            return g

        ta, tb = float(ts[-2]), float(ts[-1])
        roots = []
        for j in np.flatnonzero(fired):
            g = g_of(j)
            roots.append([int(j), tb if g(ta) * g(tb) > 0 else brentq(
                g, ta, tb, xtol=1e-14, rtol=4 * np.finfo(float).eps)])
        entry["roots"] = roots
    return entry


def _brentq_cases() -> list:
    """scipy's brentq on cubics (Horner form, the same arithmetic in JavaScript)."""
    from scipy.optimize import brentq

    rng = np.random.default_rng(121)
    cases = []
    fixed = [([1.0, 0.0, -2.0, -5.0], 2.0, 3.0), ([1.0, 0.0, -1.0, 0.0], 0.5, 2.0),
             ([1.0, -1e-3, 0.0, 0.0], -1.0, 1.0), ([1.0, 0.0, 0.0, -1e-9], 0.0, 1.0)]
    for _ in range(60):
        r = rng.uniform(-2, 2, 3)
        coef = [1.0, float(-r.sum()), float(r[0] * r[1] + r[0] * r[2] + r[1] * r[2]),
                float(-r.prod())]
        a = float(rng.uniform(-3, 0))
        b = float(rng.uniform(0, 3))
        fixed.append((coef, a, b))

    def horner(coef):
        def f(x):
            acc = 0.0
            for c in coef:
                acc = acc * x + c
            return acc
        return f

    for coef, a, b in fixed:
        f = horner(coef)
        if f(a) * f(b) > 0:
            continue
        for xtol, rtol, maxiter in ((1e-14, 4 * np.finfo(float).eps, 100), (1e-6, 1e-10, 100),
                                    (2e-12, 8.881784197001252e-16, 5)):
            root, info = brentq(f, a, b, xtol=xtol, rtol=rtol, maxiter=maxiter, full_output=True,
                                disp=False)
            cases.append({"coef": coef, "a": a, "b": b, "xtol": xtol, "rtol": rtol,
                          "maxiter": maxiter, "root": float(root), "iterations": info.iterations,
                          "funcalls": info.function_calls, "converged": bool(info.converged)})
    return cases


def _error_cases() -> list:
    """Python's ParameterError words for invalid values, which the JavaScript repeats."""
    from eme121.model import registry
    from eme121.simulation.driver import simulate

    asked = [("lab1", {"m": -1}), ("lab1", {"f": 20000}), ("lab1", {"theta0": 4.5}),
             ("lab1", {"g": -9.8}), ("lab1", {"foo": 1}), ("lab1", {"r0": 0.0005}),
             ("hw_p1", {"x0": -0.9}), ("hw_p1", {"theta_dot0": 10.0}), ("lab2", {"y0": 10.0}),
             ("lab3", {"zeta": -0.5}),
             # the parameter rules, one per model that has them (each in range on its own)
             ("lab3", {"L": 0.05}), ("lab3_rigid", {"L": 0.05}), ("hw_7_2e", {"I_3": 0.5}),
             ("hw_p5", {"a": 0.05}), ("hw_p3", {"k_p": 0.01}), ("lab2", {"a": 0.9}),
             ("hw_p2", {"a": 0.7}), ("lab5_slip", {"alpha_max": 1.5707963267948966})]
    cases = []
    for model_id, values in asked:
        model = registry.get(model_id)
        try:
            params, initial = model.split(values)
            simulate(model, 1.0, params=params, initial=initial, method="DOP853",
                     engine="compiled", on_limit="stop", n_points=2)
        except ParameterError as e:
            cases.append({"model": model_id, "values": values, "tEnd": 1.0, "message": str(e)})
        else:
            raise AssertionError(f"{model_id} {values}: Python ran it, the case is not invalid")
    return cases


def _failure_cases() -> list:
    """Runs Python stops with a SimulationError: the JavaScript fails at the same time."""
    from eme121.model import registry
    from eme121.simulation.driver import simulate

    cases = []
    for model_id, budget in (("lab1", 1000), ("midterm_p2", 1000), ("lab5_noslip", 1500)):
        model = registry.get(model_id)
        try:
            simulate(model, 5.0, method="DOP853", engine="compiled", on_limit="stop",
                     max_evaluations=budget)
        except SimulationError as e:
            message = str(e)
            cases.append({"model": model_id, "values": {}, "tEnd": 5.0, "maxEvaluations": budget,
                          "message": message, "prefix": message.split(" with method")[0]})
    return cases


def _root8_cases() -> dict:
    """x^(1/8) and x^(-1/8) correctly rounded (mpmath at 300 bits), and whether the root lies
    within 0.004 ulp of a midpoint between two doubles (there the engine's Math.pow decides)."""
    import mpmath

    rng = np.random.default_rng(8)
    xs = np.concatenate([10.0 ** rng.uniform(-300, 300, 300), rng.uniform(0, 2, 300),
                         [5e-324, 1e-310, 1.0, 2.0, 256.0, 1e308, 0.5, 3.0]])
    out = {"x": xs.tolist(), "pos": [], "neg": [], "nearPos": [], "nearNeg": []}
    with mpmath.workprec(300):
        for x in xs:
            z = mpmath.mpf(float(x)) ** (mpmath.mpf(1) / 8)
            for root, key in ((z, "pos"), (1 / z, "neg")):
                nearest = float(root)
                off = float(abs(abs((root - mpmath.mpf(nearest)) / math.ulp(nearest)) - 0.5))
                out[key].append(nearest)
                out["near" + key.capitalize()].append(off < 0.004)
    return out


def _python_speed(model_id="lab1", t_end=10.0, repeats=5) -> float:
    """The best wall time (ms) of Python's compiled simulate of ``model_id``'s default run."""
    from eme121.model import registry
    from eme121.simulation.driver import simulate

    model = registry.get(model_id)
    simulate(model, t_end, method="DOP853", engine="compiled")  # compiled and cached first
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        simulate(model, t_end, method="DOP853", engine="compiled")
        best = min(best, (time.perf_counter() - start) * 1e3)
    return best


@pytest.fixture(scope="module")
def reference(js_dir):
    """The Python reference (JSON beside the modules) and the Python results of the runs."""
    from eme121.model import registry
    from eme121.web import tableau

    runs, results = {}, {}
    for model_id in registry.ids():
        runs[model_id], results[model_id] = _model_runs(registry.get(model_id))
    data = {
        "tableau": {name: a.ravel().tolist() for name, a in tableau.arrays().items()},
        "nextafter": (lambda x: {"x": x.tolist(), "next": np.nextafter(x, np.inf).tolist()})(
            np.array([0.0, 5e-324, 1e-310, 2.2250738585072014e-308, 1e-300, 0.1, 0.5, 1.0, 1.5,
                      2.0, 3.0, 1e10, 1e300, -1.0, -5e-324, 4503599627370496.0])),
        "root8": _root8_cases(),
        "brentq": _brentq_cases(),
        "odes": [_ode_entry(*case) for case in ODE_CASES],
        "runs": runs,
        "errors": _error_cases(),
        "failures": _failure_cases(),
    }
    path = js_dir / "reference.json"
    path.write_text(json.dumps(data, allow_nan=False), encoding="utf-8")
    return path, results


def test_node_agreement(js_dir, reference):
    from eme121.model import registry
    from eme121.web import agreement

    path, results = reference
    report = js_dir / "report.json"
    env = {**os.environ, "EME121_MODELS": str(js_dir / "models"),
           "EME121_TABLEAU": str(js_dir / "eme121-dop853-tableau.js"),
           "EME121_REFERENCE": str(path), "EME121_REPORT": str(report)}
    # this test's two files (tests/js/ holds others, which need their own pytest's files)
    done = subprocess.run([requires.node(), "--test", *NODE_TESTS], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, (f"node --test {' '.join(NODE_TESTS)} failed:\n"
                                  f"{done.stdout[-20000:]}\n{done.stderr[-5000:]}")
    figures = json.loads(report.read_text(encoding="utf-8"))

    # the same comparison make check-site makes (Python evaluated at the browser's times)
    print(f"\n{'model':16} {'runs':>4} {'largest rel. diff':>17} {'status':>6} {'t_stop diff':>11} "
          f"{'nfev equal':>10}  {'ill-conditioned runs (Python 1-ulp sensitivity)'}")
    failures = []
    for model_id, rows in figures["models"].items():
        model = registry.get(model_id)
        rel, t_diff, same_status, same_nfev, ill = 0.0, 0.0, 0, 0, []
        for row, py in zip(rows, results[model_id]):
            checked = agreement.compare(model, py, row["js"])
            rel, t_diff = max(rel, checked["rel"]), max(t_diff, checked["t_stop_diff"])
            same_status += checked["status_py"] == checked["status_js"]
            same_nfev += checked["nfev_py"] == checked["nfev_js"]
            tol = max(agreement.REL_TOL, SENSITIVITY_FACTOR * row["sensitivity"])
            if tol > agreement.REL_TOL:
                ill.append(f"{row['label']} {checked['rel']:.1e} ({row['sensitivity']:.1e})")
            ok = (checked["status_py"] == checked["status_js"]
                  and checked["t_stop_diff"] <= agreement.T_STOP_TOL and checked["rel"] <= tol)
            if not ok:
                failures.append((model_id, row["label"], checked))
        print(f"{model_id:16} {len(rows):>4} {rel:>17.2e} {same_status:>3}/{len(rows):<2} "
              f"{t_diff:>11.1e} {same_nfev:>7}/{len(rows):<2}  {'; '.join(ill)}")
    assert not failures, failures

    speed = figures.get("speed")
    if speed:
        python_ms = _python_speed()
        print(f"lab1 default 10 s run: Node {speed['ms']:.2f} ms (first call {speed['firstMs']:.1f} "
              f"ms), Python compiled {python_ms:.2f} ms: Node/Python = {speed['ms'] / python_ms:.2f}")
