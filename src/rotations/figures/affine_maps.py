"""Figures, animations and scenes for the chapter on transformations.

Affine maps against a bend, scale about the origin against scale about a pivot, the order of
two operations, the 4x4 block product, and rotation about the origin against rotation in place.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from .. import elementary_matrix, quaternion_from_matrix
from ..affine import centre_of_mass, rotate_about, scale, translate
from ..animation import animate_figure
from ..models import Mesh, aircraft, cube, to_pyvista
from ..scenes import Scene
from ._style import new_figure

BLUE, ORANGE, GREY = "#4c72b0", "#dd8452", "0.6"


def _scene_mesh(mesh: Mesh, reduction: float = 0.5):
    """The mesh as pyvista data, decimated for a scene so that the page stays light."""
    return to_pyvista(mesh).decimate_pro(reduction, preserve_topology=True)


# ---- what transforming the vertices does to the edges --------------------------------------


def bar() -> Mesh:
    """A 3 x 0.6 x 0.6 box: the cube scaled non-uniformly, 8 vertices and 12 edges."""
    box = cube(1.0)
    return Mesh(scale(box.vertices, (3.0, 0.6, 0.6)), box.edges, box.faces)


def bend(points: NDArray, radius: float = 1.2) -> NDArray[np.float64]:
    """Bend points round the y axis: x becomes arc length on a circle of ``radius``.

    ``(x, y, z) -> ((radius - z) sin(x / radius), y, radius - (radius - z) cos(x / radius))``.
    Not affine: straight lines along x become circular arcs.
    """
    p = np.asarray(points, dtype=float)
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    r = radius - z
    return np.stack([r * np.sin(x / radius), y, radius - r * np.cos(x / radius)], axis=-1)


def shear_rotate(points: NDArray) -> NDArray[np.float64]:
    """An affine map: a shear in x-z, a turn of 0.3 rad about y, and a shift."""
    A = elementary_matrix("y", -0.3) @ np.array([[1.0, 0, 0.8], [0, 1, 0], [0, 0, 1]])
    return np.asarray(points, dtype=float) @ A.T + np.array([0.0, 0.0, 0.4])


def edge_samples(mesh: Mesh, n: int = 41) -> NDArray[np.float64]:
    """Points along every edge, shape (E, n, 3): the straight segments of the wireframe."""
    s = np.linspace(0.0, 1.0, n)[None, :, None]
    a, b = mesh.vertices[mesh.edges[:, 0]][:, None], mesh.vertices[mesh.edges[:, 1]][:, None]
    return (1 - s) * a + s * b


def vertex_only_gap(mesh: Mesh, f: Callable[[NDArray], NDArray]) -> float:
    """Largest distance between ``f`` applied to the edges and the straight segments joining
    ``f`` of the vertices: zero exactly when transforming the vertices is enough."""
    true = f(edge_samples(mesh))
    ends = f(mesh.vertices)
    straight = edge_samples(Mesh(ends, mesh.edges, mesh.faces))
    return float(np.linalg.norm(true - straight, axis=-1).max())


def _side(ax, segments: NDArray, **style) -> None:
    """Draw polylines ``(E, n, 3)`` seen along -y (x to the right, z up)."""
    for seg in segments:
        ax.plot(seg[:, 0], seg[:, 2], **style)


def bend_figure():
    """Three panels: the bar; an affine map of it; the bend, vertices only against the truth."""
    box = bar()
    edges = edge_samples(box)
    fig = new_figure(7.6, 2.7)
    axes = fig.subplots(1, 3, sharey=True)
    _side(axes[0], edges, color="k", lw=1.2)
    axes[0].set_title("the bar", fontsize=10)
    for ax, f, name in ((axes[1], shear_rotate, "affine map"), (axes[2], bend, "bend")):
        ends = f(box.vertices)
        straight = edge_samples(Mesh(ends, box.edges, box.faces))
        _side(ax, f(edges), color=BLUE, lw=2.2)
        _side(ax, straight, color=ORANGE, lw=1.2, ls="--")
        ax.plot(ends[:, 0], ends[:, 2], "o", color=ORANGE, ms=3)
        ax.set_title(name, fontsize=10)
    axes[2].plot([], [], color=BLUE, lw=2.2, label="map applied to every point")
    axes[2].plot([], [], color=ORANGE, lw=1.2, ls="--", label="map applied to vertices only")
    fig.legend(loc="outside lower center", ncols=2, fontsize=8, frameon=False)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xlabel("x")
        ax.grid(True, color="0.92")
    axes[0].set_ylabel("z")
    return fig


# ---- scale about the origin or about a pivot -----------------------------------------------


def _top(ax, mesh: Mesh, points: NDArray, color: str, lw: float = 0.25, label: str = "") -> None:
    from matplotlib.collections import LineCollection

    segs = points[mesh.edges][:, :, :2]
    ax.add_collection(LineCollection(segs, colors=color, linewidths=lw, label=label))


def _finish_top(ax, lim: tuple[float, float, float, float]) -> None:
    ax.plot(0, 0, "k+", ms=10, mew=1.5)
    ax.annotate("origin", (0, 0), (-34, -14), textcoords="offset points", fontsize=8)
    ax.set_xlim(lim[0], lim[1])
    ax.set_ylim(lim[2], lim[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.grid(True, color="0.92")


def scale_about_figure(centre: tuple[float, float, float] = (1.6, 0.9, 0.0), factor=2.0):
    """Top view: an aircraft away from the origin scaled by multiplying its coordinates (about
    the origin) and about its own centre of mass."""
    plane = aircraft(length=1.0)
    c = np.asarray(centre, dtype=float)
    start = translate(plane.vertices, c)
    com = centre_of_mass(start, plane.faces)
    about_origin = scale(start, factor)
    about_centre = scale(start, factor, about=com)
    fig = new_figure(5.2, 3.6)
    ax = fig.add_subplot()
    _top(ax, plane, about_origin, BLUE)
    _top(ax, plane, about_centre, ORANGE)
    _top(ax, plane, start, "k", 0.35)
    for p, color, label in (
        (com, "k", "original"),
        (scale(com, factor), BLUE, f"scaled by {factor:g} about the origin"),
        (com, ORANGE, f"scaled by {factor:g} about its centre of mass"),
    ):
        ax.plot(*p[:2], "o", color=color, ms=4, label=label)
    ax.annotate(
        "",
        scale(com, factor)[:2],
        com[:2],
        arrowprops={"arrowstyle": "->", "color": BLUE, "lw": 1.2},
    )
    ax.legend(fontsize=8, loc="upper left")
    _finish_top(ax, (-0.4, 4.4, -0.5, 2.8))
    return fig


# ---- order of operations -------------------------------------------------------------------


def order_figure(
    factor: float = 2.0,
    angle: float = np.pi / 2,
    t: tuple[float, float, float] = (1.5, 0.0, 0.0),
):
    """Two top views: scale and translate in both orders; rotate and translate in both orders."""
    plane = aircraft(length=1.0)
    p = plane.vertices
    tv = np.asarray(t, dtype=float)
    R = elementary_matrix("z", angle)
    cases = [
        (
            "scale and translate",
            translate(scale(p, factor), tv),
            scale(translate(p, tv), factor),
            f"scale ×{factor:g}, then translate",
            f"translate, then scale ×{factor:g}",
            (-1.2, 4.4, -1.6, 1.6),
        ),
        (
            "rotate and translate",
            translate(p @ R.T, tv),
            translate(p, tv) @ R.T,
            "rotate, then translate",
            "translate, then rotate",
            (-1.2, 2.4, -0.9, 2.2),
        ),
    ]
    fig = new_figure(7.6, 3.4)
    axes = fig.subplots(1, 2)
    for ax, (title, first, second, l1, l2, lim) in zip(axes, cases, strict=True):
        _top(ax, plane, p, "k", 0.35)
        _top(ax, plane, first, BLUE, 0.3)
        _top(ax, plane, second, ORANGE, 0.3)
        ax.plot([], [], color="k", label="original")
        ax.plot([], [], color=BLUE, label=l1)
        ax.plot([], [], color=ORANGE, label=l2)
        ax.legend(fontsize=7, loc="upper left")
        ax.set_title(title, fontsize=10)
        _finish_top(ax, lim)
    return fig


def _ramps(n_frames: int) -> tuple[NDArray, NDArray]:
    half = n_frames // 2
    first = np.concatenate([np.linspace(0, 1, half), np.ones(n_frames - half)])
    second = np.concatenate([np.zeros(half), np.linspace(0, 1, n_frames - half)])
    return first, second


def order_scene(
    angle: float = np.pi / 2,
    t: tuple[float, float, float] = (2.4, 0.0, 0.0),
    lift: float = 0.45,
    n_frames: int = 40,
) -> Scene:
    """Rotate-then-translate (blue) against translate-then-rotate (orange), animated.

    The orange aircraft is lifted by ``lift`` along z so the two do not overlap; the rotation is
    about z, which leaves that lift alone.
    """
    plane = aircraft(length=1.6)
    tv = np.asarray(t, dtype=float)
    scene = Scene(
        alt="Two aircraft start at the origin. The blue one turns a quarter turn in place and "
        "then slides along x; the orange one slides along x first and then swings a quarter "
        "turn round the origin, ending on the y axis.",
        caption="The same rotation and translation in two orders. Blue: rotate, then translate. "
        "Orange (lifted slightly): translate, then rotate, which swings it round the origin. "
        "Press Play; drag to turn.",
        height=380,
        view_direction=(0.9, -1.6, 1.6),
    )
    scene.add_mesh(_scene_mesh(plane), name="rotate-first", color=BLUE)
    lifted = Mesh(plane.vertices + np.array([0.0, 0.0, lift]), plane.edges, plane.faces)
    scene.add_mesh(_scene_mesh(lifted), name="translate-first", color=ORANGE)
    scene.add_axes(0.8)
    a, b = _ramps(n_frames)
    blue_R = elementary_matrix("z", angle * a)
    blue = np.concatenate([quaternion_from_matrix(blue_R), b[:, None] * tv], axis=1)
    orange_R = elementary_matrix("z", angle * b)
    orange_t = np.einsum("fij,fj->fi", orange_R, a[:, None] * tv)
    orange = np.concatenate([quaternion_from_matrix(orange_R), orange_t], axis=1)
    labels = [f"step 1 of 2, {100 * x:.0f}%" for x in a[: n_frames // 2]]
    labels += [f"step 2 of 2, {100 * y:.0f}%" for y in b[n_frames // 2 :]]
    scene.animate({"rotate-first": blue, "translate-first": orange}, fps=14, labels=labels)
    return scene


# ---- homogeneous coordinates: the block product --------------------------------------------


def homogeneous_blocks():
    """Symbolic 4x4 block matrices ``H_k = [[A_k, t_k], [0, 1]]`` and their product.

    Display glue for the chapter (sympy's block algebra, not a derivation of the package).

    Returns
    -------
    tuple
        ``(H1, H2, product)`` as sympy block matrices, ``product = H2 H1`` collapsed.
    """
    import sympy as sp

    def block(k: int):
        A, t = sp.MatrixSymbol(f"A_{k}", 3, 3), sp.MatrixSymbol(f"t_{k}", 3, 1)
        return sp.BlockMatrix([[A, t], [sp.ZeroMatrix(1, 3), sp.Identity(1)]])

    H1, H2 = block(1), block(2)
    return H1, H2, sp.block_collapse(H2 * H1)


# ---- rotation about the origin against rotation about a pivot ------------------------------


def pivot_animation(centre: tuple[float, float, float] = (1.8, 0.0, 0.0), n_frames: int = 30):
    """Two top views animated together: turning about the origin, and about the centre of mass."""
    plane = aircraft(length=1.2)
    start = translate(plane.vertices, centre)
    com = centre_of_mass(start, plane.faces)
    thetas = np.linspace(0, 2 * np.pi, n_frames + 1)[:-1]
    fig = new_figure(6.6, 3.3)
    axes = fig.subplots(1, 2)
    pivots = (
        (r"about the origin, $\mathbf{c} = \mathbf{0}$", np.zeros(3), BLUE),
        (r"about its centre of mass $\mathbf{c}$", com, ORANGE),
    )

    from matplotlib.collections import PolyCollection

    triangles = np.asarray(plane.faces)
    moving, paths = [], []
    for ax, (title, pivot, color) in zip(axes, pivots, strict=True):
        ax.add_collection(PolyCollection(start[triangles][:, :, :2], facecolors="0.85",
                                         linewidths=0))  # fmt: skip
        lines = PolyCollection(start[triangles][:, :, :2], facecolors=color, linewidths=0)
        ax.add_collection(lines)
        moving.append(lines)
        paths.append(ax.plot([], [], "-", color=color, lw=1)[0])
        ax.plot(*pivot[:2], "x", color="k", ms=7, mew=1.5)
        ax.set_title(f"{title}\n" + r"$\mathbf{p}' = R(\mathbf{p}-\mathbf{c})+\mathbf{c}$",
                     fontsize=9)  # fmt: skip
        _finish_top(ax, (-2.7, 2.7, -2.7, 2.7))

    def update(i: int) -> None:
        R = elementary_matrix("z", thetas[i])
        for lines, path, (_, pivot, _) in zip(moving, paths, pivots, strict=True):
            lines.set_verts(rotate_about(start, R, pivot)[triangles][:, :, :2])
            trace = rotate_about(com, elementary_matrix("z", thetas[: i + 1]), pivot)
            path.set_data(trace[:, 0], trace[:, 1])

    return animate_figure(
        fig,
        update,
        n_frames,
        alt="Left: an aircraft placed to the right of the origin swings round the origin on a "
        "circle as it turns. Right: the same aircraft turns in place about its centre of mass.",
        caption="One rotation about z, two pivots. Left, the pivot is the origin "
        "(<b>c</b> = 0): the aircraft swings round it and its centre of mass traces a circle. "
        "Right, the pivot is its centre of mass: it turns in place. A cross marks the pivot.",
        labels=[f"θ = {np.degrees(t):.0f}°" for t in thetas],
        dpi=72,
    )


def pivot_scene(
    centre: tuple[float, float, float] = (2.0, 0.0, 0.0),
    lift: float = 0.8,
    length: float = 1.4,
    n_frames: int = 48,
) -> Scene:
    """Blue swings round the origin; orange, lifted above it, turns about its centre of mass.

    The aircraft of ``length`` is moved by ``centre`` (blue) and ``centre + (0, 0, lift)``
    (orange); the orange pivot is the centre of mass of the full mesh, before decimation.
    """
    plane = aircraft(length=length)
    c = np.asarray(centre, dtype=float)
    blue_pts = translate(plane.vertices, c)
    orange_pts = translate(plane.vertices, c + np.array([0.0, 0.0, lift]))
    com = centre_of_mass(orange_pts, plane.faces)
    scene = Scene(
        alt="Two aircraft to the right of the origin, one above the other. As the animation plays "
        "the lower, blue one circles round the vertical axis through the origin while the upper, "
        "orange one spins in place about its own centre.",
        caption="Blue: rotated about the origin, it swings round the z axis. Orange: rotated by "
        "the same angles about its centre of mass, it turns in place. Press Play; drag to turn.",
        height=380,
        view_direction=(0.5, -1.8, 1.3),
    )
    blue, orange = (_scene_mesh(Mesh(p, plane.edges, plane.faces)) for p in (blue_pts, orange_pts))
    scene.add_mesh(blue, name="origin", color=BLUE)
    scene.add_mesh(orange, name="pivot", color=ORANGE)
    scene.add_axes(0.8)
    thetas = np.linspace(0, 2 * np.pi, n_frames)
    R = elementary_matrix("z", thetas)
    q = quaternion_from_matrix(R)
    shift = com - np.einsum("fij,j->fi", R, com)  # R (p - c) + c = R p + (c - R c)
    scene.animate(
        {
            "origin": np.concatenate([q, np.zeros((n_frames, 3))], axis=1),
            "pivot": np.concatenate([q, shift], axis=1),
        },
        fps=16,
        labels=[f"θ = {np.degrees(t):.0f}°" for t in thetas],
    )
    return scene
