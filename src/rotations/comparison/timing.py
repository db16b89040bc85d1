"""A side-by-side timing harness: interleaved repeats, medians and ratios from one run.

Timings of different machines, or of different runs on one machine, are not comparable; ratios of
operations timed *together*, interleaved so that frequency changes and background load hit every
candidate alike, are far more stable. :func:`time_side_by_side` does exactly that and nothing
else; :func:`machine_info` records where it ran.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import platform
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "COMPILED_GROUPS",
    "GROUPS",
    "SMALLER",
    "WORDS_MOVED",
    "SideBySide",
    "apply_matrix",
    "blas_threads",
    "calibrate_number",
    "choose_n",
    "compiled_suite",
    "machine_info",
    "measure_compiled",
    "measure_operations",
    "numpy_versus_compiled",
    "operation_suite",
    "prediction_rows",
    "single_threaded_blas",
    "time_per_call",
    "time_side_by_side",
]

Thunk = Callable[[], object]


_SET = (
    "scipy_openblas_set_num_threads64_",
    "openblas_set_num_threads64_",
    "openblas_set_num_threads",
)
_GET = (
    "scipy_openblas_get_num_threads64_",
    "openblas_get_num_threads64_",
    "openblas_get_num_threads",
)


def _openblas() -> tuple[Callable | None, Callable | None]:
    """numpy's OpenBLAS thread setter and getter, found among the loaded libraries (or None)."""
    try:
        with open("/proc/self/maps", encoding="utf-8") as f:
            paths = {ln.split()[-1] for ln in f if "openblas" in ln.lower() and "/" in ln}
    except OSError:
        return None, None
    for path in sorted(paths):
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        setter = next((getattr(lib, n) for n in _SET if hasattr(lib, n)), None)
        getter = next((getattr(lib, n) for n in _GET if hasattr(lib, n)), None)
        if setter is not None and getter is not None:
            getter.restype = ctypes.c_int
            return setter, getter
    return None, None


def blas_threads() -> int | None:
    """Threads numpy's OpenBLAS currently uses (None if it cannot be found)."""
    _, getter = _openblas()
    return int(getter()) if getter is not None else None


@contextlib.contextmanager
def single_threaded_blas() -> Iterator[bool]:
    """Run numpy's OpenBLAS on one thread inside the block, so every candidate uses one core.

    Yields
    ------
    bool
        Whether the thread count could be set (False: OpenBLAS not found, nothing changed).
    """
    setter, getter = _openblas()
    if setter is None or getter is None:
        yield False
        return
    before = int(getter())
    setter(1)
    try:
        yield True
    finally:
        setter(before)


def _numba_version() -> str:
    try:
        from importlib.metadata import version

        return version("numba")
    except Exception:  # pragma: no cover - numba is a dependency
        return "unknown"


def machine_info() -> dict[str, str]:
    """The machine and the versions a measurement was taken with.

    Returns
    -------
    dict
        ``python``, ``numpy``, ``numba``, ``system`` (``platform.platform()``), ``machine``,
        ``processor`` (``platform.processor()``, or the CPU model from ``/proc/cpuinfo`` when
        that is empty) and ``cores`` (``os.cpu_count()``; the ones this process may use in
        parentheses).
    """
    processor = platform.processor()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            model = next(
                (ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name")), ""
            )
    except OSError:
        model = ""
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "numba": _numba_version(),
        "system": platform.platform(),
        "machine": platform.machine(),
        "processor": model or processor or "unknown",
        "cores": f"{os.cpu_count()} ({usable} usable)",
        "BLAS threads": str(blas_threads() or "unknown") + " (1 while timing)",
    }


def time_per_call(f: Thunk, number: int = 1) -> float:
    """Seconds per call of ``f``, timed over ``number`` calls back to back (one sample).

    Parameters
    ----------
    f : callable
        A thunk (no arguments).
    number : int
        Calls in the sample (at least 1).

    Returns
    -------
    float
        Wall-clock seconds of the sample over ``number``.
    """
    if number < 1:
        raise ValueError(f"number: must be at least 1, got {number}")
    t0 = time.perf_counter()
    for _ in range(number):
        f()
    return (time.perf_counter() - t0) / number


