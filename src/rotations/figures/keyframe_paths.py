"""Figures and scenes for the chapters on the interpolation problem and on slerp.

Conventions: intrinsic ``"ZYX"`` Euler angles ``(yaw, pitch, roll)``, radians; matrices act on
column vectors; quaternions scalar-first ``(w, x, y, z)``. The aircraft's nose is body +x.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    elementary_matrix,
    euler_from_matrix,
    euler_lerp,
    matrix_from_euler,
    matrix_from_quaternion,
    matrix_lerp,
    nearest_rotation_matrix,
    nlerp,
    quaternion_angle_distance,
    quaternion_exp,
    quaternion_from_axis_angle,
    quaternion_from_euler,
    quaternion_from_matrix,
    quaternion_multiply,
    slerp,
)
from .. import splines as spl
from ..models import aircraft, icosphere, to_pyvista
from ..scenes import Scene
from ._side_by_side import side_by_side_scene
from ._style import new_figure

F64 = NDArray[np.float64]

#: The two keyframes of the interpolation chapter, intrinsic ZYX (yaw, pitch, roll), radians.
START_ZYX = np.radians([150.0, 10.0, -20.0])
END_ZYX = np.radians([-130.0, -35.0, 60.0])
#: The keyframes of the long-way-round demonstration (intrinsic ZYX, radians).
LONG_WAY_ZYX = (np.radians([160.0, 10.0, 0.0]), np.radians([-160.0, -10.0, 20.0]))

COLORS = {
    "slerp": "#222222",
    "matrix lerp": "#d62728",
    "Euler ZYX": "#1f77b4",
    "Euler ZYX, unwrapped": "#17becf",
    "Euler XYZ": "#2ca02c",
    "nlerp": "#9467bd",
}
_START_COLOR, _END_COLOR = "#8da0cb", "#fc8d62"


# ---------------------------------------------------------------- the interpolation problem
def keyframe_matrices() -> tuple[F64, F64]:
    """Rotation matrices of the chapter's two keyframes, ``(R0, R1)``."""
    return matrix_from_euler(START_ZYX, "ZYX"), matrix_from_euler(END_ZYX, "ZYX")


def nose_tip(length: float = 2.0) -> F64:
    """Body coordinates of the aircraft's nose tip (its vertex furthest along +x), shape (3,)."""
    vertices = aircraft(length).vertices
    return vertices[np.argmax(vertices[:, 0])]


def unwrap_angles(a0: ArrayLike, a1: ArrayLike) -> F64:
    """``a1`` shifted by multiples of 2π, angle by angle, to lie within π of ``a0``."""
    a0 = np.asarray(a0, dtype=float)
    a1 = np.asarray(a1, dtype=float)
    return a0 + np.mod(a1 - a0 + np.pi, 2 * np.pi) - np.pi


def interpolation_paths(n: int = 121) -> tuple[F64, dict[str, F64]]:
    """Parameters ``t`` (n,) and the matrices (n, 3, 3) of each scheme between the keyframes.

    Schemes: slerp, element-wise matrix lerp, Euler lerp of the intrinsic ZYX angles as given
    (the yaw crosses ±180°, so its lerp turns the long way), the same with the end yaw unwrapped
    by 2π, and Euler lerp of the intrinsic XYZ angles of the same two orientations.
    """
    t = np.linspace(0.0, 1.0, n)
    R0, R1 = keyframe_matrices()
    q0, q1 = quaternion_from_matrix(R0), quaternion_from_matrix(R1)
    xyz0, xyz1 = euler_from_matrix(R0, "XYZ"), euler_from_matrix(R1, "XYZ")
    paths = {
        "slerp": matrix_from_quaternion(slerp(q0, q1, t)),
        "matrix lerp": matrix_lerp(R0, R1, t),
        "Euler ZYX": euler_lerp(START_ZYX, END_ZYX, t, "ZYX"),
        "Euler ZYX, unwrapped": euler_lerp(START_ZYX, unwrap_angles(START_ZYX, END_ZYX), t, "ZYX"),
        "Euler XYZ": euler_lerp(xyz0, unwrap_angles(xyz0, xyz1), t, "XYZ"),
    }
    return t, paths


