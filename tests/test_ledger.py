"""The ledger of the book's own claims (rotations.audit.ledger)."""

from __future__ import annotations

import pytest

from rotations.audit import ledger
from rotations.audit.claims import CHAPTERS


@pytest.mark.parametrize("entry", ledger.BOOK_CLAIMS, ids=lambda c: f"{c.chapter}:{c.anchor[:30]}")
def test_every_sentence_in_the_ledger_holds(entry):
    # The canonical-conversion entry (entry.needs) passes once the core package's conversions
    # return the canonical quaternion.
    result = entry.check()
    assert result.passed, (entry.statement, result.evidence)
    assert result.evidence


def test_every_entry_points_at_a_hidden_assertion_of_its_chapter():
    assert ledger.anchor_problems() == []
    assert all(c.chapter in CHAPTERS for c in ledger.BOOK_CLAIMS)


def test_anchor_check_catches_a_missing_assertion():
    fake = ledger.BookClaim(
        "ch-gimbal-lock",
        "sec-gimbal-jacobian",
        "x",
        "no such assertion here",
        ledger.BOOK_CLAIMS[0].check,
    )
    visible = ledger.BookClaim(
        "ch-gimbal-lock",
        "sec-gimbal-jacobian",
        "x",
        'E = rs.euler_rate_matrix("ZYX", (psi, theta, phi))',
        ledger.BOOK_CLAIMS[0].check,
    )  # a visible cell, not a hidden one
    assert len(ledger.anchor_problems([fake, visible])) == 2


def test_every_review_item_and_chapter_is_covered():
    assert {c.issue for c in ledger.BOOK_CLAIMS} - {None} == set(range(1, 10))
    wanted = {
        label
        for label, stem in CHAPTERS.items()
        if stem[:2] in {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11"}
    }
    assert {c.chapter for c in ledger.BOOK_CLAIMS} == wanted


def test_ledger_table_has_one_row_per_entry():
    results = [(c, ledger.CheckResult(True, "e", "numeric test")) for c in ledger.BOOK_CLAIMS]
    table = ledger.ledger_table(results)
    assert table.count("\n* - ") == len(ledger.BOOK_CLAIMS) + 1
    one = ledger.ledger_table(results, "ch-conventions")
    assert one.count("\n* - ") == 1 + sum(c.chapter == "ch-conventions" for c in ledger.BOOK_CLAIMS)
    failing = ledger.ledger_table(
        [(ledger.BOOK_CLAIMS[0], ledger.CheckResult(False, "e", "numeric test"))]
    )
    assert "**FAILS**" in failing
