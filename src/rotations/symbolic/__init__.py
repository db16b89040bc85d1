"""Symbolic (sympy) derivations behind the ``rotations`` package.

Import explicitly: ``import rotations.symbolic`` (``import rotations`` never imports
sympy).  Everything here *derives* its formulas — R_x, R_y, R_z from where the basis
vectors land, Euler matrices as products, the quaternion product from
i² = j² = k² = ijk = −1 via a rewriting system, the rotation matrix from ``q v q*`` —
and returns sympy objects suitable for ``sympy.latex``, plus numpy functions
via :func:`lambdify_array`.

Conventions: right-handed axes; active rotations of column vectors (``R @ p``);
radians; Hamilton quaternions (ij = k) stored scalar first ``(w, x, y, z)``; ``q`` and
``−q`` are the same rotation; Euler sequences as scipy (uppercase intrinsic, lowercase
extrinsic, angles ordered as the letters; intrinsic ``"ZYX"`` with ``(a, b, c)`` is
``R_z(a) R_y(b) R_x(c)``, extrinsic ``"xyz"`` is ``R_z(c) R_y(b) R_x(a)``).

Modules: ``elementary`` (R_x, R_y, R_z), ``euler`` (Euler products),
``gimbal`` (gimbal lock, Jacobian rank), ``algebra`` (i, j, k rewriting),
``quaternion`` (product, conjugate, inverse), ``rotation`` (sandwich,
Rodrigues, quaternion → matrix, half angle, double cover), ``identities``
(exact zero tests, orthogonality, determinant), ``opcount`` and ``costs``
(operation counts), ``numeric`` (lambdify), ``slerp_nlerp`` (slerp and nlerp on the 3-sphere).
"""

from .algebra import (
    BASIS,
    ESSAY_MULTIPLICATION_TABLE,
    Derivation,
    I,
    J,
    K,
    basis_product,
    components,
    derive_basis_products,
    multiplication_table,
    quaternion_expression,
    reduce_word,
    table_differences,
)
from .costs import (
    gram_schmidt_program,
    operation_count_table,
    optimised_rotation_defect,
    optimised_rotation_program,
)
from .elementary import AXES, axis_index, basis_images, elementary_matrix, rotate_in_plane
from .euler import (
    EULER_SEQUENCES,
    elementary_quaternion,
    essay_symbols,
    essay_zyx_matrix,
    euler_matrix,
    euler_quaternion,
    euler_symbols,
    parse_sequence,
)
from .gimbal import (
    euler_jacobian,
    euler_jacobian_rank,
    euler_rate_determinant,
    euler_rate_matrix,
    gimbal_lock_matrix,
    vee,
)
from .identities import determinant, orthogonality_defect, reduce_identity, reduce_matrix
from .numeric import lambdify_array
from .opcount import OPERATIONS, count_operations, count_program, program_outputs
from .quaternion import (
    associativity_defect,
    commutator,
    conjugate,
    distributivity_defect,
    inverse,
    multiply,
    norm_squared,
    product_formula,
    pure,
    quaternion_symbols,
    unreduced_product,
    vector_symbols,
)
from .rotation import (
    axis_angle_quaternion,
    double_cover_defect,
    half_angle,
    matrix_from_quaternion,
    norm_identity,
    rodrigues_defect,
    rodrigues_matrix,
    rodrigues_rotation,
    sandwich,
    unit_constraint,
)
from .slerp_nlerp import (
    SlerpDerivation,
    nlerp_angle_rate,
    slerp_derivation,
    slerp_weight_defects,
)

__all__ = [
    "AXES",
    "BASIS",
    "ESSAY_MULTIPLICATION_TABLE",
    "EULER_SEQUENCES",
    "OPERATIONS",
    "Derivation",
    "I",
    "J",
    "K",
    "SlerpDerivation",
    "associativity_defect",
    "axis_angle_quaternion",
    "axis_index",
    "basis_images",
    "basis_product",
    "commutator",
    "components",
    "conjugate",
    "count_operations",
    "count_program",
    "derive_basis_products",
    "determinant",
    "distributivity_defect",
    "double_cover_defect",
    "elementary_matrix",
    "elementary_quaternion",
    "essay_symbols",
    "essay_zyx_matrix",
    "euler_jacobian",
    "euler_jacobian_rank",
    "euler_matrix",
    "euler_quaternion",
    "euler_rate_determinant",
    "euler_rate_matrix",
    "euler_symbols",
    "gimbal_lock_matrix",
    "gram_schmidt_program",
    "half_angle",
    "inverse",
    "lambdify_array",
    "matrix_from_quaternion",
    "multiplication_table",
    "multiply",
    "nlerp_angle_rate",
    "norm_identity",
    "norm_squared",
    "operation_count_table",
    "optimised_rotation_defect",
    "optimised_rotation_program",
    "orthogonality_defect",
    "parse_sequence",
    "product_formula",
    "program_outputs",
    "pure",
    "quaternion_expression",
    "quaternion_symbols",
    "reduce_identity",
    "reduce_matrix",
    "reduce_word",
    "rodrigues_defect",
    "rodrigues_matrix",
    "rodrigues_rotation",
    "rotate_in_plane",
    "sandwich",
    "slerp_derivation",
    "slerp_weight_defects",
    "table_differences",
    "unit_constraint",
    "unreduced_product",
    "vector_symbols",
    "vee",
]

# Squad's C¹ condition and the cumulative B-spline basis (the chapter on splines).
from .splines import (
    CumulativeBasis,
    SquadC1,
    cumulative_bspline_basis_uniform,
    squad_c1_solution,
)

__all__ += [
    "CumulativeBasis",
    "SquadC1",
    "cumulative_bspline_basis_uniform",
    "squad_c1_solution",
]
