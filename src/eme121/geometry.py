"""Drawing primitives shared by the matplotlib animation and the rerun recording.

Coordinates are metres in a right-handed x-right, y-up plane (rerun's 2D view points y down;
:mod:`eme121.record` flips it).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Polyline:
    name: str
    points: np.ndarray  # (n, 2)
    color: str = "#444444"
    width: float = 1.5


@dataclass(frozen=True)
class Circle:
    name: str
    center: np.ndarray  # (2,)
    radius: float
    color: str = "#c0392b"
    filled: bool = True


def spring(a, b, *, coils=10, width=0.08, end_fraction=0.1):
    """Zig-zag points of a coil spring from point ``a`` to point ``b``.

    The coil keeps its width as it stretches (as a drawing; nothing physical depends on it).
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    length = float(np.hypot(*d))
    if length == 0.0:
        return np.array([a, b])
    axis = d / length
    normal = np.array([-axis[1], axis[0]])
    n = 2 * coils
    s = np.concatenate([[0.0], end_fraction + (1 - 2 * end_fraction) * (np.arange(n + 1) / n), [1.0]])
    offset = np.zeros_like(s)
    offset[2:-2:2] = width / 2
    offset[3:-2:2] = -width / 2
    return a + np.outer(s * length, axis) + np.outer(offset, normal)


def bounds(frames, margin=0.1):
    """(xmin, xmax, ymin, ymax) enclosing every primitive of every frame, with a margin."""
    pts = []
    for shapes in frames:
        for s in shapes:
            if isinstance(s, Polyline):
                pts.append(s.points)
            else:
                pts.append(s.center + np.array([[-s.radius, -s.radius], [s.radius, s.radius]]))
    p = np.vstack(pts)
    lo, hi = p.min(axis=0), p.max(axis=0)
    pad = margin * max(float(np.max(hi - lo)), 1e-9)
    return lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad
