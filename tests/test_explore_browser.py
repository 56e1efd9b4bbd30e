"""An offline explorer in a real browser (Debian's headless chromium, when installed): the page
as the site serves it (BokehJS from its own _static, over http on 127.0.0.1), every slider moved
through the page contract changes the plotted data, no console error, no request elsewhere."""
import functools
import http.server
import shutil
import threading
import time
from pathlib import Path

import pytest

from eme121 import explore_static as es
from eme121 import models
from eme121.sphinxext import explorer as ext

CHROMIUM, DRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")
pytestmark = pytest.mark.skipif(not (CHROMIUM.is_file() and DRIVER.is_file()),
                                reason="needs Debian's chromium and chromedriver")

SPEC = es.Spec("lab1",
               (es.Slider("f", (0.5, 1.0, 2.0), "Hz", default=1.0),
                es.Slider("theta0", (10, 55), "deg", es.DEG, 10, "θ(0)")),
               ((es.T, es.Series("theta", "θ (deg)", es.DEG)),
                (es.Series("theta", "θ (deg)", es.DEG), es.Series("r", "r (m)"))),
               3.0, n_points=61)


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    root = tmp_path_factory.mktemp("site")
    for source, name in zip(ext.bokeh_files(), ext.static_names()):
        (root / "_static" / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, root / "_static" / name)
    page = es.offline_explorer(models.get("lab1"), SPEC).html
    head = "".join(f'<script src="_static/{n}"></script>' for n in ext.static_names())
    (root / "index.html").write_text(f"<!doctype html><html><head><meta charset='utf-8'>"
                                     f"<link rel='icon' href='data:,'>{head}</head>"
                                     f"<body>{page}</body></html>", encoding="utf-8")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(root))
    handler.log_message = lambda *args: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_port}/index.html"
    server.shutdown()


@pytest.fixture(scope="module")
def browser():
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1000,1200"):
        options.add_argument(arg)
    options.binary_location = str(CHROMIUM)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(str(DRIVER)), options=options)
    yield driver
    driver.quit()


def test_sliders_switch_the_plotted_runs(site, browser):
    browser.get(site)
    js = "window.eme121Explorers['lab1']"
    start = time.time()
    while not browser.execute_script(f"return !!({js} && {js}.ready())"):
        assert time.time() - start < 60, "the explorer was never drawn"
        time.sleep(0.2)
    root = browser.find_element("css selector", '.eme121-explorer[data-explorer="lab1"]')
    assert root.get_attribute("data-ready") == "1"
    assert browser.execute_script(f"return {js}.sliders()") == ["f", "theta0"]
    seen = {browser.execute_script(f"return {js}.signature()")}
    for name, steps, index in [("f", 1, 2), ("theta0", 1, 1), ("f", -2, 0), ("theta0", 5, 1)]:
        before = browser.execute_script(f"return {js}.signature()")
        assert browser.execute_script(f"return {js}.move('{name}', {steps})") == index
        after = browser.execute_script(f"return {js}.signature()")
        # a move past the end stays there; any other move shows another run
        assert (after == before) == (name == "theta0" and steps == 5)
        seen.add(after)
    assert len(seen) == 4
    # the slider's title shows the value in the chapter's unit
    title = browser.execute_script(
        "return Bokeh.documents.map(d => d.get_model_by_name('lab1:slider:theta0'))"
        ".filter(Boolean)[0].title")
    assert title == "θ(0) = 55 deg"
    with pytest.raises(Exception, match="no slider nope"):
        browser.execute_script(f"return {js}.move('nope', 1)")
    hosts = browser.execute_script(
        "return performance.getEntriesByType('resource').map(e => new URL(e.name).host)")
    assert hosts and all(h.startswith("127.0.0.1:") for h in hosts)
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []
