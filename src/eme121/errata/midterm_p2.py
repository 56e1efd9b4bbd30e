"""Midterm problems 2 and 3 (document 2.1.4-2.1.6, and the instructor's key in 2.2): every
printed equation, the Lagrange steps, and the claims, checked against the derivation.

Notation. The student's solution (2.1.4-2.1.6) writes M for the cylinder's mass m_c and I for
its inertia I_c; the symbols ``M`` and ``I`` are those. The key (2.2, transcribed from the
instructor's handwriting) writes the cylinder's m_c, I_c and tau_c, but the slider's mass both
as m and as M: in the key's entries M is therefore the slider's mass m (said in each).

The solved accelerations, the first-order rows and the energies are ``equation`` entries. An
equation that relates several unknowns (an acceleration and a reaction, or theta'' and x'') is a
``claim``: it and the derivation's matching equation are both solved for the same unknown, the
others left as symbols, and compared (stronger than substituting derived values, and fast). The
Lagrange steps (partial derivatives, their time derivatives, the equations) are compared with the
same operations applied to the derivation's Lagrangian. Differences are decided exactly by
:func:`~eme121.models.midterm_p2.trig_canonical` and checked at random states.

Nothing is derived at import: the model's derivation runs when a check first needs it.
"""
import sympy as sp
from sympy.physics import mechanics as me

from .. import models
from ..mechanics import for_display, max_numeric_difference, to_plain
from ..models.midterm_p2 import RANGES, trig_canonical
from . import Entry

ID = "midterm_p2"


def _d():
    return models.get(ID).derivation


def _syms():
    from . import symbols
    return symbols(ID)


def _compare(printed, target):
    """(equal?, difference in canonical form, largest numeric difference at random states).

    The difference is reduced by :func:`trig_canonical` (one fraction, numerator and
    denominator reduced modulo sin^2 + cos^2 = 1): it is 0 exactly when the two agree for every
    theta, since the expressions hold theta only through sin(theta) and cos(theta)."""
    diff = trig_canonical(sp.expand(printed - target), sp.Symbol("theta"))
    num = max_numeric_difference([printed], [target], ranges=RANGES)
    return diff == 0 and num < 1e-9, diff, num


def _tex(expr):
    """LaTeX of a difference with dotted symbols; a long one is summarized."""
    if sp.count_ops(expr) > 40:
        return "a nonzero expression"
    return f"${sp.latex(for_display(expr))}$"


def _agrees(printed_fn, target_fn, what):
    """verify() for a printed expression that should equal a derived one."""
    def verify():
        s = _syms()
        ok, diff, num = _compare(printed_fn(s), target_fn())
        if ok:
            return True, f"equals {what} (difference simplifies to 0)"
        return False, f"differs from {what} by {_tex(diff)} (numerically up to {num:.3g})"
    return verify


def _erratum(printed_fn, correct_fn, target_fn, what):
    """verify() for an erratum: the printed expression differs, the correction agrees."""
    def verify():
        s = _syms()
        target = target_fn()
        bad, diff, num = _compare(printed_fn(s), target)
        good, cdiff, _ = _compare(correct_fn(s), target)
        ok = (not bad) and num > 1e-3 and good
        return ok, (f"printed minus {what} simplifies to {_tex(diff)} (numerically up to "
                    f"{num:.3g} at random states); the correction minus it is {cdiff}")
    return verify


def _linear_solve(expr, unknown):
    """The root of ``expr`` (an sp.Eq or an expression = 0), linear in ``unknown``."""
    e = sp.expand(expr.lhs - expr.rhs if isinstance(expr, sp.Equality) else expr)
    a = e.diff(unknown)
    if a.has(unknown) or a == 0:
        raise ValueError(f"not linear in {unknown}: {expr}")
    return -e.subs(unknown, 0) / a


def _relation(printed_fn, target_fn, unknown, what, correct_fn=None):
    """verify() for an equation that relates several unknowns (accelerations, reactions): the
    printed equation and the derivation's ``target_fn()`` (an expression = 0) are both solved
    for ``unknown``, the others left as symbols, and compared. With ``correct_fn`` the entry
    is an erratum: the printed one must differ and the correction agree."""
    def verify():
        s = _syms()
        u = s[unknown]
        target = _linear_solve(target_fn(), u)
        ok, diff, num = _compare(_linear_solve(printed_fn(s), u), target)
        if correct_fn is None:
            if ok:
                return True, f"is {what}, solved for {unknown}: identical"
            return False, f"differs from {what} by {_tex(diff)} in {unknown}"
        good, cdiff, _ = _compare(_linear_solve(correct_fn(s), u), target)
        p_eq, c_eq = printed_fn(s), correct_fn(s)
        residuals = sp.expand((p_eq.lhs - p_eq.rhs) - (c_eq.lhs - c_eq.rhs))
        return ((not ok) and num > 1e-3 and good,
                f"solved for {unknown}, it differs from {what} by {_tex(diff)} (up to "
                f"{num:.3g} at random states); the correction's difference is {cdiff}. "
                f"Printed minus corrected, each as left side minus right side: "
                f"{_tex(residuals)}")
    return verify


def newton_residual(i):
    """The derivation's Newton-Euler equation i (0: along the slot, 1: across it, 2: cylinder
    horizontally, 3: vertically, 4: moments about the centre), as force - m a = 0."""
    return lambda: _d().newton.plain_equations()[i]


# --- the derivation's Lagrange steps, in plain symbols ----------------------------------------

def _q():
    return _d().extra["q"]


def _L():
    return _d().extra["lagrangian"]


def dL_dqdot(i):
    return lambda: to_plain(_L().diff(_q()[i].diff()), _q())


def ddt_dL_dqdot(i):
    return lambda: to_plain(_L().diff(_q()[i].diff()).diff(me.dynamicsymbols._t), _q())


def dL_dq(i):
    return lambda: to_plain(_L().diff(_q()[i]), _q())


def lagrange_residual(i):
    """d/dt dL/dq' - dL/dq - Q_q, as LagrangesMethod forms it (q = theta, x)."""
    return lambda: to_plain(_d().lagrange.equations[i], _q())


