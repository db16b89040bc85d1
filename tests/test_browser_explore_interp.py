"""The interpolation explorer of the slerp chapter, in a real browser, against ``rotations``.

The page's script (``rotations/_static/rotexplore_interp.js``) computes slerp, nlerp, the ZYX Euler
lerp and the projected matrix lerp between two orientations set by its sliders. The page also
carries the same numbers computed by ``rotations`` at build time
(``rotations.figures.explore_interp.TEST_SETTINGS``); here each setting is fed to the controls
and the page's quaternions, angular speeds, path ratios, angle between the ends and ``q0·q1``
are compared with them. Then every control is driven and the picture must change; the keyboard
must work (sliders, arrow keys on the scene, Shift + arrows for the end pose); the live region
must speak once per change; without WebGL or JavaScript the numbers and a still picture remain;
and the page stays within its weight budget.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import test_browser as tb
from browser_explorers import open_explorer, ready_scene
from test_browser import BUDGET, PAGES, SITE, _image

from rotations.figures.explore_interp import BROWSER_TOL, METHODS

pytestmark = pytest.mark.browser
# The local HTTP server and the browser of the site's own browser test.
server = tb.server
browser = tb.browser
SCENE_BUDGET = 300 * 1024


def _explorer_page() -> str:
    names = [
        p for p in PAGES if 'class="rot-explore-interp"' in (SITE / p).read_text(errors="ignore")
    ]
    if not names:
        pytest.fail(f"no page with the interpolation explorer under {SITE}", pytrace=False)
    return names[0]


SET_JS = """([root, s]) => {
  const put = (name, value) => {
    const el = root.querySelector(`input[name="${name}"]`);
    el.value = String(value);
    el.dispatchEvent(new Event("input", {bubbles: true}));
  };
  ["yaw", "pitch", "roll"].forEach((k, i) => {
    put(`start-${k}`, s.start[i]);
    put(`end-${k}`, s.end[i]);
  });
  put("t", s.t);
  const box = root.querySelector('input[name="long"]');
  if (box.checked !== s.long) {
    box.checked = s.long;
    box.dispatchEvent(new Event("change", {bubbles: true}));
  }
}"""

READ_JS = """root => {
  const v = (el, key) => JSON.parse(el.dataset[key || "value"]);
  const out = {theta: v(root.querySelector(".rot-xi-theta")),
               dot: v(root.querySelector(".rot-xi-dot")),
               t: Number(root.querySelector('input[name="t"]').value),
               q: {}, speed: {}, ratio: {}, length: {}};
  for (const m of ["slerp", "nlerp", "euler", "matrix"]) {
    out.q[m] = v(root.querySelector(`.rot-xi-q[data-method="${m}"]`));
    out.speed[m] = v(root.querySelector(`.rot-xi-speed[data-method="${m}"]`));
    const r = root.querySelector(`.rot-xi-ratio[data-method="${m}"]`);
    out.ratio[m] = v(r);
    out.length[m] = v(r, "length");
  }
  return out;
}"""


def _open(browser, server, **context_args):
    return open_explorer(browser, server, _explorer_page(), ".rot-explore-interp", **context_args)


def _close(a, b, what):
    if a is None or b is None:
        assert a is None and b is None, f"{what}: page {a}, rotations {b}"
        return
    assert abs(a - b) <= BROWSER_TOL, f"{what}: page {a!r}, rotations {b!r} ({abs(a - b):.1e})"


def test_explorer_matches_rotations(server, browser):
    """At every setting the page carries, its numbers are the ones rotations computed."""
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    cases = json.loads(root.get_attribute("data-cases"))
    # Before any control is touched, each aircraft sits at its place in the grid.
    meta = json.loads(root.get_attribute("data-meta"))
    page.wait_for_function(
        "e => { const v = e.rotViewer; return v && v.byName.matrix.model[13] !== 0; }",
        arg=root.locator(".rot-scene").element_handle(),
    )
    places = page.evaluate(
        "e => Object.fromEntries(['slerp', 'nlerp', 'euler', 'matrix'].map("
        "m => [m, Array.from(e.rotViewer.byName[m].model.slice(12, 15))]))",
        root.locator(".rot-scene").element_handle(),
    )
    for m in METHODS:
        assert np.allclose(places[m], meta["offsets"][m], atol=1e-6), (m, places[m])
    assert len(cases) >= 20
    assert any(c["dot"] < 0 for c in cases), "no setting with q0·q1 < 0"
    assert any(c["theta"] == 0 for c in cases), "no setting with identical ends"
    assert {0.0, 1.0} <= {c["t"] for c in cases}, "t = 0 and t = 1 are not both checked"
    assert any(c["long"] for c in cases), "the long way round is not checked"
    for case in cases:
        page.evaluate(SET_JS, [root.element_handle(), case])
        shown = page.evaluate(READ_JS, root.element_handle())
        where = f"{case['start']} -> {case['end']}, t = {case['t']}, long = {case['long']}"
        assert shown["t"] == case["t"], where
        _close(shown["theta"], case["theta"], f"angle between the ends at {where}")
        _close(shown["dot"], case["dot"], f"q0·q1 at {where}")
        for m in METHODS:
            q, ref = shown["q"][m], case["q"][m]
            if q is None or ref is None:
                assert q is None and ref is None, f"{m} q at {where}: page {q}, rotations {ref}"
            else:
                q, ref = np.array(q), np.array(ref)
                err = min(np.abs(q - ref).max(), np.abs(q + ref).max())
                assert err <= BROWSER_TOL, f"{m} quaternion at {where}: {q} vs {ref} ({err:.1e})"
            _close(shown["speed"][m], case["speed"][m], f"{m} angular speed at {where}")
            _close(shown["ratio"][m], case["ratio"][m], f"{m} path ratio at {where}")
            _close(shown["length"][m], case["length"][m], f"{m} path length at {where}")
    # Ends half a turn apart: at t = 1/2 matrix lerp has no nearest rotation, and says so.
    half = {"start": [0, 0, 0], "end": [180, 0, 0], "t": 0.5, "long": False}
    page.evaluate(SET_JS, [root.element_handle(), half])
    assert root.locator('.rot-xi-q[data-method="matrix"]').inner_text() == "undefined"
    assert root.locator('.rot-xi-q[data-method="slerp"]').inner_text() != "undefined"
    context.close()
    assert not watch.problems, watch.problems


def _pictures(root):
    scene = _image(root.locator("canvas").screenshot())
    return scene, _image(root.locator(".rot-xi-plot").screenshot())


def _changed(a, b):
    return np.abs(a - b).mean() > 0.05


def test_every_control_changes_the_picture(server, browser):
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    default = json.loads(root.get_attribute("data-cases"))[0]
    moves = {
        "start-yaw": 60, "start-pitch": -40, "start-roll": 80,
        "end-yaw": -30, "end-pitch": 50, "end-roll": -120, "t": 0.8,
    }  # fmt: skip
    unmoved = []
    for name, value in moves.items():
        page.evaluate(SET_JS, [root.element_handle(), default])
        scene_before, plot_before = _pictures(root)
        page.evaluate(
            """([root, name, value]) => {
                 const el = root.querySelector(`input[name="${name}"]`);
                 el.value = String(value);
                 el.dispatchEvent(new Event("input", {bubbles: true})); }""",
            [root.element_handle(), name, value],
        )
        scene_after, plot_after = _pictures(root)
        if not _changed(scene_before, scene_after):
            unmoved.append(f"{name}: the aircraft did not move")
        # The ends change the speed curves; t moves the marker of the current t.
        if not _changed(plot_before, plot_after):
            unmoved.append(f"{name}: the speed plot did not change")
    page.evaluate(SET_JS, [root.element_handle(), default])
    scene_before, plot_before = _pictures(root)
    root.locator('input[name="long"]').check()
    scene_after, plot_after = _pictures(root)
    if not _changed(scene_before, scene_after):
        unmoved.append("long way round: the aircraft did not move")
    if not _changed(plot_before, plot_after):
        unmoved.append("long way round: the speed plot did not change")
    context.close()
    assert not unmoved, unmoved
    assert not watch.problems, watch.problems


def test_explorer_by_keyboard(server, browser):
    """Sliders by arrow keys; arrow keys on the scene turn the view, Shift + arrows the end pose."""
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    ends = 'input[name^="end-"]'

    def end_values():
        return [root.locator(ends).nth(i).input_value() for i in range(3)]

    t = root.locator('input[name="t"]')
    t.focus()
    before = _image(root.locator("canvas").screenshot())
    page.keyboard.press("ArrowRight")
    assert t.input_value() == "0.36", t.input_value()
    assert root.locator(".rot-xi-tval").inner_text() == "0.36"
    assert _changed(before, _image(root.locator("canvas").screenshot())), "t key: no motion"
    yaw = root.locator('input[name="start-yaw"]')
    yaw.focus()
    q_before = root.locator('.rot-xi-q[data-method="slerp"]').inner_text()
    page.keyboard.press("ArrowLeft")
    assert root.locator('.rot-xi-q[data-method="slerp"]').inner_text() != q_before
    checkbox = root.locator('input[name="long"]')
    checkbox.focus()
    page.keyboard.press("Space")
    assert checkbox.is_checked(), "Space did not tick the long way round"
    page.keyboard.press("Space")
    # Arrow keys on the scene turn the camera and leave the poses alone.
    canvas = root.locator("canvas")
    canvas.focus()
    start = end_values()
    before = _image(canvas.screenshot())
    page.keyboard.press("ArrowLeft")
    assert _changed(before, _image(canvas.screenshot())), "arrow key on the scene: no turn"
    assert end_values() == start
    # Shift + arrow keys turn the end pose; the end sliders follow.
    before = _image(canvas.screenshot())
    page.keyboard.press("Shift+ArrowRight")
    assert end_values() != start, "Shift + arrow did not turn the end pose"
    assert _changed(before, _image(canvas.screenshot()))
    # And Shift + drag (the arcball on the aircraft) does it with the mouse.
    start = end_values()
    box = canvas.bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.keyboard.down("Shift")
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 60, cy + 30, steps=6)
    page.mouse.up()
    page.keyboard.up("Shift")
    assert end_values() != start, "Shift + drag did not turn the end pose"
    context.close()
    assert not watch.problems, watch.problems


def test_live_region_speaks_once_per_change(server, browser):
    context, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    live = root.locator(".rot-xi-live")
    assert live.get_attribute("aria-live") == "polite"
    assert root.locator("[aria-live]").count() == 1, "more than one live region"
    page.evaluate(
        """e => { window.__spoken = 0;
             new MutationObserver(() => window.__spoken++)
               .observe(e, {childList: true, characterData: true, subtree: true}); }""",
        live.element_handle(),
    )
    # A drag of the t slider: many input events in a row.
    page.evaluate(
        """root => { const el = root.querySelector('input[name="t"]');
             for (let k = 0; k <= 20; k++) { el.value = String(k / 20);
               el.dispatchEvent(new Event("input", {bubbles: true})); } }""",
        root.element_handle(),
    )
    page.wait_for_timeout(1500)
    assert page.evaluate("window.__spoken") == 1
    text = live.inner_text()
    assert "t 1.00" in text and "apart" in text and "slerp" in text, text
    root.locator('input[name="long"]').check()
    page.wait_for_timeout(1500)
    assert page.evaluate("window.__spoken") == 2
    assert "long way round" in live.inner_text()
    context.close()
    assert not watch.problems, watch.problems


def test_explorer_without_webgl(server, browser):
    """Without WebGL the still picture stays and the numbers still follow the controls."""
    context, page, watch, root = _open(browser, server, webgl=False)
    scene = ready_scene(page, root)
    assert scene.get_attribute("data-ready") == "nogl"
    case = next(c for c in json.loads(root.get_attribute("data-cases")) if c["dot"] < 0)
    page.evaluate(SET_JS, [root.element_handle(), case])
    shown = page.evaluate(READ_JS, root.element_handle())
    still = scene.locator("img.rot-scene-still").is_visible()
    context.close()
    assert still, "without WebGL the still picture is not shown"
    _close(shown["dot"], case["dot"], "q0·q1 without WebGL")
    q, ref = np.array(shown["q"]["slerp"]), np.array(case["q"]["slerp"])
    assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) <= BROWSER_TOL
    assert not watch.problems, watch.problems


def test_explorer_without_javascript(server, browser):
    """Without JavaScript: the still picture, its alt text, the plot and the default numbers."""
    context, _page, _watch, root = _open(browser, server, java_script_enabled=False)
    root.scroll_into_view_if_needed()
    still = root.locator("img.rot-scene-still")
    assert still.is_visible() and still.evaluate("i => i.complete && i.naturalWidth > 0")
    assert "Four aircraft" in (still.get_attribute("alt") or "")
    assert _image(still.screenshot()).std() > 3, "the still picture is blank"
    curves = root.locator(".rot-xi-curve")
    assert curves.count() == len(METHODS)
    assert all(len(curves.nth(i).get_attribute("points")) > 100 for i in range(len(METHODS)))
    default = json.loads(root.get_attribute("data-cases"))[0]
    slerp_text = root.locator('.rot-xi-q[data-method="slerp"]').inner_text()
    shown = np.array([float(x) for x in slerp_text.strip("()").split(",")])
    assert np.abs(shown - np.array(default["q"]["slerp"])).max() < 1e-4, slerp_text
    context.close()


def test_explorer_page_weight(server, browser):
    """The page and all it loads stay within 3 MB; the explorer's scene data within 300 KB."""
    context, page, watch, root = _open(browser, server)
    page.wait_for_load_state("networkidle")
    scene_bytes = len(root.locator(".rot-scene script[type='application/json']").text_content())
    total = sum(watch.bytes.values())
    context.close()
    print(f"\nexplorer page {total / 2**20:.2f} MB in all; scene data {scene_bytes / 1024:.0f} KB")
    assert total <= BUDGET, f"{total / 2**20:.2f} MB, over {BUDGET / 2**20:.0f} MB"
    assert scene_bytes <= SCENE_BUDGET, f"scene data {scene_bytes / 1024:.0f} KB, over 300 KB"
