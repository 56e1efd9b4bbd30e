"""hw_7_2e (document 3.3, textbook 7.2(e)): a torque-free body spinning about a principal axis,
its hand-worked physics.

What every model gets is checked in ``tests/test_contract.py`` (Newton-Euler and Lagrange agree,
the energy along a run, bad parameters against their ranges, the drawing),
``tests/test_errata.py`` (every errata entry quoted verbatim and confirmed) and
``tests/test_schematic.py``; this file keeps what only this system has: the third derivation in
body angles, Euler's equations and the quaternion kinematics by hand, |H| and H conserved, the
document's k two ways and for each axis, the frequency sqrt(k) and the intermediate axis's
tumble, the axisymmetric closed form, the document's linear solution, the equivalent box drawn,
the one erratum (k), and the triangle inequality of the moments of inertia."""
import math

import numpy as np
import pytest
import sympy as sp

from eme121 import simulate
from eme121.chapters.hw_7_2e import model as hw
from eme121.chapters.hw_7_2e.model import MODEL, k_by_jacobian, k_spin, spin_initial
from eme121.errors import ParameterError
from eme121.simulation import analysis
from eme121.symbolic.mechanics import is_zero, rate_along, time_symbol

OMEGA, KICK = 10.0, 0.1


@pytest.fixture(scope="module")
def d():
    return MODEL.derivation


@pytest.fixture(scope="module")
def runs():
    """Spin at OMEGA about each axis after a kick of 1 % of it, 6 s (~5 nutation periods)."""
    return {axis: simulate(MODEL, 6.0, initial=spin_initial(axis, OMEGA, KICK), n_points=6001,
                           rtol=1e-11, atol=1e-13)
            for axis in (1, 2, 3)}


def _inertia():
    p = MODEL.params
    return p["I_1"], p["I_2"], p["I_3"]


def test_three_derivations_agree(d):
    assert d.agreement.holds
    assert d.agreement.names == ("phi", "theta", "psi", "p", "q", "r")
    assert d.extra["angle_agreement"].holds and d.extra["rate_agreement"].holds
    # Lagrange's angle accelerations mapped to body-rate derivatives give Euler's equations
    assert d.extra["angles_to_rates_max"] < 1e-9
    assert MODEL.states == ("p", "q", "r", "e0", "e1", "e2", "e3")


def test_euler_equations_by_hand(d):
    s = d.symbols
    I1, I2, I3, p, q, r = (s[k] for k in ("I_1", "I_2", "I_3", "p", "q", "r"))
    want = [(I2 - I3) * q * r / I1, (I3 - I1) * r * p / I2, (I1 - I2) * p * q / I3]
    assert all(is_zero(a - b) for a, b in zip(d.first_order.rhs[:3], want))
    # numbers: omega = (1, 2, 3) rad/s with the defaults (0.05, 0.10, 0.13)
    dy = MODEL.rhs(0.0, [1.0, 2.0, 3.0, 1.0, 0.0, 0.0, 0.0])
    assert dy[:3] == pytest.approx([(0.10 - 0.13) * 6 / 0.05, (0.13 - 0.05) * 3 / 0.10,
                                    (0.05 - 0.10) * 2 / 0.13], rel=1e-12)
    # at rest in attitude, e' = 1/2 (0, omega) for e = (1, 0, 0, 0)
    assert dy[3:] == pytest.approx([0.0, 0.5, 1.0, 1.5], rel=1e-12)


def test_quaternion_kinematics_from_sympy(d):
    es = [sp.Symbol(f"e{i}") for i in range(4)]
    norm2 = sum(e**2 for e in es)
    sol = d.extra["kinematics_solution"]
    rates = d.first_order.rhs[3:]
    # the polynomial rates are sympy's solution on |e| = 1, and keep |e| constant for any e
    assert all(is_zero(sp.cancel(a * norm2 - b)) for a, b in zip(sol, rates))
    assert sp.expand(sum(e * r for e, r in zip(es, rates))) == 0
    # the drawing's DCM is sympy's N.dcm(B)
    f = sp.lambdify(es, d.extra["dcm"], "numpy")
    rng = np.random.default_rng(1)
    for _ in range(5):
        e = rng.normal(size=4)
        e /= np.linalg.norm(e)
        assert np.allclose(hw.dcm_body_to_inertial(e), np.array(f(*e), float), atol=1e-14)


