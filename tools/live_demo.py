"""A standalone page folder of live explorers, for developing eme121-live.js and for its browser
tests: ``python tools/live_demo.py OUT [--spec FILE]... [--models DIR] [--demo IDS]... [--link]
[--sketches]``.

OUT gets ``static/`` (uPlot from node_modules, the integrator's three scripts, eme121-live.js and
.css), ``models/`` (the model modules), one page ``<id>.html`` per explorer and ``index.html``
holding all of them (one script serves every explorer of a page). Every url is relative, so the
pages open from ``file://``. The page's HTML is the site's (``eme121.web.live`` writes the same
``<div class="eme121-live" data-live=ID>``).

- ``--spec FILE``: a spec JSON (one object, or a list of them) as the site writes it.
- ``--site IDS``: the site's own specs (the chapters' ``EXPLORERS``, :mod:`eme121.web.live`) of
  the comma-separated model ids.
- ``--demo IDS``: a spec built here from the model modules' own tables (``--demo lab1 --demo
  lab5_noslip,lab5_slip``: the ids of one explorer's models). With none of the three, the
  three demo explorers lab1, lab3 and lab5 (two models in one explorer, a sweep and a map).
- ``--models DIR``: the model modules (``<id>.js``); default: generated into OUT/models by
  :func:`eme121.web.models.write_all` (slow the first time: it builds the numeric forms).
- ``--link``: symlink the static scripts instead of copying them (edit and reload).
- ``--sketches``: give a model whose module has no sketch yet a hand-written stand-in drawing
  (lab1, lab3, lab5's two), so that the animation can be seen before the real sketches land.

Where the integrator (eme121-run.js, eme121-dop853.js) is not written yet, a stand-in
eme121-run.js (fixed-step RK4, the same result shape) takes its place; the page says so.

Python use: ``write(out, specs=None, models_dir=None, ...) -> list[Path]`` (the pages).
"""
from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STATIC = ROOT / "src" / "eme121" / "sphinxext" / "static"
UPLOT = ROOT / "node_modules" / "uplot" / "dist"
TABLEAU_BUILT = ROOT / "_build" / "eme121-js" / "eme121-dop853-tableau.js"
RUN_FILES = ("eme121-dop853-tableau.js", "eme121-dop853.js", "eme121-run.js")
DEMOS = (("lab1",), ("lab3",), ("lab5_noslip", "lab5_slip"))

GREEK = {"theta": "θ", "omega": "ω", "alpha": "α", "delta": "δ", "zeta": "ζ", "tau": "τ",
         "phi": "φ", "psi": "ψ", "beta": "β", "gamma": "γ", "mu": "μ", "lambda": "λ"}
DEG = math.pi / 180


# ---------------------------------------------------------------------------- demo specs

def module_table(path: Path) -> dict:
    """The TABLE of a generated model module (its JSON line)."""
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("const TABLE = "):
            return json.loads(line[len("const TABLE = "):].rstrip().rstrip(";"))
    raise ValueError(f"{path}: no 'const TABLE = ...' line (not a generated model module?)")


def _label(name: str) -> str:
    base, sub = (name[:-1], "₀") if name.endswith("0") else (name, "")
    dot = base.endswith("_dot")
    base = base[:-4] if dot else base
    parts = base.split("_")
    parts[0] = GREEK.get(parts[0], parts[0])
    text = parts[0] + ("_" + "_".join(parts[1:]) if parts[1:] else "")
    return text + ("'" if dot else "") + sub


def _nice(x: float) -> float:
    """1, 2 or 5 times a power of ten, at most x."""
    if x <= 0 or not math.isfinite(x):
        return 1.0
    e = math.floor(math.log10(x))
    for f in (5, 2, 1):
        if f * 10 ** e <= x:
            return float(f * 10 ** e)
    return float(10 ** e)


def _bound_text(low, high, strict_low, strict_high, unit):
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    text = ("(" if strict_low or low is None else "[") + f"{lo}, {hi}" + \
        (")" if strict_high or high is None else "]")
    return f"{text} {unit}".rstrip()


