"""rotations.splines (every scheme, key times, validation) and the quaternion log/exp/power."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import random_quaternions

import rotations as rt
from rotations import splines as spl
from rotations.testing import assert_same_rotation, rotation_error


def _keys(n: int = 6, seed: int = 0) -> np.ndarray:
    return random_quaternions(n, np.random.default_rng(seed))


def test_exp_log_round_trip() -> None:
    rng = np.random.default_rng(1)
    q = random_quaternions(200, rng)
    np.testing.assert_allclose(rt.quaternion_exp(rt.quaternion_log(q)), q, atol=1e-14)
    v = rng.normal(size=(200, 3))
    v *= (rng.uniform(0, np.pi * 0.999, 200) / np.linalg.norm(v, axis=1))[:, None]
    np.testing.assert_allclose(rt.quaternion_log(rt.quaternion_exp(v)), v, atol=1e-12)


def test_log_keeps_sign_and_edge_cases() -> None:
    q = rt.quaternion_from_axis_angle([0, 0, 1], 0.5)
    assert np.isclose(np.linalg.norm(rt.quaternion_log(q)), 0.25)
    assert np.isclose(np.linalg.norm(rt.quaternion_log(-q)), np.pi - 0.25)
    np.testing.assert_array_equal(rt.quaternion_log([1.0, 0, 0, 0]), [0.0, 0, 0])
    np.testing.assert_array_equal(rt.quaternion_log([-1.0, 0, 0, 0]), [np.pi, 0, 0])
    np.testing.assert_array_equal(rt.quaternion_exp([0.0, 0, 0]), [1.0, 0, 0, 0])
    tiny = rt.quaternion_log([1.0, 1e-200, 0, 0])
    assert tiny[0] == 1e-200


def test_power_is_slerp_from_identity() -> None:
    rng = np.random.default_rng(2)
    q = rt.quaternion_canonical(random_quaternions(100, rng))
    t = rng.uniform(0, 1, 100)
    np.testing.assert_allclose(
        rt.quaternion_power(q, t), rt.slerp([1.0, 0, 0, 0], q, t), atol=1e-12
    )
    np.testing.assert_allclose(rt.quaternion_power(q, 1.0), q, atol=1e-14)
    np.testing.assert_allclose(rt.quaternion_power(q, 0.0), np.tile([1.0, 0, 0, 0], (100, 1)))


def test_slerp_no_flip_agrees_or_goes_long_way() -> None:
    rng = np.random.default_rng(3)
    q0, q1 = random_quaternions(100, rng), random_quaternions(100, rng)
    t = rng.uniform(0, 1, 100)
    got = spl.slerp_no_flip(q0, q1, t)
    ref = rt.slerp(q0, q1, t)
    same = np.einsum("ij,ij->i", q0, q1) >= 0
    assert_same_rotation(got[same], ref[same], atol=1e-12)
    # without the flip the whole turn is 2π − θ (θ the short angle), so halfway it is π − θ/2
    theta = rt.quaternion_angle_distance(q0[~same], q1[~same])
    half = spl.slerp_no_flip(q0[~same], q1[~same], 0.5)
    np.testing.assert_allclose(
        rt.quaternion_angle_distance(q0[~same], half), np.pi - theta / 2, atol=1e-12
    )


def test_make_continuous() -> None:
    q = _keys(20)
    signs = np.where(np.random.default_rng(4).uniform(size=20) < 0.5, -1.0, 1.0)
    cont = spl.make_continuous(3.0 * signs[:, None] * q)
    assert np.all(np.einsum("ij,ij->i", cont[1:], cont[:-1]) >= 0)
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", cont, q)), 1.0, atol=1e-15)
    np.testing.assert_allclose(cont[0], signs[0] * q[0], atol=1e-15)
    batch = spl.make_continuous(np.stack([q, -q]))
    assert batch.shape == (2, 20, 4)


@pytest.mark.parametrize(
    "curve", [spl.piecewise_slerp, spl.squad_spline, spl.timed_squad_spline, spl.bezier_spline]
)
def test_curves_interpolate_keys(curve) -> None:
    keys = _keys(7)
    out = curve(keys, np.arange(7.0))
    assert_same_rotation(out, keys, atol=1e-13)
    u = np.linspace(0, 6, 301)
    np.testing.assert_allclose(np.linalg.norm(curve(keys, u), axis=1), 1.0, atol=1e-14)
    assert curve(keys, np.zeros((2, 3))).shape == (2, 3, 4)
    # the sign of a keyframe does not change the curve (as rotations)
    flipped = keys * np.array([1, -1, 1, -1, -1, 1, -1.0])[:, None]
    assert_same_rotation(curve(flipped, u), curve(keys, u), atol=1e-12)


def test_piecewise_slerp_constant_speed_and_jumps() -> None:
    keys = _keys(5, seed=5)
    u = np.linspace(0, 4, 401)
    w = spl.angular_velocity(spl.piecewise_slerp(keys, u), np.diff(u))
    seg = np.floor(0.5 * (u[1:] + u[:-1])).astype(int)
    for i in range(4):
        assert np.ptp(w[seg == i], axis=0).max() < 1e-10
    eps = 1e-7
    for i in range(1, 4):
        wi = spl.angular_velocity(spl.piecewise_slerp(keys, [i - eps, i, i + eps]), eps)
        assert np.linalg.norm(wi[1] - wi[0]) > 1e-2


def test_squad_angular_velocity_continuous() -> None:
    keys = _keys(6, seed=6)
    for eps in (1e-5, 1e-6):
        for i in range(1, 5):
            w = spl.angular_velocity(spl.squad_spline(keys, [i - eps, i, i + eps]), eps)
            assert np.linalg.norm(w[1] - w[0]) < 50 * eps


def test_squad_two_keys_is_slerp() -> None:
    keys = _keys(2, seed=7)
    u = np.linspace(0, 1, 21)
    assert_same_rotation(spl.squad_spline(keys, u), rt.slerp(keys[0], keys[1], u), atol=1e-12)


def test_control_points_ends_and_symmetry() -> None:
    keys = spl.make_continuous(_keys(5, seed=8))
    s = spl.squad_control_points(keys)
    np.testing.assert_allclose(s[[0, -1]], keys[[0, -1]])
    # keyframes on one great circle at equal steps: no bending, s_i = q_i
    line = rt.slerp([1.0, 0, 0, 0], rt.quaternion_from_axis_angle([1, 2, 3], 1.0), np.arange(5) / 4)
    np.testing.assert_allclose(spl.squad_control_points(line), line, atol=1e-14)


def test_angular_velocity_of_steady_turn() -> None:
    omega = np.array([0.3, -0.4, 1.2])
    t = np.linspace(0, 2, 41)
    q = rt.quaternion_from_rotation_vector(t[:, None] * omega)
    np.testing.assert_allclose(
        spl.angular_velocity(q, np.diff(t)), np.tile(omega, (40, 1)), atol=1e-12
    )
    np.testing.assert_allclose(spl.angular_velocity(-q, 0.05), np.tile(omega, (40, 1)), atol=1e-12)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: spl.squad_spline(np.zeros((3, 4)), 0.5), "non-zero"),
        (lambda: spl.squad_spline(np.ones((3, 3)), 0.5), "shape"),
        (lambda: spl.squad_spline(np.ones((1, 4)), 0.0), "n >= 2"),
        (lambda: spl.piecewise_slerp(np.ones((3, 4)), 2.5), r"\[0, 2\]"),
        (lambda: spl.piecewise_slerp(np.ones((3, 4)), np.nan), "finite"),
        (lambda: rt.quaternion_exp([[1.0, 2.0]]), "shape"),
        (lambda: rt.quaternion_log([np.inf, 0, 0, 0]), "finite"),
        (
            lambda: spl.angular_velocity(np.ones((3, 4)), 0.0),
            "dt: time step must be positive, got 0.0",
        ),
        (lambda: spl.angular_velocity(np.ones((1, 4))), "n >= 2"),
        (lambda: spl.make_continuous([1.0, 0, 0, 0]), "shape"),
    ],
)
def test_validation(call, message) -> None:
    with pytest.raises(ValueError, match=message):
        call()


# ------------------------------------------------------------------ log, exp and power
INTERPOLATING = [spl.piecewise_slerp, spl.squad_spline, spl.timed_squad_spline, spl.bezier_spline]
C1_ANY_TIMES = [spl.timed_squad_spline, spl.bezier_spline, spl.cumulative_bspline]
TIMES = np.array([0.0, 0.4, 1.9, 2.3, 4.0, 4.5, 6.5])


def _walk(n: int = 7, seed: int = 0, step: float = 0.7) -> np.ndarray:
    """Keys a random walk apart (half-angle steps up to ``step``), signs continuous."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n - 1, 3))
    v *= (rng.uniform(0.2, 1.0, n - 1) * step / np.linalg.norm(v, axis=1))[:, None]
    q = [rt.random_quaternion(1, rng)[0]]
    for vi in v:
        q.append(rt.quaternion_multiply(q[-1], rt.quaternion_exp(vi)))
    return np.asarray(q)