def _entries():
    sin, cos = sp.sin, sp.cos

    # ------------------------------------------------------------------ 2.1.4 Newton-Euler
    def eq1(s):
        th, x, thdd = s["theta"], s["x"], s["theta_ddot"]
        return sp.Eq(-s["k"] * x - s["m"] * s["g"] * cos(th),
                     s["m"] * (s["x_ddot"] - x * s["theta_dot"] ** 2 + s["R"] * thdd * sin(th)))

    def eq2(s):
        th, x, thdd = s["theta"], s["x"], s["theta_ddot"]
        return sp.Eq(s["m"] * s["g"] * sin(th) - s["T"],
                     s["m"] * (s["R"] * thdd * cos(th) + x * thdd + 2 * s["x_dot"] * s["theta_dot"]))

    def eq3(s):
        th, x = s["theta"], s["x"]
        return sp.Eq(-s["F_f"] + s["T"] * cos(th) + s["k"] * x * sin(th),
                     s["M"] * s["R"] * s["theta_ddot"])

    def eq4(s):
        th, x = s["theta"], s["x"]
        return sp.Eq(-s["M"] * s["g"] + s["N"] - s["T"] * sin(th) + s["k"] * x * cos(th), 0)

    def eq5(s, I="I", tau="tau"):
        return sp.Eq(s[tau] + s["F_f"] * s["R"] + s["T"] * s["x"], s[I] * s["theta_ddot"])

    def theta_dd(s, th="theta", x="x", td="theta_dot", xd="x_dot", x_den=None):
        th, x, td, xd = s[th], s[x], s[td], s[xd]
        x_den = x if x_den is None else s[x_den]
        m, M, I, R, k, g, tau = (s[n] for n in ("m", "M", "I", "R", "k", "g", "tau"))
        return ((tau + g * m * R * cos(th) * sin(th) + (g * m + R * k) * x * sin(th)
                 - 2 * m * (R * cos(th) + x) * xd * td)
                / (I + M * R ** 2 + m * R ** 2 * cos(th) ** 2 + x_den * m * (2 * R * cos(th) + x)))

    def x_dd(s, th="theta", x="x", td="theta_dot", xd="x_dot"):
        th, x, td, xd = s[th], s[x], s[td], s[xd]
        m, M, I, R, k, g, tau = (s[n] for n in ("m", "M", "I", "R", "k", "g", "tau"))
        den = I + M * R ** 2 + m * R ** 2 * cos(th) ** 2 + m * x * (2 * R * cos(th) + x)
        return (-g * cos(th) + x * (td ** 2 - k / m)
                - R * sin(th) * (tau + k * R * x * sin(th)
                                 + m * (R * cos(th) + x) * (g * sin(th) - 2 * xd * td)) / den)

    # ------------------------------------------------------------------ 2.1.6 Lagrange
    def kinetic(s, line):
        th, x, td, xd = s["theta"], s["x"], s["theta_dot"], s["x_dot"]
        m, M, I, R = s["m"], s["M"], s["I"], s["R"]
        head = sp.Rational(1, 2) * M * (R * td) ** 2 + sp.Rational(1, 2) * I * td ** 2
        if line == 1:
            return head + sp.Rational(1, 2) * m * ((xd + R * td * sin(th)) ** 2
                                                   + (R * td * cos(th) + x * td) ** 2)
        if line == 2:
            return head + sp.Rational(1, 2) * m * (xd ** 2 + 2 * R * xd * td * sin(th)
                                                   + R ** 2 * td ** 2 + x ** 2 * td ** 2
                                                   + 2 * x * td ** 2 * R * cos(th))
        return (head + sp.Rational(1, 2) * m * xd ** 2 + m * R * xd * td * sin(th)
                + sp.Rational(1, 2) * m * td ** 2 * (R ** 2 + x ** 2 + 2 * x * R * cos(th)))

    def potential(s):
        return sp.Rational(1, 2) * s["k"] * s["x"] ** 2 + s["m"] * s["g"] * s["x"] * cos(s["theta"])

    def theta_eq_lhs(s, gravity_sign):
        """The printed theta equation's left side (2.1.6), gravity term with the given sign."""
        th, x, td, xd, tdd, xdd = (s[n] for n in ("theta", "x", "theta_dot", "x_dot",
                                                  "theta_ddot", "x_ddot"))
        m, M, I, R, g = s["m"], s["M"], s["I"], s["R"], s["g"]
        return (M * R ** 2 * tdd + I * tdd + m * R * xdd * sin(th) + m * tdd * R ** 2
                + m * tdd * x ** 2 + 2 * x * m * tdd * R * cos(th) + 2 * m * td * x * xd
                + 2 * m * td * xd * R * cos(th) - m * td ** 2 * x * R * sin(th)
                + gravity_sign * m * g * x * sin(th))

    def eq2_printed(s):
        th, x, td, xd, tdd, xdd = (s[n] for n in ("theta", "x", "theta_dot", "x_dot",
                                                  "theta_ddot", "x_ddot"))
        m, M, I, R, g, tau = (s[n] for n in ("m", "M", "I", "R", "g", "tau"))
        return sp.Eq(tdd * (I + 2 * x * m * R * cos(th) + M * R ** 2),
                     tau - m * R * xdd * sin(th) + m * tdd * R ** 2 + m * tdd * x ** 2
                     + 2 * m * td * x * xd + 2 * m * td * xd * R * cos(th)
                     - m * td ** 2 * x * R * sin(th) + m * g * x * sin(th))

    def eq2_correct(s):
        th, x, td, xd, tdd, xdd = (s[n] for n in ("theta", "x", "theta_dot", "x_dot",
                                                  "theta_ddot", "x_ddot"))
        m, M, I, R, g, tau = (s[n] for n in ("m", "M", "I", "R", "g", "tau"))
        return sp.Eq(tdd * (I + M * R ** 2 + m * (R ** 2 + x ** 2 + 2 * x * R * cos(th))),
                     tau - m * R * xdd * sin(th) - 2 * m * td * xd * (x + R * cos(th))
                     + m * td ** 2 * x * R * sin(th) + m * g * x * sin(th))

    def eq2_line2_printed(s):
        th, x, td, xd, tdd, xdd = (s[n] for n in ("theta", "x", "theta_dot", "x_dot",
                                                  "theta_ddot", "x_ddot"))
        m, M, I, R, g, tau = (s[n] for n in ("m", "M", "I", "R", "g", "tau"))
        return sp.Eq(tdd, (tau - m * R * xdd * sin(th) + m * tdd * R ** 2 + m * tdd * x ** 2
                           + 2 * m * td * x * xd + 2 * m * td * xd * R * cos(th)
                           - m * td ** 2 * x * R * sin(th) + m * g * x * sin(th))
                     / (I + 2 * x * m * R * cos(th) + M * R ** 2))

    def eq2_line2_correct(s):
        th, x, td, xd, tdd, xdd = (s[n] for n in ("theta", "x", "theta_dot", "x_dot",
                                                  "theta_ddot", "x_ddot"))
        m, M, I, R, g, tau = (s[n] for n in ("m", "M", "I", "R", "g", "tau"))
        return sp.Eq(tdd, (tau - m * R * xdd * sin(th) - 2 * m * td * xd * (x + R * cos(th))
                 + m * td ** 2 * x * R * sin(th) + m * g * x * sin(th))
                / (I + M * R ** 2 + m * (R ** 2 + x ** 2 + 2 * x * R * cos(th))))

    def eq1_lagrange_a(s):
        th, x, td = s["theta"], s["x"], s["theta_dot"]
        return sp.Eq(s["x_ddot"], -s["R"] * s["theta_ddot"] * sin(th)
                     - s["R"] * td ** 2 * cos(th) + td ** 2 * (x + s["R"] * cos(th))
                     - s["k"] / s["m"] * x - s["g"] * cos(th))

    def eq1_lagrange_b(s):
        th, x, td = s["theta"], s["x"], s["theta_dot"]
        return sp.Eq(s["x_ddot"], -s["R"] * s["theta_ddot"] * sin(th) + td ** 2 * x
                     - s["k"] / s["m"] * x - s["g"] * cos(th))

    def decouple(eq2_fn):
        """Solve the printed eq. (1) (2.1.6) with eq. (2) given by ``eq2_fn`` for both
        accelerations, as the document says it does (exactly, in canonical form)."""
        s = _syms()
        tdd, xdd = s["theta_ddot"], s["x_ddot"]
        eqs = [e.lhs - e.rhs for e in (eq1_lagrange_b(s), eq2_fn(s))]
        a_mat, b_vec = sp.linear_eq_to_matrix(eqs, [tdd, xdd])
        return [trig_canonical(v, s["theta"]) for v in a_mat.LUsolve(b_vec)]

    def decoupling_claim():
        s = _syms()
        target = list(_d().first_order.rhs[2:])
        bad, good = decouple(eq2_printed), decouple(eq2_correct)
        nb = max_numeric_difference(bad, target, ranges=RANGES)
        ng = max_numeric_difference(good, target, ranges=RANGES)
        exact = all(trig_canonical(a - b, s["theta"]) == 0 for a, b in zip(good, target))
        ok = nb > 1e-3 and ng < 1e-9 and exact
        return ok, (f"eqs. (1) and (2) as printed, solved together, miss the derivation's "
                    f"accelerations by up to {nb:.3g} at random states; with the corrected (2) "
                    f"they give exactly the derivation's: the printed results did not come from "
                    f"the printed (2)")

    def count_claim():
        d = _d()
        eom = d.newton
        unknowns = [sp.Symbol("theta_ddot"), sp.Symbol("x_ddot"), *eom.reactions]
        a_mat, _ = sp.linear_eq_to_matrix(eom.plain_equations(), unknowns)
        det = sp.factor(sp.simplify(a_mat.det()))
        ok = len(eom.equations) == 5 and len(unknowns) == 5 and det != 0
        return ok, (f"5 equations, linear in theta'', x'', T, N, F_f, with determinant "
                    f"${sp.latex(det)}$ (never zero): they determine all five")

    def q_claim(name, expected):
        def verify():
            s = _syms()
            value = _d().extra["generalized_forces"][name]
            ok = sp.simplify(value - expected(s)) == 0
            return ok, (f"the torque's generalized force Q_{name} = (d omega/d {name}') . tau = "
                        f"{value}; the ground's forces act at the contact point, at rest, and the "
                        f"slot force and spring are internal: they do no work")
        return verify

    def same_claim():
        d = _d()
        return d.agreement.holds, (f"Newton-Euler and Lagrange give the same accelerations "
                                   f"(differences {d.agreement.differences}, "
                                   f"{d.agreement.max_abs_difference:.1g} at "
                                   f"{d.agreement.samples} random states)")

    # ------------------------------------------------------------------ 2.2 the key
    # (the key's M is the slider's mass m; its m_c, I_c, tau_c the cylinder's)
    def key_kinetic_printed(s):
        th, td, xd = s["theta"], s["theta_dot"], s["x_dot"]
        return (sp.Rational(1, 2) * s["m_c"] * s["R"] ** 2 * td ** 2
                + sp.Rational(1, 2) * s["I_c"] * td ** 2
                + sp.Rational(1, 2) * s["m"] * (xd + s["R"] * td * sin(th)) ** 2)

    def key_across(s):
        return sp.Rational(1, 2) * s["m"] * (s["x"] * s["theta_dot"]
                                             + s["R"] * s["theta_dot"] * cos(s["theta"])) ** 2

    def key_dLdx(s, with_x):
        th, x, td = s["theta"], s["x"], s["theta_dot"]
        m = s["m"]
        return ((m * x if with_x else m) * td ** 2 + m * s["R"] * td ** 2 * cos(th)
                - m * s["g"] * cos(th) - s["k"] * x)

    def key_x_eq(s, with_x):
        th, x, td = s["theta"], s["x"], s["theta_dot"]
        m = s["m"]
        return (m * s["x_ddot"] + m * s["R"] * s["theta_ddot"] * sin(th)
                - (m * x if with_x else m) * td ** 2 + m * s["g"] * cos(th) + s["k"] * x)

    lat = "latex"
    key = "2.2, key (handwritten), problem 2"
    return [
        # ================================================================ 2.1.4, Newton-Euler
        Entry("midterm_p2-unknowns", ID, "2.1.4, counting equations and unknowns",
              "Now we have 5 equations and 5 unknowns.", kind="claim", verify=count_claim,
              evidence="the five unknowns listed before eq. (1): theta, x, T, N, F_f"),
        Entry("midterm_p2-eq1", ID, "2.1.4, eq. (1), the mass along the slot", kind="claim", notation=lat,
              printed=r"-kx - mg \cos \theta = m \left( \ddot{x} - x\dot{\theta}^2 + R\ddot{\theta} \sin \theta \right)",
              verify=_relation(eq1, newton_residual(0), "x_ddot",
                               "the derivation's F = ma for the mass along the slot"),
              evidence="the document's 'x direction' is the slot, B.y"),
        Entry("midterm_p2-eq2", ID, "2.1.4, eq. (2), the mass across the slot", kind="claim", notation=lat,
              printed=r"mg \sin \theta - T = m \left( R\ddot{\theta} \cos \theta + x\ddot{\theta} + 2\dot{x}\dot{\theta} \right)",
              verify=_relation(eq2, newton_residual(1), "T",
                               "the derivation's F = ma for the mass across the slot"),
              evidence="T is the slot's normal force on the mass, positive against increasing theta"),
        Entry("midterm_p2-eq3", ID, "2.1.4, eq. (3), the cylinder horizontally", kind="claim", notation=lat,
              printed=r"-F_f + T \cos \theta + kx \sin \theta = M \left( R\ddot{\theta} \right)",
              verify=_relation(eq3, newton_residual(2), "F_f",
                               "the derivation's F = ma for the cylinder horizontally"),
              evidence="M is m_c; F_f is the ground's friction, positive to the left"),
        Entry("midterm_p2-eq4", ID, "2.1.4, eq. (4), the cylinder vertically", kind="claim", notation=lat,
              printed=r"-Mg + N - T \sin \theta + kx \cos \theta = 0",
              verify=_relation(eq4, newton_residual(3), "N",
                               "the derivation's F = ma for the cylinder vertically"),
              evidence="M is m_c"),
        Entry("midterm_p2-eq5", ID, "2.1.4, eq. (5), moments about the centre", kind="claim", notation=lat,
              printed=r"\tau + F_f R + T x = I \ddot{\theta}",
              verify=_relation(eq5, newton_residual(4), "theta_ddot",
                               "the derivation's M = I alpha about the centre"),
              evidence="I is I_c; tau is clockwise; the slot force acts where the mass is, x from the centre"),
        Entry("midterm_p2-thetadd", ID, "2.1.4, theta'' solved from the five equations",
              r"\theta''(t) = \frac{\tau + gmR \cos \theta \sin \theta + (gm + Rk)x \sin \theta - 2m(R \cos \theta + x) \dot{x} \dot{\theta}}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="theta_ddot", build=theta_dd, ranges=RANGES),
        Entry("midterm_p2-xdd", ID, "2.1.4, x'' solved from the five equations",
              r"x''(t) = -g \cos \theta + x \left( \dot{\theta}^2 - \frac{k}{m} \right) - \frac{R \sin \theta \left( \tau + kRx \sin \theta + m(R \cos \theta + x) (g \sin \theta - 2\dot{x} \dot{\theta}) \right)}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="x_ddot", build=x_dd, ranges=RANGES),
        # ================================================================ 2.1.5, first order
        Entry("midterm_p2-state-x1", ID, "2.1.5, state definition, x1' = x3",
              r"\begin{pmatrix} \dot{x}_1 \\ \dot{x}_2 \\ \dot{x}_3 \\ \dot{x}_4 \end{pmatrix} = \begin{pmatrix} x_3 \\ x_4 \\ \ddot{\theta} \\ \ddot{x} \end{pmatrix}",
              quantity="theta", build=lambda s: s["x3"], ranges=RANGES,
              evidence="x = (theta, x, theta', x'); rows 3 and 4 are checked below"),
        Entry("midterm_p2-state-x2", ID, "2.1.5, state definition, x2' = x4",
              r"\begin{pmatrix} x_1 \\ x_2 \\ x_3 \\ x_4 \end{pmatrix} = \begin{pmatrix} \theta \\ x \\ \dot{\theta} \\ \dot{x} \end{pmatrix}",
              quantity="x", build=lambda s: s["x4"], ranges=RANGES),
        Entry("midterm_p2-fo-x3", ID, "2.1.5, first-order form in theta, x, row 3",
              r"\frac{\tau + gmR \cos \theta \sin \theta + (gm + Rk)x \sin \theta - 2m(R \cos \theta + x) \dot{x} \dot{\theta}}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="theta_dot", build=theta_dd, ranges=RANGES),
        Entry("midterm_p2-fo-x4", ID, "2.1.5, first-order form in theta, x, row 4",
              r"-g \cos \theta + x \left( \dot{\theta}^2 - \frac{k}{m} \right) - \frac{R \sin \theta \left( \tau + kRx \sin \theta + m(R \cos \theta + x) (g \sin \theta - 2\dot{x} \dot{\theta}) \right)}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="x_dot", build=x_dd, ranges=RANGES),
        Entry("midterm_p2-fo-x3-states", ID, "2.1.5, first-order form in x1..x4, row 3",
              r"\frac{\tau + gmR \cos x_1 \sin x_1 + (gm + Rk)x_2 \sin x_1 - 2m(R \cos x_1 + x_2)x_4 x_3}{I + MR^2 + mR^2 \cos^2 x_1 + mx(2R \cos x_1 + x_2)}",
              quantity="theta_dot", ranges=RANGES,
              build=lambda s: theta_dd(s, "x1", "x2", "x3", "x4", x_den="x"),
              evidence="right, though its denominator keeps an x for x2"),
        Entry("midterm_p2-fo-x4-states", ID, "2.1.5, first-order form in x1..x4, row 4",
              r"-g \cos x_1 + x_2 \left( x_3^2 - \frac{k}{m} \right) - \frac{R \sin x_1 \left( \tau + kRx_2 \sin x_1 + m(R \cos x_1 + x_2) (g \sin x_1 - 2x_4 x_3) \right)}{I + MR^2 + mR^2 \cos^2 x_1 + mx_2(2R \cos x_1 + x_2)}",
              quantity="x_dot", ranges=RANGES,
              build=lambda s: x_dd(s, "x1", "x2", "x3", "x4")),
        # ================================================================ 2.1.6, Lagrange
        Entry("midterm_p2-T1", ID, "2.1.6, kinetic energy, first line",
              r"T &= \frac{1}{2}M(R\dot{\theta})^2 + \frac{1}{2}I\dot{\theta}^2 + \frac{1}{2}m \left[ (\dot{x} + R\dot{\theta} \sin \theta)^2 + (R\dot{\theta} \cos \theta + x\dot{\theta})^2 \right]",
              quantity="kinetic_energy", build=lambda s: kinetic(s, 1), ranges=RANGES,
              evidence="the slider's velocity along and across the slot: the geometry of the "
                       "missing figure is read from this line"),
        Entry("midterm_p2-T2", ID, "2.1.6, kinetic energy, second line",
              r"&= \frac{1}{2}M(R\dot{\theta})^2 + \frac{1}{2}I\dot{\theta}^2 + \frac{1}{2}m \left[ \dot{x}^2 + 2R\dot{x}\dot{\theta} \sin \theta + R^2\dot{\theta}^2 + x^2\dot{\theta}^2 + 2x\dot{\theta}^2 R \cos \theta \right]",
              quantity="kinetic_energy", build=lambda s: kinetic(s, 2), ranges=RANGES),
        Entry("midterm_p2-T3", ID, "2.1.6, kinetic energy, third line",
              r"&= \frac{1}{2}M(R\dot{\theta})^2 + \frac{1}{2}I\dot{\theta}^2 + \frac{1}{2}m\dot{x}^2 + mR\dot{x}\dot{\theta} \sin \theta + \frac{1}{2}m\dot{\theta}^2 (R^2 + x^2 + 2xR \cos \theta)",
              quantity="kinetic_energy", build=lambda s: kinetic(s, 3), ranges=RANGES),
        Entry("midterm_p2-V", ID, "2.1.6, potential energy",
              r"V = \frac{1}{2}kx^2 + mgx \cos \theta",
              quantity="potential_energy", build=potential, ranges=RANGES,
              evidence="the slider's height above the centre is x cos(theta): the slot is "
                       "vertical at theta = 0"),
        Entry("midterm_p2-L", ID, "2.1.6, the Lagrangian",
              r"&= \frac{1}{2}M(R\dot{\theta})^2 + \frac{1}{2}I\dot{\theta}^2 + \frac{1}{2}m\dot{x}^2 + mR\dot{x}\dot{\theta} \sin \theta + \frac{1}{2}m\dot{\theta}^2 (R^2 + x^2 + 2xR \cos \theta) - \frac{1}{2}kx^2 - mgx \cos \theta",
              quantity="lagrangian", build=lambda s: kinetic(s, 3) - potential(s), ranges=RANGES),
        Entry("midterm_p2-dL-dxdot", ID, "2.1.6, dL/dx'", kind="claim", notation=lat,
              printed=r"\frac{\partial L}{\partial \dot{x}} &= m\dot{x} + mR\dot{\theta} \sin \theta",
              verify=_agrees(lambda s: s["m"] * s["x_dot"]
                             + s["m"] * s["R"] * s["theta_dot"] * sp.sin(s["theta"]),
                             dL_dqdot(1), "dL/dx' of the derived Lagrangian")),
        Entry("midterm_p2-ddt-dL-dxdot", ID, "2.1.6, d/dt dL/dx'", kind="claim", notation=lat,
              printed=r"\frac{d}{dt} \frac{\partial L}{\partial \dot{x}} &= m\ddot{x} + mR\ddot{\theta} \sin \theta + mR\dot{\theta}^2 \cos \theta",
              verify=_agrees(lambda s: s["m"] * s["x_ddot"]
                             + s["m"] * s["R"] * s["theta_ddot"] * sp.sin(s["theta"])
                             + s["m"] * s["R"] * s["theta_dot"] ** 2 * sp.cos(s["theta"]),
                             ddt_dL_dqdot(1), "d/dt dL/dx' of the derived Lagrangian")),
        Entry("midterm_p2-dL-dx", ID, "2.1.6, dL/dx", kind="claim", notation=lat,
              printed=r"\frac{\partial L}{\partial x} &= m\dot{\theta}^2 (x + R \cos \theta) - kx - mg \cos \theta",
              verify=_agrees(lambda s: s["m"] * s["theta_dot"] ** 2 * (s["x"] + s["R"] * sp.cos(s["theta"]))
                             - s["k"] * s["x"] - s["m"] * s["g"] * sp.cos(s["theta"]),
                             dL_dq(1), "dL/dx of the derived Lagrangian")),
        Entry("midterm_p2-x-eq", ID, "2.1.6, Lagrange's equation for x", kind="claim",
              notation=lat,
              printed=r"m\ddot{x} + mR\ddot{\theta} \sin \theta + mR\dot{\theta}^2 \cos \theta - m\dot{\theta}^2 (x + R \cos \theta) + kx + mg \cos \theta &= 0",
              verify=_agrees(lambda s: s["m"] * s["x_ddot"]
                             + s["m"] * s["R"] * s["theta_ddot"] * sp.sin(s["theta"])
                             + s["m"] * s["R"] * s["theta_dot"] ** 2 * sp.cos(s["theta"])
                             - s["m"] * s["theta_dot"] ** 2 * (s["x"] + s["R"] * sp.cos(s["theta"]))
                             + s["k"] * s["x"] + s["m"] * s["g"] * sp.cos(s["theta"]),
                             lagrange_residual(1),
                             "LagrangesMethod's d/dt dL/dx' - dL/dx - Q_x, term by term")),
        Entry("midterm_p2-Qx", ID, "2.1.6, the generalized force on x", kind="claim",
              printed="Since generalized force is zero for  $x$", verify=q_claim("x", lambda s: 0)),
        Entry("midterm_p2-eq1-lagrange-a", ID, "2.1.6, eq. (1), first line", kind="claim",
              notation=lat, printed=r"\ddot{x} &= -R\ddot{\theta} \sin \theta - R\dot{\theta}^2 \cos \theta + \dot{\theta}^2 (x + R \cos \theta) - \frac{k}{m}x - g \cos \theta",
              verify=_relation(eq1_lagrange_a, lagrange_residual(1), "x_ddot",
                               "Lagrange's equation for x")),
        Entry("midterm_p2-eq1-lagrange-b", ID, "2.1.6, eq. (1), second line", kind="claim",
              notation=lat, printed=r"&= -R\ddot{\theta} \sin \theta + \dot{\theta}^2 x - \frac{k}{m}x - g \cos \theta",
              verify=_relation(eq1_lagrange_b, lagrange_residual(1), "x_ddot",
                               "Lagrange's equation for x"),
              evidence="the R theta'^2 cos(theta) terms cancel"),
        Entry("midterm_p2-dL-dthetadot", ID, "2.1.6, dL/dtheta'", kind="claim", notation=lat,
              printed=r"\frac{\partial L}{\partial \dot{\theta}} &= MR^2\dot{\theta} + I\dot{\theta} + mR\dot{x} \sin \theta + m\dot{\theta} (R^2 + x^2 + 2xR \cos \theta)",
              verify=_agrees(lambda s: (s["M"] * s["R"] ** 2 * s["theta_dot"] + s["I"] * s["theta_dot"]
                                        + s["m"] * s["R"] * s["x_dot"] * sp.sin(s["theta"])
                                        + s["m"] * s["theta_dot"] * (s["R"] ** 2 + s["x"] ** 2 + 2 * s["x"] * s["R"] * sp.cos(s["theta"]))),
                             dL_dqdot(0), "dL/dtheta' of the derived Lagrangian")),
        Entry("midterm_p2-ddt-dL-dthetadot-1", ID, "2.1.6, d/dt dL/dtheta', first line",
              kind="claim", notation=lat,
              printed=r"\frac{d}{dt} \frac{\partial L}{\partial \dot{\theta}} &= MR^2\ddot{\theta} + I\ddot{\theta} + mR\ddot{x} \sin \theta + mR\dot{x}\dot{\theta} \cos \theta + m\ddot{\theta} (R^2 + x^2 + 2xR \cos \theta) + m\dot{\theta} (2x\dot{x} + 2\dot{x}R \cos \theta - 2xR\dot{\theta} \sin \theta)",
              verify=_agrees(lambda s: (s["M"] * s["R"] ** 2 * s["theta_ddot"] + s["I"] * s["theta_ddot"]
                                        + s["m"] * s["R"] * s["x_ddot"] * sp.sin(s["theta"])
                                        + s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        + s["m"] * s["theta_ddot"] * (s["R"] ** 2 + s["x"] ** 2 + 2 * s["x"] * s["R"] * sp.cos(s["theta"]))
                                        + s["m"] * s["theta_dot"] * (2 * s["x"] * s["x_dot"] + 2 * s["x_dot"] * s["R"] * sp.cos(s["theta"])
                                                                     - 2 * s["x"] * s["R"] * s["theta_dot"] * sp.sin(s["theta"]))),
                             ddt_dL_dqdot(0), "d/dt dL/dtheta' of the derived Lagrangian"),
              ),
        Entry("midterm_p2-ddt-dL-dthetadot-2", ID, "2.1.6, d/dt dL/dtheta', expanded",
              kind="claim", notation=lat,
              printed=r"&= MR^2\ddot{\theta} + I\ddot{\theta} + mR\ddot{x} \sin \theta + mR\dot{x}\dot{\theta} \cos \theta + m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2m\ddot{\theta}xR \cos \theta + 2m\dot{\theta}x\dot{x} + 2m\dot{\theta}\dot{x}R \cos \theta - 2mxR\dot{\theta}^2 \sin \theta",
              verify=_agrees(lambda s: (s["M"] * s["R"] ** 2 * s["theta_ddot"] + s["I"] * s["theta_ddot"]
                                        + s["m"] * s["R"] * s["x_ddot"] * sp.sin(s["theta"])
                                        + s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        + s["m"] * s["theta_ddot"] * s["R"] ** 2 + s["m"] * s["theta_ddot"] * s["x"] ** 2
                                        + 2 * s["m"] * s["theta_ddot"] * s["x"] * s["R"] * sp.cos(s["theta"])
                                        + 2 * s["m"] * s["theta_dot"] * s["x"] * s["x_dot"]
                                        + 2 * s["m"] * s["theta_dot"] * s["x_dot"] * s["R"] * sp.cos(s["theta"])
                                        - 2 * s["m"] * s["x"] * s["R"] * s["theta_dot"] ** 2 * sp.sin(s["theta"])),
                             ddt_dL_dqdot(0), "d/dt dL/dtheta' of the derived Lagrangian")),
        Entry("midterm_p2-ddt-dL-dthetadot-3", ID, "2.1.6, d/dt dL/dtheta', collected",
              kind="claim", notation=lat,
              printed=r"&= MR^2\ddot{\theta} + I\ddot{\theta} + mR\ddot{x} \sin \theta + 3mR\dot{x}\dot{\theta} \cos \theta + m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2m\ddot{\theta}xR \cos \theta + 2m\dot{\theta}x\dot{x} - 2mxR\dot{\theta}^2 \sin \theta",
              verify=_agrees(lambda s: (s["M"] * s["R"] ** 2 * s["theta_ddot"] + s["I"] * s["theta_ddot"]
                                        + s["m"] * s["R"] * s["x_ddot"] * sp.sin(s["theta"])
                                        + 3 * s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        + s["m"] * s["theta_ddot"] * s["R"] ** 2 + s["m"] * s["theta_ddot"] * s["x"] ** 2
                                        + 2 * s["m"] * s["theta_ddot"] * s["x"] * s["R"] * sp.cos(s["theta"])
                                        + 2 * s["m"] * s["theta_dot"] * s["x"] * s["x_dot"]
                                        - 2 * s["m"] * s["x"] * s["R"] * s["theta_dot"] ** 2 * sp.sin(s["theta"])),
                             ddt_dL_dqdot(0), "d/dt dL/dtheta' of the derived Lagrangian"),
              evidence=("the line collects m R x' theta' cos + 2 m theta' x' R cos into "
                        "3 m R x' theta' cos, correctly")),
        Entry("midterm_p2-dL-dtheta", ID, "2.1.6, dL/dtheta", kind="claim", notation=lat,
              printed=r"\frac{\partial L}{\partial \theta} &= mR\dot{x}\dot{\theta} \cos \theta - m\dot{\theta}^2 xR \sin \theta + mgx \sin \theta",
              verify=_agrees(lambda s: (s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        - s["m"] * s["theta_dot"] ** 2 * s["x"] * s["R"] * sp.sin(s["theta"])
                                        + s["m"] * s["g"] * s["x"] * sp.sin(s["theta"])),
                             dL_dq(0), "dL/dtheta of the derived Lagrangian")),
        Entry("midterm_p2-Qtheta", ID, "2.1.6, the generalized force on theta", kind="claim",
              printed=r"Hence, since  $Q_\theta = \tau$  then",
              verify=q_claim("theta", lambda s: s["tau"])),
        Entry("midterm_p2-theta-eq", ID, "2.1.6, Lagrange's equation for theta", kind="claim",
              notation=lat, status="erratum",
              printed=r"MR^2\ddot{\theta} + I\ddot{\theta} + mR\ddot{x} \sin \theta + m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2xm\ddot{\theta}R \cos \theta + 2m\dot{\theta}x\dot{x} + 2m\dot{\theta}\dot{x}R \cos \theta - m\dot{\theta}^2 xR \sin \theta + mgx \sin \theta = \tau",
              verify=_erratum(lambda s: theta_eq_lhs(s, +1) - s["tau"],
                              lambda s: theta_eq_lhs(s, -1) - s["tau"],
                              lagrange_residual(0),
                              "LagrangesMethod's d/dt dL/dtheta' - dL/dtheta - Q_theta"),
              correct_text=(r"MR^2\ddot{\theta} + I\ddot{\theta} + mR\ddot{x} \sin \theta + "
                            r"m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2xm\ddot{\theta}R \cos \theta "
                            r"+ 2m\dot{\theta}x\dot{x} + 2m\dot{\theta}\dot{x}R \cos \theta - "
                            r"m\dot{\theta}^2 xR \sin \theta - mgx \sin \theta = \tau"),
              evidence=("the line subtracts dL/dtheta, whose last term is + m g x sin(theta) (its "
                        "own line above, which is right): the gravity term must enter with a "
                        "minus sign. Every other term is right (the "
                        "R x' theta' cos terms collect to 2, the theta'^2 terms to -1). The key "
                        "(2.2) has the right sign.")),
        Entry("midterm_p2-eq2-lagrange", ID, "2.1.6, eq. (2), first line (theta'' on both sides)",
              kind="claim", notation=lat,
              printed=r"\ddot{\theta} \left( I + 2xmR \cos \theta + MR^2 \right) &= \tau - mR\ddot{x} \sin \theta + m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2m\dot{\theta}x\dot{x} + 2m\dot{\theta}\dot{x}R \cos \theta - m\dot{\theta}^2 xR \sin \theta + mgx \sin \theta",
              status="erratum",
              verify=_relation(eq2_printed, lagrange_residual(0), "theta_ddot",
                               "Lagrange's equation for theta", correct_fn=eq2_correct),
              correct_text=(r"\ddot{\theta}\left(I + MR^2 + m(R^2 + x^2 + 2xR\cos\theta)\right) = "
                            r"\tau - mR\ddot{x}\sin\theta - 2m\dot{\theta}\dot{x}(x + R\cos\theta) "
                            r"+ m\dot{\theta}^2 xR\sin\theta + mgx\sin\theta"),
              evidence=("theta'' appears on both sides, so the line is not solved for theta'': "
                        "it is the theta equation rearranged, a relation between theta'' and "
                        "x''. Read so (solved for theta'' in terms of x'', as Lagrange's theta "
                        "equation is) it is wrong: moving terms across, only m R x'' sin(theta) changed sign; "
                        "m theta'' R^2 and m theta'' x^2 belong in the coefficient on the left, "
                        "and the velocity terms change sign. The gravity term + m g x sin(theta) "
                        "is right here only because it kept the wrong sign of the line above.")),
        Entry("midterm_p2-eq2-lagrange-solved", ID, "2.1.6, eq. (2), second line",
              kind="claim", notation=lat,
              printed=r"\ddot{\theta} &= \frac{\tau - mR\ddot{x} \sin \theta + m\ddot{\theta}R^2 + m\ddot{\theta}x^2 + 2m\dot{\theta}x\dot{x} + 2m\dot{\theta}\dot{x}R \cos \theta - m\dot{\theta}^2 xR \sin \theta + mgx \sin \theta}{I + 2xmR \cos \theta + MR^2}",
              status="erratum",
              verify=_relation(eq2_line2_printed, lagrange_residual(0), "theta_ddot",
                               "Lagrange's equation for theta", correct_fn=eq2_line2_correct),
              correct_text=(r"\ddot{\theta} = \frac{\tau - mR\ddot{x}\sin\theta - "
                            r"2m\dot{\theta}\dot{x}(x + R\cos\theta) + m\dot{\theta}^2 xR\sin\theta"
                            r" + mgx\sin\theta}{I + MR^2 + m(R^2 + x^2 + 2xR\cos\theta)}"),
              evidence=("the first line divided by its coefficient: the same errors, and theta'' "
                        "still on the right. Checked solved for theta'' in terms of x''.")),
        Entry("midterm_p2-decouple", ID, "2.1.6, decoupling eqs. (1) and (2)", kind="claim",
              status="erratum",
              printed="To decouple Eqs. (1) and (2), substitute (1) into (2), and then (2) into (1) to obtain",
              correct_text=("substituting (1) into the corrected (2) (and back) gives the theta'' "
                            "and x'' printed next; the printed (2) would give different ones"),
              verify=decoupling_claim,
              evidence=("the printed results equal the Newton-Euler ones of 2.1.4 (checked "
                        "next), so they were not obtained from the printed eq. (2)")),
        Entry("midterm_p2-thetadd-lagrange", ID, "2.1.6, theta'' decoupled",
              r"\theta''(t) &= \frac{\tau + gmR \cos \theta \sin \theta + (gm + Rk)x \sin \theta - 2m(R \cos \theta + x)\dot{x}\dot{\theta}}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="theta_ddot", build=theta_dd, ranges=RANGES),
        Entry("midterm_p2-xdd-lagrange", ID, "2.1.6, x'' decoupled",
              r"x''(t) &= -g \cos \theta + x \left( \dot{\theta}^2 - \frac{k}{m} \right) - \frac{R \sin \theta \left( \tau + kRx \sin \theta + m(R \cos \theta + x)(g \sin \theta - 2\dot{x}\dot{\theta}) \right)}{I + MR^2 + mR^2 \cos^2 \theta + mx(2R \cos \theta + x)}",
              quantity="x_ddot", build=x_dd, ranges=RANGES),
        Entry("midterm_p2-same", ID, "2.1.6, closing claim", kind="claim",
              printed="These are the same equations found in part (2).", verify=same_claim),
        # ================================================================ 2.2, the key
        Entry("midterm_p2-key-cyl-x", ID, f"{key}, cylinder horizontally", kind="claim", notation=lat,
              printed=r"-F_f + kx \sin \theta + N_1 \cos \theta = m_c [R\ddot{\theta}]",
              verify=_relation(eq3, newton_residual(2), "F_f",
                               "the derivation's F = ma for the cylinder horizontally"),
              evidence="N_1 is the slot force T"),
        Entry("midterm_p2-key-cyl-y", ID, f"{key}, cylinder vertically", kind="claim", notation=lat,
              printed=r"N + kx \cos \theta - N_1 \sin \theta - m_c g = 0",
              verify=_relation(eq4, newton_residual(3), "N",
                               "the derivation's F = ma for the cylinder vertically"),
              evidence="N_1 is T"),
        Entry("midterm_p2-key-cyl-moment", ID, f"{key}, cylinder, moments", kind="claim", notation=lat,
              printed=r"F_f R + N_1 x + \tau_c = I_c \ddot{\theta}",
              verify=_relation(lambda s: eq5(s, I="I_c", tau="tau_c"), newton_residual(4), "theta_ddot",
                               "the derivation's M = I alpha about the centre"),
              evidence="N_1 is T"),
        Entry("midterm_p2-key-mass-slot", ID, f"{key}, mass along the slot", kind="claim", notation=lat,
              printed=r"-kx - mg \cos \theta = M [\ddot{x} - x\dot{\theta}^2 + R\ddot{\theta} \sin \theta]",
              verify=_relation(eq1, newton_residual(0), "x_ddot",
                               "the derivation's F = ma for the mass along the slot"),
              evidence="the key's M here is the slider's mass m (it writes mg on the left)"),
        Entry("midterm_p2-key-mass-across", ID, f"{key}, mass across the slot", kind="claim", notation=lat,
              printed=r"mg \sin \theta - N_1 = M [R\ddot{\theta} \cos \theta + x\ddot{\theta} + 2\dot{x}\dot{\theta}]",
              verify=_relation(eq2, newton_residual(1), "T",
                               "the derivation's F = ma for the mass across the slot"),
              evidence="M is the slider's mass m; N_1 is T"),
        Entry("midterm_p2-key-T", ID, f"{key}, kinetic energy",
              r"T = \frac{1}{2} m_c R^2 \dot{\theta}^2 + \frac{1}{2} I_c \dot{\theta}^2 + \frac{1}{2} M (\dot{x} + R\dot{\theta} \sin \theta)^2",
              status="erratum", quantity="kinetic_energy", build=key_kinetic_printed,
              correct=lambda s: key_kinetic_printed(s) + key_across(s), ranges=RANGES,
              correct_text=(r"T = \frac{1}{2} m_c R^2 \dot{\theta}^2 + \frac{1}{2} I_c "
                            r"\dot{\theta}^2 + \frac{1}{2} M (\dot{x} + R\dot{\theta} \sin\theta)^2"
                            r" + \frac{1}{2} M (x\dot{\theta} + R\dot{\theta} \cos \theta)^2"),
              evidence=("the slider's velocity across the slot is missing from T; the term "
                        "appears in the next line, V, instead. The key's L has it with T's sign, "
                        "so this is most likely a slip of the transcription of the handwriting "
                        "(T's second line read as part of V). M is the slider's mass.")),
        Entry("midterm_p2-key-V", ID, f"{key}, potential energy",
              r"V = mgx \cos \theta + \frac{1}{2} kx^2 + \frac{1}{2} M (x\dot{\theta} + R\dot{\theta} \cos \theta)^2",
              status="erratum", quantity="potential_energy", ranges=RANGES,
              build=lambda s: potential(s) + key_across(s), correct=potential,
              correct_text=r"V = mgx \cos \theta + \frac{1}{2} kx^2",
              evidence=("a kinetic-energy term (velocity squared) in the potential energy: it "
                        "belongs to T (see the previous entry); the key's L treats it so")),
        Entry("midterm_p2-key-L", ID, f"{key}, the Lagrangian",
              r"L = \frac{1}{2} m_c R^2 \dot{\theta}^2 + \frac{1}{2} I_c \dot{\theta}^2 + \frac{1}{2} M [\dot{x}^2 + R^2 \dot{\theta}^2 + x^2 \dot{\theta}^2 + 2R\dot{x}\dot{\theta} \sin \theta + 2Rx\dot{\theta}^2 \cos \theta] - mgx \cos \theta - \frac{1}{2} kx^2",
              quantity="lagrangian", ranges=RANGES,
              build=lambda s: (sp.Rational(1, 2) * s["m_c"] * s["R"] ** 2 * s["theta_dot"] ** 2
                               + sp.Rational(1, 2) * s["I_c"] * s["theta_dot"] ** 2
                               + sp.Rational(1, 2) * s["m"] * (
                                   s["x_dot"] ** 2 + s["R"] ** 2 * s["theta_dot"] ** 2
                                   + s["x"] ** 2 * s["theta_dot"] ** 2
                                   + 2 * s["R"] * s["x_dot"] * s["theta_dot"] * sp.sin(s["theta"])
                                   + 2 * s["R"] * s["x"] * s["theta_dot"] ** 2 * sp.cos(s["theta"]))
                               - potential(s)),
              evidence="M is the slider's mass m"),
        Entry("midterm_p2-key-dL-dthetadot", ID, f"{key}, dL/dtheta'", kind="claim",
              notation=lat,
              printed=r"\frac{dL}{d\dot{\theta}} = m_c R^2 \dot{\theta} + I_c \dot{\theta} + mR^2 \dot{\theta} + Mx^2 \dot{\theta} + MR\dot{x} \sin \theta + 2MRx\dot{\theta} \cos \theta",
              verify=_agrees(lambda s: (s["m_c"] * s["R"] ** 2 * s["theta_dot"] + s["I_c"] * s["theta_dot"]
                                        + s["m"] * s["R"] ** 2 * s["theta_dot"] + s["m"] * s["x"] ** 2 * s["theta_dot"]
                                        + s["m"] * s["R"] * s["x_dot"] * sp.sin(s["theta"])
                                        + 2 * s["m"] * s["R"] * s["x"] * s["theta_dot"] * sp.cos(s["theta"])),
                             dL_dqdot(0), "dL/dtheta' of the derived Lagrangian (M = m)")),
        Entry("midterm_p2-key-ddt", ID, f"{key}, d/dt dL/dtheta'", kind="claim", notation=lat,
              printed=r"\frac{d}{dt}(\dots) = (I_c + m_c R^2 + mR^2) \ddot{\theta} + Mx^2 \ddot{\theta} + 2Mx\dot{x}\dot{\theta} + MR\ddot{x} \sin \theta + MR\dot{x}\dot{\theta} \cos \theta + 2MR\dot{x}\dot{\theta} \cos \theta + 2MRx\ddot{\theta} \cos \theta - 2MRx\dot{\theta}^2 \sin \theta",
              verify=_agrees(lambda s: ((s["I_c"] + s["m_c"] * s["R"] ** 2 + s["m"] * s["R"] ** 2) * s["theta_ddot"]
                                        + s["m"] * s["x"] ** 2 * s["theta_ddot"]
                                        + 2 * s["m"] * s["x"] * s["x_dot"] * s["theta_dot"]
                                        + s["m"] * s["R"] * s["x_ddot"] * sp.sin(s["theta"])
                                        + 3 * s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        + 2 * s["m"] * s["R"] * s["x"] * s["theta_ddot"] * sp.cos(s["theta"])
                                        - 2 * s["m"] * s["R"] * s["x"] * s["theta_dot"] ** 2 * sp.sin(s["theta"])),
                             ddt_dL_dqdot(0), "d/dt dL/dtheta' of the derived Lagrangian (M = m)")),
        Entry("midterm_p2-key-dL-dtheta", ID, f"{key}, dL/dtheta", kind="claim", notation=lat,
              printed=r"\frac{dL}{d\theta} = mR\dot{x}\dot{\theta} \cos \theta - MRx\dot{\theta}^2 \sin \theta + mgx \sin \theta",
              verify=_agrees(lambda s: (s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        - s["m"] * s["R"] * s["x"] * s["theta_dot"] ** 2 * sp.sin(s["theta"])
                                        + s["m"] * s["g"] * s["x"] * sp.sin(s["theta"])),
                             dL_dq(0), "dL/dtheta of the derived Lagrangian (M = m)")),
        Entry("midterm_p2-key-Qtheta", ID, f"{key}, generalized force on theta", kind="claim",
              printed=r"$Q_\theta = \tau_c$", verify=q_claim("theta", lambda s: s["tau_c"])),
        Entry("midterm_p2-key-theta-eq", ID, f"{key}, Lagrange's equation for theta",
              kind="claim", notation=lat,
              printed=r"(I_c + m_c R^2 + mR^2 + Mx^2) \ddot{\theta} + 2Mx\dot{x}\dot{\theta} + MR\ddot{x} \sin \theta + 2MR\dot{x}\dot{\theta} \cos \theta + 2MRx\ddot{\theta} \cos \theta - MRx\dot{\theta}^2 \sin \theta - mgx \sin \theta = \tau_c",
              verify=_agrees(lambda s: ((s["I_c"] + s["m_c"] * s["R"] ** 2 + s["m"] * s["R"] ** 2
                                         + s["m"] * s["x"] ** 2) * s["theta_ddot"]
                                        + 2 * s["m"] * s["x"] * s["x_dot"] * s["theta_dot"]
                                        + s["m"] * s["R"] * s["x_ddot"] * sp.sin(s["theta"])
                                        + 2 * s["m"] * s["R"] * s["x_dot"] * s["theta_dot"] * sp.cos(s["theta"])
                                        + 2 * s["m"] * s["R"] * s["x"] * s["theta_ddot"] * sp.cos(s["theta"])
                                        - s["m"] * s["R"] * s["x"] * s["theta_dot"] ** 2 * sp.sin(s["theta"])
                                        - s["m"] * s["g"] * s["x"] * sp.sin(s["theta"]) - s["tau_c"]),
                             lagrange_residual(0),
                             "LagrangesMethod's d/dt dL/dtheta' - dL/dtheta - Q_theta (M = m)"),
              evidence="the key has the gravity term's sign that 2.1.6 lost"),
        Entry("midterm_p2-key-dL-dxdot", ID, f"{key}, dL/dx'", kind="claim", notation=lat,
              printed=r"\frac{\partial L}{\partial \dot{x}} = m\dot{x} + mR\dot{\theta}\sin\theta",
              verify=_agrees(lambda s: s["m"] * s["x_dot"]
                             + s["m"] * s["R"] * s["theta_dot"] * sp.sin(s["theta"]),
                             dL_dqdot(1), "dL/dx' of the derived Lagrangian")),
        Entry("midterm_p2-key-ddt-x", ID, f"{key}, d/dt dL/dx'", kind="claim", notation=lat,
              printed=r"\frac{d}{dt}(\ ) = m\ddot{x} + mR\ddot{\theta}\sin\theta + mR\dot{\theta}^2\cos\theta",
              verify=_agrees(lambda s: s["m"] * s["x_ddot"]
                             + s["m"] * s["R"] * s["theta_ddot"] * sp.sin(s["theta"])
                             + s["m"] * s["R"] * s["theta_dot"] ** 2 * sp.cos(s["theta"]),
                             ddt_dL_dqdot(1), "d/dt dL/dx' of the derived Lagrangian")),
        Entry("midterm_p2-key-dL-dx", ID, f"{key}, dL/dx", kind="claim", notation=lat,
              status="erratum",
              printed=r"\frac{\partial L}{\partial x} = m\dot{\theta}^2 + mR\dot{\theta}^2\cos\theta - mg\cos\theta - kx",
              correct_text=r"\frac{\partial L}{\partial x} = mx\dot{\theta}^2 + mR\dot{\theta}^2\cos\theta - mg\cos\theta - kx",
              verify=_erratum(lambda s: key_dLdx(s, False), lambda s: key_dLdx(s, True),
                              dL_dq(1), "dL/dx of the derived Lagrangian"),
              evidence=("the first term lost its x (m theta'^2 is not a force: kg/s^2); "
                        "possibly lost in transcribing the handwriting")),
        Entry("midterm_p2-key-Qx", ID, f"{key}, generalized force on x", kind="claim",
              printed="$$Q_x = 0$$", verify=q_claim("x", lambda s: 0)),
        Entry("midterm_p2-key-x-eq", ID, f"{key}, Lagrange's equation for x", kind="claim",
              notation=lat, status="erratum",
              printed=r"m\ddot{x} + mR\ddot{\theta}\sin\theta - m\dot{\theta}^2 + mg\cos\theta + kx = 0",
              correct_text=r"m\ddot{x} + mR\ddot{\theta}\sin\theta - mx\dot{\theta}^2 + mg\cos\theta + kx = 0",
              verify=_erratum(lambda s: key_x_eq(s, False), lambda s: key_x_eq(s, True),
                              lagrange_residual(1),
                              "LagrangesMethod's d/dt dL/dx' - dL/dx - Q_x"),
              evidence=("the same missing x, carried from dL/dx; the centripetal term is "
                        "m x theta'^2, as in 2.1.6 eq. (1)")),
    ]


ENTRIES = _entries()
