"""Lab 4 (document 4.4): the half car (bicycle model), nonlinear slip angles and steering.

A rigid car of mass m and yaw inertia I_z about its mass center G moves on level ground. The
front axle is at distance a ahead of G, the rear axle at b behind it (wheelbase L = a + b), one
tire per axle (the "bicycle" lumping of a half car). The front wheel is steered by
delta(t) = delta0 sin(2 pi f t). The forward speed U along the body axis is held constant, as
the document assumes ("we assume speed U is constant"): that takes a longitudinal drive force
F_x at the rear axle, an unknown reaction of the Newton-Euler equations (the document omits it
and with it the longitudinal equation).

Frames (fixed by the document's kinematics X' = U cos theta - V sin theta, Y' = U sin theta +
V cos theta): N inertial (X, Y on the ground, N.z up); B the body, turned by the heading theta
about N.z, B.x forward, B.y to the left; W the front wheel, turned by delta from B. V is the
lateral velocity of G along B.y and r = theta' the yaw rate.

Tire forces: linear tires, lateral force = cornering stiffness x slip angle, along the wheel's
lateral axis (W.y at the front, B.y at the rear). The slip angle is the angle from the contact
point's velocity to the wheel's heading, counter-clockwise positive (the document's
alpha_f = delta - atan((V + a r)/U) and alpha_r = atan((b r - V)/U) fixed this sign: a positive
slip angle gives a force to the left). Both are derived here from the velocities of the axle
points, not transcribed.

Derivation: Newton-Euler on the rigid body in the ground coordinates (X, Y, theta), with the
drive force F_x as unknown reaction and the constant-speed constraint X' cos theta +
Y' sin theta = U differentiated once; Lagrange's equations with the same tire forces as
generalized forces and the constraint by a multiplier (the multiplier is F_x). The two agree
(``agreement`` on X'', Y'', theta''). The first-order form is then written in the document's
body-axis states (V, r, theta, X, Y): V' = -X'' sin theta + Y'' cos theta - r U.

A third derivation, Kane's method with the body-axis generalized speeds (u1, V, r) and u1 = U
as a velocity constraint, gives the same V', r' (``extra["kane_agreement"]``).

Parameters (SI; see ``params``): the GUI's defaults are not printed; the chapter infers them
from the printed panels: a/b = 0.85 from Cr = ku (a/b) Cf (160.65, 178.5, 196.35 with Cf = 210);
L = 7 ft from the end-of-run slip angles with V and r; the mass number 3600 (slug) from
U_crit = 13.457 mph; delta0 = 1 deg and f = 1 Hz from the end yaw rates and headings. The
document's I_z = m a b / 2 is kept. ``alpha_max`` is the slip angle where the linear tire law is
no longer trusted (a validity condition, 15 deg, the GUI's own CRITICAL level).

Energy: the kinetic energy T = m (U^2 + V^2)/2 + I_z r^2/2; ``power`` is the power of the tire
forces and of the drive force on the car (dE/dt = power).
"""
from __future__ import annotations

import math
from functools import lru_cache

from ...display.sketch import Path, Sketch, hypot, maximum, rotate, sin
from ...errors import ParameterError
from ...lazymodule import sympy as sp
from ...model import Condition, Derivation, Display, Example, Model, Param, ParamRule
from ...symbolic.mechanics import (
    Agreement,
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    is_zero,
    lagrange,
    max_numeric_difference,
    newton,
    time_symbol,
    to_plain,
    trig_canonical,
)

# where random values are drawn for symbolic-numeric checks (U > 0: the slip angles divide by U)
RANGES = {
    "theta": (-math.pi, math.pi), "v": (-3.0, 3.0), "r": (-1.0, 1.0), "delta": (-0.3, 0.3),
    "U": (5.0, 40.0), "X_dot": (-20.0, 20.0), "Y_dot": (-20.0, 20.0), "theta_dot": (-1.0, 1.0),
}

