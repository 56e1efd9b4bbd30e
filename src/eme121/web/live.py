"""Live explorers for the static site: the model runs in the reader's browser, like the course's
MATLAB GUIs and its Mathematica ``Manipulate``: every parameter and initial condition a slider
with a number box taking any value in its declared range, the run length adjustable, plots with
units, the mechanism animated in step with them.

This module writes data, no JavaScript: the explorer's HTML holds its spec as JSON
(``<script type="application/json" class="eme121-live-spec">``, never executed) and names the
model modules it runs (``data-models``). The page's scripts do the work: the generated model
modules (:mod:`eme121.web.models`), the integrator and driver (``eme121-dop853.js``,
``eme121-run.js``), the UI (``eme121-live.js``) and uPlot, which :mod:`eme121.sphinxext.live`
adds to the pages that hold an explorer. In the PDF (and any view without HTML) the explorer
is a still of the run it starts with (:meth:`LiveExplorer.still`), with a sentence on what the
web edition does.

A chapter chooses (``EXPLORERS`` in its ``explorer.py``, a :class:`Spec` per model): the
controls it features first, in its units (:class:`Slider`: a slider's span is its values' span,
its start the ``default``; angles in degrees), the plots (:class:`Series` pairs), the run length,
and for lab 5 a :class:`Sweep` and a :class:`StabilityMap`. Every other parameter and initial
condition gets a control too (:func:`controls`), its span from the model's sample ranges or its
declared range or its default.
"""
from __future__ import annotations

import html
import json
import math
from dataclasses import dataclass, field

from ..errors import ParameterError
from .page import WebOnly

DEG = math.pi / 180.0  # one degree in rad: a control or axis in degrees
MPH = 0.44704  # one mile per hour in m/s
FT = 0.3048  # one foot in m
LBF = 4.4482216152605  # one pound-force in N
#: the units a control in radians is shown in, when its chapter shows that state in degrees
IN_DEGREES = {"rad": "deg", "rad/s": "deg/s", "rad/s^2": "deg/s^2"}
#: right-hand-side evaluations a browser run may spend (lab 3 at 5000 rpm takes ~60k)
BUDGET = 400_000
#: the most samples of a run the page plots and animates
MAX_SAMPLES = 2001


@dataclass(frozen=True)
class Slider:
    """A control the chapter features: ``name`` (a parameter or initial condition), its span
    (``values``: the slider runs from their least to their largest), ``unit`` shown and ``scale``
    (SI units per shown unit, :data:`DEG` for degrees), the value it starts at (``default``,
    shown unit; None: the model's), its ``label`` and its symbol in math (``tex``)."""

    name: str
    values: tuple
    unit: str = ""
    scale: float = 1.0
    default: float | None = None
    label: str | None = None
    tex: str | None = None


@dataclass(frozen=True)
class Series:
    """A plotted quantity: ``t``, a state, an output or ``energy``, shown as ``label`` (with its
    unit), its SI value divided by ``scale``."""

    name: str
    label: str
    scale: float = 1.0


@dataclass(frozen=True)
class Sweep:
    """Runs overlaid, one per value of the control ``name`` (shown unit), the rest as set."""

    name: str
    values: tuple
    label: str = ""


@dataclass(frozen=True)
class StabilityMap:
    """The largest real part of the linearization's eigenvalues (jac at the zero state) over
    the spans of two controls, ``nx`` by ``ny`` points, the rest as set."""

    x: str
    y: str
    nx: int = 40
    ny: int = 30
    x_span: tuple | None = None  # shown unit; None: the control's slider span
    y_span: tuple | None = None


@dataclass(frozen=True)
class Spec:
    """One model's live explorer (see the module docstring): the featured controls, the plots
    (tuples of series: x, then one or more y on the same axes), the run length ``t_end`` (s),
    the samples per run."""

    model_id: str
    sliders: tuple
    plots: tuple
    t_end: float
    n_points: int = 401
    note: str = ""
    fixed: dict = field(default_factory=dict)  # other starting values (SI)
    sweep: Sweep | None = None
    stability: StabilityMap | None = None


#: the time axis
TIME = Series("t", "t (s)")


def in_degrees(name, label):
    """An angle (or rate) plotted in degrees."""
    return Series(name, f"{label} (deg)", DEG)


def in_si(name, label, unit):
    """A quantity plotted in its SI unit."""
    return Series(name, f"{label} ({unit})" if unit else label)


# --- the controls ------------------------------------------------------------------------------

def _state_of(model, name):
    """The state an initial condition sets (``theta0`` -> ``theta``), else None."""
    if name in model.initial_info and name.endswith("0") and name[:-1] in model.states:
        return name[:-1]
    return None


