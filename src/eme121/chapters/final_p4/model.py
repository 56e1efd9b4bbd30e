"""Final exam, problem 4 (document 2.3.4): a disk rolling on a horizontal circle.

A uniform disk (mass M, radius R, thickness h) rolls without slip on a horizontal circle of
radius L. A massless axle from the fixed point O (on the vertical post, at the height of the
disk's centre C) through C turns about the post at the constant rate omega0.

Frames, as in the document: N is inertial, N.z up. A is the document's Oxyz: it turns with the
axle about the post (angle psi about N.z) but not with the spin; A.y along the axle from O to
C, A.z up, A.x = A.y x A.z (out of the page when the axle points right). D is the disk: it
spins relative to A by the angle phi about -A.y (the document's angular velocity is
(0, -omega_disk, omega0) in Oxyz, so phi' = omega_disk > 0 for omega0 > 0).

The motion is prescribed (omega0 constant): the states are psi and phi with psi' = omega0 and
phi' = L omega0 / R (rolling). The required Newton-Euler / Lagrange pair is the one-degree-of-
freedom problem q = psi (phi = L psi / R by rolling, a holonomic constraint here): both give
psi'' = 0, so the motion is uniform, as the document assumes; Newton-Euler also gives the
tangential contact friction, zero.

The reactions at the contact and the pivot: the force and moment balances give five independent
equations for six unknown force components (the radial split of the centripetal force between
the pivot and the ground is statically indeterminate); the document's assumption that ground
friction supplies the whole centripetal force (no radial pivot force) closes them.
"""
from __future__ import annotations

import math

import numpy as np

from ...display.sketch import Path, Sketch, cos, sin
from ...lazymodule import sympy as sp
from ...model import Derivation, Display, Model, Param
from ...symbolic.mechanics import (
    EquationsOfMotion,
    FirstOrder,
    agreement,
    euler,
    lagrange,
    plain_symbols,
    time_symbol,
)

G = 9.81
RANGES = {"psi": (-math.pi, math.pi), "psi_dot": (-5, 5)}


def cylinder_inertia(M, R, h):
    """Centroidal moments of a uniform solid cylinder (axis along y) by integrating over its
    volume in cylindrical coordinates (r, theta about the axis, s along it): returns
    (I_xs, I_ys, I_zs) and the full 3x3 tensor in (x, y, z)."""
    r, th, s = sp.symbols("r theta s", real=True)
    rho = M / (sp.pi * R**2 * h)
    # a point of the disk: x = r cos(theta), z = r sin(theta), y = s
    x, y, z = r * sp.cos(th), s, r * sp.sin(th)
    pos = sp.Matrix([x, y, z])

    def integral(f):
        return sp.simplify(sp.integrate(f * rho * r, (r, 0, R), (th, 0, 2 * sp.pi),
                                        (s, -h / 2, h / 2)))

    tensor = sp.zeros(3, 3)
    for i in range(3):
        for j in range(3):
            f = (pos.dot(pos) if i == j else 0) - pos[i] * pos[j]
            tensor[i, j] = integral(f)
    mass = integral(1)
    return mass, tensor


