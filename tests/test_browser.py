"""The built site in a real browser: Debian's chromium, headless, driven by Playwright.

Every page is opened over a local HTTP server. A page fails on a console error, an uncaught
page error, a failed request or any request that leaves the local server; on a formula that
MathJax did not typeset; on a 3D scene that draws a blank picture or does not turn when dragged;
on an animation player that does not advance when Play is pressed.

Accessibility: axe-core (vendored from npm in ``tests/vendor``, run offline) checks every page in
the light and the dark theme against the WCAG 2.1 A and AA rules and fails on any critical or
serious violation. A wheel over a scene must scroll the page (only Ctrl + wheel zooms); with
JavaScript off every scene must show its still picture, caption and note; at 390 px nothing may
be cut off, and every region that scrolls sideways must be reachable by keyboard.
"""

from __future__ import annotations

import functools
import http.server
import io
import json
import os
import threading
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
# ROTBOOK_SITE points the test at another build (a chapter author's own output folder).
SITE = Path(os.environ.get("ROTBOOK_SITE", ROOT / "_build" / "html"))
CHROMIUM = "/usr/bin/chromium"
ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--enable-unsafe-swiftshader", "--disable-component-update", "--disable-sync",
    "--no-first-run", "--disable-quic",
]  # fmt: skip

pytestmark = pytest.mark.browser

#: An init script that makes every request for a WebGL context fail (a browser without WebGL).
NO_WEBGL = """(() => { const get = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
    return /webgl/.test(kind) ? null : get.call(this, kind, ...rest); }; })()"""


def _pages() -> list[str]:
    if not SITE.is_dir():
        return []
    skip = ("_static", "_sources", "_images", "_notebooks")
    return sorted(
        p.relative_to(SITE).as_posix()
        for p in SITE.rglob("*.html")
        if not p.relative_to(SITE).parts[0].startswith(skip)
    )


PAGES = _pages()
SCREENSHOTS = SITE.parent / "screenshots"
# Full-page screenshots to look at (desktop, phone, dark) cost more than the checks on a long page
# with live scenes; they are kept only on request: ROTBOOK_SCREENSHOTS=1.
KEEP_SCREENSHOTS = bool(os.environ.get("ROTBOOK_SCREENSHOTS"))
BUDGET = 3 * 2**20
#: Each page's transfer and load time, one record per page (see tools/report.py page-weights).
WEIGHTS_DIR = SITE.parent / "page_weights"
AXE = ROOT / "tests" / "vendor" / "axe.min.js"
AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
AXE_COLOUR_RULES = ["color-contrast", "link-in-text-block"]


def _scene_pages() -> list[str]:
    return [n for n in PAGES if 'class="rot-scene"' in (SITE / n).read_text(errors="ignore")]


SCENE_PAGES = _scene_pages()


def _slug(name: str) -> str:
    return name.removesuffix(".html").replace("/", "__")


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep the test output readable
        pass


@pytest.fixture(scope="module")
def server():
    if not SITE.is_dir():
        pytest.fail(f"no built site at {SITE}; run `make book` first", pytrace=False)
    handler = functools.partial(_Quiet, directory=str(SITE))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing; `make test` installs Debian's chromium", pytrace=False)
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        yield browser
        browser.close()


