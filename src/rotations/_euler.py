"""Euler angles for all 12 axis sequences, intrinsic and extrinsic.

Convention: sequences are strings as in ``scipy.spatial.transform.Rotation``:
uppercase = intrinsic (rotating axes), ``"ZYX"`` with angles ``(a, b, c)``
means ``R = R_z(a) R_y(b) R_x(c)``; lowercase = extrinsic (fixed axes),
``"xyz"`` with angles ``(a, b, c)`` means ``R = R_z(c) R_y(b) R_x(a)``.
Angles are in radians and ordered as the letters.  Rotations are active,
acting on column vectors; quaternions are scalar-first Hamilton.
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._matrix import ROTATION_ATOL, shepperd_rows
from ._validation import (
    GimbalLockWarning,
    as_rows,
    check_finite,
    euler_arg,
    explain_quaternion,
    is_vector,
    matrix_arg,
    parse_seq,
    quaternion_arg,
)

F64 = NDArray[np.float64]

#: Default distance (radians) of the middle angle from its singular value
#: (0 or π for proper Euler, ±π/2 for Tait-Bryan) treated as gimbal lock.
LOCK_TOL = 1e-7

__all__ = [
    "LOCK_TOL",
    "euler_from_matrix",
    "euler_from_quaternion",
    "matrix_from_euler",
    "quaternion_from_euler",
]


def _levi(i: int, j: int, k: int) -> int:
    return (i - j) * (j - k) * (k - i) // 2


#: Per sequence: the kernel arguments of both directions (parsed once per sequence).
_PLANS: dict[str, tuple[tuple[int, ...], tuple[int, int, int, bool, bool]]] = {}


def _plan(seq: object) -> tuple[tuple[int, ...], tuple[int, int, int, bool, bool]]:
    """Kernel arguments for ``seq``: ``(e0, e1, e2, c0, c1, c2)`` and ``(i, j, k, sym, ext)``.

    To a quaternion: intrinsic ``"ABC"`` multiplies ``q_A(a) q_B(b) q_C(c)``; extrinsic
    ``"abc"`` multiplies ``q_c(c) q_b(b) q_a(a)`` (axes and angle columns in product order).
    From a quaternion: the extrinsic axis order ``(i, j, k)`` of Bernardes & Viollet, ``k``
    replaced by the remaining axis for a proper (symmetric) sequence.
    """
    plan = _PLANS.get(seq) if isinstance(seq, str) else None
    if plan is not None:
        return plan
    axes, intrinsic = parse_seq(seq)
    cols = [0, 1, 2]
    to_q = (*axes, *cols) if intrinsic else (*axes[::-1], *cols[::-1])
    i, j, k = axes if not intrinsic else axes[::-1]
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    plan = (to_q, (i, j, k, symmetric, not intrinsic))
    assert isinstance(seq, str)
    _PLANS[seq] = plan
    return plan


def quaternion_from_euler(angles: ArrayLike, seq: str) -> F64:
    """Unit quaternion of Euler angles.

    Convention: ``seq`` as in scipy (uppercase intrinsic, lowercase extrinsic,
    angles ordered as the letters, radians); scalar-first Hamilton quaternion.
    Intrinsic ``"ABC"``: ``q = ±q_A(a) q_B(b) q_C(c)``; extrinsic ``"abc"``:
    ``q = ±q_c(c) q_b(b) q_a(a)``, the sign chosen so that ``w >= 0``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Angles in radians, in the order of the letters of ``seq``.
    seq : str
        One of the 12 sequences, e.g. ``"ZYX"`` (intrinsic) or ``"xyz"``
        (extrinsic).

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions, the canonical representative of ``±q`` (as
        :func:`~rotations.quaternion_canonical`): ``w >= 0``, and when ``w == 0`` the first
        non-zero component is positive.

    Raises
    ------
    ValueError
        Malformed sequence, NaN/inf, wrong trailing shape.

    See Also
    --------
    euler_from_quaternion : The inverse map.
    matrix_from_euler : The same as a matrix.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")   # yaw a quarter turn
    >>> np.round(q, 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> R = rt.matrix_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")
    >>> bool(np.allclose(rt.matrix_from_quaternion(q), R))
    True
    """
    to_q, _ = _plan(seq)
    if is_vector(angles, 3):
        out = np.empty(4)
        if K.quaternion_from_euler_one(angles, *to_q, out) < 0:
            return out
    a = euler_arg(angles, finite=False)
    flat = as_rows(a, 1)
    out, bad = K.quaternion_from_euler_rows(flat, *to_q, np.empty((flat.shape[0], 4)))
    if bad >= 0:
        check_finite(a, "angles", "Euler angle triple")
    return out.reshape((*a.shape[:-1], 4))


def matrix_from_euler(angles: ArrayLike, seq: str) -> F64:
    """Rotation matrix of Euler angles.

    Convention: ``seq`` as in scipy (uppercase intrinsic ``R = R_A(a) R_B(b)
    R_C(c)``, lowercase extrinsic ``R = R_c(c) R_b(b) R_a(a)``), radians,
    active rotation of column vectors.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Angles in radians, in the order of the letters of ``seq``.
    seq : str
        One of the 12 sequences, upper- or lowercase.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    See Also
    --------
    euler_from_matrix : The inverse map.
    elementary_matrix : The three factors.
    quaternion_from_euler : The same as a quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Intrinsic ``"ZYX"`` is ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``, the same as extrinsic
    ``"xyz"`` with the angles reversed:

    >>> yaw, pitch, roll = 0.4, 0.2, -0.3
    >>> R = rt.matrix_from_euler([yaw, pitch, roll], "ZYX")
    >>> Rz, Ry, Rx = (rt.elementary_matrix(a, t) for a, t in zip("zyx", (yaw, pitch, roll)))
    >>> bool(np.allclose(R, Rz @ Ry @ Rx))
    True
    >>> bool(np.allclose(R, rt.matrix_from_euler([roll, pitch, yaw], "xyz")))
    True
    """
    to_q, _ = _plan(seq)
    a = euler_arg(angles, finite=False)
    flat = as_rows(a, 1)
    q, bad = K.quaternion_from_euler_rows(flat, *to_q, np.empty((flat.shape[0], 4)))
    if bad >= 0:
        check_finite(a, "angles", "Euler angle triple")
    R, _ = K.matrix_from_quaternion_rows(q, np.empty((q.shape[0], 3, 3)))
    return R.reshape((*a.shape[:-1], 3, 3))


def _warn_lock(nlock: int, n: int, lock_tol: float) -> None:
    if nlock:
        warnings.warn(
            GimbalLockWarning(
                f"gimbal lock for {nlock} of {n} rotation(s): the middle angle is within "
                f"{lock_tol:g} rad of its singular value, so only the sum/difference of the "
                f"first and third angles is determined; the third angle was set to 0 and the "
                f"first carries the combined rotation"
            ),
            stacklevel=3,
        )


def euler_from_quaternion(q: ArrayLike, seq: str, *, lock_tol: float = LOCK_TOL) -> F64:
    """Euler angles of a quaternion (Bernardes & Viollet 2022, as in scipy).

    Convention: ``seq`` as in scipy (uppercase intrinsic, lowercase extrinsic,
    angles ordered as the letters), radians, scalar-first Hamilton quaternion.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions (any norm and sign).
    seq : str
        One of the 12 sequences, upper- or lowercase.
    lock_tol : float, optional
        Distance (radians) of the middle angle from its singular value (0 or π
        for proper Euler sequences, ±π/2 for Tait-Bryan) treated as gimbal
        lock; default 1e-7 like scipy.

    Returns
    -------
    angles : ndarray, shape (..., 3)
        First and third angle in ``[-π, π]``; middle angle in ``[-π/2, π/2]``
        (Tait-Bryan) or ``[0, π]`` (proper Euler).  At gimbal lock the third
        angle is 0 and the first carries the combined rotation; the angles
        always rebuild the rotation (to about ``lock_tol`` near lock).

    Warns
    -----
    GimbalLockWarning
        Once per call if any rotation is at or near gimbal lock.

    See Also
    --------
    quaternion_from_euler : The inverse map.
    euler_from_matrix : The same from a matrix.

    References
    ----------
    Bernardes, E., Viollet, S. (2022). Quaternion to Euler angles conversion: a direct, general and
    computationally efficient method. PLoS ONE 17(11), e0276302.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = rt.quaternion_from_euler([0.1, 0.2, 0.3], "xyz")
    >>> np.round(rt.euler_from_quaternion(q, "xyz"), 12)
    array([0.1, 0.2, 0.3])
    >>> np.round(rt.euler_from_quaternion(q, "ZYX"), 12)   # extrinsic xyz is intrinsic ZYX reversed
    array([0.3, 0.2, 0.1])
    """
    _, from_q = _plan(seq)
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    out, nlock, bad = K.euler_from_quaternion_rows(
        flat, *from_q, float(lock_tol), np.empty((flat.shape[0], 3))
    )
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
    _warn_lock(nlock, out.shape[0], lock_tol)
    return out.reshape((*qa.shape[:-1], 3))


def euler_from_matrix(
    R: ArrayLike,
    seq: str,
    *,
    validate: bool = True,
    atol: float = ROTATION_ATOL,
    lock_tol: float = LOCK_TOL,
) -> F64:
    """Euler angles of a rotation matrix.

    Convention: ``seq`` as in scipy (uppercase intrinsic, lowercase extrinsic,
    angles ordered as the letters), radians, active rotation of column vectors.
    Goes through the exact Shepperd quaternion, then as
    :func:`euler_from_quaternion`.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    seq : str
        One of the 12 sequences.
    validate, atol
        Rotation check as in :func:`~rotations.quaternion_from_matrix`.
    lock_tol : float, optional
        As in :func:`euler_from_quaternion`.

    Returns
    -------
    angles : ndarray, shape (..., 3)

    Warns
    -----
    GimbalLockWarning
        Once per call if any rotation is at or near gimbal lock.

    See Also
    --------
    matrix_from_euler : The inverse map.
    euler_from_quaternion : The same from a quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Intrinsic ``"ZYX"`` angles (yaw, pitch, roll) come back from their matrix:

    >>> R = rt.matrix_from_euler([0.4, 0.2, -0.3], "ZYX")
    >>> np.round(rt.euler_from_matrix(R, "ZYX"), 12)
    array([ 0.4,  0.2, -0.3])

    The pitch is returned in ``[-π/2, π/2]``, so the twin triple gives the same angles:

    >>> twin = rt.matrix_from_euler([0.4 + np.pi, np.pi - 0.2, -0.3 + np.pi], "ZYX")
    >>> np.round(rt.euler_from_matrix(twin, "ZYX"), 12)
    array([ 0.4,  0.2, -0.3])
    """
    _, from_q = _plan(seq)
    Ra = matrix_arg(R, finite=False)
    q = shepperd_rows(as_rows(Ra, 2), validate, atol, "R")
    out, nlock, _ = K.euler_from_quaternion_rows(
        q, *from_q, float(lock_tol), np.empty((q.shape[0], 3))
    )
    _warn_lock(nlock, out.shape[0], lock_tol)
    return out.reshape((*Ra.shape[:-2], 3))
