"""Homework problem 2 (document 3.1.2, 3.2.3, keys 3.1.6 and 3.2.7): a cart on a spring with a
rigid bar pinned on it, driven by a prescribed force F(t).

A cart of mass M rolls on level ground, held by a linear spring of stiffness k to a wall (the
spring is relaxed at x = 0) and pushed by the force F(t) along +x. A rigid bar of mass m is
pinned to the cart (a frictionless pin C); its centre of mass G is at the distance a from the
pin and its moment of inertia about G is I_g (the key 3.2.7 calls it I_c). Coordinates, as in
the document: x, the cart's position, and theta, the bar's angle.

The figure is missing; the geometry is read off the document's own expressions:

- theta is measured from the UPWARD vertical and grows as G moves toward +x: G is at
  C + a (sin theta, cos theta). The kinetic energy of 3.1.2/3.2.3,
  T = 1/2 M x'^2 + 1/2 I_g theta'^2 + 1/2 m (x'^2 + (a theta')^2 + 2 x' a theta' cos theta),
  fixes the horizontal part (v_Gx = x' + a theta' cos theta); the potential energy
  U_m = m g a cos theta fixes "upward" (theta = 0 is the bar standing up, an unstable
  equilibrium: eq. (5) has theta'' = + m a g sin theta / (m a^2 + I_g) there); the vertical
  acceleration of eq. (3), -a theta'' sin theta - a theta'^2 cos theta, confirms both.
- The pin forces are unknowns of the Newton-Euler equations: F_x (the student's H) and F_y
  (the student's V) act ON THE BAR at the pin along +x and +y (up), and on the cart the other
  way: eq. (1) has F(t) - k x - H = M x'', eq. (2) H = m a_Gx, eq. (3) V - m g = m a_Gy; the
  key writes the same with F_x, F_y.
- "Anti-clockwise is positive" for moments (3.1.2); theta grows CLOCKWISE (G swings toward +x
  over the top), so the bar's angular velocity is -theta' e_z and Euler's equation about G reads
  F_y a sin theta - F_x a cos theta = I_g theta'' (the key's moment equation).
- The ground's normal force on the cart, N (not in the document), is a fifth unknown: the cart
  stays on the ground only while N >= 0; the model declares that condition.
- No state limit: the pin lets the bar turn through full circles (theta is not bounded; the
  initial theta0 is taken in [-2 pi, 2 pi]) and nothing in the document stops the cart (x is
  unbounded, the spring linear).

Parameters (the document gives no numbers): M = 2 kg, m = 0.5 kg, a = 0.3 m, k = 100 N/m,
g = 9.81 m/s^2. The bar is a free rigid body, but a bar has a length: l (default 0.6 m) is used
for the drawing and for the check 0 < a <= l (the centre of mass lies on the bar). The default
I_g = m l^2 / 12 = 0.015 kg m^2 is that of a uniform bar of length l = 2 a pinned at one end;
I_g is a free parameter > 0 (changing a or l does not change it). With these numbers the cart
alone on its spring would swing at sqrt(k/(M+m)) = 6.3 rad/s and the hanging bar at
sqrt(m g a / (m a^2 + I_g)) = 4.95 rad/s: the two motions couple strongly.

Forcing: F(t) = F0 sin(pi t / t_off) for 0 <= t < t_off, then 0 (one smooth push, a half sine,
then released): F0 = 10 N, t_off = 0.5 s. F is continuous (a held step would make the power
F x' jump where it is released); its slope jumps at t_off. F is a plain symbol in the
derivation (the document's equations hold for any F); the model substitutes the push for the
numerics, and declares t_off as a breakpoint.

Frames: I is inertial with I.x to the right and I.y up; B turns with the bar (clockwise by
theta), B.y along the bar from the pin to G.
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule
from ...symbolic.inputs import HALF_SINE
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    is_zero,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
    trig_canonical,
)

G_DEFAULT = 9.81  # standard gravity to three figures (the document gives no number)

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "x": (-1, 1), "x_dot": (-3, 3),
          "F": (-5, 5), "x_ddot": (-3, 3), "theta_ddot": (-3, 3), "t": (0, 2)}


#: the prescribed input F(t): :data:`eme121.symbolic.inputs.HALF_SINE`
FORCING = HALF_SINE


def forcing_value(t, p):
    """The input at time(s) t (numpy), for a parameter dict p."""
    return FORCING.value(t, p)


def impulse_of_push(p):
    """The push's impulse, the integral of F over 0..t_off: 2 F0 t_off / pi."""
    return 2 * p["F0"] * p["t_off"] / math.pi


