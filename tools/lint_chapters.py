"""Lint the chapters' code cells with ruff, reporting lines of the chapters themselves.

Each ``notebooks/NN_name.md`` is turned into Python text in which every code cell's lines keep
their line numbers and every other line (prose, cell options, the jupytext header) is blank, and
that text goes to ``ruff check`` as ``notebooks/NN_name.py`` beside a copy of ``pyproject.toml``,
so the ``"notebooks/*"`` per-file rules apply. A finding is printed as
``notebooks/NN_name.md:line:col: CODE message``, pointing into the chapter.

Usage: ``python tools/lint_chapters.py [notebooks/NN_name.md ...]`` (every chapter by default).
Exits non-zero when ruff finds anything.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUFF = Path(sys.executable).with_name("ruff")
CELL = re.compile(r"^```\{code-cell\}")


def code_lines(text: str) -> list[str]:
    """The chapter's lines with everything but code-cell bodies blanked (numbers kept)."""
    lines = text.split("\n")
    out = [""] * len(lines)
    i = 0
    while i < len(lines):
        if not CELL.match(lines[i]):
            i += 1
            continue
        i += 1
        if i < len(lines) and lines[i].strip() == "---":  # YAML options block
            i += 1
            while i < len(lines) and lines[i].strip() != "---":
                i += 1
            i += 1
        while i < len(lines) and lines[i].startswith(":"):  # short options (:tags:, :mystnb:)
            i += 1
        while i < len(lines) and lines[i].rstrip() != "```":
            # IPython magics and shell escapes are not Python: leave them out.
            out[i] = "" if lines[i].lstrip().startswith(("%", "!")) else lines[i]
            i += 1
        i += 1
    return out


def lint(paths: list[Path]) -> tuple[int, str]:
    """Run one ruff over the chapters' code, written as ``notebooks/NN_name.py`` files into a
    temporary copy of the project's root (its ``pyproject.toml``, so the same rules apply)."""
    with tempfile.TemporaryDirectory(prefix="lint-chapters-") as tmp:
        shutil.copy(ROOT / "pyproject.toml", tmp)
        names = {}
        for path in paths:
            rel = path.resolve().relative_to(ROOT)
            py = Path(tmp) / rel.with_suffix(".py")
            py.parent.mkdir(parents=True, exist_ok=True)
            code = "\n".join(code_lines(path.read_text(encoding="utf-8"))).rstrip("\n") + "\n"
            py.write_text(code, encoding="utf-8")
            names[rel.with_suffix(".py").as_posix()] = rel.as_posix()
        proc = subprocess.run(
            [str(RUFF), "check", "--quiet", "--no-cache", "--output-format", "concise", *names],
            capture_output=True, text=True, cwd=tmp, check=False,
        )  # fmt: skip
    report = proc.stdout + proc.stderr
    for py, md in names.items():
        report = report.replace(py + ":", md + ":")
    return proc.returncode, report


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or sorted((ROOT / "notebooks").glob("*.md"))
    status, report = lint(paths)
    if report.strip():
        print(report.rstrip())
    print(f"chapters linted: {len(paths)}, {'problems found' if status else 'all clean'}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
