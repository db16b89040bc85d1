"""Figures and scenes of the kinematics chapter: convergence on coning motion, drift, the cone."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .. import integrate_angular_velocity
from ..comparison.integration import ConingMotion, ConvergenceResult
from ..scenes import Scene
from ._side_by_side import side_by_side_scene
from ._style import new_figure
from .tables import HTMLTable, html_table

F64 = NDArray[np.float64]

__all__ = [
    "METHOD_COLORS",
    "coning_scene",
    "coning_scene_runs",
    "convergence_figure",
    "cost_table",
    "gyro_figure",
]

METHOD_COLORS = {"exact": "#4c72b0", "euler": "#dd8452", "midpoint": "#55a868", "rk4": "#c44e52"}


def convergence_figure(result: ConvergenceResult, sampled: dict | None = None):
    """Error at the final time against step size, each scheme and representation, log-log.

    Left: against the closed-form coning attitude; right: against the exact solution of the
    held (piecewise-constant) rates. Quaternions solid with dots, matrices dashed with crosses.
    """
    fig = new_figure(7.2, 3.6)
    axes = fig.subplots(1, 2, sharex=True, sharey=True)
    h = result.steps
    for ax, errors, title in (
        (axes[0], result.truth, "against the closed-form attitude"),
        (axes[1], result.held, "against the held rates, solved exactly"),
    ):
        for (rep, method), e in errors.items():
            if method == "exact" and ax is axes[1]:
                continue
            style = "o-" if rep == "quaternion" else "x--"
            ax.loglog(h, np.maximum(e, 1e-17), style, ms=3.5, lw=1.1, color=METHOD_COLORS[method],
                      label=f"{method}, {rep}")  # fmt: skip
        ax.set_title(title, fontsize=9, loc="left")
        ax.set_xlabel("step $h$ (s)")
        ax.grid(alpha=0.3, which="both")
    if sampled is not None:
        axes[0].loglog(sampled["steps"], np.maximum(sampled["errors"], 1e-17), "s:", ms=3,
                       color="k", label="rk4, rate sampled at its stages")  # fmt: skip
    axes[0].set_ylabel("angle error at the end (rad)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, ncol=3, loc="outside lower center")
    return fig


def gyro_figure(g: dict):
    """Angle from the truth (left) and from the float64 quaternion run (right) against time."""
    fig = new_figure(7.2, 3.2)
    axes = fig.subplots(1, 2, sharex=True)
    styles = {
        ("quaternion", "float64"): ("#4c72b0", "-"),
        ("matrix", "float64"): ("#dd8452", "--"),
        ("quaternion", "float32"): ("#55a868", "-"),
        ("matrix", "float32"): ("#c44e52", "--"),
    }
    t = g["t"]
    for key, (color, ls) in styles.items():
        label = f"{key[0]}, {key[1]}"
        axes[0].plot(t, np.degrees(g["truth_error"][key]), ls, color=color, label=label)
        e = g["arithmetic_error"][key]
        if np.any(e > 0):
            axes[1].semilogy(t, np.maximum(e, 1e-17), ls, color=color, label=label)
    axes[0].plot(t, np.degrees(g["bias"] * t), ":", color="0.4", label="bias × time")
    axes[0].set_ylabel("angle from the truth (degrees)")
    axes[1].set_ylabel("angle from float64 quaternion (rad)")
    for ax in axes:
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    return fig


def cost_table(ca: dict) -> HTMLTable:
    """The cost/accuracy table of :func:`rotations.comparison.integration.cost_accuracy`."""
    rows = []
    for method in ("exact", "euler", "midpoint", "rk4"):
        lo, hi = ca["ratio_interval"][method]
        rows.append([
            method,
            f"{ca['ns_per_step'][('quaternion', method)]:.0f}",
            f"{ca['ns_per_step'][('matrix', method)]:.0f}",
            f"{ca['ratio'][method]:.2f} ({lo:.2f} to {hi:.2f})",
            f"{ca['error'][('quaternion', method)]:.3g}",
            f"{ca['error'][('matrix', method)]:.3g}",
        ])  # fmt: skip
    return html_table(
        ["scheme", "quaternion ns/step", "matrix ns/step", "matrix / quaternion time (range)",
         "quaternion error (rad)", "matrix error (rad)"],
        rows,
    )  # fmt: skip


def coning_scene_runs(
    motion: ConingMotion | None = None, periods: float = 3.0, steps_per_period: int = 8,
    method: str = "exact",
) -> tuple[F64, F64, F64]:  # fmt: skip
    """Times, true attitudes and coarsely integrated attitudes (held mean rates) of the scene."""
    motion = motion or ConingMotion(beta=0.5, rate=2 * np.pi)
    period = 2 * np.pi / motion.rate
    n = round(periods * steps_per_period)
    h = period / steps_per_period
    t = h * np.arange(n + 1)
    truth = motion.attitude(t)
    q = integrate_angular_velocity(truth[0], motion.mean_rates(h, n), h, "body", method)
    integrated = np.concatenate([truth[:1], q])
    # signs made continuous with the truth for a smooth animation
    integrated *= np.where(np.einsum("ij,ij->i", integrated, truth) < 0, -1.0, 1.0)[:, None]
    return t, truth, integrated


def coning_scene(periods: float = 3.0, steps_per_period: int = 8) -> Scene:
    """Two aircraft in coning motion: the closed form, and the held-rate integration of it."""
    import pyvista as pv

    t, truth, integrated = coning_scene_runs(periods=periods, steps_per_period=steps_per_period)
    arrow = pv.Arrow(start=(0, 0, 0), direction=(0, 0, 1), scale=1.2, tip_length=0.2,
                     tip_radius=0.05, shaft_radius=0.015)  # fmt: skip
    return side_by_side_scene(
        {"truth": truth, "integrated": integrated},
        {"truth": "#4c72b0", "integrated": "#dd8452"},
        (0.0, -2.6, 0.0),
        alt="Two small aircraft side by side, each with a black arrow standing out of its back "
        "along its own z axis. Both wobble so that the arrow sweeps a cone about the vertical. "
        "The blue one follows the exact motion and its arrow tip traces one closed circle; the "
        "orange one is stepped forward eight times per cone period with the rate held constant "
        "over each step, and its arrow tip's path slowly slides round, a drift about the "
        "vertical that grows with every cone.",
        caption="Coning motion. Blue: the closed-form attitude. Orange: the exact "
        "(zeroth-order-hold) quaternion update, fed the mean rate of each of eight steps per "
        "period. The trails are the tips of the body z axes. Press Play; drag to turn.",
        length=1.6,
        view_direction=(1.2, -1.6, 1.3),
        fps=8,
        labels=[f"t = {v:.3f} s" for v in t],
        trail=(0.0, 0.0, 1.2),
        carried={"z": (arrow, "#222222")},
    )
