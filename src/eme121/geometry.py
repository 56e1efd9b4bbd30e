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


# --- 3D (added for models whose mechanism is not planar, e.g. final_p4) -------------------------

@dataclass(frozen=True)
class Polyline3D:
    """A polyline in space: points (n, 3) in metres, right-handed, z up."""

    name: str
    points: np.ndarray  # (n, 3)
    color: str = "#444444"
    width: float = 1.5


def is_3d(shapes) -> bool:
    """Whether a frame's shapes (or a list of frames) are 3D (any :class:`Polyline3D`)."""
    for s in shapes:
        if isinstance(s, (list, tuple)):
            if is_3d(s):
                return True
        elif isinstance(s, Polyline3D):
            return True
    return False


def oblique_view(azimuth=-60.0, elevation=25.0):
    """The 2x3 matrix projecting space (z up) on the picture plane of a camera at ``azimuth``
    (degrees about z, from x) and ``elevation`` (degrees above the horizon): an orthographic
    view, picture x to the right and picture y up."""
    az, el = np.radians(azimuth), np.radians(elevation)
    right = np.array([-np.sin(az), np.cos(az), 0.0])
    toward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    up = np.cross(toward, right)
    return np.vstack([right, up])


def project(shapes, view=None):
    """3D shapes as 2D :class:`Polyline` s seen through ``view`` (default :func:`oblique_view`);
    2D shapes pass through unchanged."""
    view = oblique_view() if view is None else view
    out = []
    for s in shapes:
        if isinstance(s, Polyline3D):
            out.append(Polyline(s.name, np.asarray(s.points, float) @ view.T, s.color, s.width))
        else:
            out.append(s)
    return out


def bounds3d(frames, margin=0.1):
    """((xmin, ymin, zmin), (xmax, ymax, zmax)) enclosing every 3D polyline of every frame."""
    p = np.vstack([s.points for shapes in frames for s in shapes if isinstance(s, Polyline3D)])
    lo, hi = p.min(axis=0), p.max(axis=0)
    pad = margin * max(float(np.max(hi - lo)), 1e-9)
    return lo - pad, hi + pad
