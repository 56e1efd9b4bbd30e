"""Homework, textbook problem 7.2(e) (document 3.3): a torque-free rigid body spinning about a
principal axis, perturbed by an impulse; the stability of spin about each principal axis.

The body: principal moments I_1, I_2, I_3 about its body axes 1, 2, 3 through the mass centre
(fixed in space: no force acts, so the mass centre moves uniformly and is taken as the origin).
No moment acts.

States (the first-order form integrated): the body rates ``p, q, r`` about axes 1, 2, 3 (the
document's names: it writes the spin about axis 1 as Omega and the small rates about axes 2 and 3
as q(t) and r(t)) and the attitude as the Euler parameters (unit quaternion) ``e0, e1, e2, e3`` of
the body frame B relative to the inertial frame N (sympy's ``orientnew(..., "Quaternion", ...)``
convention). A quaternion rather than three angles: every angle set is singular somewhere (a
tumbling body reaches the singular attitude), the quaternion rate is polynomial, and its unit norm
is a conserved quantity that checks the integration.

The document's initial condition, fixed by its own expressions: the impulse ``Imp`` is an angular
impulse about axis 2 (it writes q(0) = Imp/I_yy, so its y axis is axis 2 and I_yy = I_2), given to
a body spinning at Omega about axis 1 (eq. (1) has Omega multiplying the rate about axis 3), with
r(0) = 0. Omega and Imp are therefore not model parameters: they are the initial body rates
p(0) = Omega and q(0) = Imp/I_2 (:func:`spin_initial` builds the initial state for a spin about
any of the three axes, with that axis vertical).

Derivations (see :func:`derive`):

1. Newton-Euler on the quaternion frame with the body rates as generalized speeds: ``euler`` on a
   ``RigidBody`` with zero moment (dH/dt taken in N); the quaternion rates from the frame's own
   angular velocity (sympy's ``orientnew``), solved with the unit-norm constraint.
2. Kane's method (``KanesMethod``) with the same body rates as generalized speeds on a body frame
   oriented by three body angles (a body 3-2-1 sequence): independent of (1) (partial angular
   velocities and generalized inertia forces instead of dH/dt).
3. In the three body angles, Newton-Euler (``euler`` with the angular velocity that sympy derives
   from the angles) and Lagrange (``LagrangesMethod`` on T): both :class:`EquationsOfMotion` in the
   same coordinates, compared with ``agreement``; their accelerations, mapped to body-rate
   derivatives, are also compared with (1).

The ``agreement`` field holds the combined proof: the angle accelerations (3, Newton-Euler vs
Lagrange) and the body-rate derivatives (1 vs 2), each difference proved zero.

Parameters: the document gives no numbers. The defaults are the principal moments of a uniform
12 kg box (a brick) of edges 0.3 x 0.2 x 0.1 m along axes 1, 2, 3: I_1 = 0.05, I_2 = 0.10,
I_3 = 0.13 kg m^2, so axis 1 is the minor axis, axis 2 the intermediate, axis 3 the major; spin
at Omega = 10 rad/s with a kick of 1 % of it (Imp = 0.01 N m s about axis 2).
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Path, Sketch, maximum, sqrt
from ...errors import ParameterError
from ...lazymodule import mechanics as me
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Model, Param, ParamRule
from ...symbolic.mechanics import (
    Agreement,
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    is_zero,
    lagrange,
    max_numeric_difference,
    plain_symbols,
    solve_trig_rational,
    time_symbol,
    to_plain,
)

RANGES = {
    "p": (-3.0, 3.0), "q": (-3.0, 3.0), "r": (-3.0, 3.0),
    "e0": (-1.0, 1.0), "e1": (-1.0, 1.0), "e2": (-1.0, 1.0), "e3": (-1.0, 1.0),
    # body angles: away from the 3-2-1 singularity theta = +-pi/2
    "phi": (-3.0, 3.0), "theta": (-1.2, 1.2), "psi": (-3.0, 3.0),
    "phi_dot": (-2.0, 2.0), "theta_dot": (-2.0, 2.0), "psi_dot": (-2.0, 2.0),
}
DEFAULT_OMEGA = 10.0  # rad/s
DEFAULT_KICK = 0.1  # rad/s: Imp / I_2 with Imp = 0.01 N m s
BOX_SCALE = 0.3  # m: the drawn box's longest edge


def _inertia_symbols():
    return sp.symbols("I_1 I_2 I_3", positive=True)


def derive() -> Derivation:
    t = time_symbol()  # dynamicsymbols' time symbol (me.dynamicsymbols._t)
    I1, I2, I3 = _inertia_symbols()
    Omega, Imp, k = sp.symbols("Omega Imp k", real=True)
    rates = me.dynamicsymbols("p q r")
    quat = me.dynamicsymbols("e0 e1 e2 e3")
    p, q, r = rates
    N = me.ReferenceFrame("N")
    O = me.Point("O")  # the mass centre, at rest (no force)
    O.set_vel(N, 0)

    # --- (1) Newton-Euler, quaternion frame, body rates as generalized speeds ------------------
    B = N.orientnew("B", "Quaternion", quat)
    # the quaternion rates: B's angular velocity (from sympy, in e and e') equals p, q, r along
    # B's axes, with the unit norm kept (e . e' = 0); four linear equations for e'
    states_dyn = tuple(rates) + tuple(quat)
    plain, plain_dots, _ = plain_symbols(states_dyn)
    w_from_e = B.ang_vel_in(N)
    kin_eqs = [w_from_e.dot(B.x) - p, w_from_e.dot(B.y) - q, w_from_e.dot(B.z) - r,
               sum(e * e.diff(t) for e in quat)]
    kin_sol = _solve_linear([to_plain(x, states_dyn) for x in kin_eqs], plain_dots[3:])
    # with |e| = 1 the solution is the familiar e' = 1/2 Q(e) w; solved for any e it carries
    # |e|^2 in the denominator: the polynomial form (numerator) is the solution on |e| = 1,
    # and it keeps |e| constant for any |e| (Q is skew-symmetric; checked in the tests)
    norm2 = sum(e**2 for e in plain[3:])
    e_rates = [sp.factor(sp.cancel(x * norm2)) for x in kin_sol]
    B.set_ang_vel(N, p * B.x + q * B.y + r * B.z)
    body = me.RigidBody("body", O, B, 1, (me.inertia(B, I1, I2, I3), O))
    ne_rate_eqs = euler(body, 0 * N.x, N, [B.x, B.y, B.z])
    ne_rates = [sp.factor(x) for x in
                _solve_linear([to_plain(x, states_dyn) for x in ne_rate_eqs], plain_dots[:3])]

    # --- (2) Kane: body angles as coordinates, body rates as generalized speeds ----------------
    phi, theta, psi = angles = me.dynamicsymbols("phi theta psi")
    E = N.orientnew("E", "Body", (psi, theta, phi), "ZYX")  # body 3-2-1: yaw psi, pitch, roll
    w_E = E.ang_vel_in(N)  # from the angles and their rates
    kd = [p - w_E.dot(E.x), q - w_E.dot(E.y), r - w_E.dot(E.z)]
    # the generalized speeds are the body rates: E's angular velocity written in them (Kane's
    # kinematic equations kd tie them to the angle rates)
    E.set_ang_vel(N, p * E.x + q * E.y + r * E.z)
    body_k = me.RigidBody("body_k", O, E, 1, (me.inertia(E, I1, I2, I3), O))
    kane = me.KanesMethod(N, q_ind=list(angles), u_ind=list(rates), kd_eqs=kd)
    kane.kanes_equations([body_k], [])
    kane_sol = kane.mass_matrix.LUsolve(kane.forcing)
    kane_rates = [to_plain(sp.factor(x), states_dyn) for x in kane_sol]

    # --- (3) the same body in the three angles: Newton-Euler and Lagrange ------------------------
    E2 = N.orientnew("E2", "Body", (psi, theta, phi), "ZYX")
    body_a = me.RigidBody("body_a", O, E2, 1, (me.inertia(E2, I1, I2, I3), O))
    newton_eom = EquationsOfMotion("Newton-Euler", tuple(angles),
                                   tuple(euler(body_a, 0 * N.x, N, [E2.x, E2.y, E2.z])),
                                   solver="trig-rational")
    lag = lagrange(me.Lagrangian(N, body_a), tuple(angles))
    lagrange_eom = EquationsOfMotion("Lagrange", lag.q, lag.equations, solver="trig-rational")
    angle_proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # the angle accelerations (Lagrange) mapped to body-rate derivatives: w = W(a) a', so
    # w' = d/dt (W(a) a') with a'' from Lagrange, against Euler's equations (1) at w = W(a) a'
    w_a = [E2.ang_vel_in(N).dot(e) for e in (E2.x, E2.y, E2.z)]
    a_dd = {a.diff(t, 2): sol for a, sol in zip(angles, _dyn(lagrange_eom.accelerations, angles))}
    w_dot_lagrange = [sp.diff(w, t).subs(a_dd) for w in w_a]
    at_w = dict(zip(plain[:3], w_a))
    euler_at_w = [x.subs(at_w) for x in ne_rates]
    bridge = [to_plain(a - b, tuple(angles)) for a, b in zip(w_dot_lagrange, euler_at_w)]
    bridge_max = max_numeric_difference(bridge, [0] * 3, ranges=RANGES)

    rate_diffs = tuple(sp.Integer(0) if is_zero(a - b, ranges=RANGES) else sp.simplify(a - b)
                       for a, b in zip(ne_rates, kane_rates))
    rate_max = max_numeric_difference(ne_rates, kane_rates, ranges=RANGES)
    rate_proof = Agreement(names=("p", "q", "r"), differences=rate_diffs, samples=40,
                           max_abs_difference=rate_max)
    # the combined proof: the angle accelerations (Newton-Euler = Lagrange) and the body-rate
    # derivatives (Newton-Euler = Kane), each difference proved zero; the bridge from the
    # angles to the body rates is checked at random states (its exact proof, a trig identity in
    # three angles, costs several seconds and is done in the tests)
    proof = Agreement(
        names=angle_proof.names + rate_proof.names,
        differences=angle_proof.differences + rate_proof.differences,
        samples=angle_proof.samples,
        max_abs_difference=max(angle_proof.max_abs_difference, rate_max, bridge_max),
    )

    # --- first-order form, energy, outputs ----------------------------------------------------
    ps, qs, rs = plain[:3]
    es = plain[3:]
    fo = FirstOrder(states=plain, rhs=sp.Matrix(ne_rates + [to_plain(x, states_dyn)
                                                            for x in e_rates]))
    T = to_plain(body.kinetic_energy(N), states_dyn)
    H_body = body.angular_momentum(O, N)
    H_N = [to_plain(sp.expand(H_body.express(N).dot(n)), states_dyn) for n in (N.x, N.y, N.z)]
    H_mag = sp.sqrt((I1 * ps) ** 2 + (I2 * qs) ** 2 + (I3 * rs) ** 2)
    dcm = to_plain(N.dcm(B), states_dyn)  # columns: B's axes in N
    outputs = {
        "H": H_mag,
        "H_X": H_N[0], "H_Y": H_N[1], "H_Z": H_N[2],
        # the vertical (N.z) component of each body axis: +-1 when that axis is vertical
        "axis1_Z": dcm[2, 0], "axis2_Z": dcm[2, 1], "axis3_Z": dcm[2, 2],
        "e_norm": sp.sqrt(sum(e**2 for e in es)),
    }

    # --- the linearization about the spin (Omega, 0, 0) -------------------------------------------
    lin = linearized_rates(ne_rates, plain, Omega)
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=sp.expand(T),
        outputs=outputs,
        symbols={"I_1": I1, "I_2": I2, "I_3": I3, "I_yy": I2, "Omega": Omega, "Imp": Imp,
                 "k": k, "p": ps, "q": qs, "r": rs},
        frames=(N, B, E, E2),
        points={"O": O},
        lagrangian=me.Lagrangian(N, body_a),
        extra={
            "kinematics_solution": kin_sol,
            "e_rates": [to_plain(x, states_dyn) for x in e_rates],
            "newton_euler_rates": ne_rates,
            "newton_euler_equations": [to_plain(x, states_dyn) for x in ne_rate_eqs],
            "kane_rates": kane_rates,
            "kane": kane,
            "kane_kd": kd,
            "angle_agreement": angle_proof,
            "rate_agreement": rate_proof,
            "angles_to_rates": bridge,
            "angles_to_rates_max": bridge_max,
            "linearized": lin,
            "k_elimination": k_by_elimination(lin, plain, Omega),
            "k_jacobian": k_by_jacobian(ne_rates, plain, Omega),
            "H_body": H_body.to_matrix(B),
            "dcm": dcm,
        },
    )


def _solve_linear(eqs, unknowns):
    """The unknowns of linear equations (plain symbols), solved exactly (sympy's DomainMatrix
    over the rational functions of the other symbols)."""
    a_mat, b_vec = sp.linear_eq_to_matrix(eqs, list(unknowns))
    return solve_trig_rational(a_mat, b_vec)


def _dyn(exprs, q):
    """Plain q, q_dot back to q(t), q'(t) (the inverse of ``to_plain`` for these symbols)."""
    qs, qds, _ = plain_symbols(q)
    back = {}
    for x, s, sd in zip(q, qs, qds):
        back[sd] = x.diff(time_symbol())
        back[s] = x
    return [sp.sympify(e).xreplace(back) for e in exprs]


