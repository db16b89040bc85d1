"""The interpolation explorer: two end orientations, four interpolations, live in the page.

The reader sets the start and end orientations with yaw, pitch and roll sliders (intrinsic
``"ZYX"``, ``R = Rz(yaw) Ry(pitch) Rx(roll)``, degrees on the sliders) and scrubs ``t``. The page
shows four aircraft at once, each inside a sphere on which its nose tip leaves a trace:

* slerp, ``rotations.slerp`` (the shorter arc, or with *long way round* the other arc,
  ``rotations.splines.slerp_no_flip(q0, -σ q1, t)``, ``σ`` the sign of ``q0·q1``);
* nlerp, ``rotations.nlerp`` (long way: ``normalize((1 - t) q0 - t σ q1)``);
* the ZYX Euler-angle lerp, ``quaternion_from_euler(euler_lerp(a0, a1, t), "ZYX")``;
* the matrix lerp made a rotation again as the chapter does it,
  ``nearest_rotation_matrix(matrix_lerp(R0, R1, t))`` (the page uses the closed form
  ``R0 · Rot(n, ψ)``, ``ψ = atan2(t sin θ, 1 - t + t cos θ)``, for the relative rotation by
  ``θ`` about ``n``: the polar factor of ``(1 - t) I + t R01``).

Beside them: the angle between the ends, ``q0·q1``, each method's angular speed at ``t`` and its
path length divided by the angle between the ends, and a plot of the four speeds along ``t``.

The numbers are computed in the page by ``rotations/_static/rotexplore_interp.js``; the page also
carries, as test cases, the same numbers computed here by ``rotations`` at the settings of
:data:`TEST_SETTINGS`, which the browser test feeds to the controls and compares.
"""

from __future__ import annotations

import html
import json
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import (
    angular_velocity_from_euler_rates,
    angular_velocity_from_quaternion_rate,
    euler_lerp,
    matrix_from_quaternion,
    matrix_lerp,
    nearest_rotation_matrix,
    nlerp,
    quaternion_angle_distance,
    quaternion_conjugate,
    quaternion_from_euler,
    quaternion_from_matrix,
    quaternion_log,
    quaternion_multiply,
    quaternion_normalize,
    rotate_vectors,
    slerp,
)
from .._web import inline_by_default, inline_html
from ..scenes import Scene
from ..splines import slerp_no_flip

F64 = NDArray[np.float64]

METHODS = ("slerp", "nlerp", "euler", "matrix")
LABELS = {
    "slerp": "slerp",
    "nlerp": "nlerp",
    "euler": "Euler ZYX lerp",
    "matrix": "matrix lerp, projected",
}
COLORS = {"slerp": "#4c72b0", "nlerp": "#8172b3", "euler": "#55a868", "matrix": "#dd8452"}
DASHES = {"slerp": "", "nlerp": "6 3", "euler": "2 3", "matrix": "8 3 2 3"}
#: Where each method's aircraft and sphere sit (world coordinates): a 2 x 2 grid seen from +x.
OFFSETS = {
    "slerp": (0.0, -1.25, 1.25),
    "nlerp": (0.0, 1.25, 1.25),
    "euler": (0.0, -1.25, -1.25),
    "matrix": (0.0, 1.25, -1.25),
}
PLACES = {"slerp": "top left", "nlerp": "top right", "euler": "bottom left",
          "matrix": "bottom right"}  # fmt: skip
#: Samples along t: the nose traces, the speed plot, and the path lengths (as the chapter's
#: ``path_length``: the sum of the geodesic steps between consecutive samples).
N_TRACE = 64
N_PLOT = 80
N_PATH = 200
SPHERE_RADIUS = 1.0
AIRCRAFT_LENGTH = 1.6
#: How closely the page's numbers must agree with these (the browser test's tolerance).
BROWSER_TOL = 1e-9
#: The page opens at this setting: start and end (yaw, pitch, roll) in degrees, t, long way.
DEFAULT = ((-20.0, 15.0, 0.0), (110.0, -30.0, 70.0), 0.35, False)