def _image(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


class PageWatch:
    """Collects everything a page does wrong while it is open."""

    def __init__(self, page, base: str):
        self.problems: list[str] = []
        self.bytes: dict[str, int] = {}
        page.on("console", self._console)
        page.on("pageerror", lambda err: self.problems.append(f"page error: {err}"))
        page.on(
            "requestfailed",
            lambda req: self.problems.append(f"failed request: {req.url} ({req.failure})"),
        )
        page.on("request", lambda req: self._request(req, base))
        page.on("response", self._response)

    def _response(self, response):
        if response.status >= 400:
            self.problems.append(f"HTTP {response.status} for {response.url}")
            return
        try:
            self.bytes[response.url] = len(response.body())
        except Exception:  # a redirect or a response with no body
            pass

    def _console(self, message):
        # A 404 is reported with its URL by _response; the console line carries no URL.
        if message.text.startswith("Failed to load resource"):
            return
        if message.type in ("error", "warning") and "GPU stall" not in message.text:
            self.problems.append(f"console {message.type}: {message.text}")

    def _request(self, request, base: str):
        if not request.url.startswith((base, "data:", "blob:", "about:")):
            self.problems.append(f"request leaves the local server: {request.url}")


def test_site_has_pages():
    assert PAGES, f"no pages found under {SITE}; run `make book` first"
    assert "index.html" in PAGES


@pytest.mark.parametrize("name", PAGES)
def test_page(name, server, browser):
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    watch = PageWatch(page, server)
    page.goto(server + name, wait_until="load")
    # Load-event time over loopback: from navigation start to the end of the load event.
    try:
        load_ms = page.evaluate(
            "() => { const n = performance.getEntriesByType('navigation')[0];"
            " return n ? n.loadEventEnd - n.startTime : -1; }"
        )
    except Exception:  # a page that redirects (index.html) has moved on already
        load_ms = -1.0
    page.wait_for_load_state("networkidle")
    _keep_screenshot(page, name, "desktop")
    problems = watch.problems

    # Every formula typeset by MathJax (served by the site itself).
    math_count = page.locator(".math").count()
    if math_count:
        page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.promise")
        page.evaluate("MathJax.startup.promise")
        untypeset = page.evaluate(
            "Array.from(document.querySelectorAll('.math'))"
            ".filter(e => !e.querySelector('mjx-container')).map(e => e.textContent.slice(0, 60))"
        )
        problems += [f"math not typeset: {t!r}" for t in untypeset]
        errors = page.evaluate(
            "Array.from(document.querySelectorAll('mjx-merror, [data-mjx-error]'))"
            ".map(e => (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 80))"
        )
        problems += [f"MathJax error: {t!r}" for t in errors]

    # Every 3D scene draws something and turns when dragged.
    scenes = page.locator(".rot-scene")
    for i in range(scenes.count()):
        scene = scenes.nth(i)
        scene.scroll_into_view_if_needed()
        page.wait_for_function(
            "e => e.dataset.ready === '1' || e.dataset.error", arg=scene.element_handle()
        )
        if scene.get_attribute("data-error"):
            problems.append(f"scene {i} failed: {scene.get_attribute('data-error')}")
            continue
        canvas = scene.locator("canvas")
        before = _image(canvas.screenshot())
        if before.std() < 3:
            problems.append(f"scene {i} is blank")
        box = canvas.bounding_box()
        cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        page.mouse.move(cx, cy)
        page.mouse.down()
        page.mouse.move(cx + 120, cy + 40, steps=8)
        page.mouse.up()
        after = _image(canvas.screenshot())
        if np.abs(after - before).mean() < 0.5:
            problems.append(f"scene {i} did not change after a drag")

    # Every animation player (image frames or scene keyframes) advances when Play is pressed.
    players = page.locator(".rot-player, .rot-scene:has(.rot-play)")
    for i in range(players.count()):
        player = players.nth(i)
        player.scroll_into_view_if_needed()
        start = player.get_attribute("data-frame")
        player.locator(".rot-play").click()
        try:  # a loaded machine may be slow to tick: allow a few seconds
            page.wait_for_function(
                "([e, s]) => e.dataset.frame !== s",
                arg=[player.element_handle(), start],
                timeout=5000,
            )
        except Exception:
            problems.append(f"player {i} did not advance after Play")
        player.locator(".rot-play").click()

    # Weight: the page and everything it loaded (shared theme, MathJax and viewer included).
    page.wait_for_load_state("networkidle")
    total = sum(watch.bytes.values())
    own = sum(b for url, b in watch.bytes.items() if "/_static/" not in url)
    # One record per page, so that browsers running in parallel (pytest-xdist) each add theirs;
    # tools/report.py page-weights gathers them into _build/page_weights.txt.
    WEIGHTS_DIR.mkdir(parents=True, exist_ok=True)
    (WEIGHTS_DIR / f"{_slug(name)}.tsv").write_text(f"{name}\t{total}\t{own}\t{load_ms}\n")
    context.close()
    if total > BUDGET:
        problems.append(f"{total / 2**20:.2f} MB in all, over the {BUDGET / 2**20:.0f} MB budget")
    assert not problems, f"{name}:\n  " + "\n  ".join(problems)


@pytest.mark.parametrize("name", PAGES)
def test_page_at_phone_width(name, server, browser):
    """Nothing overflows the viewport sideways on a phone; a screenshot is kept to look at."""
    context = browser.new_context(viewport={"width": 390, "height": 844}, device_scale_factor=1)
    page = context.new_page()
    page.goto(server + name, wait_until="load")
    page.wait_for_load_state("networkidle")
    _typeset(page)
    overflow = page.evaluate(
        "document.documentElement.scrollWidth - document.documentElement.clientWidth"
    )
    clipped = page.evaluate(CLIPPED_JS)
    unreachable = page.evaluate(UNREACHABLE_SCROLL_JS)
    small = page.evaluate(SMALL_FIGURE_TEXT_JS)
    _keep_screenshot(page, name, "phone")
    context.close()
    assert overflow <= 1, f"{name} is {overflow} px wider than a 390 px phone screen"
    assert not clipped, f"{name}: cut off at 390 px:\n  " + "\n  ".join(clipped)
    assert not small, f"{name}: figures whose labels fall below 9 px at 390 px:\n  " + "\n  ".join(
        small
    )
    assert not unreachable, (
        f"{name}: regions that scroll sideways but cannot be reached by keyboard:\n  "
        + "\n  ".join(unreachable)
    )


def test_playground_matches_rotations(server, browser):
    """The page's own script shows the quaternion and matrix that rotations computed."""
    pages = [p for p in PAGES if "playground" in p]
    assert pages, "no playground page in the site"
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    watch = PageWatch(page, server)
    page.goto(server + pages[0], wait_until="load")
    root = page.locator(".rot-playground")
    page.wait_for_function("e => e.dataset.ready === '1'", arg=root.element_handle())
    cases = json.loads(root.get_attribute("data-cases"))
    assert len(cases) >= 5
    saw_lock = False
    for case in cases:
        before = _image(root.locator("canvas").screenshot())
        page.evaluate(
            """([root, degrees]) => {
                 ["yaw", "pitch", "roll"].forEach((k, i) => {
                   const s = root.querySelector(`input[name=${k}]`);
                   s.value = String(degrees[i]);
                   s.dispatchEvent(new Event("input", {bubbles: true}));
                 });
               }""",
            [root.element_handle(), case["degrees"]],
        )
        shown_q = np.array(
            json.loads(root.locator(".rot-pg-quaternion").get_attribute("data-value"))
        )
        shown_R = np.array(json.loads(root.locator(".rot-pg-matrix").get_attribute("data-value")))
        q = np.array(case["quaternion"])
        assert min(np.abs(shown_q - q).max(), np.abs(shown_q + q).max()) < 1e-9, case
        assert np.abs(shown_R - np.array(case["matrix"])).max() < 1e-9, case
        locked = "rot-pg-locked" in (root.locator(".rot-pg-lock").get_attribute("class") or "")
        assert locked == (abs(case["degrees"][1]) == 90), case
        saw_lock |= locked
        if case["degrees"] != [0.0, 0.0, 0.0]:
            after = _image(root.locator("canvas").screenshot())
            assert np.abs(after - before).mean() > 0.2, f"the rig did not move for {case}"
    assert saw_lock, "no test case reached gimbal lock"
    context.close()
    assert not watch.problems, watch.problems


def test_search_finds_quaternion(server, browser):
    context = browser.new_context()
    page = context.new_page()
    page.goto(server + "search.html?q=quaternion", wait_until="load")
    page.wait_for_function("document.querySelectorAll('#search-results li').length > 0")
    assert page.locator("#search-results li").count() > 0
    context.close()


def test_light_dark_switch(server, browser):
    context = browser.new_context()
    page = context.new_page()
    page.goto(server + "index.html", wait_until="load")
    page.wait_for_load_state("networkidle")
    themes = set()
    button = page.locator(".theme-switch-button").first
    for _ in range(3):
        button.click()
        themes.add(page.evaluate("document.documentElement.dataset.theme"))
    context.close()
    assert {"light", "dark"} <= themes, f"the switch only gave {themes}"


def test_chapter_downloads_are_valid_notebooks(server, browser):
    import nbformat

    links = sorted((SITE / "_notebooks").glob("*.ipynb"))
    built = [p for p in sorted((ROOT / "notebooks").glob("*.md"))
             if (SITE / "notebooks" / f"{p.stem}.html").exists()]  # fmt: skip
    assert built and {p.stem for p in built} <= {p.stem for p in links}
    for path in links:
        nbformat.validate(nbformat.read(path, as_version=4))
    context = browser.new_context()
    page = context.new_page()
    page.goto(server + "notebooks/03_rotation_matrices.html", wait_until="load")
    href = page.locator(".rot-download a").get_attribute("href")
    body = page.request.get(server + "notebooks/" + href).body()
    notebook = nbformat.reads(body.decode(), as_version=4)
    assert any(c.cell_type == "code" for c in notebook.cells)
    context.close()


# ---- accessibility ----------------------------------------------------------------------------

# Elements cut off at the right by an ancestor that hides overflow, or running past the screen
# with no scroll box of their own.
CLIPPED_JS = """() => {
  const out = [];
  const vw = document.documentElement.clientWidth;
  const sel = ["mjx-container", "img", "table", "canvas", "pre", "svg"]
    .map((tag) => `article.bd-article ${tag}`).join(", ");
  for (const el of document.querySelectorAll(sel)) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if (el.closest("mjx-assistive-mml")) continue;
    let a = el.parentElement;
    let scrolls = false;
    while (a && a !== document.body) {
      const style = getComputedStyle(a);
      const ox = style.overflowX;
      if (ox === "auto" || ox === "scroll") { scrolls = true; break; }
      // overflow does not apply to inline boxes (MathJax's span.math has overflow: hidden)
      if ((ox === "hidden" || ox === "clip") && style.display !== "inline") {
        const ar = a.getBoundingClientRect();
        if (r.right > ar.right + 1 || r.left < ar.left - 1) {
          const what = (el.textContent || el.getAttribute("src") || "").trim().slice(0, 50);
          const by = `${a.tagName.toLowerCase()}.${[...a.classList].join(".")}`;
          out.push(`${el.tagName.toLowerCase()} ${what} cut off by ${by}`);
          break;
        }
      }
      a = a.parentElement;
    }
    if (!scrolls && r.right > vw + 1) {
      out.push(`${el.tagName.toLowerCase()} runs ${Math.round(r.right - vw)} px past the screen`);
    }
  }
  return out;
}"""

# Boxes that scroll sideways whose content the keyboard cannot reach (axe's
# scrollable-region-focusable rule, checked here at phone width).
UNREACHABLE_SCROLL_JS = """() => {
  const focusable = "a[href], button, input, select, textarea, summary, [tabindex]";
  const out = [];
  for (const el of document.querySelectorAll("article.bd-article *")) {
    if (el.scrollWidth <= el.clientWidth + 1) continue;
    const ox = getComputedStyle(el).overflowX;
    if (ox !== "auto" && ox !== "scroll") continue;
    if (el.closest("mjx-assistive-mml")) continue;
    if (el.tabIndex >= 0 || el.querySelector(focusable)) continue;
    out.push(`${el.tagName.toLowerCase()}.${[...el.classList].join(".")}: `
      + (el.textContent || "").trim().slice(0, 50));
  }
  return out;
}"""


# matplotlib draws labels at 10 pt and the book's figures are saved at 100 dpi (13.9 px at the
# picture's own size): a figure shown below 9/13.9 of its width has labels under 9 px.
SMALL_FIGURE_TEXT_JS = """() => {
  const least = 9 / (10 * 100 / 72);
  const out = [];
  for (const img of document.querySelectorAll(
    "article.bd-article .cell_output img, article.bd-article figure img")) {
    if (img.closest(".rot-scene, .rot-player") || !img.naturalWidth) continue;
    const scale = img.getBoundingClientRect().width / img.naturalWidth;
    if (scale < least - 0.005) {
      out.push(`${(img.getAttribute("alt") || img.src).slice(0, 60)}: labels at `
        + `${(13.9 * scale).toFixed(1)} px`);
    }
  }
  return out;
}"""


def _typeset(page) -> None:
    if page.locator(".math").count():
        page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.promise")
        page.evaluate("MathJax.startup.promise")
        page.wait_for_function(
            "document.documentElement.dataset.rotFormulasFitted === '1'", timeout=10000
        )
    page.wait_for_function("document.documentElement.dataset.rotFiguresFitted === '1'")


def _keep_screenshot(page, name: str, kind: str) -> None:
    if KEEP_SCREENSHOTS:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / f"{_slug(name)}-{kind}.png"), full_page=True)


