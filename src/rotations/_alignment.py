"""Rotations estimated from directions: Wahba's problem and the shortest arc.

Convention: Hamilton quaternions stored scalar-first ``(w, x, y, z)``, active rotations of
column vectors. :func:`align_vectors` follows ``scipy.spatial.transform.Rotation.align_vectors``:
it returns the rotation that takes the vectors ``b`` onto the vectors ``a``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._matrix import quaternion_from_matrix
from ._quaternion import quaternion_canonical
from ._validation import as_float_array, broadcast_flat

F64 = NDArray[np.float64]

__all__ = ["UNIQUE_RTOL", "WAHBA_METHODS", "align_vectors", "quaternion_from_two_vectors"]

#: The methods :func:`align_vectors` offers.
WAHBA_METHODS = ("svd", "davenport", "quest")

#: Relative gap below which an optimum counts as not unique (Wahba's problem, the mean).
UNIQUE_RTOL = 1e-10


def quaternion_from_two_vectors(a: ArrayLike, b: ArrayLike) -> F64:
    """Smallest rotation taking the direction of ``a`` to the direction of ``b`` (shortest arc).

    Convention: active rotation, ``rotate_vectors(q, a)`` is parallel to ``b``; scalar-first
    Hamilton quaternion, the canonical one of ``±q`` (:func:`quaternion_canonical`: ``w > 0``,
    or for a half turn ``w = 0`` and the first non-zero of ``x, y, z`` positive). The rotation
    turns about ``a × b`` by the angle between the vectors, computed as ``w = |â + b̂| / 2``
    with the vector part of length ``|â − b̂| / 2``, which stays accurate near parallel and
    antiparallel input.

    For antiparallel vectors every axis perpendicular to ``a`` gives a smallest rotation (a half
    turn); when ``|â × b̂| <= 1e-15`` and ``â · b̂ < 0`` the one returned is about ``eₖ × â``
    with ``k`` the index of the smallest ``|âₖ|``, the axis scipy's ``align_vectors`` picks for a
    single pair, its sign made canonical (and the identity when ``â · b̂ > 0``).

    Parameters
    ----------
    a : array_like, shape (..., 3)
        Start directions (non-zero; the length does not matter).
    b : array_like, shape (..., 3)
        End directions (non-zero); leading axes broadcast with those of ``a``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        For a zero vector, NaN/inf, a wrong trailing shape or non-broadcastable leading shapes.

    See Also
    --------
    align_vectors : The best rotation for several pairs.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = rt.quaternion_from_two_vectors([1.0, 0.0, 0.0], [0.0, 2.0, 0.0])
    >>> np.round(q, 6)                       # a quarter turn about z; lengths do not matter
    array([0.707107, 0.      , 0.      , 0.707107])
    """
    from . import _estimation_kernels as E

    aa = as_float_array(a, "a", (3,), "vector")
    ba = as_float_array(b, "b", (3,), "vector")
    shape, (af, bf) = broadcast_flat([(aa, 1, "a"), (ba, 1, "b")])
    u = K.normalize(af, "a", "direction vector")
    v = K.normalize(bf, "b", "direction vector")
    return quaternion_canonical(E.shortest_arc(u, v)).reshape((*shape, 4))


def _weights(weights: ArrayLike | None, n: int) -> F64:
    if weights is None:
        return np.ones(n)
    w = as_float_array(weights, "weights", (), "weight")
    if w.shape != (n,):
        raise ValueError(f"weights: expected shape ({n},), one per vector pair, got {w.shape}")
    if (w < 0).any():
        i = int(np.flatnonzero(w < 0)[0])
        raise ValueError(f"weights: must be non-negative, got {float(w[i])!r} at index {i}")
    return np.ascontiguousarray(w)


def _pairs(a: ArrayLike, b: ArrayLike, weights: ArrayLike | None) -> tuple[F64, F64, F64]:
    aa = as_float_array(a, "a", (3,), "vector")
    ba = as_float_array(b, "b", (3,), "vector")
    if aa.ndim > 2 or ba.ndim > 2:
        raise ValueError(
            f"a, b: expected shape (3,) or (n, 3), got {aa.shape} and {ba.shape} "
            "(align_vectors solves one problem; it does not broadcast)"
        )
    if aa.shape != ba.shape:
        raise ValueError(f"a, b: expected the same shape, got {aa.shape} and {ba.shape}")
    aa = np.ascontiguousarray(aa.reshape(-1, 3))
    ba = np.ascontiguousarray(ba.reshape(-1, 3))
    if aa.shape[0] == 0:
        raise ValueError("a, b: expected at least one vector pair, got none")
    return aa, ba, _weights(weights, aa.shape[0])


def align_vectors(
    a: ArrayLike, b: ArrayLike, weights: ArrayLike | None = None, method: str = "svd"
) -> F64:
    """Rotation that best takes the vectors ``b`` onto the vectors ``a`` (Wahba's problem).

    Minimises ``½ Σ wᵢ |aᵢ − R bᵢ|²`` over rotations ``R``, so ``rotate_vectors(q, b) ≈ a``, as
    ``scipy.spatial.transform.Rotation.align_vectors(a, b, weights)`` does. Convention:
    scalar-first Hamilton quaternion with ``w >= 0``, active rotation. The vectors' lengths act
    as weights (normalise them to weigh directions only).

    Three methods give the same optimum:

    * ``"svd"``: Kabsch's ``R = U diag(1, 1, det(U Vᵀ)) Vᵀ`` from the SVD ``B = U Σ Vᵀ`` of the
      profile matrix ``B = Σ wᵢ aᵢ bᵢᵀ``, converted to a quaternion;
    * ``"davenport"``: the unit eigenvector of the largest eigenvalue of Davenport's 4x4 ``K``
      (``qᵀ K q = tr(R(q) Bᵀ)``);
    * ``"quest"``: Shuster's QUEST, Newton's method on the characteristic quartic of ``K`` from
      the upper bound ``Σ wᵢ |aᵢ| |bᵢ|``, then ``q ∝ (γ, (αI + βS + S²) z)`` evaluated in the
      given ``b`` frame and in the frames turned by π about x, y and z (sequential rotations),
      keeping the best conditioned of the four.

    Special case, as in scipy: a single pair (``a``, ``b`` of shape ``(3,)`` or ``(1, 3)``) has
    infinitely many optimal rotations; the smallest one, :func:`quaternion_from_two_vectors`
    ``(b, a)``, is returned and ``weights`` and ``method`` do not matter.

    Parameters
    ----------
    a : array_like, shape (3,) or (n, 3)
        Vectors in the target frame.
    b : array_like, shape (3,) or (n, 3)
        The same vectors observed in the source frame.
    weights : array_like, shape (n,), optional
        Non-negative, finite weights (default all 1). Unlike scipy, an infinite weight (scipy's
        exact constraint) is not accepted.
    method : {"svd", "davenport", "quest"}

    Returns
    -------
    q : ndarray, shape (4,)
        Unit quaternion of the optimal rotation.

    Raises
    ------
    ValueError
        If the shapes differ or are not ``(3,)``/``(n, 3)``, a weight is negative or not
        finite, ``method`` is unknown, a single pair holds a zero vector, or (two or more
        pairs) the optimum is not unique: all pairs parallel, all weights zero, or
        ``s₂ + det(B)/|det(B)| s₃ <= 1e-10 s₁`` for the singular values ``s`` of ``B``. Scipy
        1.17 only warns ("Optimal rotation is not uniquely or poorly defined") in the first
        cases and returns one of the optima.

    See Also
    --------
    quaternion_from_two_vectors : The exact answer for a single pair of vectors.

    References
    ----------
    Kabsch, W. (1976). A solution for the best rotation to relate two sets of vectors. Acta
    Crystallographica A32, 922-923.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = rt.random_quaternion(rng=0)
    >>> b = np.eye(3)                  # three directions seen in the source frame
    >>> a = rt.rotate_vectors(q, b)    # the same directions in the target frame
    >>> bool(rt.quaternion_angle_distance(rt.align_vectors(a, b), q) < 1e-12)
    True
    """
    from . import _estimation_kernels as E

    if method not in WAHBA_METHODS:
        raise ValueError(f"method: expected one of {WAHBA_METHODS}, got {method!r}")
    aa, ba, w = _pairs(a, b, weights)
    if aa.shape[0] == 1:
        return quaternion_from_two_vectors(ba[0], aa[0])
    B = E.profile_matrix(aa, ba, w)
    s = np.linalg.svd(B, compute_uv=False)
    gap = s[1] + np.sign(np.linalg.det(B)) * s[2]
    if not gap > UNIQUE_RTOL * s[0]:
        raise ValueError(
            "a, b: the optimal rotation is not unique (needs at least two non-parallel vector "
            f"pairs with non-zero weight); singular values of B = Σ w a bᵀ are {s}"
        )
    a3, b3, w2 = aa[None], ba[None], w[None]
    if method == "svd":
        q = quaternion_from_matrix(E.wahba_svd_batch(a3, b3, w2)[0], validate=False)
    elif method == "davenport":
        q = E.wahba_davenport_batch(a3, b3, w2)[0]
    else:
        q = E.wahba_quest_batch(a3, b3, w2)[0]
    return quaternion_canonical(q)