def derive() -> Derivation:
    x, theta = me.dynamicsymbols("x theta")
    q = (x, theta)
    t = me.dynamicsymbols._t
    M, m, a, I_g, k, g = sp.symbols("M m a I_g k g", positive=True)
    F = sp.Symbol("F", real=True)
    F0, t_off = sp.symbols("F0 t_off", real=True)
    # pin force on the bar (+I.x, +I.y; on the cart the opposite), ground's normal force on cart
    F_x, F_y, N = sp.symbols("F_x F_y N")

    I = me.ReferenceFrame("I")  # noqa: E741 (inertial)
    B = I.orientnew("B", "Axis", (-theta, I.z))  # the bar, clockwise by theta
    O = me.Point("O")  # where the pin is when the spring is relaxed
    O.set_vel(I, 0)
    C = O.locatenew("C", x * I.x)  # the pin, on the cart
    C.set_vel(I, x.diff(t) * I.x)
    C.set_acc(I, x.diff(t, 2) * I.x)
    Gc = C.locatenew("G", a * B.y)  # the bar's centre of mass
    # Transfer formulas: G is fixed in B, with the pin C as base point:
    # v_G = v_C + omega_B x r_G/C, a_G = a_C + alpha_B x r + omega_B x (omega_B x r).
    Gc.v2pt_theory(C, I, B)
    Gc.a2pt_theory(C, I, B)

    bar = me.RigidBody("bar", Gc, B, m, (me.inertia(B, 0, 0, I_g), Gc))
    cart = me.Particle("cart", C, M)

    pin_on_bar = F_x * I.x + F_y * I.y
    on_cart = (F - k * x) * I.x - pin_on_bar + N * I.y - M * g * I.y
    on_bar = pin_on_bar - m * g * I.y
    moment_about_G = C.pos_from(Gc).cross(pin_on_bar)
    equations = (
        *newton(C, M, on_cart, I, [I.x, I.y]),  # cart: (1) along x; vertical: N
        *newton(Gc, m, on_bar, I, [I.x, I.y]),  # bar: (2), (3)
        *euler(bar, moment_about_G, I, [-I.z]),  # Euler about G, clockwise: the key's moment eq.
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, equations, reactions=(F_x, F_y, N),
                                   solver="trig-rational")

    height = Gc.pos_from(O).dot(I.y)
    bar.potential_energy = m * g * height
    cart.potential_energy = sp.Rational(1, 2) * k * x ** 2
    lagrangian = me.Lagrangian(I, cart, bar)
    # the pin forces are internal to cart + bar, N is normal to the cart's path: only F works
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(C, F * I.x)], frame=I).with_solver(
        "trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # the decoupled form the document derives (3.1.2 eqs. (4A), (5A), with cos^2 in (4A)),
    # proved equal to the solution of the Newton-Euler equations
    (xs, ths), (xds, thds), _ = plain_symbols(q)
    s, c = sp.sin(ths), sp.cos(ths)
    I_o = m * a ** 2 + I_g
    den = I_o * (M + m) - m ** 2 * a ** 2 * c ** 2
    x_ddot = (I_o * (F - k * xs) - m ** 2 * a ** 2 * g * s * c + I_o * m * a * thds ** 2 * s) / den
    theta_ddot = ((M + m) * m * a * g * s - m * a * c * (F - k * xs)
                  - m ** 2 * a ** 2 * thds ** 2 * s * c) / den
    sol = newton_eom.solution
    a_gx = x_ddot + a * theta_ddot * c - a * thds ** 2 * s  # the bar's centre, from the kinematics
    a_gy = -a * theta_ddot * s - a * thds ** 2 * c
    compact = {
        "x_ddot": x_ddot,
        "theta_ddot": theta_ddot,
        # the bar's F = m a_G and the cart's vertical balance, one fraction each
        "F_x": trig_canonical(m * a_gx),
        "F_y": trig_canonical(m * (g + a_gy)),
        "N": trig_canonical(M * g + m * (g + a_gy)),
    }
    for name, expr in compact.items():
        if not is_zero(expr - sol[sp.Symbol(name)], ranges=RANGES):
            raise AssertionError(f"the compact {name} differs from the Newton-Euler solution")
    fo = FirstOrder(states=(xs, ths, xds, thds), rhs=sp.Matrix([xds, thds, x_ddot, theta_ddot]))

    kinetic = sp.expand(to_plain(cart.kinetic_energy(I) + bar.kinetic_energy(I), q))
    kinetic = sp.expand(sp.trigsimp(kinetic))
    spring_energy = sp.Rational(1, 2) * k * xs ** 2
    bar_potential = m * g * a * c
    potential = spring_energy + bar_potential
    x_g, y_g = xs + a * s, a * c
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=kinetic + potential,
        outputs={
            "F_x": compact["F_x"],
            "F_y": compact["F_y"],
            "N": compact["N"],
            "F": F,
            "power": F * xds,  # the rate of work of F (nothing dissipates): dE/dt
            "p_x": M * xds + m * (xds + a * thds * c),  # momentum along x: dp_x/dt = F - k x
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "spring_energy": spring_energy,
            "bar_potential": bar_potential,
            "lagrangian": kinetic - potential,
            "x_G": x_g,
            "y_G": y_g,
        },
        # the student writes H, V for the pin forces (3.1.2), the keys F_x, F_y; the key 3.2.7
        # writes I_c for I_g; I_o = m a^2 + I_g is the student's shorthand
        symbols={"M": M, "m": m, "a": a, "I_g": I_g, "I_c": I_g, "I_o": I_o, "k": k, "g": g,
                 "F": F, "H": F_x, "V": F_y, "F_x": F_x, "F_y": F_y, "N": N},
        substitutions={F: FORCING.symbolic(F0, t_off)},
        frames=(I, B),
        points={"O": O, "C": C, "G": Gc},
        lagrangian=lagrangian,
        extra={
            "velocity": Gc.vel(I),
            "acceleration": Gc.acc(I),
            "angular_velocity": B.ang_vel_in(I),
            "bodies": {"cart": cart, "bar": bar},
            "forces": {"cart": on_cart, "bar": on_bar, "moment_about_G": moment_about_G},
            "reactions": (F_x, F_y, N),
            "F_symbol": F,
            "I_o": I_o,
            "compact": compact,
            # the document's state vector x1..x4 (3.1.2), in its order
            "document_states": ("x", "theta", "x_dot", "theta_dot"),
        },
    )