def calibrate_number(f: Thunk, min_time: float = 2e-3, max_number: int = 100_000) -> int:
    """How many calls of ``f`` make one sample last at least ``min_time`` seconds.

    Parameters
    ----------
    f : callable
        A thunk (no arguments).
    min_time : float
        Target duration of one timed sample in seconds.
    max_number : int
        Upper bound on the calls per sample.

    Returns
    -------
    int
        A power of two, at least 1.
    """
    number = 1
    while True:
        elapsed = time_per_call(f, number) * number
        if elapsed >= min_time or number >= max_number:
            return number
        number *= 2


@dataclass(frozen=True)
class SideBySide:
    """Result of :func:`time_side_by_side`.

    Attributes
    ----------
    n : int
        Elements processed per call (used for the per-element times).
    repeats : int
        Samples per candidate.
    seconds : dict
        Median seconds per call, by candidate name.
    samples : dict
        All per-call sample times (seconds), by candidate name.
    number : dict
        Calls per sample, by candidate name.
    """

    n: int
    repeats: int
    seconds: dict[str, float]
    samples: dict[str, list[float]] = field(repr=False)
    number: dict[str, int] = field(repr=False)

    def ns_per_element(self, name: str) -> float:
        """Median nanoseconds per element of candidate ``name``."""
        return self.seconds[name] * 1e9 / self.n

    def ratio(self, a: str, b: str) -> float:
        """Median time of ``a`` over median time of ``b`` (above 1: ``a`` is slower)."""
        return self.seconds[a] / self.seconds[b]

    def paired_ratios(self, a: str, b: str) -> np.ndarray:
        """Per-repeat ratios ``a / b``: the two samples of each repeat were taken side by side."""
        return np.asarray(self.samples[a]) / np.asarray(self.samples[b])

    def fast(self, name: str, quantile: float = 0.2) -> float:
        """The ``quantile`` of the per-call sample times of ``name`` (seconds).

        Load on the machine only ever adds time to a sample, so a low quantile estimates the
        undisturbed time better than the median when the machine is busy.
        """
        return float(np.quantile(self.samples[name], quantile))

    def ratio_interval(
        self,
        a: str,
        b: str,
        level: float = 0.95,
        quantile: float = 0.2,
        n_boot: int = 2000,
        seed: int = 0,
    ) -> tuple[float, float, float]:
        """Ratio of the low quantiles of ``a`` and ``b``, and a bootstrap interval for it.

        The repeats are resampled with replacement ``n_boot`` times, keeping the two samples of
        a repeat together (they were taken side by side); the interval holds the central
        ``level`` of the resampled ratios. The resampling is seeded, so the interval is a
        function of the samples alone.

        Returns
        -------
        tuple of float
            ``(ratio, low, high)``, ``ratio = fast(a) / fast(b)``.
        """
        sa, sb = np.asarray(self.samples[a]), np.asarray(self.samples[b])
        rng = np.random.default_rng(seed)
        idx = rng.integers(0, sa.size, size=(n_boot, sa.size))
        boot = np.quantile(sa[idx], quantile, axis=1) / np.quantile(sb[idx], quantile, axis=1)
        tail = 100 * (1 - level) / 2
        low, high = np.percentile(boot, [tail, 100 - tail])
        return self.fast(a, quantile) / self.fast(b, quantile), float(low), float(high)

    def ratio_range(self, a: str, b: str, coverage: float = 0.8) -> tuple[float, float]:
        """The range the paired ratio ``a / b`` fell in on the central ``coverage`` of repeats.

        Wider than the bootstrap interval of the median (it describes single repeats, not their
        median), so a decision taken against it is harder to flip by the noise of another run.
        """
        r = self.paired_ratios(a, b)
        tail = 100 * (1 - coverage) / 2
        low, high = np.percentile(r, [tail, 100 - tail])
        return float(low), float(high)

    def spread(self, name: str) -> float:
        """Interquartile range of the samples of ``name`` over their median (noise gauge)."""
        s = np.asarray(self.samples[name])
        q1, q3 = np.percentile(s, [25, 75])
        return float((q3 - q1) / np.median(s))


