"""Homework problem 3 (document 3.1.3, 3.2.4; keys in 3.1.6 and 3.2.7): a spring pendulum on a
cart. A cart of mass M rolls on level ground, held by a spring k (relaxed at x = 0) and pushed
by a prescribed force F(t); a particle of mass m hangs from a pivot on the cart on a massless
spring of stiffness k_p and natural length l0. Three degrees of freedom: x (the cart), r (the
length of the pendulum spring, from the pivot) and theta (its angle).

The figure is missing; the geometry is read off the document's own expressions:

- theta is measured from the DOWNWARD vertical and the mass is at x + r sin(theta) horizontally:
  the radial equation (2) of 3.1.3 and the key's second line have +x'' sin(theta) and gravity
  +mg cos(theta) outward along the spring, the transverse equation (3) has +x'' cos(theta) and
  -mg sin(theta); the kinetic energy of 3.2.4 squares x' cos(theta) + r theta' and
  x' sin(theta) + r'. All of these hold only for this orientation, with theta counter-clockwise
  from straight down when x points to the right;
- x and F(t) point the same way (Q_x = F(t), eq. (1) of 3.1.3 has +F(t)); the cart spring is
  relaxed at x = 0 (the statement: "When x=0, spring is relaxed"), V = k x^2/2;
- the pendulum spring's tension is T = k_p (r - l0) (the student writes k_p, so does the key's
  Lagrange block; the key's Newton block writes T = k(r - l_0) with the cart's k: a notational
  slip, see the errata). It pulls the mass toward the pivot and the cart toward the mass, so
  its push on the cart along x is +T sin(theta), as the key's first line says.

The cart is a particle on frictionless massless wheels; the ground pushes it up with N (a
reaction the document does not need). Both springs are massless. The ground can only push:
the equations hold while N >= 0 (declared as a condition). At r = 0 the mass reaches the
pivot, theta is undefined and theta'' carries 1/r (declared as a state limit).

Frames: I is inertial, I.x to the right (along x and F), I.y up, I.z out of the page. A turns
with the pendulum spring: A.x along it from the pivot C to the mass P (down at theta = 0), A.y
the direction of increasing theta. For M -> infinity the cart stands still and the model is
lab 1's spring pendulum (document 4.1), with lab 1's k being k_p here.

The force: a burst F(t) = F0 sin(Omega t) for n_cycles whole periods, then zero; by default
near the pendulum's swinging frequency, so the burst rocks the pendulum. In the derivation F is
a plain symbol (the document's equations hold for any F); the model substitutes the burst.
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule, StateLimit
from ...symbolic.inputs import BURST
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    first_order,
    is_zero,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)

G = 9.81  # standard gravity to three figures (the homework gives no number)

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "r_dot": (-3, 3), "x": (-1, 1),
          "x_dot": (-3, 3), "F": (-5, 5), "x_ddot": (-3, 3), "r_ddot": (-3, 3),
          "theta_ddot": (-3, 3), "T": (-5, 5), "N": (-5, 5)}


#: the prescribed input F(t): :data:`eme121.symbolic.inputs.BURST`
FORCING = BURST


def forcing_value(t, p):
    """The input at time(s) t (numpy), for a parameter dict p."""
    return FORCING.value(t, p)


def derive() -> Derivation:
    x, r, theta = me.dynamicsymbols("x r theta")
    q = (x, r, theta)
    M, m, k, k_p, l0, g = sp.symbols("M m k k_p l0 g", positive=True)
    F = sp.Symbol("F", real=True)
    F0, Omega, n_cycles = sp.symbols("F0 Omega n_cycles", real=True)
    T, Nf = sp.symbols("T N")  # spring tension (pulls m toward the pivot), ground force on M (up)
    t = me.dynamicsymbols._t

    I = me.ReferenceFrame("I")
    # A.x = sin(theta) I.x - cos(theta) I.y: along the spring, down at theta = 0
    A = I.orientnew("A", "Axis", (theta - sp.pi / 2, I.z))
    O = me.Point("O")  # where the cart is when its spring is relaxed
    O.set_vel(I, 0)
    C = O.locatenew("C", x * I.x)  # the cart and the pivot on it
    C.set_vel(I, x.diff(t) * I.x)
    C.set_acc(I, x.diff(t, 2) * I.x)
    P = C.locatenew("P", r * A.x)  # the mass
    # the transfer formulas with the moving frame A (the course's, document 3.1.3):
    # v_P = v_C + omega x r + v_rel, a_P = a_C + alpha x r + omega x (omega x r)
    #                                        + 2 omega x v_rel + a_rel, with v_rel = r' A.x
    P.set_vel(A, r.diff(t) * A.x)
    P.v1pt_theory(C, I, A)
    P.a1pt_theory(C, I, A)

    on_mass = -m * g * I.y - T * A.x
    on_cart = F * I.x - k * x * I.x + T * A.x - M * g * I.y + Nf * I.y
    equations = (
        *newton(P, m, on_mass, I, [A.x, A.y]),  # the document's (2) radial, (3) transverse
        *newton(C, M, on_cart, I, [I.x, I.y]),  # (1) along x; vertical: the ground force
        sp.expand(T - k_p * (r - l0)),  # the spring's law (the key's fourth line)
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, equations, reactions=(T, Nf),
                                   solver="trig-rational")

    cart = me.Particle("cart", C, M)
    bob = me.Particle("bob", P, m)
    cart.potential_energy = sp.Rational(1, 2) * k * x ** 2
    bob.potential_energy = (sp.Rational(1, 2) * k_p * (r - l0) ** 2
                            + m * g * P.pos_from(O).dot(I.y))
    lagrangian = me.Lagrangian(I, cart, bob)
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(C, F * I.x)], frame=I).with_solver(
        "trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (xs, rs, ths), (xds, rds, thds), _ = plain_symbols(q)
    # The decoupled form as 3.1.3 builds it by hand: the cart's equation holds no other
    # acceleration (the springs are massless), so x'' goes into the mass's two equations.
    # Proved equal to the Newton-Euler solution; this form keeps the numerics and the errata
    # checks small (the printed equations have the same shape).
    x_ddot = (F - k * xs + k_p * (rs - l0) * sp.sin(ths)) / M
    decoupled = {
        "x_ddot": x_ddot,
        "r_ddot": g * sp.cos(ths) - k_p / m * (rs - l0) - x_ddot * sp.sin(ths) + rs * thds ** 2,
        "theta_ddot": -(g * sp.sin(ths) + 2 * rds * thds + x_ddot * sp.cos(ths)) / rs,
    }
    for name, expr in decoupled.items():
        if not is_zero(expr - newton_eom.solution[sp.Symbol(name)], ranges=RANGES):
            raise AssertionError(f"the decoupled {name} differs from the Newton-Euler solution")
    fo = first_order(newton_eom)
    fo = FirstOrder(states=fo.states, rhs=sp.Matrix([xds, rds, thds, *decoupled.values()]))
    kinetic = sp.expand(to_plain(cart.kinetic_energy(I) + bob.kinetic_energy(I), q))
    potential = sp.expand(to_plain(cart.potential_energy + bob.potential_energy, q))
    reactions = newton_eom.reaction_forces
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=kinetic + potential,
        outputs={
            "T": reactions[T],
            "N": reactions[Nf],
            "F": F,
            "power": F * xds,  # the rate of work of F (nothing dissipates): dE/dt
            "x_P": xs + rs * sp.sin(ths),
            "y_P": -rs * sp.cos(ths),
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "lagrangian": kinetic - potential,
        },
        symbols={"M": M, "m": m, "k": k, "k_p": k_p, "l0": l0, "l_0": l0, "g": g, "F": F},
        substitutions={F: FORCING.symbolic(F0, Omega, n_cycles)},
        frames=(I, A),
        points={"O": O, "C": C, "P": P},
        lagrangian=lagrangian,
        extra={
            "velocity": P.vel(I).express(A),
            "acceleration": P.acc(I).express(A),
            "forces": {"mass": on_mass, "cart": on_cart},
            "reactions": (T, Nf),
            "decoupled": decoupled,
            "F_symbol": F,
            # the document's state vector x1..x6 (3.1.3 and 3.2.4), in its order
            "document_states": ("x", "theta", "r", "x_dot", "theta_dot", "r_dot"),
        },
    )


# --- closed forms for the tests and the book ---------------------------------------------------

def static_length(p):
    """The pendulum spring's length hanging at rest: r = l0 + m g / k_p."""
    return p["l0"] + p["m"] * p["g"] / p["k_p"]


