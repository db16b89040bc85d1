"""The figure helpers of the chapters on rotating with quaternions and on conventions."""

from __future__ import annotations

import numpy as np
import pytest

import rotations as rt
from rotations.figures import conventions as cv
from rotations.figures import quaternion_rotation as qr


def test_rodrigues_matches_quaternion_rotation():
    rng = np.random.default_rng(0)
    axes = rng.normal(size=(200, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-np.pi, np.pi, 200)
    v = rng.normal(size=(200, 3))
    q = rt.quaternion_from_axis_angle(axes, angles)
    assert np.allclose(qr.rodrigues(axes, angles, v), rt.rotate_vectors(q, v), atol=1e-12)


def test_naive_inverse_is_right_away_from_half_turns_and_fails_at_them():
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(100, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(0, 2.0, 100)
    R = rt.matrix_from_axis_angle(axes, angles)
    assert np.allclose(qr.naive_quaternion_from_matrix(R), rt.quaternion_from_matrix(R), atol=1e-12)
    half_turn = rt.matrix_from_axis_angle([1.0, 0.0, 0.0], np.pi)
    assert np.isnan(qr.naive_quaternion_from_matrix(half_turn)).any()


def test_inverse_error_sweep_orders_the_two_methods():
    sweep = qr.inverse_error_sweep(np.array([1.0, 1e-3, 1e-6, 1e-10]), n_axes=5)
    assert np.all(sweep["shepperd"] < 1e-15)
    assert sweep["naive"][0] < 1e-14
    assert sweep["naive"][2] > 1e-6  # ~eps / delta**2
    assert np.isnan(sweep["naive"][3]) or sweep["naive"][3] > 1e-2


def test_left_products_are_generically_not_pure():
    real = qr.left_product_real_parts(1000, np.random.default_rng(2))
    assert np.all(np.abs(real) > 0)
    # ... but a rotation quaternion whose axis is perpendicular to p keeps it pure.
    q = rt.quaternion_from_axis_angle([0.0, 0.0, 1.0], np.pi / 2)
    assert rt.quaternion_multiply(q, [0.0, 1.0, 0.0, 0.0])[0] == pytest.approx(0.0, abs=1e-16)


def test_rotation_scene_poses_follow_rodrigues():
    u, theta, p = np.array([0.3, -0.4, 0.87]), 2 * np.pi / 3, np.array([0.2, 0.9, 0.7])
    scene = qr.rotation_scene(u, theta, p, n_frames=5)
    tip0 = qr.rotated_tip(scene, 0)
    expected = qr.rodrigues(u / np.linalg.norm(u), theta, tip0)
    assert np.allclose(qr.rotated_tip(scene, scene.frame_count - 1), expected, atol=1e-5)
    assert len(scene.to_html()) < 300_000


def test_jpl_product_is_the_reversed_hamilton_product():
    rng = np.random.default_rng(3)
    p, q = rng.normal(size=(2, 100, 4))
    assert np.allclose(cv.jpl_multiply(p, q), rt.quaternion_multiply(q, p), atol=1e-12)
    assert np.allclose(cv.table_multiply(p, q, cv.HAMILTON), rt.quaternion_multiply(p, q))


def test_jpl_matrix_is_the_transpose_and_composes_in_order():
    rng = np.random.default_rng(4)
    p, q = rt.random_quaternion(50, rng), rt.random_quaternion(50, rng)
    C = cv.jpl_matrix
    assert np.allclose(C(p), np.swapaxes(rt.matrix_from_quaternion(p), -1, -2), atol=1e-12)
    assert np.allclose(C(cv.jpl_multiply(p, q)), C(p) @ C(q), atol=1e-12)


@pytest.mark.parametrize(
    "adapter, expected",
    [
        (
            cv.ROTATIONS_ADAPTER,
            {"ij": "ij = k", "scalar": "first", "z90_x": "+y", "upper": "intrinsic"},
        ),
        (
            cv.JPL_TOY_ADAPTER,
            {"ij": "ij = −k", "scalar": "last", "z90_x": "−y", "upper": "extrinsic"},
        ),
    ],
)
def test_probe_conventions(adapter, expected):
    result = cv.probe_conventions(adapter)
    for key, value in expected.items():
        assert result[key] == value, key


def test_probe_scipy():
    pytest.importorskip("scipy")
    result = cv.probe_conventions(cv.scipy_adapter())
    assert result["ij"] == "ij = k"
    assert result["scalar"] == "last"
    assert result["z90_x"] == "+y"
    assert result["upper"] == "intrinsic"
    assert result["lower"] == "extrinsic"


def test_unity_style_adapter_probes_like_a_right_handed_scalar_last_library():
    result = cv.probe_conventions(cv.UNITY_STYLE_ADAPTER)
    assert (result["scalar"], result["ij"], result["z90_x"], result["compose"]) == (
        "last", "ij = k", "+y", "right factor")
    rng = np.random.default_rng(3)
    q, v = rt.random_quaternion(128, rng), rng.normal(size=(128, 3))
    unity = cv.UNITY_STYLE_ADAPTER
    rotated = [unity.rotate(cv.to_scalar_last(a), b) for a, b in zip(q, v, strict=True)]
    assert np.allclose(rotated, rt.rotate_vectors(q, v), atol=1e-12)
