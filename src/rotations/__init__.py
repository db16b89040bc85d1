"""Vectorised, validated 3D rotations: quaternions, matrices, Euler angles, axis-angle.

Conventions (fixed throughout; stated once, as data, in :mod:`rotations.conventions`, which
the conventions card is generated from and ``tests/test_conventions.py`` checks):

* right-handed axes, radians;
* active rotations of column vectors, ``p' = R @ p``;
* Hamilton quaternions (``ij = k``) stored scalar-first ``(w, x, y, z)``;
  ``q`` and ``-q`` are the same rotation;
* Euler sequences as in ``scipy.spatial.transform.Rotation``: uppercase is
  intrinsic (``"ZYX"``), lowercase extrinsic (``"xyz"``), angles ordered as
  the letters.

Every function accepts array-likes, broadcasts over leading axes like a ufunc
and returns float64 arrays.  Bad input raises :class:`ValueError`.

Each batch operation is one compiled loop (numba, see ``rotations._jit``); a single
quaternion, vector or Euler triple given as a float64 array takes a shorter path to the same
formula.  Conversions *to* a quaternion (``quaternion_from_*``) return the canonical one of
``±q`` (:data:`rotations.conventions.CANONICAL_SIGN`: ``w > 0``; at ``w == 0`` ``w`` is
``+0.0`` and the first non-zero of ``x, y, z`` positive); the algebra (products, inverses,
normalisation, slerp) keeps the algebraic sign.

Importing this package imports numpy and numba (with llvmlite; when scipy is installed,
numba also loads parts of it: its version check and scipy.linalg's LAPACK bindings).  It
loads the compiled kernels from numba's on-disk cache, or compiles them on the first import
after a change (several seconds).  It never imports scipy.spatial, sympy, numpy-quaternion or
a plotting library.
"""

from ._alignment import align_vectors, quaternion_from_two_vectors
from ._averaging import geodesic_mean_quaternion, mean_quaternion
from ._axis_angle import (
    axis_angle_from_matrix,
    axis_angle_from_quaternion,
    matrix_from_axis_angle,
    matrix_from_rotation_vector,
    quaternion_from_axis_angle,
    quaternion_from_rotation_vector,
    rotation_vector_from_matrix,
    rotation_vector_from_quaternion,
)
from ._cayley import CAYLEY_TRACE_TOL, SKEW_RTOL, cayley_from_matrix, matrix_from_cayley
from ._euler import (
    LOCK_TOL,
    euler_from_matrix,
    euler_from_quaternion,
    matrix_from_euler,
    quaternion_from_euler,
)
from ._gibbs import GIBBS_W_TOL, gibbs_from_quaternion, quaternion_from_gibbs
from ._interpolation import euler_lerp, matrix_lerp, nlerp, slerp
from ._kinematics import (
    angular_velocity_from_euler_rates,
    angular_velocity_from_quaternion_rate,
    integrate_angular_velocity,
    quaternion_rate_from_angular_velocity,
)
from ._matrix import (
    ROTATION_ATOL,
    elementary_matrix,
    identity_matrix,
    is_rotation_matrix,
    matrix_from_quaternion,
    nearest_rotation_matrix,
    quaternion_from_matrix,
)
from ._mrp import mrp_from_quaternion, mrp_shadow, quaternion_from_mrp
from ._quaternion import (
    compose_quaternions,
    identity_quaternion,
    quaternion_angle_distance,
    quaternion_canonical,
    quaternion_conjugate,
    quaternion_inverse,
    quaternion_multiply,
    quaternion_norm,
    quaternion_normalize,
    rotate_vectors,
)
from ._quaternion_exp import quaternion_exp, quaternion_log, quaternion_power
from ._random import random_quaternion, random_rotation_matrix
from ._so3 import (
    hat,
    left_jacobian,
    left_jacobian_inverse,
    right_jacobian,
    right_jacobian_inverse,
    vee,
)
from ._swing_twist import swing_twist
from ._validation import GimbalLockWarning

__all__ = [
    "CAYLEY_TRACE_TOL",
    "GIBBS_W_TOL",
    "LOCK_TOL",
    "ROTATION_ATOL",
    "SKEW_RTOL",
    "GimbalLockWarning",
    "align_vectors",
    "angular_velocity_from_euler_rates",
    "angular_velocity_from_quaternion_rate",
    "axis_angle_from_matrix",
    "axis_angle_from_quaternion",
    "cayley_from_matrix",
    "compose_quaternions",
    "elementary_matrix",
    "euler_from_matrix",
    "euler_from_quaternion",
    "euler_lerp",
    "geodesic_mean_quaternion",
    "gibbs_from_quaternion",
    "hat",
    "identity_matrix",
    "identity_quaternion",
    "integrate_angular_velocity",
    "is_rotation_matrix",
    "left_jacobian",
    "left_jacobian_inverse",
    "matrix_from_axis_angle",
    "matrix_from_cayley",
    "matrix_from_euler",
    "matrix_from_quaternion",
    "matrix_from_rotation_vector",
    "matrix_lerp",
    "mean_quaternion",
    "mrp_from_quaternion",
    "mrp_shadow",
    "nearest_rotation_matrix",
    "nlerp",
    "quaternion_angle_distance",
    "quaternion_canonical",
    "quaternion_conjugate",
    "quaternion_exp",
    "quaternion_from_axis_angle",
    "quaternion_from_euler",
    "quaternion_from_gibbs",
    "quaternion_from_matrix",
    "quaternion_from_mrp",
    "quaternion_from_rotation_vector",
    "quaternion_from_two_vectors",
    "quaternion_inverse",
    "quaternion_log",
    "quaternion_multiply",
    "quaternion_norm",
    "quaternion_normalize",
    "quaternion_power",
    "quaternion_rate_from_angular_velocity",
    "random_quaternion",
    "random_rotation_matrix",
    "right_jacobian",
    "right_jacobian_inverse",
    "rotate_vectors",
    "rotation_vector_from_matrix",
    "rotation_vector_from_quaternion",
    "slerp",
    "swing_twist",
    "vee",
]
