"""The document's printed equations and claims, transcribed as data and checked.

Every entry quotes the document verbatim (``printed``, a substring of the course page, which a
test verifies) and says where it stands. Three kinds:

- ``equation``: ``build(symbols)`` transcribes the printed expression (or ``sp.Eq``) in sympy;
  it is compared with the derived ``quantity`` (a state's rate, an acceleration ``q_ddot``, an
  output or a reaction). ``status`` is "agrees" or "erratum"; an erratum's ``correct(symbols)``
  must agree with the derivation while the printed one must not (both tested).
- ``listing``: a line of the student's MATLAB/Mathematica code; ``verify()`` checks the claim.
- ``claim``: a statement in the prose; ``verify()`` recomputes what decides it.

The entries of each model live in ``eme121/errata/<model id>.py`` (a list ``ENTRIES``), listed
in ``_MODULES`` below. The errata page of the book is :func:`report`.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import import_module, resources
from typing import Callable

import sympy as sp

from .. import models
from ..mechanics import max_numeric_difference


@dataclass(frozen=True)
class Entry:
    id: str
    model: str
    where: str
    printed: str  # verbatim from the document
    kind: str = "equation"  # "equation" | "listing" | "claim"
    status: str = "agrees"  # "agrees" | "erratum"
    quantity: str = ""  # for equations: what the printed expression gives
    build: Callable | None = None
    correct: Callable | None = None
    correct_text: str = ""
    evidence: str = ""
    verify: Callable | None = None  # listing/claim: () -> (bool, details)
    ranges: dict = field(default_factory=dict)
    notation: str = ""  # "latex" or "code"; default: latex for equations, code otherwise


@dataclass(frozen=True)
class Check:
    entry: Entry
    printed_matches: bool  # the printed expression equals the derivation
    correction_matches: bool | None  # the correction equals it (errata only)
    symbolic_difference: object  # simplified printed - derived
    numeric_difference: float
    details: str = ""

    @property
    def confirmed(self) -> bool:
        """The entry's claim holds: an "agrees" entry agrees; an erratum's printed form differs
        and its correction agrees."""
        if self.entry.status == "agrees":
            return self.printed_matches
        return (not self.printed_matches) and bool(self.correction_matches)


# --- the document ------------------------------------------------------------------------------

@lru_cache(maxsize=1)
def document_text() -> str:
    """The course page this book is built from (shipped in the package)."""
    return resources.files("eme121.data").joinpath("course_page.txt").read_text(encoding="utf-8")


def symbols(model_id: str) -> dict:
    """Plain symbols a transcription may use: states, their accelerations, the document's
    parameters, and the document's state names x1, x2, ... where it uses them."""
    d = models.get(model_id).derivation
    out = {str(s): s for s in d.first_order.states}
    for name in list(out):
        if not name.endswith("_dot"):
            out[f"{name}_ddot"] = sp.Symbol(f"{name}_ddot")
    out.update(d.symbols)
    for i, name in enumerate(d.extra.get("document_states", ()), start=1):
        out[f"x{i}"] = out[name]
    out.update({str(r): r for r in d.newton.reactions})
    return out


def derived(model_id: str, quantity: str):
    """The derivation's value of ``quantity``: a state's rate (quantity = the state's name, or
    ``<state>_dot`` where that is not itself a state), an acceleration ``q_ddot``, an output, or
    a reaction force."""
    d = models.get(model_id).derivation
    names = d.first_order.names
    if quantity in names:
        return d.first_order.rhs[names.index(quantity)]
    if quantity.endswith("_ddot"):
        return d.first_order.rhs[names.index(quantity[: -len("_ddot")] + "_dot")]
    if quantity.endswith("_dot") and quantity[: -len("_dot")] in names:  # q_dot, q not a speed
        return d.first_order.rhs[names.index(quantity[: -len("_dot")])]
    if quantity in d.outputs:
        return d.outputs[quantity]
    for r, expr in d.newton.reaction_forces.items():
        if str(r) == quantity:
            return expr
    raise KeyError(f"{model_id} has no derived quantity {quantity!r}")


def check(entry: Entry) -> Check:
    if entry.kind != "equation":
        # verify() says whether the entry's claim holds: for an erratum, that the printed
        # text is wrong (and the correction right); otherwise, that the printed text is right
        ok, details = entry.verify()
        erratum = entry.status == "erratum"
        return Check(entry, printed_matches=(not ok) if erratum else ok,
                     correction_matches=ok if erratum else None,
                     symbolic_difference=None, numeric_difference=float("nan"), details=details)
    syms = symbols(entry.model)
    target = derived(entry.model, entry.quantity)
    printed = _solve(entry.build(syms), entry.quantity)
    ranges = entry.ranges or _RANGES
    # numbers first (cheap): they decide "differs"; symbolic work then proves "equal" or shows
    # the difference in a readable form, without a full simplify of large expressions
    num = max_numeric_difference([printed], [target], ranges=ranges)
    diff = symbolic_difference(printed, target, differs=num > 1e-9)
    corr = None
    if entry.correct is not None:
        c = _solve(entry.correct(syms), entry.quantity)
        corr = (max_numeric_difference([c], [target], ranges=ranges) < 1e-9
                and symbolic_difference(c, target, differs=False) == 0)
    return Check(entry, printed_matches=(diff == 0 and num < 1e-9), correction_matches=corr,
                 symbolic_difference=diff, numeric_difference=num)