def test_initial_spin_axis_is_vertical():
    for axis in (1, 2, 3):
        out = MODEL.outputs(0.0, MODEL.y0(spin_initial(axis)))
        assert float(out[f"axis{axis}_Z"]) == pytest.approx(1.0, abs=1e-15)
    with pytest.raises(ParameterError, match="axis"):
        spin_initial(4)


def test_energy_and_momentum_are_first_integrals_symbolically(d):
    fo = d.first_order
    assert MODEL.power is None
    assert is_zero(rate_along(d.energy, fo, time=time_symbol()))
    assert is_zero(rate_along(d.outputs["H"] ** 2, fo))
    for c in ("H_X", "H_Y", "H_Z"):  # H is constant in the inertial frame
        assert is_zero(sp.expand(rate_along(d.outputs[c], fo))), c


def test_k_two_ways_and_for_each_axis(d):
    s = d.symbols
    I1, I2, I3, Om = (s[k] for k in ("I_1", "I_2", "I_3", "Omega"))
    k = (I1 - I2) * (I1 - I3) * Om**2 / (I2 * I3)
    assert is_zero(d.extra["k_elimination"] - k) and is_zero(d.extra["k_jacobian"] - k)
    rates, plain = d.first_order.rhs[:3], d.first_order.states
    for axis in (1, 2, 3):
        assert is_zero(k_by_jacobian(rates, plain, Om, axis) - k_spin((I1, I2, I3), axis, Om))
    ks = [k_spin(_inertia(), ax, OMEGA) for ax in (1, 2, 3)]
    assert ks[0] > 0 and ks[1] < 0 and ks[2] > 0  # minor and major stable, intermediate not


def test_eigenvalues_of_the_full_model_at_the_spin():
    for axis in (1, 2, 3):
        lam = analysis.eigenvalues(MODEL, MODEL.y0(spin_initial(axis, OMEGA, 0.0)))
        k = k_spin(_inertia(), axis, OMEGA)
        if k > 0:
            assert np.min(np.abs(lam - 1j * math.sqrt(k))) < 1e-9 and np.max(lam.real) < 1e-9
        else:
            assert np.max(lam.real) == pytest.approx(math.sqrt(-k), rel=1e-9)


@pytest.mark.parametrize("axis", [1, 3])
def test_small_perturbation_frequency_is_sqrt_k(runs, axis):
    run = runs[axis]
    transverse = run[("p", "q", "r")[axis % 3]]  # the kicked rate
    period = analysis.oscillation_period(run.t, transverse, level=0.0)
    omega_sim = 2 * math.pi / period
    assert omega_sim == pytest.approx(math.sqrt(k_spin(_inertia(), axis, OMEGA)), rel=5e-3)
    # and much tighter in fact: the nonlinear correction is of order (kick/Omega)^2
    assert omega_sim == pytest.approx(math.sqrt(k_spin(_inertia(), axis, OMEGA)), rel=1e-4)


def test_intermediate_axis_tumbles_the_others_stay(runs):
    spin = {1: "p", 2: "q", 3: "r"}
    r2 = runs[2]
    assert r2[spin[2]].min() < -0.9 * OMEGA  # the spin rate reverses: the body turns over
    assert r2["axis2_Z"].min() < -0.9  # the spin axis points down at some instant
    for axis in (1, 3):
        run = runs[axis]
        assert run[spin[axis]].min() > 0.999 * OMEGA
        assert run[f"axis{axis}_Z"].min() > 0.99


def test_energy_momentum_and_quaternion_norm_conserved(runs):
    for run in runs.values():
        e = run.energy()
        h = run["H"]
        assert np.ptp(e) < 1e-9 * e[0] and np.ptp(h) < 1e-9 * h[0]
        for c in ("H_X", "H_Y", "H_Z"):
            assert np.ptp(run[c]) < 1e-9 * h[0]
        assert np.max(np.abs(run["e_norm"] - 1.0)) < 1e-9
    # at the default tolerances too (what the book and the command line use)
    run = simulate(MODEL, 6.0, initial=spin_initial(2, OMEGA, KICK))
    assert analysis.energy_drift(run) < 1e-8 and np.ptp(run["H"]) < 1e-8 * run["H"][0]


