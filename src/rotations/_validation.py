"""Input checking shared by the numeric core.

Every public function funnels its inputs through these helpers so that bad
input always raises :class:`ValueError` with a message naming what was
expected and what was received, and never yields a silent NaN.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "BLOCK",
    "GimbalLockWarning",
    "as_float_array",
    "as_rows",
    "blocks",
    "broadcast_flat",
    "broadcast_leads",
    "check_finite",
    "check_rotation_block",
    "euler_arg",
    "explain_quaternion",
    "fix_block_norm",
    "is_vector",
    "matrix_arg",
    "pair_rows",
    "parse_axis",
    "parse_choice",
    "parse_count",
    "parse_seq",
    "positive_arg",
    "quaternion_arg",
    "raise_zero",
    "rotation_error",
    "scalar_arg",
    "sequence_arg",
    "vector_arg",
]

#: Rows processed per block by the column-wise kernels (fits in L2 cache).
BLOCK = 8192

#: Squared norms outside ``(NORM2_LO, NORM2_HI)`` are rescaled before use so
#: that squaring neither underflows nor overflows.
NORM2_LO = 1e-280
NORM2_HI = 1e280

VALID_SEQ_HELP = (
    "three letters from 'xyz', all uppercase (intrinsic, e.g. 'ZYX') or all lowercase "
    "(extrinsic, e.g. 'xyz'), with consecutive letters different: "
    "Tait-Bryan XYZ XZY YXZ YZX ZXY ZYX, proper Euler XYX XZX YXY YZY ZXZ ZYZ "
    "(or the same in lowercase)"
)


class GimbalLockWarning(UserWarning):
    """Euler angles were extracted at or near gimbal lock.

    At gimbal lock only the sum (or difference) of the first and third angle is
    determined.  The extraction then sets the third angle to 0 and puts the
    whole rotation about that axis into the first angle, so the returned angles
    still rebuild the rotation.
    """


def as_float_array(
    x: ArrayLike, name: str, trailing: tuple[int, ...], what: str, finite: bool = True
) -> NDArray:
    """Convert ``x`` to a finite float64 array whose shape ends with ``trailing``.

    Parameters
    ----------
    x : array_like
        The input.
    name : str
        Argument name used in error messages.
    trailing : tuple of int
        Required trailing shape, ``()`` for arrays of scalars.
    what : str
        What the argument is (``"quaternion"``, ``"rotation matrix"``...).
    finite : bool
        Check for NaN/infinity here (False if the caller checks later).

    Returns
    -------
    numpy.ndarray
        float64 view or copy of ``x``.

    Raises
    ------
    ValueError
        On non-numeric input, a wrong trailing shape, or NaN/infinity.
    """
    try:
        if np.iscomplexobj(x):
            raise TypeError("complex values are not rotations")
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"{name}: {what} must be a real numeric array_like with trailing shape "
            f"{trailing}, got {type(x).__name__} ({exc})"
        ) from None
    nt = len(trailing)
    if arr.ndim < nt or arr.shape[arr.ndim - nt :] != trailing:
        raise ValueError(
            f"{name}: {what} must have trailing shape {trailing}, got shape {arr.shape}"
        )
    if finite:
        check_finite(arr, name, what)
    return arr


_F64 = np.dtype(np.float64)


def is_vector(x: object, n: int) -> bool:
    """Whether ``x`` is already a float64 array of shape ``(n,)``: the single-rotation fast path.

    Such an input needs no conversion and no shape check; the kernel it goes to checks that
    its entries are finite (and non-zero where that matters) and reports otherwise.
    """
    return type(x) is np.ndarray and x.dtype is _F64 and x.shape == (n,)  # type: ignore[attr-defined]


def raise_zero(name: str, what: str, row: int) -> None:
    """Raise the error for a zero quaternion (or axis) at flattened index ``row``."""
    raise ValueError(
        f"{name}: {what} must be non-zero (zero has no inverse and is no rotation), got a zero "
        f"{what} (norm 0) at flattened index {row}"
    )


def parse_count(n: object, name: str = "shape", allow_none: bool = False) -> tuple[int, ...]:
    """A batch shape from a count or a tuple of counts.

    Parameters
    ----------
    n : int or tuple of int (or None if ``allow_none``)
        A non-negative integer (Python or numpy integer, not bool), or a sequence of them.
    name : str
        Argument name used in error messages.
    allow_none : bool
        Whether ``None`` (a single element, shape ``()``) is accepted.

    Raises
    ------
    ValueError
        For a float, bool, string or other non-integer count, or a negative one.
    """
    expected = "a non-negative int or a tuple of non-negative ints"
    if n is None and allow_none:
        return ()
    if isinstance(n, int | np.integer) and not isinstance(n, bool | np.bool_):
        if n < 0:
            raise ValueError(f"{name} must be a non-negative count, got {n}")
        return (int(n),)
    if isinstance(n, tuple | list):
        for k in n:
            if not isinstance(k, int | np.integer) or isinstance(k, bool | np.bool_):
                raise ValueError(
                    f"{name} must be {expected}, got {n!r} (entry {k!r} of type "
                    f"{type(k).__name__})"
                )
            if k < 0:
                raise ValueError(f"{name} must be a non-negative count or shape, got {n!r}")
        return tuple(int(k) for k in n)
    raise ValueError(f"{name} must be {expected}, got {n!r} of type {type(n).__name__}")


def check_finite(arr: NDArray, name: str, what: str) -> None:
    """Raise ``ValueError`` if ``arr`` holds NaN or infinity.

    A single summation detects non-finite entries cheaply (NaN and inf
    propagate); only if the sum is not finite is the exact, slower check run
    (the sum of huge finite values may overflow).
    """
    if arr.size == 0:
        return
    with np.errstate(all="ignore"):
        total = np.add.reduce(arr, axis=None)
    if np.isfinite(total):
        return
    bad = ~np.isfinite(arr)
    if not bad.any():
        return
    idx = tuple(int(i) for i in np.argwhere(bad)[0])
    raise ValueError(
        f"{name}: {what} must contain only finite numbers, got {float(arr[idx])!r} at index "
        f"{idx} ({int(bad.sum())} non-finite entries of {arr.size})"
    )


def broadcast_flat(
    arrays: list[tuple[NDArray, int, str]],
) -> tuple[tuple[int, ...], list[NDArray]]:
    """Broadcast the leading axes of several arrays and flatten them.

    Parameters
    ----------
    arrays : list of (array, n_trailing, name)
        Each array with the number of trailing (core) axes it has.

    Returns
    -------
    shape : tuple of int
        Broadcast leading shape.
    flat : list of ndarray
        Each array broadcast to ``shape + core`` and reshaped to
        ``(prod(shape),) + core`` (a view when no copy is needed).
    """
    leads = [a.shape[: a.ndim - nt] for a, nt, _ in arrays]
    shape = broadcast_leads(leads, [nm for _, _, nm in arrays])
    flat = []
    for a, nt, _ in arrays:
        core = a.shape[a.ndim - nt :]
        if a.shape[: a.ndim - nt] != shape:
            a = np.broadcast_to(a, shape + core)
        flat.append(a.reshape((-1, *core)))
    return shape, flat


def broadcast_leads(leads: list[tuple[int, ...]], names: list[str]) -> tuple[int, ...]:
    """The broadcast of leading (batch) shapes, or a ``ValueError`` naming each operand's."""
    try:
        return np.broadcast_shapes(*leads)
    except ValueError:
        pairs = zip(names, leads, strict=True)
        desc = ", ".join(f"{nm} has leading shape {ld}" for nm, ld in pairs)
        raise ValueError(
            f"leading (batch) shapes must broadcast together like a ufunc, got: {desc}"
        ) from None


