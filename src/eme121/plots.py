"""Plots of a simulation in the units a reader expects (degrees for angles)."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .model import Display


def series(result, name):
    """(values in display units, axis label) of a state, output, "energy" or "t"."""
    if name == "t":
        return result.t, "time (s)"
    d = result.model.display.get(name, Display(name, 1.0, "J" if name == "energy" else ""))
    label = f"{d.label} ({d.unit})" if d.unit else d.label
    return np.asarray(result[name]) * d.scale, label


def plot_pairs(result, pairs, *, axes=None, label=None, ncols=None, **style):
    """One panel per (x, y) pair of names, e.g. [("t", "theta"), ("theta", "r")]."""
    if axes is None:
        ncols = ncols or len(pairs)
        nrows = int(np.ceil(len(pairs) / ncols))
        fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.2 * nrows), squeeze=False)
        axes = axes.ravel()
    for ax, (xn, yn) in zip(axes, pairs):
        x, xl = series(result, xn)
        y, yl = series(result, yn)
        ax.plot(x, y, label=label, **style)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(True, alpha=0.4)
    for ax in axes:
        ax.figure.tight_layout()
    return axes


def plot_energy(result, ax=None):
    """Relative energy error (E - E0)/|E0| over time: the conservation check made visible."""
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 3))
    e = result.energy()
    scale = max(abs(e[0]), 1e-300)
    ax.plot(result.t, (e - e[0]) / scale)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("(E - E0)/|E0|")
    ax.grid(True, alpha=0.4)
    ax.figure.tight_layout()
    return ax