#: One setting: start and end (yaw, pitch, roll) in degrees, t, and the long way round.
Setting = tuple[tuple[float, float, float], tuple[float, float, float], float, bool]
#: Settings at which the browser test checks the page.
TEST_SETTINGS: tuple[Setting, ...] = (
    DEFAULT,
    ((0, 0, 0), (90, 0, 0), 0.5, False),
    ((0, 0, 0), (90, 0, 0), 0.0, False),
    ((0, 0, 0), (90, 0, 0), 1.0, False),
    ((0, 0, 0), (150, 0, 0), 0.25, False),
    ((0, 0, 0), (150, 0, 0), 0.25, True),
    ((160, 10, 0), (-160, -10, 20), 0.4, False),  # q0·q1 < 0 (the chapter's long-way pair)
    ((160, 10, 0), (-160, -10, 20), 0.4, True),
    ((160, 10, 0), (-160, -10, 20), 0.0, True),
    ((160, 10, 0), (-160, -10, 20), 1.0, False),
    ((170, 0, 0), (-170, 0, 0), 0.8, False),  # q0·q1 < 0, 20° apart, Euler goes 340°
    ((30, 20, 10), (30, 20, 10), 0.5, False),  # identical ends
    ((30, 20, 10), (30, 20, 10), 0.0, False),
    ((30, 20, 10), (30, 20, 10), 0.3, True),  # identical ends, long way: a full turn
    ((-180, 0, 0), (180, 0, 0), 0.5, False),  # the same orientation, Euler lerp turns 360°
    ((10, 89, -40), (-70, -89, 120), 0.6, False),  # near gimbal lock at both ends
    ((0, 90, 0), (45, 90, 30), 0.5, False),  # at gimbal lock
    ((-135, 45, 170), (17, -63, 101), 0.73, False),
    ((-135, 45, 170), (17, -63, 101), 0.73, True),
    ((5, -5, 3), (6, -4, 2), 0.1, False),  # ends close together
    ((0, 0, 0), (179, 0, 0), 0.5, False),  # nearly half a turn
    ((40, -20, 60), (-100, 70, -150), 0.9, True),
    ((120, 60, -90), (-60, -50, 90), 0.15, False),
)


def _radians(angles_deg: Any) -> F64:
    return np.radians(np.asarray(angles_deg, dtype=float))


def ends(start_deg: Any, end_deg: Any) -> tuple[F64, F64]:
    """The end quaternions of ZYX (yaw, pitch, roll) angles in degrees, canonical sign."""
    return (
        quaternion_from_euler(_radians(start_deg), "ZYX"),
        quaternion_from_euler(_radians(end_deg), "ZYX"),
    )


def _target(q0: F64, q1: F64, long_way: bool) -> F64:
    """The representative of the end that the quaternion methods move to: ``±σ q1``."""
    sigma = -1.0 if float(q0 @ q1) < 0 else 1.0
    return (-sigma if long_way else sigma) * q1


def method_quaternions(
    start_deg: Any, end_deg: Any, t: Any, long_way: bool = False
) -> dict[str, F64 | None]:
    """Each method's quaternion at ``t`` (scalar or 1-D), by ``rotations``; None where undefined.

    The long way round changes slerp and nlerp only: Euler and matrix lerp do not see the sign
    of a quaternion. Matrix lerp is undefined where ``(1 - t) R0 + t R1`` has rank 1 (ends half a
    turn apart, ``t = 1/2``); nlerp the long way where the blend is zero.
    """
    q0, q1 = ends(start_deg, end_deg)
    tt = np.asarray(t, dtype=float)
    out: dict[str, F64 | None] = {}
    if long_way:
        q1l = _target(q0, q1, True)
        out["slerp"] = slerp_no_flip(q0, q1l, tt)
        blend = (1 - tt)[..., None] * q0 + tt[..., None] * q1l
        out["nlerp"] = (
            None if np.any(np.linalg.norm(blend, axis=-1) < 1e-12) else quaternion_normalize(blend)
        )
    else:
        out["slerp"] = slerp(q0, q1, tt)
        out["nlerp"] = nlerp(q0, q1, tt)
    out["euler"] = quaternion_from_euler(euler_lerp(_radians(start_deg), _radians(end_deg), tt),
                                         "ZYX")  # fmt: skip
    try:
        M = matrix_lerp(matrix_from_quaternion(q0), matrix_from_quaternion(q1), tt)
        out["matrix"] = quaternion_from_matrix(nearest_rotation_matrix(M))
    except ValueError:  # rank below 2: no unique nearest rotation
        out["matrix"] = None
    return out


