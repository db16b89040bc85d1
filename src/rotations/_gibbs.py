"""Gibbs vectors (classical Rodrigues parameters) <-> quaternions.

Convention: Hamilton quaternions (ij = k) stored scalar-first ``(w, x, y, z)``, active rotations
of column vectors, radians.  The Gibbs vector of ``q = (w, v)`` is ``g = v / w = tan(θ/2) n`` for
a rotation by ``θ`` about the unit axis ``n``; ``q`` and ``-q`` give the same ``g``.  It is
infinite at every half turn (``w = 0``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._validation import as_float_array

F64 = NDArray[np.float64]

__all__ = ["GIBBS_W_TOL", "gibbs_from_quaternion", "quaternion_from_gibbs"]

#: :func:`gibbs_from_quaternion` refuses unit quaternions with ``|w|`` at or below this (four
#: units in the last place of 1): within rounding of a half turn, where ``g`` is infinite.
GIBBS_W_TOL = 4 * np.finfo(np.float64).eps


def gibbs_from_quaternion(q: ArrayLike) -> F64:
    """Gibbs vector ``g = v / w = tan(θ/2) n`` of a quaternion ``(w, v)``.

    Convention: scalar-first Hamilton quaternion, active rotation, radians; ``q`` is normalised
    and ``q``, ``-q`` give the same ``g``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions.

    Returns
    -------
    g : ndarray, shape (..., 3)
        ``|g| = tan(θ/2)`` with ``θ`` in ``[0, π)``.

    Raises
    ------
    ValueError
        Zero quaternion, NaN/inf, wrong trailing shape, or a half turn: ``|w|`` of the unit
        quaternion at most ``rotations.GIBBS_W_TOL``, where ``g`` is infinite (the message gives the
        ``w`` that came and where).

    See Also
    --------
    quaternion_from_gibbs : The inverse map.
    mrp_from_quaternion : Modified Rodrigues parameters, tan(θ/4) n.

    References
    ----------
    Shuster, M. D. (1993). A survey of attitude representations. The Journal of the Astronautical
    Sciences 41(4), 439-517.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A quarter turn about z has the Gibbs vector ``tan(π/4) z``:

    >>> q = rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")
    >>> np.round(rt.gibbs_from_quaternion(q), 12)
    array([0., 0., 1.])
    """
    qa = as_float_array(q, "q", (4,), "quaternion")
    u = K.normalize(qa.reshape(-1, 4), "q")
    w = u[:, 0]
    bad = np.abs(w) <= GIBBS_W_TOL
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"q: the Gibbs vector g = v/w is infinite at a half turn (w = 0); expected a "
            f"rotation by less than pi, i.e. |w| > {GIBBS_W_TOL:.3g} for the unit quaternion, "
            f"got w = {float(w[i])!r} (quaternion {u[i].tolist()}) at flattened index {i} "
            f"({int(bad.sum())} half turns of {w.size})"
        )
    return (u[:, 1:] / w[:, None]).reshape((*qa.shape[:-1], 3))


def quaternion_from_gibbs(g: ArrayLike) -> F64:
    """Unit quaternion ``(1, g) / sqrt(1 + |g|^2)`` of a Gibbs vector.

    Convention: scalar-first Hamilton quaternion, active rotation by ``θ = 2 atan|g|`` about
    ``g / |g|``; the result has ``w > 0`` (the canonical representative).

    Parameters
    ----------
    g : array_like, shape (..., 3)
        Finite Gibbs vectors (any size: no overflow for large ``|g|``).

    Returns
    -------
    q : ndarray, shape (..., 4)
        With ``w > 0``; ``g = 0`` is the identity.

    Raises
    ------
    ValueError
        NaN/inf (a half turn has no finite Gibbs vector) or wrong trailing shape.

    See Also
    --------
    gibbs_from_quaternion : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> np.round(rt.quaternion_from_gibbs([0.0, 0.0, 1.0]), 6)   # a quarter turn about z
    array([0.707107, 0.      , 0.      , 0.707107])
    """
    ga = as_float_array(g, "g", (3,), "Gibbs vector")
    flat = ga.reshape(-1, 3)
    h = np.hypot(1.0, K.robust_norm(flat))
    out = np.empty((flat.shape[0], 4))
    out[:, 0] = 1.0 / h
    np.divide(flat, h[:, None], out=out[:, 1:])
    return out.reshape((*ga.shape[:-1], 4))
