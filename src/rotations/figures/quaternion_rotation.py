"""Figures, animations and scenes for the chapter on rotating with quaternions.

Conventions: right-handed axes, active rotations ``p' = q p q⁻¹``, Hamilton quaternions stored
scalar first ``(w, x, y, z)``, radians in code.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    matrix_from_axis_angle,
    matrix_from_quaternion,
    quaternion_from_axis_angle,
    quaternion_from_matrix,
    quaternion_multiply,
)
from ..animation import FramePlayer, animate_figure
from ..models import aircraft, to_pyvista
from ..scenes import Scene
from ._style import new_figure

__all__ = [
    "belt_frames",
    "belt_geometry",
    "belt_trick_scene",
    "double_cover_animation",
    "half_angle_figure",
    "inverse_error_figure",
    "inverse_error_sweep",
    "left_product_real_parts",
    "naive_quaternion_from_matrix",
    "rodrigues",
    "rotated_tip",
    "rotation_scene",
]


def rodrigues(axis: ArrayLike, angle: ArrayLike, v: ArrayLike) -> NDArray[np.float64]:
    """Rodrigues' formula ``v cos θ + (u × v) sin θ + u (u·v)(1 − cos θ)`` for unit ``u``.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Unit axes.
    angle : array_like, shape (...)
        Angles in radians.
    v : array_like, shape (..., 3)
        Vectors to rotate.

    Returns
    -------
    ndarray, shape (..., 3)
    """
    u = np.asarray(axis, dtype=float)
    v = np.asarray(v, dtype=float)
    t = np.asarray(angle, dtype=float)[..., None]
    dot = np.sum(u * v, axis=-1, keepdims=True)
    return v * np.cos(t) + np.cross(u, v) * np.sin(t) + u * dot * (1 - np.cos(t))


def left_product_real_parts(n: int, rng: np.random.Generator) -> NDArray[np.float64]:
    """Real parts of ``q p`` for ``n`` random unit ``q`` and random pure ``p``.

    The essay claims that ``q p`` always leaves the pure quaternions; its real part is
    ``−q_v · p``, which is non-zero unless ``q_v`` is perpendicular to ``p`` (or zero).

    Parameters
    ----------
    n : int
        Number of random pairs.
    rng : numpy.random.Generator
        Seeded generator.

    Returns
    -------
    ndarray, shape (n,)
    """
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    p = np.concatenate([np.zeros((n, 1)), rng.normal(size=(n, 3))], axis=1)
    return quaternion_multiply(q, p)[:, 0]


# ---- quaternion from matrix: the naive formula and Shepperd's ----


def naive_quaternion_from_matrix(R: ArrayLike) -> NDArray[np.float64]:
    """The textbook inverse ``w = √(1 + tr R)/2``, ``x = (R₃₂ − R₂₃)/(4w)``, ... (no branching).

    Shown to fail: near a half turn ``1 + tr R`` is the difference of nearly equal numbers and
    ``w`` is tiny, so the division amplifies rounding; at exactly 180° it divides by zero.
    Non-finite results are returned as NaN rather than warned about.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 4)
    """
    R = np.asarray(R, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.sqrt(np.maximum(1.0 + np.trace(R, axis1=-2, axis2=-1), 0.0)) / 2
        x = (R[..., 2, 1] - R[..., 1, 2]) / (4 * w)
        y = (R[..., 0, 2] - R[..., 2, 0]) / (4 * w)
        z = (R[..., 1, 0] - R[..., 0, 1]) / (4 * w)
    q = np.stack([w, x, y, z], axis=-1)
    return np.where(np.isfinite(q), q, np.nan)


def _sign_aligned_error(a: NDArray, b: NDArray) -> NDArray:
    """Largest component error between quaternions, up to the sign ``q ~ -q``."""
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def inverse_error_sweep(
    deltas: ArrayLike, n_axes: int = 20, seed: int = 9
) -> dict[str, NDArray[np.float64]]:
    """Errors of the naive inverse and of Shepperd's method at angles ``π − δ``.

    For each ``δ``, ``n_axes`` random unit axes give matrices ``R = R(u, π − δ)``. Errors are
    the largest component difference (up to sign), maximised over the axes:

    * ``naive``: naive formula against :func:`rotations.quaternion_from_matrix`;
    * ``shepperd``: :func:`rotations.quaternion_from_matrix` against the exact
      ``(cos(θ/2), sin(θ/2) u)``.

    NaN in ``naive`` means the formula produced no finite number.

    Parameters
    ----------
    deltas : array_like, shape (m,)
        Distances ``π − θ`` in radians, positive.
    n_axes : int
        Random axes per angle.
    seed : int
        Seed of the axes.

    Returns
    -------
    dict of str to ndarray, shape (m,)
        ``delta``, ``naive``, ``shepperd``.
    """
    rng = np.random.default_rng(seed)
    delta = np.asarray(deltas, dtype=float)
    axes = rng.normal(size=(n_axes, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    theta = np.pi - delta[:, None]  # (m, n_axes)
    R = matrix_from_axis_angle(axes[None, :, :], theta)
    exact = quaternion_from_axis_angle(axes[None, :, :], theta)
    shepperd = quaternion_from_matrix(R)
    naive = naive_quaternion_from_matrix(R)
    naive_err = _sign_aligned_error(naive, shepperd)
    naive_err = np.where(np.isnan(naive).any(axis=-1), np.nan, naive_err)
    return {
        "delta": delta,
        "naive": naive_err.max(axis=1),
        "shepperd": _sign_aligned_error(shepperd, exact).max(axis=1),
    }


def inverse_error_figure(sweep: dict[str, NDArray[np.float64]]):
    """Log-log plot of :func:`inverse_error_sweep`: the naive formula degrades as ``δ → 0``."""
    fig = new_figure(6.0, 3.6)
    ax = fig.add_subplot()
    d = sweep["delta"]
    ax.loglog(
        d,
        np.where(sweep["naive"] > 0, sweep["naive"], np.nan),
        "o-",
        ms=3,
        color="#c44e52",
        label="naive: $w=\\sqrt{1+\\mathrm{tr}R}/2$, then divide by $4w$",
    )
    failed = np.isnan(sweep["naive"])
    if failed.any():
        ax.loglog(
            d[failed],
            np.full(failed.sum(), 2.0),
            "x",
            color="#c44e52",
            label="naive: no finite result (division by zero) for some axis",
        )
    floor = np.finfo(float).eps / 4
    ax.loglog(
        d,
        np.maximum(sweep["shepperd"], floor),
        "s-",
        ms=3,
        color="#4c72b0",
        label="Shepperd (largest diagonal term), rotations.quaternion_from_matrix",
    )
    ax.axhline(np.finfo(float).eps, color="0.6", lw=0.8, ls="--")
    ax.text(
        d.min(),
        np.finfo(float).eps * 1.6,
        "machine epsilon ",
        ha="right",
        va="bottom",
        fontsize=8,
        color="0.4",
    )
    ax.set_xlabel(r"$\pi - \theta$ (radians): distance of the rotation angle from a half turn")
    ax.set_ylabel("largest component error")
    ax.invert_xaxis()
    ax.set_ylim(floor / 2, 10)
    ax.legend(fontsize=8, loc="center right")
    ax.grid(True, which="major", color="0.92")
    return fig


# ---- the half angle ----


def half_angle_figure(n: int = 200):
    """Angle of ``q p`` and of ``q p q*`` for ``q = cos φ + sin φ k`` and ``p = i``, against φ.

    With the axis perpendicular to ``p`` each factor turns ``p`` by φ: the one-sided product
    ``q p`` (which is pure here) by φ, the sandwich by 2φ. So ``q`` must carry φ = θ/2.
    """
    phi = np.linspace(0, np.pi, n)
    q = np.stack([np.cos(phi), 0 * phi, 0 * phi, np.sin(phi)], axis=1)
    p = np.array([0.0, 1.0, 0.0, 0.0])
    one = quaternion_multiply(q, p)
    two = quaternion_multiply(one, q * [1, -1, -1, -1])
    fig = new_figure(5.6, 3.4)
    ax = fig.add_subplot()
    for quat, label, color in (
        (one, r"$q\,\mathbf{i}$", "#dd8452"),
        (two, r"$q\,\mathbf{i}\,q^*$", "#4c72b0"),
    ):
        angle = np.unwrap(np.arctan2(quat[:, 2], quat[:, 1]))
        ax.plot(np.degrees(phi), np.degrees(angle), color=color, lw=2, label=label)
    ax.set_xlabel(r"$\phi$ in $q = \cos\phi + \sin\phi\,\mathbf{k}$ (degrees)")
    ax.set_ylabel("angle in the x-y plane (°)")
    ax.set_xticks(np.arange(0, 181, 45))
    ax.set_yticks(np.arange(0, 361, 90))
    ax.grid(True, color="0.92")
    ax.legend()
    return fig


# ---- the double cover ----


def _object_outline() -> NDArray[np.float64]:
    """A flat arrow-shaped outline (nose along +x) for the top view."""
    return np.array([[1.0, 0.0], [0.2, 0.45], [0.2, 0.18], [-0.8, 0.18],
                     [-0.8, -0.18], [0.2, -0.18], [0.2, -0.45], [1.0, 0.0]])  # fmt: skip


def double_cover_animation(n_frames: int = 25) -> FramePlayer:
    """A turn about z from 0 to 720°: the object, its quaternion, and the quaternion's w.

    The object (seen from above) is back after 360°; its quaternion
    ``q(t) = cos(t/2) + sin(t/2) k`` is then at −1 and returns to +1 only at 720°.
    """
    ts = np.linspace(0, 4 * np.pi, n_frames)
    fig = new_figure(7.6, 2.7)
    a0, a1, a2 = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1, 1, 1.5]})
    outline = _object_outline()
    circle = np.linspace(0, 2 * np.pi, 200)
    grid = np.linspace(0, 4 * np.pi, 400)
    # Left: the object seen from above, its start (grey) and the angle turned so far.
    a0.fill(outline[:, 0], outline[:, 1], color="0.9", zorder=0)
    (body,) = a0.fill(outline[:, 0], outline[:, 1], color="#4c72b0", alpha=0.85)
    (turn,) = a0.plot([], [], color="k", lw=1)
    a0.set_xlim(-1.5, 1.5)
    a0.set_ylim(-1.5, 1.5)
    a0.set_aspect("equal")
    a0.set_axis_off()
    # Middle: the quaternion q(t) = cos(t/2) + sin(t/2) k on the unit circle of the (w, z) plane.
    a1.plot(np.cos(circle), np.sin(circle), color="0.8")
    (path,) = a1.plot([], [], color="#c44e52", lw=2)
    (dot,) = a1.plot([], [], "o", color="#c44e52", ms=7)
    a1.plot([1], [0], "k+", ms=9)
    a1.plot([-1], [0], "kx", ms=7)
    a1.text(1.08, -0.28, "+1", fontsize=9)
    a1.text(-1.45, -0.28, "−1", fontsize=9)
    a1.set_title("quaternion q in the (w, z) plane", fontsize=9)
    a1.set_xlim(-1.6, 1.6)
    a1.set_ylim(-1.4, 1.4)
    a1.set_aspect("equal")
    a1.set_xlabel("w", fontsize=8)
    a1.set_ylabel("z", fontsize=8)
    a1.tick_params(labelsize=7)
    # Right: the scalar part w = cos(t/2) against the turn angle.
    a2.plot(np.degrees(grid), np.cos(grid / 2), color="0.75")
    (trace,) = a2.plot([], [], color="#c44e52", lw=2)
    (mark,) = a2.plot([], [], "o", color="#c44e52", ms=6)
    a2.axhline(0, color="0.85", lw=0.8)
    for angle in (360, 720):
        a2.axvline(angle, color="0.6", lw=0.8, ls="--")
    a2.set_xticks([0, 180, 360, 540, 720])
    a2.set_yticks([-1, 0, 1])
    a2.tick_params(labelsize=7)
    a2.set_xlabel("turn angle t (degrees)", fontsize=8)
    a2.set_title("w = cos(t/2)", fontsize=9)

    def update(i: int) -> None:
        t = ts[i]
        c, s = np.cos(t), np.sin(t)
        body.set_xy(outline @ np.array([[c, -s], [s, c]]).T)
        arc = np.linspace(0, t, 200)
        r = 1.15 + 0.08 * arc / (2 * np.pi)
        turn.set_data(r * np.cos(arc), r * np.sin(arc))
        a0.set_title(f"object: turned {np.degrees(t):.0f}°", fontsize=9)
        half = np.linspace(0, t / 2, 200)
        path.set_data(np.cos(half), np.sin(half))
        dot.set_data([np.cos(t / 2)], [np.sin(t / 2)])
        done = grid[grid <= t]
        trace.set_data(np.degrees(done), np.cos(done / 2))
        mark.set_data([np.degrees(t)], [np.cos(t / 2)])

    # Lay the figure out once, at the final resolution, then freeze the layout: re-running the
    # constrained-layout solver for every frame would double the rendering time.
    update(n_frames - 1)
    fig.set_dpi(84)
    fig.canvas.draw()
    fig.set_layout_engine("none")
    return animate_figure(
        fig,
        update,
        n_frames,
        alt="Three panels animated together as an arrow-shaped object turns about the vertical "
        "axis from 0 to 720 degrees. Left: the object seen from above, back in its starting "
        "orientation at 360 and at 720 degrees. Middle: its quaternion moving round a unit circle "
        "at half the speed, reaching minus one at 360 degrees and plus one only at 720 degrees. "
        "Right: the scalar part cos(t/2) falling from 1 to -1 and rising back to 1.",
        caption="One turn of the object is half a turn of its quaternion. At 360° the object "
        "looks exactly as at the start, but <i>q</i> = −1; only at 720° is <i>q</i> = +1 again.",
        labels=[f"t = {np.degrees(t):.0f}°" for t in ts],
        fps=6,
        dpi=84,
    )


# ---- the 3D scene: p rotated about u by theta, with the aircraft ----


def _arrow(start: ArrayLike, vector: ArrayLike, radius: float = 0.025):
    import pyvista as pv

    v = np.asarray(vector, dtype=float)
    return pv.Arrow(
        start=start,
        direction=v,
        tip_length=0.15,
        tip_radius=2.2 * radius,
        shaft_radius=radius,
        scale=float(np.linalg.norm(v)),
    )


def rotation_scene(axis: ArrayLike, theta: float, p: ArrayLike, n_frames: int = 41) -> Scene:
    """The aircraft and a vector ``p`` fixed to it, turned about ``axis`` by ``theta``.

    Frame ``f`` has the pose ``q_f = cos(t_f θ/2) + sin(t_f θ/2) u`` with ``t_f`` from 0 to 1.
    Static items: the axis (black), the start of ``p`` (grey) and the circle its tip sweeps.

    Parameters
    ----------
    axis : array_like, shape (3,)
        Rotation axis (normalised here).
    theta : float
        Angle in radians.
    p : array_like, shape (3,)
        The vector rotated with the aircraft.
    n_frames : int
        Number of frames.

    Returns
    -------
    rotations.scenes.Scene
        Meshes ``"aircraft"`` and ``"p"`` are animated.
    """
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    p = np.asarray(p, dtype=float)
    scene = Scene(
        alt="An aircraft and an orange arrow p attached to it turn together about a black axis "
        "through the origin; the tip of p moves along a grey circular arc around the axis.",
        caption="The rotation <i>p</i> ↦ <i>q p q</i><sup>−1</sup> with <i>q</i> = cos(θ/2) + "
        "sin(θ/2) <b>u</b>. Press Play to turn the aircraft and the vector <b>p</b> (orange) "
        "about the axis <b>u</b> (black); the grey arrow is <b>p</b> before the turn, the grey arc "
        "the path of its tip. Drag to look from any side.",
        height=400,
        view_direction=(1.6, -2.2, 1.2),
    )
    scene.add_mesh(to_pyvista(aircraft(length=1.6)), name="aircraft", color="#9db4d6")
    scene.add_mesh(_arrow((0, 0, 0), 1.35 * u, radius=0.018), name="axis", color="#222222")
    scene.add_mesh(_arrow((0, 0, 0), -0.9 * u, radius=0.012), name="axis-back", color="#222222")
    scene.add_mesh(_arrow((0, 0, 0), p, radius=0.02), name="p-start", color="#b0b0b0")
    scene.add_mesh(_arrow((0, 0, 0), p, radius=0.028), name="p", color="#dd8452")
    arc = rodrigues(u, np.linspace(0, theta, 64), np.broadcast_to(p, (64, 3)))
    scene.add_lines(
        arc, np.stack([np.arange(63), np.arange(1, 64)], axis=1), name="arc", color="#808080"
    )
    scene.add_axes(0.6, origin=(0, 0, -0.9))
    ts = np.linspace(0, 1, n_frames)
    quats = quaternion_from_axis_angle(u, ts * theta)
    scene.animate(
        {"aircraft": quats, "p": quats},
        fps=12,
        labels=[f"θ = {np.degrees(t * theta):.0f}°" for t in ts],
    )
    return scene


def rotated_tip(scene: Scene, frame: int) -> NDArray[np.float64]:
    """World position of the tip of the animated arrow ``p`` at ``frame`` (its farthest vertex)."""
    pts = scene.world_points("p", frame)
    return pts[np.argmax(np.linalg.norm(pts, axis=1))]


def belt_frames(
    n_segments: int = 48, twist_frames: int = 24, untwist_frames: int = 36
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Orientation of every cross-section of a belt, frame by frame: twisted, then untwisted.

    The belt runs from a wall (``s = 0``) to a plate (``s = 1``). In the first part the plate
    turns twice about the belt's axis x, and the cross-section at ``s`` has turned by ``4πts``.
    In the second part the framing is ``q(s) = q_x(2πs) q_n(2πs)`` with the axis ``n`` swinging
    from ``+x`` to ``-x`` through ``+y``: at ``n = x`` this is the two-turn twist, at ``n = -x``
    it is no twist at all, and at the plate ``q(1) = (-1)(-1) = 1`` throughout. The loop of
    rotations along a belt with two full turns can thus be shrunk to nothing while the plate
    keeps its orientation; with one full turn it cannot, since ``q_x(2π) = -1``.

    Returns
    -------
    s : ndarray, shape (n_segments + 1,)
        Positions along the belt, 0 at the wall and 1 at the plate.
    q : ndarray, shape (twist_frames + untwist_frames, n_segments + 1, 4)
        Unit quaternion of each cross-section at each frame.
    """
    s = np.linspace(0.0, 1.0, n_segments + 1)
    x = np.array([1.0, 0.0, 0.0])

    def turn(axis: NDArray[np.float64], angle: NDArray[np.float64]) -> NDArray[np.float64]:
        # (cos(a/2), sin(a/2) axis), followed continuously: the conversions return the
        # canonical sign and would fold the path back at every half turn.
        half = 0.5 * np.asarray(angle)[..., None]
        v = np.sin(half) * axis
        return np.concatenate([np.broadcast_to(np.cos(half), (*v.shape[:-1], 1)), v], axis=-1)

    t = np.linspace(0.0, 1.0, twist_frames)[:, None]
    twist = turn(x, 4 * np.pi * t * s)
    lam = np.linspace(0.0, 1.0, untwist_frames)
    n = np.stack([np.cos(np.pi * lam), np.sin(np.pi * lam), np.zeros_like(lam)], axis=1)
    base = turn(x, 2 * np.pi * s)  # (S, 4)
    swing = turn(n[:, None, :], 2 * np.pi * s[None, :])
    untwist = quaternion_multiply(base[None], swing)
    return s, np.concatenate([twist, untwist])