def method_speeds(
    start_deg: Any, end_deg: Any, t: Any, long_way: bool = False
) -> dict[str, F64 | None]:
    """Each method's angular speed ``|ω|`` at ``t``, radians per unit of t; None where undefined.

    Slerp and nlerp: ``|ω|`` from ``rotations.angular_velocity_from_quaternion_rate`` with the
    analytic ``q̇`` (``q ⊗ log(q0* q1')`` and ``(v' - q (q·v')) / |v|``); Euler lerp:
    ``rotations.angular_velocity_from_euler_rates`` at the rates ``a1 - a0``; matrix lerp
    projected: ``dψ/dt = sin θ / ((1 - t + t cos θ)² + (t sin θ)²)``.
    """
    q0, q1 = ends(start_deg, end_deg)
    tt = np.asarray(t, dtype=float)
    qs = method_quaternions(start_deg, end_deg, tt, long_way)
    q1s = _target(q0, q1, long_way)
    out: dict[str, F64 | None] = {}
    log_rel = quaternion_log(quaternion_multiply(quaternion_conjugate(q0), q1s))
    q = qs["slerp"]
    assert q is not None
    pure = np.concatenate([np.zeros(1), log_rel])
    qdot = quaternion_multiply(q, np.broadcast_to(pure, q.shape))
    out["slerp"] = np.linalg.norm(angular_velocity_from_quaternion_rate(q, qdot), axis=-1)
    qn = qs["nlerp"]
    if qn is None:
        out["nlerp"] = None
    else:
        v = (1 - tt)[..., None] * q0 + tt[..., None] * q1s
        dv = q1s - q0
        nv = np.linalg.norm(v, axis=-1, keepdims=True)
        qdot_n = (dv - qn * np.sum(qn * dv, axis=-1, keepdims=True)) / nv
        out["nlerp"] = np.linalg.norm(angular_velocity_from_quaternion_rate(qn, qdot_n), axis=-1)
    a0, a1 = _radians(start_deg), _radians(end_deg)
    angles = euler_lerp(a0, a1, tt)
    w_e = angular_velocity_from_euler_rates(angles, np.broadcast_to(a1 - a0, angles.shape), "ZYX")
    out["euler"] = np.linalg.norm(w_e, axis=-1)
    theta = float(quaternion_angle_distance(q0, q1))
    denom = (1 - tt + tt * np.cos(theta)) ** 2 + (tt * np.sin(theta)) ** 2
    out["matrix"] = None if np.any(denom < 1e-12) else np.sin(theta) / denom
    return out


def matrix_lerp_closed_form(q0: Any, q1: Any, t: Any) -> F64:
    """The page's closed form of ``nearest_rotation_matrix(matrix_lerp(R0, R1, t))``.

    With ``q0* σ q1 = (cos θ/2, n sin θ/2)`` the blend ``(1 - t) R0 + t R1 =
    R0 ((1 - t) I + t R01)`` keeps ``n`` and turns the plane across it by the argument of
    ``(1 - t) + t e^{iθ}``: its polar factor is ``R0 Rot(n, ψ)``, ``ψ = atan2(t sin θ,
    1 - t + t cos θ)``. Returns quaternions, shape ``(..., 4)``.
    """
    a = quaternion_normalize(np.asarray(q0, dtype=float))
    b = quaternion_normalize(np.asarray(q1, dtype=float))
    sigma = np.where(np.sum(a * b, axis=-1) < 0, -1.0, 1.0)[..., None]
    rel = quaternion_multiply(quaternion_conjugate(a), sigma * b)
    theta = quaternion_angle_distance(a, b)
    tt = np.asarray(t, dtype=float)
    psi = np.arctan2(tt * np.sin(theta), 1 - tt + tt * np.cos(theta))
    sv = np.linalg.norm(rel[..., 1:], axis=-1, keepdims=True)
    k = np.divide(np.sin(psi / 2)[..., None], sv, out=np.zeros_like(sv), where=sv > 0)
    half = np.concatenate([np.cos(psi / 2)[..., None] * np.ones_like(sv), rel[..., 1:] * k], -1)
    return quaternion_multiply(a, half)


