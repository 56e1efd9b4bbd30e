"""nbval's execution of a notebook is the build's (issue 7): the record written by
tests/nbval_record.py is adopted by tools/execute_book.py only for the same source and code."""
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import nbval_record
import pytest
from jupyter_cache import get_cache

ROOT = Path(__file__).resolve().parents[1]


def _execute_book():
    spec = importlib.util.spec_from_file_location("execute_book", ROOT / "tools" / "execute_book.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _notebook(path, code):
    nb = nbformat.v4.new_notebook(metadata={"kernelspec": {"name": "python3", "language": "python",
                                                           "display_name": "Python 3"}})
    nb.cells = [nbformat.v4.new_markdown_cell("# A chapter"), nbformat.v4.new_code_cell(code)]
    nbformat.write(nb, path)
    return nb


class IPyNbCell:  # what the recorder needs of nbval's item (it checks the class by name)
    def __init__(self, parent, cell_num, outputs):
        self.parent, self.cell_num, self.test_outputs = parent, cell_num, outputs
        self.outputs_in_order = outputs


class _Parent:
    def __init__(self, path, nb):
        self.fspath, self.nb, self.session = str(path), nb, None


class _Report:
    def __init__(self, when, passed=True, duration=0.25):
        self.when, self.passed, self.duration = when, passed, duration


@pytest.fixture
def book(tmp_path, monkeypatch):
    """A one-notebook book in tmp_path, with the recorder and execute_book pointed at it."""
    eb = _execute_book()
    monkeypatch.setattr(nbval_record, "ROOT", tmp_path)
    monkeypatch.setattr(nbval_record, "FOLDER", tmp_path / "_build" / "nbval-executed")
    monkeypatch.setattr(eb, "ROOT", tmp_path)
    monkeypatch.setattr(eb, "TESTED", tmp_path / "_build" / "nbval-executed")
    path = tmp_path / "chapter.ipynb"
    nb = _notebook(path, "print(6 * 7)")
    return eb, path, nb


def _record(path, nb, key, passed=True):
    recorder = nbval_record.Recorder()
    recorder._key = key
    parent = _Parent(path, nbformat.read(path, as_version=4))
    item = IPyNbCell(parent, 0, [nbformat.NotebookNode(output_type="stream", name="stdout",
                                                       text="42\n")])
    parent.session = type("S", (), {"items": [item]})()
    for when in ("setup", "call", "teardown"):
        recorder.report(item, _Report(when, passed=passed or when != "call"))
    return recorder.finish(item)


def test_a_passed_notebook_is_recorded_with_its_outputs_and_adopted(book):
    eb, path, nb = book
    written = _record(path, nb, "key-1")
    data = json.loads(written.read_text())
    assert data["source_key"] == "key-1" and data["seconds"] == 0.25
    cell = [c for c in data["notebook"]["cells"] if c["cell_type"] == "code"][0]
    assert cell["outputs"][0]["text"] == "42\n" and cell["execution_count"] == 1

    cache = get_cache(str(path.parent / "_build" / ".jupyter_cache"))
    cache.add_nb_to_project(str(path))
    assert eb.adopt_tested(cache, [path], "key-1") == [str(path)]
    assert cache.list_unexecuted() == []
    record = cache.get_cached_project_nb(str(path))
    assert record.data == {"execution_seconds": 0.25, "executed_by": "nbval"}
    merged = cache.merge_match_into_file(str(path))[1]
    assert merged.cells[1].outputs[0]["text"] == "42\n"


def test_a_record_of_another_source_or_code_or_a_failed_cell_is_not_adopted(book):
    eb, path, nb = book
    assert _record(path, nb, "key-1", passed=False) is None  # a failing cell writes nothing
    _record(path, nb, "key-1")
    cache = get_cache(str(path.parent / "_build" / ".jupyter_cache"))
    cache.add_nb_to_project(str(path))
    assert eb.adopt_tested(cache, [path], "key-2") == []  # the package changed since
    _notebook(path, "print(6 * 9)")  # the notebook's code changed since
    assert eb.adopt_tested(cache, [path], "key-1") == []
    assert [Path(r.uri) for r in cache.list_unexecuted()] == [path]


def test_nbval_run_records_the_outputs_in_the_order_they_came(tmp_path):
    """A real nbval run (a kernel) on a cell that prints (in two flushes), shows, prints: nbval
    compares the streams merged, the record keeps them where they were and joins the two flushes,
    as the build's execution (nbclient) stores them."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("import sys, time\nprint('before', end='')\nsys.stdout.flush()\n"
                                          "time.sleep(0.3)\nprint(' it')\ndisplay(6 * 7)\nprint('after')")]
    path = tmp_path / "order.ipynb"
    nbformat.write(nb, path)
    env = dict(os.environ, EME121_NBVAL_RECORD_ROOT=str(tmp_path),
               PYTHONPATH=os.pathsep.join([str(ROOT / "tests"), os.environ.get("PYTHONPATH", "")]))
    run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "nbval_record", "-p", "no:xdist",
                          "-p", "no:cacheprovider", "--nbval-lax", "--nbval-current-env",
                          "-c", os.devnull, str(path)],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    data = json.loads((tmp_path / "_build" / "nbval-executed" / "order.ipynb.json").read_text())
    outs = data["notebook"]["cells"][0]["outputs"]
    assert [(o["output_type"], o.get("text") or o["data"]["text/plain"]) for o in outs] == [
        ("stream", "before it\n"), ("display_data", "42"), ("stream", "after\n")]
