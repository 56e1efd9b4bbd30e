"""Homework problem 1 (document 3.1.1, 3.2.1-3.2.2; keys 3.1.6 and 3.2.7): a cart on a spring,
pushed by F(t), with a point mass on a massless rod pivoted on it.

A cart of mass M moves along a horizontal track, located by x (the spring k is relaxed at
x = 0, as the problem statement says); F(t) pushes it along +x. A massless rod of length L is
pinned without friction to the cart and carries a point mass m at its end.

The figure is missing; the geometry is read off the document's own expressions:

- theta is measured from the UPWARD vertical, positive toward +x (clockwise in an x-right,
  y-up drawing): the mass is at C + L (sin(theta), cos(theta)) from the pivot C. This is what
  the student's acceleration components in 3.1.1 eqs. (2) and (3) need,
  a_x = x'' + L theta'' cos(theta) - L theta'^2 sin(theta) and
  a_y = -(L theta'' sin(theta) + L theta'^2 cos(theta)) (these two fixed it); the potential
  energy U_m = m g L cos(theta) (3.1.1, 3.2.1, key 3.2.7) and the pendulum equation
  theta'' = (g sin(theta) - x'' cos(theta))/L (5), (5C), (2) agree: an INVERTED pendulum,
  unstable upright. The key's "mg sin(theta) = m[L theta'' + x'' cos(theta)]" (3.1.6) is the
  balance across the rod for this geometry, so the Newton key is consistent with it.
- The rod, massless and pinned at both ends, is a two-force member: its force on the mass is
  T along the rod from the pivot to the mass, positive when it PUSHES (compression). The key's
  cart equation "-kx - T sin(theta) + F(t) = M x''" fixed this sign (the rod pushes the cart
  back by -T sin(theta)); its radial equation then gives T = m g at rest upright. The
  student's H and V (3.1.1) are the horizontal and vertical components of the same force on
  the mass: H = T sin(theta), V = T cos(theta) (the moment equation H L cos(theta) = V L
  sin(theta) says the force is along the rod).
- The track carries the cart with the normal force N (up). The document never needs it (the
  cart does not move vertically), but it can only push: the cart lifts off where N < 0, which
  happens when the mass whirls fast over the top. The model declares N >= 0.
- Potential energy: the spring's k x^2 / 2 and the mass's m g L cos(theta), measured from the
  pivot's height (the cart's own height is constant and drops out).

Frames: N inertial, N.x along the track (+x), N.y up; B turns with the rod, clockwise by theta:
B.y along the rod from the pivot to the mass, B.x across it, in the direction of increasing
theta.

Parameters (the document gives no numbers): M = 2 kg, m = 0.5 kg, L = 0.5 m, k = 50 N/m,
g = 9.81 m/s^2: a bench-top cart (the cart-spring frequency sqrt(k/(M+m)) = 4.5 rad/s is of the
order of the pendulum's sqrt(g/L) = 4.4 rad/s, so the two motions interact). The force: a
half-sine push F(t) = F0 sin(pi t / t_off) for 0 <= t < t_off, zero after (F0 = 8 N,
t_off = 0.5 s; the document leaves F(t) arbitrary). F is continuous, but its slope jumps at
t_off, which is declared a breakpoint. (A rectangular push would do as well for the
equations; a force that jumps makes the power jump, and the power integral of a run is then
only first-order accurate at the jump.) From
rest upright the push tips the pendulum backward; after the push it swings over and over while
the cart rocks on its spring, and E stays at the work the push did.
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, StateLimit
from ...symbolic.inputs import HALF_SINE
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
    trig_canonical,
)

G = 9.81  # standard gravity to three figures (the document gives no number)

# where the spring's wall stands (drawing and state limit): 1 m to the left of the cart's
# position where the spring is relaxed; the cart is drawn CART_HALF wide on each side
WALL = -1.0
CART_HALF = 0.15
X_LOW = WALL + CART_HALF  # the cart's centre when it touches the wall
DECK = 0.10  # height of the cart's deck above the track (drawing)

RANGES = {"x": (-1.0, 1.0), "theta": (-math.pi, math.pi), "x_dot": (-3, 3),
          "theta_dot": (-3, 3), "F": (-5, 5), "x_ddot": (-3, 3), "theta_ddot": (-3, 3)}


#: the prescribed input F(t): :data:`eme121.symbolic.inputs.HALF_SINE`
FORCING = HALF_SINE


def forcing_value(t, p):
    """The input at time(s) t (numpy), for a parameter dict p."""
    return FORCING.value(t, p)


def _linear_solve(expr, x):
    """The root of ``expr`` = a x + b (linear in the symbol ``x``): x = -b/a, by hand, as the
    document moves terms across (no trigonometric rewriting)."""
    expr = sp.expand(expr)
    a = sp.diff(expr, x)
    if a.has(x) or a == 0:
        raise ValueError(f"not linear in {x}")
    return sp.cancel(sp.together(-expr.subs(x, 0) / a))


def derive() -> Derivation:
    x, theta = me.dynamicsymbols("x theta")
    q = (x, theta)
    t = me.dynamicsymbols._t
    M, m, L, k, g = sp.symbols("M m L k g", positive=True)
    F = sp.Symbol("F", real=True)
    F0, t_off = sp.symbols("F0 t_off", real=True)
    T, Nf = sp.symbols("T N")  # rod force on the mass (compression +), track's normal force

    Nfr = me.ReferenceFrame("N")
    B = Nfr.orientnew("B", "Axis", (-theta, Nfr.z))  # clockwise by theta
    O = me.Point("O")  # where the cart is when the spring is relaxed
    O.set_vel(Nfr, 0)
    C = O.locatenew("C", x * Nfr.x)  # the cart and the rod's pivot
    C.set_vel(Nfr, x.diff(t) * Nfr.x)
    C.set_acc(Nfr, x.diff(t, 2) * Nfr.x)
    P = C.locatenew("P", L * B.y)  # the mass
    # Transfer formulas with the rod frame B, P fixed in B (v_rel = a_rel = 0):
    # v_P = v_C + omega x r_P/C, a_P = a_C + alpha x r_P/C + omega x (omega x r_P/C)
    P.v2pt_theory(C, Nfr, B)
    P.a2pt_theory(C, Nfr, B)

    on_mass = T * B.y - m * g * Nfr.y
    on_cart = (F - k * x) * Nfr.x - T * B.y + Nf * Nfr.y - M * g * Nfr.y
    equations = (
        *newton(P, m, on_mass, Nfr, [B.y, B.x]),  # the key's order: along the rod, across it
        *newton(C, M, on_cart, Nfr, [Nfr.x, Nfr.y]),  # cart along the track, vertical
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, equations, reactions=(T, Nf),
                                   solver="trig-rational")

    cart = me.Particle("cart", C, M)
    bob = me.Particle("bob", P, m)
    cart.potential_energy = sp.Rational(1, 2) * k * x ** 2
    bob.potential_energy = m * g * P.pos_from(C).dot(Nfr.y)  # datum at the pivot's height
    lagrangian = me.Lagrangian(Nfr, cart, bob)
    # F on the cart is the only force that works: Q_x = F, Q_theta = 0
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(C, F * Nfr.x)], frame=Nfr)
    lagrange_eom = lagrange_eom.with_solver("trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (xs, ths), (xds, thds), (xdds, thdds) = plain_symbols(q)
    # 3.2.2 "decouple the ODE's", done symbolically: each Lagrange equation solved for its own
    # acceleration (eqs. (1)/(4C) and (2)/(5C)), then one substituted into the other
    eq_x, eq_th = [to_plain(e, q) for e in lagrange_eom.equations]
    coupled_x = _linear_solve(eq_x, xdds)  # x'' in terms of theta'' (eq. (1))
    coupled_th = _linear_solve(eq_th, thdds)  # theta'' in terms of x'' (eq. (2))
    dec_x = trig_canonical(_linear_solve(coupled_x.subs(thdds, coupled_th) - xdds, xdds))
    dec_th = trig_canonical(_linear_solve(coupled_th.subs(xdds, coupled_x) - thdds, thdds))
    fo = first_order(newton_eom)
    for got, want in zip((dec_x, dec_th), fo.rhs[2:]):
        if not is_zero(got - want, ranges=RANGES):
            raise AssertionError("the decoupled accelerations differ from the Newton-Euler ones")
    fo = FirstOrder(states=fo.states, rhs=sp.Matrix([xds, thds, dec_x, dec_th]))

    kinetic = sp.expand(to_plain(cart.kinetic_energy(Nfr) + bob.kinetic_energy(Nfr), q))
    kinetic = sp.expand(trig_canonical(kinetic))
    potential = to_plain(cart.potential_energy + bob.potential_energy, q)
    reactions = newton_eom.reaction_forces
    rod = reactions[T]
    bob_x = xs + L * sp.sin(ths)
    bob_y = pivot_height(L) + L * sp.cos(ths)  # above the track, with the drawing's mast
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=kinetic + potential,
        outputs={
            "T": rod,
            "N": reactions[Nf],
            "H": trig_canonical(rod * sp.sin(ths)),  # the student's H and V: T's components
            "V": trig_canonical(rod * sp.cos(ths)),
            "F": F,
            "power": F * xds,  # dE/dt: the rate of work of F (nothing dissipates)
            "spring_force": k * xs,
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "spring_energy": sp.Rational(1, 2) * k * xs ** 2,  # the document's U_M
            "gravity_energy": m * g * L * sp.cos(ths),  # U_m, zero at the pivot's height
            "lagrangian": kinetic - potential,
            "speed_squared": sp.expand(trig_canonical(to_plain(P.vel(Nfr).dot(P.vel(Nfr)), q))),
            "x_bob": bob_x,
            "y_bob": bob_y,
        },
        symbols={"M": M, "m": m, "L": L, "k": k, "g": g, "F": F},
        substitutions={F: FORCING.symbolic(F0, t_off)},
        frames=(Nfr, B),
        points={"O": O, "C": C, "P": P},
        lagrangian=lagrangian,
        extra={
            "velocity": P.vel(Nfr),
            "acceleration": P.acc(Nfr),
            "forces": {"mass": on_mass, "cart": on_cart},
            "reactions": (T, Nf),
            "F_symbol": F,
            # 3.2.2 by sympy: eq. (1) solved for x'', eq. (2) for theta'', and the decoupled
            # (3) and (4)
            "coupled": {"x_ddot": coupled_x, "theta_ddot": coupled_th},
            "decoupled": {"x_ddot": dec_x, "theta_ddot": dec_th},
            "document_states": ("x", "theta", "x_dot", "theta_dot"),
        },
    )


def linear_upright(p):
    """s^2 of the linearization about rest upright (theta = 0, x = 0): the roots of
    M L s^4 + (k L - (M + m) g) s^2 - k g = 0 (one positive: the pendulum falls; one negative:
    an oscillation)."""
    a, b, c = p["M"] * p["L"], p["k"] * p["L"] - (p["M"] + p["m"]) * p["g"], -p["k"] * p["g"]
    disc = math.sqrt(b * b - 4 * a * c)
    return sorted(((-b - disc) / (2 * a), (-b + disc) / (2 * a)))


def linear_hanging(p):
    """The two natural frequencies (rad/s) about rest hanging (theta = pi): the roots omega^2 of
    M L w^4 - (k L + (M + m) g) w^2 + k g = 0, ascending."""
    a, b, c = p["M"] * p["L"], -(p["k"] * p["L"] + (p["M"] + p["m"]) * p["g"]), p["k"] * p["g"]
    disc = math.sqrt(b * b - 4 * a * c)
    return sorted(math.sqrt(w2) for w2 in ((-b - disc) / (2 * a), (-b + disc) / (2 * a)))


# --- drawing ---------------------------------------------------------------------------------

def pivot_height(L):
    """Height of the pivot above the track in the drawing: the cart's deck (DECK) plus a mast of
    1.1 L, so the mass clears the cart and the track when it hangs (the physics does not depend
    on it: the cart's height is constant)."""
    return DECK + 1.1 * L


def draw(t, y, p):
    """The track and the wall, the spring to the cart, the cart on its wheels, the mast up to
    the pivot, the rod and the mass (traced once: see eme121.display.sketch)."""
    x, theta = y[0], y[1]
    L = p["L"]
    pivot = (x, pivot_height(L))
    bob = (pivot[0] + L * sin(theta), pivot[1] + L * cos(theta))
    box = [(x - CART_HALF, 0.04), (x + CART_HALF, 0.04), (x + CART_HALF, DECK),
           (x - CART_HALF, DECK), (x - CART_HALF, 0.04)]
    wheels = [Disk(f"wheel_{i}", (x + s * 0.6 * CART_HALF, 0.02), 0.02, color="#2c3e50")
              for i, s in enumerate((-1, 1))]
    anchor = (WALL, 0.07)
    return [
        Path("track", [(WALL, 0.0), (1.2, 0.0)], color="#7f8c8d", width=2.0),
        Path("wall", [(WALL, 0.0), (WALL, 0.4)], color="#7f8c8d", width=3.0),
        Spring("spring", anchor, (x - CART_HALF, anchor[1]), color="#27ae60", coils=10,
               spring_width=0.04),
        Path("cart", box, color="#2c3e50", width=2.0),
        *wheels,
        Path("mast", [(x, DECK), pivot], color="#2c3e50", width=2.0),
        Path("rod", [pivot, bob], color="#34495e", width=2.0),
        Disk("pivot", pivot, 0.012, color="#000000"),
        Disk("bob", bob, 0.04, color="#c0392b"),
    ]


MODEL = Model(
    id="hw_p1",
    title="Cart on a spring with an inverted pendulum",
    section="3.1.1, 3.2.1-3.2.2 (keys 3.1.6, 3.2.7)",
    params=[
        Param("M", 2.0, "kg", "mass of the cart", low=0.0),
        Param("m", 0.5, "kg", "point mass at the end of the rod", low=0.0),
        Param("L", 0.5, "m", "length of the massless rod", low=0.0),
        Param("k", 50.0, "N/m", "spring stiffness", low=0.0, strict_low=False),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
        Param("F0", 8.0, "N", "peak of the push F(t) = F0 sin(pi t/t_off), t < t_off", low=-1.0e4,
              high=1.0e4, strict_low=False, strict_high=False),
        Param("t_off", 0.5, "s", "duration of the push (F = 0 after)", low=0.0),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial cart position x(0)", low=X_LOW),
        Param("theta0", 0.0, "rad", "initial rod angle theta(0) from the upward vertical",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("x_dot0", 0.0, "m/s", "initial velocity x'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    sample_ranges=RANGES,
    power="power",
    breakpoints=(FORCING.breakpoint,),  # the push ends: the slope of F jumps to zero
    conditions=(
        Condition("cart lifts off", "N >= 0", "the track can only push the cart up: where N "
                  "reaches zero (the mass whirling fast over the top pulls the cart up) the "
                  "cart leaves the track and the model's equations stop holding",
                  example=Example(2.0, params={"F0": 0.0},
                                  initial={"theta0": math.pi, "theta_dot0": 15.0})),
    ),
    limits=(StateLimit("x", low=X_LOW, why="the cart reaches the wall that anchors the spring "
                       f"(drawn at x = {WALL:g} m; the cart is {2 * CART_HALF:g} m long)",
                       example=Example(3.0, params={"F0": -60.0})),),
    display={
        "x": Display("cart position x", 1.0, "m"),
        "theta": Display("rod angle theta", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "T": Display("rod force T (compression)", 1.0, "N"),
        "N": Display("track normal force N", 1.0, "N"),
        "H": Display("rod force on m, horizontal H", 1.0, "N"),
        "V": Display("rod force on m, vertical V", 1.0, "N"),
        "F": Display("push F(t)", 1.0, "N"),
        "power": Display("power of F", 1.0, "W"),
        "spring_force": Display("spring force k x", 1.0, "N"),
        "x_bob": Display("mass, horizontal", 1.0, "m"),
        "y_bob": Display("mass, height above the track (as drawn)", 1.0, "m"),
    },
)
