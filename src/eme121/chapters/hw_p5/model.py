"""Homework problem 5 (document 3.1.5, 3.1.6, 3.2.6, 3.2.7): a cart driven by a force F(t) with
a cylinder rolling without slip on its flat deck, held by a spring and a damper between the
cylinder's centre and the cart. The first system of the book with dissipation.

A cart of mass M moves on level ground without friction (its wheels are massless), located by x
(positive to the right). A cylinder of mass m, radius R and centroidal moment of inertia I_g
rolls without slip on the deck; theta is its rotation from the position where the spring is
relaxed. A spring k and a damper b join the cylinder's centre to a post on the cart. F(t) acts on
the cart along +x.

The figure is missing; the geometry is read off the document's own expressions:

- theta is positive in the direction that rolls the cylinder FORWARD (+x) on the deck, i.e.
  clockwise with x to the right: the kinetic energy T = 1/2 M x'^2 + 1/2 m (x' + R theta')^2 +
  1/2 I_g theta'^2 (3.1.5, 3.2.6 and the key 3.2.7) puts the centre's velocity at x' + R theta';
  rolling without slip on the deck (the contact point of the cylinder moves with the cart) gives
  exactly this, the centre R theta ahead of its relaxed position;
- the spring and the damper are horizontal, between the centre and the cart, with extension
  R theta: V = 1/2 k (R theta)^2 ("When theta is zero, spring is relaxed"), F_s = k(R theta),
  F_d = b(R theta') (key 3.1.6);
- the post is AHEAD of the cylinder ("the above diagram shows forces assuming the spring is in
  compression", 3.1.5): for theta > 0 the spring pushes the cart forward (+k R theta in the
  cart's equation "F(t) + kR theta + bR theta' + H = Mx''") and the cylinder back;
- the friction F_f (the student's H) is the cylinder's force on the cart, positive along +x; the
  cart pushes the cylinder with -F_f at the contact point, R below the centre: the moment
  equation is F_f R = I_g theta'' clockwise (key 3.1.6; the student's -HR = -I_g theta''
  counter-clockwise);
- the deck is level: N = m g is the deck's normal force on the cylinder, V = (M + m) g the
  ground's on the cart (3.1.5: "The vertical reaction V is not needed since there is no
  acceleration in the vertical direction").

The document gives no numbers. We chose a 5 kg cart and a 2 kg solid cylinder of radius 0.1 m
(I_g = m R^2 / 2 = 0.01 kg m^2, as the student assumes in 3.2.6), k = 200 N/m and b = 2 N s/m
(the relative oscillation at 9.07 rad/s, 4.5 % of critical damping: a lightly damped motion
that still visibly decays in a few seconds), mu = 0.3 (a rubber-coated cylinder on wood is more,
steel on steel less), and a deck with the post a = 0.4 m ahead of the cylinder's rest position.

The force: F(t) = F0 sin^2(pi t / t_f) for 0 <= t < t_f, zero after (a smooth push: it starts
and ends with zero rate, so no impulse jolts the cylinder); its end t_f is a breakpoint. The
default push (20 N for 1 s) keeps the friction within mu N; a large, fast push (200 N over
0.1 s) needs more friction than the deck can give, and the "slip" condition stops the run.

Frames: N inertial, N.x to the right, N.y up, N.z out of the page; B turns with the cylinder
(clockwise by theta: B is N rotated by -theta about N.z).

Solving: both derivations use the "trig-rational" solver of
:class:`~eme121.symbolic.mechanics.EquationsOfMotion` (exact rational algebra; 1.4 s for the derivation
where "simplify" took 5 s).
"""
from __future__ import annotations

import math

from ...display.sketch import Disk, Path, Sketch, Spring, cos, maximum, sin
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule
from ...symbolic.inputs import SINE_SQUARED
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

G = 9.81  # standard gravity to three figures (the document gives no number)

RANGES = {"theta": (-3.0, 3.0), "theta_dot": (-5.0, 5.0), "x": (-1.0, 1.0),
          "x_dot": (-3.0, 3.0), "x_ddot": (-10.0, 10.0), "theta_ddot": (-10.0, 10.0),
          "F": (-20.0, 20.0), "t": (0.0, 2.0), "b": (0.0, 5.0)}


