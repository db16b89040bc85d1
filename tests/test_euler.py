"""Euler angles: all 24 conventions, round trips, gimbal lock."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from helpers import (
    ALL_SEQS,
    PROPER,
    TAIT_BRYAN,
    euler_triples,
    mat_error,
    quaternion_batch,
    quaternions,
)
from hypothesis import given
from hypothesis import strategies as st

import rotations as rt
from rotations.testing import assert_same_rotation, rotation_error

#: Bound on the rebuild error for angles within 1e-6 rad of gimbal lock: the
#: extraction then sets the third angle to 0, which moves the rotation by at
#: most about the distance to the lock (<= LOCK_TOL = 1e-7 when lock is
#: declared, so 2e-7 with margin; exact elsewhere).
NEAR_LOCK_BOUND = 2e-7


def lock_distance(middle: float | np.ndarray, seq: str) -> np.ndarray:
    """Distance of the middle angle from its gimbal-lock value(s)."""
    m = np.abs(np.asarray(middle))
    if seq in TAIT_BRYAN:
        return np.abs(m - np.pi / 2)
    return np.minimum(m, np.abs(m - np.pi))


def _elem(seq_letter: str, angle: float) -> np.ndarray:
    return rt.elementary_matrix(seq_letter.lower(), angle)


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_definition_of_intrinsic_and_extrinsic(seq: str) -> None:
    a = np.array([0.3, -0.7, 1.1])
    R = rt.matrix_from_euler(a, seq)
    if seq.isupper():  # R = R_A(a) R_B(b) R_C(c)
        ref = _elem(seq[0], a[0]) @ _elem(seq[1], a[1]) @ _elem(seq[2], a[2])
    else:  # R = R_c(c) R_b(b) R_a(a)
        ref = _elem(seq[2], a[2]) @ _elem(seq[1], a[1]) @ _elem(seq[0], a[0])
    assert mat_error(R, ref) < 1e-15
    # extrinsic xyz == intrinsic ZYX with reversed angles
    other = seq[::-1].swapcase()
    assert mat_error(rt.matrix_from_euler(a[::-1], other), R) < 1e-15
    assert_same_rotation(rt.quaternion_from_euler(a, seq), rt.quaternion_from_matrix(R), atol=1e-15)


@pytest.mark.parametrize("seq", ALL_SEQS)
@given(data=st.data())
def test_euler_round_trip_through_quaternion_and_matrix(seq: str, data: st.DataObject) -> None:
    a = data.draw(euler_triples(seq))
    q = rt.quaternion_from_euler(a, seq)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rt.GimbalLockWarning)
        a2 = rt.euler_from_quaternion(q, seq)
        a3 = rt.euler_from_matrix(rt.matrix_from_euler(a, seq), seq)
    dist = lock_distance(a[1], seq)
    bound = NEAR_LOCK_BOUND if 0 < dist < 1e-6 else 1e-12
    assert_same_rotation(rt.quaternion_from_euler(a2, seq), q, atol=bound)
    assert_same_rotation(rt.quaternion_from_euler(a3, seq), q, atol=bound)
    # ranges
    assert np.all(np.abs(a2[[0, 2]]) <= np.pi)
    if seq in TAIT_BRYAN:
        assert abs(a2[1]) <= np.pi / 2 + 1e-15
    else:
        assert -1e-15 <= a2[1] <= np.pi + 1e-15


@pytest.mark.parametrize("seq", ALL_SEQS)
@given(q=quaternions())
def test_quaternion_euler_quaternion(seq: str, q: np.ndarray) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rt.GimbalLockWarning)
        a = rt.euler_from_quaternion(q, seq)
    bound = NEAR_LOCK_BOUND if lock_distance(a[1], seq) < 1e-6 else 1e-12
    assert_same_rotation(rt.quaternion_from_euler(a, seq), q, atol=bound)
    assert mat_error(rt.matrix_from_euler(a, seq), rt.matrix_from_quaternion(q)) < 2 * bound


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "XZY", "zyz", "ZXZ", "yxy"])
def test_gimbal_lock_exact(seq: str) -> None:
    lock = np.pi / 2 if seq in TAIT_BRYAN else 0.0
    angles = np.array([[0.4, lock, 0.3], [0.4, -lock if lock else np.pi, -0.9], [0.1, 0.2, 0.3]])
    q = rt.quaternion_from_euler(angles, seq)
    with pytest.warns(rt.GimbalLockWarning, match="gimbal lock for 2 of 3") as rec:
        out = rt.euler_from_quaternion(q, seq)
    assert len(rec) == 1  # one warning per call, not per element
    np.testing.assert_array_equal(out[:2, 2], 0.0)  # third angle set to 0
    assert_same_rotation(rt.quaternion_from_euler(out, seq), q, atol=1e-12)
    np.testing.assert_allclose(out[2], angles[2], atol=1e-12)
    with pytest.warns(rt.GimbalLockWarning):
        rt.euler_from_matrix(rt.matrix_from_quaternion(q), seq)


def test_pitch_exactly_and_near_ninety() -> None:
    for pitch in (np.pi / 2, -np.pi / 2):
        for eps in (0.0, 1e-9, -1e-9, 1e-12):
            a = np.array([1.0, pitch + eps, -0.5])
            if abs(pitch + eps) > np.pi / 2:
                continue
            q = rt.quaternion_from_euler(a, "ZYX")
            with pytest.warns(rt.GimbalLockWarning):
                a2 = rt.euler_from_quaternion(q, "ZYX")
            err = rotation_error(rt.quaternion_from_euler(a2, "ZYX"), q)
            assert err < (1e-12 if eps == 0 else NEAR_LOCK_BOUND)


def test_no_warning_away_from_lock() -> None:
    q = quaternion_batch(2000)[:2000]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a = rt.euler_from_quaternion(q, "ZYX", lock_tol=0.0)
    assert a.shape == (2000, 3)


def test_lock_tolerance_keyword() -> None:
    q = rt.quaternion_from_euler([0.2, np.pi / 2 - 1e-4, 0.1], "ZYX")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rt.euler_from_quaternion(q, "ZYX")
    with pytest.warns(rt.GimbalLockWarning):
        rt.euler_from_quaternion(q, "ZYX", lock_tol=1e-3)


@pytest.mark.parametrize("seq", TAIT_BRYAN[:6] + PROPER[:6])
def test_angles_recovered_away_from_lock(seq: str) -> None:
    rng = np.random.default_rng(7)
    a = rng.uniform(-3.0, 3.0, size=(500, 3))
    if seq in TAIT_BRYAN:
        a[:, 1] = rng.uniform(-1.5, 1.5, size=500)
    else:
        a[:, 1] = rng.uniform(0.05, 3.09, size=500)
    out = rt.euler_from_quaternion(rt.quaternion_from_euler(a, seq), seq)
    np.testing.assert_allclose(out, a, atol=1e-12)


def test_angles_beyond_two_pi() -> None:
    a = np.array([[7.0, 0.3, -8.0], [13.0, -0.2, 20.0]])
    q = rt.quaternion_from_euler(a, "ZYX")
    out = rt.euler_from_quaternion(q, "ZYX")
    assert np.all(np.abs(out) <= np.pi)
    assert_same_rotation(rt.quaternion_from_euler(out, "ZYX"), q, atol=1e-12)


def test_shapes_and_empty() -> None:
    a = np.zeros((2, 5, 3))
    assert rt.quaternion_from_euler(a, "xyz").shape == (2, 5, 4)
    assert rt.matrix_from_euler(a, "xyz").shape == (2, 5, 3, 3)
    assert rt.euler_from_quaternion(np.ones((2, 5, 4)), "ZXZ").shape == (2, 5, 3)
    e = np.zeros((0, 3))
    assert rt.quaternion_from_euler(e, "ZYX").shape == (0, 4)
    assert rt.euler_from_quaternion(np.zeros((0, 4)), "ZYX").shape == (0, 3)
    assert rt.euler_from_matrix(np.zeros((0, 3, 3)), "ZYX").shape == (0, 3)


def test_large_batch_with_edges() -> None:
    q = quaternion_batch(20_000)
    for seq in ("ZYX", "zxz"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rt.GimbalLockWarning)
            a = rt.euler_from_quaternion(q, seq)
        near = lock_distance(a[:, 1], seq) < 1e-6
        assert_same_rotation(rt.quaternion_from_euler(a[~near], seq), q[~near], atol=1e-12)
        assert_same_rotation(rt.quaternion_from_euler(a[near], seq), q[near], atol=NEAR_LOCK_BOUND)
