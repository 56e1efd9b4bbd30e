"""tools/check_site.py and its package tools/site_check/ without a browser: link checking, the
network accounting, console filtering, the summary and the JavaScript snippets, on small fixture
pages and logs; and, when chromium is there, the browser checks on fixture pages."""
from __future__ import annotations

import ast
import importlib
import importlib.util
import io
import re
import subprocess
import sys
from pathlib import Path

import pytest
import requires

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "tools" / "site_check"


def _load(name: str, folder: Path):
    """The package in ``folder``, imported as ``name`` from its path (tools/ is not a package and
    is not on sys.path); its modules then import as ``name.<module>``."""
    spec = importlib.util.spec_from_file_location(name, folder / "__init__.py",
                                                  submodule_search_locations=[str(folder)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # its modules import each other through it; dataclasses look it up there
    spec.loader.exec_module(module)
    return module


_load("site_check", PACKAGE)
browser, cli, console, links, network, pages, serve, snippets, summary, viewer = (
    importlib.import_module(f"site_check.{m}")
    for m in ("browser", "cli", "console", "links", "network", "pages", "serve", "snippets", "summary", "viewer"))


def write(root: Path, rel: str, body: str) -> Path:
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<!DOCTYPE html><html><head></head><body>{body}</body></html>", encoding="utf-8")
    return path


@pytest.fixture
def site(tmp_path):
    """A two-level site whose every reference resolves."""
    write(tmp_path, "index.html", '<meta http-equiv="refresh" content="0; url=book/index.html" />')
    write(tmp_path, "book/index.html",
          '<a href="labs/lab1.html#simulation">lab 1</a> <a href="#top" id="top">top</a>'
          '<a href="https://github.com/example/eme121">source</a>'  # a link out is fine
          '<link rel="stylesheet" href="../_static/site.css">')
    write(tmp_path, "book/labs/lab1.html",
          '<section id="simulation"><img src="../../recordings/lab1.png" alt="">'
          '<a href="../../recordings/lab1.rrd" download>lab1.rrd</a>'
          '<a href="../index.html">up</a><a href="../">up, as a folder</a>'
          '<img src="data:image/png;base64,AAAA"> <a href="mailto:x@example.org">mail</a>'
          '<script src="../../_static/x.js?v=3"></script></section>')
    for rel in ("recordings/lab1.png", "recordings/lab1.rrd", "_static/site.css", "_static/x.js"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_bytes(b"x")
    return tmp_path


def test_a_site_whose_references_resolve_has_no_link_faults(site):
    assert links.check_links(site) == []


def test_missing_file_anchor_and_script_rewritten_download_are_faults(site):
    write(site, "book/labs/lab2.html",
          '<a href="../../recordings/lab2.rrd" download>missing file</a>'
          '<a class="eme121-rrd" data-rrd="recordings/x.rrd" href="#" download>x.rrd</a>'
          '<a href="lab1.html#nowhere">bad anchor</a><a href="#gone">bad local anchor</a>'
          '<img src="../../recordings/lab2.png">')
    faults = links.check_links(site)
    text = "\n".join(faults)
    assert len(faults) == 5, text
    assert "no such file recordings/lab2.rrd" in text and "no such file recordings/lab2.png" in text
    assert 'download link to nothing (href="#")' in text
    assert 'no id "nowhere" in book/labs/lab1.html' in text and 'no id "gone" in the page' in text
    assert all(f.startswith("book/labs/lab2.html: ") for f in faults)


def test_resources_from_another_host_are_faults_links_out_are_not(site):
    write(site, "book/cdn.html",
          '<script src="https://cdn.jsdelivr.net/npm/x/embed-amd.js"></script>'
          '<link rel="stylesheet" href="//maxcdn.bootstrapcdn.com/font-awesome.css">'
          '<img src="http://example.org/a.png">'
          '<a href="https://unpkg.com/thebe">a link, not loaded</a>')
    faults = links.check_links(site)
    assert len(faults) == 3 and all("loads from another host" in f for f in faults)
    assert not any("unpkg" in f for f in faults)


def test_links_outside_the_site_and_absolute_local_urls_are_faults(site):
    write(site, "book/out.html", '<a href="../../etc/passwd">x</a><a href="http://127.0.0.1:8000/x.html">y</a>')
    faults = links.check_links(site)
    assert any("points outside the site" in f for f in faults)
    assert any("absolute url" in f for f in faults)


def test_site_pages_leave_out_the_viewer_app_and_assets(site):
    write(site, "rerun-viewer/index.html", "")
    write(site, "_static/vendor.html", "")
    assert links.site_pages(site) == ["book/index.html", "book/labs/lab1.html", "index.html"]


# --- the network log ------------------------------------------------------------------------

def sent(rid, url):
    return {"method": "Network.requestWillBeSent", "params": {"requestId": rid, "request": {"url": url}}}


def finished(rid, n):
    return {"method": "Network.loadingFinished", "params": {"requestId": rid, "encodedDataLength": n}}


def test_network_summary_counts_bytes_outside_requests_and_bad_answers():
    base = "http://127.0.0.1:4321/"
    events = [
        sent("1", base + "book/lab1.html"), finished("1", 1_200_000),
        sent("2", base + "_static/mathjax/tex-chtml.js"), finished("2", 800_000),
        sent("3", "data:image/png;base64,AAAA"), finished("3", 50),             # not a request
        sent("4", "https://cdn.jsdelivr.net/npm/x.js"),
        {"method": "Network.loadingFailed", "params": {"requestId": "4", "errorText": "net::ERR_NAME_NOT_RESOLVED"}},
        sent("5", base + "favicon.ico"),
        {"method": "Network.responseReceived", "params": {"requestId": "5", "response": {"status": 404}}},
        finished("5", 300),
        sent("6", base + "rerun-viewer/re_viewer_bg.wasm"),
        {"method": "Network.loadingFailed", "params": {"requestId": "6", "errorText": "net::ERR_ABORTED",
                                                      "canceled": True}},
    ]
    s = network.network_summary(events)
    assert s.requests == 5
    assert s.bytes == 1_200_000 + 800_000 + 300
    assert s.outside == ["https://cdn.jsdelivr.net/npm/x.js"]
    assert s.bad_status == [(base + "favicon.ico", 404)]
    assert s.failed == [("https://cdn.jsdelivr.net/npm/x.js", "net::ERR_NAME_NOT_RESOLVED")]
    assert s.largest[0] == (1_200_000, base + "book/lab1.html")
    assert s.loads == [(base + "book/lab1.html", 1_200_000), (base + "_static/mathjax/tex-chtml.js", 800_000),
                       (base + "favicon.ico", 300)]
    assert s.urls == [base + "book/lab1.html", base + "_static/mathjax/tex-chtml.js",
                      "https://cdn.jsdelivr.net/npm/x.js", base + "favicon.ico",
                      base + "rerun-viewer/re_viewer_bg.wasm"]


def test_a_redirect_is_one_request_counted_once_per_hop():
    events = [sent("1", "http://127.0.0.1:1/a"),
              {"method": "Network.requestWillBeSent",
               "params": {"requestId": "1", "request": {"url": "http://127.0.0.1:1/b"}, "redirectResponse": {}}},
              finished("1", 10)]
    s = network.network_summary(events)
    assert s.requests == 2 and s.bytes == 10 and s.outside == []


def test_console_faults_keep_severe_entries_and_tolerate_listed_vendor_messages():
    entries = [
        {"level": "SEVERE", "message": "http://127.0.0.1:1/book/x.html 61:12 Uncaught SyntaxError: "
                                       "Identifier 'THEBE_JS_URL' has already been declared"},
        {"level": "WARNING", "message": "re_viewer.js deprecated parameters"},
        {"level": "INFO", "message": "[PST]: Changed to auto mode"},
        {"level": "SEVERE", "message": "http://127.0.0.1:1/rerun-viewer/index.html?url=x - No available adapters."},
    ]
    faults, tolerated = console.console_faults(entries)
    assert len(faults) == 1 and "THEBE_JS_URL" in faults[0]
    assert len(tolerated) == 1 and "headless" in tolerated[0]
    # the same message from a page of ours is not tolerated
    faults, _ = console.console_faults([{"level": "SEVERE", "message": "book/x.html No available adapters."}])
    assert len(faults) == 1


def test_every_tolerated_pattern_says_why():
    for pattern, why in console.TOLERATED:
        assert pattern and len(why) > 20


# --- the summary and the pixels ---------------------------------------------------------------

def test_summary_table_names_the_heaviest_page_and_the_totals():
    light = pages.PageResult("book/index.html", network.NetStats(requests=20, bytes=900_000))
    heavy = pages.PageResult("book/labs/lab1.html", network.NetStats(requests=40, bytes=4_200_000,
                                                                           outside=["https://x"]),
                                  viewers=1, viewers_ok=1, explorers=2, explorers_ok=1)
    table = summary.summary_table([light, heavy], link_faults=0)
    assert "pages: 2   requests: 60   leaving 127.0.0.1: 1" in table
    assert "heaviest first visit: book/labs/lab1.html 4.20 MB (limit 5 MB)" in table
    assert "viewers ok: 1/1   live explorers ok: 1/2   link faults: 0" in table


def png(pixels) -> bytes:
    from PIL import Image

    img = Image.new("RGB", (len(pixels[0]), len(pixels)))
    img.putdata([c for row in pixels for c in row])
    out = io.BytesIO()
    img.save(out, format="PNG")
    return out.getvalue()


def test_pixels_vary_tells_a_drawn_canvas_from_a_blank_one():
    blank = png([[(30, 30, 30)] * 64] * 64)
    drawn = png([[((x * 4) % 256, (y * 4) % 256, 128) for x in range(64)] for y in range(64)])
    assert not viewer.pixels_vary(blank)
    assert viewer.pixels_vary(drawn)


def test_the_rerun_viewers_blocked_calls_home_are_tolerated_not_a_failed_page_fetch():
    viewer_js = "http://127.0.0.1:1/rerun-viewer/re_viewer.js 1310 "
    entries = [
        {"level": "SEVERE", "message": viewer_js + "Fetch API cannot load https://tel.rerun.io/api/pog. Refused"},
        {"level": "SEVERE", "message": viewer_js + "Connecting to 'https://api.github.com/repos/rerun-io/rerun/"
                                                   "releases/latest' violates the following Content Security"},
        {"level": "SEVERE", "message": "http://127.0.0.1:1/rerun-viewer/re_viewer.js 1291:24 TypeError: Failed to "
                                       "fetch\n    at __wbg_fetch_7a70957ca5f8e785 (http://127.0.0.1:1/re_viewer.js)"},
        {"level": "SEVERE", "message": "http://127.0.0.1:1/book/x.html 3:1 TypeError: Failed to fetch"},
    ]
    faults, tolerated = console.console_faults(entries)
    assert len(tolerated) == 3
    assert faults == ["http://127.0.0.1:1/book/x.html 3:1 TypeError: Failed to fetch"]


def test_recording_loaded_needs_the_rrd_answered_200_by_the_server():
    url = "http://127.0.0.1:1/recordings/lab1.rrd"
    assert viewer.recording_loaded([("/rerun-viewer/index.html?url=x", 200), ("/recordings/lab1.rrd", 200)], url)
    assert not viewer.recording_loaded([("/recordings/lab1.rrd", 404)], url)
    assert not viewer.recording_loaded([("/recordings/lab2.rrd", 200)], url)


def test_the_server_serves_the_folder_on_localhost_and_logs_what_it_answered(site):
    import urllib.error
    import urllib.request

    (site / "a.wasm").write_bytes(b"\0asm")
    with serve.serve(site) as base:
        assert base.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(base + "a.wasm") as r:
            assert r.read() == b"\0asm" and r.headers["Content-Type"] == "application/wasm"
        with pytest.raises(urllib.error.HTTPError):
            urllib.request.urlopen(base + "missing.html")
    assert ("/a.wasm", 200) in serve.QuietHandler.served and ("/missing.html", 404) in serve.QuietHandler.served


def test_the_browser_checks_on_a_fixture_page(tmp_path, capsys, monkeypatch):
    """The live explorers' contract in a real browser: one that works (its 20 moves timed), one
    whose move() fails, one that never draws; raw math without MathJax; a console error of the
    page's own."""
    requires.browser()
    monkeypatch.setattr(importlib.import_module("site_check.explorer"), "EXPLORER_TIMEOUT", 3.0)
    (tmp_path / "index.html").write_text((ROOT / "tests" / "data" / "site_check_explorers.html").read_text())
    assert cli.main([str(tmp_path), "--viewers", "none"]) == 1
    out = capsys.readouterr().out
    faults = [line for line in out.splitlines() if line.startswith("FAULT ")]
    assert "live explorers ok: 1/3" in out and "leaving 127.0.0.1: 0" in out
    assert any("live explorer broken: move('x'): Error: no such slider" in f for f in faults)
    assert any("live explorer never: no run drawn within 3 s" in f and "'loading'" in f for f in faults)
    assert any("math not rendered" in f for f in faults) and any("raw TeX" in f for f in faults)
    assert any('console: ' in f and "an error of ours" in f for f in faults)
    assert not any("live explorer good" in f for f in faults)
    assert re.search(r"slider move to redrawn plots, all pages: median \d+ ms, p95 \d+ ms", out)


def test_one_viewer_click_over_several_browsers():
    """--viewers one: the turn goes to one page at a time; a page without a viewer gives it back,
    the first page that had one ends the turns; all/none are fixed."""
    net = network.NetStats()
    turn = pages._ViewerTurn("one")
    assert turn.take() is True
    assert turn.take() is False  # another browser, while the first page is being checked
    turn.give_back(True, pages.PageResult("a.html", net))  # it had no viewer
    assert turn.take() is True
    turn.give_back(True, pages.PageResult("b.html", net, viewers=1))
    assert turn.take() is False and turn.take() is False
    assert pages._ViewerTurn("all").take() is True
    assert pages._ViewerTurn("none").take() is False


# --- the JavaScript snippets ------------------------------------------------------------------

def snippet_names_in_code() -> dict[str, list[str]]:
    """Every ``snippet("<name>")`` call of the package's Python: name -> the modules calling it."""
    used: dict[str, list[str]] = {}
    for path in sorted(PACKAGE.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "snippet"
                    and node.args and isinstance(node.args[0], ast.Constant)):
                used.setdefault(node.args[0].value, []).append(path.name)
    return used


def test_every_snippet_the_code_runs_is_in_snippets_js_and_every_one_there_is_run():
    used, defined = snippet_names_in_code(), snippets.snippets()
    assert len(used) >= 10  # the calls were found: the page's math, explorers, viewer, reveal...
    missing = {name: where for name, where in used.items() if name not in defined}
    assert not missing, f"called but not in snippets.js: {missing}"
    assert not set(defined) - set(used), f"in snippets.js but never called: {set(defined) - set(used)}"
    for name in used:  # a body as execute_script runs it: no function wrapper, arguments and return kept
        body = snippets.snippet(name)
        assert body.strip() and not body.lstrip().startswith("function " + name)
    assert "arguments[0]" in snippets.snippet("liveReady") and "return {ready" in snippets.snippet("liveReady")
    assert snippets.snippet("mathReport").startswith("const done = arguments[arguments.length - 1];")


def test_an_unknown_snippet_is_an_error_that_names_the_known_ones():
    known = r"no snippet 'liveRedy' in snippets\.js; it has: .*liveReady"
    with pytest.raises(snippets.SnippetError, match=known):
        snippets.snippet("liveRedy")


def test_snippets_js_is_read_strictly(tmp_path):
    one = tmp_path / "one.js"
    one.write_text("// a comment\nfunction ok() {\n  return 1;\n}\n\nfunction ok() {\n  return 2;\n}\n")
    with pytest.raises(snippets.SnippetError, match="'ok' is defined twice"):
        snippets.snippets(one)
    stray = tmp_path / "stray.js"
    stray.write_text("function ok() {\n  if (x) {\n}\n  return 1;\n}\n")  # a body line that is just "}"
    with pytest.raises(snippets.SnippetError, match="code outside a snippet"):
        snippets.snippets(stray)
    good = tmp_path / "good.js"
    good.write_text("// what it does\nfunction twice() {\n  const [x] = arguments;\n  return 2 * x;\n}\n")
    assert snippets.snippets(good) == {"twice": "const [x] = arguments;\nreturn 2 * x;\n"}


# --- the package and the command line ---------------------------------------------------------

def test_the_modules_import_each_other_without_a_circle():
    deps = {}
    for path in PACKAGE.glob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        deps[path.stem] = {n.module or "__init__" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level}

    def visit(module, chain):
        assert module not in chain, f"import circle: {' -> '.join((*chain, module))}"
        for dep in deps.get(module, ()):
            visit(dep, (*chain, module))

    for module in deps:
        visit(module, ())


def test_check_site_py_runs_from_any_folder(tmp_path):
    script = ROOT / "tools" / "check_site.py"
    run = subprocess.run([sys.executable, str(script), "--help"], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    for option in ("--pages", "--shots", "--page-limit-mb", "--viewers {all,one,none}", "--workers"):
        assert option in run.stdout
    assert "The built site in a real browser" in run.stdout
    run = subprocess.run([sys.executable, str(script), str(tmp_path)], cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 1
    assert run.stdout == f"check_site: no site at {tmp_path.resolve()} (no index.html): run 'make book' first\n"
