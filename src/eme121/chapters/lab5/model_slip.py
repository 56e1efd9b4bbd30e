"""Lab 5 (document 4.5), Part A: the car trailer with tire side slip.

The car drives straight along the inertial N.x axis at the constant speed U; its hitch point H
is at (U t, 0). The trailer is a rigid body of mass m and yaw inertia I about its mass centre G,
heading theta from N.x (counter-clockwise positive, seen from above). Its hitch end P is a
distance a ahead of G along the body axis B.x, its axle Q a distance b behind; L = a + b.

Geometry, inferred from the document's printed expressions (the figure is missing):

- the hitch is a spring across the road: "k delta_s cos(theta)" along B.y and "k delta_s
  sin(theta)" along B.x in 4.5.2 eqs. (1)-(2) resolve a force k delta_s along N.y, so the spring
  acts along N.y; the unknown force "F_h" enters as F_h cos(theta) along B.x and -F_h sin(theta)
  along B.y, a force along N.x: the hitch is rigid along the road (P moves with the car,
  X_P = U t) and carries the longitudinal reaction F_h;
- "-(V cos(theta) + U sin(theta) + a r)" (eq. (5)) with the minus sign makes delta_s the car's
  hitch minus the trailer's hitch across the road: Y_P = -delta_s, and the spring pulls the
  trailer with +k delta_s N.y;
- "(k delta_s cos(theta)) a - F_t b" (eq. (3)) puts P ahead of G by a and the tire behind by b;
- "alpha_t = (b r - V)/U", "F_t = C_t alpha_t" (handout): the tire force acts along B.y at Q and
  opposes Q's side velocity V - b r.

Coordinates q = (theta, delta) (the document's delta_s). The motion is described, as in the
document, by the states (V, r, theta, delta): V = v_G . B.y the body-axis side velocity of G and
r = theta' the yaw rate. The nonlinear model keeps what the document drops: its "U" is the
trailer's own forward speed u = v_G . B.x = U cos(theta) - delta' sin(theta), not held constant;
the slip angle is alpha_t = atan((b r - V)/u) exactly; the tire law F_t = C_t alpha_t stays linear
in alpha_t, so the model declares the condition |alpha_t| <= alpha_max (the range of a linear
cornering stiffness) and stops there.

Newton-Euler: F = m a_G along N.x, N.y and Euler's equation about G, with the hitch reaction F_h
as the third unknown. Lagrange: T - V with V = k delta^2 / 2, the tire force as a generalized
force (a force at Q); the rigid hitch X_P = U t is built into the coordinates (it does no virtual
work). The power of the tire and the hitch forces is dE/dt with E = T + k delta^2/2.

Parameters as in the handout (4.5.1): U = 50*0.45 m/s, m = 1800/2.2 kg, L = 7*0.3048 m,
a/b = 0.85, I = gain m a b, C_t = 210*4.448*180/pi N/rad, k = m (2 pi f)^2 with f = 2 Hz;
initial state as the Mathematica Manipulate's defaults (V = r = delta = 0, theta = 2 deg).
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Disk, Path, Sketch, Spring, cos, rotate, sin
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule, StateLimit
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

RANGES = {"theta": (-0.5, 0.5), "delta": (-0.2, 0.2), "theta_dot": (-0.5, 0.5),
          "delta_dot": (-1.0, 1.0), "V": (-1.0, 1.0), "r": (-0.5, 0.5), "U": (5.0, 30.0)}
WIDTH = 1.6  # drawing only: trailer width, m
U_HANDOUT = 50 * 0.45
M_HANDOUT = 1800 / 2.2
L_HANDOUT = 7 * 0.3048
CT_HANDOUT = 210.0 * 4.448 * 180 / math.pi


def geometry_symbols():
    m, I, a, b, k, U, C_t = sp.symbols("m I a b k U C_t", positive=True)
    L, ab, gain, f = sp.symbols("L ab gain f", positive=True)
    return dict(m=m, I=I, a=a, b=b, k=k, U=U, C_t=C_t, L=L, ab=ab, gain=gain, f=f)


def substitutions(s):
    """The document's a, b, I, k through the handout's inputs L, a/b, gain, f."""
    b = s["L"] / (1 + s["ab"])
    a = s["L"] * s["ab"] / (1 + s["ab"])
    return {s["a"]: a, s["b"]: b, s["I"]: s["gain"] * s["m"] * a * b,
            s["k"]: s["m"] * (2 * sp.pi * s["f"]) ** 2}


def kinematics():
    """Frames, points and the trailer body, shared by the slip and no-slip models."""
    from sympy.physics import mechanics as me

    s = geometry_symbols()
    theta, delta = me.dynamicsymbols("theta delta")
    t = sp.Symbol("t")
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (theta, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    H = O.locatenew("H", s["U"] * t * N.x)  # the car's hitch
    H.set_vel(N, s["U"] * N.x)
    P = O.locatenew("P", s["U"] * t * N.x - delta * N.y)  # the trailer's hitch end
    P.set_vel(N, s["U"] * N.x - delta.diff() * N.y)
    G = P.locatenew("G", -s["a"] * B.x)
    G.v2pt_theory(P, N, B)  # V_G = V_P + omega x r_PG
    G.a2pt_theory(P, N, B)
    Q = G.locatenew("Q", -s["b"] * B.x)  # the axle
    Q.v2pt_theory(G, N, B)
    trailer = me.RigidBody("trailer", G, B, s["m"], (me.inertia(B, 0, 0, s["I"]), G))
    return s, (theta, delta), N, B, dict(O=O, H=H, P=P, G=G, Q=Q), trailer


def body_velocities(points, N, B, q):
    """(u, V) = v_G in body axes, and Q's side velocity, in plain symbols."""
    G, Q = points["G"], points["Q"]
    u = to_plain(G.vel(N).dot(B.x), q)
    V = to_plain(G.vel(N).dot(B.y), q)
    side_q = to_plain(Q.vel(N).dot(B.y), q)
    return sp.expand(u), sp.expand(V), sp.expand(side_q)


