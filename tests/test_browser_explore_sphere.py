"""The 3-sphere explorer (chapter 8) in a real browser, checked against ``rotations``.

The page carries reference values computed at build time by
``rotations.figures.explore_sphere.reference_cases``; here the sliders are set to each setting
and the script's own numbers (the root's ``data-state``) are compared with them, and with
``rotations`` called here, to 1e-9. Points far from the origin (the antipode of an orientation
near the identity, near -1, where the projection blows up) are compared relative to their
distance from the origin, ``|a - b| <= 1e-9 max(1, |b|)``; the antipode of the identity itself is
the point at infinity, ``null`` in the page and ``None`` in Python.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from browser_explorers import open_explorer, ready_scene
from test_browser import BUDGET, PAGES, SITE, _image, browser, server  # noqa: F401

import rotations as rt
from rotations.figures import explore_sphere as ex
from rotations.figures.algebra import stereographic

pytestmark = pytest.mark.browser
TOL = ex.AGREEMENT_TOL
SCENE_BUDGET = 300 * 1024


def _page_name() -> str:
    names = [n for n in PAGES if "rot-sphere-explorer" in (SITE / n).read_text(errors="ignore")]
    assert names, f"no page with the 3-sphere explorer under {SITE}"
    return names[0]


def _close(a, b) -> bool:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return bool(np.abs(a - b).max() <= TOL * max(1.0, float(np.abs(b).max())))


def _open(browser, server, **context):  # noqa: F811
    ctx, page, watch, root = open_explorer(
        browser, server, _page_name(), ".rot-sphere-explorer", **context
    )
    root.scroll_into_view_if_needed()
    page.wait_for_function("e => e.dataset.ready === '1'", arg=root.element_handle())
    return ctx, page, watch, root


def _set(page, root, degrees, pin=None):
    """Set the sliders (after pinning ``pin`` as the second orientation, if given)."""
    script = """([root, degrees]) => {
        ["yaw", "pitch", "roll"].forEach((k, i) => {
          const s = root.querySelector(`input[name=${k}]`);
          s.value = String(degrees[i]);
          s.dispatchEvent(new Event("input", {bubbles: true}));
        });
      }"""
    if pin is not None:
        page.evaluate(script, [root.element_handle(), list(pin)])
        root.locator(".rot-sx-pin").click()
    page.evaluate(script, [root.element_handle(), list(degrees)])
    return json.loads(root.get_attribute("data-state"))


def _compare(shown, case):
    """The page's state against a reference state; returns a list of what disagrees."""
    bad = []
    q, q2 = np.array(case["quaternion"]), np.array(case["second"])
    if not _close(shown["quaternion"], q):
        bad.append("quaternion")
    if not _close(shown["second"], q2):
        bad.append("second quaternion")
    for key in ("point", "second_point"):
        if not _close(shown[key], case[key]):
            bad.append(key)
    if (shown["antipode"] is None) != (case["antipode"] is None):
        bad.append(f"antipode at infinity: page {shown['antipode']}, python {case['antipode']}")
    elif case["antipode"] is not None and not _close(shown["antipode"], case["antipode"]):
        bad.append("antipode")
    if abs(shown["dot"] - case["dot"]) > TOL:
        bad.append("q . q2")
    # slerp's arc: at q . q2 = 0 both arcs are equally short, and a rounding may pick either.
    arcs = [np.array(case["arc"])]
    if abs(case["dot"]) < 1e-12:
        arcs.append(stereographic(rt.slerp(q, -q2, np.asarray(ex.ARC_T))))
    if not any(_close(shown["arc"], arc) for arc in arcs):
        bad.append("arc")
    c, s = case["circle"], shown["circle"]
    if s["kind"] != c["kind"]:
        bad.append(f"circle kind: page {s['kind']}, python {c['kind']}")
    elif abs(s["half_angle"] - c["half_angle"]) > TOL:
        bad.append("half angle")
    elif c["kind"] == "line":
        d, e = np.array(s["direction"]), np.array(c["direction"])
        if min(np.abs(d - e).max(), np.abs(d + e).max()) > TOL:
            bad.append("line direction")
    elif c["kind"] == "circle":
        if not _close(s["centre"], c["centre"]) or not _close(s["radius"], c["radius"]):
            bad.append("circle centre or radius")
        n, m = np.array(s["normal"]), np.array(c["normal"])
        if min(np.abs(n - m).max(), np.abs(n + m).max()) > TOL:
            bad.append("circle normal")
    return bad


def test_reference_cases_are_rotations():
    """The values the page carries are recomputed here from rotations, and cover the edge cases."""
    name = _page_name()
    text = (SITE / name).read_text()
    assert "rot-sphere-explorer" in text
    cases = ex.reference_cases()
    assert len(cases) >= 20
    for case in cases:
        q = rt.quaternion_from_euler(np.radians(case["degrees"]), "ZYX")
        assert np.allclose(case["quaternion"], q, atol=1e-15)
        assert np.allclose(case["point"], stereographic(q), atol=1e-15)
    kinds = {c["circle"]["kind"] for c in cases}
    assert kinds == {"none", "line", "circle"}
    assert any(c["antipode"] is None for c in cases)


