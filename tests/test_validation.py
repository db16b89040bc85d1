"""Every bad-input case: ValueError naming what was expected and what came."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import rotations as rt

Q = np.array([1.0, 0, 0, 0])
V = np.array([1.0, 2, 3])
R = np.eye(3)

QUAT_FUNCS = [
    lambda q: rt.quaternion_multiply(q, Q),
    lambda q: rt.quaternion_multiply(Q, q),
    rt.quaternion_conjugate,
    rt.quaternion_inverse,
    rt.quaternion_norm,
    rt.quaternion_normalize,
    rt.quaternion_canonical,
    lambda q: rt.rotate_vectors(q, V),
    rt.axis_angle_from_quaternion,
    rt.rotation_vector_from_quaternion,
    rt.matrix_from_quaternion,
    lambda q: rt.euler_from_quaternion(q, "ZYX"),
    lambda q: rt.slerp(q, Q, 0.5),
    lambda q: rt.slerp(Q, q, 0.5),
    lambda q: rt.nlerp(q, Q, 0.5),
    lambda q: rt.quaternion_angle_distance(q, Q),
]
NEEDS_ROTATION = [
    rt.quaternion_inverse,
    rt.quaternion_normalize,
    lambda q: rt.rotate_vectors(q, V),
    lambda q: rt.rotate_vectors(np.stack([q, Q]), np.stack([V, V])),
    rt.axis_angle_from_quaternion,
    rt.rotation_vector_from_quaternion,
    rt.matrix_from_quaternion,
    lambda q: rt.euler_from_quaternion(q, "ZYX"),
    lambda q: rt.euler_from_quaternion(q, "zxz"),
    lambda q: rt.slerp(q, Q, 0.5),
    lambda q: rt.slerp(Q, q, 0.5),
    lambda q: rt.nlerp(q, Q, 0.5),
    lambda q: rt.quaternion_angle_distance(q, Q),
]
MATRIX_FUNCS = [
    rt.quaternion_from_matrix,
    lambda m: rt.quaternion_from_matrix(m, nearest=True),
    rt.axis_angle_from_matrix,
    rt.rotation_vector_from_matrix,
    lambda m: rt.euler_from_matrix(m, "ZYX"),
    rt.is_rotation_matrix,
    rt.nearest_rotation_matrix,
    lambda m: rt.matrix_lerp(m, R, 0.5),
]


@pytest.mark.parametrize("f", QUAT_FUNCS)
@pytest.mark.parametrize("shape", [(3,), (3, 3), (5,), (2, 3), ()])
def test_quaternion_trailing_shape(f, shape) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"trailing shape \(4,\), got shape") as exc:
        f(np.ones(shape))
    assert str(shape).replace(",)", ")") in str(exc.value).replace(",)", ")")


def test_message_example() -> None:
    with pytest.raises(ValueError) as exc:
        rt.matrix_from_quaternion(np.eye(3))
    assert str(exc.value) == "q: quaternion must have trailing shape (4,), got shape (3, 3)"


@pytest.mark.parametrize("f", QUAT_FUNCS)
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_quaternion_non_finite(f, bad) -> None:  # type: ignore[no-untyped-def]
    q = np.array([[1.0, 0, 0, 0], [0.5, 0.5, bad, 0.5]])
    with pytest.raises(ValueError, match=r"only finite numbers, got .* at index \(1, 2\)"):
        f(q)


@pytest.mark.parametrize("f", NEEDS_ROTATION)
def test_zero_quaternion(f) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"must be non-zero \(.*\), got a zero quaternion"):
        f(np.zeros(4))


def test_zero_quaternion_index_in_large_batch() -> None:
    q = np.tile(Q, (20_000, 1))
    q[17_000] = 0.0
    with pytest.raises(ValueError, match="flattened index 17000"):
        rt.matrix_from_quaternion(q)


@pytest.mark.parametrize("f", MATRIX_FUNCS)
@pytest.mark.parametrize("shape", [(3,), (4, 4), (3, 4), (9,), (2, 4, 3)])
def test_matrix_trailing_shape(f, shape) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"trailing shape \(3, 3\), got shape"):
        f(np.ones(shape))


@pytest.mark.parametrize("f", MATRIX_FUNCS)
def test_matrix_non_finite(f) -> None:  # type: ignore[no-untyped-def]
    m = np.eye(3)
    m[1, 1] = np.nan
    with pytest.raises(ValueError, match="finite numbers, got nan"):
        f(m)


@pytest.mark.parametrize(
    "f",
    [
        lambda v: rt.rotate_vectors(Q, v),
        lambda v: rt.rotate_vectors(np.stack([Q, Q]), v),
        lambda v: rt.quaternion_from_axis_angle(v, 0.3),
        lambda v: rt.matrix_from_axis_angle(v, 0.3),
        rt.quaternion_from_rotation_vector,
        rt.matrix_from_rotation_vector,
        lambda v: rt.quaternion_from_euler(v, "ZYX"),
        lambda v: rt.matrix_from_euler(v, "xyz"),
        lambda v: rt.euler_lerp(v, V, 0.5),
    ],
)
def test_vector_shape_and_finiteness(f) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"trailing shape \(3,\), got shape \(4,\)"):
        f(np.ones(4))
    with pytest.raises(ValueError, match=r"trailing shape \(3,\), got shape \(2, 2\)"):
        f(np.ones((2, 2)))
    bad = np.ones((2, 3))
    bad[1, 0] = np.inf
    with pytest.raises(ValueError, match=r"finite numbers, got .*inf.* at index \(1, 0\)"):
        f(bad)


def test_zero_axis() -> None:
    for f in (rt.quaternion_from_axis_angle, rt.matrix_from_axis_angle):
        with pytest.raises(ValueError, match=r"rotation axis must be non-zero.*got a zero"):
            f([0.0, 0.0, 0.0], 1.0)


def test_non_finite_scalars() -> None:
    with pytest.raises(ValueError, match="angle: angle must contain only finite numbers, got nan"):
        rt.quaternion_from_axis_angle([1.0, 0, 0], np.nan)
    with pytest.raises(ValueError, match="angle must contain only finite"):
        rt.elementary_matrix("x", np.inf)
    with pytest.raises(ValueError, match="interpolation parameter must contain only finite"):
        rt.slerp(Q, Q, np.nan)
    with pytest.raises(ValueError, match="interpolation parameter must contain only finite"):
        rt.matrix_lerp(R, R, [0.1, np.inf])


@pytest.mark.parametrize(
    "seq", ["XYY", "XXY", "ZyX", "xyZ", "abc", "XY", "XYZX", "", "x y", 3, None, "xxx", "ZXz"]
)
def test_malformed_sequence(seq) -> None:  # type: ignore[no-untyped-def]
    for f in (
        lambda s: rt.quaternion_from_euler(V, s),
        lambda s: rt.matrix_from_euler(V, s),
        lambda s: rt.euler_from_quaternion(Q, s),
        lambda s: rt.euler_from_matrix(R, s),
        lambda s: rt.euler_lerp(V, V, 0.5, seq=s if s is not None else 0),
    ):
        with pytest.raises(ValueError) as exc:
            f(seq)
        msg = str(exc.value)
        assert "three letters from 'xyz'" in msg
        assert "uppercase (intrinsic" in msg and "lowercase" in msg
        assert "consecutive letters different" in msg
        assert f"got {seq!r}" in msg or (seq is None and "got 0" in msg)


def test_bad_axis_name() -> None:
    with pytest.raises(ValueError, match=r"axis must be one of 'x', 'y', 'z'.*got 'w'"):
        rt.elementary_matrix("w", 0.1)


def test_not_broadcastable() -> None:
    with pytest.raises(ValueError, match=r"q has leading shape \(2,\), v has leading shape \(3,\)"):
        rt.rotate_vectors(np.tile(Q, (2, 1)), np.ones((3, 3)))
    with pytest.raises(ValueError, match="broadcast"):
        rt.quaternion_multiply(np.ones((2, 4)), np.ones((5, 4)))
    with pytest.raises(ValueError, match="broadcast"):
        rt.slerp(np.ones((2, 4)), np.ones((2, 4)), np.ones(3))


def test_non_numeric() -> None:
    with pytest.raises(ValueError, match="real numeric array_like"):
        rt.quaternion_normalize(["a", "b", "c", "d"])
    with pytest.raises(ValueError, match="real numeric array_like"):
        rt.quaternion_normalize(np.ones(4) * 1j)


def test_non_rotation_matrix_message_names_tolerance() -> None:
    with pytest.raises(ValueError) as exc:
        rt.quaternion_from_matrix(np.diag([1.0, 1, -1]))
    msg = str(exc.value)
    assert "atol=1e-06" in msg and "det(R) = +1" in msg and "det = -1" in msg
    assert "nearest=True" in msg


def test_random_bad_arguments() -> None:
    with pytest.raises(ValueError, match="rng must be"):
        rt.random_quaternion(3, rng="seed")
    with pytest.raises(ValueError, match="non-negative"):
        rt.random_quaternion(-1)


def test_random_quaternion() -> None:
    q = rt.random_quaternion(10_000, np.random.default_rng(0))
    assert q.shape == (10_000, 4)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)
    # uniform over SO(3): E[w^2] = 1/4 for each component, E[trace R] = 0
    np.testing.assert_allclose((q**2).mean(axis=0), 0.25, atol=0.01)
    np.testing.assert_allclose(np.trace(rt.matrix_from_quaternion(q), axis1=1, axis2=2).mean(),
                               0.0, atol=0.05)
    np.testing.assert_array_equal(rt.random_quaternion(5, 42), rt.random_quaternion(5, 42))
    assert (rt.random_quaternion(100, 1, canonical=True)[:, 0] >= 0).all()
    assert rt.random_quaternion(rng=1).shape == (4,)
    assert rt.random_rotation_matrix((2, 3), 0).shape == (2, 3, 3, 3)
    assert rt.random_quaternion(0).shape == (0, 4)


def test_import_pulls_numpy_and_numba_only() -> None:
    # numba loads parts of scipy when it is installed (its version check, and scipy.linalg's
    # LAPACK bindings for its own linear algebra); the package itself never imports
    # scipy.spatial, sympy, numpy-quaternion or a plotting library.
    code = (
        "import sys, rotations; "
        "bad = [m for m in ('scipy.spatial', 'sympy', 'matplotlib', "
        "'quaternion', 'pyvista') if m in sys.modules]; "
        "bad += [m for m in ('numpy', 'numba') if m not in sys.modules]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stdout + res.stderr


def test_gimbal_lock_warning_is_user_warning() -> None:
    assert issubclass(rt.GimbalLockWarning, UserWarning)
