"""Every row of the conventions card (from rotations.conventions), checked against the code."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import rotations as rt
from rotations import conventions as cv
from rotations import models

ROOT = Path(__file__).resolve().parents[1]
CARD = ROOT / "book" / "conventions.md"
RNG = np.random.default_rng(11)
X, Y, Z = np.eye(3)


def test_the_card_is_generated_from_the_module():
    text = CARD.read_text(encoding="utf-8")
    assert text.count(cv.BEGIN) == 1 and cv.card_table() in text, (
        "book/conventions.md is out of date: run python -m rotations.conventions"
    )


def test_write_card_rewrites_only_the_generated_part(tmp_path):
    card = tmp_path / "card.md"
    card.write_text(f"# Card\n\nFor beginners.\n\n{cv.BEGIN}\nold\n{cv.END}\n\nAfter.\n")
    assert cv.write_card(card) and not cv.write_card(card)
    text = card.read_text()
    assert text.startswith("# Card\n\nFor beginners.\n\n") and text.endswith("\n\nAfter.\n")
    assert cv.card_table() in text
    card.write_text("no markers")
    with pytest.raises(ValueError, match="one generated part"):
        cv.write_card(card)


def _axes():
    assert np.array_equal(np.cross(X, Y), Z)
    # right-handed rotations: a positive quarter turn about z takes x to y, y to z about x...
    for a, b, c in ((X, Y, Z), (Y, Z, X), (Z, X, Y)):
        axis = "xyz"[int(np.argmax(c))]
        assert np.allclose(rt.elementary_matrix(axis, np.pi / 2) @ a, b, atol=1e-15)


def _angles():
    # radians: pi is a half turn, and the quaternion's half angle is cos(theta / 2)
    assert np.allclose(rt.elementary_matrix("x", np.pi), np.diag([1.0, -1.0, -1.0]), atol=1e-15)
    q = rt.quaternion_from_axis_angle(Z, 1.0)
    assert np.isclose(q[0], np.cos(0.5)) and np.isclose(q[3], np.sin(0.5))
    assert np.isclose(rt.quaternion_angle_distance(rt.identity_quaternion(), q), 1.0)


def _vectors():
    q = rt.random_quaternion(5, RNG)
    p = RNG.normal(size=(5, 7, 3))
    out = rt.rotate_vectors(q[:, None], p)
    assert out.shape == (5, 7, 3)
    R = rt.matrix_from_quaternion(q)
    assert np.allclose(out, np.einsum("nij,nkj->nki", R, p), atol=1e-14)  # column vectors


def _active():
    # the points move: R_z(pi/2) maps x to y (a passive convention would map x to -y)
    R = rt.elementary_matrix("z", np.pi / 2)
    assert np.allclose(R @ X, Y, atol=1e-15)
    q = rt.quaternion_from_axis_angle(Z, np.pi / 2)
    assert np.allclose(rt.rotate_vectors(q, X), Y, atol=1e-15)
    # p' = q p q^-1
    qp = rt.quaternion_multiply(rt.quaternion_multiply(q, np.r_[0.0, X]), rt.quaternion_inverse(q))
    assert np.allclose(qp, np.r_[0.0, Y], atol=1e-15)


def _composition():
    q1, q2 = rt.random_quaternion(2, RNG)
    R1, R2 = rt.matrix_from_quaternion(q1), rt.matrix_from_quaternion(q2)
    p = RNG.normal(size=3)
    assert np.allclose((R2 @ R1) @ p, R2 @ (R1 @ p))
    assert np.allclose(rt.matrix_from_quaternion(rt.quaternion_multiply(q2, q1)), R2 @ R1)
    assert np.allclose(rt.rotate_vectors(rt.quaternion_multiply(q2, q1), p),
                       rt.rotate_vectors(q2, rt.rotate_vectors(q1, p)))  # fmt: skip
    assert not np.allclose(R1 @ R2, R2 @ R1)  # the order is not a matter of taste


def _quaternions():
    one, i, j, k = np.eye(4)
    mul = rt.quaternion_multiply
    assert np.array_equal(mul(i, j), k)  # Hamilton: ij = k, not -k
    assert np.array_equal(mul(j, k), i) and np.array_equal(mul(k, i), j)
    for u in (i, j, k):
        assert np.array_equal(mul(u, u), -one)
    assert np.array_equal(mul(mul(i, j), k), -one)
    assert cv.QUATERNION_LAYOUT == ("w", "x", "y", "z")
    assert np.array_equal(rt.identity_quaternion(), one)  # scalar first
    q = rt.quaternion_from_axis_angle(X, 0.5)
    assert np.allclose(q, [np.cos(0.25), np.sin(0.25), 0, 0])
    assert rt.random_quaternion((2, 3), RNG).shape == (2, 3, 4)


HALF_AXES = np.array(
    [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1], [1, -1, 0],
     [-1, 1, 1], [0, -1, 1], [0, 0, -2]], dtype=float,
)  # fmt: skip
UNIT_HALF = HALF_AXES / np.linalg.norm(HALF_AXES, axis=1)[:, None]


def _conversions():
    """Every quaternion_from_* conversion, on random input and on half turns (w = 0)."""
    q_rand = rt.random_quaternion(300, RNG) * np.where(RNG.random((300, 1)) < 0.5, -1.0, 1.0)
    R_rand, R_half = rt.matrix_from_quaternion(q_rand), rt.matrix_from_quaternion(
        np.c_[np.zeros(len(UNIT_HALF)), UNIT_HALF])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rt.GimbalLockWarning)
        e_half = rt.euler_from_matrix(R_half, "ZYX")
    axis, angle = rt.axis_angle_from_quaternion(q_rand)
    return {
        "quaternion_from_axis_angle": [rt.quaternion_from_axis_angle(axis, angle),
                                       rt.quaternion_from_axis_angle(HALF_AXES, np.pi),
                                       rt.quaternion_from_axis_angle(HALF_AXES, -np.pi)],
        "quaternion_from_rotation_vector": [
            rt.quaternion_from_rotation_vector(RNG.normal(size=(300, 3)) * 2),
            rt.quaternion_from_rotation_vector(UNIT_HALF * np.pi),
            rt.quaternion_from_rotation_vector(UNIT_HALF * -3 * np.pi)],
        "quaternion_from_matrix": [rt.quaternion_from_matrix(R_rand),
                                   rt.quaternion_from_matrix(R_half)],
        "quaternion_from_euler": [
            rt.quaternion_from_euler(RNG.uniform(-4, 4, (300, 3)), "ZYX"),
            rt.quaternion_from_euler(e_half, "ZYX"),
            rt.quaternion_from_euler([[np.pi, 0, 0], [0, 0, np.pi], [0, np.pi, 0]], "xyz")],
        "quaternion_from_gibbs": [rt.quaternion_from_gibbs(RNG.normal(size=(300, 3)) * 3)],
        "quaternion_from_mrp": [rt.quaternion_from_mrp(RNG.normal(size=(300, 3))),
                                rt.quaternion_from_mrp(UNIT_HALF)],
        "quaternion_from_two_vectors": [
            rt.quaternion_from_two_vectors(RNG.normal(size=(300, 3)), RNG.normal(size=(300, 3))),
            rt.quaternion_from_two_vectors(HALF_AXES, -HALF_AXES)],
        "quaternion_canonical": [
            rt.quaternion_canonical(q_rand),
            rt.quaternion_canonical(np.c_[np.zeros(len(UNIT_HALF)), UNIT_HALF]),
            rt.quaternion_canonical(np.c_[np.full(len(UNIT_HALF), -0.0), -UNIT_HALF])],
    }


def _double_cover():
    conversions = _conversions()
    # every public conversion to a quaternion is covered
    assert set(conversions) - {"quaternion_canonical"} == {
        n for n in rt.__all__ if n.startswith("quaternion_from_")}
    for name, outputs in conversions.items():
        for q in outputs:
            ok = cv.is_canonical(q)
            assert ok.all(), (name, q[~ok][:3].tolist())
    # the rule as the kernels implement it: w is never -0.0, and a half turn's first non-zero
    # of x, y, z is positive (w >= 0 alone would allow both signs of a half turn)
    half = rt.quaternion_from_matrix(np.diag([-1.0, -1.0, 1.0]))  # exactly w = 0
    assert half[0] == 0 and not np.signbit(half[0]) and half[3] == 1.0
    assert cv.is_canonical(half) and not cv.is_canonical(-half) and -half[0] >= 0
    # q and -q are the same rotation
    q = rt.random_quaternion(50, RNG)
    assert np.allclose(rt.matrix_from_quaternion(-q), rt.matrix_from_quaternion(q), atol=1e-15)
    # the algebra keeps its sign: a product of canonical quaternions can have w < 0
    p = rt.quaternion_from_axis_angle(Z, 2.5)
    assert cv.is_canonical(p) and rt.quaternion_multiply(p, p)[0] < 0


def _euler():
    a = RNG.uniform(-np.pi, np.pi, (100, 3))
    Rz, Ry, Rx = (rt.elementary_matrix(ax, a[:, k]) for k, ax in enumerate("zyx"))
    R = rt.matrix_from_euler(a, "ZYX")
    assert np.allclose(R, Rz @ Ry @ Rx, atol=1e-14)  # yaw, pitch, roll in letter order
    _, names, ext, ext_names = cv.EULER_EXAMPLE
    order = [names.index(n) for n in ext_names]
    assert np.allclose(rt.matrix_from_euler(a[:, order], ext), R, atol=1e-14)
    # intrinsic turns about the moving axes: yaw, then pitch about the yawed y axis
    Rb = rt.elementary_matrix("z", a[:, 0])
    y_body = Rb @ Y
    pitch = rt.matrix_from_axis_angle(y_body, a[:, 1])
    assert np.allclose(pitch @ Rb, rt.matrix_from_euler(a * [1, 1, 0], "ZYX"), atol=1e-14)
    for bad in ("ZYx", "zz", "ZZY", "abc"):
        with pytest.raises(ValueError, match="uppercase"):
            rt.matrix_from_euler(a[0], bad)


def _aircraft():
    assert cv.AIRCRAFT_BODY_AXES == {
        "x": "forward, out of the nose", "y": "out of the left wing", "z": "up, along the fin"}
    v = models.aircraft(length=2.0).vertices
    spans = np.ptp(v, axis=0)
    assert spans[0] == pytest.approx(2.0) and spans[1] > spans[2]  # long along x, wide along y
    tail, nose = v[v[:, 0] < -0.6], v[v[:, 0] > 0.6]
    assert tail[:, 2].max() > nose[:, 2].max() + 0.1  # the fin, at the tail, sticks up (+z)
    # the nose is the pointed end: the cross-section shrinks towards +x
    front, back = v[v[:, 0] > 0.9], v[(v[:, 0] < -0.8) & (v[:, 0] > -0.9)]
    assert np.ptp(front[:, 2]) < np.ptp(back[:, 2])
    # the wings are symmetric about the x-z plane, so "left" is +y by the right-hand rule:
    # with x forward and z up, y = z x x points to the pilot's left
    assert np.allclose(np.cross(Z, X), Y) and abs(v[:, 1].max() + v[:, 1].min()) < 0.05 * spans[1]
    # yaw turns the nose about z, pitch about y (nose down for positive pitch), roll about x
    nose_dir = X
    assert np.allclose(rt.matrix_from_euler([np.pi / 2, 0, 0], "ZYX") @ nose_dir, Y, atol=1e-15)
    assert np.allclose(rt.matrix_from_euler([0, np.pi / 2, 0], "ZYX") @ nose_dir, -Z, atol=1e-15)
    assert np.allclose(rt.matrix_from_euler([0, 0, np.pi / 2], "ZYX") @ nose_dir, X, atol=1e-15)


def _matrices():
    q = rt.random_quaternion((4, 2), RNG)
    R = rt.matrix_from_quaternion(q)
    assert R.shape == (4, 2, 3, 3)
    for k, e in enumerate(np.eye(3)):
        assert np.allclose(R[..., :, k], rt.rotate_vectors(q, e), atol=1e-15)
    assert rt.is_rotation_matrix(R).all()


CHECKS = {
    "axes": _axes,
    "angles": _angles,
    "vectors": _vectors,
    "active": _active,
    "composition": _composition,
    "quaternions": _quaternions,
    "double-cover": _double_cover,
    "euler": _euler,
    "aircraft": _aircraft,
    "matrices": _matrices,
}


def test_every_row_has_a_check():
    assert [c.key for c in cv.CARD] == list(CHECKS)


@pytest.mark.parametrize("row", cv.CARD, ids=[c.key for c in cv.CARD])
def test_row_holds_in_the_code(row):
    CHECKS[row.key]()


def test_is_canonical_is_the_rule():
    q = np.array([[0.5, -0.5, 0.5, 0.5], [0, 0, 1, 0], [0, 0, 0, -1], [-0.0, 1, 0, 0],
                  [0, 0, -0.0, 1], [-0.1, 1, 0, 0], [0, 0, 0, 0]])  # fmt: skip
    assert cv.is_canonical(q).tolist() == [True, True, False, False, True, False, False]
    assert cv.is_canonical(rt.quaternion_canonical(q[:-1])).all()