def angular_speed(R: ArrayLike, t: ArrayLike) -> tuple[F64, F64]:
    """Angular speed along sampled matrices, by finite differences of the geodesic distance.

    Matrices that are not rotations (matrix lerp) are first replaced by their nearest rotation.
    Returns the midpoints of the parameter steps (n-1,) and the speeds (n-1,), rad per unit t.
    """
    t = np.asarray(t, dtype=float)
    q = quaternion_from_matrix(nearest_rotation_matrix(R))
    speed = quaternion_angle_distance(q[1:], q[:-1]) / np.diff(t)
    return 0.5 * (t[1:] + t[:-1]), speed


def path_length(R: ArrayLike) -> float:
    """Total rotation angle travelled along sampled matrices (sum of geodesic steps), radians."""
    q = quaternion_from_matrix(nearest_rotation_matrix(R))
    return float(quaternion_angle_distance(q[1:], q[:-1]).sum())


def lerp_defects(theta: ArrayLike, t: ArrayLike) -> tuple[F64, F64]:
    """``det`` and ``‖MᵀM − I‖_F`` of ``M = (1 − t) I + t R_z(θ)``, computed numerically."""
    M = matrix_lerp(np.eye(3), elementary_matrix("z", theta), t)
    defect = np.swapaxes(M, -1, -2) @ M - np.eye(3)
    return np.linalg.det(M), np.linalg.norm(defect, axis=(-2, -1))


def lerp_defect_figure(angles_deg: tuple[float, ...] = (30.0, 90.0, 150.0, 180.0)):
    """Determinant and orthogonality error along matrix lerp, for several angles between ends."""
    fig = new_figure(7.0, 3.0)
    ax_det, ax_orth = fig.subplots(1, 2, sharex=True)
    t = np.linspace(0.0, 1.0, 201)
    for deg in angles_deg:
        det, orth = lerp_defects(np.radians(deg), t)
        ax_det.plot(t, det, label=f"{deg:.0f}°")
        ax_orth.plot(t, orth, label=f"{deg:.0f}°")
    ax_det.set_ylabel(r"$\det M(t)$")
    ax_orth.set_ylabel(r"$\Vert M^{T}M - I\Vert_F$")
    for ax in (ax_det, ax_orth):
        ax.set_xlabel("$t$")
        ax.grid(alpha=0.3)
    ax_det.axhline(1.0, color="0.5", lw=0.8, ls=":")
    ax_det.legend(title="angle between ends", fontsize=8, title_fontsize=8)
    return fig


def _draw_mesh(ax, points: F64, faces: NDArray[np.int64], color: str) -> None:
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax.add_collection3d(
        Poly3DCollection(points[faces], facecolor=color, edgecolor=color, linewidth=0.2, alpha=0.9)
    )


def squash_figure(ts: tuple[float, ...] = (0.0, 0.25, 0.5, 0.75, 1.0)):
    """The aircraft under raw matrix lerp between a pose and the same pose yawed by 180°."""
    mesh = aircraft(2.0)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    R0 = keyframe_matrices()[0]
    R1 = R0 @ elementary_matrix("z", np.pi)
    fig = new_figure(8.0, 2.1)
    for k, t in enumerate(ts):
        ax = fig.add_subplot(1, len(ts), k + 1, projection="3d")
        M = matrix_lerp(R0, R1, t)
        _draw_mesh(ax, mesh.vertices @ M.T, faces, "#4c72b0")
        ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=20, azim=-60)
        ax.set_axis_off()
        ax.set_title(f"$t$ = {t:g}, det = {np.linalg.det(M):.2f}", fontsize=9)
    return fig


def _nose_curves(n: int = 121) -> tuple[F64, dict[str, F64]]:
    t, paths = interpolation_paths(n)
    tip = nose_tip()
    return t, {name: R @ tip for name, R in paths.items()}


