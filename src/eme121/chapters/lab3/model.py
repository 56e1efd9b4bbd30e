"""Lab 3 (document 4.3): the slider-crank with a Karnopp-Margolis virtual spring.

A flywheel (inertia I = M R^2/2 about its fixed centre O) carries a crank pin C at radius R; a
massless connecting rod of length L joins C to a massless rod end E that slides on the cylinder
axis; a stiff virtual spring k and damper b join E to the piston P (mass m), so that the
equations stay explicit (no constraint to differentiate). Coordinates, as in the document: theta,
the crank angle, and x, the piston's position along the cylinder axis measured from O.

Geometry inferred (the figure is missing): the document's kinematic constraint
f(theta) = R sin(theta) + sqrt(L^2 - R^2 cos^2(theta)) (4.3.3) fixes it. The cylinder axis is N.x
through O; the pin is at C = R sin(theta) N.x + R cos(theta) N.y, so theta is measured from the
perpendicular to the axis, increasing as the pin moves toward the piston over the top, and the
flywheel turns at -theta' N.z (clockwise with N.y up). The MATLAB drawing (appendix 4.3.6:
``theta = pi/2-x(1)``, pin at ``R*cos(theta), R*sin(theta)``, piston at ``(D, 0)``) is the same
picture. The rod end is at E = f(theta) N.x; the spring's extension is Delta = x - f(theta).

Frames: N inertial (N.x along the cylinder axis, toward the piston; N.y up; N.z out of the
page); B the flywheel, B = N rotated by -theta about N.z.

Parameters: the program's (appendix 4.3.6), not the table's, are the defaults: the table's
flywheel of 2.0/2.2 kg and R/L = 0.75 were not what ran; the GUI took M = 2 kg ("weight of
flywheel (kg) 2") and the code sets ``data.L=3*data.R`` (R/L = 1/3). R = stroke/2 from 500 cc
and a 3 in bore, m = 0.25 I/R^2, k = m (2 pi f_n)^2, b = 2 zeta (2 pi f_n) m, as both say.
The torque tau0 (7 N m, the document's) is cut at omega_cut = 5000 rpm by an InputSwitch,
written ``tau0*(theta_dot - omega_cut) >= 0`` rather than ``theta_dot >= omega_cut``: the same
crossing while the torque is on, but identically zero once it is off. With the plain form the
compiled engine re-detected the spent switch each time the speed, oscillating after the cut,
came back up through omega_cut, restarted there and stalled until its evaluation budget ran out.
"""
from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from ...display.sketch import Disk, Path, Sketch, Spring, cos, sin, sqrt
from ...errors import SimulationError
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, InputSwitch, Model, Param, ParamRule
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

G = 9.8  # the document's g (MATLAB: currentAcc/9.8)
VOLUME = 500e-6  # m^3, "Volume of the cylinder(not shown)=500cc"
BORE = 3.0 * 0.0254  # m, "D_p = 3.0 in"
AREA = math.pi / 4 * BORE**2
R_DEFAULT = VOLUME / AREA / 2  # stroke / 2
L_DEFAULT = 3.0 * R_DEFAULT  # data.L=3*data.R (the table says R/L = 0.75)
M_DEFAULT = 2.0  # the GUI's flywheel mass (kg); the table says 2.0/2.2 kg
I_DEFAULT = M_DEFAULT * R_DEFAULT**2 / 2
MP_DEFAULT = 0.25 * I_DEFAULT / R_DEFAULT**2
THETA0 = (math.pi / 2) / 180  # data.angleInitial=(pi/2)/180 (half a degree)
X0_DEFAULT = (R_DEFAULT * math.sin(THETA0)
              + math.sqrt(L_DEFAULT**2 - (R_DEFAULT * math.cos(THETA0)) ** 2))  # f(theta0)
RPM = 2 * math.pi / 60  # rad/s per rpm
OMEGA_CUT = 5000 * RPM

RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "x_dot": (-3, 3),
          "x": (1.0, 3.0), "R": (0.2, 0.6), "L": (1.0, 2.0)}


def crank_kinematics(R, L, theta):
    """f(theta), the rod end's position on the axis, and its derivative f'(theta) (sympy or
    numpy arguments)."""
    mod = sp if isinstance(theta, sp.Basic) else np
    root = mod.sqrt(L**2 - R**2 * mod.cos(theta) ** 2)
    f = R * mod.sin(theta) + root
    fp = R * mod.cos(theta) + R**2 * mod.cos(theta) * mod.sin(theta) / root
    return f, fp