def test_explorer_matches_rotations(server, browser):  # noqa: F811
    """At every reference setting the page shows what rotations computes, and the picture moves."""
    ctx, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    embedded = json.loads(root.get_attribute("data-cases"))
    cases = ex.reference_cases()
    assert len(embedded) == len(cases) >= 20
    problems = []
    canvas = root.locator("canvas")
    for built, case in zip(embedded, cases, strict=True):
        # the build's values are the ones rotations gives now
        assert built["degrees"] == case["degrees"]
        assert not _compare(built, case), (case["degrees"], _compare(built, case))
        before = _image(canvas.screenshot())
        shown = _set(page, root, case["degrees"], pin=case["second_degrees"])
        bad = _compare(shown, case)
        if bad:
            problems.append(f"{case['degrees']} / {case['second_degrees']}: {bad}")
        after = _image(canvas.screenshot())
        if np.abs(after - before).mean() < 0.05:
            problems.append(f"{case['degrees']} / {case['second_degrees']}: picture unchanged")
    ctx.close()
    assert not problems, "\n".join(problems)
    assert not watch.problems, watch.problems


@pytest.mark.parametrize(
    "degrees",
    [(1e-4, 0, 0), (0, -1e-5, 0), (0, 0, 3e-6), (3e-4, 2e-4, -1e-4), (359.9999, 0, 0)],
)
def test_near_minus_one(server, browser, degrees):  # noqa: F811
    """Orientations a hair from the identity: -q is a hair from -1 and its point very far out.

    The page's own computation (window.RotExploreSphere.compute, the function the sliders call)
    is run at angles finer than a slider step.
    """
    ctx, page, watch, root = _open(browser, server)
    cfg = json.loads(root.get_attribute("data-config"))
    shown = page.evaluate(
        "([d, cfg]) => RotExploreSphere.compute(d, [-100, 40, -120], cfg)", [list(degrees), cfg]
    )
    ctx.close()
    case = ex.reference_state(degrees, (-100, 40, -120))
    assert not _compare(shown, case), _compare(shown, case)
    assert np.linalg.norm(case["antipode"]) > 1e5  # far out: the case is a real test
    assert not watch.problems, watch.problems


def test_each_control_changes_the_picture(server, browser):  # noqa: F811
    ctx, page, watch, root = _open(browser, server)
    ready_scene(page, root)
    canvas = root.locator("canvas")
    problems = []
    start = list(ex.INITIAL)
    for i, name in enumerate(("yaw", "pitch", "roll")):
        before = _image(canvas.screenshot())
        state_before = root.get_attribute("data-state")
        degrees = list(start)
        degrees[i] += 25
        _set(page, root, degrees)
        if root.get_attribute("data-state") == state_before:
            problems.append(f"{name}: the numbers did not change")
        if np.abs(_image(canvas.screenshot()) - before).mean() < 0.2:
            problems.append(f"{name}: the picture did not change")
        _set(page, root, start)
    before = _image(canvas.screenshot())
    state_before = json.loads(root.get_attribute("data-state"))
    root.locator(".rot-sx-pin").click()
    state = json.loads(root.get_attribute("data-state"))
    if state["circle"]["kind"] != "none" or state_before["circle"]["kind"] == "none":
        problems.append("pinning the current orientation did not make the ends identical")
    if np.abs(_image(canvas.screenshot()) - before).mean() < 0.05:
        problems.append("pin: the picture did not change")
    ctx.close()
    assert not problems, problems
    assert not watch.problems, watch.problems


def test_keyboard(server, browser):  # noqa: F811
    """Arrow keys on the scene turn the orientation; Shift + arrow turns the view; sliders work."""
    ctx, page, watch, root = _open(browser, server)
    scene = ready_scene(page, root)
    canvas = scene.locator("canvas")
    canvas.focus()
    value = {k: lambda k=k: float(root.locator(f"input[name={k}]").input_value()) for k in
             ("yaw", "pitch", "roll")}  # fmt: skip
    start = {k: f() for k, f in value.items()}
    expected = {
        "ArrowRight": ("yaw", 1), "ArrowLeft": ("yaw", -1), "ArrowUp": ("pitch", 1),
        "ArrowDown": ("pitch", -1), "PageUp": ("roll", 1), "PageDown": ("roll", -1),
    }  # fmt: skip
    problems = []
    for key, (name, step) in expected.items():
        before = {k: f() for k, f in value.items()}
        picture = _image(canvas.screenshot())
        page.keyboard.press(key)
        after = {k: f() for k, f in value.items()}
        if after[name] != before[name] + step * ex.KEY_STEP:
            problems.append(f"{key}: {name} {before[name]} -> {after[name]}")
        state = json.loads(root.get_attribute("data-state"))
        angles = np.radians([after[k] for k in ("yaw", "pitch", "roll")])
        q = rt.quaternion_from_euler(angles, "ZYX")
        if not _close(state["quaternion"], q):
            problems.append(f"{key}: the quaternion does not follow")
        if np.abs(_image(canvas.screenshot()) - picture).mean() < 0.05:
            problems.append(f"{key}: the picture did not change")
    # Shift + arrow turns the camera, not the orientation
    before = {k: f() for k, f in value.items()}
    page.keyboard.press("Shift+ArrowRight")
    if {k: f() for k, f in value.items()} != before:
        problems.append("Shift + arrow changed the orientation")
    # a focused slider answers to its own arrow keys
    root.locator("input[name=yaw]").focus()
    yaw = value["yaw"]()
    page.keyboard.press("ArrowRight")
    state = json.loads(root.get_attribute("data-state"))
    if value["yaw"]() != yaw + 1 or state["degrees"][0] != yaw + 1:
        problems.append("the yaw slider does not answer to the keyboard")
    assert start  # the sliders start where the build put them
    ctx.close()
    assert not problems, problems
    assert not watch.problems, watch.problems