def _axe(page, rules: list[str] | None = None) -> list[dict]:
    """Violations of the WCAG 2.1 A/AA rules, or of just ``rules`` when given."""
    if not page.evaluate("() => typeof window.axe !== 'undefined'"):
        page.add_script_tag(path=str(AXE))
    only = {"type": "rule", "values": rules} if rules else {"type": "tag", "values": AXE_TAGS}
    result = page.evaluate(
        "only => axe.run(document, {runOnly: only, resultTypes: ['violations']})", only
    )
    return result["violations"]


def test_colour_rules_are_axe_rules_of_the_tags(server, browser):
    """The dark-theme run checks rules that exist and belong to the tags the light run checks."""
    context = browser.new_context()
    page = context.new_page()
    # index.html only redirects: a page of its own keeps the context while axe is asked.
    page.goto(server + "book/intro.html", wait_until="load")
    page.wait_for_load_state("networkidle")
    page.add_script_tag(path=str(AXE))
    tags = page.evaluate(
        "names => names.map(n => (axe.getRules().find(r => r.ruleId === n) || {tags: []}).tags)",
        AXE_COLOUR_RULES,
    )
    context.close()
    for rule, its in zip(AXE_COLOUR_RULES, tags, strict=True):
        assert set(its) & set(AXE_TAGS), f"axe has no rule {rule!r} under {AXE_TAGS}: {its}"


