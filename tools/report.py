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
    """The browser test's per-page transfer and load-event times (``_build/page_weights.txt``)."""
    path = ROOT / "_build" / "page_weights.txt"
    if not path.exists():
        print("no page weights recorded (the browser test writes them)")
        return
    print("Page weights and load-event times over loopback (written by the browser test):")
    print(path.read_text(), end="")


if __name__ == "__main__":
    {"exec-times": exec_times, "page-weights": page_weights}[sys.argv[1]]()
