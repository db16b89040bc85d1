"""One builder for the book's scenes of several posed aircraft side by side.

Several chapters show the same idea: a few aircraft in a row, each turned frame by frame along
its own path of orientations, so the reader can compare where they go. :func:`side_by_side_scene`
builds that scene from the paths alone.

Conventions: unit quaternions scalar-first ``(w, x, y, z)`` (Hamilton), active, applied to the
aircraft's body coordinates (nose +x, left wing +y, up +z) about its own centre, which then sits
at its place in the row: ``p' = R(q) p + offset``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import matrix_from_quaternion
from ..models import aircraft, to_pyvista
from ..scenes import Scene
from ..splines import make_continuous
from ._style import AXIS_COLORS


def row_offsets(count: int, step: ArrayLike) -> NDArray[np.float64]:
    """Places of ``count`` objects in a row centred on the origin, ``step`` apart, shape (count, 3).

    The first object sits at ``-(count - 1) / 2 * step``, the last at ``+(count - 1) / 2 * step``.
    """
    s = np.asarray(step, dtype=float)
    if s.shape != (3,):
        raise ValueError(f"step must have shape (3,), got {s.shape}")
    if count < 1:
        raise ValueError(f"count must be at least 1, got {count}")
    return (np.arange(count) - (count - 1) / 2)[:, None] * s


def side_by_side_scene(
    runs: Mapping[str, ArrayLike],
    colors: Mapping[str, Any],
    step: ArrayLike,
    *,
    alt: str,
    caption: str,
    length: float = 2.0,
    height: int = 380,
    view_direction: tuple[float, float, float] | None = None,
    fps: float = 16.0,
    labels: Sequence[str] | None = None,
    world_axes: tuple[float, ArrayLike] | None = None,
    trail: ArrayLike | None = None,
    carried: Mapping[str, tuple[Any, Any]] | None = None,
    body_axes: float | None = None,
) -> Scene:
    """Aircraft in a row, each posed frame by frame by its own path of unit quaternions.

    Parameters
    ----------
    runs : mapping of str to array_like, shape (F, 4)
        Per aircraft (its mesh name), its orientation at every frame as unit quaternions
        ``(w, x, y, z)``; every aircraft the same F. Signs are made continuous along each path
        (:func:`rotations.splines.make_continuous`), so no frame jumps from ``q`` to ``-q``.
    colors : mapping of str to color
        Per aircraft, its colour (a name or 3 floats in [0, 1]).
    step : array_like, shape (3,)
        From one aircraft's place to the next one's, in world coordinates; the row is centred
        on the origin (:func:`row_offsets`).
    alt, caption : str
        Text alternative and caption of the scene.
    length : float
        Length of each aircraft, nose to tail.
    height : int
        Height of the viewer in CSS pixels.
    view_direction : tuple of 3 floats, optional
        Direction from the scene's centre towards the camera; the viewer's default if omitted.
    fps : float
        Frames per second when the reader presses Play.
    labels : sequence of str, optional
        One caption per frame, shown beside the slider.
    world_axes : tuple (float, array_like of shape (3,)), optional
        Length and origin of the world x, y, z arrows, added after the aircraft.
    trail : array_like, shape (3,), optional
        A point in body coordinates (the nose tip, say) whose path each aircraft leaves as a
        trail of its colour (lines named ``"<name>:trail"``).
    carried : mapping of str to (pyvista mesh, color), optional
        Meshes in body coordinates that every aircraft carries, named ``"<name>:<key>"``.
    body_axes : float, optional
        Length of body axes carried by each aircraft (lines named ``"<name>:x"`` and so on).

    Returns
    -------
    scene : rotations.scenes.Scene
        The animated scene; the poses are ``(w, x, y, z, tx, ty, tz)`` per aircraft.
    """
    names = list(runs)
    missing = [name for name in names if name not in colors]
    if missing:
        raise ValueError(f"colors needs an entry for every run, missing {missing}")
    paths = {name: make_continuous(runs[name]) for name in names}
    counts = {len(path) for path in paths.values()}
    if len(counts) != 1 or any(path.ndim != 2 for path in paths.values()):
        shapes = {name: path.shape for name, path in paths.items()}
        raise ValueError(f"runs must all have shape (F, 4) with one F, got {shapes}")
    (n_frames,) = counts
    extra = {} if view_direction is None else {"view_direction": view_direction}
    scene = Scene(alt=alt, caption=caption, height=height, **extra)
    plane = to_pyvista(aircraft(length))
    frame_segments = np.column_stack([np.arange(n_frames - 1), np.arange(1, n_frames)])
    axis_points = np.vstack([np.zeros(3), (body_axes or 0.0) * np.eye(3)])
    poses = {}
    for name, offset in zip(names, row_offsets(len(names), step), strict=True):
        quats = paths[name]
        pose = np.concatenate([quats, np.broadcast_to(offset, (n_frames, 3))], axis=1)
        scene.add_mesh(plane, name=name, color=colors[name])
        poses[name] = pose
        for key, (mesh, color) in (carried or {}).items():
            scene.add_mesh(mesh, name=f"{name}:{key}", color=color)
            poses[f"{name}:{key}"] = pose
        if trail is not None:
            path = matrix_from_quaternion(quats) @ np.asarray(trail, dtype=float) + offset
            scene.add_lines(path, frame_segments, name=f"{name}:trail", color=colors[name])
        if body_axes is not None:
            for k, axis in enumerate("xyz"):
                line = f"{name}:{axis}"
                scene.add_lines(
                    axis_points[[0, k + 1]], np.array([[0, 1]]), name=line, color=AXIS_COLORS[axis]
                )
                poses[line] = pose
    if world_axes is not None:
        axes_length, axes_origin = world_axes
        scene.add_axes(axes_length, origin=axes_origin)
    scene.animate(poses, fps=fps, labels=None if labels is None else list(labels))
    return scene
