"""The compiled core: canonical signs, single-rotation fast paths, fused checks, the cache."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from helpers import ALL_SEQS, quaternion_batch

import rotations as rt
from rotations import _jit
from rotations import _kernels as K


def _is_canonical(q: np.ndarray) -> np.ndarray:
    """w > 0, or w == 0 and the first non-zero component positive (row-wise)."""
    q = np.asarray(q).reshape(-1, 4)
    nz = q != 0
    first = np.argmax(nz, axis=1)
    lead = q[np.arange(len(q)), first]
    return (q[:, 0] > 0) | ((q[:, 0] == 0) & (lead > 0))


def _half_turns(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Axes (coordinate, signed, random) and the angle π for each: quaternions with w == 0."""
    axes = np.array(
        [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1],
         [0, -1, 1], [0, 1, -1], [-1, 1, 0], [0, 0, -2], [-1, -1, -1]], dtype=float,
    )  # fmt: skip
    axes = np.concatenate([axes, rng.normal(size=(50, 3))])
    return axes, np.full(len(axes), np.pi)


# --- every conversion to a quaternion returns the canonical representative ---------------


def test_quaternion_from_axis_angle_is_canonical() -> None:
    rng = np.random.default_rng(1)
    axis = rng.normal(size=(2000, 3))
    angle = rng.uniform(-4 * np.pi, 4 * np.pi, 2000)
    q = rt.quaternion_from_axis_angle(axis, angle)
    assert _is_canonical(q).all()
    np.testing.assert_allclose(q, rt.quaternion_canonical(q), atol=0)
    # and still the same rotation
    np.testing.assert_allclose(
        rt.matrix_from_quaternion(q), rt.matrix_from_axis_angle(axis, angle), atol=1e-13
    )
    # half turns: w is 0 (to rounding) and the sign is decided by the vector part
    ax, an = _half_turns(rng)
    q = rt.quaternion_from_axis_angle(ax, an)
    assert _is_canonical(q).all()
    exact = rt.quaternion_from_axis_angle(np.array([[0.0, -1.0, 1.0]]), 3 * np.pi)
    assert _is_canonical(exact).all()


def test_quaternion_from_rotation_vector_is_canonical() -> None:
    rng = np.random.default_rng(2)
    r = rng.normal(size=(2000, 3)) * rng.uniform(0, 4 * np.pi, (2000, 1))
    q = rt.quaternion_from_rotation_vector(r)
    assert _is_canonical(q).all()
    np.testing.assert_allclose(
        rt.matrix_from_quaternion(q), rt.matrix_from_rotation_vector(r), atol=1e-12
    )
    ax, _ = _half_turns(rng)
    ax = ax / np.linalg.norm(ax, axis=1, keepdims=True)
    assert _is_canonical(rt.quaternion_from_rotation_vector(np.pi * ax)).all()
    assert _is_canonical(rt.quaternion_from_rotation_vector(3 * np.pi * ax)).all()


@pytest.mark.parametrize("seq", ALL_SEQS)
def test_quaternion_from_euler_is_canonical(seq: str) -> None:
    rng = np.random.default_rng(3)
    ang = rng.uniform(-np.pi, np.pi, size=(2000, 3))
    ang = np.concatenate([ang, np.array([[np.pi, 0, 0], [0, np.pi, 0], [0, 0, np.pi],
                                         [np.pi, np.pi, np.pi], [-np.pi, 0, 0]])])
    q = rt.quaternion_from_euler(ang, seq)
    assert _is_canonical(q).all()
    np.testing.assert_allclose(rt.matrix_from_quaternion(q), rt.matrix_from_euler(ang, seq),
                               atol=1e-13)
    for one in ang[-5:]:  # the single-triple path too
        assert _is_canonical(rt.quaternion_from_euler(one, seq)).all()


def test_quaternion_from_matrix_is_canonical_at_exact_half_turns() -> None:
    rng = np.random.default_rng(4)
    R = rt.random_rotation_matrix(2000, rng)
    assert _is_canonical(rt.quaternion_from_matrix(R)).all()
    # exact half turns: R = 2 n n^T - I, w == 0 exactly; the first non-zero entry is positive
    for n in ([0.0, -0.6, 0.8], [0.0, 0.0, -1.0], [-0.6, 0.8, 0.0], [0.0, -1.0, 0.0]):
        u = np.array(n)
        Rh = 2.0 * np.outer(u, u) - np.eye(3)
        q = rt.quaternion_from_matrix(Rh)
        assert q[0] == 0.0 and _is_canonical(q).all(), q
        np.testing.assert_allclose(rt.matrix_from_quaternion(q), Rh, atol=1e-15)