def test_axisymmetric_body_closed_form():
    # I_1 = I_2: r is constant and (p, q) turn at lam = (I_3 - I_1) r / I_1 (hand-worked)
    params = {"I_1": 0.10, "I_2": 0.10, "I_3": 0.13}
    run = simulate(MODEL, 3.0, params=params, initial=spin_initial(3, 10.0, 0.2), n_points=301)
    lam = (0.13 - 0.10) * 10.0 / 0.10
    assert np.allclose(run["r"], 10.0, atol=1e-12)
    assert np.allclose(run["p"], 0.2 * np.cos(lam * run.t), atol=1e-8)
    assert np.allclose(run["q"], 0.2 * np.sin(lam * run.t), atol=1e-8)


def test_linear_solution_against_the_nonlinear_run(runs):
    # the document's q(t), r(t) with the corrected k, for the spin about axis 1
    I1, I2, I3 = _inertia()
    run = runs[1]
    k = k_spin(_inertia(), 1, OMEGA)
    q = KICK * np.cos(math.sqrt(k) * run.t)
    r = -(I2 - I1) / (I3 * math.sqrt(k)) * OMEGA * KICK * np.sin(math.sqrt(k) * run.t)
    assert np.max(np.abs(run["q"] - q)) < 2e-3 * KICK
    assert np.max(np.abs(run["r"] - r)) < 2e-3 * KICK


def test_drawing_is_the_equivalent_box():
    shapes = {s.name: s for s in MODEL.geometry(0.0, MODEL.y0(spin_initial(3)))}
    assert np.allclose(hw.box_edges(MODEL.params), [0.3, 0.2, 0.1])
    face = shapes["face_plus1"].points
    assert np.allclose(face[:, 0], 0.15)  # axis 1 along N.x when axis 3 is vertical
    assert np.allclose(shapes["axis3"].points[-1] / np.linalg.norm(shapes["axis3"].points[-1]),
                       [0, 0, 1])
    # H is drawn along the angular momentum, at any attitude
    y = MODEL.y0({"p0": 1.0, "q0": -2.0, "r0": 0.5, "e00": 0.5, "e10": 0.5, "e20": 0.5, "e30": 0.5})
    h = {s.name: s for s in MODEL.geometry(0.0, y)}["H"].points[-1]
    out = MODEL.outputs(0.0, y)
    H = np.array([float(out[c]) for c in ("H_X", "H_Y", "H_Z")])
    assert np.allclose(np.cross(h, H), 0.0, atol=1e-14) and h @ H > 0


def _entries():
    from eme121.chapters.hw_7_2e import errata as E

    return E.ENTRIES


def test_the_errata_are_these():
    entries = _entries()
    assert len(entries) == 22
    assert {e.id for e in entries if e.status == "erratum"} == {"hw_7_2e-k"}


@pytest.mark.parametrize("params, name", [
    ({"I_1": 0.05, "I_2": 0.10, "I_3": 0.20}, "I_3"),
    ({"I_1": 0.30, "I_2": 0.10, "I_3": 0.13}, "I_1"),
    ({"I_1": 0.05, "I_2": 0.50, "I_3": 0.13}, "I_2"),
])
def test_triangle_inequality_rejected(params, name):
    with pytest.raises(ParameterError, match=rf"the parameters must satisfy {name} <= \(I_\d \+ I_\d\)"
                                             r"\*\(1 \+ 1e-12\) \(the triangle inequality"):
        MODEL.validate(params)
    with pytest.raises(ParameterError, match=name):
        simulate(MODEL, 1.0, params=params)


def test_flat_lamina_is_allowed_and_a_quaternion_component_above_one_is_not():
    MODEL.validate({"I_1": 0.05, "I_2": 0.08, "I_3": 0.13})  # I_3 = I_1 + I_2: a thin plate
    with pytest.raises(ParameterError, match="e00"):
        MODEL.y0({"e00": 2.0})


def test_angle_equations_give_eulers_equations_exactly(d):
    # Lagrange's accelerations in the three body angles, mapped to body-rate derivatives, minus
    # Euler's equations at the same state: an identity in the angles (the model checks it at
    # random states only, to keep the derivation fast)
    assert all(is_zero(b, ranges=hw.RANGES) for b in d.extra["angles_to_rates"])