def _shown(model, name, info):
    """(unit, scale) a control is shown in: degrees for an angle whose state the chapter shows
    in degrees, else its SI unit."""
    state = _state_of(model, name) or name
    shown = model.display.get(state)
    if info.unit in IN_DEGREES and shown is not None and shown.unit.startswith("deg"):
        return IN_DEGREES[info.unit], DEG
    return info.unit, 1.0


def _span(model, name, info, start):
    """The slider's span (SI): the model's sample range of the quantity, else its declared
    range when finite, else around its start value; always inside the valid range."""
    state = _state_of(model, name) or name
    if state in model.sample_ranges:
        lo, hi = model.sample_ranges[state]
    elif math.isfinite(info.low) and math.isfinite(info.high):
        lo, hi = info.low, info.high
    elif start > 0:
        lo, hi = start / 4.0, start * 4.0
    elif start < 0:
        lo, hi = start * 4.0, start / 4.0
    else:
        lo, hi = -1.0, 1.0
    lo, hi = min(lo, start), max(hi, start)
    if math.isfinite(info.low):
        lo = max(lo, info.low if not info.strict_low else info.low + 1e-3 * (hi - info.low))
    if math.isfinite(info.high):
        hi = min(hi, info.high if not info.strict_high else info.high - 1e-3 * (info.high - lo))
    return float(lo), float(hi)


def _step(lo, hi):
    """A round step giving about 200 positions over the span."""
    raw = (hi - lo) / 200.0
    if not raw > 0:
        return 1.0
    ten = 10.0 ** math.floor(math.log10(raw))
    return next(m * ten for m in (1, 2, 5, 10) if m * ten >= raw)


def _bound(x, scale):
    return None if not math.isfinite(x) else x / scale


def controls(model, spec: Spec) -> list[dict]:
    """Every parameter and initial condition of ``model`` as a control (the featured ones
    first, in the chapter's order): its shown unit and scale, slider span, step, valid range
    (shown unit; None: unbounded) and start value."""
    infos = {**{n: ("param", p) for n, p in model.param_info.items()},
             **{n: ("initial", p) for n, p in model.initial_info.items()}}
    featured = {s.name: s for s in spec.sliders}
    for name in [*featured, *spec.fixed]:
        if name not in infos:
            raise ParameterError(f"{spec.model_id}: {name!r} is not a parameter or initial "
                                 f"condition; valid: {', '.join(infos)}")
    out = []
    for name in [*featured, *(n for n in infos if n not in featured)]:
        kind, info = infos[name]
        s = featured.get(name)
        unit, scale = (s.unit, s.scale) if s else _shown(model, name, info)
        start = spec.fixed.get(name, info.default)
        if s and s.default is not None:
            start = s.default * scale
        info.check(start)
        if s:
            lo, hi = min(s.values) * scale, max(s.values) * scale
        else:
            lo, hi = _span(model, name, info, start)
        lo, hi = lo / scale, hi / scale
        out.append({
            "name": name, "kind": kind, "label": (s.label if s and s.label else name),
            "meaning": info.meaning, "unit": unit, "scale": scale,
            "min": lo, "max": hi, "step": _step(lo, hi),
            "low": _bound(info.low, scale), "high": _bound(info.high, scale),
            "strictLow": info.strict_low, "strictHigh": info.strict_high,
            "default": start / scale, "range": info.range_text(1.0 / scale, unit),
            "featured": s is not None,
        })
    return out


def _series(s: Series) -> dict:
    return {"name": s.name, "label": s.label, "scale": s.scale}


