"""The 3-sphere explorer: unit quaternions in stereographic projection, driven by the reader.

On the website, yaw, pitch and roll sliders (intrinsic ``"ZYX"``, ``R = Rz(yaw) Ry(pitch)
Rx(roll)``) set an orientation ``q``; a small script served by the site (``rotations/_static/
rotexplore_sphere.js``) projects ``q`` and its antipode ``-q`` from ``-1`` into 3-space,
``(w, x, y, z) -> (x, y, z) / (1 + w)`` (:func:`rotations.figures.algebra.stereographic`),
draws the great circle on which slerp runs from ``q`` to a second, pinned orientation, and turns
a small aircraft beside them by the same rotation. No kernel is involved. This module builds the
scene at the initial state (so the still picture rendered at build time shows it), the controls,
and the reference values that the browser test compares with what the script shows.

Conventions: Hamilton quaternions stored scalar first ``(w, x, y, z)``, active rotations,
radians in the code and degrees on the sliders. The orientation's quaternion is the canonical
one of ``±q`` (``w >= 0``), so its point lies in the unit ball (``|p| = tan(θ/4)``) and the
antipode's point ``-p / |p|²`` outside it; the antipode of the identity is ``-1`` itself, which
the projection sends to infinity. Near ``-1`` the projection is computed in the form that keeps
its relative accuracy (see :func:`rotations.figures.algebra.stereographic`), in the page too.

Points far from the origin: the scene shows the ball of radius :data:`VIEW_RADIUS`. A marker
whose point lies farther out is drawn on that ball's surface, in its direction; a segment of a
curve is cut where it leaves the ball. The numbers (in the page and here) are the true ones;
``None`` stands for the point at infinity.
"""

from __future__ import annotations

import html
import json
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import quaternion_angle_distance, quaternion_from_euler, rotate_vectors, slerp
from .._web import inline_by_default, inline_html
from ..scenes import Scene
from .algebra import stereographic

#: Radius of the ball the scene shows; markers beyond it sit on its surface.
VIEW_RADIUS = 2.0
#: Segments of the drawn great circle and of the drawn slerp arc.
CIRCLE_SEGMENTS = 192
ARC_SEGMENTS = 48
#: Values of t at which the page reports slerp's points (the arc from q, t = 0, to q2, t = 1).
ARC_T = tuple(k / 8 for k in range(9))
#: Below this angle (radians, between the two orientations) they count as the same rotation.
SAME_TOL = 1e-9
#: 1 - (q_w² + u_w²) below this: the great circle passes through -1 and projects to a line.
LINE_TOL = 1e-12
#: Degrees that one press of an arrow key (or Page Up, Page Down) on the scene turns.
KEY_STEP = 5
#: Agreement the browser test requires between the page and ``rotations`` (relative to a
#: point's distance from the origin where that exceeds 1).
AGREEMENT_TOL = 1e-9
#: Where the aircraft sits, as a multiple of the camera's right-hand direction.
AIRCRAFT_OFFSET = 3.1
#: Length of the aircraft drawn beside the projection (model units).
AIRCRAFT_LENGTH = 1.4
VIEW_DIRECTION = (1.5, -2.0, 0.9)
INITIAL = (60.0, 20.0, 30.0)
INITIAL_SECOND = (-100.0, 40.0, -120.0)
COLORS = {
    "q": "#d95f02",
    "second": "#6a51a3",
    "arc": "#1a1a1a",
    "circle": "#8c8c8c",
    "sphere": "#b8b8b8",
    "aircraft": "lightsteelblue",
}
AXIS_COLORS = ("#d62728", "#2ca02c", "#1f77b4")

