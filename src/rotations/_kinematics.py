"""Kinematics of a turning body: quaternion rates and integrating angular velocity.

Convention: Hamilton quaternions stored scalar-first ``(w, x, y, z)``, active rotations of column
vectors, radians. A *body* angular velocity ``ω`` is expressed in the moving frame,
``Ṙ = R [ω]x`` and ``q̇ = ½ q ⊗ (0, ω)``; a *world* one in the fixed frame,
``Ṙ = [ω]x R`` and ``q̇ = ½ (0, ω) ⊗ q`` (Solà 2017, sec. 4).

:func:`integrate_angular_velocity` steps a unit quaternion forward with ``ω`` held constant over
each step (zeroth-order hold). The loop over steps is sequential, so it is a compiled kernel
(:func:`rotations._jit.kernel`, in :mod:`rotations._kinematics_kernels`, imported on first use
because numba imports SciPy); the kernel computes in the dtype of its arrays, so the comparison
chapter can run it in float32 as well.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._validation import as_float_array, parse_seq

F64 = NDArray[np.float64]

__all__ = [
    "FRAMES",
    "METHODS",
    "angular_velocity_from_euler_rates",
    "angular_velocity_from_quaternion_rate",
    "integrate_angular_velocity",
    "quaternion_rate_from_angular_velocity",
]

#: The integration schemes, with the code the kernels use for each.
METHODS = {"exact": 0, "euler": 1, "midpoint": 2, "rk4": 3}
#: The frames an angular velocity can be expressed in, with their sign in the kernels.
FRAMES = {"body": 1, "world": -1}


def check_method(method: object) -> int:
    """Kernel code of ``method``; ``ValueError`` naming the choices otherwise."""
    if not isinstance(method, str) or method not in METHODS:
        raise ValueError(f"method: expected one of {sorted(METHODS)}, got {method!r}")
    return METHODS[method]


def check_frame(frame: object) -> int:
    """Kernel sign of ``frame``; ``ValueError`` naming the choices otherwise."""
    if not isinstance(frame, str) or frame not in FRAMES:
        raise ValueError(f"frame: expected 'body' or 'world', got {frame!r}")
    return FRAMES[frame]


def check_steps(omega: ArrayLike, dt: object) -> tuple[F64, float]:
    """Validate an ``(n, 3)`` rate array and a positive finite time step."""
    w = as_float_array(omega, "omega", (3,), "angular velocity")
    if w.ndim != 2:
        raise ValueError(
            f"omega: angular velocity must have shape (n, 3), one row per step, got shape {w.shape}"
        )
    try:
        h = float(dt)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"dt: expected a positive finite number, got {dt!r}") from None
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"dt: expected a positive finite number, got {dt!r}")
    return w, h


def quaternion_constants(dt: float, dtype: type = np.float64) -> np.ndarray:
    """The constants array ``k`` of the quaternion kernel, in ``dtype``."""
    return np.array(
        [dt, dt / 2, dt / 6, 0.5, 2.0, 1.0, 1.0 / 48.0, 1.0 / 3840.0, 1e-4], dtype=dtype
    )


def integrate_quaternion_kernel(
    q0: np.ndarray, omega: np.ndarray, dt: float, method: int, sign: int
) -> np.ndarray:
    """Run the compiled kernel on validated arrays, in their dtype (float32 or float64)."""
    from ._kinematics_kernels import integrate_quaternion

    dtype = omega.dtype.type
    out = np.empty((omega.shape[0], 4), dtype=dtype)
    q = np.ascontiguousarray(q0, dtype=dtype)
    w = np.ascontiguousarray(omega)
    return integrate_quaternion(q, w, quaternion_constants(dt, dtype), method, sign, out)


def integrate_angular_velocity(
    q0: ArrayLike,
    omega: ArrayLike,
    dt: float,
    frame: str = "body",
    method: str = "exact",
) -> F64:
    """Integrate an angular velocity held constant over each time step, as a unit quaternion.

    Convention: scalar-first Hamilton quaternions, radians, seconds. ``frame="body"``:
    ``ω`` in the moving frame, ``q̇ = ½ q ⊗ (0, ω)``; ``frame="world"``: ``ω`` in the fixed
    frame, ``q̇ = ½ (0, ω) ⊗ q``.

    Parameters
    ----------
    q0 : array_like, shape (4,)
        Initial attitude (non-zero; normalised).
    omega : array_like, shape (n, 3)
        Angular velocity in rad/s during each of the ``n`` steps, held constant over the step.
    dt : float
        Step length in seconds, positive.
    frame : {"body", "world"}
        Frame ``omega`` is expressed in.
    method : {"exact", "euler", "midpoint", "rk4"}
        ``"exact"``: the zeroth-order-hold update ``q ⊗ Exp(ω dt)`` (body) or
        ``Exp(ω dt) ⊗ q`` (world), exact for piecewise-constant ``ω``; ``"euler"``: one forward
        Euler step of ``q̇``; ``"midpoint"``: the explicit midpoint rule; ``"rk4"``: the classical
        fourth-order Runge-Kutta scheme. Every method divides by the norm after every step.

    Returns
    -------
    ndarray, shape (n, 4)
        Attitude after each step (row ``i`` at time ``(i + 1) dt``), unit norm, signs continuous
        along the trajectory (not canonicalised).

    Raises
    ------
    ValueError
        Unknown ``method`` or ``frame``, ``omega`` not of shape (n, 3) or not finite, ``dt`` not
        a positive finite number, ``q0`` not a non-zero finite 4-vector.

    See Also
    --------
    quaternion_rate_from_angular_velocity : The rate the methods integrate.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Four steps of 0.25 s at a quarter turn per second about z make a quarter turn:

    >>> omega = np.tile([0.0, 0.0, np.pi / 2], (4, 1))
    >>> q = rt.integrate_angular_velocity(rt.identity_quaternion(), omega, 0.25)
    >>> q.shape
    (4, 4)
    >>> bool(np.allclose(rt.rotate_vectors(q[-1], [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]))
    True
    """
    code = check_method(method)
    sign = check_frame(frame)
    w, h = check_steps(omega, dt)
    q = as_float_array(q0, "q0", (4,), "quaternion")
    if q.shape != (4,):
        raise ValueError(f"q0: expected one quaternion of shape (4,), got shape {q.shape}")
    q = K.normalize(q.reshape(1, 4), "q0")[0]
    return integrate_quaternion_kernel(q, w, h, code, sign)


# ---- rates -----------------------------------------------------------------------------------


def _pure_product(q: F64, v: F64, s: float) -> F64:
    """``q ⊗ (0, v)`` (s = 1) or ``(0, v) ⊗ q`` (s = -1), vectorised."""
    w, u = q[..., :1], q[..., 1:]
    scalar = -np.einsum("...i,...i->...", u, v)[..., None]
    vector = w * v + s * np.cross(u, v)
    return np.concatenate([scalar, vector], axis=-1)


def quaternion_rate_from_angular_velocity(
    q: ArrayLike, omega: ArrayLike, frame: str = "body"
) -> F64:
    """``q̇`` of a unit quaternion turning at angular velocity ``ω``.

    Convention: scalar-first Hamilton quaternions; ``q̇ = ½ q ⊗ (0, ω)`` for a body rate,
    ``½ (0, ω) ⊗ q`` for a world rate.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions (used as given, not normalised).
    omega : array_like, shape (..., 3)
        Angular velocities (rad/s); leading axes broadcast with those of ``q``.
    frame : {"body", "world"}

    Returns
    -------
    ndarray, shape (..., 4)

    See Also
    --------
    angular_velocity_from_quaternion_rate : The inverse map.
    integrate_angular_velocity : Attitudes from angular velocities over time.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    At the identity, turning at 2 rad/s about z moves ``q`` along ``(0, 0, 0, 1)``
    (``q̇ = q ⊗ (0, ω) / 2``):

    >>> qdot = rt.quaternion_rate_from_angular_velocity(rt.identity_quaternion(), [0.0, 0.0, 2.0])
    >>> bool(np.allclose(qdot, [0.0, 0.0, 0.0, 1.0]))
    True
    """
    s = check_frame(frame)
    qa = as_float_array(q, "q", (4,), "quaternion")
    w = as_float_array(omega, "omega", (3,), "angular velocity")
    return 0.5 * _pure_product(qa, w, s)


def angular_velocity_from_quaternion_rate(
    q: ArrayLike, qdot: ArrayLike, frame: str = "body"
) -> F64:
    """Angular velocity of a unit quaternion moving at ``q̇``: ``2 q* ⊗ q̇`` or ``2 q̇ ⊗ q*``.

    Convention: scalar-first Hamilton quaternions; the body rate is the vector part of
    ``2 q* ⊗ q̇``, the world rate that of ``2 q̇ ⊗ q*`` (their scalar part, ``2 q·q̇``,
    vanishes for a unit ``q``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions.
    qdot : array_like, shape (..., 4)
        Their time derivatives; leading axes broadcast.
    frame : {"body", "world"}

    Returns
    -------
    ndarray, shape (..., 3)

    See Also
    --------
    quaternion_rate_from_angular_velocity : The inverse map.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt
    >>> q = rt.quaternion_from_euler([0.3, -0.2, 1.0], "ZYX")
    >>> qdot = rt.quaternion_rate_from_angular_velocity(q, [0.1, 0.2, 0.3])
    >>> np.round(rt.angular_velocity_from_quaternion_rate(q, qdot), 12)
    array([0.1, 0.2, 0.3])
    """
    s = check_frame(frame)
    qa = as_float_array(q, "q", (4,), "quaternion")
    d = as_float_array(qdot, "qdot", (4,), "quaternion rate")
    w, u = qa[..., :1], qa[..., 1:]
    dw, du = d[..., :1], d[..., 1:]
    # q* ⊗ d = (w dw + u·du, w du - dw u - u × du); d ⊗ q* = (.., w du - dw u + u × du)
    return 2.0 * (w * du - dw * u - s * np.cross(u, du))


def _elementary(axis: int, angle: F64) -> F64:
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros((*angle.shape, 3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    out[..., axis, axis] = 1.0
    out[..., i, i], out[..., j, j] = c, c
    out[..., i, j], out[..., j, i] = -s, s
    return out


def angular_velocity_from_euler_rates(
    angles: ArrayLike, rates: ArrayLike, seq: str = "ZYX", frame: str = "body"
) -> F64:
    """Angular velocity ``ω = E(angles) · rates`` of Euler angles changing at ``rates``.

    Convention: Euler sequences as in scipy (uppercase intrinsic, lowercase extrinsic, angles
    ordered as the letters); intrinsic ``"ZYX"`` is ``Rz(a) Ry(b) Rx(c)``. Built from the
    elementary rotations: for intrinsic ``"ABC"`` the body rate is
    ``R_C(c)ᵀ R_B(b)ᵀ e_A ȧ + R_C(c)ᵀ e_B ḃ + e_C ċ``; the world rate is ``R`` times it.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles (radians).
    rates : array_like, shape (..., 3)
        Their time derivatives (rad/s); leading axes broadcast.
    seq : str
        Euler sequence.
    frame : {"body", "world"}

    Returns
    -------
    ndarray, shape (..., 3)

    See Also
    --------
    angular_velocity_from_quaternion_rate : The same for a quaternion's rate.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Turning the yaw of ZYX angles at 0.5 rad/s, at zero pitch and roll, is a turn about z:

    >>> rt.angular_velocity_from_euler_rates([0.0, 0.0, 0.0], [0.5, 0.0, 0.0], "ZYX")
    array([0. , 0. , 0.5])

    At a pitch of 90° the yaw and roll rates act about the same body axis (gimbal lock):

    >>> locked = [0.0, np.pi / 2, 0.0]
    >>> w_yaw = rt.angular_velocity_from_euler_rates(locked, [1.0, 0.0, 0.0], "ZYX")
    >>> w_roll = rt.angular_velocity_from_euler_rates(locked, [0.0, 0.0, -1.0], "ZYX")
    >>> bool(np.allclose(w_yaw, w_roll))
    True
    """
    s = check_frame(frame)
    axes, intrinsic = parse_seq(seq)
    a = as_float_array(angles, "angles", (3,), "Euler angles")
    r = as_float_array(rates, "rates", (3,), "Euler angle rates")
    a, r = np.broadcast_arrays(a, r)
    if not intrinsic:  # extrinsic "abc" = intrinsic "CBA" with the angles reversed
        axes, a, r = axes[::-1], a[..., ::-1], r[..., ::-1]
    Ms = [_elementary(ax, a[..., n]) for n, ax in enumerate(axes)]
    e = np.eye(3)

    def tmul(M: F64, v: F64) -> F64:  # Mᵀ v, stacked
        return np.einsum("...ji,...j->...i", M, v)

    e = np.eye(3)
    body = (
        tmul(Ms[2], tmul(Ms[1], np.broadcast_to(e[axes[0]], r.shape))) * r[..., 0:1]
        + tmul(Ms[2], np.broadcast_to(e[axes[1]], r.shape)) * r[..., 1:2]
        + e[axes[2]] * r[..., 2:3]
    )
    if s == 1:
        return body
    R = Ms[0] @ Ms[1] @ Ms[2]
    return np.einsum("...ij,...j->...i", R, body)