PARAM_RULES = (
    ParamRule("a <= l", "the bar's centre of mass lies on the bar of length l"),
)


# --- small oscillations about the hanging bar, in closed form ------------------------------------

def hanging_frequencies(p):
    """The two natural frequencies (rad/s, ascending) about x = 0, theta = pi (the bar hanging):
    the roots of det(K - w^2 Mass) = 0 with Mass = [[M + m, -m a], [-m a, I_o]] and
    K = diag(k, m g a), I_o = m a^2 + I_g:
    w^4 ((M + m) I_o - m^2 a^2) - w^2 (k I_o + m g a (M + m)) + k m g a = 0."""
    M, m, a, k, g = p["M"], p["m"], p["a"], p["k"], p["g"]
    i_o = m * a ** 2 + p["I_g"]
    A = (M + m) * i_o - (m * a) ** 2
    Bq = k * i_o + m * g * a * (M + m)
    Cq = k * m * g * a
    disc = math.sqrt(Bq ** 2 - 4 * A * Cq)
    return sorted(math.sqrt(r) for r in ((Bq - disc) / (2 * A), (Bq + disc) / (2 * A)))


def work_of_force(run):
    """The work of F along a run, integrated from its power (dE/dt = F x')."""
    from ...simulation.analysis import cumulative
    return cumulative(run, "power")


# --- drawing -----------------------------------------------------------------------------------