def blocks(n: int) -> Iterator[slice]:
    """Yield slices of at most :data:`BLOCK` rows covering ``range(n)``."""
    for start in range(0, n, BLOCK):
        yield slice(start, min(start + BLOCK, n))


def fix_block_norm(
    qb: NDArray, n2: NDArray, offset: int, name: str, what: str = "quaternion"
) -> tuple[NDArray, NDArray]:
    """Guard a block of vectors against zero, underflowing or overflowing norms.

    Parameters
    ----------
    qb : ndarray, shape (k, m)
        Block of quaternions (or axes).
    n2 : ndarray, shape (k,)
        Their squared norms.
    offset : int
        Index of the block's first row in the flattened input (for messages).
    name, what : str
        Used in the error message.

    Returns
    -------
    qb, n2 : ndarray
        Unchanged if all squared norms lie in ``(1e-280, 1e280)``; otherwise a
        copy where the offending rows are divided by their largest absolute
        component, with recomputed squared norms.

    Raises
    ------
    ValueError
        If a row is exactly zero.
    """
    if n2.size == 0:
        return qb, n2
    lo = n2.min()
    hi = n2.max()
    if lo > NORM2_LO and hi < NORM2_HI:
        return qb, n2
    bad = ~((n2 > NORM2_LO) & (n2 < NORM2_HI))
    scale = np.abs(qb[bad]).max(axis=1)
    if (scale == 0).any():
        row = int(np.flatnonzero(bad)[np.flatnonzero(scale == 0)[0]]) + offset
        raise ValueError(
            f"{name}: {what} must be non-zero (zero has no inverse and is no rotation), got a zero "
            f"{what} (norm 0) at flattened index {row}"
        )
    qb = qb.copy()
    qb[bad] = qb[bad] / scale[:, None]
    n2 = n2.copy()
    n2[bad] = np.einsum("ij,ij->i", qb[bad], qb[bad])
    return qb, n2


