"""Kinematics: hat/vee, the SO(3) Jacobians, quaternion rates and integrating angular velocity.

Unit tests (conventions, errors), property tests (hypothesis), oracle tests (scipy composes the
rotation vectors), orders of convergence on coning motion, and the sympy derivations against the
numeric code.
"""

from __future__ import annotations

import numpy as np
import pytest
from helpers import quaternions, vectors
from hypothesis import given, settings
from hypothesis import strategies as st

import rotations as rt
from rotations.comparison import integration as ig
from rotations.symbolic import kinematics as sk

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
METHODS = ("exact", "euler", "midpoint", "rk4")


# ---- so(3) -----------------------------------------------------------------------------------


@given(vectors(), vectors())
def test_hat_is_the_cross_product(v: np.ndarray, p: np.ndarray) -> None:
    np.testing.assert_allclose(rt.hat(v) @ p, np.cross(v, p), atol=1e-9 * (1 + abs(v).max()) ** 2)
    np.testing.assert_array_equal(rt.vee(rt.hat(v)), v)
    S = rt.hat(v)
    np.testing.assert_array_equal(S, -S.T)


def test_vee_takes_the_skew_part_and_validates() -> None:
    A = np.arange(9.0).reshape(3, 3)
    np.testing.assert_allclose(rt.hat(rt.vee(A)), (A - A.T) / 2)
    with pytest.raises(ValueError, match=r"trailing shape \(3, 3\)"):
        rt.vee(np.zeros((3, 4)))
    with pytest.raises(ValueError, match=r"trailing shape \(3,\)"):
        rt.hat([1.0, 2.0])


def test_jacobians_identities() -> None:
    rng = np.random.default_rng(3)
    phi = rng.normal(size=(300, 3))
    phi *= rng.uniform(0, 3, (300, 1)) / np.linalg.norm(phi, axis=1, keepdims=True)
    phi[:5] *= 1e-9
    Jr, Jl = rt.right_jacobian(phi), rt.left_jacobian(phi)
    np.testing.assert_allclose(Jl, np.swapaxes(Jr, -1, -2), atol=1e-15)
    np.testing.assert_allclose(Jl, rt.right_jacobian(-phi), atol=1e-15)
    np.testing.assert_allclose(
        Jr @ rt.right_jacobian_inverse(phi), np.broadcast_to(np.eye(3), Jr.shape), atol=1e-12
    )
    np.testing.assert_allclose(
        Jl @ rt.left_jacobian_inverse(phi), np.broadcast_to(np.eye(3), Jr.shape), atol=1e-12
    )
    # Jl φ = φ, and at 0 both are the identity
    np.testing.assert_allclose(np.einsum("nij,nj->ni", Jl, phi), phi, atol=1e-13)
    np.testing.assert_array_equal(rt.right_jacobian(np.zeros(3)), np.eye(3))
    # continuity across the Taylor switch
    u = np.array([0.6, 0.0, 0.8])
    below, above = rt.right_jacobian(u * (1e-2 * (1 - 1e-9))), rt.right_jacobian(u * 1e-2)
    assert np.abs(below - above).max() < 1e-11  # |Δφ| = 1e-11, |dJ/dφ| ≤ 1/2


def test_jacobian_inverse_refuses_two_pi() -> None:
    with pytest.raises(ValueError, match="2π"):
        rt.right_jacobian_inverse([0.0, 0.0, 2 * np.pi])


# ---- rates -----------------------------------------------------------------------------------


@given(quaternions(unit=True), vectors(), st.sampled_from(["body", "world"]))
def test_rate_round_trip(q: np.ndarray, w: np.ndarray, frame: str) -> None:
    qdot = rt.quaternion_rate_from_angular_velocity(q, w, frame)
    assert abs(np.dot(q, qdot)) <= 1e-9 * (1 + np.abs(w).max())
    back = rt.angular_velocity_from_quaternion_rate(q, qdot, frame)
    np.testing.assert_allclose(back, w, atol=1e-9 * (1 + np.abs(w).max()))


