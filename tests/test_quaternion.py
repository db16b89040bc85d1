"""Quaternion algebra: conventions, group properties, rotation of vectors."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import edge_quaternions, quaternion_batch, quaternions, vectors
from hypothesis import given

import rotations as rt
from rotations.testing import assert_same_rotation

I = np.array([0.0, 1, 0, 0])  # noqa: E741
J = np.array([0.0, 0, 1, 0])
K = np.array([0.0, 0, 0, 1])
ONE = np.array([1.0, 0, 0, 0])


def test_hamilton_convention_ij_equals_k() -> None:
    np.testing.assert_array_equal(rt.quaternion_multiply(I, J), K)
    np.testing.assert_array_equal(rt.quaternion_multiply(J, K), I)
    np.testing.assert_array_equal(rt.quaternion_multiply(K, I), J)
    np.testing.assert_array_equal(rt.quaternion_multiply(J, I), -K)


def test_ijk_is_minus_one_and_squares() -> None:
    ijk = rt.quaternion_multiply(rt.quaternion_multiply(I, J), K)
    np.testing.assert_array_equal(ijk, -ONE)
    for u in (I, J, K):
        np.testing.assert_array_equal(rt.quaternion_multiply(u, u), -ONE)


def test_scalar_first_storage() -> None:
    np.testing.assert_array_equal(rt.identity_quaternion(), ONE)
    assert rt.identity_quaternion((2, 3)).shape == (2, 3, 4)
    q = rt.quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(q, [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], atol=1e-16)


def test_rotate_z_quarter_turn_maps_x_to_y() -> None:
    q = rt.quaternion_from_axis_angle([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(rt.rotate_vectors(q, [1, 0, 0]), [0, 1, 0], atol=1e-15)


@given(quaternions(), quaternions(), quaternions())
def test_multiplication_is_associative(p: np.ndarray, q: np.ndarray, r: np.ndarray) -> None:
    a = rt.quaternion_multiply(rt.quaternion_multiply(p, q), r)
    b = rt.quaternion_multiply(p, rt.quaternion_multiply(q, r))
    np.testing.assert_allclose(a, b, atol=1e-12 * (1 + np.abs(a).max()))


@given(quaternions(), quaternions())
def test_norm_is_multiplicative_and_conjugate_reverses(p: np.ndarray, q: np.ndarray) -> None:
    pq = rt.quaternion_multiply(p, q)
    np.testing.assert_allclose(
        rt.quaternion_norm(pq), rt.quaternion_norm(p) * rt.quaternion_norm(q), rtol=1e-14
    )
    np.testing.assert_allclose(
        rt.quaternion_conjugate(pq),
        rt.quaternion_multiply(rt.quaternion_conjugate(q), rt.quaternion_conjugate(p)),
        atol=1e-14 * (1 + np.abs(pq).max()),
    )


@given(quaternions())
def test_inverse(q: np.ndarray) -> None:
    np.testing.assert_allclose(
        rt.quaternion_multiply(q, rt.quaternion_inverse(q)), ONE, atol=1e-14
    )
    np.testing.assert_allclose(
        rt.quaternion_multiply(rt.quaternion_inverse(q), q), ONE, atol=1e-14
    )


@given(quaternions(), vectors())
def test_rotate_matches_sandwich_product(q: np.ndarray, v: np.ndarray) -> None:
    qn = rt.quaternion_normalize(q)
    pure = np.concatenate([[0.0], v])
    sandwich = rt.quaternion_multiply(
        rt.quaternion_multiply(qn, pure), rt.quaternion_conjugate(qn)
    )
    out = rt.rotate_vectors(q, v)
    np.testing.assert_allclose(out, sandwich[1:], atol=1e-13 * (1 + np.abs(v).max()))
    np.testing.assert_allclose(np.linalg.norm(out), np.linalg.norm(v), rtol=1e-14, atol=1e-14)
    # q and -q are the same rotation
    np.testing.assert_allclose(rt.rotate_vectors(-q, v), out, atol=1e-13 * (1 + np.abs(v).max()))


@given(quaternions(), quaternions(), vectors())
def test_rotate_composition_order(p: np.ndarray, q: np.ndarray, v: np.ndarray) -> None:
    """rotate(p q, v) = rotate(p, rotate(q, v)): q acts first."""
    lhs = rt.rotate_vectors(rt.quaternion_multiply(p, q), v)
    rhs = rt.rotate_vectors(p, rt.rotate_vectors(q, v))
    np.testing.assert_allclose(lhs, rhs, atol=1e-13 * (1 + np.abs(v).max()))


def test_rotate_broadcasting_one_rotation_many_vectors(rng: np.random.Generator) -> None:
    q = quaternion_batch(1)[0]
    v = rng.normal(size=(5, 7, 3))
    out = rt.rotate_vectors(q, v)
    assert out.shape == (5, 7, 3)
    R = rt.matrix_from_quaternion(q)
    np.testing.assert_allclose(out, v @ R.T, atol=1e-14)
    # one rotation per vector, no outer product
    qs = quaternion_batch(30)[:30].reshape(5, 6, 4)
    vs = rng.normal(size=(5, 6, 3))
    out = rt.rotate_vectors(qs, vs)
    assert out.shape == (5, 6, 3)
    ref = np.einsum("...ij,...j->...i", rt.matrix_from_quaternion(qs), vs)
    np.testing.assert_allclose(out, ref, atol=1e-14)
    # many rotations, one vector
    assert rt.rotate_vectors(qs, [1.0, 2.0, 3.0]).shape == (5, 6, 3)
    # leading axes broadcast like a ufunc
    assert rt.rotate_vectors(qs[:, :1], vs).shape == (5, 6, 3)


def test_large_batches_cross_block_boundaries(rng: np.random.Generator) -> None:
    n = 20_000  # more than two blocks of 8192 rows
    p = quaternion_batch(n)
    q = p[::-1].copy()
    v = rng.normal(size=(len(p), 3))
    pq = rt.quaternion_multiply(p, q)
    R = rt.matrix_from_quaternion(p)
    np.testing.assert_allclose(rt.rotate_vectors(p, v), np.einsum("nij,nj->ni", R, v), atol=1e-13)
    np.testing.assert_allclose(
        rt.matrix_from_quaternion(pq), R @ rt.matrix_from_quaternion(q), atol=1e-13
    )


def test_empty_batches() -> None:
    e4 = np.zeros((0, 4))
    assert rt.quaternion_multiply(e4, e4).shape == (0, 4)
    assert rt.quaternion_normalize(e4).shape == (0, 4)
    assert rt.quaternion_inverse(e4).shape == (0, 4)
    assert rt.quaternion_norm(e4).shape == (0,)
    assert rt.rotate_vectors(e4, np.zeros((0, 3))).shape == (0, 3)
    assert rt.rotate_vectors(ONE, np.zeros((0, 3))).shape == (0, 3)
    axis, angle = rt.axis_angle_from_quaternion(e4)
    assert axis.shape == (0, 3) and angle.shape == (0,)
    assert rt.quaternion_from_axis_angle(np.zeros((0, 3)), np.zeros(0)).shape == (0, 4)
    assert rt.rotation_vector_from_quaternion(e4).shape == (0, 3)
    assert rt.quaternion_from_rotation_vector(np.zeros((0, 3))).shape == (0, 4)
    assert rt.quaternion_angle_distance(e4, e4).shape == (0,)
    assert rt.quaternion_canonical(e4).shape == (0, 4)


def test_outputs_are_float64_arrays() -> None:
    out = rt.quaternion_multiply([1, 0, 0, 0], [0, 1, 0, 0])
    assert isinstance(out, np.ndarray) and out.dtype == np.float64
    assert rt.quaternion_norm([1, 0, 0, 0]).dtype == np.float64
    assert isinstance(rt.quaternion_norm([1, 0, 0, 0]), np.ndarray)


def test_normalize_extreme_magnitudes() -> None:
    for s in (1e-200, 1e-160, 1e160, 1e200):
        q = np.array([1.0, 2.0, 3.0, 4.0]) * s
        unit = np.array([1, 2, 3, 4]) / np.sqrt(30)
        np.testing.assert_allclose(rt.quaternion_normalize(q), unit, rtol=1e-15)
        np.testing.assert_allclose(rt.quaternion_norm(q), np.sqrt(30) * s, rtol=1e-15)
        np.testing.assert_allclose(
            rt.quaternion_multiply(q, rt.quaternion_inverse(q)), ONE, atol=1e-15
        )
        R = rt.matrix_from_quaternion(q)
        np.testing.assert_allclose(R, rt.matrix_from_quaternion(q / s), atol=1e-15)


def test_canonical() -> None:
    q = np.array([[-1.0, 0, 0, 0], [0, -1, 2, 0], [0, 0, 0, -3], [0.5, -1, 0, 0], [0, 0, 2, -1]])
    c = rt.quaternion_canonical(q)
    np.testing.assert_array_equal(c[:, 0] >= 0, True)
    np.testing.assert_array_equal(c, [[1, 0, 0, 0], [0, 1, -2, 0], [0, 0, 0, 3], [0.5, -1, 0, 0],
                                      [0, 0, 2, -1]])
    np.testing.assert_array_equal(rt.quaternion_canonical(-c), c)


@given(quaternions())
def test_axis_angle_round_trip(q: np.ndarray) -> None:
    axis, angle = rt.axis_angle_from_quaternion(q)
    assert 0.0 <= angle <= np.pi
    np.testing.assert_allclose(np.linalg.norm(axis), 1.0, rtol=1e-15)
    assert_same_rotation(rt.quaternion_from_axis_angle(axis, angle), q, atol=1e-12)


@given(quaternions())
def test_rotation_vector_round_trip(q: np.ndarray) -> None:
    r = rt.rotation_vector_from_quaternion(q)
    assert np.linalg.norm(r) <= np.pi + 1e-15
    assert_same_rotation(rt.quaternion_from_rotation_vector(r), q, atol=1e-12)
    np.testing.assert_allclose(rt.rotation_vector_from_quaternion(-q), r, atol=1e-12)


def test_identity_axis_angle_convention() -> None:
    axis, angle = rt.axis_angle_from_quaternion([1.0, 0, 0, 0])
    np.testing.assert_array_equal(axis, [1, 0, 0])
    assert angle == 0.0
    np.testing.assert_array_equal(rt.rotation_vector_from_quaternion([-2.0, 0, 0, 0]), [0, 0, 0])
    np.testing.assert_array_equal(rt.quaternion_from_rotation_vector([0.0, 0, 0]), ONE)


def test_axis_angle_near_zero_and_pi() -> None:
    for ang in (1e-300, 1e-15, 1e-9, np.pi - 1e-12, np.pi):
        q = rt.quaternion_from_axis_angle([1.0, 2.0, 2.0], ang)
        axis, angle = rt.axis_angle_from_quaternion(q)
        np.testing.assert_allclose(angle, ang, rtol=1e-12, atol=0)
        np.testing.assert_allclose(axis, np.array([1, 2, 2]) / 3, atol=1e-12)


@given(quaternions(), quaternions())
def test_angle_distance(p: np.ndarray, q: np.ndarray) -> None:
    d = rt.quaternion_angle_distance(p, q)
    assert 0 <= d <= np.pi + 1e-15
    np.testing.assert_allclose(rt.quaternion_angle_distance(p, -q), d, atol=1e-14)
    np.testing.assert_allclose(rt.quaternion_angle_distance(q, p), d, atol=1e-14)
    # distance = angle of the relative rotation
    rel = rt.quaternion_multiply(rt.quaternion_inverse(p), q)
    np.testing.assert_allclose(rt.axis_angle_from_quaternion(rel)[1], d, atol=1e-12)
    assert rt.quaternion_angle_distance(q, q) < 1e-15


def test_angle_distance_tiny_angles() -> None:
    for ang in (1e-14, 1e-10, 1e-6):
        q = rt.quaternion_from_axis_angle([0, 1, 0], ang)
        np.testing.assert_allclose(rt.quaternion_angle_distance(ONE, q), ang, rtol=1e-6)


def test_compose_quaternions() -> None:
    a = rt.quaternion_from_axis_angle([1, 0, 0], 0.3)
    b = rt.quaternion_from_axis_angle([0, 1, 0], 0.5)
    c = rt.quaternion_from_axis_angle([0, 0, 1], 0.7)
    ref = rt.quaternion_multiply(rt.quaternion_multiply(a, b), c)
    np.testing.assert_allclose(rt.compose_quaternions(a, b, 2 * c), ref, atol=1e-15)
    with pytest.raises(ValueError, match="at least one"):
        rt.compose_quaternions()


def test_edge_cases_are_rotations() -> None:
    q = edge_quaternions()
    R = rt.matrix_from_quaternion(q)
    assert rt.is_rotation_matrix(R, atol=1e-14).all()
