"""Final exam problem 3 (document 2.3.3): the shopping cart going backwards, no side slip at the
fixed wheels.

The cart is a rigid body of mass m and yaw inertia I3 about its centre of mass G, moving on the
ground. As in the document, the body axis B.x points in the direction of travel when U > 0, which is
the cart's *rearward* direction, so the fixed (non-castering) wheels, whose axle is a distance b
from G along B.x, lead. Castering front wheels carry no side force. The pusher holds the speed
along B.x at U0 with a longitudinal force X_p through G (the handle is on the centre line).

Coordinates q = (X, Y, psi): G's position on the ground and the yaw angle. Two nonholonomic
constraints: no side slip at the fixed axle (its velocity has no B.y component) and U = U0. Their
reactions are the lateral tyre force Y_r at the axle and the pusher's force X_p.

Newton-Euler: F = m a_G resolved in body axes, and Euler's equation about G, with the reactions
as unknowns and the constraints differentiated once; Lagrange: LagrangesMethod with the two
constraints and their multipliers. The motion then lives on the constraint manifold, described by
(X, Y, psi, r) with r = psi' the yaw rate (the document's symbol).
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, rotate
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Model, Param
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

LENGTH, WIDTH = 0.9, 0.55  # drawing only: a typical supermarket cart, m
RANGES = {"psi": (-math.pi, math.pi), "U0": (-2.0, 2.0)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    X, Y, psi = me.dynamicsymbols("X Y psi")
    m, I3, b, U0 = sp.symbols("m I_3 b U0", real=True)
    Y_r, X_p = sp.symbols("Y_r X_p")
    t = sp.Symbol("t")  # dynamicsymbols' time symbol
    q = (X, Y, psi)

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (psi, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", X * N.x + Y * N.y)
    G.set_vel(N, X.diff() * N.x + Y.diff() * N.y)
    axle = G.locatenew("A", b * B.x)
    axle.v2pt_theory(G, N, B)  # V_A = V_G + omega x r_GA (transfer formula, A and G on one body)
    cart = me.RigidBody("cart", G, B, m, (me.inertia(B, 0, 0, I3), G))

    no_slip = axle.vel(N).dot(B.y)  # = V + b r in body components
    hold_speed = G.vel(N).dot(B.x) - U0

    newton_eqs = newton(G, m, Y_r * B.y + X_p * B.x, N, [B.x, B.y])
    euler_eqs = euler(cart, b * Y_r * B.z, N, [B.z])  # the tyre force at the axle: moment b Y_r
    constraint_rates = [sp.expand(sp.diff(c, t)) for c in (no_slip, hold_speed)]
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(newton_eqs + euler_eqs + constraint_rates),
                                   reactions=(Y_r, X_p))

    lam_slip, lam_push = sp.symbols("lambda_slip lambda_push")
    lagrange_eom = lagrange(me.Lagrangian(N, cart), q, frame=N, nonholonomic=[no_slip, hold_speed],
                            multipliers=[lam_slip, lam_push])
    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # on the constraint manifold: G's velocity from U0 and V = -b r
    r = sp.Symbol("r")
    (Xs, Ys, ps), _, _ = plain_symbols(q)
    V = -b * r
    xdot = U0 * sp.cos(ps) - V * sp.sin(ps)
    ydot = U0 * sp.sin(ps) + V * sp.cos(ps)
    on_manifold = {sp.Symbol("X_dot"): xdot, sp.Symbol("Y_dot"): ydot, sp.Symbol("psi_dot"): r}
    r_dot = sp.simplify(newton_eom.accelerations[2].subs(on_manifold))
    reactions = {str(k): sp.simplify(v.subs(on_manifold)) for k, v in newton_eom.reaction_forces.items()}
    kinetic = sp.simplify(to_plain(cart.kinetic_energy(N), q).subs(on_manifold))

    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=FirstOrder(states=(Xs, Ys, ps, r), rhs=sp.Matrix([xdot, ydot, r, r_dot])),
        energy=kinetic,
        outputs={"Y_r": reactions["Y_r"], "X_p": reactions["X_p"], "V": V,
                 "pusher_power": reactions["X_p"] * U0},
        symbols={"m": m, "I_3": I3, "b": b, "U_0": U0, "Y_r": Y_r, "r": r},
        frames=(N, B),
        points={"G": G, "axle": axle},
        lagrangian=me.Lagrangian(N, cart),
        extra={"no_slip": no_slip,
               "lagrange_multipliers": (lam_slip, lam_push), "on_manifold": on_manifold},
    )


def draw(t, y, p):
    """The basket, the fixed-wheel axle, the handle and G, turned by psi about G (traced once:
    see eme121.display.sketch)."""
    x, yy, psi = y[0], y[1], y[2]

    def world(points):
        return rotate(points, psi, (x, yy))

    # G at the origin of the body; +B.x is the direction of travel (the cart's rear)
    half_l, half_w = LENGTH / 2, WIDTH / 2
    body = [(-half_l, -half_w), (half_l, -half_w), (half_l, half_w), (-half_l, half_w), (-half_l, -half_w)]
    b = p["b"]
    return [
        Path("basket", world(body), color="#2c3e50", width=2.0),
        Path("fixed_axle", world([(b, -half_w - 0.05), (b, half_w + 0.05)]), color="#c0392b", width=3.0),
        Path("handle", world([(-half_l - 0.1, -half_w * 0.8), (-half_l - 0.1, half_w * 0.8)]),
             color="#7f8c8d", width=2.0),
        Disk("G", world([(0.0, 0.0)])[0], 0.03, color="#000000"),
    ]


def yaw_eigenvalue():
    """The eigenvalue of the yaw equation r' = s r, taken from the derived first-order form."""
    d = MODEL.derivation
    return sp.simplify(sp.diff(d.first_order.rhs[3], d.symbols["r"]))


MODEL = Model(
    id="final_p3",
    title="Shopping cart going backwards",
    section="2.3.3",
    params=[
        Param("m", 15.0, "kg", "mass of the cart", low=0.0),
        Param("I_3", 1.4, "kg m^2", "yaw moment of inertia about G", low=0.0),
        Param("b", 0.35, "m", "distance from G to the fixed-wheel axle, along +x (the direction of travel for U0 > 0)",
              low=0.0),
        Param("U0", 1.0, "m/s", "speed along +x held by the pusher (> 0: fixed wheels lead, the document's case)",
              low=-5.0, high=5.0, strict_low=False, strict_high=False),
    ],
    initial=[
        Param("X0", 0.0, "m", "initial position of G, X"),
        Param("Y0", 0.0, "m", "initial position of G, Y"),
        Param("psi0", 0.0, "rad", "initial yaw angle", low=-math.pi, high=math.pi,
              strict_low=False, strict_high=False),
        Param("r0", 0.05, "rad/s", "initial yaw rate (the disturbance)", low=-10.0, high=10.0),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="pusher_power",  # the pusher holds U: its power is dE/dt (the side force does no work)
    display={
        "X": Display("X", 1.0, "m"), "Y": Display("Y", 1.0, "m"),
        "psi": Display("yaw angle psi", 180.0 / math.pi, "deg"),
        "r": Display("yaw rate r", 180.0 / math.pi, "deg/s"),
        "Y_r": Display("tyre side force Y_r", 1.0, "N"), "X_p": Display("pusher force X_p", 1.0, "N"),
    },
)
