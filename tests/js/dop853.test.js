// The pieces of the browser's DOP853 (src/eme121/sphinxext/static/eme121-dop853.js) against
// Python: the generated tableau read back bitwise, nextafter, the step factor's 8th root, scipy's
// brentq, and the loop itself on ODEs whose right-hand sides are the same arithmetic here and in
// tests/test_js_integrator.py (which runs eme121.numerics.dop853's loop on them as plain Python
// and writes the reference). Run: node --test tests/js/ (the pytest sets the paths:
// EME121_TABLEAU, EME121_REFERENCE; defaults under _build/eme121-js/).
"use strict";
const test = require("node:test");
const assert = require("node:assert");
const fs = require("node:fs");
const path = require("node:path");

const ROOT = path.resolve(__dirname, "..", "..");
const BUILT = path.join(ROOT, "_build", "eme121-js");
const TABLEAU = path.resolve(process.env.EME121_TABLEAU || path.join(BUILT, "eme121-dop853-tableau.js"));
const REFERENCE = path.resolve(process.env.EME121_REFERENCE || path.join(BUILT, "reference.json"));
const dop = require(path.join(ROOT, "src", "eme121", "sphinxext", "static", "eme121-dop853.js"));

const missing = [TABLEAU, REFERENCE].filter((p) => !fs.existsSync(p));
// what a run needs is written by tests/test_js_integrator.py: without it this file fails (a
// skipped check is no evidence)
if (missing.length) throw new Error("no " + missing.join(", ") + " (pytest tests/test_js_integrator.py writes them)");
const ref = JSON.parse(fs.readFileSync(REFERENCE, "utf8"));
const tableau = require(TABLEAU);

// the ODEs of tests/test_js_integrator.py, the same operations in the same order
const ODES = {
  vdp: {
    rhs(t, y, p, out) {
      out[0] = y[1];
      out[1] = p[0] * (1 - y[0] * y[0]) * y[1] - y[0];
    },
    margins(t, y, p, out) {
      out[0] = y[0] - p[1];
      out[1] = y[1];
    },
  },
  lorenz: {
    rhs(t, y, p, out) {
      out[0] = p[0] * (y[1] - y[0]);
      out[1] = y[0] * (p[1] - y[2]) - y[1];
      out[2] = y[0] * y[1] - p[2] * y[2];
    },
    margins() {},
  },
  blowup: {
    rhs(t, y, p, out) {
      out[0] = y[0] * y[0];
    },
    margins() {},
  },
};

function relDiff(a, b, scale) {
  const d = Math.abs(a - b);
  return d === 0 ? 0 : d / Math.max(Math.abs(b), scale, 1e-300);
}

test("the tableau reads back as scipy's doubles", () => {
  const coef = dop.coefficients(tableau);
  for (const [name, values] of Object.entries(ref.tableau)) {
    assert.strictEqual(coef[name].length, values.length, name);
    values.forEach((v, i) => assert.ok(Object.is(coef[name][i], v), `${name}[${i}]`));
  }
  assert.throws(() => dop.coefficients({}), /tableau/);
});

test("nextUp is numpy.nextafter(x, inf)", () => {
  ref.nextafter.x.forEach((x, i) => {
    assert.ok(Object.is(dop.nextUp(x), ref.nextafter.next[i]), `nextafter(${x})`);
  });
});

test("root8 is x^(+-1/8) correctly rounded (the engine's pow next to a midpoint)", () => {
  const r = ref.root8;
  const check = (got, want, near, what) => {
    if (near) assert.ok(got === want || got === dop.nextUp(want) || got === -dop.nextUp(-want), what);
    else assert.strictEqual(got, want, what);
  };
  r.x.forEach((x, i) => {
    check(dop.root8(x, false), r.pos[i], r.nearPos[i], `${x}^(1/8)`);
    check(dop.root8(x, true), r.neg[i], r.nearNeg[i], `${x}^(-1/8)`);
  });
});

test("brentq is scipy's: the same root, iterations and calls", () => {
  assert.ok(ref.brentq.length > 50);
  for (const c of ref.brentq) {
    const f = (x) => {
      let acc = 0.0;
      for (const k of c.coef) acc = acc * x + k;
      return acc;
    };
    const got = dop.brentq(f, c.a, c.b, c.xtol, c.rtol, c.maxiter);
    const what = JSON.stringify(c);
    assert.strictEqual(got.root, c.root, what);
    assert.strictEqual(got.iterations, c.iterations, what);
    assert.strictEqual(got.funcalls, c.funcalls, what);
    assert.strictEqual(got.converged, c.converged, what);
  }
  const sign = dop.brentq((x) => x * x + 1, -1, 1, 1e-12, 1e-15, 100);
  assert.strictEqual(sign.flag, "sign error");
});

