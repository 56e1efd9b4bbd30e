"""The live explorer's own numerics under Node's test runner: the stability map's eigenvalues
(``eme121-live.js``: balancing, Hessenberg form, shifted QR) against numpy's for lab 5's
Jacobian and three hard cases (``tests/js/eigen.test.js``); and that Jacobian is the one the
Python model gives (the map colours lab 5's growth rate)."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import requires

from eme121.model import registry

EIGEN = Path(__file__).with_name("js") / "eigen.test.js"


def test_the_maps_eigenvalues_equal_numpys_under_node():
    node = requires.node()
    run = subprocess.run([node, "--test", str(EIGEN)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-2000:]
    assert "# pass 4" in run.stdout and "# fail 0" in run.stdout


def test_the_lab5_case_is_the_models_jacobian_at_rest():
    text = EIGEN.read_text()
    matrix = re.search(r"lab5_slip: \{\s*matrix: \[([^\]]*)\]", text).group(1)
    numbers = np.array([float(x) for x in matrix.split(",")])
    model = registry.get("lab5_slip")
    jac = model.bind().jac(0.0, np.zeros(len(model.states)))
    assert np.allclose(numbers.reshape(jac.shape), jac, rtol=1e-12, atol=0)
