// The generated model modules (eme121.web.models) against the Python printed module: every
// function of every model at random states, times and parameter sets, to 1e-12 of each value's
// size. The modules come from the folder EME121_MODELS, the Python values from the JSON file
// EME121_MODEL_POINTS; both are written by tests/test_js_models.py, which runs this file.
"use strict";
const test = require("node:test");
const assert = require("node:assert");
const fs = require("node:fs");
const path = require("node:path");

const folder = process.env.EME121_MODELS;
const points = JSON.parse(fs.readFileSync(process.env.EME121_MODEL_POINTS, "utf8"));

function close(actual, expected, what) {
  assert.strictEqual(actual.length, expected.length, `${what}: ${actual.length} values, Python has ${expected.length}`);
  for (let i = 0; i < expected.length; i++) {
    const a = actual[i], b = expected[i];
    if (b === null) { assert.ok(Number.isNaN(a), `${what}[${i}]: ${a}, Python NaN`); continue; }
    const tol = 1e-12 * Math.max(1, Math.abs(b));
    assert.ok(Math.abs(a - b) <= tol, `${what}[${i}]: ${a} != Python ${b}`);
  }
}

for (const [id, cases] of Object.entries(points)) {
  test(`${id}: every generated function equals Python's`, () => {
    const model = require(path.resolve(folder, `${id}.js`));
    assert.strictEqual(model.id, id);
    for (const [k, c] of cases.entries()) {
      const n = model.states.length;
      const run = (f, size) => { const out = new Float64Array(size); f(c.t, c.y, c.p, out); return Array.from(out); };
      close(run(model.rhs, n), c.rhs, `${id} case ${k} rhs`);
      close(run(model.jac, n * n), c.jac, `${id} case ${k} jac`);
      close(run(model.outputs, model.outputNames.length), c.outputs, `${id} case ${k} outputs`);
      close(run(model.margins, model.checks.length), c.margins, `${id} case ${k} margins`);
      close(run(model.breakpoints, model.nBreakpoints), c.breakpoints, `${id} case ${k} breakpoints`);
      close(run(model.paramRulesMargins, model.paramRules.length), c.rules, `${id} case ${k} parameter rules`);
      if (model.hasEnergy) close([model.energy(c.t, c.y, c.p)], [c.energy], `${id} case ${k} energy`);
      assert.ok(model.sketch && model.geometry, `${id}: no drawing`);
      close(run(model.geometry, model.sketch.size), c.geometry, `${id} case ${k} geometry`);
    }
  });
}
