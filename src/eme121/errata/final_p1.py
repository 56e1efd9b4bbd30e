"""Final exam problems 1 and 2 (document 2.3.1-2.3.2): every printed equation, checked.

Problem 1 (Newton) is checked with ``equation`` entries. Its intermediate equations hold two
unknowns (an acceleration and the tension T, or both accelerations); there the others are
replaced by their derived values (``errata.derived``), as each entry's evidence says. Problem 2
(Lagrange): the pieces d/dt dL/dq' and dL/dq hold both accelerations as independent symbols,
so they are ``claim`` entries whose verify() compares them identically (symbolically and at
random states) with the pieces of our own Lagrangian; its solved equations are ``equation``
entries again.

The angle alpha (the figure is missing) is the angle at the tip mass between the rod (toward the
hinge) and the spring: the triangle hinge-anchor-tip is isosceles with apex angle theta, so
alpha = (pi - theta)/2, sin(alpha) = cos(theta/2), cos(alpha) = sin(theta/2); entries
final_p1-eq4*/eq5 check the document's formulas for them against the vectors of the model.
"""
import math

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from .. import models
from ..mechanics import max_numeric_difference, to_plain
from . import Entry, document_text

MODEL_ID = "final_p1"
RANGES = {"theta": (-math.pi, math.pi), "theta_dot": (-3, 3), "x_dot": (-3, 3), "x": (-1, 1),
          "F": (-5, 5), "x_ddot": (-3, 3), "theta_ddot": (-3, 3)}


def _d():
    return models.get(MODEL_ID).derivation


def _derived(name):
    from . import derived  # late: the registry imports this module
    return derived(MODEL_ID, name)


def _same(printed, target, what, ranges=None):
    """printed == target identically: (ok, details)."""
    diff = sp.simplify(sp.expand_trig(sp.sympify(printed) - sp.sympify(target)))
    num = max_numeric_difference([printed], [target], ranges=ranges or RANGES)
    ok = diff == 0 and num < 1e-9
    return ok, diff, num


def _identity_claim(build_printed, build_target, what):
    def verify():
        ok, diff, num = _same(build_printed(_s()), build_target(), what)
        return ok, (f"{what}: printed minus derived simplifies to {diff}; largest difference "
                    f"at 40 random states {num:.1e}")
    return verify


def _erratum_claim(build_printed, build_correct, build_target, what):
    def verify():
        s = _s()
        ok_p, diff, num = _same(build_printed(s), build_target(), what)
        ok_c, diff_c, _ = _same(build_correct(s), build_target(), what)
        return (not ok_p) and ok_c, (
            f"{what}: printed minus derived simplifies to {sp.sstr(diff)} (up to "
            f"{num:.2g} at random states); the correction minus derived simplifies to {diff_c}")
    return verify


def _clean(printed):
    """The printed text without a trailing layout command (\\end{aligned}, a line break \\\\),
    which would break the formula when shown alone; what is left is still verbatim."""
    for tail in (r"\end{aligned}", r"\end{array}"):
        if tail in printed:
            printed = printed[: printed.index(tail)]
    printed = printed.rstrip()
    if printed.endswith(r"\\"):
        printed = printed[:-2].rstrip()
    return printed


def _delta(s):
    """The document's spring extension, the chord 2 L sin(theta/2) (entry final_p1-delta)."""
    return 2 * s["L"] * sp.sin(s["theta"] / 2)


def _sin_alpha(s):
    """sin(alpha) at the tip of the isosceles triangle: cos(theta/2) (entry final_p1-eq4)."""
    return sp.cos(s["theta"] / 2)


def _cos_alpha(s):
    """cos(alpha): sin(theta/2) (entry final_p1-eq5)."""
    return sp.sin(s["theta"] / 2)


def _section(start="## 2.3.1 Problem 1", end="### 2.3.2 Problem 2"):
    text = document_text()
    return text[text.index(start): text.index(end)]


def _s():
    from . import symbols  # late: the registry imports this module
    s = dict(symbols(MODEL_ID))
    return s


# --- the Lagrangian's pieces, with dynamicsymbols, then in plain symbols ------------------------

def _pieces():
    d = _d()
    x, theta = d.extra["q"]
    t = me.dynamicsymbols._t
    lag = d.extra["lagrangian"]
    q = (x, theta)
    out = {}
    for name, c in (("theta", theta), ("x", x)):
        dl_dqd = lag.diff(c.diff(t))
        out[f"dL/d{name}_dot"] = to_plain(dl_dqd, q)
        out[f"dL/d{name}"] = to_plain(lag.diff(c), q)
        out[f"d/dt dL/d{name}_dot"] = to_plain(dl_dqd.diff(t), q)
    # generalized forces of F (applied at the hinge H, along N.y): Q_j = F . dv_H/dq_j'
    N, _ = d.extra["frames"]
    H = d.extra["points"]["H"]
    F = d.extra["F_symbol"]
    for name, c in (("theta", theta), ("x", x)):
        out[f"Q_{name}"] = to_plain((F * N.y).dot(H.vel(N).diff(c.diff(t), N)), q)
    # the Lagrange equations as LagrangesMethod gives them (order x, theta)
    out["eq_x"], out["eq_theta"] = [to_plain(e, q) for e in d.lagrange.equations]
    return out