def test_log_is_half_rotation_vector_and_power_adds() -> None:
    rng = np.random.default_rng(20)
    q = rt.quaternion_canonical(random_quaternions(200, rng))
    np.testing.assert_allclose(
        rt.quaternion_log(q), rt.rotation_vector_from_quaternion(q) / 2, atol=1e-12
    )
    a, b = rng.uniform(-2, 2, 200), rng.uniform(-2, 2, 200)
    lhs = rt.quaternion_multiply(rt.quaternion_power(q, a), rt.quaternion_power(q, b))
    assert_same_rotation(lhs, rt.quaternion_power(q, a + b), atol=1e-12)
    # q^t is slerp from the identity for t beyond [0, 1] as well (for w >= 0)
    t = rng.uniform(-1, 2, 200)
    assert_same_rotation(rt.quaternion_power(q, t), rt.slerp([1.0, 0, 0, 0], q, t), atol=1e-12)
    with pytest.raises(ValueError, match="finite"):
        rt.quaternion_power(q[0], np.nan)


# ------------------------------------------------------------------ every scheme
@pytest.mark.parametrize("curve", INTERPOLATING)
def test_interpolates_at_unequal_times(curve) -> None:
    keys = _walk()
    assert rt.quaternion_angle_distance(curve(keys, TIMES, TIMES), keys).max() < 1e-12
    t = np.linspace(TIMES[0], TIMES[-1], 301)
    np.testing.assert_allclose(np.linalg.norm(curve(keys, t, TIMES), axis=1), 1.0, atol=1e-14)


