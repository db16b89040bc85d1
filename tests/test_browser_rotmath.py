"""The shared page arithmetic (``rotbook-math.js``, window.RotMath) in a real browser, against
``rotations``, at seeded points and at the half turns where the canonical sign decides.

Every explorer and the playground compute with it; their own browser tests check what they show.
This checks the module itself: each of the 24 Euler sequences, the canonical sign as
``rotations.conventions.CANONICAL_SIGN`` states it (w = +0.0 at a half turn), the matrix, the
rotated vector, slerp and the angle between two rotations.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_browser import PAGES, browser, server  # noqa: F401

import rotations as rt
from rotations.conventions import is_canonical
from rotations.figures.explore_euler import SEQUENCES

pytestmark = pytest.mark.browser
TOL = 1e-12
RNG = np.random.default_rng(18)


@pytest.fixture(scope="module")
def page(browser, server):  # noqa: F811
    context = browser.new_context()
    page = context.new_page()
    page.goto(server + PAGES[0], wait_until="load")
    page.wait_for_function("() => window.RotMath !== undefined")
    yield page
    context.close()


def test_euler_sequences_match_rotations(page):
    angles = RNG.uniform(-np.pi, np.pi, (12, 3))
    for seq in SEQUENCES:
        shown = np.array(
            page.evaluate(
                "([s, a]) => a.map((x) => RotMath.fromEuler(s, x))", [seq, angles.tolist()]
            )
        )
        assert np.abs(shown - rt.quaternion_from_euler(angles, seq)).max() < TOL, seq


def test_canonical_sign_is_the_conventions_rule(page):
    cases = [
        [0.0, -1, 0, 0],
        [-0.0, 0, 1, 0],
        [0.0, 0, 0, -1],
        [-0.0, 0, -0.6, 0.8],
        [-0.5, 0.5, 0.5, 0.5],
    ]
    shown = page.evaluate(
        "qs => qs.map((q) => { const c = RotMath.canonical(q); return [c, Object.is(c[0], -0)]; })",
        cases,
    )
    for q, (c, negative_zero) in zip(cases, shown, strict=True):
        assert not negative_zero, q
        assert is_canonical(np.array(c)), (q, c)
        assert np.array_equal(np.abs(c), np.abs(q)), (q, c)
    assert page.evaluate("RotMath.canonical([0.5, -0.5, 0.5, 0.5])") == [0.5, -0.5, 0.5, 0.5]


def test_matrix_rotate_slerp_and_distance_match_rotations(page):
    q0, q1 = rt.random_quaternion(50, RNG), rt.random_quaternion(50, RNG)
    v = RNG.normal(size=(50, 3))
    t = RNG.uniform(0, 1, 50)
    shown = page.evaluate(
        """([a, b, v, t]) => a.map((q, k) => ({
          R: RotMath.qmat3(q), p: RotMath.rotate(q, v[k]),
          s: RotMath.slerp(q, RotMath.nearer(q, b[k]), t[k]),
          d: RotMath.angleDistance(q, b[k]), m: RotMath.qmul(q, b[k]),
        }))""",
        [q0.tolist(), q1.tolist(), v.tolist(), t.tolist()],
    )
    R = np.array([s["R"] for s in shown]).reshape(-1, 3, 3)
    assert np.abs(R - rt.matrix_from_quaternion(q0)).max() < TOL
    assert np.abs(np.array([s["p"] for s in shown]) - rt.rotate_vectors(q0, v)).max() < TOL
    ref = np.array([rt.slerp(a, b, s) for a, b, s in zip(q0, q1, t, strict=True)])
    assert np.abs(np.array([s["s"] for s in shown]) - ref).max() < TOL
    dist = rt.quaternion_angle_distance(q0, q1)
    assert np.abs(np.array([s["d"] for s in shown]) - dist).max() < TOL
    assert np.abs(np.array([s["m"] for s in shown]) - rt.quaternion_multiply(q0, q1)).max() < TOL