def test_body_and_world_rates_are_related_by_the_attitude() -> None:
    rng = np.random.default_rng(5)
    q = rt.random_quaternion(100, rng)
    w = rng.normal(size=(100, 3))
    body = rt.quaternion_rate_from_angular_velocity(q, w, "body")
    world = rt.quaternion_rate_from_angular_velocity(q, rt.rotate_vectors(q, w), "world")
    np.testing.assert_allclose(body, world, atol=1e-14)


def test_euler_rates_match_finite_differences() -> None:
    rng = np.random.default_rng(8)
    ang = rng.uniform(-1.2, 1.2, (100, 3))
    rates = rng.normal(size=(100, 3))
    h = 1e-6
    for seq in ("ZYX", "xyz", "ZXZ"):
        Rp = rt.matrix_from_euler(ang + h * rates, seq)
        Rm = rt.matrix_from_euler(ang - h * rates, seq)
        R = rt.matrix_from_euler(ang, seq)
        dR = (Rp - Rm) / (2 * h)
        body = rt.vee(np.swapaxes(R, -1, -2) @ dR)
        world = rt.vee(dR @ np.swapaxes(R, -1, -2))
        np.testing.assert_allclose(
            rt.angular_velocity_from_euler_rates(ang, rates, seq), body, atol=1e-8
        )
        np.testing.assert_allclose(
            rt.angular_velocity_from_euler_rates(ang, rates, seq, "world"), world, atol=1e-8
        )


# ---- integrate_angular_velocity --------------------------------------------------------------


def _scipy_chain(q0: np.ndarray, omega: np.ndarray, dt: float, frame: str) -> np.ndarray:
    r = Rotation.from_quat(q0, scalar_first=True)
    out = []
    for w in omega:
        d = Rotation.from_rotvec(w * dt)
        r = r * d if frame == "body" else d * r
        out.append(r.as_quat(scalar_first=True))
    return np.array(out)


@pytest.mark.parametrize("frame", ["body", "world"])
def test_exact_method_matches_scipy_composition(frame: str) -> None:
    rng = np.random.default_rng(13)
    q0 = rt.random_quaternion(rng=rng)
    for omega, dt in ((np.tile(rng.normal(size=3), (400, 1)), 0.01),  # constant rate
                      (rng.normal(size=(400, 3)) * 3, 0.02)):  # piecewise constant  # fmt: skip
        q = rt.integrate_angular_velocity(q0, omega, dt, frame=frame, method="exact")
        ref = _scipy_chain(q0, omega, dt, frame)
        assert q.shape == (400, 4)
        assert rt.quaternion_angle_distance(q, ref).max() < 1e-12
        np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("frame", ["body", "world"])
def test_matrix_schemes_mirror_the_quaternion_ones(method: str, frame: str) -> None:
    rng = np.random.default_rng(2)
    q0 = rt.random_quaternion(rng=rng)
    omega = rng.normal(size=(200, 3))
    q = rt.integrate_angular_velocity(q0, omega, 1e-3, frame, method)
    R = ig.integrate_angular_velocity_matrix(
        rt.matrix_from_quaternion(q0), omega, 1e-3, frame, method
    )
    tol = {"exact": 1e-13, "euler": 1e-3, "midpoint": 1e-6, "rk4": 1e-11}[method]
    assert ig.matrix_angle_error(R, q).max() < tol
    assert rt.is_rotation_matrix(R, atol=1e-12).all()


def test_constant_rate_is_a_steady_turn() -> None:
    axis = np.array([1.0, 2.0, 2.0]) / 3
    q = rt.integrate_angular_velocity([1, 0, 0, 0], np.tile(0.5 * axis, (100, 1)), 0.1)
    # the trajectory is continuous, the conversion canonical: compare the rotations
    np.testing.assert_allclose(
        rt.quaternion_canonical(q[-1]), rt.quaternion_from_rotation_vector(axis * 5.0), atol=1e-13
    )


@settings(max_examples=25, deadline=None)
@given(quaternions(unit=True), st.lists(vectors(), min_size=1, max_size=5),
       st.sampled_from(METHODS))  # fmt: skip