def test_bspline_approximates_and_ends() -> None:
    keys = _walk()
    miss = rt.quaternion_angle_distance(spl.cumulative_bspline(keys, np.arange(7.0)), keys)
    assert miss[0] < 1e-12 and miss[-1] < 1e-12  # reflected ghost keys: ends on the keys
    assert miss[1:-1].min() > 1e-3  # but it passes by the interior keys
    rep = spl.cumulative_bspline(keys, [0.0, 6.0], ends="repeat")
    assert rt.quaternion_angle_distance(rep, keys[[0, -1]]).min() > 1e-3


def test_two_keys() -> None:
    keys = _walk(2, seed=21)
    u = np.linspace(0, 1, 41)
    ref = rt.slerp(keys[0], keys[1], u)
    for curve in [*INTERPOLATING, spl.cumulative_bspline]:
        assert rotation_error(curve(keys, u), ref) < 1e-12, curve.__name__
    # with repeated ends the B-spline runs from q0 r^(1/6) to q0 r^(5/6): neither key
    r = rt.quaternion_multiply(rt.quaternion_conjugate(keys[0]), keys[1])
    rep = spl.cumulative_bspline(keys, [0.0, 1.0], ends="repeat")
    want = rt.quaternion_multiply(keys[0], rt.quaternion_power(r, [1 / 6, 5 / 6]))
    assert_same_rotation(rep, want, atol=1e-12)


