"""The Lie algebra so(3): hat and vee, and the right and left Jacobians of SO(3).

Convention: right-handed axes, radians, active rotations of column vectors. ``hat(v)`` is the
skew-symmetric ``[v]x`` with ``[v]x p = v x p``; ``Exp(v)`` is the rotation by ``|v|`` about
``v / |v|`` (:func:`~rotations.matrix_from_rotation_vector`, and
:func:`~rotations.quaternion_from_rotation_vector` for the unit quaternion
``exp((0, v) / 2)``); ``Log`` is its inverse on angles in ``[0, π]``
(:func:`~rotations.rotation_vector_from_matrix`,
:func:`~rotations.rotation_vector_from_quaternion`).

The right Jacobian ``Jr(φ)`` is defined by ``Exp(φ + δ) ≈ Exp(φ) Exp(Jr(φ) δ)`` and the left one
by ``Exp(φ + δ) ≈ Exp(Jl(φ) δ) Exp(φ)``, to first order in ``δ`` (Solà, Deray and Atchuthan
2018, eqs. 143-146). ``Jl(φ) = Jr(-φ) = Jr(φ)ᵀ``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import as_float_array

F64 = NDArray[np.float64]

__all__ = [
    "hat",
    "left_jacobian",
    "left_jacobian_inverse",
    "right_jacobian",
    "right_jacobian_inverse",
    "vee",
]

#: Below this angle the Jacobians' coefficients are evaluated by their Taylor series.
SMALL_ANGLE = 1e-2


def hat(v: ArrayLike) -> F64:
    """The skew-symmetric matrix ``[v]x`` of a 3-vector (so(3) element), ``[v]x p = v x p``.

    Parameters
    ----------
    v : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``[[0, -z, y], [z, 0, -x], [-y, x, 0]]``.

    See Also
    --------
    vee : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    ``hat(v) @ p`` is the cross product ``v × p``:

    >>> rt.hat([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    >>> bool(np.allclose(rt.hat([1.0, 2.0, 3.0]) @ [4.0, 5.0, 6.0], np.cross([1, 2, 3], [4, 5, 6])))
    True
    """
    a = as_float_array(v, "v", (3,), "vector")
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    out = np.zeros((*a.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -z, y
    out[..., 1, 0], out[..., 1, 2] = z, -x
    out[..., 2, 0], out[..., 2, 1] = -y, x
    return out


def vee(S: ArrayLike) -> F64:
    """The vector of a skew-symmetric matrix, inverse of :func:`hat`.

    Parameters
    ----------
    S : array_like, shape (..., 3, 3)
        Skew-symmetric matrices. Of any other matrix the skew-symmetric part ``(S - Sᵀ) / 2``
        is taken, so ``vee(hat(v)) == v`` and ``vee(S)`` is the closest so(3) element.

    Returns
    -------
    ndarray, shape (..., 3)

    See Also
    --------
    hat : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> rt.vee(rt.hat([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """
    a = as_float_array(S, "S", (3, 3), "matrix")
    return 0.5 * np.stack(
        [a[..., 2, 1] - a[..., 1, 2], a[..., 0, 2] - a[..., 2, 0], a[..., 1, 0] - a[..., 0, 1]],
        axis=-1,
    )


def _angle(phi: F64) -> F64:
    return np.sqrt(np.einsum("...i,...i->...", phi, phi))


def _coefficients(phi: F64) -> tuple[F64, F64, F64]:
    """``θ``, ``(1 - cos θ)/θ²`` and ``(θ - sin θ)/θ³``, by Taylor series for small ``θ``."""
    th = _angle(phi)
    t2 = th * th
    small = th < SMALL_ANGLE
    safe = np.where(small, 1.0, th)
    with np.errstate(all="ignore"):
        a = np.where(
            small,
            0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2**3 / 40320.0,
            2.0 * np.sin(0.5 * safe) ** 2 / (safe * safe),
        )
        b = np.where(
            small,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2**3 / 362880.0,
            (safe - np.sin(safe)) / safe**3,
        )
    return th, a, b


def _jacobian(phi: ArrayLike, sign: float) -> F64:
    p = as_float_array(phi, "phi", (3,), "rotation vector")
    _, a, b = _coefficients(p)
    K = hat(p)
    return np.eye(3) + sign * a[..., None, None] * K + b[..., None, None] * (K @ K)


def _inverse_coefficient(phi: F64) -> F64:
    """``1/θ² - (1 + cos θ) / (2 θ sin θ)`` (``= 1/θ² - cot(θ/2)/(2θ)``), Taylor for small θ."""
    th = _angle(phi)
    if np.any(th >= 2 * np.pi - 1e-9):
        bad = float(th[th >= 2 * np.pi - 1e-9].flat[0]) if th.ndim else float(th)
        raise ValueError(
            "phi: the SO(3) Jacobian is invertible for rotation angles |phi| < 2π, "
            f"got |phi| = {bad!r}"
        )
    t2 = th * th
    small = th < SMALL_ANGLE
    safe = np.where(small, 1.0, th)
    with np.errstate(all="ignore"):
        return np.where(
            small,
            1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2**3 / 1209600.0,
            1.0 / (safe * safe) - 0.5 / (safe * np.tan(0.5 * safe)),
        )


def _jacobian_inverse(phi: ArrayLike, sign: float) -> F64:
    p = as_float_array(phi, "phi", (3,), "rotation vector")
    c = _inverse_coefficient(p)
    K = hat(p)
    return np.eye(3) + sign * 0.5 * K + c[..., None, None] * (K @ K)


def right_jacobian(phi: ArrayLike) -> F64:
    """Right Jacobian of SO(3), ``Jr(φ) = I - (1 - cos θ)/θ² [φ]x + (θ - sin θ)/θ³ [φ]x²``.

    ``Exp(φ + δ) = Exp(φ) Exp(Jr(φ) δ) + O(|δ|²)``, with ``θ = |φ|``; ``Jr`` is also
    ``∫₀¹ Exp(-sφ) ds``.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        Rotation vectors (radians).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    right_jacobian_inverse : Its inverse.
    left_jacobian : ``Jl(φ) = Jr(-φ)``.

    References
    ----------
    Solà, J., Deray, J., Atchuthan, D. (2018). A micro Lie theory for state estimation in robotics.
    arXiv:1812.01537.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    To first order, ``Exp(φ + δ) = Exp(φ) Exp(Jr(φ) δ)`` (``Exp`` of a rotation vector):

    >>> phi, d = np.array([0.3, -0.5, 0.8]), np.array([1e-7, 2e-7, -1e-7])
    >>> R = rt.matrix_from_rotation_vector
    >>> bool(np.allclose(R(phi + d), R(phi) @ R(rt.right_jacobian(phi) @ d), atol=1e-12))
    True
    """
    return _jacobian(phi, -1.0)


def left_jacobian(phi: ArrayLike) -> F64:
    """Left Jacobian of SO(3), ``Jl(φ) = I + (1 - cos θ)/θ² [φ]x + (θ - sin θ)/θ³ [φ]x²``.

    ``Exp(φ + δ) = Exp(Jl(φ) δ) Exp(φ) + O(|δ|²)``; ``Jl(φ) = Jr(-φ) = Jr(φ)ᵀ``.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        Rotation vectors (radians).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    left_jacobian_inverse : Its inverse.
    right_jacobian : ``Jr(φ) = Jl(-φ)``.

    References
    ----------
    Solà, J., Deray, J., Atchuthan, D. (2018). A micro Lie theory for state estimation in robotics.
    arXiv:1812.01537.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    To first order, ``Exp(φ + δ) = Exp(Jl(φ) δ) Exp(φ)`` (``Exp`` of a rotation vector):

    >>> phi, d = np.array([0.3, -0.5, 0.8]), np.array([1e-7, 2e-7, -1e-7])
    >>> R = rt.matrix_from_rotation_vector
    >>> bool(np.allclose(R(phi + d), R(rt.left_jacobian(phi) @ d) @ R(phi), atol=1e-12))
    True
    >>> bool(np.allclose(rt.left_jacobian(-phi), rt.right_jacobian(phi)))
    True
    """
    return _jacobian(phi, 1.0)


def right_jacobian_inverse(phi: ArrayLike) -> F64:
    """Inverse of :func:`right_jacobian`, ``I + [φ]x / 2 + (1/θ² - (1 + cos θ)/(2θ sin θ)) [φ]x²``.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        Rotation vectors with ``|φ| < 2π`` (where ``Jr`` is invertible).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        An angle at or beyond ``2π``, where the Jacobian is singular.

    See Also
    --------
    right_jacobian : The Jacobian it inverts.

    References
    ----------
    Solà, J., Deray, J., Atchuthan, D. (2018). A micro Lie theory for state estimation in robotics.
    arXiv:1812.01537.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> phi = np.array([0.3, -0.5, 0.8])
    >>> bool(np.allclose(rt.right_jacobian_inverse(phi) @ rt.right_jacobian(phi), np.eye(3)))
    True
    """
    return _jacobian_inverse(phi, 1.0)


def left_jacobian_inverse(phi: ArrayLike) -> F64:
    """Inverse of :func:`left_jacobian`, ``I - [φ]x / 2 + (1/θ² - (1 + cos θ)/(2θ sin θ)) [φ]x²``.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        Rotation vectors with ``|φ| < 2π``.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        An angle at or beyond ``2π``.

    See Also
    --------
    left_jacobian : The Jacobian it inverts.

    References
    ----------
    Solà, J., Deray, J., Atchuthan, D. (2018). A micro Lie theory for state estimation in robotics.
    arXiv:1812.01537.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> phi = np.array([0.3, -0.5, 0.8])
    >>> bool(np.allclose(rt.left_jacobian_inverse(phi) @ rt.left_jacobian(phi), np.eye(3)))
    True
    """
    return _jacobian_inverse(phi, -1.0)