def linear_frequencies(p):
    """Small oscillations about rest (theta = 0, r = static length, x = 0), in rad/s, sorted.

    The bounce along the spring decouples, omega^2 = k_p/m. The cart and the swing couple
    through T sin(theta) ~ m g theta: M x'' + k x - m g theta = 0, x'' + r_s theta'' + g theta = 0,
    so M r_s w^4 - (k r_s + (M + m) g) w^2 + k g = 0."""
    r_s = static_length(p)
    M, m, k, g = p["M"], p["m"], p["k"], p["g"]
    a, b, c = M * r_s, k * r_s + (M + m) * g, k * g
    disc = math.sqrt(b * b - 4 * a * c)
    return sorted([math.sqrt((b - disc) / (2 * a)), math.sqrt((b + disc) / (2 * a)),
                   math.sqrt(p["k_p"] / m)])


def draw(t, y, p):
    """The cart as a box on two wheels riding a rail; the pivot at the middle of the box's
    underside, at the origin of y (the outputs x_P, y_P are the mass in these axes). The
    pendulum hangs past the rail (a schematic: the figure is missing). Traced once: see
    eme121.display.sketch."""
    x, r, theta = y[0], y[1], y[2]
    l0 = p["l0"]
    w, h, a = 0.6 * l0, 0.25 * l0, 0.04 * l0  # box width and height, wheel radius
    pivot = (x, 0.0)
    bob = (x + r * sin(theta), -r * cos(theta))
    box = [(x - w / 2, 0.0), (x + w / 2, 0.0), (x + w / 2, h), (x - w / 2, h), (x - w / 2, 0.0)]
    wall, rail = -1.6 * l0, -2 * a
    return [
        Path("rail", [(wall, rail), (2.0 * l0, rail)], color="#95a5a6", width=1.5),
        Path("wall", [(wall, rail), (wall, h + a)], color="#95a5a6", width=2.0),
        Spring("cart_spring", (wall, h / 2), (x - w / 2, h / 2), color="#27ae60", coils=8,
               spring_width=0.05 * l0),
        Path("cart", box, color="#2c3e50", width=2.0),
        Disk("wheel_rear", (x - w / 3, -a), a, color="#2c3e50", filled=False),
        Disk("wheel_front", (x + w / 3, -a), a, color="#2c3e50", filled=False),
        Spring("spring", pivot, bob, color="#2c3e50", coils=12, spring_width=0.06 * l0),
        Disk("pivot", pivot, 0.02 * l0, color="#000000"),
        Disk("bob", bob, 0.07 * l0, color="#c0392b"),
    ]


