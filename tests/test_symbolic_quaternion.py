"""rotations.symbolic: the i, j, k rewriting system, the quaternion product and the sandwich."""

from __future__ import annotations

from itertools import product

import numpy as np
import pytest
import sympy as sp

import rotations
import rotations.symbolic as rs

N = 128
TOL = 1e-12


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(1843)


def _unit(rng: np.random.Generator, n: int = N) -> np.ndarray:
    return rotations.random_quaternion(n, rng)


def _general(rng: np.random.Generator, n: int = N) -> np.ndarray:
    return rng.normal(size=(n, 4)) * rng.uniform(0.2, 5.0, (n, 1))


def _same_rotation(a: np.ndarray, b: np.ndarray) -> None:
    sign = np.where(np.sum(a * b, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(a, sign * b, atol=TOL)


# --- the rewriting system -------------------------------------------------------------


def test_derived_products_of_distinct_basis_elements() -> None:
    i, j, k = rs.I, rs.J, rs.K
    expected = {"ij": k, "jk": i, "ki": j, "ji": -k, "kj": -i, "ik": -j}
    derived = {d.left + d.right: d.as_expr() for d in rs.derive_basis_products()}
    assert derived == expected
    for d in rs.derive_basis_products():
        assert d.steps[0].endswith("(known)") and len(d.steps) >= 3


def test_multiplication_table_and_essay_table() -> None:
    i, j, k = rs.I, rs.J, rs.K
    table = rs.multiplication_table()
    assert table == sp.Matrix([[-1, k, -j], [-k, -1, i], [j, -i, -1]])
    assert table[0, 1] == k and table[1, 0] == -k  # ij = k, ji = -k
    assert rs.ESSAY_MULTIPLICATION_TABLE[0, 1] == -k  # the essay's error
    diffs = rs.table_differences(table, rs.ESSAY_MULTIPLICATION_TABLE)
    assert {(r, c) for r, c, _, _ in diffs} == {
        ("i", "j"),
        ("j", "i"),
        ("j", "k"),
        ("k", "j"),
        ("i", "k"),
        ("k", "i"),
    }
    assert table.T == sp.Matrix(rs.ESSAY_MULTIPLICATION_TABLE)  # it is the transpose


def test_table_matches_numeric_product() -> None:
    basis = {"i": [0, 1, 0, 0], "j": [0, 0, 1, 0], "k": [0, 0, 0, 1]}
    for (a, qa), (b, qb) in product(basis.items(), repeat=2):
        symbolic = rs.components(rs.basis_product(a, b))
        numeric = rotations.quaternion_multiply(qa, qb)
        np.testing.assert_array_equal(np.array(symbolic, dtype=float).ravel(), numeric)


def test_basis_words_associate() -> None:
    letters = ("i", "j", "k")
    for a, b, c in product(letters, repeat=3):
        sign_ab, ab = rs.reduce_word((a, b))
        sign_bc, bc = rs.reduce_word((b, c))
        left = rs.reduce_word((*ab, c))
        right = rs.reduce_word((a, *bc))
        assert (sign_ab * left[0], left[1]) == (sign_bc * right[0], right[1])
    assert rs.reduce_word(("i", "j", "k")) == (-1, ())


def test_unreduced_product_has_sixteen_terms() -> None:
    expansion = rs.unreduced_product()
    assert len(expansion.args) == 16
    assert any(t.has(rs.I * rs.J) for t in expansion.args)


# --- the product ----------------------------------------------------------------------


def test_product_formula_matches_numeric(rng: np.random.Generator) -> None:
    p, q = rs.quaternion_symbols("p"), rs.quaternion_symbols("q")
    f = rs.lambdify_array(rs.product_formula(), p, q)
    a, b = _general(rng), _general(rng)
    np.testing.assert_allclose(f(a, b), rotations.quaternion_multiply(a, b), rtol=TOL, atol=TOL)


def test_product_identities() -> None:
    assert rs.associativity_defect() == sp.zeros(4, 1)
    assert rs.distributivity_defect() == sp.zeros(8, 1)
    p, q = rs.quaternion_symbols("p"), rs.quaternion_symbols("q")
    comm = rs.commutator()
    assert comm != sp.zeros(4, 1)  # not commutative
    cross = 2 * sp.Matrix(p[1:]).cross(sp.Matrix(q[1:]))
    assert sp.expand(comm - sp.Matrix([0, *cross])) == sp.zeros(4, 1)


def test_conjugate_norm_inverse(rng: np.random.Generator) -> None:
    q = rs.quaternion_symbols("q")
    qq, n2 = rs.norm_identity()
    assert sp.expand(qq - sp.Matrix([n2, 0, 0, 0])) == sp.zeros(4, 1)
    one = sp.Matrix([1, 0, 0, 0])
    assert sp.simplify(rs.multiply(q, rs.inverse(q)) - one) == sp.zeros(4, 1)
    assert sp.simplify(rs.multiply(rs.inverse(q), q) - one) == sp.zeros(4, 1)
    a = _general(rng)
    for sym, num in [
        (rs.conjugate(q), rotations.quaternion_conjugate),
        (rs.inverse(q), rotations.quaternion_inverse),
    ]:
        np.testing.assert_allclose(rs.lambdify_array(sym, q)(a), num(a), rtol=TOL, atol=TOL)
    np.testing.assert_allclose(
        np.sqrt(rs.lambdify_array(rs.norm_squared(q), q)(a)),
        rotations.quaternion_norm(a),
        rtol=TOL,
    )


# --- the sandwich ---------------------------------------------------------------------


def test_sandwich_is_pure_for_any_q(rng: np.random.Generator) -> None:
    q, v = rs.quaternion_symbols("q"), rs.vector_symbols("v")
    s = rs.sandwich()
    assert s[0] == 0  # expanded real part of q (0, v) q* vanishes without |q| = 1
    norm2 = rs.norm_squared(q)
    assert sp.expand(s[1:, 0] - norm2 * rs.matrix_from_quaternion(unit=False) * v) == sp.zeros(3, 1)
    s_inv = rs.sandwich(use_inverse=True)
    assert s_inv[0] == 0
    f = rs.lambdify_array(s_inv[1:, 0], q, v)
    a, vec = _general(rng), rng.normal(size=(N, 3))
    np.testing.assert_allclose(f(a, vec), rotations.rotate_vectors(a, vec), atol=1e-11)


def test_matrix_from_quaternion_matches_numeric(rng: np.random.Generator) -> None:
    q = rs.quaternion_symbols("q")
    unit, general = _unit(rng), _general(rng)
    f_unit = rs.lambdify_array(rs.matrix_from_quaternion(), q)
    f_any = rs.lambdify_array(rs.matrix_from_quaternion(unit=False), q)
    np.testing.assert_allclose(f_unit(unit), rotations.matrix_from_quaternion(unit), atol=TOL)
    np.testing.assert_allclose(f_any(general), rotations.matrix_from_quaternion(general), atol=TOL)
    np.testing.assert_allclose(f_unit(-unit), f_unit(unit), atol=TOL)  # double cover


def test_quaternion_matrices_are_rotations() -> None:
    q = rs.quaternion_symbols("q")
    unit = [rs.unit_constraint(q)]
    r = rs.matrix_from_quaternion()
    assert rs.orthogonality_defect(r, unit) == sp.zeros(3)
    assert rs.determinant(r, unit) == 1
    r_any = rs.matrix_from_quaternion(unit=False)
    assert rs.orthogonality_defect(r_any) == sp.zeros(3)
    assert rs.determinant(r_any) == 1
    # the unit form agrees with the general one on the unit sphere
    assert rs.reduce_matrix(r - r_any, unit) == sp.zeros(3)


def test_double_cover_and_half_angle() -> None:
    for_matrix, full_turn = rs.double_cover_defect()
    assert for_matrix == sp.zeros(3) and full_turn == sp.zeros(4, 1)
    phi = sp.Symbol("phi", real=True)
    assert rs.half_angle() == (sp.cos(2 * phi), 2 * phi)


def test_rodrigues(rng: np.random.Generator) -> None:
    assert rs.rodrigues_defect() == sp.zeros(3, 1)
    u, theta = rs.vector_symbols("u"), sp.Symbol("theta", real=True)
    axis = rng.normal(size=(N, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = rng.uniform(-2 * np.pi, 2 * np.pi, N)
    f = rs.lambdify_array(rs.rodrigues_matrix(), u, (theta,))
    np.testing.assert_allclose(
        f(axis, angle[:, None]), rotations.matrix_from_axis_angle(axis, angle), atol=TOL
    )
    r = rs.rodrigues_matrix()
    assert rs.orthogonality_defect(r, [rs.unit_constraint(u)]) == sp.zeros(3)
    assert rs.determinant(r, [rs.unit_constraint(u)]) == 1
    g = rs.lambdify_array(rs.axis_angle_quaternion(), u, (theta,))
    # the package returns the canonical one of ±q (w >= 0); the formula may give -q
    np.testing.assert_allclose(
        rotations.quaternion_canonical(g(axis, angle[:, None])),
        rotations.quaternion_from_axis_angle(axis, angle),
        atol=TOL,
    )
    h = rs.lambdify_array(rs.matrix_from_quaternion(rs.axis_angle_quaternion()), u, (theta,))
    np.testing.assert_allclose(h(axis, angle[:, None]), f(axis, angle[:, None]), atol=TOL)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy", "XZY", "zyx"])
def test_euler_quaternion_matches_numeric(seq: str, rng: np.random.Generator) -> None:
    f = rs.lambdify_array(rs.euler_quaternion(seq), rs.euler_symbols())
    angles = rng.uniform(-np.pi, np.pi, (N, 3))
    _same_rotation(f(angles), rotations.quaternion_from_euler(angles, seq))


def test_euler_quaternion_gives_euler_matrix() -> None:
    h = sp.symbols("h_1:4", real=True)
    doubled = [2 * x for x in h]
    lhs = rs.matrix_from_quaternion(rs.euler_quaternion("ZYX", doubled))
    assert rs.reduce_matrix(lhs - rs.euler_matrix("ZYX", doubled)) == sp.zeros(3)