#: the prescribed input F(t): :data:`eme121.symbolic.inputs.SINE_SQUARED`
FORCING = SINE_SQUARED


def forcing_value(t, p):
    """The input at time(s) t (numpy), for a parameter dict p."""
    return FORCING.value(t, p)


def derive() -> Derivation:
    x, theta = me.dynamicsymbols("x theta")
    q = (x, theta)
    t = me.dynamicsymbols._t
    M, m, R, I_g, k, g = sp.symbols("M m R I_g k g", positive=True)
    b, mu, a = sp.symbols("b mu a", nonnegative=True)
    F = sp.Symbol("F", real=True)
    F0, t_f = sp.symbols("F0 t_f", real=True)
    # friction of the cylinder on the cart (+N.x), deck's normal force on the cylinder (+N.y),
    # ground's normal force on the cart (+N.y)
    F_f, Nf, V = sp.symbols("F_f N V")

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (-theta, N.z))  # clockwise theta rolls the cylinder forward
    O = me.Point("O")
    O.set_vel(N, 0)
    Cart = O.locatenew("Cart", x * N.x)  # the cart's mass centre (its height does not matter)
    Cart.set_vel(N, x.diff(t) * N.x)
    Cart.set_acc(N, x.diff(t, 2) * N.x)
    # the deck point under the cylinder's relaxed position, and the cylinder's centre G,
    # R above the deck and R theta ahead (the distance rolled: the constraint, integrated)
    D0 = Cart.locatenew("D0", 0 * N.x)
    D0.set_vel(N, Cart.vel(N))
    Gc = D0.locatenew("G", R * theta * N.x + R * N.y)
    Gc.set_vel(N, Gc.pos_from(O).dt(N))
    Gc.set_acc(N, Gc.vel(N).dt(N))
    # the cylinder's contact point: v = v_G + omega x r_P/G (transfer formula); rolling without
    # slip says it moves with the deck (checked below, and kept in extra["no_slip"])
    Pc = Gc.locatenew("P", -R * N.y)
    Pc.v2pt_theory(Gc, N, B)
    no_slip = sp.simplify((Pc.vel(N) - Cart.vel(N)).dot(N.x))
    if no_slip != 0:
        raise AssertionError(f"the contact point slips: {no_slip}")

    # --- Newton-Euler: five equations for x'', theta'', F_f, N, V -----------------------------
    rel = R * theta          # spring extension (the centre's displacement from relaxed)
    rel_rate = R * theta.diff(t)
    spring_damper_on_cart = (k * rel + b * rel_rate) * N.x  # compression pushes the cart forward
    on_cart = F * N.x + F_f * N.x + spring_damper_on_cart - Nf * N.y - M * g * N.y + V * N.y
    on_cyl = -F_f * N.x - spring_damper_on_cart + Nf * N.y - m * g * N.y
    moment = Pc.pos_from(Gc).cross(-F_f * N.x + Nf * N.y)  # contact force about the centre
    cyl = me.RigidBody("cylinder", Gc, B, m, (me.inertia(B, 0, 0, I_g), Gc))
    cart_particle = me.Particle("cart", Cart, M)
    eqs = (
        *newton(Cart, M, on_cart, N, [N.x, N.y]),    # key 3.1.6 line 1; the ground's V
        *newton(Gc, m, on_cyl, N, [N.x, N.y]),       # key line 2; the deck's N = m g
        *euler(cyl, moment, N, [-N.z]),              # key line 3, clockwise
    )
    newton_eom = EquationsOfMotion("Newton-Euler", q, eqs, reactions=(F_f, Nf, V),
                                   solver="trig-rational")

    # --- Lagrange: F(t) on the cart; the damper as equal and opposite forces on its two ends ----
    cyl.potential_energy = sp.Rational(1, 2) * k * rel ** 2
    cart_particle.potential_energy = 0
    lagrangian = me.Lagrangian(N, cart_particle, cyl)
    damper = b * (Gc.vel(N) - Cart.vel(N)).dot(N.x) * N.x  # the damper's pull on the cylinder
    forcelist = [(Cart, F * N.x), (Gc, -damper), (Cart, damper)]
    lagrange_eom = lagrange(lagrangian, q, forcelist=forcelist, frame=N).with_solver(
        "trig-rational")

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    (xs, ths), (xds, thds), (xdds, thdds) = plain_symbols(q)
    # generalized forces Q_j = sum of F_i . d v_i / d q_j' (the partial velocities)
    q_gen = {}
    for qq in q:
        total = sum((vec.dot(pt.vel(N).diff(qq.diff(t), N)) for pt, vec in forcelist),
                    sp.Integer(0))
        q_gen[qq.func.__name__] = sp.simplify(to_plain(total, q))

    kinetic = sp.expand(to_plain(cart_particle.kinetic_energy(N) + cyl.kinetic_energy(N), q))
    potential = sp.expand(to_plain(cyl.potential_energy, q))
    sol = newton_eom.solution
    reactions = {str(r): sp.factor(v) for r, v in newton_eom.reaction_forces.items()}
    fo = first_order(newton_eom)
    lag_plain = sp.expand(to_plain(lagrangian, q))
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=kinetic + potential,
        outputs={
            "F_f": reactions["F_f"],
            "N": reactions["N"],
            "V": reactions["V"],
            "friction_ratio": reactions["F_f"] / reactions["N"],
            "F": F,
            # dE/dt: the power of F less the damper's dissipation (the spring is in E)
            "power": F * xds - b * (R * thds) ** 2,
            "dissipation": b * (R * thds) ** 2,
            "F_s": k * R * ths,   # spring force, positive in compression (key 3.1.6)
            "F_d": b * R * thds,  # damper force, same sign convention
            "p_x": sp.diff(lag_plain, xds),        # dL/dx': the total momentum, dp_x/dt = F
            "p_theta": sp.diff(lag_plain, thds),   # dL/dtheta'
            "kinetic_energy": kinetic,
            "potential_energy": potential,
            "lagrangian": lag_plain,
            "x_rel": R * ths,                      # the centre ahead of its relaxed position
            "x_cyl": xs + R * ths,                 # the centre, in the ground's frame
        },
        # the document's names: H is the student's friction (3.1.5), F_f the key's
        symbols={"M": M, "m": m, "R": R, "I_g": I_g, "k": k, "b": b, "g": g, "mu": mu,
                 "a": a, "F": F, "F0": F0, "t_f": t_f, "H": F_f, "F_f": F_f, "N": Nf, "V": V},
        substitutions={F: FORCING.symbolic(F0, t_f)},
        frames=(N, B),
        points={"O": O, "Cart": Cart, "G": Gc, "P": Pc},
        lagrangian=lagrangian,
        extra={
            "no_slip": no_slip,
            "centre_velocity": Gc.vel(N),
            "centre_acceleration": Gc.acc(N),
            "contact_velocity": Pc.vel(N),
            "forces": {"cart": on_cart, "cylinder": on_cyl, "moment": moment},
            "generalized_forces": q_gen,
            "forcelist": forcelist,
            "reactions": (F_f, Nf, V),
            "solution": sol,
            "F_symbol": F,
            "accelerations": (xdds, thdds),
            # the document's state vector x1..x4 (3.1.5, 3.2.6), in its order
            "document_states": ("x", "theta", "x_dot", "theta_dot"),
        },
    )


