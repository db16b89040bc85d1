"""Figures and tables for the comparison and verdict chapters."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ._style import new_figure

_DTYPE_COLORS = {"float32": "#dd8452", "float64": "#4c72b0"}
_METHOD_COLORS = {
    "Euler-angle lerp": "#c44e52",
    "matrix lerp + SVD": "#8172b3",
    "nlerp": "#dd8452",
    "slerp": "#4c72b0",
}
_SWEEP_COLORS = ["#c44e52", "#8172b3", "#937860", "#55a868", "#4c72b0"]


def drift_figure(result):
    """Orthogonality error of matrix chains and norm error of quaternion chains against steps.

    Parameters
    ----------
    result : DriftResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(7.6, 3.4)
    axes = fig.subplots(1, 2, sharey=True)
    titles = {
        "matrix": r"matrix: $\|R^{\top}R - I\|_F$",
        "quaternion": r"quaternion: $||q| - 1|$",
    }
    for ax, kind in zip(axes, ("matrix", "quaternion"), strict=True):
        for dt, color in _DTYPE_COLORS.items():
            for renorm, style in ((False, "-"), (True, "--")):
                err = np.maximum(result.errors[(kind, dt, renorm)], 1e-17)
                label = f"{dt}" + (f", renormalised every {result.renorm_every}" if renorm else "")
                ax.loglog(result.steps, err, style, color=color, label=label)
        ax.set_title(titles[kind])
        ax.set_xlabel("steps")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel("worst error over the chains")
    axes[1].legend(fontsize=7, loc="upper left")
    return fig


def interpolation_figure(result, example: int | None = None):
    """Angular speed along one example pair, and the speed variation over all pairs.

    Parameters
    ----------
    result : InterpolationQuality
    example : int, optional
        Index of the pair drawn on the left (default: the pair with the median geodesic angle).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if example is None:
        example = int(np.argsort(result.geodesic)[len(result.geodesic) // 2])
    fig = new_figure(7.6, 3.4)
    left, right = fig.subplots(1, 2)
    mid = 0.5 * (result.t[1:] + result.t[:-1])
    for name, speed in result.speed.items():
        left.plot(
            mid, speed[example] / result.geodesic[example], color=_METHOD_COLORS[name], label=name
        )
    left.axhline(1.0, color="0.5", lw=0.8, ls=":")
    left.set_xlabel("t")
    left.set_ylabel("angular speed / geodesic angle")
    left.set_title(f"one pair ({np.degrees(result.geodesic[example]):.0f}° apart)")
    left.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)
    names = list(result.variation)
    data = [np.maximum(result.variation[n], 1e-16) for n in names]
    parts = right.boxplot(data, vert=False, showfliers=True, patch_artist=True, widths=0.6)
    for patch, n in zip(parts["boxes"], names, strict=True):
        patch.set_facecolor(_METHOD_COLORS[n])
        patch.set_alpha(0.6)
    right.set_yticks(np.arange(1, len(names) + 1), names, fontsize=8)
    right.set_xscale("log")
    right.set_xlabel("(max − min) / mean of the angular speed")
    right.set_title(f"{len(result.geodesic)} random pairs")
    return fig


def singularity_figure(sweeps: Sequence):
    """Amplification of each inverse map as the rotation approaches its trouble spot.

    Parameters
    ----------
    sweeps : sequence of Sweep

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(6.4, 3.8)
    ax = fig.add_subplot()
    for s, color in zip(sweeps, _SWEEP_COLORS, strict=False):
        ax.loglog(
            s.distance, s.amplification, "o-", ms=3, color=color, label=f"{s.name} near {s.trouble}"
        )
    ax.set_xlabel("distance from the trouble spot (rad)")
    ax.set_ylabel("amplification (output change per radian)")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7)
    return fig


def compiled_figure(rows: Sequence[Mapping]):
    """Measured time ratios of the compiled candidates, with their intervals and predictions.

    Parameters
    ----------
    rows : sequence of mapping
        :func:`rotations.comparison.timing.prediction_rows`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = new_figure(7.6, 0.36 * len(rows) + 1.3)
    ax = fig.add_subplot()
    y = np.arange(len(rows))
    ratio = np.array([r["ratio"] for r in rows])
    err = np.array([[r["ratio"] - r["low"] for r in rows], [r["high"] - r["ratio"] for r in rows]])
    colors = ["#4c72b0" if "quaternion" in r["candidate"] or r["candidate"] in ("slerp", "nlerp")
              else "#c44e52" for r in rows]  # fmt: skip
    ax.barh(y, ratio, color=colors, alpha=0.8)
    ax.errorbar(ratio, y, xerr=np.maximum(err, 0), fmt="none", ecolor="0.2", lw=1, capsize=2)
    for yi, r in zip(y, rows, strict=True):
        if r["arithmetic"]:
            ax.plot([r["arithmetic"]] * 2, [yi - 0.4, yi + 0.4], color="k", lw=2)
        if r["memory"]:
            ax.plot([r["memory"]] * 2, [yi - 0.4, yi + 0.4], color="#dd8452", lw=2, ls="--")
    ax.axvline(1.0, color="0.3", lw=1)
    ax.set_xscale("log")
    ax.set_yticks(y, [f"{r['job']}: {r['candidate']} / {r['reference']}" for r in rows], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("time / time of the reference (compiled kernels, one thread)")
    ax.plot([], [], color="k", lw=2, label="arithmetic predicts")
    ax.plot([], [], color="#dd8452", lw=2, ls="--", label="memory traffic predicts")
    ax.legend(fontsize=7, loc="lower right")
    return fig