def parse_seq(seq: object) -> tuple[list[int], bool]:
    """Parse an Euler sequence string.

    Returns
    -------
    axes : list of int
        Axis indices (0, 1, 2 for x, y, z) in the order of the letters.
    intrinsic : bool
        True for uppercase (intrinsic, rotating axes) sequences.

    Raises
    ------
    ValueError
        Listing the valid forms if ``seq`` is malformed.
    """
    ok = (
        isinstance(seq, str)
        and len(seq) == 3
        and (set(seq) <= set("xyz") or set(seq) <= set("XYZ"))
        and seq[0] != seq[1]
        and seq[1] != seq[2]
    )
    if not ok:
        raise ValueError(f"Euler sequence must be {VALID_SEQ_HELP}; got {seq!r}")
    assert isinstance(seq, str)
    return ["xyz".index(c) for c in seq.lower()], seq.isupper()


def parse_axis(axis: object) -> int:
    """Parse an elementary axis name ``"x"``, ``"y"`` or ``"z"`` (or 0, 1, 2)."""
    if isinstance(axis, str) and axis.lower() in ("x", "y", "z") and len(axis) == 1:
        return "xyz".index(axis.lower())
    if isinstance(axis, int | np.integer) and not isinstance(axis, bool) and 0 <= axis <= 2:
        return int(axis)
    raise ValueError(f"axis must be one of 'x', 'y', 'z' (or 0, 1, 2), got {axis!r}")


# --------------------------------------------------------------------------- arguments
# The argument helpers of the numeric core: each converts one argument (or checks one row a
# kernel refused) and raises the package's ValueError naming what was expected and what came.

F64 = NDArray[np.float64]


def quaternion_arg(q: ArrayLike, name: str = "q", finite: bool = True) -> F64:
    """``q`` as a float64 array of quaternions, shape ``(..., 4)``."""
    return as_float_array(q, name, (4,), "quaternion", finite)


def vector_arg(v: ArrayLike, name: str, what: str = "vector", finite: bool = True) -> F64:
    """``v`` as a float64 array of 3-vectors, shape ``(..., 3)``."""
    return as_float_array(v, name, (3,), what, finite)


def scalar_arg(t: ArrayLike, name: str, what: str, finite: bool = True) -> F64:
    """``t`` as a float64 array of scalars, any shape."""
    return as_float_array(t, name, (), what, finite)


def as_rows(a: F64, core: int) -> F64:
    """``a`` as C-contiguous rows ``(-1, *core)`` for a kernel (a view when it already is)."""
    return np.ascontiguousarray(a.reshape((-1, *a.shape[a.ndim - core :])))


def pair_rows(arrays: list[tuple[F64, int, str]]) -> tuple[tuple[int, ...], list[F64]]:
    """Broadcast leading axes for a pairing kernel: each operand as rows, one row or ``n``.

    An operand whose leading shape is all ones (a single rotation, say) is passed as one row
    that the kernel reuses for every ``i`` instead of being copied ``n`` times; any other
    broadcast is materialised.
    """
    leads = [a.shape[: a.ndim - nt] for a, nt, _ in arrays]
    if all(ld == leads[0] for ld in leads):
        return leads[0], [as_rows(a, nt) for a, nt, _ in arrays]
    shape = broadcast_leads(leads, [nm for _, _, nm in arrays])
    out = []
    for (a, nt, _), ld in zip(arrays, leads, strict=True):
        if all(k == 1 for k in ld):
            out.append(as_rows(a, nt))
        else:
            out.append(as_rows(np.broadcast_to(a, shape + a.shape[a.ndim - nt :]), nt))
    return shape, out


