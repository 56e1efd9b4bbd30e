"""Derivations on ``sympy.physics.mechanics``.

Newton-Euler equations are written on mechanics frames and points: the course's transfer formulas
(V_P = V_O + omega x r + V_rel and its acceleration twin) are ``Point.v2pt_theory``,
``a2pt_theory`` and ``a1pt_theory``, used as they are. Lagrange's equations come from
``LagrangesMethod`` with generalized forces. Both produce an :class:`EquationsOfMotion`; the
function :func:`agreement` proves that two of them describe the same motion, and
:func:`first_order` puts one into the form an ODE solver takes.

Numerics never see dynamicsymbols: :func:`to_plain` turns q(t), q'(t), q''(t) into plain
symbols ``q``, ``q_dot``, ``q_ddot``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

t = me.dynamicsymbols._t


# --- plain symbols for the numerics ------------------------------------------------------------

def coordinate_name(q) -> str:
    """The name of a dynamicsymbol: ``theta`` for theta(t)."""
    return q.func.__name__


def plain_symbols(q):
    """Plain symbols (q, q_dot, q_ddot) for each coordinate, in order."""
    names = [coordinate_name(x) for x in q]
    return (
        tuple(sp.Symbol(n) for n in names),
        tuple(sp.Symbol(f"{n}_dot") for n in names),
        tuple(sp.Symbol(f"{n}_ddot") for n in names),
    )


def to_plain(expr, q):
    """Replace q''(t), q'(t), q(t) by plain symbols (highest derivative first)."""
    qs, qds, qdds = plain_symbols(q)
    mapping = {}
    for x, s, sd, sdd in zip(q, qs, qds, qdds):
        mapping[x.diff(t, 2)] = sdd
        mapping[x.diff(t)] = sd
        mapping[x] = s
    return me.msubs(expr, mapping)


# --- Newton-Euler -----------------------------------------------------------------------------

def newton(point, mass, force, frame, directions):
    """F = m a for a particle, resolved along ``directions``: expressions equal to zero.

    ``point.acc(frame)`` must already be known, normally from ``a1pt_theory``/``a2pt_theory``.
    """
    residual = force - mass * point.acc(frame)
    return [sp.expand(residual.dot(e)) for e in directions]


def euler(body, moment, frame, directions, about=None):
    """M = dH/dt for a rigid body about its mass center (or a fixed point ``about``)."""
    point = about if about is not None else body.masscenter
    h_dot = body.angular_momentum(point, frame).dt(frame)
    residual = moment - h_dot
    return [sp.expand(residual.dot(e)) for e in directions]


# --- equations of motion ------------------------------------------------------------------------

@dataclass(frozen=True)
class EquationsOfMotion:
    """Equations ``expr = 0`` in q(t), its derivatives, and unknown (reaction) forces.

    ``method`` says how they were obtained ("Newton-Euler", "Lagrange"). The unknowns solved for
    are the accelerations q'' and the ``reactions``; there must be as many equations as unknowns.
    """

    method: str
    q: tuple
    equations: tuple
    reactions: tuple = ()

    def __post_init__(self):
        n_unknown = len(self.q) + len(self.reactions)
        if len(self.equations) != n_unknown:
            raise ValueError(
                f"{self.method}: {len(self.equations)} equations for {n_unknown} unknowns "
                f"(accelerations of {[coordinate_name(x) for x in self.q]} and reactions "
                f"{list(self.reactions)}); they must match"
            )

    @property
    def qdd(self):
        return tuple(x.diff(t, 2) for x in self.q)

    @cached_property
    def solution(self) -> dict:
        """Accelerations and reactions solved from the (linear in them) equations, simplified.

        Keys are the plain symbols ``q_ddot`` and the reaction symbols; values are in plain
        state symbols and parameters.
        """
        _, _, qdds = plain_symbols(self.q)
        eqs = [to_plain(e, self.q) for e in self.equations]
        unknowns = list(qdds) + list(self.reactions)
        a_mat, b_vec = sp.linear_eq_to_matrix(eqs, unknowns)
        if a_mat.det() == 0:
            raise ValueError(f"{self.method}: the equations do not determine {unknowns}")
        x = a_mat.LUsolve(b_vec)
        return {u: sp.simplify(v) for u, v in zip(unknowns, x)}

    @property
    def accelerations(self) -> sp.Matrix:
        _, _, qdds = plain_symbols(self.q)
        return sp.Matrix([self.solution[s] for s in qdds])

    @property
    def reaction_forces(self) -> dict:
        return {r: self.solution[r] for r in self.reactions}

    def plain_equations(self):
        return [to_plain(e, self.q) for e in self.equations]


