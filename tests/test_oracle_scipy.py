"""scipy.spatial.transform.Rotation as a test-only oracle (it is scalar-last by default;
``scalar_first=True`` is used throughout).  Also records the worst round-trip error."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from helpers import ALL_SEQS, TAIT_BRYAN, mat_error, quaternion_batch

import rotations as rt
from rotations.testing import assert_same_rotation, rotation_error

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

Q = quaternion_batch(3000, seed=11)


def S(q: np.ndarray):  # type: ignore[no-untyped-def]
    return Rotation.from_quat(q, scalar_first=True)


def _lock_distance(mid: np.ndarray, seq: str) -> np.ndarray:
    m = np.abs(mid)
    return np.abs(m - np.pi / 2) if seq in TAIT_BRYAN else np.minimum(m, np.abs(m - np.pi))


def test_matrix_and_rotation_of_vectors() -> None:
    assert mat_error(rt.matrix_from_quaternion(Q), S(Q).as_matrix()) < 1e-14
    v = np.random.default_rng(0).normal(size=(len(Q), 3))
    assert mat_error(rt.rotate_vectors(Q, v), S(Q).apply(v)) < 1e-14
    assert mat_error(rt.rotate_vectors(Q[5], v), S(Q[5]).apply(v)) < 1e-14


def test_products_and_inverse() -> None:
    P = Q[::-1].copy()
    ref = (S(P) * S(Q)).as_quat(scalar_first=True)
    assert_same_rotation(rt.quaternion_multiply(P, Q), ref, atol=1e-14)
    inv = S(Q).inv().as_quat(scalar_first=True)
    assert_same_rotation(rt.quaternion_inverse(Q), inv, atol=1e-14)


def test_from_matrix_and_vectors() -> None:
    M = S(Q).as_matrix()
    assert_same_rotation(rt.quaternion_from_matrix(M), S(Q).as_quat(scalar_first=True), atol=1e-14)
    assert mat_error(rt.rotation_vector_from_quaternion(rt.quaternion_canonical(Q)),
                     S(rt.quaternion_canonical(Q)).as_rotvec()) < 1e-12
    r = S(Q).as_rotvec()
    assert_same_rotation(rt.quaternion_from_rotation_vector(r), Q, atol=1e-14)
    assert mat_error(rt.matrix_from_rotation_vector(r), M) < 1e-14
    _, angle = rt.axis_angle_from_quaternion(Q)
    np.testing.assert_allclose(angle, S(Q).magnitude(), atol=1e-13)
    P = Q[::-1].copy()
    np.testing.assert_allclose(
        rt.quaternion_angle_distance(P, Q), (S(P).inv() * S(Q)).magnitude(), atol=1e-7
    )


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_euler_against_scipy(seq: str) -> None:
    rng = np.random.default_rng(5)
    a = rng.uniform(-np.pi, np.pi, size=(2000, 3))
    a[:, 1] = rng.uniform(-np.pi / 2, np.pi / 2, 2000) if seq in TAIT_BRYAN else rng.uniform(
        0, np.pi, 2000
    )
    a[:8, 1] = [np.pi / 2, -np.pi / 2, 0.0, np.pi, 1e-9, np.pi / 2 - 1e-9, 7.0, -9.0]
    ref = Rotation.from_euler(seq, a)
    ref_q = ref.as_quat(scalar_first=True)
    assert_same_rotation(rt.quaternion_from_euler(a, seq), ref_q, atol=1e-14)
    assert mat_error(rt.matrix_from_euler(a, seq), ref.as_matrix()) < 1e-14
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy's own gimbal-lock UserWarning, and ours
        mine = rt.euler_from_quaternion(Q, seq)
        theirs = S(Q).as_euler(seq)
        mine_m = rt.euler_from_matrix(S(Q).as_matrix(), seq)
    # rotations agree everywhere
    theirs_q = S(Q).as_quat(scalar_first=True)
    assert_same_rotation(rt.quaternion_from_euler(mine, seq), theirs_q, atol=1e-6)
    # angles agree away from lock (mod 2π)
    far = _lock_distance(theirs[:, 1], seq) > 1e-6
    d = (mine - theirs + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(d[far]).max() < 1e-12
    d = (mine_m - theirs + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(d[far]).max() < 1e-12


def test_slerp_against_scipy() -> None:
    from scipy.spatial.transform import Slerp

    q0, q1 = Q[3], Q[100]
    t = np.linspace(0, 1, 33)
    ref = Slerp([0, 1], S(np.stack([q0, q1])))(t).as_quat(scalar_first=True)
    assert_same_rotation(rt.slerp(q0, q1, t), ref, atol=1e-14)


def test_worst_round_trip_error(capsys: pytest.CaptureFixture[str]) -> None:
    """Max error over a large seeded batch incl. edge cases, every pair of representations.

    Rotations are compared (quaternions up to sign, matrices entrywise), not raw
    angles.  Euler round trips exclude rotations whose middle angle is within 1e-6
    rad of gimbal lock but not exactly at it (test_euler.py bounds those by 2e-7).
    """
    q = quaternion_batch(100_000, seed=2024)
    qn = q / np.linalg.norm(q, axis=1, keepdims=True)
    M = rt.matrix_from_quaternion(q)
    errs: dict[str, float] = {}
    errs["q->M->q"] = rotation_error(rt.quaternion_from_matrix(M), qn)
    errs["M->q->M"] = mat_error(rt.matrix_from_quaternion(rt.quaternion_from_matrix(M)), M)
    ax, an = rt.axis_angle_from_quaternion(q)
    errs["q->axis-angle->q"] = rotation_error(rt.quaternion_from_axis_angle(ax, an), qn)
    ax, an = rt.axis_angle_from_matrix(M)
    errs["M->axis-angle->M"] = mat_error(rt.matrix_from_axis_angle(ax, an), M)
    r = rt.rotation_vector_from_quaternion(q)
    errs["q->rotvec->q"] = rotation_error(rt.quaternion_from_rotation_vector(r), qn)
    rm = rt.rotation_vector_from_matrix(M)
    errs["M->rotvec->M"] = mat_error(rt.matrix_from_rotation_vector(rm), M)
    for seq in ALL_SEQS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rt.GimbalLockWarning)
            e = rt.euler_from_quaternion(q, seq)
            em = rt.euler_from_matrix(M, seq)
        dist = _lock_distance(e[:, 1], seq)
        keep = (dist > 1e-6) | (dist < 1e-14)  # away from lock, or exactly at it
        back = rt.quaternion_from_euler(e[keep], seq)
        errs[f"q->euler {seq}->q"] = rotation_error(back, qn[keep])
        keep = (_lock_distance(em[:, 1], seq) > 1e-6) | (_lock_distance(em[:, 1], seq) < 1e-14)
        errs[f"M->euler {seq}->M"] = mat_error(rt.matrix_from_euler(em[keep], seq), M[keep])
    # Euler -> q -> Euler as rotations, angles beyond 2π and exact lock included
    rng = np.random.default_rng(99)
    a = rng.uniform(-3 * np.pi, 3 * np.pi, size=(50_000, 3))
    for seq in ("ZYX", "xyz", "ZXZ", "yzy"):
        lock = np.pi / 2 if seq in TAIT_BRYAN else 0.0
        a[:100, 1] = lock
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rt.GimbalLockWarning)
            back = rt.euler_from_quaternion(rt.quaternion_from_euler(a, seq), seq)
        errs[f"euler {seq}->q->euler (as rotation)"] = mat_error(
            rt.matrix_from_euler(back, seq), rt.matrix_from_euler(a, seq)
        )
    worst_name = max(errs, key=lambda k: errs[k])
    with capsys.disabled():
        print(f"\nworst round-trip error: {errs[worst_name]:.3e} ({worst_name}); "
              f"{len(q)} rotations incl. {len(q) - 100_000} edge cases")
    assert errs[worst_name] < 1e-12, errs
