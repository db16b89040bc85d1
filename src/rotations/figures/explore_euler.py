"""The Euler sequence explorer: any of the 24 sequences, three angle sliders, a rig and E.

On the website a small script served by the site (``rotations/_static/rotexplore_euler.js``) poses a
three-ring gimbal rig for the chosen sequence in the shared viewer, and prints the orientation's
matrix and quaternion and the smallest singular value of the Euler-rate matrix ``E`` (body frame,
``ω = E θ̇``), all computed in the page. Its warning near gimbal lock comes from that singular
value, not from a known angle. The page also carries reference cases computed here by
``rotations`` at build time; the browser test feeds them to the controls and compares.

The rig: for intrinsic ``"ABC"`` with angles ``(a, b, c)`` the outer ring turns about the world
axis ``A`` by ``a``, the middle ring about the outer ring's ``B`` axis by ``b``, the inner ring
(carrying the aircraft) about the middle ring's ``C`` axis by ``c``, so the aircraft's pose is
``q_A(a) q_B(b) q_C(c)``. Extrinsic ``"abc"`` is intrinsic ``"CBA"`` with the angles reversed,
so its outer ring turns by the *last* angle about ``c`` and its inner ring by the first about
``a``. Every ring is one mesh, modelled once as a ring turning about ``x`` in the x-z plane and
then mounted (a fixed rotation) so that it turns about its axis and holds its child's pins.
"""

from __future__ import annotations

import html
import json
from itertools import product
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    angular_velocity_from_euler_rates,
    matrix_from_euler,
    quaternion_conjugate,
    quaternion_from_axis_angle,
    quaternion_from_euler,
    quaternion_from_matrix,
    quaternion_multiply,
    rotate_vectors,
)
from ..scenes import Scene
from ._style import AXIS_COLORS

#: The 24 sequences as in scipy: 12 intrinsic (uppercase), then the same 12 extrinsic.
SEQUENCES: tuple[str, ...] = tuple(
    "".join(s).upper() if upper else "".join(s)
    for upper in (True, False)
    for s in product("xyz", repeat=3)
    if s[0] != s[1] and s[1] != s[2]
)
#: The sequence the explorer opens with (the playground's and the aircraft's).
DEFAULT_SEQUENCE = "ZYX"
#: Below this smallest singular value of E the page warns that the sequence nears its lock:
#: some body rotation then needs angle rates more than ``1 / WARN_SIGMA`` times its own rate.
WARN_SIGMA = 0.25
#: Below this the page reports the sequence locked (rank 2 up to rounding).
LOCK_SIGMA = 1e-6
#: How closely the page's numbers must agree with ``rotations`` in the browser test.
AGREEMENT_TOL = 1e-9
#: Slider range of every angle (degrees), and its step.
SLIDER_MIN, SLIDER_MAX, SLIDER_STEP = -180, 180, 1
#: Ring positions, outermost first.
RINGS = ("outer", "middle", "inner")
_UNIT = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0]),
         "z": np.array([0.0, 0.0, 1.0])}  # fmt: skip
#: Radii of the inner, middle and outer rings and of the stand's bracket.
_RADII = {"inner": 1.0, "middle": 1.22, "outer": 1.44, "bracket": 1.66}
_PARENT = {"inner": "middle", "middle": "outer", "outer": "bracket"}


def _check_seq(seq: object) -> str:
    if not isinstance(seq, str) or seq not in SEQUENCES:
        raise ValueError(
            f"seq must be one of the 24 Euler sequences ('ZYX', 'xyz', ...), got {seq!r}"
        )
    return seq


def ring_axes(seq: str) -> tuple[str, tuple[int, int, int]]:
    """The rig's ring axes, outer to inner, and which angle (index into the triple) each takes.

    Intrinsic ``"ABC"``: axes ``"abc"`` with angles 0, 1, 2. Extrinsic ``"abc"``: the rig of
    intrinsic ``"CBA"``, axes ``"cba"`` with angles 2, 1, 0.
    """
    _check_seq(seq)
    if seq.isupper():
        return seq.lower(), (0, 1, 2)
    return seq[::-1], (2, 1, 0)


