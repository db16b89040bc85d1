"""Assertions for tests and for the chapters' hidden checks.

* :func:`assert_same_rotation` compares rotations given as quaternions (sign-blind: ``q`` and
  ``-q`` are the same rotation) or as matrices; :func:`rotation_error` is the number it
  compares.
* :func:`assert_agrees` checks a sympy derivation against the numeric code at seeded points,
  and names the worst point when they disagree.

Conventions are those of :mod:`rotations.conventions`: Hamilton quaternions stored
scalar-first ``(w, x, y, z)``, rotation matrices acting on column vectors. Importing this
module does not import sympy; :func:`assert_agrees` does, when called.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._matrix import matrix_from_quaternion
from ._validation import as_float_array, broadcast_leads

F64 = NDArray[np.float64]

__all__ = ["Agreement", "assert_agrees", "assert_same_rotation", "rotation_error"]


def _as_rotations(x: ArrayLike, name: str) -> tuple[F64, str]:
    """``x`` as float64 quaternions ``(..., 4)`` or matrices ``(..., 3, 3)``, and which."""
    a = np.asarray(x, dtype=np.float64) if not isinstance(x, np.ndarray) else x
    if a.ndim >= 2 and a.shape[-2:] == (3, 3):
        return as_float_array(a, name, (3, 3), "rotation matrix"), "matrix"
    if a.shape[-1:] == (4,):
        return as_float_array(a, name, (4,), "quaternion"), "quaternion"
    raise ValueError(
        f"{name} must be quaternions of shape (..., 4) or rotation matrices of shape "
        f"(..., 3, 3), got shape {a.shape}"
    )


def _per_rotation_error(p: ArrayLike, q: ArrayLike) -> tuple[F64, F64, F64]:
    """Per-rotation error (broadcast), and ``p``, ``q`` in the form that was compared."""
    pa, pk = _as_rotations(p, "p")
    qa, qk = _as_rotations(q, "q")
    if pk != qk:  # one of each: compare as matrices (no sign to lose)
        pa = matrix_from_quaternion(pa) if pk == "quaternion" else pa
        qa = matrix_from_quaternion(qa) if qk == "quaternion" else qa
        pk = qk = "matrix"
    core = 2 if pk == "matrix" else 1
    lead = broadcast_leads([pa.shape[: pa.ndim - core], qa.shape[: qa.ndim - core]], ["p", "q"])
    pa = np.broadcast_to(pa, lead + pa.shape[pa.ndim - core :])
    qa = np.broadcast_to(qa, lead + qa.shape[qa.ndim - core :])
    if core == 2:
        return np.abs(pa - qa).max(axis=(-2, -1), initial=0.0), pa, qa
    pn = np.linalg.norm(pa, axis=-1, keepdims=True)
    qn = np.linalg.norm(qa, axis=-1, keepdims=True)
    if (pn == 0).any() or (qn == 0).any():
        which, arr = ("p", pn) if (pn == 0).any() else ("q", qn)
        idx = tuple(int(i) for i in np.argwhere(arr[..., 0] == 0)[0])
        raise ValueError(f"{which}: quaternion must be non-zero, got a zero quaternion at {idx}")
    pu, qu = pa / pn, qa / qn
    plus = np.abs(pu - qu).max(axis=-1)
    minus = np.abs(pu + qu).max(axis=-1)
    return np.minimum(plus, minus), pu, qu


def rotation_error(p: ArrayLike, q: ArrayLike) -> float:
    """Largest difference between two batches of rotations, blind to the sign of quaternions.

    Parameters
    ----------
    p, q : array_like, shape (..., 4) or (..., 3, 3)
        Quaternions (any non-zero norm; normalised here) or rotation matrices; leading axes
        broadcast. A quaternion compared with a matrix is turned into its matrix first.

    Returns
    -------
    float
        For quaternions ``max over rotations of min(max|p̂ - q̂|, max|p̂ + q̂|)`` (so ``q`` and
        ``-q`` give 0); for matrices ``max |P - Q|`` entrywise; 0 for empty batches.

    Examples
    --------
    >>> from rotations.testing import rotation_error
    >>> rotation_error([1.0, 0, 0, 0], [-2.0, 0, 0, 0])
    0.0
    """
    err, _, _ = _per_rotation_error(p, q)
    return float(err.max(initial=0.0))


def assert_same_rotation(p: ArrayLike, q: ArrayLike, atol: float = 1e-12) -> None:
    """Assert that ``p`` and ``q`` are the same rotations, to ``atol`` (see :func:`rotation_error`).

    Parameters
    ----------
    p, q : array_like, shape (..., 4) or (..., 3, 3)
        Quaternions (``q`` and ``-q`` are the same rotation) or rotation matrices.
    atol : float
        Largest allowed :func:`rotation_error`; the check is ``error <= atol``.

    Raises
    ------
    AssertionError
        Naming the worst rotation's index, its error and both values.

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import quaternion_from_axis_angle
    >>> from rotations.testing import assert_same_rotation
    >>> q = quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
    >>> assert_same_rotation(q, -q)
    >>> assert_same_rotation(q, [1.0, 0, 0, 0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    AssertionError: not the same rotation: error 0.707 > atol 1e-12 at index (), p = [...]
    """
    err, pa, qa = _per_rotation_error(p, q)
    if err.size == 0 or err.max() <= atol:
        return
    idx = np.unravel_index(int(np.argmax(err)), err.shape)
    idx_t = tuple(int(i) for i in idx)
    raise AssertionError(
        f"not the same rotation: error {float(err[idx]):.3g} > atol {atol:g} at index "
        f"{idx_t if idx_t else '()'}, p = {pa[idx].tolist()}, q = {qa[idx].tolist()}"
    )


@dataclass(frozen=True)
class Agreement:
    """Result of a passing :func:`assert_agrees`: the largest error and where it was."""

    max_error: float  #: largest per-point error
    worst: int  #: index of the point with that error
    n: int  #: number of points checked


Points = F64 | tuple[F64, ...]


def assert_agrees(
    expr: Any,
    symbols: Sequence[Any],
    reference: Callable[..., ArrayLike],
    n: int = 100,
    tol: float = 1e-12,
    *,
    points: Points | Callable[[np.random.Generator, int], Points] | None = None,
    seed: int = 0,
    scale: float = np.pi,
    sign_blind: bool = False,
    relative: bool = False,
) -> Agreement:
    """Assert that a sympy derivation and the numeric code agree at ``n`` seeded points.

    Parameters
    ----------
    expr : sympy.Expr or sympy.MatrixBase
        The derivation (e.g. from :mod:`rotations.symbolic`).
    symbols : sequence of sympy.Symbol, or sequence of sequences of them
        Its free symbols. A flat sequence is one argument: the points are an array of shape
        ``(n, len(symbols))``. A sequence of groups (``[q_symbols, v_symbols]``) is one array
        argument per group, shape ``(n, len(group))``.
    reference : callable
        The numeric code: ``reference(*arrays)`` with the same arrays as the derivation,
        returning values of the lambdified derivation's shape, ``(n, *expr.shape)`` (an
        ``m x 1`` column is ``(n, m)``), or one that broadcasts to it.
    n : int
        Number of points (at least 1).
    tol : float
        Largest allowed error per point; the check is ``error <= tol``.
    points : ndarray, tuple of ndarray, or callable, optional
        The points: given directly (``n`` rows each), or ``points(rng, n)`` drawn from
        ``numpy.random.default_rng(seed)``. Default: uniform in ``[-scale, scale]``.
    seed : int
        Seed of the generator the points are drawn from.
    scale : float
        Half-width of the default uniform points.
    sign_blind : bool
        Compare up to an overall sign per point (quaternions: ``q`` and ``-q`` agree).
    relative : bool
        Divide each point's error by ``max(1, max|reference|)`` at that point.

    Returns
    -------
    Agreement
        The largest error, the index of the worst point, and ``n`` (to glue into prose).

    Raises
    ------
    AssertionError
        If some point's error exceeds ``tol``: names the worst point (its index, the values
        of the symbols there, the derived and the reference values).
    ValueError
        For ``n < 1``, points whose rows are not ``n``, or a reference of the wrong shape.

    Examples
    --------
    >>> import numpy as np
    >>> import sympy as sp
    >>> from rotations import elementary_matrix
    >>> from rotations.testing import assert_agrees
    >>> t = sp.Symbol("theta", real=True)
    >>> Rz = sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])
    >>> assert_agrees(Rz, [t], lambda x: elementary_matrix("z", x[:, 0])).n
    100
    >>> assert_agrees(Rz.T, [t], lambda x: elementary_matrix("z", x[:, 0]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    AssertionError: derivation and code disagree at point ... (seed 0): error 2 > tol 1e-12; at ...
    """
    import sympy as sp  # only when a derivation is checked

    from .symbolic.numeric import lambdify_array

    if not isinstance(n, int | np.integer) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be a positive int (the number of points), got {n!r}")
    syms = list(symbols)
    grouped = bool(syms) and all(isinstance(g, Sequence | sp.MatrixBase) for g in syms)
    groups = [list(g) for g in syms] if grouped else [syms]
    rng = np.random.default_rng(seed)
    if points is None:
        arrays: tuple[F64, ...] = tuple(rng.uniform(-scale, scale, (n, len(g))) for g in groups)
    else:
        drawn = points(rng, n) if callable(points) else points
        raw = drawn if isinstance(drawn, tuple) else (drawn,)
        arrays = tuple(np.asarray(a, dtype=np.float64) for a in raw)
        arrays = tuple(a[:, None] if a.ndim == 1 else a for a in arrays)
    if len(arrays) != len(groups):
        raise ValueError(
            f"points must be one array per group of symbols ({len(groups)}), got {len(arrays)}"
        )
    for a, g in zip(arrays, groups, strict=True):
        if a.shape != (n, len(g)):
            raise ValueError(
                f"points must have shape ({n}, {len(g)}) for symbols {[str(s) for s in g]}, "
                f"got shape {a.shape}"
            )
    derived = lambdify_array(sp.sympify(expr), *groups)(*arrays)
    ref = np.asarray(reference(*arrays), dtype=np.float64)
    try:
        ref = np.broadcast_to(ref, derived.shape)
    except ValueError:
        raise ValueError(
            f"reference must return shape {derived.shape} (that of the derivation at the "
            f"points), got shape {ref.shape}"
        ) from None
    axes = tuple(range(1, derived.ndim))
    err = np.abs(derived - ref).max(axis=axes, initial=0.0)
    if sign_blind:
        err = np.minimum(err, np.abs(derived + ref).max(axis=axes, initial=0.0))
    if relative:
        err = err / np.maximum(1.0, np.abs(ref).max(axis=axes, initial=0.0))
    err = np.where(np.isnan(err), np.inf, err)  # a NaN is a disagreement, never a pass
    worst = int(np.argmax(err))
    if err[worst] > tol:
        at = ", ".join(
            f"{s} = {float(a[worst, j])!r}" for a, g in zip(arrays, groups, strict=True)
            for j, s in enumerate(g)
        )  # fmt: skip
        raise AssertionError(
            f"derivation and code disagree at point {worst} of {n} (seed {seed}): error "
            f"{float(err[worst]):.3g} > tol {tol:g}{' (relative)' if relative else ''}; at "
            f"{at}: derived {derived[worst].tolist()}, code {ref[worst].tolist()}"
        )
    return Agreement(float(err[worst]), worst, n)
