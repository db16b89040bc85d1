"""Exercise solutions that hold code run it: their code is in cells, behind a dropdown.

A ```` ```python ```` fence inside a ``{solution}`` directive is shown but never executed, so
nothing would notice when it stops working. A solution with code uses sphinx-exercise's gated
form instead (``{solution-start}`` ... code cells ... ``{solution-end}``), whose cells the
notebook tests and the build execute. These tests read the chapters' sources.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "notebooks").glob("*.md"))
OPEN = re.compile(r"^(`{3,}|:{3,})\{solution\}")
CODE_FENCE = re.compile(r"^\s*`{3,}\s*(python|py|ipython3?)\s*$")


def _solution_blocks(lines: list[str]):
    i = 0
    while i < len(lines):
        m = OPEN.match(lines[i])
        if m:
            j = i + 1
            while j < len(lines) and lines[j].rstrip() != m.group(1):
                j += 1
            yield i + 1, lines[i + 1 : j]
            i = j
        i += 1


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_no_solution_hides_unexecuted_code(path: Path):
    lines = path.read_text(encoding="utf-8").split("\n")
    bad = [start for start, body in _solution_blocks(lines) if any(map(CODE_FENCE.match, body))]
    assert not bad, (
        f"{path.name}: the {{solution}} at line(s) {bad} holds a code fence that never runs; "
        "use {solution-start} / code-cell / {solution-end} (CONTRIBUTING, 'A chapter')"
    )


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_gated_solutions_are_paired_and_hidden(path: Path):
    lines = path.read_text(encoding="utf-8").split("\n")
    starts = [i for i, line in enumerate(lines) if line.startswith("```{solution-start}")]
    ends = [i for i, line in enumerate(lines) if line.startswith("```{solution-end}")]
    assert len(starts) == len(ends), f"{path.name}: {len(starts)} starts, {len(ends)} ends"
    for s, e in zip(starts, ends, strict=True):
        assert s < e, f"{path.name}: solution-end at line {e + 1} before its start"
        assert not [x for x in starts if s < x < e], f"{path.name}: nested at line {s + 1}"
        assert lines[s + 1].strip() == ":class: dropdown", (
            f"{path.name}: the solution at line {s + 1} is not behind a dropdown"
        )


def test_some_solutions_run_code():
    gated = sum(p.read_text(encoding="utf-8").count("```{solution-start}") for p in CHAPTERS)
    assert gated >= 30
