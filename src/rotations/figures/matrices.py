"""Figures for the chapter on rotation matrices."""

from __future__ import annotations

import numpy as np

from .. import elementary_matrix, quaternion_from_matrix
from ..animation import FramePlayer, animate_figure
from ..scenes import Scene
from ._side_by_side import side_by_side_scene
from ._style import AXIS_COLORS, IMAGE_COLORS, new_figure


def _draw_plane(ax, theta: float) -> None:
    """The y-z plane seen down the x axis, with e_y, e_z and their images under R_x(theta)."""
    R = elementary_matrix("x", theta)
    ax.clear()
    circle = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(circle), np.sin(circle), color="0.8", lw=1)
    for name, col in (("y", 1), ("z", 2)):
        ax.annotate(
            "",
            xy=(np.eye(3)[1, col], np.eye(3)[2, col]),
            xytext=(0, 0),
            arrowprops={"arrowstyle": "->", "color": AXIS_COLORS[name], "lw": 2},
        )
        ax.text(
            1.08 * np.eye(3)[1, col],
            1.08 * np.eye(3)[2, col],
            f"$\\mathbf{{{name}}}$",
            color=AXIS_COLORS[name],
            ha="center",
            va="center",
        )
        image = R[1:, col]
        ax.annotate(
            "",
            xy=tuple(image),
            xytext=(0, 0),
            arrowprops={"arrowstyle": "->", "color": IMAGE_COLORS[name], "lw": 2.5},
        )
        ax.text(
            *(1.2 * image),
            f"$R_x(\\theta)\\,\\mathbf{{{name}}}$",
            color="0.2",
            ha="center",
            va="center",
            fontsize=9,
        )
    arc = np.linspace(0, theta, 50)
    ax.plot(0.3 * np.cos(arc), 0.3 * np.sin(arc), color="k", lw=1)
    ax.text(0.38 * np.cos(theta / 2), 0.38 * np.sin(theta / 2), r"$\theta$")
    ax.set_xlim(-1.45, 1.45)
    ax.set_ylim(-1.45, 1.45)
    ax.set_aspect("equal")
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    ax.set_title(f"$R_x(\\theta)$ in the y-z plane, $\\theta$ = {np.degrees(theta):.0f}°")


def basis_rotation_figure(theta: float = np.pi / 6):
    """The essay's Figure 2 redrawn: where R_x(theta) sends the y and z axes."""
    fig = new_figure(4.2, 4.2)
    _draw_plane(fig.add_subplot(), theta)
    return fig


def basis_rotation_animation(n_frames: int = 36) -> FramePlayer:
    """The y and z axes turning under R_x(theta) as theta sweeps a full turn."""
    fig = new_figure(3.6, 3.6)
    ax = fig.add_subplot()
    thetas = np.linspace(0, 2 * np.pi, n_frames, endpoint=False)
    return animate_figure(
        fig,
        lambda i: _draw_plane(ax, thetas[i]),
        n_frames,
        alt="The y and z unit vectors turning counter-clockwise together in the y-z plane "
        "while the x axis, pointing at the viewer, stays fixed.",
        caption="R<sub>x</sub>(θ) as θ sweeps a full turn: the images of <b>y</b> and <b>z</b> "
        "stay a right angle apart on the unit circle.",
        labels=[f"θ = {np.degrees(t):.0f}°" for t in thetas],
        dpi=72,
    )


def order_scene(first: tuple[str, float], second: tuple[str, float], n_frames: int = 40) -> Scene:
    """Two aircraft side by side, turned by the same two rotations in opposite orders.

    The left one applies ``first`` then ``second`` (matrix ``R2 @ R1``), the right one the
    reverse. Both are animated, the first rotation in the first half of the frames.
    """
    half = n_frames // 2
    ramp = np.concatenate([np.linspace(0, 1, half), np.ones(n_frames - half)])
    ramp2 = np.concatenate([np.zeros(half), np.linspace(0, 1, n_frames - half)])
    runs = {}
    for side, (a, b) in (("left", (first, second)), ("right", (second, first))):
        mats = elementary_matrix(b[0], b[1] * ramp2) @ elementary_matrix(a[0], a[1] * ramp)
        runs[side] = quaternion_from_matrix(mats)
    return side_by_side_scene(
        runs,
        {"left": "#4c72b0", "right": "#dd8452"},
        (0.0, -2.6, 0.0),
        alt="Two aircraft side by side turned by the same two quarter turns in opposite orders; "
        "they end in different orientations.",
        caption="The same two rotations in two orders. Press Play to watch them applied one at "
        "a time; drag to look from any side. Left: first then second; right: the reverse.",
        length=1.6,
        fps=16,
        world_axes=(0.9, (0, 0, -0.9)),
    )


def order_render_figure(image):
    """A frame of :func:`order_scene` rendered off screen (RGB array) as a figure without axes."""
    fig = new_figure(6.4, 3.6)
    ax = fig.add_subplot()
    ax.imshow(image)
    ax.set_axis_off()
    return fig