def spec_json(model, spec: Spec) -> dict:
    """What the page holds for the explorer (the UI's spec, see ``eme121-live.js``)."""
    known = {"t", "energy", *model.states, *model.output_names}
    for pair in spec.plots:
        for s in pair:
            if s.name not in known:
                raise ParameterError(f"{spec.model_id}: plotted {s.name!r} is not t, energy, a "
                                     f"state or an output; valid: {', '.join(sorted(known))}")
    if not (isinstance(spec.n_points, int) and 2 <= spec.n_points <= MAX_SAMPLES):
        raise ParameterError(f"{spec.model_id}: n_points must be an integer in [2, "
                             f"{MAX_SAMPLES}], got {spec.n_points!r}")
    ctrl = controls(model, spec)
    by_name = {c["name"]: c for c in ctrl}
    data = {
        "id": spec.model_id, "models": [spec.model_id], "title": model.title,
        "controls": ctrl,
        "tEnd": {"default": spec.t_end, "min": spec.t_end / 20.0, "max": spec.t_end * 4.0,
                 "step": _step(spec.t_end / 20.0, spec.t_end * 4.0)},
        "nSamples": spec.n_points, "budget": BUDGET,
        "plots": [{"x": _series(x), "ys": [_series(y) for y in ys]} for x, *ys in spec.plots],
        "note": spec.note, "sweep": None, "map": None,
    }
    if spec.sweep is not None:
        if spec.sweep.name not in by_name:
            raise ParameterError(f"{spec.model_id}: the sweep's {spec.sweep.name!r} is not a control")
        data["sweep"] = {"name": spec.sweep.name, "values": [float(v) for v in spec.sweep.values],
                         "label": spec.sweep.label or by_name[spec.sweep.name]["label"]}
    if spec.stability is not None:
        m = spec.stability
        axes = {}
        for key, name, span in (("x", m.x, m.x_span), ("y", m.y, m.y_span)):
            if name not in by_name:
                raise ParameterError(f"{spec.model_id}: the stability map's {name!r} is not a control")
            c = by_name[name]
            lo, hi = span or (c["min"], c["max"])
            axes[key] = {"name": name, "label": c["label"], "unit": c["unit"], "min": lo, "max": hi}
        data["map"] = {**axes, "nx": m.nx, "ny": m.ny, "what": "growth"}
    return data


# --- the page's HTML and the PDF's still ---------------------------------------------------------

#: what a page without the site's scripts says (a notebook front end, an unbuilt page)
OFFSITE = ("This live explorer runs the model in the pages of the web edition (built with "
           "make book); in Jupyter, use the kernel explorer below (make lab).")


class LiveExplorer(WebOnly):
    """The explorer's HTML on the site, a still of its starting run in the PDF (PNG), one
    sentence in plain text; ``spec`` and ``data`` (what the page holds) for tests."""

    def __init__(self, model, spec: Spec):
        self.model, self.spec = model, spec
        self.data = spec_json(model, spec)
        featured = ", ".join(c["label"] for c in self.data["controls"] if c["featured"])
        n = len(self.data["controls"])
        note = (f"The web edition has a live explorer here: the model runs in the page, with all "
                f"{n} parameters and initial conditions as sliders and number boxes"
                f"{' (' + featured + ' first)' if featured else ''}, the run length, plots and "
                f"the animated mechanism.")
        super().__init__(self._page_html(), note)

    def _page_html(self) -> str:
        ident = html.escape(self.spec.model_id, quote=True)
        payload = json.dumps(self.data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
        models = html.escape(" ".join(self.data["models"]), quote=True)
        return (f'<div class="eme121-live" data-live="{ident}" data-models="{models}">'
                f'<p class="eme121-live-offsite"><em>{html.escape(OFFSITE)}</em></p>'
                f'<script type="application/json" class="eme121-live-spec">{payload}</script>'
                f'</div>')

    def start_values(self) -> tuple[dict, dict]:
        """(params, initial) the explorer starts with, SI."""
        params, initial = {}, {}
        for c in self.data["controls"]:
            (params if c["kind"] == "param" else initial)[c["name"]] = c["default"] * c["scale"]
        return params, initial

    def still(self):
        """The starting run's plots and the mechanism at its start, as a matplotlib figure."""
        import matplotlib.pyplot as plt

        from ..simulation.driver import simulate

        params, initial = self.start_values()
        run = simulate(self.model, self.spec.t_end, params=params, initial=initial,
                       on_limit="stop", n_points=self.spec.n_points, method="DOP853")
        n = len(self.spec.plots)
        fig, axes = plt.subplots(1, n, figsize=(3.3 * n, 2.6), squeeze=False)
        for ax, (xs, *ys) in zip(axes[0], self.spec.plots):
            for y in ys:
                ax.plot(_values(run, xs), _values(run, y), lw=1.2, label=y.label)
            ax.set_xlabel(xs.label)
            ax.set_ylabel(", ".join(dict.fromkeys(y.label for y in ys)), fontsize=8)
            if len(ys) > 1:
                ax.legend(fontsize=7)
            ax.grid(alpha=0.3)
        status = "completed" if run.status == "completed" else f"stopped: {run.status}"
        fig.suptitle(f"Live explorer (web edition), its starting run: {self.model.title}, "
                     f"{self.spec.t_end:g} s, {status}", fontsize=9)
        fig.tight_layout()
        return fig

    def _repr_png_(self):
        import io

        import matplotlib.pyplot as plt

        fig = self.still()
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        plt.close(fig)
        return buf.getvalue()


def _values(run, s: Series):
    return run[s.name] / s.scale


def live_explorer(model, spec: Spec) -> LiveExplorer:
    """The live explorer of ``model`` that ``spec`` describes."""
    return LiveExplorer(model, spec)