def time_side_by_side(
    candidates: Mapping[str, Thunk],
    n: int = 1,
    repeats: int = 7,
    min_time: float = 2e-3,
    warmup: bool = True,
    number: int | None = None,
) -> SideBySide:
    """Time several thunks together: interleaved repeats, median per call.

    Each repeat times every candidate once, in an order rotated from one repeat to the next, so
    that slow drifts of the machine affect all candidates alike. Each sample runs a candidate
    ``number`` times back to back (calibrated so a sample lasts ``min_time``) and records the
    time per call.

    Parameters
    ----------
    candidates : mapping of str to callable
        Name to thunk. Inputs must be prepared outside the thunks.
    n : int
        Elements one call processes (for :meth:`SideBySide.ns_per_element`).
    repeats : int
        Samples per candidate (at least 1).
    min_time : float
        Target seconds per sample.
    warmup : bool
        Calibrate the calls per sample (the first, untimed call warms the thunk up); if False,
        one call per sample and no warm-up.
    number : int, optional
        Calls per sample for every candidate, instead of calibrating; with ``warmup`` each
        candidate is first called once, untimed.

    Returns
    -------
    SideBySide
    """
    if not candidates:
        raise ValueError("candidates: need at least one thunk to time")
    if repeats < 1:
        raise ValueError(f"repeats: must be at least 1, got {repeats}")
    if number is not None and number < 1:
        raise ValueError(f"number: must be at least 1, got {number}")
    names = list(candidates)
    if number is not None:
        if warmup:
            for name in names:
                candidates[name]()
        calls = dict.fromkeys(names, number)
    else:
        # The first call of the calibration is the warm-up.
        calls = {k: calibrate_number(candidates[k], min_time) if warmup else 1 for k in names}
    samples: dict[str, list[float]] = {name: [] for name in names}
    for r in range(repeats):
        shift = r % len(names)
        for name in names[shift:] + names[:shift]:
            samples[name].append(time_per_call(candidates[name], calls[name]))
    seconds = {name: float(np.median(samples[name])) for name in names}
    return SideBySide(n=n, repeats=repeats, seconds=seconds, samples=samples, number=calls)


# --- The operations compared in the book -------------------------------------------------------

#: Numbers read and written per element by each candidate (float64 words), for the memory-traffic
#: prediction: (group, candidate) -> words.
WORDS_MOVED = {
    ("compose", "quaternion"): 4 + 4 + 4,
    ("compose", "matrix"): 9 + 9 + 9,
    ("rotate one vector each", "quaternion"): 4 + 3 + 3,
    ("rotate one vector each", "matrix"): 9 + 3 + 3,
    ("rotate many points", "quaternion, per point"): 3 + 3,
    ("rotate many points", "matrix"): 3 + 3,
}


def _inputs(n: int, seed: int) -> dict:
    from .. import euler_from_matrix, matrix_from_quaternion, random_quaternion

    rng = np.random.default_rng(seed)
    p, q = random_quaternion(n, rng), random_quaternion(n, rng)
    A, B = matrix_from_quaternion(p), matrix_from_quaternion(q)
    return {
        "rng": rng, "p": p, "q": q, "A": A, "B": B,
        "ea": euler_from_matrix(A, "ZYX"), "eb": euler_from_matrix(B, "ZYX"),
        "v": rng.normal(size=(n, 3)),
    }  # fmt: skip


def _compose(d: dict) -> dict[str, Thunk]:
    from .. import euler_from_matrix, matrix_from_euler, quaternion_multiply

    p, q, A, B, ea, eb = d["p"], d["q"], d["A"], d["B"], d["ea"], d["eb"]
    return {
        "quaternion": lambda: quaternion_multiply(p, q),
        "matrix": lambda: np.matmul(A, B),
        "Euler angles": lambda: euler_from_matrix(
            matrix_from_euler(ea, "ZYX") @ matrix_from_euler(eb, "ZYX"), "ZYX", validate=False
        ),
    }


def _rotate_each(d: dict) -> dict[str, Thunk]:
    from .. import rotate_vectors

    q, B, v = d["q"], d["B"], d["v"]
    return {
        "quaternion": lambda: rotate_vectors(q, v),
        "matrix": lambda: np.einsum("nij,nj->ni", B, v),
    }


_BLOCK = 16384


