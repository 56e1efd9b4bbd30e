"""Every page of the site in its own visit, over a few browsers side by side (:func:`check_pages`),
and what one visit checks (:func:`check_page`): the console (:mod:`.console`), the math, the
network and first-visit size (:mod:`.network`), the viewers on click (:mod:`.viewer`) and the
live explorers scrolled to, moved and compared with Python (:mod:`.explorer`)."""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from .browser import PAGE_TIMEOUT, Logs, browser, page_slug, wait_for
from .console import console_faults
from .explorer import agreement, live_ids, load_live, percentiles, time_moves
from .network import MB, NetStats, is_remote, network_summary
from .snippets import snippet
from .viewer import check_viewer

PAGE_LIMIT = 5 * MB                 # first visit of any page, bytes on the wire (issue 11's goal)


@dataclass
class PageResult:
    page: str
    net: NetStats
    math_nodes: int = 0
    console: list[str] = field(default_factory=list)
    faults: list[str] = field(default_factory=list)
    viewers: int = 0
    viewers_ok: int = 0
    explorers: int = 0
    explorers_ok: int = 0
    move_ms: list[float] = field(default_factory=list)  # every slider move's time to the redraw
    agreement: list[dict] = field(default_factory=list)  # eme121.web.agreement's rows
    seconds: float = 0.0


def check_page(driver, logs, base, page, shots=None, viewers=True, page_limit=PAGE_LIMIT) -> PageResult:
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.common.by import By

    t0 = time.monotonic()
    # a first visit: every request goes to the server (the cache is bypassed, not emptied: the
    # viewer's wasm cached by an earlier page's click stays for the next page's click)
    driver.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": True})
    logs.reset()
    loaded = True
    try:
        driver.get(base + page)
    except TimeoutException:
        loaded = False
        driver.execute_script(snippet("stopLoading"))
    wait_for(lambda: driver.execute_script(snippet("readyState")) == "complete", PAGE_TIMEOUT)
    math = driver.execute_async_script(snippet("mathReport"))
    logs.settle()
    result = PageResult(page, network_summary(logs.events), math_nodes=math["nodes"])
    f = result.faults
    if not loaded:
        f.append(f"{page}: did not finish loading within {PAGE_TIMEOUT:.0f} s")
    if math["nodes"] and not math["mathjax"]:
        f.append(f"{page}: {math['nodes']} math nodes but MathJax is not loaded")
    for what, items in (("math not rendered", math["unrendered"]), ("MathJax error", math["errors"]),
                        ("raw TeX in the text", math["raw"])):
        if items:
            f.append(f"{page}: {what} ({len(items)}): " + " | ".join(repr(s) for s in items[:3]))
    net = result.net
    for url in net.outside:
        f.append(f"{page}: request leaving 127.0.0.1: {url[:120]}")
    for url, status in net.bad_status:
        f.append(f"{page}: HTTP {status} for {url.replace(base, '/')}")
    for url, err in net.failed:
        if not is_remote(url):
            f.append(f"{page}: failed to load {url.replace(base, '/')} ({err})")
    if net.bytes > page_limit:
        top = ", ".join(f"{u.replace(base, '/')} {n / MB:.1f} MB" for n, u in net.largest)
        f.append(f"{page}: first visit {net.bytes / MB:.1f} MB > {page_limit / MB:.0f} MB ({top})")

    # the viewers, on click (the wasm may come from the cache from here on: it was measured)
    n_viewers = len(driver.find_elements(By.CSS_SELECTOR, ".eme121-rerun"))
    result.viewers = n_viewers if viewers else 0
    if viewers and n_viewers:
        driver.execute_cdp_cmd("Network.setCacheDisabled", {"cacheDisabled": False})
        for i in range(n_viewers):
            err = check_viewer(driver, logs, i, shots, page)
            if err:
                f.append(f"{page}: viewer {i + 1}: {err}")
            else:
                result.viewers_ok += 1
        logs.settle(timeout=10)
        after = network_summary(logs.events)
        for url in after.outside[len(net.outside):]:
            f.append(f"{page}: request leaving 127.0.0.1 (viewer loaded): {url[:120]}")

    # the live explorers: each scrolled to, its first run drawn, its slider moved, its models
    # compared with the Python compiled path
    found = live_ids(driver)
    result.explorers = len(found)
    logs.drain()
    before = network_summary(logs.events)
    models: list[str] = []
    for live in found:
        err = load_live(driver, live["id"])
        errs = [err] if err else []
        if not err:
            times, errs = time_moves(driver, live["id"])
            result.move_ms += times
        f.extend(f"{page}: {e}" for e in errs)
        result.explorers_ok += not errs
        models += [m for m in live["models"] if m not in models]
    if shots and found:
        driver.save_screenshot(str(shots / f"{page_slug(page)}-explorer.png"))
    if models:
        rows, errs = agreement(driver, models)
        result.agreement = rows
        f.extend(f"{page}: {e}" for e in errs)
    if found:
        logs.settle(timeout=10)
    after = network_summary(logs.events)
    for url in after.outside[len(before.outside):]:
        f.append(f"{page}: request leaving 127.0.0.1 (explorers run): {url[:120]}")

    logs.drain()
    errors, _ = console_faults(logs.console)
    result.console = errors
    f.extend(f"{page}: console: {m[:200]}" for m in errors)
    result.seconds = time.monotonic() - t0
    return result


