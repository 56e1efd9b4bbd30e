"""Lab 3 (document 4.3), the exact rigid-rod slider-crank: one degree of freedom.

The same flywheel, crank, rod and piston as :mod:`eme121.chapters.lab3.model` (same geometry, frames and
parameters), with the piston pinned to the rod end: x = f(theta) exactly. The coordinate is
theta; the rod force S (compression), the wall's normal force on the piston N_P and the bearing
reactions O_x, O_y are the Newton-Euler reactions. It is the limit the virtual-spring model
approaches as k grows (the chapter measures how fast).
"""
from __future__ import annotations

import math

from ...display.sketch import Sketch, cos, sin, sqrt
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Model, Param
from ...symbolic.mechanics import agreement, euler, first_order, lagrange, plain_symbols, to_plain
from .model import (
    PARAM_RULES,
    RPM,
    THETA0,
    TORQUE_CUT,
    G,
    RootEquations,
    crank_kinematics,
    crank_params,
    drive_params,
)
from .model import draw as _draw_spring

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "R": (0.2, 0.6), "L": (1.0, 2.0)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me

    theta = me.dynamicsymbols("theta")
    q = (theta,)
    t = me.dynamicsymbols._t
    I, m, R, L, tau0, M = sp.symbols("I m R L tau0 M", positive=True)
    S, N_P, O_x, O_y = sp.symbols("S N_P O_x O_y")

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (-theta, N.z))
    B.set_ang_vel(N, -theta.diff(t) * N.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", R * sp.sin(theta) * N.x + R * sp.cos(theta) * N.y)
    C.set_vel(N, C.pos_from(O).dt(N))
    f, fp = crank_kinematics(R, L, theta)
    P = O.locatenew("P", f * N.x)
    P.set_vel(N, P.pos_from(O).dt(N))
    P.set_acc(N, P.vel(N).dt(N))

    u = P.pos_from(C) / L  # rod direction, C to P; S is the rod's compression
    fly = me.RigidBody("flywheel", O, B, M, (me.inertia(B, 0, 0, I), O))
    on_C = -S * u
    eqs = []
    eqs += euler(fly, C.pos_from(O).cross(on_C) - tau0 * N.z, N, [N.z], about=O)
    eqs += [sp.expand((O_x * N.x + O_y * N.y + on_C).dot(e)) for e in (N.x, N.y)]
    residual = S * u + N_P * N.y - m * P.acc(N)
    eqs += [sp.expand(residual.dot(e)) for e in (N.x, N.y)]
    newton_eom = RootEquations("Newton-Euler", q, tuple(eqs), reactions=(O_x, O_y, S, N_P))

    piston = me.Particle("piston", P, m)
    lag = me.Lagrangian(N, fly, piston)
    lagrange_eom = RootEquations.of(lagrange(lag, q, forcelist=[(B, -tau0 * N.z)], frame=N))

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)
    fo = first_order(newton_eom)
    (ths,), (thd,), _ = plain_symbols(q)
    fps = to_plain(fp, q)
    energy = sp.Rational(1, 2) * (I + m * fps**2) * thd**2
    theta_ddot = fo.rhs[1]
    fpp = sp.diff(fps, ths)
    x_ddot = fpp * thd**2 + fps * theta_ddot
    reac = newton_eom.reaction_forces
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=energy,
        outputs={
            "x": to_plain(f, q),
            "x_dot": fps * thd,
            "F_piston": m * x_ddot,
            "a_g": x_ddot / G,
            "rpm": thd / RPM,
            "S": reac[S],
            "N_P": reac[N_P],
            "tau": tau0,
            "power": tau0 * thd,
        },
        symbols={"I": I, "m": m, "R": R, "L": L, "tau": tau0, "M": M},
        substitutions={I: M * R**2 / 2},
        frames=(N, B),
        points={"O": O, "C": C, "P": P},
        lagrangian=lag,
        extra={"f": to_plain(f, q), "f_prime": fps, "f_second": fpp},
    )


def draw(t, y, p):
    """Lab 3's drawing with the piston where the rigid rod puts it, x = f(theta) (traced once:
    see eme121.display.sketch)."""
    theta = y[0]
    x = p["R"] * sin(theta) + sqrt(p["L"] ** 2 - p["R"] ** 2 * cos(theta) ** 2)
    return _draw_spring(t, [theta, x], p)


MODEL = Model(
    id="lab3_rigid",
    title="Slider-crank, rigid rod (exact)",
    section="4.3",
    params=crank_params() + drive_params(),
    initial=[
        Param("theta0", THETA0, "rad", "initial crank angle (the program's (pi/2)/180)",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("theta_dot0", 0.0, "rad/s", "initial crank speed"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    param_rules=PARAM_RULES,
    switches=(TORQUE_CUT,),
    sample_ranges=RANGES,
    power="power",
    display={
        "theta": Display("crank angle", 180.0 / math.pi, "deg"),
        "theta_dot": Display("crank speed", 60 / (2 * math.pi), "rpm"),
        "F_piston": Display("force on piston", 1.0, "N"),
        "a_g": Display("piston acceleration", 1.0, "g"),
    },
)
