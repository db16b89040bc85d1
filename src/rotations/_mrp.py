"""Modified Rodrigues parameters (MRPs) <-> quaternions, and the MRP shadow set.

Convention: Hamilton quaternions (ij = k) stored scalar-first ``(w, x, y, z)``, active rotations
of column vectors, radians.  The MRP vector of ``q = (w, v)`` is ``p = v / (1 + w)``, which is
``tan(θ/4) n`` for ``q = (cos(θ/2), sin(θ/2) n)``.  ``q`` and ``-q`` give two vectors for one
rotation: ``p`` and its *shadow* ``-p / |p|^2``.  As ``scipy.spatial.transform.Rotation.as_mrp``
does, :func:`mrp_from_quaternion` returns the one with ``|p| <= 1`` (from ``w >= 0``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._quaternion import quaternion_canonical, quaternion_normalize
from ._validation import as_float_array

F64 = NDArray[np.float64]

__all__ = ["mrp_from_quaternion", "mrp_shadow", "quaternion_from_mrp"]


def mrp_from_quaternion(q: ArrayLike) -> F64:
    """Modified Rodrigues parameters ``p = v / (1 + w)`` of the canonical quaternion (``w >= 0``).

    Convention: scalar-first Hamilton quaternion, active rotation, radians; ``q`` is normalised
    and replaced by the representative with ``w >= 0`` (at ``w = 0``, the first non-zero
    component positive, as :func:`rotations.quaternion_canonical`), so ``q`` and ``-q`` give the
    same ``p`` and ``|p| = tan(θ/4) <= 1`` with ``θ`` in ``[0, π]``.  This matches
    ``scipy.spatial.transform.Rotation.as_mrp`` except at exact half turns, where both ``p``
    and ``-p`` have ``|p| = 1`` and scipy keeps the sign of its stored quaternion.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.

    Returns
    -------
    p : ndarray, shape (..., 3)
        ``|p| <= 1``.  Never singular: the singular point ``w = -1`` is not a canonical
        quaternion.

    Raises
    ------
    ValueError
        Zero quaternion, NaN/inf, wrong trailing shape.

    See Also
    --------
    quaternion_from_mrp : The inverse map.
    mrp_shadow : The other MRP of a rotation.

    References
    ----------
    Shuster, M. D. (1993). A survey of attitude representations. The Journal of the Astronautical
    Sciences 41(4), 439-517.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A half turn about x has MRP ``tan(π/4) x``, on the unit sphere:

    >>> rt.mrp_from_quaternion([0.0, 1.0, 0.0, 0.0])
    array([1., 0., 0.])
    >>> q = rt.quaternion_from_euler([0.0, 0.0, 1.2], "ZYX")   # a turn by 1.2 about x
    >>> round(float(rt.mrp_from_quaternion(q)[0]), 12) == round(float(np.tan(1.2 / 4)), 12)
    True
    """
    qa = as_float_array(q, "q", (4,), "quaternion")
    u = quaternion_canonical(quaternion_normalize(qa.reshape(-1, 4)))
    return (u[:, 1:] / (1.0 + u[:, 0])[:, None]).reshape((*qa.shape[:-1], 3))


def quaternion_from_mrp(p: ArrayLike) -> F64:
    """Unit quaternion ``(1 - |p|^2, 2 p) / (1 + |p|^2)`` of an MRP vector, made canonical.

    Convention: scalar-first Hamilton quaternion, active rotation by ``θ = 4 atan|p|`` about
    ``p / |p|``.  Any finite ``p`` is accepted, including the shadow set ``|p| > 1`` (whose
    formula gives ``w < 0``); the result is the representative with ``w >= 0`` (at ``|p| = 1``,
    the first non-zero component positive), so ``p`` and ``mrp_shadow(p)`` give the
    same quaternion.  Vectors with ``|p| > 1`` are switched to their shadow before the formula is
    evaluated, so large ``|p|`` neither overflows nor loses accuracy.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Finite MRP vectors.

    Returns
    -------
    q : ndarray, shape (..., 4)
        With ``w >= 0``.

    Raises
    ------
    ValueError
        NaN/inf or wrong trailing shape.

    See Also
    --------
    mrp_from_quaternion : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.quaternion_from_mrp([1.0, 0.0, 0.0])   # a half turn about x
    array([0., 1., 0., 0.])
    >>> bool(np.allclose(rt.quaternion_from_mrp([0.0, 0.0, np.tan(np.pi / 8)]),
    ...                  rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")))
    True
    """
    pa = as_float_array(p, "p", (3,), "MRP vector")
    flat = pa.reshape(-1, 3)
    n = K.robust_norm(flat)
    big = n > 1.0
    s = flat.copy()
    if big.any():  # the shadow -p/|p|^2, evaluated as -(p/|p|)/|p| so it cannot overflow
        s[big] = -(flat[big] / n[big, None]) / n[big, None]
    n2 = K.norm2_cols(s)  # <= 1
    out = np.empty((flat.shape[0], 4))
    out[:, 0] = (1.0 - n2) / (1.0 + n2)
    np.multiply(s, (2.0 / (1.0 + n2))[:, None], out=out[:, 1:])
    return quaternion_canonical(quaternion_normalize(out)).reshape((*pa.shape[:-1], 4))


def mrp_shadow(p: ArrayLike) -> F64:
    """The shadow MRP vector ``-p / |p|^2``: the same rotation, from ``-q`` instead of ``q``.

    Convention: as ``mrp_from_quaternion``.  The switch maps the ball ``|p| < 1`` onto the
    outside ``|p| > 1`` and back, and fixes the unit sphere up to sign (``-p``, the same half
    turn).  Switching to the shadow whenever ``|p| > 1`` keeps a trajectory of MRPs bounded by 1,
    away from the singular point at infinity (the full turn ``q = -1``).

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Non-zero MRP vectors.

    Returns
    -------
    p_shadow : ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape, or ``p = 0`` (the identity, whose shadow is at
        infinity), or a ``p`` so small that its shadow overflows.

    See Also
    --------
    mrp_from_quaternion : The MRP of the canonical quaternion.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The shadow is the MRP of ``-q``: the same rotation.

    >>> p = rt.mrp_from_quaternion(rt.quaternion_from_euler([0.0, 0.0, 1.2], "ZYX"))
    >>> s = rt.mrp_shadow(p)
    >>> bool(np.allclose(s, -p / (p @ p)))
    True
    >>> q_s, q_p = rt.quaternion_from_mrp(s), rt.quaternion_from_mrp(p)
    >>> bool(rt.quaternion_angle_distance(q_s, q_p) < 1e-12)
    True
    """
    pa = as_float_array(p, "p", (3,), "MRP vector")
    flat = pa.reshape(-1, 3)
    n = K.robust_norm(flat)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        out = -(flat / n[:, None]) / n[:, None]
    bad = ~np.isfinite(out).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"p: the shadow -p/|p|^2 is infinite for p = 0 (the identity, whose shadow is the "
            f"full turn q = -1 at infinity); expected a non-zero MRP vector whose shadow is "
            f"finite, got p = {flat[i].tolist()} (|p| = {float(n[i])!r}) at flattened index {i}"
        )
    return out.reshape(pa.shape)
