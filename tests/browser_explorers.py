"""What the explorers' browser tests share: opening an explorer's page, waiting for it and its
scene, and a browser without WebGL.

Imported as ``from browser_explorers import ...`` (a plain module, not ``conftest``), next to the
server, browser, :class:`test_browser.PageWatch` and ``NO_WEBGL`` of the site's own browser test.
"""

from __future__ import annotations

from test_browser import NO_WEBGL, PageWatch


def open_explorer(browser, server, page_name, selector, *, webgl=True, **context_args):
    """A new 1280 x 900 context (``context_args`` passed on) at ``page_name``, watched.

    Returns the context, the page, its :class:`test_browser.PageWatch` and the locator of the
    explorer's root (``selector``). With ``webgl=False`` the context has no WebGL.
    """
    context = browser.new_context(viewport={"width": 1280, "height": 900}, **context_args)
    if not webgl:
        context.add_init_script(NO_WEBGL)
    page = context.new_page()
    watch = PageWatch(page, server)
    page.goto(server + page_name, wait_until="load")
    return context, page, watch, page.locator(selector)


def ready_scene(page, root):
    """Wait for the explorer's script and for its scene to be set up; the scene's locator.

    The scene sets itself up when it scrolls near, so it is scrolled into view; it must end
    ready (``data-ready`` "1", or "nogl" without WebGL) and without ``data-error``.
    """
    page.wait_for_function("e => e.dataset.ready === '1'", arg=root.element_handle())
    scene = root.locator(".rot-scene")
    scene.scroll_into_view_if_needed()
    page.wait_for_function(
        "e => e.dataset.ready === '1' || e.dataset.ready === 'nogl' || e.dataset.error",
        arg=scene.element_handle(),
    )
    assert not scene.get_attribute("data-error"), scene.get_attribute("data-error")
    return scene
