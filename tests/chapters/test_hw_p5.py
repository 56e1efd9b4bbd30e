"""Homework problem 5 (model hw_p5): the cart with a rolling cylinder, spring and damper, its
hand-worked physics.

What every model gets is checked in ``tests/test_contract.py`` (the derivations agree, the
work-energy balance, parameters against their ranges, each declared condition in its example run,
the drawing), ``tests/test_errata.py`` (every errata entry quoted verbatim and confirmed) and
``tests/test_schematic.py``; this file keeps what only this system has: the accelerations and
generalized forces by hand, the momentum balance and the damper's dissipation, the push's impulse
and the rocking's decay, the frequency and damping ratio, the relative equilibrium under a steady
push, the reactions against independent balances, the slip threshold and where the slip example
stops, the cylinder's inertia and the deck's length, which entries are errata, and the power
balance of the compiled functions at random parameters."""
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from eme121 import errata, models, simulate
from eme121.chapters.hw_p5.errata import ENTRIES
from eme121.chapters.hw_p5.model import (
    RANGES,
    damping_ratio,
    forcing_value,
    relative_frequency,
    slip_threshold,
)
from eme121.errors import ParameterError
from eme121.simulation import analysis
from eme121.symbolic.mechanics import is_zero, rate_along, time_symbol

MODEL = models.get("hw_p5")
D = MODEL.derivation
P = MODEL.params
S = D.symbols


def test_five_equations_three_reactions_and_the_states():
    assert len(D.newton.equations) == 5
    assert [str(r) for r in D.newton.reactions] == ["F_f", "N", "V"]
    assert MODEL.states == ("x", "theta", "x_dot", "theta_dot")
    assert D.extra["no_slip"] == 0  # the contact point moves with the deck


def test_accelerations_in_closed_form():
    # solved by hand from (M + m) x'' + m R th'' = F and m R x'' + I_o th'' = -R^2 (k th + b th')
    th, thd = sp.symbols("theta theta_dot")
    M, m, R, I_g, k, b, F = (S[n] for n in ("M", "m", "R", "I_g", "k", "b", "F"))
    I_o = I_g + m * R ** 2
    det = M * I_o + m * I_g
    spring_damper = k * th + b * thd
    xdd = (I_o * F + (I_o - I_g) * R * spring_damper) / det
    thdd = (-m * R * F - (M + m) * R ** 2 * spring_damper) / det
    assert is_zero(D.first_order.rhs[2] - xdd)
    assert is_zero(D.first_order.rhs[3] - thdd)


def test_generalized_forces_by_partial_velocities():
    q = D.extra["generalized_forces"]
    assert sp.simplify(q["x"] - S["F"]) == 0  # the damper does no work in a virtual dx
    assert sp.simplify(q["theta"] + S["b"] * S["R"] ** 2 * sp.Symbol("theta_dot")) == 0


def test_power_and_momentum_balances_hold_symbolically():
    fo = D.first_order
    rate = rate_along(D.energy, fo, time=time_symbol())
    assert is_zero(rate - D.outputs["power"], ranges=RANGES)
    # the spring, the damper and the friction are internal: only F changes the momentum
    assert is_zero(rate_along(D.outputs["p_x"], fo) - S["F"], ranges=RANGES)
    # the dissipation is the damper's b (R theta')^2 >= 0
    assert is_zero(D.outputs["power"] - (S["F"] * sp.Symbol("x_dot") - D.outputs["dissipation"]))


def test_power_and_momentum_balances_along_a_run():
    run = simulate(MODEL, 5.0)
    assert run.status == "completed"
    e = run["energy"]
    w = analysis.cumulative(run, "power")
    assert np.max(np.abs(e - e[0] - w)) < 1e-7 * np.max(np.abs(w))
    p = run["p_x"]
    j = analysis.cumulative(run, "F")
    assert np.max(np.abs(p - p[0] - j)) < 1e-7 * np.max(np.abs(p))
    # the impulse of the push F0 sin^2(pi t/t_f) is F0 t_f / 2: the final momentum
    assert p[-1] == pytest.approx(P["F0"] * P["t_f"] / 2, rel=1e-8)
    # after the push the damper takes energy out: E falls, by the dissipation's integral
    after = run.t > P["t_f"]
    assert np.all(np.diff(e[after]) <= 1e-12)
    # the momentum is constant then, so the energy of the translation p^2 / 2(M + m) stays;
    # the rest, the rocking of the cylinder, decays as exp(-2 zeta omega t)
    rocking = e - p ** 2 / (2 * (P["M"] + P["m"]))
    decay = math.exp(-2 * damping_ratio(P) * relative_frequency(P) * (run.t[-1] - P["t_f"]))
    assert rocking[-1] < 3 * decay * rocking[after][0]
    assert rocking[-1] > 0.2 * decay * rocking[after][0]
    assert np.max(e) > 1.0  # a real excitation, not a trivial run


