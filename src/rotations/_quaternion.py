"""Quaternion algebra and quaternion <-> axis-angle / rotation vector.

Convention: Hamilton quaternions (ij = k) stored scalar-first ``(w, x, y, z)``;
a non-zero ``q`` acts on column vectors as the active rotation
``p -> q p q^-1``; ``q`` and ``-q`` are the same rotation.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._validation import (
    as_float_array,
    broadcast_flat,
    broadcast_leads,
    check_finite,
    is_vector,
    parse_count,
    raise_zero,
)

F64 = NDArray[np.float64]

__all__ = [
    "axis_angle_from_quaternion",
    "compose_quaternions",
    "identity_quaternion",
    "quaternion_angle_distance",
    "quaternion_canonical",
    "quaternion_conjugate",
    "quaternion_from_axis_angle",
    "quaternion_from_rotation_vector",
    "quaternion_inverse",
    "quaternion_multiply",
    "quaternion_norm",
    "quaternion_normalize",
    "rotate_vectors",
    "rotation_vector_from_quaternion",
]


def _quat(q: ArrayLike, name: str = "q", finite: bool = True) -> F64:
    return as_float_array(q, name, (4,), "quaternion", finite)


def _vec(v: ArrayLike, name: str, what: str = "vector", finite: bool = True) -> F64:
    return as_float_array(v, name, (3,), what, finite)


def _scalar(t: ArrayLike, name: str, what: str, finite: bool = True) -> F64:
    return as_float_array(t, name, (), what, finite)


def _rows(a: F64, core: int) -> F64:
    """``a`` as C-contiguous rows ``(-1, *core)`` for a kernel (a view when it already is)."""
    return np.ascontiguousarray(a.reshape((-1, *a.shape[a.ndim - core :])))


def _pair(arrays: list[tuple[F64, int, str]]) -> tuple[tuple[int, ...], list[F64]]:
    """Broadcast leading axes for a pairing kernel: each operand as rows, one row or ``n``.

    An operand whose leading shape is all ones (a single rotation, say) is passed as one row
    that the kernel reuses for every ``i`` instead of being copied ``n`` times; any other
    broadcast is materialised.
    """
    leads = [a.shape[: a.ndim - nt] for a, nt, _ in arrays]
    if all(ld == leads[0] for ld in leads):
        return leads[0], [_rows(a, nt) for a, nt, _ in arrays]
    shape = broadcast_leads(leads, [nm for _, _, nm in arrays])
    out = []
    for (a, nt, _), ld in zip(arrays, leads, strict=True):
        if all(k == 1 for k in ld):
            out.append(_rows(a, nt))
        else:
            out.append(_rows(np.broadcast_to(a, shape + a.shape[a.ndim - nt :]), nt))
    return shape, out


def _explain_quaternion(
    flat: F64, name: str, row: int, what: str = "quaternion", given: F64 | None = None
) -> None:
    """Raise for row ``row`` of ``flat`` that a kernel could not use: non-finite or zero.

    ``given`` is the array as the caller passed it, so that a non-finite entry is reported
    at its index there.
    """
    check_finite(flat if given is None else given, name, what)
    if not flat[row if flat.shape[0] > 1 else 0].any():
        raise_zero(name, what, row)


def identity_quaternion(shape: int | tuple[int, ...] = ()) -> F64:
    """Identity rotation(s) ``(1, 0, 0, 0)``.

    Convention: scalar-first Hamilton quaternion ``(w, x, y, z)``.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading (batch) shape; default ``()`` gives a single quaternion.

    Returns
    -------
    q : ndarray, shape ``(*shape, 4)``

    Raises
    ------
    ValueError
        If ``shape`` is not a non-negative int or a tuple of them (a float, bool or string
        count is refused, not rounded or read).

    See Also
    --------
    identity_matrix : The identity as a matrix.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.identity_quaternion()
    array([1., 0., 0., 0.])
    >>> rt.identity_quaternion((2, 3)).shape
    (2, 3, 4)
    """
    lead = parse_count(shape, "shape")
    out = np.zeros((*lead, 4))
    out[..., 0] = 1.0
    return out


def quaternion_multiply(p: ArrayLike, q: ArrayLike) -> F64:
    """Hamilton product ``p q`` (apply ``q`` first, then ``p``).

    Convention: scalar-first Hamilton quaternions, ``ij = k``;
    ``matrix_from_quaternion(p q) == matrix_from_quaternion(p) @ matrix_from_quaternion(q)``.
    The product keeps its algebraic sign (it is not made canonical).

    Parameters
    ----------
    p : array_like, shape (..., 4)
        Left factor(s).
    q : array_like, shape (..., 4)
        Right factor(s); leading axes broadcast with those of ``p``.

    Returns
    -------
    pq : ndarray, shape (..., 4)
        The product (not normalised).

    Raises
    ------
    ValueError
        Wrong trailing shape, NaN/inf (or a product overflowing to inf), or
        non-broadcastable leading shapes.

    See Also
    --------
    compose_quaternions : The product of any number.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Hamilton's rules ``ij = k`` and ``ji = -k`` (scalar first):

    >>> i, j = np.array([0.0, 1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0, 0.0])
    >>> rt.quaternion_multiply(i, j)
    array([0., 0., 0., 1.])
    >>> rt.quaternion_multiply(j, i)
    array([ 0.,  0.,  0., -1.])
    """
    if is_vector(p, 4) and is_vector(q, 4):
        out = np.empty(4)
        if K.multiply_one(p, q, out) < 0:
            return out
    pa = _quat(p, "p", finite=False)
    qa = _quat(q, "q", finite=False)
    shape, (pf, qf) = _pair([(pa, 1, "p"), (qa, 1, "q")])
    out, bad = K.multiply_rows(pf, qf, np.empty((math.prod(shape), 4)))
    if bad >= 0:
        check_finite(pa, "p", "quaternion")
        check_finite(qa, "q", "quaternion")
        K.raise_overflow("quaternion_multiply(p, q)")
    return out.reshape((*shape, 4))

def compose_quaternions(*qs: ArrayLike) -> F64:
    """Compose rotations: ``compose_quaternions(a, b, c) = a b c`` (``c`` acts first).

    Convention: scalar-first Hamilton quaternions; like matrices, the
    rightmost factor is applied to the vector first.

    Parameters
    ----------
    *qs : array_like, shape (..., 4)
        One or more quaternions (leading axes broadcast).

    Returns
    -------
    q : ndarray, shape (..., 4)
        The normalised product.

    See Also
    --------
    quaternion_multiply : The product of two.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A turn about x, then about y, then about z (the last factor acts first):

    >>> qx, qy, qz = (rt.quaternion_from_euler([a, 0.0, 0.0], "ZYX") for a in (0.1, 0.2, 0.3))
    >>> q = rt.compose_quaternions(qz, qy, qx)
    >>> bool(np.allclose(q, rt.quaternion_multiply(qz, rt.quaternion_multiply(qy, qx))))
    True
    """
    if not qs:
        raise ValueError("compose_quaternions needs at least one quaternion, got none")
    out = quaternion_normalize(qs[0])
    for q in qs[1:]:
        out = quaternion_multiply(out, quaternion_normalize(q))
    return quaternion_normalize(out)


def quaternion_conjugate(q: ArrayLike) -> F64:
    """Conjugate ``(w, -x, -y, -z)``.

    Convention: scalar-first ``(w, x, y, z)``; for a unit quaternion this is
    the inverse rotation. The sign of ``w`` is kept.

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    q_conj : ndarray, shape (..., 4)

    See Also
    --------
    quaternion_inverse : ``conj(q) / |q|²``, the same for unit quaternions.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.quaternion_conjugate([1.0, 2.0, 3.0, 4.0])
    array([ 1., -2., -3., -4.])
    """
    qa = _quat(q)
    return qa * np.array([1.0, -1.0, -1.0, -1.0])

def quaternion_norm(q: ArrayLike) -> F64:
    """Euclidean norm ``sqrt(w^2 + x^2 + y^2 + z^2)``.

    Convention: scalar-first ``(w, x, y, z)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    norm : ndarray, shape (...)
        Computed without overflow or underflow for finite input.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.quaternion_norm([[1.0, 2.0, 2.0, 4.0], [0.0, 0.0, 3.0, 4.0]])
    array([5., 5.])
    """
    qa = _quat(q)
    scale = np.abs(qa).max(axis=-1, initial=0.0)
    safe = np.where(scale > 0, scale, 1.0)
    unit = qa / safe[..., None]
    return np.asarray(np.sqrt(np.einsum("...i,...i->...", unit, unit)) * scale)


def quaternion_normalize(q: ArrayLike) -> F64:
    """Unit quaternion ``q / |q|``.

    Convention: scalar-first ``(w, x, y, z)``; the sign is kept (use
    :func:`quaternion_canonical` for ``w >= 0``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.

    Returns
    -------
    q_unit : ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        For a zero quaternion, NaN/inf, or a wrong trailing shape.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.quaternion_normalize([1.0, 2.0, 2.0, 4.0])
    array([0.2, 0.4, 0.4, 0.8])
    """
    qa = _quat(q, finite=False)
    flat = _rows(qa, 1)
    out, bad = K.normalize_rows(flat, np.empty(flat.shape))
    if bad >= 0:
        _explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape(qa.shape)

def quaternion_inverse(q: ArrayLike) -> F64:
    """Multiplicative inverse ``conj(q) / |q|^2``.

    Convention: scalar-first ``(w, x, y, z)``; ``q q^-1 = (1, 0, 0, 0)``; the sign of ``w``
    is kept.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.

    Returns
    -------
    q_inv : ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        For a zero quaternion, NaN/inf, or a wrong trailing shape.

    See Also
    --------
    quaternion_conjugate : The inverse of a unit quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = np.array([1.0, 2.0, 3.0, 4.0])
    >>> bool(np.allclose(rt.quaternion_multiply(q, rt.quaternion_inverse(q)), [1.0, 0.0, 0.0, 0.0]))
    True
    """
    qa = _quat(q, finite=False)
    flat = _rows(qa, 1)
    out, bad = K.inverse_rows(flat, np.empty(flat.shape))
    if bad >= 0:
        _explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape(qa.shape)

def quaternion_canonical(q: ArrayLike) -> F64:
    """Representative of ``{q, -q}`` with ``w >= 0``.

    Convention: scalar-first ``(w, x, y, z)``.  When ``w == 0`` (180°
    rotations) the first non-zero component is made positive, so the result is
    unique.  The norm is kept (combine with :func:`quaternion_normalize`).

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    q_canon : ndarray, shape (..., 4)

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.quaternion_canonical([-0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    """
    qa = _quat(q)
    s = np.sign(qa)
    lead = s[..., 3]
    for i in (2, 1, 0):
        lead = np.where(s[..., i] != 0, s[..., i], lead)
    lead = np.where(lead < 0, -1.0, 1.0)
    return qa * lead[..., None]


def rotate_vectors(q: ArrayLike, v: ArrayLike) -> F64:
    """Rotate vectors: ``v' = q v q^-1`` (equal to ``matrix_from_quaternion(q) @ v``).

    Convention: active rotation of column vectors, scalar-first Hamilton
    quaternions; any non-zero ``q`` is normalised.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Rotation(s).
    v : array_like, shape (..., 3)
        Vector(s).  Leading axes broadcast with those of ``q`` like a ufunc:
        one rotation over many vectors, or one rotation per vector (never an
        outer product).

    Returns
    -------
    v_rot : ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        Wrong trailing shapes, NaN/inf (or a result overflowing to inf), zero
        quaternion, or non-broadcastable leading shapes.

    See Also
    --------
    matrix_from_quaternion : The matrix of the same rotation.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A quarter turn about z takes x to y; one quaternion rotates many vectors:

    >>> q = rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")
    >>> np.round(rt.rotate_vectors(q, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]), 12)
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    if is_vector(q, 4) and is_vector(v, 3):
        out = np.empty(3)
        if K.rotate_one(q, v, out) < 0:
            return out
    qa = _quat(q, finite=False)
    va = _vec(v, "v", finite=False)
    if qa.size == 4:
        # One rotation over many vectors: the matrix once, then R v per vector.
        lead = broadcast_leads([qa.shape[:-1], va.shape[:-1]], ["q", "v"])
        qf = qa.reshape(4)
        vb = va if va.shape[:-1] == lead else np.broadcast_to(va, (*lead, 3))
        vf = _rows(vb, 1)
        out, bad = K.rotate_by_one(qf, vf, np.empty(vf.shape))
        if bad != -1:
            check_finite(qa, "q", "quaternion")
            if bad == -2:
                raise_zero("q", "quaternion", 0)
            check_finite(va, "v", "vector")
            K.raise_overflow("v")
        return out.reshape((*lead, 3))
    shape, (qf, vf) = _pair([(qa, 1, "q"), (va, 1, "v")])
    out, bad = K.rotate_rows(qf, vf, np.empty((math.prod(shape), 3)))
    if bad >= 0:
        check_finite(qa, "q", "quaternion")
        check_finite(va, "v", "vector")
        _explain_quaternion(qf, "q", bad)
        K.raise_overflow("v")
    return out.reshape((*shape, 3))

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
    """
    ax = _vec(axis, "axis", "rotation axis", finite=False)
    an = _scalar(angle, "angle", "angle", finite=False)
    shape, (af, tf) = _pair([(ax, 1, "axis"), (an, 0, "angle")])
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
    """
    qa = _quat(q, finite=False)
    flat = _rows(qa, 1)
    n = flat.shape[0]
    axis, angle, bad = K.axis_angle_from_quaternion_rows(flat, np.empty((n, 3)), np.empty(n))
    if bad >= 0:
        _explain_quaternion(flat, "q", bad, given=qa)
    lead = qa.shape[:-1]
    return axis.reshape((*lead, 3)), angle.reshape(lead)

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
    """
    r = _vec(rotvec, "rotvec", "rotation vector", finite=False)
    flat = _rows(r, 1)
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
    """
    qa = _quat(q, finite=False)
    flat = _rows(qa, 1)
    out, bad = K.rotation_vector_from_quaternion_rows(flat, np.empty((flat.shape[0], 3)))
    if bad >= 0:
        _explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape((*qa.shape[:-1], 3))

def quaternion_angle_distance(p: ArrayLike, q: ArrayLike) -> F64:
    """Angle of the rotation taking ``p`` to ``q`` (geodesic distance on SO(3)).

    Convention: scalar-first Hamilton quaternions, normalised internally; the
    double cover is accounted for, so ``distance(q, -q) == 0``.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Non-zero quaternions; leading axes broadcast.

    Returns
    -------
    angle : ndarray, shape (...)
        In ``[0, π]``, computed as ``4 atan2(|p̂ - σq̂|, |p̂ + σq̂|)`` with
        ``σ = sign(p̂·q̂)``, accurate also for tiny angles.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The distance ignores the sign of either quaternion:

    >>> p = rt.identity_quaternion()
    >>> q = rt.quaternion_from_euler([0.0, 0.0, 0.5], "ZYX")
    >>> np.round(rt.quaternion_angle_distance(p, [q, -q]), 12)
    array([0.5, 0.5])
    """
    pa = _quat(p, "p")
    qa = _quat(q, "q")
    shape, (pf, qf) = broadcast_flat([(pa, 1, "p"), (qa, 1, "q")])
    a = K.normalize(pf, "p")
    b = K.normalize(qf, "q")
    sigma = np.where(np.einsum("ij,ij->i", a, b) < 0, -1.0, 1.0)
    b *= sigma[:, None]
    d = a - b
    s = a + b
    ang = 4.0 * np.arctan2(np.sqrt(K.norm2_cols(d)), np.sqrt(K.norm2_cols(s)))
    return ang.reshape(shape)
