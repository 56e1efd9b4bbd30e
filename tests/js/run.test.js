// The browser's runs (src/eme121/sphinxext/static/eme121-run.js) against the Python compiled path:
// every model at its defaults and three random sets (the reference tests/test_js_integrator.py
// writes, eme121.web.agreement's sets): the same status, the stop time to 1e-9 s, every state at
// the 50 samples to 1e-8 of the larger of its value and its largest magnitude over the run (ten
// times Python's own one-ulp sensitivity where that is larger: an ill-conditioned run, see
// tests/test_js_integrator.py; nfev reported, EME121_STRICT_NFEV=1 asserts it); Python's words
// for invalid values; the failures; the page API. Paths: EME121_MODELS, EME121_TABLEAU, EME121_REFERENCE (defaults under
// _build/eme121-js/); EME121_REPORT: where the figures (and the browser's runs) are written.
"use strict";
const test = require("node:test");
const assert = require("node:assert");
const fs = require("node:fs");
const path = require("node:path");

const ROOT = path.resolve(__dirname, "..", "..");
const BUILT = path.join(ROOT, "_build", "eme121-js");
const MODELS = path.resolve(process.env.EME121_MODELS || path.join(BUILT, "models"));
const TABLEAU = path.resolve(process.env.EME121_TABLEAU || path.join(BUILT, "eme121-dop853-tableau.js"));
const REFERENCE = path.resolve(process.env.EME121_REFERENCE || path.join(BUILT, "reference.json"));
const REPORT = process.env.EME121_REPORT ? path.resolve(process.env.EME121_REPORT) : null;
const STRICT_NFEV = process.env.EME121_STRICT_NFEV === "1";
const REL_TOL = 1e-8;
const T_STOP_TOL = 1e-9;

const eme121 = require(path.join(ROOT, "src", "eme121", "sphinxext", "static", "eme121-run.js"));

const missing = [MODELS, TABLEAU, REFERENCE].filter((p) => !fs.existsSync(p));
// what a run needs is written by tests/test_js_integrator.py: without it this file fails (a
// skipped check is no evidence)
if (missing.length) throw new Error("no " + missing.join(", ") + " (pytest tests/test_js_integrator.py writes them)");
const ref = JSON.parse(fs.readFileSync(REFERENCE, "utf8"));
eme121.useTableau(require(TABLEAU));

function model(id) {
  if (!eme121.models[id]) eme121.models[id] = require(path.join(MODELS, id + ".js"));
  return eme121.models[id];
}

// the largest |a - b| / max(|b|, scale) over the samples, scale the largest |b| of the run
function largest(js, py) {
  let scale = 0;
  for (const v of py) scale = Math.max(scale, Math.abs(v));
  let worst = 0;
  const n = Math.min(js.length, py.length);
  for (let i = 0; i < n; i++) {
    const d = Math.abs(js[i] - py[i]);
    if (d > 0) worst = Math.max(worst, d / Math.max(Math.abs(py[i]), scale, 1e-300));
  }
  return worst;
}

const report = {models: {}, speed: null};

test.after(() => {
  if (REPORT) fs.writeFileSync(REPORT, JSON.stringify(report));
});