def symbolic_difference(a, b, *, differs: bool):
    """``a - b`` reduced: to 0 when it is zero (tried with cheap normal forms before a full
    simplify), else to a short readable form. ``differs`` (from the numbers) skips the proof."""
    d = sp.sympify(a) - sp.sympify(b)
    if differs:
        d = sp.cancel(sp.together(d))
        return sp.simplify(d) if sp.count_ops(d) < 60 else d
    attempts = (sp.cancel, sp.simplify)
    for attempt in attempts:
        reduced = attempt(d)
        if reduced == 0:
            return sp.Integer(0)
    return reduced


def _solve(expr, quantity):
    """A transcribed ``Eq`` solved for the symbol named ``quantity``: directly when the equation
    is linear in it (equations of motion are linear in accelerations and reactions), else by
    ``sp.solve``."""
    if not isinstance(expr, sp.Equality):
        return expr
    x = sp.Symbol(quantity)
    residual = expr.lhs - expr.rhs
    slope = sp.diff(residual, x)
    if x not in slope.free_symbols:
        return -residual.subs(x, 0) / slope
    sol = sp.solve(expr, x)
    if len(sol) != 1:
        raise ValueError(f"cannot solve the transcription for {quantity}: {sol}")
    return sol[0]


_RANGES = {"theta": (-math.pi, math.pi), "r_dot": (-3, 3), "theta_dot": (-3, 3)}


# --- the entries -------------------------------------------------------------------------------

# one module of entries per model, in book order; each defines ENTRIES (a list of Entry)
_MODULES = ("vector_rate", "midterm_p1", "midterm_p2", "final_p1", "final_p3", "final_p4", "lab1")


def entries(model_id: str | None = None) -> list[Entry]:
    out = []
    for name in _MODULES:
        out.extend(import_module(f"{__name__}.{name}").ENTRIES)
    return [e for e in out if model_id is None or e.model == model_id]


def errata(model_id: str | None = None) -> list[Entry]:
    return [e for e in entries(model_id) if e.status == "erratum"]


def report(model_id: str | None = None, checks: list[Check] | None = None) -> str:
    """The errata page (MyST Markdown): each erratum with where, printed, right and evidence,
    then every printed equation that was checked and found right. ``checks`` may be given
    when already computed (some claims re-run a simulation)."""
    lines = []
    checks = [check(e) for e in entries(model_id)] if checks is None else checks
    bad = [c for c in checks if c.entry.status == "erratum"]
    good = [c for c in checks if c.entry.status == "agrees"]
    lines.append(f"{len(bad)} errata; {len(good)} printed equations and listings checked and right.\n")
    for c in bad:
        e = c.entry
        lines.append(f"### {e.id}: {e.where}\n")
        lines.append(f"- **Printed:** {_show(e.printed, e)}")
        lines.append(f"- **Right:** {_show(e.correct_text, e)}")
        lines.append(f"- **Evidence:** {e.evidence}")
        if c.details:
            lines.append(f"- **Checked:** {c.details}")
        elif c.symbolic_difference is not None:
            lines.append(f"- **Checked:** printed minus derived simplifies to "
                         f"${sp.latex(c.symbolic_difference)}$; the correction minus derived is 0 "
                         f"(symbolically, and at random states)")
        lines.append(f"- **Verdict:** {'confirmed' if c.confirmed else 'NOT CONFIRMED'}\n")
    lines.append("### Checked and right\n")
    lines.append("| where | printed | check |")
    lines.append("|---|---|---|")
    for c in good:
        e = c.entry
        how = "equals the derivation" if e.kind == "equation" else (c.details or "verified")
        if not c.confirmed:
            how = "**DIFFERS**"
        lines.append(f"| {e.where} | {_table_cell(_show(e.printed, e))} | {how} |")
    return "\n".join(lines) + "\n"


def _table_cell(text):
    """A pipe would end a Markdown table cell: \\vert in math, an HTML entity in code."""
    if text.startswith("$"):
        return text.replace("\\right|", "\\right\\vert ").replace("\\left|", "\\left\\vert ").replace("|", "\\vert ")
    return text.replace("|", "&#124;")


def _show(text, entry):
    """Printed text for the page: math where it is a self-contained formula, else quoted code
    (a verbatim fragment may hold half an environment, which would break the PDF's LaTeX)."""
    notation = entry.notation or ("latex" if entry.kind == "equation" else "code")
    if notation == "code" or "$" in text:  # text that carries its own $...$ is shown as quoted
        return f"`{text}`"
    body = text.replace("&", "")
    for env in ("aligned", "split", "gathered"):
        body = body.replace(f"\\begin{{{env}}}", "").replace(f"\\end{{{env}}}", "")
    body = re.sub(r"\\quad\s*\(\d+\)", "", body)
    body = body.strip()
    while body.endswith("\\\\"):
        body = body[:-2].rstrip()
    begins = re.findall(r"\\begin\{(\w+\*?)\}", body)
    ends = re.findall(r"\\end\{(\w+\*?)\}", body)
    if sorted(begins) != sorted(ends):
        # a row cut out of a matrix: drop the stray matrix delimiters if one row remains
        row = re.sub(r"\\(begin|end)\{[pbvBV]?matrix\}", "", body).strip()
        if "\\\\" in row or re.search(r"\\(begin|end)\{", row):
            return f"`{text}`"
        body = row
    if body.count("{") != body.count("}") or ("\\\\" in body and "\\begin{" not in body):
        return f"`{text}`"  # unbalanced, or line breaks outside an environment (inline math)
    return f"${body}$"