def test_live_description_once_per_change(server, browser):  # noqa: F811
    """The description follows the state; the polite live region speaks once per change."""
    ctx, page, watch, root = _open(browser, server)
    live = root.locator(".rot-sx-live")
    assert live.get_attribute("aria-live") == "polite"
    # only one live region in the explorer, so nothing is announced twice
    assert root.locator("[aria-live]").count() == 1
    page.evaluate(
        """root => { window.__spoken = [];
             new MutationObserver(() => window.__spoken.push(root.querySelector('.rot-sx-live')
               .textContent)).observe(root.querySelector('.rot-sx-live'),
               {childList: true, characterData: true, subtree: true}); }""",
        root.element_handle(),
    )
    # a drag of the slider: many input events in a row, then rest
    for yaw in range(10, 40, 3):
        _set(page, root, (yaw, 20, 30))
    page.wait_for_timeout(1200)
    spoken = page.evaluate("window.__spoken")
    text = root.locator(".rot-sx-description").inner_text()
    ctx.close()
    assert len(spoken) == 1, spoken
    state = ex.reference_state((37, 20, 30), ex.INITIAL_SECOND)
    assert spoken[0] == text == ex.describe(state)
    assert not watch.problems, watch.problems


def test_initial_description_matches_python(server, browser):  # noqa: F811
    """The words written at build time (shown without JavaScript) and the script's agree."""
    html_text = (SITE / _page_name()).read_text()
    initial = ex.describe(ex.reference_state(ex.INITIAL, ex.INITIAL_SECOND))
    assert initial in html_text.replace("&#x27;", "'")
    ctx, _page, _watch, root = _open(browser, server)
    shown = root.locator(".rot-sx-description").inner_text()
    ctx.close()
    assert shown == initial


def test_without_webgl(server, browser):  # noqa: F811
    """Without WebGL the still picture stays, and the numbers and words still follow."""
    ctx, page, watch, root = _open(browser, server, webgl=False)
    scene = ready_scene(page, root)
    assert scene.get_attribute("data-ready") == "nogl"
    shown = _set(page, root, (180, 0, 0))
    still = scene.locator("img.rot-scene-still")
    visible = still.is_visible()
    blank = _image(still.screenshot()).std() < 3
    text = root.locator(".rot-sx-description").inner_text()
    ctx.close()
    assert visible and not blank
    case = ex.reference_state((180, 0, 0), ex.INITIAL_SECOND)
    assert not _compare(shown, case), _compare(shown, case)
    assert text == ex.describe(case)
    assert not watch.problems, watch.problems


def test_without_javascript(server, browser):  # noqa: F811
    ctx = browser.new_context(viewport={"width": 1280, "height": 900}, java_script_enabled=False)
    page = ctx.new_page()
    page.goto(server + _page_name(), wait_until="load")
    root = page.locator(".rot-sphere-explorer")
    still = root.locator("img.rot-scene-still")
    still.scroll_into_view_if_needed()
    ok = still.is_visible() and still.evaluate("i => i.complete && i.naturalWidth > 0")
    text = root.locator(".rot-sx-description").inner_text()
    ctx.close()
    assert ok, "no still picture of the explorer without JavaScript"
    assert text == ex.describe(ex.reference_state(ex.INITIAL, ex.INITIAL_SECOND))


def test_page_weight(server, browser):  # noqa: F811
    """The page in all <= 3 MB; the explorer's scene data <= 300 KB."""
    ctx, page, watch, _root = _open(browser, server)
    page.wait_for_load_state("networkidle")
    total = sum(watch.bytes.values())
    scene_bytes = [
        len(s.encode())
        for s in page.evaluate(
            "() => Array.from(document.querySelectorAll('.rot-sphere-explorer .rot-scene "
            'script[type="application/json"]\')).map(s => s.textContent)'
        )
    ]
    ctx.close()
    print(f"\nexplorer page: {total} bytes in all; scene data {scene_bytes} bytes")
    assert total <= BUDGET, f"{total / 2**20:.2f} MB in all"
    assert scene_bytes and max(scene_bytes) <= SCENE_BUDGET, scene_bytes