for (const id of ref ? Object.keys(ref.runs) : []) {
  test(`${id} agrees with the Python compiled path`, (t) => {
    const m = model(id);
    const rows = (report.models[id] = []);
    const problems = [];
    for (const r of ref.runs[id]) {
      const js = eme121.simulate(m, r.values, r.tEnd, {nSamples: r.nSamples});
      let rel = 0, relOut = 0;
      for (const s of m.states) rel = Math.max(rel, largest(js.states[s] || [], r.states[s]));
      for (const [name, values] of Object.entries(r.outputs)) {
        if (js.outputs[name]) relOut = Math.max(relOut, largest(js.outputs[name], values));
      }
      if (r.energy && js.energy) relOut = Math.max(relOut, largest(js.energy, r.energy));
      const tDiff = Math.abs(js.tStop - r.tStop);
      const row = {label: r.label, sensitivity: r.sensitivity, status: js.status, statusPy: r.status, tStopDiff: tDiff,
                   rel: rel, relOutputs: relOut, nfev: js.nfev, nfevPy: r.nfev, ms: js.ms,
                   js: {t: Array.from(js.t), status: js.status, tStop: js.tStop, nfev: js.nfev,
                        states: Object.fromEntries(m.states.map((s) => [s, Array.from(js.states[s])]))}};
      rows.push(row);
      t.diagnostic(`${r.label}: ${js.status} at ${js.tStop}, rel ${rel.toExponential(2)} ` +
                   `(outputs ${relOut.toExponential(2)}), t_stop diff ${tDiff.toExponential(1)}, ` +
                   `nfev ${js.nfev} vs ${r.nfev}${js.nfev === r.nfev ? "" : " (differs)"}, ${js.ms.toFixed(1)} ms`);
      if (js.status !== r.status) problems.push(`${r.label}: status ${js.status} vs ${r.status} (${js.message})`);
      if (!(tDiff <= T_STOP_TOL)) problems.push(`${r.label}: t_stop ${js.tStop} vs ${r.tStop}`);
      // an ill-conditioned run (Python's own states move by more than REL_TOL / 10 when one input
      // moves by one ulp) agrees to ten times that sensitivity
      const tol = Math.max(REL_TOL, 10 * (r.sensitivity || 0));
      row.tolerance = tol;
      if (tol > REL_TOL) {
        t.diagnostic(`${r.label}: ill-conditioned (Python moves by ${r.sensitivity.toExponential(1)} ` +
                     `under a 1-ulp change of an input): states to ${tol.toExponential(1)}`);
      }
      if (!(rel <= tol)) problems.push(`${r.label}: states differ by ${rel} (tolerance ${tol})`);
      if (js.t.length !== r.t.length) problems.push(`${r.label}: ${js.t.length} samples vs ${r.t.length}`);
      if (STRICT_NFEV && js.nfev !== r.nfev) problems.push(`${r.label}: nfev ${js.nfev} vs ${r.nfev}`);
      if (js.status === r.status && js.message !== r.message && r.status === "completed") {
        problems.push(`${r.label}: message ${js.message} vs ${r.message}`);
      }
    }
    assert.deepStrictEqual(problems, []);
  });
}

test("a value Python refuses is refused in Python's words", () => {
  assert.ok(ref.errors.length >= 8);
  for (const c of ref.errors) {
    const r = eme121.simulate(model(c.model), c.values, c.tEnd, {nSamples: 2});
    assert.strictEqual(r.status, "error", JSON.stringify(c));
    assert.strictEqual(r.message, c.message);
    assert.strictEqual(r.t.length, 0);
  }
  const lab1 = model("lab1");
  const refused = [
    [{m: "2"}, /^m \(mass of the bob\) must be a number in \(0, inf\) kg, got '2'$/],
    [{m: NaN}, /got nan$/],
    [{theta0: Infinity}, /^theta0 .* must be in \[-3.14159, 3.14159\] rad, got inf$/],
  ];
  for (const [values, words] of refused) {
    assert.match(eme121.simulate(lab1, values, 1).message, words);
  }
  assert.match(eme121.simulate(lab1, {}, -1).message, /^tEnd must be in \(0, inf\) s, got -1$/);
  assert.match(eme121.simulate(lab1, {}, Infinity).message, /^tEnd must be in/);
  assert.match(eme121.simulate(lab1, {}, "5").message, /^tEnd must be a number/);
  assert.match(eme121.simulate(lab1, {}, 1, {nSamples: 1}).message, /^nSamples must be an integer >= 2/);
  assert.match(eme121.simulate(lab1, {}, 1, {nSamples: 2.5}).message, /^nSamples must be an integer/);
  assert.match(eme121.simulate(lab1, {}, 1, {rtol: 2}).message, /^rtol must be in \(0, 1\)/);
  assert.match(eme121.simulate(lab1, {}, 1, {maxEvaluations: 0}).message, /^maxEvaluations/);
  assert.match(eme121.simulate(lab1, {}, 1, {tEval: [0.5, 0.2]}).message, /^tEval/);
  // an initial condition by its state's name, as Model.y0 takes it
  const byState = eme121.simulate(lab1, {theta: 0.3}, 0.5, {nSamples: 3});
  const byName = eme121.simulate(lab1, {theta0: 0.3}, 0.5, {nSamples: 3});
  assert.strictEqual(byState.states.theta[0], 0.3);
  assert.deepStrictEqual(Array.from(byState.states.r), Array.from(byName.states.r));
});

