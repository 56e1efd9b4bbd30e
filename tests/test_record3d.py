"""The 3D path of eme121.record / animate (final_p4, the disk rolling on a circle): LineStrips3D
under mechanism/..., a Spatial3DView blueprint, positions that survive the round trip; the 2D
path is untouched (tests/test_record.py)."""
import math

import numpy as np
import pytest

from eme121.geometry import Polyline, Polyline3D, bounds3d, is_3d, oblique_view, project
from eme121.models.final_p4 import MODEL
from eme121.record import read_back, read_column, record
from eme121.simulate import simulate


@pytest.fixture(scope="module")
def run():
    return simulate(MODEL, 2.0, n_points=201)


def test_geometry_is_3d_and_projects_to_2d():
    shapes = MODEL.geometry([0.3, 1.0])
    assert is_3d(shapes) and all(isinstance(s, Polyline3D) for s in shapes)
    assert not is_3d([Polyline("a", np.zeros((2, 2)))])
    flat = project(shapes)
    assert all(isinstance(s, Polyline) and s.points.shape[1] == 2 for s in flat)
    v = oblique_view()
    assert np.allclose(v @ v.T, np.eye(2))  # orthonormal rows: an orthographic view
    lo, hi = bounds3d([shapes], margin=0.0)
    p = MODEL.params
    assert np.isclose(hi[2], 0.6 * p["R"] + 0.2 * p["L"])  # the post's top
    assert np.isclose(lo[2], -p["R"])  # the ground


def test_recording_3d_read_back(run, tmp_path):
    path = record(run, tmp_path / "fp4.rrd", n_frames=30)
    s = read_back(path)
    assert s.application_id == "eme121_final_p4" and s.has_blueprint
    assert s.time_range == (0.0, 2.0)
    for name in ("ground", "post", "axle", "rim_inner", "rim_outer", "spoke0", "spoke3"):
        assert s.rows[f"/mechanism/{name}"] == 30
    for name in ("psi", "phi", "normal", "friction", "torque", "kinetic_energy", "energy"):
        assert s.rows[f"/plots/{name}"] == 201


def test_3d_positions_survive_the_round_trip(run, tmp_path):
    path = record(run, tmp_path / "fp4.rrd", n_frames=11)
    t, strips = read_column(path, "/mechanism/axle", "LineStrips3D:strips")
    assert t.size == 11
    p = MODEL.params
    for ti, strip in zip(t, strips):
        end = np.array(strip[0][-1])
        psi = p["omega0"] * ti
        c = (p["L"] + 0.5 * p["h"]) * np.array([math.cos(psi), math.sin(psi), 0.0])
        assert np.allclose(end, c, atol=1e-5)  # float32 in the file
    assert np.allclose(strips[0][0][0], [0, 0, 0])


def test_blueprint_has_a_spatial3d_view(run):
    import rerun.blueprint as rrb

    from eme121.record import blueprint3d

    bp = blueprint3d(MODEL, run)
    views = bp.root_container.contents
    assert isinstance(views[0], rrb.Spatial3DView)


def test_animation_and_snapshots_of_a_3d_model(run):
    import matplotlib.pyplot as plt

    from eme121 import animate

    fig = animate.snapshots(run, n=4)
    lines = fig.axes[0].get_lines()
    assert len(lines) == 4 * len(MODEL.geometry([0.0, 0.0]))
    plt.close(fig)
    anim = animate.animation(run, n_frames=3)
    assert "<img" in anim.to_jshtml()