def path_lengths(start_deg: Any, end_deg: Any, long_way: bool = False) -> dict[str, float | None]:
    """Angle travelled by each method from t = 0 to 1: sum of geodesic steps of N_PATH steps."""
    t = np.linspace(0.0, 1.0, N_PATH + 1)
    out: dict[str, float | None] = {}
    for name, q in method_quaternions(start_deg, end_deg, t, long_way).items():
        out[name] = None if q is None else float(quaternion_angle_distance(q[1:], q[:-1]).sum())
    return out


def state(start_deg: Any, end_deg: Any, t: float, long_way: bool = False) -> dict[str, Any]:
    """Everything the page shows at one setting, computed by ``rotations`` (JSON-ready)."""
    q0, q1 = ends(start_deg, end_deg)
    theta = float(quaternion_angle_distance(q0, q1))
    qs = method_quaternions(start_deg, end_deg, float(t), long_way)
    speeds = method_speeds(start_deg, end_deg, float(t), long_way)
    lengths = path_lengths(start_deg, end_deg, long_way)
    ratio = {k: (None if v is None or theta < 1e-12 else v / theta) for k, v in lengths.items()}
    return {
        "start": [float(a) for a in start_deg],
        "end": [float(a) for a in end_deg],
        "t": float(t),
        "long": bool(long_way),
        "q0": q0.tolist(),
        "q1": q1.tolist(),
        "theta": theta,
        "dot": float(q0 @ q1),
        "q": {k: (None if v is None else v.tolist()) for k, v in qs.items()},
        "speed": {k: (None if v is None else float(v)) for k, v in speeds.items()},
        "length": lengths,
        "ratio": ratio,
    }


def nose_traces(start_deg: Any, end_deg: Any, long_way: bool = False) -> dict[str, F64]:
    """Nose direction (body x) on the unit sphere along each method, (N_TRACE + 1, 3) each."""
    t = np.linspace(0.0, 1.0, N_TRACE + 1)
    out = {}
    for name, q in method_quaternions(start_deg, end_deg, t, long_way).items():
        if q is None:  # undefined somewhere: the page draws nothing (all points at the centre)
            out[name] = np.zeros((N_TRACE + 1, 3))
        else:
            out[name] = rotate_vectors(q, np.array([1.0, 0.0, 0.0]))
    return out


# ---- the scene ---------------------------------------------------------------------------------


def _aircraft_mesh() -> Any:
    from ..models import aircraft, to_pyvista

    return to_pyvista(aircraft(AIRCRAFT_LENGTH)).triangulate().decimate(0.6)


def _sphere_lines(offset: F64, n: int = 36) -> tuple[F64, NDArray[np.int64]]:
    """Three latitude circles and four meridians of the sphere about ``offset``."""
    s = np.linspace(0, 2 * np.pi, n, endpoint=False)
    circles = []
    for z in (-0.5, 0.0, 0.5):
        r = np.sqrt(1 - z * z)
        circles.append(np.stack([r * np.cos(s), r * np.sin(s), np.full(n, z)], 1))
    for a in np.arange(4) * np.pi / 4:
        circles.append(np.stack([np.cos(a) * np.cos(s), np.sin(a) * np.cos(s), np.sin(s)], 1))
    pts = np.concatenate(circles) * SPHERE_RADIUS + offset
    seg = np.concatenate(
        [np.stack([k * n + np.arange(n), k * n + (np.arange(n) + 1) % n], 1) for k in range(7)]
    )
    return pts, seg