def rate_matrix(angles: ArrayLike, seq: str) -> NDArray[np.float64]:
    """Body-frame Euler-rate matrix ``E``, ``ω = E (θ̇₁, θ̇₂, θ̇₃)``, for any of the 24 sequences.

    Convention: sequences as in scipy, angles ordered as the letters (radians); column ``k`` is
    the body angular velocity of a unit rate of angle ``k``, from
    :func:`rotations.angular_velocity_from_euler_rates`.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
    seq : str

    Returns
    -------
    ndarray, shape (..., 3, 3)
    """
    _check_seq(seq)
    a = np.asarray(angles, dtype=float)[..., None, :]
    rows = angular_velocity_from_euler_rates(a, np.eye(3), seq)  # (..., 3 rates, 3 components)
    return np.swapaxes(rows, -1, -2)


def smallest_singular_value(angles: ArrayLike, seq: str) -> NDArray[np.float64]:
    """``σ_min(E)`` of :func:`rate_matrix`, shape ``(...)``."""
    return np.linalg.svd(rate_matrix(angles, seq), compute_uv=False)[..., -1]


def rig_poses(angles: ArrayLike, seq: str) -> dict[str, NDArray[np.float64]]:
    """Pose quaternion ``(w, x, y, z)`` of each ring's frame and of the aircraft, shape (..., 4).

    ``outer = q_{axis₁}(θ)``, ``middle = outer q_{axis₂}(θ)``, ``inner = middle q_{axis₃}(θ)``
    with the axes and angles of :func:`ring_axes`; the aircraft rides on the inner ring.
    """
    axes, order = ring_axes(seq)
    a = np.asarray(angles, dtype=float)
    pose = None
    out = {}
    for name, axis, k in zip(RINGS, axes, order, strict=True):
        turn = quaternion_from_axis_angle(_UNIT[axis], a[..., k])
        pose = turn if pose is None else quaternion_multiply(pose, turn)
        out[name] = pose
    out["aircraft"] = out["inner"]
    return out


def _mount(axis: NDArray[np.float64], normal: NDArray[np.float64]) -> NDArray[np.float64]:
    """Quaternion taking the model ring (about x, in the x-z plane) to ``axis`` and ``normal``."""
    return quaternion_from_matrix(np.stack([axis, normal, np.cross(axis, normal)], axis=-1))


def ring_mounts(seq: str) -> dict[str, NDArray[np.float64]]:
    """Fixed rotation of each model part for the rig of ``seq`` (in its rest pose).

    A ring turning about ``A`` whose child turns about ``B`` lies in the plane of ``A`` and
    ``B``; the inner ring lies in the plane of its axis and the axis normal to its parent's
    axis. The bracket of the stand holds the outer ring's pins on ±``A``, below the centre.
    """
    axes, _ = ring_axes(seq)
    u = [_UNIT[a] for a in axes]
    out = {
        "outer": _mount(u[0], np.cross(u[0], u[1])),
        "middle": _mount(u[1], np.cross(u[1], u[2])),
        "inner": _mount(u[2], u[1]),
    }
    # The model bracket turns about x in the x-z plane, below the centre (z <= 0).
    bracket = {"x": (1.0, 0.0, 0.0, 0.0), "y": (np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)),
               "z": (np.sqrt(0.5), 0.0, np.sqrt(0.5), 0.0)}  # fmt: skip
    out["bracket"] = np.array(bracket[axes[0]])
    return out


def relative_mounts() -> dict[str, dict[str, list[float]]]:
    """Per sequence, each part's mount relative to the stored geometry (the default's rig)."""
    stored = ring_mounts(DEFAULT_SEQUENCE)
    return {
        seq: {
            part: quaternion_multiply(m, quaternion_conjugate(stored[part])).tolist()
            for part, m in ring_mounts(seq).items()
        }
        for seq in SEQUENCES
    }


