"""Translation, scale, rotation about a pivot and 4x4 homogeneous matrices, on vertex arrays.

Everything acts on arrays of points of shape ``(..., 3)``, one array operation for all the
points at once, and broadcasts over leading batch dimensions. Only numpy is needed.

Conventions: right-handed axes, column vectors, active transformations ``p' = R p + t``. A
homogeneous matrix built by :func:`homogeneous_matrix` applies its parts in the order
scale, then rotate, then translate: ``p' = R (s * p) + t``.

Two meanings of "centre" are offered for a mesh, because they differ: :func:`centroid` is the
plain mean of the vertices (it depends on where the modeller put the vertices), while
:func:`centre_of_mass` is the area-weighted centroid of the surface (a thin shell of uniform
density) or, for a closed surface, the centroid of the enclosed solid.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validation import as_float_array, broadcast_leads, parse_choice

__all__ = [
    "apply_homogeneous",
    "centre_of_mass",
    "centroid",
    "homogeneous_matrix",
    "rotate_about",
    "scale",
    "translate",
    "triangulate",
]


def _numbers(name: str, value: ArrayLike, what: str) -> NDArray[np.float64]:
    return as_float_array(value, name, (), what)


def _points(name: str, value: ArrayLike, what: str = "points") -> NDArray[np.float64]:
    return as_float_array(value, name, (3,), what)


def _matrices(name: str, value: ArrayLike) -> NDArray[np.float64]:
    return as_float_array(value, name, (3, 3), "matrix")


def _broadcast(*arrays: tuple[str, NDArray[np.float64], int]) -> None:
    """Raise the package's ValueError naming each input's batch shape if they do not broadcast."""
    broadcast_leads([a.shape[: a.ndim - core] for _, a, core in arrays], [n for n, _, _ in arrays])


def translate(points: ArrayLike, t: ArrayLike) -> NDArray[np.float64]:
    """Move points along a vector: ``p' = p + t``.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points (for a mesh, its vertex array).
    t : array_like, shape (..., 3)
        Translation vector(s), broadcast against ``points``.

    Returns
    -------
    ndarray, shape (..., 3)
        The translated points.
    """
    p, tv = _points("points", points), _points("t", t, "translation")
    _broadcast(("points", p, 1), ("t", tv, 1))
    return p + tv


def scale(
    points: ArrayLike, factors: ArrayLike, about: ArrayLike | None = None
) -> NDArray[np.float64]:
    """Scale points by factors along x, y and z about a pivot: ``p' = s * (p - c) + c``.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points to scale.
    factors : float or array_like, shape (..., 3)
        One factor for a uniform scale, or one per axis ``(s_x, s_y, s_z)``.
    about : array_like, shape (..., 3), optional
        The pivot ``c``, the one point that does not move. Default: the origin, which is what
        multiplying the coordinates by the factors does.

    Returns
    -------
    ndarray, shape (..., 3)
        The scaled points.
    """
    p = _points("points", points)
    s = _numbers("factors", factors, "scale factors")
    if s.ndim > 0 and s.shape[-1] not in (1, 3):
        raise ValueError(
            f"factors must be a number or have shape (..., 3) or (..., 1), got shape {s.shape}"
        )
    c = np.zeros(3) if about is None else _points("about", about, "pivot")
    _broadcast(("points", p, 1), ("factors", s, 1 if s.ndim else 0), ("about", c, 1))
    return s * (p - c) + c


def rotate_about(points: ArrayLike, R: ArrayLike, pivot: ArrayLike) -> NDArray[np.float64]:
    """Rotate points by ``R`` about a pivot ``c``: ``p' = R (p - c) + c``.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points to rotate.
    R : array_like, shape (..., 3, 3)
        Rotation matrix (any 3x3 matrix is accepted and applied the same way).
    pivot : array_like, shape (..., 3)
        The fixed point ``c``; the origin gives the plain rotation ``R p``.

    Returns
    -------
    ndarray, shape (..., 3)
        The rotated points.
    """
    p, M, c = _points("points", points), _matrices("R", R), _points("pivot", pivot, "pivot")
    _broadcast(("points", p, 1), ("R", M, 2), ("pivot", c, 1))
    return np.einsum("...ij,...j->...i", M, p - c) + c


def homogeneous_matrix(
    R: ArrayLike | None = None, t: ArrayLike | None = None, s: ArrayLike | None = None
) -> NDArray[np.float64]:
    """The 4x4 matrix of ``p -> R (s * p) + t``: scale, then rotate, then translate.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3), optional
        Rotation (or any linear part). Default: the identity.
    t : array_like, shape (..., 3), optional
        Translation. Default: zero.
    s : float or array_like, shape (..., 3), optional
        Scale factors, uniform or per axis. Default: one.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        ``[[R @ diag(s), t], [0, 0, 0, 1]]``, broadcast over the batch shapes of the inputs.
    """
    M = np.eye(3) if R is None else _matrices("R", R)
    tv = np.zeros(3) if t is None else _points("t", t, "translation")
    sv = np.ones(3) if s is None else _numbers("s", s, "scale factors")
    if sv.ndim == 0:
        sv = np.full(3, float(sv))
    elif sv.shape[-1] != 3:
        raise ValueError(f"s must be a number or have shape (..., 3), got shape {sv.shape}")
    _broadcast(("R", M, 2), ("t", tv, 1), ("s", sv, 1))
    linear = M * sv[..., None, :]  # R @ diag(s): column j of R times s_j
    batch = np.broadcast_shapes(linear.shape[:-2], tv.shape[:-1])
    H = np.zeros((*batch, 4, 4))
    H[..., :3, :3] = linear
    H[..., :3, 3] = tv
    H[..., 3, 3] = 1.0
    return H


def apply_homogeneous(H: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
    """Apply 4x4 homogeneous matrices to points: ``(x, y, z, 1) -> H (x, y, z, 1)``.

    The result is divided by its fourth coordinate ``w``, which is 1 for every affine ``H``
    (bottom row ``(0, 0, 0, 1)``), so projective matrices work too.

    Parameters
    ----------
    H : array_like, shape (..., 4, 4)
        Homogeneous matrices.
    points : array_like, shape (..., 3)
        Points, broadcast against the batch shape of ``H``.

    Returns
    -------
    ndarray, shape (..., 3)
        The transformed points.

    Raises
    ------
    ValueError
        On bad shapes, non-finite input, or a point sent to infinity (``w = 0``).
    """
    M = as_float_array(H, "H", (4, 4), "homogeneous matrix")
    p = _points("points", points)
    _broadcast(("H", M, 2), ("points", p, 1))
    out = np.einsum("...ij,...j->...i", M[..., :, :3], p) + M[..., :, 3]
    w = out[..., 3:]
    if np.any(w == 0):
        idx = tuple(int(i) for i in np.argwhere(w[..., 0] == 0)[0])
        raise ValueError(
            "H must keep every point finite (homogeneous coordinate w != 0), got w = 0 "
            f"for the point at batch index {idx}: H sends it to infinity"
        )
    return out[..., :3] / w


def centroid(vertices: ArrayLike) -> NDArray[np.float64]:
    """The mean of a mesh's vertices (not its centre of mass; see :func:`centre_of_mass`).

    Parameters
    ----------
    vertices : array_like, shape (..., V, 3)

    Returns
    -------
    ndarray, shape (..., 3)
    """
    v = _points("vertices", vertices, "vertices")
    if v.ndim < 2 or v.shape[-2] == 0:
        raise ValueError(f"vertices must have shape (..., V, 3) with V >= 1, got {v.shape}")
    return v.mean(axis=-2)


def triangulate(faces: Sequence[Sequence[int]] | ArrayLike) -> NDArray[np.int64]:
    """Split polygon faces into triangles by fans from each face's first vertex.

    Parameters
    ----------
    faces : sequence of sequences of int, or array_like, shape (F, k)
        Vertex indices of each face (three or more each; the faces may differ in size).

    Returns
    -------
    ndarray, shape (T, 3)
        Triangles; a face with ``k`` vertices gives ``k - 2``. Exact for convex planar faces.
    """
    triangles = []
    for face in faces:
        f = [int(i) for i in face]
        if len(f) < 3:
            raise ValueError(f"each face needs at least 3 vertices, got {f}")
        triangles += [(f[0], f[k], f[k + 1]) for k in range(1, len(f) - 1)]
    if not triangles:
        raise ValueError("faces must hold at least one face, got none")
    return np.asarray(triangles, dtype=np.int64)


def centre_of_mass(
    vertices: ArrayLike,
    faces: Sequence[Sequence[int]] | ArrayLike,
    kind: Literal["surface", "solid"] = "surface",
) -> NDArray[np.float64]:
    """Centre of mass of a mesh: of its surface as a uniform shell, or of the solid it bounds.

    ``kind="surface"`` weights each triangle's centroid ``(a + b + c) / 3`` by its area; it
    works for any mesh, open or closed. ``kind="solid"`` weights the centroid of each signed
    tetrahedron ``(0, a, b, c)`` by its signed volume ``a . (b x c) / 6``; that is the centre of
    a uniform solid only when the faces close up and are consistently oriented.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
    faces : sequence of sequences of int, or array_like, shape (F, k)
        Polygon faces (triangulated by :func:`triangulate`).
    kind : {"surface", "solid"}

    Returns
    -------
    ndarray, shape (3,)
    """
    parse_choice(kind, "kind", ("surface", "solid"))
    v = _points("vertices", vertices, "vertices")
    if v.ndim != 2:
        raise ValueError(f"vertices must have shape (V, 3), got {v.shape}")
    tri = triangulate(faces)
    if tri.min() < 0 or tri.max() >= len(v):
        raise ValueError(f"face indices must lie in [0, {len(v)}), got {tri.min()}..{tri.max()}")
    a, b, c = v[tri[:, 0]], v[tri[:, 1]], v[tri[:, 2]]
    if kind == "surface":
        weight = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
        centres = (a + b + c) / 3
    else:  # "solid"
        weight = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6
        centres = (a + b + c) / 4
    total = weight.sum()
    if abs(total) <= 1e-300:
        what = "area" if kind == "surface" else "volume"
        raise ValueError(
            f"the mesh must have a non-zero {what}, got a total {what} of {float(total)!r}"
        )
    return (weight[:, None] * centres).sum(axis=0) / total