def derive() -> Derivation:
    from sympy.physics import mechanics as me  # here, not at import: see mechanics.py

    t = time_symbol()  # dynamicsymbols' time symbol
    psi, phi = me.dynamicsymbols("psi phi")
    M, R, h, L, w0, g = sp.symbols("M R h L omega0 g", positive=True)
    F_t, F_r, N_n, Q_x, Q_y, Q_z = sp.symbols("F_t F_r N_n Q_x Q_y Q_z", real=True)
    w_disk = sp.Symbol("omega_disk")  # plain: errata solve for it by name

    # (a) inertia by integration, then the parallel-axis tensor about O
    mass, I_cg = cylinder_inertia(M, R, h)
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (psi, N.z))
    D = A.orientnew("D", "Axis", (-phi, A.y))
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", L * A.y)
    P = C.locatenew("P", -R * A.z)  # the contact point (of the disk)
    I_C = me.inertia(A, I_cg[0, 0], I_cg[1, 1], I_cg[2, 2])  # symmetric: principal in A too
    I_O = I_C + me.inertia_of_point_mass(M, C.pos_from(O), A)
    I_O_mat = I_O.to_matrix(A)

    # (b) no slip: the velocity of the disk's contact point is zero
    C.v2pt_theory(O, N, A)
    P.v2pt_theory(C, N, D)
    v_P = P.vel(N).express(A)
    spin_rate = sp.solve(v_P.dot(A.x).subs(psi.diff(t), w0), phi.diff(t))[0]
    rolling = {phi.diff(t): spin_rate, psi.diff(t): w0}

    disk = me.RigidBody("disk", C, D, M, (I_C, C))
    omega_D = D.ang_vel_in(N).express(A)

    # (c) kinetic energy: about the fixed point O; from the mass centre (Koenig); by integrating
    # 1/2 |v|^2 dm over the body
    T_O = (omega_D.dot(I_O.dot(omega_D)) / 2).subs(rolling)
    T_koenig = disk.kinetic_energy(N).subs(rolling)
    r, th, s = sp.symbols("r theta s", real=True)
    Qp = C.locatenew("Q", r * sp.cos(th) * A.x + s * A.y + r * sp.sin(th) * A.z)
    v_Q = Qp.v2pt_theory(C, N, D).express(A)
    rho = M / (sp.pi * R**2 * h)
    T_int = sp.integrate(sp.expand(v_Q.dot(v_Q).subs(rolling)) / 2 * rho * r,
                         (r, 0, R), (th, 0, 2 * sp.pi), (s, -h / 2, h / 2))
    T = sp.factor(sp.simplify(T_O))

    # (d) angular momentum about O, (e) its rate in N (Vector.dt) and the torque
    H_O = disk.angular_momentum(O, N).express(A)
    H_O_roll = H_O.subs(rolling)
    dH = H_O.dt(N).express(A).subs({psi.diff(t, 2): 0, phi.diff(t, 2): 0}).subs(rolling)
    dH = sp.simplify(dH.to_matrix(A))
    # the frame formula: (dH/dt)_Oxyz (zero: H's components in Oxyz are constant) + omega x H
    dH_frame = (H_O_roll.diff(t, A) + A.ang_vel_in(N).subs(rolling).cross(H_O_roll)).to_matrix(A)
    H_mag = sp.sqrt(sum(c**2 for c in H_O_roll.to_matrix(A)))

    # the forces: gravity at C, contact (F_t A.x + F_r A.y + N_n A.z) at P, pivot Q at O
    a_C = C.acc(N).express(A).subs({psi.diff(t, 2): 0}).subs(rolling)
    contact = F_t * A.x + F_r * A.y + N_n * A.z
    pivot = Q_x * A.x + Q_y * A.y + Q_z * A.z
    weight = -M * g * A.z
    force_eqs = [(contact + pivot + weight - M * a_C).dot(e) for e in (A.x, A.y, A.z)]
    moment_O = P.pos_from(O).cross(contact) + C.pos_from(O).cross(weight)
    moment_eqs = [moment_O.dot(e) - dH[i] for i, e in enumerate((A.x, A.y, A.z))]
    all_eqs = [sp.expand(e) for e in force_eqs + moment_eqs]
    unknowns = [F_t, F_r, N_n, Q_x, Q_y, Q_z]
    a_mat, _ = sp.linear_eq_to_matrix(all_eqs, unknowns)
    rank = a_mat.rank()
    # the document's assumption: the ground's friction supplies the centripetal force (Q_y = 0)
    sol = sp.solve(all_eqs + [Q_y], unknowns, dict=True)[0]
    sol = {k: sp.simplify(v) for k, v in sol.items()}
    torque = sp.simplify(moment_O.subs(sol).to_matrix(A))

    # the one-degree-of-freedom equations of motion, q = psi, phi = L psi / R (rolling)
    q = (psi,)
    D1 = A.orientnew("D1", "Axis", (-L * psi / R, A.y))
    disk1 = me.RigidBody("disk1", C, D1, M, (I_C, C))
    # Newton-Euler: Euler's equation of the disk + massless axle about O's vertical axis (the
    # pivot force has no moment about O, gravity none about N.z), and Euler's equation of the
    # disk about its axle through C (the axle's bearing transmits no moment about A.y);
    # unknowns: psi'' and the tangential friction F_t
    F_contact = F_t * A.x + F_r * A.y + N_n * A.z
    eq_z = euler(disk1, P.pos_from(O).cross(F_contact) + C.pos_from(O).cross(weight), N,
                 [N.z], about=O)
    eq_spin = euler(disk1, P.pos_from(C).cross(F_contact), N, [A.y])
    newton_eom = EquationsOfMotion("Newton-Euler", q, tuple(eq_z + eq_spin), reactions=(F_t,))
    lagrange_eom = lagrange(me.Lagrangian(N, disk1), q)
    proof = agreement(newton_eom, lagrange_eom, ranges=RANGES)

    # the prescribed motion: states psi, phi
    # phi is not a coordinate of the one-degree-of-freedom equations (phi = L psi / R)
    (psi_s, phi_s), _, _ = plain_symbols(me.dynamicsymbols("psi phi"))
    fo = FirstOrder(states=(psi_s, phi_s), rhs=sp.Matrix([w0, L * w0 / R]))

    outputs = {
        "normal": sol[N_n],
        "friction": -sol[F_r],  # toward the post
        "pivot_z": sol[Q_z],
        "torque": torque[0],  # about O, along A.x (the only component), from the forces
        "H_rate": dH[0],  # dH_O/dt along A.x, from Vector.dt in N
        "kinetic_energy": T,
        "H": sp.sqrt(sp.factor(sp.expand(H_mag**2))),
        "omega_disk": spin_rate,
    }
    return Derivation(
        newton=newton_eom,
        lagrange=lagrange_eom,
        agreement=proof,
        first_order=fo,
        energy=T,
        outputs=outputs,
        symbols={"M": M, "R": R, "h": h, "L": L, "omega_0": w0, "omega0": w0, "g": g,
                 "omega_disk": w_disk},
        frames=(N, A, D),
        points={"O": O, "C": C, "P": P},
        lagrangian=me.Lagrangian(N, disk1),
        extra={
            "mass_integral": mass,
            "I_cg": I_cg,
            "I_C": I_C,
            "I_O": I_O_mat,
            "v_P": v_P,
            "omega_D": omega_D,
            "spin_rate": spin_rate,
            "T_O": sp.factor(sp.simplify(T_O)),
            "T_koenig": sp.factor(sp.simplify(T_koenig)),
            "T_integral": sp.factor(sp.simplify(T_int)),
            "H_O": H_O_roll.to_matrix(A),
            "H_O_general": H_O.to_matrix(A),
            "dH": dH,
            "dH_frame": sp.simplify(dH_frame),
            "force_eqs": force_eqs,
            "moment_eqs": moment_eqs,
            "unknowns": unknowns,
            "rank": rank,
            "reactions": sol,
            "torque_O": torque,
            "reaction_symbols": {"F_t": F_t, "F_r": F_r, "N_n": N_n, "Q_x": Q_x, "Q_y": Q_y,
                                 "Q_z": Q_z},
        },
    )


