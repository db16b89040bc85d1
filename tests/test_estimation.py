"""Estimation, averaging, shortest arc and swing-twist: unit, property and scipy-oracle tests."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import sympy as sp
from helpers import quaternions
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import rotations as rt
from rotations import _estimation_kernels as kern
from rotations.symbolic import estimation as se
from rotations.symbolic.numeric import lambdify_array
from rotations.testing import assert_same_rotation

METHODS = ("svd", "davenport", "quest")


def scipy_quat(r: Rotation) -> np.ndarray:
    return r.as_quat(scalar_first=True)


def problem(rng, n, noise=0.05, weights=True):
    b = rng.normal(size=(n, 3))
    q = rt.random_quaternion(rng=rng)
    a = rt.rotate_vectors(q, b) + noise * rng.normal(size=(n, 3))
    w = rng.uniform(0.1, 3.0, n) if weights else None
    return a, b, w, q


# --- align_vectors ------------------------------------------------------------------------------


@pytest.mark.parametrize("method", METHODS)
def test_align_vectors_matches_scipy(method):
    rng = np.random.default_rng(0)
    for _ in range(100):
        a, b, w, _ = problem(rng, int(rng.integers(2, 15)))
        ref = scipy_quat(Rotation.align_vectors(a, b, w)[0])
        q = rt.align_vectors(a, b, w, method=method)
        assert_same_rotation(q, ref, atol=1e-9)
        assert q[0] >= 0 and abs(np.linalg.norm(q) - 1) < 1e-12


@pytest.mark.parametrize("method", METHODS)
def test_align_vectors_recovers_exact_rotations_including_half_turns(method):
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(40, 3))
    angles = np.concatenate([rng.uniform(0, np.pi, 20), np.full(20, np.pi)])
    for axis, ang in zip(axes, angles, strict=True):
        q = rt.quaternion_from_axis_angle(axis, ang)
        b = rng.normal(size=(5, 3))
        est = rt.align_vectors(rt.rotate_vectors(q, b), b, method=method)
        assert rt.quaternion_angle_distance(est, q) < 1e-7


def test_align_vectors_rotates_b_onto_a():
    rng = np.random.default_rng(2)
    a, b, w, _ = problem(rng, 8, noise=0.0)
    q = rt.align_vectors(a, b, w)
    np.testing.assert_allclose(rt.rotate_vectors(q, b), a, atol=1e-12)


def test_align_vectors_single_pair_is_scipys_shortest_arc():
    rng = np.random.default_rng(3)
    pairs = [(rng.normal(size=3), rng.normal(size=3)) for _ in range(50)]
    pairs += [(np.eye(3)[i], -np.eye(3)[i]) for i in range(3)]
    pairs += [(np.eye(3)[i], 2 * np.eye(3)[i]) for i in range(3)]
    pairs += [(np.array([1.0, 2.0, 3.0]), -np.array([1.0, 2.0, 3.0]))]
    for a, b in pairs:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = scipy_quat(Rotation.align_vectors(a, b)[0])
        for shape in ((3,), (1, 3)):
            q = rt.align_vectors(a.reshape(shape), b.reshape(shape), method="quest")
            assert_same_rotation(q, ref, atol=1e-9)
            ah = a / np.linalg.norm(a)
            np.testing.assert_allclose(rt.rotate_vectors(q, b / np.linalg.norm(b)), ah, atol=1e-12)


def test_align_vectors_reflection_is_fixed():
    rng = np.random.default_rng(4)
    b = rng.normal(size=(6, 3))
    a = b @ (np.diag([1.0, 1.0, -1.0]) @ rt.random_rotation_matrix(rng=rng)).T
    ref = scipy_quat(Rotation.align_vectors(a, b)[0])
    for method in METHODS:
        q = rt.align_vectors(a, b, method=method)
        assert_same_rotation(q, ref, atol=1e-9)
        assert np.linalg.det(rt.matrix_from_quaternion(q)) > 0


@pytest.mark.parametrize(
    "a, b, kwargs, match",
    [
        (np.ones((3, 3)), np.ones((2, 3)), {}, "same shape"),
        (np.ones((3, 3)), np.ones(3), {}, "same shape"),
        (np.ones((2, 2, 3)), np.ones((2, 2, 3)), {}, r"\(3,\) or \(n, 3\)"),
        (np.ones((2, 4)), np.ones((2, 4)), {}, "trailing shape"),
        (np.zeros((0, 3)), np.zeros((0, 3)), {}, "at least one"),
        (np.eye(3), np.eye(3), {"weights": [1.0, -1.0, 1.0]}, "non-negative"),
        (np.eye(3), np.eye(3), {"weights": [1.0, 1.0]}, r"shape \(3,\)"),
        (np.eye(3), np.eye(3), {"weights": [1.0, np.inf, 1.0]}, "finite"),
        (np.eye(3), np.eye(3), {"method": "triad"}, "method"),
        (np.eye(3), np.eye(3), {"weights": [0.0, 0.0, 0.0]}, "not unique"),
        ([[0, 1, 0], [0, 2, 0]], [[1, 0, 0], [3, 0, 0]], {}, "not unique"),
        ([[0, 1, 0], [0, 1, 0]], [[1, 0, 0], [0, 0, 1]], {"weights": [1, 0]}, "not unique"),
        ([0, 0, 0], [1, 0, 0], {}, "non-zero"),
        ([1, 0, 0], [np.nan, 0, 0], {}, "finite"),
    ],
)
def test_align_vectors_bad_input(a, b, kwargs, match):
    for method in METHODS:
        kw = {"method": method, **kwargs}
        with pytest.raises(ValueError, match=match):
            rt.align_vectors(a, b, **kw)


def test_collinear_pairs_raise_where_scipy_warns():
    a, b = [[0, 1, 0], [0, 2, 0]], [[1, 0, 0], [3, 0, 0]]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        Rotation.align_vectors(a, b)
    assert any("not uniquely" in str(c.message) for c in caught)
    with pytest.raises(ValueError, match="non-parallel"):
        rt.align_vectors(a, b)


def test_symmetric_mirror_has_no_unique_rotation():
    # B = diag(1, 1, -1): s₂ + d s₃ = 0, a whole family of rotations is optimal.
    with pytest.raises(ValueError, match="not unique"):
        rt.align_vectors(np.diag([1.0, 1.0, -1.0]), np.eye(3))


def test_quest_vector_is_first_column_of_adjugate():
    rng = np.random.default_rng(5)
    for _ in range(100):
        B = rng.normal(size=(3, 3))
        K = kern.davenport_matrix(B)
        lam = rng.normal() * 3
        M = lam * np.eye(4) - K
        adj = np.linalg.det(M) * np.linalg.inv(M)
        np.testing.assert_allclose(kern._quest_vector(B, lam), adj[:, 0], rtol=1e-8, atol=1e-8)


def test_wahba_kernels_agree_in_batches():
    rng = np.random.default_rng(6)
    a = rng.normal(size=(30, 7, 3))
    b = rng.normal(size=(30, 7, 3))
    w = rng.uniform(size=(30, 7))
    qs = rt.quaternion_from_matrix(kern.wahba_svd_batch(a, b, w))
    assert rt.quaternion_angle_distance(kern.wahba_davenport_batch(a, b, w), qs).max() < 1e-9
    assert rt.quaternion_angle_distance(kern.wahba_quest_batch(a, b, w), qs).max() < 1e-9


# --- mean_quaternion and the geodesic mean ------------------------------------------------------


def test_mean_quaternion_matches_scipy_with_random_signs():
    rng = np.random.default_rng(7)
    for k in range(100):
        n = int(rng.integers(1, 40))
        spread = 0.2 if k % 2 else 1.5
        center = rt.random_quaternion(rng=rng)
        q = rt.quaternion_multiply(
            center, rt.quaternion_from_rotation_vector(rng.normal(scale=spread, size=(n, 3)))
        )
        q = q * rng.choice([-1.0, 1.0], size=(n, 1)) * rng.uniform(0.5, 2.0, size=(n, 1))
        w = rng.uniform(0.0, 2.0, n) if k % 3 else None
        ref = scipy_quat(Rotation.from_quat(q, scalar_first=True).mean(weights=w))
        got = rt.mean_quaternion(q, w)
        assert_same_rotation(got, ref, atol=1e-9)
        assert got[0] >= 0


def test_mean_quaternion_is_sign_invariant_and_the_projected_matrix_mean():
    rng = np.random.default_rng(8)
    q = rt.random_quaternion(25, rng)
    m = rt.mean_quaternion(q)
    for _ in range(20):
        flipped = q * rng.choice([-1.0, 1.0], size=(25, 1))
        np.testing.assert_allclose(rt.mean_quaternion(flipped), m, atol=1e-12)
    R = kern.kabsch(rt.matrix_from_quaternion(q).sum(axis=0))
    assert_same_rotation(rt.quaternion_from_matrix(R), m, atol=1e-9)


def test_mean_quaternion_of_a_batch_shape_and_one_rotation():
    rng = np.random.default_rng(9)
    q = rt.random_quaternion((3, 4), rng)
    np.testing.assert_allclose(rt.mean_quaternion(q), rt.mean_quaternion(q.reshape(12, 4)))
    one = rt.random_quaternion(rng=rng)
    assert_same_rotation(rt.mean_quaternion(-one), one, atol=1e-12)


@pytest.mark.parametrize(
    "q, weights, match",
    [
        (np.zeros((0, 4)), None, "empty"),
        ([[1, 0, 0, 0], [0, 0, 0, 0]], None, "non-zero"),
        ([[1, 0, 0, 0], [0, 1, 0, 0]], None, "not unique"),
        ([[1, 0, 0, 0], [0.9, 0.1, 0, 0]], [1.0, -1.0], "non-negative"),
        ([[1, 0, 0, 0], [0.9, 0.1, 0, 0]], [1.0], r"shape \(2,\)"),
        ([[1, 0, 0, 0], [0.9, 0.1, 0, 0]], [0.0, 0.0], "positive"),
        ([[1, 0, 0], [0.9, 0.1, 0]], None, "trailing shape"),
        ([[1, 0, 0, np.nan]], None, "finite"),
    ],
)
def test_mean_quaternion_bad_input(q, weights, match):
    with pytest.raises(ValueError, match=match):
        rt.mean_quaternion(q, weights)
    with pytest.raises(ValueError, match=match):
        rt.geodesic_mean_quaternion(q, weights)


def test_geodesic_mean_is_stationary_and_weighted():
    rng = np.random.default_rng(10)
    q = rt.quaternion_multiply(
        rt.random_quaternion(rng=rng),
        rt.quaternion_from_rotation_vector(rng.normal(scale=0.6, size=(60, 3))),
    ) * rng.choice([-1.0, 1.0], size=(60, 1))
    w = rng.uniform(0.1, 1.0, 60)
    g = rt.geodesic_mean_quaternion(q, w)
    logs = rt.rotation_vector_from_quaternion(
        rt.quaternion_multiply(rt.quaternion_conjugate(g), q)
    )
    assert np.linalg.norm(w @ logs) < 1e-11
    # It minimises Σ w θ²: nudging it in any direction increases the cost.
    cost = lambda m: float(w @ rt.quaternion_angle_distance(m, q) ** 2)  # noqa: E731
    for d in rng.normal(scale=1e-3, size=(10, 3)):
        assert cost(rt.quaternion_multiply(g, rt.quaternion_from_rotation_vector(d))) > cost(g)
    with pytest.raises(ValueError, match="converge"):
        rt.geodesic_mean_quaternion(q, w, max_iter=1, tol=0.0)


def test_two_rotation_means_are_the_slerp_midpoint():
    rng = np.random.default_rng(11)
    for _ in range(50):
        p, q = rt.random_quaternion(2, rng)
        q = q if p @ q > 0 else -q
        mid = rt.slerp(p, q, 0.5)
        assert rt.quaternion_angle_distance(rt.mean_quaternion([p, -q]), mid) < 1e-7
        assert rt.quaternion_angle_distance(rt.geodesic_mean_quaternion([-p, q]), mid) < 1e-7


# --- quaternion_from_two_vectors ------------------------------------------------------------------


@given(st.lists(st.floats(-10, 10, allow_nan=False), min_size=6, max_size=6))
def test_shortest_arc_takes_a_to_b_about_a_cross_b(xs):
    a, b = np.array(xs[:3]), np.array(xs[3:])
    if np.linalg.norm(a) < 1e-6 or np.linalg.norm(b) < 1e-6:
        return
    q = rt.quaternion_from_two_vectors(a, b)
    ah, bh = a / np.linalg.norm(a), b / np.linalg.norm(b)
    np.testing.assert_allclose(rt.rotate_vectors(q, ah), bh, atol=1e-12)
    assert abs(np.linalg.norm(q) - 1) < 1e-12 and q[0] >= 0
    angle = rt.axis_angle_from_quaternion(q)[1]
    assert abs(angle - np.arctan2(np.linalg.norm(np.cross(ah, bh)), ah @ bh)) < 1e-7
    assert abs(q[1:] @ ah) < 1e-12 and abs(q[1:] @ bh) < 1e-12  # axis perpendicular to both


def test_shortest_arc_parallel_and_antiparallel():
    rng = np.random.default_rng(12)
    u = np.concatenate([np.eye(3), -np.eye(3), rng.normal(size=(30, 3)), [[1.0, 1.0, 0.0]]])
    np.testing.assert_allclose(rt.quaternion_from_two_vectors(u, 2.5 * u), np.tile([1.0, 0, 0, 0],
                               (len(u), 1)), atol=1e-15)  # fmt: skip
    q = rt.quaternion_from_two_vectors(u, -3 * u)
    np.testing.assert_allclose(q[:, 0], 0.0, atol=1e-15)  # a half turn
    np.testing.assert_allclose(rt.rotate_vectors(q, u), -u, atol=1e-14)
    np.testing.assert_allclose(np.einsum("ni,ni->n", q[:, 1:], u), 0.0, atol=1e-15)
    # The documented axis: e_k × u with k the index of the smallest |u_k|.
    uh = u / np.linalg.norm(u, axis=1, keepdims=True)
    k = np.argmin(np.abs(uh), axis=1)
    axis = np.cross(np.eye(3)[k], uh)
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    assert_same_rotation(q, np.concatenate([np.zeros((len(u), 1)), axis], axis=1), atol=1e-15)


def test_shortest_arc_near_antiparallel_stays_accurate():
    rng = np.random.default_rng(13)
    for delta in (1e-4, 1e-8, 1e-12):
        u = rng.normal(size=(20, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        p = np.cross(u, rng.normal(size=(20, 3)))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        v = np.cos(np.pi - delta) * u + np.sin(np.pi - delta) * p
        q = rt.quaternion_from_two_vectors(u, v)
        assert np.abs(rt.rotate_vectors(q, u) - v).max() < 1e-14


def test_shortest_arc_broadcasts_and_rejects_bad_input():
    assert rt.quaternion_from_two_vectors([1.0, 0, 0], np.ones((2, 5, 3))).shape == (2, 5, 4)
    with pytest.raises(ValueError, match="non-zero"):
        rt.quaternion_from_two_vectors([[1, 0, 0], [0, 0, 0]], [0, 1, 0])
    with pytest.raises(ValueError, match="trailing shape"):
        rt.quaternion_from_two_vectors([1, 0], [0, 1])
    with pytest.raises(ValueError, match="finite"):
        rt.quaternion_from_two_vectors([1, 0, np.inf], [0, 1, 0])
    with pytest.raises(ValueError, match="broadcast"):
        rt.quaternion_from_two_vectors(np.ones((2, 3)), np.ones((3, 3)))


# --- swing_twist ----------------------------------------------------------------------------------


@given(quaternions(), st.lists(st.floats(-5, 5, allow_nan=False), min_size=3, max_size=3))
def test_swing_twist_recomposes_with_perpendicular_swing(q, axis):
    n = np.array(axis)
    if np.linalg.norm(n) < 1e-3:
        n = np.array([0.0, 0.0, 1.0])
    nh = n / np.linalg.norm(n)
    swing, twist = rt.swing_twist(q, n)
    qh = q / np.linalg.norm(q)
    np.testing.assert_allclose(rt.quaternion_multiply(swing, twist), qh, atol=1e-12)
    assert abs(swing[1:] @ nh) < 1e-12  # swing axis perpendicular to the axis
    np.testing.assert_allclose(np.cross(twist[1:], nh), 0.0, atol=1e-12)  # twist about the axis
    assert twist[0] >= 0
    np.testing.assert_allclose(np.linalg.norm(swing), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(twist), 1.0, atol=1e-12)


def test_swing_is_the_shortest_arc_and_twist_angle_is_recovered():
    rng = np.random.default_rng(14)
    n = rng.normal(size=(50, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    tau = rng.uniform(-3.0, 3.0, 50)
    swing_axis = np.cross(n, rng.normal(size=(50, 3)))
    s_in = rt.quaternion_from_axis_angle(swing_axis, rng.uniform(0, 3.0, 50))
    q = rt.quaternion_multiply(s_in, rt.quaternion_from_axis_angle(n, tau))
    swing, twist = rt.swing_twist(q, n)
    assert_same_rotation(swing, s_in, atol=1e-9)
    ang = 2 * np.arctan2(np.einsum("ni,ni->n", twist[:, 1:], n), twist[:, 0])
    np.testing.assert_allclose(ang, tau, atol=1e-9)
    arc = rt.quaternion_from_two_vectors(n, rt.rotate_vectors(q, n))
    assert rt.quaternion_angle_distance(arc, swing).max() < 1e-7


def test_half_twist_angle_is_plus_pi_for_either_sign_of_q():
    # w = 0 with v·n ≠ 0: the twist is a half turn about n; its angle must be +π (the documented
    # range (−π, π]) whichever sign q arrives with, and swing ⊗ twist must still give back q.
    rng = np.random.default_rng(5)
    n = rng.normal(size=(20, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    perp = np.cross(n, rng.normal(size=(20, 3)))
    perp /= np.linalg.norm(perp, axis=1, keepdims=True)
    c = rng.uniform(0.2, 1.0, 20)[:, None]
    v = c * n + np.sqrt(1 - c**2) * perp  # v·n = c > 0
    for sign in (1.0, -1.0):
        q = np.concatenate([np.zeros((20, 1)), sign * v], axis=1)
        swing, twist = rt.swing_twist(q, n)
        ang = 2 * np.arctan2(np.einsum("ni,ni->n", twist[:, 1:], n), twist[:, 0])
        np.testing.assert_allclose(ang, np.pi, atol=1e-12)
        np.testing.assert_allclose(rt.quaternion_multiply(swing, twist), q, atol=1e-12)
        assert np.abs(np.einsum("ni,ni->n", swing[:, 1:], n)).max() < 1e-12
    _, t = rt.swing_twist([-0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 1.0])
    assert 2 * np.arctan2(t[3], t[0]) == np.pi


def test_swing_twist_singular_case_and_bad_input():
    q = rt.quaternion_from_axis_angle([0.0, 1.0, 1.0], np.pi)  # half turn ⟂ x
    swing, twist = rt.swing_twist(q, [2.0, 0.0, 0.0])
    np.testing.assert_allclose(twist, [1.0, 0, 0, 0])
    np.testing.assert_allclose(swing, q)
    assert rt.swing_twist(rt.random_quaternion((4, 2), 0), [0, 0, 1])[0].shape == (4, 2, 4)
    with pytest.raises(ValueError, match="non-zero"):
        rt.swing_twist([1, 0, 0, 0], [0, 0, 0])
    with pytest.raises(ValueError, match="non-zero"):
        rt.swing_twist([0, 0, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="trailing shape"):
        rt.swing_twist([1, 0, 0, 0], [0, 1])


# --- symbolic derivations against the numeric code ----------------------------------------------


def test_symbolic_identities_are_exact():
    dav = se.davenport_derivation()
    assert dav.defect == sp.zeros(4, 4) and dav.form_defect == 0
    assert se.wahba_loss_defect() == 0
    assert se.quest_characteristic_defect()[1] == 0
    assert se.quest_adjugate_defect() == sp.zeros(3, 3)
    assert se.chordal_trace_identity() == 0
    parallel, half = se.shortest_arc_defects()
    assert parallel == sp.zeros(3, 1) and half == 0
    _, perp, recomposition = se.swing_twist_defects()
    assert perp == 0 and recomposition == sp.zeros(4, 1)


def test_symbolic_k_matches_the_kernel_at_seeded_points():
    dav = se.davenport_derivation()
    k_of_b = lambdify_array(dav.K, list(dav.B))
    rng = np.random.default_rng(15)
    B = rng.normal(size=(200, 3, 3))
    np.testing.assert_allclose(k_of_b(B.reshape(200, 9)), [kern.davenport_matrix(b) for b in B],
                               atol=1e-12)  # fmt: skip
    # The loss identity: λ₀ − qᵀKq equals ½|a − R b|² for unit q.
    q = rt.random_quaternion(200, rng)
    a, b = rng.normal(size=(200, 3)), rng.normal(size=(200, 3))
    lam0 = 0.5 * (np.sum(a**2, 1) + np.sum(b**2, 1))
    Ks = k_of_b(np.einsum("ni,nj->nij", a, b).reshape(200, 9))
    via_k = lam0 - np.einsum("ni,nij,nj->n", q, Ks, q)
    direct = 0.5 * np.sum((a - rt.rotate_vectors(q, b)) ** 2, 1)
    np.testing.assert_allclose(via_k, direct, atol=1e-12 * lam0.max())


def test_symbolic_twist_and_trace_identity_at_seeded_points():
    rng = np.random.default_rng(16)
    twist_sym, _, _ = se.swing_twist_defects()
    f = lambdify_array(twist_sym, [sp.Symbol(f"q_{c}", real=True) for c in "wxyz"],
                       [sp.Symbol(f"n_{c}", real=True) for c in "xyz"])  # fmt: skip
    q = rt.random_quaternion(200, rng)
    n = rng.normal(size=(200, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    t = f(q, n)
    t = t / np.linalg.norm(t, axis=1, keepdims=True) * np.sign(t[:, :1])
    np.testing.assert_allclose(t, rt.swing_twist(q, n)[1], atol=1e-12)
    p = rt.random_quaternion(200, rng)
    tr = np.einsum("nij,nij->n", rt.matrix_from_quaternion(p), rt.matrix_from_quaternion(q))
    np.testing.assert_allclose(tr, 4 * np.einsum("ni,ni->n", p, q) ** 2 - 1, atol=1e-12)


# --- the measurements and the import ------------------------------------------------------------


def test_comparison_measurements_have_the_verdict_fields():
    from rotations.comparison import estimation as ce

    acc = ce.wahba_accuracy(sigmas=(1e-3, 1e-1), n_problems=20, scipy_oracle=True)
    assert all(r["max difference"] < 1e-12 and r["scipy difference"] < 1e-12 for r in acc)
    assert acc[1]["median error"]["QUEST"] > 10 * acc[0]["median error"]["QUEST"]
    cost = ce.wahba_cost(n_problems=50, repeats=3, min_time=1e-4)
    row = ce.estimate_measurements(cost, acc)
    assert row["task"] == "estimate from measurements"
    assert set(row["time"]) == {"matrix", "quaternion"} and row["interval"][0] <= row["ratio"]
    assert row["ratio"] <= row["interval"][1]
    # The per-repeat samples, for the verdict's bootstrap rule.
    assert row["timing"].repeats == 3 and set(row["timing"].samples) == set(ce.WAHBA_CANDIDATES)
    assert set(row["candidates"]["quaternion"]) == {"Davenport q-method", "QUEST"}
    avg = ce.averaging_accuracy(n=50)
    acost = ce.averaging_cost(n_sets=20, n_rotations=10, repeats=3, min_time=1e-4)
    arow = ce.average_measurements(acost, avg)
    assert arow["task"] == "average" and acost["max difference"] < 1e-12
    assert set(arow["timing"].samples) == set(arow["candidates"].values())
    d = arow["distance clustered"]
    assert d["Euler ZYX angles"] > 1.0 > 1e-3 > d["chordal (quaternion)"]
    assert abs(d["chordal (quaternion)"] - d["projected matrix mean"]) < 1e-12


def test_joint_scene_is_small_and_clamped():
    from rotations.figures import estimation as fe

    wanted, tau = fe.joint_motion(12)
    _, twist = rt.swing_twist(wanted, fe.JOINT_AXIS)
    np.testing.assert_allclose(fe.twist_angle(twist), tau, atol=1e-12)
    scene = fe.joint_scene(wanted, wanted, [str(i) for i in range(12)])
    assert len(scene.to_html()) < 300_000
