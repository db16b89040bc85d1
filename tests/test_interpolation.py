"""slerp, nlerp and the naive interpolations the book criticises."""

from __future__ import annotations

import numpy as np
from helpers import mat_error, quaternion_batch, quaternions
from hypothesis import given
from hypothesis import strategies as st

import rotations as rt
from rotations.testing import assert_same_rotation

ts = st.floats(0.0, 1.0)


@given(quaternions(), quaternions())
def test_slerp_hits_ends_and_stays_unit(q0: np.ndarray, q1: np.ndarray) -> None:
    t = np.array([0.0, 0.25, 0.5, 1.0])
    out = rt.slerp(q0, q1, t)
    assert out.shape == (4, 4)
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0, atol=1e-15)
    assert_same_rotation(out[0], q0, atol=1e-15)
    assert_same_rotation(out[-1], q1, atol=1e-15)


@given(quaternions(), quaternions(), ts)
def test_slerp_constant_angular_velocity(q0: np.ndarray, q1: np.ndarray, t: float) -> None:
    total = rt.quaternion_angle_distance(q0, q1)
    qt = rt.slerp(q0, q1, t)
    np.testing.assert_allclose(rt.quaternion_angle_distance(q0, qt), t * total, atol=1e-12)
    np.testing.assert_allclose(rt.quaternion_angle_distance(qt, q1), (1 - t) * total, atol=1e-12)


@given(quaternions(), quaternions(), ts)
def test_slerp_takes_shorter_arc(q0: np.ndarray, q1: np.ndarray, t: float) -> None:
    a = rt.slerp(q0, q1, t)
    b = rt.slerp(q0, -q1, t)
    # Rotations exactly 180° apart (q0 · q1 = 0) have two arcs of equal length, so "the
    # shorter one" is not defined there and the two calls may legitimately differ.
    dot = float(rt.quaternion_normalize(q0) @ rt.quaternion_normalize(q1))
    if abs(dot) > 1e-9:
        assert_same_rotation(a, b, atol=1e-13)
    # on the shorter arc of S^3 every point is within 90° of q0 (dot >= 0), and the
    # rotation angle travelled is t times the angle between the rotations (<= π)
    assert a @ rt.quaternion_normalize(q0) >= -1e-15
    np.testing.assert_allclose(
        rt.quaternion_angle_distance(q0, b), t * rt.quaternion_angle_distance(q0, q1), atol=1e-12
    )


def test_slerp_nearly_equal_and_equal() -> None:
    q0 = rt.quaternion_from_axis_angle([1, 2, 3], 0.7)
    for d in (0.0, 1e-300, 1e-15, 1e-10):
        q1 = rt.quaternion_multiply(q0, rt.quaternion_from_axis_angle([0, 0, 1], d))
        out = rt.slerp(q0, q1, np.linspace(0, 1, 11))
        assert np.isfinite(out).all()
        np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0, atol=1e-15)
        assert_same_rotation(out[5], q0, atol=1e-14 + d)
    out = rt.slerp(q0, -q0, 0.3)
    assert_same_rotation(out, q0, atol=1e-15)


def test_slerp_broadcasting() -> None:
    q0 = quaternion_batch(10)[:10]
    q1 = quaternion_batch(10, seed=1)[:10]
    assert rt.slerp(q0, q1, 0.5).shape == (10, 4)
    assert rt.slerp(q0, q1, np.linspace(0, 1, 10)).shape == (10, 4)
    assert rt.slerp(q0[:1], q1[0], np.linspace(0, 1, 7)[:, None]).shape == (7, 1, 4)
    assert rt.slerp(q0[0], q1[0], np.zeros(0)).shape == (0, 4)
    # per-pair equals one-by-one
    t = np.linspace(0, 1, 10)
    batch = rt.slerp(q0, q1, t)
    one = np.array([rt.slerp(a, b, s) for a, b, s in zip(q0, q1, t, strict=True)])
    np.testing.assert_allclose(batch, one, atol=1e-15)


def test_slerp_across_blocks() -> None:
    q0 = quaternion_batch(20_000)
    q1 = quaternion_batch(20_000, seed=3)
    t = np.linspace(0, 1, len(q0))
    out = rt.slerp(q0, q1, t)
    np.testing.assert_allclose(np.linalg.norm(out, axis=1), 1.0, atol=1e-15)
    d = rt.quaternion_angle_distance(q0, out)
    np.testing.assert_allclose(d, t * rt.quaternion_angle_distance(q0, q1), atol=1e-12)


@given(quaternions(), quaternions(), ts)
def test_nlerp_same_path_and_unit(q0: np.ndarray, q1: np.ndarray, t: float) -> None:
    out = rt.nlerp(q0, q1, t)
    np.testing.assert_allclose(np.linalg.norm(out), 1.0, atol=1e-15)
    assert_same_rotation(rt.nlerp(q0, q1, 0.0), q0, atol=1e-15)
    assert_same_rotation(rt.nlerp(q0, q1, 1.0), q1, atol=1e-15)
    total = rt.quaternion_angle_distance(q0, q1)
    np.testing.assert_allclose(
        rt.quaternion_angle_distance(q0, out) + rt.quaternion_angle_distance(out, q1),
        total,
        atol=1e-9,
    )


def test_matrix_lerp_leaves_so3() -> None:
    R0 = np.eye(3)
    R1 = rt.elementary_matrix("z", np.pi)
    mid = rt.matrix_lerp(R0, R1, 0.5)  # diag(0, 0, 1): singular, not a rotation
    np.testing.assert_allclose(mid, np.diag([0.0, 0.0, 1.0]), atol=1e-15)
    assert not rt.is_rotation_matrix(mid)
    assert mat_error(rt.matrix_lerp(R0, R1, 0.0), R0) == 0
    assert mat_error(rt.matrix_lerp(R0, R1, 1.0), R1) < 1e-16
    assert rt.matrix_lerp(R0, R1, np.linspace(0, 1, 5)).shape == (5, 3, 3)
    # accepts any matrices, no validation
    assert rt.matrix_lerp(np.zeros((3, 3)), 2 * np.eye(3), 0.5)[0, 0] == 1.0


def test_euler_lerp() -> None:
    a0 = np.array([0.0, 0.0, 0.0])
    a1 = np.array([1.0, 0.5, -1.0])
    out = rt.euler_lerp(a0, a1, np.linspace(0, 1, 3))
    np.testing.assert_allclose(out[1], [0.5, 0.25, -0.5])
    mats = rt.euler_lerp(a0, a1, np.linspace(0, 1, 3), seq="ZYX")
    assert mats.shape == (3, 3, 3)
    assert mat_error(mats[2], rt.matrix_from_euler(a1, "ZYX")) < 1e-15


def test_slerp_between_rotations_half_a_turn_apart_is_still_a_rotation_path() -> None:
    # Found by hypothesis: q1 = -3.5 i against q0 = 1 (dot 0). Either arc is a valid answer;
    # whichever slerp takes, it is unit and travels the right rotation angle.
    q0, q1 = np.array([1.0, 0, 0, 0]), np.array([0.0, -3.5, 0, 0])
    for t in (0.25, 0.5, 0.75):
        for other in (q1, -q1):
            q = rt.slerp(q0, other, t)
            assert abs(np.linalg.norm(q) - 1) < 1e-15
            assert abs(rt.quaternion_angle_distance(q0, q) - t * np.pi) < 1e-12