def linearized_rates(rates, plain, Omega, axis=1):
    """Euler's rate equations linearized about the steady spin at Omega about ``axis``: the
    rates of the two transverse body rates, to first order in them (a series in a small
    parameter, not a hand-typed formula). Returns {transverse rate symbol: its rate}."""
    eps = sp.Symbol("epsilon")
    ws = list(plain[:3])
    j = axis - 1
    subs = {w: (Omega if i == j else eps * w) for i, w in enumerate(ws)}
    out = {}
    for i, w in enumerate(ws):
        if i == j:
            continue
        series = sp.expand(rates[i].subs(subs, simultaneous=True))
        out[w] = sp.expand(series.coeff(eps, 1))  # the O(eps) term, eps * w' = eps * (...)
    return out


def k_by_elimination(lin, plain, Omega):
    """k in q'' + k q = 0, by differentiating the q equation and substituting the r equation
    (the document's route): q'' = (dq'/dr) r' = -k q."""
    qs, rs = plain[1], plain[2]
    qdd = sp.diff(lin[qs], rs) * lin[rs]  # q' = a r  =>  q'' = a r'
    assert sp.diff(qdd, rs) == 0  # decoupled: q'' depends on q only
    return sp.factor(-sp.diff(qdd, qs))


def k_by_jacobian(rates, plain, Omega, axis=1):
    """k from the Jacobian of the NONLINEAR Euler equations at the spin (Omega about ``axis``):
    the transverse block has eigenvalues lambda with lambda^2 = -k (trace 0), so k = its
    determinant."""
    ws = list(plain[:3])
    j = axis - 1
    at = {w: (Omega if i == j else 0) for i, w in enumerate(ws)}
    others = [i for i in range(3) if i != j]
    jac = sp.Matrix(rates).jacobian(ws).subs(at)
    block = jac.extract(others, others)
    assert sp.simplify(block.trace()) == 0
    return sp.factor(block.det())


