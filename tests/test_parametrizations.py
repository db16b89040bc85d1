"""Gibbs vectors, modified Rodrigues parameters (MRPs) and the Cayley transform.

MRPs against scipy's ``as_mrp``/``from_mrp``; Gibbs vectors from first principles
(``tan(θ/2)`` times the axis); round trips; behaviour at and near each singular set.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotations as rt
from rotations.testing import assert_same_rotation

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation

N = 300


def _signed_random(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    q = rt.random_quaternion(n, rng)
    return q * np.where(rng.random(n) < 0.5, -1.0, 1.0)[:, None] * rng.uniform(0.1, 10, (n, 1))


def _axes(n: int, seed: int) -> np.ndarray:
    u = np.random.default_rng(seed).normal(size=(n, 3))
    return u / np.linalg.norm(u, axis=1, keepdims=True)


def _skew(g: np.ndarray) -> np.ndarray:
    S = np.zeros((*g.shape[:-1], 3, 3))
    S[..., 0, 1], S[..., 0, 2], S[..., 1, 2] = -g[..., 2], g[..., 1], -g[..., 0]
    return S - np.swapaxes(S, -1, -2)


# --- MRPs against scipy ------------------------------------------------------------------------


def test_mrp_matches_scipy_as_mrp_for_random_signs_and_norms() -> None:
    q = _signed_random(N, 1)
    ours = rt.mrp_from_quaternion(q)
    theirs = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_mrp()
    assert np.abs(ours - theirs).max() < 1e-14
    assert (np.linalg.norm(ours, axis=1) <= 1 + 1e-15).all()


def test_quaternion_from_mrp_matches_scipy_from_mrp_inside_and_in_the_shadow_set() -> None:
    rng = np.random.default_rng(2)
    p = rng.normal(size=(N, 3)) * rng.choice([0.1, 1.0, 10.0, 1e3], (N, 1))
    assert (np.linalg.norm(p, axis=1) > 1).sum() > N // 4  # the shadow set is exercised
    ours = rt.quaternion_from_mrp(p)
    theirs = Rotation.from_mrp(p).as_quat()[:, [3, 0, 1, 2]]
    assert_same_rotation(ours, theirs, atol=1e-14)
    assert (ours[:, 0] >= 0).all()  # the canonical representative
    np.testing.assert_allclose(np.linalg.norm(ours, axis=1), 1.0, atol=1e-15)


def test_mrp_is_tan_quarter_angle_times_axis() -> None:
    axis, angle = _axes(N, 3), np.random.default_rng(3).uniform(0, np.pi, N)
    p = rt.mrp_from_quaternion(rt.quaternion_from_axis_angle(axis, angle))
    np.testing.assert_allclose(p, np.tan(angle / 4)[:, None] * axis, rtol=1e-13, atol=1e-15)


def test_mrp_round_trip_and_shape() -> None:
    q = _signed_random(24, 4).reshape(2, 3, 4, 4)
    p = rt.mrp_from_quaternion(q)
    assert p.shape == (2, 3, 4, 3)
    back = rt.quaternion_from_mrp(p)
    assert back.shape == q.shape
    assert_same_rotation(back.reshape(-1, 4), q.reshape(-1, 4), atol=1e-15)
    np.testing.assert_allclose(
        back, rt.quaternion_canonical(rt.quaternion_normalize(q)), atol=1e-15
    )


# --- the shadow set and the full turn ----------------------------------------------------------


def test_shadow_is_the_same_rotation_from_minus_q() -> None:
    q = rt.quaternion_canonical(rt.random_quaternion(N, np.random.default_rng(5)))
    p = rt.mrp_from_quaternion(q)
    shadow = rt.mrp_shadow(p)
    # the shadow is p = v / (1 + w) evaluated at -q
    np.testing.assert_allclose(shadow, -q[:, 1:] / (1 - q[:, 0])[:, None], rtol=1e-12)
    assert (np.linalg.norm(shadow, axis=1) >= 1 - 1e-15).all()
    assert_same_rotation(rt.quaternion_from_mrp(shadow), q, atol=1e-15)
    np.testing.assert_allclose(rt.mrp_shadow(shadow), p, rtol=1e-14, atol=1e-16)  # an involution


def test_mrp_near_the_full_turn_grows_like_the_quarter_angle_tangent() -> None:
    # approaching q = -1 (a full turn) along the continuous branch, p = v / (1 + w) blows up;
    # the canonical MRP of the same rotation stays at the identity's p = 0.
    u = np.array([0.0, 0.6, 0.8])
    for d in (1e-1, 1e-3, 1e-5):
        a = 2 * np.pi - d  # the continuous branch, w = cos(pi - d/2) < 0 (not canonical)
        q = np.concatenate([[np.cos(a / 2)], np.sin(a / 2) * u])
        raw = q[1:] / (1 + q[0])  # 1 + w = d^2/8 to leading order: cancellation, hence rtol
        np.testing.assert_allclose(np.linalg.norm(raw), np.tan((2 * np.pi - d) / 4), rtol=1e-4)
        assert np.linalg.norm(raw) > 3.9 / d
        p = rt.mrp_from_quaternion(q)
        assert np.linalg.norm(p) < d  # the same rotation, close to the identity
        np.testing.assert_allclose(rt.mrp_shadow(p), raw, rtol=1e-4)


def test_mrp_at_the_half_turn_is_on_the_unit_sphere_with_a_fixed_sign() -> None:
    u = _axes(50, 6)
    q = np.concatenate([np.zeros((50, 1)), u], axis=1)
    p_plus, p_minus = rt.mrp_from_quaternion(q), rt.mrp_from_quaternion(-q)
    np.testing.assert_array_equal(p_plus, p_minus)  # q and -q: one answer even at w = 0
    np.testing.assert_allclose(np.linalg.norm(p_plus, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(rt.mrp_shadow(p_plus), -p_plus, atol=1e-15)
    assert_same_rotation(rt.quaternion_from_mrp(p_plus), q, atol=1e-15)


def test_quaternion_from_huge_mrp_is_near_the_identity_without_overflow() -> None:
    p = np.array([[3e200, -4e200, 0.0], [1e-300, 0, 0], [0.0, 0, 0]])
    q = rt.quaternion_from_mrp(p)
    assert np.isfinite(q).all()
    np.testing.assert_allclose(q[0], [1, -2 * 0.6 / 5e200, 2 * 0.8 / 5e200, 0], rtol=1e-12)
    np.testing.assert_array_equal(q[2], [1, 0, 0, 0])


def test_mrp_shadow_refuses_the_identity_with_a_clear_message() -> None:
    with pytest.raises(ValueError, match=r"shadow .*infinite for p = 0.*got p = \[0.0, 0.0, 0.0\]"):
        rt.mrp_shadow([[0.1, 0, 0], [0.0, 0, 0]])
    with pytest.raises(ValueError, match="flattened index 0"):
        rt.mrp_shadow([1e-310, 0, 0])  # the shadow overflows
    with pytest.raises(ValueError, match="MRP vector must have trailing shape"):
        rt.mrp_shadow([1.0, 2.0])
    with pytest.raises(ValueError, match="finite"):
        rt.quaternion_from_mrp([np.inf, 0, 0])


# --- Gibbs vectors ---------------------------------------------------------------------------


def test_gibbs_from_first_principles_tan_half_angle_times_axis() -> None:
    rng = np.random.default_rng(7)
    axis, angle = _axes(N, 7), rng.uniform(-np.pi + 1e-3, np.pi - 1e-3, N)
    q = rt.quaternion_from_axis_angle(axis, angle) * rng.choice([-2.0, 0.5, 3.0], (N, 1))
    g = rt.gibbs_from_quaternion(q)
    np.testing.assert_allclose(g, np.tan(angle / 2)[:, None] * axis, rtol=1e-12, atol=1e-15)


def test_gibbs_vector_is_the_axis_the_matrix_fixes_and_the_cayley_vector() -> None:
    q = _signed_random(N, 8)
    g = rt.gibbs_from_quaternion(q)
    R = rt.matrix_from_quaternion(q)
    Rg = np.einsum("nij,nj->ni", R, g)
    np.testing.assert_allclose(Rg, g, rtol=1e-12, atol=1e-12 * np.abs(g).max())  # R g = g
    # and from the matrix: g = vee(R - R^T) / (1 + trace R), i.e. sin/(1 + cos) = tan(θ/2)
    vee = np.stack([R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]], 1)
    tr = np.trace(R, axis1=1, axis2=2)
    ok = tr > -0.9  # away from the half turn, where this ratio is ill-conditioned
    np.testing.assert_allclose(g[ok], vee[ok] / (1 + tr[ok])[:, None], rtol=1e-12, atol=1e-14)


def test_gibbs_round_trip_canonical_and_large_vectors() -> None:
    q = _signed_random(N, 9)
    back = rt.quaternion_from_gibbs(rt.gibbs_from_quaternion(q))
    np.testing.assert_allclose(
        back, rt.quaternion_canonical(rt.quaternion_normalize(q)), atol=1e-14
    )
    assert (back[:, 0] > 0).all()
    huge = rt.quaternion_from_gibbs([[0, 3e300, 4e300]])
    np.testing.assert_allclose(huge, [[1 / 5e300, 0, 0.6, 0.8]], rtol=1e-14)
    np.testing.assert_array_equal(rt.quaternion_from_gibbs(np.zeros((2, 3))), [[1, 0, 0, 0]] * 2)


def test_gibbs_near_the_half_turn_grows_like_the_half_angle_tangent() -> None:
    u = np.array([0.48, 0.6, 0.64])
    for d in (1e-3, 1e-6, 1e-9, 1e-12):
        g = rt.gibbs_from_quaternion(rt.quaternion_from_axis_angle(u, np.pi - d))
        np.testing.assert_allclose(g, np.tan((np.pi - d) / 2) * u / np.linalg.norm(u), rtol=1e-4)
        assert np.linalg.norm(g) > 1.9 / d


def test_gibbs_at_the_half_turn_raises_naming_what_came() -> None:
    half = [[1.0, 0, 0, 0], [0.0, 0, 0.6, 0.8]]
    with pytest.raises(ValueError, match=r"half turn.*got w = 0\.0.*index 1"):
        rt.gibbs_from_quaternion(half)
    # a half turn as float64 computes it, cos(pi/2) = 6e-17, is refused too
    with pytest.raises(ValueError, match="half turn"):
        rt.gibbs_from_quaternion(rt.quaternion_from_axis_angle([1, 2, 3], np.pi))
    with pytest.raises(ValueError, match="finite"):
        rt.quaternion_from_gibbs([np.inf, 0, 0])
    with pytest.raises(ValueError, match="non-zero"):
        rt.gibbs_from_quaternion([0.0, 0, 0, 0])
    with pytest.raises(ValueError, match="Gibbs vector must have trailing shape"):
        rt.quaternion_from_gibbs(np.zeros((2, 4)))


def test_gibbs_composition_formula_in_this_books_convention() -> None:
    # R(g) = R(g1) R(g2) (g2 acts first, Hamilton product q1 q2) gives
    # g = (g1 + g2 + g1 x g2) / (1 - g1 . g2): a plus sign in front of the cross product.
    q1, q2 = _signed_random(N, 10), _signed_random(N, 11)
    g1, g2 = rt.gibbs_from_quaternion(q1), rt.gibbs_from_quaternion(q2)
    g12 = rt.gibbs_from_quaternion(rt.quaternion_multiply(q1, q2))
    den = 1 - np.einsum("ni,ni->n", g1, g2)
    plus = (g1 + g2 + np.cross(g1, g2)) / den[:, None]
    minus = (g1 + g2 - np.cross(g1, g2)) / den[:, None]
    scale = 1 + np.linalg.norm(g12, axis=1) ** 2
    assert (np.linalg.norm(plus - g12, axis=1) / scale).max() < 1e-10
    assert (np.linalg.norm(minus - g12, axis=1) / scale).min() > 1e-6  # the other sign is wrong


# --- the Cayley transform --------------------------------------------------------------------


def test_cayley_matches_the_linear_algebra_definition_and_is_a_rotation() -> None:
    rng = np.random.default_rng(12)
    g = rng.normal(size=(N, 3)) * rng.choice([0.01, 1.0, 30.0], (N, 1))
    S = _skew(g)
    R = rt.matrix_from_cayley(S)
    eye = np.eye(3)
    np.testing.assert_allclose(R, np.linalg.solve(eye - S, eye + S), atol=1e-13)
    np.testing.assert_allclose(R, (eye + S) @ np.linalg.inv(eye - S), atol=1e-13)  # commute
    np.testing.assert_allclose(
        np.swapaxes(R, -1, -2) @ R, np.broadcast_to(eye, R.shape), atol=1e-14
    )
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-14)
    assert rt.is_rotation_matrix(R).all()


def test_cayley_vector_is_the_gibbs_vector_with_factor_one() -> None:
    q = _signed_random(N, 13)
    g = rt.gibbs_from_quaternion(q)
    R = rt.matrix_from_cayley(_skew(g))
    np.testing.assert_allclose(R, rt.matrix_from_quaternion(q), atol=1e-13)
    # S / 2 in place of S would give a different rotation
    assert np.abs(rt.matrix_from_cayley(_skew(g / 2)) - R).max() > 0.1


def test_cayley_round_trip_both_ways() -> None:
    R = rt.random_rotation_matrix(N, np.random.default_rng(14))
    S = rt.cayley_from_matrix(R)
    np.testing.assert_array_equal(S, -np.swapaxes(S, -1, -2))  # exactly skew
    g = rt.gibbs_from_quaternion(rt.quaternion_from_matrix(R))
    ok = np.linalg.norm(g, axis=1) < 30  # the inverse amplifies by about |g|^2 near a half turn
    np.testing.assert_allclose(S[ok], _skew(g[ok]), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(rt.matrix_from_cayley(S), R, atol=1e-12)
    g2 = np.random.default_rng(15).normal(size=(N, 3))
    np.testing.assert_allclose(
        rt.cayley_from_matrix(rt.matrix_from_cayley(_skew(g2))), _skew(g2), rtol=1e-12, atol=1e-12
    )
    assert rt.matrix_from_cayley(np.zeros((2, 5, 3, 3))).shape == (2, 5, 3, 3)


def test_cayley_at_and_near_the_half_turn() -> None:
    with pytest.raises(ValueError, match=r"half turn.*R \+ I is singular.*got trace\(R\) = -1\.0"):
        rt.cayley_from_matrix(np.diag([1.0, -1.0, -1.0]))
    for u in _axes(20, 16):
        with pytest.raises(ValueError, match="half turn"):
            rt.cayley_from_matrix(rt.matrix_from_axis_angle(u, np.pi))
    # close to the half turn the result is finite and large, |g| = tan((π - d)/2) ~ 2/d
    S = rt.cayley_from_matrix(rt.matrix_from_axis_angle([0, 0, 1], np.pi - 1e-4))
    np.testing.assert_allclose(S[1, 0], np.tan((np.pi - 1e-4) / 2), rtol=1e-8)


def test_cayley_bad_input_raises_naming_what_came() -> None:
    with pytest.raises(ValueError, match=r"skew-symmetric.*max\|S \+ S\^T\| = 2"):
        rt.matrix_from_cayley(np.eye(3))
    with pytest.raises(ValueError, match="must be a rotation"):
        rt.cayley_from_matrix(2 * np.eye(3))
    with pytest.raises(ValueError, match="finite"):
        rt.matrix_from_cayley(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="trailing shape"):
        rt.cayley_from_matrix(np.eye(4))