def nose_path_scene(n: int = 97) -> Scene:
    """The nose tip's path on its sphere under each scheme, with the aircraft's two end poses."""
    _, curves = _nose_curves(n)
    radius = float(np.linalg.norm(nose_tip()))
    toward = curves["slerp"].mean(axis=0)
    scene = Scene(
        alt="A translucent sphere around two overlapping aircraft, the start and end poses, whose "
        "nose tips touch the sphere. Five curves join the two nose tips: a black circular arc "
        "(slerp), a red straight chord through the inside of the sphere (matrix lerp), a long "
        "blue loop (Euler ZYX lerp of the angles as given), and cyan and green curves close to "
        "the arc (unwrapped ZYX and XYZ angles).",
        caption="Where the nose goes. Black: slerp; red: matrix lerp (a chord, inside the "
        "sphere); blue: lerp of the ZYX angles as given; cyan: the same with the end yaw "
        "unwrapped by 2π; green: lerp of the XYZ angles. Pale blue aircraft: start; orange: "
        "end. Drag to turn.",
        height=440,
        view_direction=tuple(toward / np.linalg.norm(toward) + np.array([0.0, 0.0, 0.6])),
    )
    plane = to_pyvista(aircraft(2.0)).decimate(0.5)
    R0, R1 = keyframe_matrices()
    for name, R, color in (("start", R0, _START_COLOR), ("end", R1, _END_COLOR)):
        scene.add_mesh(plane.transform(_homogeneous(R), inplace=False), name=name, color=color)
    for name, curve in curves.items():
        scene.add_mesh(tube(curve, 0.014), name=f"path: {name}", color=COLORS[name])
    sphere = to_pyvista(icosphere(3)).scale(radius, inplace=False)
    scene.add_mesh(sphere, name="sphere", color="#9db4d0", opacity=0.15)
    return scene


def tube(curve: ArrayLike, radius: float, sides: int = 5):
    """A thin tube (pyvista.PolyData) around a polyline (n, 3) that stays off the origin.

    Each ring lies in the plane normal to the curve, oriented by the direction from the
    origin; lighter than ``pyvista``'s own tube filter (no duplicated points, no caps).
    """
    import pyvista as pv

    pts = np.asarray(curve, dtype=float)
    tangent = np.gradient(pts, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = pts - np.sum(pts * tangent, axis=1, keepdims=True) * tangent
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    binormal = np.cross(tangent, normal)
    angles = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    ring = (
        np.cos(angles)[None, :, None] * normal[:, None]
        + np.sin(angles)[None, :, None] * binormal[:, None]
    )
    vertices = (pts[:, None] + radius * ring).reshape(-1, 3)
    i = np.arange(len(pts) - 1)[:, None] * sides
    j = np.arange(sides)[None, :]
    a, b = i + j, i + (j + 1) % sides
    quads = np.stack([a, b, b + sides, a + sides], axis=-1).reshape(-1, 4)
    cells = np.hstack([np.full((len(quads), 1), 4), quads]).ravel()
    return pv.PolyData(vertices, faces=cells)


def _homogeneous(R: F64) -> F64:
    T = np.eye(4)
    T[:3, :3] = R
    return T


def nose_path_figure(n: int = 121):
    """The nose paths in 3D (left) and the nose's distance from the centre along t (right)."""
    t, curves = _nose_curves(n)
    radius = float(np.linalg.norm(nose_tip()))
    fig = new_figure(7.6, 3.8)
    grid = fig.add_gridspec(1, 2, width_ratios=(1.25, 1))
    ax3 = fig.add_subplot(grid[0], projection="3d")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax3.plot_wireframe(
        radius * np.cos(u) * np.sin(v),
        radius * np.sin(u) * np.sin(v),
        radius * np.cos(v),
        color="0.85",
        linewidth=0.5,
    )
    for name, curve in curves.items():
        ax3.plot(*curve.T, color=COLORS[name], lw=2 if name == "slerp" else 1.5, label=name)
    ax3.scatter(*curves["slerp"][[0, -1]].T, color="k", s=12)
    ax3.set_box_aspect((1, 1, 1), zoom=1.35)
    toward = curves["slerp"].mean(axis=0)
    ax3.view_init(
        elev=float(np.degrees(np.arcsin(toward[2] / np.linalg.norm(toward)))) + 25,
        azim=float(np.degrees(np.arctan2(toward[1], toward[0]))),
    )
    ax3.set_axis_off()
    ax2 = fig.add_subplot(grid[1])
    for name, curve in curves.items():
        ax2.plot(t, np.linalg.norm(curve, axis=1) / radius, color=COLORS[name], label=name)
    ax2.set_xlabel("$t$")
    ax2.set_ylabel("distance of the nose from the centre / radius")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8, loc="center")
    return fig