def k_spin(inertia, axis, Omega):
    """k = (I_j - I_k)(I_j - I_l) Omega^2 / (I_k I_l) for spin about ``axis`` j (numbers or
    symbols): positive for the largest and the smallest moment (bounded nutation at sqrt(k)),
    negative for the intermediate one (exponential growth at sqrt(-k))."""
    j = axis - 1
    Ij = inertia[j]
    Ik, Il = (inertia[i] for i in range(3) if i != j)
    return (Ij - Ik) * (Ij - Il) * Omega**2 / (Ik * Il)


def axis_vertical_quaternion(axis):
    """Euler parameters (e0, e1, e2, e3) that put body axis ``axis`` along N.z (axis 1: a
    quarter turn about N.y; axis 2: about -N.x; axis 3: the identity)."""
    c = math.cos(math.pi / 4)
    return {1: (c, 0.0, -c, 0.0), 2: (c, c, 0.0, 0.0), 3: (1.0, 0.0, 0.0, 0.0)}[axis]


def spin_initial(axis=1, Omega=DEFAULT_OMEGA, kick=DEFAULT_KICK):
    """Initial conditions for a spin at Omega about body axis ``axis`` (1, 2 or 3), with that
    axis vertical, after an impulse that gives the next axis (2 for 1, 3 for 2, 1 for 3) the
    rate ``kick`` (= Imp / I of that axis)."""
    if axis not in (1, 2, 3):
        raise ParameterError(f"axis (the spin axis) must be 1, 2 or 3, got {axis!r}")
    w = [0.0, 0.0, 0.0]
    w[axis - 1] = float(Omega)
    w[axis % 3] = float(kick)
    e = axis_vertical_quaternion(axis)
    return {"p0": w[0], "q0": w[1], "r0": w[2], "e00": e[0], "e10": e[1], "e20": e[2], "e30": e[3]}


