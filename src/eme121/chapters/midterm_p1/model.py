"""Midterm problem 1 (document 2.1.1-2.1.3, key in 2.2): a cart on a semicircular guide with a
pendulum pinned to it.

A cart of mass m_c rolls without slip on top of a semicircular guide of radius R and stays on
it; the angle theta, from the inertial upward vertical through the guide's centre O, locates
it. A pendulum of length L and mass m is pinned without friction to the cart; phi is the angle
of the rod measured RELATIVE to theta (from the guide's outward radius through the cart).

The figure is missing; the geometry is read off the document's own expressions:

- the cart's centre moves on a circle of radius R (its radial equation (3) has the centripetal
  term R theta'^2), and it goes downhill as theta grows (the tangential gravity term of (4) is
  +m_c g sin theta);
- the pendulum stands OUTWARD, away from O (an inverted pendulum on the cart): at phi = 0 the
  mass is at R + L from O, the velocity of 2.1.2 is R theta' + L(theta' + phi'), and equations
  (1)-(4) all hold for this geometry (for a pendulum hanging inward, eqs. (1) and (2) would
  have the opposite sign of their L terms);
- T is the force along the rod, positive when the rod PUSHES (compression): the cart's
  equations (3)-(4) have -T cos(phi), -T sin(phi), and the document's solved T is m g for the
  upright pendulum at rest. The document calls it the rod's tension; with this geometry it is
  the compressive rod force. N is the guide's normal force on the cart, positive outward.

The cart is a particle (the document gives it no moment of inertia): its wheels are massless
and turn freely, so rolling without slip transmits no tangential force (the document's eq. (4)
has none). The cart leaves the guide when N reaches zero; the model's equations hold only
while N >= 0: the model declares that condition, and every simulation stops (or raises) there.

Frames: I is inertial with I.x to the right and I.y up; A turns with the cart (clockwise by
theta): A.y is the outward radius through the cart, A.x the tangent in the direction of
increasing theta. B turns with the rod (clockwise by theta + phi): B.y along the rod from the
cart to the mass, B.x perpendicular to it, in the direction of increasing theta + phi.
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Disk, Path, Sketch, cos, sin
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, StateLimit
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

G = 9.81  # standard gravity to three figures (the exam gives no number)

RANGES = {"theta": (-1.2, 1.2), "phi": (-math.pi, math.pi), "theta_dot": (-3, 3),
          "phi_dot": (-3, 3)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    theta, phi = me.dynamicsymbols("theta phi")
    m_c, m, R, L, g = sp.symbols("m_c m R L g", positive=True)
    T, N = sp.symbols("T N")  # rod force (positive in compression), normal force on the cart
    q = (theta, phi)

    I = me.ReferenceFrame("I")  # noqa: E741 (inertial)
    A = I.orientnew("A", "Axis", (-theta, I.z))  # cart frame, clockwise by theta
    B = A.orientnew("B", "Axis", (-phi, A.z))  # rod frame, clockwise by phi relative to A
    O = me.Point("O")
    O.set_vel(I, 0)
    C = O.locatenew("C", R * A.y)  # the cart, on the guide
    P = C.locatenew("P", L * B.y)  # the pendulum's mass
    # Transfer formulas. The cart is fixed in A, which turns about the fixed O:
    # v_C = v_O + omega_A x r_C/O, a_C = a_O + alpha_A x r + omega_A x (omega_A x r).
    C.v2pt_theory(O, I, A)
    C.a2pt_theory(O, I, A)
    # The mass is fixed in B (v_rel = a_rel = 0, the rod does not stretch), with C as base:
    # v_P = v_C + omega_B x r_P/C, a_P = a_C + alpha_B x r + omega_B x (omega_B x r).
    P.v2pt_theory(C, I, B)
    P.a2pt_theory(C, I, B)

    weight_c = -m_c * g * I.y
    weight_p = -m * g * I.y
    on_cart = N * A.y - T * B.y + weight_c  # the rod pushes the cart away from the mass
    on_mass = T * B.y + weight_p
    equations = (
        *newton(P, m, on_mass, I, [B.y, B.x]),  # the document's (1) along the rod, (2) across
        *newton(C, m_c, on_cart, I, [A.y, A.x]),  # (3) radial, (4) tangential
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, equations, reactions=(T, N))

    cart = me.Particle("cart", C, m_c)
    bob = me.Particle("bob", P, m)
    height_c = C.pos_from(O).dot(I.y)
    height_p = P.pos_from(O).dot(I.y)
    cart.potential_energy = m_c * g * height_c
    bob.potential_energy = m * g * height_p
    # N and T do no work (N is normal to the cart's path; T is internal to cart + pendulum)
    lagrange_eom = lagrange(me.Lagrangian(I, cart, bob), q)

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # The solved accelerations and reactions in a compact form (the Mathematica layout of
    # 2.1.3 for theta'', N and T; eq. (2) solved for phi''), proved equal to the solution of the
    # Newton-Euler equations. The compact form keeps the numerics and the errata checks small.
    (ths, phs), (thds, phds), _ = plain_symbols(q)
    denominator = m * sp.sin(phs) ** 2 + m_c
    spin = (thds + phds) ** 2
    numerator = (g * (m + 2 * m_c) * sp.sin(ths) - g * m * sp.sin(ths + 2 * phs)
                 + 2 * L * m * sp.sin(phs) * spin + m * R * thds ** 2 * sp.sin(2 * phs))
    theta_ddot = numerator / (2 * R * denominator)
    phi_ddot = ((g * sp.sin(ths + phs) - R * thds ** 2 * sp.sin(phs)) / L
                - (1 + R * sp.cos(phs) / L) * theta_ddot)
    compact = {
        "theta_ddot": theta_ddot,
        "phi_ddot": phi_ddot,
        "T": m * m_c * (sp.cos(phs) * (g * sp.cos(ths) - R * thds ** 2) - L * spin) / denominator,
        "N": m_c * ((m + m_c) * (g * sp.cos(ths) - R * thds ** 2)
                    - L * m * sp.cos(phs) * spin) / denominator,
    }
    for name, expr in compact.items():
        if sp.simplify(expr - newton_eom.solution[sp.Symbol(name)]) != 0:
            raise AssertionError(f"the compact {name} differs from the Newton-Euler solution")
    fo = first_order(newton_eom)
    fo = FirstOrder(states=fo.states, rhs=sp.Matrix([thds, phds, theta_ddot, phi_ddot]))
    energy = to_plain(cart.kinetic_energy(I) + bob.kinetic_energy(I)
                      + cart.potential_energy + bob.potential_energy, q)

    x_c, y_c = R * sp.sin(ths), R * sp.cos(ths)
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=sp.simplify(energy),
        outputs={
            "N": compact["N"],
            "T": compact["T"],
            "x_cart": x_c,
            "y_cart": y_c,
            "x": x_c + L * sp.sin(ths + phs),
            "y": y_c + L * sp.cos(ths + phs),
        },
        # the document writes M (2.1.3) or m_c (key) for the cart, m or m_p for the pendulum
        symbols={"m_c": m_c, "M": m_c, "m": m, "m_p": m, "R": R, "L": L, "g": g},
        frames=(I, A, B),
        points={"O": O, "C": C, "P": P},
        lagrangian=me.Lagrangian(I, cart, bob),
        extra={
            "cart_acceleration": C.acc(I).express(A),
            "velocity": P.vel(I),
            "acceleration": P.acc(I),
            "forces": {"cart": on_cart, "mass": on_mass},
            "reactions": (T, N),
            "compact": compact,
            # the document's state vector x1..x4 (2.1.3), in its order
            "document_states": ("theta", "phi", "theta_dot", "phi_dot"),
        },
    )


# --- drawing ---------------------------------------------------------------------------------

# the guide's half circle, angles from the top: constants
_GUIDE = np.linspace(-math.pi / 2, math.pi / 2, 61)
_GUIDE_SIN, _GUIDE_COS = np.sin(_GUIDE).tolist(), np.cos(_GUIDE).tolist()


def draw(t, y, p):
    """The half-disk guide, the cart riding on it, the rod and the bob (traced once: see
    eme121.display.sketch)."""
    theta, phi = y[0], y[1]
    R, L = p["R"], p["L"]
    h = 0.06 * R  # the cart is drawn as a small box whose centre rides on the circle of radius R
    surface = R - h  # the guide's surface, just under the cart (the model neglects the cart's size)
    guide = [(surface * si, surface * co) for si, co in zip(_GUIDE_SIN, _GUIDE_COS)]
    guide.append((-surface, 0.0))  # close along the base: a half disk
    e_r = (sin(theta), cos(theta))
    e_t = (cos(theta), -sin(theta))
    cart = (R * e_r[0], R * e_r[1])
    box = [(cart[0] + h * (a * e_t[0] + b * e_r[0]), cart[1] + h * (a * e_t[1] + b * e_r[1]))
           for a, b in ((-1.5, -1), (1.5, -1), (1.5, 1), (-1.5, 1), (-1.5, -1))]
    bob = (cart[0] + L * sin(theta + phi), cart[1] + L * cos(theta + phi))
    return [
        Path("guide", guide, color="#7f8c8d", width=2.0),
        Path("cart", box, color="#2c3e50", width=2.0),
        Path("rod", [cart, bob], color="#34495e", width=2.0),
        Disk("pin", cart, 0.25 * h, color="#000000"),
        Disk("bob", bob, 0.8 * h, color="#c0392b"),
    ]


MODEL = Model(
    id="midterm_p1",
    title="Cart on a semicircular guide with a pendulum",
    section="2.1.1-2.1.3, 2.2",
    params=[
        Param("m_c", 1.0, "kg", "mass of the cart", low=0.0),
        Param("m", 0.25, "kg", "mass of the pendulum", low=0.0),
        Param("R", 0.5, "m", "radius of the cart's path on the guide", low=0.0),
        Param("L", 0.2, "m", "length of the pendulum", low=0.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
    ],
    initial=[
        Param("theta0", math.radians(5.0), "rad", "initial cart angle theta(0)",
              low=-math.pi / 2, high=math.pi / 2),
        Param("phi0", 0.0, "rad", "initial pendulum angle phi(0), relative to theta",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
        Param("phi_dot0", 0.0, "rad/s", "initial rate phi'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    conditions=(
        Condition("leaves guide", "N >= 0", "the guide can only push: where N reaches zero the "
                  "cart lifts off and the model's equations stop holding",
                  example=Example(5.0)),
    ),
    display={
        "theta": Display("cart angle theta", 180.0 / math.pi, "deg"),
        "phi": Display("pendulum angle phi", 180.0 / math.pi, "deg"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "phi_dot": Display("phi'", 180.0 / math.pi, "deg/s"),
        "N": Display("normal force N", 1.0, "N"),
        "T": Display("rod force T (compression)", 1.0, "N"),
        "x": Display("bob x", 1.0, "m"),
        "y": Display("bob y", 1.0, "m"),
    },
    # the guide is a semicircle: its ends are at theta = +-90 deg
    limits=(StateLimit("theta", low=-math.pi / 2, high=math.pi / 2,
                       why="the cart reaches the end of the semicircular guide"),),
    # (on top of the guide N falls to zero before theta reaches 90 deg: "leaves guide" fires
    # first; the limit guards the initial state and the drawing)
)
