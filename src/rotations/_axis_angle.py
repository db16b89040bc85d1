"""Axis-angle ``(n, θ)`` and the rotation vector ``θ n``, to and from quaternions and matrices.

Convention: right-handed (a positive angle turns counter-clockwise looking down the axis
towards the origin), radians, active rotations of column vectors, scalar-first Hamilton
quaternions ``(w, x, y, z)``. The rotation vector is the compact form of axis-angle, so both
live here. A quaternion built here is the canonical one of ``±q`` (see
:data:`rotations.conventions.CANONICAL_SIGN`); an angle read back lies in ``[0, π]``.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._matrix import ROTATION_ATOL, matrix_from_quaternion, quaternion_from_matrix
from ._validation import (
    as_rows,
    broadcast_flat,
    check_finite,
    explain_quaternion,
    pair_rows,
    quaternion_arg,
    raise_zero,
    scalar_arg,
    vector_arg,
)

F64 = NDArray[np.float64]

__all__ = [
    "axis_angle_from_matrix",
    "axis_angle_from_quaternion",
    "matrix_from_axis_angle",
    "matrix_from_rotation_vector",
    "quaternion_from_axis_angle",
    "quaternion_from_rotation_vector",
    "rotation_vector_from_matrix",
    "rotation_vector_from_quaternion",
]


def quaternion_from_axis_angle(axis: ArrayLike, angle: ArrayLike) -> F64:
    """Unit quaternion ``±(cos(θ/2), sin(θ/2) n)`` of a rotation by ``angle`` about ``axis``.

    Convention: right-handed (counter-clockwise looking down the axis),
    radians, scalar-first Hamilton quaternion; the axis is normalised. The result is the
    canonical representative of ``±q`` (as :func:`quaternion_canonical`): ``w >= 0``, and
    when ``w == 0`` (half turns) its first non-zero component is positive. So an angle
    beyond ``π`` (or below ``-π``) gives the same quaternion as the equivalent angle in
    ``[-π, π]``; the double cover is not tracked.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Non-zero rotation axes.
    angle : array_like, shape (...)
        Angles in radians; broadcasts with the leading axes of ``axis``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions with ``w >= 0``.

    Raises
    ------
    ValueError
        Zero axis, NaN/inf, wrong trailing shape.

    Examples
    --------
    A quarter turn about z (the axis need not be unit length), and three quarters of a turn
    about x, which is the quarter turn back, canonical sign ``w >= 0``:

    >>> import numpy as np
    >>> from rotations import quaternion_from_axis_angle
    >>> quaternion_from_axis_angle([0, 0, 2], np.pi / 2).round(6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> quaternion_from_axis_angle([1, 0, 0], 3 * np.pi / 2).round(6)
    array([ 0.707107, -0.707107,  0.      ,  0.      ])
    """
    ax = vector_arg(axis, "axis", "rotation axis", finite=False)
    an = scalar_arg(angle, "angle", "angle", finite=False)
    shape, (af, tf) = pair_rows([(ax, 1, "axis"), (an, 0, "angle")])
    out, bad = K.quaternion_from_axis_angle_rows(af, tf, np.empty((math.prod(shape), 4)))
    if bad >= 0:
        check_finite(ax, "axis", "rotation axis")
        check_finite(an, "angle", "angle")
        raise_zero("axis", "rotation axis", bad)
    return out.reshape((*shape, 4))


def axis_angle_from_quaternion(q: ArrayLike) -> tuple[F64, F64]:
    """Axis and angle of the rotation of a quaternion.

    Convention: right-handed, radians, scalar-first Hamilton quaternion; the
    quaternion is normalised and ``q``, ``-q`` give the same result.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axis; ``(1, 0, 0)`` for the identity (angle 0).
    angle : ndarray, shape (...)
        Angle in ``[0, π]``, computed as ``2 atan2(|v|, w)`` (accurate near 0
        and π).

    Raises
    ------
    ValueError
        Zero quaternion, NaN/inf, wrong trailing shape.

    Examples
    --------
    A half turn about -z reads as a half turn about +z (``q`` and ``-q`` agree); the identity
    has the conventional axis x:

    >>> from rotations import axis_angle_from_quaternion
    >>> axis, angle = axis_angle_from_quaternion([0.0, 0.0, 0.0, -1.0])
    >>> axis, round(float(angle), 12)
    (array([0., 0., 1.]), 3.14159265359)
    >>> axis_angle_from_quaternion([1.0, 0.0, 0.0, 0.0])
    (array([1., 0., 0.]), array(0.))
    """
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    n = flat.shape[0]
    axis, angle, bad = K.axis_angle_from_quaternion_rows(flat, np.empty((n, 3)), np.empty(n))
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
    lead = qa.shape[:-1]
    return axis.reshape((*lead, 3)), angle.reshape(lead)


def matrix_from_axis_angle(axis: ArrayLike, angle: ArrayLike) -> F64:
    """Rotation matrix by Rodrigues' formula ``I + sin θ [n]x + (1 - cos θ) [n]x^2``.

    Convention: right-handed (counter-clockwise looking down the axis),
    active, column vectors, radians; the axis is normalised.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Non-zero axes.
    angle : array_like, shape (...)
        Angles in radians (broadcast with the leading axes of ``axis``).

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        Zero axis, NaN/inf, wrong trailing shape.

    Examples
    --------
    A quarter turn about z takes x to y:

    >>> import numpy as np
    >>> from rotations import matrix_from_axis_angle
    >>> R = matrix_from_axis_angle([0, 0, 1], np.pi / 2)
    >>> (R @ [1.0, 0.0, 0.0]).round(12) + 0.0
    array([0., 1., 0.])
    """
    ax = vector_arg(axis, "axis", "rotation axis")
    an = scalar_arg(angle, "angle", "angle")
    shape, (af, tf) = broadcast_flat([(ax, 1, "axis"), (an, 0, "angle")])
    u = K.normalize(af, "axis", "rotation axis")
    x, y, z = u[:, 0], u[:, 1], u[:, 2]
    c = np.cos(tf)
    s = np.sin(tf)
    C = 2.0 * np.sin(0.5 * tf) ** 2  # 1 - cos, accurate for small angles
    out = np.empty((af.shape[0], 3, 3))
    out[:, 0, 0] = c + x * x * C
    out[:, 1, 1] = c + y * y * C
    out[:, 2, 2] = c + z * z * C
    xyC = x * y * C
    xzC = x * z * C
    yzC = y * z * C
    out[:, 0, 1] = xyC - z * s
    out[:, 1, 0] = xyC + z * s
    out[:, 0, 2] = xzC + y * s
    out[:, 2, 0] = xzC - y * s
    out[:, 1, 2] = yzC - x * s
    out[:, 2, 1] = yzC + x * s
    return out.reshape((*shape, 3, 3))


def axis_angle_from_matrix(
    R: ArrayLike, *, validate: bool = True, atol: float = ROTATION_ATOL
) -> tuple[F64, F64]:
    """Axis and angle of a rotation matrix.

    Convention: right-handed, active, column vectors, radians.  Goes through
    the Shepperd quaternion, so it is robust near 0 and π.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (checked as in :func:`quaternion_from_matrix`).
    validate, atol
        As in :func:`quaternion_from_matrix`.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit axis; ``(1, 0, 0)`` for the identity.
    angle : ndarray, shape (...)
        In ``[0, π]``.

    Examples
    --------
    A half turn about x, where the angle formula from the trace alone is ill-conditioned:

    >>> import numpy as np
    >>> from rotations import axis_angle_from_matrix
    >>> axis, angle = axis_angle_from_matrix(np.diag([1.0, -1.0, -1.0]))
    >>> axis, bool(angle == np.pi)
    (array([1., 0., 0.]), True)
    """
    return axis_angle_from_quaternion(quaternion_from_matrix(R, validate=validate, atol=atol))


def quaternion_from_rotation_vector(rotvec: ArrayLike) -> F64:
    """Unit quaternion of a rotation vector ``r = θ n`` (axis times angle).

    Convention: right-handed, radians, scalar-first Hamilton quaternion;
    the zero vector is the identity. The result is the canonical representative of ``±q``
    (as :func:`quaternion_canonical`): ``w >= 0``, and when ``w == 0`` (``|r|`` an odd
    multiple of ``π``) its first non-zero component is positive.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    q : ndarray, shape (..., 4)
        ``±(cos(θ/2), sin(θ/2)/θ r)``; a Taylor series is used for small ``θ``.

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape.

    Examples
    --------
    A half turn about y (``w == 0``, so the first non-zero component is made positive), and
    the zero vector, the identity:

    >>> import numpy as np
    >>> from rotations import quaternion_from_rotation_vector
    >>> quaternion_from_rotation_vector([0, np.pi, 0]).round(6)
    array([0., 0., 1., 0.])
    >>> quaternion_from_rotation_vector(np.zeros(3))
    array([1., 0., 0., 0.])
    """
    r = vector_arg(rotvec, "rotvec", "rotation vector", finite=False)
    flat = as_rows(r, 1)
    out, bad = K.quaternion_from_rotation_vector_rows(flat, np.empty((flat.shape[0], 4)))
    if bad >= 0:
        check_finite(r, "rotvec", "rotation vector")
    return out.reshape((*r.shape[:-1], 4))


def rotation_vector_from_quaternion(q: ArrayLike) -> F64:
    """Rotation vector ``θ n`` with ``θ`` in ``[0, π]``.

    Convention: right-handed, radians, scalar-first Hamilton quaternion;
    ``q`` and ``-q`` give the same vector.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions (normalised internally).

    Returns
    -------
    rotvec : ndarray, shape (..., 3)

    Examples
    --------
    Both signs of a quarter turn about z give the same vector:

    >>> import numpy as np
    >>> from rotations import rotation_vector_from_quaternion
    >>> s = np.sqrt(0.5)
    >>> rotation_vector_from_quaternion([-s, 0, 0, -s]).round(6)
    array([0.      , 0.      , 1.570796])
    """
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    out, bad = K.rotation_vector_from_quaternion_rows(flat, np.empty((flat.shape[0], 3)))
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape((*qa.shape[:-1], 3))


def matrix_from_rotation_vector(rotvec: ArrayLike) -> F64:
    """Rotation matrix of a rotation vector ``θ n``.

    Convention: right-handed, active, column vectors, radians.

    Parameters
    ----------
    rotvec : array_like, shape (..., 3)

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import matrix_from_rotation_vector
    >>> (matrix_from_rotation_vector([0, 0, np.pi / 2]) @ [1.0, 0.0, 0.0]).round(12) + 0.0
    array([0., 1., 0.])
    """
    return matrix_from_quaternion(quaternion_from_rotation_vector(rotvec))


def rotation_vector_from_matrix(
    R: ArrayLike, *, validate: bool = True, atol: float = ROTATION_ATOL
) -> F64:
    """Rotation vector ``θ n`` (``θ`` in ``[0, π]``) of a rotation matrix.

    Convention: right-handed, active, column vectors, radians.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    validate, atol
        As in :func:`quaternion_from_matrix`.

    Returns
    -------
    rotvec : ndarray, shape (..., 3)

    Examples
    --------
    >>> from rotations import elementary_matrix, rotation_vector_from_matrix
    >>> rotation_vector_from_matrix(elementary_matrix("x", 0.25)).round(12)
    array([0.25, 0.  , 0.  ])
    """
    return rotation_vector_from_quaternion(quaternion_from_matrix(R, validate=validate, atol=atol))