#: (yaw, pitch, roll) of the orientation and of the pinned second one, in degrees, at which the
#: browser test checks the page against ``rotations``; edge cases first.
TEST_SETTINGS: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (
    ((0, 0, 0), (90, 0, 0)),  # identity: -q is -1, at infinity; the circle is a line
    ((1, 0, 0), (-100, 40, -120)),  # near the identity: -q near -1, far out
    ((0, 0, -1), (30, 20, 10)),  # the same, about another axis
    ((180, 0, 0), (30, 20, 10)),  # a half turn: w = 0, q and -q on the unit sphere
    ((0, 0, 180), (0, 90, 0)),  # half turn about x; second a quarter turn about y
    ((90, 0, 180), (-90, 0, 180)),  # two half turns
    ((180, 0, 0), (-180, 0, 0)),  # the same rotation from both ends of the slider: q2 = -q
    ((30, 20, 10), (30, 20, 10)),  # identical ends: no circle
    ((90, 90, 0), (0, 90, -90)),  # gimbal lock: two settings, one rotation
    ((30, 0, 0), (120, 0, 0)),  # turns about one axis: a line through the origin
    ((0, 45, 0), (0, -60, 0)),  # the same about y
    ((170, 0, 0), (-170, 0, 0)),  # q . q2 < 0 before the sign fix
    ((60, 20, 30), (-100, 40, -120)),  # the initial state
    ((-135, 45, 170), (17, -63, 101)),
    ((40, 89, -60), (-40, -89, 60)),
    ((-180, -90, 180), (0, 0, 0)),
    ((17, -63, 101), (-135, 45, 170)),
    ((120, -30, 75), (115, -28, 80)),  # nearby ends: a short arc
    ((-45, 10, -150), (135, -10, 30)),
    ((5, 5, 5), (-5, -5, -5)),  # a short arc through the identity's neighbourhood
    ((179, 1, -179), (-60, 70, 20)),
    ((0, 0, 90), (0, 0, -90)),  # quarter turns about x both ways: a line along i
)


def _unit(v: NDArray[np.float64]) -> NDArray[np.float64]:
    return v / np.linalg.norm(v)


def circumcircle(a: ArrayLike, b: ArrayLike, c: ArrayLike) -> dict[str, Any]:
    """Centre, radius and unit normal of the circle through three points of 3-space.

    Raises
    ------
    ValueError
        If the points are collinear (no circle passes through them).
    """
    a, b, c = (np.asarray(x, dtype=float) for x in (a, b, c))
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    n2 = float(n @ n)
    if n2 <= 1e-24 * float(ab @ ab) * float(ac @ ac):
        raise ValueError(f"three collinear points have no circle through them, got {a}, {b}, {c}")
    centre = a + (float(ac @ ac) * np.cross(n, ab) + float(ab @ ab) * np.cross(ac, n)) / (2 * n2)
    return {
        "centre": centre.tolist(),
        "radius": float(np.linalg.norm(centre - a)),
        "normal": _unit(n).tolist(),
    }


def great_circle(q: ArrayLike, q2: ArrayLike) -> dict[str, Any]:
    """How the great circle of slerp from ``q`` to ``q2`` appears in the projection.

    Computed from ``rotations.slerp`` (which extrapolates along the same great circle for ``t``
    outside ``[0, 1]``) and the projection. ``kind`` is ``"none"`` when the two are the same
    rotation (no single great circle), ``"line"`` when the circle passes through ``-1`` (then it
    projects to a line through the origin, with unit ``direction``), else ``"circle"`` with
    ``centre``, ``radius`` and unit ``normal`` (the normal's sign is arbitrary).
    """
    q = np.asarray(q, dtype=float)
    half = float(quaternion_angle_distance(q, q2)) / 2  # the angle between q and ±q2 in R⁴
    if half < SAME_TOL:
        return {"kind": "none", "half_angle": half}
    u = slerp(q, q2, np.pi / 2 / half)  # the point a quarter of the circle on from q
    amplitude = float(np.hypot(q[0], u[0]))  # the circle's largest w
    if 1 - amplitude**2 < LINE_TOL:
        v = q[1:] if np.linalg.norm(q[1:]) >= np.linalg.norm(u[1:]) else u[1:]
        return {"kind": "line", "half_angle": half, "direction": _unit(v).tolist()}
    top = float(np.arctan2(u[0], q[0]))  # where w is largest; its thirds stay far from -1
    s = top + 2 * np.pi * np.arange(3) / 3
    a, b, c = stereographic(slerp(q, q2, s / half))
    return {"kind": "circle", "half_angle": half, **circumcircle(a, b, c)}


