"""The rotation playground: yaw, pitch and roll sliders driving the aircraft in a gimbal rig.

On the website the sliders are a small script served by the site (``rotations/_static/
rotplayground.js``) that poses the meshes in the shared viewer and prints the orientation's
quaternion and matrix; no kernel is involved. The page also carries test cases computed here,
by ``rotations``, at build time, which the browser test feeds to the sliders and compares with
what the script shows. In JupyterLab, :func:`lab_playground` offers the same sliders as
ipywidgets driving the Python code itself.
"""

from __future__ import annotations

import html
import json
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import matrix_from_euler, quaternion_from_euler
from ..scenes import Scene
from ._style import color_name
from .gimbal import RIG_COLORS, RING_AXES, gimbal_rig_meshes, gimbal_ring_poses

#: Slider settings (degrees) at which the browser test checks the page against ``rotations``.
TEST_ANGLES_DEG = (
    (0, 0, 0),
    (30, 20, 10),
    (-135, 45, 170),
    (90, 90, 0),
    (40, 89, -60),
    (-180, -90, 180),
    (17, -63, 101),
)


def reference_cases(angles_deg: Any = TEST_ANGLES_DEG) -> list[dict[str, Any]]:
    """Quaternion and matrix that ``rotations`` gives for each (yaw, pitch, roll) in degrees."""
    angles = np.radians(np.asarray(angles_deg, dtype=float))
    q = quaternion_from_euler(angles, "ZYX")
    R = matrix_from_euler(angles, "ZYX")
    poses = gimbal_ring_poses(angles[:, 0], angles[:, 1], angles[:, 2])
    # The rig's kinematics and the Euler conversion must agree (up to the sign of q).
    if not np.allclose(np.abs(np.sum(poses["aircraft"] * q, axis=1)), 1.0, atol=1e-12):
        raise RuntimeError("gimbal_ring_poses disagrees with quaternion_from_euler(..., 'ZYX')")
    return [
        {"degrees": list(map(float, d)), "quaternion": qi.tolist(), "matrix": Ri.ravel().tolist()}
        for d, qi, Ri in zip(np.asarray(angles_deg, dtype=float), q, R, strict=True)
    ]


# The slider that turns each ring. The legend names each part's colour (rotations.figures._style
# .color_name) rather than showing a swatch, whose contrast would depend on the theme.
_SLIDERS = {"outer": "yaw", "middle": "pitch", "inner": "roll"}


def ring_legend() -> list[dict[str, str]]:
    """One row per part of the rig: its colour, what it turns about, and the slider that turns it.

    Returns
    -------
    list of dict
        Keys ``part``, ``colour``, ``turns about`` and ``slider``, outermost part first.
    """
    axis_names = {(1.0, 0.0, 0.0): "x", (0.0, 1.0, 0.0): "y", (0.0, 0.0, 1.0): "z"}
    where = {"outer": "the vertical", "middle": "the outer ring's cross axis",
             "inner": "the middle ring's cross axis, along the nose"}  # fmt: skip
    rows = [{"part": "stand", "colour": color_name(RIG_COLORS["base"]), "slider": "none",
             "turns about": "does not turn"}]  # fmt: skip
    for ring in ("outer", "middle", "inner"):
        rows.append({
            "part": f"{ring} ring",
            "colour": color_name(RIG_COLORS[ring]),
            "slider": _SLIDERS[ring],
            "turns about": f"{where[ring]} ({axis_names[RING_AXES[ring]]} at rest)",
        })
    rows.append({"part": "aircraft", "colour": color_name(RIG_COLORS["aircraft"]),
                 "slider": "all three", "turns about": "rides in the inner ring"})  # fmt: skip
    return rows


def playground_scene() -> Scene:
    """The rig and the aircraft at rest, every moving part a separately posable mesh."""
    scene = Scene(
        alt="A three-ring gimbal rig on a stand with an aircraft at its centre; the sliders "
        "below turn the rings.",
        height=420,
        view_direction=(1.6, -1.9, 0.9),
    )
    for name, mesh in gimbal_rig_meshes().items():
        scene.add_mesh(mesh, name=name, color=RIG_COLORS[name])
    return scene


def _slider(name: str, low: int, high: int) -> str:
    return (
        f'<label class="rot-pg-slider">{name} '
        f'<input type="range" name="{name}" min="{low}" max="{high}" step="1" value="0" '
        f'aria-label="{name} in degrees"></label>'
    )


class Playground:
    """HTML for the playground: scene, sliders, readouts and build-time reference values."""

    def __init__(self) -> None:
        self.scene = playground_scene()
        self.cases = reference_cases()

    def to_html(self) -> str:
        meshes = {"outer": "outer", "middle": "middle", "inner": ["inner", "aircraft"]}
        cases = html.escape(json.dumps(self.cases), quote=True)
        return (
            f"<div class=\"rot-playground\" data-meshes='{json.dumps(meshes)}' "
            f'data-cases="{cases}">'
            + self.scene.to_html()
            + '<div class="rot-pg-controls">'
            + _slider("yaw", -180, 180)
            + _slider("pitch", -90, 90)
            + _slider("roll", -180, 180)
            + '<button type="button" class="rot-pg-reset">Level</button></div>'
            + '<p class="rot-pg-angles" aria-live="polite"></p>'
            + '<div class="rot-pg-readouts">'
            + '<div><p class="rot-pg-title">Quaternion (w, x, y, z)</p>'
            + '<pre class="rot-pg-quaternion"></pre></div>'
            + '<div><p class="rot-pg-title">Rotation matrix R</p>'
            + '<pre class="rot-pg-matrix"></pre></div></div>'
            + '<p class="rot-pg-lock" aria-live="polite"></p></div>'
        )

    def _repr_html_(self) -> str:
        return self.to_html()


def lab_playground() -> Any:
    """ipywidgets sliders driving ``rotations`` itself, for JupyterLab (not the static site)."""
    import ipywidgets as widgets
    from IPython.display import display

    out = widgets.Output()

    def show(yaw: float, pitch: float, roll: float) -> None:
        angles = np.radians([yaw, pitch, roll])
        q: NDArray[np.float64] = quaternion_from_euler(angles, "ZYX")
        R = matrix_from_euler(angles, "ZYX")
        with out:
            out.clear_output(wait=True)
            print("quaternion (w, x, y, z):", np.array2string(q, precision=4))
            print("matrix R:\n", np.array2string(R, precision=4, suppress_small=True))
            print(f"angle between outer and inner ring axes: {90 - abs(pitch):.1f} deg")

    controls = widgets.interactive(
        show,
        yaw=widgets.IntSlider(0, -180, 180, description="yaw"),
        pitch=widgets.IntSlider(0, -90, 90, description="pitch"),
        roll=widgets.IntSlider(0, -180, 180, description="roll"),
    )
    display(widgets.VBox([controls, out]))
    return controls
