"""Execute the chapters in parallel into the book's execution cache, checking every cell.

Jupyter Book 1 executes notebooks one after another while Sphinx reads them. This module runs
them beforehand, two (or ``--jobs``) at a time, each in a fresh kernel, and stores the executed
notebooks in the same jupyter-cache that myst-nb reads, keyed exactly as myst-nb keys them (the
same MyST reader, so the same code cells and metadata). The build that follows then only
renders. The same routine is the notebook stage of ``make test``: a cell that raises, or that
writes anything to stderr (warnings included), fails with the notebook and cell named.

The cache lives in ``_build/.jupyter_cache/src-<hash of src/rotations>``: jupyter-cache keys a
notebook on its own code only, so a change in the package must move to a new cache.

Before the chapters start, one process imports :mod:`rotations`, which compiles its numba
kernels into numba's on-disk cache (or finds them there); the chapters then only load them,
instead of all compiling the same kernels at once on a fresh clone.

Usage: ``python book/_ext/rotbook_exec.py [--jobs N] [--force] [notebooks/NN_name.md ...]``
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "rotations"
BUILD = ROOT / "_build"
NOTEBOOKS = ROOT / "notebooks"
KERNEL_ENV = {
    "ROTBOOK_BUILD": "1",
    "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow",
    "PYDEVD_DISABLE_FILE_VALIDATION": "1",
}


def source_hash() -> str:
    """Hash of every file under ``src/rotations``; part of the execution cache path."""
    digest = hashlib.sha256()
    for path in sorted(SRC.rglob("*.py")):
        digest.update(path.relative_to(SRC).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir(build: Path = BUILD, prune: bool = True) -> Path:
    """The cache for the current package source; older ones are removed."""
    base = build / ".jupyter_cache"
    current = base / f"src-{source_hash()}"
    if prune and base.is_dir():
        for old in base.glob("src-*"):
            if old != current:
                shutil.rmtree(old, ignore_errors=True)
    return current


def chapters() -> list[Path]:
    return sorted(NOTEBOOKS.glob("*.md"))


def read_chapter(path: Path):
    """The notebook exactly as myst-nb reads it (so the cache keys agree)."""
    from myst_nb.core.read import read_myst_markdown_notebook

    return read_myst_markdown_notebook(path.read_text(), add_source_map=True, path=str(path))


@dataclass
class Outcome:
    """What happened when one chapter ran."""

    path: Path
    seconds: float = 0.0
    problems: list[str] = field(default_factory=list)
    cached: bool = False

    @property
    def ok(self) -> bool:
        return not self.problems


def _describe(index: int, cell) -> str:
    first = next((line for line in cell.source.splitlines() if line.strip()), "")
    return f"cell {index} ({first[:70]!r})"


def _problems(notebook) -> list[str]:
    found = []
    for index, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            kind = output.get("output_type")
            if kind == "error":
                trace = "\n".join(output.get("traceback", []))
                found.append(f"{_describe(index, cell)} raised {output.get('ename')}:\n{trace}")
            elif kind == "stream" and output.get("name") == "stderr":
                found.append(f"{_describe(index, cell)} wrote to stderr: {output['text'][:800]}")
    return found


def execute(path: Path, timeout: int = 600):
    """Run one chapter in a fresh kernel; return its outcome and the executed notebook."""
    import nbclient

    os.environ.update(KERNEL_ENV)
    notebook = read_chapter(path)
    client = nbclient.NotebookClient(
        notebook,
        timeout=timeout,
        record_timing=False,  # cell timing metadata would change the cache key
        allow_errors=True,  # run on, so every failing cell is reported, not just the first
        resources={"metadata": {"path": str(path.parent)}},
    )
    start = time.perf_counter()
    # The kernel process's own stderr (start-up chatter, crash reports) goes to a log file;
    # what cells write to stderr arrives as outputs and is checked by _problems.
    BUILD.mkdir(exist_ok=True)
    log = BUILD / f"kernel-{path.stem}.log"
    try:
        with log.open("w") as stderr:
            client.execute(stderr=stderr)
    except Exception as error:  # a kernel death or timeout, not a cell error
        message = f"execution stopped: {error!r} (kernel log: {log.relative_to(ROOT)})"
        return Outcome(path, time.perf_counter() - start, [message]), None
    outcome = Outcome(path, time.perf_counter() - start, _problems(notebook))
    return outcome, notebook


def _store(cache, path: Path, notebook, seconds: float) -> None:
    from jupyter_cache.base import CacheBundleIn

    record = cache.add_nb_to_project(str(path))
    cache.cache_notebook_bundle(
        CacheBundleIn(notebook, record.uri, data={"execution_seconds": seconds}),
        check_validity=False,
        overwrite=True,
    )


def is_cached(cache, path: Path) -> bool:
    try:
        cache.match_cache_notebook(read_chapter(path))
    except KeyError:
        return False
    return True


def warm_kernels() -> float:
    """Compile (or load) the package's numba kernels in one process; return the seconds.

    Raises
    ------
    RuntimeError
        If the import fails or writes to stderr: a numba warning printed here would not
        reappear in the chapters, which load the kernels from the cache.
    """
    start = time.perf_counter()
    res = subprocess.run(
        [sys.executable, "-c", "import rotations"],
        capture_output=True,
        text=True,
        env={**os.environ, **KERNEL_ENV},
        check=False,
    )
    if res.returncode != 0 or res.stderr.strip():
        raise RuntimeError(f"importing rotations (compiling its kernels) failed:\n{res.stderr}")
    return time.perf_counter() - start


def run(
    paths: list[Path], jobs: int = 2, force: bool = False, build: Path = BUILD
) -> list[Outcome]:
    """Execute ``paths`` (those not cached, unless ``force``) and cache the clean ones."""
    from jupyter_cache import get_cache

    cache = get_cache(str(cache_dir(build)))
    outcomes: dict[Path, Outcome] = {}
    todo = []
    for path in paths:
        if not force and is_cached(cache, path):
            outcomes[path] = Outcome(path, cached=True)
        else:
            todo.append(path)
    if todo:
        warm_kernels()
        with ProcessPoolExecutor(max_workers=max(1, min(jobs, len(todo)))) as pool:
            for (outcome, notebook), path in zip(pool.map(execute, todo), todo, strict=True):
                outcomes[path] = outcome
                if outcome.ok:
                    _store(cache, path, notebook, outcome.seconds)
    return [outcomes[p] for p in paths]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--force", action="store_true", help="execute even if cached")
    args = parser.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or chapters()
    start = time.perf_counter()
    outcomes = run(paths, jobs=args.jobs, force=args.force)
    failed = [o for o in outcomes if not o.ok]
    for o in outcomes:
        state = "cached" if o.cached else ("ok" if o.ok else "FAILED")
        print(f"  {o.path.name:42s} {state:>7s} {o.seconds:7.1f} s")
    print(f"  executed in {time.perf_counter() - start:.1f} s wall time")
    for o in failed:
        print(f"\n{o.path.relative_to(ROOT)} failed:", file=sys.stderr)
        for problem in o.problems:
            print("  " + problem.replace("\n", "\n  "), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