def speed_figure(n: int = 241):
    """Angular speed along each scheme, in units of the angle between the keyframes."""
    t, paths = interpolation_paths(n)
    total = quaternion_angle_distance(*(quaternion_from_matrix(R) for R in keyframe_matrices()))
    fig = new_figure(6.4, 3.4)
    ax = fig.add_subplot()
    for name, R in paths.items():
        mid, speed = angular_speed(R, t)
        ax.plot(
            mid, speed / total, color=COLORS[name], label=name, lw=2 if name == "slerp" else 1.5
        )
    ax.set_xlabel("$t$")
    ax.set_ylabel(r"angular speed / $\theta_{01}$")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    return fig


INTRINSIC_SEQUENCES = (
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
)  # fmt: skip


def sequence_lengths(n: int = 241) -> dict[str, tuple[float, float]]:
    """Per intrinsic sequence: path length / geodesic angle for Euler lerp of the angles as
    :func:`rotations.euler_from_matrix` reports them, and with the end angles unwrapped."""
    R0, R1 = keyframe_matrices()
    total = float(quaternion_angle_distance(quaternion_from_matrix(R0), quaternion_from_matrix(R1)))
    t = np.linspace(0.0, 1.0, n)
    out = {}
    for seq in INTRINSIC_SEQUENCES:
        a0, a1 = euler_from_matrix(R0, seq), euler_from_matrix(R1, seq)
        given = path_length(euler_lerp(a0, a1, t, seq)) / total
        unwrapped = path_length(euler_lerp(a0, unwrap_angles(a0, a1), t, seq)) / total
        out[seq] = (given, unwrapped)
    return out


def sequence_length_figure(lengths: dict[str, tuple[float, float]]):
    """Bar chart of :func:`sequence_lengths`."""
    fig = new_figure(7.0, 3.0)
    ax = fig.add_subplot()
    x = np.arange(len(lengths))
    given = [v[0] for v in lengths.values()]
    unwrapped = [v[1] for v in lengths.values()]
    ax.bar(x - 0.2, given, 0.4, label="angles as reported", color="#1f77b4")
    ax.bar(x + 0.2, unwrapped, 0.4, label="end angles unwrapped", color="#17becf")
    ax.axhline(1.0, color="k", lw=1, label="slerp (shortest)")
    ax.set_xticks(x, list(lengths))
    ax.set_ylabel("path length / angle between ends")
    ax.legend(fontsize=8, ncol=3, loc="upper center")
    ax.set_ylim(0, 1.2 * max(given + unwrapped))
    return fig


# ---------------------------------------------------------------- slerp
def slerp_plane_figure(omega: float = 1.45, ts: tuple[float, ...] = (0.25, 0.5, 0.75)):
    """The plane of q0 and q1: slerp points on the arc, nlerp points projected from the chord."""
    fig = new_figure(4.4, 4.0)
    ax = fig.add_subplot()
    circle = np.linspace(0, 2 * np.pi, 300)
    ax.plot(np.cos(circle), np.sin(circle), color="0.85", lw=1)
    q0, q1 = np.array([1.0, 0.0]), np.array([np.cos(omega), np.sin(omega)])
    perp = np.array([0.0, 1.0])
    ax.plot(*np.column_stack([q0, q1]), color="0.6", lw=1, ls="--")
    arc = np.linspace(0, omega, 100)
    ax.plot(np.cos(arc), np.sin(arc), color=COLORS["slerp"], lw=2)
    for name, p, dx in (("$q_0$", q0, 0.08), ("$q_1$", q1, 0.08), (r"$q_\perp$", perp, 0.08)):
        ax.annotate("", xy=tuple(p), xytext=(0, 0), arrowprops={"arrowstyle": "->", "lw": 1.3})
        ax.text(*(p * (1 + dx) + [0.02, 0.02]), name)
    for t in ts:
        s = np.array([np.cos(t * omega), np.sin(t * omega)])
        chord = (1 - t) * q0 + t * q1
        n = chord / np.linalg.norm(chord)
        ax.plot(*s, "o", color=COLORS["slerp"], ms=5)
        ax.plot(*chord, ".", color=COLORS["nlerp"], ms=5)
        ax.plot([0, n[0]], [0, n[1]], color=COLORS["nlerp"], lw=0.6, ls=":")
        ax.plot(*n, "s", color=COLORS["nlerp"], ms=4, mfc="none")
    small = np.linspace(0, omega, 30)
    ax.plot(0.25 * np.cos(small), 0.25 * np.sin(small), color="k", lw=0.8)
    ax.text(0.3 * np.cos(omega / 2), 0.3 * np.sin(omega / 2), r"$\Omega$")
    ax.plot([], [], "o", color=COLORS["slerp"], ms=5, label="slerp, $t$ = 1/4, 1/2, 3/4")
    ax.plot([], [], "s", color=COLORS["nlerp"], ms=4, mfc="none", label="nlerp, same $t$")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_aspect("equal")
    ax.set_xlim(-0.25, 1.3)
    ax.set_ylim(-0.2, 1.25)
    ax.set_axis_off()
    return fig