def belt_geometry(
    q: ArrayLike, s: ArrayLike, length: float = 3.0, width: float = 0.4, bend: float = 0.5
) -> dict[str, NDArray[np.float64]]:
    """The belt's centre line, ribbon vertices and stitched edge from its framing.

    With ``bend = 1`` the belt cannot stretch: its tangent at ``s`` is the framing's x axis and
    the centre line is the integral of the tangent from the wall (trapezoid rule). That curve
    swings behind the wall for part of the untwisting, so the picture uses ``bend = 0.5``: the
    centre line halfway between the straight belt and the inextensible one. The cross-sections'
    orientations, which carry the whole argument, are the framing itself in either case.
    """
    if not 0.0 <= bend <= 1.0:
        raise ValueError(f"bend must lie in [0, 1], got {bend}")
    qa = np.asarray(q, dtype=float)
    sa = np.asarray(s, dtype=float)
    tangent = matrix_from_quaternion(qa)[..., :, 0]
    across = matrix_from_quaternion(qa)[..., :, 1]
    ds = np.diff(sa)[..., :, None] * length
    steps = 0.5 * (tangent[..., 1:, :] + tangent[..., :-1, :]) * ds
    curve = np.concatenate([np.zeros_like(steps[..., :1, :]), np.cumsum(steps, axis=-2)], axis=-2)
    straight = np.zeros_like(curve)
    straight[..., 0] = length * sa
    centre = (1.0 - bend) * straight + bend * curve
    half = 0.5 * width * across
    ribbon = np.stack([centre - half, centre + half], axis=-2).reshape(*centre.shape[:-2], -1, 3)
    return {"centre": centre, "ribbon": ribbon, "stitch": centre + 0.9 * half}


