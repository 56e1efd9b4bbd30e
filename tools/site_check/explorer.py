"""A page's live explorers, in the browser (the contract with ``eme121-live.js``:
``.eme121-live[data-live=<id>][data-models=<ids>]`` and ``window.eme121Live[<id>]``; and with the
driver ``eme121-run.js``: ``eme121.simulate``):

- scrolled into view as a reader would (its dropdown opened), each must draw its first run
  (``ready()``) within :data:`EXPLORER_TIMEOUT` (:func:`load_live`);
- :data:`N_MOVES` slider moves, one step each way in turn, as a user makes them: the time from
  the input event to the redrawn plots (:func:`time_moves`), against :data:`GOAL_MEDIAN_MS` and
  :data:`GOAL_P95_MS`;
- every model the page runs, at its defaults and at the random sets of
  :mod:`eme121.web.agreement`: the browser's states equal the Python compiled path's
  (:func:`agreement`).
"""
from __future__ import annotations

import numpy as np

from .browser import reveal, wait_for
from .snippets import snippet

# generous (see browser.PAGE_TIMEOUT): it bounds a hung explorer, it is not a target
EXPLORER_TIMEOUT = 60.0             # s, the scripts parsed and the first run drawn
N_MOVES = 20
GOAL_MEDIAN_MS, GOAL_P95_MS = 50.0, 100.0


def live_ids(driver) -> list[dict]:
    """[{id, models}] of the page's live explorers."""
    return driver.execute_script(snippet("liveIds")) or []


def load_live(driver, ident):
    """Scroll to the explorer and wait until its first run is drawn; None, or what went wrong."""
    from selenium.webdriver.common.by import By

    roots = driver.find_elements(By.CSS_SELECTOR, f'.eme121-live[data-live="{ident}"]')
    if roots:
        reveal(driver, roots[0])
    driver.execute_script(snippet("liveShow"), ident)

    def settled():
        r = driver.execute_script(snippet("liveReady"), ident)
        return r if r.get("error") or r["ready"] else None

    state = wait_for(settled, EXPLORER_TIMEOUT) or driver.execute_script(snippet("liveReady"), ident)
    if state.get("error"):
        return f"live explorer {ident}: {state['error']}"
    if not state["ready"]:
        return (f"live explorer {ident}: no run drawn within {EXPLORER_TIMEOUT:.0f} s of scrolling "
                f"to it (status line: {state['status']!r})")
    return None


def time_moves(driver, ident, n=N_MOVES):
    """(the ms of ``n`` moves of the explorer's first control, faults)."""
    state = driver.execute_script(snippet("liveReady"), ident)
    names = state.get("controls") or []
    if not names:
        return [], [f"live explorer {ident}: controls() is empty"]
    times, faults = [], []
    for i in range(n):
        r = driver.execute_async_script(snippet("liveMove"), ident, names[0], 1 if i % 2 == 0 else -1)
        if r.get("error"):
            return times, [f"live explorer {ident}: move({names[0]!r}): {r['error']}"]
        times.append(float(r["ms"]))
    return times, faults


def percentiles(times) -> tuple[float, float]:
    """(median, 95th percentile) of ``times``."""
    a = np.asarray(times, float)
    return (float(np.median(a)), float(np.percentile(a, 95))) if a.size else (float("nan"),) * 2


def agreement(driver, model_ids) -> tuple[list[dict], list[str]]:
    """Every model of ``model_ids`` at its parameter sets, in the browser and in Python: (rows,
    faults); a row: model, set index, rel, t_stop_diff, statuses, ok."""
    from eme121.model import registry
    from eme121.web import agreement as ag

    rows, faults = [], []
    for mid in model_ids:
        model = registry.get(mid)
        for k, (values, py) in enumerate(ag.reference_runs(model)):
            js = driver.execute_script(snippet("liveRun"), mid, values, ag.T_END, ag.N_TIMES)
            if js.get("error"):
                faults.append(f"agreement {mid}: {js['error']}")
                break
            row = {"model": mid, "set": k, **ag.compare(model, py, js)}
            rows.append(row)
            if not row["ok"]:
                faults.append(f"agreement {mid} set {k}: status {row['status_js']!r} vs Python "
                              f"{row['status_py']!r}, stop time off by {row['t_stop_diff']:.2e} s, "
                              f"largest relative state difference {row['rel']:.2e} "
                              f"(goal {ag.REL_TOL:g}; {js.get('message', '')})")
    return rows, faults
