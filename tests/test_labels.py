"""CONTRIBUTING's label and cell rules, checked on every chapter.

Labels (read by :mod:`rotations.audit.labels`, the one source the audit uses too):

* every chapter has exactly one chapter label ``(ch-...)=``, above its title, and no two
  chapters share one;
* every other label is ``<kind>-<topic>-...``: one topic per chapter, no topic shared by two
  chapters, and the kind matches what is labelled (``sec-`` sections, ``eq-`` equations,
  ``thm-``/``def-``/``lem-``... sphinx-proof blocks, ``ex-`` exercises, ``fig-``/``tab-``
  figures and tables);
* every ``##`` heading but "Exercises" carries a section label; no label is defined twice;
* every ``{ref}``, ``{numref}``, ``{eq}``, ``{prf:ref}`` and ``{solution}`` points at a label
  that exists.

Cells: plotting and scene code lives in ``rotations.figures``; a cell whose output is shown
never imports matplotlib or pyvista nor draws on axes itself (hidden ``remove-cell`` assertion
cells may inspect a figure). Figure cells carry a caption, a name and alt text.
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

from rotations.audit import labels as lb
from rotations.audit.claims import BOOK_SECTIONS, CHAPTERS

ROOT = Path(__file__).resolve().parents[1]
CHAPTER_FILES = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.md"))
ALL = lb.chapter_labels()
ids = [c.stem for c in ALL]

PROOF_KINDS = {"thm", "def", "lem", "prop", "cor", "rem", "alg", "axiom", "conj", "crit", "obs"}


def _kind(label: str) -> str:
    return label.split("-", 1)[0]


def _topic(label: str) -> str | None:
    parts = label.split("-")
    return parts[1] if len(parts) >= 3 else None


def _cells(text: str) -> list[tuple[int, str, str]]:
    """``(line, options, body)`` of each code cell: options are the ``:key:`` lines on top."""
    out = []
    for m in re.finditer(r"^```\{code-cell\}[^\n]*\n(.*?)^```[ \t]*$", text, re.S | re.M):
        lines = m.group(1).split("\n")
        k = 0
        while k < len(lines) and lines[k].startswith(":"):
            k += 1
        out.append((text[: m.start()].count("\n") + 1, "\n".join(lines[:k]), "\n".join(lines[k:])))
    return out


def test_the_audit_reads_its_tables_from_the_notebooks():
    assert CHAPTERS == lb.chapters() and BOOK_SECTIONS == lb.sections()
    assert len(CHAPTERS) == len(CHAPTER_FILES)  # every chapter, 12, 14 and 15 included
    for stem in ("12_parametrizations", "14_kinematics", "15_estimation"):
        assert stem in CHAPTERS.values()
    assert BOOK_SECTIONS["sec-matrices-so3"] == "ch-rotation-matrices"


@pytest.mark.parametrize("chapter", ALL, ids=ids)
def test_one_chapter_label_above_the_title(chapter):
    text = (ROOT / "notebooks" / f"{chapter.stem}.md").read_text(encoding="utf-8")
    assert len(chapter.chapter) == 1, f"{chapter.stem}: chapter labels {chapter.chapter}"
    title = re.search(r"^# ", text, re.M)
    assert title and text.index(f"({chapter.chapter[0]})=") < title.start()


def test_chapter_labels_and_topics_are_unique():
    assert len(set(CHAPTERS)) == len(ALL)
    topics = {c.stem: {_topic(x) for x in c.all} for c in ALL if c.all}
    shared = Counter(t for ts in topics.values() for t in ts)
    assert not [t for t, n in shared.items() if n > 1], topics


@pytest.mark.parametrize("chapter", [c for c in ALL if c.all], ids=[c.stem for c in ALL if c.all])
def test_labels_carry_the_chapter_topic(chapter):
    topics = Counter(_topic(x) for x in chapter.all)
    topic = topics.most_common(1)[0][0]
    assert topic, f"{chapter.stem}: labels without a topic: {chapter.all}"
    off = [x for x in chapter.all if _topic(x) != topic]
    assert not off, f"{chapter.stem}: labels not prefixed with the topic {topic!r}: {off}"


@pytest.mark.parametrize("chapter", ALL, ids=ids)
def test_label_kinds_match_what_they_label(chapter):
    assert all(_kind(x) == "sec" for x in chapter.targets), chapter.targets
    assert all(_kind(x) in ("fig", "tab") for x in chapter.figures), chapter.figures
    text = (ROOT / "notebooks" / f"{chapter.stem}.md").read_text(encoding="utf-8")
    for m in re.finditer(r"^(`{3,})\{([a-z:]+)\}[^\n]*\n((?::[^\n]*\n)*)", text, re.M):
        directive, options = m.group(2), m.group(3)
        label = re.search(r"^:label:[ \t]*(\S+)", options, re.M)
        if not label:
            continue
        want = {"math": {"eq"}, "glue:math": {"eq"}, "exercise": {"ex"}}.get(directive, PROOF_KINDS)
        assert _kind(label.group(1)) in want, (directive, label.group(1))


def test_no_label_is_defined_twice():
    defined = Counter(x for c in ALL for x in (*c.chapter, *c.all))
    assert not [x for x, n in defined.items() if n > 1]


@pytest.mark.parametrize("path", CHAPTER_FILES, ids=[p.stem for p in CHAPTER_FILES])
def test_every_section_heading_is_labelled(path):
    lines = path.read_text(encoding="utf-8").split("\n")
    for i, line in enumerate(lines):
        if line.startswith("## ") and line.strip() != "## Exercises":
            j = i - 1
            while j >= 0 and not lines[j].strip():
                j -= 1
            assert re.match(r"^\(sec-[a-z0-9-]+\)=$", lines[j]), f"{path.stem}: {line}"


def test_every_reference_has_a_target():
    defined = {x for c in ALL for x in (*c.chapter, *c.all)}
    pages = [*CHAPTER_FILES, *sorted((ROOT / "book").glob("*.md"))]
    for path in pages:
        text = path.read_text(encoding="utf-8")
        defined |= set(re.findall(r"^\(([A-Za-z0-9_-]+)\)=", text, re.M))
    role = re.compile(r"\{(?:ref|numref|eq|prf:ref)\}`(?:[^`<]*<)?([A-Za-z0-9_-]+)>?`")
    missing = []
    for path in pages:
        text = path.read_text(encoding="utf-8")
        missing += [(path.stem, x) for x in role.findall(text) if x not in defined]
        missing += [(path.stem, x) for x in re.findall(r"\{solution\}[ \t]+(\S+)", text)
                    if x not in defined]  # fmt: skip
    assert not missing


PLOTTING = re.compile(
    r"^\s*(?:import matplotlib|from matplotlib|import pyvista|from pyvista|plt\.\w+\(|"
    r"(?:ax|axis|axes)\.(?:plot|imshow|scatter|set_\w+|add_\w+|text|quiver|bar|fill\w*)\()",
    re.M,
)


@pytest.mark.parametrize("path", CHAPTER_FILES, ids=[p.stem for p in CHAPTER_FILES])
def test_shown_cells_call_figures_instead_of_plotting(path):
    text = path.read_text(encoding="utf-8")
    bad = [line for line, options, body in _cells(text)
           if "remove-cell" not in options and PLOTTING.search(body)]  # fmt: skip
    assert not bad, f"{path.stem}: plotting code in cells starting at lines {bad}"


@pytest.mark.parametrize("path", CHAPTER_FILES, ids=[p.stem for p in CHAPTER_FILES])
def test_figure_cells_have_caption_name_and_alt(path):
    for line, options, _ in _cells(path.read_text(encoding="utf-8")):
        if re.search(r"^:\s+figure:", options, re.M):
            for key in ("caption", "name", "alt"):
                assert re.search(rf"^:\s+{key}:", options, re.M), (path.stem, line, key)


def test_the_rules_catch_a_bad_chapter(tmp_path):
    (tmp_path / "01_bad.md").write_text(
        "(ch-bad)=\n# Bad\n\n(sec-so3)=\n## A\n\n(sec-bad-b)=\n## B\n\n"
        "```{math}\n:label: eq-bad-x\nx\n```\n\n"
        "```{code-cell} ipython3\n:tags: [hide-input]\nimport matplotlib.pyplot as plt\n```\n",
        encoding="utf-8",
    )
    (bad,) = lb.chapter_labels(tmp_path)
    assert bad.chapter == ("ch-bad",) and bad.sections == ("sec-so3", "sec-bad-b")
    assert {_topic(x) for x in bad.all} == {None, "bad"}
    cells = _cells((tmp_path / "01_bad.md").read_text())
    assert PLOTTING.search(cells[0][2]) and "remove-cell" not in cells[0][1]
    with pytest.raises(FileNotFoundError, match="found none"):
        lb.chapter_labels(tmp_path / "missing")