def _rotated(mesh: Any, q: NDArray[np.float64]) -> Any:
    out = mesh.copy()
    out.points = rotate_vectors(q, np.asarray(mesh.points, dtype=float))
    return out


def explorer_meshes() -> dict[str, Any]:
    """pyvista meshes of the rig of :data:`DEFAULT_SEQUENCE` at rest, one per moving part."""
    import pyvista as pv

    from ..models import aircraft, to_pyvista
    from .gimbal import _pins, _torus

    tube, pin = 0.035, 0.021
    mounts = ring_mounts(DEFAULT_SEQUENCE)
    x = (1.0, 0.0, 0.0)
    meshes: dict[str, Any] = {}
    for name in RINGS:
        r, r_parent = _RADII[name], _RADII[_PARENT[name]]
        model = pv.merge([_torus(r, tube, (0, 1, 0), n_major=64), *_pins(x, r, r_parent, pin)])
        meshes[name] = _rotated(model, mounts[name])
    r_b = _RADII["bracket"]
    bracket = _torus(r_b, tube * 1.2, (0.0, 1.0, 0.0), n_major=64)
    bracket = bracket.extract_points(bracket.points[:, 2] <= 1e-9, adjacent_cells=False)
    meshes["bracket"] = _rotated(bracket.extract_surface(algorithm="dataset_surface"),
                                      mounts["bracket"])  # fmt: skip
    foot = r_b + 0.35
    meshes["stand"] = pv.merge(
        [
            pv.Cylinder(center=(0, 0, -0.5 * (r_b + foot)), direction=(0, 0, 1), radius=2 * pin,
                        height=foot - r_b, resolution=12),
            pv.Cylinder(center=(0, 0, -foot), direction=(0, 0, 1), radius=0.6, height=0.05,
                        resolution=40),
        ]
    )  # fmt: skip
    meshes["aircraft"] = to_pyvista(aircraft(length=1.3))
    return meshes


#: Colour of each part: a ring in the colour of the axis it turns about (set by the page).
PART_COLORS = {"stand": "#9a9a9a", "bracket": "#9a9a9a", "aircraft": "#f0c05a"}


def explorer_scene() -> Scene:
    """The rig of :data:`DEFAULT_SEQUENCE` at rest, each moving part a separately posable mesh."""
    scene = Scene(
        alt="A three-ring gimbal rig on a stand with an aircraft at its centre. The rings are "
        "nested for the chosen Euler sequence, the outermost turning about its first axis if "
        "the sequence is intrinsic and about its last if extrinsic; the sliders below turn them.",
        caption="The rig of the chosen sequence. Each ring is drawn in the colour of the axis it "
        "turns about (x red, y green, z blue), with that axis as a thin line; the outermost ring "
        "turns about a world axis and carries the next. Drag or use the arrow keys to look "
        "from another side.",
        height=420,
        view_direction=(1.6, -1.9, 0.9),
    )
    axes, _ = ring_axes(DEFAULT_SEQUENCE)
    reach = 1.9
    for name, mesh in explorer_meshes().items():
        color = PART_COLORS.get(name) or AXIS_COLORS[axes[RINGS.index(name)]]
        scene.add_mesh(mesh, name=name, color=color)
    for name, axis in zip(RINGS, axes, strict=True):
        a = _UNIT[axis]
        scene.add_lines(np.stack([-reach * a, reach * a]), [[0, 1]], name=f"{name}:axis",
                        color=AXIS_COLORS[axis])  # fmt: skip
    return scene


