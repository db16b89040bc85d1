"""Figures, scene and measurements for the chapter on splines through many keyframes.

Conventions: the camera's keyframes are intrinsic ``"ZYX"`` Euler angles ``(yaw, pitch, roll)``
in degrees, converted with :func:`rotations.quaternion_from_euler`; quaternions scalar-first
``(w, x, y, z)``; times in seconds; angular velocity and acceleration in the world frame.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from .. import matrix_from_quaternion, quaternion_angle_distance, quaternion_from_euler
from .. import splines as spl
from ..scenes import Scene
from ._style import new_figure
from .tables import HTMLTable, html_table

F64 = NDArray[np.float64]

#: The keyframed camera: intrinsic ZYX (yaw, pitch, roll) in degrees, one row per key.
CAMERA_KEYS_DEG = (
    (0, 0, 0), (50, -15, 5), (95, -5, -10), (140, 20, 0),
    (150, 35, 25), (210, 10, 0), (260, -10, -15),
)  # fmt: skip
#: Unequal key times (seconds): a fast move, a slow pan, and so on; same span as 0, 1, ..., 6.
CAMERA_TIMES = (0.0, 1.0, 1.5, 3.0, 4.0, 4.5, 6.0)

#: The schemes compared, in the chapter's order, with their curve functions and colours.
SCHEMES: dict[str, tuple[Callable[..., F64], str]] = {
    "piecewise slerp": (spl.piecewise_slerp, "#7f7f7f"),
    "squad": (spl.squad_spline, "#d62728"),
    "timed squad": (spl.timed_squad_spline, "#ff7f0e"),
    "Bézier": (spl.bezier_spline, "#1f77b4"),
    "B-spline": (spl.cumulative_bspline, "#2ca02c"),
}


def camera_keys() -> F64:
    """Quaternions of :data:`CAMERA_KEYS_DEG`, shape (7, 4), signs made continuous."""
    return spl.make_continuous(quaternion_from_euler(np.radians(CAMERA_KEYS_DEG), "ZYX"))


def camera_times(uniform: bool) -> F64:
    """:data:`CAMERA_TIMES`, or the same span split evenly (``uniform=True``)."""
    t = np.asarray(CAMERA_TIMES, dtype=float)
    return np.linspace(t[0], t[-1], len(t)) if uniform else t


def continuity(eps: float = 1e-5) -> dict[str, dict[bool, F64]]:
    """Angular-velocity jump at every interior key, per scheme, for uniform and unequal times.

    Returns ``{scheme: {uniform: jumps}}``, jumps in rad/s
    (:func:`rotations.splines.velocity_jumps`).
    """
    keys = camera_keys()
    return {
        name: {u: spl.velocity_jumps(curve, keys, camera_times(u), eps) for u in (True, False)}
        for name, (curve, _) in SCHEMES.items()
    }


def key_misses(uniform: bool = False) -> dict[str, F64]:
    """Angle (radians) between each scheme's pose at the key times and the keys."""
    keys = camera_keys()
    t = camera_times(uniform)
    return {
        name: quaternion_angle_distance(curve(keys, t, t), keys)
        for name, (curve, _) in SCHEMES.items()
    }


def sample(uniform: bool, dt: float) -> tuple[F64, dict[str, F64]]:
    """Times ``0, dt, 2 dt, ...`` over the path and every scheme's quaternions at them."""
    times = camera_times(uniform)
    n = round((times[-1] - times[0]) / dt)
    t = np.linspace(times[0], times[-1], n + 1)
    keys = camera_keys()
    return t, {name: curve(keys, t, times) for name, (curve, _) in SCHEMES.items()}


def rms_acceleration(uniform: bool, dt: float) -> dict[str, float]:
    """Root-mean-square angular acceleration (rad/s²) along the path, samples ``dt`` apart.

    Finite differences (:func:`rotations.splines.angular_acceleration`); at a jump in angular
    velocity the estimate is ``jump / dt`` at one sample, so for a curve with corners the RMS
    grows like ``dt^(-1/2)`` as the sampling is refined, while for a C¹ curve it converges.
    """
    _, runs = sample(uniform, dt)
    out = {}
    for name, q in runs.items():
        alpha = spl.angular_acceleration(q, dt)
        out[name] = float(np.sqrt(np.mean(np.sum(alpha**2, axis=-1))))
    return out


def continuity_table(jumps: dict[str, dict[bool, F64]], misses: dict[str, F64]) -> HTMLTable:
    """Largest velocity jump (uniform, unequal times) and largest miss of a key, per scheme."""
    rows = [
        [name, f"{j[True].max():.1e}", f"{j[False].max():.1e}",
         f"{np.degrees(misses[name].max()):.2f}"]
        for name, j in jumps.items()
    ]  # fmt: skip
    return html_table(
        ["scheme", "jump, equal times (rad/s)", "jump, unequal times (rad/s)",
         "largest miss of a key, unequal times (°)"],
        rows,
    )  # fmt: skip


