"""A model's drawing as data: written once, traced symbolically, printed for every drawer.

A chapter writes its mechanism's drawing as a function ``draw(t, y, p)`` over the primitives of
this module (:class:`Path`, :class:`Disk`, :class:`Spring`) and its functions (:func:`sin`,
:func:`cos`, ... which take numbers or sympy expressions alike), and hands the model
``geometry=Sketch(draw)``. The model traces it once, with the time, its state symbols and its
parameter symbols (:meth:`Sketch.trace`): every coordinate becomes an expression in (t, y, p), and
the drawing becomes

- ``geometry``: the flat list of those expressions, part of the model's numeric form, printed by
  the one printer with the rest (the Python module's ``geometry(t, y, p)``, the site's JavaScript
  module's ``geometry(t, y, p, out)``);
- the layout (:meth:`Sketch.trace`'s second value): the primitives between them, which numbers
  each takes (indexes into ``geometry``), their colours and widths: JSON, the same for both.

Python draws it (matplotlib, rerun, the schematics) through :meth:`Sketch.build`, the page through
``eme121-live.js``: the mechanism is drawn from one source, never twice by hand. The layout::

    {"dim": 2 | 3, "size": N, "view": 2x3 matrix (3D: the picture plane) | None,
     "primitives": [{"kind": "path", "name", "color", "width", "points": [[i, j], ...]},
                    {"kind": "circle", "name", "color", "filled", "center": [i, j], "radius": k},
                    {"kind": "spring", "name", "color", "width", "a": [i, j], "b": [k, l],
                     "coils", "springWidth": k}]}

>>> import sympy as sp
>>> def draw(t, y, p):
...     tip = (p["L"] * sin(y[0]), -p["L"] * cos(y[0]))
...     return [Path("rod", [(0, 0), tip]), Disk("bob", tip, 0.1)]
>>> theta, L = sp.symbols("theta L")
>>> exprs, layout = Sketch(draw).trace(sp.Symbol("t"), (theta,), {"L": L})
>>> exprs, layout["primitives"][1]["center"]
([0, 0, L*sin(theta), -L*cos(theta), L*sin(theta), -L*cos(theta), 0.1], [4, 5])
>>> [s.name for s in Sketch(draw).build(layout, [0, 0, 1.0, 2.0, 1.0, 2.0, 0.1])]
['rod', 'bob']
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .geometry import Circle, Polyline, oblique_view, spring


def _symbolic(*xs) -> bool:
    return any(hasattr(x, "free_symbols") for x in xs)


def _apply(name, *xs):
    if _symbolic(*xs):
        import sympy as sp

        return getattr(sp, name)(*xs)
    return getattr(math, name)(*map(float, xs))


def sin(x):
    """sin of a number or an expression."""
    return _apply("sin", x)


def cos(x):
    """cos of a number or an expression."""
    return _apply("cos", x)


def sqrt(x):
    """sqrt of a number or an expression."""
    return _apply("sqrt", x)


def atan2(y, x):
    """atan2(y, x) of numbers or expressions."""
    return _apply("atan2", y, x)


def hypot(x, y):
    """The length sqrt(x^2 + y^2) of numbers or expressions."""
    return sqrt(x * x + y * y) if _symbolic(x, y) else math.hypot(float(x), float(y))


def maximum(a, b):
    """The larger of two numbers or expressions."""
    if _symbolic(a, b):
        import sympy as sp

        return sp.Max(a, b)
    return max(float(a), float(b))


def rotate(points, angle, about=(0.0, 0.0)):
    """Points (n, 2) turned by ``angle`` (counter-clockwise) and moved to ``about``: a list of
    (x, y) tuples, numbers or expressions."""
    c, s = cos(angle), sin(angle)
    ax, ay = about
    return [(ax + c * x - s * y, ay + s * x + c * y) for x, y in points]


@dataclass(frozen=True)
class Path:
    """A polyline through ``points`` ((x, y) or (x, y, z) each; numbers or expressions)."""

    name: str
    points: tuple
    color: str = "#444444"
    width: float = 1.5


@dataclass(frozen=True)
class Disk:
    """A disk (``filled``) or ring of ``radius`` about ``center``."""

    name: str
    center: tuple
    radius: object
    color: str = "#c0392b"
    filled: bool = True


@dataclass(frozen=True)
class Spring:
    """A coil spring drawn from ``a`` to ``b`` (:func:`eme121.display.geometry.spring`), its
    coils ``spring_width`` wide (a number or an expression)."""

    name: str
    a: tuple
    b: tuple
    color: str = "#444444"
    width: float = 1.5
    coils: int = 10
    spring_width: float = 0.08


class Sketch:
    """A drawing ``draw(t, y, p) -> [Path | Disk | Spring, ...]`` (see the module docstring);
    ``dim`` 3 for a mechanism in space (drawn through ``view``, default
    :func:`eme121.display.geometry.oblique_view`)."""

    def __init__(self, draw, *, dim: int = 2, view=None):
        if dim not in (2, 3):
            raise ValueError(f"a sketch's dim must be 2 or 3, got {dim!r}")
        self.draw, self.dim = draw, dim
        self.view = None if dim == 2 else np.asarray(oblique_view() if view is None else view, float)

    def __repr__(self):
        return f"Sketch({getattr(self.draw, '__qualname__', self.draw)!r}, dim={self.dim})"

    # -- traced once: the expressions and the layout -----------------------------------------
    def trace(self, t, states, params: dict):
        """``draw`` on symbols: (the flat list of expressions, the layout)."""
        exprs: list = []

        def take(values) -> list[int]:
            values = list(values)
            if len(values) != self.dim:
                raise ValueError(f"{self!r}: a point needs {self.dim} coordinates, got {values!r}")
            exprs.extend(values)
            return list(range(len(exprs) - len(values), len(exprs)))

        def scalar(value) -> int:
            exprs.append(value)
            return len(exprs) - 1

        primitives = []
        for shape in self.draw(t, tuple(states), dict(params)):
            if isinstance(shape, Path):
                primitives.append({"kind": "path", "name": shape.name, "color": shape.color,
                                   "width": shape.width,
                                   "points": [take(pt) for pt in shape.points]})
            elif isinstance(shape, Disk):
                if self.dim != 2:
                    raise ValueError(f"{self!r}: a disk is a plane primitive")
                primitives.append({"kind": "circle", "name": shape.name, "color": shape.color,
                                   "filled": shape.filled, "center": take(shape.center),
                                   "radius": scalar(shape.radius)})
            elif isinstance(shape, Spring):
                primitives.append({"kind": "spring", "name": shape.name, "color": shape.color,
                                   "width": shape.width, "a": take(shape.a), "b": take(shape.b),
                                   "coils": shape.coils,
                                   "springWidth": scalar(shape.spring_width)})
            else:
                raise TypeError(f"{self!r}: draw returned {shape!r}; expected Path, Disk or Spring")
        layout = {"dim": self.dim, "size": len(exprs),
                  "view": None if self.view is None else self.view.tolist(),
                  "primitives": primitives}
        return exprs, layout

    # -- drawn: the printed numbers through the layout -----------------------------------------
    def build(self, layout: dict, values) -> list:
        """The primitives of :mod:`eme121.display.geometry` for ``values`` (what the printed
        ``geometry`` gave)."""
        v = np.asarray(values, float)
        out = []
        for s in layout["primitives"]:
            if s["kind"] == "path":
                out.append(Polyline(s["name"], v[np.array(s["points"])], s["color"], s["width"]))
            elif s["kind"] == "circle":
                out.append(Circle(s["name"], v[s["center"]], float(v[s["radius"]]), s["color"],
                                  s["filled"]))
            else:
                pts = spring(v[s["a"]], v[s["b"]], coils=s["coils"], width=float(v[s["springWidth"]]))
                out.append(Polyline(s["name"], pts, s["color"], s["width"]))
        return out