def test_algebra_keeps_its_sign() -> None:
    q = np.array([-0.5, 0.5, 0.5, 0.5])
    one = np.array([1.0, 0, 0, 0])
    assert rt.quaternion_multiply(q, one)[0] < 0
    assert rt.quaternion_normalize(2 * q)[0] < 0
    assert rt.quaternion_inverse(q)[0] < 0
    assert rt.quaternion_conjugate(q)[0] < 0
    assert rt.slerp(q, q, 0.5)[0] < 0
    assert rt.nlerp(q, q, 0.5)[0] < 0


# --- the single-rotation path computes what the batch path computes ------------------------


def test_single_path_agrees_with_batch_path() -> None:
    q = quaternion_batch(50, seed=5)
    rng = np.random.default_rng(5)
    v = rng.normal(size=(len(q), 3))
    e = rng.uniform(-3, 3, size=(len(q), 3))
    batch_mul = rt.quaternion_multiply(q, q[::-1].copy())
    batch_rot = rt.rotate_vectors(q, v)
    batch_mat = rt.matrix_from_quaternion(q)
    for i in range(len(q)):
        np.testing.assert_array_equal(rt.quaternion_multiply(q[i], q[-1 - i]), batch_mul[i])
        np.testing.assert_allclose(rt.rotate_vectors(q[i], v[i]), batch_rot[i], atol=1e-14)
        np.testing.assert_array_equal(rt.matrix_from_quaternion(q[i]), batch_mat[i])
    for seq in ("ZYX", "xyz", "ZXZ", "yxy"):
        batch = rt.quaternion_from_euler(e, seq)
        for i in range(0, len(e), 7):
            np.testing.assert_array_equal(rt.quaternion_from_euler(e[i], seq), batch[i])


def test_strided_and_readonly_inputs() -> None:
    q = quaternion_batch(20, seed=6)
    wide = np.zeros((len(q), 8))
    wide[:, ::2] = q
    strided = wide[:, ::2]
    ro = q.copy()
    ro.flags.writeable = False
    ref = rt.matrix_from_quaternion(q)
    np.testing.assert_array_equal(rt.matrix_from_quaternion(strided), ref)
    np.testing.assert_array_equal(rt.matrix_from_quaternion(ro), ref)
    np.testing.assert_array_equal(rt.matrix_from_quaternion(strided[3]), ref[3])
    one = np.broadcast_to(q[0], (5, 4))  # read-only view with stride 0
    np.testing.assert_array_equal(rt.quaternion_multiply(one, q[:5]),
                                  rt.quaternion_multiply(q[0], q[:5]))


@pytest.mark.parametrize(
    "call",
    [
        lambda q: rt.quaternion_multiply(q, np.array([1.0, 0, 0, 0])),
        lambda q: rt.quaternion_multiply(np.array([1.0, 0, 0, 0]), q),
        lambda q: rt.rotate_vectors(q, np.array([1.0, 2.0, 3.0])),
        rt.matrix_from_quaternion,
    ],
)
@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_single_path_rejects_non_finite(call, bad) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"only finite numbers, got .* at index \(2,\)"):
        call(np.array([0.5, 0.5, bad, 0.5]))


