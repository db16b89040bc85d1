"""Numerical drift of long chains of compositions, in float32 and float64, and renormalisation.

A chain applies the same small step rotation again and again, ``R_{k+1} = R_k dR`` and
``q_{k+1} = q_k dq``, which is what integrating a constant angular velocity with a fixed time
step does. Steps are sequential, so the loop runs over steps and is vectorised over several
independent chains (one random step rotation each). The quaternion step is carried out as the
product with the 4x4 matrix of right multiplication by ``dq``: exactly the 16 multiplications
and 12 additions of the Hamilton product, in the chain's own floating-point type (the functions
of :mod:`rotations` always return float64, so they cannot run a float32 chain).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .. import matrix_from_quaternion, nearest_rotation_matrix, quaternion_from_axis_angle

__all__ = [
    "DriftResult",
    "choose_steps",
    "drift_experiment",
    "gram_schmidt",
    "norm_error",
    "normalize_quaternions",
    "orthogonality_error",
    "renormalisation_errors",
    "right_multiplication_matrix",
]


def right_multiplication_matrix(p: np.ndarray) -> np.ndarray:
    """The 4x4 matrix ``M(p)`` with ``q p = M(p) q`` (Hamilton product, scalar first).

    Parameters
    ----------
    p : ndarray, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4, 4)
        Same dtype as ``p``.
    """
    w, x, y, z = np.moveaxis(np.asarray(p), -1, 0)
    rows = [
        [w, -x, -y, -z],
        [x, w, z, -y],
        [y, -z, w, x],
        [z, y, -x, w],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def orthogonality_error(R: np.ndarray) -> np.ndarray:
    """Frobenius norm of ``R^T R - I``, computed in float64.

    Parameters
    ----------
    R : ndarray, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (...)
    """
    R = np.asarray(R, dtype=np.float64)
    defect = np.swapaxes(R, -1, -2) @ R - np.eye(3)
    return np.sqrt((defect**2).sum(axis=(-2, -1)))


def norm_error(q: np.ndarray) -> np.ndarray:
    """``| |q| - 1 |``, computed in float64.

    Parameters
    ----------
    q : ndarray, shape (..., 4)

    Returns
    -------
    ndarray, shape (...)
    """
    q = np.asarray(q, dtype=np.float64)
    return np.abs(np.sqrt((q**2).sum(axis=-1)) - 1.0)


def normalize_quaternions(q: np.ndarray) -> np.ndarray:
    """Divide by the norm, keeping the dtype (one square root and four multiplications each)."""
    q = np.asarray(q)
    return q * (1.0 / np.sqrt((q * q).sum(axis=-1, keepdims=True))).astype(q.dtype)


def gram_schmidt(R: np.ndarray) -> np.ndarray:
    """Re-orthonormalise matrices by Gram-Schmidt on the first two columns plus a cross product.

    Parameters
    ----------
    R : ndarray, shape (..., 3, 3)
        Nearly orthogonal matrices (any float dtype, kept).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Rotation matrices (columns ``e1``, ``e2``, ``e1 x e2``).
    """
    R = np.asarray(R)
    a, b = R[..., :, 0], R[..., :, 1]
    e1 = a / np.sqrt((a * a).sum(axis=-1, keepdims=True))
    b = b - (e1 * b).sum(axis=-1, keepdims=True) * e1
    e2 = b / np.sqrt((b * b).sum(axis=-1, keepdims=True))
    e3 = np.cross(e1, e2)
    return np.stack([e1, e2, e3], axis=-1).astype(R.dtype, copy=False)


@dataclass(frozen=True)
class DriftResult:
    """Errors of the chains of :func:`drift_experiment` at the checkpoints.

    Attributes
    ----------
    steps : ndarray of int
        Step counts at which the errors were recorded.
    n_chains : int
        Independent chains per configuration.
    renorm_every : int
        Renormalisation period of the renormalised chains (steps).
    step_angle : float
        Angle of each step rotation (radians).
    errors : dict
        ``(kind, dtype, renormalised)`` to the worst error over the chains at each checkpoint,
        where ``kind`` is ``"matrix"`` (orthogonality error) or ``"quaternion"`` (norm error),
        ``dtype`` is ``"float32"`` or ``"float64"`` and ``renormalised`` a bool.
    angle_errors : dict
        Same keys: worst angle (radians) between the chain's rotation (projected to a rotation)
        and the exact one, at the last step.
    seconds : float
        Wall time of the run.
    """

    steps: np.ndarray
    n_chains: int
    renorm_every: int
    step_angle: float
    errors: dict
    angle_errors: dict
    seconds: float

    @property
    def n_steps(self) -> int:
        """Total steps of each chain."""
        return int(self.steps[-1])

    def final(self, kind: str, dtype: str, renormalised: bool = False) -> float:
        """Worst error over the chains after the last step."""
        return float(self.errors[(kind, dtype, renormalised)][-1])


def _checkpoints(n_steps: int, count: int = 60) -> np.ndarray:
    pts = np.unique(np.round(np.logspace(0, np.log10(n_steps), count)).astype(int))
    return pts[pts >= 1]


def _angle_between(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    c = (np.trace(np.swapaxes(Ra, -1, -2) @ Rb, axis1=-2, axis2=-1) - 1.0) / 2.0
    s = (
        np.linalg.norm(
            np.stack(
                [
                    (Ra.swapaxes(-1, -2) @ Rb)[..., 2, 1] - (Ra.swapaxes(-1, -2) @ Rb)[..., 1, 2],
                    (Ra.swapaxes(-1, -2) @ Rb)[..., 0, 2] - (Ra.swapaxes(-1, -2) @ Rb)[..., 2, 0],
                    (Ra.swapaxes(-1, -2) @ Rb)[..., 1, 0] - (Ra.swapaxes(-1, -2) @ Rb)[..., 0, 1],
                ],
                axis=-1,
            ),
            axis=-1,
        )
        / 2.0
    )
    return np.arctan2(s, c)


def drift_experiment(
    n_steps: int,
    n_chains: int = 8,
    step_angle: float = 1e-3,
    renorm_every: int = 100,
    seed: int = 0,
) -> DriftResult:
    """Compose a small rotation ``n_steps`` times, as matrices and as quaternions.

    Four configurations (matrix / quaternion, float32 / float64) run side by side, each with
    ``n_chains`` chains left alone and ``n_chains`` copies renormalised every ``renorm_every``
    steps (Gram-Schmidt for matrices, division by the norm for quaternions).

    Parameters
    ----------
    n_steps : int
        Steps per chain.
    n_chains : int
        Independent chains per configuration (random axes).
    step_angle : float
        Angle of the step rotation, radians.
    renorm_every : int
        Period of renormalisation of the renormalised copies.
    seed : int
        Seed of the step axes.

    Returns
    -------
    DriftResult
    """
    if n_steps < 1:
        raise ValueError(f"n_steps: must be at least 1, got {n_steps}")
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n_chains, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    dq64 = quaternion_from_axis_angle(axes, np.full(n_chains, step_angle))
    dR64 = matrix_from_quaternion(dq64)
    steps = _checkpoints(n_steps)
    dtypes = {"float32": np.float32, "float64": np.float64}
    mats, quats, dRs, dMs = {}, {}, {}, {}
    for name, dt in dtypes.items():
        # Rows 0..n-1 are left alone, rows n..2n-1 are renormalised.
        mats[name] = np.broadcast_to(np.eye(3, dtype=dt), (2 * n_chains, 3, 3)).copy()
        q0 = np.zeros((2 * n_chains, 1, 4), dtype=dt)
        q0[..., 0] = 1
        quats[name] = q0
        dRs[name] = np.concatenate([dR64, dR64]).astype(dt)
        # Row-vector form of q <- q dq: q_row @ M(dq)^T.
        dMs[name] = np.swapaxes(
            right_multiplication_matrix(np.concatenate([dq64, dq64])), -1, -2
        ).astype(dt)
    errors = {
        (k, d, r): np.empty(len(steps))
        for k in ("matrix", "quaternion")
        for d in dtypes
        for r in (False, True)
    }
    half = slice(n_chains, 2 * n_chains)
    t0 = time.perf_counter()
    ci = 0
    matmul = np.matmul
    m32, m64, q32, q64 = mats["float32"], mats["float64"], quats["float32"], quats["float64"]
    d32, d64, e32, e64 = dRs["float32"], dRs["float64"], dMs["float32"], dMs["float64"]
    for k in range(1, n_steps + 1):
        matmul(m32, d32, out=m32)
        matmul(m64, d64, out=m64)
        matmul(q32, e32, out=q32)
        matmul(q64, e64, out=q64)
        if k % renorm_every == 0:
            for name in dtypes:
                mats[name][half] = gram_schmidt(mats[name][half])
                quats[name][half] = normalize_quaternions(quats[name][half])
        if k == steps[ci]:
            for name in dtypes:
                oe = orthogonality_error(mats[name])
                ne = norm_error(quats[name][:, 0, :])
                errors[("matrix", name, False)][ci] = oe[:n_chains].max()
                errors[("matrix", name, True)][ci] = oe[half].max()
                errors[("quaternion", name, False)][ci] = ne[:n_chains].max()
                errors[("quaternion", name, True)][ci] = ne[half].max()
            ci += 1
    seconds = time.perf_counter() - t0
    exact = matrix_from_quaternion(
        quaternion_from_axis_angle(axes, np.full(n_chains, step_angle * n_steps))
    )
    exact2 = np.concatenate([exact, exact])
    angle_errors = {}
    for name in dtypes:
        Rm = nearest_rotation_matrix(mats[name].astype(np.float64))
        Rq = matrix_from_quaternion(quats[name][:, 0, :].astype(np.float64))
        am, aq = _angle_between(Rm, exact2), _angle_between(Rq, exact2)
        for r, sl in ((False, slice(0, n_chains)), (True, half)):
            angle_errors[("matrix", name, r)] = float(am[sl].max())
            angle_errors[("quaternion", name, r)] = float(aq[sl].max())
    return DriftResult(
        steps=steps,
        n_chains=n_chains,
        renorm_every=renorm_every,
        step_angle=step_angle,
        errors=errors,
        angle_errors=angle_errors,
        seconds=seconds,
    )


def choose_steps(
    budget_seconds: float, target: int = 10**6, n_chains: int = 8, probe: int = 5000
) -> int:
    """The largest "round" step count up to ``target`` that fits ``budget_seconds``.

    Times a probe run of ``probe`` steps, extrapolates linearly, and rounds down to 1, 2 or 5
    times a power of ten.

    Parameters
    ----------
    budget_seconds : float
        Wall time allowed for :func:`drift_experiment`.
    target : int
        The step count wanted.
    n_chains : int
        Chains per configuration (as in the real run).
    probe : int
        Steps of the timing probe.

    Returns
    -------
    int
        At least ``min(probe, target)``.
    """
    t0 = time.perf_counter()
    drift_experiment(probe, n_chains=n_chains)
    per_step = (time.perf_counter() - t0) / probe
    affordable = int(budget_seconds / per_step)
    if affordable >= target:
        return int(target)
    exponent = int(np.floor(np.log10(max(affordable, 1))))
    best = 10**exponent
    for m in (2, 5):
        if m * 10**exponent <= affordable:
            best = m * 10**exponent
    return int(max(min(best, target), min(probe, target)))


def renormalisation_errors(n: int = 10**4, noise: float = 1e-6, seed: int = 0) -> dict:
    """Error left by each renormalisation of slightly perturbed rotations, as angles.

    Each method is the compiled kernel of :mod:`.kernels` the timings measure.

    Parameters
    ----------
    n : int
        Number of perturbed rotations.
    noise : float
        Size of the Gaussian perturbation of every entry / component.
    seed : int
        Seed.

    Returns
    -------
    dict
        Method (``"quaternion (divide by norm)"``, ``"matrix (Gram-Schmidt)"``, ``"matrix
        (Björck step)"``, ``"matrix (SVD)"``) to ``{"before", "after", "moved", "from_true"}``:
        the worst norm or orthogonality error before and after; the worst angle (radians)
        between the result (projected onto the rotations) and the nearest rotation of the same
        input (what the repair itself turns; the nearest unit quaternion of ``q`` is ``q/|q|``);
        and the worst angle between the result and the rotation before the perturbation.
    """
    from .. import quaternion_angle_distance, random_quaternion
    from . import kernels as K

    rng = np.random.default_rng(seed)
    q = random_quaternion(n, rng)
    R = matrix_from_quaternion(q)
    noisy_q = q + noise * rng.normal(size=q.shape)
    noisy_R = R + noise * rng.normal(size=(n, 3, 3))
    qn = np.empty_like(noisy_q)
    K.quaternion_normalize(noisy_q, qn)
    nearest = np.empty_like(noisy_R)
    K.matrix_polar_svd(noisy_R, nearest)
    out = {
        "quaternion (divide by norm)": {
            "before": float(norm_error(noisy_q).max()),
            "after": float(norm_error(qn).max()),
            "moved": float(quaternion_angle_distance(qn, noisy_q).max()),
            "from_true": float(quaternion_angle_distance(qn, q).max()),
        }
    }
    for name, f in (
        ("matrix (Gram-Schmidt)", K.matrix_gram_schmidt),
        ("matrix (Björck step)", K.matrix_bjorck),
        ("matrix (SVD)", K.matrix_polar_svd),
    ):
        res = np.empty_like(noisy_R)
        f(noisy_R, res)
        projected = nearest_rotation_matrix(res)
        out[name] = {
            "before": float(orthogonality_error(noisy_R).max()),
            "after": float(orthogonality_error(res).max()),
            "moved": float(_angle_between(projected, nearest).max()),
            "from_true": float(_angle_between(projected, R).max()),
        }
    return out