# --- closed forms used by the tests and the chapter ----------------------------------------------

def relative_frequency(p):
    """The undamped natural frequency (rad/s) of the cylinder rocking on the free cart:
    omega^2 = k R^2 (M + m) / (M I_o + m I_g), I_o = I_g + m R^2 (x is cyclic: the other two
    eigenvalues are zero)."""
    I_o = p["I_g"] + p["m"] * p["R"] ** 2
    return math.sqrt(p["k"] * p["R"] ** 2 * (p["M"] + p["m"]) / (p["M"] * I_o + p["m"] * p["I_g"]))


def damping_ratio(p):
    """zeta = c / (2 J omega) with J = (M I_o + m I_g)/(M + m) the effective inertia and
    c = b R^2 the damper's rotational damping."""
    I_o = p["I_g"] + p["m"] * p["R"] ** 2
    J = (p["M"] * I_o + p["m"] * p["I_g"]) / (p["M"] + p["m"])
    return p["b"] * p["R"] ** 2 / (2 * J * relative_frequency(p))


def slip_threshold(p):
    """The push |F| (N) that a cylinder at rest, with the spring relaxed, can just take without
    slipping: |F_f| = m I_g |F| / (M I_o + m I_g) <= mu m g."""
    I_o = p["I_g"] + p["m"] * p["R"] ** 2
    return p["mu"] * p["g"] * (p["M"] * I_o + p["m"] * p["I_g"]) / p["I_g"]