def control(row: dict, kind: str, ranges: dict) -> dict:
    """A spec control for a parameter or initial-condition row of a module table: angles in
    degrees, the slider over the module's sample range where it has one, else around the
    default, inside the valid range."""
    unit, scale = row["unit"], 1.0
    if unit == "rad":
        unit, scale = "deg", DEG
    low = None if row["low"] is None else row["low"] / scale
    high = None if row["high"] is None else row["high"] / scale
    default = row["default"] / scale
    span = ranges.get(row["name"]) or ranges.get(row.get("state", ""))
    if span and span[0] <= row["default"] <= span[1]:
        lo, hi = span[0] / scale, span[1] / scale
    elif default > 0:
        lo, hi = default / 4, default * 4
    elif default < 0:
        lo, hi = default * 4, default / 4
    else:
        lo, hi = -1.0, 1.0
    if unit == "deg" and (row.get("state") or "theta" in row["name"]):
        lo, hi = max(lo, -180.0), min(hi, 180.0)
    if low is not None:
        lo = max(lo, low)
    if high is not None:
        hi = min(hi, high)
    step = _nice((hi - lo) / 200)
    lo2, hi2 = math.ceil(lo / step - 1e-9) * step, math.floor(hi / step + 1e-9) * step
    lo, hi = (lo2 if lo2 <= default else lo), (hi2 if hi2 >= default else hi)
    return {"name": row["name"], "kind": kind, "label": _label(row["name"]),
            "meaning": row["meaning"], "unit": unit, "scale": scale,
            "min": round(lo, 12), "max": round(hi, 12), "step": step,
            "low": low, "high": high, "strictLow": row["strictLow"],
            "strictHigh": row["strictHigh"], "default": default,
            "range": _bound_text(low, high, row["strictLow"], row["strictHigh"], unit)}


def _axis(name: str, tables: list[dict]) -> dict:
    unit = next((t["units"].get(name) for t in tables if name in t["units"]), "")
    scale = 1.0
    if unit == "rad" and name != "energy":
        unit, scale = "deg", DEG
    label = "energy" if name == "energy" else _label(name)
    return {"name": name, "label": f"{label} ({unit})" if unit else label, "scale": scale}


# the demo explorers' plots (x, then one or more y on the same axes); another model gets its
# first two states and its energy against t
DEMO_PLOTS = {
    "lab1": [("t", "theta"), ("t", "r"), ("x", "y"), ("t", "x", "y"), ("t", "energy")],
    "lab3": [("t", "theta_dot"), ("t", "F_piston"), ("t", "tau"), ("t", "energy")],
    "lab5_noslip": [("t", "theta"), ("t", "delta"), ("t", "hitch_force"), ("theta", "r")],
}


def demo_spec(ids, tables: dict) -> dict:
    """A spec for the explorer of the models ``ids`` from their module tables (the union of
    their controls, the first model's row winning)."""
    tabs = [tables[i] for i in ids]
    controls, seen = [], set()
    for kind, key in (("param", "params"), ("initial", "initial")):
        for t in tabs:
            for row in t[key]:
                if row["name"] not in seen:
                    seen.add(row["name"])
                    controls.append(control(row, kind, t.get("sampleRanges", {})))
    first = tabs[0]
    pairs = DEMO_PLOTS.get(ids[0]) or [("t", s) for s in first["states"][:2]] + \
        ([("t", "energy")] if first["hasEnergy"] else [])
    spec = {"id": ids[0].split("_")[0] if len(ids) > 1 else ids[0], "models": list(ids),
            "controls": controls,
            "tEnd": {"default": 10, "min": 0.5, "max": 60, "step": 0.5},
            "nSamples": 401, "budget": 400000,
            "plots": [{"x": _axis(x, tabs), "ys": [_axis(y, tabs) for y in ys]} for x, *ys in pairs],
            "note": "", "sweep": None, "map": None}
    names = {c["name"]: c for c in controls}
    if ids[0].startswith("lab5") and "gain" in names and "U" in names:
        spec["sweep"] = {"name": "gain", "values": [0.8, 0.9, 1.0, 1.1, 1.2],
                         "label": "I/(m a b)"}
        gain = dict(names["gain"], min=0.2, max=2.0, step=0.01)
        names["gain"].update(min=0.2, max=2.0, step=0.01)
        spec["map"] = {"x": names["U"], "y": gain, "nx": 40, "ny": 30, "what": "growth"}
        spec["note"] = ("The trailer's sway: both models from the same controls; the thin "
                        "lines rerun them at the other yaw inertias, the map shows where the "
                        "straight run is stable.")
    return spec


def site_specs(ids) -> list[dict]:
    """The site's specs of the explorers of the models ``ids`` (their chapters' choice)."""
    sys.path.insert(0, str(ROOT / "src"))
    from eme121.notebook.explorers import live_explorer
    return [live_explorer(i).data for i in ids]


# ---------------------------------------------------------------------------- the page