def _circle(center, u, v, radius, n=48):
    """The n + 1 points (closed) of the circle of ``radius`` about ``center`` in the plane of the
    unit vectors ``u``, ``v`` (numbers or expressions)."""
    a = np.linspace(0.0, 2 * math.pi, n + 1)
    return [tuple(center[i] + radius * (ca * u[i] + sa * v[i]) for i in range(3))
            for ca, sa in zip(np.cos(a).tolist(), np.sin(a).tolist())]


def _add(*terms):
    """The sum of (coefficient, 3-vector) terms, a tuple."""
    return tuple(sum(k * w[i] for k, w in terms) for i in range(3))


# the spokes' angles in the disk (constants)
_SPOKES = [(math.cos(k * math.pi / 2), math.sin(k * math.pi / 2)) for k in range(4)]


def draw(t, y, p):
    """The post, the ground circle, the axle from O, and the disk (both rims and four spokes).
    Coordinates: N with z up, O at the origin (the height of the disk's centre); traced once,
    in space (see eme121.display.sketch), seen in the animation's oblique view."""
    psi, phi = y[0], y[1]
    R, L, h = p["R"], p["L"], p["h"]
    ey = (cos(psi), sin(psi), 0.0)  # A.y: along the axle
    ex = (ey[1], -ey[0], 0.0)  # A.x = A.y x A.z
    ez = (0.0, 0.0, 1.0)
    c = _add((L, ey))
    shapes = [
        Path("ground", _circle((0.0, 0.0, -R), (1, 0, 0), (0, 1, 0), L, 96), color="#7f8c8d",
             width=1.0),
        Path("post", [(0.0, 0.0, -R), (0.0, 0.0, 0.6 * R + 0.2 * L)], color="#000000",
             width=3.0),
        Path("axle", [(0.0, 0.0, 0.0), _add((1, c), (0.5 * h, ey))], color="#2c3e50", width=2.0),
    ]
    # the disk's own axes in its plane: turned by phi about -A.y (D relative to A)
    # D.x = cos(phi) A.x + sin(phi) A.z, D.z = -sin(phi) A.x + cos(phi) A.z (D turned by -phi
    # about A.y); the spokes are fixed in D
    u = _add((cos(phi), ex), (sin(phi), ez))
    v = _add((-sin(phi), ex), (cos(phi), ez))
    for side, sgn in (("inner", -1), ("outer", 1)):
        shapes.append(Path(f"rim_{side}", _circle(_add((1, c), (sgn * 0.5 * h, ey)), u, v, R),
                           color="#c0392b", width=2.0))
    hub = _add((1, c), (0.5 * h, ey))
    for k, (ca, sa) in enumerate(_SPOKES):
        tip = _add((1, hub), (R * ca, u), (R * sa, v))
        shapes.append(Path(f"spoke{k}", [hub, tip], color="#2980b9" if k else "#f39c12",
                           width=2.0))
    return shapes


