"""rotations.symbolic: operation counting and the operation-count table."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotations
import rotations.symbolic as rs

N = 128


def _row(method_start: str) -> dict:
    rows = [r for r in rs.operation_count_table() if r["method"].startswith(method_start)]
    assert len(rows) == 1, method_start
    return rows[0]


@pytest.mark.parametrize(
    ("expr", "expected"),
    [
        ("a - b", {"add": 1}),
        ("a + b + c", {"add": 2}),
        ("-a - b", {"add": 1, "neg": 1}),
        ("-a", {"neg": 1}),
        ("a*b*c", {"mul": 2}),
        ("2*a", {"scale": 1}),
        ("a/2", {"scale": 1}),
        ("a**2", {"mul": 1}),
        ("a/b", {"div": 1}),
        ("a/(b*c)", {"div": 1, "mul": 1}),
        ("1/sqrt(a)", {"div": 1, "sqrt": 1}),
        ("sin(a) + cos(a)", {"add": 1, "trig": 2}),
        ("atan2(a, b)", {"trig": 1}),
    ],
)
def test_count_rules(expr: str, expected: dict) -> None:
    counts = rs.count_operations(sp.sympify(expr))
    assert counts == {k: expected.get(k, 0) for k in rs.OPERATIONS}


def test_shared_subexpressions_counted_once() -> None:
    a, b, c = sp.symbols("a b c")
    assert rs.count_operations([a * b + c, a * b - c])["mul"] == 1


def test_published_counts_reproduced() -> None:
    def mul_add(r: dict) -> tuple[int, int]:
        return r["mul"], r["add"]

    assert mul_add(_row("quaternion product")) == (16, 12)
    assert mul_add(_row("3x3 matrix product")) == (27, 18)
    assert mul_add(_row("matrix-vector")) == (9, 6)
    assert mul_add(_row("two general Hamilton")) == (32, 24)
    naive = _row("quaternion sandwich")
    assert mul_add(naive) == (24, 17)
    fast = _row("t = 2 q_v x v")
    assert (fast["mul"], fast["add"], fast["scale"]) == (15, 12, 3)
    assert fast["add"] + fast["scale"] == 15  # Giesen: doublings counted as additions
    for r in rs.operation_count_table():
        assert set(rs.OPERATIONS) <= r.keys() and r["note"]
    assert _row("intrinsic ZYX, expanded")["trig"] == 6


def test_optimised_rotation_equals_sandwich() -> None:
    assert rs.optimised_rotation_defect() == sp.zeros(3, 1)
    steps, outputs = rs.optimised_rotation_program()
    q, v = rs.quaternion_symbols("q"), rs.vector_symbols("v")
    f = rs.lambdify_array(rs.program_outputs(steps, outputs), q, v)
    rng = np.random.default_rng(7)
    qs, vs = rotations.random_quaternion(N, rng), rng.normal(size=(N, 3))
    np.testing.assert_allclose(f(qs, vs), rotations.rotate_vectors(qs, vs), atol=1e-12)


def test_gram_schmidt_program_orthonormalises() -> None:
    steps, outputs = rs.gram_schmidt_program()
    r = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"r_{i}{j}", real=True))
    f = rs.lambdify_array(rs.program_outputs(steps, outputs), list(r))
    rng = np.random.default_rng(11)
    mats = rotations.matrix_from_quaternion(rotations.random_quaternion(N, rng))
    noisy = mats + 1e-3 * rng.normal(size=mats.shape)
    out = f(noisy.reshape(N, 9)).reshape(N, 3, 3).transpose(0, 2, 1)  # outputs are columns
    np.testing.assert_allclose(
        out.transpose(0, 2, 1) @ out, np.broadcast_to(np.eye(3), out.shape), atol=1e-12
    )
    np.testing.assert_allclose(np.linalg.det(out), 1.0, atol=1e-12)
    np.testing.assert_allclose(out, mats, atol=1e-2)


def test_one_vocabulary_for_the_counts() -> None:
    from rotations.symbolic.costs import COST_NAMES, operation_cost

    rows = rs.operation_count_table()
    names = [r["name"] for r in rows]
    assert len(set(names)) == len(names) == len(COST_NAMES)
    assert {(r["operation"], r["method"]) for r in rows} == set(COST_NAMES)
    two_full = operation_cost("two full Hamilton products")
    pure = operation_cost("sandwich with a pure vector (zero parts skipped)")
    assert (two_full["mul"], two_full["add"]) == (32, 24)
    assert (pure["mul"], pure["add"]) == (24, 17)
    assert operation_cost("quaternion product")["mul"] == 16
    with pytest.raises(ValueError, match="two full Hamilton products"):
        operation_cost("the literal two products")
