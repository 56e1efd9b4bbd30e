"""Final exam, problems 1 and 2 (document 2.3.1-2.3.2): a structure mass with a hinged rod, a tip
mass and a chord spring, driven by a prescribed force F(t).

The figure is missing; the geometry is inferred from the document's own expressions:

- the structure mass M moves along one line only (the student calls it "vertical": "mass M does
  not move in the horizontal direction"), located by x; F(t) acts on M along +x;
- a massless rod of length L is hinged on M at H; the tip mass m (the document's m_a) is at
  P = H + L a_x, where a_x makes the angle theta with the line perpendicular to x. This is what
  eqs. (1)-(3) need: the x direction has components sin(theta) along the rod and cos(theta)
  across it (the terms -x'' sin(theta) and x'' cos(theta) of eqs. (1), (2));
- the spring joins P to the point S of M where the tip mass sits at theta = 0, S = H + L n_x,
  and its force is k times the chord S-P (a spring of zero free length, unstressed at theta = 0):
  its extension is the chord delta = 2 L sin(theta/2), as the document says, for both signs of
  theta, and V = k delta^2 / 2;
- no gravity, no friction. The rod, massless and pinned at both ends, is a two-force member: it
  pushes or pulls along itself with the tension T (the document's third unknown). The guides
  that keep M on its line push across it with R (a reaction the document does not need).

Frames: N inertial with N.y along x (the document's vertical) and N.x across it; A turns with the
rod, A.x from the hinge to the tip mass, A.y the direction of increasing theta.

The force: F(t) = F0 sin(Omega t) for n_cycles whole periods, then zero (a burst of shaking).
In the derivation F is a plain symbol (the document's equations hold for any F); the model
substitutes the burst for the numerics.
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Model, Param
from ...symbolic.inputs import BURST
from ...symbolic.mechanics import (
    EquationsOfMotion,
    agreement,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    rate_along,
    to_plain,
)

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "x_dot": (-3, 3), "x": (-1, 1),
          "F": (-5, 5), "x_ddot": (-3, 3), "theta_ddot": (-3, 3)}


#: the prescribed input F(t): :data:`eme121.symbolic.inputs.BURST`
FORCING = BURST


def forcing_value(t, p):
    """The input at time(s) t (numpy), for a parameter dict p."""
    return FORCING.value(t, p)


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    x, theta = me.dynamicsymbols("x theta")
    q = (x, theta)
    m, M, L, k = sp.symbols("m M L k", positive=True)
    F = sp.Symbol("F", real=True)
    F0, Omega, n_cycles = sp.symbols("F0 Omega n_cycles", real=True)
    T, R = sp.symbols("T R")  # rod tension (pulls m toward the hinge), guide force on M (+N.x)

    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = me.Point("O")  # a fixed point on M's line
    O.set_vel(N, 0)
    H = O.locatenew("H", x * N.y)  # the hinge, on M
    H.set_vel(N, x.diff() * N.y)
    H.set_acc(N, x.diff(me.dynamicsymbols._t, 2) * N.y)
    S = H.locatenew("S", L * N.x)  # the spring's anchor on M (M translates: v_S = v_H)
    S.set_vel(N, H.vel(N))
    P = H.locatenew("P", L * A.x)  # the tip mass
    # the transfer formulas with the rod frame A: V_P = V_H + omega x r_PH, and
    # a_P = a_H + alpha x r_PH + omega x (omega x r_PH) (P is fixed in A)
    P.v2pt_theory(H, N, A)
    P.a2pt_theory(H, N, A)

    chord = S.pos_from(P)  # S - P: the spring pulls the tip mass toward S
    spring_on_m = k * chord
    rod_on_m = -T * A.x
    eq_m = newton(P, m, rod_on_m + spring_on_m, N, [-A.x, A.y])  # document: radial in, across
    force_on_M = F * N.y + T * A.x - spring_on_m + R * N.x
    eq_M = newton(H, M, force_on_M, N, [N.y, N.x])
    newton_eom = EquationsOfMotion("Newton-Euler", q, (*eq_m, *eq_M), reactions=(T, R))

    tip = me.Particle("tip", P, m)
    structure = me.Particle("structure", H, M)
    V = sp.Rational(1, 2) * k * chord.dot(chord)
    tip.potential_energy = V
    lagrangian = me.Lagrangian(N, tip, structure)
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(H, F * N.y)], frame=N)

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    kinetic = sp.simplify(to_plain(tip.kinetic_energy(N) + structure.kinetic_energy(N), q))
    potential = sp.simplify(to_plain(V, q))
    (xs, ths), (xds, thds), _ = plain_symbols(q)
    reactions = newton_eom.reaction_forces
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=kinetic + potential,
        outputs={
            "T": reactions[T],
            "R": reactions[R],
            "F": F,
            "power": F * xds,  # the rate of work of F: dE/dt
            "p_x": M * xds + m * (xds + L * thds * sp.cos(ths)),  # momentum along x: dp/dt = F
            "delta": 2 * L * sp.sin(ths / 2),
            "spring_force": 2 * k * L * sp.sin(ths / 2),
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "lagrangian": kinetic - potential,
            "tip_across": L * sp.cos(ths),
            "tip_along": xs + L * sp.sin(ths),
        },
        symbols={"m": m, "m_a": m, "M": M, "L": L, "k": k, "k_a": k, "F": F},
        substitutions={F: FORCING.symbolic(F0, Omega, n_cycles)},
        frames=(N, A),
        points={"O": O, "H": H, "S": S, "P": P},
        lagrangian=lagrangian,
        extra={
            "potential_vector": V,
            "velocity": P.vel(N).express(A),
            "acceleration": P.acc(N).express(A),
            "reactions": (T, R),
            "F_symbol": F,
            "document_states": ("x", "theta", "x_dot", "theta_dot"),
        },
    )


def draw(t, y, p):
    """The structure on its guides, the rod from the hinge, the chord spring to its anchor on
    the structure (traced once: see eme121.display.sketch)."""
    x, theta = y[0], y[1]
    L = p["L"]
    hinge = (0.0, x)
    tip = (L * cos(theta), x + L * sin(theta))
    anchor = (L, x)
    w0, w1, h = -0.35 * L, 1.15 * L, 0.45 * L  # the structure block, its top through H and S
    block = [(w0, x), (w1, x), (w1, x - h), (w0, x - h), (w0, x)]
    rail = 0.05 * L
    rails = [Path(f"guide_{i}", [(xr, -2.5 * L), (xr, 2.5 * L)], color="#95a5a6", width=1.0)
             for i, xr in enumerate((w0 - rail, w1 + rail))]
    return [
        *rails,
        Path("structure", block, color="#2c3e50", width=2.0),
        Spring("spring", anchor, tip, color="#27ae60", coils=8, spring_width=0.06 * L),
        Path("rod", [hinge, tip], color="#34495e", width=2.5),
        Disk("hinge", hinge, 0.03 * L, color="#000000"),
        Disk("anchor", anchor, 0.03 * L, color="#27ae60"),
        Disk("tip", tip, 0.09 * L, color="#c0392b"),
    ]


def linear_frequency(p):
    """The flexible mode's natural frequency (rad/s) for small theta: the structure is free, so
    the tip mass swings against it with omega^2 = k (M + m) / (m M); the other mode is rigid."""
    return math.sqrt(p["k"] * (p["M"] + p["m"]) / (p["m"] * p["M"]))


def balance_rates(derivation):
    """The balances the motion must obey, as symbolic rates along the equations of motion:
    (dE/dt - F x', dp_x/dt - F), each simplified (both are 0: F is the only force that does
    work or has a component along x; the guide force R is across x and does no work)."""
    fo = derivation.first_order
    F = derivation.extra["F_symbol"]
    xd = sp.Symbol("x_dot")
    return (sp.simplify(rate_along(derivation.energy, fo) - F * xd),
            sp.simplify(rate_along(derivation.outputs["p_x"], fo) - F))


MODEL = Model(
    id="final_p1",
    title="Structure, hinged rod and chord spring",
    section="2.3.1-2.3.2",
    params=[
        Param("M", 200.0, "kg", "structure mass", low=0.0),
        Param("m", 20.0, "kg", "tip mass m_a", low=0.0),
        Param("L", 0.5, "m", "rod length", low=0.0),
        Param("k", 2000.0, "N/m", "spring stiffness k_a", low=0.0, strict_low=False),
        Param("F0", 500.0, "N", "amplitude of the force burst F(t) on M"),
        Param("Omega", 10.0, "rad/s", "frequency of the force burst", low=0.0),
        Param("n_cycles", 4.0, "", "length of the burst in periods (F = 0 after)", low=0.0,
              high=1.0e4, strict_low=False, strict_high=False),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial position x(0) of the structure"),
        Param("theta0", 0.0, "rad", "initial rod angle theta(0)", low=-math.pi, high=math.pi,
              strict_low=False, strict_high=False),
        Param("x_dot0", 0.0, "m/s", "initial velocity x'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    breakpoints=(FORCING.breakpoint,),  # the end of the burst: F jumps to zero there
    display={
        "x": Display("structure position x", 1000.0, "mm"),
        "theta": Display("rod angle theta", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "T": Display("rod tension T", 1.0, "N"),
        "R": Display("guide force R", 1.0, "N"),
        "F": Display("force F(t)", 1.0, "N"),
        "power": Display("power of F", 1.0, "W"),
        "p_x": Display("momentum along x", 1.0, "N s"),
        "delta": Display("spring extension delta", 1000.0, "mm"),
        "spring_force": Display("spring force k delta", 1.0, "N"),
        "tip_across": Display("tip mass, across x", 1.0, "m"),
        "tip_along": Display("tip mass, along x", 1.0, "m"),
    },
)
