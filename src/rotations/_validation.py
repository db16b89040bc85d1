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
    "blocks",
    "broadcast_flat",
    "broadcast_leads",
    "check_finite",
    "fix_block_norm",
    "is_vector",
    "parse_axis",
    "parse_count",
    "parse_seq",
    "raise_zero",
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
