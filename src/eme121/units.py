"""The document's US units (lab 4), converted by pint in one place.

Models keep SI (the package contract); inputs and displays in the document's units go through
:data:`UREG`. The lab 4 GUI reads lengths in ft, speeds in mph, cornering stiffness in lb/deg
(lbf per degree of slip) and a "mass" number that its code uses as slugs (lbf s^2/ft): see
:func:`gui_mass_to_kg`.
"""
from __future__ import annotations

import pint

UREG = pint.UnitRegistry()
Q_ = UREG.Quantity

#: the GUI's units of each lab 4 quantity (as pint unit strings)
GUI_UNITS = {
    "length": "ft",
    "speed": "mph",
    "cornering": "lbf/degree",
    "force": "lbf",
    "mass": "slug",
    "angle": "degree",
    "rate": "degree/second",
}

_SI = {
    "length": "m",
    "speed": "m/s",
    "cornering": "N/radian",
    "force": "N",
    "mass": "kg",
    "angle": "radian",
    "rate": "radian/second",
}


def to_si(value, kind: str) -> float:
    """``value`` in the GUI's unit of ``kind`` (a key of :data:`GUI_UNITS`) as a float in SI."""
    return float(Q_(value, GUI_UNITS[kind]).to(_SI[kind]).magnitude)


def from_si(value, kind: str):
    """An SI value (float or array) of ``kind`` in the GUI's unit (the magnitude)."""
    return Q_(value, _SI[kind]).to(GUI_UNITS[kind]).magnitude


def convert(value, source: str, target: str):
    """``value`` from unit ``source`` to unit ``target`` (pint strings), the magnitude."""
    return Q_(value, source).to(target).magnitude


def gui_mass_to_kg(number: float, meaning: str = "slug") -> float:
    """The GUI's mass number in kg, read as ``meaning``: "slug" (what the printed critical
    speed needs, since the code mixes it with lbf and ft/s) or "lb" (pound-mass)."""
    if meaning not in ("slug", "lb"):
        raise ValueError(f"meaning must be 'slug' or 'lb', got {meaning!r}")
    return float(Q_(number, meaning).to("kg").magnitude)


# SI names for the dimensions the models' quantities have, tried in order (pint's base-unit
# text otherwise); energy and torque share a dimension: see :func:`unit_of_expression`
_NAMED = ("m", "m/s", "m/s^2", "s", "1/s", "1/s^2", "kg", "N", "N/m", "N s/m", "kg m^2",
          "kg m^2/s", "kg m/s", "W", "J", "m^2/s^2")


def unit_of_expression(expr, symbol_units: dict, *, energy_like=False) -> str:
    """The SI unit of a sympy expression, from the units of its symbols (``{symbol: "N/m"}``):
    evaluated on pint quantities, so a sum of unlike dimensions raises pint's
    DimensionalityError (a derivation error). Angles are dimensionless (pint's radian), so an
    angle or a ratio gives ""; a per-second quantity gives "1/s". Energy and torque share a
    dimension: "J" when ``energy_like``, else "N m"."""
    import numpy as np
    import sympy as sp

    # the branches of a piecewise input share its dimension: the first one stands for it
    expr = sp.sympify(expr).replace(lambda e: isinstance(e, sp.Piecewise), lambda e: e.args[0][0])
    expr = expr.replace(lambda e: isinstance(e, sp.Heaviside), lambda e: sp.Integer(1))
    symbols = sorted(expr.free_symbols, key=str)
    f = sp.lambdify(symbols, expr, modules="numpy")
    rng = np.random.default_rng(7)
    try:
        with np.errstate(all="ignore"):
            q = f(*[Q_(float(rng.uniform(0.3, 0.9)), symbol_units.get(s, "") or "dimensionless")
                    for s in symbols])
    except pint.DimensionalityError:
        return ""  # e.g. a drawing offset typed as a bare number beside a length
    if not isinstance(q, UREG.Quantity):
        return ""
    dims = q.dimensionality
    if not dims:
        return ""
    if dims == UREG.joule.dimensionality:
        return "J" if energy_like else "N m"
    for name in _NAMED:
        if UREG.Quantity(1, name.replace(" ", "*")).dimensionality == dims:
            return name
    return f"{q.to_base_units().units:~P}"