def belt_trick_scene(n_segments: int = 48) -> tuple[Scene, NDArray[np.float64]]:
    """The belt (plate) trick as an animated scene; also returns the plate's quaternions.

    A belt fixed to a wall holds a plate. First the plate turns through 720° about the belt;
    then the belt is untwisted by carrying the plate around it without turning it, exactly as
    :func:`belt_frames` computes. A stitched line along one edge shows the twist.
    """
    import pyvista as pv

    s, q = belt_frames(n_segments)
    geometry = belt_geometry(q, s)
    n_frames = len(q)
    k = np.arange(n_segments)
    quads = np.stack([2 * k, 2 * k + 1, 2 * k + 3, 2 * k + 2], axis=1)
    faces = np.hstack([np.full((n_segments, 1), 4), quads]).ravel()
    scene = Scene(
        alt="A belt runs from a wall to a square plate. The plate turns twice about the belt, "
        "twisting it; then the plate travels around the belt without turning and the belt "
        "comes out straight and untwisted.",
        caption="The belt trick. Frames 1 to 24: the plate turns through 720° and the belt "
        "takes two full twists. Frames 25 to 60: the plate, never turning, is carried round "
        "the belt and the twists vanish. The dark line stitched along one edge shows the twist.",
        height=400,
        view_direction=(0.6, -2.0, 0.9),
    )
    scene.add_mesh(pv.PolyData(geometry["ribbon"][0], faces=faces), name="belt", color="#c98b2b")
    stitch = np.stack([k, k + 1], axis=1)
    scene.add_lines(geometry["stitch"][0], stitch, name="stitch", color="#3a2a10")
    wall = pv.Box(bounds=(-0.12, 0.0, -1.0, 1.0, -1.0, 1.0))
    scene.add_mesh(wall, name="wall", color="#9a9a9a")
    plate = pv.Box(bounds=(0.0, 0.06, -0.55, 0.55, -0.55, 0.55))
    scene.add_mesh(plate, name="plate", color="#4c72b0")
    marker = pv.Sphere(radius=0.12, center=(0.09, 0.38, 0.38))
    scene.add_mesh(marker, name="marker", color="#dd8452")
    plate_q = q[:, -1, :]
    end = geometry["centre"][:, -1, :]
    pose = np.concatenate([plate_q, end], axis=1)
    labels = [f"twist {720 * i / 23:.0f}°" for i in range(24)] + [
        f"untwisting {100 * j / 35:.0f}%" for j in range(36)
    ]
    scene.animate(
        {"plate": pose, "marker": pose},
        vertices={"belt": geometry["ribbon"], "stitch": geometry["stitch"]},
        fps=12,
        labels=labels[:n_frames],
    )
    return scene, plate_q
