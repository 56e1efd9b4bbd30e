"""Benchmark: what a process pays before it simulates, per model.

For every model, each in fresh Python processes (so nothing is shared in memory):

  derive   ``models.get(id).bind()`` with an empty cache folder: the sympy derivation, the numeric
           form and the printed numerics module (no numba: that is bench_lab1's first-use cost)
  cached   the same call again on that folder: the numerics module imported, nothing derived
  cli      ``python -m eme121 simulate <id> --t-end 2 --out <tmp>.csv`` a second time on the
           user's cache (the first call, untimed, fills it: derivation and numba compilation),
           wall time of the whole command; issue 7 asks for under 2 s

and, once, the imports the CLI cannot avoid (numpy, numba; sympy is imported only where a
derivation runs, see eme121.lazymodule) in a bare process, as the floor beside them. Times are
the median of ``ROUNDS`` runs; a measurement, not a test.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time

ROUNDS = 3
BIND = "import time; t=time.perf_counter(); from eme121 import models; models.get({mid!r}).bind(); " \
       "print(time.perf_counter()-t)"
FLOOR = "import time; t=time.perf_counter(); import numpy, numba; print(time.perf_counter()-t)"


def timed(code, env):
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True)
    return float(out.stdout.strip().splitlines()[-1])


def wall(argv, env):
    start = time.perf_counter()
    subprocess.run(argv, env=env, capture_output=True, check=True)
    return time.perf_counter() - start


def main():
    from eme121 import models

    ids = sys.argv[1:] or models.ids()
    base = dict(os.environ)
    floor = statistics.median(timed(FLOOR, base) for _ in range(ROUNDS))
    print(f"imports numpy + numba in a bare process: {floor:.2f} s (the CLI's floor)\n")
    print(f"{'model':15s} {'derive':>8s} {'cached':>8s} {'cli 2nd':>8s}")
    worst = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for mid in ids:
            env = {**base, "EME121_CACHE_DIR": os.path.join(tmp, mid)}
            derive = timed(BIND.format(mid=mid), env)
            cached = statistics.median(timed(BIND.format(mid=mid), env) for _ in range(ROUNDS))
            out = os.path.join(tmp, f"{mid}.csv")
            argv = [sys.executable, "-m", "eme121", "simulate", mid, "--t-end", "2", "--out", out,
                    "--force"]
            wall(argv, base)  # the first call on this machine's cache: derive, compile
            cli = statistics.median(wall(argv, base) for _ in range(ROUNDS))
            worst = max(worst, cli)
            print(f"{mid:15s} {derive:7.2f}s {cached:7.2f}s {cli:7.2f}s", flush=True)
    print(f"\nslowest second CLI call: {worst:.2f} s (goal: under 2 s)")


if __name__ == "__main__":
    main()
