"""The live explorers (:mod:`eme121.web.live`, :mod:`eme121.sphinxext.live`, ``eme121-live.js``):
every chapter's controls cover every parameter and initial condition in its valid range, the
page's HTML is data only, a real Sphinx build serves every script each explorer page needs in
load order with urls relative to the page, and that built page in headless Chromium runs the
model: the explorer draws, a slider move redraws, and the browser's runs equal the Python
compiled path's (``tools/site_check``, as ``make check-site`` runs it on the whole site)."""
from __future__ import annotations

import importlib
import json
import math
import re
import sys
from pathlib import Path

import pytest
import requires

from eme121 import chapters
from eme121.errors import ParameterError
from eme121.model import registry
from eme121.sphinxext import live as ext
from eme121.web import live

EXPLORED = [m for m in registry.ids() if chapters.chapter_of(m).part("explorer")
            and m in chapters.chapter_of(m).part("explorer").EXPLORERS]


def explorer(model_id):
    return live.LiveExplorer(registry.get(model_id), chapters.explorer(model_id))


def test_every_chapter_with_models_has_a_live_explorer():
    chaptered = {c.name for c in chapters.records() if c.models}
    assert {chapters.chapter_of(m).name for m in EXPLORED} == chaptered


@pytest.mark.parametrize("model_id", EXPLORED)
def test_the_controls_are_every_parameter_and_initial_condition_in_their_ranges(model_id):
    model = registry.get(model_id)
    data = explorer(model_id).data
    names = [c["name"] for c in data["controls"]]
    assert sorted(names) == sorted([*model.param_info, *model.initial_info])
    spec = chapters.explorer(model_id)
    assert names[:len(spec.sliders)] == [s.name for s in spec.sliders]  # featured first
    for c in data["controls"]:
        info = {**model.param_info, **model.initial_info}[c["name"]]
        assert c["min"] < c["max"] and c["step"] > 0, c
        assert c["min"] <= c["default"] <= c["max"], c
        for shown in (c["min"], c["max"], c["default"]):
            info.check(shown * c["scale"])  # the slider's whole span is valid
        assert c["range"] == info.range_text(1.0 / c["scale"], c["unit"])
    assert data["plots"] and all(p["ys"] for p in data["plots"])


def test_angles_are_shown_in_degrees_where_the_chapter_shows_them_so():
    c = {c["name"]: c for c in explorer("lab1").data["controls"]}
    assert (c["theta0"]["unit"], c["theta0"]["default"]) == ("deg", pytest.approx(45.0))
    assert c["theta_dot0"]["unit"] == "deg/s" and c["theta_dot0"]["scale"] == pytest.approx(math.pi / 180)
    assert c["m"]["unit"] == "kg" and c["m"]["scale"] == 1.0


def test_lab5_has_the_gain_sweep_and_the_stability_map():
    data = explorer("lab5_slip").data
    assert data["sweep"]["name"] == "gain" and data["sweep"]["values"] == [0.8, 0.9, 1.0, 1.1, 1.2]
    assert (data["map"]["x"]["name"], data["map"]["y"]["name"]) == ("gain", "f")


def test_lab4_shows_the_guis_panels():
    names = {y["name"] for p in explorer("lab4_nonlinear").data["plots"] for y in p["ys"]}
    assert {"v", "r", "Y_f", "Y_r", "alpha_f", "alpha_r"} <= names


@pytest.mark.parametrize("bad, words", [
    (dict(plots=((live.TIME, live.Series("nope", "x")),)), "plotted 'nope' is not t, energy"),
    (dict(sliders=(live.Slider("mass", (1, 2)),)), "'mass' is not a parameter or initial condition"),
    (dict(n_points=1), "n_points must be an integer in [2, 2001]"),
])
def test_a_bad_spec_is_one_clear_error(bad, words):
    spec = live.Spec("lab1", (), ((live.TIME, live.Series("r", "r (m)")),), 1.0)
    with pytest.raises(ParameterError, match=re.escape(words)):
        live.spec_json(registry.get("lab1"), live.Spec(**{**spec.__dict__, **bad}))