PARAM_RULES = (
    ParamRule("L > R", "with L <= R the rod cannot reach the cylinder axis at every crank angle "
                       "(sqrt(L^2 - R^2 cos^2 theta) is not real)"),
)


def time_to_cut(result, name="torque cut"):
    """The time the crank reached omega_cut, or a clear error when the run never did."""
    times = result.events.get(name, ())
    if len(times) == 0:
        raise SimulationError(
            f"{result.model.id}: the crank never reached omega_cut = "
            f"{result.segments[0].params['omega_cut'] / RPM:g} rpm within t_end = "
            f"{result.t_end:g} s (largest speed {np.max(result['theta_dot']) / RPM:.0f} rpm); "
            f"raise tau0 or t_end")
    return float(times[0])


def kinematic_bound(R, L, omega):
    """The largest |f''(theta)| omega^2 over a turn at constant speed omega: the rigid piston's
    peak acceleration (m/s^2), attained at theta = pi/2 (top dead centre), R omega^2 (1 + R/L)."""
    th = np.linspace(-math.pi, math.pi, 200001)
    root = np.sqrt(L**2 - R**2 * np.cos(th) ** 2)
    # f'' = -R sin + R^2 cos(2 th)/root - R^4 cos^2 sin^2 / root^3
    fpp = (-R * np.sin(th) + R**2 * np.cos(2 * th) / root
           - R**4 * np.cos(th) ** 2 * np.sin(th) ** 2 / root**3)
    return float(np.max(np.abs(fpp))) * omega**2


class RootEquations(EquationsOfMotion):
    """Equations of motion whose coefficients hold the root sqrt(L^2 - R^2 cos^2 theta): solved
    with the root as one symbol rho (an exact linear solve over rational functions, then
    ``cancel``), the root put back. ``sp.simplify`` of the same solution took 50-120 s here."""

    @classmethod
    def of(cls, eom):
        return cls(eom.method, eom.q, eom.equations, eom.reactions)

    @cached_property
    def solution(self) -> dict:
        unknowns = self.unknowns
        eqs = self.plain_equations()
        roots = sorted({r for e in eqs for r in sp.sympify(e).atoms(sp.Pow)
                        if r.exp == sp.Rational(1, 2) or r.exp == -sp.Rational(1, 2)}, key=str)
        bases = sorted({r.base for r in roots}, key=str)
        rhos = [sp.Symbol(f"_rho{i}", positive=True) for i in range(len(bases))]
        fwd = {}
        for base, rho in zip(bases, rhos):
            fwd[sp.sqrt(base)] = rho
            fwd[1 / sp.sqrt(base)] = 1 / rho
        eqs = [sp.expand(e).xreplace(fwd) for e in eqs]
        a_mat, b_vec = sp.linear_eq_to_matrix(eqs, unknowns)
        x = a_mat.LUsolve(b_vec)
        back = {rho: sp.sqrt(base) for base, rho in zip(bases, rhos)}
        return {u: sp.factor_terms(sp.cancel(v)).xreplace(back) for u, v in zip(unknowns, x)}


def derive() -> Derivation:
    from sympy.physics import mechanics as me

    theta, x = me.dynamicsymbols("theta x")
    q = (theta, x)
    t = me.dynamicsymbols._t
    I, m, k, b, R, L, tau0 = sp.symbols("I m k b R L tau0", positive=True)
    M, f_n, zeta = sp.symbols("M f_n zeta", positive=True)
    S, N_E, O_x, O_y = sp.symbols("S N_E O_x O_y")

    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (-theta, N.z))
    B.set_ang_vel(N, -theta.diff(t) * N.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", R * sp.sin(theta) * N.x + R * sp.cos(theta) * N.y)
    C.set_vel(N, C.pos_from(O).dt(N))
    f, fp = crank_kinematics(R, L, theta)
    E = O.locatenew("E", f * N.x)
    E.set_vel(N, E.pos_from(O).dt(N))
    P = O.locatenew("P", x * N.x)
    P.set_vel(N, x.diff(t) * N.x)
    P.set_acc(N, x.diff(t, 2) * N.x)

    delta = x - f
    delta_dot = x.diff(t) - fp * theta.diff(t)
    F_s = k * delta  # eq. (1)
    F_d = b * delta_dot  # eq. (2), the damper's force, b times the extension rate
    tension = F_s + F_d  # pulls E toward P (+N.x) and P toward E

    # Newton-Euler. Rod CE massless: a two-force member with compression S along u = (E - C)/L.
    u = (E.pos_from(C)) / L
    fly = me.RigidBody("flywheel", O, B, M, (me.inertia(B, 0, 0, I), O))
    on_C = -S * u  # the rod pushes the pin away from E
    eqs = []
    eqs += euler(fly, (C.pos_from(O).cross(on_C) - tau0 * N.z), N, [N.z], about=O)
    eqs += [sp.expand(((O_x * N.x + O_y * N.y + on_C)).dot(e)) for e in (N.x, N.y)]  # O fixed
    eqs += [sp.expand((S * u + N_E * N.y + tension * N.x).dot(e)) for e in (N.x, N.y)]  # E
    eqs += newton(P, m, -tension * N.x, N, [N.x])
    newton_eom = RootEquations("Newton-Euler", q, tuple(eqs), reactions=(O_x, O_y, S, N_E))

    # Lagrange: T of flywheel and piston, V of the spring; tau0 and the damper as forces
    fly_l = me.RigidBody("flywheel", O, B, M, (me.inertia(B, 0, 0, I), O))
    piston = me.Particle("piston", P, m)
    piston.potential_energy = sp.Rational(1, 2) * k * delta**2
    lag = me.Lagrangian(N, fly_l, piston)
    forces = [(B, -tau0 * N.z), (E, F_d * N.x), (P, -F_d * N.x)]
    lagrange_eom = RootEquations.of(lagrange(lag, q, forcelist=forces, frame=N))

    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)
    fo = first_order(newton_eom)
    (ths, xs), (thd, xd), _ = plain_symbols(q)
    energy = sp.Rational(1, 2) * I * thd**2 + sp.Rational(1, 2) * m * xd**2 \
        + sp.Rational(1, 2) * k * to_plain(delta, q) ** 2
    fps = to_plain(fp, q)
    d_dot = to_plain(delta_dot, q)
    x_ddot = fo.rhs[3]
    reac = newton_eom.reaction_forces
    outputs = {
        "delta": to_plain(delta, q),
        "F_s": to_plain(F_s, q),
        "F_d": to_plain(F_d, q),
        "F_piston": -to_plain(tension, q),  # the document's F = -(F_s + F_d)
        "a_g": x_ddot / G,
        "rpm": thd / RPM,
        "S": reac[S],
        "N_E": reac[N_E],
        "f": to_plain(f, q),
        "f_prime": fps,
        "tau": tau0,
        "power": tau0 * thd - b * d_dot**2,
    }
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=energy,
        outputs=outputs,
        symbols={"I": I, "m": m, "k": k, "b": b, "R": R, "L": L, "tau": tau0, "M": M,
                 "f_n": f_n, "zeta": zeta},
        substitutions={I: M * R**2 / 2, k: m * (2 * sp.pi * f_n) ** 2,
                       b: 2 * zeta * (2 * sp.pi * f_n) * m},
        frames=(N, B),
        points={"O": O, "C": C, "E": E, "P": P},
        lagrangian=lag,
        extra={
            "document_states": ("theta", "x", "theta_dot", "x_dot"),
            "f": to_plain(f, q),
            "f_prime": fps,
            "Q_theta": tau0 + to_plain(F_d, q) * fps,
            "Q_x": -to_plain(F_d, q),
        },
    )


#: the flywheel's rim, (cos, sin) of 61 angles around it
_RIM = [(math.cos(u), math.sin(u)) for u in np.linspace(0, 2 * math.pi, 61)]


