// The stability map's eigenvalues (eme121-live.js: balance, Hessenberg, shifted QR) against
// numpy.linalg.eigvals for a few real matrices: lab 5's tire-slip Jacobian at its defaults, a
// random 5 x 5 with two complex pairs, a badly scaled 3 x 3, and a companion matrix with known roots.
"use strict";
const test = require("node:test");
const assert = require("node:assert");
const path = require("node:path");
const live = require(path.join(__dirname, "..", "..", "src", "eme121", "sphinxext", "static", "eme121-live.js"));

// numpy.linalg.eigvals (LAPACK dgeev) of each matrix, row-major
const CASES = {
  lab5_slip: {
    matrix: [-2.907196340757428, -19.147138317491862, 0.0, 157.9136704174297, 3.707013574406996, -4.2752887364079815,
      0.0, 171.15455701176703, 0.0, 1.0, 0.0, 0.0, -1.0, -0.9803027027027025, -22.5, 0.0],
    re: [-0.16692394836179236, -0.16692394836179236, -3.4243185902209197, -3.4243185902209197],
    im: [18.270139415100214, -18.270139415100214, 7.82729403324836, -7.82729403324836]},
  random5: {
    matrix: [-0.432, -1.13, 0.674, -1.108, 2.014, 0.924, -0.359, 0.571, 1.612, 2.834, -0.923, 1.065, 0.518, -0.28,
      1.092, 0.507, 1.076, -0.526, -0.002, 0.395, 0.02, 0.017, -0.768, 0.126, 0.188],
    re: [1.1972081605631215, 1.1972081605631215, -1.735440386767376, -0.3729879671794331, -0.3729879671794331],
    im: [1.215072279058643, -1.215072279058643, 0.0, 1.3156040164329315, -1.3156040164329315]},
  unbalanced3: {
    matrix: [10000.0, 1.0, 0.0, -0.0001, 2.0, 3000.0, 0.0, -0.001, -5.0],
    re: [9999.99999999, 1.5413812759047323, -4.541381265902733], im: [0, 0, 0]},
  // the companion matrix of (x - 3)(x + 3)(x^2 - 4x + 13) = x^4 - 4x^3 + 4x^2 + 36x - 117
  companion: {
    matrix: [4, -4, -36, 117, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0],
    re: [3, -3, 2, 2], im: [0, 0, 3, -3]},
};

const sorted = (re, im) => re.map((r, i) => [r, im[i]]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);

for (const [name, c] of Object.entries(CASES)) {
  test(`eigenvalues of ${name}`, () => {
    const n = Math.round(Math.sqrt(c.matrix.length));
    const got = live.eigenvalues(Float64Array.from(c.matrix), n);
    const a = sorted(got.re, got.im), b = sorted(c.re, c.im);
    for (let i = 0; i < n; i++) {
      const err = Math.hypot(a[i][0] - b[i][0], a[i][1] - b[i][1]);
      assert.ok(err <= 1e-10 * Math.max(1, Math.hypot(b[i][0], b[i][1])), `${name}: eigenvalue ${i}: got ${a[i]}, numpy ${b[i]} (|diff| ${err})`);
    }
    assert.strictEqual(live.growth(Float64Array.from(c.matrix), n), Math.max(...got.re));
  });
}
