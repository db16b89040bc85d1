"""The shared page modules (``rotbook-math.js``, ``rotbook-live.js``) are there before their users.

The site loads every script of ``src/rotations/_static`` in file-name order
(``book/_ext/rotbook.py``), and a figure outside the book build carries its script inline
(:func:`rotations._web.inline_html`): in both, a shared module must come before any script that
names its global.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from rotations import _web
from rotations.figures.explore_interp import InterpolationExplorer
from rotations.figures.explore_sphere import SphereExplorer

ROOT = Path(__file__).resolve().parents[1]


def _users(global_name: str) -> list[str]:
    return [
        n
        for n in _web.script_names()
        if n not in _web.SHARED and re.search(rf"\b{global_name}\b", _web.script_text(n))
    ]


def test_the_four_page_scripts_and_the_viewer_use_the_shared_math():
    users = set(_users("RotMath"))
    assert {
        "rotplayground.js",
        "rotexplore_interp.js",
        "rotexplore_sphere.js",
        "rotexplore_euler.js",
        "rotviewer.js",
    } <= users
    assert {"rotplayground.js", "rotexplore_euler.js"} <= set(_users("RotLive"))
    # No page script keeps its own Hamilton product.
    product = "a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3]"
    keep = [n for n in _web.script_names() if product in _web.script_text(n)]
    assert keep == ["rotbook-math.js"], keep


def test_the_site_loads_each_shared_module_before_its_users():
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        import rotbook
    finally:
        sys.path.pop(0)
    loaded: list[str] = []
    app = SimpleNamespace(
        builder=SimpleNamespace(format="html"),
        config=SimpleNamespace(html_static_path=[]),
        add_css_file=lambda name, **_: None,
        add_js_file=lambda name, **_: loaded.append(name),
    )
    rotbook.on_builder_inited(app)
    assert set(_web.script_names()) <= set(loaded)
    for module, global_name in _web.SHARED.items():
        users = _users(global_name)
        assert users, f"no script uses {module}"
        late = [u for u in users if loaded.index(u) < loaded.index(module)]
        assert not late, f"{late} load before {module}"


@pytest.mark.parametrize("name", sorted(set(_users("RotMath")) | set(_users("RotLive"))))
def test_inline_html_carries_the_shared_modules_first(name):
    html = _web.inline_html(name)
    own = html.index(_web.script_text(name))
    for module, global_name in _web.SHARED.items():
        if re.search(rf"\b{global_name}\b", _web.script_text(name)):
            assert -1 < html.index(_web.script_text(module)) < own, module


def test_inline_html_of_an_unknown_script_is_a_value_error():
    with pytest.raises(ValueError, match="script must be one of"):
        _web.inline_html("rotnothing.js")


def test_explorers_inline_the_shared_modules_outside_the_book(monkeypatch):
    monkeypatch.delenv("ROTBOOK_BUILD", raising=False)
    math, live = (_web.script_text(m) for m in ("rotbook-math.js", "rotbook-live.js"))
    for html, own in (
        (SphereExplorer().to_html(), "rotexplore_sphere.js"),
        (InterpolationExplorer().to_html(), "rotexplore_interp.js"),
    ):
        at = html.index(_web.script_text(own))
        assert -1 < html.index(math) < at and -1 < html.index(live) < at, own
    monkeypatch.setenv("ROTBOOK_BUILD", "1")
    assert "RotMath" not in SphereExplorer().to_html()
