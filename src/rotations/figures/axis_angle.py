"""Figures, scenes and measurements for the chapter on axis-angle.

Conventions: right-handed axes, active rotations of column vectors, radians; a rotation by
``theta`` about the unit axis ``u`` turns counter-clockwise seen from the tip of ``u``.

The "textbook" formulas here (:func:`trace_angle`, :func:`skew_axis`) are the direct readings
of the matrix the chapter measures against :func:`rotations.axis_angle_from_matrix`; they are
deliberately naive and not part of the package API.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    axis_angle_from_matrix,
    matrix_from_axis_angle,
    quaternion_from_axis_angle,
    quaternion_multiply,
    rotate_vectors,
)
from ..models import aircraft, to_pyvista
from ..scenes import Scene
from ._style import new_figure, style_axes_3d

EPS = float(np.finfo(float).eps)
AXIS_COLOR = "#222222"
FIRST_COLOR = "#1f77b4"
SECOND_COLOR = "#ff7f0e"
SUM_COLOR = "#9a9a9a"
PLANE_COLOR = "#4c72b0"


# ---- the naive readings of a matrix, and how accurate they are ----
def vee(A: ArrayLike) -> NDArray[np.float64]:
    """``(A[2,1] - A[1,2], A[0,2] - A[2,0], A[1,0] - A[0,1])``: twice the axial vector of A.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3)
        For a rotation matrix, ``2 sin(theta) u``.
    """
    a = np.asarray(A, dtype=float)
    return np.stack(
        [a[..., 2, 1] - a[..., 1, 2], a[..., 0, 2] - a[..., 2, 0], a[..., 1, 0] - a[..., 0, 1]],
        axis=-1,
    )


def trace_angle(R: ArrayLike) -> NDArray[np.float64]:
    """The textbook angle ``arccos((tr R - 1) / 2)`` (argument clipped to [-1, 1]).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (...)
        Angle in ``[0, pi]``.
    """
    r = np.asarray(R, dtype=float)
    return np.arccos(np.clip((np.trace(r, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0))


def skew_axis(R: ArrayLike) -> NDArray[np.float64]:
    """The textbook axis ``vee(R - R^T) / (2 sin theta)`` with the trace angle.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 3)
        NaN where ``sin theta`` is zero (the identity and half turns).
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        return vee(R) / (2.0 * np.sin(trace_angle(R)))[..., None]


def random_axes(n: int, rng: np.random.Generator) -> NDArray[np.float64]:
    """``n`` unit vectors uniformly distributed on the sphere."""
    u = rng.normal(size=(n, 3))
    return u / np.linalg.norm(u, axis=1, keepdims=True)


def angle_errors(thetas: ArrayLike, rng: np.random.Generator) -> dict[str, NDArray[np.float64]]:
    """Absolute angle errors of the trace formula and of the package, one random axis per angle.

    Parameters
    ----------
    thetas : array_like, shape (n,)
        Angles in ``(0, pi]``.
    rng : numpy.random.Generator

    Returns
    -------
    dict
        ``theta``, ``trace`` (error of :func:`trace_angle`), ``package`` (error of
        :func:`rotations.axis_angle_from_matrix`).
    """
    theta = np.asarray(thetas, dtype=float)
    R = matrix_from_axis_angle(random_axes(len(theta), rng), theta)
    return {
        "theta": theta,
        "trace": np.abs(trace_angle(R) - theta),
        "package": np.abs(axis_angle_from_matrix(R)[1] - theta),
    }


def axis_errors(deltas: ArrayLike, rng: np.random.Generator) -> dict[str, NDArray[np.float64]]:
    """Axis errors ``|u_est - u|`` at ``theta = pi - delta``, one random axis per delta.

    Parameters
    ----------
    deltas : array_like, shape (n,)
        Distances ``pi - theta`` in ``(0, 1]``.
    rng : numpy.random.Generator

    Returns
    -------
    dict
        ``delta``, ``skew`` (error of :func:`skew_axis`), ``direction`` (error of the
        normalised ``vee(R - R^T)``, which avoids the trace), ``package`` (error of the axis of
        :func:`rotations.axis_angle_from_matrix`).
    """
    delta = np.asarray(deltas, dtype=float)
    u = random_axes(len(delta), rng)
    R = matrix_from_axis_angle(u, np.pi - delta)
    w = vee(R)
    return {
        "delta": delta,
        "skew": np.linalg.norm(skew_axis(R) - u, axis=1),
        "direction": np.linalg.norm(w / np.linalg.norm(w, axis=1, keepdims=True) - u, axis=1),
        "package": np.linalg.norm(axis_angle_from_matrix(R)[0] - u, axis=1),
    }


