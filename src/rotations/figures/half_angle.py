"""The half angle as a picture: the sandwich ``q v q*`` in two half-steps, in two planes.

For ``q = cos(θ/2) + sin(θ/2) k`` both one-sided products keep the plane spanned by ``i`` and
``j`` and the plane spanned by ``1`` and ``k``, and turn each of them:

* ``v ↦ q v`` turns the ``i``–``j`` plane by ``+θ/2`` and the ``1``–``k`` plane by ``+θ/2``;
* ``w ↦ w q*`` turns the ``i``–``j`` plane by ``+θ/2`` and the ``1``–``k`` plane by ``−θ/2``.

So the sandwich turns the part of ``v`` perpendicular to the axis by the full ``θ`` and leaves
the part along the axis where it was. Conventions: Hamilton quaternions (``ij = k``) stored
scalar first ``(w, x, y, z)``, active rotations, radians in code.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import quaternion_conjugate, quaternion_from_axis_angle, quaternion_multiply
from ..animation import FramePlayer, animate_figure
from ._style import new_figure

__all__ = [
    "PLANE_COLORS",
    "half_angle_planes_animation",
    "half_angle_planes_figure",
    "sandwich_halves",
]

# Okabe-Ito colours (safe for the common colour-vision deficiencies); each stage also has its
# own line style, so the picture reads in grey too.
PLANE_COLORS = {"v": "#000000", "qv": "#E69F00", "qvq": "#0072B2"}
_STYLES = {"v": "-", "qv": "--", "qvq": "-"}


def sandwich_halves(theta: ArrayLike, v: ArrayLike) -> dict[str, NDArray[np.float64]]:
    """The pure quaternion ``v``, the one-sided product ``q v`` and the sandwich ``q v q*``.

    ``q = cos(θ/2) + sin(θ/2) k`` is the turn by ``θ`` about ``z``, from
    :func:`rotations.quaternion_from_axis_angle`; products from
    :func:`rotations.quaternion_multiply`.

    Parameters
    ----------
    theta : array_like, shape (...)
        Turn angles in radians.
    v : array_like, shape (..., 3)
        Vectors, taken as the pure quaternions ``(0, v)``.

    Returns
    -------
    dict of str to ndarray, shape (..., 4)
        ``"q"``, ``"v"``, ``"qv"`` and ``"qvq"`` (``q v q*``), scalar first.
    """
    t = np.asarray(theta, dtype=float)
    vec = np.asarray(v, dtype=float)
    if vec.shape[-1:] != (3,):
        raise ValueError(f"v must have shape (..., 3), got {vec.shape}")
    shape = np.broadcast_shapes(t.shape, vec.shape[:-1])
    t = np.array(np.broadcast_to(t, shape))
    vec = np.array(np.broadcast_to(vec, (*shape, 3)))
    q = quaternion_from_axis_angle(np.array(np.broadcast_to([0.0, 0.0, 1.0], vec.shape)), t)
    # quaternion_from_axis_angle returns the canonical sign (w >= 0); the picture follows the
    # path cos(θ/2) + sin(θ/2) k itself, which differs from it by -1 beyond a half turn.
    q = q * np.where(np.cos(t / 2) < 0, -1.0, 1.0)[..., None]
    p = np.concatenate([np.zeros((*vec.shape[:-1], 1)), vec], axis=-1)
    qv = quaternion_multiply(q, p)
    return {"q": q, "v": p, "qv": qv, "qvq": quaternion_multiply(qv, quaternion_conjugate(q))}


def _arc(ax, start: float, stop: float, radius: float, stage: str, text: str) -> None:
    """An arc with an arrowhead from angle ``start`` to ``stop`` (radians), labelled outside."""
    color = PLANE_COLORS[stage]
    a = np.linspace(start, stop, 60)
    ax.plot(radius * np.cos(a[:-3]), radius * np.sin(a[:-3]), color=color, lw=1.4)
    ax.annotate(
        "",
        xy=(radius * np.cos(a[-1]), radius * np.sin(a[-1])),
        xytext=(radius * np.cos(a[-4]), radius * np.sin(a[-4])),
        arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.4, "mutation_scale": 11},
    )
    mid = 0.5 * (start + stop)
    r = radius + 0.27
    ax.text(r * np.cos(mid), r * np.sin(mid), text, color=color, fontsize=10,
            ha="center", va="center")  # fmt: skip


def _arrow(ax, xy: NDArray[np.float64], stage: str, lw: float = 2.2) -> None:
    ax.annotate(
        "",
        xy=tuple(xy),
        xytext=(0.0, 0.0),
        arrowprops={
            "arrowstyle": "-|>",
            "color": PLANE_COLORS[stage],
            "lw": lw,
            "ls": _STYLES[stage],
            "mutation_scale": 14,
            "shrinkA": 0,
            "shrinkB": 0,
        },
    )


def _plane(ax, title: str, xlabel: str, ylabel: str) -> None:
    c = np.linspace(0, 2 * np.pi, 200)
    ax.plot(np.cos(c), np.sin(c), color="0.85", lw=1)
    ax.axhline(0, color="0.7", lw=0.8)
    ax.axvline(0, color="0.7", lw=0.8)
    ax.set_xlim(-1.55, 1.55)
    ax.set_ylim(-0.22, 1.72)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)
    ax.set_title(title, fontsize=11)
    ax.text(1.55, -0.04, xlabel, fontsize=10, ha="right", va="top")
    ax.text(0.06, 1.72, ylabel, fontsize=10, ha="left", va="top")


def _draw_planes(fig, left, right, theta: float) -> None:
    """Draw both planes of :func:`half_angle_planes_figure` for ``theta`` on cleared axes."""
    left.clear()
    right.clear()
    stages = sandwich_halves(theta, [1.0, 0.0, 1.0])
    fig.suptitle(
        f"q = cos(θ/2) + sin(θ/2) k with θ = {np.degrees(theta):.0f}°, acting on v = i + k",
        fontsize=10,
    )
    half, up = theta / 2, np.pi / 2

    _plane(left, "the plane that turns", "i", "j")
    _arc(left, 0.0, half, 0.5, "qv", "+θ/2")
    _arc(left, half, theta, 1.2, "qvq", "+θ/2")
    for stage in ("v", "qv", "qvq"):
        _arrow(left, stages[stage][[1, 2]], stage)

    _plane(right, "the plane that must cancel", "1", "k (axis)")
    _arc(right, up, up + half, 0.5, "qv", "+θ/2")
    _arc(right, up + half, up, 1.2, "qvq", "−θ/2")
    _arrow(right, stages["v"][[0, 3]], "v", lw=4.5)
    _arrow(right, stages["qvq"][[0, 3]], "qvq", lw=1.8)
    _arrow(right, stages["qv"][[0, 3]], "qv")
    right.text(0.17, 0.92, "v and\nq v q*", fontsize=10, color=PLANE_COLORS["qvq"], ha="left",
               va="top")  # fmt: skip


def half_angle_planes_figure(theta: float = np.pi / 2):
    """The sandwich ``q v q*`` for ``v = i + k`` as two half-steps, one panel per plane.

    Left, the ``i``-``j`` plane ("the plane that turns"): the part ``i`` of ``v`` (black), of
    ``q v`` (orange, dashed) at ``θ/2``, and of ``q v q*`` (blue) at ``θ``. Right, the ``1``-``k``
    plane ("the plane that must cancel"): the part ``k`` of ``v`` turned by ``+θ/2`` in ``q v``
    (it has grown the real part ``−sin(θ/2)``), and turned back to ``k`` in ``q v q*``. The
    inner arcs are the left factor ``q``, the outer arcs the right factor ``q*``.

    Parameters
    ----------
    theta : float
        The turn angle in radians, in ``(0, π]`` for a readable picture.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.lines import Line2D

    if not 0.0 < theta <= np.pi:
        raise ValueError(f"theta must lie in (0, pi] for this picture, got {theta}")
    fig = new_figure(5.2, 3.3)
    left, right = fig.subplots(1, 2)
    _draw_planes(fig, left, right, theta)

    handles = [
        Line2D([], [], color=PLANE_COLORS[s], ls=_STYLES[s], lw=2.2) for s in ("v", "qv", "qvq")
    ]
    fig.legend(
        handles,
        ["v", "q v: q on the left (inner arcs)", "q v q*: then q* on the right (outer arcs)"],
        loc="outside lower center",
        ncols=1,
        fontsize=10,
        frameon=False,
    )
    return fig


