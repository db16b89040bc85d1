"""Reports printed by the Makefile after a build."""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def exec_times() -> None:
    path = ROOT / "_build" / "exec_times.json"
    if not path.exists():
        print("no execution data recorded")
        return
    rows = json.loads(path.read_text())
    print("Notebook execution (seconds; 'cache' means reused from the execution cache):")
    total = 0.0
    for doc, row in rows.items():
        runtime = row["runtime"] or 0.0
        total += runtime
        print(f"  {doc:45s} {row['method']:>6s} {runtime:8.1f}")
    print(f"  {'total':45s} {'':>6s} {total:8.1f}")


def page_weights() -> None:
    """Gather the browser test's per-page records into ``_build/page_weights.txt`` and print it.

    Each record (``_build/page_weights/<page>.tsv``) holds the page, its total transfer (HTML,
    images, frames, scene data and the shared assets it loaded), its own part (outside
    ``_static``) and its load-event time over loopback (one load on a shared machine: a rough
    figure, for comparing pages with each other).
    """
    records = sorted((ROOT / "_build" / "page_weights").glob("*.tsv"))
    if not records:
        print("no page weights recorded (the browser test writes them)")
        return
    rows = []
    for path in records:
        name, total, own, load_ms = path.read_text().split("\t")
        if not (ROOT / "_build" / "html" / name).exists():  # a page since removed
            continue
        rows.append((name, int(total), int(own), float(load_ms)))
    lines = [f"{'page':50s} {'total KB':>10s} {'own KB':>10s} {'load ms':>9s}"]
    for name, total, own, load_ms in sorted(rows, key=lambda r: -r[1]):
        lines.append(f"{name:50s} {total / 1024:10.0f} {own / 1024:10.0f} {load_ms:9.0f}")
    report = "\n".join(lines) + "\n"
    (ROOT / "_build" / "page_weights.txt").write_text(report)
    print("Page weights and load-event times over loopback (measured by the browser test):")
    print(report, end="")


if __name__ == "__main__":
    {"exec-times": exec_times, "page-weights": page_weights}[sys.argv[1]]()
