"""Swing-twist decomposition of a rotation about a given axis.

Convention: Hamilton quaternions stored scalar-first ``(w, x, y, z)``, active rotations;
``q = swing ⊗ twist``, so the twist (about the axis, in the body) acts first and the swing
(about an axis perpendicular to it) second.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as K
from ._validation import as_float_array, broadcast_flat

F64 = NDArray[np.float64]

__all__ = ["swing_twist"]


def swing_twist(q: ArrayLike, axis: ArrayLike) -> tuple[F64, F64]:
    """Split rotations into a twist about ``axis`` and a swing about an axis perpendicular to it.

    With ``q = (w, v)`` normalised and ``n`` the unit axis, the twist is the projection
    ``(w, (v·n) n)`` normalised, with its sign chosen so that its scalar part is ``>= 0``, and
    its vector part along ``+n`` when the scalar part is 0 (so the twist angle
    ``2 atan2(twist_vec · n, twist_w)`` is in ``(−π, π]``: a half twist is ``+π``, never ``−π``),
    and the swing is ``q ⊗ twist*``. Then

    * ``quaternion_multiply(swing, twist) == q`` (exactly the given sign of ``q``);
    * the twist's vector part is parallel to ``n``;
    * the swing's vector part is perpendicular to ``n``: the swing moves ``n`` along the
      shortest arc, ``swing = quaternion_from_two_vectors(n, rotate_vectors(q, n))`` up to sign.

    Singular case: if ``w = v·n = 0``, ``q`` is a half turn (a swing of exactly π) about an axis
    perpendicular to ``n``; every twist then fits, with a matching swing. The function returns
    the identity twist and ``swing = q``. Near it the split is ill-conditioned: a tiny change of
    ``q`` can change the twist by a large angle.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero quaternions (normalised internally).
    axis : array_like, shape (..., 3)
        Non-zero twist axes, in the frame ``q`` acts on (the body axis before the rotation);
        leading axes broadcast with those of ``q``.

    Returns
    -------
    swing : ndarray, shape (..., 4)
        Unit quaternions whose axes are perpendicular to ``axis``.
    twist : ndarray, shape (..., 4)
        Unit quaternions about ``axis``, scalar part ``>= 0``.

    Raises
    ------
    ValueError
        Zero quaternion or axis, NaN/inf, wrong trailing shapes, non-broadcastable leading shapes.

    See Also
    --------
    quaternion_from_two_vectors : The swing is the shortest arc that moves the axis.

    Examples
    --------
    >>> import numpy as np
    >>> import rotations as rt

    Yaw followed by pitch splits into the yaw (the twist about z) and the pitch:

    >>> q = rt.quaternion_from_euler([0.5, 0.3, 0.0], "ZYX")
    >>> swing, twist = rt.swing_twist(q, [0.0, 0.0, 1.0])
    >>> bool(np.allclose(rt.quaternion_multiply(swing, twist), q))
    True
    >>> round(float(rt.quaternion_angle_distance(twist, rt.identity_quaternion())), 12)
    0.5
    """
    from . import _estimation_kernels as E

    qa = as_float_array(q, "q", (4,), "quaternion")
    na = as_float_array(axis, "axis", (3,), "twist axis")
    shape, (qf, nf) = broadcast_flat([(qa, 1, "q"), (na, 1, "axis")])
    swing, twist = E.swing_twist(K.normalize(qf, "q"), K.normalize(nf, "axis", "twist axis"))
    return swing.reshape((*shape, 4)), twist.reshape((*shape, 4))