def test_body_rates_equal_rotated_world_rates_for_one_step(q0, ws, method) -> None:
    """One step: body rate ω and world rate R(q0) ω give the same (constant-rate) update."""
    w = np.clip(np.asarray(ws)[:1], -5, 5)
    a = rt.integrate_angular_velocity(q0, w, 0.01, "body", method)
    b = rt.integrate_angular_velocity(q0, rt.rotate_vectors(q0, w), 0.01, "world", method)
    assert rt.quaternion_angle_distance(a, b).max() < 1e-12


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"method": "rk45"}, "method: expected one of"),
        ({"frame": "space"}, "frame: expected 'body' or 'world', got 'space'"),
        ({"omega": np.zeros(3)}, r"shape \(n, 3\).*got shape \(3,\)"),
        ({"omega": np.zeros((4, 2))}, r"trailing shape \(3,\), got shape \(4, 2\)"),
        ({"omega": np.full((2, 3), np.nan)}, "finite"),
        ({"dt": 0.0}, "dt: expected a positive finite number, got 0.0"),
        ({"dt": -1.0}, "got -1.0"),
        ({"dt": np.inf}, "positive finite"),
        ({"dt": "a"}, "positive finite"),
        ({"q0": np.zeros(4)}, "q0"),
        ({"q0": np.ones((2, 4))}, r"shape \(4,\), got shape \(2, 4\)"),
    ],
)
def test_bad_input_raises(kwargs: dict, match: str) -> None:
    args = {"q0": [1.0, 0, 0, 0], "omega": np.zeros((2, 3)), "dt": 0.1}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        rt.integrate_angular_velocity(**args)
    if "q0" not in kwargs:
        args["R0"] = np.eye(3)
        del args["q0"]
        with pytest.raises(ValueError, match=match):
            ig.integrate_angular_velocity_matrix(**args)


def test_empty_trajectory() -> None:
    assert rt.integrate_angular_velocity([1, 0, 0, 0], np.zeros((0, 3)), 0.1).shape == (0, 4)


# ---- coning and orders -----------------------------------------------------------------------


def test_coning_rates_are_the_derivative_of_the_closed_form() -> None:
    m = ig.ConingMotion(beta=0.4, rate=3.0)
    t = np.linspace(0, 2, 50)
    h = 1e-6
    qd = (m.attitude(t + h) - m.attitude(t - h)) / (2 * h)
    for frame in ("body", "world"):
        w = rt.angular_velocity_from_quaternion_rate(m.attitude(t), qd, frame)
        np.testing.assert_allclose(w, m.angular_velocity(t, frame), atol=1e-8)
    # the mean rates are the average of the instantaneous ones
    fine = m.angular_velocity(0.01 * (np.arange(1000) + 0.5) / 1000)
    np.testing.assert_allclose(m.mean_rates(0.01, 1)[0], fine.mean(axis=0), atol=1e-9)


def test_orders_of_convergence() -> None:
    res = ig.convergence_study(counts=2 ** np.arange(4, 12))
    held, truth = res.orders_held, res.orders_truth
    # own truncation error against the piecewise-constant solution
    assert abs(held[("matrix", "euler")] - 1) < 0.2
    assert abs(held[("quaternion", "euler")] - 2) < 0.2  # renormalised Euler: exact direction
    for rep in ("quaternion", "matrix"):
        assert abs(held[(rep, "midpoint")] - 2) < 0.2
        assert abs(held[(rep, "rk4")] - 4) < 0.3
        assert res.held[(rep, "exact")].max() < 1e-12
        # against the truth, holding the rate caps every scheme at the coning error's order 2
        assert abs(truth[(rep, "exact")] - 2) < 0.1
        assert abs(truth[(rep, "rk4")] - 2) < 0.1


def test_sampled_rk4_is_fourth_order_against_the_truth() -> None:
    res = ig.sampled_rk4_study(counts=2 ** np.arange(4, 10))
    assert abs(res["order"] - 4) < 0.3


def test_gyro_drift_runs_and_keeps_float64_exact() -> None:
    g = ig.gyro_drift(duration=5.0, checkpoints=5)
    assert g["n_steps"] == 5000
    assert g["arithmetic_error"][("matrix", "float64")].max() < 1e-12
    assert g["arithmetic_error"][("quaternion", "float32")].max() > 0
    # bias dominates the error against the truth: about bias * t
    assert np.all(g["truth_error"][("quaternion", "float64")] < 3 * g["bias"] * g["t"] + 1e-3)