def speed_comparison_figure(theta: float):
    """Angular speed along slerp, nlerp and projected matrix lerp for keyframes ``theta`` apart."""
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    q1 = quaternion_from_euler([theta, 0.0, 0.0], "ZYX")
    t = np.linspace(0.0, 1.0, 201)
    schemes = {
        "slerp": matrix_from_quaternion(slerp(q0, q1, t)),
        "nlerp": matrix_from_quaternion(nlerp(q0, q1, t)),
        "matrix lerp": matrix_lerp(matrix_from_quaternion(q0), matrix_from_quaternion(q1), t),
    }
    fig = new_figure(6.0, 3.2)
    ax = fig.add_subplot()
    for name, R in schemes.items():
        mid, speed = angular_speed(R, t)
        label = name + (" (nearest rotation)" if name == "matrix lerp" else "")
        ax.plot(mid, speed / theta, color=COLORS[name], label=label)
    ax.set_xlabel("$t$")
    ax.set_ylabel(r"angular speed / $\theta$")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def nlerp_speed_ratio(theta: ArrayLike, t: ArrayLike) -> F64:
    """Closed-form angular speed of nlerp over that of slerp, keyframes ``theta`` apart."""
    half = np.asarray(theta, dtype=float) / 2
    t = np.asarray(t, dtype=float)
    return np.sin(half) / (half * (1 - 2 * t * (1 - t) * (1 - np.cos(half))))


def nlerp_deviation(theta: ArrayLike, n: int = 401) -> F64:
    """Largest relative deviation of nlerp's angular speed from slerp's, by finite differences."""
    thetas = np.atleast_1d(np.asarray(theta, dtype=float))
    t = np.linspace(0.0, 1.0, n)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    out = np.empty(len(thetas))
    for k, th in enumerate(thetas):
        q = nlerp(q0, quaternion_from_axis_angle([1.0, 2.0, -0.5], th), t)
        speed = quaternion_angle_distance(q[1:], q[:-1]) / np.diff(t)
        out[k] = np.abs(speed / th - 1).max()
    return out