def reference_state(degrees: ArrayLike, second_degrees: ArrayLike) -> dict[str, Any]:
    """What ``rotations`` gives for one setting of the explorer (angles in degrees, ZYX)."""
    angles = np.radians(np.asarray([degrees, second_degrees], dtype=float))
    q, q2 = quaternion_from_euler(angles, "ZYX")  # canonical: w >= 0
    far = not np.any(q[1:])  # q = 1, so -q = -1: the antipode is the point at infinity
    return {
        "degrees": [float(d) for d in degrees],
        "second_degrees": [float(d) for d in second_degrees],
        "quaternion": q.tolist(),
        "second": q2.tolist(),
        "point": stereographic(q).tolist(),
        "antipode": None if far else stereographic(-q).tolist(),
        "second_point": stereographic(q2).tolist(),
        "dot": float(q @ q2),
        "arc": stereographic(slerp(q, q2, np.asarray(ARC_T))).tolist(),
        "circle": great_circle(q, q2),
    }


def reference_cases(settings: Any = TEST_SETTINGS) -> list[dict[str, Any]]:
    """:func:`reference_state` at every setting the browser test checks."""
    return [reference_state(a, b) for a, b in settings]


# ---- drawing (mirrors what the script does in the page) ----


def _clip(points: NDArray[np.float64], radius: float = VIEW_RADIUS) -> NDArray[np.float64]:
    """Segments ``points[k] -> points[k + 1]`` cut to the ball, two vertices per segment.

    A segment with both ends outside, or with an end at infinity (a NaN row, the image of ``-1``),
    is collapsed to a point (drawn as nothing); one with one end outside ends where it leaves
    the ball.
    """
    a, b = points[:-1], points[1:]
    out = np.zeros((len(a), 2, 3))
    for k, (p, r) in enumerate(zip(a, b, strict=True)):
        finite = np.isfinite(p).all() and np.isfinite(r).all()
        inside_p = bool(np.isfinite(p).all() and np.linalg.norm(p) <= radius)
        inside_r = bool(np.isfinite(r).all() and np.linalg.norm(r) <= radius)
        if inside_p and inside_r:
            out[k] = p, r
        elif (inside_p or inside_r) and finite:
            near, far = (p, r) if inside_p else (r, p)
            d = far - near
            # |near + s d| = radius, s in [0, 1]
            A, B, C = d @ d, 2 * near @ d, near @ near - radius**2
            s = (-B + np.sqrt(max(0.0, B * B - 4 * A * C))) / (2 * A)
            out[k] = near, near + s * d
        # else: both ends outside, or one at infinity (-1 itself): nothing is drawn
    return out.reshape(-1, 3)


def _circle_quaternions(q: NDArray[np.float64], q2: NDArray[np.float64], n: int, whole: bool):
    half = float(quaternion_angle_distance(q, q2)) / 2
    if half < SAME_TOL:
        return np.repeat(q[None], n + 1, axis=0)
    span = 2 * np.pi / half if whole else 1.0
    return slerp(q, q2, np.linspace(0, span, n + 1))


def _curve(q: NDArray[np.float64], q2: NDArray[np.float64], n: int, whole: bool):
    points = _circle_quaternions(q, q2, n, whole)
    at_infinity = (points[:, 0] < 0) & ~np.any(points[:, 1:], axis=1)  # -1 itself
    projected = np.full((len(points), 3), np.nan)
    projected[~at_infinity] = stereographic(points[~at_infinity])
    return _clip(projected)


def _marker(p: list[float] | None) -> NDArray[np.float64]:
    """Where a marker is drawn: its point, or its direction on the ball's surface if too far."""
    if p is None:
        return np.zeros(3)
    v = np.asarray(p)
    n = np.linalg.norm(v)
    return v if n <= VIEW_RADIUS else v * (VIEW_RADIUS / n)


def marker_positions(state: dict[str, Any]) -> dict[str, list[float]]:
    """Where each marker of a state is drawn (see :func:`_marker`)."""
    q2 = np.asarray(state["second"])
    far2 = not np.any(q2[1:])
    points = {
        "q": state["point"],
        "antipode": state["antipode"],
        "second": state["second_point"],
        "second-antipode": None if far2 else stereographic(-q2).tolist(),
    }
    return {name: _marker(p).tolist() for name, p in points.items()}


def screen_right() -> NDArray[np.float64]:
    """The world direction that points to the right of the picture (horizontal, across the view)."""
    back = _unit(np.asarray(VIEW_DIRECTION, dtype=float))
    return _unit(np.cross([0.0, 0.0, 1.0], back))