def test_small_oscillation_frequency_and_damping():
    # x is cyclic: eigenvalues 0, 0 and the damped rocking of the cylinder on the free cart
    free = {"F0": 0.0}
    lam = analysis.eigenvalues(MODEL, np.zeros(4), free)
    p = MODEL.validate(free)
    w, z = relative_frequency(p), damping_ratio(p)
    assert np.sum(np.abs(lam) < 1e-9) == 2
    pair = lam[np.abs(lam) > 1e-9]
    assert np.allclose(sorted(pair.imag), [-w * math.sqrt(1 - z ** 2), w * math.sqrt(1 - z ** 2)],
                       rtol=1e-10)
    assert np.allclose(pair.real, -z * w, rtol=1e-10)
    # the numbers of the default parameters, by hand: omega^2 = k R^2 (M+m)/(M I_o + m I_g)
    assert w == pytest.approx(math.sqrt(200 * 0.01 * 7 / (5 * 0.03 + 2 * 0.01)), rel=1e-12)
    assert z == pytest.approx(2 * 0.01 / (2 * (0.17 / 7) * w), rel=1e-12)
    # undamped (b = 0): purely imaginary pair at omega
    lam0 = analysis.eigenvalues(MODEL, np.zeros(4), {"F0": 0.0, "b": 0.0})
    assert np.max(np.abs(lam0.real)) < 1e-9
    assert np.max(lam0.imag) == pytest.approx(w, rel=1e-10)


def test_relative_equilibrium_under_a_steady_push():
    # at the peak of the push (F = F0), with the cylinder held back by the spring at
    # R theta = -m a / k, a = F0/(M+m): everything accelerates together and F_f = 0
    t = P["t_f"] / 2
    a = P["F0"] / (P["M"] + P["m"])
    theta = -P["m"] * a / (P["k"] * P["R"])
    y = np.array([0.0, theta, 1.0, 0.0])
    rate = MODEL.rhs(t, y)
    assert rate[2] == pytest.approx(a, rel=1e-12)
    assert rate[3] == pytest.approx(0.0, abs=1e-12)
    out = MODEL.outputs(t, y)
    assert float(out["F_f"]) == pytest.approx(0.0, abs=1e-12)
    assert float(out["F_s"]) == pytest.approx(-P["m"] * a, rel=1e-12)  # pulls the cylinder along


def test_reactions_against_independent_balances():
    rng = np.random.default_rng(3)
    for _ in range(10):
        y = np.array([rng.uniform(-1, 1), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4)])
        t = rng.uniform(0, P["t_f"])
        rate = MODEL.rhs(t, y)
        out = {n: float(v) for n, v in MODEL.outputs(t, y).items()}
        F = float(forcing_value(t, P))
        xdd, thdd = rate[2], rate[3]
        # the cart alone, horizontally: F + F_f + k R theta + b R theta' = M x''
        f_cart = P["M"] * xdd - F - P["k"] * P["R"] * y[1] - P["b"] * P["R"] * y[3]
        # the cylinder's moments about its centre: F_f R = I_g theta''
        f_moment = P["I_g"] * thdd / P["R"]
        assert out["F_f"] == pytest.approx(f_cart, rel=1e-10, abs=1e-10)
        assert out["F_f"] == pytest.approx(f_moment, rel=1e-10, abs=1e-10)
        assert out["F"] == pytest.approx(F, rel=1e-12, abs=1e-12)
        assert out["N"] == pytest.approx(P["m"] * P["g"], rel=1e-12)
        assert out["V"] == pytest.approx((P["M"] + P["m"]) * P["g"], rel=1e-12)
        # the whole system: F = (M + m) x'' + m R theta'' (internal forces cancel)
        assert F == pytest.approx((P["M"] + P["m"]) * xdd + P["m"] * P["R"] * thdd, abs=1e-10)


def test_slip_threshold_from_rest():
    # at rest with the spring relaxed, |F_f| = m I_g |F| / (M I_o + m I_g): it reaches mu m g at
    # F = slip_threshold (50.0 N for the defaults); a solid cylinder: mu g (3 M + m)
    F_star = slip_threshold(P)
    assert F_star == pytest.approx(P["mu"] * P["g"] * (3 * P["M"] + P["m"]), rel=1e-12)
    t = P["t_f"] / 2
    out = MODEL.outputs(t, np.zeros(4), {"F0": F_star})
    assert abs(float(out["F_f"])) == pytest.approx(P["mu"] * P["m"] * P["g"], rel=1e-12)
    assert float(out["F_f"]) < 0  # the cylinder lags: the deck pulls it forward, it pulls back


def test_the_push():
    run = simulate(MODEL, 2.0, n_points=41)
    assert np.allclose(run["F"], forcing_value(run.t, P), atol=1e-12)
    assert forcing_value(P["t_f"] / 2, P) == pytest.approx(P["F0"])
    assert forcing_value(P["t_f"] + 1e-9, P) == 0.0
    assert MODEL.bind().breakpoints == (P["t_f"],)


