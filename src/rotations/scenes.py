"""3D scenes for the book: built from pyvista meshes, shown turnable in the page.

A :class:`Scene` holds triangle meshes and line sets in world coordinates and, optionally, a
keyframed pose per mesh. It renders two ways from the same data:

* :meth:`Scene.screenshot` renders off screen with pyvista (VTK), for static figures;
* :meth:`Scene.to_html` writes a ``<div class="rot-scene">`` that the book's one shared WebGL
  viewer (``rotviewer.js``, package data: see ``rotations._web``) draws and lets the reader
  turn with the mouse, so a scene carries only its own data (base64 float32 vertices and
  uint32 indices), not a viewer.

Conventions: right-handed, z up, poses as unit quaternions ``(w, x, y, z)`` (Hamilton) applied
about the origin followed by a translation, ``p' = R(q) p + t``.

pyvista is imported lazily, so ``import rotations`` needs numpy alone.
"""

from __future__ import annotations

import base64
import html
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import quaternion_from_matrix, rotate_vectors
from ._web import figure_html, frame_controls

#: The package script (``rotations._web``) that draws scenes in the page.
VIEWER_SCRIPT = "rotviewer.js"
_FOV = 0.6  # vertical field of view of the viewer, radians; pyvista is set to match


def _color(color: Any) -> list[float]:
    if isinstance(color, str):
        import pyvista as pv

        return [float(c) for c in pv.Color(color).float_rgb]
    rgb = np.asarray(color, dtype=float)
    if rgb.shape != (3,) or np.any((rgb < 0) | (rgb > 1)):
        raise ValueError(f"color must be a name or 3 floats in [0, 1], got {color!r}")
    return [float(c) for c in rgb]


def _b64(array: NDArray) -> str:
    return base64.b64encode(np.ascontiguousarray(array).tobytes()).decode("ascii")


@dataclass
class _Item:
    name: str
    points: NDArray[np.float32]
    indices: NDArray[np.uint32]
    kind: str  # "triangles" or "lines"
    color: list[float]
    opacity: float


