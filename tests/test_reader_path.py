"""The reader's path through each chapter (issue 19, CONTRIBUTING "Opening and closing a chapter").

For every chapter in ``CHAPTERS``: it opens with "You will need" (linked prerequisites) and "In
short" (at most three sentences) right after its title, places the conventions badge, closes with
"What to remember" just before its exercises, shows at most five bold numbers, keeps the
evidence of its checks in "Checked" notes of one form, and links every glossary term at its first
use. Chapters join the list as they are brought to this form.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import prose_metrics as pm  # noqa: E402

# Chapters that follow the reader's path; append yours when it does (in toc order).
CHAPTERS: list[str] = [
    "notebooks/00_quick_start.md",
    "notebooks/00_playground.md",
    "notebooks/01_objects.md",
    "notebooks/02_transformations.md",
    "notebooks/03_rotation_matrices.md",
    "notebooks/04_euler_angles.md",
    "notebooks/05_gimbal_lock.md",
    "notebooks/06_interpolation_problem.md",
]

MAX_BOLD_NUMBERS = 5
MAX_SHORT_SENTENCES = 3
BADGE = "{{ conventions }}"

# Chapters 7 to 18 (branch reader-chapters), in toc order after the list above.
CHAPTERS += [
    "notebooks/07_axis_angle.md",
    "notebooks/08_quaternion_algebra.md",
    "notebooks/09_rotating_with_quaternions.md",
    "notebooks/10_slerp.md",
    "notebooks/11_conventions.md",
    "notebooks/12_parametrizations.md",
    "notebooks/13_splines.md",
    "notebooks/14_kinematics.md",
    "notebooks/15_estimation.md",
    "notebooks/16_audit.md",
    "notebooks/17_comparison.md",
    "notebooks/18_verdict.md",
]

pytestmark = pytest.mark.parametrize("chapter", CHAPTERS, ids=[Path(c).stem for c in CHAPTERS])


def _source(chapter: str) -> str:
    return (ROOT / chapter).read_text()


def _body_lines(text: str) -> list[str]:
    """The page after its YAML header."""
    lines = text.splitlines()
    if lines and lines[0].strip() == "---":
        end = next(i for i in range(1, len(lines)) if lines[i].strip() == "---")
        lines = lines[end + 1:]
    return lines


def _blocks(lines: list[str], start: int) -> list[tuple[str, str, int, int]]:
    """Top-level blocks from ``start``: (kind, head, first line, last line).

    kind is "directive" (head is ``{name} argument``), "heading", "blank" or "text".
    """
    out = []
    i = start
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^(`{3,}|:{3,})\{([\w:-]+)\}(.*)$", line)
        if m:
            fence = m.group(1)
            j = i + 1
            while j < len(lines) and lines[j].strip() != fence:
                j += 1
            out.append(("directive", f"{{{m.group(2)}}}{m.group(3)}".strip(), i, j))
            i = j + 1
            continue
        if not line.strip():
            out.append(("blank", "", i, i))
        elif line.startswith("#"):
            out.append(("heading", line, i, i))
        elif re.fullmatch(r"\([\w:-]+\)=", line.strip()):
            out.append(("label", line, i, i))
        else:
            out.append(("text", line, i, i))
        i += 1
    return out


def _directive(lines: list[str], block) -> tuple[str, list[str], str]:
    """(classes, body lines, head) of a directive block."""
    _, head, a, b = block
    body = lines[a + 1:b]
    classes = " ".join(line.split(":class:", 1)[1].strip() for line in body
                       if line.strip().startswith(":class:"))
    text = [line for line in body if not re.match(r"^\s*:[\w-]+:", line)]
    return classes, text, head


def _title_index(lines: list[str]) -> int:
    return next(i for i, line in enumerate(lines) if line.startswith("# "))


def test_opening_blocks(chapter):
    lines = _body_lines(_source(chapter))
    blocks = [b for b in _blocks(lines, _title_index(lines) + 1) if b[0] != "blank"]
    need, short = blocks[0], blocks[1]
    assert need[1] == "{admonition} You will need", f"first block after the title is {need[1]!r}"
    classes, body, _ = _directive(lines, need)
    assert "rotbook-need" in classes.split()
    assert re.search(r"\{(ref|doc|numref)\}`|\]\(", "\n".join(body)), "prerequisites are not linked"
    assert short[1] == "{admonition} In short", f"second block after the title is {short[1]!r}"
    classes, body, _ = _directive(lines, short)
    assert "rotbook-short" in classes.split()
    prose = pm.plain(pm.strip_math(" ".join(line.strip() for line in body if line.strip())))
    n = len(pm.sentences(prose))
    assert 1 <= n <= MAX_SHORT_SENTENCES, f"In short has {n} sentences"


def test_conventions_badge_replaces_the_paragraph(chapter):
    text = _source(chapter)
    assert text.count(BADGE) == 1, f"the page needs {BADGE} once (CONTRIBUTING)"
    for paragraph in pm.paragraphs(text):
        assert not re.match(r"Conventions[^.]*\(see the \[conventions card\]", paragraph), \
            f"the repeated conventions paragraph is still there: {paragraph[:80]}..."


def test_closing_block(chapter):
    lines = _body_lines(_source(chapter))
    blocks = _blocks(lines, _title_index(lines) + 1)
    remember = [k for k, b in enumerate(blocks) if b[1] == "{admonition} What to remember"]
    assert len(remember) == 1, "one What to remember block"
    classes, body, _ = _directive(lines, blocks[remember[0]])
    assert "rotbook-remember" in classes.split()
    assert any(line.strip() for line in body)
    # Only blank lines and hidden code cells may follow it, up to "## Exercises" or the end.
    for kind, head, a, _ in blocks[remember[0] + 1:]:
        if kind == "heading" and head.startswith("## Exercises"):
            break
        if kind == "blank" or (kind == "directive" and head.startswith("{code-cell}")
                               and ":tags: [remove-cell]" in lines[a + 1]):
            continue
        raise AssertionError(f"What to remember is not the last thing before the exercises: "
                             f"line {a + 1}: {head[:60]!r}")


def test_at_most_five_bold_numbers(chapter):
    assert pm.css_unbolds_glue(), "rotbook.css must set span.pasted-text to normal weight"
    n = pm.bold_numbers(pm.paragraphs(_source(chapter), keep_checked=True), css_override=True)
    assert n <= MAX_BOLD_NUMBERS, f"{n} bold glued numbers (at most {MAX_BOLD_NUMBERS})"


def test_checked_notes_have_one_form(chapter):
    lines = _body_lines(_source(chapter))
    for block in _blocks(lines, 0):
        if block[0] != "directive":
            continue
        classes, _, head = _directive(lines, block)
        if "rotbook-checked" in classes.split() or head == "{admonition} Checked":
            assert head == "{admonition} Checked", head
            assert set(classes.split()) >= {"rotbook-checked", "dropdown"}, classes


def test_glossary_terms_linked_at_first_use(chapter):
    problems = pm.first_use_problems(_source(chapter))
    assert not problems, "\n".join(problems)
