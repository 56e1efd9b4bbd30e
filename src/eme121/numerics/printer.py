"""The one code printer: a :class:`~eme121.numerics.form.NumericForm` printed as the text of a
module, for a backend.

Every function is printed the same way, whatever the backend: the state and parameter vectors
taken apart into ``y__0, y__1, ...`` and ``p__0, ...`` (the order is written in the module's
docstring), the common subexpressions once (``c_0 = ...``, sympy's ``cse``), then the values.
So every engine runs the same text: a backend only says how a function is declared, how it
takes its vectors apart and hands its values back, and which functions it needs.

- ``python``: plain functions returning their values, the scalar ones on the ``math`` module
  (``rhs``, ``jac``, ``margins``, ``breakpoints``, ``geometry``, ``param_rules``), the ones
  evaluated on whole runs on numpy
  (``energy``, ``output_<i>``: a state may be an array (n_states, n_times));
- ``numba``: ``rhs`` and ``margins`` writing into an ``out`` array, compiled by numba
  (``@numba.njit(cache=True)``) together with the DOP853 loop of :mod:`.dop853`, which the
  module text ends with;
- ``javascript``: the functions of the site's model modules (:mod:`eme121.web.models` wraps
  them with the model's tables), each ``function f(t, y, p, out)`` writing ``out[i]`` (sympy's
  JavaScript printer; a float printed so it reads back as the same double), the outputs in one
  function (their common subexpressions once), the energy returned.

A module also records what it was printed from, without any expression (``STATES``,
``PARAMS``, ``OUTPUTS``, ``CHECKS``, ``N_BREAKPOINTS``, ``HAS_ENERGY``, ``UNITS``), so loading
it needs no sympy, and ends with ``COMPLETE = True`` (a file cut short lacks it).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from ..lazymodule import sympy as sp
from .form import NumericForm

#: the line of dop853.py above which its text is a stand-in (see that module)
TEMPLATE_MARKER = "# --- TEMPLATE:"


@dataclass(frozen=True)
class Backend:
    """How one target declares a function and hands back its values."""

    name: str
    header: str  # the module's imports
    decorator: str  # the line above every function ("" for none)
    writes_out: bool  # def f(t, y, p, out): out[i] = value; else the values are returned
    functions: tuple  # which of the form's functions it prints, in order
    # how a vector is taken apart: one tuple unpacking (Python: one step, and it works on a state
    # and on an array of states alike), or one index each (numba: its unpacking of an array
    # checks the length on every call, which made lab 1's compiled sweep 30% slower)
    by_index: bool = False
    language: str = "python"  # "python" (python and numba) or "javascript"


def _printer(vectorized: bool):
    # imported here, where code is printed: loading a printed module needs no sympy
    from sympy.printing.numpy import NumPyPrinter
    from sympy.printing.pycode import PythonCodePrinter

    cls = NumPyPrinter if vectorized else PythonCodePrinter
    return cls({"fully_qualified_modules": True})


@lru_cache(maxsize=1)
def _js_printer():
    # one printer for every function (its doprint keeps no state between calls)
    from sympy.printing.jscode import JavascriptCodePrinter

    class Printer(JavascriptCodePrinter):
        # one line per value (sympy's splits a conditional over lines), NaN where no branch
        # holds (as numpy's select), and every float as the shortest text of the same double
        def _print_Piecewise(self, expr):
            out = "NaN"
            for value, cond in reversed(expr.args):
                out = (self._print(value) if cond == True  # noqa: E712 (sympy's true)
                       else f"(({self._print(cond)}) ? ({self._print(value)}) : ({out}))")
            return out

        def _print_Float(self, expr):
            return repr(float(expr))

        # an integer power as numba computes it (repeated squaring: x*x, x*(x*x), ...), not
        # Math.pow: its last bit differs from numba's, which lab 3's rigid crank amplifies to
        # 1e-4 over a run (and Math.pow was 80 % of that model's right-hand side in Node)
        def _print_Pow(self, expr):
            base, exp = expr.args
            if exp.is_Integer and exp != 0 and abs(int(exp)) <= MAX_SQUARING_POWER:
                text = squaring(f"({self._print(base)})", abs(int(exp)))
                return text if exp > 0 else f"1/{text}"
            return super()._print_Pow(expr)

    return Printer()


#: the largest integer power printed as products in JavaScript (every one in the models is <= 6)
MAX_SQUARING_POWER = 16


def squaring(x: str, n: int) -> str:
    """``x ** n`` for an integer n >= 1 as numba's loop computes it (r = 1; while n: if n odd,
    r *= a; n >>= 1; a *= a), so every product is done in the same order and rounds alike:
    ``squaring("x", 3) == "(x*(x*x))"``; a leading ``1*`` is left out (it is exact)."""
    result, a = None, x
    while n:
        if n & 1:
            result = a if result is None else f"({result}*{a})"
        n >>= 1
        if n:
            a = f"({a}*{a})"
    return result


def _template() -> str:
    """The DOP853 loop of :mod:`.dop853` (the text below its marker), every function jitted."""
    text = resources.files(__package__).joinpath("dop853.py").read_text(encoding="utf-8")
    body = text[text.index(TEMPLATE_MARKER):]
    jitted = body.replace("\ndef ", "\n@numba.njit(cache=True)\ndef ")
    return jitted.replace("# parallel\n@numba.njit(cache=True)\n",
                          "@numba.njit(cache=True, parallel=True)\n")


def template_digest() -> str:
    """A hash of the DOP853 loop's text (the compiled modules' key includes it)."""
    import hashlib

    return hashlib.sha256(_template().encode()).hexdigest()[:12]


PYTHON = Backend("python", "import math\n\nimport numpy\n", "", False,
                 ("rhs", "jac", "energy", "outputs", "margins", "breakpoints", "geometry", "rules"))
NUMBA = Backend("numba", "import math\n\nimport numba\nimport numpy as np\n",
                "@numba.njit(cache=True)", True, ("rhs", "margins"), by_index=True)
JAVASCRIPT = Backend("javascript", "", "", True,
                     ("rhs", "jac", "energy", "outputs", "margins", "breakpoints"), by_index=True,
                     language="javascript")
BACKENDS = {b.name: b for b in (PYTHON, NUMBA, JAVASCRIPT)}


def unpacking(n_states: int, n_params: int, *, by_index: bool = False) -> list[str]:
    """``y__0, y__1, = y`` and ``p__0, = p`` (a trailing comma keeps a 1-tuple a tuple), or
    with ``by_index`` one line each, ``y__0 = y[0]``: the same names, in the same order."""
    out = []
    for vector, n in (("y", n_states), ("p", n_params)):
        names = [f"{vector}__{i}" for i in range(n)]
        if not names:
            continue
        if by_index:
            out += [f"{name} = {vector}[{i}]" for i, name in enumerate(names)]
        else:
            out.append(", ".join(names) + f", = {vector}")
    return out


def function(name: str, exprs, backend: Backend, unpack: list[str], *, vectorized=False,
             single=False, rows=None) -> str:
    """``def name(t, y, p[, out])``: unpack, common subexpressions once, then the values: an
    array of them (``rows`` per row when given), the one value when ``single``, or (a backend
    that writes out) ``out[i] = value``."""
    replacements, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols("c_"))
    if backend.language == "javascript":
        return _js_function(name, replacements, reduced, unpack, single=single)
    printer = _printer(vectorized)
    args = "t, y, p, out" if backend.writes_out else "t, y, p"
    lines = [backend.decorator] if backend.decorator else []
    lines.append(f"def {name}({args}):")
    lines += [f"    {line}" for line in unpack]
    lines += [f"    {sym} = {printer.doprint(value)}" for sym, value in replacements]
    values = [printer.doprint(v) for v in reduced]
    if backend.writes_out:
        lines += [f"    out[{i}] = {v}" for i, v in enumerate(values)]
        lines.append("    return")
    elif single:
        lines.append(f"    return {values[0]}")
    elif rows:
        nested = ", ".join("[" + ", ".join(values[i:i + rows]) + "]" for i in range(0, len(values), rows))
        lines.append(f"    return numpy.array([{nested}], dtype=float)")
    else:
        lines.append(f"    return numpy.array([{', '.join(values)}], dtype=float)")
    return "\n".join(lines) + "\n"


def _js_function(name, replacements, reduced, unpack, *, single=False) -> str:
    """A JavaScript function ``name`` of (t, y, p, out): the same names and order as the
    Python text; a ``single`` value is returned instead of written."""
    printer = _js_printer()
    lines = [f"function {name}(t, y, p, out) {{"]
    lines += [f"  const {line};" for line in unpack]
    lines += [f"  const {sym} = {printer.doprint(value)};" for sym, value in replacements]
    values = [printer.doprint(v) for v in reduced]
    if single:
        lines.append(f"  return {values[0]};")
    else:
        lines += [f"  out[{i}] = {v};" for i, v in enumerate(values)]
    lines.append("}")
    return "\n".join(lines) + "\n"


def js_functions(form: NumericForm) -> str:
    """The form's functions in JavaScript (see the module docstring): ``rhs``, ``jac`` (row by
    row), ``energy`` (absent without one), ``outputs`` (all, in the form's order), ``margins``
    (every check, in the form's order) and ``breakpoints`` (times in the parameters)."""
    rhs, jac, energy, outputs, margins, breakpoints, geometry, rules = plain(form)
    n, k = len(form.states), len(form.params)
    unpack = unpacking(n, k, by_index=True)
    parts = [function("rhs", rhs, JAVASCRIPT, unpack), function("jac", jac, JAVASCRIPT, unpack),
             function("outputs", list(outputs.values()), JAVASCRIPT, unpack),
             function("margins", margins, JAVASCRIPT, unpack),
             function("breakpoints", breakpoints, JAVASCRIPT, unpacking(0, k, by_index=True)),
             function("paramRulesMargins", rules, JAVASCRIPT, unpacking(0, k, by_index=True))]
    if energy is not None:
        parts.append(function("energy", [energy], JAVASCRIPT, unpack, single=True))
    if geometry:
        parts.append(function("geometry", geometry, JAVASCRIPT, unpack))
    return "\n".join(parts)


def plain(form: NumericForm):
    """The form's expressions in the printed names: (rhs, jac, energy, outputs, margins,
    breakpoints), states as ``y__i``, parameters as ``p__j``, time as ``t``."""
    from ..symbolic.mechanics import time_symbol

    swap = {s: sp.Symbol(f"y__{i}") for i, s in enumerate(form.states)}
    swap.update({s: sp.Symbol(f"p__{j}") for j, s in enumerate(form.params)})
    swap[time_symbol()] = sp.Symbol("t")
    allowed = {time_symbol(), *form.states, *form.params}

    def each(exprs, what):
        exprs = [sp.sympify(e) for e in exprs]
        free = set().union(*(e.free_symbols for e in exprs)) - allowed
        if free:
            raise ValueError(f"{what} has symbols that are neither states nor parameters: {free}")
        return [e.xreplace(swap) for e in exprs]

    rhs = each(form.rhs, "the right-hand side")
    jac = sp.Matrix(rhs).jacobian([swap[s] for s in form.states])
    energy = None if form.energy is None else each([form.energy], "the energy")[0]
    outputs = {n: each([e], f"output {n}")[0] for n, e in form.outputs.items()}
    margins = each([c.margin for c in form.checks], "a check's margin")
    geometry = each(form.geometry, "the drawing")
    rules = each([m for *_, m in form.rules], "a parameter rule")
    for e in rules:
        if e.free_symbols - {swap[s] for s in form.params}:
            raise ValueError(f"a parameter rule is in the parameters only, got {e}")
    breakpoints = each(form.breakpoints, "a breakpoint")
    for e in breakpoints:
        if e.free_symbols - {swap[s] for s in form.params}:
            raise ValueError(f"a breakpoint is a time in the parameters only, got {e}")
    return rhs, list(jac), energy, outputs, margins, breakpoints, geometry, rules


def module_text(form: NumericForm, backend: Backend | str, *, title: str = "") -> str:
    """The text of the module of ``form`` for ``backend`` ("python", "numba")."""
    backend = BACKENDS[backend] if isinstance(backend, str) else backend
    if backend.language == "javascript":
        order = (f"// Generated by eme121.numerics.printer (javascript backend)"
                 f"{' for ' + title if title else ''}; do not edit.\n// Arguments of every function: "
                 f"t (s); y = ({', '.join(map(str, form.states))});\n// p = "
                 f"({', '.join(map(str, form.params))}); out, the array written.\n")
        return order + js_functions(form)
    rhs, jac, energy, outputs, margins, breakpoints, geometry, rules = plain(form)
    n, k = len(form.states), len(form.params)
    unpack = unpacking(n, k, by_index=backend.by_index)
    doc = (f'"""Generated by eme121.numerics.printer ({backend.name} backend){" for " + title if title else ""};'
           f" do not edit.\n\nArguments of every function: t (s); y = ({', '.join(map(str, form.states))});\n"
           f"p = ({', '.join(map(str, form.params))}).\n\"\"\"\n")
    parts = [doc + backend.header + "\n",
             f"STATES = {tuple(str(s) for s in form.states)!r}\n",
             f"PARAMS = {tuple(str(s) for s in form.params)!r}\n",
             f"OUTPUTS = {tuple(form.outputs)!r}\n",
             f"CHECKS = {tuple(c.info for c in form.checks)!r}  # (kind, name, side, direction)\n",
             f"N_BREAKPOINTS = {len(breakpoints)}\n",
             f"HAS_ENERGY = {energy is not None}\n",
             f"UNITS = {dict(form.units)!r}  # inferred from the parameters' units (pint)\n",
             f"DRAWING = {form.drawing!r}  # the layout of geometry()'s numbers (display.sketch)\n",
             f"RULES = {tuple((h, w, strict) for h, w, strict, _ in form.rules)!r}  # (holds, why, strict)\n\n"]
    for what in backend.functions:
        if what == "rhs":
            parts.append(function("rhs", rhs, backend, unpack))
        elif what == "jac":
            parts.append(function("jac", jac, backend, unpack, rows=n))
        elif what == "energy" and energy is not None:
            parts.append(function("energy", [energy], backend, unpack, vectorized=True, single=True))
        elif what == "outputs":
            parts += [function(f"output_{i}", [e], backend, unpack, vectorized=True, single=True)
                      for i, e in enumerate(outputs.values())]
        elif what == "margins":
            parts.append(function("margins", margins, backend, unpack))
        elif what == "breakpoints":
            parts.append(function("breakpoints", breakpoints, backend, unpacking(0, k, by_index=backend.by_index)))
        elif what == "geometry" and geometry:
            parts.append(function("geometry", geometry, backend, unpack))
        elif what == "rules":
            parts.append(function("param_rules", rules, backend, unpacking(0, k, by_index=backend.by_index)))
    if backend is NUMBA:
        parts.append(_template())
    parts.append("COMPLETE = True  # last: a file cut short lacks it\n")
    return "\n\n".join(parts)
