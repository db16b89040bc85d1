"""The quaternion logarithm, exponential and real power of unit quaternions.

Convention: scalar-first Hamilton quaternions ``(w, x, y, z)``. A unit quaternion is written
``q = cos φ + n sin φ`` with ``φ`` in ``[0, π]`` and a unit axis ``n``; it rotates by the angle
``θ = 2φ`` about ``n``. Its logarithm is the pure quaternion ``φ n = θ n / 2`` (returned as its
vector part, shape (..., 3)); the exponential maps ``φ n`` back to ``cos φ + n sin φ``. The
logarithm takes the principal branch ``φ ≤ π``: ``q`` and ``-q``, the same rotation, have
logarithms of lengths ``φ`` and ``π - φ``, and at ``q = -1`` (``φ = π``) the axis is arbitrary.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._quaternion import quaternion_normalize
from ._validation import as_float_array

F64 = NDArray[np.float64]

__all__ = ["quaternion_exp", "quaternion_log", "quaternion_power"]


def _unit(q: ArrayLike, name: str) -> F64:
    """Finite, non-zero quaternions of shape (..., 4), normalised (the package's own checks)."""
    return quaternion_normalize(as_float_array(q, name, (4,), "quaternion"))


def quaternion_log(q: ArrayLike) -> F64:
    """Logarithm of unit quaternions, as the pure part ``φ n`` (half the rotation vector).

    For ``q = cos φ + n sin φ`` with ``φ`` in ``[0, π]`` and unit ``n``, ``log q = φ n``.
    No sign is chosen: ``q`` and ``-q`` have different logarithms (``φ`` and ``π - φ``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions, scalar-first (normalised internally).

    Returns
    -------
    v : ndarray, shape (..., 3)
        ``φ n``; ``|v| = φ`` in ``[0, π]``. For ``q = -1`` the axis is arbitrary and
        ``(π, 0, 0)`` is returned.

    Raises
    ------
    ValueError
        If ``q`` is not of shape (..., 4), holds NaN or infinity, or is zero.

    See Also
    --------
    quaternion_exp : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The log of a quarter turn about z is ``(π/4) z``, half the rotation vector:

    >>> q = rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")
    >>> bool(np.allclose(rt.quaternion_log(q), [0.0, 0.0, np.pi / 4]))
    True
    """
    u = _unit(q, "q")
    w = u[..., 0]
    vec = u[..., 1:]
    s = np.linalg.norm(vec, axis=-1)
    phi = np.arctan2(s, w)
    # phi / s is well conditioned for any s > 0; at s = 0 it tends to 1 / w (w = +1).
    scale = np.divide(phi, s, out=np.ones_like(s), where=s > 0)
    out = vec * scale[..., None]
    minus_one = (s == 0) & (w < 0)
    out[minus_one] = (np.pi, 0.0, 0.0)
    return out


def quaternion_exp(v: ArrayLike) -> F64:
    """Exponential of pure quaternions: ``exp(φ n) = cos φ + n sin φ``.

    Parameters
    ----------
    v : array_like, shape (..., 3)
        Pure quaternions given by their vector parts ``φ n``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions, scalar-first; ``sin φ / φ`` is evaluated as ``np.sinc``, exact at
        ``φ = 0``.

    Raises
    ------
    ValueError
        If ``v`` is not of shape (..., 3) or holds NaN or infinity.

    See Also
    --------
    quaternion_log : The inverse map (for angles up to π).

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    ``exp(φ n)`` is the turn by ``2φ`` about ``n``:

    >>> np.round(rt.quaternion_exp([0.0, 0.0, np.pi / 4]), 6)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> rt.quaternion_exp([0.0, 0.0, 0.0])
    array([1., 0., 0., 0.])
    """
    arr = as_float_array(v, "v", (3,), "pure quaternion (vector part)")
    phi = np.linalg.norm(arr, axis=-1)
    out = np.empty((*arr.shape[:-1], 4))
    out[..., 0] = np.cos(phi)
    out[..., 1:] = arr * np.sinc(phi / np.pi)[..., None]
    return out


def quaternion_power(q: ArrayLike, t: ArrayLike) -> F64:
    """Real power of unit quaternions, ``q^t = exp(t log q)``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions, scalar-first (normalised internally).
    t : array_like, shape (...)
        Exponents; broadcast with the leading axes of ``q``.

    Returns
    -------
    qt : ndarray, shape (..., 4)
        ``cos(tφ) + n sin(tφ)`` for ``q = cos φ + n sin φ``: the rotation by ``t θ`` about the
        same axis (for ``q`` with ``w ≥ 0``, the fraction ``t`` of the shorter turn).

    Raises
    ------
    ValueError
        If ``q`` is not of shape (..., 4), is zero or not finite, or ``t`` is not finite.

    See Also
    --------
    slerp : ``q0 (q0⁻¹ q1)^t``.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A third of a quarter turn, three times, is the quarter turn:

    >>> q = rt.quaternion_from_euler([np.pi / 2, 0.0, 0.0], "ZYX")
    >>> r = rt.quaternion_power(q, 1 / 3)
    >>> bool(np.allclose(rt.compose_quaternions(r, r, r), q))
    True
    """
    ta = as_float_array(t, "t", (), "exponent")
    return quaternion_exp(ta[..., None] * quaternion_log(q))