def nlerp_threshold(tol: float = 0.01) -> float:
    """Angle between keyframes (radians) at which nlerp's speed deviation reaches ``tol``.

    The deviation is largest at the ends, ``1 − sin(θ/2)/(θ/2)``; bisection on that.
    """
    lo, hi = 1e-6, np.pi
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if 1 - nlerp_speed_ratio(mid, 0.0) < tol:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def nlerp_deviation_figure(tol: float = 0.01):
    """Max deviation of nlerp's angular speed against the angle between keyframes."""
    thetas = np.radians(np.linspace(2, 180, 60))
    numeric = nlerp_deviation(thetas)
    ends = 1 - nlerp_speed_ratio(thetas, 0.0)
    middle = nlerp_speed_ratio(thetas, 0.5) - 1
    star = nlerp_threshold(tol)
    fig = new_figure(6.0, 3.4)
    ax = fig.add_subplot()
    ax.plot(np.degrees(thetas), 100 * numeric, "o", ms=3, color=COLORS["nlerp"],
            label="measured (finite differences)")  # fmt: skip
    ax.plot(np.degrees(thetas), 100 * ends, color="k", lw=1, label="closed form, ends (slow)")
    ax.plot(np.degrees(thetas), 100 * middle, color="0.5", lw=1, ls="--",
            label="closed form, middle (fast)")  # fmt: skip
    ax.axhline(100 * tol, color="#d62728", lw=0.8, ls=":")
    ax.axvline(np.degrees(star), color="#d62728", lw=0.8, ls=":")
    ax.text(np.degrees(star) + 4, 100 * tol * 0.6, f"{100 * tol:g}% at {np.degrees(star):.1f}°",
            color="#d62728", fontsize=8)  # fmt: skip
    ax.set_yscale("log")
    ax.set_xlabel("angle between keyframes (degrees)")
    ax.set_ylabel("max speed deviation (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig


def small_angle_errors(
    formula: Callable[[F64, F64, F64], F64], omegas: ArrayLike, seed: int = 10
) -> F64:
    """Max error of ``formula(q0, q1, t)`` against :func:`rotations.slerp` for pairs Ω apart.

    NaN marks a formula that returned NaN (0/0). Floating-point warnings are silenced.
    """
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 1.0, 11)
    errors = []
    for omega in np.asarray(omegas, dtype=float):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        q0 = quaternion_exp(rng.normal(size=3))
        q1 = quaternion_multiply(q0, quaternion_exp(omega * axis))
        with np.errstate(all="ignore"):
            got = formula(q0, q1, t)
        ref = slerp(q0, q1, t)
        errors.append(np.abs(got - ref).max() if np.all(np.isfinite(got)) else np.nan)
    return np.asarray(errors)


def small_angle_figure(formula: Callable[[F64, F64, F64], F64]):
    """Error of the textbook formula against the guarded slerp as the angle Ω shrinks."""
    omegas = np.logspace(-12, 0, 49)
    err = small_angle_errors(formula, omegas)
    fig = new_figure(6.0, 3.2)
    ax = fig.add_subplot()
    ok = np.isfinite(err)
    ax.loglog(omegas[ok], np.maximum(err[ok], 1e-17), "o-", ms=3, color="#4c72b0",
              label="textbook formula, error")  # fmt: skip
    if (~ok).any():
        ax.plot(omegas[~ok], np.full((~ok).sum(), 1e-16), "x", color="#d62728",
                label="0/0: NaN")  # fmt: skip
    ax.set_xlabel(r"half-angle $\Omega$ between $q_0$ and $q_1$ (rad)")
    ax.set_ylabel("max |error| against rt.slerp")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig


def long_way_scene(n_frames: int = 48) -> Scene:
    """Two aircraft between the same keyframes: slerp with the sign flip, and without it."""
    q0, q1 = (quaternion_from_euler(a, "ZYX") for a in LONG_WAY_ZYX)
    t = np.linspace(0.0, 1.0, n_frames)
    return side_by_side_scene(
        {"short": slerp(q0, q1, t), "long": spl.slerp_no_flip(q0, q1, t)},
        {"short": "#4c72b0", "long": "#d62728"},
        (0.0, -2.3, 0.0),
        alt="Two aircraft turning from the same start pose to the same end pose. The blue one "
        "turns a little, across the short arc; the red one spins almost a full turn the other "
        "way round. Their nose tips leave trails of matching colours.",
        caption="The forgotten sign flip. Blue: slerp with the shorter-arc rule; red: the same "
        "formula without it. Both start and end in the same poses. Press Play; drag to turn.",
        view_direction=(1.5, 0.5, 1.5),
        labels=[f"t = {v:.2f}" for v in t],
        trail=nose_tip(2.0),
    )


def comparison_runs(n_frames: int = 48) -> dict[str, F64]:
    """Quaternions per frame of slerp, Euler ZYX lerp and matrix lerp (as nearest rotation)."""
    _, paths = interpolation_paths(n_frames)
    return {
        name: quaternion_from_matrix(nearest_rotation_matrix(paths[name]))
        for name in ("slerp", "Euler ZYX", "matrix lerp")
    }