def conditioning_figure(
    angles: dict[str, NDArray[np.float64]], axes: dict[str, NDArray[np.float64]]
) -> Any:
    """Two log-log panels: angle error near 0, axis error near pi, textbook vs package.

    Errors below ``1e-18`` (including exact zeros) are drawn at that floor.
    """
    floor = 1e-18
    fig = new_figure(8.4, 3.6)
    left, right = fig.subplots(1, 2)
    th, de = angles["theta"], axes["delta"]
    series = (
        (left, th, angles["trace"], r"$\arccos((\mathrm{tr}\,R-1)/2)$"),
        (left, th, angles["package"], "rotations (via quaternion)"),
        (right, de, axes["skew"], r"$\mathrm{vee}(R-R^T)/(2\sin\theta)$"),
        (right, de, axes["direction"], r"$\mathrm{vee}(R-R^T)$ normalised"),
        (right, de, axes["package"], "rotations (via quaternion)"),
    )
    for ax, x, err, label in series:
        ax.loglog(x, np.maximum(err, floor), ".", ms=3, label=label)
    left.loglog(
        th, np.minimum(EPS / th, th), "k--", lw=1, label=r"$\min(\varepsilon/\theta, \theta)$"
    )
    right.loglog(de, EPS / de, "k--", lw=1, label=r"$\varepsilon/(\pi-\theta)$")
    right.loglog(de, np.minimum(EPS / de**2, 1), "k:", lw=1, label=r"$\varepsilon/(\pi-\theta)^2$")
    left.set_xlabel(r"angle $\theta$ (rad)")
    left.set_ylabel(r"absolute error in $\theta$ (rad)")
    left.set_title(r"angle near $0$")
    left.set_ylim(floor / 3, 1.0)
    right.set_xlabel(r"distance from a half turn, $\pi-\theta$ (rad)")
    right.set_ylabel(r"axis error $|\hat{\mathbf{u}}-\mathbf{u}|$")
    right.set_title(r"axis near $\pi$")
    right.set_ylim(floor / 3, 10 * max(10.0, float(np.max(axes["skew"]))))
    for ax in (left, right):
        ax.legend(fontsize=7, loc="upper right")
    return fig


# ---- Rodrigues' construction ----
def _arrow(
    ax: Any, start: ArrayLike, vec: ArrayLike, color: str, label: str, at: float = 1.08, **kw: Any
) -> None:
    s, v = np.asarray(start, float), np.asarray(vec, float)
    ax.quiver(*s, *v, color=color, arrow_length_ratio=0.12, lw=2, **kw)
    ax.text(*(s + at * v), label, color=color, fontsize=11)


def rodrigues_figure(axis: ArrayLike, v: ArrayLike, theta: float) -> Any:
    """The split of ``v`` into parts along and across ``axis``, and the turn of the second part.

    Draws the axis ``u``, the vector ``v``, its parallel part ``(u.v) u``, its perpendicular part
    ``v_perp``, the circle ``v_perp`` sweeps, ``u x v`` and the rotated vector ``v'``.
    """
    u = np.asarray(axis, float)
    u = u / np.linalg.norm(u)
    vv = np.asarray(v, float)
    par = u * (u @ vv)
    perp = vv - par
    cross = np.cross(u, vv)
    rotated = rotate_vectors(quaternion_from_axis_angle(u, theta), vv)
    fig = new_figure(5.0, 4.4)
    ax = fig.add_subplot(projection="3d")
    t = np.linspace(0, 2 * np.pi, 200)
    circle = par + np.outer(np.cos(t), perp) + np.outer(np.sin(t), cross)
    ax.plot(*circle.T, color="0.75", lw=1)
    arc_t = np.linspace(0, theta, 60)
    arc = par + 0.35 * (np.outer(np.cos(arc_t), perp) + np.outer(np.sin(arc_t), cross))
    ax.plot(*arc.T, color="k", lw=1)
    ax.text(*(par + 0.42 * (np.cos(theta / 2) * perp + np.sin(theta / 2) * cross)), r"$\theta$")
    _arrow(ax, (0, 0, 0), 1.25 * u * np.linalg.norm(vv), AXIS_COLOR, r"$\mathbf{u}$")
    _arrow(ax, (0, 0, 0), vv, FIRST_COLOR, r"$\mathbf{v}$")
    _arrow(ax, (0, 0, 0), par, "0.45", r"$\mathbf{v}_\parallel$", at=0.55)
    _arrow(ax, par, perp, "#2ca02c", r"$\mathbf{v}_\perp$", at=0.5)
    _arrow(ax, par, cross, "#9467bd", r"$\mathbf{u}\times\mathbf{v}$")
    _arrow(ax, (0, 0, 0), rotated, "#d62728", r"$\mathbf{v}'$")
    _arrow(ax, par, rotated - par, "#d62728", "", alpha=0.5)
    every = np.vstack([circle, [0, 0, 0], 1.3 * u * np.linalg.norm(vv)])
    lo, hi = every.min(axis=0), every.max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2
    style_axes_3d(ax, half, center=mid, ticklabels=False)
    ax.view_init(elev=20, azim=-140)
    return fig