def _trace_lines(nose: F64, offset: F64) -> tuple[F64, NDArray[np.int64]]:
    pts = nose * SPHERE_RADIUS + offset
    seg = np.stack([np.arange(len(nose) - 1), np.arange(1, len(nose))], 1)
    return pts, seg


def _cross_lines(points: F64, size: float = 0.09) -> tuple[F64, NDArray[np.int64]]:
    """A small three-axis cross at each point (the ends of a trace)."""
    out = []
    for p in points:
        for axis in np.eye(3):
            out += [p - size * axis, p + size * axis]
    pts = np.array(out)
    return pts, np.arange(len(pts)).reshape(-1, 2)


def explorer_scene(
    start_deg: Any = DEFAULT[0],
    end_deg: Any = DEFAULT[1],
    t: float = DEFAULT[2],
    long_way: bool = DEFAULT[3],
    *,
    posed: bool = False,
) -> Scene:
    """The four aircraft in their spheres, with nose traces and end marks, at one setting.

    With ``posed`` the aircraft are drawn at their orientations at ``t`` (for the still picture);
    without it they are at rest, for the page's script to pose (mesh ``<method>``, translated to
    :data:`OFFSETS`). The traces (``<method>:trace``) and end marks (``<method>:ends``) are in
    world coordinates and the script rewrites their points.
    """
    scene = Scene(
        alt=_alt(start_deg, end_deg, t, long_way),
        height=400,
        view_direction=(1.0, -0.18, 0.22),
    )
    plane = _aircraft_mesh()
    traces = nose_traces(start_deg, end_deg, long_way)
    qs = method_quaternions(start_deg, end_deg, float(t), long_way)
    q0, q1 = ends(start_deg, end_deg)
    ex = np.array([1.0, 0.0, 0.0])
    for name in METHODS:
        offset = np.asarray(OFFSETS[name])
        mesh = plane.copy()
        q = qs[name]
        if posed and q is not None:
            mesh.points = rotate_vectors(q, np.asarray(mesh.points)) + offset
        elif posed:
            mesh.points = np.asarray(mesh.points) + offset
        scene.add_mesh(mesh, name=name, color=COLORS[name])
        scene.add_lines(*_sphere_lines(offset), name=f"{name}:sphere", color="#c9ccd1")
        scene.add_lines(*_trace_lines(traces[name], offset), name=f"{name}:trace",
                        color=COLORS[name])  # fmt: skip
        marks = np.stack([rotate_vectors(q0, ex), rotate_vectors(q1, ex)]) * SPHERE_RADIUS
        scene.add_lines(*_cross_lines(marks + offset), name=f"{name}:ends", color="#222222")
    return scene


def _alt(start_deg: Any, end_deg: Any, t: float, long_way: bool) -> str:
    s = state(start_deg, end_deg, t, long_way)
    return (
        "Four aircraft in a two by two grid, each inside a wire sphere on which its nose tip "
        "draws a coloured trace from the start orientation to the end one (small black crosses "
        f"mark the two ends). Top left, blue: slerp; top right, purple: nlerp; bottom left, "
        f"green: Euler ZYX lerp; bottom right, orange: matrix lerp made a rotation again. Shown "
        f"at t = {t:.2f}, between yaw, pitch, roll {_deg(s['start'])} and {_deg(s['end'])}, "
        f"{np.degrees(s['theta']):.1f} degrees apart"
        + (", the long way round." if long_way else ".")
    )


def _deg(angles: Any) -> str:
    return "(" + ", ".join(f"{a:.0f}°" for a in angles) + ")"


# ---- the page ----------------------------------------------------------------------------------


def _fmt(x: float | None, digits: int = 4) -> str:
    if x is None:
        return "undefined"
    s = f"{(0.0 if abs(x) < 5e-13 else x):.{digits}f}"
    return "0." + "0" * digits if s == "-0." + "0" * digits else s


