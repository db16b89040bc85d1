"""Figures and the scene of the chapter on estimating, averaging and decomposing rotations.

Conventions: Hamilton quaternions stored scalar-first ``(w, x, y, z)``, active rotations,
radians in the computations (degrees only on axes labelled so).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    quaternion_from_axis_angle,
    quaternion_from_two_vectors,
    quaternion_multiply,
    rotate_vectors,
)
from ..scenes import Scene
from ._style import new_figure

F64 = NDArray[np.float64]

__all__ = [
    "JOINT_AXIS",
    "JOINT_MAX_TWIST",
    "JOINT_TWIST_LIMIT",
    "averaging_figure",
    "joint_motion",
    "joint_scene",
    "naive_shortest_arc",
    "shortest_arc_errors",
    "shortest_arc_figure",
    "twist_angle",
    "wahba_accuracy_figure",
]

_COLORS = {
    "SVD (Kabsch)": "#dd8452",
    "Davenport q-method": "#4c72b0",
    "QUEST": "#55a868",
}
_MARKERS = {"SVD (Kabsch)": "o", "Davenport q-method": "s", "QUEST": "^"}

#: The limb's twist axis (its long axis, body x) and the joint's twist limit (radians).
JOINT_AXIS = np.array([1.0, 0.0, 0.0])
JOINT_TWIST_LIMIT = np.radians(60.0)
#: The largest twist of the wanted motion of :func:`joint_motion` (radians).
JOINT_MAX_TWIST = np.radians(150.0)


def wahba_accuracy_figure(accuracy: Sequence[dict]):
    """Median error against noise of the three solvers (left) and their largest disagreement."""
    fig = new_figure(7.0, 3.2)
    left, right = fig.subplots(1, 2)
    sigma = np.array([r["sigma"] for r in accuracy])
    for name in _COLORS:
        err = [r["median error"][name] for r in accuracy]
        left.loglog(sigma, err, marker=_MARKERS[name], color=_COLORS[name], label=name,
                    linestyle="-" if name == "SVD (Kabsch)" else "none", markersize=7,
                    fillstyle="none")  # fmt: skip
    left.set_xlabel("noise σ per component")
    left.set_ylabel("median error (rad)")
    left.legend(fontsize=8)
    left.grid(True, which="both", alpha=0.3)
    right.semilogx(sigma, [r["max difference"] for r in accuracy], "k.-",
                   label="between the three")  # fmt: skip
    if all(r.get("scipy difference") is not None for r in accuracy):
        right.semilogx(sigma, [r["scipy difference"] for r in accuracy], "x--", color="#8172b2",
                       label="to scipy")  # fmt: skip
    right.set_yscale("log")
    right.set_ylim(1e-17, 1e-12)
    right.set_xlabel("noise σ per component")
    right.set_ylabel("largest difference (rad)")
    right.legend(fontsize=8)
    right.grid(True, which="both", alpha=0.3)
    return fig


def naive_shortest_arc(u: ArrayLike, v: ArrayLike) -> F64:
    """The textbook shortest arc ``normalise(1 + u·v, u × v)`` of unit vectors (no guard)."""
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    q = np.concatenate([1.0 + np.sum(u * v, axis=-1, keepdims=True), np.cross(u, v)], axis=-1)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def shortest_arc_errors(deltas: ArrayLike, seed: int = 5, n: int = 20) -> dict[str, F64]:
    """Largest ``|R(q) u − v|`` of both formulas for unit vectors ``π − δ`` apart.

    Returns
    -------
    dict
        ``delta``, ``naive`` and ``robust`` (``rotations.quaternion_from_two_vectors``) errors,
        the largest over ``n`` random pairs per ``δ``.
    """
    rng = np.random.default_rng(seed)
    deltas = np.asarray(deltas, dtype=float)
    naive, robust = [], []
    for d in deltas:
        u = rng.normal(size=(n, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        perp = np.cross(u, rng.normal(size=(n, 3)))
        perp /= np.linalg.norm(perp, axis=1, keepdims=True)
        v = np.cos(np.pi - d) * u + np.sin(np.pi - d) * perp
        qn = naive_shortest_arc(u, v)
        qr = quaternion_from_two_vectors(u, v)
        naive.append(np.linalg.norm(rotate_vectors(qn, u) - v, axis=1).max())
        robust.append(np.linalg.norm(rotate_vectors(qr, u) - v, axis=1).max())
    return {"delta": deltas, "naive": np.array(naive), "robust": np.array(robust)}


def shortest_arc_figure(errors: dict[str, F64]):
    """Errors of the textbook and the robust shortest arc as the vectors become antiparallel."""
    fig = new_figure(5.0, 3.2)
    ax = fig.subplots()
    floor = 1e-17
    ax.loglog(errors["delta"], np.maximum(errors["naive"], floor), "o-", color="#d62728",
              label="normalise(1 + u·v, u × v)", fillstyle="none")  # fmt: skip
    ax.loglog(errors["delta"], np.maximum(errors["robust"], floor), "s-", color="#4c72b0",
              label="quaternion_from_two_vectors")  # fmt: skip
    ax.set_xlabel("δ = π − angle between u and v (rad)")
    ax.set_ylabel("largest |R u − v|")
    ax.invert_xaxis()
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    return fig


def averaging_figure(accuracy: Sequence[dict], methods: Sequence[str]):
    """Distance of each average from the geodesic mean, for each data set (log scale)."""
    fig = new_figure(7.0, 3.4)
    ax = fig.subplots()
    width = 0.8 / len(accuracy)
    colors = ("#4c72b0", "#dd8452", "#55a868")
    x = np.arange(len(methods))
    for k, r in enumerate(accuracy):
        d = np.degrees([max(r["distance"][m], 1e-12) for m in methods])
        ax.bar(x + (k - (len(accuracy) - 1) / 2) * width, d, width, color=colors[k % 3],
               label=f"σ = {r['sigma']:g} rad (median spread {np.degrees(r['spread']):.0f}°)")
    ax.set_yscale("log")
    ax.set_xticks(x, [m.replace(", ", ",\n").replace(" (", "\n(") for m in methods], fontsize=8)
    ax.set_ylabel("distance from the geodesic mean (°)")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(True, axis="y", which="both", alpha=0.3)
    return fig


def twist_angle(twist: ArrayLike, axis: ArrayLike = JOINT_AXIS) -> F64:
    """Signed angle ``2 atan2(t_vec · n, t_w)`` of twist quaternions about the unit ``axis``."""
    t = np.asarray(twist, dtype=float)
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return 2.0 * np.arctan2(t[..., 1:] @ n, t[..., 0])


def joint_motion(n_frames: int = 48) -> tuple[F64, F64]:
    """A limb's wanted motion: its long axis circles a cone while it twists up to 150° and back.

    Returns
    -------
    q : ndarray, shape (n_frames, 4)
        Wanted orientations ``swing ⊗ twist`` of the limb (body x along the limb).
    twist : ndarray, shape (n_frames,)
        The wanted twist angle (radians) of each frame.
    """
    t = np.linspace(0.0, 1.0, n_frames)
    cone = np.radians(40.0)
    phi = 2 * np.pi * t
    direction = np.stack(
        [np.full_like(t, np.cos(cone)), np.sin(cone) * np.cos(phi), np.sin(cone) * np.sin(phi)],
        axis=1,
    )
    swing = quaternion_from_two_vectors(JOINT_AXIS, direction)
    tau = JOINT_MAX_TWIST * np.sin(np.pi * t)
    twist = quaternion_from_axis_angle(JOINT_AXIS, tau)
    return quaternion_multiply(swing, twist), tau


def _limb():
    import pyvista as pv

    paddle = pv.Box(bounds=(0.0, 2.0, -0.3, 0.3, -0.06, 0.06))
    fin = pv.Box(bounds=(1.5, 2.0, -0.05, 0.05, 0.06, 0.45))
    return paddle.merge(fin)


def joint_scene(wanted: ArrayLike, clamped: ArrayLike, labels: list[str]) -> Scene:
    """The wanted pose (red ghost) and the pose clamped to the twist limit (blue), per frame."""
    import pyvista as pv

    limit, top = np.degrees(JOINT_TWIST_LIMIT), np.degrees(JOINT_MAX_TWIST)
    scene = Scene(
        alt="A flat paddle with a fin, hinged at a ball at the origin, circles a cone while "
        f"twisting about its own long axis. A translucent red copy shows the wanted twist, up "
        f"to {top:.0f} degrees; the solid blue copy points the same way but stops twisting at "
        f"{limit:.0f} degrees.",
        caption=f"A joint with a twist limit of ±{limit:.0f}°. Red (translucent): the wanted "
        "orientation; blue: the same swing with the twist clamped, "
        "<code>swing ⊗ clamp(twist)</code>. Both always point the same way; they part only while "
        "the wanted twist is beyond the limit. Press Play; drag to turn.",
        height=380,
        view_direction=(0.5, -1.2, 1.6),
    )
    limb = _limb()
    scene.add_mesh(pv.Sphere(radius=0.18, theta_resolution=16, phi_resolution=12),
                   name="socket", color="#999999")  # fmt: skip
    scene.add_mesh(limb, name="wanted", color="#d62728", opacity=0.35)
    scene.add_mesh(limb, name="clamped", color="#4c72b0")
    scene.add_axes(0.8)
    scene.animate({"wanted": np.asarray(wanted), "clamped": np.asarray(clamped)}, fps=12,
                  labels=labels)  # fmt: skip
    return scene
