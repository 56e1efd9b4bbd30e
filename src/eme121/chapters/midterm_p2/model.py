"""Midterm problems 2 and 3 (document 2.1.4-2.1.6, key 2.2): a rolling cylinder with a radial
slot, a spring-mass in the slot, driven by a prescribed torque.

A cylinder of mass m_c (the student's solution writes M), centroidal moment of inertia I_c
(written I) and radius R rolls without slip on flat ground. A torque tau(t) acts on it. A mass m
slides without friction in a straight slot through the centre, held by a spring k attached to
the centre. Coordinates, as in the document: theta, the cylinder's rotation, and x, the position
of the mass along the slot measured from the centre.

The figure is missing; the geometry is read off the document's own expressions:
- rolling to the right is theta increasing: eq. (3) is M (R theta'') horizontally "positive to
  the right", so theta is clockwise positive and the centre moves at R theta' to the right;
- at theta = 0 the slot points straight up: V = 1/2 k x^2 + m g x cos(theta) puts the mass at
  height x cos(theta) above the centre, and the kinetic energy's velocity components
  (x' + R theta' sin(theta), R theta' cos(theta) + x theta') are those of a point at x along a
  direction (sin(theta), cos(theta)) of a wheel rolling at R theta';
- eq. (2) has "- T" with gravity's component m g sin(theta) along the direction of increasing
  theta, so T is the slot's normal force on the mass, positive against that direction;
- eq. (3) has "- F_f": F_f is the ground's friction on the cylinder, positive to the LEFT;
  eq. (5) "tau + F_f R + T x = I theta''" then has tau clockwise (driving the roll to the right).
- the spring force is -k x, so the spring is relaxed with the mass at the centre: the slot must
  run through the centre (we take it along a diameter, |x| < R).

Frames: N is inertial, N.x to the right, N.y up, N.z out of the page. B turns with the cylinder
(clockwise theta: B = N rotated by -theta about N.z); B.y is the slot direction (the document's
"x direction, positive upward"), B.x the direction of increasing theta across the slot.

The torque is a symbol tau in the derivation (as in the document); the model's numerics
substitute the profile tau(t) = tau0 for 0 <= t < t_off and 0 after (the torque is switched
off at t_off), in the plain time symbol ``t`` that :class:`~eme121.model.Model` compiles with.
The model declares what it takes to run correctly, applied by ``simulate`` for every caller:
the breakpoint ``t_off`` (the integrator restarts exactly at the jump), and the conditions the
equations need: the mass stays in the slot (|x| < R), the ground pushes (N >= 0), and friction
holds the roll (|F_f| <= mu N).

Solving: the 5x5 Newton-Euler system is solved with the "trig-rational" strategy of
:class:`~eme121.symbolic.mechanics.EquationsOfMotion` (exact, under a second; "simplify" took 15-50 s).
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param
from ...symbolic.mechanics import (
    EquationsOfMotion,
    agreement,
    euler,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    time_symbol,
    to_plain,
    trig_canonical,
)

G = 9.81

# ranges for the random-state checks (agreement, errata): the slot is |x| < R, angles any
RANGES = {
    "theta": (-math.pi, math.pi),
    "x": (-0.3, 0.3),
    "theta_dot": (-6.0, 6.0),
    "x_dot": (-2.0, 2.0),
    "theta_ddot": (-10.0, 10.0),
    "x_ddot": (-10.0, 10.0),
    "tau": (-5.0, 5.0),
    "t": (0.0, 5.0),
}


def torque_profile(tau0, t_off, t=None):
    """tau(t): tau0 while t < t_off, then 0 (the torque switched off)."""
    t = time_symbol() if t is None else t
    return tau0 * sp.Piecewise((1, t < t_off), (0, True))


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    theta, x = me.dynamicsymbols("theta x")
    q = (theta, x)
    m_c, I_c, R, m, k, g = sp.symbols("m_c I_c R m k g", positive=True)
    tau = sp.Symbol("tau", real=True)  # the prescribed torque tau(t), clockwise positive
    tau0, t_off = sp.symbols("tau0 t_off", real=True)
    # slot force, ground normal force, friction (plain symbols: the errata solve for them by name)
    T, Nf, F_f = sp.symbols("T N F_f")
    xd = x.diff()

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (-theta, N.z))  # clockwise theta: rolling to the right
    # contact point: instantaneously at rest (rolling without slip)
    P = me.Point("P")
    P.set_vel(N, 0)
    C = P.locatenew("C", R * N.y)
    C.v2pt_theory(P, N, B)  # v_C = v_P + omega x r_C/P = R theta' N.x
    C.set_acc(N, C.vel(N).dt(N))  # flat ground: the centre moves on a straight line
    # the mass in the slot: V_S = V_C + omega x r + V_rel, a_S = a_C + alpha x r + omega x
    # (omega x r) + 2 omega x V_rel + a_rel
    S = C.locatenew("S", x * B.y)
    S.set_vel(B, xd * B.y)
    S.v1pt_theory(C, N, B)
    S.a1pt_theory(C, N, B)

    # --- Newton-Euler: five equations for theta'', x'', T, N, F_f ---------------------------
    on_mass = -k * x * B.y - m * g * N.y - T * B.x
    on_cylinder = k * x * B.y + T * B.x - m_c * g * N.y + Nf * N.y - F_f * N.x
    moment = (-tau * N.z                       # the torque, clockwise
              + (-R * N.y).cross(-F_f * N.x)    # friction at the contact point
              + (x * B.y).cross(T * B.x))       # the slot's push, where the mass is
    cyl = me.RigidBody("cylinder", C, B, m_c, (me.inertia(B, 0, 0, I_c), C))
    eqs = [
        *newton(S, m, on_mass, N, [B.y, B.x]),    # doc (1) along the slot, (2) across it
        *newton(C, m_c, on_cylinder, N, [N.x, N.y]),  # doc (3) horizontal, (4) vertical
        *euler(cyl, moment, N, [-N.z]),          # doc (5) moments about the centre, clockwise
    ]
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(eqs), reactions=(T, Nf, F_f),
                                   solver="trig-rational")

    # --- Lagrange: the torque as a generalized force on the cylinder's frame ----------------
    slider = me.Particle("slider", S, m)
    slider.potential_energy = m * g * S.pos_from(C).dot(N.y) + sp.Rational(1, 2) * k * x ** 2
    cyl.potential_energy = 0  # the centre stays at height R
    L = me.Lagrangian(N, cyl, slider)
    lag = lagrange(L, q, forcelist=[(B, -tau * N.z)], frame=N)
    lagrange_eom = lag.with_solver("trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)
    kinetic = to_plain(cyl.kinetic_energy(N) + slider.kinetic_energy(N), q)
    potential = to_plain(slider.potential_energy, q)
    reactions = {str(r): v for r, v in newton_eom.reaction_forces.items()}
    (ths, xs), (tds, _), _ = plain_symbols(q)
    # generalized forces by the partial angular velocity, Q_q = (d omega / d q') . tau (the
    # ground's forces act at the contact point, at rest; T and the spring are internal)
    torque_vec = -tau * N.z
    q_gen = {qq.func.__name__: sp.simplify(B.ang_vel_in(N).diff(qq.diff(), N).dot(torque_vec))
             for qq in q}
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=sp.expand(kinetic + potential),
        outputs={
            "T": reactions["T"],
            "N": reactions["N"],
            "F_f": reactions["F_f"],
            "friction_ratio": trig_canonical(reactions["F_f"] / reactions["N"]),
            "torque": tau,
            "power": tau * tds,
            "kinetic_energy": sp.expand(kinetic),
            "potential_energy": sp.expand(potential),
            "lagrangian": sp.expand(kinetic - potential),
            "x_c": R * ths,  # the distance rolled (the centre starts at 0 when theta0 = 0)
            # the mass in the view that follows the centre (the drawing's coordinates)
            "slider_x": xs * sp.sin(ths),
            "slider_y": R + xs * sp.cos(ths),
        },
        symbols={
            "m_c": m_c, "M": m_c, "I_c": I_c, "I": I_c, "R": R, "m": m, "k": k, "g": g,
            "tau": tau, "tau_c": tau, "tau0": tau0, "t_off": t_off,
        },
        substitutions={tau: torque_profile(tau0, t_off)},
        frames=(N, B),
        points={"P": P, "C": C, "S": S},
        lagrangian=L,
        extra={
            "velocity": S.vel(N).express(B),
            "acceleration": S.acc(N).express(B),
            "centre_velocity": C.vel(N),
            "centre_acceleration": C.acc(N),
            "generalized_forces": q_gen,
            "tau": tau,
            # the document's state vector x1..x4 (2.1.5), in its order
            "document_states": ("theta", "x", "theta_dot", "x_dot"),
        },
    )


# --- drawing ------------------------------------------------------------------------------------

TICK = 0.5  # spacing of the ground marks, in radii (0.1 m at the default R = 0.2 m)
N_TICKS = int(4.8 / TICK)  # the marks along the ground, under -2.4 R .. 2.4 R


def draw(t, y, p):
    """The mechanism in a view that follows the cylinder: its centre stays at (0, R) and the
    ground marks (every R/2, 0.1 m at the default R) move back as it rolls forward by R theta
    (traced once: see eme121.display.sketch; the marks are a fixed number, so their spacing
    follows R)."""
    theta, x = y[0], y[1]
    R = p["R"]
    c = (0.0, R)
    e = (sin(theta), cos(theta))  # the slot direction, B.y
    n = (e[1], -e[0])             # across the slot, B.x
    mass = (c[0] + x * e[0], c[1] + x * e[1])
    w = 0.06 * R
    tick = TICK * R
    shift = (R * theta) % tick
    ticks = [Path(f"ground_mark_{i}", [(u, 0.0), (u - 0.3 * tick, -0.3 * tick)], color="#7f8c8d")
             for i, u in enumerate(-2.4 * R + i * tick + (tick - shift) for i in range(N_TICKS))]

    def at(a, b):  # c + a e + b n
        return (c[0] + a * e[0] + b * n[0], c[1] + a * e[1] + b * n[1])

    return [
        Path("ground", [(-2.5 * R, 0.0), (2.5 * R, 0.0)], color="#7f8c8d", width=2.0),
        *ticks,
        Disk("cylinder", c, R, color="#d5dbdb"),
        Path("slot", [at(-R, w), at(R, w), at(R, -w), at(-R, -w), at(-R, w)], color="#2c3e50"),
        # a radius painted across the slot shows the rotation
        Path("radius_mark", [c, at(0.0, 0.8 * R)], color="#2980b9", width=2.0),
        # (at x = 0 the spring has no length: drawn as the one point c)
        Spring("spring", c, mass, color="#2c3e50", coils=8, spring_width=0.8 * w),
        Disk("centre", c, 0.04 * R, color="#000000"),
        Disk("mass", mass, 1.6 * w, color="#c0392b"),
    ]


MODEL = Model(
    id="midterm_p2",
    title="Rolling slotted cylinder with a spring-mass",
    section="2.1.4-2.1.6, 2.2",
    params=[
        Param("m_c", 10.0, "kg", "mass of the cylinder (the document's M)", low=0.0),
        Param("I_c", 0.2, "kg m^2", "centroidal moment of inertia of the cylinder (the "
              "document's I)", low=0.0),
        Param("R", 0.2, "m", "radius of the cylinder", low=0.0),
        Param("m", 1.0, "kg", "mass of the slider in the slot", low=0.0),
        Param("k", 400.0, "N/m", "stiffness of the spring (relaxed with the mass at the "
              "centre)", low=0.0),
        Param("tau0", 3.0, "N m", "torque on the cylinder while it is on (clockwise, rolling "
              "to the right)"),
        Param("t_off", 2.0, "s", "time at which the torque is switched off", low=0.0,
              strict_low=False),
        Param("mu", 0.5, "", "coefficient of static friction between cylinder and ground "
              "(used only by the slip check)", low=0.0, strict_low=False),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
    ],
    initial=[
        Param("theta0", 0.0, "rad", "initial rotation theta(0) (slot vertical at 0)"),
        Param("x0", 0.0, "m", "initial position of the mass in the slot x(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
        Param("x_dot0", 0.0, "m/s", "initial rate x'(0)"),
    ],
    derive=derive,
    sample_ranges=RANGES,
    power="power",  # the torque's power tau theta' (the ground's forces act at the contact, at rest)
    breakpoints=("t_off",),  # the torque drops to zero: a jump in the rates
    conditions=(
        Condition("slot end", "Abs(x) < R", "the mass reaches an end of the slot (a diameter)",
                  example=Example(4.0, params={"k": 20.0, "tau0": 3.0})),
        # (driven to N = 0, "slip" fires with it: no friction can hold the roll at N = 0)
        Condition("lift-off", "N >= 0", "the ground can only push: the cylinder would leave it",
                  example=Example(0.5, params={"k": 2000.0, "tau0": 0.0},
                                  initial={"x_dot0": 4.0})),
        Condition("slip", "Abs(F_f) <= mu*N", "rolling without slip needs the friction within "
                  "mu N", example=Example(3.0, params={"tau0": 10.0})),
    ),
    geometry=Sketch(draw),
    display={
        "theta": Display("rotation theta", 1.0, "rad"),
        "x": Display("slider position x", 1000.0, "mm"),
        "theta_dot": Display("theta'", 1.0, "rad/s"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "T": Display("slot force T", 1.0, "N"),
        "N": Display("ground normal force N", 1.0, "N"),
        "F_f": Display("friction F_f (positive to the left)", 1.0, "N"),
        "friction_ratio": Display("F_f / N", 1.0, ""),
        "torque": Display("torque tau", 1.0, "N m"),
        "power": Display("power of the torque", 1.0, "W"),
        "x_c": Display("distance rolled R theta", 1.0, "m"),
        "slider_x": Display("mass, horizontal from the centre", 1.0, "m"),
        "slider_y": Display("mass, height above the ground", 1.0, "m"),
    },
)
