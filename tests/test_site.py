"""Static checks of the built site: links and anchors resolve, figures are described, headings
are in order, link texts say where they go, and each 3D scene carries at most 300 KB of data.

These read the HTML that the strict build wrote (no network, no browser); they run in the
browser stage of ``make test`` because they need the built site.
"""

from __future__ import annotations

import itertools
import os
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]
SITE = Path(os.environ.get("ROTBOOK_SITE", ROOT / "_build" / "html"))
SCENE_BUDGET = 300 * 1024
VAGUE_LINK_TEXTS = {"here", "click here", "link", "this", "more", "read more"}

pytestmark = pytest.mark.browser


class Page(HTMLParser):
    """The parts of a page these tests look at."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.links: list[tuple[str, str]] = []  # (attribute value, tag)
        self.images: list[dict[str, str | None]] = []
        self.headings: list[int] = []
        self.anchors: list[dict] = []
        self.scene_json: list[int] = []
        self.scripts: list[str] = []
        self.has_math = False
        self._anchor: dict | None = None
        self._in_main = 0
        self._json_script = False
        self._figure = ""

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and "name" in a:
            self.ids.add(a["name"])
        for key in ("href", "src"):
            if a.get(key):
                self.links.append((a[key], tag))
        if tag == "main":
            self._in_main += 1
        if tag == "img":
            self.images.append(a)
        if tag == "script" and a.get("src"):
            self.scripts.append(a["src"])
        if "math" in (a.get("class") or "").split():
            self.has_math = True
        if self._in_main and re.fullmatch(r"h[1-6]", tag):
            self.headings.append(int(tag[1]))
        if tag == "a" and a.get("href"):
            self._anchor = {
                "href": a["href"],
                "text": "",
                "label": a.get("aria-label") or a.get("title"),
            }
        if tag == "figure":
            self._figure = a.get("class") or ""
        if tag == "script" and a.get("type") == "application/json" and "rot-scene" in self._figure:
            self._json_script = True
            self.scene_json.append(0)

    def handle_endtag(self, tag):
        if tag == "main":
            self._in_main -= 1
        if tag == "a" and self._anchor is not None:
            self.anchors.append(self._anchor)
            self._anchor = None
        if tag == "script":
            self._json_script = False

    def handle_data(self, data):
        if self._anchor is not None:
            self._anchor["text"] += data
        if self._json_script:
            self.scene_json[-1] += len(data.encode())


def _pages() -> dict[str, Page]:
    parsed = {}
    if SITE.is_dir():
        for path in sorted(SITE.rglob("*.html")):
            rel = path.relative_to(SITE).as_posix()
            if rel.startswith(("_static", "_sources")):
                continue
            page = Page()
            page.feed(path.read_text(errors="replace"))
            parsed[rel] = page
    return parsed


PAGES = _pages()


def test_site_was_built():
    assert PAGES, f"no built site at {SITE}; run `make book` first"


def test_internal_links_and_anchors_resolve():
    broken = []
    for name, page in PAGES.items():
        for value, tag in page.links:
            url = urlsplit(value)
            if url.scheme in ("http", "https", "mailto", "data", "javascript") or url.netloc:
                continue
            target = (SITE / name).parent / unquote(url.path) if url.path else SITE / name
            target = target.resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{name}: <{tag}> {value} (no file)")
                continue
            if url.fragment and target.suffix == ".html":
                rel = target.relative_to(SITE.resolve()).as_posix()
                ids = PAGES[rel].ids if rel in PAGES else set()
                if url.fragment not in ids:
                    broken.append(f"{name}: {value} (no anchor #{url.fragment})")
    assert not broken, "\n".join(broken[:50])


def test_no_link_leaves_the_site_for_scripts_styles_or_images():
    remote = [
        f"{name}: <{tag}> {value}"
        for name, page in PAGES.items()
        for value, tag in page.links
        if tag in ("script", "link", "img", "iframe", "source") and urlsplit(value).netloc
    ]
    assert not remote, "\n".join(remote)


def test_every_image_has_alt_text():
    missing = [
        f"{name}: {img.get('src', '')[:80]}"
        for name, page in PAGES.items()
        for img in page.images
        if not (img.get("alt") or "").strip() and img.get("role") != "presentation"
    ]
    assert not missing, "images without alt text:\n" + "\n".join(missing)


def test_headings_do_not_skip_levels():
    skipped = []
    for name, page in PAGES.items():
        levels = page.headings
        if levels and levels[0] != 1:
            skipped.append(f"{name}: first heading is h{levels[0]}")
        for before, after in itertools.pairwise(levels):
            if after > before + 1:
                skipped.append(f"{name}: h{before} followed by h{after}")
    assert not skipped, "\n".join(skipped)


def test_link_texts_say_where_they_go():
    vague = []
    for name, page in PAGES.items():
        for anchor in page.anchors:
            text = " ".join(anchor["text"].split()).lower()
            if text in VAGUE_LINK_TEXTS:
                vague.append(f"{name}: link text {text!r} -> {anchor['href']}")
    assert not vague, "\n".join(vague)


def test_scene_data_within_budget():
    heavy = [
        f"{name}: scene {i} carries {size / 1024:.0f} KB"
        for name, page in PAGES.items()
        for i, size in enumerate(page.scene_json)
        if size > SCENE_BUDGET
    ]
    assert not heavy, "\n".join(heavy)


def test_mathjax_only_on_pages_with_math():
    """MathJax (about 1 MB with its fonts) loads only where a formula needs it, and always there."""
    wrong = []
    for name, page in PAGES.items():
        loads = any("mathjax" in src for src in page.scripts)
        if loads != page.has_math:
            wrong.append(f"{name}: math {page.has_math}, loads MathJax {loads}")
    assert not wrong, "\n".join(wrong)


def test_the_site_has_a_favicon():
    assert (SITE / "favicon.ico").exists(), "no /favicon.ico for pages without an icon link"
    missing = [
        name
        for name, page in PAGES.items()
        if name != "index.html"  # the redirect to the first page
        and not any(tag == "link" and "favicon" in value for value, tag in page.links)
    ]
    assert not missing, "pages without an icon link:\n" + "\n".join(missing)


def test_downloaded_notebooks_carry_no_myst_substitution():
    """Jupyter does not expand MyST substitutions: the downloads carry them as plain Markdown."""
    import json

    notebooks = sorted((SITE / "_notebooks").glob("*.ipynb"))
    assert notebooks, f"no downloadable notebooks under {SITE / '_notebooks'}"
    left = []
    for path in notebooks:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        text = "".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        if re.search(r"\{\{\s*\w+\s*\}\}", text):
            left.append(path.name)
        elif "{{ conventions }}" in (ROOT / "notebooks" / f"{path.stem}.md").read_text():
            assert "*Conventions.*" in text and "conventions card](../book/conventions.md)" in text
    assert not left, f"substitutions left as literal text in {left}"
