"""The outputs nbval compares (cells tagged ``nbval-check-output``) print numbers rounded to
what they mean. A round-off residue printed as a number ("N = -4.4e-15 N", "2.8e-14",
"-0.0000") is noise: it changes with the machine and the library versions, and it tells the
reader nothing that "below 1e-12: True" does not say."""
from __future__ import annotations

import json
import re
from pathlib import Path

BOOK = Path(__file__).resolve().parents[1] / "book"

# a number in scientific notation of magnitude 1e-9 or less, unless it is a stated bound
# ("below 1e-12", "< 1e-9") or a stated relative tolerance (a parameter rule's "(1 + 1e-12)"),
# or a zero written with a sign and only zeros ("-0.0000")
_RESIDUE = re.compile(r"(?<!below )(?<!< )(?<!1 \+ )(?<![\w.])\d(?:\.\d+)?e-(?:0?9|[1-9]\d)\b")
_NEGATIVE_ZERO = re.compile(r"(?<![\w.])-0\.0+(?![\d.])")


def residues(text: str) -> list[str]:
    """The round-off residues printed in ``text``."""
    return [m.group(0) for pattern in (_RESIDUE, _NEGATIVE_ZERO) for m in pattern.finditer(text)]


def compared_outputs():
    for path in sorted(BOOK.rglob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for i, cell in enumerate(cells):
            if "nbval-check-output" not in cell.get("metadata", {}).get("tags", []):
                continue
            for out in cell.get("outputs", []):
                text = "".join(out.get("text", [])) or "".join(out.get("data", {}).get("text/plain", []))
                yield f"{path.relative_to(BOOK)} cell {i}", text


def test_compared_outputs_print_no_round_off_residue():
    found = [f"{where}: {', '.join(r)}" for where, text in compared_outputs() if (r := residues(text))]
    assert found == []


def test_there_are_compared_outputs_to_read():
    assert sum(1 for _ in compared_outputs()) >= 100


def test_the_residue_check_can_fail():
    assert residues("stopped; N = -4.4e-15 N at 282 deg") == ["4.4e-15"]
    assert residues("largest difference 2.8e-14, s = -0.0000 +5.0167i") == ["2.8e-14", "-0.0000"]
    assert residues("below 1e-12: True; < 1e-9; stretch 5.7e-07 of l0; -0.0975; x-0.00") == []
    assert residues("I_3 <= (I_1 + I_2)*(1 + 1e-12); x = 2 + 1e-12") == ["1e-12"]