def explorer_scene(state: dict[str, Any]) -> Scene:
    """The scene at one state; every moving part a separately posable mesh or line set."""
    import pyvista as pv

    from ..models import aircraft, to_pyvista

    scene = Scene(
        alt="Stereographic projection of unit quaternions: a grey wire sphere (the pure unit "
        "quaternions) with coloured i, j, k axes; an orange ball marks the orientation q and an "
        "orange cube its antipode -q; a purple ball and cube mark a second orientation and its "
        "antipode; a grey circle is the great circle through them, its dark arc the path of "
        "slerp; beside them an aircraft shows the orientation.",
        height=440,
        view_direction=VIEW_DIRECTION,
    )
    s = np.linspace(0, 2 * np.pi, 65)
    ring = np.c_[np.cos(s), np.sin(s), 0 * s]
    rings = [ring, ring[:, [0, 2, 1]], ring[:, [2, 0, 1]]]
    pts = np.concatenate(rings)
    seg = np.concatenate([np.c_[np.arange(64), np.arange(1, 65)] + 65 * k for k in range(3)])
    scene.add_lines(pts, seg, name="sphere", color=COLORS["sphere"])
    for axis, color, letter in zip(np.eye(3), AXIS_COLORS, "ijk", strict=True):
        scene.add_lines(np.stack([-1.4 * axis, 1.4 * axis]), [[0, 1]],
                        name=f"axis-{letter}", color=color)  # fmt: skip
    q, q2 = np.asarray(state["quaternion"]), np.asarray(state["second"])
    circle = _curve(q, q2, CIRCLE_SEGMENTS, whole=True)
    arc = _curve(q, q2, ARC_SEGMENTS, whole=False)
    for name, points, color in (("circle", circle, "circle"), ("arc", arc, "arc")):
        n = len(points) // 2
        scene.add_lines(points, np.arange(2 * n).reshape(n, 2), name=name, color=COLORS[color])
    shapes = {
        "q": (pv.Sphere(radius=0.11, theta_resolution=14, phi_resolution=10), "q"),
        "antipode": (pv.Cube(x_length=0.17, y_length=0.17, z_length=0.17), "q"),
        "second": (pv.Sphere(radius=0.09, theta_resolution=12, phi_resolution=8), "second"),
        "second-antipode": (pv.Cube(x_length=0.14, y_length=0.14, z_length=0.14), "second"),
    }
    # A marker at infinity (the antipode of the identity) is built at the origin; the page's
    # script hides it.
    for name, where in marker_positions(state).items():
        mesh, color = shapes[name]
        scene.add_mesh(mesh.translate(where, inplace=False), name=name, color=COLORS[color])
    plane = aircraft(AIRCRAFT_LENGTH)
    centre = AIRCRAFT_OFFSET * screen_right()
    plane_mesh = to_pyvista(plane)
    plane_mesh.points = rotate_vectors(q, plane.vertices) + centre
    scene.add_mesh(plane_mesh, name="aircraft", color=COLORS["aircraft"])
    return scene


def _slider(name: str, low: int, high: int, value: float) -> str:
    return (
        f'<label class="rot-pg-slider">{name} '
        f'<input type="range" name="{name}" min="{low}" max="{high}" step="1" '
        f'value="{value:g}" aria-label="{name} in degrees"></label>'
    )


def _fixed(x: float, digits: int) -> str:
    """``x`` with ``digits`` decimals, and no minus sign on a zero (as the page writes it)."""
    text = f"{x:.{digits}f}"
    return text[1:] if text.startswith("-") and not text.strip("-0.") else text


