"""Uniformly distributed random rotations."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from . import _kernels as K
from ._validation import parse_count

F64 = NDArray[np.float64]

__all__ = ["random_quaternion", "random_rotation_matrix"]


def _generator(rng: np.random.Generator | int | None) -> np.random.Generator:
    if isinstance(rng, np.random.Generator):
        return rng
    if rng is None or (isinstance(rng, int | np.integer) and not isinstance(rng, bool)):
        return np.random.default_rng(rng)
    raise ValueError(
        f"rng must be a numpy Generator, an int seed or None, got {type(rng).__name__}"
    )


def _shape(n: object) -> tuple[int, ...]:
    return parse_count(n, "n", allow_none=True)


def random_quaternion(
    n: int | tuple[int, ...] | None = None,
    rng: np.random.Generator | int | None = None,
    *,
    canonical: bool = False,
) -> F64:
    """Unit quaternions uniformly distributed over the rotation group (Shoemake 1992).

    Convention: scalar-first Hamilton quaternions ``(w, x, y, z)``; uniform
    means distributed by the Haar measure of SO(3).

    Parameters
    ----------
    n : int or tuple of int, optional
        Number (or batch shape) of quaternions; ``None`` gives a single one.
    rng : numpy.random.Generator or int or None, optional
        Generator or seed.
    canonical : bool, optional
        If True, flip signs so that ``w >= 0``.

    Returns
    -------
    q : ndarray, shape (n, 4)

    Raises
    ------
    ValueError
        If ``n`` is not None, a non-negative int or a tuple of them (a float, bool or
        string count is refused), or ``rng`` is not a Generator, an int or None.

    See Also
    --------
    random_rotation_matrix : The same as matrices.

    References
    ----------
    Shoemake, K. (1992). Uniform random rotations. In D. Kirk (ed.), Graphics Gems III, 124-132.
    Academic Press.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    A seed (or a Generator) makes the draw repeatable:

    >>> q = rt.random_quaternion(1000, rng=0)
    >>> q.shape
    (1000, 4)
    >>> bool(np.allclose(rt.quaternion_norm(q), 1.0))
    True
    >>> bool(np.array_equal(q, rt.random_quaternion(1000, rng=0)))
    True
    >>> bool((rt.random_quaternion(10, rng=0, canonical=True)[:, 0] >= 0).all())
    True
    """
    gen = _generator(rng)
    shape = _shape(n)
    u = gen.random((3, *shape))
    r1 = np.sqrt(1.0 - u[0])
    r2 = np.sqrt(u[0])
    a = 2.0 * np.pi * u[1]
    b = 2.0 * np.pi * u[2]
    q = np.stack([r2 * np.cos(b), r1 * np.sin(a), r1 * np.cos(a), r2 * np.sin(b)], axis=-1)
    if canonical:
        q *= np.where(q[..., :1] < 0, -1.0, 1.0)
    return q


def random_rotation_matrix(
    n: int | tuple[int, ...] | None = None, rng: np.random.Generator | int | None = None
) -> F64:
    """Rotation matrices uniformly distributed over SO(3).

    Convention: active rotations of column vectors.

    Parameters
    ----------
    n : int or tuple of int, optional
        Number (or batch shape); ``None`` gives a single matrix.
    rng : numpy.random.Generator or int or None, optional

    Returns
    -------
    R : ndarray, shape (n, 3, 3)

    Raises
    ------
    ValueError
        As :func:`random_quaternion`.

    See Also
    --------
    random_quaternion : The same as quaternions.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> R = rt.random_rotation_matrix(5, rng=0)
    >>> R.shape
    (5, 3, 3)
    >>> bool(rt.is_rotation_matrix(R).all())
    True
    """
    q = random_quaternion(n, rng)
    flat = q.reshape(-1, 4)
    R, _ = K.matrix_from_quaternion_rows(flat, np.empty((flat.shape[0], 3, 3)))
    return R.reshape((*q.shape[:-1], 3, 3))