def apply_matrix(R: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``R @ p`` for every row ``p`` of ``v``: ``v @ R.T`` in cache-sized blocks of rows.

    The blocks are those :func:`rotations.rotate_vectors` uses after converting a single
    quaternion, so the matrix path and the converted quaternion path do the same work.

    Parameters
    ----------
    R : ndarray, shape (3, 3)
    v : ndarray, shape (n, 3)

    Returns
    -------
    ndarray, shape (n, 3)
    """
    Rt = np.ascontiguousarray(np.asarray(R).T)
    out = np.empty_like(v)
    for start in range(0, v.shape[0], _BLOCK):
        np.matmul(v[start : start + _BLOCK], Rt, out=out[start : start + _BLOCK])
    return out


def _rotate_many(d: dict) -> dict[str, Thunk]:
    from .. import matrix_from_euler, rotate_vectors

    v, q1, R1, e1 = d["v"], d["q"][0], d["B"][0], d["eb"][0]
    q_many = np.broadcast_to(q1, (v.shape[0], 4))
    return {
        "quaternion, per point": lambda: rotate_vectors(q_many, v),
        "quaternion, convert once": lambda: rotate_vectors(q1, v),
        "matrix": lambda: apply_matrix(R1, v),
        "Euler angles, convert once": lambda: apply_matrix(matrix_from_euler(e1, "ZYX"), v),
    }


def _noisy(d: dict) -> tuple[np.ndarray, np.ndarray]:
    from .. import matrix_from_quaternion

    rng, q = d["rng"], d["q"]
    noisy_q = q * (1 + 1e-6 * rng.normal(size=(q.shape[0], 1)))
    noisy_R = matrix_from_quaternion(q) + 1e-6 * rng.normal(size=(q.shape[0], 3, 3))
    return noisy_q, noisy_R


def _renormalise(d: dict) -> dict[str, Thunk]:
    from .. import nearest_rotation_matrix, quaternion_normalize
    from .drift import gram_schmidt

    noisy_q, noisy_R = _noisy(d)
    return {
        "quaternion (divide by norm)": lambda: quaternion_normalize(noisy_q),
        "matrix (Gram-Schmidt)": lambda: gram_schmidt(noisy_R),
        "matrix (SVD)": lambda: nearest_rotation_matrix(noisy_R),
    }


def _integration_step(d: dict) -> dict[str, Thunk]:
    from .. import matrix_from_quaternion, quaternion_multiply, quaternion_normalize
    from .drift import gram_schmidt

    q, B = d["q"], d["B"]
    dq = quaternion_normalize(d["p"] * [1.0, 1e-3, 1e-3, 1e-3])
    dR = matrix_from_quaternion(dq)
    return {
        "quaternion": lambda: quaternion_normalize(quaternion_multiply(q, dq)),
        "matrix": lambda: gram_schmidt(np.matmul(B, dR)),
    }


def _to_matrix(d: dict) -> dict[str, Thunk]:
    from .. import (
        axis_angle_from_quaternion,
        matrix_from_axis_angle,
        matrix_from_euler,
        matrix_from_quaternion,
        matrix_from_rotation_vector,
    )

    q, eb = d["q"], d["eb"]
    axis, angle = axis_angle_from_quaternion(q)
    rotvec = axis * angle[:, None]
    return {
        "quaternion": lambda: matrix_from_quaternion(q),
        "Euler angles": lambda: matrix_from_euler(eb, "ZYX"),
        "axis-angle": lambda: matrix_from_axis_angle(axis, angle),
        "rotation vector": lambda: matrix_from_rotation_vector(rotvec),
    }


def _from_matrix(d: dict) -> dict[str, Thunk]:
    from .. import (
        axis_angle_from_matrix,
        euler_from_matrix,
        quaternion_from_matrix,
        rotation_vector_from_matrix,
    )

    B = d["B"]
    return {
        "quaternion": lambda: quaternion_from_matrix(B),
        "Euler angles": lambda: euler_from_matrix(B, "ZYX"),
        "axis-angle": lambda: axis_angle_from_matrix(B),
        "rotation vector": lambda: rotation_vector_from_matrix(B),
    }


#: Groups of :func:`operation_suite`: the same job done in each representation.
GROUPS = {
    "compose": _compose,
    "rotate one vector each": _rotate_each,
    "rotate many points": _rotate_many,
    "renormalise": _renormalise,
    "integration step": _integration_step,
    "to matrix": _to_matrix,
    "from matrix": _from_matrix,
}


def operation_suite(
    n: int, groups: tuple[str, ...] | None = None, seed: int = 0
) -> dict[str, dict[str, Thunk]]:
    """Thunks doing the same job in each representation, grouped by task, inputs prepared.

    Parameters
    ----------
    n : int
        Elements per call: rotations, or points for ``"rotate many points"``.
    groups : tuple of str, optional
        Which groups of :data:`GROUPS` to build (default all). ``"compose"``: two batches of
        rotations; ``"rotate one vector each"``: ``n`` rotations, one vector each; ``"rotate many
        points"``: one rotation, ``n`` points; ``"renormalise"``: slightly perturbed rotations
        back onto the group; ``"integration step"``: compose with a small step, then
        renormalise; ``"to matrix"`` / ``"from matrix"``: conversions.
    seed : int
        Seed of the inputs.

    Returns
    -------
    dict
        Group name to ``{candidate name: thunk}``.
    """
    names = tuple(GROUPS) if groups is None else groups
    unknown = [g for g in names if g not in GROUPS]
    if unknown:
        raise ValueError(f"groups: unknown {unknown}; choose from {list(GROUPS)}")
    d = _inputs(n, seed)
    return {g: GROUPS[g](d) for g in names}


def measure_operations(
    n: int,
    groups: tuple[str, ...] | None = None,
    repeats: int = 7,
    seed: int = 0,
    min_time: float = 2e-3,
) -> dict[str, SideBySide]:
    """Time the groups of :func:`operation_suite` side by side, one group at a time.

    Parameters
    ----------
    n : int
        Elements per call.
    groups : tuple of str, optional
        Groups to time (default all).
    repeats : int
        Interleaved samples per candidate.
    seed : int
        Seed of the inputs.
    min_time : float
        Seconds per sample (see :func:`time_side_by_side`).

    Returns
    -------
    dict
        Group name to :class:`SideBySide`.
    """
    suite = operation_suite(n, groups, seed)
    with single_threaded_blas():
        return {
            g: time_side_by_side(c, n=n, repeats=repeats, min_time=min_time)
            for g, c in suite.items()
        }


def choose_n(
    budget_seconds: float,
    groups: tuple[str, ...],
    sizes: tuple[int, ...] = (10**6, 5 * 10**5, 2 * 10**5, 10**5, 5 * 10**4, 10**4),
    repeats: int = 5,
    probe_n: int = 10**4,
) -> int:
    """The largest batch size in ``sizes`` whose timing of ``groups`` should fit the budget.

    One call of every candidate at ``probe_n`` elements gives a cost per element; a run at size
    ``N`` is estimated at ``(repeats + 1) * N * cost`` (the calibration call plus the samples).

    Parameters
    ----------
    budget_seconds : float
        Wall time allowed for :func:`measure_operations` on ``groups``.
    groups : tuple of str
        Groups of :data:`GROUPS`.
    sizes : tuple of int
        Candidate sizes, largest first.
    repeats : int
        Repeats the real run will use.
    probe_n : int
        Size of the probe.

    Returns
    -------
    int
        The first size that fits, or the smallest size.
    """
    per_element = 0.0
    with single_threaded_blas():
        for cands in operation_suite(probe_n, groups).values():
            for f in cands.values():
                f()
                per_element += time_per_call(f) / probe_n
    for size in sizes:
        if (repeats + 1) * size * per_element <= budget_seconds:
            return int(size)
    return int(sizes[-1])


# --- The same jobs as compiled kernels of equal care -------------------------------------------

#: Jobs of :func:`compiled_suite`, each with its reference candidate (the ratio's denominator).
COMPILED_GROUPS = {
    "compose": "matrix",
    "compose Euler angles": "matrix",
    "rotate many points": "matrix",
    "rotate one vector each": "matrix",
    "renormalise": "quaternion (divide by norm)",
    "renormalise by SVD": "quaternion (divide by norm)",
    "integration step": "quaternion",
    "interpolate": "slerp",
}

#: Jobs bound by arithmetic (trigonometric calls, an SVD) run on a fraction of ``n`` so that the
#: timing stays short: job -> divisor of ``n``.
SMALLER = {"compose Euler angles": 10, "integration step": 10, "interpolate": 10,
           "renormalise by SVD": 100}  # fmt: skip


def _compiled_inputs(n: int, seed: int) -> dict:
    from .. import matrix_from_quaternion, random_quaternion

    rng = np.random.default_rng(seed)
    p, q = random_quaternion(n, rng), random_quaternion(n, rng)
    A, B = matrix_from_quaternion(p), matrix_from_quaternion(q)
    return {"rng": rng, "p": p, "q": q, "A": A, "B": B, "v": rng.normal(size=(n, 3))}


_PAGE = 4096
_STAGGER = 64 * 5  # bytes between the page offsets of successive arrays (a cache-line multiple)


def _staggered(a: np.ndarray, slot: int) -> np.ndarray:
    """A contiguous copy of ``a`` whose first byte sits ``slot * 320`` bytes into a page.

    Streaming kernels slow down by large, erratic factors when an input and an output start at
    the same offset within a page (their addresses alias in the processor's store buffer), and
    where numpy's allocator puts an array differs from run to run. Placing every array of a
    timing at its own page offset removes that lottery, for every candidate alike.
    """
    a = np.asarray(a)
    offset = (slot * _STAGGER) % _PAGE
    buf = np.empty(a.nbytes + 2 * _PAGE, dtype=np.uint8)
    start = (-buf.ctypes.data) % _PAGE + offset
    out = buf[start : start + a.nbytes].view(a.dtype).reshape(a.shape)
    out[...] = a
    return out


def compiled_suite(
    n: int, groups: tuple[str, ...] | None = None, seed: int = 0, renorm_every: int = 100
) -> dict[str, dict[str, Thunk]]:
    """Thunks running the compiled kernels of :mod:`.kernels`, inputs and outputs prepared.

    Parameters
    ----------
    n : int
        Elements per call: rotations (pairs for ``"interpolate"``), points for ``"rotate many
        points"``, steps for ``"integration step"`` (one body integrated step by step, the
        angular velocity read afresh each step). The jobs of :data:`SMALLER` use ``n`` divided
        by the divisor given there.
    groups : tuple of str, optional
        Which jobs of :data:`COMPILED_GROUPS` (default all).
    seed : int
        Seed of the inputs.
    renorm_every : int
        Renormalisation cadence of the integration step (the drift experiment's).

    Returns
    -------
    dict
        Job to ``{candidate: thunk}``; the candidates are the keys of
        :data:`rotations.comparison.kernels.KERNELS`.
    """
    from . import kernels as K

    names = tuple(COMPILED_GROUPS) if groups is None else groups
    unknown = [g for g in names if g not in COMPILED_GROUPS]
    if unknown:
        raise ValueError(f"groups: unknown {unknown}; choose from {list(COMPILED_GROUPS)}")
    K.warm_up()
    d = _compiled_inputs(n, seed)
    rng = d["rng"]
    p, q, A, B, v = (_staggered(d[k], i) for i, k in enumerate(("p", "q", "A", "B", "v")))
    o3, o4, o9 = (
        _staggered(np.zeros(sh), 5 + i) for i, sh in enumerate(((n, 3), (n, 4), (n, 3, 3)))
    )

    def part(*arrays, job):
        m = max(1, n // SMALLER[job])
        return [_staggered(a[:m], i) for i, a in enumerate(arrays)]

    out: dict[str, dict[str, Thunk]] = {}
    if "compose" in names:
        out["compose"] = {
            "quaternion": lambda: K.quaternion_multiply(p, q, o4),
            "matrix": lambda: K.matrix_multiply(A, B, o9),
        }
    if "compose Euler angles" in names:
        from .. import euler_from_matrix

        sA, sB, s3, s9 = part(A, B, o3, o9, job="compose Euler angles")
        sa, sb = euler_from_matrix(sA, "ZYX"), euler_from_matrix(sB, "ZYX")
        out["compose Euler angles"] = {
            "matrix": lambda: K.matrix_multiply(sA, sB, s9),
            "Euler angles, through matrices": lambda: K.euler_compose_via_matrix(sa, sb, s3),
            "Euler angles, through quaternions": lambda: K.euler_compose_via_quaternion(sa, sb, s3),
        }
    if "rotate many points" in names:
        q1, R1 = np.ascontiguousarray(q[0]), np.ascontiguousarray(B[0])
        out["rotate many points"] = {
            "matrix": lambda: K.matrix_apply_one(R1, v, o3),
            "quaternion, per point": lambda: K.quaternion_apply_one(q1, v, o3),
            "quaternion, convert once": lambda: K.quaternion_apply_one_convert(q1, v, o3),
        }
    if "rotate one vector each" in names:
        out["rotate one vector each"] = {
            "matrix": lambda: K.matrix_apply_each(B, v, o3),
            "quaternion, per point": lambda: K.quaternion_apply_each(q, v, o3),
            "quaternion, convert each": lambda: K.quaternion_apply_each_convert(q, v, o3),
        }
    if "renormalise" in names or "renormalise by SVD" in names:
        nq = _staggered(q * (1 + 1e-6 * rng.normal(size=(n, 1))), 8)
        nR = _staggered(B + 1e-6 * rng.normal(size=(n, 3, 3)), 9)
    if "renormalise" in names:
        out["renormalise"] = {
            "quaternion (divide by norm)": lambda: K.quaternion_normalize(nq, o4),
            "matrix (Gram-Schmidt)": lambda: K.matrix_gram_schmidt(nR, o9),
            "matrix (Björck step)": lambda: K.matrix_bjorck(nR, o9),
        }
    if "renormalise by SVD" in names:
        sq, sR, s4, s9 = part(nq, nR, o4, o9, job="renormalise by SVD")
        out["renormalise by SVD"] = {
            "quaternion (divide by norm)": lambda: K.quaternion_normalize(sq, s4),
            "matrix (SVD)": lambda: K.matrix_polar_svd(sR, s9),
        }
    if "integration step" in names:
        (omega,) = part(rng.normal(size=(n, 3)), job="integration step")
        q0, R0 = np.ascontiguousarray(p[0]), np.ascontiguousarray(A[0])
        f4, f9 = np.empty(4), np.empty((3, 3))
        out["integration step"] = {
            "quaternion": lambda: K.integrate_quaternion(q0, omega, 1e-3, renorm_every, f4),
            "matrix": lambda: K.integrate_matrix(R0, omega, 1e-3, renorm_every, f9),
        }
    if "interpolate" in names:
        sp_, sq_, sA, sB, s4, s9 = part(p, q, A, B, o4, o9, job="interpolate")
        t = rng.uniform(size=sp_.shape[0])
        out["interpolate"] = {
            "slerp": lambda: K.interpolate_slerp(sp_, sq_, t, s4),
            "nlerp": lambda: K.interpolate_nlerp(sp_, sq_, t, s4),
            "matrix geodesic": lambda: K.interpolate_matrix_geodesic(sA, sB, t, s9),
        }
    return out


def measure_compiled(
    n: int,
    groups: tuple[str, ...] | None = None,
    repeats: int = 15,
    seed: int = 0,
    min_time: float = 2e-3,
    renorm_every: int = 100,
) -> dict[str, SideBySide]:
    """Time the compiled jobs of :func:`compiled_suite` side by side, interleaved across jobs.

    Every kernel is compiled (or loaded from numba's cache) and called once before any timing,
    so no compilation is ever timed. Each repeat takes one sample of every candidate of every
    job (in orders rotated from one repeat to the next), so the samples of a job are spread over
    the whole measurement rather than taken in one stretch: a spell of load on a shared machine
    falls on a few repeats of every job, not on all the repeats of one. Arguments as
    :func:`measure_operations`.

    Returns
    -------
    dict
        Job name to :class:`SideBySide`.
    """
    if repeats < 1:
        raise ValueError(f"repeats: must be at least 1, got {repeats}")
    suite = compiled_suite(n, groups, seed, renorm_every)
    jobs = list(suite)
    samples = {g: {c: [] for c in suite[g]} for g in jobs}
    with single_threaded_blas():
        number = {g: {c: calibrate_number(f, min_time) for c, f in suite[g].items()} for g in jobs}
        for r in range(repeats):
            for g in jobs[r % len(jobs) :] + jobs[: r % len(jobs)]:
                names = list(suite[g])
                shift = r % len(names)
                for c in names[shift:] + names[:shift]:
                    samples[g][c].append(time_per_call(suite[g][c], number[g][c]))
    return {
        g: SideBySide(
            n=max(1, n // SMALLER.get(g, 1)),
            repeats=repeats,
            seconds={c: float(np.median(v)) for c, v in samples[g].items()},
            samples=samples[g],
            number=number[g],
        )
        for g in jobs
    }


def numpy_versus_compiled(n: int, repeats: int = 15, seed: int = 0, min_time: float = 2e-3):
    """The same products through numpy and through a fused compiled loop, side by side.

    Candidates: ``"numpy matmul"`` (``np.matmul`` of ``(n, 3, 3)`` stacks), ``"compiled matrix
    product"``, ``"numpy quaternion product"`` (:func:`rotations.quaternion_multiply`, which
    checks its input and evaluates the formula column by column) and ``"compiled quaternion
    product"``.

    Returns
    -------
    SideBySide
    """
    from .. import quaternion_multiply
    from . import kernels as K

    K.warm_up()
    d = _compiled_inputs(n, seed)
    p, q, A, B = d["p"], d["q"], d["A"], d["B"]
    o4, o9 = np.empty((n, 4)), np.empty((n, 3, 3))
    cands = {
        "numpy matmul": lambda: np.matmul(A, B, out=o9),
        "compiled matrix product": lambda: K.matrix_multiply(A, B, o9),
        "numpy quaternion product": lambda: quaternion_multiply(p, q),
        "compiled quaternion product": lambda: K.quaternion_multiply(p, q, o4),
    }
    with single_threaded_blas():
        return time_side_by_side(cands, n=n, repeats=repeats, min_time=min_time)


def prediction_rows(results: Mapping[str, SideBySide], renorm_every: int = 100) -> list[dict]:
    """Each compiled measurement beside what arithmetic and memory traffic predict.

    For each candidate that is not its job's reference (:data:`COMPILED_GROUPS`), the measured
    time ratio to the reference (fast times with their bootstrap interval,
    :meth:`SideBySide.ratio_interval`), the ratio of the arithmetic operations the two kernels
    compute (:func:`rotations.comparison.counts.kernel_counts`) and of the float64 words they
    read and write (:data:`rotations.comparison.kernels.KERNELS`), which of the two predictions
    the measurement is closer to (in log ratio) and the factor by which it misses it.

    Parameters
    ----------
    results : mapping
        As returned by :func:`measure_compiled`.
    renorm_every : int
        The integration step's renormalisation cadence (for its amortised count).

    Returns
    -------
    list of dict
        Keys ``job``, ``candidate``, ``reference``, ``ns`` (fast time per element),
        ``ratio``, ``low``, ``high``, ``arithmetic``, ``memory``, ``trig`` (whether either kernel
        calls trigonometric functions or an SVD, which the arithmetic count leaves out),
        ``closer`` (``"arithmetic"``, ``"memory"`` or ``"neither"`` when no count exists) and
        ``off`` (measured over the closer prediction).
    """
    from .counts import kernel_counts
    from .kernels import KERNELS

    counts = kernel_counts(renorm_every)
    rows = []
    for job, res in results.items():
        ref = COMPILED_GROUPS[job]
        for cand in res.seconds:
            if cand == ref:
                continue
            ratio, low, high = res.ratio_interval(cand, ref)
            a, b = (job, cand), (job, ref)
            arith = counts[a]["arithmetic"] / counts[b]["arithmetic"] if a in counts else None
            memory = KERNELS[a].words / KERNELS[b].words if KERNELS[b].words else None
            trig = a not in counts or counts[a]["trig"] > 0 or counts[b]["trig"] > 0
            preds = {k: v for k, v in (("arithmetic", arith), ("memory", memory)) if v}
            if preds:
                closer = min(preds, key=lambda k: abs(np.log(ratio / preds[k])))
                off = ratio / preds[closer]
            else:
                closer, off = "neither", float("nan")
            rows.append({
                "job": job, "candidate": cand, "reference": ref,
                "ns": res.fast(cand) * 1e9 / res.n, "ratio": ratio, "low": low, "high": high,
                "arithmetic": arith, "memory": memory, "trig": trig, "closer": closer, "off": off,
            })  # fmt: skip
    return rows
