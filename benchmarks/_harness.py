"""Side-by-side timing of ``rotations`` operations against reference anchors.

Import this module *before* numpy is imported anywhere if the single-thread
setting is to take effect (BLAS reads the variables once, at load time)::

    from benchmarks._harness import default_ops, measure, format_table
    rows = measure(default_ops(), n=10**5, repeats=7)
    print(format_table(rows))

Each operation is timed interleaved with its anchor (project, anchor, anchor,
project, ... so that drift and frequency changes hit both alike) by
:func:`rotations.comparison.timing.time_side_by_side`, the one timing harness of the
book's comparison too; the median
of the repeats is reported as nanoseconds per element (batch operations) or per
call (single-rotation operations, each sample a loop of calls), and the ratio
project/anchor is compared with the target. :func:`import_times` measures the
compile time of a first import with an empty numba cache, and a warm import.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
from collections.abc import Callable  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from typing import Any  # noqa: E402

import numpy as np  # noqa: E402

from rotations.comparison.timing import time_side_by_side  # noqa: E402

__all__ = ["Op", "default_ops", "format_table", "import_times", "measure", "single_ops"]

Thunk = Callable[[], Any]


@dataclass(frozen=True)
class Op:
    """One benchmarked operation.

    Attributes
    ----------
    name : str
        What is measured.
    anchor : str
        What it is compared against.
    target : float
        Upper bound for the ratio project/anchor (at large N).
    setup : callable
        ``setup(n, rng) -> (project_thunk, anchor_thunk)``; the thunks take no
        argument and do the whole batch of ``n`` elements (inputs prepared
        outside the timing).
    note : str
        Free-form remark printed under the table.
    calls : int
        0 for a batch operation (one call per sample, timed per element); otherwise the
        operation acts on a single rotation and each sample is a loop of ``calls`` calls,
        timed per call.
    """

    name: str
    anchor: str
    target: float
    setup: Callable[[int, np.random.Generator], tuple[Thunk, Thunk]]
    note: str = ""
    calls: int = 0


def measure(ops: list[Op], n: int, repeats: int = 7, seed: int = 0) -> list[dict[str, Any]]:
    """Time each operation beside its anchor.

    Parameters
    ----------
    ops : list of Op
    n : int
        Batch size (elements per call).
    repeats : int
        Timed repeats of each side (after one warm-up call each), interleaved.
    seed : int
        Seed of the input data.

    Returns
    -------
    list of dict
        One dict per op with keys ``name``, ``anchor``, ``n`` (1 for a single-rotation
        op), ``project_ns``, ``anchor_ns`` (median nanoseconds per element, or per call),
        ``ratio``, ``target`` and ``passed``.
    """
    rows = []
    for op in ops:
        rng = np.random.default_rng(seed)
        size = 1 if op.calls else n
        proj, anch = op.setup(size, rng)
        # One warm-up call each, then interleaved samples (project, anchor, anchor, project, ...)
        # of one call (a batch op) or of ``op.calls`` calls (a single-rotation op).
        timed = time_side_by_side(
            {"project": proj, "anchor": anch}, n=size, repeats=repeats, number=op.calls or 1
        )
        p_ns = timed.ns_per_element("project")
        a_ns = timed.ns_per_element("anchor")
        ratio = p_ns / a_ns
        rows.append(
            {
                "name": op.name,
                "anchor": op.anchor,
                "n": size,
                "project_ns": p_ns,
                "anchor_ns": a_ns,
                "ratio": ratio,
                "target": op.target,
                "passed": ratio <= op.target,
                "note": op.note,
            }
        )
    return rows


def format_table(rows: list[dict[str, Any]], judge: bool = True) -> str:
    """Render rows from :func:`measure` as a fixed-width text table."""
    head = (
        f"{'operation':<40} {'anchor':<36} {'N':>8} {'ns/op':>9} {'anchor':>9} "
        f"{'ratio':>7} {'target':>7}  {'':4}"
    )
    lines = [head, "-" * len(head)]
    for r in rows:
        verdict = ("PASS" if r["passed"] else "MISS") if judge else ""
        lines.append(
            f"{r['name']:<40} {r['anchor']:<36} {r['n']:>8} {r['project_ns']:>9.2f} "
            f"{r['anchor_ns']:>9.2f} {r['ratio']:>7.3f} {'<=' + format(r['target'], 'g'):>7}  "
            f"{verdict:4}"
        )
    return "\n".join(lines)


# --------------------------------------------------------------------------- #
# The operations of the speed targets.
# --------------------------------------------------------------------------- #


def _quats(n: int, rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _rot_one_many(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    import rotations as rt

    q = _quats(1, rng)[0]
    v = rng.normal(size=(n, 3))
    R = rt.matrix_from_quaternion(q)
    return (lambda: rt.rotate_vectors(q, v)), (lambda: v @ R.T)


def _rot_many_many(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    q = _quats(n, rng)
    v = rng.normal(size=(n, 3))
    r = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.rotate_vectors(q, v)), (lambda: r.apply(v))


def _qmul(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    import quaternion as npq

    import rotations as rt

    p = _quats(n, rng)
    q = _quats(n, rng)
    P = npq.as_quat_array(p)
    Q = npq.as_quat_array(q)
    return (lambda: rt.quaternion_multiply(p, q)), (lambda: P * Q)


def _q2m(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    q = _quats(n, rng)
    r = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.matrix_from_quaternion(q)), (lambda: r.as_matrix())


def _m2q(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    R = rt.matrix_from_quaternion(_quats(n, rng))
    return (lambda: rt.quaternion_from_matrix(R)), (
        lambda: Rotation.from_matrix(R, assume_valid=True)
    )


def _m2q_novalidate(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    R = rt.matrix_from_quaternion(_quats(n, rng))
    return (lambda: rt.quaternion_from_matrix(R, validate=False)), (
        lambda: Rotation.from_matrix(R, assume_valid=True)
    )


def _e2q(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    e = rng.uniform(-np.pi, np.pi, size=(n, 3))
    e[:, 1] *= 0.5
    return (lambda: rt.quaternion_from_euler(e, "ZYX")), (lambda: Rotation.from_euler("ZYX", e))


def _q2e(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    q = _quats(n, rng)
    r = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.euler_from_quaternion(q, "ZYX")), (lambda: r.as_euler("ZYX"))


def _slerp(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    import quaternion as npq

    import rotations as rt

    p = _quats(n, rng)
    q = _quats(n, rng)
    t = rng.uniform(size=n)
    P = npq.as_quat_array(p)
    Q = npq.as_quat_array(q)
    return (lambda: rt.slerp(p, q, t)), (lambda: np.slerp_vectorized(P, Q, t))


def _one_qmul(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    p, q = _quats(2, rng)
    r1 = Rotation.from_quat(p, scalar_first=True)
    r2 = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.quaternion_multiply(p, q)), (lambda: r1 * r2)


def _one_rotate(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    q = _quats(1, rng)[0]
    v = rng.normal(size=3)
    r = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.rotate_vectors(q, v)), (lambda: r.apply(v))


def _one_q2m(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    q = _quats(1, rng)[0]
    r = Rotation.from_quat(q, scalar_first=True)
    return (lambda: rt.matrix_from_quaternion(q)), (lambda: r.as_matrix())


def _one_e2q(n: int, rng: np.random.Generator) -> tuple[Thunk, Thunk]:
    from scipy.spatial.transform import Rotation

    import rotations as rt

    e = rng.uniform(-1.0, 1.0, size=3)
    return (lambda: rt.quaternion_from_euler(e, "ZYX")), (lambda: Rotation.from_euler("ZYX", e))


def single_ops(calls: int = 2000) -> list[Op]:
    """Operations on one rotation, one call at a time (targets: per-call ratios)."""
    return [
        Op("quaternion_multiply, one pair", "scipy Rotation r1 * r2", 0.25, _one_qmul,
           calls=calls),
        Op("rotate_vectors, one q, one v", "scipy Rotation.apply", 0.5, _one_rotate,
           calls=calls),
        Op("matrix_from_quaternion, one q", "scipy Rotation.as_matrix", 1.0, _one_q2m,
           calls=calls),
        Op("quaternion_from_euler 'ZYX', one", "scipy Rotation.from_euler", 0.5, _one_e2q,
           calls=calls),
    ]


def import_times() -> dict[str, float]:
    """Seconds for ``import rotations`` in fresh processes: cold and warm numba cache.

    Returns
    -------
    dict
        ``cold``: the first import with an empty cache directory (``NUMBA_CACHE_DIR``), which
        compiles every kernel; ``warm``: the next import, which loads them from that cache;
        ``numba``: ``import numba`` alone (part of both).
    """
    code = "import time; t = time.perf_counter(); import {}; print(time.perf_counter() - t)"

    def run(module: str, cache: str) -> float:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        res = subprocess.run(
            [sys.executable, "-c", code.format(module)],
            capture_output=True, text=True, env=env, check=True,
        )
        return float(res.stdout.strip().splitlines()[-1])

    with tempfile.TemporaryDirectory(prefix="rotations-numba-") as cache:
        cold = run("rotations", cache)
        warm = run("rotations", cache)
        numba = run("numba", cache)
    return {"cold": cold, "warm": warm, "numba": numba}


def default_ops(include_extras: bool = True) -> list[Op]:
    """The operations with their anchors and targets (ratios at N = 10^6)."""
    ops = [
        Op("quaternion_multiply, N pairs", "numpy-quaternion p * q", 1.0, _qmul),
        Op("rotate_vectors, 1 q x N v", "v @ R.T (numpy matmul)", 1.0, _rot_one_many),
        Op("rotate_vectors, N q x N v", "scipy Rotation.apply", 0.5, _rot_many_many),
        Op("matrix_from_quaternion", "scipy Rotation.as_matrix", 0.8, _q2m),
        Op(
            "quaternion_from_matrix (validated)",
            "scipy from_matrix(assume_valid=True)",
            2.0,
            _m2q,
            "validation on: R^T R = I within 1e-6 and det > 0 checked for every matrix",
        ),
        Op("quaternion_from_euler 'ZYX'", "scipy Rotation.from_euler", 0.1, _e2q),
        Op("euler_from_quaternion 'ZYX'", "scipy Rotation.as_euler", 0.3, _q2e),
        Op("slerp, N pairs", "numpy-quaternion slerp_vectorized", 0.5, _slerp),
    ]
    if include_extras:
        ops.append(
            Op(
                "quaternion_from_matrix(validate=False)",
                "scipy from_matrix(assume_valid=True)",
                2.0,
                _m2q_novalidate,
                "extra: the same without the rotation check",
            )
        )
    return ops