def derive() -> Derivation:
    from sympy.physics import mechanics as me

    s, q, N, B, pts, trailer = kinematics()
    theta, delta = q
    F_h, F_t = sp.symbols("F_h F_t")  # hitch reaction along N.x; tire side force along B.y
    m, I, a, b, k, U, C_t = (s[n] for n in ("m", "I", "a", "b", "k", "U", "C_t"))
    G, Q = pts["G"], pts["Q"]

    hitch = F_h * N.x + k * delta * N.y
    tire = F_t * B.y
    newton_eqs = newton(G, m, hitch + tire, N, [N.x, N.y])
    moment = (a * B.x).cross(hitch) + (-b * B.x).cross(tire)
    euler_eqs = euler(trailer, moment, N, [B.z])
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(newton_eqs + euler_eqs),
                                   reactions=(F_h,), solver="trig-rational")

    trailer.potential_energy = k * delta ** 2 / 2
    lagrangian = me.Lagrangian(N, trailer)
    lagrange_eom = lagrange(lagrangian, q, forcelist=[(Q, tire)], frame=N)
    lagrange_eom = lagrange_eom.with_solver("trig-rational")
    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # states (V, r, theta, delta)
    (th, de), (thd, ded), _ = plain_symbols(q)
    V, r = sp.symbols("V r")
    u_q, V_q, side_q = body_velocities(pts, N, B, q)
    # V = -U sin(theta) - delta' cos(theta) - a theta'  ->  delta' in the states
    delta_dot = sp.solve(sp.Eq(V, V_q), ded)[0].subs(thd, r)
    on_states = {thd: r, ded: delta_dot}
    acc = newton_eom.solution
    thdd, dedd = sp.Symbol("theta_ddot"), sp.Symbol("delta_ddot")
    V_dot = (sp.diff(V_q, th) * thd + sp.diff(V_q, thd) * thdd + sp.diff(V_q, ded) * dedd)
    V_dot = V_dot.subs({thdd: acc[thdd], dedd: acc[dedd]}).subs(on_states)
    r_dot = acc[thdd].subs(on_states)
    u = trig_canonical(u_q.subs(on_states))
    side = trig_canonical(side_q.subs(on_states))  # = V - b r
    alpha = sp.atan(-side / u)
    tire_law = {F_t: C_t * alpha}
    rhs = sp.Matrix([trig_canonical(V_dot), trig_canonical(r_dot), r, trig_canonical(delta_dot)])
    f_h = trig_canonical(acc[F_h].subs(on_states))
    kinetic = trig_canonical(to_plain(trailer.kinetic_energy(N), q).subs(on_states))
    energy = kinetic + k * de ** 2 / 2
    power = F_h * U + F_t * side
    outputs = {
        "F_t": C_t * alpha, "alpha_t": alpha, "F_h": f_h.subs(tire_law), "u": u,
        "hitch_force": k * de, "power": power.subs({F_h: f_h}).subs(tire_law),
    }
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=FirstOrder(states=(V, r, th, de), rhs=rhs.subs(tire_law)),
        energy=energy,
        outputs=outputs,
        symbols={**s, "F_h": F_h, "F_t": F_t, "V": V, "r": r, "theta": th, "delta_s": de,
                 "delta": de, "I_g": I},
        substitutions=substitutions(s),
        frames=(N, B),
        points=pts,
        lagrangian=lagrangian,
        extra={"document_states": ("V", "r", "theta", "delta"),
               "tire_law": tire_law, "rhs_with_F_t": rhs, "on_states": on_states,
               "side_velocity": side, "forward_velocity": u},
    )