@pytest.mark.parametrize("times", [None, TIMES])
def test_velocity_jumps(times) -> None:
    keys = _walk(seed=22)
    for curve in C1_ANY_TIMES:
        assert spl.velocity_jumps(curve, keys, times, 1e-5).max() < 1e-7, curve.__name__
    assert spl.velocity_jumps(spl.piecewise_slerp, keys, times, 1e-5).min() > 1e-2
    squad = spl.velocity_jumps(spl.squad_spline, keys, times, 1e-5)
    if times is None:
        assert squad.max() < 1e-7
    else:  # the classic control points: the size scales by Δ_i / Δ_{i-1}, predicted by sympy
        L = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(keys[:-1]), keys[1:]))
        d = np.diff(TIMES)
        want = np.linalg.norm(L[:-1] + L[1:], axis=1) * np.abs(d[1:] - d[:-1]) / (d[1:] * d[:-1])
        np.testing.assert_allclose(squad, want, rtol=1e-6)
        assert squad.min() > 1e-2


def test_timed_squad_is_classic_for_equal_times() -> None:
    keys = _walk(seed=23)
    np.testing.assert_allclose(
        spl.timed_squad_control_points(keys, 2.0 * np.arange(7) + 1),
        spl.squad_control_points(keys),
        atol=1e-14,
    )


def test_timed_squad_matches_sympy_solution() -> None:
    import sympy as sp

    from rotations import symbolic as rs

    d = rs.squad_c1_solution()
    args = (*d.L_in, *d.L_out, d.d_in, d.d_out)
    solved = sp.lambdify(args, list(d.solution), "numpy")
    rng = np.random.default_rng(24)
    for seed in range(120):
        keys = _walk(3, seed=seed)
        times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 3.0, 2))])
        s = spl.timed_squad_control_points(keys, times)
        L = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(keys[:-1]), keys[1:]))
        got = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(keys[1]), s[1]))
        want = np.array(solved(*L[0], *L[1], *np.diff(times)), dtype=float)
        np.testing.assert_allclose(got, want, atol=1e-12)


def test_squad_and_bezier_end_tangents() -> None:
    """Squad leaves q_i with tangent L_i + 2 T_i per unit h; Bézier with 3 log(q_i⁻¹ a_i)."""
    keys = _walk(seed=25)
    h = 1e-6
    s = spl.timed_squad_control_points(keys, TIMES)
    control = spl.bezier_control_points(keys, TIMES)
    v = spl.key_tangents(keys, TIMES)
    for i in range(6):
        L = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(keys[i]), keys[i + 1]))
        T = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(keys[i]), s[i]))
        fwd = spl.squad(keys[i], keys[i + 1], s[i], s[i + 1], np.array([h, -h]))
        body = rt.quaternion_multiply(rt.quaternion_conjugate(fwd[1]), fwd[0])
        np.testing.assert_allclose(rt.quaternion_log(body) / (2 * h), L + 2 * T, atol=1e-8)
        bz = spl.de_casteljau(control[i], np.array([0.0, h]))
        step = rt.quaternion_log(rt.quaternion_multiply(rt.quaternion_conjugate(bz[0]), bz[1]))
        np.testing.assert_allclose(step / h, (TIMES[i + 1] - TIMES[i]) * v[i], atol=1e-5)