def comparison_scene(n_frames: int = 48) -> Scene:
    """Three aircraft between the same two keyframes: slerp, Euler lerp and matrix lerp."""
    t = np.linspace(0.0, 1.0, n_frames)
    return side_by_side_scene(
        comparison_runs(n_frames),
        {"slerp": "#4c72b0", "Euler ZYX": "#55a868", "matrix lerp": "#dd8452"},
        (0.0, -2.1, 0.0),
        alt="Three aircraft in a row turning between the same start and end poses. The blue "
        "one (slerp) turns steadily; the green one (Euler lerp) swings round the long way in "
        "yaw; the orange one (matrix lerp, re-orthonormalised) follows the blue one's path but "
        "lags and then rushes.",
        caption="Slerp (blue), Euler ZYX lerp (green) and matrix lerp made a rotation again by "
        "<code>nearest_rotation_matrix</code> (orange), between the keyframes of the chapter on "
        "the interpolation problem. Press Play; drag to turn.",
        height=400,
        view_direction=(1.5, 0.5, 1.5),
        labels=[f"t = {v:.2f}" for v in t],
    )


#: Keyframes of the spline example: intrinsic ZYX angles (degrees) at u = 0, 1, ..., 5.
SPLINE_KEYS_DEG = (
    (0, 0, 0), (60, 20, 10), (100, -10, 50), (150, 10, 0), (170, 40, -30), (230, 0, 0),
)  # fmt: skip


def spline_keys() -> F64:
    """Quaternions of :data:`SPLINE_KEYS_DEG`, shape (6, 4), signs made continuous."""
    return spl.make_continuous(quaternion_from_euler(np.radians(SPLINE_KEYS_DEG), "ZYX"))


def keyframe_velocity(samples_per_segment: int = 60) -> tuple[F64, dict[str, F64]]:
    """Curve parameters (midpoints) and world angular velocity of piecewise slerp and squad."""
    keys = spline_keys()
    n = len(keys)
    u = np.linspace(0.0, n - 1, (n - 1) * samples_per_segment + 1)
    mid = 0.5 * (u[1:] + u[:-1])
    omega = {
        "piecewise slerp": spl.angular_velocity(spl.piecewise_slerp(keys, u), np.diff(u)),
        "squad": spl.angular_velocity(spl.squad_spline(keys, u), np.diff(u)),
    }
    return mid, omega


def keyframe_jumps(eps: float = 1e-6) -> dict[str, F64]:
    """Size of the jump in angular velocity at each interior keyframe, one-sided differences."""
    keys = spline_keys()
    out = {}
    for name, curve in (("piecewise slerp", spl.piecewise_slerp), ("squad", spl.squad_spline)):
        jumps = []
        for i in range(1, len(keys) - 1):
            w = spl.angular_velocity(curve(keys, [i - eps, i, i + eps]), eps)
            jumps.append(np.linalg.norm(w[1] - w[0]))
        out[name] = np.asarray(jumps)
    return out


def keyframe_velocity_figure():
    """Angular velocity components across keyframes: piecewise slerp jumps, squad does not."""
    mid, omega = keyframe_velocity()
    fig = new_figure(7.0, 4.0)
    axes = fig.subplots(2, 1, sharex=True, sharey=True)
    n = len(SPLINE_KEYS_DEG)
    for ax, (name, w) in zip(axes, omega.items(), strict=True):
        for k, (axis, color) in enumerate(
            zip("xyz", ("#d62728", "#2ca02c", "#1f77b4"), strict=True)
        ):
            ax.plot(mid, w[:, k], color=color, label=rf"$\omega_{axis}$")
        ax.plot(mid, np.linalg.norm(w, axis=1), color="k", lw=1.5, label=r"$|\omega|$")
        for i in range(n):
            ax.axvline(i, color="0.7", lw=0.6, ls=":")
        ax.set_title(name, fontsize=10, loc="left")
        ax.set_ylabel("rad per unit $u$")
        ax.grid(alpha=0.2)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, ncol=4, loc="outside upper center")
    axes[-1].set_xlabel("curve parameter $u$ (keyframe $i$ at $u = i$)")
    return fig