def linear_matrix(derivation):
    """A of x' = A x about straight running (V = r = theta = delta = 0), in the document's
    symbols a, b, I, k, m, U, C_t."""
    fo = derivation.first_order
    zero = {x: 0 for x in fo.states}
    return fo.rhs.jacobian(sp.Matrix(fo.states)).subs(zero).applyfunc(sp.cancel)


def characteristic(derivation, lam=None):
    """det(lam I - A), monic, expanded in lam."""
    lam = lam or sp.Symbol("lambda")
    A = linear_matrix(derivation)
    return sp.Poly(sp.cancel((lam * sp.eye(A.shape[0]) - A).det()), lam)


def routh_hurwitz(poly):
    """The Hurwitz conditions (each expression > 0) for a monic cubic or quartic."""
    c = [sp.simplify(x / poly.LC()) for x in poly.all_coeffs()]
    if len(c) == 4:
        _, a2, a1, a0 = c
        return [a2, a0, sp.factor(sp.simplify(a2 * a1 - a0))]
    if len(c) == 5:
        _, a3, a2, a1, a0 = c
        return [a3, a0, sp.factor(sp.simplify(a3 * a2 - a1)),
                sp.factor(sp.simplify(a3 * a2 * a1 - a1 ** 2 - a3 ** 2 * a0))]
    raise ValueError("only cubic and quartic polynomials")


#: the car, behind its hitch at the origin (m)
_CAR = [(0.3, -0.9), (4.5, -0.9), (4.5, 0.9), (0.3, 0.9), (0.3, -0.9)]


def draw_trailer(theta, delta, p, extra=()):
    """Car hitch at the origin, seen from above in the frame moving with the car (x along the
    road, y across it); the trailer follows behind. Numbers or expressions (traced once: see
    eme121.display.sketch); ``extra``, more primitives drawn last."""
    L, ab = p["L"], p["ab"]
    b = L / (1 + ab)
    a = L - b
    c, s_ = cos(theta), sin(theta)
    hitch = (0.0, -delta)
    g = (hitch[0] - a * c, hitch[1] - a * s_)

    def world(points):
        return rotate(points, theta, g)

    w = WIDTH / 2
    box = [(-b - 0.4, -w), (a - 0.3, -w), (a - 0.3, w), (-b - 0.4, w), (-b - 0.4, -w)]
    return [
        Path("car", _CAR, color="#7f8c8d", width=2.0),
        Path("trailer", world(box), color="#2c3e50", width=2.0),
        Path("drawbar", [world([(a - 0.3, 0.0)])[0], hitch], color="#2c3e50", width=2.0),
        Path("axle", world([(-b, -w - 0.1), (-b, w + 0.1)]), color="#c0392b", width=3.0),
        # the spring acts across the road between H and P; drawn from a bracket 0.8 m aside
        Spring("hitch_spring", (0.0, 0.8), hitch, color="#27ae60", width=1.5, coils=6,
               spring_width=0.15),
        Disk("G", g, 0.08, color="#000000"),
        Disk("hitch", hitch, 0.06, color="#27ae60"),
        *extra,
    ]


def draw(t, y, p):
    return draw_trailer(y[2], y[3], p)


PARAM_RULES = (
    ParamRule("alpha_max < pi/2", "the largest slip angle of the linear tire law must be below "
                                  "pi/2 rad"),
)


