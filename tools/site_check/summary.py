"""The summary printed at the end of a run: one row per page, then the totals."""
from __future__ import annotations

import io

from .explorer import GOAL_MEDIAN_MS, GOAL_P95_MS, percentiles
from .network import MB
from .pages import PAGE_LIMIT, PageResult


def summary_table(results: list[PageResult], link_faults: int, page_limit: float = PAGE_LIMIT) -> str:
    """The summary: one row per page (its weight, its viewers and live explorers that worked, the
    median and 95th percentile of a slider move's time to the redraw, the runs that agree with
    Python), then totals."""
    out = io.StringIO()
    head = (f"{'page':44} {'req':>4} {'MB':>6} {'out':>3} {'math':>5} {'viewer':>6} {'live':>5} "
            f"{'med ms':>6} {'p95 ms':>6} {'agree':>6} {'faults':>6}")
    print(head, file=out)
    print("-" * len(head), file=out)
    for r in results:
        v = f"{r.viewers_ok}/{r.viewers}" if r.viewers else "-"
        x = f"{r.explorers_ok}/{r.explorers}" if r.explorers else "-"
        med, p95 = (f"{t:.0f}" for t in percentiles(r.move_ms)) if r.move_ms else ("-", "-")
        agree = (f"{sum(a['ok'] for a in r.agreement)}/{len(r.agreement)}" if r.agreement else "-")
        print(f"{r.page[:44]:44} {r.net.requests:4d} {r.net.bytes / MB:6.2f} {len(r.net.outside):3d} "
              f"{r.math_nodes:5d} {v:>6} {x:>5} {med:>6} {p95:>6} {agree:>6} {len(r.faults):6d}", file=out)
    print("-" * len(head), file=out)
    heavy = max(results, key=lambda r: r.net.bytes, default=None)
    n_req = sum(r.net.requests for r in results)
    n_out = sum(len(r.net.outside) for r in results)
    vt, vo = sum(r.viewers for r in results), sum(r.viewers_ok for r in results)
    xt, xo = sum(r.explorers for r in results), sum(r.explorers_ok for r in results)
    print(f"pages: {len(results)}   requests: {n_req}   leaving 127.0.0.1: {n_out}", file=out)
    if heavy is not None:
        print(f"heaviest first visit: {heavy.page} {heavy.net.bytes / MB:.2f} MB "
              f"(limit {page_limit / MB:.0f} MB)", file=out)
    print(f"viewers ok: {vo}/{vt}   live explorers ok: {xo}/{xt}   link faults: {link_faults}", file=out)
    rows = [a for r in results for a in r.agreement]
    if rows:
        worst = max(rows, key=lambda a: a["rel"])
        print(f"agreement with the Python compiled path: {sum(a['ok'] for a in rows)}/{len(rows)} runs "
              f"({len({a['model'] for a in rows})} models); largest relative state difference "
              f"{worst['rel']:.1e} ({worst['model']} set {worst['set']}); largest stop-time difference "
              f"{max(a['t_stop_diff'] for a in rows):.1e} s", file=out)
    times = [t for r in results for t in r.move_ms]
    if times:
        over = [r.page for r in results if r.move_ms and (percentiles(r.move_ms)[0] > GOAL_MEDIAN_MS
                                                          or percentiles(r.move_ms)[1] > GOAL_P95_MS)]
        med, p95 = percentiles(times)
        print(f"slider move to redrawn plots, all pages: median {med:.0f} ms, p95 {p95:.0f} ms "
              f"(goals {GOAL_MEDIAN_MS:.0f} / {GOAL_P95_MS:.0f} ms); pages over a goal: "
              f"{', '.join(over) if over else 'none'}", file=out)
    return out.getvalue()
