"""Lab 4 (document 4.4): the half car, the linear model.

Not a second model: the small-angle case of :mod:`eme121.chapters.lab4.model_nonlinear`'s derivation
(``derive(linear=True)``): slip angles to first order in V, r and the steer angle delta
(atan(z) -> z), cos delta -> 1 and sin delta -> delta in the Newton-Euler and Lagrange
equations; the heading theta stays large (the path X, Y is still nonlinear in theta, as the
document keeps it). ``extra["series_of_nonlinear_rates"]`` holds the first-order series of the
nonlinear model's V' and r': a test proves they equal this model's rates.

The same parameters, frames, drawing and validity declaration as the nonlinear model.
"""
from __future__ import annotations

from ...display.sketch import Sketch
from ...model import Model
from . import model_nonlinear as nl


def derive():
    return nl.derive(linear=True)


MODEL = Model(
    id="lab4_linear",
    title="Half car, linear (small-angle) model",
    section="4.4",
    params=nl.params(),
    initial=nl.INITIAL,
    derive=derive,
    geometry=Sketch(nl.draw),
    display=nl.DISPLAY,
    param_rules=nl.PARAM_RULES,
    conditions=nl.CONDITIONS,
    sample_ranges=nl.RANGES,
    power="power",
)