def test_cumulative_basis_matches_sympy_and_partitions() -> None:
    import sympy as sp

    from rotations import symbolic as rs

    b = rs.cumulative_bspline_basis_uniform()
    assert b.joins == (0, 0, 0)
    assert b.at_start == (sp.Rational(5, 6), sp.Rational(1, 6), 0)
    funcs = [sp.lambdify(b.u, c, "numpy") for c in b.cumulative]
    t = np.random.default_rng(26).uniform(0, 6, 150)
    seg, got = spl.cumulative_bspline_basis(t, np.arange(7.0))
    want = np.stack([f(t - seg) * np.ones_like(t) for f in funcs], axis=-1)
    np.testing.assert_allclose(got, want, atol=1e-13)
    # unequal knots: still decreasing from the left, between 0 and 1
    _, tb = spl.cumulative_bspline_basis(np.linspace(0, 6.5, 200), TIMES)
    assert np.all(tb >= -1e-15) and np.all(tb <= 1 + 1e-15) and np.all(np.diff(tb, axis=-1) <= 0)


def test_bspline_acceleration_continuous_squad_not() -> None:
    keys = _walk(seed=27)
    dt = 1e-4
    for times in (None, TIMES):
        tk = np.arange(7.0) if times is None else TIMES
        for curve, continuous in ((spl.cumulative_bspline, True), (spl.timed_squad_spline, False)):
            t = tk[1:-1, None] + dt * np.arange(-2.0, 3.0)
            alpha = spl.angular_acceleration(curve(keys, t, times), dt)
            jump = np.linalg.norm(alpha[:, 2] - alpha[:, 0], axis=-1)
            if continuous:
                assert jump.max() < 1e-2, curve.__name__
            else:
                assert jump.max() > 1e-1, curve.__name__


def test_de_casteljau_on_a_great_circle_is_slerp() -> None:
    ends = _walk(2, seed=28)
    control = rt.slerp(ends[0], ends[1], np.linspace(0, 1, 4))
    h = np.linspace(0, 1, 21)
    assert_same_rotation(spl.de_casteljau(control, h), rt.slerp(ends[0], ends[1], h), atol=1e-12)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: spl.bezier_spline(_walk(), 1.0, TIMES[:-1]), r"shape \(7,\)"),
        (lambda: spl.timed_squad_spline(_walk(), 1.0, TIMES[::-1]), "increase strictly"),
        (lambda: spl.cumulative_bspline(_walk(), 1.0, np.r_[0, 1, 1, 2, 3, 4, 5.0]), "strictly"),
        (lambda: spl.piecewise_slerp(_walk(), 1.0, np.r_[0, 1, np.nan, 2, 3, 4, 5.0]), "finite"),
        (lambda: spl.bezier_spline(_walk(), 7.0, TIMES), r"\[0, 6.5\]"),
        (lambda: spl.cumulative_bspline(_walk(), 1.0, ends="clamp"), "ends"),
        (lambda: spl.cumulative_bspline(np.zeros((3, 4)), 1.0), "non-zero"),
        (lambda: spl.bezier_spline(np.ones((1, 4)), 0.0), "n >= 2"),
        (lambda: spl.timed_squad_spline(np.ones((3, 4, 1)), 0.0), "shape"),
        (
            lambda: spl.de_casteljau(np.ones((1, 4)), 0.5),
            r"control must have shape \(\.\.\., n, 4\) with n >= 2, got shape \(1, 4\)",
        ),
        (lambda: spl.velocity_jumps(spl.squad_spline, _walk(), eps=0.5), "eps"),
        (lambda: spl.velocity_jumps(spl.squad_spline, _walk(2)), "n >= 3"),
        (lambda: spl.angular_acceleration(np.ones((2, 4)), 0.1), "n >= 3"),
        (lambda: spl.cumulative_bspline_basis(0.5, [0.0]), "n >= 2"),
    ],
)
def test_validation_of_times_and_keys(call, message) -> None:
    with pytest.raises(ValueError, match=message):
        call()