PAGE = """<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<link rel="stylesheet" href="static/uPlot.min.css">
<link rel="stylesheet" href="static/eme121-live.css">
<style>
  body {{ font-family: system-ui, sans-serif; max-width: 54rem; margin: 1rem auto; padding: 0 1rem;
         color: #222; }}
  .demo-warning {{ background: #fff3cd; padding: .4rem .6rem; font-size: .9rem; }}
</style>
{scripts}
</head>
<body>
<h1>{title}</h1>
{warning}
{explorers}
</body>
</html>
"""


def explorer_html(spec: dict) -> str:
    data = json.dumps(spec, ensure_ascii=False, allow_nan=False).replace("</", "<\\/")
    return (f'<div class="eme121-live" data-live="{spec["id"]}">\n'
            '  <p class="eme121-live-offsite">This explorer runs on the site, where its '
            'scripts are.</p>\n'
            f'  <script type="application/json" class="eme121-live-spec">{data}</script>\n'
            '</div>\n')


def _place(src: Path, dst: Path, link: bool):
    dst.parent.mkdir(parents=True, exist_ok=True)
    if dst.is_symlink() or dst.exists():
        dst.unlink()
    if link:
        dst.symlink_to(src.resolve())
    else:
        shutil.copyfile(src, dst)


def _run_files(static: Path, link: bool) -> list[str]:
    """The integrator's scripts placed in ``static``; returns warnings (stand-ins used)."""
    run, dop = STATIC / "eme121-run.js", STATIC / "eme121-dop853.js"
    if not (run.is_file() and dop.is_file()):
        (static / "eme121-dop853-tableau.js").write_text("// stand-in: no integrator yet\n")
        (static / "eme121-dop853.js").write_text("// stand-in: no integrator yet\n")
        (static / "eme121-run.js").write_text(STAND_IN_RUN, encoding="utf-8")
        return ["The integrator (eme121-run.js) is not written yet: these runs use a "
                "fixed-step RK4 stand-in."]
    _place(run, static / "eme121-run.js", link)
    _place(dop, static / "eme121-dop853.js", link)
    tableau = STATIC / "eme121-dop853-tableau.js"
    if not tableau.is_file():
        tableau = TABLEAU_BUILT
    if tableau.is_file():
        _place(tableau, static / "eme121-dop853-tableau.js", link)
    else:  # generated, not committed: make it
        sys.path.insert(0, str(ROOT / "src"))
        from eme121.web import tableau as tab
        (static / "eme121-dop853-tableau.js").write_text(tab.module_text(), encoding="utf-8")
    return []


def write(out, specs=None, models_dir=None, *, demos=None, link=False, sketches=False):
    """The demo folder ``out`` for ``specs`` (a list of spec dicts; default: :func:`demo_spec`
    of ``demos``, default :data:`DEMOS`); returns the pages written, index.html last."""
    out = Path(out)
    static, models = out / "static", out / "models"
    static.mkdir(parents=True, exist_ok=True)
    models.mkdir(parents=True, exist_ok=True)
    ids = sorted({i for d in (demos or DEMOS) for i in d} if specs is None else
                 {i for s in specs for i in s["models"]})
    if models_dir is None:
        sys.path.insert(0, str(ROOT / "src"))
        from eme121.web.models import write_all
        write_all(models, ids)
    else:
        for i in ids:
            _place(Path(models_dir) / f"{i}.js", models / f"{i}.js", link)
    if specs is None:
        tables = {i: module_table(models / f"{i}.js") for i in ids}
        specs = [demo_spec(d, tables) for d in (demos or DEMOS)]
    _place(UPLOT / "uPlot.iife.min.js", static / "uPlot.iife.min.js", link)
    _place(UPLOT / "uPlot.min.css", static / "uPlot.min.css", link)
    warnings = _run_files(static, link)
    _place(STATIC / "eme121-live.js", static / "eme121-live.js", link)
    _place(STATIC / "eme121-live.css", static / "eme121-live.css", link)
    extra = []
    if sketches:
        (static / "dev-sketches.js").write_text(DEV_SKETCHES, encoding="utf-8")
        extra = ["static/dev-sketches.js"]
        warnings.append("The drawings are hand-written stand-ins (tools/live_demo.py "
                        "--sketches) for models whose module has no sketch yet.")
    warning = "".join(f'<p class="demo-warning">{w}</p>\n' for w in warnings)

    def page(name, title, group):
        used = sorted({i for s in group for i in s["models"]})
        srcs = ["static/uPlot.iife.min.js", *(f"static/{f}" for f in RUN_FILES),
                *(f"models/{i}.js" for i in used), *extra, "static/eme121-live.js"]
        scripts = "\n".join(f'<script defer src="{s}"></script>' for s in srcs)
        body = "\n".join(explorer_html(s) for s in group)
        path = out / name
        path.write_text(PAGE.format(title=title, scripts=scripts, warning=warning,
                                    explorers=body), encoding="utf-8")
        return path

    pages = [page(f"{s['id']}.html", f"Live explorer: {s['id']}", [s]) for s in specs]
    pages.append(page("index.html", "Live explorers", specs))
    (out / "specs.json").write_text(json.dumps(specs, indent=1, ensure_ascii=False),
                                    encoding="utf-8")
    return pages