def draw(t, y, p, *, magnify=None):
    """Flywheel, crank, rod, rod end E and piston; the spring E-P drawn with its deflection
    magnified (``magnify``, default 50: the stiff case's 0.5 mm shows as 25 mm) and named so.
    Traced once: see eme121.display.sketch."""
    theta, x = y[0], y[1]
    R, L = p["R"], p["L"]
    f = R * sin(theta) + sqrt(L**2 - R**2 * cos(theta) ** 2)
    mag = 50.0 if magnify is None else magnify
    gap = 0.35 * R  # drawn length of the undeflected spring
    pin = (R * sin(theta), R * cos(theta))
    e = (f, 0.0)
    piston_x = f + gap + mag * (x - f)
    h = R / 3
    box = [(piston_x, -h), (piston_x + 0.5 * R, -h), (piston_x + 0.5 * R, h), (piston_x, h),
           (piston_x, -h)]
    ring = [(R * c, R * s) for c, s in _RIM]
    top = [(L - R, 1.05 * h), (L + 2.2 * R, 1.05 * h)]
    return [
        Path("flywheel", ring, color="#2c6fbb", width=3.0),
        Path("crank", [(0.0, 0.0), pin], color="#000000", width=2.0),
        Path("rod", [pin, e], color="#c0392b", width=2.5),
        Spring(f"spring_deflection_x{mag:.0f}", e, (piston_x, 0.0), color="#27ae60", coils=6,
               spring_width=0.3 * h),
        Path("piston", box, color="#8e44ad", width=2.5),
        Path("cylinder_top", top, color="#555555", width=1.0),
        Path("cylinder_bottom", [(u, -v) for u, v in top], color="#555555", width=1.0),
        Disk("pin", pin, 0.06 * R, color="#c0392b"),
        Disk("centre", (0.0, 0.0), 0.04 * R, color="#000000"),
        Disk("rod_end", e, 0.05 * R, color="#000000"),
    ]


TORQUE_CUT = InputSwitch(
    "torque cut", "tau0*(theta_dot - omega_cut) >= 0", {"tau0": 0.0},
    why="the document's instruction: set the input torque to zero when the crank reaches "
        "5000 rpm; simulate stops there and restarts with tau0 = 0, instead of the MATLAB "
        "code's flag set inside rhs (which every trial stage and Jacobian evaluation can trip)")


def crank_params(name_prefix=""):
    return [
        Param("M", M_DEFAULT, "kg", "flywheel mass (I = M R^2/2)", low=0.0),
        Param("m", MP_DEFAULT, "kg", "piston mass", low=0.0),
        Param("R", R_DEFAULT, "m", "crank radius", low=0.0),
        Param("L", L_DEFAULT, "m", "connecting-rod length (> R)", low=0.0),
    ]


def drive_params():
    return [
        Param("tau0", 7.0, "N m", "input torque until the cut (0 after it)", low=0.0,
              high=1e4, strict_low=False),
        Param("omega_cut", OMEGA_CUT, "rad/s", "crank speed at which the torque is cut "
              "(5000 rpm)", low=0.0, high=1e5),
    ]


MODEL = Model(
    id="lab3",
    title="Slider-crank, virtual spring (Karnopp-Margolis)",
    section="4.3",
    params=crank_params() + [
        Param("f_n", 10.0, "Hz", "virtual spring frequency, k = m (2 pi f_n)^2", low=0.0,
              high=2.0e4, strict_high=False),
        Param("zeta", 0.2, "", "virtual damping ratio, b = 2 zeta (2 pi f_n) m", low=0.0,
              high=10.0, strict_low=False, strict_high=False),
    ] + drive_params(),
    initial=[
        Param("theta0", THETA0, "rad", "initial crank angle (the program's (pi/2)/180)",
              low=-math.pi, high=math.pi, strict_low=False, strict_high=False),
        Param("x0", X0_DEFAULT,
              "m", "initial piston position (f(theta0): spring unstretched)", low=0.0),
        Param("theta_dot0", 0.0, "rad/s", "initial crank speed"),
        Param("x_dot0", 0.0, "m/s", "initial piston speed"),
    ],
    derive=derive,
    geometry=Sketch(draw),
    param_rules=PARAM_RULES,
    switches=(TORQUE_CUT,),
    sample_ranges=RANGES,
    power="power",
    display={
        "theta": Display("crank angle", 180.0 / math.pi, "deg"),
        "x": Display("piston position", 1000.0, "mm"),
        "theta_dot": Display("crank speed", 60 / (2 * math.pi), "rpm"),
        "x_dot": Display("piston speed", 1.0, "m/s"),
        "delta": Display("spring deflection", 1000.0, "mm"),
        "F_piston": Display("force on piston", 1.0, "N"),
        "a_g": Display("piston acceleration", 1.0, "g"),
    },
)