def describe(state: dict[str, Any]) -> str:
    """A plain-text description of one state (the page's script writes the same, live)."""
    yaw, pitch, roll = state["degrees"]
    q = np.asarray(state["quaternion"])
    p = np.asarray(state["point"])
    theta = np.degrees(2 * np.arctan2(np.linalg.norm(q[1:]), q[0]))
    fmt = ", ".join
    f3, f4 = (lambda x: _fixed(x, 3)), (lambda x: _fixed(x, 4))
    text = [
        f"yaw {yaw:g}°, pitch {pitch:g}°, roll {roll:g}°: q = ({fmt(f4(c) for c in q)}), "
        f"a turn of {theta:.1f}°. Its point is ({fmt(f3(c) for c in p)}), "
        f"{np.linalg.norm(p):.3f} from the origin."
    ]
    a = state["antipode"]
    if a is None:
        text.append("−q is −1, which the projection sends to infinity.")
    else:
        d = float(np.linalg.norm(a))
        where = " (beyond the edge of the picture)" if d > VIEW_RADIUS else ""
        text.append(f"−q, the same rotation, is at ({fmt(f3(c) for c in a)}), "
                    f"{d:.3f} from the origin{where}.")  # fmt: skip
    c = state["circle"]
    turn = 2 * np.degrees(c["half_angle"])
    if c["kind"] == "none":
        text.append("The second orientation is the same rotation: slerp stays put.")
    elif c["kind"] == "line":
        text.append(
            f"Slerp to the second orientation turns the aircraft {turn:.1f}° along a "
            "great circle through −1, which appears as a line through the origin."
        )
    else:
        text.append(
            f"Slerp to the second orientation turns the aircraft {turn:.1f}° along a "
            f"great circle that appears as a circle of radius {c['radius']:.3f}."
        )
    return " ".join(text)


class SphereExplorer:
    """HTML for the explorer: scene, sliders, readouts and the build-time reference values."""

    def __init__(self, initial: Any = INITIAL, second: Any = INITIAL_SECOND) -> None:
        self.initial = tuple(float(d) for d in initial)
        self.second = tuple(float(d) for d in second)
        self.state = reference_state(self.initial, self.second)
        self.scene = explorer_scene(self.state)
        self.baked = marker_positions(self.state)
        self.cases = reference_cases()

    def to_html(self) -> str:
        config = {
            "viewRadius": VIEW_RADIUS,
            "circleSegments": CIRCLE_SEGMENTS,
            "arcSegments": ARC_SEGMENTS,
            "arcT": list(ARC_T),
            "sameTol": SAME_TOL,
            "lineTol": LINE_TOL,
            "keyStep": KEY_STEP,
            "aircraftCentre": (AIRCRAFT_OFFSET * screen_right()).tolist(),
            "initial": self.state["quaternion"],
            "second": list(self.second),
            "baked": self.baked,
        }
        data = html.escape(json.dumps(config), quote=True)
        cases = html.escape(json.dumps(self.cases), quote=True)
        description = html.escape(describe(self.state))
        # On this scene the arrow keys turn the orientation; Shift + arrows turn the view.
        scene = self.scene.to_html()
        hint = "or arrow keys to turn;"
        if hint not in scene:
            raise RuntimeError(f"the viewer's hint no longer reads {hint!r}; update the explorer")
        scene = scene.replace(hint, "or Shift + arrow keys to turn the view;")
        return (
            f'<div class="rot-sphere-explorer" data-config="{data}" data-cases="{cases}">'
            + scene
            + '<div class="rot-pg-controls">'
            + _slider("yaw", -180, 180, self.initial[0])
            + _slider("pitch", -90, 90, self.initial[1])
            + _slider("roll", -180, 180, self.initial[2])
            + '<button type="button" class="rot-sx-pin">Pin as second orientation</button></div>'
            + '<p class="rot-hint rot-sx-keys">With the scene focused, the arrow keys turn the '
            "orientation (left and right: yaw; up and down: pitch; Page Up and Page Down: roll), "
            f"{KEY_STEP}° a press; Shift with an arrow key turns the view.</p>"
            + '<div class="rot-pg-readouts">'
            + '<div><p class="rot-pg-title">q = (w, x, y, z)</p>'
            + '<pre class="rot-sx-quaternion"></pre></div>'
            + '<div><p class="rot-pg-title">point of q; of −q</p>'
            + '<pre class="rot-sx-points"></pre></div>'
            + '<div><p class="rot-pg-title">second orientation q₂; q·q₂</p>'
            + '<pre class="rot-sx-second"></pre></div></div>'
            + f'<p class="rot-sx-description">{description}</p></div>'
            # Outside the book build (JupyterLab) the page has no site scripts: bring this one.
            + ("" if not inline_by_default() else inline_html("rotexplore_sphere.js"))
        )

    def _repr_html_(self) -> str:
        return self.to_html()