def _quat_text(q: Any) -> str:
    return "undefined" if q is None else "(" + ", ".join(_fmt(c) for c in q) + ")"


def _slider(end: str, key: str, low: int, high: int, value: float) -> str:
    label = f"{end} {key}"
    return (
        f'<label class="rot-xi-slider">{key} '
        f'<input type="range" name="{end}-{key}" min="{low}" max="{high}" step="1" '
        f'value="{value:.0f}" aria-label="{label} in degrees"> '
        f'<output class="rot-xi-deg">{value:.0f}°</output></label>'
    )


def _swatch(name: str) -> str:
    """A short line in the method's colour and dash pattern: the plot's legend."""
    dash = f' stroke-dasharray="{DASHES[name]}"' if DASHES[name] else ""
    return (
        '<svg class="rot-xi-swatch" viewBox="0 0 26 8" width="26" height="8" aria-hidden="true">'
        f'<line x1="0" y1="4" x2="26" y2="4" stroke="{COLORS[name]}" stroke-width="2.5"{dash}/>'
        "</svg>"
    )


def _speed_plot(start_deg: Any, end_deg: Any, t: float, long_way: bool) -> str:
    """Inline SVG of the four speeds along t (the script redraws it as the controls move)."""
    ts = np.linspace(0.0, 1.0, N_PLOT + 1)
    speeds = method_speeds(start_deg, end_deg, ts, long_way)
    finite = [np.max(v) for v in speeds.values() if v is not None]
    top = max(1e-9, *finite) * 1.08 if finite else 1.0
    W, H, L, B, T, R = 360, 170, 44, 30, 10, 8
    lines = []
    for name in METHODS:
        v = speeds[name]
        pts = (
            ""
            if v is None
            else " ".join(
                f"{L + (W - L - R) * a:.1f},{H - B - (H - B - T) * min(b / top, 1.05):.1f}"
                for a, b in zip(ts, v, strict=True)
            )
        )
        dash = f' stroke-dasharray="{DASHES[name]}"' if DASHES[name] else ""
        lines.append(
            f'<polyline class="rot-xi-curve" data-method="{name}" points="{pts}" fill="none" '
            f'stroke="{COLORS[name]}" stroke-width="2"{dash}/>'
        )
    x_t = L + (W - L - R) * t
    return (
        f'<svg class="rot-xi-plot" viewBox="0 0 {W} {H}" role="img" '
        'aria-label="Angular speed along t of the four interpolations; the readouts give the '
        'values at the current t.">'
        f'<line x1="{L}" y1="{H - B}" x2="{W - R}" y2="{H - B}" stroke="currentColor"/>'
        f'<line x1="{L}" y1="{T}" x2="{L}" y2="{H - B}" stroke="currentColor"/>'
        f'<text x="{L - 4}" y="{H - B + 4}" text-anchor="end" font-size="11" '
        'fill="currentColor">0</text>'
        f'<text class="rot-xi-top" x="{L - 4}" y="{T + 8}" text-anchor="end" font-size="11" '
        f'fill="currentColor">{top:.2f}</text>'
        f'<text x="{L}" y="{H - 8}" font-size="11" fill="currentColor">t = 0</text>'
        f'<text x="{W - R}" y="{H - 8}" text-anchor="end" font-size="11" '
        'fill="currentColor">t = 1</text>'
        f'<text x="{(L + W) / 2}" y="{H - 8}" text-anchor="middle" font-size="11" '
        'fill="currentColor">angular speed, rad per unit t</text>'
        + "".join(lines)
        + f'<line class="rot-xi-now" x1="{x_t:.1f}" y1="{T}" x2="{x_t:.1f}" y2="{H - B}" '
        'stroke="currentColor" stroke-dasharray="3 3"/></svg>'
    )