def draw(t, y, p):
    """The cart low on its wheels with a mast up to the pin (so that the hanging bar clears the
    ground), the spring to the wall, the bar and its centre of mass (traced once: see
    eme121.display.sketch)."""
    x, theta = y[0], y[1]
    l, a = p["l"], p["a"]
    w, h = 0.5 * l, 0.18 * l  # the cart body
    r = 0.05 * l  # wheel radius
    ground = -1.25 * l  # the pin is at y = 0, a mast's height above the cart
    wall = -1.6 * l
    base = ground + 2 * r
    pin = (x, 0.0)
    body = [(x - w / 2, base), (x + w / 2, base), (x + w / 2, base + h), (x - w / 2, base + h),
            (x - w / 2, base)]
    mast = [(x, base + h), pin]
    e = (sin(theta), cos(theta))
    tip = (pin[0] + l * e[0], pin[1] + l * e[1])
    return [
        Path("ground", [(wall, ground), (2.2 * l, ground)], color="#7f8c8d", width=1.5),
        Path("wall", [(wall, ground), (wall, base + 2 * h)], color="#7f8c8d", width=2.0),
        Spring("spring", (wall, base + h / 2), (x - w / 2, base + h / 2), color="#27ae60",
               coils=8, spring_width=0.06 * l),
        Path("cart", body, color="#2c3e50", width=2.0),
        Path("mast", mast, color="#2c3e50", width=2.0),
        Disk("wheel_left", (x - w / 3, ground + r), r, color="#2c3e50"),
        Disk("wheel_right", (x + w / 3, ground + r), r, color="#2c3e50"),
        Path("bar", [pin, tip], color="#c0392b", width=4.0),
        Disk("pin", pin, 0.025 * l, color="#000000"),
        Disk("centre_of_mass", (pin[0] + a * e[0], pin[1] + a * e[1]), 0.035 * l, color="#f1c40f"),
    ]


MODEL = Model(
    id="hw_p2",
    title="Cart on a spring with a pinned rigid bar",
    section="3.1.2, 3.2.3 (keys 3.1.6, 3.2.7)",
    params=[
        Param("M", 2.0, "kg", "mass of the cart", low=0.0),
        Param("m", 0.5, "kg", "mass of the bar", low=0.0),
        Param("a", 0.3, "m", "distance from the pin to the bar's centre of mass", low=0.0),
        Param("I_g", 0.015, "kg m^2", "bar's moment of inertia about its centre of mass "
              "(I_c in the key; default m l^2/12, a uniform bar of length l = 2a)", low=0.0),
        Param("l", 0.6, "m", "length of the bar (drawing, and the check a <= l)", low=0.0),
        Param("k", 100.0, "N/m", "spring stiffness", low=0.0, strict_low=False),
        Param("g", G_DEFAULT, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
        Param("F0", 10.0, "N", "peak of the push F(t) = F0 sin(pi t/t_off) on the cart"),
        Param("t_off", 0.5, "s", "duration of the push (F = 0 after)", low=0.0),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial cart position x(0) (spring relaxed at 0)"),
        Param("theta0", math.pi, "rad", "initial bar angle theta(0) from the upward vertical "
              "(pi: hanging)", low=-2 * math.pi, high=2 * math.pi, strict_low=False,
              strict_high=False),
        Param("x_dot0", 0.0, "m/s", "initial velocity x'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    param_rules=PARAM_RULES,
    sample_ranges=RANGES,
    power="power",
    breakpoints=(FORCING.breakpoint,),  # the push ends there (the slope of F jumps)
    conditions=(
        Condition("cart lifts off", "N >= 0",
                  "the ground can only push on the cart: where N reaches zero (a light cart "
                  "under a bar whirling over the top) the cart leaves the ground and the "
                  "model's equations stop holding",
                  example=Example(2.0, params={"M": 0.2, "F0": 0.0},
                                  initial={"theta0": math.pi, "theta_dot0": 14.0})),
    ),
    display={
        "x": Display("cart position x", 1000.0, "mm"),
        "theta": Display("bar angle theta", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 180.0 / math.pi, "deg/s"),
        "F_x": Display("pin force F_x on the bar", 1.0, "N"),
        "F_y": Display("pin force F_y on the bar", 1.0, "N"),
        "N": Display("ground force N on the cart", 1.0, "N"),
        "F": Display("force F(t)", 1.0, "N"),
        "power": Display("power of F", 1.0, "W"),
        "p_x": Display("momentum along x", 1.0, "N s"),
        "x_G": Display("bar centre x_G", 1.0, "m"),
        "y_G": Display("bar centre y_G", 1.0, "m"),
    },
)
