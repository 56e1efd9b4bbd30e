"""Benchmark: the browser's integrator (Node, the same JavaScript the site serves) against the
Python compiled path, on the same runs (`make bench`).

For each model: its default run, its chapter explorer's run length, at the explorer's samples.

  JS  eme121.simulate(model, {}, t_end, {nSamples}) in Node (eme121-run.js over the generated
      model module): its first call (a page's first run, the JIT cold) and the median of
      ROUNDS calls after WARM (a page after a few slider moves)
  PY  eme121.simulation.driver.simulate(model, t_end, method="DOP853", engine="compiled",
      on_limit="stop", n_points=...), the median wall time of ROUNDS calls after one

Printed: both medians, their ratio JS/PY, and whether the two took the same number of
right-hand-side evaluations (they step alike: same tableau, same step control). A measurement,
not a test: nothing about speed is asserted.
"""
from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

ROUNDS = 15

WARM = 10  # runs before the timed ones: V8 compiles the hot loop after a few

NODE = r"""
const path = require("path");
const run = require(path.join(process.argv[2], "eme121-run.js"));
const model = require(path.join(process.argv[3], process.argv[4] + ".js"));
const [tEnd, n, rounds, WARM] = process.argv.slice(5, 9).map(Number);
const times = []; let r = null, first = null;
for (let i = 0; i < WARM + rounds; i++) {
  const t0 = process.hrtime.bigint();
  r = run.simulate(model, {}, tEnd, {nSamples: n});
  const ms = Number(process.hrtime.bigint() - t0) / 1e6;
  if (i === 0) first = ms;
  if (i >= WARM) times.push(ms);  // the JIT warmed, as on a page after a few slider moves
}
console.log(JSON.stringify({times, first, nfev: r.nfev, status: r.status}));
"""


def main():
    from eme121 import chapters
    from eme121.model import registry
    from eme121.simulation.driver import simulate
    from eme121.sphinxext.live import STATIC
    from eme121.web import models, tableau

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "lib").mkdir()
        for name in ("eme121-dop853.js", "eme121-run.js"):
            (tmp / "lib" / name).write_bytes((STATIC / name).read_bytes())
        (tmp / "lib" / tableau.FILE).write_text(tableau.module_text())
        models.write_all(tmp / "models")
        (tmp / "bench.js").write_text(NODE)
        print(f"{'model':16} {'t_end':>6} {'JS 1st ms':>9} {'JS ms':>9} {'PY ms':>9} {'JS/PY':>7} {'same nfev':>9}")
        ratios = []
        for mid in registry.ids():
            try:
                spec = chapters.explorer(mid)
            except Exception:  # noqa: BLE001 (a model without an explorer: a 5 s run)
                spec = None
            t_end, n = (spec.t_end, spec.n_points) if spec else (5.0, 401)
            model = registry.get(mid)
            simulate(model, t_end, method="DOP853", engine="compiled", on_limit="stop", n_points=n)
            py_times = []
            for _ in range(ROUNDS):
                t0 = time.perf_counter()
                py = simulate(model, t_end, method="DOP853", engine="compiled", on_limit="stop", n_points=n)
                py_times.append(1e3 * (time.perf_counter() - t0))
            out = subprocess.run(["node", str(tmp / "bench.js"), str(tmp / "lib"), str(tmp / "models"),
                                  mid, str(t_end), str(n), str(ROUNDS), str(WARM)],
                                 capture_output=True, text=True, check=True)
            js = json.loads(out.stdout)
            j, p = statistics.median(js["times"]), statistics.median(py_times)
            ratios.append(j / p)
            same = str(js["nfev"] == py.nfev)
            print(f"{mid:16} {t_end:6g} {js['first']:9.2f} {j:9.2f} {p:9.2f} {j / p:7.2f} {same:>9}")
        node = subprocess.run(["node", "--version"], capture_output=True, text=True).stdout.strip()
        print(f"JS/PY ratio: median {statistics.median(ratios):.2f}, largest {max(ratios):.2f} "
              f"({len(ratios)} models; Node {node})")


if __name__ == "__main__":
    main()