def test_axe_is_vendored():
    head = AXE.read_text()[:200]
    assert "axe v4" in head, "tests/vendor/axe.min.js is not axe-core 4"
    assert (AXE.parent / "axe-core.LICENSE").exists()


def _serious(violations: list[dict], theme: str) -> list[str]:
    return [
        f"{theme}: {v['impact']} {v['id']}: {v['help']} ({len(v['nodes'])}x, e.g. "
        + ", ".join(" ".join(n["target"]) for n in v["nodes"][:3])
        + ")"
        for v in violations
        if v["impact"] in ("critical", "serious")
    ]


@pytest.mark.parametrize("name", PAGES)
def test_axe_wcag21_aa(name, server, browser):
    """No critical or serious WCAG 2.1 A/AA violation in either theme, with every scene live.

    The two themes share one DOM and differ only in colour: every rule runs in the light theme,
    the colour rules in both. The page is opened once, in one theme, then switched to the other as
    a reader's system setting switches it (the site follows ``prefers-color-scheme`` live).
    Pages alternate which theme they open in, so that across the site each theme is checked both
    as a fresh load and after a live switch.
    """
    first = "light" if PAGES.index(name) % 2 == 0 else "dark"
    second = "dark" if first == "light" else "light"
    context = browser.new_context(viewport={"width": 1280, "height": 900}, color_scheme=first)
    page = context.new_page()
    page.goto(server + name, wait_until="load")
    page.wait_for_load_state("networkidle")
    assert page.evaluate("document.documentElement.dataset.theme") == first
    _typeset(page)
    # Scenes are set up as they scroll near; set them all up so axe sees their controls.
    page.evaluate(
        "() => window.RotViewer && document.querySelectorAll('.rot-scene')"
        ".forEach(e => RotViewer.mount(e))"
    )
    bad = []
    for theme in (first, second):
        if theme == second:
            page.emulate_media(color_scheme=theme)
            page.wait_for_function(f"document.documentElement.dataset.theme === '{theme}'")
            # The theme's colour transitions (0.15 s, the search button's among them) must end
            # before axe reads colours, or it measures one half way between the two themes.
            page.evaluate(
                "() => Promise.all(document.getAnimations()"
                ".filter(a => isFinite(a.effect.getComputedTiming().endTime))"
                ".map(a => a.finished.catch(() => null)))"
            )
        if theme == "dark":
            _keep_screenshot(page, name, "dark")
        bad += _serious(_axe(page, None if theme == "light" else AXE_COLOUR_RULES), theme)
    context.close()
    assert not bad, f"{name}:\n  " + "\n  ".join(bad)


