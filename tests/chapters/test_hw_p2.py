"""Homework problem 2 (model hw_p2): the cart on a spring with a pinned rigid bar, its
hand-worked physics.

What every model gets is checked in ``tests/test_contract.py`` (the derivations agree, the power
balance, bad parameters against their ranges, the declared condition's example run, the drawing),
``tests/test_errata.py`` (every errata entry quoted verbatim and confirmed) and
``tests/test_schematic.py``; this file keeps what only this system has: the bar's inertia and the
compact forms, the momentum balance and the push's impulse, the hanging equilibrium and its
frequencies by hand, the falling upright bar, the reactions against the system's balances, where
the cart lifts off, the centre of mass on the bar, and which entries are errata."""
import math

import numpy as np
import pytest
import sympy as sp

from eme121 import errata, models, simulate
from eme121.chapters.hw_p2.errata import ENTRIES
from eme121.chapters.hw_p2.model import RANGES, forcing_value, hanging_frequencies, impulse_of_push
from eme121.errors import ConditionError, ParameterError
from eme121.simulation import analysis
from eme121.symbolic.mechanics import is_zero, rate_along, time_symbol

MODEL = models.get("hw_p2")
D = MODEL.derivation
P = MODEL.params
S = D.symbols


def test_five_equations_with_the_pin_and_ground_reactions():
    assert len(D.newton.equations) == 5
    assert [str(r) for r in D.newton.reactions] == ["F_x", "F_y", "N"]
    assert MODEL.states == ("x", "theta", "x_dot", "theta_dot")
    assert D.extra["document_states"] == MODEL.states
    # the bar is a rigid body with the document's centroidal inertia
    bar = D.extra["bodies"]["bar"]
    _, B = D.frames
    assert bar.central_inertia.dot(B.z).dot(B.z) == S["I_g"]


def test_compact_forms_are_the_newton_euler_solution():
    sol = D.newton.solution
    for name, expr in D.extra["compact"].items():
        assert is_zero(expr - sol[sp.Symbol(name)], ranges=RANGES), name


def test_power_balance_holds_symbolically():
    # dE/dt along the motion is the power of F (nothing dissipates)
    rate = rate_along(D.energy, D.first_order, time=time_symbol())
    assert is_zero(rate - D.outputs["power"], ranges=RANGES)
    # and the momentum along x changes by the external horizontal forces F - k x
    rate_p = rate_along(D.outputs["p_x"], D.first_order)
    assert is_zero(rate_p - (S["F"] - S["k"] * sp.Symbol("x")), ranges=RANGES)


def test_power_balance_along_a_run():
    run = simulate(MODEL, 6.0)
    e = run["energy"]
    work = analysis.cumulative(run, "power")
    assert np.max(np.abs(e - e[0] - work)) < 1e-7 * np.max(np.abs(work))
    assert work[-1] > 1.0  # a real excitation: the push did over a joule of work
    # after the push the energy stays at the work done
    after = run.t > P["t_off"]
    assert np.ptp(e[after]) < 1e-7 * np.max(np.abs(e))
    # the push: F(t) from the model equals the half sine, and its impulse is 2 F0 t_off / pi
    assert np.allclose(run["F"], forcing_value(run.t, P), atol=1e-12)
    impulse = analysis.cumulative(run, "F")
    assert impulse[-1] == pytest.approx(impulse_of_push(P), rel=1e-9)


def test_hanging_at_rest_is_an_equilibrium_with_the_weights_on_the_pin_and_ground():
    p = {**P, "F0": 0.0}
    y = np.array([0.0, math.pi, 0.0, 0.0])
    assert np.allclose(MODEL.rhs(0.0, y, p), 0.0, atol=1e-12)
    out = MODEL.outputs(0.0, y, p)
    assert float(out["F_x"]) == pytest.approx(0.0, abs=1e-12)
    assert float(out["F_y"]) == pytest.approx(P["m"] * P["g"], rel=1e-12)
    assert float(out["N"]) == pytest.approx((P["M"] + P["m"]) * P["g"], rel=1e-12)


def test_small_oscillations_about_the_hanging_bar_match_the_closed_form():
    p = {**P, "F0": 0.0}
    w = analysis.natural_frequencies(MODEL, np.array([0.0, math.pi, 0.0, 0.0]), p)
    closed = hanging_frequencies(MODEL.validate(p))
    assert np.allclose(sorted(w), closed, rtol=1e-10)
    # by hand for the defaults: I_o = 0.06, (M+m) I_o - (m a)^2 = 0.1275,
    # k I_o + m g a (M+m) = 9.67875, k m g a = 147.15
    disc = math.sqrt(9.67875 ** 2 - 4 * 0.1275 * 147.15)
    hand = sorted(math.sqrt((9.67875 + sgn * disc) / (2 * 0.1275)) for sgn in (-1, 1))
    assert np.allclose(closed, hand, rtol=1e-12)
    # a very stiff spring holds the cart: the bar swings as a compound pendulum about the pin
    stiff = {**p, "k": 1e9}
    w_stiff = analysis.natural_frequencies(MODEL, np.array([0.0, math.pi, 0.0, 0.0]), stiff)
    pendulum = math.sqrt(P["m"] * P["g"] * P["a"] / (P["m"] * P["a"] ** 2 + P["I_g"]))
    assert min(w_stiff) == pytest.approx(pendulum, rel=1e-6)