def dcm_body_to_inertial(e):
    """The 3x3 matrix whose columns are B's axes in N, for Euler parameters ``e`` (sympy's
    quaternion convention; the tests compare it with ``N.dcm(B)``). ``e`` is normalized.
    Numbers or expressions (an array of objects then)."""
    norm = sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2 + e[3] ** 2)
    e0, e1, e2, e3 = (e[i] / norm for i in range(4))
    return np.array([
        [e0**2 + e1**2 - e2**2 - e3**2, 2 * (e1 * e2 - e0 * e3), 2 * (e1 * e3 + e0 * e2)],
        [2 * (e1 * e2 + e0 * e3), e0**2 - e1**2 + e2**2 - e3**2, 2 * (e2 * e3 - e0 * e1)],
        [2 * (e1 * e3 - e0 * e2), 2 * (e2 * e3 + e0 * e1), e0**2 - e1**2 - e2**2 + e3**2],
    ])


def box_edges(p):
    """Edges (a, b, c) along axes 1, 2, 3 of the uniform box with the body's principal moments,
    a^2 = 6 (I_2 + I_3 - I_1) / m etc., scaled so the longest is ``BOX_SCALE`` (the drawing
    does not know the mass). Numbers or expressions."""
    I = (p["I_1"], p["I_2"], p["I_3"])
    edges = [sqrt(maximum(I[(i + 1) % 3] + I[(i + 2) % 3] - I[i], 0.0)) for i in range(3)]
    longest = maximum(maximum(edges[0], edges[1]), edges[2])
    return np.array([BOX_SCALE * edge / longest for edge in edges])


