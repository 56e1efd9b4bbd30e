"""Midterm problems 2 and 3 (document 2.1.4-2.1.6, key 2.2): a rolling cylinder with a radial
slot, a spring-mass in the slot, driven by a prescribed torque.

A cylinder of mass m_c (the student's solution writes M), centroidal moment of inertia I_c
(written I) and radius R rolls without slip on flat ground. A torque tau(t) acts on it. A mass m
slides without friction in a straight slot through the centre, held by a spring k attached to
the centre. Coordinates, as in the document: theta, the cylinder's rotation, and x, the position
of the mass along the slot measured from the centre.

The figure is missing; the geometry is read off the document's own expressions:
- rolling to the right is theta increasing: eq. (3) is M (R theta'') horizontally "positive to
  the right", so theta is clockwise positive and the centre moves at R theta' to the right;
- at theta = 0 the slot points straight up: V = 1/2 k x^2 + m g x cos(theta) puts the mass at
  height x cos(theta) above the centre, and the kinetic energy's velocity components
  (x' + R theta' sin(theta), R theta' cos(theta) + x theta') are those of a point at x along a
  direction (sin(theta), cos(theta)) of a wheel rolling at R theta';
- eq. (2) has "- T" with gravity's component m g sin(theta) along the direction of increasing
  theta, so T is the slot's normal force on the mass, positive against that direction;
- eq. (3) has "- F_f": F_f is the ground's friction on the cylinder, positive to the LEFT;
  eq. (5) "tau + F_f R + T x = I theta''" then has tau clockwise (driving the roll to the right).
- the spring force is -k x, so the spring is relaxed with the mass at the centre: the slot must
  run through the centre (we take it along a diameter, |x| < R).

Frames: N is inertial, N.x to the right, N.y up, N.z out of the page. B turns with the cylinder
(clockwise theta: B = N rotated by -theta about N.z); B.y is the slot direction (the document's
"x direction, positive upward"), B.x the direction of increasing theta across the slot.

The torque is a symbol tau in the derivation (as in the document); the model's numerics
substitute the profile tau(t) = tau0 for 0 <= t < t_off and 0 after (the torque is switched
off at t_off), in the plain time symbol ``t`` that :class:`~eme121.model.Model` compiles with.
``torque_off_switch`` restarts the integrator exactly at the jump; ``torque_work`` is the
torque's work for the work-energy balance; ``slip_event`` (|F_f| = mu N), ``slot_end_event``
(|x| = R) and ``lift_off_event`` (N = 0) mark where the model stops describing the system.

Solving: the shared ``EquationsOfMotion.solution`` (LUsolve + sp.simplify) took 15-50 s on the
5x5 Newton-Euler system; :class:`TrigRationalEquations` solves it exactly over polynomials in
sin(theta), cos(theta) and reduces with sin^2 + cos^2 = 1 (:func:`trig_canonical`) in under a
second, with the same result (the agreement proof compares them).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from ..geometry import Circle, Polyline, spring
from ..mechanics import (
    EquationsOfMotion,
    agreement,
    euler,
    first_order,
    lagrange,
    newton,
    plain_symbols,
    to_plain,
)
from ..model import T_SYMBOL, Derivation, Display, Model, Param
from ..simulate import Event, Switch

G = 9.81

# ranges for the random-state checks (agreement, errata): the slot is |x| < R, angles any
RANGES = {
    "theta": (-math.pi, math.pi),
    "x": (-0.3, 0.3),
    "theta_dot": (-6.0, 6.0),
    "x_dot": (-2.0, 2.0),
    "theta_ddot": (-10.0, 10.0),
    "x_ddot": (-10.0, 10.0),
    "tau": (-5.0, 5.0),
    "t": (0.0, 5.0),
}


# --- a faster exact solve (candidate for eme121.mechanics) ------------------------------------

def trig_canonical(expr, angle):
    """``expr`` as one fraction p/q in sin(angle), cos(angle) and the other symbols, with p and q
    reduced modulo sin^2 + cos^2 = 1 (no sin^2 left) and common factors cancelled. Exact, and
    fast where ``sp.simplify`` is not (seconds instead of a minute here)."""
    s_, c_ = sp.Dummy("s"), sp.Dummy("c")
    e = sp.sympify(expr).xreplace({sp.sin(angle): s_, sp.cos(angle): c_})
    if e.has(angle):  # the angle appears otherwise (sin(2 theta), theta itself): leave it
        return sp.cancel(sp.sympify(expr))
    num, den = sp.fraction(sp.cancel(sp.together(e)))
    ideal = [s_ ** 2 + c_ ** 2 - 1]
    num = sp.reduced(sp.expand(num), ideal, s_, c_)[1]
    den = sp.reduced(sp.expand(den), ideal, s_, c_)[1]
    out = sp.cancel(num / den)
    return sp.factor_terms(out).xreplace({s_: sp.sin(angle), c_: sp.cos(angle)})


@dataclass(frozen=True)
class TrigRationalEquations(EquationsOfMotion):
    """EquationsOfMotion whose ``solution`` is computed exactly over polynomials in sin(angle),
    cos(angle) (sympy's DomainMatrix LU solve, then :func:`trig_canonical`) instead of
    ``LUsolve`` + ``sp.simplify``: on this 5x5 Newton-Euler system the shared route took
    15-50 s (the simplify), this one under a second. The equations must be rational in the
    other symbols and in sin/cos of the one ``angle`` (a plain symbol), as here.

    Candidate for eme121.mechanics: ``EquationsOfMotion(..., angles=(theta,))``."""

    angle: object = None

    @cached_property
    def solution(self) -> dict:
        from sympy.polys.matrices import DomainMatrix

        _, _, qdds = plain_symbols(self.q)
        eqs = [to_plain(e, self.q) for e in self.equations]
        unknowns = list(qdds) + list(self.reactions)
        a_mat, b_vec = sp.linear_eq_to_matrix(eqs, unknowns)
        s_, c_ = sp.Dummy("s"), sp.Dummy("c")
        swap = {sp.sin(self.angle): s_, sp.cos(self.angle): c_}
        a_dm = DomainMatrix.from_Matrix(a_mat.xreplace(swap))
        b_dm = DomainMatrix.from_Matrix(b_vec.xreplace(swap))
        field = a_dm.domain.unify(b_dm.domain)
        a_dm, b_dm = a_dm.convert_to(field).to_field(), b_dm.convert_to(field).to_field()
        if a_dm.det() == 0:
            raise ValueError(f"{self.method}: the equations do not determine {unknowns}")
        x = a_dm.lu_solve(b_dm).to_Matrix().xreplace({s_: sp.sin(self.angle),
                                                       c_: sp.cos(self.angle)})
        return {u: trig_canonical(v, self.angle) for u, v in zip(unknowns, x)}


def torque_profile(tau0, t_off, t=T_SYMBOL):
    """tau(t): tau0 while t < t_off, then 0 (the torque switched off)."""
    return tau0 * sp.Piecewise((1, t < t_off), (0, True))


def derive() -> Derivation:
    theta, x = me.dynamicsymbols("theta x")
    q = (theta, x)
    m_c, I_c, R, m, k, g = sp.symbols("m_c I_c R m k g", positive=True)
    tau = sp.Symbol("tau", real=True)  # the prescribed torque tau(t), clockwise positive
    tau0, t_off = sp.symbols("tau0 t_off", real=True)
    # slot force, ground normal force, friction (plain symbols: the errata solve for them by name)
    T, Nf, F_f = sp.symbols("T N F_f")
    xd = x.diff()

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (-theta, N.z))  # clockwise theta: rolling to the right
    # contact point: instantaneously at rest (rolling without slip)
    P = me.Point("P")
    P.set_vel(N, 0)
    C = P.locatenew("C", R * N.y)
    C.v2pt_theory(P, N, B)  # v_C = v_P + omega x r_C/P = R theta' N.x
    C.set_acc(N, C.vel(N).dt(N))  # flat ground: the centre moves on a straight line
    # the mass in the slot: V_S = V_C + omega x r + V_rel, a_S = a_C + alpha x r + omega x
    # (omega x r) + 2 omega x V_rel + a_rel
    S = C.locatenew("S", x * B.y)
    S.set_vel(B, xd * B.y)
    S.v1pt_theory(C, N, B)
    S.a1pt_theory(C, N, B)

    # --- Newton-Euler: five equations for theta'', x'', T, N, F_f ---------------------------
    on_mass = -k * x * B.y - m * g * N.y - T * B.x
    on_cylinder = k * x * B.y + T * B.x - m_c * g * N.y + Nf * N.y - F_f * N.x
    moment = (-tau * N.z                       # the torque, clockwise
              + (-R * N.y).cross(-F_f * N.x)    # friction at the contact point
              + (x * B.y).cross(T * B.x))       # the slot's push, where the mass is
    cyl = me.RigidBody("cylinder", C, B, m_c, (me.inertia(B, 0, 0, I_c), C))
    eqs = [
        *newton(S, m, on_mass, N, [B.y, B.x]),    # doc (1) along the slot, (2) across it
        *newton(C, m_c, on_cylinder, N, [N.x, N.y]),  # doc (3) horizontal, (4) vertical
        *euler(cyl, moment, N, [-N.z]),          # doc (5) moments about the centre, clockwise
    ]
    angle = sp.Symbol("theta")  # the plain symbol of theta(t), whose sin/cos the equations hold
    newton_eom = TrigRationalEquations("Newton-Euler", q, tuple(eqs), reactions=(T, Nf, F_f),
                                       angle=angle)

    # --- Lagrange: the torque as a generalized force on the cylinder's frame ----------------
    slider = me.Particle("slider", S, m)
    slider.potential_energy = m * g * S.pos_from(C).dot(N.y) + sp.Rational(1, 2) * k * x ** 2
    cyl.potential_energy = 0  # the centre stays at height R
    L = me.Lagrangian(N, cyl, slider)
    lag = lagrange(L, q, forcelist=[(B, -tau * N.z)], frame=N)
    lagrange_eom = TrigRationalEquations("Lagrange", q, lag.equations, angle=angle)

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)
    kinetic = to_plain(cyl.kinetic_energy(N) + slider.kinetic_energy(N), q)
    potential = to_plain(slider.potential_energy, q)
    reactions = {str(r): v for r, v in newton_eom.reaction_forces.items()}
    ths, xs, tds = sp.symbols("theta x theta_dot")
    # generalized forces by the partial angular velocity, Q_q = (d omega / d q') . tau (the
    # ground's forces act at the contact point, at rest; T and the spring are internal)
    torque_vec = -tau * N.z
    q_gen = {qq.func.__name__: sp.simplify(B.ang_vel_in(N).diff(qq.diff(), N).dot(torque_vec))
             for qq in q}
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=first_order(newton_eom),
        energy=sp.expand(kinetic + potential),
        outputs={
            "T": reactions["T"],
            "N": reactions["N"],
            "F_f": reactions["F_f"],
            "friction_ratio": trig_canonical(reactions["F_f"] / reactions["N"], angle),
            "torque": tau,
            "power": tau * tds,
            "kinetic_energy": sp.expand(kinetic),
            "potential_energy": sp.expand(potential),
            "lagrangian": sp.expand(kinetic - potential),
            "x_c": R * ths,  # the distance rolled (the centre starts at 0 when theta0 = 0)
            # the mass in the view that follows the centre (the drawing's coordinates)
            "slider_x": xs * sp.sin(ths),
            "slider_y": R + xs * sp.cos(ths),
        },
        symbols={
            "m_c": m_c, "M": m_c, "I_c": I_c, "I": I_c, "R": R, "m": m, "k": k, "g": g,
            "tau": tau, "tau_c": tau, "tau0": tau0, "t_off": t_off,
        },
        substitutions={tau: torque_profile(tau0, t_off)},
        extra={
            "frames": (N, B),
            "points": {"P": P, "C": C, "S": S},
            "velocity": S.vel(N).express(B),
            "acceleration": S.acc(N).express(B),
            "centre_velocity": C.vel(N),
            "centre_acceleration": C.acc(N),
            "lagrangian": L,
            "q": q,
            "generalized_forces": q_gen,
            "tau": tau,
            # the document's state vector x1..x4 (2.1.5), in its order
            "document_states": ("theta", "x", "theta_dot", "x_dot"),
        },
    )


# --- events and the torque switch -------------------------------------------------------------

def _output_fn(name):
    def value(t, y, p):
        return float(MODEL.outputs(t, np.asarray(y, float), p)[name])
    return value


def slot_end_event(terminal=True):
    """The mass reaches an end of the slot, |x| = R (where the model stops being valid)."""
    return Event("slot end", lambda t, y, p: p["R"] - abs(y[1]), direction=-1, terminal=terminal)


def slip_event(terminal=True):
    """Rolling without slip needs |F_f| <= mu N: the event is mu N - |F_f| reaching zero."""
    f_f, n = _output_fn("F_f"), _output_fn("N")
    return Event("slip", lambda t, y, p: p["mu"] * n(t, y, p) - abs(f_f(t, y, p)),
                 direction=-1, terminal=terminal)


def lift_off_event(terminal=True):
    """The ground's normal force reaches zero: the cylinder would leave the ground."""
    n = _output_fn("N")
    return Event("lift-off", lambda t, y, p: n(t, y, p), direction=-1, terminal=terminal)


def torque_off_switch(t_off):
    """Restart the integrator exactly where the torque drops to zero (a jump in the rates):
    the parameters are unchanged, the profile itself is zero after ``t_off``."""
    return Switch(Event("torque off", lambda t, y, p: t - t_off, direction=1), lambda p: p)


def torque_work(result, times=None):
    """The work of the torque from 0 to each time, W = integral tau theta' dt = tau0 (theta at
    min(t, t_off) - theta(0)) for the switched-off constant torque."""
    times = result.t if times is None else np.asarray(times, float)
    p = result.segments[0].params
    t_on = np.minimum(times, p["t_off"])
    theta = result.at(t_on)[0]
    theta0 = result.at([0.0])[0, 0]
    return p["tau0"] * (theta - theta0)


# --- drawing ------------------------------------------------------------------------------------

TICK = 0.1  # m, spacing of the ground marks


def draw(y, p):
    """The mechanism in a view that follows the cylinder: its centre stays at (0, R) and the
    ground marks (every 0.1 m) move back as it rolls forward by R theta."""
    theta, x = y[0], y[1]
    R = p["R"]
    c = np.array([0.0, R])
    e = np.array([math.sin(theta), math.cos(theta)])  # the slot direction, B.y
    n = np.array([e[1], -e[0]])                        # across the slot, B.x
    mass = c + x * e
    w = 0.06 * R
    shift = (R * theta) % TICK
    n_ticks = int(4.8 * R / TICK)
    ticks = [Polyline(f"ground_mark_{i}",
                      np.array([[u, 0.0], [u - 0.3 * TICK, -0.3 * TICK]]), color="#7f8c8d")
             for i, u in enumerate(-2.4 * R + i * TICK + (TICK - shift) for i in range(n_ticks))]
    coil = (spring(c, mass, coils=8, width=0.8 * w) if abs(x) > 1e-6
            else np.array([c, c]))
    return [
        Polyline("ground", np.array([[-2.5 * R, 0.0], [2.5 * R, 0.0]]), color="#7f8c8d",
                 width=2.0),
        *ticks,
        Circle("cylinder", c, R, color="#d5dbdb"),
        Polyline("slot", np.array([c - R * e + w * n, c + R * e + w * n, c + R * e - w * n,
                                   c - R * e - w * n, c - R * e + w * n]), color="#2c3e50"),
        # a radius painted across the slot shows the rotation
        Polyline("radius_mark", np.array([c, c + 0.8 * R * n]), color="#2980b9", width=2.0),
        Polyline("spring", coil, color="#2c3e50"),
        Circle("centre", c, 0.04 * R, color="#000000"),
        Circle("mass", mass, 1.6 * w, color="#c0392b"),
    ]


MODEL = Model(
    id="midterm_p2",
    title="Rolling slotted cylinder with a spring-mass",
    section="2.1.4-2.1.6, 2.2",
    params=[
        Param("m_c", 10.0, "kg", "mass of the cylinder (the document's M)", low=0.0),
        Param("I_c", 0.2, "kg m^2", "centroidal moment of inertia of the cylinder (the "
              "document's I)", low=0.0),
        Param("R", 0.2, "m", "radius of the cylinder", low=0.0),
        Param("m", 1.0, "kg", "mass of the slider in the slot", low=0.0),
        Param("k", 400.0, "N/m", "stiffness of the spring (relaxed with the mass at the "
              "centre)", low=0.0),
        Param("tau0", 3.0, "N m", "torque on the cylinder while it is on (clockwise, rolling "
              "to the right)"),
        Param("t_off", 2.0, "s", "time at which the torque is switched off", low=0.0,
              strict_low=False),
        Param("mu", 0.5, "", "coefficient of static friction between cylinder and ground "
              "(used only by the slip check)", low=0.0, strict_low=False),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
    ],
    initial=[
        Param("theta0", 0.0, "rad", "initial rotation theta(0) (slot vertical at 0)"),
        Param("x0", 0.0, "m", "initial position of the mass in the slot x(0)"),
        Param("theta_dot0", 0.0, "rad/s", "initial rate theta'(0)"),
        Param("x_dot0", 0.0, "m/s", "initial rate x'(0)"),
    ],
    derive=derive,
    geometry=draw,
    display={
        "theta": Display("rotation theta", 1.0, "rad"),
        "x": Display("slider position x", 1000.0, "mm"),
        "theta_dot": Display("theta'", 1.0, "rad/s"),
        "x_dot": Display("x'", 1.0, "m/s"),
        "T": Display("slot force T", 1.0, "N"),
        "N": Display("ground normal force N", 1.0, "N"),
        "F_f": Display("friction F_f (positive to the left)", 1.0, "N"),
        "friction_ratio": Display("F_f / N", 1.0, ""),
        "torque": Display("torque tau", 1.0, "N m"),
        "power": Display("power of the torque", 1.0, "W"),
        "x_c": Display("distance rolled R theta", 1.0, "m"),
        "slider_x": Display("mass, horizontal from the centre", 1.0, "m"),
        "slider_y": Display("mass, height above the ground", 1.0, "m"),
    },
)
