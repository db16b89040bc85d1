"""Operation counts of the derived formulas, for the comparison chapter.

Every count below is produced by :mod:`.opcount` from an expression this package
derived (or, for the two hand-optimised algorithms, from a straight-line program
that :func:`optimised_rotation_defect` / the tests prove equal to the derived
formula).  See :mod:`.opcount` for exactly what is counted; the ``published`` field
quotes the usual textbook figure where there is one and ``note`` says how the two
relate.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .euler import euler_matrix, euler_quaternion
from .identities import reduce_matrix
from .opcount import count_operations, count_program, program_outputs
from .quaternion import conjugate, multiply, norm_squared, product_formula, pure, quaternion_symbols
from .quaternion import vector_symbols as _vec
from .rotation import (
    axis_angle_quaternion,
    matrix_from_quaternion,
    rodrigues_matrix,
    sandwich,
    unit_constraint,
)

__all__ = [
    "COST_NAMES",
    "gram_schmidt_program",
    "operation_cost",
    "operation_count_table",
    "optimised_rotation_defect",
    "optimised_rotation_program",
]

Program = list[tuple[sp.Symbol, sp.Expr]]


def _cross(a: sp.Matrix, b: sp.Matrix) -> list[sp.Expr]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def optimised_rotation_program() -> tuple[Program, list[sp.Symbol]]:
    """``t = 2 q_v × v``, ``v' = v + w t + q_v × t`` as a straight-line program (unit q).

    Returns
    -------
    tuple
        ``(steps, outputs)``: assignments in the symbols ``q_*``, ``v_*`` and the three
        output symbols.  Equal to ``q v q*`` for ``|q| = 1`` (:func:`optimised_rotation_defect`).
    """
    q, v = quaternion_symbols("q"), _vec("v")
    qv = sp.Matrix(q[1:])
    c, t, out = _vec("c"), _vec("t"), _vec("r")
    steps: Program = list(zip(c, _cross(qv, v), strict=True))
    steps += [(t[n], 2 * c[n]) for n in range(3)]
    cross_t = _vec("s")
    steps += list(zip(cross_t, _cross(qv, t), strict=True))
    steps += [(out[n], v[n] + q[0] * t[n] + cross_t[n]) for n in range(3)]
    return steps, list(out)


def optimised_rotation_defect() -> sp.Matrix:
    """Optimised program minus the vector part of ``q v q*``, reduced modulo ``|q| = 1`` (zero).

    Returns
    -------
    sympy.Matrix
        3x1 zero vector.
    """
    steps, outputs = optimised_rotation_program()
    q = quaternion_symbols("q")
    return reduce_matrix(program_outputs(steps, outputs) - sandwich(q)[1:, 0], [unit_constraint(q)])


def gram_schmidt_program() -> tuple[Program, list[sp.Symbol]]:
    """Re-orthonormalise a 3x3 matrix: normalise column 1, Gram–Schmidt column 2, cross product.

    Returns
    -------
    tuple
        ``(steps, outputs)`` in the symbols ``r_00 .. r_22`` (row, column).
    """
    r = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"r_{i}{j}", real=True))
    a, b = r[:, 0], r[:, 1]
    n1, s1, d, n2, s2 = sp.symbols("n_1 s_1 d n_2 s_2", real=True)
    e1, bp, e2, e3 = _vec("e1"), _vec("bp"), _vec("e2"), _vec("e3")
    steps: Program = [(n1, a.dot(a)), (s1, 1 / sp.sqrt(n1))]
    steps += [(e1[m], a[m] * s1) for m in range(3)]
    steps += [(d, e1.dot(b))]
    steps += [(bp[m], b[m] - d * e1[m]) for m in range(3)]
    steps += [(n2, bp.dot(bp)), (s2, 1 / sp.sqrt(n2))]
    steps += [(e2[m], bp[m] * s2) for m in range(3)]
    steps += list(zip(e3, _cross(e1, e2), strict=True))
    return steps, [*e1, *e2, *e3]


#: The reader-facing name of each row of :func:`operation_count_table`, keyed by
#: ``(operation, method)``: the one vocabulary every chapter uses for these counts.
COST_NAMES: dict[tuple[str, str], str] = {
    ("compose two rotations", "quaternion product p q (derived)"): "quaternion product",
    ("compose two rotations", "3x3 matrix product A B"): "matrix product",
    ("rotate one vector", "matrix-vector R v"): "matrix times vector",
    (
        "rotate one vector",
        "quaternion sandwich q (0,v) q*, two Hamilton products",
    ): "sandwich with a pure vector (zero parts skipped)",
    ("rotate one vector", "two general Hamilton products q p q*"): "two full Hamilton products",
    (
        "rotate one vector",
        "t = 2 q_v x v; v' = v + w t + q_v x t (unit q)",
    ): "cross-product form of the sandwich",
    (
        "quaternion to matrix",
        "unit q, diagonal 1 - 2(y^2 + z^2) (derived)",
    ): "unit quaternion to matrix",
    (
        "quaternion to matrix",
        "any nonzero q: q e_n q* / |q|^2 (derived)",
    ): "any non-zero quaternion to matrix",
    ("Euler to matrix", "intrinsic ZYX, expanded product of R_z R_y R_x"): "ZYX angles to matrix",
    (
        "Euler to quaternion",
        "intrinsic ZYX, product of three elementary quaternions",
    ): "ZYX angles to quaternion",
    ("axis-angle to quaternion", "(cos(theta/2), sin(theta/2) u)"): "axis-angle to quaternion",
    ("axis-angle to matrix", "Rodrigues I cos + [u]x sin + u u^T (1 - cos)"): "Rodrigues' matrix",
    ("renormalise", "quaternion q / sqrt(|q|^2)"): "quaternion renormalisation",
    (
        "renormalise",
        "matrix: Gram-Schmidt on two columns + cross product",
    ): "matrix re-orthonormalisation (Gram-Schmidt)",
}


def _row(operation: str, method: str, counts: dict[str, int], published: str, note: str) -> dict:
    return {
        "operation": operation,
        "method": method,
        "name": COST_NAMES[(operation, method)],
        **counts,
        "published": published,
        "note": note,
    }


@cache
def _table() -> tuple[tuple[tuple[str, object], ...], ...]:
    q, p, v = quaternion_symbols("q"), quaternion_symbols("p"), _vec("v")
    a = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"a_{i}{j}"))
    b = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"b_{i}{j}"))
    naive_pure = multiply(multiply(q, pure(v)), conjugate(q))[1:, 0]
    naive_general = multiply(multiply(q, p), conjugate(q))
    theta = sp.Symbol("theta", real=True)
    rows = [
        _row(
            "compose two rotations",
            "quaternion product p q (derived)",
            count_operations(product_formula()),
            "16 mul, 12 add",
            "matches: 4 products and 3 sums per component",
        ),
        _row(
            "compose two rotations",
            "3x3 matrix product A B",
            count_operations(a * b),
            "27 mul, 18 add",
            "matches: 3 products and 2 sums per entry",
        ),
        _row(
            "rotate one vector",
            "matrix-vector R v",
            count_operations(a * v),
            "9 mul, 6 add",
            "matches",
        ),
        _row(
            "rotate one vector",
            "quaternion sandwich q (0,v) q*, two Hamilton products",
            count_operations(naive_pure),
            "2 x (16 mul, 12 add) = 32 mul, 24 add",
            "exploits the zero real part of (0,v) and drops the (zero) real part of the "
            "result; the fully general row below is the 32/24 figure",
        ),
        _row(
            "rotate one vector",
            "two general Hamilton products q p q*",
            count_operations(naive_general),
            "32 mul, 24 add",
            "matches",
        ),
        _row(
            "rotate one vector",
            "t = 2 q_v x v; v' = v + w t + q_v x t (unit q)",
            count_program(optimised_rotation_program()[0]),
            "15 mul, 15 add",
            "Giesen's 15 adds count the three doublings 2*c as c + c; here they are "
            "the 3 'scale' operations: 15 mul + 12 add + 3 scale",
        ),
        _row(
            "quaternion to matrix",
            "unit q, diagonal 1 - 2(y^2 + z^2) (derived)",
            count_operations(matrix_from_quaternion()),
            "-",
            "no single canonical figure; pre-doubling x, y, z (x2 = 2x, then x*x2, "
            "x*y2, ...) would need 3 scalings instead of 9",
        ),
        _row(
            "quaternion to matrix",
            "any nonzero q: q e_n q* / |q|^2 (derived)",
            count_operations(matrix_from_quaternion(unit=False)),
            "-",
            "includes forming |q|^2 and one division",
        ),
        _row(
            "Euler to matrix",
            "intrinsic ZYX, expanded product of R_z R_y R_x",
            count_operations(euler_matrix("ZYX")),
            "-",
            "6 trigonometric calls are the irreducible part; the matrix products were "
            "expanded and cse'd by sympy",
        ),
        _row(
            "Euler to quaternion",
            "intrinsic ZYX, product of three elementary quaternions",
            count_operations(euler_quaternion("ZYX")),
            "-",
            "includes the three halvings theta/2 (scale) and 6 half-angle trig calls",
        ),
        _row(
            "axis-angle to quaternion",
            "(cos(theta/2), sin(theta/2) u)",
            count_operations(axis_angle_quaternion(None, theta)),
            "-",
            "unit axis assumed",
        ),
        _row(
            "axis-angle to matrix",
            "Rodrigues I cos + [u]x sin + u u^T (1 - cos)",
            count_operations(rodrigues_matrix()),
            "-",
            "unit axis assumed",
        ),
        _row(
            "renormalise",
            "quaternion q / sqrt(|q|^2)",
            count_operations(q / sp.sqrt(norm_squared(q))),
            "-",
            "one reciprocal square root (sqrt + div) then 4 multiplications",
        ),
        _row(
            "renormalise",
            "matrix: Gram-Schmidt on two columns + cross product",
            count_program(gram_schmidt_program()[0]),
            "-",
            "two reciprocal square roots",
        ),
    ]
    return tuple(tuple(r.items()) for r in rows)


def operation_count_table() -> list[dict]:
    """Operation counts of the derived formulas, one dict per (operation, method).

    Counting rules: see :mod:`.opcount` (``mul`` excludes multiplications by constants,
    which are ``scale``; ``a − b`` is one ``add``; a product of n factors is n − 1
    ``mul``).

    Returns
    -------
    list of dict
        Keys ``operation``, ``method``, ``name`` (from :data:`COST_NAMES`), the counts
        (``mul``, ``add``, ``scale``, ``neg``, ``div``, ``sqrt``, ``trig``, ``other``),
        ``published`` and ``note``.
    """
    return [dict(r) for r in _table()]


def operation_cost(name: str) -> dict:
    """The row of :func:`operation_count_table` with the given reader-facing ``name``.

    Parameters
    ----------
    name : str
        One of the values of :data:`COST_NAMES`, e.g. ``"two full Hamilton products"``.

    Returns
    -------
    dict
        That row (a copy).

    Raises
    ------
    ValueError
        If ``name`` is not one of the names.
    """
    for row in operation_count_table():
        if row["name"] == name:
            return row
    raise ValueError(f"name must be one of {sorted(COST_NAMES.values())}, got {name!r}")