def _nonzero(n):
    """``n`` where it is positive, else 1 (a divisor for a vector of length ``n``, zero where
    ``n`` is): numbers or expressions (sympy's Piecewise)."""
    if hasattr(n, "free_symbols"):
        return sp.Piecewise((n, n > 0), (1.0, True))
    return n if n > 0 else 1.0


def draw(t, y, p):
    """The inertia-equivalent box (its two faces normal to axis 1 and the four edges joining
    them), the three body axes (1 red, 2 green, 3 blue), and the angular momentum H (fixed in
    space, black; a point at the centre while the body is at rest). Coordinates: N, z up, the
    mass centre at the origin; traced once, in space (see eme121.display.sketch), seen in the
    animation's oblique view."""
    C = dcm_body_to_inertial(y[3:7])

    def world(v):  # C v
        return tuple(C[i, 0] * v[0] + C[i, 1] * v[1] + C[i, 2] * v[2] for i in range(3))

    a, b, c = (edge / 2 for edge in box_edges(p))
    corners = [world((sx * a, sy * b, sz * c)) for sx in (-1, 1)
               for sy, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    origin = (0.0, 0.0, 0.0)
    shapes = []
    for k, name in enumerate(("face_minus1", "face_plus1")):
        loop = corners[4 * k:4 * k + 4]
        shapes.append(Path(name, [*loop, loop[0]], color="#7f8c8d", width=1.5))
    for k in range(4):
        shapes.append(Path(f"edge{k}", [corners[k], corners[4 + k]], color="#7f8c8d", width=1.5))
    length = 0.75 * BOX_SCALE
    for i, color in enumerate(("#c0392b", "#27ae60", "#2980b9")):
        shapes.append(Path(f"axis{i + 1}", [origin, tuple(length * C[j, i] for j in range(3))],
                           color=color, width=3.0))
    h_body = (p["I_1"] * y[0], p["I_2"] * y[1], p["I_3"] * y[2])
    h = world(h_body)
    # |H| = |h_body| (C is a rotation)
    n = _nonzero(sqrt(h_body[0] ** 2 + h_body[1] ** 2 + h_body[2] ** 2))
    shapes.append(Path("H", [origin, tuple(1.1 * BOX_SCALE * hi / n for hi in h)],
                       color="#000000", width=2.0))
    return shapes


#: principal moments of a rigid body obey the triangle inequality: each is at most the sum of
#: the other two (I_3 <= I_1 + I_2: the sum of x^2 + y^2 dm is at most that of (y^2 + z^2) +
#: (x^2 + z^2) dm); equality is a flat lamina (a relative 1e-12 allowed for its round-off)
PARAM_RULES = tuple(
    ParamRule(f"{a} <= ({b} + {c})*(1 + 1e-12)",
              f"the triangle inequality on the principal moments of inertia: {a} <= {b} + {c} "
              f"for a rigid body")
    for a, b, c in (("I_1", "I_2", "I_3"), ("I_2", "I_1", "I_3"), ("I_3", "I_1", "I_2")))


_E0 = spin_initial(1)
MODEL = Model(
    id="hw_7_2e",
    title="Torque-free spinning body",
    section="3.3",
    params=[
        Param("I_1", 0.05, "kg m^2", "principal moment of inertia about body axis 1", low=0.0),
        Param("I_2", 0.10, "kg m^2", "principal moment of inertia about body axis 2", low=0.0),
        Param("I_3", 0.13, "kg m^2", "principal moment of inertia about body axis 3", low=0.0),
    ],
    initial=[
        Param("p0", _E0["p0"], "rad/s", "initial body rate about axis 1 (Omega for the "
              "document's spin)", low=-1e4, high=1e4),
        Param("q0", _E0["q0"], "rad/s", "initial body rate about axis 2 (Imp/I_yy)",
              low=-1e4, high=1e4),
        Param("r0", _E0["r0"], "rad/s", "initial body rate about axis 3", low=-1e4, high=1e4),
        *(Param(f"e{i}0", _E0[f"e{i}0"], "", f"initial Euler parameter e{i} (unit quaternion)",
                low=-1.0, high=1.0, strict_low=False, strict_high=False) for i in range(4)),
    ],
    derive=derive,
    geometry=Sketch(draw, dim=3),  # seen in the animation's oblique_view()
    param_rules=PARAM_RULES,
    sample_ranges=RANGES,
    display={
        "p": Display("body rate p (axis 1)", 1.0, "rad/s"),
        "q": Display("body rate q (axis 2)", 1.0, "rad/s"),
        "r": Display("body rate r (axis 3)", 1.0, "rad/s"),
        "H": Display("|H|", 1.0, "N m s"),
        "e_norm": Display("|e| (quaternion norm)", 1.0, ""),
    },
)