def test_single_path_rejects_zero_and_non_finite_vectors() -> None:
    with pytest.raises(ValueError, match="must be non-zero"):
        rt.rotate_vectors(np.zeros(4), np.ones(3))
    with pytest.raises(ValueError, match="must be non-zero"):
        rt.matrix_from_quaternion(np.zeros(4))
    with pytest.raises(ValueError, match=r"vector must contain only finite.*index \(1,\)"):
        rt.rotate_vectors(np.array([1.0, 0, 0, 0]), np.array([0.0, np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"Euler angle triple must contain only finite"):
        rt.quaternion_from_euler(np.array([0.0, np.inf, 0.0]), "ZYX")


def test_overflow_is_an_error_not_a_silent_inf() -> None:
    big = np.array([1e200, 1e200, 0.0, 0.0])
    with pytest.raises(ValueError, match="overflow"):
        rt.quaternion_multiply(big, big)
    with pytest.raises(ValueError, match="overflow"):
        rt.quaternion_multiply(np.stack([big, big]), big)
    with pytest.raises(ValueError, match="overflow"):
        rt.rotate_vectors(np.array([1.0, 1.0, 1.0, 0.0]), np.full((2, 3), 1.5e308))
    with pytest.raises(ValueError, match="overflow"):
        rt.rotate_vectors(np.tile([1.0, 1.0, 1.0, 0.0], (2, 1)), np.full((2, 3), 1.5e308))


def test_zero_quaternion_index_in_pairing_kernels() -> None:
    q = np.tile([1.0, 0, 0, 0], (10, 1))
    q[7] = 0.0
    for call in (
        lambda: rt.rotate_vectors(q, np.ones((10, 3))),
        lambda: rt.slerp(q, q[0], 0.5),
        lambda: rt.nlerp(q[0], q, 0.5),
        lambda: rt.euler_from_quaternion(q, "XYZ"),
        lambda: rt.quaternion_inverse(q),
        lambda: rt.axis_angle_from_quaternion(q),
        lambda: rt.rotation_vector_from_quaternion(q),
    ):
        with pytest.raises(ValueError, match="flattened index 7"):
            call()


# --- identity and random: the count must be an integer -----------------------------------


@pytest.mark.parametrize(
    "f", [rt.identity_quaternion, rt.identity_matrix, rt.random_quaternion,
          rt.random_rotation_matrix],
)
@pytest.mark.parametrize("count", [2.5, 3.0, "3", True, False, np.float64(2.0), np.bool_(True),
                                   (2, 1.5), (2, "3"), [True], b"3", 1j])
def test_non_integer_count_is_a_value_error(f, count) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError) as exc:
        f(count)
    msg = str(exc.value)
    assert "non-negative int" in msg
    assert repr(count) in msg or type(count).__name__ in msg


@pytest.mark.parametrize(
    "f, tail",
    [(rt.identity_quaternion, (4,)), (rt.identity_matrix, (3, 3)),
     (rt.random_quaternion, (4,)), (rt.random_rotation_matrix, (3, 3))],
)
def test_integer_counts_still_work(f, tail) -> None:  # type: ignore[no-untyped-def]
    assert f(3).shape == (3, *tail)
    assert f(np.int32(2)).shape == (2, *tail)
    assert f((2, 0)).shape == (2, 0, *tail)
    assert f([1, np.int64(2)]).shape == (1, 2, *tail)
    with pytest.raises(ValueError, match="non-negative"):
        f(-1)
    with pytest.raises(ValueError, match="non-negative"):
        f((2, -1))


# --- the compiled helpers themselves ----------------------------------------------------


def test_atan2_matches_numpy_to_two_ulp() -> None:
    rng = np.random.default_rng(7)
    y = rng.normal(size=20_000) * np.exp(rng.normal(size=20_000) * 5)
    x = rng.normal(size=20_000) * np.exp(rng.normal(size=20_000) * 5)
    ours = np.array([K.atan2(a, b) for a, b in zip(y, x, strict=True)])
    ref = np.arctan2(y, x)
    assert (np.abs(ours - ref) <= 2 * np.spacing(np.abs(ref))).all()
    special = [0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 5e-324, 1e300, -1e300]
    for a in special:
        for b in special:
            r, ref1 = K.atan2(a, b), np.arctan2(a, b)
            assert abs(r - ref1) <= 2 * np.spacing(abs(ref1)), (a, b)
            assert np.signbit(r) == np.signbit(ref1), (a, b)


def test_every_kernel_has_one_signature_and_compiles_no_other() -> None:
    """One cache entry per kernel: parallel first compilations write the same entry."""
    dispatchers = [getattr(K, n) for n in dir(K) if hasattr(getattr(K, n), "signatures")]
    assert len(dispatchers) >= 20
    for d in dispatchers:
        assert len(d.signatures) == 1, d
        assert d._cache.__class__.__name__ == "FunctionCache", d  # cache=True
    with pytest.raises(TypeError, match="No matching definition"):
        K.multiply_rows(np.zeros((2, 4), dtype=np.float32), np.zeros((2, 4)), np.empty((2, 4)))


def test_import_and_warm_up_write_nothing_to_stderr() -> None:
    res = subprocess.run(
        [sys.executable, "-W", "error", "-c", "import rotations"],
        capture_output=True, text=True, check=False,
    )
    assert res.returncode == 0 and res.stderr == "", res.stderr
    assert _jit.warm_up() > 0