# ---- scenes ----
def _axis_arrow(direction: ArrayLike, length: float, radius: float = 0.02) -> Any:
    """A pyvista arrow along the whole line through the origin, head at ``+length * u``."""
    import pyvista as pv

    u = np.asarray(direction, float)
    u = u / np.linalg.norm(u)
    return pv.Arrow(
        start=-length * u,
        direction=u,
        scale=2 * length,
        tip_length=0.08,
        tip_radius=2.5 * radius / (2 * length),
        shaft_radius=radius / (2 * length),
        shaft_resolution=16,
        tip_resolution=16,
    )


def _nose(length: float) -> NDArray[np.float64]:
    verts = aircraft(length).vertices
    return verts[np.argmax(verts[:, 0])]


def axis_scene(axis: ArrayLike, n_frames: int = 48, length: float = 1.6) -> Scene:
    """The aircraft turning a full turn about ``axis``, with the axis and the path of the nose.

    Frames are equally spaced angles ``2 pi k / n_frames``; the mesh is named ``"aircraft"``.
    """
    u = np.asarray(axis, float)
    u = u / np.linalg.norm(u)
    scene = Scene(
        alt="An aircraft turning about a tilted black axis through its centre; a grey circle "
        "marks the path its nose traces around the axis.",
        caption="A rotation is an axis and an angle. Press Play: the aircraft turns about the "
        "black axis (counter-clockwise seen from the arrow's tip) through a full turn, and its "
        "nose runs round the grey circle, which lies in a plane perpendicular to the axis. "
        "Drag to look along the axis.",
        height=400,
    )
    scene.add_mesh(to_pyvista(aircraft(length)), name="aircraft", color="#8fa8c8")
    scene.add_mesh(_axis_arrow(u, 1.15 * length / 2 + 0.4), name="axis", color=AXIS_COLOR)
    angles = 2 * np.pi * np.arange(n_frames) / n_frames
    path = rotate_vectors(
        quaternion_from_axis_angle(u, np.linspace(0, 2 * np.pi, 121)), _nose(length)
    )
    segments = np.c_[np.arange(120), np.arange(1, 121)]
    scene.add_lines(path, segments, name="nose path", color="#8c8c8c")
    scene.animate(
        {"aircraft": quaternion_from_axis_angle(u, angles)},
        fps=16,
        labels=[f"θ = {np.degrees(a):.0f}°" for a in angles],
    )
    return scene


