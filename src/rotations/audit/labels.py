"""The book's labels, read from the chapters themselves: the one source of which chapter holds what.

A chapter is a notebook ``notebooks/NN_name.md`` whose chapter label ``(ch-...)=`` stands above
its title. Its other labels are the section targets ``(sec-...)=``, the ``:label:`` of its
equations, theorems and exercises (``eq-``, ``thm-``, ``ex-``...) and the ``name`` of its
figures and tables (``fig-``, ``tab-``). CONTRIBUTING's rule, checked by
``tests/test_labels.py``: every label is ``<kind>-<topic>-...`` with one topic per chapter, so
labels never collide across the book.

This module reads the book's source tree (``notebooks/`` next to ``src/``), as the rest of
:mod:`rotations.audit` does.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

__all__ = ["NOTEBOOKS", "ChapterLabels", "chapter_labels", "chapters", "read_chapter", "sections"]

#: The chapters' folder in the book's source tree.
NOTEBOOKS = Path(__file__).resolve().parents[3] / "notebooks"

_TARGET = re.compile(r"^\(([A-Za-z0-9_.:-]+)\)=[ \t]*$", re.M)
_DIRECTIVE_LABEL = re.compile(r"^:label:[ \t]*(\S+)[ \t]*$", re.M)
_DOLLAR_LABEL = re.compile(r"^\$\$[ \t]*\(([A-Za-z0-9_-]+)\)[ \t]*$", re.M)
_FIGURE_NAME = re.compile(r"^:(?:[ \t]*)name:[ \t]*(\S+)[ \t]*$", re.M)


@dataclass(frozen=True)
class ChapterLabels:
    """Every label one chapter defines, in the order they appear."""

    stem: str  #: file name without ``.md``, e.g. ``"03_rotation_matrices"``
    chapter: tuple[str, ...]  #: its ``(ch-...)=`` targets (exactly one in a well-formed chapter)
    targets: tuple[str, ...]  #: other ``(label)=`` targets (the ``sec-...`` of its sections)
    directives: tuple[str, ...]  #: ``:label:`` of equations, theorems, exercises; ``$$ (eq-)``
    figures: tuple[str, ...]  #: ``name`` of figures and tables (cell metadata and directives)

    @property
    def sections(self) -> tuple[str, ...]:
        """The section labels ``sec-...``."""
        return tuple(t for t in self.targets if t.startswith("sec-"))

    @property
    def all(self) -> tuple[str, ...]:
        """Every label but the chapter's own."""
        return self.targets + self.directives + self.figures


def read_chapter(path: Path) -> ChapterLabels:
    """The labels a chapter file defines.

    Parameters
    ----------
    path : pathlib.Path
        A MyST Markdown notebook.

    Returns
    -------
    ChapterLabels
    """
    text = path.read_text(encoding="utf-8")
    targets = _TARGET.findall(text)
    return ChapterLabels(
        stem=path.stem,
        chapter=tuple(t for t in targets if t.startswith("ch-")),
        targets=tuple(t for t in targets if not t.startswith("ch-")),
        directives=tuple(_DIRECTIVE_LABEL.findall(text) + _DOLLAR_LABEL.findall(text)),
        figures=tuple(_FIGURE_NAME.findall(text)),
    )


@cache
def chapter_labels(notebooks: Path = NOTEBOOKS) -> tuple[ChapterLabels, ...]:
    """The labels of every chapter, in file order.

    Raises
    ------
    FileNotFoundError
        If ``notebooks`` holds no chapter (the package is used outside the book's source tree).
    """
    paths = sorted(notebooks.glob("[0-9][0-9]_*.md"))
    if not paths:
        raise FileNotFoundError(
            f"rotations.audit reads the chapters' labels from the book's notebooks/ folder; "
            f"expected chapters NN_name.md in {notebooks}, found none"
        )
    return tuple(read_chapter(p) for p in paths)


def chapters(notebooks: Path = NOTEBOOKS) -> dict[str, str]:
    """Chapter label -> notebook stem, e.g. ``{"ch-rotation-matrices": "03_rotation_matrices"}``."""
    return {c.chapter[0]: c.stem for c in chapter_labels(notebooks) if c.chapter}


def sections(notebooks: Path = NOTEBOOKS) -> dict[str, str]:
    """Section label -> the label of the chapter that holds it."""
    return {s: c.chapter[0] for c in chapter_labels(notebooks) if c.chapter for s in c.sections}