def test_the_html_is_data_and_names_its_models():
    html = explorer("lab3").html
    assert 'class="eme121-live" data-live="lab3" data-models="lab3"' in html
    scripts = re.findall(r"<script([^>]*)>", html)
    assert scripts == [' type="application/json" class="eme121-live-spec"']
    spec = json.loads(re.search(r'class="eme121-live-spec">(.*?)</script>', html).group(1))
    assert spec["id"] == "lab3" and spec["budget"] == live.BUDGET
    assert ext.page_models(html + explorer("lab1").html) == ["lab3", "lab1"]


def test_the_pdf_shows_a_still_of_the_starting_run():
    png = explorer("lab1")._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000
    assert "live explorer" in explorer("lab1")._repr_markdown_()


def site_with_explorer(tmp_path, model_ids):
    """A real Sphinx html build with the extension: a page at depth 2 holding the explorers."""
    from sphinx.cmd.build import build_main

    src, out = tmp_path / "src", tmp_path / "out"
    (src / "book" / "04-labs").mkdir(parents=True)
    (src / "conf.py").write_text('extensions = ["eme121.sphinxext.live"]\n')
    (src / "index.rst").write_text("Root\n====\n\n.. toctree::\n\n   book/04-labs/lab\n")
    html = "".join(explorer(m).html for m in model_ids)
    (src / "book" / "04-labs" / "lab.rst").write_text(f"Lab\n===\n\n.. raw:: html\n\n   {html}\n")
    assert build_main(["-q", "-b", "html", "-d", str(tmp_path / "doctrees"), str(src), str(out)]) == 0
    return out


def test_a_sphinx_build_serves_each_script_once_in_order_relative_to_the_page(tmp_path):
    out = site_with_explorer(tmp_path, ["lab5_slip", "lab5_noslip"])
    page_file = out / "book" / "04-labs" / "lab.html"
    page = page_file.read_text(encoding="utf-8")
    scripts = re.findall(r'<script defer="defer" src="([^"?]+)(?:\?v=\w+)?"></script>', page)
    wanted = [*ext.BEFORE, "eme121-models/lab5_slip.js", "eme121-models/lab5_noslip.js", *ext.AFTER]
    assert scripts == [f"../../_static/{name}" for name in wanted]
    for url in scripts:
        assert (page_file.parent / url).resolve().is_file(), url
    total = sum((page_file.parent / u).resolve().stat().st_size for u in scripts if "uplot" not in u)
    assert total < 200_000  # the explorer's own code (integrator, models, UI), uPlot apart
    root = (out / "index.html").read_text(encoding="utf-8")
    assert "eme121-live" not in root and "uPlot" not in root


def test_the_built_page_runs_the_models_in_the_browser_as_python_does(tmp_path, capsys):
    requires.browser()
    out = site_with_explorer(tmp_path, ["lab3"])
    (out / "favicon.ico").write_bytes(b"")  # the fixture's theme has none: no 404 for the icon
    if "site_check" not in sys.modules:  # tools/ is not a package: its check, as check_site.py runs it
        sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    cli = importlib.import_module("site_check.cli")
    code = cli.main([str(out), "--viewers", "none", "--pages", "book/04-labs/lab.html", "--workers", "1"])
    text = capsys.readouterr().out
    assert "live explorers ok: 1/1" in text, text[-3000:]
    assert re.search(r"agreement with the Python compiled path: 4/4 runs \(1 models\)", text), text[-3000:]
    assert code == 0, text[-3000:]


def test_the_built_page_runs_from_a_file_url(tmp_path):
    """No server: the page opened from file:// loads its classic scripts and runs the model."""
    requires.browser()
    out = site_with_explorer(tmp_path, ["lab1"])
    if "site_check" not in sys.modules:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    browser = importlib.import_module("site_check.browser")
    driver = browser.browser()
    try:
        driver.get((out / "book" / "04-labs" / "lab.html").as_uri())
        ready = "return !!(window.eme121Live && eme121Live.lab1 && eme121Live.lab1.ready())"
        assert browser.wait_for(lambda: driver.execute_script(ready), 60), "no run drawn from file://"
        status = driver.execute_script("return eme121Live.lab1.status()")
        result = driver.execute_script("const r = eme121Live.lab1.result().lab1; "
                                       "return [r.status, r.t.length, r.t[r.t.length - 1]]")
    finally:
        driver.quit()
    assert status.startswith("completed: 10 s in ") and result == ["completed", 401, 10.0]