test("a run Python cannot finish fails at the time Python names", () => {
  assert.ok(ref.failures.length >= 1);
  for (const c of ref.failures) {
    const r = eme121.simulate(model(c.model), c.values, c.tEnd,
                              {maxEvaluations: c.maxEvaluations, nSamples: 11});
    assert.strictEqual(r.status, "failed");
    assert.ok(r.message.startsWith(c.prefix + " with method DOP853"), `${r.message}\nvs ${c.message}`);
    // the part integrated before the failure is kept
    assert.strictEqual(r.t.length, 11);
    assert.ok(r.tStop > 0 && r.tStop < c.tEnd);
    assert.ok(r.nfev > c.maxEvaluations);
  }
});

test("the page API: run(), samples, tEval, segments and switches", () => {
  const lab1 = model("lab1");
  const r = eme121.run("lab1", {m: 2}, 1, 11);
  assert.strictEqual(r.status, "completed");
  assert.strictEqual(r.message, "reached t_end");
  assert.strictEqual(r.model, "lab1");
  assert.strictEqual(r.t.length, 11);
  assert.strictEqual(r.t[10], 1);
  assert.ok(r.t instanceof Float64Array && r.states.r instanceof Float64Array);
  assert.deepStrictEqual(Object.keys(r.states), lab1.states);
  assert.ok(Object.keys(r.outputs).length > 0 && r.outputs.tension instanceof Float64Array);
  assert.ok(r.energy instanceof Float64Array && r.energy.length === 11);
  assert.deepStrictEqual(r.segments.map((s) => [s.t0, s.t1]), [[0, 1]]);
  assert.strictEqual(r.segments[0].params.m, 2);
  assert.ok(r.nfev > 0 && r.ms >= 0);
  assert.strictEqual(eme121.run("no_such_model", {}, 1).status, "error");
  assert.strictEqual(eme121.simulate(lab1, {}, 1).t.length, eme121.DEFAULTS.nSamples);
  // tEval: the times in [0, tStop] kept
  const te = eme121.simulate(lab1, {}, 1, {tEval: [-1, 0, 0.25, 0.5, 1, 2]});
  assert.deepStrictEqual(Array.from(te.t), [0, 0.25, 0.5, 1]);
  // lab 3: the torque cut switches tau0 once and the run goes on
  const lab3 = model("lab3");
  const cut = eme121.simulate(lab3, {}, 5, {nSamples: 50});
  assert.strictEqual(cut.status, "completed");
  assert.strictEqual(cut.segments.length, 2);
  const set = lab3.switches[Object.keys(lab3.switches)[0]];
  for (const [name, value] of Object.entries(set)) assert.strictEqual(cut.segments[1].params[name], value);
  assert.strictEqual(cut.segments[0].t1, cut.segments[1].t0);
  // hw_p1: the push ends at t_off, a breakpoint: two pieces with the same parameters
  const hw = model("hw_p1");
  const push = eme121.simulate(hw, {t_off: 0.4}, 2, {nSamples: 5});
  assert.deepStrictEqual(push.segments.map((s) => s.t1), [0.4, 2]);
  // Python's number formats
  assert.strictEqual(eme121.formatG(3.7222123456), "3.72221");
  assert.strictEqual(eme121.formatG(1e-5), "1e-05");
  assert.strictEqual(eme121.formatG(123456789), "1.23457e+08");
  assert.strictEqual(eme121.formatG(5), "5");
  assert.strictEqual(eme121.formatG(-0.0001234, 3), "-0.000123");
  assert.strictEqual(eme121.floatRepr(1e16), "1e+16");
  assert.strictEqual(eme121.floatRepr(0.785398), "0.785398");
  assert.strictEqual(eme121.floatRepr(2), "2.0");
});

test("speed: lab 1's default 10 s run", (t) => {
  const lab1 = model("lab1");
  const first = eme121.simulate(lab1, {}, 10, {nSamples: 2001});
  assert.strictEqual(first.status, "completed");
  for (let i = 0; i < 5; i++) eme121.simulate(lab1, {}, 10, {nSamples: 2001});
  const times = [];
  for (let i = 0; i < 15; i++) times.push(eme121.simulate(lab1, {}, 10, {nSamples: 2001}).ms);
  times.sort((a, b) => a - b);
  report.speed = {ms: times[0], medianMs: times[Math.floor(times.length / 2)], firstMs: first.ms,
                  nfev: first.nfev};
  t.diagnostic(`lab1 10 s: first ${first.ms.toFixed(1)} ms, best ${times[0].toFixed(2)} ms, ` +
               `median ${report.speed.medianMs.toFixed(2)} ms, nfev ${first.nfev}`);
});
