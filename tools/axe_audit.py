"""Run axe-core (vendored in tests/vendor) on every page of a built site, in light and dark mode.

    .venv/bin/python tools/axe_audit.py [SITE] [--json OUT]

Prints, per page and theme, the number of violations (rules) and affected elements (nodes) by
impact, for the WCAG 2.1 A and AA rules. Debian's chromium, headless; nothing leaves the machine.
"""

from __future__ import annotations

import argparse
import functools
import http.server
import json
import threading
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
AXE = ROOT / "tests" / "vendor" / "axe.min.js"
CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader"]
TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
IMPACTS = ("critical", "serious", "moderate", "minor")


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def pages(site: Path) -> list[str]:
    skip = ("_static", "_sources", "_images", "_notebooks")
    return sorted(
        p.relative_to(site).as_posix()
        for p in site.rglob("*.html")
        if not p.relative_to(site).parts[0].startswith(skip)
    )


def run_axe(page) -> list[dict]:
    """axe's violations on an open page (after MathJax has typeset, if the page has math)."""
    page.evaluate(
        "() => window.MathJax && MathJax.startup && MathJax.startup.promise"
        " ? MathJax.startup.promise : null"
    )
    # Scenes mount lazily as they scroll near; mount them all so axe sees their live controls.
    page.evaluate(
        "() => window.RotViewer && RotViewer.mount && document.querySelectorAll('.rot-scene')"
        ".forEach(e => RotViewer.mount(e))"
    )
    page.add_script_tag(path=str(AXE))
    result = page.evaluate(
        "tags => axe.run(document,"
        " {runOnly: {type: 'tag', values: tags}, resultTypes: ['violations']})",
        TAGS,
    )
    return [
        {
            "id": v["id"],
            "impact": v["impact"],
            "nodes": len(v["nodes"]),
            "help": v["help"],
            "targets": [n["target"] for n in v["nodes"][:5]],
        }
        for v in result["violations"]
    ]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("site", nargs="?", default=str(ROOT / "_build" / "html"))
    parser.add_argument("--json", default=None)
    parser.add_argument("--only", default=None, help="substring of the pages to audit")
    args = parser.parse_args()
    site = Path(args.site)
    from playwright.sync_api import sync_playwright

    handler = functools.partial(_Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}/"
    report: dict[str, dict[str, list[dict]]] = {}
    totals = {theme: Counter() for theme in ("light", "dark")}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        for name in pages(site):
            if args.only and args.only not in name:
                continue
            report[name] = {}
            for theme in ("light", "dark"):
                context = browser.new_context(
                    viewport={"width": 1280, "height": 900}, color_scheme=theme
                )
                page = context.new_page()
                page.goto(base + name, wait_until="load")
                page.wait_for_load_state("networkidle")
                violations = run_axe(page)
                context.close()
                report[name][theme] = violations
                counts = Counter()
                for v in violations:
                    counts[v["impact"]] += v["nodes"]
                    totals[theme][v["impact"]] += v["nodes"]
                cells = " ".join(f"{counts[i]:4d}" for i in IMPACTS)
                bad = {v["id"] for v in violations if v["impact"] in IMPACTS[:2]}
                rules = ",".join(sorted(bad))
                print(f"{name:45s} {theme:5s} {cells}  {rules}", flush=True)
        browser.close()
    httpd.shutdown()
    for theme, counts in totals.items():
        print(f"{'TOTAL nodes ' + theme:51s} " + " ".join(f"{counts[i]:4d}" for i in IMPACTS))
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