def _settings() -> list[tuple[str, tuple[float, float, float]]]:
    """Sequences and slider settings (degrees) where the browser test checks the page."""
    rng = np.random.default_rng(16)
    cases: list[tuple[str, tuple[float, float, float]]] = [(DEFAULT_SEQUENCE, (0.0, 0.0, 0.0))]
    # Every sequence once at a random setting of whole degrees.
    for seq in SEQUENCES:
        cases.append((seq, tuple(float(d) for d in rng.integers(SLIDER_MIN, SLIDER_MAX + 1, 3))))
    # Locks: the middle angle at ±90° (Tait-Bryan) or at 0° and ±180° (proper Euler), some of
    # them with the other angles at the slider ends.
    cases += [
        ("ZYX", (30.0, 90.0, -40.0)), ("xyz", (10.0, -90.0, 50.0)),
        ("YXZ", (-180.0, 90.0, 180.0)), ("zxy", (180.0, -90.0, -180.0)),
        ("ZXZ", (40.0, 0.0, 20.0)), ("zyz", (-30.0, 180.0, 60.0)),
        ("XYX", (180.0, -180.0, -180.0)), ("yxy", (0.0, 0.0, 0.0)),
        # Near lock, and either side of the warning for ZYX and ZXZ.
        ("ZYX", (0.0, 89.0, 0.0)), ("ZYX", (15.0, 69.0, -5.0)), ("ZYX", (15.0, 70.0, -5.0)),
        ("ZXZ", (0.0, 10.0, 0.0)), ("ZXZ", (0.0, 30.0, 0.0)), ("xzx", (5.0, 179.0, 5.0)),
        # Every angle at a slider end.
        ("XZY", (-180.0, -180.0, -180.0)), ("yzx", (180.0, 180.0, 180.0)),
        ("ZYZ", (180.0, 180.0, 180.0)),
    ]  # fmt: skip
    return cases


def reference_cases() -> list[dict[str, Any]]:
    """What ``rotations`` gives at each setting: quaternion, matrix, E, its singular values."""
    out = []
    for seq, deg in _settings():
        angles = np.radians(deg)
        q = quaternion_from_euler(angles, seq)
        R = matrix_from_euler(angles, seq)
        E = rate_matrix(angles, seq)
        sigma = np.linalg.svd(E, compute_uv=False)
        # The rig's kinematics and the Euler conversion must agree (up to the sign of q).
        if abs(abs(float(rig_poses(angles, seq)["aircraft"] @ q)) - 1) > 1e-12:
            raise RuntimeError(f"rig_poses disagrees with quaternion_from_euler for {seq}")
        if abs(sigma[-1] - WARN_SIGMA) < 1e-6 or LOCK_SIGMA / 10 < sigma[-1] < LOCK_SIGMA * 10:
            raise RuntimeError(f"{seq} {deg}: sigma_min too close to a threshold to test")
        out.append({
            "sequence": seq, "degrees": list(deg), "quaternion": q.tolist(),
            "matrix": R.ravel().tolist(), "rate_matrix": E.ravel().tolist(),
            "singular_values": sigma.tolist(), "warn": bool(sigma[-1] < WARN_SIGMA),
            "locked": bool(sigma[-1] < LOCK_SIGMA),
        })  # fmt: skip
    return out


def _fmt(x: float) -> str:
    s = f"{0.0 if abs(x) < 5e-13 else x:.4f}"
    return "0.0000" if s == "-0.0000" else s


def _select() -> str:
    groups = []
    for label, upper in (("Intrinsic (rotating axes)", True), ("Extrinsic (fixed axes)", False)):
        options = "".join(
            f'<option value="{s}"{" selected" if s == DEFAULT_SEQUENCE else ""}>{s}</option>'
            for s in SEQUENCES
            if s.isupper() == upper
        )
        groups.append(f'<optgroup label="{label}">{options}</optgroup>')
    return (
        '<label class="rot-pg-slider">Sequence <select name="sequence">'
        + "".join(groups)
        + "</select></label>"
    )


