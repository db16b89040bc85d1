"""Interpolation between rotations: slerp, nlerp, and the naive ones.

Convention: scalar-first Hamilton quaternions ``(w, x, y, z)``; matrices act
on column vectors; Euler angles in radians ordered as the sequence letters.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._euler import matrix_from_euler
from ._validation import (
    broadcast_flat,
    check_finite,
    euler_arg,
    explain_quaternion,
    matrix_arg,
    pair_rows,
    quaternion_arg,
    scalar_arg,
)

F64 = NDArray[np.float64]

__all__ = ["euler_lerp", "matrix_lerp", "nlerp", "slerp"]


def _t(t: ArrayLike, finite: bool = True) -> F64:
    return scalar_arg(t, "t", "interpolation parameter", finite)


def _ends(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> tuple[tuple[int, ...], list[F64]]:
    a = quaternion_arg(q0, "q0", finite=False)
    b = quaternion_arg(q1, "q1", finite=False)
    ta = _t(t, finite=False)
    return pair_rows([(a, 1, "q0"), (b, 1, "q1"), (ta, 0, "t")])


def _explain_ends(q0: F64, q1: F64, t: F64, row: int) -> None:
    check_finite(q0, "q0", "quaternion")
    check_finite(q1, "q1", "quaternion")
    check_finite(t, "t", "interpolation parameter")
    explain_quaternion(q0, "q0", row)
    explain_quaternion(q1, "q1", row)


def slerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> F64:
    """Spherical linear interpolation along the shorter arc.

    Convention: scalar-first Hamilton quaternions; ``slerp(q0, q1, 0) = q̂0``,
    ``slerp(q0, q1, 1) = ±q̂1`` (the sign that makes the arc shorter), with
    constant angular velocity in between.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        Non-zero end quaternions (normalised internally).
    t : array_like, shape (...)
        Interpolation parameter(s); ``q0``, ``q1`` and ``t`` broadcast over the
        leading axes like a ufunc (e.g. single ``q0``, ``q1`` and ``t`` of
        shape ``(50,)`` give 50 quaternions).  Values outside ``[0, 1]``
        extrapolate along the same great circle.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions.

    See Also
    --------
    nlerp : The same path, cheaper, not at constant speed.
    quaternion_power : ``slerp(q0, q1, t) = q0 (q0⁻¹ q1)^t``.

    Notes
    -----
    The angle ``Ω`` between ``q̂0`` and ``σq̂1`` (``σ = ±1``, the sign of ``q̂0·q̂1``) is
    computed from the chord, ``Ω = 2 atan2(|q̂0 - σq̂1|, |q̂0 + σq̂1|)``, which stays accurate
    when ``q0 ≈ q1``; for ``Ω = 0`` the weights tend to ``1 - t`` and ``t``. The result
    keeps the algebraic sign of ``q̂0`` at ``t = 0`` (it is not made canonical).

    References
    ----------
    Shoemake, K. (1985). Animating rotation with quaternion curves. SIGGRAPH '85, 245-254.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Slerp turns at constant speed: a quarter of the way is a quarter of the angle.

    >>> q0 = rt.identity_quaternion()
    >>> q1 = rt.quaternion_from_euler([2.0, 0.0, 0.0], "ZYX")
    >>> q = rt.slerp(q0, q1, [0.0, 0.25, 1.0])
    >>> np.round(rt.quaternion_angle_distance(q0, q), 12)
    array([0. , 0.5, 2. ])

    It takes the shorter arc, whichever sign ``q1`` has:

    >>> bool(np.allclose(rt.slerp(q0, -q1, 0.25), q[1]))
    True
    """
    shape, (af, bf, tf) = _ends(q0, q1, t)
    out, bad = K.slerp_rows(af, bf, tf, np.empty((math.prod(shape), 4)))
    if bad >= 0:
        _explain_ends(af, bf, tf, bad)
    return out.reshape((*shape, 4))


def nlerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> F64:
    """Normalised linear interpolation ``normalize((1 - t) q̂0 + t σ q̂1)``.

    Convention: scalar-first Hamilton quaternions; ``σ = ±1`` picks the
    shorter arc.  Same path as :func:`slerp` but not at constant speed.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        Non-zero end quaternions (normalised internally).
    t : array_like, shape (...)
        Interpolation parameter(s), broadcast with the leading axes.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions.

    Raises
    ------
    ValueError
        If the blend is the zero quaternion (only for ``t`` outside ``[0, 1]``).

    See Also
    --------
    slerp : The same arc at constant speed.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Nlerp follows slerp's arc and meets it at the ends and the midpoint:

    >>> q0 = rt.identity_quaternion()
    >>> q1 = rt.quaternion_from_euler([2.0, 0.0, 0.0], "ZYX")
    >>> bool(np.allclose(rt.nlerp(q0, q1, 0.5), rt.slerp(q0, q1, 0.5)))
    True
    >>> angle = rt.quaternion_angle_distance(q0, rt.nlerp(q0, q1, 0.25))
    >>> bool(angle < 0.5)        # behind slerp's 0.25 · 2.0 before the midpoint
    True
    """
    shape, (af, bf, tf) = _ends(q0, q1, t)
    out, bad, kind = K.nlerp_rows(af, bf, tf, np.empty((math.prod(shape), 4)))
    if bad >= 0:
        _explain_ends(af, bf, tf, bad)
        if kind == 1:
            raise ValueError(
                "nlerp(q0, q1, t): interpolated quaternion must be non-zero (zero has no "
                "inverse and is no rotation), got a zero interpolated quaternion (norm 0) at "
                f"flattened index {bad}"
            )
    return out.reshape((*shape, 4))


def matrix_lerp(R0: ArrayLike, R1: ArrayLike, t: ArrayLike) -> F64:
    """Element-wise linear interpolation of matrices ``(1 - t) R0 + t R1``.

    Convention: matrices act on column vectors.  This is the naive method:
    the result is in general **not** a rotation (it leaves SO(3): it shrinks
    and shears), and it is deliberately not validated or re-orthonormalised.

    Parameters
    ----------
    R0, R1 : array_like, shape (..., 3, 3)
        End matrices (any finite matrices).
    t : array_like, shape (...)
        Interpolation parameter(s), broadcast with the leading axes.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    See Also
    --------
    slerp : Interpolation that stays on the rotations.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Halfway between the identity and a half turn the blend is not a rotation at all:

    >>> M = rt.matrix_lerp(np.eye(3), rt.elementary_matrix("z", np.pi), 0.5)
    >>> bool(np.allclose(M, np.diag([0.0, 0.0, 1.0])))
    True
    >>> rt.is_rotation_matrix(M)
    array(False)
    """
    A = matrix_arg(R0, "R0")
    B = matrix_arg(R1, "R1")
    ta = _t(t)
    shape, (af, bf, tf) = broadcast_flat([(A, 2, "R0"), (B, 2, "R1"), (ta, 0, "t")])
    tt = tf[:, None, None]
    return (af + tt * (bf - af)).reshape((*shape, 3, 3))


def euler_lerp(a0: ArrayLike, a1: ArrayLike, t: ArrayLike, seq: str | None = None) -> F64:
    """Element-wise linear interpolation of Euler angles ``(1 - t) a0 + t a1``.

    Convention: angles in radians ordered as the sequence letters.  This is
    the naive method: it is sequence dependent, not constant speed, and can
    take the long way round.

    Parameters
    ----------
    a0, a1 : array_like, shape (..., 3)
        End angle triples.
    t : array_like, shape (...)
        Interpolation parameter(s), broadcast with the leading axes.
    seq : str, optional
        If given, return the rotation matrices of the interpolated angles for
        this sequence instead of the angles.

    Returns
    -------
    angles : ndarray, shape (..., 3)
        Or, with ``seq``, matrices of shape ``(..., 3, 3)``.

    See Also
    --------
    slerp : Interpolation along the shortest arc.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> a0, a1 = np.array([0.0, 0.0, 0.0]), np.array([1.0, 0.5, 0.0])
    >>> rt.euler_lerp(a0, a1, [0.0, 0.5, 1.0])
    array([[0.  , 0.  , 0.  ],
           [0.5 , 0.25, 0.  ],
           [1.  , 0.5 , 0.  ]])

    With ``seq`` it returns the matrices of the interpolated angles:

    >>> rt.euler_lerp(a0, a1, [0.0, 0.5, 1.0], "ZYX").shape
    (3, 3, 3)
    """
    A = euler_arg(a0)
    B = euler_arg(a1)
    ta = _t(t)
    shape, (af, bf, tf) = broadcast_flat([(A, 1, "a0"), (B, 1, "a1"), (ta, 0, "t")])
    ang = (af + tf[:, None] * (bf - af)).reshape((*shape, 3))
    if seq is None:
        return ang
    return matrix_from_euler(ang, seq)
