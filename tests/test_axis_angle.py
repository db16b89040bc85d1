"""Axis-angle and rotation vectors against matrices (Rodrigues)."""

from __future__ import annotations

import numpy as np
from helpers import mat_error, quaternions
from hypothesis import given
from hypothesis import strategies as st

import rotations as rt
from rotations.testing import assert_same_rotation

axes = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).filter(
    lambda a: np.linalg.norm(a) > 1e-3
)
angles = st.one_of(
    st.floats(-4 * np.pi, 4 * np.pi, allow_nan=False),
    st.sampled_from([0.0, 1e-12, np.pi, -np.pi, np.pi - 1e-9, 2 * np.pi, 1e-300]),
)


@given(axes, angles)
def test_rodrigues_matches_quaternion(axis: tuple[float, float, float], angle: float) -> None:
    R = rt.matrix_from_axis_angle(axis, angle)
    q = rt.quaternion_from_axis_angle(axis, angle)
    assert mat_error(R, rt.matrix_from_quaternion(q)) < 1e-14
    assert rt.is_rotation_matrix(R, atol=1e-14)


@given(axes, angles)
def test_matrix_axis_angle_round_trip(axis: tuple[float, float, float], angle: float) -> None:
    R = rt.matrix_from_axis_angle(axis, angle)
    ax2, an2 = rt.axis_angle_from_matrix(R)
    assert 0 <= an2 <= np.pi
    assert mat_error(rt.matrix_from_axis_angle(ax2, an2), R) < 1e-12


def test_axis_angle_from_matrix_near_zero_and_pi() -> None:
    n = np.array([2.0, -1.0, 2.0]) / 3
    for ang in (1e-14, 1e-8, np.pi - 1e-8, np.pi - 1e-14, np.pi):
        ax, an = rt.axis_angle_from_matrix(rt.matrix_from_axis_angle(n, ang))
        np.testing.assert_allclose(an, ang, rtol=1e-7, atol=1e-15)
        if ang > 1e-10:
            s = np.sign(ax @ n)
            np.testing.assert_allclose(s * ax, n, atol=1e-7)


@given(quaternions())
def test_rotation_vector_matrix(q: np.ndarray) -> None:
    R = rt.matrix_from_quaternion(q)
    r = rt.rotation_vector_from_matrix(R)
    assert mat_error(rt.matrix_from_rotation_vector(r), R) < 1e-12
    assert_same_rotation(rt.quaternion_from_rotation_vector(r), q, atol=1e-12)


def test_rotation_vector_small_angles_series() -> None:
    for th in (1e-3, 1e-5, 1e-9, 1e-20):
        r = np.array([th, 0.0, 0.0])
        q = rt.quaternion_from_rotation_vector(r)
        np.testing.assert_allclose(q, [np.cos(th / 2), np.sin(th / 2), 0, 0], rtol=1e-15, atol=0)
        np.testing.assert_allclose(rt.rotation_vector_from_quaternion(q), r, rtol=1e-14)


def test_broadcast_axis_angle() -> None:
    R = rt.matrix_from_axis_angle([0, 0, 1], np.linspace(0, 1, 5))
    assert R.shape == (5, 3, 3)
    q = rt.quaternion_from_axis_angle(np.eye(3), 0.5)
    assert q.shape == (3, 4)