# the document's GUI defaults inferred from its printed results (see the chapter): L = 7 ft,
# a/b = 0.85, mass number 3600 (slug), Cf = 210 lb/deg, ku = 0.9, U = U_crit
FT = 0.3048
_L = 7.0 * FT
_B = _L / 1.85
_A = _L - _B
_M = 3600 * 14.593902937206364  # slug -> kg
_CF = 210.0 * 4.4482216152605 * 180.0 / math.pi  # lbf/deg -> N/rad
_KU = 0.9


@lru_cache(maxsize=1)
def derive_ground():
    """The Newton-Euler and Lagrange derivations in the ground coordinates (X, Y, theta), the
    tire forces as symbols Y_f, Y_r. Returns a dict of the pieces (done once per process: both
    models start from it)."""
    from sympy.physics import mechanics as me

    X, Y, theta = me.dynamicsymbols("X Y theta")
    q = (X, Y, theta)
    m, Iz, a, b, U = sp.symbols("m I_z a b U", positive=True)
    Yf, Yr, Fx, delta = sp.symbols("Y_f Y_r F_x delta")

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (theta, N.z))
    W = B.orientnew("W", "Axis", (delta, B.z))  # delta: the steer angle, a prescribed input
    O = me.Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", X * N.x + Y * N.y)
    G.set_vel(N, X.diff() * N.x + Y.diff() * N.y)
    G.set_acc(N, X.diff(me.dynamicsymbols._t, 2) * N.x + Y.diff(me.dynamicsymbols._t, 2) * N.y)
    Pf = G.locatenew("P_f", a * B.x)
    Pr = G.locatenew("P_r", -b * B.x)
    Pf.v2pt_theory(G, N, B)
    Pr.v2pt_theory(G, N, B)

    car = me.RigidBody("car", G, B, m, (me.inertia(B, 0, 0, Iz), G))
    F_front = Yf * W.y
    F_rear = Yr * B.y
    F_drive = Fx * B.x  # at the rear axle, along B.x: through G, no yaw moment
    force = F_front + F_rear + F_drive
    moment = Pf.pos_from(G).cross(F_front) + Pr.pos_from(G).cross(F_rear + F_drive)
    speed_constraint = X.diff() * sp.cos(theta) + Y.diff() * sp.sin(theta) - U
    t = me.dynamicsymbols._t
    eqs = (newton(G, m, force, N, [N.x, N.y])
           + euler(car, moment, N, [N.z])
           + [sp.expand(speed_constraint.diff(t))])
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(eqs), reactions=(Fx,),
                                   solver="trig-rational")

    lagr = me.Lagrangian(N, car)
    lagrange_eom = lagrange(lagr, q, forcelist=[(Pf, F_front), (Pr, F_rear)], frame=N,
                            nonholonomic=[speed_constraint], multipliers=[sp.Symbol("lam")])
    lagrange_eom = lagrange_eom.with_solver("trig-rational")
    return dict(q=q, m=m, Iz=Iz, a=a, b=b, U=U, Yf=Yf, Yr=Yr, Fx=Fx, delta=delta, N=N, B=B,
                W=W, O=O, G=G, Pf=Pf, Pr=Pr, car=car, newton=newton_eom, lagrange=lagrange_eom,
                lagrangian=lagr, F_front=F_front, F_rear=F_rear, F_drive=F_drive)


def body_states():
    """The document's state symbols (V, r, theta, X, Y), named v, r, theta, X, Y."""
    return sp.symbols("v r theta X Y")


def to_body(expr, g):
    """A ground-coordinate expression (plain symbols) in the body-axis states: X' = U cos -
    V sin, Y' = U sin + V cos, theta' = r."""
    v, r, theta, _, _ = body_states()
    Xd, Yd, thd = sp.symbols("X_dot Y_dot theta_dot")
    U = g["U"]
    return sp.sympify(expr).xreplace({Xd: U * sp.cos(theta) - v * sp.sin(theta),
                                      Yd: U * sp.sin(theta) + v * sp.cos(theta), thd: r})


