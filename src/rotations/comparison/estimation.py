"""Measurements for estimating and averaging rotations: accuracy against noise, and cost.

Two jobs are measured, each done the matrix way and the quaternion way:

* **estimate from measurements** (Wahba's problem): Kabsch's SVD of the 3x3 profile matrix
  (a rotation matrix) against Davenport's eigenvector of the 4x4 K (a quaternion) and Shuster's
  QUEST (a quaternion, no LAPACK);
* **average**: the projected mean of rotation matrices (sum, then SVD) against the chordal
  quaternion mean (the 4x4 scatter matrix, then its top eigenvector), beside the naive and
  Euler-angle averages that fail, all judged by their distance from the geodesic mean.

Every candidate of a timing is a compiled kernel (:mod:`rotations._estimation_kernels`, one
``@kernel`` setting) looping over many small problems; the SVD and the symmetric eigensolver
are both LAPACK, called from inside the compiled loop in the same way. Timings are ratios of
candidates timed side by side, interleaved, with the spread over the repeats reported as an
interval. The functions return plain dicts (no formatting) for the chapter and the verdict.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    euler_from_quaternion,
    geodesic_mean_quaternion,
    matrix_from_quaternion,
    mean_quaternion,
    quaternion_angle_distance,
    quaternion_from_euler,
    quaternion_from_matrix,
    quaternion_from_rotation_vector,
    quaternion_multiply,
    quaternion_normalize,
    random_quaternion,
    rotate_vectors,
)
from .timing import single_threaded_blas, time_side_by_side

F64 = NDArray[np.float64]

__all__ = [
    "AVERAGE_METHODS",
    "WAHBA_CANDIDATES",
    "average_measurements",
    "averaging_accuracy",
    "averaging_cost",
    "cluster",
    "estimate_measurements",
    "euler_angle_mean",
    "naive_component_mean",
    "noisy_observations",
    "projected_matrix_mean",
    "ratio_interval",
    "wahba_accuracy",
    "wahba_cost",
]

#: Timing candidates of Wahba's problem: name -> (representation, kernel name).
WAHBA_CANDIDATES = {
    "SVD (Kabsch)": ("matrix", "wahba_svd_batch"),
    "Davenport q-method": ("quaternion", "wahba_davenport_batch"),
    "QUEST": ("quaternion", "wahba_quest_batch"),
}

#: The averages compared, in the order of the chapter's table.
AVERAGE_METHODS = (
    "naive, random signs",
    "naive, signs aligned",
    "Euler ZYX angles",
    "chordal (quaternion)",
    "projected matrix mean",
)


def naive_component_mean(q: ArrayLike) -> F64:
    """Normalised component-wise average of quaternions, signs as given (the naive average).

    Convention: scalar-first ``(w, x, y, z)``. Wrong in general: ``q`` and ``-q`` are the same
    rotation but pull the average in opposite directions.
    """
    return quaternion_normalize(np.mean(np.asarray(q, dtype=float), axis=0))


def euler_angle_mean(q: ArrayLike, seq: str = "ZYX") -> F64:
    """Average the Euler angles (``seq``, scipy's convention) and convert back to a quaternion."""
    angles = euler_from_quaternion(q, seq)
    return quaternion_from_euler(angles.mean(axis=0), seq)


def projected_matrix_mean(q: ArrayLike) -> F64:
    """Arithmetic mean of the rotation matrices, projected onto SO(3) by SVD, as a quaternion."""
    from .._estimation_kernels import kabsch

    M = matrix_from_quaternion(q).mean(axis=0)
    return quaternion_from_matrix(kabsch(np.ascontiguousarray(M)), validate=False)


def cluster(center: ArrayLike, sigma: float, n: int, rng: np.random.Generator) -> F64:
    """``n`` rotations ``center ⊗ exp(ε)`` with rotation vectors ``ε ~ N(0, σ² I)``."""
    eps = quaternion_from_rotation_vector(rng.normal(scale=sigma, size=(n, 3)))
    return quaternion_multiply(np.asarray(center, dtype=float), eps)


def noisy_observations(
    n_problems: int, n_vectors: int, sigma: float, rng: np.random.Generator
) -> tuple[F64, F64, F64]:
    """Wahba problems with known answers: unit ``b``, ``a = R b + noise``.

    Returns
    -------
    a, b : ndarray, shape (n_problems, n_vectors, 3)
        Observations; the noise is Gaussian with standard deviation ``sigma`` per component.
    truth : ndarray, shape (n_problems, 4)
        The rotations used.
    """
    truth = random_quaternion(n_problems, rng)
    b = rng.normal(size=(n_problems, n_vectors, 3))
    b /= np.linalg.norm(b, axis=-1, keepdims=True)
    a = rotate_vectors(truth[:, None, :], b) + rng.normal(scale=sigma, size=b.shape)
    return a, b, truth


def _wahba_solutions(a: F64, b: F64, w: F64) -> dict[str, F64]:
    from .. import _estimation_kernels as E

    return {
        "SVD (Kabsch)": quaternion_from_matrix(E.wahba_svd_batch(a, b, w), validate=False),
        "Davenport q-method": E.wahba_davenport_batch(a, b, w),
        "QUEST": E.wahba_quest_batch(a, b, w),
    }


def wahba_accuracy(
    sigmas: Sequence[float] = (1e-4, 1e-3, 1e-2, 1e-1),
    n_vectors: int = 10,
    n_problems: int = 200,
    seed: int = 0,
    scipy_oracle: bool = True,
) -> list[dict]:
    """Errors of the three Wahba solvers against the true rotation, per noise level.

    Returns
    -------
    list of dict
        One per ``sigma``: ``sigma``; ``median error`` and ``max error`` (rad) per method
        (dicts); ``max difference`` (rad), the largest angle between any two methods' answers
        to the same problem; ``scipy difference`` (rad), the largest angle to
        ``scipy.spatial.transform.Rotation.align_vectors`` (``None`` if not asked).
    """
    rng = np.random.default_rng(seed)
    out = []
    for sigma in sigmas:
        a, b, truth = noisy_observations(n_problems, n_vectors, float(sigma), rng)
        w = np.ones(a.shape[:2])
        sols = _wahba_solutions(a, b, w)
        err = {k: quaternion_angle_distance(v, truth) for k, v in sols.items()}
        ref = sols["SVD (Kabsch)"]
        diff = max(float(quaternion_angle_distance(v, ref).max()) for v in sols.values())
        scipy_diff = None
        if scipy_oracle:
            from scipy.spatial.transform import Rotation

            sq = np.array(
                [Rotation.align_vectors(a[k], b[k])[0].as_quat(scalar_first=True)
                 for k in range(n_problems)]
            )  # fmt: skip
            scipy_diff = max(float(quaternion_angle_distance(v, sq).max()) for v in sols.values())
        out.append(
            {
                "sigma": float(sigma),
                "median error": {k: float(np.median(v)) for k, v in err.items()},
                "max error": {k: float(v.max()) for k, v in err.items()},
                "max difference": diff,
                "scipy difference": scipy_diff,
            }
        )
    return out


def ratio_interval(samples: dict[str, list[float]], a: str, b: str) -> tuple[float, float, float]:
    """Median and interquartile interval of the per-repeat time ratios ``a / b``.

    The candidates of one repeat run back to back (interleaved), so each repeat's ratio is one
    side-by-side measurement; the interval is the middle half (25th to 75th percentile) of them.

    Returns
    -------
    tuple of float
        ``(median, 25th percentile, 75th percentile)``.
    """
    r = np.asarray(samples[a]) / np.asarray(samples[b])
    lo, med, hi = np.percentile(r, [25, 50, 75])
    return float(med), float(lo), float(hi)


def _timed_against(
    thunks: dict[str, Callable[[], object]],
    ref: str,
    *,
    n: int,
    per: str,
    repeats: int,
    min_time: float,
) -> dict:
    """Time ``thunks`` side by side (BLAS on one thread) and state each against ``ref``.

    Returns ``repeats``; ``seconds`` (median per call) and ``us per <per>`` (microseconds per
    one of the ``n`` items a call handles) by candidate; ``ratios``: ``{name: (median, lo,
    hi)}`` of each candidate's paired time over ``ref``'s; ``timing``: the
    :class:`~rotations.comparison.timing.SideBySide` with the per-repeat samples.
    """
    if ref not in thunks:
        raise ValueError(f"ref must be one of {list(thunks)}, got {ref!r}")
    with single_threaded_blas():
        res = time_side_by_side(thunks, n=n, repeats=repeats, min_time=min_time)
    return {
        "repeats": repeats,
        "seconds": dict(res.seconds),
        f"us per {per}": {k: v * 1e6 / n for k, v in res.seconds.items()},
        "ratios": {k: ratio_interval(res.samples, k, ref) for k in thunks},
        "timing": res,
    }


def wahba_cost(
    n_problems: int = 2000, n_vectors: int = 10, repeats: int = 9, min_time: float = 1e-2,
    seed: int = 1,
) -> dict:  # fmt: skip
    """Time the three compiled Wahba solvers side by side on the same problems.

    Returns
    -------
    dict
        ``n_problems``, ``n_vectors``, ``repeats``; ``seconds`` (median per call of the batch)
        and ``us per problem`` by candidate; ``ratios``: ``{name: (median, lo, hi)}`` of each
        candidate's time over the SVD's; ``representation`` by candidate; ``timing``: the
        :class:`~rotations.comparison.timing.SideBySide` with the interleaved per-repeat samples
        (what the verdict's bootstrap rule reads).
    """
    from .. import _estimation_kernels as E

    rng = np.random.default_rng(seed)
    a, b, _ = noisy_observations(n_problems, n_vectors, 1e-2, rng)
    w = np.ones(a.shape[:2])
    kernels = {name: getattr(E, k) for name, (_, k) in WAHBA_CANDIDATES.items()}
    for f in kernels.values():  # compile before timing
        f(a[:2], b[:2], w[:2])
    thunks = {name: (lambda f=f: f(a, b, w)) for name, f in kernels.items()}
    timed = _timed_against(
        thunks, "SVD (Kabsch)", n=n_problems, per="problem", repeats=repeats, min_time=min_time
    )
    return {
        "n_problems": n_problems,
        "n_vectors": n_vectors,
        **timed,
        "representation": {k: rep for k, (rep, _) in WAHBA_CANDIDATES.items()},
    }


def averaging_accuracy(
    sigmas: Sequence[float] = (0.1, 0.8), n: int = 200, seed: int = 2,
    center_zyx: Sequence[float] = (np.radians(179.0), np.radians(10.0), np.radians(5.0)),
) -> list[dict]:  # fmt: skip
    """Distance (rad) of each average from the geodesic mean, on clustered and spread data.

    The rotations are drawn around a centre whose yaw is near 180°, each quaternion then gets a
    random sign (as a sensor or a conversion may return either).

    Returns
    -------
    list of dict
        One per ``sigma``: ``sigma``, ``n``, ``distance`` (``{method: rad}`` for
        :data:`AVERAGE_METHODS`), ``sign invariance`` (largest change of the chordal mean when
        all signs are flipped at random again, rad) and ``spread`` (median angle from the
        geodesic mean, rad).
    """
    rng = np.random.default_rng(seed)
    center = quaternion_from_euler(np.asarray(center_zyx, dtype=float), "ZYX")
    out = []
    for sigma in sigmas:
        q = cluster(center, float(sigma), n, rng)
        q = q * rng.choice([-1.0, 1.0], size=(n, 1))
        g = geodesic_mean_quaternion(q)
        aligned = q * np.where(q @ q[0] < 0, -1.0, 1.0)[:, None]
        means = {
            "naive, random signs": naive_component_mean(q),
            "naive, signs aligned": naive_component_mean(aligned),
            "Euler ZYX angles": euler_angle_mean(q),
            "chordal (quaternion)": mean_quaternion(q),
            "projected matrix mean": projected_matrix_mean(q),
        }
        flipped = mean_quaternion(q * rng.choice([-1.0, 1.0], size=(n, 1)))
        out.append(
            {
                "sigma": float(sigma),
                "n": n,
                "distance": {k: float(quaternion_angle_distance(v, g)) for k, v in means.items()},
                "sign invariance": float(quaternion_angle_distance(flipped, means[
                    "chordal (quaternion)"])),
                "spread": float(np.median(quaternion_angle_distance(q, g))),
            }
        )
    return out


def averaging_cost(
    n_sets: int = 500, n_rotations: int = 50, repeats: int = 9, min_time: float = 1e-2,
    seed: int = 3,
) -> dict:  # fmt: skip
    """Time the chordal mean both ways, compiled, each from its own representation.

    ``quaternion``: the scatter matrix ``Σ qᵢ qᵢᵀ`` (4x4) of ``n_rotations`` quaternions and its
    top eigenvector (LAPACK ``syevd``); ``matrix``: the sum of ``n_rotations`` rotation matrices
    and its projection onto SO(3) (LAPACK ``gesdd``, determinant fix). Both give the same
    rotation (checked: ``max difference``, rad).

    Returns
    -------
    dict
        ``n_sets``, ``n_rotations``, ``repeats``, ``seconds``, ``us per set``, ``ratios``
        (``{name: (median, lo, hi)}`` over the matrix path), ``max difference`` and ``timing``
        (the :class:`~rotations.comparison.timing.SideBySide` with the per-repeat samples).
    """
    from .. import _estimation_kernels as E

    rng = np.random.default_rng(seed)
    center = random_quaternion(n_sets, rng)
    q = quaternion_multiply(
        center[:, None, :], quaternion_from_rotation_vector(rng.normal(scale=0.3, size=(
            n_sets, n_rotations, 3)))
    )
    R = matrix_from_quaternion(q)
    w = np.ones((n_sets, n_rotations))
    qm = E.chordal_mean_batch(q, w)
    Rm = E.projected_matrix_mean_batch(R, w)
    diff = float(quaternion_angle_distance(qm, quaternion_from_matrix(Rm, validate=False)).max())
    thunks = {
        "quaternion (eigenvector)": lambda: E.chordal_mean_batch(q, w),
        "matrix (SVD projection)": lambda: E.projected_matrix_mean_batch(R, w),
    }
    timed = _timed_against(
        thunks, "matrix (SVD projection)", n=n_sets, per="set", repeats=repeats, min_time=min_time
    )
    return {"n_sets": n_sets, "n_rotations": n_rotations, **timed, "max difference": diff}


def estimate_measurements(
    cost: dict | None = None, accuracy: list[dict] | None = None, seed: int = 0
) -> dict:
    """The verdict row "estimate from measurements", as measured numbers.

    Parameters
    ----------
    cost, accuracy : optional
        Results of :func:`wahba_cost` and :func:`wahba_accuracy` already computed (else they
        are measured here, with their defaults and ``seed``).

    Returns
    -------
    dict
        ``task``; ``time``: ``{"matrix": s, "quaternion": s}`` (the faster quaternion method
        stands for the quaternion); ``quaternion method``; ``ratio``, ``interval``: quaternion
        time over matrix time (median, (lo, hi)); ``accuracy``: ``{"matrix": rad,
        "quaternion": rad}``, the median error at the largest noise level; ``max difference``
        (rad) between the methods over all noise levels; ``what``: what the time measures;
        ``timing``: the side-by-side samples of every solver and ``candidates``: the
        representation to its solvers' names in ``timing``.
    """
    cost = cost or wahba_cost(seed=seed + 1)
    accuracy = accuracy or wahba_accuracy(seed=seed, scipy_oracle=False)
    quats = [k for k, (rep, _) in WAHBA_CANDIDATES.items() if rep == "quaternion"]
    best = min(quats, key=lambda k: cost["seconds"][k])
    med, lo, hi = cost["ratios"][best]
    worst = accuracy[-1]
    return {
        "task": "estimate from measurements",
        "time": {"matrix": cost["seconds"]["SVD (Kabsch)"], "quaternion": cost["seconds"][best]},
        "quaternion method": best,
        "ratio": med,
        "interval": (lo, hi),
        "accuracy": {
            "matrix": worst["median error"]["SVD (Kabsch)"],
            "quaternion": worst["median error"][best],
        },
        "sigma": worst["sigma"],
        "max difference": max(r["max difference"] for r in accuracy),
        "what": (
            f"compiled solvers of {cost['n_problems']} Wahba problems of {cost['n_vectors']} "
            "vectors each: profile matrix, then LAPACK SVD (matrix) or the quaternion method "
            "(Davenport: LAPACK eigh of K; QUEST: Newton on its quartic)"
        ),
        "timing": cost.get("timing"),
        "candidates": {
            "matrix": ["SVD (Kabsch)"],
            "quaternion": quats,
        },
    }


def average_measurements(
    cost: dict | None = None, accuracy: list[dict] | None = None, seed: int = 0
) -> dict:
    """The verdict row "average", as measured numbers.

    Returns
    -------
    dict
        ``task``; ``time``: ``{"matrix": s, "quaternion": s}``; ``ratio``, ``interval``:
        quaternion time over matrix time; ``distance``: ``{method: rad}`` from the geodesic
        mean on the spread data set, and ``distance clustered`` on the clustered one (methods
        of :data:`AVERAGE_METHODS`); ``sign invariance`` (rad); ``max difference`` (rad)
        between the two timed means; ``what``; ``timing`` (the side-by-side samples) and
        ``candidates`` (representation to its candidate's name in ``timing``).
    """
    cost = cost or averaging_cost(seed=seed + 3)
    accuracy = accuracy or averaging_accuracy(seed=seed + 2)
    q, m = "quaternion (eigenvector)", "matrix (SVD projection)"
    med, lo, hi = cost["ratios"][q]
    return {
        "task": "average",
        "time": {"matrix": cost["seconds"][m], "quaternion": cost["seconds"][q]},
        "ratio": med,
        "interval": (lo, hi),
        "distance": dict(accuracy[-1]["distance"]),
        "distance clustered": dict(accuracy[0]["distance"]),
        "sign invariance": max(r["sign invariance"] for r in accuracy),
        "what": (
            f"compiled chordal means of {cost['n_sets']} sets of {cost['n_rotations']} "
            "rotations: 4x4 scatter matrix and LAPACK eigh (quaternion) against the sum of "
            "matrices and LAPACK SVD with determinant fix (matrix)"
        ),
        "max difference": cost["max difference"],
        "timing": cost.get("timing"),
        "candidates": {"quaternion": q, "matrix": m},
    }
