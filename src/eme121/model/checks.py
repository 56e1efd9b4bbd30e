"""A model's declarations as the numerics need them: each state limit, condition and input
switch as a :class:`~eme121.numerics.form.Check` (its margin, an expression positive while the
declaration holds), each breakpoint as an expression in the parameters, and the SI unit of every
state, output and the energy (from the declared units, :mod:`eme121.symbolic.units`).

The order of the checks is fixed here, once: each state limit's low then high bound (falling
through zero), each condition (falling), each input switch (rising).
"""
from __future__ import annotations

from ..lazymodule import sympy as sp
from ..numerics.form import Check
from ..symbolic.mechanics import time_symbol


def checks(model, states, params, outputs) -> tuple[Check, ...]:
    """The :class:`Check` of every declaration of ``model``, in the fixed order."""
    out = []
    index = {str(s): s for s in states}
    for lim in model.limits:
        y = index[lim.state]
        out.append(Check("limit", lim.state, y - (lim.low + lim.guard), -1.0, "low"))
        out.append(Check("limit", lim.state, (lim.high - lim.guard) - y, -1.0, "high"))
    names = namespace(states, params, outputs)
    for c in model.conditions:
        out.append(Check("condition", c.name, margin(c.holds, names, f"{model.id} condition {c.name!r}"), -1.0))
    for w in model.switches:
        out.append(Check("switch", w.name, margin(w.when, names, f"{model.id} switch {w.name!r}"), 1.0))
    # an infinite bound never fires; keep its margin finite for the compiled code
    return tuple(Check(c.kind, c.name, sp.Integer(1), c.direction, c.side)
                 if sp.sympify(c.margin).has(sp.oo, -sp.oo) else c for c in out)


def namespace(states, params, outputs) -> dict:
    """Names a declaration may use: states, parameters, ``t`` and the outputs."""
    names = {str(s): s for s in (time_symbol(), *states, *params)}
    names.update(outputs)
    return names


def margin(inequality: str, namespace: dict, what: str):
    """The margin of an inequality ``a >= b`` (or ``a <= b``, ``>``, ``<``): ``a - b`` (or
    ``b - a``), positive where it holds. Names are taken from ``namespace`` (outputs are
    replaced by their expressions)."""
    rel = sp.sympify(inequality, locals=namespace)
    if not isinstance(rel, sp.core.relational.Relational) or isinstance(rel, (sp.Eq, sp.Ne)):
        raise ValueError(f"{what}: {inequality!r} must be an inequality (>=, >, <=, <)")
    if isinstance(rel, (sp.GreaterThan, sp.StrictGreaterThan)):
        out = rel.lhs - rel.rhs
    else:
        out = rel.rhs - rel.lhs
    allowed = set(namespace.values()) | {s for v in namespace.values() for s in sp.sympify(v).free_symbols}
    free = sp.sympify(out).free_symbols - allowed
    if free:
        raise ValueError(f"{what} has symbols that are neither states nor parameters: {free}")
    return out


def rules(model, params) -> tuple:
    """Each :class:`~eme121.model.declarations.ParamRule` as the form keeps it: (holds, why,
    strict, margin in the parameters), the margin positive (non-negative, unless ``strict``)
    where the rule holds."""
    names = {str(s): s for s in params}
    out = []
    for rule in model.param_rules:
        rel = sp.sympify(rule.holds, locals=names)
        strict = isinstance(rel, (sp.StrictGreaterThan, sp.StrictLessThan))
        out.append((rule.holds, rule.why, strict, margin(rule.holds, names, f"{model.id} rule {rule.holds!r}")))
    return tuple(out)


def breakpoints(model, params) -> tuple:
    """Each declared breakpoint (a time, text in the parameters) as an expression."""
    names = {str(s): s for s in params}
    out = []
    for text in model.breakpoints:
        expr = sp.sympify(text, locals=names)
        free = expr.free_symbols - set(params)
        if free:
            raise ValueError(f"{model.id} breakpoint {text!r} has symbols that are not parameters: {free}")
        out.append(expr)
    return tuple(out)


def units(model, states, params, outputs, energy) -> dict:
    """Each state's, output's and the energy's SI unit, worked out from the declared units of
    the parameters and initial conditions (:func:`eme121.symbolic.units.unit_of_expression`)."""
    from ..symbolic.units import unit_of_expression

    known = {time_symbol(): "s"}
    known.update({s: model.param_info[str(s)].unit for s in params})
    for s in states:
        info = model.initial_info.get(f"{s}0")
        known[s] = info.unit if info is not None else ""
    out = {str(s): known[s] for s in states}
    named = {**outputs, **({"energy": energy} if energy is not None else {})}
    for name, expr in named.items():
        energy_like = name == "energy" or "energy" in name or name in ("lagrangian", "V")
        out[name] = unit_of_expression(expr, known, energy_like=energy_like)
    return out