class _ViewerTurn:
    """--viewers one: the first page found to have a viewer clicks it; a worker asks for the turn
    before its page and gives it back when the page had none (so one click in all, not one per
    browser)."""

    def __init__(self, mode):
        self.mode, self.lock, self.done, self.busy = mode, threading.Lock(), False, False

    def take(self) -> bool:
        if self.mode != "one":
            return self.mode == "all"
        with self.lock:
            if self.done or self.busy:
                return False
            self.busy = True
            return True

    def give_back(self, clicked: bool, result: PageResult | None) -> None:
        if self.mode == "one" and clicked:
            with self.lock:
                self.busy, self.done = False, self.done or bool(result and result.viewers)


def check_pages(base, pages, viewers="one", shots=None, workers=2, page_limit=PAGE_LIMIT) -> list[PageResult]:
    """Every page in its own visit, over ``workers`` browsers (one per core: a page's check is
    mostly waiting for its scripts and typesetting); the results in the pages' order."""
    import queue

    todo: queue.Queue = queue.Queue()
    for index, page in enumerate(pages):
        todo.put((index, page))
    results: list[PageResult | None] = [None] * len(pages)
    turn, errors = _ViewerTurn(viewers), []

    def work():
        try:
            driver = browser()
        except Exception as exc:  # noqa: BLE001 - reported below, with the other workers' pages
            errors.append(f"the browser did not start: {exc}")
            return
        try:
            logs = Logs(driver)
            while True:
                try:
                    index, page = todo.get_nowait()
                except queue.Empty:
                    return
                click, r = turn.take(), None
                try:
                    r = check_page(driver, logs, base, page, shots, viewers=click, page_limit=page_limit)
                except Exception as exc:  # noqa: BLE001 - a page the check itself failed on
                    errors.append(f"{page}: the check failed: {type(exc).__name__}: {exc}")
                    continue
                finally:
                    turn.give_back(click, r)
                med, p95 = percentiles(r.move_ms)
                live = (f", slider to redraw median {med:.0f} ms, p95 {p95:.0f} ms" if r.move_ms else "")
                print(f"check_site: {page}: {r.net.bytes / MB:.2f} MB{live}, {r.net.requests} "
                      f"requests, {len(r.faults)} faults ({r.seconds:.0f} s)", flush=True)
                results[index] = r
        finally:
            driver.quit()

    threads = [threading.Thread(target=work, daemon=True) for _ in range(max(1, min(workers, len(pages))))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors or any(r is None for r in results):
        missing = [p for p, r in zip(pages, results) if r is None]
        raise RuntimeError("; ".join(errors) or f"pages not checked: {', '.join(missing)}")
    return results
