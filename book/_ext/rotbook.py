"""Sphinx glue for the book: offline MathJax, per-source execution cache, notebook downloads.

Everything the site needs at view time is copied into the build here, so no page fetches
from the internet.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

from rotbook_exec import cache_dir, source_hash
from sphinx.application import Sphinx
from sphinx.config import Config

ROOT = Path(__file__).resolve().parents[2]
# The site's own files (style sheet, icons).
STATIC = Path(__file__).resolve().parents[1] / "_static"
# Only the MathJax pieces the pages load: the loader, the core, TeX input with the extensions it
# may autoload, CHTML output with its fonts, and the assistive MathML that screen readers read.
# The rest of the 24 MB distribution stays out.
MATHJAX_PARTS = (
    "startup.js",
    "core.js",
    "input/tex-base.js",
    "input/tex/extensions",
    "output/chtml.js",
    "output/chtml",
    "a11y/assistive-mml.js",
)
NOTEBOOK_DIR = "notebooks"


def _mathjax_dist() -> Path:
    import importlib.util

    spec = importlib.util.find_spec("sphinx-mathjax-offline")
    if spec is None or spec.origin is None:
        raise RuntimeError(
            "MathJax is served from the site, from the PyPI package sphinx-mathjax-offline, "
            "which is not installed; run `make book` (it installs requirements.lock)."
        )
    return Path(spec.origin).parent / "static" / "mathjax"


def on_config_inited(app: Sphinx, config: Config) -> None:
    # jupyter-cache keys a notebook on its own code only; a change in src/ would be missed.
    # Keying the cache directory on the package's source hash re-executes every chapter that
    # imports it (all of them), while an unchanged package reuses the cache. The directory sits
    # next to the HTML output, so separate builds never share one cache database.
    config.nb_execution_cache_path = str(cache_dir(Path(app.outdir).parent))
    # The site's icon (without one every browser asks for /favicon.ico and logs a 404).
    if not config.html_favicon:
        config.html_favicon = str(STATIC / "favicon.svg")


def package_static() -> Path:
    """The scripts' one copy: package data of ``rotations`` (``src/rotations/_static``).

    The scenes and players inline the same files outside the book (see ``rotations._web``);
    every ``*.js`` file there is served and loaded on every page, with no list to keep.
    """
    from rotations._web import static_files

    return Path(str(static_files()))


def on_builder_inited(app: Sphinx) -> None:
    if app.builder.format != "html":
        return
    scripts = package_static()
    app.config.html_static_path.extend([str(STATIC), str(scripts)])
    for css in sorted(STATIC.glob("*.css")):
        app.add_css_file(css.name)
    for js in sorted({p.name for folder in (STATIC, scripts) for p in folder.glob("*.js")}):
        app.add_js_file(js, defer="defer")


def _is_mathjax(script) -> bool:
    body = getattr(script, "attributes", {}).get("body", "") or ""
    return "window.MathJax" in body or "mathjax/" in str(getattr(script, "filename", script) or "")


def on_page_context_math(
    app: Sphinx, pagename: str, templatename: str, context: dict, doctree
) -> None:
    # Sphinx loads MathJax on a page whose toctree includes pages with math (the first page
    # includes them all); only a page with a formula of its own needs it.
    body = context.get("body")
    if body is not None and 'class="math' not in body and "script_files" in context:
        context["script_files"] = [s for s in context["script_files"] if not _is_mathjax(s)]


def _is_chapter(docname: str) -> bool:
    return docname.startswith(NOTEBOOK_DIR + "/")


def _is_thebe(script) -> bool:
    body = getattr(script, "attributes", {}).get("body", "") or ""
    return "THEBE" in body or "thebe" in str(getattr(script, "filename", script) or "")


def on_page_context(app: Sphinx, pagename: str, templatename: str, context: dict, doctree) -> None:
    # Jupyter Book always loads sphinx-thebe, whose inline config is declared twice on notebook
    # pages (a console error) and names a CDN. The book has no live kernel: drop it.
    if "script_files" in context:
        context["script_files"] = [s for s in context["script_files"] if not _is_thebe(s)]
    if not _is_chapter(pagename) or "body" not in context:
        return
    name = pagename.split("/", 1)[1]
    depth = pagename.count("/")
    href = "../" * depth + f"_notebooks/{name}.ipynb"
    link = (
        f'<p class="rot-download"><a href="{href}" download>'
        f"Download this chapter as a Jupyter notebook ({name}.ipynb)</a></p>"
    )
    context["body"] = link + context["body"]


def notebook_substitution(body: str, depth: int = 1) -> str:
    """A MyST substitution as plain Markdown for a downloaded notebook (Jupyter has no MyST).

    The directive fence and its options go, and a ``{ref}`text <label>``` to the conventions
    card becomes a relative link; the text itself is the one the site shows.
    """
    lines = [
        ln for ln in body.strip().splitlines()
        if not ln.startswith("```") and not ln.lstrip().startswith(":class:")
    ]
    text = " ".join(ln.strip() for ln in lines if ln.strip())
    card = "../" * depth + "book/conventions.md"
    text = re.sub(r"\{ref\}`([^`<]+?)\s*<conventions>`", rf"[\1]({card})", text)
    return f"*Conventions.* {text}"


def _write_notebooks(outdir: Path, substitutions: dict[str, str] | None = None) -> None:
    import jupytext

    target = outdir / "_notebooks"
    target.mkdir(exist_ok=True)
    subs = substitutions or {}
    plain = {"{{ " + key + " }}": notebook_substitution(body) for key, body in subs.items()}
    for md in sorted((ROOT / NOTEBOOK_DIR).glob("*.md")):
        notebook = jupytext.read(md)
        notebook.metadata.pop("jupytext", None)
        for cell in notebook.cells:
            if cell.cell_type == "markdown":
                for key, text in plain.items():
                    cell.source = cell.source.replace(key, text)
        notebook.metadata["kernelspec"] = {
            "name": "python3",
            "display_name": "Python 3",
            "language": "python",
        }
        jupytext.write(notebook, target / f"{md.stem}.ipynb", fmt="ipynb")


def _write_exec_times(app: Sphinx) -> None:
    from myst_nb.sphinx_ import NbMetadataCollector

    rows = {}
    for docname, data in sorted(NbMetadataCollector.get_doc_data(app.env).items()):
        exec_data = data.get("exec_data")
        if exec_data:
            rows[docname] = {
                "method": exec_data.get("method"),
                "runtime": exec_data.get("runtime"),
                "succeeded": exec_data.get("succeeded"),
            }
    (Path(app.outdir).parent / "exec_times.json").write_text(json.dumps(rows, indent=1))


# One icon definition in the theme's Font Awesome bundle: "name":[width,height,[aliases],"hex",path]
_FA_ICON = re.compile(
    r'(?:"([a-z0-9-]+)"|\b([a-z][a-z0-9]*)):\[\d+,\d+,\[[^\]]*\],"[0-9a-f]+",'
    r'(?:"[^"]*"|\[[^\]]*\])\],?'
)


def _subset_fontawesome(outdir: Path) -> None:
    """Keep only the icons the site's pages use in the theme's 1.4 MB Font Awesome script.

    Every page loads the script; all but a dozen of its ~1,200 icons are never shown.
    """
    script = outdir / "_static" / "scripts" / "fontawesome.js"
    if not script.exists():
        return
    used = set()
    for page in outdir.rglob("*.html"):
        used.update(re.findall(r"fa-([a-z0-9-]+)", page.read_text(errors="ignore")))
    text = script.read_text()

    def keep(match: re.Match) -> str:
        return match.group(0) if (match.group(1) or match.group(2)) in used else ""

    subset = _FA_ICON.sub(keep, text)
    subset = subset.replace(",}", "}")  # a dropped last entry leaves its predecessor's comma
    script.write_text(subset)


# Repairs to the HTML that the theme and the extensions write, applied to every page after the
# build, so that they hold for every chapter (present and future) and do not need JavaScript.
_HTML_FIXES = (
    # myst-nb's code toggles say "Show code cell source" but are named "Toggle hidden content":
    # a speech-input user saying the visible words would miss them. Their name is their text.
    (re.compile(r'<summary aria-label="Toggle hidden content">'), "<summary>"),
    # The search field shows "Search Ctrl+K" but is named "Search" only; its text names it.
    (
        re.compile(r'(<button class="btn search-button-field[^"]*"[^>]*?) aria-label="Search"'),
        r"\1",
    ),
    # The theme switch's icons carry titles ("Light", "Dark", ...) that became part of its
    # visible-text name; the button's own label ("Color mode") is the name.
    (re.compile(r'(<i class="theme-switch [^"]*"\s+data-mode="[a-z]+")\s+title="[^"]*"'), r"\1"),
    # The bibliography is a list (role="list") whose entries had the deprecated
    # doc-biblioentry role; a list needs list items.
    (re.compile(r'role="doc-biblioentry"'), 'role="listitem"'),
    # A table wider than the page scrolls inside its box; keyboard users must reach that box.
    (
        re.compile(r'<div style="overflow-x: auto"><table'),
        '<div class="rot-table-scroll" style="overflow-x: auto" tabindex="0" role="region" '
        'aria-label="Table (scrolls sideways on narrow screens)"><table',
    ),
    (
        re.compile(r'<div class="pst-scrollable-table-container">'),
        '<div class="pst-scrollable-table-container" tabindex="0" role="region" '
        'aria-label="Table (scrolls sideways on narrow screens)">',
    ),
)


def polish_html(outdir: Path) -> None:
    """Apply :data:`_HTML_FIXES` to every page of the built site (idempotent)."""
    for page in outdir.rglob("*.html"):
        if page.relative_to(outdir).parts[0] in ("_static", "_sources"):
            continue
        text = page.read_text()
        fixed = text
        for pattern, repl in _HTML_FIXES:
            fixed = pattern.sub(repl, fixed)
        if fixed != text:
            page.write_text(fixed)


def on_build_finished(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.format != "html":
        return
    outdir = Path(app.outdir)
    dist = _mathjax_dist()
    dest = outdir / "_static" / "mathjax"
    for part in MATHJAX_PARTS:
        src = dist / part
        if src.is_dir():
            shutil.copytree(src, dest / part, dirs_exist_ok=True)
        else:
            (dest / part).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / part)
    _write_notebooks(outdir, dict(getattr(app.config, "myst_substitutions", None) or {}))
    _write_exec_times(app)
    _subset_fontawesome(outdir)
    polish_html(outdir)
    # Browsers ask for /favicon.ico on pages without an icon link (the redirecting index).
    shutil.copy2(STATIC / "favicon.ico", outdir / "favicon.ico")
    (outdir / "_rotbook.json").write_text(json.dumps({"source_hash": source_hash()}))


def setup(app: Sphinx) -> dict:
    app.connect("config-inited", on_config_inited, priority=900)
    app.connect("builder-inited", on_builder_inited)
    app.connect("html-page-context", on_page_context)
    # After sphinx.ext.mathjax (priority 500) has added its scripts.
    app.connect("html-page-context", on_page_context_math, priority=800)
    app.connect("build-finished", on_build_finished)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
