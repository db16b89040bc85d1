"""Rotation matrices and their conversions.

Convention: right-handed axes, active rotations of column vectors
(``p' = R @ p``), radians, scalar-first Hamilton quaternions ``(w, x, y, z)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._validation import (
    as_rows,
    check_finite,
    check_rotation_block,
    explain_quaternion,
    is_vector,
    matrix_arg,
    parse_axis,
    parse_count,
    quaternion_arg,
    rotation_error,
    scalar_arg,
)

F64 = NDArray[np.float64]

#: Default tolerance for accepting a matrix as a rotation.
ROTATION_ATOL = 1e-6

__all__ = [
    "ROTATION_ATOL",
    "elementary_matrix",
    "identity_matrix",
    "is_rotation_matrix",
    "matrix_from_quaternion",
    "nearest_rotation_matrix",
    "quaternion_from_matrix",
]


def identity_matrix(shape: int | tuple[int, ...] = ()) -> F64:
    """Identity rotation matrix (matrices).

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading (batch) shape.

    Returns
    -------
    R : ndarray, shape ``(*shape, 3, 3)``

    Raises
    ------
    ValueError
        If ``shape`` is not a non-negative int or a tuple of them (a float, bool or string
        count is refused, not rounded or read).

    See Also
    --------
    identity_quaternion : The identity as a quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.identity_matrix()
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> rt.identity_matrix(5).shape
    (5, 3, 3)
    """
    lead = parse_count(shape, "shape")
    return np.broadcast_to(np.eye(3), (*lead, 3, 3)).copy()


def elementary_matrix(axis: str, angle: ArrayLike) -> F64:
    """Rotation matrix about a coordinate axis: ``R_x``, ``R_y`` or ``R_z``.

    Convention: right-handed, active, column vectors, radians:
    ``elementary_matrix("z", π/2) @ [1, 0, 0] == [0, 1, 0]``.

    Parameters
    ----------
    axis : {"x", "y", "z"}
        The coordinate axis (0, 1, 2 also accepted).
    angle : array_like, shape (...)
        Angle(s) in radians.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    See Also
    --------
    matrix_from_euler : Products of three of them.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A quarter turn about z takes x to y (active rotation of column vectors):

    >>> R = rt.elementary_matrix("z", np.pi / 2)
    >>> np.round(R @ [1.0, 0.0, 0.0], 12)
    array([0., 1., 0.])

    Angles broadcast:

    >>> rt.elementary_matrix("x", [0.0, 0.1, 0.2]).shape
    (3, 3, 3)
    """
    i = parse_axis(axis)
    th = scalar_arg(angle, "angle", "angle")
    c = np.cos(th)
    s = np.sin(th)
    j, k = (i + 1) % 3, (i + 2) % 3
    out = np.zeros((*th.shape, 3, 3))
    out[..., i, i] = 1.0
    out[..., j, j] = c
    out[..., k, k] = c
    out[..., k, j] = s
    out[..., j, k] = -s
    return out


def matrix_from_quaternion(q: ArrayLike) -> F64:
    """Rotation matrix of a quaternion.

    Convention: scalar-first Hamilton quaternion, active rotation of column
    vectors: ``matrix_from_quaternion(q) @ v == rotate_vectors(q, v)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions (any norm; ``q`` and ``-q`` give the same matrix).

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        Zero quaternion, NaN/inf, wrong trailing shape.

    See Also
    --------
    quaternion_from_matrix : The inverse map.
    rotate_vectors : Rotating vectors without forming the matrix.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    ``q`` and ``-q`` give the same matrix:

    >>> q = np.array([np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)])   # a quarter turn about z
    >>> np.round(rt.matrix_from_quaternion(q), 12)
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> bool(np.allclose(rt.matrix_from_quaternion(-q), rt.matrix_from_quaternion(q)))
    True
    """
    if is_vector(q, 4):
        out = np.empty((3, 3))
        if K.matrix_from_quaternion_one(q, out) < 0:
            return out
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    out, bad = K.matrix_from_quaternion_rows(flat, np.empty((flat.shape[0], 3, 3)))
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape((*qa.shape[:-1], 3, 3))


def shepperd_rows(R: F64, validate: bool, atol: float, name: str) -> F64:
    """Canonical unit quaternions of C-contiguous ``(n, 3, 3)`` rotation matrices."""
    out, bad = K.quaternion_from_matrix_rows(
        R, bool(validate), float(atol), np.empty((R.shape[0], 4))
    )
    if bad >= 0:
        check_finite(R, name, "matrix")
        if validate:
            check_rotation_block(R[bad : bad + 1], bad, atol, name)
        raise ValueError(
            f"{name}: matrix entries must be small enough for a finite quaternion, got "
            f"{R[bad].tolist()} at flattened index {bad}"
        )
    return out


def nearest_rotation_matrix(R: ArrayLike) -> F64:
    """Nearest rotation matrix in the Frobenius norm (orthogonal Procrustes, by SVD).

    Convention: the result ``U diag(1, 1, det(U V^T)) V^T`` is a proper
    rotation (det +1) acting on column vectors.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Any real matrices of rank at least 2.

    Returns
    -------
    R_rot : ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape, or rank below 2 (no unique nearest rotation).

    See Also
    --------
    is_rotation_matrix : Whether a matrix already is one.

    References
    ----------
    Higham, N. J. (1986). Computing the polar decomposition - with applications. SIAM Journal on
    Scientific and Statistical Computing 7(4), 1160-1174.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A rotation that has drifted is repaired, and a rotation is its own nearest one:

    >>> R = rt.elementary_matrix("x", 0.7)
    >>> drifted = R + 1e-4 * np.random.default_rng(0).normal(size=(3, 3))
    >>> bool(rt.is_rotation_matrix(rt.nearest_rotation_matrix(drifted), atol=1e-12))
    True
    >>> bool(np.allclose(rt.nearest_rotation_matrix(R), R))
    True
    """
    Ra = matrix_arg(R)
    if Ra.size == 0:
        return Ra.copy()
    u, s, vt = np.linalg.svd(Ra)
    degenerate = ~(s[..., 1] > 1e-12 * s[..., 0])
    if degenerate.any():
        idx = tuple(int(i) for i in np.argwhere(degenerate)[0])
        raise ValueError(
            f"R: matrix must have rank at least 2 for a unique nearest rotation, got "
            f"singular values {s[idx]} at index {idx}"
        )
    d = np.linalg.det(u @ vt)
    u[..., :, 2] *= np.where(d < 0, -1.0, 1.0)[..., None]
    return u @ vt


def is_rotation_matrix(R: ArrayLike, atol: float = ROTATION_ATOL) -> NDArray[np.bool_]:
    """Whether each matrix is a rotation: ``|R^T R - I| <= atol`` entrywise and ``det > 0``.

    Convention: proper rotations (SO(3)); reflections, scalings and shears fail.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    atol : float, optional
        Absolute tolerance on each entry of ``R^T R - I`` (default 1e-6).

    Returns
    -------
    ok : ndarray of bool, shape (...)

    See Also
    --------
    nearest_rotation_matrix : The rotation closest to any matrix.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A reflection is orthogonal but not a rotation (its determinant is -1):

    >>> rt.is_rotation_matrix(rt.elementary_matrix("y", 0.3))
    array(True)
    >>> rt.is_rotation_matrix(np.stack([np.eye(3), np.diag([1.0, 1.0, -1.0])]))
    array([ True, False])
    """
    Ra = matrix_arg(R)
    flat = Ra.reshape(-1, 3, 3)
    err, det = rotation_error(flat)
    return ((err <= atol) & (det > 0)).reshape(Ra.shape[:-2])


def quaternion_from_matrix(
    R: ArrayLike,
    nearest: bool = False,
    *,
    validate: bool = True,
    atol: float = ROTATION_ATOL,
) -> F64:
    """Unit quaternion (canonical: ``w >= 0``) of a rotation matrix.

    Convention: active rotation of column vectors, scalar-first Hamilton
    quaternion; exact inverse of :func:`matrix_from_quaternion` up to sign. The result is
    the canonical representative of ``±q`` (as :func:`quaternion_canonical`): ``w >= 0``,
    and when ``w == 0`` (half turns) its first non-zero component is positive.

    Uses Shepperd's method: the row of ``4 q q^T`` with the largest diagonal
    entry is normalised, which is accurate for every rotation, including
    180° turns and the near-identity.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    nearest : bool, optional
        If True, first replace each matrix by its nearest rotation (SVD, see
        :func:`nearest_rotation_matrix`) instead of validating it.
    validate : bool, optional
        Check (default) that every matrix is a rotation: each entry of
        ``R^T R - I`` within ``atol`` and ``det(R) > 0``.  Set False to skip
        the check (garbage in, garbage out; NaN/inf are still rejected).
    atol : float, optional
        Tolerance of the rotation check, default 1e-6.

    Returns
    -------
    q : ndarray, shape (..., 4)
        With ``w >= 0`` (first non-zero component positive when ``w == 0``).

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape, or (with ``validate`` and not
        ``nearest``) a matrix that is not a rotation within ``atol``:
        reflections, scalings and shears are rejected.

    See Also
    --------
    matrix_from_quaternion : The inverse map.
    nearest_rotation_matrix : Repairing a matrix that has drifted.

    References
    ----------
    Shepperd, S. W. (1978). Quaternion from rotation matrix. Journal of Guidance and Control 1(3),
    223-224.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The result is canonical (``w >= 0``), and a half turn (``w = 0``) is no special case:

    >>> np.round(rt.quaternion_from_matrix(rt.elementary_matrix("z", np.pi / 2)), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> np.round(rt.quaternion_from_matrix(np.diag([1.0, -1.0, -1.0])), 12)
    array([0., 1., 0., 0.])
    """
    Ra = matrix_arg(R, finite=nearest)
    if nearest:
        Ra = nearest_rotation_matrix(Ra)
    q = shepperd_rows(as_rows(Ra, 2), validate and not nearest, atol, "R")
    return q.reshape((*Ra.shape[:-2], 4))
