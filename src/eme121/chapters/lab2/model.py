"""Lab 2 (document 4.2): a pinned disk with an offset slot, a mass on a spring in the slot, and a
proportional speed controller.

A horizontal disk of moment of inertia I_g turns about a fixed vertical axis through its centre O
(gravity is along the axis, so it does no work and does not appear). A straight slot runs
across the disk at the distance a from O; a particle of mass m slides in it without friction,
held by a linear spring of stiffness k = m (2 pi f_n)^2 that is relaxed when the mass is at the
foot A of the perpendicular from O to the slot. Coordinates, as in the document: theta, the
disk's angle, and y, the mass's position along the slot measured from A.

The figure is missing; the geometry is read off the document's own expressions:

- "The vector a is always perpendicular to the slot ... when the spring is relaxed [the mass]
  will be located at the end of the vector a and hence y is measured related to that location":
  the mass is at a b_x + y b_y with b_x along a (fixed in the disk) and b_y along the slot;
- the acceleration components of eqs. (1) and (2), a theta'^2 + y theta'' + 2 theta' y' along a
  (with a minus sign: towards O) and a theta'' + y'' - y theta'^2 along the slot, fix the sense:
  b_y = z x b_x with theta counter-clockwise positive (omega out of the page, as printed);
- eq. (1), N = -m(...), makes N the slot wall's force on the mass along +b_x (away from O);
  eq. (3), tau + N y + k y a = I_g theta'', is then the moment about O of the mass's reactions
  on the disk (-N b_x at the mass, +k y b_y on the line of the slot).

The input is the controller torque of 4.2.1, tau = K_p (omega_des - theta'), with K_p the gain
and omega_des the set speed (the document's n omega_n); tau is a plain symbol in the
derivation (the document's equations hold for any torque) and substituted for the numerics.
The pin at O holds the disk with the force (R_x, R_y) in disk axes (the third reaction the
document does not need). The mass leaves the disk ("mass fell off the edge") when its distance
from O reaches the disk's radius R_d: a^2 + y^2 <= R_d^2 is a declared condition.

Parameters (the textbook's table 3.2 is not in the document): f_n = 1 Hz, because the document's
table has omega_des = 3.142 rad/s at n = 0.5, so omega_n = 2 pi rad/s; K_p = 10 N m s/rad as the
document says; m = 1 kg, I_g = 1 kg m^2, a = 0.5 m and R_d = 0.8 m are our choice: m a^2 / I_g
= 0.25 couples the mass to the disk enough that the controller visibly damps the mass's motion in
10 s (as the document reports), and with R_d = 0.8 m the mass, spun up from rest, stays on the
disk up to n = 0.95 and falls off at n = 0.99, as in the document's table (that holds for
0.772 m < R_d < 0.820 m at the other values: eme121.chapters.lab2.errata.radius_window()).

Frames: N inertial (N.z up, out of the page); B turns with the disk, B.x along a (from O to the
slot), B.y along the slot.
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Disk, Path, Sketch, Spring, cos, maximum, sin, sqrt
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule
from ...symbolic.mechanics import (
    EquationsOfMotion,
    agreement,
    euler,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

RANGES = {"theta": (-math.pi, math.pi), "y": (-0.8, 0.8), "theta_dot": (-8, 8),
          "y_dot": (-3, 3), "tau": (-20, 20), "theta_ddot": (-10, 10), "y_ddot": (-10, 10)}


def derive() -> Derivation:
    theta, y = me.dynamicsymbols("theta y")
    q = (theta, y)
    m, I_g, a, k = sp.symbols("m I_g a k", positive=True)
    f_n, K_p, omega_des = sp.symbols("f_n K_p omega_des", real=True)
    tau = sp.Symbol("tau", real=True)
    N_, R_x, R_y = sp.symbols("N R_x R_y")  # slot wall on the mass (+b_x), pin on the disk

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (theta, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    O.set_acc(N, 0)
    A = O.locatenew("A", a * B.x)  # foot of a on the slot: the spring is relaxed there
    A.v2pt_theory(O, N, B)
    P = O.locatenew("P", a * B.x + y * B.y)
    # the transfer formulas with the disk frame B: v_P = v_O + omega x r + v_rel and
    # a_P = a_O + alpha x r + omega x (omega x r) + 2 omega x v_rel + a_rel
    P.set_vel(B, y.diff() * B.y)
    P.v1pt_theory(O, N, B)
    P.a1pt_theory(O, N, B)

    spring_on_mass = -k * y * B.y
    wall_on_mass = N_ * B.x
    eq_mass = newton(P, m, wall_on_mass + spring_on_mass, N, [B.x, B.y])  # (1) along a, (2)
    disk = me.RigidBody("disk", O, B, sp.Symbol("M_d", positive=True),
                        (me.inertia(B, 0, 0, I_g), O))
    # the mass's reactions on the disk: -N b_x where the mass touches the wall, +k y b_y where
    # the spring is anchored (on the slot's line: its moment about O is a k y wherever)
    moment = (tau * N.z + P.pos_from(O).cross(-wall_on_mass)
              + A.pos_from(O).cross(-spring_on_mass))
    eq_disk = euler(disk, moment, N, [N.z], about=O)  # (3)
    # the disk's centre does not move: the pin balances the mass's reactions
    eq_pin = newton(O, 0, R_x * B.x + R_y * B.y - wall_on_mass - spring_on_mass, N, [B.x, B.y])
    newton_eom = EquationsOfMotion("Newton-Euler", q, (*eq_mass, *eq_disk, *eq_pin),
                                   reactions=(N_, R_x, R_y))

    bead = me.Particle("mass", P, m)
    bead.potential_energy = sp.Rational(1, 2) * k * y ** 2
    lagrangian = me.Lagrangian(N, disk, bead)
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(B, tau * N.z)], frame=N)

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (ths, ys), (thds, yds), _ = plain_symbols(q)
    kinetic = sp.expand(to_plain(disk.kinetic_energy(N) + bead.kinetic_energy(N), q))
    potential = sp.Rational(1, 2) * k * ys ** 2
    reactions = newton_eom.reaction_forces
    position = to_plain(P.pos_from(O).express(N).to_matrix(N), q)
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=kinetic + potential,
        outputs={
            "N": reactions[N_],
            "R_x": reactions[R_x],
            "R_y": reactions[R_y],
            "tau": tau,
            "power": tau * thds,  # the controller torque's rate of work: dE/dt
            "spring_force": -k * ys,  # on the mass, along the slot
            "radius": sp.sqrt(a ** 2 + ys ** 2),  # distance of the mass from the axis
            "H_O": sp.expand(to_plain(disk.angular_momentum(O, N).dot(N.z)
                                      + bead.angular_momentum(O, N).dot(N.z), q)),
            "x_mass": position[0],
            "y_mass": position[1],
            "kinetic_energy": kinetic,
            "potential_energy": potential,
        },
        symbols={"m": m, "I_g": I_g, "a": a, "k": k, "tau": tau, "N": N_, "K_p": K_p,
                 "omega_des": omega_des, "f_n": f_n},
        substitutions={k: m * (2 * sp.pi * f_n) ** 2, tau: K_p * (omega_des - thds)},
        frames=(N, B),
        points={"O": O, "A": A, "P": P},
        lagrangian=lagrangian,
        extra={
            "acceleration": P.acc(N).express(B),
            "velocity": P.vel(N).express(B),
            "reactions": (N_, R_x, R_y),
            "tau_symbol": tau,
            "moment": moment,
            # the document's state vector x1..x4 (4.2.3), in its order
            "document_states": ("theta", "y", "theta_dot", "y_dot"),
        },
    )


# --- the analysis of the lab, symbolic -----------------------------------------------------------

def constant_speed_equation():
    """The slot equation with the disk held at the constant speed Omega (theta' = Omega,
    theta'' = 0), from the derived Lagrange equation for y: y'' as an expression in y."""
    d = MODEL.derivation
    Omega = sp.Symbol("Omega", positive=True)
    (ths, ys), (thds, yds), (thdds, ydds) = plain_symbols(d.q)
    eq_y = to_plain(d.lagrange.equations[1], d.q).subs({thds: Omega, thdds: 0})
    return Omega, sp.solve(eq_y, ydds)[0]


def constant_speed_frequency():
    """(Omega, omega_n, w): the mass's angular frequency w(Omega) = sqrt(omega_n^2 - Omega^2)
    at the constant disk speed Omega, omega_n^2 = k/m, derived from constant_speed_equation()."""
    Omega, ydd = constant_speed_equation()
    ys = sp.Symbol("y")
    stiffness = sp.simplify(-ydd / ys)  # y'' = -w^2 y
    omega_n = sp.Symbol("omega_n", positive=True)
    d = MODEL.derivation
    w2 = stiffness.subs(d.symbols["k"], d.symbols["m"] * omega_n ** 2)
    return Omega, omega_n, sp.sqrt(sp.expand(w2))


def closed_loop_polynomial():
    """(s, p(s)): the characteristic polynomial of the closed loop linearized about its
    steady spin (y = 0, theta' = omega_des), without the factor s of the cyclic angle theta,
    monic, from the Jacobian of the derived first-order form."""
    d = MODEL.derivation
    fo = d.first_order
    rhs = fo.rhs.subs(d.substitutions)
    (ths, ys), (thds, yds), _ = plain_symbols(d.q)
    wd = d.symbols["omega_des"]
    jac = rhs.jacobian(fo.states).subs({ys: 0, yds: 0, thds: wd})
    s = sp.Symbol("s")
    full = sp.factor(jac.charpoly(s).as_expr())
    cubic = sp.cancel(full / s)
    return s, sp.Poly(sp.expand(cubic), s).monic()


def steady_roots(p, n):
    """The closed loop's roots (1/s) about omega_des = n omega_n: the roots of
    I_g s^3 + K_p s^2 + (I_g + m a^2) lam s + K_p lam, lam = omega_n^2 (1 - n^2)."""
    wn = 2 * math.pi * p["f_n"]
    lam = wn ** 2 * (1 - n ** 2)
    return np.roots([p["I_g"], p["K_p"], (p["I_g"] + p["m"] * p["a"] ** 2) * lam, p["K_p"] * lam])


def rigid_speed(t, p):
    """The disk's speed with the mass held at y = 0 (an infinitely stiff spring): a rigid body
    of inertia I_g + m a^2 under tau = K_p (omega_des - omega), from rest."""
    inertia = p["I_g"] + p["m"] * p["a"] ** 2
    return p["omega_des"] * (1.0 - np.exp(-p["K_p"] * np.asarray(t, float) / inertia))


# --- drawing ------------------------------------------------------------------------------------

#: the disk's rim, (cos, sin) of 121 angles around it
_RIM = list(zip(np.cos(np.linspace(0.0, 2 * math.pi, 121)).tolist(),
                np.sin(np.linspace(0.0, 2 * math.pi, 121)).tolist()))


def draw(t, y, p):
    """The disk, its slot at distance a from the axis, the spring and the mass (traced once:
    see eme121.display.sketch)."""
    theta, s = y[0], y[1]
    R, a = p["R_d"], p["a"]
    c, sn = cos(theta), sin(theta)
    bx, by = (c, sn), (-sn, c)

    def at(u, v=None):  # a bx + u by (+ v bx)
        if v is None:
            return (a * bx[0] + u * by[0], a * bx[1] + u * by[1])
        return (a * bx[0] + u * by[0] + v * bx[0], a * bx[1] + u * by[1] + v * bx[1])

    half = sqrt(maximum(R ** 2 - a ** 2, 0.0))
    rim = [(R * cr, R * sr) for cr, sr in _RIM]
    w = 0.04 * R  # the slot's half width
    slot = [at(u, v) for u, v in ((-half, -w), (half, -w), (half, w), (-half, w), (-half, -w))]
    mass = at(s)
    anchor = at(-half)  # the spring hangs from the slot's lower end
    mark = [(0.0, 0.0), (0.9 * R * bx[0], 0.9 * R * bx[1])]  # a radius painted on the disk
    return [
        Path("disk", rim, color="#7f8c8d", width=2.0),
        Path("mark", mark, color="#bdc3c7", width=1.0),
        Path("slot", slot, color="#2c3e50", width=1.5),
        Spring("spring", anchor, mass, color="#27ae60", coils=10, spring_width=0.6 * w),
        Disk("axis", (0.0, 0.0), 0.03 * R, color="#000000"),
        Disk("mass", mass, 0.06 * R, color="#c0392b"),
    ]


PARAM_RULES = (
    ParamRule("a < R_d", "the slot must cross the disk: its offset a is less than the disk's "
                         "radius"),
)


OMEGA_N = 2 * math.pi * 1.0  # rad/s at the default f_n = 1 Hz

MODEL = Model(
    id="lab2",
    title="Disk with an offset slot, a mass on a spring and a speed controller",
    section="4.2",
    params=[
        Param("m", 1.0, "kg", "mass of the particle in the slot", low=0.0),
        Param("I_g", 1.0, "kg m^2", "moment of inertia of the disk about its axis", low=0.0),
        Param("a", 0.5, "m", "offset of the slot from the axis (length of the vector a)",
              low=0.0),
        Param("f_n", 1.0, "Hz", "spring-mass frequency, k = m (2 pi f_n)^2", low=0.0,
              high=1.0e4, strict_high=False),
        Param("K_p", 10.0, "N m s/rad", "gain of the speed controller, tau = K_p (omega_des - "
              "omega); 0 leaves the disk free", low=0.0, high=1.0e4, strict_low=False,
              strict_high=False),
        Param("omega_des", 0.5 * OMEGA_N, "rad/s", "set speed of the controller (n omega_n)",
              low=-1.0e3, high=1.0e3, strict_low=False, strict_high=False),
        Param("R_d", 0.8, "m", "radius of the disk (the mass falls off at a^2 + y^2 = R_d^2)",
              low=0.0),
    ],
    initial=[
        Param("theta0", 0.0, "rad", "initial disk angle theta(0)"),
        Param("y0", 0.0, "m", "initial position y(0) of the mass along the slot"),
        Param("theta_dot0", 0.0, "rad/s", "initial disk speed theta'(0)"),
        Param("y_dot0", 0.0, "m/s", "initial rate y'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    param_rules=PARAM_RULES,
    conditions=(
        Condition("falls off", "a**2 + y**2 <= R_d**2",
                  "the slot ends at the disk's rim: where the mass's distance from the axis "
                  "reaches R_d it leaves the disk (the document's 'mass fell off the edge')",
                  example=Example(10.0, params={"omega_des": 0.99 * OMEGA_N})),
    ),
    display={
        "theta": Display("disk angle theta", 180.0 / math.pi, "deg"),
        "y": Display("mass position y", 1000.0, "mm"),
        "theta_dot": Display("disk speed omega", 1.0, "rad/s"),
        "y_dot": Display("y'", 1.0, "m/s"),
        "N": Display("slot wall force N", 1.0, "N"),
        "R_x": Display("pin force R_x (along a)", 1.0, "N"),
        "R_y": Display("pin force R_y (along the slot)", 1.0, "N"),
        "tau": Display("controller torque tau", 1.0, "N m"),
        "power": Display("controller power tau omega", 1.0, "W"),
        "spring_force": Display("spring force on the mass", 1.0, "N"),
        "radius": Display("distance of the mass from the axis", 1.0, "m"),
        "H_O": Display("angular momentum about O", 1.0, "kg m^2/s"),
        "x_mass": Display("mass x", 1.0, "m"),
        "y_mass": Display("mass y (inertial)", 1.0, "m"),
    },
)