# ---------------------------------------------------------------------------- stand-ins

STAND_IN_RUN = r"""// STAND-IN for eme121-run.js (tools/live_demo.py): fixed-step RK4 with the real API's
// result shape, until the integrator lands. Not for the site.
(function (root) {
  "use strict";
  function rows(model) { return model.params.concat(model.initial); }
  function check(row, v) {
    const lo = row.low == null ? -Infinity : row.low, hi = row.high == null ? Infinity : row.high;
    return typeof v === "number" && isFinite(v) &&
      (row.strictLow ? v > lo : v >= lo) && (row.strictHigh ? v < hi : v <= hi);
  }
  function simulate(model, values, tEnd, opts) {
    opts = opts || {};
    const t0 = performance.now(), n = opts.nSamples || 201, budget = opts.maxEvaluations || 3e6;
    const all = rows(model), byName = {};
    all.forEach((r) => { byName[r.name] = r; });
    for (const k in values) {
      const r = byName[k];
      if (!r) return {status: "error", message: "unknown parameter " + k};
      if (!check(r, values[k])) return {status: "error",
        message: k + " (" + r.meaning + ") must be in " + r.range + ", got " + values[k]};
    }
    const p = new Float64Array(model.params.length);
    model.params.forEach((r, i) => { p[i] = r.name in values ? values[r.name] : r.default; });
    const ns = model.states.length, y = new Float64Array(ns);
    model.initial.forEach((r) => { y[model.states.indexOf(r.state)] = r.name in values ? values[r.name] : r.default; });
    const nm = model.checks.length, g = new Float64Array(nm), g1 = new Float64Array(nm);
    const k1 = new Float64Array(ns), k2 = new Float64Array(ns), k3 = new Float64Array(ns),
      k4 = new Float64Array(ns), w = new Float64Array(ns);
    const sub = 10, h = tEnd / (n - 1) / sub;
    const T = [0], Y = [Float64Array.from(y)], P = [];
    let t = 0, status = "completed", nfev = 0, pending = model.checks.map((c) => c.kind === "switch");
    const segments = [{t0: 0, t1: tEnd, params: Float64Array.from(p)}];
    model.margins(t, y, p, g);
    outer: for (let i = 1; i < n; i++) {
      for (let s = 0; s < sub; s++) {
        model.rhs(t, y, p, k1);
        for (let j = 0; j < ns; j++) w[j] = y[j] + h / 2 * k1[j];
        model.rhs(t + h / 2, w, p, k2);
        for (let j = 0; j < ns; j++) w[j] = y[j] + h / 2 * k2[j];
        model.rhs(t + h / 2, w, p, k3);
        for (let j = 0; j < ns; j++) w[j] = y[j] + h * k3[j];
        model.rhs(t + h, w, p, k4);
        nfev += 4;
        for (let j = 0; j < ns; j++) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        t += h;
        model.margins(t, y, p, g1);
        for (let c = 0; c < nm; c++) {
          const ck = model.checks[c];
          const crossed = ck.kind === "switch" ? pending[c] && g[c] < 0 && g1[c] >= 0 : g1[c] < 0 && g[c] >= 0;
          if (!crossed) continue;
          if (ck.kind === "switch") {
            pending[c] = false;
            const set = model.switches[ck.name];
            model.params.forEach((r, q) => { if (r.name in set) p[q] = set[r.name]; });
            segments[segments.length - 1].t1 = t;
            segments.push({t0: t, t1: tEnd, params: Float64Array.from(p)});
          } else {
            status = (ck.kind === "limit" ? "limit:" : "condition:") + ck.name;
            segments[segments.length - 1].t1 = t;
            T.push(t); Y.push(Float64Array.from(y));
            break outer;
          }
        }
        g.set(g1);
        if (nfev > budget || !y.every(isFinite)) { status = "failed"; break outer; }
      }
      T.push(t); Y.push(Float64Array.from(y));
    }
    const tStop = T[T.length - 1], m = T.length;
    const res = {t: new Float64Array(m), states: {}, outputs: {}, energy: model.energy ? new Float64Array(m) : null,
      status, message: status === "failed" ? "the stand-in failed at t = " + tStop : "", tStop, nfev, segments, ms: 0};
    model.states.forEach((s) => { res.states[s] = new Float64Array(m); });
    model.outputs.forEach((s) => { res.outputs[s] = new Float64Array(m); });
    const o = new Float64Array(model.outputs.length);
    for (let i = 0; i < m; i++) {
      res.t[i] = T[i];
      const seg = segments.find((sg) => sg.t1 >= T[i] - 1e-12) || segments[segments.length - 1];
      model.states.forEach((s, j) => { res.states[s][i] = Y[i][j]; });
      model.outputs(T[i], Y[i], seg.params, o);
      model.outputs.forEach((s, j) => { res.outputs[s][i] = o[j]; });
      if (res.energy) res.energy[i] = model.energy(T[i], Y[i], seg.params);
    }
    res.ms = performance.now() - t0;
    return res;
  }
  root.eme121 = Object.assign(root.eme121 || {}, {simulate, standIn: true});
})(typeof self !== "undefined" ? self : this);
"""

