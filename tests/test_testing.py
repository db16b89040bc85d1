"""rotations.testing: the sign-blind rotation comparison and the derivation-vs-code check."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotations as rt
from rotations import symbolic as rs
from rotations.testing import assert_agrees, assert_same_rotation, rotation_error


def test_same_rotation_is_sign_blind_and_norm_blind():
    q = rt.random_quaternion(50, np.random.default_rng(1))
    signs = np.where(np.arange(50) % 2, -1.0, 1.0)[:, None]
    assert_same_rotation(q, 3.0 * signs * q, atol=1e-15)
    assert rotation_error(q, -q) == 0.0


def test_same_rotation_names_the_worst_index():
    q = rt.random_quaternion((4, 5), np.random.default_rng(2))
    other = q.copy()
    turn = rt.quaternion_from_axis_angle([1, 0, 0], [1e-3, 1e-6])
    other[2, 3] = rt.quaternion_multiply(other[2, 3], turn[0])
    other[1, 1] = rt.quaternion_multiply(other[1, 1], turn[1])
    with pytest.raises(AssertionError, match=r"at index \(2, 3\)"):
        assert_same_rotation(q, other, atol=1e-9)
    assert_same_rotation(q, other, atol=1e-3)


def test_same_rotation_accepts_matrices_and_mixed():
    q = rt.random_quaternion(20, np.random.default_rng(3))
    R = rt.matrix_from_quaternion(q)
    assert_same_rotation(R, R + 1e-13, atol=1e-12)
    assert_same_rotation(-q, R, atol=1e-15)
    with pytest.raises(AssertionError, match="not the same rotation"):
        assert_same_rotation(R, np.swapaxes(R, -1, -2))
    assert rotation_error(R, R + 2e-3) == pytest.approx(2e-3)


@pytest.mark.parametrize(
    ("p", "q", "match"),
    [
        (np.zeros(4), np.array([1.0, 0, 0, 0]), "p: quaternion must be non-zero"),
        (np.ones(3), np.ones(3), r"quaternions of shape \(\.\.\., 4\) or rotation matrices"),
        (np.ones((3, 4)), np.ones((2, 4)), "leading shape"),
    ],
)
def test_same_rotation_rejects_bad_input(p, q, match):
    with pytest.raises(ValueError, match=match):
        assert_same_rotation(p, q)


def test_agrees_passes_on_the_derivation_and_reports_the_error():
    theta = sp.Symbol("theta", real=True)
    res = assert_agrees(rs.elementary_matrix("x", theta), [theta],
                        lambda x: rt.elementary_matrix("x", x[:, 0]), n=150, seed=4)  # fmt: skip
    assert res.n == 150 and 0 <= res.max_error <= 1e-12 and 0 <= res.worst < 150


def test_agrees_names_the_worst_point():
    theta = sp.Symbol("theta", real=True)
    # A wrong reference, off only where theta > 3.1 and more so further out: the worst point
    # (the last) is found and named.
    pts = np.linspace(-3.2, 3.2, 101)

    def wrong(x):
        return rt.elementary_matrix("z", x[:, 0] + 1e-5 * np.maximum(x[:, 0] - 3.1, 0.0))

    with pytest.raises(AssertionError, match=r"at point 100 of 101 .*theta = 3\.2"):
        assert_agrees(rs.elementary_matrix("z", theta), [theta], wrong, n=101, points=pts)


def test_agrees_groups_sign_blind_and_relative():
    q_sym, v_sym = rs.quaternion_symbols("q"), rs.vector_symbols("v")
    product = rs.multiply(list(q_sym), [0, *v_sym])
    rng_pts = (rt.random_quaternion(120, np.random.default_rng(5)),
               np.random.default_rng(6).normal(size=(120, 3)))  # fmt: skip
    res = assert_agrees(product, [q_sym, v_sym],
                        lambda q, v: rt.quaternion_multiply(q, np.c_[np.zeros(len(v)), v]),
                        n=120, points=rng_pts)  # fmt: skip
    assert res.max_error < 1e-12
    with pytest.raises(AssertionError):
        assert_agrees(product, [q_sym, v_sym],
                      lambda q, v: -rt.quaternion_multiply(q, np.c_[np.zeros(len(v)), v]),
                      n=120, points=rng_pts)  # fmt: skip
    assert_agrees(product, [q_sym, v_sym],
                  lambda q, v: -rt.quaternion_multiply(q, np.c_[np.zeros(len(v)), v]),
                  n=120, points=rng_pts, sign_blind=True)  # fmt: skip
    x = sp.Symbol("x", real=True)
    assert_agrees(1e6 * x, [x], lambda a: 1e6 * a[:, 0] * (1 + 1e-13), relative=True)
    with pytest.raises(AssertionError):
        assert_agrees(1e6 * x, [x], lambda a: 1e6 * a[:, 0] * (1 + 1e-13))


def test_agrees_points_are_seeded():
    x = sp.Symbol("x", real=True)
    seen = []

    def record(a):
        seen.append(a.copy())
        return np.sin(a[:, 0])

    assert_agrees(sp.sin(x), [x], record, seed=7)
    assert_agrees(sp.sin(x), [x], record, seed=7)
    assert_agrees(sp.sin(x), [x], record, seed=8)
    assert np.array_equal(seen[0], seen[1]) and not np.array_equal(seen[0], seen[2])
    assert len(seen[0]) == 100


def test_agrees_never_passes_a_nan():
    x = sp.Symbol("x", real=True)
    with pytest.raises(AssertionError, match="error inf"):
        assert_agrees(x, [x], lambda a: np.full(len(a), np.nan))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"n": 0}, "n must be a positive int"),
        ({"n": 5, "points": np.zeros((4, 1))}, r"points must have shape \(5, 1\)"),
    ],
)
def test_agrees_rejects_bad_arguments(kwargs, match):
    x = sp.Symbol("x", real=True)
    with pytest.raises(ValueError, match=match):
        assert_agrees(x, [x], lambda a: a[:, 0], **kwargs)


def test_agrees_rejects_a_reference_of_the_wrong_shape():
    x = sp.Symbol("x", real=True)
    with pytest.raises(ValueError, match="reference must return shape"):
        assert_agrees(sp.Matrix([x, x]), [x], lambda a: np.zeros((len(a), 3)))
