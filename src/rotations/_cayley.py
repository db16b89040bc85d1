"""The Cayley transform between skew-symmetric matrices and rotation matrices.

Convention: active rotations of column vectors, right-handed, radians.  For a skew-symmetric
``S`` the Cayley transform is ``R = (I - S)^-1 (I + S)`` (the two factors commute), and its
inverse is ``S = (R + I)^-1 (R - I)``.  Writing ``S = [g]x`` (so that ``S v = g x v``), ``g`` is
exactly the Gibbs vector of ``R`` (:func:`rotations.gibbs_from_quaternion`), with factor 1:
``R`` turns by ``θ = 2 atan|g|`` about ``g / |g|``.  (Books that write the transform with
``S / 2`` have ``S = 2 [g]x``.)  The inverse is undefined at half turns, where ``R + I`` is
singular.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._matrix import ROTATION_ATOL
from ._validation import as_float_array, blocks, check_rotation_block

F64 = NDArray[np.float64]

__all__ = ["CAYLEY_TRACE_TOL", "SKEW_RTOL", "cayley_from_matrix", "matrix_from_cayley"]

#: :func:`cayley_from_matrix` refuses rotations with ``1 + trace(R)`` at or below this (eight
#: units in the last place of 1): within the rounding of a matrix's entries, a half turn.
CAYLEY_TRACE_TOL = 8 * np.finfo(np.float64).eps

#: Default tolerance of the skew-symmetry check of :func:`matrix_from_cayley`:
#: ``max|S + S^T| <= SKEW_RTOL * max(1, max|S|)``.
SKEW_RTOL = 1e-9


def _skew(g: F64) -> F64:
    """``[g]x`` of ``(n, 3)`` vectors, shape ``(n, 3, 3)``."""
    S = np.zeros((g.shape[0], 3, 3))
    S[:, 0, 1], S[:, 0, 2], S[:, 1, 2] = -g[:, 2], g[:, 1], -g[:, 0]
    S[:, 1, 0], S[:, 2, 0], S[:, 2, 1] = g[:, 2], -g[:, 1], g[:, 0]
    return S


def _vee_antisym(M: F64) -> F64:
    """``vee(M - M^T)`` of ``(n, 3, 3)`` matrices, shape ``(n, 3)``."""
    return np.stack(
        [M[:, 2, 1] - M[:, 1, 2], M[:, 0, 2] - M[:, 2, 0], M[:, 1, 0] - M[:, 0, 1]], axis=1
    )


def matrix_from_cayley(S: ArrayLike, *, rtol: float = SKEW_RTOL) -> F64:
    """Rotation matrix ``R = (I - S)^-1 (I + S)`` of a skew-symmetric matrix (Cayley transform).

    Convention: active rotation of column vectors.  With ``S = [g]x``, ``R`` is the rotation by
    ``θ = 2 atan|g|`` about ``g / |g|``; it is evaluated in the closed form
    ``R = I + 2 ([g]x + [g]x^2) / (1 + |g|^2)``, written with ``sin θ = 2|g| / (1 + |g|^2)`` and
    ``1 - cos θ = 2|g|^2 / (1 + |g|^2)`` so that no ``|g|`` overflows.  ``I - S`` is invertible for
    every real skew ``S`` (its determinant is ``1 + |g|^2``), so every ``S`` gives a rotation; no
    ``S`` gives a half turn.

    Parameters
    ----------
    S : array_like, shape (..., 3, 3)
        Skew-symmetric matrices (``S^T = -S``).
    rtol : float, optional
        Skew-symmetry tolerance: ``max|S + S^T| <= rtol * max(1, max|S|)``; only the
        skew-symmetric part ``(S - S^T)/2`` is used.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        Rotation matrices (never a half turn).

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape, or a matrix that is not skew-symmetric within ``rtol``.

    See Also
    --------
    cayley_from_matrix : The inverse map.
    hat : The skew-symmetric matrix of a vector.

    References
    ----------
    Shuster, M. D. (1993). A survey of attitude representations. The Journal of the Astronautical
    Sciences 41(4), 439-517.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    The skew matrix of ``tan(θ/2) n`` gives the turn by ``θ`` about ``n``:

    >>> R = rt.matrix_from_cayley(rt.hat([0.0, 0.0, np.tan(np.pi / 4)]))
    >>> bool(np.allclose(R, rt.elementary_matrix("z", np.pi / 2)))
    True
    """
    Sa = as_float_array(S, "S", (3, 3), "skew-symmetric matrix")
    flat = Sa.reshape(-1, 3, 3)
    sym = np.abs(flat + flat.transpose(0, 2, 1)).max(axis=(1, 2), initial=0.0)
    size = np.maximum(1.0, np.abs(flat).max(axis=(1, 2), initial=0.0))
    bad = sym > rtol * size
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"S: the Cayley transform needs a skew-symmetric matrix (S^T = -S, within "
            f"rtol={rtol:g} of max(1, max|S|)), got max|S + S^T| = {sym[i]:.3g} at flattened "
            f"index {i}: {flat[i].tolist()}"
        )
    g = 0.5 * _vee_antisym(flat)
    n = K.robust_norm(g)
    nz = n > 0
    safe = np.where(nz, n, 1.0)
    unit = g / safe[:, None]
    with np.errstate(divide="ignore", over="ignore"):
        sin = np.where(nz, 2.0 / (safe + 1.0 / safe), 0.0)  # 2n / (1 + n^2)
        vers = np.where(nz, 2.0 / (1.0 + 1.0 / (safe * safe)), 0.0)  # 2n^2 / (1 + n^2)
    U = _skew(unit)
    R = np.eye(3) + sin[:, None, None] * U + vers[:, None, None] * (U @ U)
    return R.reshape(Sa.shape)


def cayley_from_matrix(R: ArrayLike, *, validate: bool = True, atol: float = ROTATION_ATOL) -> F64:
    """Skew-symmetric ``S = (R + I)^-1 (R - I)`` of a rotation matrix (inverse Cayley transform).

    Convention: active rotation of column vectors.  Evaluated in the closed form ``S = [g]x``
    with ``g = vee(R - R^T) / (1 + trace R) = tan(θ/2) n``, the Gibbs vector of ``R``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices, none of them a half turn.
    validate : bool, optional
        Check (default) that every matrix is a rotation, as
        :func:`rotations.quaternion_from_matrix` does.
    atol : float, optional
        Tolerance of that check.

    Returns
    -------
    S : ndarray, shape (..., 3, 3)
        Exactly skew-symmetric.

    Raises
    ------
    ValueError
        NaN/inf, wrong trailing shape, a matrix that is not a rotation (with ``validate``), or a
        half turn: ``1 + trace R`` at most ``rotations.CAYLEY_TRACE_TOL``, where ``R + I`` is
        singular (the message gives the trace that came and where).

    See Also
    --------
    matrix_from_cayley : The inverse map.

    References
    ----------
    Shuster, M. D. (1993). A survey of attitude representations. The Journal of the Astronautical
    Sciences 41(4), 439-517.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> R = rt.elementary_matrix("z", 0.5)
    >>> S = rt.cayley_from_matrix(R)
    >>> round(float(S[1, 0]), 6), round(float(np.tan(0.25)), 6)   # tan(θ/2) about z
    (0.255342, 0.255342)
    >>> bool(np.allclose(rt.matrix_from_cayley(S), R))
    True
    """
    Ra = as_float_array(R, "R", (3, 3), "rotation matrix")
    flat = Ra.reshape(-1, 3, 3)
    if validate:
        for sl in blocks(flat.shape[0]):
            check_rotation_block(flat[sl], sl.start, atol, "R")
    d = 1.0 + flat[:, 0, 0] + flat[:, 1, 1] + flat[:, 2, 2]
    bad = d <= CAYLEY_TRACE_TOL
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"R: the inverse Cayley transform (R + I)^-1 (R - I) is undefined at a half turn, "
            f"where R + I is singular; expected 1 + trace(R) > {CAYLEY_TRACE_TOL:.3g}, got "
            f"trace(R) = {float(d[i] - 1.0)!r} at flattened index {i} "
            f"({int(bad.sum())} half turns of {d.size})"
        )
    v = _vee_antisym(flat)
    return _skew(v / d[:, None]).reshape(Ra.shape)