def half_angle_planes_animation(n_frames: int = 16) -> FramePlayer:
    """:func:`half_angle_planes_figure` as ``θ`` grows from 30° to 180° (``π/6`` to ``π``).

    Parameters
    ----------
    n_frames : int
        Number of frames (at most 60, for a player under about 1 MB); 16 gives steps of 10°.

    Returns
    -------
    rotations.animation.FramePlayer
    """
    if not 2 <= n_frames <= 60:
        raise ValueError(f"n_frames must lie in [2, 60], got {n_frames}")
    thetas = np.linspace(np.pi / 6, np.pi, n_frames)
    fig = half_angle_planes_figure(thetas[-1])
    left, right = fig.axes
    # Lay the figure out once at the final resolution, then freeze the layout (as the other
    # players do): the frames then differ only in what the panels show.
    fig.set_dpi(72)
    fig.canvas.draw()
    fig.set_layout_engine("none")
    return animate_figure(
        fig,
        lambda i: _draw_planes(fig, left, right, thetas[i]),
        n_frames,
        alt="The two panels of the half-angle figure as the turn angle theta grows from 30 "
        "degrees to 180. Left, in the plane of i and j, the orange dashed arrow q v sits at half "
        "the angle and the blue arrow q v q* at the full angle. Right, in the plane of 1 and k, "
        "the orange dashed arrow q v leans over by half the angle while the blue arrow q v q* "
        "stays on the black arrow v.",
        caption="Press Play: as θ grows, <i>q v</i> moves at half the speed of <i>q v q*</i> in "
        "the plane that turns, and leans out and is turned back in the plane that must cancel.",
        labels=[f"θ = {np.degrees(t):.0f}°" for t in thetas],
        fps=4,
        dpi=72,
    )
