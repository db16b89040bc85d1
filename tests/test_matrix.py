"""Rotation matrices: conventions, Shepperd extraction, validation, nearest rotation."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import mat_error, quaternion_batch, quaternions
from hypothesis import given

import rotations as rt
from rotations.testing import assert_same_rotation


def test_elementary_matrices_right_handed() -> None:
    x, y, z = np.eye(3)
    np.testing.assert_allclose(rt.elementary_matrix("z", np.pi / 2) @ x, y, atol=1e-16)
    np.testing.assert_allclose(rt.elementary_matrix("x", np.pi / 2) @ y, z, atol=1e-16)
    np.testing.assert_allclose(rt.elementary_matrix("y", np.pi / 2) @ z, x, atol=1e-16)
    c, s = np.cos(0.3), np.sin(0.3)
    np.testing.assert_allclose(rt.elementary_matrix("x", 0.3), [[1, 0, 0], [0, c, -s], [0, s, c]])
    np.testing.assert_allclose(rt.elementary_matrix("y", 0.3), [[c, 0, s], [0, 1, 0], [-s, 0, c]])
    np.testing.assert_allclose(rt.elementary_matrix("z", 0.3), [[c, -s, 0], [s, c, 0], [0, 0, 1]])
    assert rt.elementary_matrix("z", np.zeros((4, 2))).shape == (4, 2, 3, 3)


def test_elementary_matches_quaternion() -> None:
    for i, ax in enumerate("xyz"):
        for ang in (0.0, 0.4, np.pi, -2.0, 7.5):
            q = rt.quaternion_from_axis_angle(np.eye(3)[i], ang)
            assert mat_error(rt.elementary_matrix(ax, ang), rt.matrix_from_quaternion(q)) < 1e-15


@given(quaternions(), quaternions())
def test_matrix_of_product_is_product_of_matrices(p: np.ndarray, q: np.ndarray) -> None:
    lhs = rt.matrix_from_quaternion(rt.quaternion_multiply(p, q))
    rhs = rt.matrix_from_quaternion(p) @ rt.matrix_from_quaternion(q)
    assert mat_error(lhs, rhs) < 1e-14


@given(quaternions())
def test_matrix_is_rotation_and_sign_invariant(q: np.ndarray) -> None:
    R = rt.matrix_from_quaternion(q)
    assert mat_error(R.T @ R, np.eye(3)) < 1e-15
    assert abs(np.linalg.det(R) - 1) < 1e-14
    assert mat_error(rt.matrix_from_quaternion(-q), R) == 0.0


@given(quaternions())
def test_quaternion_matrix_round_trips(q: np.ndarray) -> None:
    R = rt.matrix_from_quaternion(q)
    q2 = rt.quaternion_from_matrix(R)
    assert q2[0] >= 0
    assert abs(np.linalg.norm(q2) - 1) < 1e-15
    assert_same_rotation(q2, q, atol=1e-12)
    assert mat_error(rt.matrix_from_quaternion(q2), R) < 1e-12


def test_shepperd_exact_at_180_degrees_and_identity() -> None:
    for R, q in [
        (np.eye(3), [1, 0, 0, 0]),
        (np.diag([1.0, -1, -1]), [0, 1, 0, 0]),
        (np.diag([-1.0, 1, -1]), [0, 0, 1, 0]),
        (np.diag([-1.0, -1, 1]), [0, 0, 0, 1]),
    ]:
        np.testing.assert_array_equal(rt.quaternion_from_matrix(R), q)
    # 180° about a random axis
    n = np.array([0.3, -0.5, 0.8])
    n /= np.linalg.norm(n)
    R = 2 * np.outer(n, n) - np.eye(3)
    q = rt.quaternion_from_matrix(R)
    assert_same_rotation(q, np.concatenate([[0.0], n]), atol=1e-15)


def test_quaternion_from_matrix_batch_edges() -> None:
    q = quaternion_batch(5000)
    R = rt.matrix_from_quaternion(q)
    q2 = rt.quaternion_from_matrix(R)
    assert (q2[:, 0] >= 0).all()
    assert_same_rotation(q, q2, atol=1e-12)
    assert rt.quaternion_from_matrix(R[:20].reshape(10, 2, 3, 3)).shape == (10, 2, 4)


@given(quaternions())
def test_axis_angle_matrix_consistency(q: np.ndarray) -> None:
    axis, angle = rt.axis_angle_from_matrix(rt.matrix_from_quaternion(q))
    assert 0 <= angle <= np.pi
    assert mat_error(rt.matrix_from_axis_angle(axis, angle), rt.matrix_from_quaternion(q)) < 1e-12


def test_rejects_non_rotations() -> None:
    bad = {
        "reflection": np.diag([1.0, 1, -1]),
        "scaling": 1.01 * np.eye(3),
        "shear": np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]]),
        "zero": np.zeros((3, 3)),
        "inversion": -np.eye(3),
    }
    for name, R in bad.items():
        with pytest.raises(ValueError, match=r"must be a rotation.*atol=1e-06.*got max") as exc:
            rt.quaternion_from_matrix(R)
        assert "det" in str(exc.value), name
        assert not rt.is_rotation_matrix(R)
    # batch: index of the offending matrix is reported
    Rs = np.stack([np.eye(3), np.eye(3), np.diag([1.0, 1, -1])])
    with pytest.raises(ValueError, match="flattened index 2"):
        rt.quaternion_from_matrix(Rs)
    with pytest.raises(ValueError, match="must be a rotation"):
        rt.euler_from_matrix(Rs, "ZYX")
    with pytest.raises(ValueError, match="must be a rotation"):
        rt.axis_angle_from_matrix(Rs)


def test_tolerance_is_respected() -> None:
    R = rt.matrix_from_quaternion([0.9, 0.1, 0.2, 0.3])
    slightly_off = R * (1 + 4e-7)  # R^T R - I about 8e-7 < 1e-6
    rt.quaternion_from_matrix(slightly_off)
    with pytest.raises(ValueError, match="atol=1e-08"):
        rt.quaternion_from_matrix(slightly_off, atol=1e-8)
    rt.quaternion_from_matrix(R * 1.1, validate=False)  # unchecked


def test_nearest() -> None:
    rng = np.random.default_rng(0)
    R = rt.matrix_from_quaternion(quaternion_batch(50))
    noisy = R + 1e-3 * rng.normal(size=R.shape)
    Rn = rt.nearest_rotation_matrix(noisy)
    assert rt.is_rotation_matrix(Rn, atol=1e-14).all()
    assert mat_error(Rn, R) < 1e-2
    q = rt.quaternion_from_matrix(noisy, nearest=True)
    assert mat_error(rt.matrix_from_quaternion(q), Rn) < 1e-14
    # exact rotations are fixed points; reflections are projected to det +1
    assert mat_error(rt.nearest_rotation_matrix(R), R) < 1e-14
    assert np.linalg.det(rt.nearest_rotation_matrix(np.diag([1.0, 1, -1]))) > 0
    with pytest.raises(ValueError, match="rank at least 2"):
        rt.nearest_rotation_matrix(np.zeros((3, 3)))


def test_is_rotation_matrix_shapes() -> None:
    R = rt.matrix_from_quaternion(quaternion_batch(6)[:6]).reshape(2, 3, 3, 3)
    ok = rt.is_rotation_matrix(R)
    assert ok.shape == (2, 3) and ok.all()


def test_identity_matrix() -> None:
    assert rt.identity_matrix((2,)).shape == (2, 3, 3)
    np.testing.assert_array_equal(rt.quaternion_from_matrix(rt.identity_matrix()), [1, 0, 0, 0])


def test_empty_matrix_batches() -> None:
    e = np.zeros((0, 3, 3))
    assert rt.quaternion_from_matrix(e).shape == (0, 4)
    assert rt.quaternion_from_matrix(e, nearest=True).shape == (0, 4)
    assert rt.matrix_from_quaternion(np.zeros((0, 4))).shape == (0, 3, 3)
    assert rt.is_rotation_matrix(e).shape == (0,)
    assert rt.nearest_rotation_matrix(e).shape == (0, 3, 3)
    assert rt.matrix_from_axis_angle(np.zeros((0, 3)), 1.0).shape == (0, 3, 3)
    assert rt.elementary_matrix("x", np.zeros(0)).shape == (0, 3, 3)
