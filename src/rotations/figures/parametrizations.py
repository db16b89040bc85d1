"""Figures and the scene for the chapter on parametrizations (Gibbs, MRP, Cayley, ...).

Conventions: right-handed axes, active rotations of column vectors, radians; Hamilton
quaternions scalar first.  The measurements come from :mod:`rotations.comparison.parametrizations`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..comparison.parametrizations import ParamSweep, ShadowTrajectory
from ..models import icosphere, to_pyvista
from ..scenes import Scene
from ._style import new_figure

__all__ = ["shadow_figure", "shadow_scene", "sweep_figure"]

_COLORS = {
    "Gibbs": "#1f77b4",
    "Cayley": "#17becf",
    "MRP, continuous branch": "#d62728",
    "MRP, shadow switch": "#2ca02c",
    "rotation vector, past π": "#9467bd",
    "Euler ZYX": "#8c564b",
}
RAW_COLOR = "#d62728"
SWITCHED_COLOR = "#2ca02c"


def sweep_figure(sweeps: Sequence[ParamSweep]):
    """Measured amplification (markers) and the derived ``1/σ_min`` (dashed) against distance.

    Parameters
    ----------
    sweeps : sequence of ParamSweep

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(6.4, 4.0)
    ax = fig.add_subplot()
    for s in sweeps:
        color = _COLORS.get(s.name, "black")
        marker = "s" if s.name == "Cayley" else "o"
        ax.loglog(
            s.distance,
            s.amplification,
            marker,
            ms=3.5 if s.name == "Cayley" else 3,
            mfc="none" if s.name == "Cayley" else color,
            color=color,
            label=f"{s.name} → {s.trouble}",
        )
        if s.predicted is not None:
            ax.loglog(s.distance, s.predicted, "--", lw=1, color=color)
    ax.set_xlabel("distance d from the singular set (rad of rotation)")
    ax.set_ylabel("amplification (parameter change per rad)")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    return fig


def shadow_figure(tr: ShadowTrajectory):
    """``|p|`` along the tumbling motion with and without the shadow switch, and the switched ``p``.

    Parameters
    ----------
    tr : ShadowTrajectory

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(6.4, 4.4)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[3, 2])
    top.semilogy(tr.t, np.linalg.norm(tr.raw, axis=1), color=RAW_COLOR, label="no switch")
    top.semilogy(
        tr.t, np.linalg.norm(tr.switched, axis=1), color=SWITCHED_COLOR, lw=2, label="shadow switch"
    )
    top.axhline(1.0, color="0.5", lw=0.8, ls=":")
    for k in tr.switches:
        top.axvline(tr.t[k], color="0.7", lw=0.8)
        bottom.axvline(tr.t[k], color="0.7", lw=0.8)
    top.set_ylabel("|p|")
    top.legend(fontsize=8, loc="upper left")
    top.grid(True, which="major", alpha=0.3)
    for i, (name, ls) in enumerate(zip("xyz", ("-", "--", ":"), strict=True)):
        bottom.plot(tr.t, tr.switched[:, i], ls, color=SWITCHED_COLOR, label=f"p_{name}")
    bottom.set_ylim(-1.1, 1.1)
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("switched p")
    bottom.legend(fontsize=7, ncol=3, loc="lower left")
    return fig


def shadow_scene(tr: ShadowTrajectory, clip: float = 2.5, n_frames: int = 50) -> Scene:
    """The two MRP paths in parameter space, with the unit sphere ``|p| = 1`` where the switch acts.

    The unswitched path (red) is drawn only where ``|p| <= clip``; a marker (``"marker"``) rides
    the switched path (green) when Play is pressed.

    Parameters
    ----------
    tr : ShadowTrajectory
    clip : float
        Largest ``|p|`` drawn for the unswitched path.
    n_frames : int
        Frames of the animation.

    Returns
    -------
    Scene
    """
    import pyvista as pv

    scene = Scene(
        alt="A wireframe unit sphere in the space of modified Rodrigues parameters. A green path "
        "stays inside it, crossing from one side of the sphere to the opposite side twice; a red "
        "path runs out of the sphere and leaves the picture.",
        caption="The space of MRPs, with the unit sphere |p| = 1 as a wireframe. Red: the MRPs of "
        "the tumbling motion without the switch; they leave the sphere and run off towards "
        "infinity as the motion nears a full turn (drawn only up to |p| = 2.5). Green: with the "
        "shadow switch, the path jumps to the opposite point of the sphere (the same half turn) "
        "and stays inside. Press Play to follow the switched MRPs; drag to turn.",
        height=400,
        view_direction=(1.6, -1.2, 0.9),
    )
    scene.add_wireframe(to_pyvista(icosphere(1)), name="unit sphere", color="#b0b0b0")

    def segments(n: int, breaks: np.ndarray) -> np.ndarray:
        """Consecutive points joined, except across ``breaks`` (index of the first point after)."""
        ok = np.ones(n - 1, bool)
        ok[breaks - 1] = False
        idx = np.flatnonzero(ok)
        return np.c_[idx, idx + 1]

    # only the points within the clip radius go into the scene (they set its bounds)
    keep = np.flatnonzero(np.linalg.norm(tr.raw, axis=1) <= clip)
    gaps = np.flatnonzero(np.diff(keep) > 1) + 1
    scene.add_lines(tr.raw[keep], segments(len(keep), gaps), name="no switch", color=RAW_COLOR)
    scene.add_lines(
        tr.switched,
        segments(len(tr.t), tr.switches),
        name="shadow switch",
        color=SWITCHED_COLOR,
    )
    scene.add_mesh(pv.Sphere(radius=0.06, center=(0.0, 0.0, 0.0)), name="marker", color="#2b6e2b")
    scene.add_axes(0.5)
    frames = np.linspace(0, len(tr.t) - 1, n_frames).round().astype(int)
    poses = np.zeros((n_frames, 7))
    poses[:, 0] = 1.0
    poses[:, 4:] = tr.switched[frames]
    scene.animate({"marker": poses}, fps=10, labels=[f"t = {tr.t[k]:.2f} s" for k in frames])
    return scene