def test_math_is_readable_by_screen_readers(server, browser):
    """Every formula carries MathML (MathJax's assistive-mml) beside the glyphs it draws."""
    name = next(n for n in PAGES if (SITE / n).read_text(errors="ignore").count('class="math'))
    context = browser.new_context()
    page = context.new_page()
    page.goto(server + name, wait_until="load")
    _typeset(page)
    counts = page.evaluate(
        "() => [document.querySelectorAll('mjx-container').length,"
        " document.querySelectorAll('mjx-container mjx-assistive-mml math').length]"
    )
    context.close()
    assert counts[0] > 0 and counts[0] == counts[1], f"{name}: {counts}"


@pytest.mark.skipif(not SCENE_PAGES, reason="no page with a 3D scene")
def test_wheel_over_a_scene_scrolls_the_page(server, browser):
    """A wheel scrolls the page, Ctrl + wheel and the +/- keys zoom, 0 resets."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    watch = PageWatch(page, server)
    page.goto(server + SCENE_PAGES[0], wait_until="load")
    scene = page.locator(".rot-scene").first
    scene.scroll_into_view_if_needed()
    page.wait_for_function("e => e.dataset.ready === '1'", arg=scene.element_handle())
    box = scene.locator("canvas").bounding_box()
    page.evaluate("y => window.scrollBy(0, y)", box["y"] - 100)
    box = scene.locator("canvas").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    before = page.evaluate("window.scrollY")
    page.mouse.wheel(0, 300)
    page.wait_for_timeout(400)
    after = page.evaluate("window.scrollY")
    assert after > before + 50, f"a wheel over a scene did not scroll the page ({before}->{after})"
    assert scene.get_attribute("data-zoom") in (None, "1"), "a plain wheel zoomed the scene"
    box = scene.locator("canvas").bounding_box()
    page.evaluate("y => window.scrollBy(0, y)", box["y"] - 100)
    box = scene.locator("canvas").bounding_box()
    scrolled = page.evaluate("window.scrollY")
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.keyboard.down("Control")
    page.mouse.wheel(0, -300)
    page.keyboard.up("Control")
    page.wait_for_timeout(200)
    assert float(scene.get_attribute("data-zoom") or 1) < 1, "Ctrl + wheel did not zoom in"
    assert page.evaluate("window.scrollY") == scrolled, "Ctrl + wheel scrolled the page"
    scene.locator("canvas").focus()
    page.keyboard.press("0")
    assert float(scene.get_attribute("data-zoom")) == 1, "0 did not reset the view"
    page.keyboard.press("-")
    assert float(scene.get_attribute("data-zoom")) > 1, "the - key did not zoom out"
    scene.locator(".rot-zoom-in").click()
    scene.locator(".rot-zoom-in").click()
    assert float(scene.get_attribute("data-zoom")) < 1, "the + button did not zoom in"
    hint = scene.locator(".rot-hint").inner_text()
    assert "arrow keys" in hint and "Ctrl + wheel" in hint, hint
    context.close()
    assert not watch.problems, watch.problems


@pytest.mark.skipif(not SCENE_PAGES, reason="no page with a 3D scene")
@pytest.mark.parametrize("name", SCENE_PAGES)
def test_scenes_show_a_still_picture_without_javascript(name, server, browser):
    context = browser.new_context(
        viewport={"width": 1280, "height": 900}, java_script_enabled=False
    )
    page = context.new_page()
    page.goto(server + name, wait_until="load")
    scenes = page.locator(".rot-scene")
    problems = []
    for i in range(scenes.count()):
        scene = scenes.nth(i)
        scene.scroll_into_view_if_needed()
        still = scene.locator("img.rot-scene-still")
        if not still.count() or not still.is_visible():
            problems.append(f"scene {i}: no visible still picture")
            continue
        if not still.evaluate("img => img.complete && img.naturalWidth > 0"):
            problems.append(f"scene {i}: the still picture did not load")
        if not (still.get_attribute("alt") or "").strip():
            problems.append(f"scene {i}: the still picture has no alt text")
        if scene.locator("canvas").is_visible():
            problems.append(f"scene {i}: an empty canvas is shown")
        if scene.locator(".rot-controls").is_visible():
            problems.append(f"scene {i}: dead controls are shown")
        if not scene.locator(".rot-scene-note").is_visible():
            problems.append(f"scene {i}: no note saying the picture is still")
        caption = scene.locator("figcaption")
        if caption.count() and not caption.is_visible():
            problems.append(f"scene {i}: the caption is hidden")
        if _image(still.screenshot()).std() < 3:
            problems.append(f"scene {i}: the still picture is blank")
    if scenes.count():
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        scenes.first.screenshot(path=str(SCREENSHOTS / f"{_slug(name)}-nojs-scene.png"))
    context.close()
    assert not problems, f"{name}:\n  " + "\n  ".join(problems)


def test_playground_numbers_without_webgl(server, browser):
    """Without WebGL the scene stays a still picture and the readouts still follow the sliders."""
    pages = [p for p in PAGES if "playground" in p]
    assert pages, "no playground page in the site"
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    context.add_init_script(NO_WEBGL)
    page = context.new_page()
    watch = PageWatch(page, server)
    page.goto(server + pages[0], wait_until="load")
    root = page.locator(".rot-playground")
    page.wait_for_function("e => e.dataset.ready === '1'", arg=root.element_handle())
    scene = root.locator(".rot-scene")
    scene.scroll_into_view_if_needed()
    page.wait_for_function("e => e.dataset.ready === 'nogl'", arg=scene.element_handle())
    page.evaluate(
        """root => { const s = root.querySelector("input[name=pitch]");
             s.value = "90"; s.dispatchEvent(new Event("input", {bubbles: true})); }""",
        root.element_handle(),
    )
    q = json.loads(root.locator(".rot-pg-quaternion").get_attribute("data-value"))
    locked = "rot-pg-locked" in (root.locator(".rot-pg-lock").get_attribute("class") or "")
    still = scene.locator("img.rot-scene-still").is_visible()
    note = scene.locator(".rot-scene-note").inner_text()
    context.close()
    assert not watch.problems, watch.problems
    assert still, "without WebGL the scene's still picture is not shown"
    assert "no WebGL" in note, note
    half = np.sqrt(0.5)
    assert np.allclose(np.abs(q), [half, 0, half, 0], atol=1e-9), q
    assert locked, "pitch 90 degrees did not show gimbal lock without WebGL"


def test_players_expose_one_state_and_meaningful_frames(server, browser):
    """Play/Pause is one named button (no pressed state); frame sliders say frame and time."""
    names = [n for n in PAGES if 'class="rot-play"' in (SITE / n).read_text(errors="ignore")]
    if not names:
        pytest.skip("no animation on any page")
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    page.goto(server + names[0], wait_until="load")
    player = page.locator(".rot-player, .rot-scene:has(.rot-play)").first
    player.scroll_into_view_if_needed()
    page.wait_for_function("e => e.dataset.ready === '1'", arg=player.element_handle())
    play = player.locator(".rot-play")
    assert play.get_attribute("aria-pressed") is None
    play.click()
    assert play.inner_text() == "Pause" and play.get_attribute("aria-pressed") is None
    play.click()
    text = player.locator(".rot-frame").get_attribute("aria-valuetext") or ""
    context.close()
    assert "frame" in text and "time" in text, text


def test_every_control_shows_a_focus_ring(server, browser):
    """Theme buttons (the menu, Download, search, theme) and the book's own controls."""
    name = SCENE_PAGES[0] if SCENE_PAGES else "book/intro.html"
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    page.goto(server + name, wait_until="load")
    page.evaluate(
        "() => window.RotViewer && document.querySelectorAll('.rot-scene')"
        ".forEach(e => RotViewer.mount(e))"
    )
    page.keyboard.press("Tab")  # keyboard modality: focus() now shows :focus-visible
    selectors = [
        ".sidebar-toggle.primary-toggle", ".dropdown-toggle", ".theme-switch-button",
        ".rot-download a", "details summary", ".rot-scene canvas", ".rot-scene .rot-reset",
        ".rot-scene .rot-zoom-in",
    ]  # fmt: skip
    missing = []
    for selector in selectors:
        target = page.locator(selector).locator("visible=true").first
        if not target.count():
            continue
        target.focus()
        ring = target.evaluate(
            "e => { const s = getComputedStyle(e);"
            " return s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2; }"
        )
        if not ring:
            missing.append(selector)
    context.close()
    assert not missing, f"{name}: no visible focus ring on {missing}"
