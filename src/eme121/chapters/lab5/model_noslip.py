"""Lab 5 (document 4.5), "Part A. Extra": the car trailer without tire side slip.

The same car, hitch and trailer as :mod:`eme121.chapters.lab5.model_slip` (its docstring gives the
geometry and which printed expression fixed each part of it), with the tire force no longer a
function of a slip angle: the axle Q cannot move sideways (v_Q . B.y = 0, the document's
"V = b r"), a nonholonomic constraint whose reaction is the tire side force F_t.

Newton-Euler: F = m a_G along N.x, N.y, Euler's equation about G, and the constraint
differentiated once, with the reactions F_h (hitch, along N.x) and F_t (tire, along B.y) as
unknowns. Lagrange: T - V with the constraint and one multiplier (LagrangesMethod). On the
constraint manifold the motion is described by the document's three states (r, theta, delta)
(eqs. (1B)-(3B)): r = theta', delta' = -(U sin(theta) + L r)/cos(theta).

The tire force does no work (Q has no velocity along it): dE/dt with E = T + k delta^2/2 is the
power F_h U of the hitch pull alone.
"""
from __future__ import annotations

import math

from ...display.sketch import Sketch
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Example, Model, Param, StateLimit
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
    trig_canonical,
)
from .model_slip import draw_trailer, handout_params, kinematics, substitutions

RANGES = {"theta": (-0.5, 0.5), "delta": (-0.2, 0.2), "theta_dot": (-0.5, 0.5),
          "delta_dot": (-1.0, 1.0), "r": (-0.5, 0.5), "U": (5.0, 30.0)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me

    s, q, N, B, pts, trailer = kinematics()
    theta, delta = q
    F_h, F_t = sp.symbols("F_h F_t")
    m, I, a, b, k, U = (s[n] for n in ("m", "I", "a", "b", "k", "U"))
    G, Q = pts["G"], pts["Q"]
    t = sp.Symbol("t")

    no_slip = Q.vel(N).dot(B.y)  # the axle's side velocity, = V - b r
    hitch = F_h * N.x + k * delta * N.y
    tire = F_t * B.y
    newton_eqs = newton(G, m, hitch + tire, N, [N.x, N.y])
    moment = (a * B.x).cross(hitch) + (-b * B.x).cross(tire)
    euler_eqs = euler(trailer, moment, N, [B.z])
    newton_eom = EquationsOfMotion(
        "Newton-Euler", q, tuple(newton_eqs + euler_eqs + [sp.expand(sp.diff(no_slip, t))]),
        reactions=(F_h, F_t), solver="trig-rational")

    trailer.potential_energy = k * delta ** 2 / 2
    lagrangian = me.Lagrangian(N, trailer)
    lam = sp.Symbol("lambda_t")
    lagrange_eom = lagrange(lagrangian, q, frame=N, nonholonomic=[no_slip], multipliers=[lam])
    lagrange_eom = lagrange_eom.with_solver("trig-rational")
    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (th, de), (thd, ded), _ = plain_symbols(q)
    r = sp.Symbol("r")
    side = to_plain(no_slip, q)
    delta_dot = sp.solve(sp.Eq(side, 0), ded)[0].subs(thd, r)
    on_manifold = {thd: r, ded: delta_dot}
    acc = newton_eom.solution
    r_dot = trig_canonical(acc[sp.Symbol("theta_ddot")].subs(on_manifold))
    f_h = trig_canonical(acc[F_h].subs(on_manifold))
    f_t = trig_canonical(acc[F_t].subs(on_manifold))
    u = trig_canonical(to_plain(G.vel(N).dot(B.x), q).subs(on_manifold))
    kinetic = trig_canonical(to_plain(trailer.kinetic_energy(N), q).subs(on_manifold))
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=FirstOrder(states=(r, th, de),
                               rhs=sp.Matrix([r_dot, r, trig_canonical(delta_dot)])),
        energy=kinetic + k * de ** 2 / 2,
        outputs={"F_t": f_t, "F_h": f_h, "V": b * r, "u": u, "hitch_force": k * de,
                 "power": f_h * U},
        symbols={**s, "F_h": F_h, "F_t": F_t, "r": r, "theta": th, "delta_s": de, "delta": de,
                 "I_g": I, "V": sp.Symbol("V")},
        substitutions=substitutions(s),
        frames=(N, B),
        points=pts,
        lagrangian=lagrangian,
        extra={"document_states": ("r", "theta", "delta"), "no_slip": no_slip,
               "lagrange_multipliers": (lam,), "on_manifold": on_manifold},
    )


def draw(t, y, p):
    return draw_trailer(y[1], y[2], p)


MODEL = Model(
    id="lab5_noslip",
    title="Car trailer without tire slip",
    section="4.5",
    params=handout_params(),
    initial=[
        Param("r0", 0.0, "rad/s", "initial yaw rate", low=-5.0, high=5.0),
        Param("theta0", math.radians(2.0), "rad", "initial heading of the trailer",
              low=-math.pi / 2, high=math.pi / 2),
        Param("delta0", 0.0, "m", "initial hitch spring deflection", low=-1.0, high=1.0),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    display={
        "r": Display("yaw rate r", 180 / math.pi, "deg/s"),
        "theta": Display("heading theta", 180 / math.pi, "deg"),
        "delta": Display("hitch spring deflection", 1000.0, "mm"),
        "F_t": Display("tire side force", 1.0, "N"), "F_h": Display("hitch pull F_h", 1.0, "N"),
    },
    limits=(StateLimit("theta", low=-math.pi / 2, high=math.pi / 2, guard=0.05,
                       why="the trailer stands across the road (jackknife): delta' has "
                           "1/cos(theta)",
                       example=Example(30.0, params={"gain": 1.3})),),
)