@dataclass
class Scene:
    """A 3D scene of meshes and lines for the book's viewer.

    Parameters
    ----------
    alt : str
        Text alternative describing the scene, for readers who cannot see it.
    caption : str
        Caption shown under the scene (HTML allowed).
    height : int
        Height of the viewer in CSS pixels.
    view_direction : array_like, shape (3,)
        Direction from the scene's centre towards the camera, in world coordinates.
    background : array_like, shape (3,)
        RGB background in [0, 1].
    """

    alt: str
    caption: str = ""
    height: int = 360
    view_direction: tuple[float, float, float] = (1.4, -2.0, 1.1)
    background: tuple[float, float, float] = (1.0, 1.0, 1.0)
    items: list[_Item] = field(default_factory=list)
    poses: dict[str, NDArray[np.float32]] = field(default_factory=dict)
    morphs: dict[str, NDArray[np.float32]] = field(default_factory=dict)
    fps: float = 20.0
    frame_labels: list[str] | None = None

    def __post_init__(self) -> None:
        if not self.alt.strip():
            raise ValueError("a scene needs alt text describing it, got an empty string")

    # ---- building ----
    def _name(self, name: str | None, prefix: str) -> str:
        if name is None:
            name = f"{prefix}{len(self.items)}"
        if any(item.name == name for item in self.items):
            raise ValueError(f"mesh name {name!r} is already used in this scene")
        return name

    def add_mesh(
        self,
        mesh: Any,
        *,
        name: str | None = None,
        color: Any = "lightsteelblue",
        opacity: float = 1.0,
        edges: bool = False,
        edge_color: Any = "black",
    ) -> str:
        """Add the surface of a pyvista dataset, triangulated; return its name."""
        surface = mesh.extract_surface(algorithm="dataset_surface").triangulate().clean()
        faces = np.asarray(surface.faces).reshape(-1, 4)[:, 1:]
        name = self._name(name, "mesh")
        self.items.append(
            _Item(
                name,
                np.asarray(surface.points, dtype=np.float32),
                faces.astype(np.uint32).ravel(),
                "triangles",
                _color(color),
                float(opacity),
            )
        )
        if edges:
            self.add_wireframe(mesh, name=f"{name}:edges", color=edge_color)
        return name

    def add_wireframe(self, mesh: Any, *, name: str | None = None, color: Any = "black") -> str:
        """Add every edge of a pyvista dataset as a line set; return its name."""
        lines = mesh.extract_all_edges()
        segments = np.asarray(lines.lines).reshape(-1, 3)[:, 1:]
        return self.add_lines(lines.points, segments, name=name, color=color)

    def add_lines(
        self,
        points: ArrayLike,
        segments: ArrayLike,
        *,
        name: str | None = None,
        color: Any = "black",
    ) -> str:
        """Add line segments ``segments[k] = (i, j)`` joining ``points[i]`` and ``points[j]``."""
        pts = np.asarray(points, dtype=np.float64)
        seg = np.asarray(segments)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ValueError(f"points must have shape (n, 3), got {pts.shape}")
        if seg.ndim != 2 or seg.shape[1] != 2:
            raise ValueError(f"segments must have shape (m, 2), got {seg.shape}")
        if seg.size and (seg.min() < 0 or seg.max() >= len(pts)):
            raise ValueError(
                f"segment indices must lie in [0, {len(pts)}), got {seg.min()}..{seg.max()}"
            )
        name = self._name(name, "lines")
        self.items.append(
            _Item(
                name,
                pts.astype(np.float32),
                seg.astype(np.uint32).ravel(),
                "lines",
                _color(color),
                1.0,
            )
        )
        return name

    def add_axes(
        self, length: float = 1.0, *, name: str = "axes", origin: ArrayLike = (0, 0, 0)
    ) -> list[str]:
        """Add x, y, z axes as red, green and blue arrows (shaft and cone)."""
        import pyvista as pv

        o = np.asarray(origin, dtype=float)
        names = []
        for axis, color in zip(np.eye(3), ("#d62728", "#2ca02c", "#1f77b4"), strict=True):
            arrow = pv.Arrow(
                start=o,
                direction=axis,
                tip_length=0.18,
                tip_radius=0.05,
                shaft_radius=0.015,
                scale=length,
            )
            names.append(
                self.add_mesh(arrow, name=f"{name}:{'xyz'[int(np.argmax(axis))]}", color=color)
            )
        return names

    def animate(
        self,
        poses: dict[str, ArrayLike],
        *,
        vertices: dict[str, ArrayLike] | None = None,
        fps: float = 20.0,
        labels: list[str] | None = None,
    ) -> None:
        """Give meshes a pose per frame, and optionally new vertex positions per frame.

        Parameters
        ----------
        poses : dict of str to array_like, shape (F, 4) or (F, 7)
            Per mesh, unit quaternions ``(w, x, y, z)`` or quaternion and translation
            ``(w, x, y, z, tx, ty, tz)``, one row per frame; every mesh the same F.
        vertices : dict of str to array_like, shape (F, V, 3), optional
            Per mesh, its V vertices at every frame (a mesh that bends, like a belt), in the
            mesh's own frame before its pose; the triangles stay the same.
        fps : float
            Frames per second when the reader presses Play.
        labels : list of str, optional
            One caption per frame, shown beside the slider.
        """
        counts = set()
        sizes = {item.name: len(item.points) for item in self.items}
        for mesh_name, verts in (vertices or {}).items():
            if mesh_name not in sizes:
                raise ValueError(f"no mesh named {mesh_name!r} in the scene")
            arr = np.asarray(verts, dtype=np.float64)
            if arr.ndim != 3 or arr.shape[1:] != (sizes[mesh_name], 3):
                raise ValueError(
                    f"vertices[{mesh_name!r}] must have shape (F, {sizes[mesh_name]}, 3), "
                    f"got {arr.shape}"
                )
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"vertices[{mesh_name!r}] must be finite")
            counts.add(len(arr))
            self.morphs[mesh_name] = arr.astype(np.float32)
        for mesh_name, pose in poses.items():
            if mesh_name not in sizes:
                raise ValueError(f"no mesh named {mesh_name!r} in the scene")
            arr = np.asarray(pose, dtype=np.float64)
            if arr.ndim != 2 or arr.shape[1] not in (4, 7):
                raise ValueError(
                    f"poses[{mesh_name!r}] must have shape (F, 4) or (F, 7), got {arr.shape}"
                )
            if arr.shape[1] == 4:
                arr = np.concatenate([arr, np.zeros((len(arr), 3))], axis=1)
            norms = np.linalg.norm(arr[:, :4], axis=1)
            if not np.all(np.isfinite(arr)) or np.any(norms == 0):
                raise ValueError(f"poses[{mesh_name!r}] needs finite, non-zero quaternions")
            arr[:, :4] /= norms[:, None]
            counts.add(len(arr))
            self.poses[mesh_name] = arr.astype(np.float32)
        if len(counts) != 1:
            raise ValueError(f"every mesh needs the same number of frames, got {sorted(counts)}")
        (count,) = counts
        if labels is not None and len(labels) != count:
            raise ValueError(f"labels needs one entry per frame ({count}), got {len(labels)}")
        self.fps = float(fps)
        self.frame_labels = labels

    # ---- geometry of a frame ----
    @property
    def frame_count(self) -> int:
        animated = [*self.poses.values(), *self.morphs.values()]
        return len(animated[0]) if animated else 1

    def world_points(self, name: str, frame: int = 0) -> NDArray[np.float64]:
        """Vertices of mesh ``name`` in world coordinates at ``frame``."""
        item = next((i for i in self.items if i.name == name), None)
        if item is None:
            raise ValueError(f"no mesh named {name!r}")
        pts = item.points.astype(np.float64)
        if name in self.morphs:
            pts = self.morphs[name][frame].astype(np.float64)
        if name in self.poses:
            pose = self.poses[name][frame].astype(np.float64)
            pts = rotate_vectors(pose[:4], pts) + pose[4:]
        return pts

    def _bounds(self) -> tuple[NDArray[np.float64], float]:
        every = np.concatenate(
            [self.world_points(i.name, f) for i in self.items for f in range(self.frame_count)]
        )
        centre = 0.5 * (every.min(axis=0) + every.max(axis=0))
        radius = float(np.linalg.norm(every - centre, axis=1).max()) or 1.0
        return centre, radius

    def _camera(self) -> dict[str, Any]:
        centre, radius = self._bounds()
        back = np.asarray(self.view_direction, dtype=float)
        back /= np.linalg.norm(back)
        right = np.cross([0.0, 0.0, 1.0], back)
        right /= np.linalg.norm(right)
        up = np.cross(back, right)
        world_to_camera = np.stack([right, up, back])  # rows: camera axes in world coordinates
        distance = 1.08 * radius / np.sin(_FOV / 2)
        return {
            "center": centre.tolist(),
            "distance": float(distance),
            "orientation": quaternion_from_matrix(world_to_camera).tolist(),
            "radius": radius,
            "position": (centre + distance * back).tolist(),
        }

    # ---- output ----
    def to_json(self) -> dict[str, Any]:
        camera = self._camera()
        data: dict[str, Any] = {
            "meshes": [
                {
                    "name": i.name,
                    "kind": i.kind,
                    "color": i.color,
                    "opacity": i.opacity,
                    "positions": _b64(i.points),
                    "indices": _b64(i.indices),
                }
                for i in self.items
            ],
            "camera": {k: camera[k] for k in ("center", "distance", "orientation")},
            "radius": camera["radius"],
            "background": list(self.background),
        }
        if self.poses or self.morphs:
            data["frames"] = {
                "count": self.frame_count,
                "fps": self.fps,
                "poses": {name: _b64(pose) for name, pose in self.poses.items()},
                "vertices": {name: _b64(v) for name, v in self.morphs.items()},
            }
            if self.frame_labels:
                data["frames"]["labels"] = self.frame_labels
        return data

    def still(self, *, width: int = 560, quality: int = 60) -> str:
        """The scene's first frame as a small WebP data URI, rendered off screen.

        The page shows it where the live viewer cannot run (no JavaScript, no WebGL 2) and
        until the viewer is set up; ``width`` CSS pixels wide at the viewer's aspect.
        """
        import io

        from PIL import Image

        if width < 16:
            raise ValueError(f"width must be at least 16 pixels, got {width}")
        image = self.screenshot(0, window_size=(int(width), int(self.height)))
        buffer = io.BytesIO()
        Image.fromarray(image).save(buffer, format="WEBP", quality=int(quality), method=6)
        return "data:image/webp;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")

    def to_html(self, *, inline_viewer: bool | None = None, still: bool = True) -> str:
        """HTML for the book's viewer; inlines the viewer outside the book build (JupyterLab).

        With ``still`` (the default) the figure carries a picture of the scene rendered at
        build time, shown without JavaScript or WebGL 2 and until the viewer is set up.
        """
        alt = html.escape(self.alt, quote=True)
        controls = [
            '<button type="button" class="rot-zoom-in" aria-label="Zoom in">+</button>',
            '<button type="button" class="rot-zoom-out" aria-label="Zoom out">\u2212</button>',
            '<button type="button" class="rot-reset">Reset view</button>',
        ]
        if self.poses or self.morphs:
            controls = [*frame_controls(self.frame_count, self.frame_labels), *controls]
        picture = (
            f'<img class="rot-scene-still" src="{self.still()}" alt="{alt}" '
            f'width="560" height="{int(self.height)}">'
            if still
            else ""
        )
        return figure_html(
            "rot-scene",
            style=f"--rot-height:{int(self.height)}px",
            content=[
                picture,
                f'<canvas role="img" aria-label="{alt}" tabindex="0"></canvas>',
                '<p class="rot-scene-note">A still picture of a 3D scene; with JavaScript and '
                "WebGL 2 the reader can turn it.</p>",
            ],
            controls=[
                *controls,
                '<span class="rot-hint">Drag, or two fingers on a touch screen, or arrow keys '
                "to turn; Ctrl + wheel, + and \u2212 keys or buttons to zoom; 0 or double-click "
                "to reset.</span>"
                '<span class="rot-zoom-hint" role="status" hidden>Ctrl + wheel zooms the scene.'
                "</span>",
            ],
            data=self.to_json(),
            caption=self.caption,
            script=VIEWER_SCRIPT,
            inline=inline_viewer,
        )

    def _repr_html_(self) -> str:
        return self.to_html()

    def screenshot(
        self, frame: int = 0, *, window_size: tuple[int, int] = (640, 400), path: str | None = None
    ) -> NDArray[np.uint8]:
        """Render one frame off screen with pyvista; return the RGB image (and save it)."""
        import pyvista as pv

        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
        plotter = pv.Plotter(off_screen=True, window_size=list(window_size))
        plotter.set_background(self.background)
        for item in self.items:
            pts = self.world_points(item.name, frame)
            idx = item.indices.reshape(-1, 3 if item.kind == "triangles" else 2)
            cells = np.hstack([np.full((len(idx), 1), idx.shape[1]), idx]).ravel()
            if item.kind == "triangles":
                mesh = pv.PolyData(pts, faces=cells)
                plotter.add_mesh(mesh, color=item.color, opacity=item.opacity, smooth_shading=False)
            else:
                mesh = pv.PolyData(pts, lines=cells)
                plotter.add_mesh(mesh, color=item.color, line_width=1.5)
        camera = self._camera()
        plotter.camera.position = camera["position"]
        plotter.camera.focal_point = camera["center"]
        plotter.camera.up = (0.0, 0.0, 1.0)
        plotter.camera.view_angle = float(np.degrees(_FOV))
        image = plotter.screenshot(path, return_img=True)
        plotter.close()
        return np.asarray(image)