def _triangle():
    """The document's triangle hinge H, anchor S, tip P, from the model's vectors:
    (ok, details) for delta = |SP|, the law of sines (4) and eq. (5) with theta in (0, pi)."""
    d = _d()
    pts = d.extra["points"]
    q = d.extra["q"]
    H, S, P = pts["H"], pts["S"], pts["P"]
    N, A = d.extra["frames"]
    s = _s()
    L, th = s["L"], s["theta"]
    chord = to_plain(S.pos_from(P).to_matrix(N), q)
    rod = to_plain(H.pos_from(P).to_matrix(N), q)
    chord2 = sp.simplify(chord.dot(chord))
    sym = sp.simplify(chord2 - _delta(s) ** 2) == 0
    f_chord = sp.lambdify((L, th), list(chord))
    f_rod = sp.lambdify((L, th), list(rod))
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(40):
        Lv, tv = rng.uniform(0.2, 2.0), rng.uniform(0.05, math.pi - 0.05)
        c, r = np.array(f_chord(Lv, tv), float)[:2], np.array(f_rod(Lv, tv), float)[:2]
        delta = np.hypot(*c)
        alpha = math.acos(np.dot(c, r) / (delta * np.hypot(*r)))  # angle at P
        worst = max(worst,
                    abs(delta - 2 * Lv * math.sin(tv / 2)),
                    abs(delta / math.sin(tv) - Lv / math.sin(alpha)),  # (4), first line
                    abs(math.sin(alpha) - Lv / delta * math.sin(tv)),  # (4)
                    abs(math.cos(alpha) - Lv / delta * (1 - math.cos(tv))),  # (5)
                    abs(alpha - (math.pi - tv) / 2))
    return sym and worst < 1e-9, worst


def _geometry_claim(what):
    def verify():
        ok, worst = _triangle()
        return ok, (f"{what}: (S - P).(S - P) - (2 L sin(theta/2))^2 simplifies to 0; at 40 random "
                    f"theta in (0, pi) the angle alpha at P between the rod and the spring, "
                    f"computed from the model's vectors, satisfies it within {worst:.1e}")
    return verify