test("the loop takes Python's steps on the same ODE", (t) => {
  const coef = dop.coefficients(tableau);
  for (const c of ref.odes) {
    const ode = ODES[c.ode];
    const n = c.y0.length;
    const directions = Float64Array.from(c.directions);
    const active = new Uint8Array(directions.length).fill(1);
    const res = dop.integrate(ode.rhs, ode.margins, c.t0, c.t1, Float64Array.from(c.y0),
                              Float64Array.from(c.params), c.rtol, c.atol, c.maxEvals, directions,
                              active, coef);
    const d = res.dense;
    assert.strictEqual(res.status, c.status, `${c.name}: status`);
    assert.strictEqual(d.nSteps + 1, c.ts.length, `${c.name}: steps`);
    assert.strictEqual(res.nfev, c.nfev, `${c.name}: nfev`);
    assert.deepStrictEqual(Array.from(res.fired), c.fired, `${c.name}: fired`);
    let bitwise = true, worstT = 0, worstY = 0;
    const scale = new Float64Array(n);
    for (let k = 0; k < c.ts.length; k++) {
      for (let i = 0; i < n; i++) scale[i] = Math.max(scale[i], Math.abs(c.ys[k * n + i]));
    }
    for (let k = 0; k < c.ts.length; k++) {
      bitwise = bitwise && d.ts[k] === c.ts[k];
      worstT = Math.max(worstT, relDiff(d.ts[k], c.ts[k], 0));
      for (let i = 0; i < n; i++) {
        bitwise = bitwise && d.ys[k * n + i] === c.ys[k * n + i];
        worstY = Math.max(worstY, relDiff(d.ys[k * n + i], c.ys[k * n + i], scale[i]));
      }
    }
    const y = new Float64Array(n);
    c.denseT.forEach((tt, j) => {
      dop.denseAt(d, tt, y);
      for (let i = 0; i < n; i++) {
        worstY = Math.max(worstY, relDiff(y[i], c.denseY[j * n + i], scale[i]));
        bitwise = bitwise && y[i] === c.denseY[j * n + i];
      }
    });
    assert.ok(worstT <= 1e-12, `${c.name}: step times differ by ${worstT}`);
    assert.ok(worstY <= 1e-10, `${c.name}: states differ by ${worstY}`);
    if (c.roots) {
      const g = new Float64Array(directions.length);
      const p = Float64Array.from(c.params);
      const ta = d.ts[d.nSteps - 1], tb = d.ts[d.nSteps];
      for (const [j, root] of c.roots) {
        const margin = (tt) => {
          ode.margins(tt, dop.denseAt(d, tt, y), p, g);
          return g[j];
        };
        const found = margin(ta) * margin(tb) > 0 ? tb
          : dop.brentq(margin, ta, tb, 1e-14, 4 * 2.220446049250313e-16, 100).root;
        if (bitwise) assert.strictEqual(found, root, `${c.name}: crossing of margin ${j}`);
        else assert.ok(Math.abs(found - root) <= 1e-12, `${c.name}: crossing of margin ${j}`);
      }
    }
    t.diagnostic(`${c.name}: ${c.ts.length - 1} steps, nfev ${res.nfev}, ` +
                 (bitwise ? "bitwise equal" : `step times ${worstT.toExponential(1)}, states ${worstY.toExponential(1)}`));
  }
});

test("a run that reaches its end, crosses, or runs out of budget", () => {
  const coef = dop.coefficients(tableau);
  const ode = ODES.vdp;
  const p = Float64Array.from([1.5, 0.3]);
  const all = new Uint8Array(2).fill(1);
  const reached = dop.integrate(ode.rhs, ode.margins, 0, 1, Float64Array.from([2, 0]), p, 1e-9,
                                1e-11, 1e6, new Float64Array(0), new Uint8Array(0), coef);
  assert.strictEqual(reached.status, dop.REACHED);
  assert.strictEqual(reached.dense.tMax, 1);
  // a check that is off never fires
  const off = dop.integrate(ode.rhs, ode.margins, 0, 10, Float64Array.from([2, 0]), p, 1e-9,
                            1e-11, 1e6, Float64Array.from([-1, 1]), Uint8Array.from([0, 0]), coef);
  assert.strictEqual(off.status, dop.REACHED);
  const crossed = dop.integrate(ode.rhs, ode.margins, 0, 10, Float64Array.from([2, 0]), p, 1e-9,
                                1e-11, 1e6, Float64Array.from([-1, 1]), all, coef);
  assert.strictEqual(crossed.status, dop.CROSSED);
  const spent = dop.integrate(ode.rhs, ode.margins, 0, 10, Float64Array.from([2, 0]), p, 1e-9,
                              1e-11, 100, new Float64Array(0), new Uint8Array(0), coef);
  assert.strictEqual(spent.status, dop.BUDGET_SPENT);
  assert.ok(spent.nfev > 100);
  const nan = dop.integrate((tt, y, q, out) => { out[0] = NaN; }, () => {}, 0, 1,
                            Float64Array.from([1]), p, 1e-9, 1e-11, 100, new Float64Array(0),
                            new Uint8Array(0), coef);
  assert.strictEqual(nan.status, dop.NOT_FINITE);
  assert.strictEqual(dop.STATUS[dop.STEP_TOO_SMALL][0], "step too small");
});