# --- drawing ------------------------------------------------------------------------------------

def _floor(v):
    """The largest integer <= ``v`` (a number or an expression), for the ground marks."""
    return sp.floor(v) if hasattr(v, "free_symbols") else math.floor(v)


def draw(t, y, p):
    """The mechanism in a view that follows the cart: the cart stays put and the ground marks
    (every a/4) move back as it moves forward by x. Traced once: see eme121.display.sketch."""
    x, theta = y[0], y[1]
    R, a = p["R"], p["a"]
    h = 0.8 * R             # deck thickness (a drawing choice)
    wheel = 0.5 * R         # the cart's wheels
    x0, x1 = -a, a          # rear end of the deck and its front end, where the post stands
    deck = [(x0, wheel), (x1, wheel), (x1, wheel + h), (x0, wheel + h), (x0, wheel)]
    post = [(x1, wheel + h), (x1, wheel + h + 2.2 * R)]
    c = (R * theta, wheel + h + R)
    mark = (c[0] + 0.9 * R * sin(theta), c[1] + 0.9 * R * cos(theta))  # turns clockwise
    top = (c[0], c[1] + 0.35 * R)
    spring_end = (x1, top[1])
    rod_y = c[1] - 0.35 * R
    # the damper: a rod from below the centre into a pot fixed on the post
    pot_len = 0.45 * (a - R)
    pot_w = 0.18 * R
    pot = [(x1, rod_y + pot_w), (x1 - pot_len, rod_y + pot_w),
           (x1 - pot_len, rod_y - pot_w), (x1, rod_y - pot_w)]
    piston_x = -maximum(-(c[0] + a - 0.5 * pot_len), -x1)  # the rod moves with the centre
    step = 0.25 * a
    shift = x - step * _floor(x / step)  # x mod step
    span = 1.6 * a
    n_ticks = int(2 * 1.6 / 0.25) + 1  # int(2 span / step) + 1, the same for every a
    ticks = [Path(f"ground_mark_{i}", [(u, 0.0), (u - 0.3 * step, -0.3 * step)], color="#7f8c8d")
             for i, u in enumerate(-span + i * step + (step - shift) for i in range(n_ticks))]
    return [
        Path("ground", [(-span, 0.0), (span, 0.0)], color="#7f8c8d", width=2.0),
        *ticks,
        Disk("wheel_rear", (x0 + 0.3 * a, 0.5 * wheel), 0.5 * wheel, color="#2c3e50"),
        Disk("wheel_front", (x1 - 0.3 * a, 0.5 * wheel), 0.5 * wheel, color="#2c3e50"),
        Path("cart", deck, color="#2c3e50", width=2.0),
        Path("post", post, color="#2c3e50", width=3.0),
        Path("spring_arm", [c, top], color="#27ae60", width=1.5),
        Spring("spring", top, spring_end, color="#27ae60", coils=8, spring_width=0.25 * R),
        Path("damper_rod", [(c[0], rod_y), (piston_x, rod_y)], color="#8e44ad", width=2.0),
        Path("damper_piston", [(piston_x, rod_y + 0.8 * pot_w), (piston_x, rod_y - 0.8 * pot_w)],
             color="#8e44ad", width=3.0),
        Path("damper_pot", pot, color="#8e44ad", width=1.5),
        Disk("cylinder", c, R, color="#d5dbdb"),
        Path("cylinder_mark", [c, mark], color="#2980b9", width=2.0),
        Disk("centre", c, 0.06 * R, color="#000000"),
    ]