def body_rates(g):
    """(V', r') from the Newton-Euler solution, tire forces still symbols Y_f, Y_r; and F_x."""
    v, r, theta, _, _ = body_states()
    sol = g["newton"].solution
    Xdd, Ydd, thdd = sp.symbols("X_ddot Y_ddot theta_ddot")
    vdot = -sol[Xdd] * sp.sin(theta) + sol[Ydd] * sp.cos(theta) - r * g["U"]
    vdot = trig_canonical(to_body(vdot, g), [theta, g["delta"]])
    rdot = trig_canonical(to_body(sol[thdd], g), [theta, g["delta"]])
    fx = trig_canonical(to_body(sol[g["Fx"]], g), [theta, g["delta"]])
    return sp.expand(vdot), sp.expand(rdot), sp.expand(fx)


def kane_rates():
    """Kane's method in body axes (``me.KanesMethod``): generalized speeds u1 (forward), V, r
    of the body, u1 dependent through the velocity constraint u1 = U, so the drive force is
    non-contributing and drops out. Returns (V', r') in plain symbols, tire forces Y_f, Y_r."""
    from sympy.physics import mechanics as me

    X, Y, th = me.dynamicsymbols("X Y theta")
    u1, v, r = me.dynamicsymbols("u1 v r")
    m, Iz, a, b, U = sp.symbols("m I_z a b U", positive=True)
    Yf, Yr, delta = sp.symbols("Y_f Y_r delta")
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (th, N.z))
    W = B.orientnew("W", "Axis", (delta, B.z))
    B.set_ang_vel(N, r * N.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", X * N.x + Y * N.y)
    G.set_vel(N, u1 * B.x + v * B.y)
    Pf = G.locatenew("P_f", a * B.x)
    Pr = G.locatenew("P_r", -b * B.x)
    Pf.v2pt_theory(G, N, B)
    Pr.v2pt_theory(G, N, B)
    car = me.RigidBody("car", G, B, m, (me.inertia(B, 0, 0, Iz), G))
    kd = [X.diff() - (u1 * sp.cos(th) - v * sp.sin(th)),
          Y.diff() - (u1 * sp.sin(th) + v * sp.cos(th)), th.diff() - r]
    km = me.KanesMethod(N, q_ind=[X, Y, th], u_ind=[v, r], u_dependent=[u1], kd_eqs=kd,
                        velocity_constraints=[u1 - U])
    km.kanes_equations([car], [(Pf, Yf * W.y), (Pr, Yr * B.y)])
    sol = km.mass_matrix.LUsolve(km.forcing)
    plain = {u1: U, v: sp.Symbol("v"), r: sp.Symbol("r"), th: sp.Symbol("theta")}
    return sp.expand(sol[0].xreplace(plain)), sp.expand(sol[1].xreplace(plain))


def kane_agreement(vdot, rdot) -> Agreement:
    """Kane's body-axis V', r' against the Newton-Euler ones (tire forces as symbols)."""
    kv, kr = kane_rates()
    diffs = tuple(sp.Integer(0) if is_zero(x - y, ranges=RANGES) else sp.simplify(x - y)
                  for x, y in ((kv, vdot), (kr, rdot)))
    return Agreement(names=("v", "r"), differences=diffs, samples=40,
                     max_abs_difference=max_numeric_difference([kv, kr], [vdot, rdot],
                                                               ranges=RANGES))


def slip_angles(g):
    """The slip angles from the axle points' velocities in the body (front: less the steer),
    in body-axis states: alpha = (wheel heading) - (direction of the contact point velocity)."""
    q = g["q"]
    B = g["B"]
    out = []
    for P, steer in ((g["Pf"], g["delta"]), (g["Pr"], 0)):
        vel = P.vel(g["N"])
        along = trig_canonical(to_body(to_plain(vel.dot(B.x), q), g))
        across = sp.expand(trig_canonical(to_body(to_plain(vel.dot(B.y), q), g)))
        out.append(steer - sp.atan(across / along))
    return tuple(out)


SMALL_STEER = "small steer"


def small_angle(eom: EquationsOfMotion, delta) -> EquationsOfMotion:
    """The equations with the steer angle small: cos delta -> 1, sin delta -> delta (their
    first-order series)."""
    eqs = tuple(sp.expand(e.xreplace({sp.cos(delta): 1, sp.sin(delta): delta}))
                for e in eom.equations)
    return EquationsOfMotion(eom.method, eom.q, eqs, eom.reactions, eom.solver)


def first_order_series(expr, names, order=1):
    """The series of ``expr`` to ``order`` in the small quantities ``names`` together (each
    scaled by eps, expanded in eps, eps -> 1)."""
    eps = sp.Symbol("epsilon")
    scaled = sp.sympify(expr).xreplace({n: eps * n for n in names})
    return sp.expand(sp.series(scaled, eps, 0, order + 1).removeO().subs(eps, 1))


def derive(linear: bool = False) -> Derivation:
    """The derivation; ``linear``: the small-angle case of the same derivation (slip angles,
    steer angle, V and r small; the heading theta not), which is lab4_linear."""
    g = derive_ground()
    v, r, theta, X, Y = body_states()
    m, Iz, a, b, U, Yf, Yr, delta = (g[k] for k in ("m", "Iz", "a", "b", "U", "Yf", "Yr",
                                                    "delta"))
    Cf, Cr = sp.symbols("C_f C_r", positive=True)
    ku, f, delta0 = sp.symbols("k_u f delta0")
    alpha_f, alpha_r = slip_angles(g)
    extra = {}
    if linear:
        small = (v, r, delta)
        nonlinear_alphas = (alpha_f, alpha_r)
        alpha_f, alpha_r = (first_order_series(x, small) for x in (alpha_f, alpha_r))
        g = dict(g, newton=small_angle(g["newton"], delta),
                 lagrange=small_angle(g["lagrange"], delta),
                 F_front=Yf * (g["B"].y - delta * g["B"].x))
        extra["nonlinear_slip_angles"] = nonlinear_alphas
    proof = agreement(g["newton"], g["lagrange"], ranges=RANGES)
    vdot, rdot, fx = body_rates(g)
    tire = {Yf: Cf * alpha_f, Yr: Cr * alpha_r}
    rates = [sp.expand(vdot.subs(tire)), sp.expand(rdot.subs(tire))]
    if linear:
        extra["series_of_nonlinear_rates"] = [
            first_order_series(e, (v, r, delta)) for e in _nonlinear_rates()]
    rhs = sp.Matrix([*rates, r, U * sp.cos(theta) - v * sp.sin(theta),
                     U * sp.sin(theta) + v * sp.cos(theta)])
    fo = FirstOrder(states=(v, r, theta, X, Y), rhs=rhs)
    energy = sp.Rational(1, 2) * m * (U ** 2 + v ** 2) + sp.Rational(1, 2) * Iz * r ** 2
    q = g["q"]
    N = g["N"]
    forces = [(g["Pf"], g["F_front"]), (g["Pr"], g["F_rear"])]
    power_tires = sum((to_body(to_plain(P.vel(N).dot(F), q), g) for P, F in forces),
                      sp.Integer(0))
    power_drive = to_body(to_plain(g["Pr"].vel(N).dot(g["B"].x), q), g) * g["Fx"]
    # the drive force keeping U constant, as each model's own Newton-Euler equations solve it
    # (linear: Y_f delta - m V r, the longitudinal share of the small-steer front force)
    power = sp.expand(power_tires.subs(tire) + power_drive.subs(g["Fx"], fx.subs(tire)))
    power = sp.expand(power.subs(sp.sin(theta) ** 2, 1 - sp.cos(theta) ** 2))
    if not linear:
        extra["kane_agreement"] = kane_agreement(vdot, rdot)
    extra.update({"document_states": ("v", "r", "theta", "X", "Y"),
                  "drive_force": fx, "slip_angles": (alpha_f, alpha_r),
                  "body_rates_in_tire_forces": (vdot, rdot), "ground": g})
    return Derivation(
        newton=g["newton"], lagrange=g["lagrange"], agreement=proof, first_order=fo,
        energy=energy,
        outputs=outputs(alpha_f, alpha_r, tire, fx, power, Cf, Cr, delta),
        symbols={"m": m, "I_z": Iz, "a": a, "b": b, "U": U, "C_f": Cf, "C_r": Cr,
                 "delta": delta, "V": v, "k_u": ku, "f": f,
                 "delta0": delta0, "Y_f": Yf, "Y_r": Yr},
        substitutions=substitutions(m, Iz, a, b, Cf, Cr, delta),
        frames=(N, g["B"], g["W"]),
        points={"O": g["O"], "G": g["G"], "P_f": g["Pf"], "P_r": g["Pr"]},
        lagrangian=g["lagrangian"],
        extra=extra,
    )


def _nonlinear_rates():
    from ...model.registry import get

    return list(get("lab4_nonlinear").derivation.first_order.rhs[:2])


def outputs(alpha_f, alpha_r, tire, fx, power, Cf, Cr, delta):
    Yf, Yr = list(tire)
    return {"alpha_f": alpha_f, "alpha_r": alpha_r, "Y_f": tire[Yf], "Y_r": tire[Yr],
            "F_x": fx.subs(tire), "delta": delta, "power": power}


def substitutions(m, Iz, a, b, Cf, Cr, delta):
    """The model's parameters (SI): L, ab ratio, m, Cf, ku, U, delta0, f; the document's
    I_z = m a b / 2, b = L/(1 + a/b), C_r = ku (a/b) C_f and delta = delta0 sin(2 pi f t)."""
    L, ab, ku, delta0, f = sp.symbols("L ab k_u delta0 f")
    bb = L / (1 + ab)
    aa = L - bb
    return {Iz: m * aa * bb / 2, Cr: ku * (aa / bb) * Cf, a: aa, b: bb,
            delta: delta0 * sp.sin(2 * sp.pi * f * time_symbol())}


def u_critical(p) -> float:
    """The critical speed (m/s) of the linear model for parameters ``p`` (SI):
    U_crit^2 = L^2 C_f C_r / (m (a C_f - b C_r)); infinite (no divergence) when ku >= 1."""
    b = p["L"] / (1 + p["ab"])
    a = p["L"] - b
    cr = p["k_u"] * a / b * p["C_f"]
    den = p["m"] * (a * p["C_f"] - b * cr)
    if den <= 0:
        return math.inf
    return math.sqrt(p["L"] ** 2 * p["C_f"] * cr / den)


def speed_from_multiplier(p, multiplier) -> float:
    """The GUI's oversteer mode: U = multiplier x U_crit (m/s). U_crit exists only for
    ku < 1 (oversteer): for ku >= 1 the determinant never changes sign and U_crit is infinite,
    which is an error here, not a silent inf."""
    if not multiplier > 0:
        raise ParameterError(f"multiplier must be > 0, got {multiplier!r}")
    if p["k_u"] >= 1:
        raise ParameterError(f"k_u = {p['k_u']:g} >= 1: no critical speed (U_crit is infinite; "
                             "the car is stable at every speed); give U instead of a multiplier")
    return multiplier * u_critical(p)


PARAM_RULES = (
    # a, b > 0 follow from L > 0 and a/b > 0: the axles are inside the wheelbase
    ParamRule("L/(1 + ab) < L", "b = L/(1 + a/b) must lie inside the wheelbase L"),
)


def draw(t, y, p):
    """The car from above at time ``t``: body outline, the two wheels (the front one steered by
    delta(t)), the velocity vector of G. Positions in m, in the ground frame. Traced once: see
    eme121.display.sketch."""
    v, r, theta, X, Y = y[:5]
    L = p["L"]
    b = L / (1 + p["ab"])
    a = L - b
    delta = p["delta0"] * sin(2 * math.pi * p["f"] * t)
    G = (X, Y)

    def place(pts, ang=0.0, at=(0.0, 0.0)):
        return rotate(rotate(pts, ang, at), theta, G)

    w = 0.4 * L
    body = [(-1.15 * b, -w / 2), (1.1 * a, -w / 2), (1.3 * a, 0.0), (1.1 * a, w / 2),
            (-1.15 * b, w / 2), (-1.15 * b, -w / 2)]
    tl, tw = 0.35 * L / 2, 0.06 * L
    tire = [(-tl, -tw), (tl, -tw), (tl, tw), (-tl, tw), (-tl, -tw)]
    speed = hypot(p["U"], v)
    scale = 0.8 * L / maximum(speed, 1e-12)
    (tip,) = rotate([(p["U"] * scale, v * scale)], theta, G)
    return [
        Path("body", place(body), color="#34495e", width=2.0),
        Path("rear_wheel", place(tire, 0.0, (-b, 0.0)), color="#000000", width=3.0),
        Path("front_wheel", place(tire, delta, (a, 0.0)), color="#000000", width=3.0),
        Path("velocity", [G, tip], color="#c0392b", width=2.0),
    ]


def params(default_u=None):
    """The parameters (SI), defaults the GUI's inferred defaults with U = U_crit (ku = 0.9)."""
    u = default_u
    if u is None:
        u = u_critical({"L": _L, "ab": 0.85, "m": _M, "C_f": _CF, "k_u": _KU})
    return [
        Param("L", _L, "m", "wheelbase a + b (GUI: 7 ft)", low=0.0),
        Param("ab", 0.85, "", "ratio a/b of the axle distances from G (GUI: 0.85)", low=0.0),
        Param("m", _M, "kg", "mass of the car (GUI number 3600, used as slug)", low=0.0),
        Param("C_f", _CF, "N/rad", "front cornering stiffness (GUI: 210 lb/deg)", low=0.0),
        Param("k_u", _KU, "", "understeer parameter, C_r = k_u (a/b) C_f", low=0.0),
        Param("U", u, "m/s", "forward speed, constant and > 0 (the slip angles divide by U); "
              "default U_crit of ku = 0.9", low=0.0),
        Param("delta0", math.radians(1.0), "rad", "steer amplitude (inferred GUI default 1 deg)",
              low=-0.5, high=0.5, strict_low=False, strict_high=False),
        Param("f", 1.0, "Hz", "steer frequency (inferred GUI default 1 Hz)", low=0.0,
              strict_low=False),
        Param("alpha_max", math.radians(15.0), "rad",
              "largest slip angle the linear tire law is trusted to (GUI: CRITICAL at 15 deg)",
              low=0.0),
    ]


INITIAL = [
    Param("v0", 0.0, "m/s", "initial lateral velocity V(0)"),
    Param("r0", 0.0, "rad/s", "initial yaw rate r(0)"),
    Param("theta0", 0.0, "rad", "initial heading theta(0)"),
    Param("X0", 0.0, "m", "initial X of G"),
    Param("Y0", 0.0, "m", "initial Y of G"),
]

DISPLAY = {
    "v": Display("lateral velocity V", 1 / 0.44704, "mph"),
    "r": Display("yaw rate r", 180.0 / math.pi, "deg/s"),
    "theta": Display("heading theta", 180.0 / math.pi, "deg"),
    "X": Display("X", 1 / FT, "ft"),
    "Y": Display("Y", 1 / FT, "ft"),
    "Y_f": Display("front tire force", 1 / 4.4482216152605, "lbf"),
    "Y_r": Display("rear tire force", 1 / 4.4482216152605, "lbf"),
    "alpha_f": Display("front slip angle", 180.0 / math.pi, "deg"),
    "alpha_r": Display("rear slip angle", 180.0 / math.pi, "deg"),
}

CONDITIONS = (
    Condition("linear tire", "Max(Abs(alpha_f), Abs(alpha_r)) <= alpha_max",
              "the tire force is C alpha only for small slip angles; the GUI itself warns at "
              "8 deg and calls 15 deg CRITICAL",
              example=Example(20.0, params={"U": 2.0 * u_critical(
                  {"L": _L, "ab": 0.85, "m": _M, "C_f": _CF, "k_u": _KU})},
                  initial={"r0": 0.02})),
)


MODEL = Model(
    id="lab4_nonlinear",
    title="Half car, nonlinear slip angles",
    section="4.4",
    params=params(),
    initial=INITIAL,
    derive=derive,
    geometry=Sketch(draw),
    display=DISPLAY,
    param_rules=PARAM_RULES,
    conditions=CONDITIONS,
    sample_ranges=RANGES,
    power="power",
)


# --- the stability of the linear model ------------------------------------------------------------

def lateral_system(derivation):
    """The linear model's (V, r) system matrix A (V' , r' = A (V, r) + B delta) in the
    document's symbols, its determinant, trace and the critical speed: a dict."""
    s = derivation.symbols
    v, r = s["V"], sp.Symbol("r")
    rates = sp.Matrix(derivation.first_order.rhs[:2])
    A = rates.jacobian([v, r])
    det = sp.factor(sp.cancel(A.det()))
    trace = sp.expand(A.trace())
    U = s["U"]
    u2 = sp.Symbol("U2", positive=True)
    roots = sp.solve(sp.numer(sp.together(det)).subs(U ** 2, u2), u2)
    return {"A": A, "det": det, "trace": trace, "U_crit_squared": sp.factor(roots[0])}


# --- the GUI's result panel --------------------------------------------------------------------

def gui_panel(t, y, p) -> dict:
    """The GUI's "simulation output" panel at time ``t`` and state ``y`` (SI) for parameters
    ``p`` (SI), in the GUI's units and as its listing computes them: speed sqrt(U^2 + V^2), the
    yaw rate in deg/s, theta mod 360 deg, and the tire forces and slip angles from the LINEAR
    slip-angle formulas (``getTireForces``), whichever model ran."""
    from .units import convert, from_si

    v, r, theta = float(y[0]), float(y[1]), float(y[2])
    b = p["L"] / (1 + p["ab"])
    a = p["L"] - b
    cr = p["k_u"] * a / b * p["C_f"]
    steer = p["delta0"] * math.sin(2 * math.pi * p["f"] * t)
    af = steer - (v + a * r) / p["U"]
    ar = (b * r - v) / p["U"]
    deg = 180.0 / math.pi
    return {
        "time": t,
        "speed (mph)": from_si(math.hypot(p["U"], v), "speed"),
        "yaw rate": r * deg,
        "Yf (lb)": from_si(p["C_f"] * af, "force"),
        "Yr (lb)": from_si(cr * ar, "force"),
        "theta": (theta * deg) % 360.0,
        "Cf": convert(p["C_f"], "N/radian", "lbf/degree"),
        "Cr": convert(cr, "N/radian", "lbf/degree"),
        "steering angle": steer * deg,
        "slip angle (deg) front tire": math.copysign((abs(af) * deg) % 360.0, af),
        "slip angle (deg) rear tire": math.copysign((abs(ar) * deg) % 360.0, ar),
        "V (mph)": from_si(v, "speed"),
    }


def gui_params(L_ft=7.0, ab=0.85, mass=3600.0, cf_lb_deg=210.0, ku=_KU, U_mph=None,
               multiplier=None, delta0_deg=1.0, f=1.0, mass_means="slug") -> dict:
    """The model's SI parameters from GUI inputs in the document's units (through pint). Give
    ``U_mph`` (the GUI's understeer mode) or ``multiplier`` (oversteer mode, U = multiplier x
    U_crit, an error for ku >= 1)."""
    from .units import gui_mass_to_kg, to_si

    p = {"L": to_si(L_ft, "length"), "ab": ab, "m": gui_mass_to_kg(mass, mass_means),
         "C_f": to_si(cf_lb_deg, "cornering"), "k_u": ku,
         "delta0": to_si(delta0_deg, "angle"), "f": f}
    if (U_mph is None) == (multiplier is None):
        raise ParameterError("give exactly one of U_mph and multiplier")
    p["U"] = to_si(U_mph, "speed") if U_mph is not None else speed_from_multiplier(p, multiplier)
    return p
