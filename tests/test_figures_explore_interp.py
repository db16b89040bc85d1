"""The interpolation explorer's reference numbers (what the browser test compares the page with)."""

from __future__ import annotations

import numpy as np
import pytest

import rotations as rt
from rotations.figures import explore_interp as xi
from rotations.splines import slerp_no_flip


def test_settings_cover_the_edge_cases():
    cases = [xi.state(*s) for s in xi.TEST_SETTINGS]
    assert len(cases) >= 20
    assert any(c["dot"] < 0 for c in cases)
    assert any(c["theta"] == 0 and c["start"] == c["end"] for c in cases)
    assert {0.0, 1.0} <= {c["t"] for c in cases}
    assert any(c["long"] for c in cases) and any(not c["long"] for c in cases)


@pytest.mark.parametrize("setting", xi.TEST_SETTINGS)
def test_methods_are_the_package_functions(setting):
    start, end, t, long_way = setting
    q0, q1 = xi.ends(start, end)
    assert np.allclose(q0, rt.quaternion_from_euler(np.radians(start), "ZYX"), atol=0)
    qs = xi.method_quaternions(start, end, t, long_way)
    if long_way:
        sigma = -1.0 if q0 @ q1 < 0 else 1.0
        assert np.allclose(qs["slerp"], slerp_no_flip(q0, -sigma * q1, t), atol=1e-15)
        # the long way turns through 2π minus the angle between the ends
        turned = np.linalg.norm(rt.quaternion_log(rt.quaternion_multiply(
            rt.quaternion_conjugate(q0), -sigma * q1))) * 2  # fmt: skip
        assert abs(turned - (2 * np.pi - rt.quaternion_angle_distance(q0, q1))) < 1e-9
    else:
        assert np.allclose(qs["slerp"], rt.slerp(q0, q1, t), atol=0)
        assert np.allclose(qs["nlerp"], rt.nlerp(q0, q1, t), atol=0)
    R = rt.matrix_from_euler(rt.euler_lerp(np.radians(start), np.radians(end), t), "ZYX")
    assert rt.quaternion_angle_distance(qs["euler"], rt.quaternion_from_matrix(R)) < 1e-7
    if qs["matrix"] is not None:
        closed = xi.matrix_lerp_closed_form(q0, q1, t)
        assert rt.quaternion_angle_distance(closed, qs["matrix"]) < 1e-12


@pytest.mark.parametrize("setting", xi.TEST_SETTINGS)
def test_speeds_are_derivatives_of_the_paths(setting):
    start, end, t, long_way = setting
    t = min(max(t, 1e-4), 1 - 1e-4)
    h = 1e-6
    speeds = xi.method_speeds(start, end, t, long_way)
    around = xi.method_quaternions(start, end, np.array([t - h, t + h]), long_way)
    for name in xi.METHODS:
        if around[name] is None or speeds[name] is None:
            continue
        fd = rt.quaternion_angle_distance(around[name][0], around[name][1]) / (2 * h)
        assert abs(fd - speeds[name]) < 1e-5 * max(1.0, speeds[name]), name


def test_matrix_lerp_undefined_only_at_rank_one():
    assert xi.method_quaternions((0, 0, 0), (180, 0, 0), 0.5)["matrix"] is None
    assert xi.method_speeds((0, 0, 0), (180, 0, 0), 0.5)["matrix"] is None
    assert xi.method_quaternions((0, 0, 0), (180, 0, 0), 0.4)["matrix"] is not None
    with pytest.raises(ValueError, match="rank"):
        rt.nearest_rotation_matrix(rt.matrix_lerp(np.eye(3), np.diag([1.0, -1, -1]), 0.5))


def test_closed_form_matches_the_svd_at_random_pairs():
    rng = np.random.default_rng(7)
    a, b = rt.random_quaternion(300, rng), rt.random_quaternion(300, rng)
    t = rng.uniform(0, 1, 300)
    Ra, Rb = rt.matrix_from_quaternion(a), rt.matrix_from_quaternion(b)
    svd = rt.quaternion_from_matrix(rt.nearest_rotation_matrix(rt.matrix_lerp(Ra, Rb, t)))
    assert rt.quaternion_angle_distance(xi.matrix_lerp_closed_form(a, b, t), svd).max() < 1e-12


def test_html_carries_cases_and_a_still_picture():
    explorer = xi.InterpolationExplorer(settings=xi.TEST_SETTINGS[:2])
    page = explorer.to_html()
    assert page.count('class="rot-scene-still"') == 1 and "data:image/webp;base64," in page
    assert page.count('class="rot-xi-curve"') == len(xi.METHODS)
    assert 'aria-label="end yaw in degrees"' in page and 'name="long"' in page
    assert len(explorer.cases) == 2
