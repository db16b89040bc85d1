"""rotations.affine: translation, scale, pivots, 4x4 homogeneous matrices, mesh centres."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import rotations as rt
from rotations import affine as tr
from rotations import models

coords = st.floats(-10, 10, allow_nan=False)
point = st.tuples(coords, coords, coords).map(np.array)
factor = st.floats(0.1, 5, allow_nan=False) | st.floats(-5, -0.1, allow_nan=False)


def test_translate_broadcasts_and_matches_the_essay_example():
    box = models.cube(2.0)
    moved = tr.translate(box.vertices, (1, 2, 3))
    assert moved.shape == (8, 3)
    assert np.allclose(moved - box.vertices, [1, 2, 3])
    per_point = tr.translate(box.vertices, np.arange(24.0).reshape(8, 3))
    assert np.allclose(per_point, box.vertices + np.arange(24.0).reshape(8, 3))


@given(point, st.tuples(factor, factor, factor).map(np.array), point)
def test_scale_about_a_pivot_fixes_the_pivot(p, s, c):
    assert np.allclose(tr.scale(c, s, about=c), c)
    assert np.allclose(tr.scale(p, s, about=c), s * (p - c) + c)
    assert np.allclose(tr.scale(p, s), np.diag(s) @ p)


def test_uniform_scale_is_a_number_and_about_origin_moves_the_centre():
    box = tr.translate(models.cube(1.0).vertices, (2.0, 0.0, 0.0))
    assert np.allclose(tr.scale(box, 3.0), 3.0 * box)
    assert np.allclose(tr.centroid(tr.scale(box, 3.0)), (6.0, 0.0, 0.0))
    assert np.allclose(tr.centroid(tr.scale(box, 3.0, about=(2, 0, 0))), (2.0, 0.0, 0.0))


@given(point, point)
def test_rotate_about_fixes_the_pivot_and_keeps_distances_to_it(p, c):
    R = rt.random_rotation_matrix(rng=np.random.default_rng(7))
    out = tr.rotate_about(p, R, c)
    assert np.allclose(tr.rotate_about(c, R, c), c)
    assert np.isclose(np.linalg.norm(out - c), np.linalg.norm(p - c))
    assert np.allclose(out, R @ p + (np.eye(3) - R) @ c)


def test_rotate_about_batches():
    rng = np.random.default_rng(3)
    R = rt.random_rotation_matrix(5, rng)
    p, c = rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    out = tr.rotate_about(p, R, c)
    for k in range(5):
        assert np.allclose(out[k], R[k] @ (p[k] - c[k]) + c[k])
    # one rotation for many points
    pts = rng.normal(size=(10, 3))
    assert np.allclose(tr.rotate_about(pts, R[0], c[0]), (pts - c[0]) @ R[0].T + c[0])


def test_homogeneous_matrix_layout_and_order():
    rng = np.random.default_rng(11)
    R, t, s = rt.random_rotation_matrix(rng=rng), rng.normal(size=3), np.array([2.0, 3.0, 0.5])
    H = tr.homogeneous_matrix(R, t, s)
    assert H.shape == (4, 4)
    assert np.allclose(H[:3, :3], R @ np.diag(s))
    assert np.allclose(H[:3, 3], t) and np.allclose(H[3], [0, 0, 0, 1])
    p = rng.normal(size=(20, 3))
    assert np.allclose(tr.apply_homogeneous(H, p), (s * p) @ R.T + t)
    assert np.allclose(tr.homogeneous_matrix(), np.eye(4))
    assert np.allclose(tr.homogeneous_matrix(s=2.0)[:3, :3], 2 * np.eye(3))


def test_homogeneous_composition_is_the_matrix_product():
    rng = np.random.default_rng(5)
    n = 50
    R1, R2 = rt.random_rotation_matrix(n, rng), rt.random_rotation_matrix(n, rng)
    t1, t2 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    H1, H2 = tr.homogeneous_matrix(R1, t1), tr.homogeneous_matrix(R2, t2)
    assert H1.shape == (n, 4, 4)
    p = rng.normal(size=(n, 3))
    step = tr.apply_homogeneous(H2, tr.apply_homogeneous(H1, p))
    assert np.allclose(tr.apply_homogeneous(H2 @ H1, p), step, atol=1e-12)
    # pivot form: T(c) R T(-c)
    c = rng.normal(size=(n, 3))
    T = tr.homogeneous_matrix
    assert np.allclose(
        tr.apply_homogeneous(T(t=c) @ T(R1) @ T(t=-c), p), tr.rotate_about(p, R1, c), atol=1e-12
    )


def test_apply_homogeneous_divides_by_w_and_rejects_infinity():
    H = np.diag([1.0, 1.0, 1.0, 2.0])
    assert np.allclose(tr.apply_homogeneous(H, [2.0, 4.0, 6.0]), [1.0, 2.0, 3.0])
    P = np.eye(4)
    P[3] = [0, 0, 1, 0]  # w = z: the origin's plane goes to infinity
    with pytest.raises(ValueError, match="infinity"):
        tr.apply_homogeneous(P, [1.0, 1.0, 0.0])


def test_centroid_and_centre_of_mass():
    cube = models.cube(2.0)
    off = tr.translate(cube.vertices, (1.0, 2.0, 3.0))
    assert np.allclose(tr.centroid(off), (1, 2, 3))
    for kind in ("surface", "solid"):
        assert np.allclose(tr.centre_of_mass(off, cube.faces, kind), (1, 2, 3))
    # An icosphere pushed off centre: the solid centre moves with it.
    s = models.icosphere(2)
    assert np.allclose(tr.centre_of_mass(s.vertices + 5.0, s.faces, "solid"), (5, 5, 5), atol=1e-12)
    # A single triangle: area-weighted centroid is the mean of its corners.
    tri = np.array([[0.0, 0, 0], [3, 0, 0], [0, 3, 0]])
    assert np.allclose(tr.centre_of_mass(tri, [(0, 1, 2)]), (1, 1, 0))


def test_vertex_mean_differs_from_area_centroid_for_uneven_meshes():
    # A square split into one big triangle and many slivers near one corner: vertex mean is
    # pulled towards the crowded corner, the area-weighted centroid is not.
    verts = [(0.0, 0, 0), (1.0, 0, 0), (1.0, 1, 0), (0.0, 1, 0)]
    verts += [(0.9 + 0.01 * k, 0.9, 0.0) for k in range(5)]
    faces = [(0, 1, 2), (0, 2, 3)]
    assert np.allclose(tr.centre_of_mass(np.array(verts), faces), (0.5, 0.5, 0))
    assert tr.centroid(np.array(verts))[0] > 0.6


def test_triangulate_fans_polygons():
    tri = tr.triangulate([(0, 1, 2, 3), (4, 5, 6)])
    assert tri.tolist() == [[0, 1, 2], [0, 2, 3], [4, 5, 6]]


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (
            lambda: tr.translate(np.zeros((4, 2)), (1, 2, 3)),
            r"points: points must have trailing shape \(3,\), got shape \(4, 2\)",
        ),
        (
            lambda: tr.translate(np.zeros((4, 3)), (1, 2)),
            r"t: translation must have trailing shape \(3,\), got shape \(2,\)",
        ),
        (
            lambda: tr.translate(np.zeros((4, 3)), np.zeros((5, 3))),
            r"points has leading shape \(4,\), t has leading shape \(5,\)",
        ),
        (
            lambda: tr.translate([[np.nan, 0, 0]], (1, 2, 3)),
            r"must contain only finite numbers, got nan",
        ),
        (lambda: tr.scale(np.zeros((4, 3)), (1, 2)), "factors must be a number"),
        (
            lambda: tr.scale(np.zeros((4, 3)), 2.0, about=(0, 0)),
            r"about: pivot must have trailing shape \(3,\), got shape \(2,\)",
        ),
        (
            lambda: tr.rotate_about(np.zeros(3), np.eye(4), np.zeros(3)),
            r"R: matrix must have trailing shape \(3, 3\), got shape \(4, 4\)",
        ),
        (lambda: tr.homogeneous_matrix(s=(1, 2)), "s must be a number"),
        (
            lambda: tr.apply_homogeneous(np.eye(3), np.zeros(3)),
            r"H: homogeneous matrix must have trailing shape \(4, 4\), got shape \(3, 3\)",
        ),
        (lambda: tr.centroid(np.zeros((0, 3))), "V >= 1"),
        (lambda: tr.centre_of_mass(np.zeros((3, 3)), [(0, 1)]), "at least 3"),
        (lambda: tr.centre_of_mass(np.eye(3), [(0, 1, 7)]), "indices"),
        (lambda: tr.centre_of_mass(np.eye(3), [(0, 1, 2)], "volume"), "kind"),
        (
            lambda: tr.centre_of_mass(np.zeros((3, 3)), [(0, 1, 2)]),
            "must have a non-zero area, got a total area of 0.0",
        ),
        (
            lambda: tr.translate("abc", (1, 2, 3)),
            "points: points must be a real numeric array_like",
        ),
    ],
)
def test_bad_input_is_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()
