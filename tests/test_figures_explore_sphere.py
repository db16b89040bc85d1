"""The 3-sphere explorer's Python side, the projection it shares with chapter 8, and Fig. 8.1."""

from __future__ import annotations

import json

import numpy as np
import pytest

import rotations as rt
from rotations.figures import algebra as fa
from rotations.figures import explore_sphere as ex


@pytest.fixture
def gen():
    return np.random.default_rng(816)


def test_stereographic_refuses_bad_input():
    for bad, words in (
        ([-1.0, 0, 0, 0], "must not be -1"),
        ([2.0, 0, 0, 0], "unit quaternions"),
        ([1.0, 0, 0], "shape (..., 4)"),
        ([np.nan, 0, 0, 1], "finite"),
    ):
        with pytest.raises(ValueError, match=words.replace("(", r"\(").replace(")", r"\)")):
            fa.stereographic(bad)


def test_stereographic_is_accurate_near_minus_one():
    """Near -1 the point runs off to infinity; its relative accuracy holds (no cancellation)."""
    for angle in (1e-3, 1e-6, 1e-9, 1e-12):
        axis = np.array([0.36, -0.48, 0.8])
        q = np.r_[-np.cos(angle / 2), np.sin(angle / 2) * axis]  # -q of a small turn about -axis
        exact = axis / np.tan(angle / 4)  # the shadow of -tan(angle/4) axis
        got = fa.stereographic(q)
        assert np.abs(got - exact).max() <= 1e-14 * np.linalg.norm(exact), angle


def test_stereographic_both_forms_agree(gen):
    q = rt.random_quaternion(400, gen)
    mid = q[np.abs(q[:, 0]) < 0.9]
    naive = mid[:, 1:] / (1 + mid[:, :1])
    assert np.allclose(fa.stereographic(mid), naive, rtol=1e-13, atol=1e-15)
    # the antipode is the shadow -p / |p|^2
    c = rt.quaternion_canonical(q)
    p = fa.stereographic(c)
    assert np.allclose(fa.stereographic(-c), -p / np.sum(p**2, axis=1, keepdims=True), rtol=1e-12)


def test_circumcircle(gen):
    centre, radius = gen.normal(size=3), 1.7
    e1, e2 = np.linalg.qr(gen.normal(size=(3, 2)))[0].T
    pts = [centre + radius * (np.cos(a) * e1 + np.sin(a) * e2) for a in (0.3, 2.0, 4.4)]
    c = ex.circumcircle(*pts)
    assert np.allclose(c["centre"], centre) and np.isclose(c["radius"], radius)
    assert np.isclose(abs(np.dot(c["normal"], np.cross(e1, e2))), 1)
    with pytest.raises(ValueError, match="collinear"):
        ex.circumcircle([0, 0, 0], [1, 1, 1], [2, 2, 2])


def test_great_circle_holds_every_point_of_slerp(gen):
    """The reported circle (or line) holds slerp's points, extrapolated too, and q, -q, q2, -q2."""
    for _ in range(30):
        q, q2 = rt.quaternion_canonical(rt.random_quaternion(2, gen))
        c = ex.great_circle(q, q2)
        assert c["kind"] == "circle"
        t = np.linspace(-3, 3, 41)
        pts = fa.stereographic(rt.slerp(q, q2, t))
        pts = np.vstack([pts, fa.stereographic(np.array([-q, q2, -q2]))])
        d = pts - c["centre"]
        scale = max(1.0, c["radius"])
        assert np.abs(np.linalg.norm(d, axis=1) - c["radius"]).max() < 1e-9 * scale
        assert np.abs(d @ c["normal"]).max() < 1e-9 * scale
        assert np.isclose(c["half_angle"], rt.quaternion_angle_distance(q, q2) / 2)


def test_great_circle_edge_cases():
    yaw = rt.quaternion_from_euler(np.radians([[30, 0, 0], [120, 0, 0]]), "ZYX")
    line = ex.great_circle(*yaw)
    assert line["kind"] == "line" and np.allclose(np.abs(line["direction"]), [0, 0, 1])
    one = ex.great_circle([1.0, 0, 0, 0], yaw[1])
    assert one["kind"] == "line" and np.allclose(np.abs(one["direction"]), [0, 0, 1])
    assert ex.great_circle(yaw[0], -yaw[0])["kind"] == "none"


def test_reference_cases_cover_the_edge_cases():
    cases = ex.reference_cases()
    assert len(cases) >= 20
    assert {c["circle"]["kind"] for c in cases} == {"none", "line", "circle"}
    assert any(c["antipode"] is None for c in cases)
    assert any(abs(c["quaternion"][0]) < 1e-15 for c in cases)
    assert any(c["dot"] < 0 for c in cases)
    for c in cases:
        q = rt.quaternion_from_euler(np.radians(c["degrees"]), "ZYX")
        assert np.allclose(c["quaternion"], q, atol=0)
        assert np.allclose(c["arc"][0], c["point"], atol=1e-14)
        end = fa.stereographic(np.sign(c["dot"] or 1) * np.array(c["second"]))
        assert np.allclose(c["arc"][-1], end, rtol=1e-9, atol=1e-12)


def test_explorer_html_and_weight():
    explorer = ex.SphereExplorer()
    page = explorer.to_html()
    scene = json.dumps(explorer.scene.to_json(), separators=(",", ":"))
    assert len(scene.encode()) <= 300 * 1024
    assert 'class="rot-sphere-explorer"' in page and "rot-scene-still" in page
    for name in ("yaw", "pitch", "roll"):
        assert f'name="{name}"' in page
    assert ex.describe(explorer.state) in page
    assert "Shift + arrow keys to turn the view" in page and "or arrow keys to turn;" not in page
    # the scene was built at the initial state: the marker of q sits at q's point
    pts = explorer.scene.world_points("q")
    assert np.allclose(pts.mean(axis=0), explorer.state["point"], atol=1e-6)


def test_script_is_inlined_outside_the_book_build(monkeypatch):
    monkeypatch.setenv("ROTBOOK_BUILD", "1")
    assert "RotExploreSphere" not in ex.SphereExplorer().to_html()
    monkeypatch.delenv("ROTBOOK_BUILD")
    assert "window.RotExploreSphere" in ex.SphereExplorer().to_html()


def test_clip_keeps_curves_inside_the_ball():
    pts = np.array([[0, 0, 0], [1, 0, 0], [5, 0, 0], [9, 0, 0], [np.nan] * 3, [0, 1, 0]], float)
    seg = ex._clip(pts).reshape(-1, 2, 3)
    assert np.linalg.norm(seg, axis=2).max() <= ex.VIEW_RADIUS + 1e-12
    assert np.allclose(seg[1], [[1, 0, 0], [ex.VIEW_RADIUS, 0, 0]])
    assert np.allclose(seg[2], 0) and np.allclose(seg[4], 0)


def test_great_circles_figure_draws():
    figure = fa.great_circles_figure(np.eye(3), fa.hopf_starts((np.pi / 4,), 3))
    left, right = figure.axes
    assert len(left.lines) >= 3 and len(right.get_legend().get_texts()) == 4
    labels = {t.get_text() for t in left.texts}
    assert {"i", "j", "k", "1"} <= labels
    assert fa._quaternion_label([0.5, 0, -0.5, 1]) == "0.50 − 0.50j + k"
