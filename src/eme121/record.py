"""Rerun recordings (``.rrd``): the mechanism's geometry frame by frame, the time series of every
state, output and the energy, and a blueprint laying out the mechanism view beside the plots.

The file is written without a viewer or network (``RecordingStream.save``). :func:`read_back`
opens one again, without a viewer, for tests and for the book's checks.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
from matplotlib.colors import to_rgb

from .animate import frames
from .geometry import Circle, Polyline, Polyline3D, bounds, bounds3d, is_3d

TIMELINE = "time"


def check_output_path(path, *, overwrite=False) -> Path:
    """A path we may write: its folder exists and is writable, and an existing file is only
    replaced when ``overwrite`` is set (nothing the user made is overwritten without asking)."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise OSError(f"cannot write {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise OSError(f"cannot write {path}: folder {folder} is not writable")
    if path.is_dir():
        raise OSError(f"cannot write {path}: it is a folder")
    if path.exists() and not overwrite:
        raise FileExistsError(f"{path} exists; pass overwrite=True (--force) to replace it")
    return path


def record(result, path, *, n_frames=200, overwrite=False, app_id=None):
    """Write ``result`` to an ``.rrd`` file; returns the path."""
    path = check_output_path(path, overwrite=overwrite)
    model = result.model
    rec = rr.RecordingStream(app_id or f"eme121_{model.id}")
    # only simulated time: wall-clock timelines would make two recordings of one run differ
    rec.set_log_time_enabled(False)
    rec.set_log_tick_enabled(False)
    times, shapes = frames(result, n_frames)
    if is_3d(shapes):
        return _record3d(rec, result, path, times, shapes)
    x0, x1, y0, y1 = bounds(shapes)
    rec.save(str(path), default_blueprint=blueprint(model, result, (x0, x1, -y1, -y0)))

    for ti, frame in zip(times, shapes):
        rec.set_time(TIMELINE, duration=float(ti))
        for s in frame:
            entity = f"mechanism/{s.name}"
            if isinstance(s, Polyline):
                # rerun's 2D view has y pointing down: flip to keep "up" up
                rec.log(entity, rr.LineStrips2D([s.points * [1, -1]], colors=[_rgb(s.color)],
                                                radii=[0.004 * (x1 - x0) * s.width / 1.5]))
            elif isinstance(s, Circle):
                rec.log(entity, rr.Points2D([s.center * [1, -1]], radii=[s.radius],
                                            colors=[_rgb(s.color)]))
    index = [rr.TimeColumn(TIMELINE, duration=result.t)]
    for name, values in series_of(result).items():
        rec.send_columns(f"plots/{name}", indexes=index,
                         columns=rr.Scalars.columns(scalars=np.asarray(values, float)))
    rec.disconnect()  # flushes and writes the footer
    return path


def _record3d(rec, result, path, times, shapes):
    """The 3D path of :func:`record`: each :class:`Polyline3D` as ``LineStrips3D`` under
    ``mechanism/<name>``, its first point as ``Points3D`` under ``mechanism/<name>/start``
    (positions to read back), and a ``Spatial3DView`` in the blueprint."""
    lo, hi = bounds3d(shapes)
    scale = float(np.max(hi - lo))
    rec.save(str(path), default_blueprint=blueprint3d(result.model, result))
    for ti, frame in zip(times, shapes):
        rec.set_time(TIMELINE, duration=float(ti))
        for s in frame:
            if not isinstance(s, Polyline3D):
                continue
            entity = f"mechanism/{s.name}"
            pts = np.asarray(s.points, float)
            rec.log(entity, rr.LineStrips3D([pts], colors=[_rgb(s.color)],
                                            radii=[0.003 * scale * s.width / 1.5]))
    _log_series(rec, result)
    rec.disconnect()
    return path


def _log_series(rec, result):
    index = [rr.TimeColumn(TIMELINE, duration=result.t)]
    for name, values in series_of(result).items():
        rec.send_columns(f"plots/{name}", indexes=index,
                         columns=rr.Scalars.columns(scalars=np.asarray(values, float)))


def blueprint3d(model, result):
    names = list(series_of(result))
    plots = [rrb.TimeSeriesView(origin=f"plots/{n}", name=n) for n in names]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="mechanism", name=model.title),
            rrb.Grid(*plots),
            column_shares=[3, 2],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="expanded"),
    )


def _rgb(color):
    return [round(255 * c) for c in to_rgb(color)]


def series_of(result) -> dict:
    out = {name: result[name] for name in result.model.states}
    out.update(result.outputs())
    e = result.energy()
    if e is not None:
        out["energy"] = e
    return out


def blueprint(model, result, visual_bounds):
    x0, x1, y0, y1 = visual_bounds
    names = list(series_of(result))
    plots = [rrb.TimeSeriesView(origin=f"plots/{n}", name=n) for n in names]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial2DView(origin="mechanism", name=model.title,
                              visual_bounds=rrb.VisualBounds2D(x_range=[x0, x1], y_range=[y0, y1])),
            rrb.Grid(*plots),
            column_shares=[3, 2],
        ),
        # the timeline stays open so the reader can scrub; the side panels make room for the views
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="expanded"),
    )


@dataclass(frozen=True)
class RrdSummary:
    """What an ``.rrd`` file holds: rows per entity, the timelines, and the time range."""

    application_id: str
    rows: dict  # entity path -> number of rows (frames or samples)
    timelines: frozenset
    time_range: tuple  # (first, last) in seconds on the "time" timeline
    has_blueprint: bool


def read_back(path) -> RrdSummary:
    from rerun.chunk import RrdReader

    reader = RrdReader(str(path))
    recs = reader.recordings()
    if not recs:
        raise ValueError(f"{path} holds no recording")
    rows, timelines, tmin, tmax = {}, set(), np.inf, -np.inf
    for chunk in reader.stream().to_chunks():
        entity = chunk.entity_path
        if entity.startswith("/__"):
            continue
        rows[entity] = rows.get(entity, 0) + chunk.num_rows
        timelines.update(chunk.timeline_names)
        if TIMELINE in chunk.timeline_names:
            batch = chunk.to_record_batch()
            col = batch.column(TIMELINE).cast("int64").to_numpy() / 1e9
            tmin, tmax = min(tmin, col.min()), max(tmax, col.max())
    return RrdSummary(recs[0].application_id, rows, frozenset(timelines), (tmin, tmax),
                      bool(reader.blueprints()))


def read_column(path, entity, column):
    """(times in s, values) of one component column of ``entity`` in an ``.rrd`` file, e.g.
    ``read_column(p, "/plots/theta", "Scalars:scalars")``; values are lists, one per row."""
    from rerun.chunk import RrdReader

    times, values = [], []
    for chunk in RrdReader(str(path)).stream().to_chunks():
        if chunk.entity_path != entity:
            continue
        batch = chunk.to_record_batch()
        if column not in batch.schema.names:
            raise KeyError(f"{entity} has no column {column!r}; it has {batch.schema.names}")
        times.extend(batch.column(TIMELINE).cast("int64").to_numpy() / 1e9)
        values.extend(batch.column(column).to_pylist())
    if not times:
        raise KeyError(f"{path} has no entity {entity!r}")
    order = np.argsort(times, kind="stable")
    return np.asarray(times)[order], [values[i] for i in order]