def test_verdict_measurements_shape() -> None:
    m = ig.verdict_measurements(n_steps=2000, repeats=3, gyro_seconds=2.0)
    assert set(m["integration_ns"]) == {"quaternion", "matrix"}
    lo, hi = m["integration_ratio_interval"]
    assert 0 < lo <= m["integration_ratio"] <= hi
    assert m["integration_angle_error"]["quaternion"] > 0
    # The exact schemes' interleaved samples, for the verdict's bootstrap rule.
    res = m["integration_timing"]
    assert set(res.samples) == {"quaternion", "matrix"} and res.repeats == 3 and res.n == 2000
    assert min(res.samples["matrix"]) * 1e9 / 2000 == pytest.approx(m["integration_ns"]["matrix"])


# ---- derivations -----------------------------------------------------------------------------


def test_symbolic_derivations_reduce_to_zero() -> None:
    ex = sk.matrix_exponential()
    assert ex.cube_defect.is_zero_matrix and ex.rodrigues_defect.is_zero_matrix
    assert ex.ode_defect.is_zero_matrix
    qe = sk.quaternion_exponential()
    assert qe.matrix_defect.is_zero_matrix and qe.cover_defect.is_zero_matrix
    assert qe.matrix_cover_defect.is_zero_matrix
    lg = sk.matrix_logarithm()
    assert lg.symmetric_defect.is_zero_matrix
    for frame in ("body", "world"):
        d = sk.quaternion_rate(frame)
        assert d.omega_defect.is_zero_matrix and d.R_defect.is_zero_matrix
        assert d.scalar_part == 0
    b = sk.bch()
    assert all(v == 0 for v in b.defects.values()) and b.bracket_defect.is_zero_matrix
    j = sk.right_jacobian()
    assert j.inverse_defect.is_zero_matrix and j.left_defect.is_zero_matrix


def test_derivations_agree_with_the_numeric_code() -> None:
    checks = sk.numeric_checks(n=150, seed=99)
    for name, value in checks.items():
        if name.endswith("_fd"):
            assert value < 1e-8, name
        elif name == "bch_order2":
            assert abs(value - 3) < 0.1
        elif name == "bch_order3":
            assert abs(value - 4) < 0.2
        else:
            assert value < 1e-12, (name, value)


def test_kernels_keep_float32() -> None:
    from rotations._kinematics import integrate_quaternion_kernel

    rng = np.random.default_rng(4)
    w = rng.normal(size=(500, 3))
    q0 = rt.random_quaternion(rng=rng)
    for code in range(4):
        q32 = integrate_quaternion_kernel(
            q0.astype(np.float32), w.astype(np.float32), 1e-3, code, 1
        )
        R32 = ig.integrate_matrix_kernel(rt.matrix_from_quaternion(q0).astype(np.float32),
                                         w.astype(np.float32), 1e-3, code, 1)  # fmt: skip
        q64 = integrate_quaternion_kernel(q0, w, 1e-3, code, 1)
        assert q32.dtype == np.float32 and R32.dtype == np.float32
        err = rt.quaternion_angle_distance(q32.astype(float), q64).max()
        assert 0 < err < 1e-4


def test_figures_and_scene() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotations.figures import kinematics as fk

    conv = ig.convergence_study(counts=[8, 16, 32])
    f = fk.convergence_figure(conv, ig.sampled_rk4_study(counts=[8, 16, 32]))
    assert len(f.axes) == 2
    plt.close(f)
    g = ig.gyro_drift(duration=2.0, checkpoints=4)
    f = fk.gyro_figure(g)
    plt.close(f)
    scene = fk.coning_scene()
    assert scene.frame_count == 25
    assert len(scene.to_html()) < 300 * 1024
    _, truth, integrated = fk.coning_scene_runs()
    assert rt.quaternion_angle_distance(truth[-1], integrated[-1]) > np.radians(5)
    table = fk.cost_table(ig.cost_accuracy(n_steps=200, repeats=5, min_time=1e-4))
    assert table.count("<tr>") == 5
