"""The site's model modules (:mod:`eme121.web.models`, printed by the javascript backend of the
one printer) give, under Node, the values of the Python printed module: rhs, jac, outputs,
margins, breakpoints, energy and the drawing of every model at random times, states and
parameter sets (``tests/js/models.test.js``, run by Node's own test runner)."""
from __future__ import annotations

import json
import math
import subprocess

import numpy as np
import pytest
import requires

from eme121.model import registry
from eme121.web import models as web_models

N_CASES = 4


def _finite(values):
    return [None if not math.isfinite(float(v)) else float(v) for v in np.atleast_1d(values)]


def _cases(model, rng):
    n = model._numerics
    cases = []
    for _ in range(N_CASES):
        params = {k: v.default * rng.uniform(0.8, 1.25) if v.default else v.default
                  for k, v in model.param_info.items()}
        try:
            p = model.bind(params).p
        except Exception:  # noqa: BLE001 (a cross-parameter check refused the draw: the defaults)
            p = model.bind().p
        y = np.array([rng.uniform(*model.sample_ranges.get(s, (-1.0, 1.0))) for s in model.states])
        t = float(rng.uniform(0.0, 2.0))
        case = {"t": t, "y": y.tolist(), "p": p.tolist(),
                "rhs": _finite(n.rhs(t, y, p)), "jac": _finite(np.ravel(n.jac(t, y, p))),
                "outputs": [_finite(f(t, y, p))[0] for f in n.outputs.values()],
                "margins": _finite(n.margins(t, y, p)) if n.checks else [],
                "breakpoints": _finite(n.breakpoints(p)) if len(model.numeric_form.breakpoints) else []}
        if n.energy is not None:
            case["energy"] = _finite(n.energy(y, p))[0]
        if n.geometry is not None:
            case["geometry"] = _finite(n.geometry(t, y, p))
        case["rules"] = _finite(n.rule_margins(p)) if n.rules else []
        cases.append(case)
    return cases


@pytest.fixture(scope="module")
def modules(tmp_path_factory):
    folder = tmp_path_factory.mktemp("models")
    web_models.write_all(folder)
    return folder


def test_every_generated_model_function_equals_pythons_under_node(modules, tmp_path):
    rng = np.random.default_rng(18)
    points = {mid: _cases(registry.get(mid), rng) for mid in registry.ids()}
    (tmp_path / "points.json").write_text(json.dumps(points))
    run = subprocess.run([requires.node(), "--test", "tests/js/models.test.js"], capture_output=True, text=True,
                         env={"PATH": "/usr/bin:/bin:/usr/local/bin", "EME121_MODELS": str(modules),
                              "EME121_MODEL_POINTS": str(tmp_path / "points.json")}, timeout=300)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-2000:]
    assert f"# pass {len(points)}" in run.stdout  # one test per model, every one ran and passed


def test_a_module_holds_its_tables_and_names_its_argument_order(modules):
    text = (modules / "lab3.js").read_text()
    assert "// Arguments of every function: t (s); y = (theta, x, theta_dot, x_dot);" in text
    assert "window" not in text and "eval(" not in text
    table = web_models.table(registry.get("lab3"))
    assert table["switches"] == {"torque cut": {"tau0": 0.0}}
    assert [c["kind"] for c in table["checks"]][-1] == "switch"
    assert table["params"][0]["name"] == "M" and table["initial"][0]["state"] == "theta"