def composition_poses(
    r1: ArrayLike, r2: ArrayLike, n_frames: int = 60
) -> tuple[NDArray[np.float64], NDArray[np.float64], float, list[str]]:
    """Frames of "turn by r1, then by r2" followed by the single turn about the composed axis.

    Parameters
    ----------
    r1, r2 : array_like, shape (3,)
        Rotation vectors (axis times angle), ``r1`` applied first.
    n_frames : int
        Total frames; the first two thirds are the two steps, the last third the single turn.

    Returns
    -------
    poses : ndarray, shape (n_frames, 4)
        Quaternions of the aircraft.
    axis : ndarray, shape (3,)
        Axis of the composition ``R(r2) R(r1)``.
    angle : float
        Its angle.
    labels : list of str
        One caption per frame.
    """
    a, b = np.asarray(r1, float), np.asarray(r2, float)
    ta, tb = np.linalg.norm(a), np.linalg.norm(b)
    R = matrix_from_axis_angle(b, tb) @ matrix_from_axis_angle(a, ta)
    axis, angle = axis_angle_from_matrix(R)
    third = n_frames // 3
    s = np.linspace(0, 1, third)
    q1 = quaternion_from_axis_angle(a, ta * s)
    q2 = quaternion_from_axis_angle(b, tb * s)
    first_done = quaternion_from_axis_angle(a, ta)
    step2 = quaternion_multiply(q2, first_done)
    rest = n_frames - 2 * third
    q3 = quaternion_from_axis_angle(axis, float(angle) * np.linspace(0, 1, rest))
    poses = np.concatenate([q1, step2, q3])
    labels = (
        [f"first turn {np.degrees(ta * x):.0f}°" for x in s]
        + [f"second turn {np.degrees(tb * x):.0f}°" for x in s]
        + [f"composed turn {np.degrees(angle * x):.0f}°" for x in np.linspace(0, 1, rest)]
    )
    return poses, axis, float(angle), labels


def composition_scene(
    r1: ArrayLike, r2: ArrayLike, n_frames: int = 60, length: float = 1.4
) -> Scene:
    """Axes of two rotations, of their composition and of the sum of their rotation vectors.

    The aircraft first turns about ``r1``, then about ``r2`` (both world axes), then starts
    again and makes the single turn about the composed axis, reaching the same orientation.
    """
    poses, axis, _, labels = composition_poses(r1, r2, n_frames)
    a, b = np.asarray(r1, float), np.asarray(r2, float)
    scene = Scene(
        alt="An aircraft with four arrows through its centre: blue and orange for two rotation "
        "axes, black for the axis of their composition, grey for the direction of the sum of "
        "the two rotation vectors; the black and grey arrows point in different directions.",
        caption="Composing two turns. Blue: the first axis; orange: the second; black: the "
        "axis of the composition; grey: the direction of the sum of the two rotation vectors, "
        "which is not the composed axis. Press Play: the aircraft makes the two turns one "
        "after the other, then starts again and reaches the same end by one turn about the "
        "black axis.",
        height=420,
        view_direction=(-1.0, -1.6, 0.6),
    )
    scene.add_mesh(to_pyvista(aircraft(length)), name="aircraft", color="#c9d3df")
    reach = 0.9 * length
    for name, vec, color in (
        ("first axis", a, FIRST_COLOR),
        ("second axis", b, SECOND_COLOR),
        ("composed axis", axis, AXIS_COLOR),
        ("sum direction", a + b, SUM_COLOR),
    ):
        scene.add_mesh(_axis_arrow(vec, reach), name=name, color=color)
    scene.animate({"aircraft": poses}, fps=14, labels=labels)
    return scene


def rodrigues_composition(
    r1: ArrayLike, r2: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rodrigues' composition rule for ``R(r2) R(r1)`` in half angles.

    Returns ``(cos(theta/2), sin(theta/2) u)`` of the composition, computed from
    ``c = c2 c1 - s2 s1 u2.u1`` and ``s u = s2 c1 u2 + c2 s1 u1 + s2 s1 u2 x u1``.

    Parameters
    ----------
    r1, r2 : array_like, shape (..., 3)
        Non-zero rotation vectors; ``r1`` acts first.

    Returns
    -------
    c : ndarray, shape (...)
    su : ndarray, shape (..., 3)
    """
    a, b = np.asarray(r1, float), np.asarray(r2, float)
    t1 = np.linalg.norm(a, axis=-1, keepdims=True)
    t2 = np.linalg.norm(b, axis=-1, keepdims=True)
    u1, u2 = a / t1, b / t2
    c1, s1, c2, s2 = np.cos(t1 / 2), np.sin(t1 / 2), np.cos(t2 / 2), np.sin(t2 / 2)
    c = (c2 * c1 - s2 * s1 * np.sum(u2 * u1, axis=-1, keepdims=True))[..., 0]
    su = s2 * c1 * u2 + c2 * s1 * u1 + s2 * s1 * np.cross(u2, u1)
    return c, su