def speed_figure(dt: float = 0.01):
    """Angular speed along the camera path with unequal key times, one panel per scheme."""
    t, runs = sample(False, dt)
    mid = 0.5 * (t[1:] + t[:-1])
    fig = new_figure(7.0, 5.2)
    axes = fig.subplots(len(runs), 1, sharex=True, sharey=True)
    for ax, (name, q) in zip(axes, runs.items(), strict=True):
        speed = np.linalg.norm(spl.angular_velocity(q, dt), axis=-1)
        ax.plot(mid, speed, color=SCHEMES[name][1], lw=1.6)
        for tk in CAMERA_TIMES:
            ax.axvline(tk, color="0.7", lw=0.6, ls=":")
        ax.set_title(name, fontsize=9, loc="left", pad=2)
        ax.grid(alpha=0.2)
    axes[len(axes) // 2].set_ylabel("angular speed (rad/s)")
    axes[-1].set_xlabel("time (s); dotted lines: key times")
    return fig


def rms_figure(rms: dict[bool, dict[str, float]]):
    """Bars of RMS angular acceleration per scheme, equal and unequal key times."""
    fig = new_figure(6.5, 3.0)
    ax = fig.subplots()
    names = list(SCHEMES)
    x = np.arange(len(names))
    for k, (uniform, label, hatch) in enumerate(
        ((True, "equal key times", ""), (False, "unequal key times", "//"))
    ):
        values = [rms[uniform][n] for n in names]
        ax.bar(x + (k - 0.5) * 0.38, values, 0.36, label=label, hatch=hatch,
               color=[SCHEMES[n][1] for n in names], edgecolor="k", lw=0.6)  # fmt: skip
    ax.set_xticks(x, names, fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("RMS angular acceleration (rad/s²)")
    from matplotlib.patches import Patch

    handles = [Patch(facecolor="white", edgecolor="k", hatch=h, label=lab)
               for h, lab in (("", "equal key times"), ("//", "unequal key times"))]  # fmt: skip
    ax.legend(handles=handles, fontsize=8)
    ax.grid(alpha=0.2, axis="y")
    return fig


def camera_mesh():
    """A small camera as a pyvista mesh: box body, lens cone along +x, viewfinder on +z."""
    import pyvista as pv

    body = pv.Box(bounds=(-0.45, 0.25, -0.25, 0.25, -0.3, 0.3)).triangulate()
    lens = pv.Cone(
        center=(0.4, 0, 0), direction=(-1, 0, 0), height=0.35, radius=0.22, resolution=16
    ).triangulate()
    finder = pv.Box(bounds=(-0.35, -0.05, -0.1, 0.1, 0.3, 0.45)).triangulate()
    return body + lens + finder


def paths_scene(n_frames: int = 61, spacing: float = 2.3) -> Scene:
    """The five schemes side by side on the camera path with unequal key times, animated."""
    t, runs = sample(False, (CAMERA_TIMES[-1] - CAMERA_TIMES[0]) / (n_frames - 1))
    names = list(runs)
    offsets = {
        n: np.array([0.0, spacing * (k - len(names) // 2), 0.0]) for k, n in enumerate(names)
    }
    scene = Scene(
        alt="Five small cameras in a row, each turning through the same seven keyframed "
        "orientations with a different spline: grey piecewise slerp, red squad, orange timed "
        "squad, blue Bézier and green B-spline. Trails traced by a point ahead of each lens "
        "show the grey one turning sharp corners at the keys and the others rounding them; "
        "the green trail passes beside the black key marks instead of through them.",
        caption="The camera path with unequal key times, five ways (piecewise slerp, squad, "
        "timed squad, Bézier, B-spline, from left to right). Each trail is traced by a "
        "point one unit ahead of the lens; black ticks mark where the keys put it. Press "
        "Play; drag to turn.",
        height=420,
        view_direction=(2.0, 0.0, 0.9),
    )
    mesh = camera_mesh()
    tip = np.array([1.2, 0.0, 0.0])
    _, dense = sample(False, 0.05)
    keys = camera_keys()
    for name in names:
        color = SCHEMES[name][1]
        scene.add_mesh(mesh, name=name, color=color)
        trail = matrix_from_quaternion(dense[name]) @ tip + offsets[name]
        seg = np.column_stack([np.arange(len(trail) - 1), np.arange(1, len(trail))])
        scene.add_lines(trail, seg, name=f"{name}:trail", color=color)
        marks = matrix_from_quaternion(keys) @ tip + offsets[name]
        ticks = np.concatenate([marks, marks * 0.9 + 0.1 * offsets[name]])
        pairs = np.column_stack([np.arange(len(marks)), np.arange(len(marks), 2 * len(marks))])
        scene.add_lines(ticks, pairs, name=f"{name}:keys", color="black")
    poses = {
        n: np.concatenate([q, np.broadcast_to(offsets[n], (len(q), 3))], axis=1)
        for n, q in runs.items()
    }
    scene.animate(poses, fps=12, labels=[f"t = {v:.2f} s" for v in t])
    return scene
