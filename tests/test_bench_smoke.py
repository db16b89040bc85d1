"""The benchmark harness runs (tiny N; not a benchmark)."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

import _harness


def test_harness_runs_at_small_n() -> None:
    ops = _harness.default_ops()
    rows = _harness.measure(ops, n=100, repeats=1)
    assert len(rows) == len(ops)
    for r in rows:
        assert r["project_ns"] > 0 and r["anchor_ns"] > 0 and r["ratio"] > 0
    table = _harness.format_table(rows)
    assert "PASS" in table or "MISS" in table


def test_single_rotation_ops_run_and_are_judged() -> None:
    ops = _harness.single_ops(calls=3)
    rows = _harness.measure(ops, n=1, repeats=1)
    assert [r["n"] for r in rows] == [1] * len(ops)
    assert all(r["ratio"] > 0 and isinstance(r["passed"], bool) for r in rows)
