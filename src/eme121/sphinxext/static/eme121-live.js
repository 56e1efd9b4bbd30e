// eme121-live.js: the live explorers of a page (one copy, deferred, serves them all). Each is a
// <div class="eme121-live" data-live=ID> (eme121.web.live) holding its spec (JSON, in a script
// .eme121-live-spec); this builds the controls, runs the models (window.eme121Models) with
// eme121.simulate (eme121-run.js), draws the plots (uPlot), the mechanism (model.sketch), the
// sweep and the stability map.
//
// Page contract: window.eme121Live[id], once this has run: controls() (the control names; set and
// move take "tEnd" too), ready() (the first run drawn), set(name, shownValue) (the number box,
// committed as by Enter) and move(name, steps) (whole slider steps, an input event): Promises of
// {ms, status} once redrawn (ms: the event to the animation frame after uPlot's setData), or
// {ms: null, status: "invalid", message} (nothing run); result() ({modelId: last result}),
// status() (the status line), frame(), time(), seek(i), play(), pause(), playing(), timings()
// (every input's ms), idle() (a Promise: the sweep and the map, run once the controls rest, done).
(function (root, factory) {
  const lib = factory(root);
  if (typeof module === "object" && module.exports) module.exports = lib;
  else if (root.document) lib.start();
})(typeof self !== "undefined" ? self : this, function (root) {
  "use strict";
  const abs = Math.abs, min = Math.min, max = Math.max;

  // ---------------------------------------------------------------- numbers and words
  const fmt = (x, d) => {
    if (x == null || !isFinite(x)) return String(x);
    if (x === 0) return "0";
    if (abs(x) >= 1e6 || abs(x) < 1e-4) return x.toExponential((d || 4) - 1).replace(/\.?0+e/, "e");
    return String(parseFloat(x.toPrecision(d || 4)));
  };
  const parse = (s) => (String(s).trim() === "" ? NaN : Number(String(s).trim().replace(/\u2212/g, "-")));
  const GREEK = {theta: "θ", omega: "ω", alpha: "α", delta: "δ", zeta: "ζ", tau: "τ", phi: "φ",
    psi: "ψ", beta: "β", gamma: "γ", mu: "μ", lambda: "λ", sigma: "σ", epsilon: "ε"};
  // an expression or a name as a reader writes it: Abs(alpha_t) -> |α_t|, theta_dot -> θ'
  const words = (s) => String(s).replace(/Abs\(([^()]*)\)/g, "|$1|").replace(/\*\*/g, "^")
    .replace(/\b([A-Za-z]+)((?:_[A-Za-z0-9]+)*)\b/g, (all, head, tail) => {
      const dot = /_dot$/.test(tail);
      return (GREEK[head] || head) + (dot ? tail.slice(0, -4) + "'" : tail);
    });

  // ---------------------------------------------------------------- eigenvalues
  // The eigenvalues {re, im} of a real n x n matrix (row-major): balanced, reduced to Hessenberg
  // form by elimination, then Francis double-shift QR (Numerical Recipes' balanc, elmhes, hqr).
  // NaN where the QR did not converge.
  function eigenvalues(flat, n) {
    const a = [], sign = (x, y) => (y >= 0 ? abs(x) : -abs(x));
    let i, j, k, l, m, t;
    for (i = 0; i < n; i++) a.push(Array.from(flat.slice(i * n, i * n + n)));
    for (let done = false; !done;) {  // balance
      done = true;
      for (i = 0; i < n; i++) {
        let r = 0, c = 0, f = 1;
        for (j = 0; j < n; j++) if (j !== i) { c += abs(a[j][i]); r += abs(a[i][j]); }
        if (!c || !r || !isFinite(c + r)) continue;
        const s = c + r;
        while (c < r / 2) { f *= 2; c *= 4; }
        while (c > r * 2) { f /= 2; c /= 4; }
        if ((c + r) / f < 0.95 * s) {
          done = false;
          for (j = 0; j < n; j++) { a[i][j] /= f; a[j][i] *= f; }
        }
      }
    }
    for (m = 1; m < n - 1; m++) {  // Hessenberg
      let x = 0;
      for (i = m, j = m; j < n; j++) if (abs(a[j][m - 1]) > abs(x)) { x = a[j][m - 1]; i = j; }
      if (i !== m) {
        for (j = m - 1; j < n; j++) { t = a[i][j]; a[i][j] = a[m][j]; a[m][j] = t; }
        for (j = 0; j < n; j++) { t = a[j][i]; a[j][i] = a[j][m]; a[j][m] = t; }
      }
      for (i = m + 1; x && i < n; i++) {
        const y = a[i][m - 1] / x;
        if (!y) continue;
        a[i][m - 1] = 0;
        for (j = m; j < n; j++) a[i][j] -= y * a[m][j];
        for (j = 0; j < n; j++) a[j][m] += y * a[j][i];
      }
    }
    const wr = new Array(n).fill(NaN), wi = new Array(n).fill(NaN);
    let anorm = 0, nn = n - 1, p = 0, q = 0, r = 0, s, w, x, y, z;
    t = 0;
    for (i = 0; i < n; i++) for (j = max(i - 1, 0); j < n; j++) anorm += abs(a[i][j]);
    while (nn >= 0) {
      let its = 0;
      do {
        for (l = nn; l > 0; l--) {
          s = abs(a[l - 1][l - 1]) + abs(a[l][l]) || anorm;
          if (abs(a[l][l - 1]) + s === s) { a[l][l - 1] = 0; break; }
        }
        x = a[nn][nn];
        if (l === nn) { wr[nn] = x + t; wi[nn--] = 0; continue; }
        y = a[nn - 1][nn - 1];
        w = a[nn][nn - 1] * a[nn - 1][nn];
        if (l === nn - 1) {  // a pair
          p = 0.5 * (y - x);
          q = p * p + w;
          z = Math.sqrt(abs(q));
          x += t;
          if (q >= 0) {
            z = p + sign(z, p);
            wr[nn - 1] = wr[nn] = x + z;
            if (z) wr[nn] = x - w / z;
            wi[nn - 1] = wi[nn] = 0;
          } else {
            wr[nn - 1] = wr[nn] = x + p;
            wi[nn - 1] = -(wi[nn] = z);
          }
          nn -= 2;
          continue;
        }
        if (its === 60 || !isFinite(x + y + w)) return {re: wr, im: wi};
        if (its === 10 || its === 20) {  // exceptional shift
          t += x;
          for (i = 0; i <= nn; i++) a[i][i] -= x;
          s = abs(a[nn][nn - 1]) + abs(a[nn - 1][nn - 2]);
          y = x = 0.75 * s;
          w = -0.4375 * s * s;
        }
        ++its;
        for (m = nn - 2; m >= l; m--) {
          z = a[m][m];
          r = x - z;
          s = y - z;
          p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
          q = a[m + 1][m + 1] - z - r - s;
          r = a[m + 2][m + 1];
          s = abs(p) + abs(q) + abs(r);
          p /= s; q /= s; r /= s;
          if (m === l || abs(a[m][m - 1]) * (abs(q) + abs(r)) + abs(p) * (abs(a[m - 1][m - 1]) + abs(z) +
            abs(a[m + 1][m + 1])) === abs(p) * (abs(a[m - 1][m - 1]) + abs(z) + abs(a[m + 1][m + 1]))) break;
        }
        for (i = m + 2; i <= nn; i++) {
          a[i][i - 2] = 0;
          if (i !== m + 2) a[i][i - 3] = 0;
        }
        for (k = m; k <= nn - 1; k++) {
          if (k !== m) {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = k !== nn - 1 ? a[k + 2][k - 1] : 0;
            if ((x = abs(p) + abs(q) + abs(r)) !== 0) { p /= x; q /= x; r /= x; }
          }
          if ((s = sign(Math.sqrt(p * p + q * q + r * r), p)) === 0) continue;
          if (k === m) { if (l !== m) a[k][k - 1] = -a[k][k - 1]; } else a[k][k - 1] = -s * x;
          p += s;
          x = p / s; y = q / s; z = r / s; q /= p; r /= p;
          for (j = k; j <= nn; j++) {
            p = a[k][j] + q * a[k + 1][j];
            if (k !== nn - 1) { p += r * a[k + 2][j]; a[k + 2][j] -= p * z; }
            a[k + 1][j] -= p * y;
            a[k][j] -= p * x;
          }
          for (i = l; i <= min(nn, k + 3); i++) {
            p = x * a[i][k] + y * a[i][k + 1];
            if (k !== nn - 1) { p += z * a[i][k + 2]; a[i][k + 2] -= p * r; }
            a[i][k + 1] -= p * q;
            a[i][k] -= p;
          }
        }
      } while (l < nn - 1);
    }
    return {re: wr, im: wi};
  }
  const growth = (flat, n) => max.apply(null, eigenvalues(flat, n).re);

  // ---------------------------------------------------------------- drawing
  // zig-zag points of a coil spring from a to b (eme121.display.geometry.spring)
  function spring(ax, ay, bx, by, coils, width, ends) {
    const dx = bx - ax, dy = by - ay, len = Math.hypot(dx, dy), ef = ends == null ? 0.1 : ends, n = 2 * coils;
    if (!len) return [[ax, ay], [bx, by]];
    const pts = [];
    for (let i = 0; i < n + 3; i++) {
      const s = i === 0 ? 0 : i === n + 2 ? 1 : ef + (1 - 2 * ef) * (i - 1) / n;
      const o = i >= 2 && i <= n ? (i % 2 ? -width / 2 : width / 2) : 0;
      pts.push([ax + (s * dx - o * dy / len), ay + (s * dy + o * dx / len)]);
    }
    return pts;
  }
  // the picture-plane point of an index pair (or triple, projected by the sketch's view) at offset o
  const point = (sk, d, o, ix) => {
    if (sk.dim !== 3) return [d[o + ix[0]], d[o + ix[1]]];
    const v = sk.view, x = d[o + ix[0]], y = d[o + ix[1]], z = d[o + ix[2]];
    return [v[0][0] * x + v[0][1] * y + v[0][2] * z, v[1][0] * x + v[1][1] * y + v[1][2] * z];
  };
  // one frame's primitives as polylines (pts) and circles [x, y, r] in the picture plane, metres
  const shapes = (sk, d, o) => sk.primitives.map((pr) => {
    if (pr.kind === "circle") return {pr, circle: point(sk, d, o, pr.center).concat([abs(d[o + pr.radius])])};
    if (pr.kind !== "spring") return {pr, pts: pr.points.map((ix) => point(sk, d, o, ix))};
    const a = point(sk, d, o, pr.a), b = point(sk, d, o, pr.b);
    return {pr, pts: spring(a[0], a[1], b[0], b[1], pr.coils || 10, abs(d[o + pr.springWidth]))};
  });

  // ---------------------------------------------------------------- the DOM
  function el(tag, cls, parent, attrs, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text != null) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  // a mechanism whose path spans more than FOLLOW times its own size is followed by the view
  const FOLLOW = 5;
  const COLORS = ["#1f5fa8", "#c0392b", "#2e8b57", "#8e44ad"], DASHES = [[], [6, 4], [2, 3], [8, 3, 2, 3]];
  const sweepColor = (j, n) => `hsl(${Math.round(265 - 215 * (n > 1 ? j / (n - 1) : 0))}, 60%, 45%)`;
  const later = (f) => (root.requestAnimationFrame ? requestAnimationFrame(f) : setTimeout(f, 16));
  const now = () => performance.now();
  const fit = (cv) => {  // a canvas's backing store to its CSS size; its 2D context in CSS pixels
    const w = cv.clientWidth, h = cv.clientHeight, dpr = root.devicePixelRatio || 1;
    if (!w || !h) return null;
    if (cv.width !== Math.round(w * dpr)) { cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); }
    const ctx = cv.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    return {ctx, w, h};
  };
  // tick labels with as many decimals as the ticks' spacing needs
  const ticks = (u, splits, ax, space, incr) => splits.map((v) => {
    if (v == null) return "";
    if (v && (abs(v) >= 1e6 || abs(v) < 1e-4)) return fmt(v, 3);
    let d = 0;
    while (d < 12 && abs(Math.round(incr * 10 ** d) - incr * 10 ** d) > 1e-6 * incr * 10 ** d) d++;
    return v.toFixed(d);
  });

  // ---------------------------------------------------------------- one explorer
  function explorer(box) {
    const spec = JSON.parse(box.querySelector(".eme121-live-spec").textContent);
    const id = spec.id, all = root.eme121Models || {}, sim = () => root.eme121 && root.eme121.simulate;
    const models = spec.models.map((m) => all[m]).filter(Boolean), missing = spec.models.filter((m) => !all[m]);
    const offsite = box.querySelector(".eme121-live-offsite");
    if (offsite) offsite.hidden = true;
    box.classList.add("is-live");
    const row = (m, name) => m.params.find((r) => r.name === name) || m.initial.find((r) => r.name === name);
    // output names: the table's list (outputNames; outputs unless the function took that name),
    // else the units' other keys, as eme121-run.js finds them
    const outNames = (m) => (Array.isArray(m.outputNames) ? m.outputNames : Array.isArray(m.outputs) ? m.outputs :
      Object.keys(m.units || {}).filter((k) => k !== "t" && k !== "energy" && !m.states.includes(k) && !row(m, k)));
    const has = (m, name) => name === "t" || (name === "energy" ? m.hasEnergy : m.states.includes(name) || outNames(m).includes(name));
    const params = (m, vals) => Float64Array.from(m.params, (r) => (r.name in vals ? vals[r.name] : r.default));
    // a segment's parameters as p (eme121-run.js gives them by name)
    const segP = (m, g) => (g.params.length != null ? g.params : params(m, g.params));
    const series = (r, name, scale) => {
      const a = name === "t" ? r.t : name === "energy" ? r.energy : r.states[name] || r.outputs[name];
      return !a || !scale || scale === 1 ? a : a.map((x) => x / scale);
    };

    // --- head, controls, status
    const head = el("div", "eme121-live-head", box);
    el("span", "eme121-live-title", head, null, "Live: " + (spec.title || models.map((m) => m.title).join(" and ")));
    if (spec.note) el("p", "eme121-live-note", head, null, spec.note);
    const grid = el("div", "eme121-live-controls", box), ctls = {}, order = [];
    const tEndSpec = Object.assign({name: "tEnd", kind: "run", label: "run length", unit: "s", scale: 1,
      meaning: "the run's length", low: 0, high: null, strictLow: true, range: "(0, inf) s"}, spec.tEnd);
    let last = null;
    spec.controls.concat([tEndSpec]).forEach((c) => {
      const key = `eme121-live-${id}-${c.name}`, aria = `${c.label}, ${c.meaning}${c.unit ? ", " + c.unit : ""}`;
      const div = el("div", "eme121-live-control" + (c.kind === "run" ? " is-run" : c.featured ? " is-featured" : ""), grid,
        {title: `${c.meaning}; valid ${c.range}; slider ${fmt(c.min)} to ${fmt(c.max)}`});
      el("label", null, div, {for: key}, c.label + (c.unit ? ` (${c.unit})` : ""));
      const slider = el("input", null, div, {type: "range", id: key, min: c.min, max: c.max, step: c.step, "aria-label": aria});
      const input = el("input", "eme121-live-box", div, {type: "text", inputmode: "decimal", "aria-label": aria + " (value)", spellcheck: "false"});
      const ctl = ctls[c.name] = {c, slider, input, div, msg: el("span", "eme121-live-msg", div, {role: "alert"}), value: c.default};
      if (c.kind !== "run") order.push(c.name);
      slider.addEventListener("input", (ev) => { ctl.value = +slider.value; show(ctl, ""); last = request(stamp(ev)); });
      input.addEventListener("change", (ev) => { last = enter(ctl, input.value, stamp(ev)); });
    });
    const tEndCtl = ctls.tEnd;
    el("button", "eme121-live-reset", tEndCtl.div, {type: "button"}, "Reset").addEventListener("click", (ev) => {
      for (const n in ctls) { ctls[n].value = ctls[n].c.default; show(ctls[n], ""); }
      last = request(stamp(ev));
    });
    const statusEl = el("p", "eme121-live-status", box, {role: "status", "aria-live": "polite"});
    const setStatus = (text, cls) => { statusEl.textContent = text; statusEl.className = "eme121-live-status " + (cls || ""); };
    const stamp = (ev) => (ev && ev.timeStamp > 0 && ev.timeStamp <= now() ? ev.timeStamp : now());

    // a control shows its value and a message (an invalid entry, a refused run)
    function show(ctl, message) {
      const c = ctl.c;
      ctl.slider.value = min(max(ctl.value, c.min), c.max);
      ctl.slider.setAttribute("aria-valuetext", `${fmt(ctl.value)} ${c.unit}`.trim());
      if (!message) ctl.input.value = fmt(ctl.value, 6);
      ctl.msg.textContent = message;
      ctl.div.classList.toggle("is-invalid", !!message);
      ctl.input.setAttribute("aria-invalid", String(!!message));
    }
    function enter(ctl, text, t0) {
      const c = ctl.c, v = parse(text), lo = c.low, hi = c.high;
      const bad = !isFinite(v) ? `${c.label}: not a number` :
        (lo != null && (c.strictLow ? v <= lo : v < lo)) || (hi != null && (c.strictHigh ? v >= hi : v > hi)) ?
          `${c.label} (${c.meaning}) must be in ${c.range}, got ${fmt(v, 6)}` : "";
      if (bad) {
        show(ctl, bad);
        setStatus(bad, "is-error");
        return Promise.resolve({ms: null, status: "invalid", message: bad});
      }
      ctl.value = v;
      show(ctl, "");
      return request(t0);
    }

    // --- the legend, the panels
    const legend = el("div", "eme121-live-legend", box), sweep = spec.sweep, sv = sweep ? sweep.values : [];
    const key = (color, dash, text) => {
      const s = el("span", "eme121-live-key", legend);
      el("span", "eme121-live-swatch" + (dash && dash.length ? " is-dashed" : ""), s).style.borderColor = color;
      s.appendChild(document.createTextNode(text));
    };
    if (models.length > 1) models.forEach((m, k) => key(COLORS[k], DASHES[k], m.title));
    if (sweep) {
      const sc = ctls[sweep.name] ? ctls[sweep.name].c : {label: sweep.name, unit: ""};
      el("span", "eme121-live-key", legend, null, `thin: ${sweep.label || sc.label} =`);
      sv.forEach((v, j) => key(sweepColor(j, sv.length), null, `${fmt(v)} ${sc.unit || ""}`.trim()));
    }
    legend.hidden = !legend.childNodes.length;
    const panels = el("div", "eme121-live-panels", box);

    // the animation: each model's frames (geometry at every sample), fixed bounds over the run
    const anim = el("figure", "eme121-live-anim", panels);
    const canvas = el("canvas", null, anim, {role: "img", "aria-label": "the mechanism at the time shown"});
    const bar = el("div", "eme121-live-play", anim);
    const playBtn = el("button", null, bar, {type: "button", "aria-label": "play"}, "▶");
    const scrub = el("input", null, bar, {type: "range", min: 0, max: 400, step: 1, value: 0, "aria-label": "animation time"});
    const clock = el("span", "eme121-live-clock", bar), caption = el("figcaption", null, anim);
    let frames = [], bounds = null, tau = 0, tMax = 0, nMax = 1, playing = false, lastTick = null;
    let centres = [], follow = 0;  // followed view: each frame's centre, the window's size (0: fixed)
    playBtn.addEventListener("click", () => (playing ? pause() : play()));
    scrub.addEventListener("input", () => { pause(); seek(+scrub.value); });

    function buildFrames() {
      const lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
      // each frame's own box too: a mechanism that travels far (lab 4's car, hundreds of feet)
      // is followed by the view, else it would be a dot in the box of its whole path
      let flo = [Infinity, Infinity], fhi = [-Infinity, -Infinity];
      const grow = (q, e) => {
        if (!isFinite(q[0] + q[1])) return;
        for (let c = 0; c < 2; c++) {
          lo[c] = min(lo[c], q[c] - e); hi[c] = max(hi[c], q[c] + e);
          flo[c] = min(flo[c], q[c] - e); fhi[c] = max(fhi[c], q[c] + e);
        }
      };
      centres = [];
      let frameSize = 0;
      frames = models.map((m, k) => {
        const r = drawn[m.id], sk = m.sketch;
        if (!sk || !m.geometry) return null;
        const n = r.t.length, N = sk.size, data = new Float64Array(n * N), y = new Float64Array(m.states.length);
        const out = new Float64Array(N), segs = (r.segments || []).map((g) => ({t1: g.t1, p: segP(m, g)}));
        for (let i = 0, si = 0; i < n; i++) {
          while (si < segs.length - 1 && segs[si].t1 < r.t[i]) si++;
          m.states.forEach((s, j) => { y[j] = r.states[s][i]; });
          out.fill(NaN);
          m.geometry(r.t[i], y, segs.length ? segs[si].p : params(m, {}), out);
          data.set(out, i * N);
          sk.primitives.forEach((pr) => {
            const o = i * N;
            if (pr.kind === "circle") grow(point(sk, data, o, pr.center), abs(data[o + pr.radius]));
            else if (pr.kind === "spring") { grow(point(sk, data, o, pr.a), 0); grow(point(sk, data, o, pr.b), 0); }
            else pr.points.forEach((ix) => grow(point(sk, data, o, ix), 0));
          });
          if (k === 0) {
            centres.push([(flo[0] + fhi[0]) / 2, (flo[1] + fhi[1]) / 2]);
            frameSize = max(frameSize, fhi[0] - flo[0], fhi[1] - flo[1]);
          }
          flo = [Infinity, Infinity]; fhi = [-Infinity, -Infinity];
        }
        return {sk, data, N, alpha: k ? 0.45 : 1};
      });
      const pad = 0.08 * max(hi[0] - lo[0], hi[1] - lo[1], 1e-9), none = frames.every((f) => !f);
      bounds = isFinite(pad) ? [lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad] : null;
      const travel = max(hi[0] - lo[0], hi[1] - lo[1]);
      follow = isFinite(frameSize) && frameSize > 0 && travel > FOLLOW * frameSize ? 1.6 * frameSize : 0;
      canvas.hidden = none;
      caption.textContent = none ? "No drawing for this model yet: the plots show the run." :
        follow ? "The view follows the mechanism (its path is far larger than itself)." : models.length < 2 ? "" :
        models.map((m, k) => (frames[k] ? m.title + (k ? " (faint)" : "") : "")).filter(Boolean).join("; ");
    }
    function drawFrame() {
      const f0 = !canvas.hidden && bounds && fit(canvas);
      if (!f0) return;
      let b = bounds;
      if (follow) {  // the view follows the mechanism: a window around the frame shown
        const c = centres[min(centres.length - 1, indexAt(drawn[models[0].id]))] || [0, 0];
        b = [c[0] - follow / 2, c[1] - follow / 2, c[0] + follow / 2, c[1] + follow / 2];
      }
      const {ctx, w, h} = f0, s = min(w / (b[2] - b[0]), h / (b[3] - b[1]));
      const ox = (w - (b[2] - b[0]) * s) / 2, oy = (h - (b[3] - b[1]) * s) / 2;
      const X = (x) => ox + (x - b[0]) * s, Y = (y) => oy + (b[3] - y) * s;
      ctx.lineJoin = ctx.lineCap = "round";
      frames.forEach((f, k) => {
        if (!f) return;
        ctx.globalAlpha = f.alpha;
        shapes(f.sk, f.data, indexAt(drawn[models[k].id]) * f.N).forEach((sh) => {
          ctx.strokeStyle = ctx.fillStyle = sh.pr.color || "#444";
          ctx.lineWidth = sh.pr.width || 1.5;
          ctx.beginPath();
          if (sh.circle) {
            ctx.arc(X(sh.circle[0]), Y(sh.circle[1]), max(sh.circle[2] * s, 1.5), 0, 2 * Math.PI);
            if (sh.pr.filled) ctx.fill(); else ctx.stroke();
          } else {
            sh.pts.forEach((p, j) => ctx[j ? "lineTo" : "moveTo"](X(p[0]), Y(p[1])));
            ctx.stroke();
          }
        });
      });
      ctx.globalAlpha = 1;
    }
    // the sample of run r at the animation's time (a run that stopped early stays at its end)
    const indexAt = (r) => {
      const n = r.t.length, T = r.t[n - 1];
      return T > 0 ? min(n - 1, max(0, Math.round(tau / T * (n - 1)))) : 0;
    };
    const speed = () => max(1, tMax / 10);  // 10 s of motion in at most 10 s
    function showTime() {
      clock.textContent = `t = ${tau.toFixed(2)} s` + (speed() > 1.001 ? ` (×${fmt(speed(), 2)})` : "");
      scrub.value = String(tMax > 0 ? Math.round(tau / tMax * (nMax - 1)) : 0);
      drawFrame();
      plots.forEach(place);
    }
    function toggle(on) {
      playing = on;
      playBtn.textContent = on ? "❚❚" : "▶";
      playBtn.setAttribute("aria-label", on ? "pause" : "play");
    }
    function play() {
      if (tau >= tMax) tau = 0;
      toggle(true);
      lastTick = null;
      later(tick);
    }
    function tick(ts) {
      if (!playing) return;
      if (lastTick != null) tau = min(tMax, tau + (ts - lastTick) / 1000 * speed());
      lastTick = ts;
      showTime();
      if (tau >= tMax) pause(); else later(tick);
    }
    const pause = () => toggle(false);
    function seek(i) {
      tau = nMax > 1 ? min(max(i, 0), nMax - 1) / (nMax - 1) * tMax : 0;
      showTime();
    }

    // the plots (x, ys: one or more y on the same axes): a series per sweep value, model and y,
    // then per model and y (the current run, on top; coloured by y where there are several)
    const plots = (spec.plots || []).map((p) => {
      const ys = p.ys || [p.y], fig = el("figure", "eme121-live-plot", panels), list = [];
      const ok = (m, y) => has(m, p.x.name) && has(m, y.name);
      sv.forEach((v, j) => models.forEach((m, k) => ys.forEach((y) => ok(m, y) && list.push({k, j, y}))));
      models.forEach((m, k) => ys.forEach((y, q) => ok(m, y) && list.push({k, j: -1, y, color: COLORS[ys.length > 1 ? q : k]})));
      const readout = el("figcaption", "eme121-live-readout", fig);
      return {p, fig, holder: fig.insertBefore(el("div"), readout), readout, isTime: p.x.name === "t", list, u: null, marks: [],
        label: ys.map((y) => y.label).filter((l, i, a) => a.indexOf(l) === i).join(", "), many: ys.length > 1};
    });
    function makePlot(pl) {
      const x = {time: false, auto: true}, cur = pl.list.filter((s) => s.j < 0);
      if (pl.isTime) x.range = () => [0, tEndCtl.value];
      pl.u = new root.uPlot({
        mode: 2, width: max(pl.fig.clientWidth, 200), height: 210, legend: {show: false},
        cursor: {drag: {x: false, y: false, setScale: false}, points: {show: false}},
        scales: {x, y: {auto: true}},
        axes: [{label: pl.p.x.label, labelSize: 20, size: 36, values: ticks}, {label: pl.label, labelSize: 20,
          values: ticks, size: (u, v) => 18 + 7.2 * max(3, ...(v || []).map((s) => s.length))}],
        series: [{}].concat(pl.list.map((s) => ({
          stroke: s.j < 0 ? s.color : sweepColor(s.j, sv.length), width: s.j < 0 ? 2 : 1,
          dash: s.j < 0 || s.k ? DASHES[s.k] : [], points: {show: false}, facets: [{scale: "x", auto: true}, {scale: "y", auto: true}]}))),
        hooks: {draw: [() => place(pl)]},
      }, plotData(pl), pl.holder);
      pl.marks = pl.isTime ? [el("div", "eme121-live-cursor", pl.u.over)] : cur.map((s) => {  // a dot per series
        const d = el("div", "eme121-live-dot", pl.u.over);
        d.style.background = s.color;
        return d;
      });
      pl.at = el("span", null, pl.readout);
      pl.values = cur.map((s) => {
        const v = el("span", "eme121-live-value", pl.readout);
        v.style.color = s.color;
        return v;
      });
    }
    const plotData = (pl) => [null].concat(pl.list.map((s) => {
      const r = s.j < 0 ? drawn[models[s.k].id] : sweepRes[s.j] && sweepRes[s.j][s.k];
      return r && r.t && r.t.length ? [series(r, pl.p.x.name, pl.p.x.scale), series(r, s.y.name, s.y.scale)] : [[], []];
    }));
    // the animation's time on a plot: the cursor (time plots) or the dots (x-y plots), the readout
    function place(pl) {
      const u = pl.u;
      let c = 0;
      if (!u) return;
      if (pl.isTime) pl.marks[0].style.transform = `translateX(${Math.round(u.valToPos(tau, "x"))}px)`;
      pl.at.textContent = `at t = ${tau.toFixed(2)} s: ${pl.isTime ? "" : pl.p.x.label + ", "}${pl.many ? "" : pl.label}`;
      pl.list.forEach((s, q) => {
        const r = drawn[models[s.k].id];
        if (s.j >= 0 || !r) return;
        const i = indexAt(r), x = u.data[q + 1][0][i], y = u.data[q + 1][1][i], d = pl.marks[c];
        if (!pl.isTime) {
          d.hidden = !isFinite(x + y);
          d.style.transform = `translate(${Math.round(u.valToPos(x, "x"))}px, ${Math.round(u.valToPos(y, "y"))}px)`;
        }
        pl.values[c++].textContent = (pl.many ? s.y.label + " " : "") + (pl.isTime ? fmt(y) : `(${fmt(x)}, ${fmt(y)})`);
      });
    }

    // the stability map: the largest Re(eig(jac(0, 0, p))) over the x/y controls' spans
    const map = spec.map, PAD = [44, 6, 6, 30];  // left, top, right, bottom (px)
    const maps = !map ? [] : models.filter((m) => m.jac && row(m, map.x.name) && row(m, map.y.name)).map((m) => {
      const fig = el("figure", "eme121-live-map", panels);
      const mp = {m, cv: el("canvas", null, fig, {role: "img", "aria-label": "stability map of " + m.title}),
        cap: el("figcaption", null, fig), grid: null, key: null};
      mp.cv.addEventListener("click", (ev) => {  // set the two controls there
        const b = mp.cv.getBoundingClientRect();
        const fx = (ev.clientX - b.left - PAD[0]) / (b.width - PAD[0] - PAD[2]), fy = 1 - (ev.clientY - b.top - PAD[1]) / (b.height - PAD[1] - PAD[3]);
        if (fx < 0 || fx > 1 || fy < 0 || fy > 1) return;
        [[map.x, fx], [map.y, fy]].forEach(([c, f]) => {
          ctls[c.name].value = +(c.min + f * (c.max - c.min)).toPrecision(4);
          show(ctls[c.name], "");
        });
        last = request(stamp(ev));
      });
      return mp;
    });
    function computeMap(mp, vals) {
      const m = mp.m, n = m.states.length, nx = map.nx || 40, ny = map.ny || 30, p = params(m, vals);
      const xi = m.params.indexOf(row(m, map.x.name)), yi = m.params.indexOf(row(m, map.y.name));
      const J = new Float64Array(n * n), y0 = new Float64Array(n), g = mp.grid = new Float64Array(nx * ny);
      mp.lo = Infinity; mp.hi = -Infinity; mp.nx = nx; mp.ny = ny;
      for (let iy = 0; iy < ny; iy++) {
        for (let ix = 0; ix < nx; ix++) {
          p[xi] = (map.x.min + (map.x.max - map.x.min) * ix / (nx - 1)) * ctls[map.x.name].c.scale;
          p[yi] = (map.y.min + (map.y.max - map.y.min) * iy / (ny - 1)) * ctls[map.y.name].c.scale;
          J.fill(0);
          m.jac(0, y0, p, J);
          const v = g[iy * nx + ix] = growth(J, n);
          if (isFinite(v)) { mp.lo = min(mp.lo, v); mp.hi = max(mp.hi, v); }
        }
      }
    }
    function drawMap(mp) {
      const f0 = mp.grid && fit(mp.cv);
      if (!f0) return;
      const {ctx, w, h} = f0, {nx, ny, grid} = mp, [L, T, R, B] = PAD, pw = w - L - R, ph = h - T - B;
      const cw = pw / (nx - 1), ch = ph / (ny - 1);
      const px = (ix) => L + ix * cw, py = (iy) => T + ph - iy * ch, G = (ix, iy) => grid[iy * nx + ix];
      for (let iy = 0; iy < ny; iy++) {
        for (let ix = 0; ix < nx; ix++) {  // white at 0, to blue (decays) or red (grows), each side to its extreme
          const v = G(ix, iy), a = Math.sqrt(min(1, abs(v) / max(abs(v < 0 ? mp.lo : mp.hi), 1e-12))), c = (b, r) => Math.round(255 - a * (255 - (v < 0 ? b : r)));
          ctx.fillStyle = isFinite(v) ? `rgb(${c(33, 178)},${c(102, 24)},${c(172, 43)})` : "#ccc";
          ctx.fillRect(px(ix) - cw / 2, py(iy) - ch / 2, cw + 0.5, ch + 0.5);
        }
      }
      ctx.strokeStyle = "#000";  // the zero contour: marching squares, linear along the edges
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      for (let iy = 0; iy < ny - 1; iy++) {
        for (let ix = 0; ix < nx - 1; ix++) {
          const c = [[ix, iy], [ix + 1, iy], [ix + 1, iy + 1], [ix, iy + 1]], cut = [];
          c.forEach((a, e) => {
            const b = c[(e + 1) % 4], ga = G(a[0], a[1]), gb = G(b[0], b[1]), f = ga / (ga - gb);
            if ((ga < 0) !== (gb < 0) && isFinite(ga + gb)) cut.push([px(a[0] + f * (b[0] - a[0])), py(a[1] + f * (b[1] - a[1]))]);
          });
          for (let q = 0; q + 1 < cut.length; q += 2) { ctx.moveTo(cut[q][0], cut[q][1]); ctx.lineTo(cut[q + 1][0], cut[q + 1][1]); }
        }
      }
      ctx.stroke();
      const text = (s, x, y, align) => { ctx.textAlign = align; ctx.fillText(s, x, y); };
      const name = (c) => c.label + (c.unit ? ` (${c.unit})` : "");
      ctx.fillStyle = "#333";
      ctx.font = "11px sans-serif";
      text(fmt(map.x.min), L, h - B + 13, "left");
      text(fmt(map.x.max), w - R, h - B + 13, "right");
      text(name(map.x), L + pw / 2, h - 4, "center");
      text(fmt(map.y.max), L / 2, T + 9, "center");
      text(fmt(map.y.min), L / 2, T + ph, "center");
      ctx.translate(12, T + ph / 2);
      ctx.rotate(-Math.PI / 2);
      text(name(map.y), 0, 0, "center");
      ctx.setTransform(root.devicePixelRatio || 1, 0, 0, root.devicePixelRatio || 1, 0, 0);
      const at = (c, n) => min(max((ctls[c.name].value - c.min) / (c.max - c.min), 0), 1) * (n - 1);
      ctx.beginPath();  // the current values
      ctx.arc(px(at(map.x, nx)), py(at(map.y, ny)), 5, 0, 2 * Math.PI);
      ctx.lineWidth = 2;
      ctx.fillStyle = "#fff";
      ctx.fill();
      ctx.stroke();
      mp.cap.textContent = `${mp.m.title}: the largest real part of the eigenvalues at rest, ${fmt(mp.lo, 3)} to ${fmt(mp.hi, 3)} 1/s ` +
        "(blue decays, red grows, black the boundary); the ring: the current values; click to set them.";
    }

    // --- running: at most one run per animation frame, the latest values winning
    let drawn = {}, lastRun = {}, sweepRes = [], sweepKey = null, busy = false, dirty = false, gen = 0,
      extrasTimer = null, ready = false, extrasDone = true;
    const waiters = [], idleWaiters = [], times = [];
    function values() {
      const v = {};
      order.forEach((n) => { v[n] = ctls[n].value * ctls[n].c.scale; });
      return v;
    }
    function run(m, vals) {
      const mine = {};
      for (const n in vals) if (row(m, n)) mine[n] = vals[n];
      try {
        return sim()(m, mine, tEndCtl.value, {nSamples: spec.nSamples || 401, maxEvaluations: spec.budget || 400000});
      } catch (e) {
        return {status: "error", message: String(e && e.message || e)};
      }
    }
    function request(t0, initial) {
      return new Promise((resolve) => {
        waiters.push({t0, resolve, initial});
        if (busy) dirty = true; else { busy = true; execute(); }
      });
    }
    function execute() {
      const served = waiters.splice(0);
      let code;
      gen++;
      clearTimeout(extrasTimer);
      try { code = runAll(); } catch (e) { code = "error"; setStatus("The explorer failed: " + e.message, "is-error"); }
      later(() => {
        const t = now();
        served.forEach((w) => {
          if (!w.initial) times.push(t - w.t0);
          w.resolve({ms: t - w.t0, status: code});
        });
        ready = true;
        if (dirty) { dirty = false; execute(); } else { busy = false; extrasDone = false; extrasTimer = setTimeout(extras, 120); }
      });
    }
    function runAll() {
      if (!sim() || missing.length) {
        setStatus(!sim() ? "The explorer's integrator (eme121-run.js) did not load." : `No model module for ${missing.join(", ")}.`, "is-error");
        return "error";
      }
      const vals = values(), res = {};
      models.forEach((m) => { res[m.id] = lastRun[m.id] = run(m, vals); });
      order.forEach((n) => { if (ctls[n].refused) { ctls[n].refused = false; show(ctls[n], ""); } });
      const bad = models.filter((m) => res[m.id].status === "error" || !res[m.id].t || !res[m.id].t.length);
      if (bad.length) {  // shown by the control it names and in the status line; the plots stay
        bad.forEach((m) => {
          const msg = res[m.id].message || "", n = blame(m, msg);
          if (n) { ctls[n].refused = true; show(ctls[n], msg); }
        });
        setStatus("Not run: " + bad.map((m) => res[m.id].message || res[m.id].status).join("; ") + " (the plots show the last run)", "is-error");
        return res[bad[0].id].status;
      }
      drawn = res;
      tMax = max.apply(null, models.map((m) => res[m.id].t[res[m.id].t.length - 1]));
      nMax = max.apply(null, models.map((m) => res[m.id].t.length));
      tau = min(tau, tMax);
      scrub.max = String(nMax - 1);
      buildFrames();
      plots.forEach((pl) => (pl.u ? pl.u.setData(plotData(pl)) : makePlot(pl)));
      showTime();
      maps.forEach(drawMap);
      const codes = models.map((m) => res[m.id].status);
      setStatus(models.map((m) => (models.length > 1 ? m.title + ": " : "") + describe(m, res[m.id])).join("; "),
        codes.includes("failed") ? "is-error" : codes.some((s) => s !== "completed") ? "is-stopped" : "is-completed");
      return codes.find((s) => s !== "completed") || "completed";
    }
    // the control a refusal names first: by its name, or an initial condition by its state's
    function blame(m, msg) {
      let best = null, at = Infinity;
      order.forEach((n) => {
        const r = m.initial.find((q) => q.name === n);
        [n, r && r.state].forEach((w) => {
          const hit = w && new RegExp(`(^|[^\\w])${w}(?![\\w])`).exec(msg);
          if (hit && hit.index < at) { at = hit.index; best = n; }
        });
      });
      return best;
    }
    function describe(m, r) {
      const s = r.status, at = `stopped at t = ${fmt(r.tStop)} s: `;
      if (s === "completed") {
        const ms = r.ms || 0, ev = r.nfev != null ? ` (${r.nfev.toLocaleString("en-US")} evaluations)` : "";
        return `completed: ${fmt(r.tStop)} s in ${ms < 10 ? ms.toFixed(1) : Math.round(ms)} ms${ev}` + switched(m, r);
      }
      if (s.startsWith("condition:")) {
        const c = (m.conditions || []).find((x) => x.name === s.slice(10));
        return at + (c ? `condition '${words(c.holds)}' stopped holding (${c.why})` : `${words(s.slice(10))} stopped holding`) + switched(m, r);
      }
      if (s.startsWith("limit:")) {
        const st = s.slice(6), lim = (m.limits || []).find((x) => x.state === st), v = r.states[st] || [NaN], y = v[v.length - 1];
        if (!lim) return at + `${words(st)} reached its limit`;
        const high = lim.high != null && (lim.low == null || abs(y - lim.high) < abs(y - lim.low));
        const b = high ? lim.high : lim.low, unit = (m.units || {})[st] || "";
        return at + `${words(st)} reached its ${high ? "upper" : "lower"} limit ${fmt(b)} ${unit}` +
          (unit === "rad" ? ` (${fmt(b * 180 / Math.PI)} deg)` : "") + `: ${lim.why}` + switched(m, r);
      }
      return `${s}: ${r.message || "the run did not finish"}`;
    }
    // the input switches that fired, from the segments' parameters
    function switched(m, r) {
      const segs = (r.segments || []).map((g) => ({t0: g.t0, p: segP(m, g)})), out = [];
      for (let i = 1; i < segs.length; i++) {
        for (const name in m.switches || {}) {
          const set = m.switches[name], mine = m.params.map((p, q) => [q, set[p.name]]).filter((e) => e[1] !== undefined);
          if (mine.length && mine.every(([q, v]) => segs[i].p[q] === v) && mine.some(([q, v]) => segs[i - 1].p[q] !== v))
            out.push(`${name} at t = ${fmt(segs[i].t0)} s`);
        }
      }
      return out.length ? "; switched: " + out.join(", ") : "";
    }
    // once the controls rest: the sweep (one run per task, dropped by a new run), then the maps
    function extras() {
      const my = gen, vals = values(), kv = Object.assign({}, vals), jobs = [], fresh = [];
      if (sweep) delete kv[sweep.name];
      const skey = JSON.stringify([kv, tEndCtl.value]);
      if (sweep && ctls[sweep.name] && skey !== sweepKey) sv.forEach((v, j) => models.forEach((m, k) => jobs.push([j, k])));
      const step = () => {
        if (my !== gen) return;
        if (jobs.length) {
          const [j, k] = jobs.shift(), vv = Object.assign({}, vals, {[sweep.name]: sv[j] * ctls[sweep.name].c.scale});
          (fresh[j] = fresh[j] || [])[k] = run(models[k], vv);
          if (!jobs.length) {
            sweepRes = fresh;
            sweepKey = skey;
            plots.forEach((pl) => pl.u && pl.u.setData(plotData(pl)));
          }
          return setTimeout(step, 0);
        }
        maps.forEach((mp) => {
          const mk = Array.from(params(mp.m, Object.assign({}, vals, {[map.x.name]: 0, [map.y.name]: 0}))).join();
          if (mk !== mp.key) { computeMap(mp, vals); mp.key = mk; }
          drawMap(mp);
        });
        extrasDone = true;
        idleWaiters.splice(0).forEach((f) => f());
      };
      step();
    }

    if (root.ResizeObserver) {  // the plots and canvases follow the column
      new ResizeObserver(() => {
        plots.forEach((pl) => {
          const w = max(pl.fig.clientWidth, 200);
          if (pl.u && abs(pl.u.width - w) > 1) pl.u.setSize({width: w, height: 210});
        });
        drawFrame();
        maps.forEach(drawMap);
      }).observe(panels);
    }

    const ctl = (name) => {
      if (!ctls[name]) throw new Error(`${id}: no control ${name}; the controls are ${order.join(", ")}, tEnd`);
      return ctls[name];
    };
    const api = {
      root: box, spec, controls: () => order.slice(), ready: () => ready,
      set(name, value) {
        const c = ctl(name);
        c.input.value = String(value);
        c.input.dispatchEvent(new Event("change", {bubbles: true}));
        return last;
      },
      move(name, steps) {
        const c = ctl(name);
        c.slider.value = String(+c.slider.value + (steps == null ? 1 : steps) * +c.c.step);
        c.slider.dispatchEvent(new Event("input", {bubbles: true}));
        return last;
      },
      result: () => Object.assign({}, lastRun), status: () => statusEl.textContent,
      frame: () => +scrub.value, time: () => tau,
      seek(i) { pause(); seek(i); return +scrub.value; },
      play, pause, playing: () => playing, timings: () => times.slice(),
      idle: () => new Promise((resolve) => (!busy && extrasDone ? resolve() : idleWaiters.push(resolve))),
    };
    order.concat(["tEnd"]).forEach((n) => show(ctls[n], ""));
    setStatus("running…");
    later(() => { last = request(now(), true); });  // the first run, once the page has laid out
    return api;
  }

  function start() {
    const live = (root.eme121Live = root.eme121Live || {});
    document.querySelectorAll(".eme121-live").forEach((box) => {
      const id = box.getAttribute("data-live");
      if (live[id] && live[id].root === box) return;  // this script ran twice
      try {
        live[id] = explorer(box);
      } catch (e) {
        el("p", "eme121-live-status is-error", box, {role: "status"}, "This explorer could not start: " + e.message);
        if (root.console) console.error(e);
      }
    });
  }
  return {start, eigenvalues, growth, spring, words, fmt};
});
