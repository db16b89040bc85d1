"""Benchmark the numeric core against anchors: ``make bench``.

Prints, for N = 10^3 and N = 10^6, nanoseconds per element of each batch operation beside its
anchor, and, for single rotations, nanoseconds per call; all measured interleaved in the same
run on one thread, with the ratio against the target (batch targets apply at N = 10^6; at
N = 10^3 per-call overhead dominates and the verdict is informative only). Then the compile
time of a first import with an empty numba cache, and the time of an import with a warm one.
Exits with status 1 if a target is missed.

Usage: ``python benchmarks/bench.py [--repeats R] [--sizes 1000 1000000] [--no-import]``
"""

from __future__ import annotations

import os
import sys

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import argparse  # noqa: E402
import platform  # noqa: E402

import numpy as np  # noqa: E402
from _harness import default_ops, format_table, import_times, measure, single_ops  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=0, help="repeats (default 101 / 15)")
    ap.add_argument("--sizes", type=int, nargs="+", default=[10**3, 10**6])
    ap.add_argument("--calls", type=int, default=2000, help="calls per single-rotation sample")
    ap.add_argument("--no-import", action="store_true", help="skip the import-time measurement")
    args = ap.parse_args(argv)
    import numba
    import scipy

    print(
        f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"numba {numba.__version__}, threads=1 ({os.environ['OPENBLAS_NUM_THREADS']}), "
        f"{platform.machine()}"
    )
    ops = default_ops()
    missed = []
    for n in args.sizes:
        repeats = args.repeats or (101 if n <= 10**4 else 15)
        rows = measure(ops, n, repeats)
        final = n >= 10**6
        print(f"\nN = {n}  (median of {repeats} interleaved repeats; "
              f"{'targets apply' if final else 'informative only'})")
        print(format_table(rows, judge=True))
        if final:
            missed += [f"{r['name']} (N={n})" for r in rows if not r["passed"]]
    repeats = args.repeats or 31
    rows = measure(single_ops(args.calls), 1, repeats)
    print(f"\nOne rotation per call  (median of {repeats} interleaved repeats of "
          f"{args.calls} calls; targets apply)")
    print(format_table(rows, judge=True))
    missed += [r["name"] for r in rows if not r["passed"]]
    notes = {op.name: op.note for op in ops if op.note}
    if notes:
        print()
        for name, note in notes.items():
            print(f"note - {name}: {note}")
    if not args.no_import:
        t = import_times()
        print(
            f"\nimport rotations, fresh process: {t['cold']:.2f} s with an empty numba cache "
            f"(compiles every kernel), {t['warm']:.2f} s with a warm cache "
            f"(of which import numba: {t['numba']:.2f} s)"
        )
    if missed:
        print("\nMISSED: " + ", ".join(missed))
        return 1
    print("\nevery target met")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