# hand-written drawings for the demo models, in the layout of the real sketches (numbers
# written by geometry(t, y, p, out), primitives indexing them); used only where a module has
# none (sketch null)
DEV_SKETCHES = r"""// STAND-IN drawings (tools/live_demo.py --sketches) until the models' sketches land.
(function (M) {
  "use strict";
  if (!M) return;
  function give(id, sketch, geometry) {
    const m = M[id];
    if (m && !m.sketch) { m.sketch = sketch; m.geometry = geometry; }
  }
  // lab1: pivot (0, 1), bob (2, 3), bob radius 4, pivot radius 5, spring width 6
  give("lab1", {dim: 2, size: 7, view: null, primitives: [
    {kind: "spring", name: "spring", color: "#2c3e50", width: 1.5, a: [0, 1], b: [2, 3], coils: 12, springWidth: 6},
    {kind: "circle", name: "pivot", color: "#000000", filled: true, center: [0, 1], radius: 5},
    {kind: "circle", name: "bob", color: "#c0392b", filled: true, center: [2, 3], radius: 4}]},
    function (t, y, p, out) {
      const r = y[0], th = y[1], s = 0.08 * p[2];
      out[0] = 0; out[1] = 0; out[2] = r * Math.sin(th); out[3] = -r * Math.cos(th);
      out[4] = s; out[5] = 0.25 * s; out[6] = s;
    });
  // lab3: flywheel ring 0..49 (25 points), centre 50,51, pin 52,53, rod end 54,55, piston box 56..65,
  // spring piston end 66,67, radii 68 (pin), 69 (centre), spring width 70
  const ring = [];
  for (let i = 0; i < 25; i++) ring.push([2 * i, 2 * i + 1]);
  give("lab3", {dim: 2, size: 71, view: null, primitives: [
    {kind: "path", name: "flywheel", color: "#2c6fbb", width: 3, points: ring},
    {kind: "path", name: "crank", color: "#000000", width: 2, points: [[50, 51], [52, 53]]},
    {kind: "path", name: "rod", color: "#c0392b", width: 2.5, points: [[52, 53], [54, 55]]},
    {kind: "spring", name: "spring", color: "#27ae60", width: 1.5, a: [54, 55], b: [66, 67], coils: 6, springWidth: 70},
    {kind: "path", name: "piston", color: "#8e44ad", width: 2.5,
     points: [[56, 57], [58, 59], [60, 61], [62, 63], [64, 65]]},
    {kind: "circle", name: "pin", color: "#c0392b", filled: true, center: [52, 53], radius: 68},
    {kind: "circle", name: "centre", color: "#000000", filled: true, center: [50, 51], radius: 69}]},
    function (t, y, p, out) {
      const th = y[0], x = y[1], R = p[2], L = p[3];
      const f = R * Math.sin(th) + Math.sqrt(Math.max(L * L - R * R * Math.cos(th) ** 2, 0));
      for (let i = 0; i < 25; i++) {
        const a = 2 * Math.PI * i / 24;
        out[2 * i] = R * Math.cos(a); out[2 * i + 1] = R * Math.sin(a);
      }
      out[50] = 0; out[51] = 0; out[52] = R * Math.sin(th); out[53] = R * Math.cos(th); out[54] = f; out[55] = 0;
      const px = f + 0.35 * R + (x - f), h = R / 3;
      const box = [px, -h, px + 0.5 * R, -h, px + 0.5 * R, h, px, h, px, -h];
      for (let i = 0; i < 10; i++) out[56 + i] = box[i];
      out[66] = px; out[67] = 0; out[68] = 0.06 * R; out[69] = 0.04 * R; out[70] = 0.1 * R;
    });
  // lab5: car box 0..9, trailer box 10..19, drawbar 20..23, axle 24..27, spring bracket 28,29,
  // hitch 30,31, G 32,33, radii 34, 35, spring width 36
  function trailer(theta, delta, L, ab, out) {
    const b = L / (1 + ab), a = L - b, c = Math.cos(theta), s = Math.sin(theta), w = 0.8;
    const hx = 0, hy = -delta, gx = hx - a * c, gy = hy - a * s;
    const put = (i, u, v) => { out[i] = gx + c * u - s * v; out[i + 1] = gy + s * u + c * v; };
    const car = [0.3, -0.9, 4.5, -0.9, 4.5, 0.9, 0.3, 0.9, 0.3, -0.9];
    for (let i = 0; i < 10; i++) out[i] = car[i];
    const box = [[-b - 0.4, -w], [a - 0.3, -w], [a - 0.3, w], [-b - 0.4, w], [-b - 0.4, -w]];
    box.forEach((q, k) => put(10 + 2 * k, q[0], q[1]));
    put(20, a - 0.3, 0); out[22] = hx; out[23] = hy;
    put(24, -b, -w - 0.1); put(26, -b, w + 0.1);
    out[28] = 0; out[29] = 0.8; out[30] = hx; out[31] = hy; out[32] = gx; out[33] = gy;
    out[34] = 0.08; out[35] = 0.06; out[36] = 0.15;
  }
  const trailerSketch = {dim: 2, size: 37, view: null, primitives: [
    {kind: "path", name: "car", color: "#7f8c8d", width: 2, points: [[0, 1], [2, 3], [4, 5], [6, 7], [8, 9]]},
    {kind: "path", name: "trailer", color: "#2c3e50", width: 2,
     points: [[10, 11], [12, 13], [14, 15], [16, 17], [18, 19]]},
    {kind: "path", name: "drawbar", color: "#2c3e50", width: 2, points: [[20, 21], [22, 23]]},
    {kind: "path", name: "axle", color: "#c0392b", width: 3, points: [[24, 25], [26, 27]]},
    {kind: "spring", name: "hitch_spring", color: "#27ae60", width: 1.5, a: [28, 29], b: [30, 31], coils: 6,
     springWidth: 36},
    {kind: "circle", name: "G", color: "#000000", filled: true, center: [32, 33], radius: 34},
    {kind: "circle", name: "hitch", color: "#27ae60", filled: true, center: [30, 31], radius: 35}]};
  give("lab5_noslip", trailerSketch, (t, y, p, out) => trailer(y[1], y[2], p[2], p[3], out));
  give("lab5_slip", trailerSketch, (t, y, p, out) => trailer(y[2], y[3], p[2], p[3], out));
})(typeof self !== "undefined" ? self.eme121Models : undefined);
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--spec", action="append", type=Path, default=[],
                    help="a spec JSON file (an object or a list); repeatable")
    ap.add_argument("--site", action="append", default=[],
                    help="comma-separated model ids: the site's specs of their explorers")
    ap.add_argument("--demo", action="append", default=[],
                    help="comma-separated model ids of one demo explorer; repeatable")
    ap.add_argument("--models", type=Path, help="folder of the model modules <id>.js")
    ap.add_argument("--link", action="store_true", help="symlink the static scripts")
    ap.add_argument("--sketches", action="store_true",
                    help="stand-in drawings for models without a sketch")
    args = ap.parse_args(argv)
    specs = None
    if args.spec:
        specs = []
        for f in args.spec:
            data = json.loads(f.read_text(encoding="utf-8"))
            specs.extend(data if isinstance(data, list) else [data])
    if args.site:
        specs = (specs or []) + site_specs([i for s in args.site for i in s.split(",")])
    demos = [tuple(d.split(",")) for d in args.demo] or None
    for p in write(args.out, specs, args.models, demos=demos, link=args.link,
                   sketches=args.sketches):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
