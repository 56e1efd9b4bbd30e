"""eme121.errata: each entry quotes the document verbatim and its claim holds."""
import pytest
import sympy as sp

from eme121 import errata

ENTRIES = errata.entries()


def test_there_are_entries_and_ids_are_unique():
    ids = [e.id for e in ENTRIES]
    assert len(ids) == len(set(ids)) >= 10


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.id)
def test_printed_text_is_quoted_verbatim_from_the_document(entry):
    assert entry.printed in errata.document_text()


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind == "equation"], ids=lambda e: e.id)
def test_equation_entries(entry):
    c = errata.check(entry)
    if entry.status == "agrees":
        assert c.printed_matches and c.symbolic_difference == 0 and c.numeric_difference < 1e-9
    else:
        # a claimed erratum really differs, and its correction really agrees
        assert not c.printed_matches and c.numeric_difference > 1e-3
        assert c.symbolic_difference != 0
        assert c.correction_matches is True
    assert c.confirmed


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind != "equation"], ids=lambda e: e.id)
def test_listing_and_claim_entries(entry):
    c = errata.check(entry)
    assert c.confirmed, c.details
    assert c.details


def test_the_eq3_sign_error_is_exactly_twice_the_gravity_term():
    c = errata.check(next(e for e in ENTRIES if e.id == "lab1-eq3-x4"))
    g, r, th = sp.Symbol("g", positive=True), sp.Symbol("r"), sp.Symbol("theta")
    assert sp.simplify(c.symbolic_difference - 2 * g * sp.sin(th) / r) == 0


def test_a_wrong_transcription_would_be_caught():
    # claiming eq. (3) row 4 "agrees" must fail the check
    e = next(e for e in ENTRIES if e.id == "lab1-eq3-x4")
    fake = errata.Entry(**{**e.__dict__, "status": "agrees"})
    assert not errata.check(fake).confirmed
    # and a correct equation claimed as an erratum must fail too
    good = next(e for e in ENTRIES if e.id == "lab1-eq2")
    fake = errata.Entry(**{**good.__dict__, "status": "erratum", "correct": good.build})
    assert not errata.check(fake).confirmed


def test_report_lists_every_erratum_with_evidence():
    text = errata.report("lab1")
    for e in errata.errata("lab1"):
        assert f"### {e.id}" in text
        assert e.evidence[:40] in text
    assert "NOT CONFIRMED" not in text and "DIFFERS" not in text