def _slider(k: int, axis: str) -> str:
    return (
        f'<label class="rot-pg-slider"><span class="rot-ee-name">angle {k + 1} (about {axis})'
        f'</span> <input type="range" name="angle{k}" min="{SLIDER_MIN}" max="{SLIDER_MAX}" '
        f'step="{SLIDER_STEP}" value="0" aria-valuetext="0 degrees"></label>'
    )


class EulerExplorer:
    """HTML for the explorer: scene, controls, readouts and build-time reference values."""

    def __init__(self) -> None:
        self.scene = explorer_scene()
        self.cases = reference_cases()
        self.mounts = relative_mounts()

    def _initial(self) -> dict[str, str]:
        """The readouts at the opening setting, shown before (or without) the script."""
        zero = np.zeros(3)
        q = quaternion_from_euler(zero, DEFAULT_SEQUENCE)
        R = matrix_from_euler(zero, DEFAULT_SEQUENCE)
        sigma = np.linalg.svd(rate_matrix(zero, DEFAULT_SEQUENCE), compute_uv=False)
        return {
            "q": "(" + ", ".join(_fmt(c) for c in q) + ")",
            "R": "\n".join("  ".join(_fmt(c) for c in row) for row in R),
            "sigma": _fmt(sigma[-1]),
        }

    def to_html(self) -> str:
        data = {
            "mounts": self.mounts,
            "colors": AXIS_COLORS,
            "warn": WARN_SIGMA,
            "lock": LOCK_SIGMA,
        }
        config = html.escape(json.dumps(data), quote=True)
        cases = html.escape(json.dumps(self.cases), quote=True)
        init = self._initial()
        return (
            f'<div class="rot-euler-explorer" data-config="{config}" data-cases="{cases}">'
            + self.scene.to_html()
            + '<div class="rot-pg-controls rot-ee-controls" hidden>'
            + _select()
            + "".join(_slider(k, DEFAULT_SEQUENCE[k].lower()) for k in range(3))
            + '<button type="button" class="rot-pg-reset">Zero</button></div>'
            + '<p class="rot-ee-nojs">Without JavaScript the explorer shows the intrinsic '
            + f"{DEFAULT_SEQUENCE} rig at rest, with its numbers below.</p>"
            + '<p class="rot-ee-angles"></p>'
            + '<div class="rot-pg-readouts">'
            + '<div><p class="rot-pg-title">Rotation matrix R</p>'
            + f'<pre class="rot-ee-matrix">{init["R"]}</pre></div>'
            + '<div><p class="rot-pg-title">Quaternion (w, x, y, z)</p>'
            + f'<pre class="rot-ee-quaternion">{init["q"]}</pre>'
            + '<p class="rot-pg-title">Smallest singular value of E</p>'
            + f'<pre class="rot-ee-sigma">{init["sigma"]}</pre></div></div>'
            + '<p class="rot-pg-lock rot-ee-warning"></p>'
            + '<p class="rot-ee-description"></p></div>'
        )

    def _repr_html_(self) -> str:
        return self.to_html()


def part_poses(angles: ArrayLike, seq: str) -> dict[str, NDArray[np.float64]]:
    """Pose of every mesh of :func:`explorer_scene` for ``seq`` at ``angles`` (radians).

    A ring (and its axis line) is posed by its frame's pose times its mount relative to the
    stored geometry; the bracket by its mount alone; the aircraft rides on the inner ring.
    """
    frames = rig_poses(angles, seq)
    stored = ring_mounts(DEFAULT_SEQUENCE)
    mounts = ring_mounts(seq)
    rel = {k: quaternion_multiply(mounts[k], quaternion_conjugate(stored[k])) for k in mounts}
    out = {"stand": np.array([1.0, 0.0, 0.0, 0.0]), "bracket": rel["bracket"],
           "aircraft": frames["aircraft"]}  # fmt: skip
    for name in RINGS:
        out[name] = out[f"{name}:axis"] = quaternion_multiply(frames[name], rel[name])
    return out