PARAM_RULES = (
    ParamRule("m*g/k_p <= 50*l0", "k_p must exceed m g / (50 l0): the mass would hang more than "
                                  "50 natural lengths below the pivot"),
)


MODEL = Model(
    id="hw_p3",
    title="Spring pendulum on a cart",
    section="3.1.3, 3.2.4; keys 3.1.6, 3.2.7",
    params=[
        Param("M", 10.0, "kg", "cart mass", low=0.0),
        Param("m", 2.0, "kg", "pendulum mass", low=0.0),
        Param("k", 400.0, "N/m", "cart spring stiffness", low=0.0, strict_low=False),
        Param("k_p", 200.0, "N/m", "pendulum spring stiffness", low=0.0),
        Param("l0", 0.5, "m", "natural length of the pendulum spring", low=0.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
        Param("F0", 20.0, "N", "amplitude of the force burst F(t) on the cart"),
        Param("Omega", 4.0, "rad/s", "frequency of the force burst", low=0.0),
        Param("n_cycles", 3.0, "", "length of the burst in periods (F = 0 after)", low=0.0,
              high=1.0e4, strict_low=False, strict_high=False),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial cart position x(0)"),
        Param("r0", 0.5 + 2.0 * G / 200.0, "m", "initial spring length r(0) (default: hanging "
              "at rest)", low=0.0),
        Param("theta0", 0.0, "rad", "initial angle theta(0) from the downward vertical",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("x_dot0", 0.0, "m/s", "initial cart velocity x'(0)"),
        Param("r_dot0", 0.0, "m/s", "initial rate r'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    param_rules=PARAM_RULES,
    breakpoints=(FORCING.breakpoint,),  # the end of the burst: F jumps to zero there
    conditions=(
        Condition("cart lifts off", "N >= 0",
                  "the ground can only push the cart up: where N reaches zero the pendulum "
                  "spring lifts the cart and the model's equations stop holding",
                  example=Example(2.0, params={"M": 1.0, "F0": 0.0},
                                  initial={"theta0": math.pi / 2, "r0": 1.0,
                                           "theta_dot0": 4.0})),
    ),
    limits=(StateLimit("r", low=0.0, guard=1e-3,
                       why="the mass reaches the pivot, where theta is undefined and theta'' "
                           "has 1/r",
                       example=Example(2.0, params={"F0": 0.0, "M": 100.0},
                                       initial={"r_dot0": -8.0})),),
    display={
        "x": Display("cart position x", 1000.0, "mm"),
        "r": Display("spring length r", 1.0, "m"),
        "theta": Display("angle theta", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "r_dot": Display("r'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "T": Display("spring tension T", 1.0, "N"),
        "N": Display("ground force N", 1.0, "N"),
        "F": Display("force F(t)", 1.0, "N"),
        "power": Display("power of F", 1.0, "W"),
        "x_P": Display("mass, horizontal", 1.0, "m"),
        "y_P": Display("mass, vertical", 1.0, "m"),
    },
)
