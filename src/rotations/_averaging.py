"""Averages of rotations given as quaternions: the chordal (Markley) and geodesic means.

Convention: Hamilton quaternions stored scalar-first ``(w, x, y, z)``; ``q`` and ``-q`` are the
same rotation, and both means are invariant under flipping the sign of any input.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._alignment import UNIQUE_RTOL
from ._axis_angle import quaternion_from_rotation_vector, rotation_vector_from_quaternion
from ._quaternion import quaternion_canonical, quaternion_conjugate, quaternion_multiply
from ._validation import as_float_array

F64 = NDArray[np.float64]

__all__ = ["geodesic_mean_quaternion", "mean_quaternion"]


def _set(q: ArrayLike, weights: ArrayLike | None) -> tuple[F64, F64]:
    qa = as_float_array(q, "q", (4,), "quaternion")
    lead = qa.shape[:-1]
    flat = qa.reshape(-1, 4)
    if flat.shape[0] == 0:
        raise ValueError("q: the mean of no rotations is undefined, got an empty array")
    unit = K.normalize(flat, "q")
    if weights is None:
        w = np.ones(flat.shape[0])
    else:
        wa = as_float_array(weights, "weights", (), "weight")
        if wa.shape != lead:
            raise ValueError(f"weights: expected shape {lead}, one per quaternion, got {wa.shape}")
        w = np.ascontiguousarray(wa.reshape(-1))
        if (w < 0).any():
            i = int(np.flatnonzero(w < 0)[0])
            raise ValueError(f"weights: must be non-negative, got {float(w[i])!r} at index {i}")
        if not w.sum() > 0:
            raise ValueError("weights: at least one weight must be positive, got all zero")
    return unit, w


def mean_quaternion(q: ArrayLike, weights: ArrayLike | None = None) -> F64:
    """Chordal L2 mean of rotations: the top eigenvector of ``M = Σ wᵢ qᵢ qᵢᵀ`` (Markley).

    The unit quaternion ``q̄`` maximising ``q̄ᵀ M q̄ = Σ wᵢ (q̄ · qᵢ)²``; each term is
    ``cos²(θᵢ/2)`` with ``θᵢ`` the angle between ``q̄`` and ``qᵢ``, so it does not change when
    any ``qᵢ`` flips sign. It is also the rotation matrix nearest (Frobenius) to the weighted
    mean of the rotation matrices, and equals ``scipy``'s ``Rotation.mean``.

    Convention: scalar-first Hamilton quaternions, normalised internally; result with
    ``w >= 0``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions; all of them are averaged.
    weights : array_like, shape (...), optional
        Non-negative weights, one per quaternion, not all zero (default all 1).

    Returns
    -------
    q_mean : ndarray, shape (4,)

    Raises
    ------
    ValueError
        Empty input, a zero quaternion, NaN/inf, wrong shapes, negative or all-zero weights, or
        a mean that is not unique (the two largest eigenvalues of ``M`` within ``1e-10`` of the
        largest, e.g. two rotations a half turn apart).

    See Also
    --------
    geodesic_mean_quaternion : The mean of the angles themselves (Karcher mean).

    References
    ----------
    Markley, F. L., Cheng, Y., Crassidis, J. L., Oshman, Y. (2007). Averaging quaternions. Journal
    of Guidance, Control, and Dynamics 30(4), 1193-1197.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The sign of each quaternion does not matter (``q`` and ``-q`` are one rotation):

    >>> p, q = rt.random_quaternion(2, rng=1)
    >>> m = rt.mean_quaternion([p, -q])
    >>> bool(rt.quaternion_angle_distance(m, rt.mean_quaternion([p, q])) < 1e-12)
    True
    """
    from . import _estimation_kernels as E

    unit, w = _set(q, weights)
    vals, vecs = np.linalg.eigh(E.quaternion_scatter(unit, w))
    if not vals[3] - vals[2] > UNIQUE_RTOL * vals[3]:
        raise ValueError(
            "q: the chordal mean is not unique (the two largest eigenvalues of Σ w q qᵀ are "
            f"{vals[3]!r} and {vals[2]!r})"
        )
    return quaternion_canonical(vecs[:, 3])


def geodesic_mean_quaternion(
    q: ArrayLike, weights: ArrayLike | None = None, *, tol: float = 1e-13, max_iter: int = 100
) -> F64:
    """Geodesic (Karcher) mean: the rotation minimising ``Σ wᵢ θᵢ²``, by fixed-point iteration.

    Starting from :func:`mean_quaternion`, repeat ``q̄ ← q̄ exp(Σ wᵢ log(q̄* qᵢ) / Σ wᵢ)`` with the
    logarithms taken as rotation vectors (angles in ``[0, π]``, so signs do not matter) until the
    step is shorter than ``tol`` radians. The minimiser is unique when the rotations lie within
    a ball of radius π/2 around it.

    Convention: scalar-first Hamilton quaternions, normalised internally; result with
    ``w >= 0``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.
    weights : array_like, shape (...), optional
        Non-negative weights, not all zero.
    tol : float
        Step length (radians) at which the iteration stops.
    max_iter : int
        Iterations allowed.

    Returns
    -------
    q_mean : ndarray, shape (4,)

    Raises
    ------
    ValueError
        As :func:`mean_quaternion`, or if the iteration has not converged after ``max_iter``
        steps.

    See Also
    --------
    mean_quaternion : The chordal mean, in closed form.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Two rotations about one axis average to the turn halfway between them:

    >>> qs = [rt.quaternion_from_euler([a, 0.0, 0.0], "ZYX") for a in (0.2, 1.0)]
    >>> q = rt.geodesic_mean_quaternion(qs)
    >>> bool(np.allclose(q, rt.quaternion_from_euler([0.6, 0.0, 0.0], "ZYX")))
    True
    """
    unit, w = _set(q, weights)
    m = mean_quaternion(unit, w)
    wn = w / w.sum()
    step = np.inf
    for _ in range(max_iter):
        rel = quaternion_multiply(quaternion_conjugate(m), unit)
        delta = wn @ rotation_vector_from_quaternion(rel)
        m = quaternion_multiply(m, quaternion_from_rotation_vector(delta))
        m /= np.linalg.norm(m)
        step = float(np.linalg.norm(delta))
        if step < tol:
            return quaternion_canonical(m)
    raise ValueError(
        f"q: the geodesic mean did not converge in {max_iter} iterations (last step {step:.3g} "
        "rad); the rotations may be spread too widely for a unique mean"
    )