PARAM_RULES = (
    ParamRule("I_g <= m*R**2", "the centroidal moment of inertia of a body within radius R is at "
                               "most m R^2 (a thin-walled tube)"),
    ParamRule("a > R", "the cylinder must fit on the deck between its rest position and the post"),
)


MODEL = Model(
    id="hw_p5",
    title="Cart with a rolling cylinder, spring and damper",
    section="3.1.5, 3.1.6, 3.2.6, 3.2.7",
    params=[
        Param("M", 5.0, "kg", "mass of the cart", low=0.0),
        Param("m", 2.0, "kg", "mass of the cylinder", low=0.0),
        Param("R", 0.1, "m", "radius of the cylinder", low=0.0),
        Param("I_g", 0.01, "kg m^2", "centroidal moment of inertia of the cylinder (m R^2/2 "
              "for a solid one)", low=0.0),
        Param("k", 200.0, "N/m", "stiffness of the spring (relaxed at theta = 0)", low=0.0,
              strict_low=False),
        Param("b", 2.0, "N s/m", "damping coefficient of the damper", low=0.0, strict_low=False),
        Param("mu", 0.3, "", "coefficient of static friction between cylinder and deck (used "
              "only by the slip check)", low=0.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
        Param("a", 0.4, "m", "distance from the cylinder's rest position to the post (the "
              "deck reaches as far behind)", low=0.0),
        Param("F0", 20.0, "N", "peak of the push F(t) on the cart"),
        Param("t_f", 1.0, "s", "duration of the push (F = 0 after)", low=0.0),
    ],
    initial=[
        Param("x0", 0.0, "m", "initial position of the cart x(0)"),
        Param("theta0", 0.0, "rad", "initial rotation theta(0) (spring relaxed at 0)"),
        Param("x_dot0", 0.0, "m/s", "initial velocity x'(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    param_rules=PARAM_RULES,
    sample_ranges=RANGES,
    power="power",
    breakpoints=(FORCING.breakpoint,),  # the push ends: F'' jumps there
    conditions=(
        Condition("slip", "Abs(F_f) <= mu*N", "rolling without slip needs the friction within "
                  "mu N (N = m g on the level deck); beyond it the cylinder slides and the "
                  "rolling constraint no longer holds",
                  example=Example(0.5, params={"F0": 200.0, "t_f": 0.1})),
        Condition("on deck", "Abs(R*theta) <= a - R", "the cylinder reaches the post or the "
                  "rear edge of the deck",
                  example=Example(1.0, params={"mu": 10.0}, initial={"theta_dot0": 40.0})),
    ),
    display={
        "x": Display("cart position x", 1.0, "m"),
        "theta": Display("cylinder rotation theta", 180.0 / math.pi, "deg"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "theta_dot": Display("theta'", 1.0, "rad/s"),
        "F_f": Display("friction F_f (on the cart, +x)", 1.0, "N"),
        "N": Display("deck normal force N", 1.0, "N"),
        "V": Display("ground normal force V", 1.0, "N"),
        "friction_ratio": Display("F_f / N", 1.0, ""),
        "F": Display("force F(t)", 1.0, "N"),
        "power": Display("power of F less dissipation", 1.0, "W"),
        "dissipation": Display("damper dissipation", 1.0, "W"),
        "F_s": Display("spring force (compression)", 1.0, "N"),
        "F_d": Display("damper force (compression)", 1.0, "N"),
        "p_x": Display("momentum p_x", 1.0, "N s"),
        "p_theta": Display("dL/dtheta'", 1.0, "N m s"),
        "kinetic_energy": Display("kinetic energy", 1.0, "J"),
        "potential_energy": Display("spring energy", 1.0, "J"),
        "lagrangian": Display("Lagrangian", 1.0, "J"),
        "x_rel": Display("cylinder ahead of rest, R theta", 1000.0, "mm"),
        "x_cyl": Display("cylinder centre x", 1.0, "m"),
    },
)