def _entries():
    sin, cos = sp.sin, sp.cos

    def xdd():
        return _derived("x_ddot")

    def T():
        return _derived("T")

    def thdd():
        return _derived("theta_ddot")

    def radial(s):  # m (L theta'^2 - x'' sin theta), the right side of (1)
        return s["m"] * (s["L"] * s["theta_dot"] ** 2 - s["x_ddot"] * sin(s["theta"]))

    def across(s):  # m (L theta'' + x'' cos theta), the right side of (2)
        return s["m"] * (s["L"] * s["theta_ddot"] + s["x_ddot"] * cos(s["theta"]))

    def num6(s, x2="theta", x4="theta_dot"):  # F + m L theta'^2 sin + k L cos sin
        th = s[x2]
        return s["F"] + s["m"] * s["L"] * s[x4] ** 2 * sin(th) + s["k"] * s["L"] * cos(th) * sin(th)

    def den6(s, x2="theta"):
        return s["M"] + s["m"] * sin(s[x2]) ** 2

    def eq6(s, x2="theta", x4="theta_dot"):
        return num6(s, x2, x4) / den6(s, x2)

    def theta_decoupled(s, x2="theta", x4="theta_dot"):
        th = s[x2]
        return -s["k"] / s["m"] * sin(th) - cos(th) / s["L"] * eq6(s, x2, x4)

    def with_(s, **values):
        return {**s, **values}

    where1, where2 = "2.3.1 (problem 1)", "2.3.2 (problem 2)"
    sub_x = "solved for x'' with theta'' replaced by its derived value"
    sub_T = "solved for the tension T with x'' replaced by its derived value"
    sub_th = "solved for theta'' with x'' replaced by its derived value"
    sub_3 = "solved for x'' with T replaced by its derived value"
    alpha_note = ("; alpha is the angle at the tip mass between rod and spring, "
                  "sin(alpha) = cos(theta/2), cos(alpha) = sin(theta/2) (see eq4/eq5)")
    E = []

    def eq(id_, where, printed, quantity, build, evidence="", **kw):
        E.append(Entry(f"final_p1-{id_}", MODEL_ID, where, _clean(printed), quantity=quantity,
                       build=build, evidence=evidence, ranges=RANGES, **kw))

    def claim(id_, where, printed, verify, evidence="", notation="latex", **kw):
        E.append(Entry(f"final_p1-{id_}", MODEL_ID, where, _clean(printed), kind="claim",
                       verify=verify, evidence=evidence, notation=notation, **kw))

    # ---------------------------------------------------------------- problem 1, geometry
    claim("delta", f"{where1}, the spring extension",
          r"\delta = 2L \sin \frac{\theta}{2}", _geometry_claim("delta = length of S - P"),
          evidence="the chord from the anchor S (where the mass sits at theta = 0) to the mass")
    claim("eq4-sines", f"{where1}, eq. (4), law of sines",
          r"\frac{\delta}{\sin \theta} &= \frac{L}{\sin \alpha}", _geometry_claim("law of sines"))
    claim("eq4", f"{where1}, eq. (4)",
          r"\sin \alpha &= \frac{L}{\delta} \sin \theta\end{aligned}\quad (4)",
          _geometry_claim("sin(alpha) = L sin(theta)/delta"))
    claim("eq5", f"{where1}, eq. (5)",
          r"\cos \alpha = \frac{L}{\delta} (1 - \cos \theta) \quad (5)",
          _geometry_claim("cos(alpha) = L (1 - cos(theta))/delta"))

    # ---------------------------------------------------------------- problem 1, eqs. (1)-(3)
    eq("eq1", f"{where1}, eq. (1), mass m along the rod (toward the hinge)",
       r"T + k\delta \cos \alpha = m \left( L\dot{\theta}^2 - \ddot{x} \sin \theta \right) \quad (1)",
       "T", lambda s: sp.Eq(s["T"] + s["k"] * _delta(s) * _cos_alpha(s),
                            radial(with_(s, x_ddot=xdd()))), sub_T + alpha_note)
    eq("eq2", f"{where1}, eq. (2), mass m across the rod",
       r"-k\delta \sin \alpha = m \left( L\ddot{\theta} + \ddot{x} \cos \theta \right) \quad (2)",
       "theta_ddot", lambda s: sp.Eq(-s["k"] * _delta(s) * _sin_alpha(s),
                                     across(with_(s, x_ddot=xdd()))), sub_th + alpha_note)
    eq("eq3", f"{where1}, eq. (3), mass M along x",
       r"F + T \sin \theta + k\delta \sin \alpha = M\ddot{x} \quad (3)",
       "x_ddot", lambda s: sp.Eq(s["F"] + T() * sin(s["theta"]) + s["k"] * _delta(s) * _sin_alpha(s),
                                 s["M"] * s["x_ddot"]),
       sub_3 + alpha_note + "; the spring's pull on M along x is k delta sin(alpha + theta), "
       "which equals k delta sin(alpha) because sin(alpha + theta) = cos(theta/2) too")

    # ---------------------------------------------------------------- (1A), (2A), (3A)
    eq("eq1A-a", f"{where1}, eq. (1A), first line",
       r"T + k\delta \left( \frac{L}{\delta} (1 - \cos \theta) \right) &= m \left( L\dot{\theta}^2 - \ddot{x} \sin \theta \right)",
       "T", lambda s: sp.Eq(s["T"] + s["k"] * _delta(s) * (s["L"] / _delta(s) * (1 - cos(s["theta"]))),
                            radial(with_(s, x_ddot=xdd()))), sub_T)
    eq("eq1A", f"{where1}, eq. (1A)",
       r"T + kL(1 - \cos \theta) &= m \left( L\dot{\theta}^2 - \ddot{x} \sin \theta \right)\end{aligned}\quad (1A)",
       "T", lambda s: sp.Eq(s["T"] + s["k"] * s["L"] * (1 - cos(s["theta"])),
                            radial(with_(s, x_ddot=xdd()))), sub_T)
    eq("eq2A-a", f"{where1}, eq. (2A), first line",
       r"-k\delta \left( \frac{L}{\delta} \sin \theta \right) &= m \left( L\ddot{\theta} + \ddot{x} \cos \theta \right)",
       "theta_ddot", lambda s: sp.Eq(-s["k"] * _delta(s) * (s["L"] / _delta(s) * sin(s["theta"])),
                                     across(with_(s, x_ddot=xdd()))), sub_th)
    eq("eq2A", f"{where1}, eq. (2A)",
       r"-kL \sin \theta &= m \left( L\ddot{\theta} + \ddot{x} \cos \theta \right)\end{aligned}\quad (2A)",
       "theta_ddot", lambda s: sp.Eq(-s["k"] * s["L"] * sin(s["theta"]),
                                     across(with_(s, x_ddot=xdd()))), sub_th)
    eq("eq3A-a", f"{where1}, eq. (3A), first line",
       r"F + T \sin \theta + k\delta \left( \frac{L}{\delta} \sin \theta \right) &= M\ddot{x}",
       "x_ddot", lambda s: sp.Eq(s["F"] + T() * sin(s["theta"])
                                 + s["k"] * _delta(s) * (s["L"] / _delta(s) * sin(s["theta"])),
                                 s["M"] * s["x_ddot"]), sub_3)
    eq("eq3A", f"{where1}, eq. (3A)",
       r"F + T \sin \theta + kL \sin \theta &= M\ddot{x}\end{aligned}\quad (3A)",
       "x_ddot", lambda s: sp.Eq(s["F"] + T() * sin(s["theta"]) + s["k"] * s["L"] * sin(s["theta"]),
                                 s["M"] * s["x_ddot"]), sub_3)

    # ---------------------------------------------------------------- eliminating T
    eq("T", f"{where1}, T from eq. (1A)",
       r"T = m \left( L\dot{\theta}^2 - \ddot{x} \sin \theta \right) - kL(1 - \cos \theta)",
       "T", lambda s: radial(with_(s, x_ddot=xdd())) - s["k"] * s["L"] * (1 - cos(s["theta"])),
       "with x'' replaced by its derived value")

    def elim(s, line):
        th, m, L, k, F, M = s["theta"], s["m"], s["L"], s["k"], s["F"], s["M"]
        xd, thd = s["x_ddot"], s["theta_dot"]
        if line == 1:
            lhs = F + (m * (L * thd ** 2 - xd * sin(th)) - k * L * (1 - cos(th))) * sin(th) \
                + k * L * sin(th)
            return sp.Eq(lhs, M * xd)
        if line == 2:
            return sp.Eq(F + m * L * thd ** 2 * sin(th) - m * xd * sin(th) ** 2
                         - k * L * (1 - cos(th)) * sin(th) + k * L * sin(th), M * xd)
        if line == 3:
            return sp.Eq(F + m * L * thd ** 2 * sin(th) - k * L * sin(th)
                         + k * L * cos(th) * sin(th) + k * L * sin(th), M * xd + m * xd * sin(th) ** 2)
        return sp.Eq(F + m * L * thd ** 2 * sin(th) + k * L * cos(th) * sin(th),
                     xd * (M + m * sin(th) ** 2))

    lines = [
        r"F + \overbrace{\left( m \left( L\dot{\theta}^2 - \ddot{x} \sin \theta \right) - kL(1 - \cos \theta) \right)}^T \sin \theta + kL \sin \theta = M\ddot{x}",
        r"F + mL\dot{\theta}^2 \sin \theta - m\ddot{x} \sin^2 \theta - kL(1 - \cos \theta) \sin \theta + kL \sin \theta = M\ddot{x}",
        r"F + mL\dot{\theta}^2 \sin \theta - kL \sin \theta + kL \cos \theta \sin \theta + kL \sin \theta = M\ddot{x} + m\ddot{x} \sin^2 \theta",
        r"F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta = \ddot{x} (M + m \sin^2 \theta)",
    ]
    for i, text in enumerate(lines, start=1):
        eq(f"elim-{i}", f"{where1}, T eliminated from (3A), line {i}", text, "x_ddot",
           lambda s, i=i: elim(s, i))
    eq("eq6", f"{where1}, eq. (6)",
       r"\ddot{x} = \frac{F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta}{M + m \sin^2 \theta} \quad (6)",
       "x_ddot", eq6)

    # ---------------------------------------------------------------- theta'' from (2A)
    eq("theta-1", f"{where1}, theta'' from (2A), line 1",
       r"-kL \sin \theta &= m \left( L\ddot{\theta} + \ddot{x} \cos \theta \right) \\",
       "theta_ddot", lambda s: sp.Eq(-s["k"] * s["L"] * sin(s["theta"]),
                                     across(with_(s, x_ddot=xdd()))), sub_th)
    eq("theta-2", f"{where1}, theta'' from (2A), line 2",
       r"mL\ddot{\theta} &= -kL \sin \theta - m\ddot{x} \cos \theta \\",
       "theta_ddot", lambda s: sp.Eq(s["m"] * s["L"] * s["theta_ddot"],
                                     -s["k"] * s["L"] * sin(s["theta"]) - s["m"] * xdd() * cos(s["theta"])),
       sub_th)
    eq("theta-3", f"{where1}, theta'' from (2A), line 3",
       r"\ddot{\theta} &= \frac{-kL \sin \theta - m\ddot{x} \cos \theta}{mL}",
       "theta_ddot", lambda s: (-s["k"] * s["L"] * sin(s["theta"]) - s["m"] * xdd() * cos(s["theta"]))
       / (s["m"] * s["L"]), "with x'' replaced by its derived value")
    eq("eq7", f"{where1}, the theta'' equation the text calls eq. (7) (and part (B), eq. (2))",
       r"\ddot{\theta} = -\frac{k}{m} \sin \theta - \frac{\ddot{x}}{L} \cos \theta",
       "theta_ddot", lambda s: -s["k"] / s["m"] * sin(s["theta"]) - xdd() / s["L"] * cos(s["theta"]),
       "with x'' replaced by its derived value")

    def label7():
        text = _section()
        has = r"\quad (7)" in text
        said = "Eq. (7) for  $\\theta(t)$" in text
        return (said and not has), ("the text refers to Eq. (7), but no equation of 2.3.1 "
                                    "carries the label (7)")
    claim("label7", f"{where1}, end of part (A)", r"Eq. (7) for  $\theta(t)$", label7,
          status="erratum", notation="code",
          correct_text="label the equation theta'' = -(k/m) sin(theta) - (x''/L) cos(theta) as (7)",
          evidence="the label may have been lost when the page was converted; the equation "
                   "itself is right (entry final_p1-eq7)")

    # ---------------------------------------------------------------- part (B)
    eq("B1", f"{where1}, part (B), eq. (1)",
       r"\ddot{x} = \frac{F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta}{M + m \sin^2 \theta} \quad (1)",
       "x_ddot", eq6)
    eq("B2", f"{where1}, part (B), eq. (2)",
       r"\ddot{\theta} = -\frac{k}{m} \sin \theta - \frac{\ddot{x}}{L} \cos \theta \quad (2)",
       "theta_ddot", lambda s: -s["k"] / s["m"] * sin(s["theta"]) - xdd() / s["L"] * cos(s["theta"]),
       "with x'' replaced by its derived value")
    eq("B-decoupled", f"{where1}, part (B), theta'' decoupled",
       r"\ddot{\theta} = -\frac{k}{m} \sin \theta - \frac{\cos \theta}{L} \left( \frac{F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta}{M + m \sin^2 \theta} \right)",
       "theta_ddot", theta_decoupled)
    eq("B-x1", f"{where1}, part (B), state equations, x1'",
       r"\dot{x}_1 &= x_3", "x", lambda s: s["x3"])
    eq("B-x2", f"{where1}, part (B), state equations, x2'",
       r"\dot{x}_2 &= x_4", "theta", lambda s: s["x4"])
    eq("B-x3-theta", f"{where1}, part (B), state equations in theta, x3'",
       r"\dot{x}_3 = \frac{F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta}{M + m \sin^2 \theta} \\",
       "x_dot", eq6)
    eq("B-x4-theta", f"{where1}, part (B), state equations in theta, x4'",
       r"\dot{x}_4 = -\frac{k}{m} \sin \theta - \frac{\cos \theta}{L} \left( \frac{F + mL\dot{\theta}^2 \sin \theta + kL \cos \theta \sin \theta}{M + m \sin^2 \theta} \right) \end{array}",
       "theta_dot", theta_decoupled)
    eq("B-x3", f"{where1}, part (B), state equations, x3'",
       r"\dot{x}_3 &= \frac{F + mLx_4^2 \sin x_2 + kL \cos x_2 \sin x_2}{M + m \sin^2 x_2}",
       "x_dot", lambda s: eq6(s, "x2", "x4"))
    eq("B-x4", f"{where1}, part (B), state equations, x4'",
       r"\dot{x}_4 &= -\frac{k}{m} \sin x_2 - \frac{\cos x_2}{L} \left( \frac{F + mLx_4^2 \sin x_2 + kL \cos x_2 \sin x_2}{M + m \sin^2 x_2} \right)",
       "theta_dot", lambda s: theta_decoupled(s, "x2", "x4"))

    # ---------------------------------------------------------------- problem 2: energies
    def ke1(s):
        th, xd, thd = s["theta"], s["x_dot"], s["theta_dot"]
        return sp.Rational(1, 2) * s["m"] * ((s["L"] * thd + xd * cos(th)) ** 2 + (xd * sin(th)) ** 2) \
            + sp.Rational(1, 2) * s["M"] * xd ** 2

    def ke2(s):
        th, xd, thd = s["theta"], s["x_dot"], s["theta_dot"]
        return sp.Rational(1, 2) * s["m"] * (s["L"] ** 2 * thd ** 2 + xd ** 2 + 2 * s["L"] * thd * xd * cos(th)) \
            + sp.Rational(1, 2) * s["M"] * xd ** 2

    def pe(s):
        return 2 * s["k"] * s["L"] ** 2 * sin(s["theta"] / 2) ** 2

    eq("KE-1", f"{where2}, kinetic energy, first line",
       r"T &= \frac{1}{2}m \left( [L\dot{\theta} + \dot{x} \cos \theta]^2 + [\dot{x} \sin \theta]^2 \right) + \frac{1}{2}M\dot{x}^2",
       "kinetic_energy", ke1, "T here is the kinetic energy, not the rod tension")
    eq("KE-2", f"{where2}, kinetic energy, second line",
       r"&= \frac{1}{2}m \left( L^2\dot{\theta}^2 + \dot{x}^2 + 2L\dot{\theta}\dot{x} \cos \theta \right) + \frac{1}{2}M\dot{x}^2\end{aligned}",
       "kinetic_energy", ke2)
    eq("V-1", f"{where2}, potential energy", r"V = \frac{1}{2}k\delta^2", "potential_energy",
       lambda s: sp.Rational(1, 2) * s["k"] * _delta(s) ** 2, "with delta = 2 L sin(theta/2)")
    eq("V-2", f"{where2}, potential energy, delta substituted",
       r"V &= \frac{1}{2}k \left( 2L \sin \frac{\theta}{2} \right)^2", "potential_energy",
       lambda s: sp.Rational(1, 2) * s["k"] * (2 * s["L"] * sin(s["theta"] / 2)) ** 2)
    eq("V-3", f"{where2}, potential energy, simplified",
       r"&= 2kL^2 \sin^2 \frac{\theta}{2}\end{aligned}", "potential_energy", pe)
    eq("Lagrangian", f"{where2}, the Lagrangian",
       r"&= \frac{1}{2}m \left( L^2\dot{\theta}^2 + \dot{x}^2 + 2L\dot{\theta}\dot{x} \cos \theta \right) + \frac{1}{2}M\dot{x}^2 - 2kL^2 \sin^2 \frac{\theta}{2} \end{aligned}",
       "lagrangian", lambda s: ke2(s) - pe(s), "L here is the Lagrangian, not the rod length")

    # ---------------------------------------------------------------- problem 2: theta equation
    P = _pieces_cached

    def dl_dth_printed_1(s):
        th = s["theta"]
        return sp.Rational(1, 2) * s["m"] * (-2 * s["L"] * s["x_dot"] * sin(th)) \
            - 4 * s["k"] * s["L"] ** 2 * sin(th / 2) * cos(th / 2) * sp.Rational(1, 2)

    def dl_dth_correct_1(s):
        th = s["theta"]
        return sp.Rational(1, 2) * s["m"] * (-2 * s["L"] * s["x_dot"] * s["theta_dot"] * sin(th)) \
            - 4 * s["k"] * s["L"] ** 2 * sin(th / 2) * cos(th / 2) * sp.Rational(1, 2)

    def dl_dth_printed_2(s):
        th = s["theta"]
        return -s["m"] * s["L"] * s["x_dot"] * sin(th) - 2 * s["k"] * s["L"] ** 2 * sin(th / 2) * cos(th / 2)

    def dl_dth_correct_2(s):
        th = s["theta"]
        return -s["m"] * s["L"] * s["x_dot"] * s["theta_dot"] * sin(th) \
            - 2 * s["k"] * s["L"] ** 2 * sin(th / 2) * cos(th / 2)

    def ddt_dl_dthd(s):
        th = s["theta"]
        return s["m"] * (s["L"] ** 2 * s["theta_ddot"] + s["L"] * s["x_ddot"] * cos(th)
                         - s["L"] * s["x_dot"] * sin(th) * s["theta_dot"])

    claim("dL-dthetadot", f"{where2}, dL/dtheta'",
          r"\frac{\partial L}{\partial \dot{\theta}} = m \left( L^2\dot{\theta} + L\dot{x} \cos \theta \right)",
          _identity_claim(lambda s: s["m"] * (s["L"] ** 2 * s["theta_dot"] + s["L"] * s["x_dot"] * cos(s["theta"])),
                          lambda: P()["dL/dtheta_dot"], "dL/dtheta'"))
    missing = ("The kinetic energy's term m L theta' x' cos(theta) gives -m L x' theta' sin(theta) "
               "when differentiated with respect to theta: the factor theta' was dropped. The "
               "slip is carried into the next two lines of the theta equation and then "
               "disappears: the fourth line cancels -m L x' theta' sin(theta) against "
               "+m L x' sin(theta), which cancel only with the theta' restored, so the final "
               "theta equation is right.")
    claim("dL-dtheta-1", f"{where2}, dL/dtheta, first line",
          r"\frac{\partial L}{\partial \theta} &= \frac{1}{2}m \left( -2L\dot{x} \sin \theta \right) - 4kL^2 \left( \sin \frac{\theta}{2} \right) \left( \cos \frac{\theta}{2} \right) \frac{1}{2}",
          _erratum_claim(dl_dth_printed_1, dl_dth_correct_1, lambda: P()["dL/dtheta"], "dL/dtheta"),
          status="erratum",
          correct_text=r"\frac{\partial L}{\partial \theta} = \frac{1}{2}m \left( -2L\dot{x}\dot{\theta} \sin \theta \right) - 4kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} \frac{1}{2}",
          evidence=missing)
    claim("dL-dtheta-2", f"{where2}, dL/dtheta, second line",
          r"&= -mL\dot{x} \sin \theta - 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} \end{aligned}",
          _erratum_claim(dl_dth_printed_2, dl_dth_correct_2, lambda: P()["dL/dtheta"], "dL/dtheta"),
          status="erratum",
          correct_text=r"= -mL\dot{x}\dot{\theta} \sin \theta - 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2}",
          evidence="the same dropped theta' as the first line")
    claim("ddt-dL-dthetadot", f"{where2}, d/dt dL/dtheta'",
          r"\frac{d}{dt} \frac{\partial L}{\partial \dot{\theta}} = m \left( L^2\ddot{\theta} + L\ddot{x} \cos \theta - L\dot{x} (\sin \theta) \dot{\theta} \right)",
          _identity_claim(ddt_dl_dthd, lambda: P()["d/dt dL/dtheta_dot"], "d/dt dL/dtheta'"),
          evidence="checked with x'' and theta'' as independent symbols")
    claim("Q-theta", f"{where2}, generalized force on theta", r"Q_{\theta} = 0",
          _identity_claim(lambda s: sp.Integer(0), lambda: P()["Q_theta"],
                          "Q_theta = F n_y . dv_H/dtheta'"),
          evidence="F acts on M, whose velocity does not depend on theta'")

    def theta_eq(line):
        def build(s):
            th, m, L, k = s["theta"], s["m"], s["L"], s["k"]
            xd, thd, xdd_, thdd_ = s["x_dot"], s["theta_dot"], s["x_ddot"], s["theta_ddot"]
            sc = sin(th / 2) * cos(th / 2)
            if line == 2:
                return ddt_dl_dthd(s) - dl_dth_printed_2(s)
            if line == 3:
                return m * L ** 2 * thdd_ + m * L * xdd_ * cos(th) - m * L * xd * thd * sin(th) \
                    + m * L * xd * sin(th) + 2 * k * L ** 2 * sc
            return m * L ** 2 * thdd_ + m * L * xdd_ * cos(th) + 2 * k * L ** 2 * sc
        return build

    def theta_eq_correct(s):
        return ddt_dl_dthd(s) - dl_dth_correct_2(s)

    target = lambda: P()["eq_theta"]  # noqa: E731
    claim("theta-eq-2", f"{where2}, theta equation, second line",
          r"m \left( L^2\ddot{\theta} + L\ddot{x} \cos \theta - L\dot{x} (\sin \theta) \dot{\theta} \right) - \left( -mL\dot{x} \sin \theta - 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} \right) &= 0",
          _erratum_claim(theta_eq(2), theta_eq_correct, target, "theta equation (left side)"),
          status="erratum",
          correct_text=r"m \left( L^2\ddot{\theta} + L\ddot{x} \cos \theta - L\dot{x}\dot{\theta} \sin \theta \right) - \left( -mL\dot{x}\dot{\theta} \sin \theta - 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} \right) = 0",
          evidence="carries the dropped theta' of dL/dtheta (compared with LagrangesMethod's "
                   "theta equation, x'' and theta'' independent)")
    claim("theta-eq-3", f"{where2}, theta equation, third line",
          r"mL^2\ddot{\theta} + mL\ddot{x} \cos \theta - mL\dot{x} \dot{\theta} \sin \theta + mL\dot{x} \sin \theta + 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} &= 0",
          _erratum_claim(theta_eq(3), theta_eq_correct, target, "theta equation (left side)"),
          status="erratum",
          correct_text=r"mL^2\ddot{\theta} + mL\ddot{x} \cos \theta - mL\dot{x} \dot{\theta} \sin \theta + mL\dot{x}\dot{\theta} \sin \theta + 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} = 0",
          evidence="the same dropped theta'")
    claim("theta-eq-4", f"{where2}, theta equation, fourth line",
          r"mL^2\ddot{\theta} + mL\ddot{x} \cos \theta + 2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} &= 0 \end{aligned}",
          _identity_claim(theta_eq(4), target, "theta equation (left side)"),
          evidence="right, although it does not follow from the third line as printed")
    eq("theta-solved-1", f"{where2}, theta'' solved, first line",
       r"\ddot{\theta} &= \frac{-mL\ddot{x} \cos \theta}{mL^2} - \frac{2kL^2 \sin \frac{\theta}{2} \cos \frac{\theta}{2}}{mL^2}",
       "theta_ddot", lambda s: -s["m"] * s["L"] * xdd() * cos(s["theta"]) / (s["m"] * s["L"] ** 2)
       - 2 * s["k"] * s["L"] ** 2 * sin(s["theta"] / 2) * cos(s["theta"] / 2) / (s["m"] * s["L"] ** 2),
       "with x'' replaced by its derived value")
    eq("theta-solved-2", f"{where2}, theta'' solved, second line",
       r"&= - \left( \frac{\ddot{x}}{L} \cos \theta + \frac{k}{m} 2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} \right) \end{aligned}",
       "theta_ddot", lambda s: -(xdd() / s["L"] * cos(s["theta"])
                                 + s["k"] / s["m"] * 2 * sin(s["theta"] / 2) * cos(s["theta"] / 2)),
       "with x'' replaced by its derived value")
    claim("double-angle", f"{where2}, the double-angle identity",
          r"2 \sin \frac{\theta}{2} \cos \frac{\theta}{2} = \sin \theta^3",
          _identity_claim(lambda s: 2 * sin(s["theta"] / 2) * cos(s["theta"] / 2),
                          lambda: sp.sin(sp.Symbol("theta")), "2 sin(theta/2) cos(theta/2) = sin(theta)"),
          evidence="the ^3 is the mark of footnote 3 run into the formula by the page's conversion, "
                   "not a cube")
    eq("P2-eq1", f"{where2}, eq. (1)",
       r"\ddot{\theta} = -\frac{\ddot{x}}{L} \cos \theta - \frac{k}{m} \sin \theta \quad (1)",
       "theta_ddot", lambda s: -xdd() / s["L"] * cos(s["theta"]) - s["k"] / s["m"] * sin(s["theta"]),
       "with x'' replaced by its derived value")

    def same_as_B1():
        text = _section()
        b1 = r"{M + m \sin^2 \theta} \quad (1)" in text  # part (B)'s eq. (1) is x''
        b2 = r"\frac{\ddot{x}}{L} \cos \theta \quad (2)" in text  # its eq. (2) is theta''
        return b1 and b2, "in part (B) of problem 1, eq. (1) is the x'' equation and eq. (2) the theta'' one"
    claim("same-as", f"{where2}, after eq. (1)", "Which is the same as was found in Eq. (1) in part(B)",
          same_as_B1, status="erratum", notation="code",
          correct_text="Which is the same as was found in Eq. (2) in part (B)",
          evidence="a wrong cross-reference; the equations do agree (entries final_p1-B2 and P2-eq1)")

    # ---------------------------------------------------------------- problem 2: x equation
    claim("dL-dxdot", f"{where2}, dL/dx'",
          r"\frac{\partial L}{\partial \dot{x}} = m \left( \dot{x} + L\dot{\theta} \cos \theta \right) + M\dot{x}",
          _identity_claim(lambda s: s["m"] * (s["x_dot"] + s["L"] * s["theta_dot"] * cos(s["theta"]))
                          + s["M"] * s["x_dot"], lambda: P()["dL/dx_dot"], "dL/dx'"))
    claim("dL-dx", f"{where2}, dL/dx", r"\frac{\partial L}{\partial x} = 0",
          _identity_claim(lambda s: sp.Integer(0), lambda: P()["dL/dx"], "dL/dx"))
    claim("Q-x", f"{where2}, generalized force on x", r"Q_x &= \frac{\Delta W}{\Delta x} = F",
          _identity_claim(lambda s: s["F"], lambda: P()["Q_x"], "Q_x = F n_y . dv_H/dx'"))
    claim("ddt-dL-dxdot", f"{where2}, d/dt dL/dx'",
          r"\frac{d}{dt} \frac{\partial L}{\partial \dot{x}} = m \left( \ddot{x} + L\ddot{\theta} \cos \theta - L\dot{\theta}^2 \sin \theta \right) + M\ddot{x}",
          _identity_claim(lambda s: s["m"] * (s["x_ddot"] + s["L"] * s["theta_ddot"] * cos(s["theta"])
                                              - s["L"] * s["theta_dot"] ** 2 * sin(s["theta"]))
                          + s["M"] * s["x_ddot"], lambda: P()["d/dt dL/dx_dot"], "d/dt dL/dx'"),
          evidence="checked with x'' and theta'' as independent symbols")
    claim("x-eq", f"{where2}, x equation",
          r"m \left( \ddot{x} + L\ddot{\theta} \cos \theta - L\dot{\theta}^2 \sin \theta \right) + M\ddot{x} &= F \end{aligned}",
          _identity_claim(lambda s: s["m"] * (s["x_ddot"] + s["L"] * s["theta_ddot"] * cos(s["theta"])
                                              - s["L"] * s["theta_dot"] ** 2 * sin(s["theta"]))
                          + s["M"] * s["x_ddot"] - s["F"], lambda: P()["eq_x"], "x equation (left side - F)"),
          evidence="compared with LagrangesMethod's x equation, x'' and theta'' independent")

    def xsolved(s, mode):
        th, m, L, M, F = s["theta"], s["m"], s["L"], s["M"], s["F"]
        thd, xd = s["theta_dot"], s["x_ddot"]
        base = F + m * L * thd ** 2 * sin(th)
        if mode == "a":
            return sp.Eq(xd * (m + M), base - m * L * thdd() * cos(th))
        if mode == "b":
            return (base - m * L * thdd() * cos(th)) / (m + M)
        if mode == "c":  # theta'' of eq. (1) substituted
            return sp.Eq(xd, (base - m * L * (-xd / L * cos(th) - s["k"] / m * sin(th)) * cos(th)) / (m + M))
        kterm = L * s["k"] * sin(th) * cos(th)
        if mode == "d":
            return sp.Eq(xd, (base + m * xd * cos(th) ** 2 + kterm) / (m + M))
        if mode == "e":
            return sp.Eq(xd * (m + M) - m * xd * cos(th) ** 2, base + kterm)
        if mode == "f":
            return sp.Eq(xd * (m + M - m * cos(th) ** 2), base + kterm)
        if mode == "g":
            return (base + kterm) / (m + M - m * cos(th) ** 2)
        return (base + kterm) / (M + m * sin(th) ** 2)

    eq("x-solved-1", f"{where2}, x'' solved, first line",
       r"\ddot{x} (m + M) &= F + mL\dot{\theta}^2 \sin \theta - mL\ddot{\theta} \cos \theta",
       "x_ddot", lambda s: xsolved(s, "a"), sub_x)
    eq("P2-eq2", f"{where2}, eq. (2)",
       r"\ddot{x} &= \frac{F + mL\dot{\theta}^2 \sin \theta - mL\ddot{\theta} \cos \theta}{m + M} \end{aligned} \quad (2)",
       "x_ddot", lambda s: xsolved(s, "b"), "with theta'' replaced by its derived value")
    eq("x-substituted", f"{where2}, eq. (1) substituted into eq. (2)",
       r"\ddot{x} = \frac{F + mL\dot{\theta}^2 \sin \theta - mL \overbrace{\left( -\frac{\ddot{x}}{L} \cos \theta - \frac{k}{m} \sin \theta \right)}^{\ddot{\theta}} \cos \theta}{m + M}",
       "x_ddot", lambda s: xsolved(s, "c"), "solved for x'' (it appears on both sides)")
    eq("x-simplify-1", f"{where2}, simplifying, line 1",
       r"\ddot{x} &= \frac{F + mL\dot{\theta}^2 \sin \theta + m\ddot{x} \cos^2 \theta + Lk \sin \theta \cos \theta}{m + M} \\",
       "x_ddot", lambda s: xsolved(s, "d"))
    eq("x-simplify-2", f"{where2}, simplifying, line 2",
       r"\ddot{x} (m + M) - m\ddot{x} \cos^2 \theta &= F + mL\dot{\theta}^2 \sin \theta + Lk \sin \theta \cos \theta \\",
       "x_ddot", lambda s: xsolved(s, "e"))
    eq("x-simplify-3", f"{where2}, simplifying, line 3",
       r"\ddot{x} (m + M - m \cos^2 \theta) &= F + mL\dot{\theta}^2 \sin \theta + Lk \sin \theta \cos \theta \\",
       "x_ddot", lambda s: xsolved(s, "f"))
    eq("x-simplify-4", f"{where2}, simplifying, line 4",
       r"\ddot{x} &= \frac{F + mL\dot{\theta}^2 \sin \theta + Lk \sin \theta \cos \theta}{m + M - m \cos^2 \theta} \end{aligned}",
       "x_ddot", lambda s: xsolved(s, "g"))
    claim("denominator", f"{where2}, the denominator",
          r"m + M - m \cos^2 \theta = m (1 - \cos^2 \theta) + M = m (\sin^2 \theta) + M",
          _identity_claim(lambda s: s["m"] + s["M"] - s["m"] * cos(s["theta"]) ** 2,
                          lambda: _s()["m"] * sp.sin(sp.Symbol("theta")) ** 2 + _s()["M"],
                          "m + M - m cos^2 = m sin^2 + M"))
    eq("P2-eq3", f"{where2}, eq. (3)",
       r"\ddot{x} = \frac{F + mL\dot{\theta}^2 \sin \theta + Lk \sin \theta \cos \theta}{M + m \sin^2 \theta} \quad (3)",
       "x_ddot", lambda s: xsolved(s, "h"))
    return E


_PIECES = {}


def _pieces_cached():
    if not _PIECES:
        _PIECES.update(_pieces())
    return _PIECES


ENTRIES = _entries()