def handout_params():
    return [
        Param("U", U_HANDOUT, "m/s", "car speed (forward velocity); the slip angle divides by it",
              low=0.0, high=100.0, strict_high=False),
        Param("m", M_HANDOUT, "kg", "trailer mass", low=0.0),
        Param("L", L_HANDOUT, "m", "trailer length a + b, hitch to axle", low=0.0, high=50.0,
              strict_high=False),
        Param("ab", 0.85, "", "ratio a/b (a: hitch to G, b: G to axle)", low=0.0, high=100.0,
              strict_high=False),
        Param("gain", 0.8, "", "yaw inertia in units of m a b: I = gain m a b", low=0.0,
              high=100.0, strict_high=False),
        Param("f", 2.0, "Hz", "hitch spring frequency, k = m (2 pi f)^2", low=0.0, high=1.0e3,
              strict_high=False),
    ]


MODEL = Model(
    id="lab5_slip",
    title="Car trailer with tire slip",
    section="4.5",
    params=[
        *handout_params(),
        Param("C_t", CT_HANDOUT, "N/rad", "cornering stiffness of the trailer axle", low=0.0),
        Param("alpha_max", 0.2, "rad",
              "largest slip angle of the linear tire law F_t = C_t alpha_t",
              low=0.0, high=1.5, strict_high=False),
    ],
    initial=[
        Param("V0", 0.0, "m/s", "initial side velocity of G (body axes)", low=-20.0, high=20.0),
        Param("r0", 0.0, "rad/s", "initial yaw rate", low=-5.0, high=5.0),
        Param("theta0", math.radians(2.0), "rad", "initial heading of the trailer",
              low=-math.pi / 2, high=math.pi / 2),
        Param("delta0", 0.0, "m", "initial hitch spring deflection", low=-1.0, high=1.0),
    ],
    derive=derive,
    geometry=Sketch(draw),
    param_rules=PARAM_RULES,
    sample_ranges=RANGES,
    power="power",
    display={
        "V": Display("side velocity V", 1.0, "m/s"),
        "r": Display("yaw rate r", 180 / math.pi, "deg/s"),
        "theta": Display("heading theta", 180 / math.pi, "deg"),
        "delta": Display("hitch spring deflection", 1000.0, "mm"),
        "F_t": Display("tire side force", 1.0, "N"), "F_h": Display("hitch pull F_h", 1.0, "N"),
    },
    limits=(StateLimit("theta", low=-math.pi / 2, high=math.pi / 2, guard=0.05,
                       why="the trailer stands across the road (jackknife): delta' has "
                           "1/cos(theta)"),),
    conditions=(Condition("linear_tire", "Abs(alpha_t) <= alpha_max",
                          why="the tire force is linear in the slip angle only for small "
                              "slip angles",
                          example=Example(20.0, params={"gain": 1.3, "f": 1.0})),),
)


_COEFFICIENTS = {}


def _coefficient_function(model):
    """The characteristic polynomial's coefficients as one numpy function of the parameters."""
    if model.id not in _COEFFICIENTS:
        d = model.derivation
        coeffs = [sp.sympify(c).subs(d.substitutions) for c in characteristic(d).all_coeffs()]
        by_name = {str(x): x for c in coeffs for x in sp.sympify(c).free_symbols}
        syms = [by_name.get(n, sp.Symbol(n)) for n in model.param_info]
        _COEFFICIENTS[model.id] = sp.lambdify(syms, coeffs, modules="numpy")
    return _COEFFICIENTS[model.id]


def growth_rate(model, **grid):
    """The largest real part of the eigenvalues of the linearization about straight running, on
    a numpy grid: ``grid`` maps parameter names to arrays (broadcast together); the others take
    the model's defaults. From the derived characteristic polynomial (companion matrices), so a
    map of thousands of points costs milliseconds."""
    f = _coefficient_function(model)
    names = list(model.param_info)
    values = {**model.params, **{k: np.asarray(v, float) for k, v in grid.items()}}
    for name in grid:
        model.param_info[name].check(float(np.min(values[name])))
        model.param_info[name].check(float(np.max(values[name])))
    shape = np.broadcast_shapes(*[np.shape(v) for v in values.values()])
    c = [np.broadcast_to(np.asarray(x, float), shape) / 1.0 for x in f(*[values[n] for n in names])]
    n = len(c) - 1
    comp = np.zeros(shape + (n, n))
    for j in range(n):
        comp[..., 0, j] = -c[j + 1] / c[0]
    for i in range(1, n):
        comp[..., i, i - 1] = 1.0
    return np.linalg.eigvals(comp).real.max(axis=-1)
