"""Shared matplotlib style for the book's figures."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

AXIS_COLORS = {"x": "#d62728", "y": "#2ca02c", "z": "#1f77b4"}
IMAGE_COLORS = {"x": "#ff9896", "y": "#98df8a", "z": "#aec7e8"}

# Upper ends of hue ranges, in degrees, and the word the prose uses for each.
_HUE_NAMES = ((15, "red"), (40, "orange"), (70, "yellow"), (170, "green"), (250, "blue"),
              (330, "purple"), (360, "red"))  # fmt: skip


def color_name(color: Any) -> str:
    """The word the book's prose uses for a colour, so that a check can hold a caption to it.

    Parameters
    ----------
    color : str or array_like, shape (3,)
        Anything :func:`matplotlib.colors.to_rgb` accepts: ``"#rrggbb"``, a name, or RGB in
        ``[0, 1]``.

    Returns
    -------
    str
        ``"black"`` or ``"grey"`` for an unsaturated colour (dark or not), else the name of its
        hue: red, orange, yellow, green, blue or purple.
    """
    import colorsys

    from matplotlib.colors import to_rgb

    rgb = to_rgb(color if isinstance(color, str) else tuple(np.ravel(color)))
    hue, lightness, saturation = colorsys.rgb_to_hls(*rgb)
    if saturation < 0.15:
        return "black" if lightness < 0.25 else "grey"
    return next(name for limit, name in _HUE_NAMES if 360 * hue <= limit)


def new_figure(width: float = 6.0, height: float = 4.0, **kwargs):
    """A matplotlib figure with the book's defaults (constrained layout)."""
    import matplotlib.pyplot as plt

    return plt.figure(figsize=(width, height), layout="constrained", **kwargs)


def style_axes_3d(
    ax: Any,
    half: float,
    *,
    center: ArrayLike = (0.0, 0.0, 0.0),
    labels: Sequence[str] = ("x", "y", "z"),
    ticklabels: bool = True,
) -> None:
    """Give a matplotlib 3D axes the book's look: a cube of view, labelled, with clear panes.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
        The axes to style, in place.
    half : float
        Half the edge of the cube of view, centred on ``center``.
    center : array_like, shape (3,)
        Centre of the cube of view.
    labels : sequence of str
        The three axis labels, in the order x, y, z.
    ticklabels : bool
        Whether the axes keep their tick labels.
    """
    mid = np.asarray(center, dtype=float)
    if mid.shape != (3,):
        raise ValueError(f"center must have shape (3,), got {mid.shape}")
    if len(labels) != 3:
        raise ValueError(f"labels must name the 3 axes, got {len(labels)}")
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, strict=True):
        setter(m - half, m + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_zlabel(labels[2])
    for pane in (ax.xaxis, ax.yaxis, ax.zaxis):
        pane.set_pane_color((1, 1, 1, 0))
        if not ticklabels:
            pane.set_ticklabels([])