def test_upright_bar_on_a_free_cart_falls_at_the_closed_form_rate():
    # k = 0, theta = 0: x is free; the bar falls away with s^2 = m g a (M+m) / ((M+m) I_o - m^2 a^2)
    p = {**P, "F0": 0.0, "k": 0.0}
    lam = analysis.eigenvalues(MODEL, np.zeros(4), p)
    M, m, a, g = P["M"], P["m"], P["a"], P["g"]
    i_o = m * a ** 2 + P["I_g"]
    s = math.sqrt(m * g * a * (M + m) / ((M + m) * i_o - (m * a) ** 2))
    assert max(lam.real) == pytest.approx(s, rel=1e-10)
    assert np.sum(np.abs(lam) < 1e-9) == 2  # the free cart: a double zero eigenvalue


def test_reactions_against_the_system_balances():
    # independent of the bar's free body: the whole system's momentum along x and y, and the
    # bar's angular momentum about the (accelerating) pin
    rng = np.random.default_rng(3)
    M, m, a, g, k, I_g = (P[n] for n in ("M", "m", "a", "g", "k", "I_g"))
    for _ in range(20):
        y = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-math.pi, math.pi),
                      rng.uniform(-2, 2), rng.uniform(-5, 5)])
        t = rng.uniform(0, P["t_off"])
        x, th, xd, thd = y
        xdd, thdd = MODEL.rhs(t, y)[2:]
        out = {n: float(v) for n, v in MODEL.outputs(t, y).items()}
        F = float(forcing_value(t, P))
        agx = xdd + a * thdd * math.cos(th) - a * thd ** 2 * math.sin(th)
        agy = -a * thdd * math.sin(th) - a * thd ** 2 * math.cos(th)
        assert F - k * x == pytest.approx(M * xdd + m * agx, abs=1e-9)  # system, along x
        assert out["N"] - (M + m) * g == pytest.approx(m * agy, abs=1e-9)  # system, along y
        assert out["F_x"] == pytest.approx(F - k * x - M * xdd, abs=1e-9)  # the cart alone
        assert out["F_y"] == pytest.approx(out["N"] - M * g, abs=1e-9)
        # about the pin C: gravity's moment = I_g alpha + (r_G/C x m a_C), alpha = -theta'' e_z
        moment = -m * g * a * math.sin(th)
        assert moment == pytest.approx(-I_g * thdd - m * a ** 2 * thdd
                                       - m * a * math.cos(th) * xdd, abs=1e-9)


def test_the_cart_lifts_off_where_n_reaches_zero():
    (cond,) = MODEL.conditions
    assert cond.holds == "N >= 0"
    ex = cond.example
    with pytest.raises(ConditionError) as err:
        simulate(MODEL, ex.t_end, params=ex.params, initial=ex.initial)
    assert err.value.condition == "cart lifts off"
    run = simulate(MODEL, ex.t_end, params=ex.params, initial=ex.initial, on_limit="stop")
    assert run.status == "condition:cart lifts off"
    y_end = run.at(run.t_end)[:, 0]
    n_end = float(MODEL.outputs(run.t_end, y_end, ex.params)["N"])
    assert abs(n_end) < 1e-6 and run.t_end < ex.t_end
    # the bar's centre is above the pin when it happens (it whirls over the light cart)
    assert math.cos(y_end[1]) > 0.0
    # the default run keeps the cart on the ground with margin
    default = simulate(MODEL, 10.0)
    assert default.status == "completed" and default["N"].min() > 10.0


def test_centre_of_mass_must_lie_on_the_bar():
    with pytest.raises(ParameterError) as err:
        MODEL.validate({"a": 0.7})  # l = 0.6
    assert "must satisfy a <= l" in str(err.value) and "got a = 0.7, l = 0.6" in str(err.value)
    assert MODEL.validate({"a": 0.6})["a"] == 0.6  # at the tip: allowed


@pytest.fixture(scope="module")
def checks():
    return {e.id: errata.check(e) for e in ENTRIES}


def test_the_errata_are_the_missing_cos_squared_and_the_keys_inertia_term(checks):
    bad = {e.id for e in ENTRIES if e.status == "erratum"}
    cos_squared = {f"hw_p2-{tag}{n}" for tag in ("", "L-") for n in
                   ("x-collected", "x-decoupled", "final-x", "state-3", "state-3-x")}
    assert bad == cos_squared | {"hw_p2-compare", "hw_p2-key-T", "hw_p2-key-V",
                                 "hw_p2-key-identical", "hw_p2-datum", "hw_p2-for-M"}
    # the decoupled theta'' (5A) is right, as is every Newton-Euler line and the key's block
    for eid in ("hw_p2-theta-decoupled", "hw_p2-L-theta-decoupled", "hw_p2-key-moment",
                "hw_p2-moment", "hw_p2-eq5", "hw_p2-unknowns", "hw_p2-key-unknowns"):
        assert checks[eid].confirmed and checks[eid].entry.status == "agrees"