def lagrange(lagrangian, q, *, forcelist=None, frame=None, nonholonomic=(), multipliers=None):
    """Lagrange's equations from ``LagrangesMethod``; generalized forces enter via ``forcelist``
    (a list of (point or frame, vector) pairs) resolved in the inertial ``frame``.

    ``nonholonomic`` constraints (expressions in q, q' equal to zero, e.g. no side slip) add one
    Lagrange multiplier each; the multipliers are solved with the accelerations as unknowns, from
    Lagrange's equations plus the constraints differentiated once in time. ``multipliers`` names
    them (default: sympy's lam1, lam2, ...)."""
    lm = me.LagrangesMethod(lagrangian, list(q), forcelist=forcelist, frame=frame,
                            nonhol_coneqs=list(nonholonomic) or None)
    eqs = list(lm.form_lagranges_equations())
    lams = list(lm.lam_vec) if nonholonomic else []
    # multipliers become plain symbols (sympy makes them functions of t): they are unknowns
    names = multipliers or [sp.Symbol(lam.func.__name__) for lam in lams]
    if len(names) != len(lams):
        raise ValueError(f"{len(lams)} constraints but {len(names)} multiplier names")
    rename = dict(zip(lams, names))
    eqs = [e.xreplace(rename) for e in eqs]
    lams = list(names)
    eqs += [sp.expand(sp.diff(c, t)) for c in nonholonomic]
    return EquationsOfMotion("Lagrange", tuple(q), tuple(sp.expand(e) for e in eqs),
                             reactions=tuple(lams))


# --- two derivations, one motion ---------------------------------------------------------------

@dataclass(frozen=True)
class Agreement:
    """The proof that two derivations describe the same motion.

    ``differences`` are the simplified differences of the solved accelerations (all zero when
    ``symbolic``); ``max_abs_difference`` is the largest difference at ``samples`` random states
    and parameter values.
    """

    names: tuple
    differences: tuple
    samples: int
    max_abs_difference: float

    @property
    def symbolic(self) -> bool:
        return all(d == 0 for d in self.differences)

    @property
    def holds(self) -> bool:
        return self.symbolic and self.max_abs_difference < 1e-9


def random_values(symbols, *, samples, seed=0, ranges=None):
    """Random values for symbols: uniform in ``ranges[name]`` or, by default, in [0.3, 2.0]
    (positive, so lengths and masses are physical and 1/r is finite)."""
    rng = np.random.default_rng(seed)
    ranges = ranges or {}
    out = []
    for _ in range(samples):
        out.append({s: float(rng.uniform(*ranges.get(str(s), (0.3, 2.0)))) for s in symbols})
    return out


def agreement(a: EquationsOfMotion, b: EquationsOfMotion, *, samples=40, seed=0, ranges=None):
    """Compare the solved accelerations of two derivations, symbolically and numerically."""
    if tuple(a.q) != tuple(b.q):
        raise ValueError("the two derivations must use the same coordinates in the same order")
    diffs = [sp.simplify(x - y) for x, y in zip(a.accelerations, b.accelerations)]
    return Agreement(
        names=tuple(coordinate_name(x) for x in a.q),
        differences=tuple(diffs),
        samples=samples,
        max_abs_difference=max_numeric_difference(
            list(a.accelerations), list(b.accelerations), samples=samples, seed=seed, ranges=ranges
        ),
    )


def max_numeric_difference(exprs_a, exprs_b, *, samples=40, seed=0, ranges=None) -> float:
    """Largest |a - b| over random values of every free symbol of the expressions."""
    free = sorted(
        set().union(*(sp.sympify(e).free_symbols for e in [*exprs_a, *exprs_b])), key=str
    )
    worst = 0.0
    fa = sp.lambdify(free, list(exprs_a), modules="math")
    fb = sp.lambdify(free, list(exprs_b), modules="math")
    for values in random_values(free, samples=samples, seed=seed, ranges=ranges):
        args = [values[s] for s in free]
        va, vb = np.asarray(fa(*args), float), np.asarray(fb(*args), float)
        worst = max(worst, float(np.max(np.abs(va - vb))))
    return worst


# --- first-order form --------------------------------------------------------------------------

@dataclass(frozen=True)
class FirstOrder:
    """x' = f(x) with x = (q..., q_dot...), in plain symbols."""

    states: tuple
    rhs: sp.Matrix

    @property
    def names(self):
        return tuple(str(s) for s in self.states)

    @property
    def rates(self):
        """Symbols for the left-hand side x': q_dot for q, q_ddot for q_dot."""
        return tuple(sp.Symbol(n[: -len("_dot")] + "_ddot" if n.endswith("_dot") else n + "_dot")
                     for n in self.names)


def first_order(eom: EquationsOfMotion) -> FirstOrder:
    qs, qds, _ = plain_symbols(eom.q)
    return FirstOrder(states=qs + qds, rhs=sp.Matrix([*qds, *eom.accelerations]))


def for_display(expr):
    """``expr`` with q_dot, q_ddot shown as dotted symbols (for the book's math, not numerics)."""
    expr = sp.sympify(expr)
    swap = {}
    for s in expr.free_symbols:
        name = str(s)
        for suffix, accent in (("_ddot", "ddot"), ("_dot", "dot")):
            if name.endswith(suffix):
                base = sp.latex(sp.Symbol(name[: -len(suffix)]))
                swap[s] = sp.Symbol(rf"\{accent}{{{base}}}")
                break
    return expr.xreplace(swap)
