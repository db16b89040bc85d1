"""Quaternion algebra: products, inverses, norms, the canonical sign, rotating vectors.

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
    as_rows,
    broadcast_flat,
    broadcast_leads,
    check_finite,
    explain_quaternion,
    is_vector,
    pair_rows,
    parse_count,
    quaternion_arg,
    raise_zero,
    vector_arg,
)

F64 = NDArray[np.float64]

__all__ = [
    "compose_quaternions",
    "identity_quaternion",
    "quaternion_angle_distance",
    "quaternion_canonical",
    "quaternion_conjugate",
    "quaternion_inverse",
    "quaternion_multiply",
    "quaternion_norm",
    "quaternion_normalize",
    "rotate_vectors",
]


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
    pa = quaternion_arg(p, "p", finite=False)
    qa = quaternion_arg(q, "q", finite=False)
    shape, (pf, qf) = pair_rows([(pa, 1, "p"), (qa, 1, "q")])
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
    qa = quaternion_arg(q)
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
    qa = quaternion_arg(q)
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
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    out, bad = K.normalize_rows(flat, np.empty(flat.shape))
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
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
    qa = quaternion_arg(q, finite=False)
    flat = as_rows(qa, 1)
    out, bad = K.inverse_rows(flat, np.empty(flat.shape))
    if bad >= 0:
        explain_quaternion(flat, "q", bad, given=qa)
    return out.reshape(qa.shape)

def quaternion_canonical(q: ArrayLike) -> F64:
    """The canonical representative of ``{q, -q}``: ``w > 0``, or at ``w == 0`` see below.

    Convention: scalar-first ``(w, x, y, z)``; the rule is
    :data:`rotations.conventions.CANONICAL_SIGN`, the same as the compiled conversions':
    ``w > 0``; when ``w == 0`` (180° rotations) ``w`` is returned as ``+0.0`` (never
    ``-0.0``) and the first non-zero of ``x, y, z`` is made positive, so the result is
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
    qa = quaternion_arg(q)
    s = np.sign(qa)
    lead = s[..., 3]
    for i in (2, 1, 0):
        lead = np.where(s[..., i] != 0, s[..., i], lead)
    lead = np.where(lead < 0, -1.0, 1.0)
    return qa * lead[..., None] + 0.0  # + 0.0 turns a -0.0 into +0.0, as the kernels do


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
    qa = quaternion_arg(q, finite=False)
    va = vector_arg(v, "v", finite=False)
    if qa.size == 4:
        # One rotation over many vectors: the matrix once, then R v per vector.
        lead = broadcast_leads([qa.shape[:-1], va.shape[:-1]], ["q", "v"])
        qf = qa.reshape(4)
        vb = va if va.shape[:-1] == lead else np.broadcast_to(va, (*lead, 3))
        vf = as_rows(vb, 1)
        out, bad = K.rotate_by_one(qf, vf, np.empty(vf.shape))
        if bad != -1:
            check_finite(qa, "q", "quaternion")
            if bad == -2:
                raise_zero("q", "quaternion", 0)
            check_finite(va, "v", "vector")
            K.raise_overflow("v")
        return out.reshape((*lead, 3))
    shape, (qf, vf) = pair_rows([(qa, 1, "q"), (va, 1, "v")])
    out, bad = K.rotate_rows(qf, vf, np.empty((math.prod(shape), 3)))
    if bad >= 0:
        check_finite(qa, "q", "quaternion")
        check_finite(va, "v", "vector")
        explain_quaternion(qf, "q", bad)
        K.raise_overflow("v")
    return out.reshape((*shape, 3))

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
    pa = quaternion_arg(p, "p")
    qa = quaternion_arg(q, "q")
    shape, (pf, qf) = broadcast_flat([(pa, 1, "p"), (qa, 1, "q")])
    a = K.normalize(pf, "p")
    b = K.normalize(qf, "q")
    sigma = np.where(np.einsum("ij,ij->i", a, b) < 0, -1.0, 1.0)
    b *= sigma[:, None]
    d = a - b
    s = a + b
    ang = 4.0 * np.arctan2(np.sqrt(K.norm2_cols(d)), np.sqrt(K.norm2_cols(s)))
    return ang.reshape(shape)
