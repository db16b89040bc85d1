"""The HTML wrapper that scenes and animation players share, and the scripts that run them.

A scene (:mod:`rotations.scenes`) and a frame player (:mod:`rotations.animation`) are both a
``<figure>`` holding what the page shows before any script runs, a row of controls, the data as
a JSON ``<script>`` and a caption. One of the book's scripts turns that into a live figure.

The scripts are package data: every ``*.js`` file in the package's ``_static`` directory,
found with :mod:`importlib.resources`, so they are there in any install of ``rotations``
(editable or not). The book's Sphinx extension serves the same directory, so the site and the
package use one copy of each script. Outside the book build (JupyterLab) a figure carries its
script inline, after the shared modules it uses (:data:`SHARED`).
"""

from __future__ import annotations

import html
import json
import os
import re
from collections.abc import Sequence
from importlib import resources
from importlib.resources.abc import Traversable
from typing import Any

#: Package directory that holds the book's scripts.
STATIC = "_static"

#: The shared modules, by file name, and the global each defines. Their names sort before every
#: other script's, so the site (which loads the scripts in file-name order) defines them first;
#: :func:`inline_html` puts them ahead of the script that uses them.
SHARED = {"rotbook-live.js": "RotLive", "rotbook-math.js": "RotMath"}


def static_files() -> Traversable:
    """The package's directory of scripts, as an :mod:`importlib.resources` traversable."""
    return resources.files("rotations") / STATIC


def script_names() -> list[str]:
    """Names of every script the package ships (``*.js`` in its static directory), sorted."""
    return sorted(f.name for f in static_files().iterdir() if f.name.endswith(".js"))


def script_text(name: str) -> str:
    """The text of one of the package's scripts, by file name (``"rotviewer.js"``, say)."""
    names = script_names()
    if name not in names:
        raise ValueError(f"script must be one of {names}, got {name!r}")
    return (static_files() / name).read_text(encoding="utf-8")


def scripts_for(name: str) -> list[str]:
    """The scripts that ``name`` needs, in load order: the shared modules it names, then itself.

    A script needs a shared module when its text names the module's global (``RotMath``, say).
    """
    text = script_text(name)
    needed = [
        module
        for module, global_name in SHARED.items()
        if module != name and re.search(rf"\b{global_name}\b", text)
    ]
    return [*needed, name]


def inline_html(name: str) -> str:
    """``<script>`` elements carrying the script ``name`` inline, after the shared modules it uses.

    A shared module defines its global only once, so a page may carry it more than once.
    """
    return "".join(f"<script>{script_text(n)}</script>" for n in scripts_for(name))


def inline_by_default() -> bool:
    """Whether a figure carries its script inline: everywhere but in the book build.

    The book build sets ``ROTBOOK_BUILD=1``; its pages load each script once, from the site.
    """
    return os.environ.get("ROTBOOK_BUILD") != "1"


def frame_controls(count: int, labels: Sequence[str] | None = None) -> list[str]:
    """Play button, frame slider and frame label for ``count`` frames.

    The slider announces the first frame (and its label, if any) before a script takes over.
    """
    first = f"frame 1 of {count}, time 0.00 s"
    if labels:
        first = f"{labels[0]} ({first})"
    return [
        '<button type="button" class="rot-play">Play</button>',
        f'<input type="range" class="rot-frame" min="0" max="{count - 1}" value="0" '
        f'aria-label="Animation frame" aria-valuetext="{html.escape(first, quote=True)}">',
        '<span class="rot-frame-label"></span>',
    ]


def figure_html(
    kind: str,
    *,
    content: Sequence[str],
    controls: Sequence[str],
    data: dict[str, Any],
    caption: str,
    script: str,
    inline: bool | None = None,
    style: str = "",
) -> str:
    """A ``<figure class="{kind}">`` with content, controls, JSON data, caption and script.

    Parameters
    ----------
    kind : str
        The figure's class, which the script looks for (``"rot-scene"``, ``"rot-player"``).
    content : sequence of str
        HTML shown before the controls (a still picture, a canvas).
    controls : sequence of str
        HTML of the controls, in one ``<div class="rot-controls">``.
    data : dict
        The figure's data, written as JSON for the script.
    caption : str
        Caption under the figure (HTML allowed); none if empty.
    script : str
        File name of the package script that runs the figure.
    inline : bool, optional
        Whether to carry the script inline (after the shared modules it uses, see
        :func:`inline_html`); :func:`inline_by_default` if omitted.
    style : str
        Inline CSS of the figure element.
    """
    if inline is None:
        inline = inline_by_default()
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    attrs = f' style="{style}"' if style else ""
    parts = [
        f'<figure class="{kind}"{attrs}>',
        *content,
        f'<div class="rot-controls">{"".join(controls)}</div>',
        f'<script type="application/json">{payload}</script>',
        f"<figcaption>{caption}</figcaption>" if caption else "",
        "</figure>",
    ]
    if inline:
        parts.append(inline_html(script))
    return "".join(parts)
