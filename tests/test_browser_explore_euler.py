"""The Euler sequence explorer (chapter 5) in a real browser, checked against ``rotations``.

The page carries reference cases that ``rotations`` computed at build time; here the controls
are set to each and the page's own matrix, quaternion, rate matrix E and its smallest singular
value are compared with the package's, and its lock warning with the package's singular value.
Then every control is driven (the picture must change), the keyboard is used, the live region
is counted, and the page is opened without WebGL and without JavaScript.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from browser_explorers import open_explorer, ready_scene
from test_browser import PAGES, SITE, _image, browser, server  # noqa: F401

from rotations import matrix_from_quaternion
from rotations.figures import explore_euler as ee

pytestmark = pytest.mark.browser

PAGE = "notebooks/05_gimbal_lock.html"
SCENE_BUDGET = 300 * 1024
PAGE_BUDGET = 3 * 2**20

SET = """([root, seq, degrees]) => {
  const select = root.querySelector("select[name=sequence]");
  if (select.value !== seq) {
    select.value = seq;
    select.dispatchEvent(new Event("change", {bubbles: true}));
  }
  degrees.forEach((d, k) => {
    const s = root.querySelector(`input[name=angle${k}]`);
    s.value = String(d);
    s.dispatchEvent(new Event("input", {bubbles: true}));
  });
}"""

READ = """root => {
  const v = (sel, key) => JSON.parse(root.querySelector(sel).dataset[key || "value"]);
  return {
    q: v(".rot-ee-quaternion"), R: v(".rot-ee-matrix"), sigma: v(".rot-ee-sigma"),
    singular: v(".rot-ee-sigma", "singular"), E: v(".rot-ee-sigma", "rateMatrix"),
    state: root.querySelector(".rot-ee-warning").dataset.state,
    description: root.querySelector(".rot-ee-description").textContent,
  };
}"""

# The model matrix (column-major 4x4, float32) of each posed mesh, as the viewer draws it.
MODELS = """root => {
  const v = root.querySelector(".rot-scene").rotViewer;
  const out = {};
  for (const m of v.meshes) out[m.name] = {model: Array.from(m.model), color: m.color.slice(0, 3)};
  return out;
}"""


def _open(browser, server, **context_args):  # noqa: F811
    if PAGE not in PAGES:
        pytest.fail(f"{PAGE} is not in the site at {SITE}", pytrace=False)
    return open_explorer(browser, server, PAGE, ".rot-euler-explorer", **context_args)


def _set(page, root, seq, degrees):
    page.evaluate(SET, [root.element_handle(), seq, list(degrees)])


def _shot(root):
    return _image(root.locator(".rot-scene canvas").screenshot())


def test_explorer_matches_rotations(server, browser):  # noqa: F811
    """At every build-time setting the page shows what rotations computes, to 1e-9."""
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    cases = json.loads(root.get_attribute("data-cases"))
    assert len(cases) >= 20
    options = root.locator("select[name=sequence] option").evaluate_all(
        "os => os.map(o => o.value)"
    )
    assert tuple(options) == ee.SEQUENCES
    assert {c["sequence"] for c in cases} == set(ee.SEQUENCES)
    tol = ee.AGREEMENT_TOL
    states = set()
    previous = None
    for case in cases:
        before = _shot(root)
        _set(page, root, case["sequence"], case["degrees"])
        shown = page.evaluate(READ, root.element_handle())
        where = f"{case['sequence']} {case['degrees']}"
        q, R = np.array(case["quaternion"]), np.array(case["matrix"])
        # The canonical sign (w >= 0) as rotations returns it; only where w is zero to rounding
        # may the two pick opposite signs of the same rotation.
        dq = np.abs(np.array(shown["q"]) - q).max()
        if abs(q[0]) < 1e-12:
            dq = min(dq, np.abs(np.array(shown["q"]) + q).max())
        assert dq < tol, where
        assert np.abs(np.array(shown["R"]) - R).max() < tol, where
        assert np.abs(np.array(shown["E"]) - np.array(case["rate_matrix"])).max() < tol, where
        assert np.abs(np.array(shown["singular"]) - case["singular_values"]).max() < tol, where
        assert abs(shown["sigma"] - case["singular_values"][-1]) < tol, where
        # The warning appears exactly where the package's singular value is below the threshold.
        expected = "locked" if case["locked"] else "near" if case["warn"] else "clear"
        assert shown["state"] == expected, (where, shown["state"], case["singular_values"])
        states.add(shown["state"])
        assert case["sequence"] in shown["description"], where
        # The rig is the sequence's: every mesh posed as explorer_euler.part_poses says.
        models = page.evaluate(MODELS, root.element_handle())
        poses = ee.part_poses(np.radians(case["degrees"]), case["sequence"])
        rig = np.array([matrix_from_quaternion(poses[name]) for name in sorted(poses)])
        for name, pose in poses.items():
            model = np.array(models[name]["model"]).reshape(4, 4).T[:3, :3]
            assert np.abs(model - matrix_from_quaternion(pose)).max() < 1e-6, (where, name)
        # Each ring, and its axis line, in the colour of the axis it turns about.
        for ring, axis in zip(ee.RINGS, ee.ring_axes(case["sequence"])[0], strict=True):
            hexa = ee.AXIS_COLORS[axis]
            rgb = [int(hexa[i : i + 2], 16) / 255 for i in (1, 3, 5)]
            for name in (ring, f"{ring}:axis"):
                assert np.allclose(models[name]["color"], rgb, atol=1e-6), (where, name)
        # Where the rig's parts move (a ring turned by +180° or -180° is the same picture),
        # the picture changes.
        if previous is not None and np.abs(rig - previous).max() > 1e-6:
            assert np.abs(_shot(root) - before).mean() > 0.1, f"the rig did not move for {where}"
        previous = rig
    assert states == {"clear", "near", "locked"}, states
    context.close()
    assert not watch.problems, watch.problems


def test_every_control_changes_the_picture(server, browser):  # noqa: F811
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    _set(page, root, "ZYX", (20, 30, 40))
    steps = [("select", "XZX"), ("angle0", "-60"), ("angle1", "75"), ("angle2", "150")]
    for name, value in steps:
        before = _shot(root)
        event = "change" if name == "select" else "input"
        selector = "select[name=sequence]" if name == "select" else f"input[name={name}]"
        root.locator(selector).evaluate(
            "(e, [v, kind]) => { e.value = v; e.dispatchEvent(new Event(kind, {bubbles: true})); }",
            [value, event],
        )
        assert np.abs(_shot(root) - before).mean() > 0.1, f"{name} = {value} did not change the rig"
    before = _shot(root)
    root.locator(".rot-pg-reset").click()
    assert np.abs(_shot(root) - before).mean() > 0.1, "Zero did not change the rig"
    values = [root.locator(f"input[name=angle{k}]").input_value() for k in range(3)]
    assert values == ["0", "0", "0"], values
    context.close()
    assert not watch.problems, watch.problems


def test_keyboard_drives_the_explorer(server, browser):  # noqa: F811
    """Sliders and the select box by keyboard; arrow keys on the scene turn the view."""
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    _set(page, root, "ZYX", (0, 89, 0))
    assert page.evaluate(READ, root.element_handle())["state"] == "near"
    pitch = root.locator("input[name=angle1]")
    pitch.focus()
    page.keyboard.press("ArrowRight")
    assert pitch.input_value() == "90"
    shown = page.evaluate(READ, root.element_handle())
    assert shown["state"] == "locked", shown
    select = root.locator("select[name=sequence]")
    select.focus()
    page.keyboard.press("ArrowDown")
    seq = select.input_value()
    assert seq != "ZYX" and seq in ee.SEQUENCES
    assert f"{seq}:" in root.locator(".rot-ee-angles").inner_text()
    # The slider names follow the letters of the new sequence.
    names = [root.locator(".rot-ee-name").nth(k).inner_text() for k in range(3)]
    assert names == [f"angle {k + 1} (about {seq[k].lower()})" for k in range(3)], names
    canvas = root.locator(".rot-scene canvas")
    canvas.focus()
    before = _shot(root)
    for _ in range(4):
        page.keyboard.press("ArrowLeft")
    assert np.abs(_shot(root) - before).mean() > 0.1, "the arrow keys did not turn the scene"
    context.close()
    assert not watch.problems, watch.problems


def test_one_polite_announcement_per_change(server, browser):  # noqa: F811
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    live = root.locator(".rot-ee-live")
    assert live.get_attribute("aria-live") == "polite"
    assert root.locator("[aria-live]").count() == 1
    slider = root.locator("input[name=angle1]")
    slider.focus()
    for _ in range(6):  # a key held down: six changes in quick succession, one announcement
        page.keyboard.press("ArrowRight")
    page.wait_for_timeout(1500)
    assert root.get_attribute("data-announcements") == "1"
    text = live.inner_text()
    assert "angle 2 = 6°" in text and "Quaternion" in text and "singular value" in text, text
    page.keyboard.press("ArrowLeft")
    page.wait_for_timeout(1500)
    assert root.get_attribute("data-announcements") == "2"
    assert "angle 2 = 5°" in live.inner_text()
    context.close()
    assert not watch.problems, watch.problems


def test_explorer_without_webgl(server, browser):  # noqa: F811
    """No WebGL: the still picture stays and the numbers still follow the controls."""
    context, page, watch, root = _open(browser, server, webgl=False)
    scene = ready_scene(page, root)
    assert scene.get_attribute("data-ready") == "nogl"
    _set(page, root, "zxz", (10, 0, 20))
    shown = page.evaluate(READ, root.element_handle())
    still = scene.locator("img.rot-scene-still").is_visible()
    context.close()
    assert not watch.problems, watch.problems
    assert still, "without WebGL the still picture is not shown"
    assert shown["state"] == "locked" and shown["sigma"] < ee.LOCK_SIGMA, shown


def test_explorer_without_javascript(server, browser):  # noqa: F811
    context, _page, _watch, root = _open(browser, server, java_script_enabled=False)
    root.scroll_into_view_if_needed()
    still = root.locator("img.rot-scene-still")
    assert still.is_visible() and still.evaluate("i => i.complete && i.naturalWidth > 0")
    assert (still.get_attribute("alt") or "").strip()
    assert _image(still.screenshot()).std() > 3, "the still picture is blank"
    assert not root.locator(".rot-ee-controls").is_visible(), "dead controls are shown"
    assert root.locator(".rot-ee-nojs").is_visible()
    assert root.locator(".rot-ee-quaternion").inner_text() == "(1.0000, 0.0000, 0.0000, 0.0000)"
    assert root.locator(".rot-ee-sigma").inner_text() == "1.0000"
    context.close()


def test_page_and_scene_weight(server, browser):  # noqa: F811
    """The chapter with the explorer within 3 MB in all, the explorer's scene data within 300 KB."""
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    page.wait_for_load_state("networkidle")
    scene_bytes = root.locator(".rot-scene script[type='application/json']").evaluate(
        "e => new TextEncoder().encode(e.textContent).length"
    )
    explorer_bytes = root.evaluate("e => new TextEncoder().encode(e.outerHTML).length")
    total = sum(watch.bytes.values())
    context.close()
    print(f"\n{PAGE}: {total / 2**20:.2f} MB in all; explorer scene data "
          f"{scene_bytes / 1024:.0f} KB; explorer HTML {explorer_bytes / 1024:.0f} KB")  # fmt: skip
    assert scene_bytes <= SCENE_BUDGET, scene_bytes
    assert total <= PAGE_BUDGET, total
    assert not watch.problems, watch.problems
