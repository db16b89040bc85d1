"""Figure and scene builders of the interpolation and slerp chapters."""

from __future__ import annotations

import json

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt

import rotations as rt
from rotations.figures import keyframe_paths as fig

SCENE_LIMIT = 300_000


def test_lerp_defects_closed_form() -> None:
    theta = np.radians([30.0, 90.0, 150.0, 180.0])[:, None]
    t = np.linspace(0, 1, 11)[None, :]
    det, orth = fig.lerp_defects(theta, t)
    shrink = 2 * t * (1 - t) * (1 - np.cos(theta))
    np.testing.assert_allclose(det, 1 - shrink, atol=1e-12)
    np.testing.assert_allclose(orth, np.sqrt(2) * shrink, atol=1e-12)


def test_paths_end_at_keyframes() -> None:
    t, paths = fig.interpolation_paths(31)
    R0, R1 = fig.keyframe_matrices()
    for name, R in paths.items():
        assert R.shape == (31, 3, 3)
        np.testing.assert_allclose(R[0], R0, atol=1e-12, err_msg=name)
        np.testing.assert_allclose(R[-1], R1, atol=1e-12, err_msg=name)
    mid, speed = fig.angular_speed(paths["slerp"], t)
    total = rt.quaternion_angle_distance(*(rt.quaternion_from_matrix(R) for R in (R0, R1)))
    np.testing.assert_allclose(speed, total, rtol=1e-9)
    assert mid.shape == (30,)


def test_unwrap_angles() -> None:
    out = fig.unwrap_angles([3.0, 0.0, -3.0], [-3.0, 0.5, 3.0])
    np.testing.assert_allclose(out, [-3.0 + 2 * np.pi, 0.5, 3.0 - 2 * np.pi])


def test_sequence_lengths_at_least_geodesic() -> None:
    lengths = fig.sequence_lengths(121)
    assert set(lengths) == set(fig.INTRINSIC_SEQUENCES)
    assert min(min(v) for v in lengths.values()) > 1 - 1e-9
    assert lengths["ZYX"][0] > 2 * lengths["ZYX"][1] > 2


def test_nlerp_deviation_and_threshold() -> None:
    thetas = np.radians([10.0, 60.0, 120.0])
    closed = 1 - fig.nlerp_speed_ratio(thetas, 0.0)
    np.testing.assert_allclose(fig.nlerp_deviation(thetas, 2001), closed, rtol=2e-2)
    star = fig.nlerp_threshold(0.01)
    assert abs(1 - fig.nlerp_speed_ratio(star, 0.0) - 0.01) < 1e-12
    # the ends are always the worse: slower there than faster in the middle
    theta = np.linspace(0.01, np.pi, 50)
    assert np.all(1 - fig.nlerp_speed_ratio(theta, 0) > fig.nlerp_speed_ratio(theta, 0.5) - 1)


def test_small_angle_errors_flags_nan() -> None:
    def broken(q0, q1, t):
        return np.full((len(t), 4), np.nan)

    assert np.isnan(fig.small_angle_errors(broken, [1e-3])).all()
    assert fig.small_angle_errors(lambda a, b, t: rt.slerp(a, b, t), [1e-9, 0.1]).max() == 0


def test_tube_mesh() -> None:
    curve = np.column_stack(
        [np.cos(np.linspace(0, 1, 10)), np.sin(np.linspace(0, 1, 10)), np.zeros(10)]
    )
    tube = fig.tube(curve, 0.01, sides=5)
    assert tube.n_points == 50
    assert tube.n_cells == 45
    np.testing.assert_allclose(
        np.linalg.norm(np.asarray(tube.points).reshape(10, 5, 3) - curve[:, None], axis=2), 0.01
    )


def _size(scene) -> int:
    return len(json.dumps(scene.to_json(), separators=(",", ":")))


def test_nose_scene() -> None:
    scene = fig.nose_path_scene()
    assert _size(scene) < SCENE_LIMIT
    assert {"start", "end", "sphere", "path: slerp"} <= {i.name for i in scene.items}


def test_long_way_scene() -> None:
    scene = fig.long_way_scene(24)
    assert _size(scene) < SCENE_LIMIT
    assert scene.frame_count == 24
    q0, q1 = (rt.quaternion_from_euler(a, "ZYX") for a in fig.LONG_WAY_ZYX)
    assert q0 @ q1 < 0  # the converter's signs put the keyframes on opposite hemispheres
    for name in ("short", "long"):
        poses = scene.poses[name].astype(float)
        assert rt.quaternion_angle_distance(poses[-1, :4], q1) < 1e-6
        steps = rt.quaternion_angle_distance(poses[1:, :4], poses[:-1, :4]).sum()
        theta = rt.quaternion_angle_distance(q0, q1)
        expected = theta if name == "short" else 2 * np.pi - theta
        assert abs(steps - expected) < 1e-4


def test_comparison_scene() -> None:
    scene = fig.comparison_scene(30)
    assert _size(scene) < SCENE_LIMIT
    R1 = fig.keyframe_matrices()[1]
    for name in ("slerp", "Euler ZYX", "matrix lerp"):
        end = scene.poses[name][-1, :4].astype(float)
        assert rt.quaternion_angle_distance(end, rt.quaternion_from_matrix(R1)) < 1e-6


def test_keyframe_jumps() -> None:
    jumps = fig.keyframe_jumps()
    assert jumps["squad"].max() < 1e-4
    assert jumps["piecewise slerp"].min() > 0.1


@pytest.mark.parametrize(
    "build",
    [
        fig.lerp_defect_figure,
        fig.squash_figure,
        fig.nose_path_figure,
        fig.speed_figure,
        lambda: fig.sequence_length_figure(fig.sequence_lengths(61)),
        fig.slerp_plane_figure,
        lambda: fig.speed_comparison_figure(2.5),
        fig.nlerp_deviation_figure,
        lambda: fig.small_angle_figure(lambda a, b, t: rt.slerp(a, b, t)),
        fig.keyframe_velocity_figure,
    ],
)
def test_figures_draw(build) -> None:
    figure = build()
    figure.canvas.draw()
    assert figure.axes
    plt.close(figure)