def test_default_run_rolls_without_slip():
    run = simulate(MODEL, 5.0)
    ratio = np.abs(run["F_f"]) / (P["mu"] * run["N"])
    assert run.status == "completed"
    assert 0.2 < ratio.max() < 0.5
    assert np.max(np.abs(run["x_rel"])) < P["a"] - P["R"]


def test_slip_example_stops_where_friction_reaches_mu_n():
    cond = next(c for c in MODEL.conditions if c.name == "slip")
    ex = cond.example
    run = simulate(MODEL, ex.t_end, params=ex.params, on_limit="stop")
    p = MODEL.validate(ex.params)
    y = run.at(run.t_end)[:, 0]
    f = float(MODEL.outputs(run.t_end, y, p)["F_f"])
    assert abs(f) == pytest.approx(p["mu"] * p["m"] * p["g"], rel=1e-6)
    assert run.t_end < p["t_f"]  # during the push, which peaks at 4 x the threshold from rest
    assert p["F0"] > 3.9 * slip_threshold(p)


@pytest.mark.parametrize("name,value,text", [
    # a body within radius R has at most a thin tube's m R^2; the cylinder must fit on the deck
    ("I_g", 0.03, "must satisfy I_g <= m*R**2"), ("a", 0.1, "must satisfy a > R"),
])
def test_the_cylinder_within_its_radius_and_on_the_deck(name, value, text):
    with pytest.raises(ParameterError) as err:
        MODEL.validate({name: value})
    assert name in str(err.value) and text in str(err.value)


def test_starting_off_the_deck_is_rejected():
    with pytest.raises(ParameterError, match="on deck"):
        simulate(MODEL, 1.0, params={"k": 0.0}, initial={"theta0": 4.0})


CHECKS = {e.id: errata.check(e) for e in ENTRIES}


def test_the_errata_are_the_sign_slip_the_wrong_q_x_and_two_labels():
    bad = {c.entry.id for c in CHECKS.values() if c.entry.status == "erratum"}
    assert bad == {
        "hw_p5-eq4c", "hw_p5-dec-x1", "hw_p5-dec-x2", "hw_p5-dec-th1", "hw_p5-dec-th2",
        "hw_p5-final-x", "hw_p5-final-th", "hw_p5-ss-x-theta", "hw_p5-ss-th-theta",
        "hw_p5-ss-x3", "hw_p5-ss-x4", "hw_p5-326-x", "hw_p5-326-th",
        "hw_p5-Qx", "hw_p5-x-lag", "hw_p5-x-lag2", "hw_p5-x-lag3",
        "hw_p5-key-dLdxd", "hw_p5-key-dLdthd",
        "hw_p5-eq2-sum", "hw_p5-labels", "hw_p5-genralized", "hw_p5-dW-x", "hw_p5-dW-theta"}
    for eid in bad:
        c = CHECKS[eid]
        assert not c.printed_matches and c.correction_matches, eid
        if c.entry.kind == "equation":
            assert c.symbolic_difference != 0 and c.numeric_difference > 1e-3, eid
    # the whole key (3.1.6 and 3.2.7) is right but for the two labels
    key = [c for c in CHECKS.values() if c.entry.where.startswith(("3.1.6", "3.2.7"))]
    assert len(key) == 17
    assert {c.entry.id for c in key if c.entry.status == "erratum"} == {
        "hw_p5-key-dLdxd", "hw_p5-key-dLdthd"}


@settings(max_examples=40, deadline=None)
@given(M=st.floats(0.5, 50.0), m=st.floats(0.1, 10.0), frac=st.floats(0.05, 1.0),
       k=st.floats(0.0, 1000.0), b=st.floats(0.0, 20.0), th=st.floats(-2.0, 2.0),
       xd=st.floats(-3.0, 3.0), thd=st.floats(-10.0, 10.0), t=st.floats(0.0, 1.5))
def test_power_balance_at_random_states_and_parameters(M, m, frac, k, b, th, xd, thd, t):
    # dE/dt along the compiled rhs (a central difference) equals the compiled power output,
    # for any cylinder from a thin ring's inertia down to 5 % of it
    p = {"M": M, "m": m, "I_g": frac * m * 0.01, "k": k, "b": b, "F0": 30.0}
    y = np.array([0.1, th, xd, thd])
    h = 1e-6
    dy = MODEL.rhs(t, y, p)
    rate = (MODEL.energy(y + h * dy, p) - MODEL.energy(y - h * dy, p)) / (2 * h)
    power = float(MODEL.outputs(t, y, p)["power"])
    scale = 1.0 + abs(power) + abs(MODEL.energy(y, p)) * np.max(np.abs(dy))
    assert abs(rate - power) < 1e-6 * scale
