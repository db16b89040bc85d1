"""rotations.figures.splines: the camera path, its measurements, figures and scene."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

import rotations as rt
from rotations.figures import splines as fig


def test_camera_keys_and_times() -> None:
    keys = fig.camera_keys()
    assert keys.shape == (len(fig.CAMERA_KEYS_DEG), 4)
    assert np.all(np.einsum("ij,ij->i", keys[1:], keys[:-1]) >= 0)
    u, n = fig.camera_times(True), fig.camera_times(False)
    assert u[0] == n[0] and u[-1] == n[-1] and np.ptp(np.diff(u)) < 1e-12 < np.ptp(np.diff(n))


def test_continuity_separates_corners_from_smooth_curves() -> None:
    jumps = fig.continuity()
    assert set(jumps) == set(fig.SCHEMES)
    assert min(jumps["piecewise slerp"][u].min() for u in (True, False)) > 0.1
    assert jumps["squad"][False].min() > 0.1 > 1e-7 > jumps["squad"][True].max()
    for name in ("timed squad", "Bézier", "B-spline"):
        assert max(jumps[name][u].max() for u in (True, False)) < 1e-7


def test_rms_grows_only_with_corners() -> None:
    coarse, fine = fig.rms_acceleration(False, 0.02), fig.rms_acceleration(False, 0.005)
    assert 1.8 < fine["piecewise slerp"] / coarse["piecewise slerp"] < 2.2
    for name in ("timed squad", "Bézier", "B-spline"):
        assert abs(fine[name] / coarse[name] - 1) < 0.05
    assert coarse["B-spline"] < coarse["timed squad"]


def test_figures_and_scene() -> None:
    jumps = fig.continuity()
    table = fig.continuity_table(jumps, fig.key_misses(False))
    assert table.count("<tr>") == 1 + len(fig.SCHEMES)
    f1 = fig.speed_figure(0.05)
    f2 = fig.rms_figure({u: fig.rms_acceleration(u, 0.05) for u in (True, False)})
    assert len(f1.axes) == len(fig.SCHEMES) and len(f2.axes) == 1
    plt.close("all")
    scene = fig.paths_scene(n_frames=13)
    assert len(scene.poses) == len(fig.SCHEMES) and len(str(scene.to_json())) < 300_000
    t = np.linspace(fig.CAMERA_TIMES[0], fig.CAMERA_TIMES[-1], 13)
    keys, times = fig.camera_keys(), fig.camera_times(False)
    for name, (curve, _) in fig.SCHEMES.items():
        got = scene.poses[name][:, :4].astype(float)
        assert rt.quaternion_angle_distance(got, curve(keys, t, times)).max() < 1e-5