MODEL = Model(
    id="final_p4",
    title="Disk rolling on a circle",
    section="2.3.4",
    params=[
        Param("M", 2.0, "kg", "mass of the disk", low=0.0),
        Param("R", 0.1, "m", "radius of the disk", low=0.0),
        Param("h", 0.02, "m", "thickness of the disk", low=0.0, strict_low=False),
        Param("L", 0.3, "m", "radius of the rolling circle (O to the disk's centre)", low=0.0),
        Param("omega0", 2.0, "rad/s", "rate of the axle about the post", low=-100.0, high=100.0),
        Param("g", G, "m/s^2", "gravitational acceleration", low=0.0, strict_low=False),
    ],
    initial=[
        Param("psi0", 0.0, "rad", "initial axle angle psi(0)"),
        Param("phi0", 0.0, "rad", "initial spin angle phi(0)"),
    ],
    derive=derive,
    geometry=Sketch(draw, dim=3),  # seen in the animation's oblique_view()
    sample_ranges=RANGES,
    display={
        "psi": Display("axle angle psi", 180.0 / math.pi, "deg"),
        "phi": Display("spin angle phi", 180.0 / math.pi, "deg"),
        "normal": Display("normal force", 1.0, "N"),
        "friction": Display("friction toward the post", 1.0, "N"),
        "torque": Display("torque about O (x)", 1.0, "N m"),
        "kinetic_energy": Display("kinetic energy", 1.0, "J"),
    },
)