def explain_quaternion(
    flat: F64, name: str, row: int, what: str = "quaternion", given: F64 | None = None
) -> None:
    """Raise for row ``row`` of ``flat`` that a kernel could not use: non-finite or zero.

    ``given`` is the array as the caller passed it, so that a non-finite entry is reported
    at its index there.
    """
    check_finite(flat if given is None else given, name, what)
    if not flat[row if flat.shape[0] > 1 else 0].any():
        raise_zero(name, what, row)


def euler_arg(a: ArrayLike, finite: bool = True) -> F64:
    """``a`` as a float64 array of Euler angle triples, shape ``(..., 3)``, radians."""
    return as_float_array(a, "angles", (3,), "Euler angle triple", finite)


def matrix_arg(R: ArrayLike, name: str = "R", finite: bool = True) -> F64:
    """``R`` as a float64 array of 3x3 matrices, shape ``(..., 3, 3)``."""
    return as_float_array(R, name, (3, 3), "matrix", finite)


def rotation_error(Rb: F64) -> tuple[F64, F64]:
    """Per-matrix ``max |R^T R - I|`` and determinant of a ``(k, 3, 3)`` block."""
    r = [[Rb[:, i, j] for j in range(3)] for i in range(3)]
    c = [(r[0][j], r[1][j], r[2][j]) for j in range(3)]

    def dot(a: tuple[F64, F64, F64], b: tuple[F64, F64, F64]) -> F64:
        out = a[0] * b[0]
        out += a[1] * b[1]
        out += a[2] * b[2]
        return out

    err = np.abs(dot(c[0], c[0]) - 1.0)
    np.maximum(err, np.abs(dot(c[1], c[1]) - 1.0), out=err)
    np.maximum(err, np.abs(dot(c[2], c[2]) - 1.0), out=err)
    np.maximum(err, np.abs(dot(c[0], c[1])), out=err)
    np.maximum(err, np.abs(dot(c[0], c[2])), out=err)
    np.maximum(err, np.abs(dot(c[1], c[2])), out=err)
    det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1])
    det -= r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0])
    det += r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0])
    return err, det


def check_rotation_block(Rb: F64, offset: int, atol: float, name: str) -> None:
    """Raise for the first matrix of ``Rb`` that is not a rotation within ``atol``."""
    err, det = rotation_error(Rb)
    bad = (err > atol) | (det <= 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"{name}: matrix must be a rotation (orthonormal, R^T R = I within "
            f"atol={atol:g} entrywise, and det(R) = +1), got max|R^T R - I| = {err[i]:.3g} "
            f"and det = {det[i]:.6g} at flattened index {offset + i}; pass nearest=True "
            f"to use the nearest rotation"
        )


def parse_choice(value: object, name: str, options: tuple[str, ...]) -> str:
    """``value`` if it is one of ``options``, else the ValueError listing them."""
    if isinstance(value, str) and value in options:
        return value
    raise ValueError(f"{name} must be one of {options}, got {value!r}")


def positive_arg(x: ArrayLike, name: str, what: str) -> F64:
    """``x`` as a float64 array of finite, strictly positive numbers (a step, a scale...)."""
    arr = scalar_arg(x, name, what)
    if arr.size and not (arr > 0).all():
        idx = tuple(int(i) for i in np.argwhere(~(arr > 0))[0])
        raise ValueError(
            f"{name}: {what} must be positive, got {float(arr[idx])!r} at index {idx}"
        )
    return arr


def sequence_arg(q: ArrayLike, name: str, min_len: int) -> F64:
    """Quaternion sequences, shape ``(..., n, 4)`` with ``n >= min_len`` (not normalised)."""
    arr = quaternion_arg(q, name)
    if arr.ndim < 2 or arr.shape[-2] < min_len:
        raise ValueError(
            f"{name} must have shape (..., n, 4) with n >= {min_len}, got shape {arr.shape}"
        )
    return arr