class InterpolationExplorer:
    """HTML for the explorer: scene, controls, plot, readouts, and build-time reference cases."""

    def __init__(self, settings: Any = TEST_SETTINGS) -> None:
        self.default = DEFAULT
        self.scene = explorer_scene(*DEFAULT)
        self.still_scene = explorer_scene(*DEFAULT, posed=True)
        self.cases = [state(*s) for s in settings]

    def scene_html(self) -> str:
        """The live scene, whose still picture shows the aircraft posed at the default setting."""
        live = self.scene.to_html(still=False)
        alt = html.escape(self.scene.alt, quote=True)
        picture = (
            f'<img class="rot-scene-still" src="{self.still_scene.still()}" alt="{alt}" '
            f'width="560" height="{int(self.scene.height)}">'
        )
        head, sep, rest = live.partition(">")  # after the opening <figure ...>
        return head + sep + picture + rest

    def to_html(self) -> str:
        start, end, t, long_way = DEFAULT
        s = self.cases[0] if self.cases and self.cases[0]["t"] == t else state(*DEFAULT)
        meta = {
            "methods": list(METHODS),
            "offsets": {k: list(v) for k, v in OFFSETS.items()},
            "nTrace": N_TRACE,
            "nPlot": N_PLOT,
            "nPath": N_PATH,
            "radius": SPHERE_RADIUS,
        }
        cases = html.escape(json.dumps(self.cases), quote=True)
        sliders = "".join(
            f'<fieldset class="rot-xi-end"><legend>{end_name} orientation (ZYX)</legend>'
            + _slider(end_name, "yaw", -180, 180, angles[0])
            + _slider(end_name, "pitch", -90, 90, angles[1])
            + _slider(end_name, "roll", -180, 180, angles[2])
            + "</fieldset>"
            for end_name, angles in (("start", start), ("end", end))
        )
        rows = "".join(
            f'<tr data-method="{m}"><th scope="row">{_swatch(m)}{LABELS[m]}</th>'
            f'<td class="rot-xi-q" data-method="{m}">{_quat_text(s["q"][m])}</td>'
            f'<td class="rot-xi-speed" data-method="{m}">{_fmt(s["speed"][m], 3)}</td>'
            f'<td class="rot-xi-ratio" data-method="{m}">{_fmt(s["ratio"][m], 3)}</td></tr>'
            for m in METHODS
        )
        return (
            f"<div class=\"rot-explore-interp\" data-meta='{json.dumps(meta)}' "
            f'data-cases="{cases}">' + self.scene_html() + f'<div class="rot-xi-controls">{sliders}'
            '<div class="rot-xi-tline"><label class="rot-xi-slider">t '
            f'<input type="range" name="t" min="0" max="1" step="0.01" value="{t:.2f}" '
            'aria-label="interpolation parameter t"> '
            f'<output class="rot-xi-tval">{t:.2f}</output></label>'
            '<label class="rot-xi-check"><input type="checkbox" name="long"'
            + (" checked" if long_way else "")
            + "> long way round (no sign fix: q<sub>1</sub> → −q<sub>1</sub>)</label></div></div>"
            '<div class="rot-xi-panel">'
            + _speed_plot(start, end, t, long_way)
            + '<div class="rot-xi-numbers">'
            f'<p class="rot-xi-ends">Angle between the ends: <span class="rot-xi-theta">'
            f"{np.degrees(s['theta']):.2f}°</span>; q<sub>0</sub>·q<sub>1</sub> = "
            f'<span class="rot-xi-dot">{_fmt(s["dot"])}</span></p>'
            '<div class="rot-xi-table" role="region" aria-label="Interpolation readouts" '
            'tabindex="0"><table><thead><tr><th scope="col">method</th>'
            '<th scope="col">q(t) = (w, x, y, z)</th>'
            '<th scope="col">speed (rad per unit t)</th>'
            '<th scope="col">path ÷ angle</th></tr></thead>'
            f"<tbody>{rows}</tbody></table></div></div></div></div>" + self._inline_script()
        )

    @staticmethod
    def _inline_script() -> str:
        """The page's script, inlined outside the book build (JupyterLab), as the viewer is."""
        if not inline_by_default():
            return ""
        return inline_html("rotexplore_interp.js")

    def _repr_html_(self) -> str:
        return self.to_html()
