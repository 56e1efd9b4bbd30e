"""Lab 1 (document 4.1): the spring pendulum.

A particle of mass m hangs from a fixed pivot O on a massless linear spring of natural length l0
and stiffness k = m (2 pi f)^2 (f is the frequency of the mass bouncing on the spring alone).
Coordinates, as in the document: r, the distance from O to the mass (measured from the spring's
anchor, not from static equilibrium), and theta, the angle of the spring from the downward
vertical, counter-clockwise positive.

Frames: N is inertial with N.x pointing down (along gravity), N.y to the right and N.z out of
the page; A turns with the spring, A.x along it from O to the mass and A.y the direction of
increasing theta.
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Sketch, Spring, cos, sin
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Example, Model, Param, StateLimit
from ...symbolic.mechanics import (
    EquationsOfMotion,
    agreement,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

G = 9.8  # the document's value (MATLAB: data.g = 9.8)
RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "r_dot": (-3, 3)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    r, theta = me.dynamicsymbols("r theta")
    m, k, g, l0, f = sp.symbols("m k g l0 f", positive=True)
    q = (r, theta)

    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", r * A.x)
    # The transfer formulas with the moving frame A: V_P = V_O + omega x r + V_rel, and
    # a_P = a_O + alpha x r + omega x (omega x r) + 2 omega x V_rel + a_rel.
    P.set_vel(A, r.diff() * A.x)
    P.v1pt_theory(O, N, A)
    P.a1pt_theory(O, N, A)

    tension = k * (r - l0)
    force = m * g * N.x - tension * A.x
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(newton(P, m, force, N, [A.x, A.y])))

    bob = me.Particle("bob", P, m)
    bob.potential_energy = -m * g * r * sp.cos(theta) + sp.Rational(1, 2) * k * (r - l0) ** 2
    lagrange_eom = lagrange(me.Lagrangian(N, bob), q)

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)
    energy = to_plain(bob.kinetic_energy(N) + bob.potential_energy, q)
    (rs, ths), _, _ = plain_symbols(q)
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=sp.simplify(energy),
        outputs={
            "tension": to_plain(tension, q),
            "x": rs * sp.sin(ths),
            "y": -rs * sp.cos(ths),
        },
        symbols={"m": m, "k": k, "g": g, "l0": l0, "f": f},
        substitutions={k: m * (2 * sp.pi * f) ** 2},
        frames=(N, A),
        points={"O": O, "P": P},
        lagrangian=me.Lagrangian(N, bob),
        extra={
            "acceleration": P.acc(N).express(A),
            # the document's state vector x1..x4 (4.1.3), in its order
            "document_states": ("r", "r_dot", "theta", "theta_dot"),
        },
    )


def draw(t, y, p):
    """The spring from the pivot to the bob (traced once: see eme121.display.sketch)."""
    r, theta = y[0], y[1]
    bob = (r * sin(theta), -r * cos(theta))
    size = 0.08 * p["l0"]
    return [
        Spring("spring", (0.0, 0.0), bob, color="#2c3e50", coils=12, spring_width=size),
        Disk("pivot", (0.0, 0.0), 0.25 * size, color="#000000"),
        Disk("bob", bob, size, color="#c0392b"),
    ]


def rigid_pendulum_period(length, g, amplitude):
    """Exact period of a rigid pendulum released from rest at ``amplitude`` (rad):
    T = 4 sqrt(l/g) K(sin^2(amplitude/2)), K the complete elliptic integral (parameter m)."""
    from scipy.special import ellipk  # here: simulating lab 1 needs no scipy

    return 4.0 * math.sqrt(length / g) * float(ellipk(math.sin(amplitude / 2.0) ** 2))


MODEL = Model(
    id="lab1",
    title="Spring pendulum",
    section="4.1",
    params=[
        Param("m", 5.0, "kg", "mass of the bob", low=0.0),
        Param(
            "f", 1.0, "Hz", "spring-mass frequency, k = m (2 pi f)^2", low=0.0,
            high=1.0e4, strict_high=False,
        ),
        Param("l0", 1.0, "m", "natural length of the spring", low=0.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
    ],
    initial=[
        Param("r0", 1.0, "m", "initial length r(0)", low=0.0),
        Param("theta0", math.radians(45.0), "rad", "initial angle theta(0)",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("r_dot0", 0.0, "m/s", "initial rate r'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    display={
        "r": Display("length r", 1.0, "m"),
        "theta": Display("angle theta", 180.0 / math.pi, "deg"),
        "r_dot": Display("r'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "tension": Display("spring tension", 1.0, "N"),
    },
    # theta'' carries 1/r: at r = 0 the mass is at the pivot and the equations are singular.
    limits=(StateLimit("r", low=0.0, guard=1e-3, why="the mass reaches the pivot, where theta "
                       "is undefined and theta'' has 1/r",
                       example=Example(2.0, initial={"theta0": 0.0, "r_dot0": -8.0})),),
)
