"""The comparison machinery: harness, counts, drift, interpolation, singularities, verdict rules.

No test asserts a timing outcome (which representation is faster); only that the machinery
measures, reports and decides as specified, the decisions on synthetic inputs.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import rotations as rt
from rotations.comparison import (
    counts,
    drift,
    kernels,
    path_evenness,
    singularities,
    storage,
    timing,
    verdict,
)

# --- timing harness ---------------------------------------------------------------------------


def test_side_by_side_returns_medians_and_ratios():
    calls: list[str] = []
    cands = {
        "a": lambda: calls.append("a"),
        "b": lambda: calls.append("b") or sum(range(200)),
        "c": lambda: calls.append("c"),
    }
    res = timing.time_side_by_side(cands, n=10, repeats=4, min_time=1e-5)
    assert set(res.seconds) == {"a", "b", "c"}
    for name in cands:
        assert len(res.samples[name]) == 4
        assert res.seconds[name] == pytest.approx(np.median(res.samples[name]))
        assert res.seconds[name] > 0
        assert res.ns_per_element(name) == pytest.approx(res.seconds[name] * 1e9 / 10)
        assert res.spread(name) >= 0
    assert res.ratio("a", "b") == pytest.approx(res.seconds["a"] / res.seconds["b"])
    assert res.ratio("a", "b") * res.ratio("b", "a") == pytest.approx(1.0)


def test_side_by_side_interleaves_in_rotated_order():
    order: list[str] = []
    cands = {k: (lambda k=k: order.append(k)) for k in "xyz"}
    timing.time_side_by_side(cands, repeats=3, warmup=False)
    # One call per sample without warm-up: each repeat starts one candidate later.
    assert order == list("xyz" + "yzx" + "zxy")


def test_side_by_side_rejects_bad_arguments():
    with pytest.raises(ValueError, match="candidates"):
        timing.time_side_by_side({})
    with pytest.raises(ValueError, match="repeats"):
        timing.time_side_by_side({"a": lambda: None}, repeats=0)


def test_calibrate_number_is_a_power_of_two():
    k = timing.calibrate_number(lambda: None, min_time=1e-4)
    assert k >= 1 and k & (k - 1) == 0


def test_machine_info_and_blas_threads_are_restored():
    info = timing.machine_info()
    for key in ("python", "numpy", "system", "processor", "cores"):
        assert info[key]
    before = timing.blas_threads()
    with timing.single_threaded_blas() as changed:
        if changed:
            assert timing.blas_threads() == 1
    assert timing.blas_threads() == before


def test_operation_suite_candidates_agree():
    # Every candidate of a group computes the same rotation(s).
    suite = timing.operation_suite(50, seed=3)
    comp = {k: np.asarray(f()) for k, f in suite["compose"].items()}
    R_q = rt.matrix_from_quaternion(comp["quaternion"])
    assert np.allclose(R_q, comp["matrix"], atol=1e-12)
    assert np.allclose(rt.matrix_from_euler(comp["Euler angles"], "ZYX"), comp["matrix"], atol=1e-9)
    many = {k: np.asarray(f()) for k, f in suite["rotate many points"].items()}
    for k, v in many.items():
        assert np.allclose(v, many["matrix"], atol=1e-12), k
    each = {k: np.asarray(f()) for k, f in suite["rotate one vector each"].items()}
    assert np.allclose(each["quaternion"], each["matrix"], atol=1e-12)
    to_m = [np.asarray(f()) for f in suite["to matrix"].values()]
    for m in to_m[1:]:
        assert np.allclose(m, to_m[0], atol=1e-9)
    step = {k: np.asarray(f()) for k, f in suite["integration step"].items()}
    assert np.allclose(rt.matrix_from_quaternion(step["quaternion"]), step["matrix"], atol=1e-9)
    with pytest.raises(ValueError, match="unknown"):
        timing.operation_suite(5, ("nonsense",))


def test_measure_operations_and_choose_n():
    res = timing.measure_operations(20, ("compose",), repeats=2, min_time=1e-4)
    assert set(res) == {"compose"} and res["compose"].n == 20
    n = timing.choose_n(0.0, ("compose",), sizes=(1000, 100), probe_n=50)
    assert n == 100  # nothing fits a zero budget: the smallest size
    assert timing.choose_n(1e9, ("compose",), sizes=(1000, 100), probe_n=50) == 1000


# --- storage and counts -----------------------------------------------------------------------


def test_storage_table_reads_real_arrays():
    rows = storage.storage_table(1000)
    numbers = {r["representation"]: r["numbers"] for r in rows}
    assert numbers == {
        "matrix": 9,
        "quaternion": 4,
        "Euler angles": 3,
        "axis-angle": 4,
        "rotation vector": 3,
    }
    for r in rows:
        assert r["bytes_float64"] == 8 * r["numbers"] * 1000
        assert r["bytes_per_rotation_float32"] == 4 * r["numbers"]
    arrays = storage.representation_arrays(20, seed=1)
    R = rt.matrix_from_rotation_vector(arrays["rotation vector"])
    assert np.allclose(R, arrays["matrix"], atol=1e-12)
    assert np.allclose(rt.matrix_from_euler(arrays["Euler angles"], "ZYX"), R, atol=1e-12)


def test_count_table_beside_published():
    table = counts.count_table()
    q = counts.count_row("compose two rotations", "quaternion product")
    m = counts.count_row("compose two rotations", "3x3 matrix product")
    assert (q["mul"], q["add"], q["agrees"]) == (16, 12, True)
    assert (m["mul"], m["add"], m["agrees"]) == (27, 18, True)
    assert q["source"] == "eberly2008"
    for r in table:
        assert r["arithmetic"] == counts.arithmetic(r)
        if r["published_mul"] is None:
            assert r["agrees"] is None
    with pytest.raises(KeyError):
        counts.count_row("compose two rotations", "nonsense")


def test_rotate_many_counts_and_break_even():
    n0 = counts.break_even_vectors()
    c = counts.rotate_many_counts(n0)
    assert c["quaternion, convert once"] < c["quaternion, per vector"]
    c_before = counts.rotate_many_counts(n0 - 1)
    assert c_before["quaternion, convert once"] >= c_before["quaternion, per vector"]
    assert counts.rotate_many_counts(10)["matrix"] == 10 * 15


# --- drift ------------------------------------------------------------------------------------


def test_right_multiplication_matrix_is_the_hamilton_product():
    rng = np.random.default_rng(0)
    p, q = rng.normal(size=(30, 4)), rng.normal(size=(30, 4))
    got = (drift.right_multiplication_matrix(p) @ q[..., None])[..., 0]
    assert np.allclose(got, rt.quaternion_multiply(q, p), atol=1e-13)
    assert drift.right_multiplication_matrix(p.astype(np.float32)).dtype == np.float32


def test_renormalisations_restore_the_constraint():
    rng = np.random.default_rng(1)
    R = rt.random_rotation_matrix(40, rng) + 1e-4 * rng.normal(size=(40, 3, 3))
    gs = drift.gram_schmidt(R)
    assert rt.is_rotation_matrix(gs, atol=1e-12).all()
    assert drift.orthogonality_error(gs).max() < 1e-13 < drift.orthogonality_error(R).min()
    q = rng.normal(size=(40, 4)).astype(np.float32)
    qn = drift.normalize_quaternions(q)
    assert qn.dtype == np.float32 and drift.norm_error(qn).max() < 1e-6
    errs = drift.renormalisation_errors(200)
    for v in errs.values():
        assert v["after"] < v["before"]


def test_drift_experiment_shapes_and_bounds():
    res = drift.drift_experiment(300, n_chains=3, renorm_every=50)
    assert res.n_steps == 300 and res.steps[0] == 1
    assert set(res.errors) == {
        (k, d, r) for k in ("matrix", "quaternion") for d in ("float32", "float64") for r in (0, 1)
    }
    for key, err in res.errors.items():
        assert err.shape == res.steps.shape and np.all(err >= 0), key
        assert res.angle_errors[key] < 1e-3
    assert res.final("matrix", "float64") < 1e-12
    with pytest.raises(ValueError):
        drift.drift_experiment(0)


def test_choose_steps_is_round_and_bounded():
    n = drift.choose_steps(0.05, target=10**6, probe=200)
    assert 200 <= n <= 10**6
    assert str(n).rstrip("0") in ("1", "2", "5")
    assert drift.choose_steps(1e9, target=5000, probe=200) == 5000


# --- interpolation ----------------------------------------------------------------------------


def test_interpolation_quality_measures_speed():
    res = path_evenness.interpolation_quality(20, 33, seed=2)
    assert set(res.variation) == set(path_evenness.METHODS)
    assert res.worst_variation("slerp") < 1e-9
    assert res.median_variation("nlerp") > 1e-3
    for m in ("slerp", "nlerp", "matrix lerp + SVD"):
        assert np.abs(res.excess[m]).max() < 1e-9, m
    assert res.excess["Euler-angle lerp"].max() > 1e-3
    assert res.speed["slerp"].shape == (20, 32)


# --- singularities ----------------------------------------------------------------------------


def test_quaternion_map_is_perfectly_conditioned():
    q = rt.random_quaternion(30, np.random.default_rng(4))
    amp, cond = singularities.conditioning(rt.quaternion_canonical, rt.quaternion_canonical(q))
    assert np.allclose(amp, 0.5, atol=1e-6) and np.allclose(cond, 1.0, atol=1e-5)


def test_trouble_sweeps_find_singularities_and_cuts():
    sweeps = {(s.name, s.trouble): s for s in singularities.trouble_sweeps(np.logspace(-5, 0, 6))}
    lock = sweeps[("Euler angles", "gimbal lock")]
    assert lock.amplification[0] > 1e4 * lock.amplification[-1] / 10
    assert sweeps[("axis-angle", "identity")].amplification[0] > 1e4
    cut = sweeps[("rotation vector", "half turn")]
    assert cut.amplification.max() < 2 and cut.at_spot > 1e6
    group = singularities.group_sweep(200)
    assert set(group) == set(singularities.MAPS)
    assert group["quaternion"]["fraction"] == 0.0


# --- compiled kernels -------------------------------------------------------------------------


def _pairs(n=120, seed=11):
    rng = np.random.default_rng(seed)
    p, q = rt.random_quaternion(n, rng), rt.random_quaternion(n, rng)
    return rng, p, q, rt.matrix_from_quaternion(p), rt.matrix_from_quaternion(q)


def test_compiled_products_and_rotations_agree_with_the_package():
    rng, p, q, A, B = _pairs()
    v = rng.normal(size=(p.shape[0], 3))
    o4, o3, o9 = np.empty_like(p), np.empty_like(v), np.empty_like(A)
    kernels.quaternion_multiply(p, q, o4)
    assert np.allclose(o4, rt.quaternion_multiply(p, q), atol=1e-14)
    kernels.matrix_multiply(A, B, o9)
    assert np.allclose(o9, A @ B, atol=1e-14)
    for f in (kernels.quaternion_apply_one, kernels.quaternion_apply_one_convert):
        f(q[0], v, o3)
        assert np.allclose(o3, rt.rotate_vectors(q[0], v), atol=1e-13)
    kernels.matrix_apply_one(B[0], v, o3)
    assert np.allclose(o3, v @ B[0].T, atol=1e-13)
    for f, x in ((kernels.quaternion_apply_each, q), (kernels.quaternion_apply_each_convert, q),
                 (kernels.matrix_apply_each, B)):  # fmt: skip
        f(x, v, o3)
        assert np.allclose(o3, rt.rotate_vectors(q, v), atol=1e-13), f
    ea, eb = rt.euler_from_matrix(A, "ZYX"), rt.euler_from_matrix(B, "ZYX")
    for f in (kernels.euler_compose_via_matrix, kernels.euler_compose_via_quaternion):
        f(ea, eb, o3)
        assert np.allclose(rt.matrix_from_euler(o3, "ZYX"), A @ B, atol=1e-12), f


def test_compiled_renormalisations():
    rng, _, q, _, B = _pairs()
    noisy = B + 1e-5 * rng.normal(size=B.shape)
    nearest = rt.nearest_rotation_matrix(noisy)
    out = np.empty_like(B)
    kernels.matrix_polar_svd(noisy, out)
    assert np.allclose(out, nearest, atol=1e-13)
    kernels.matrix_bjorck(noisy, out)
    # One step squares the orthogonality error: far below the input's, not yet at rounding.
    err_in, err_out = drift.orthogonality_error(noisy).max(), drift.orthogonality_error(out).max()
    assert err_out < 1e3 * err_in**2 and err_out < 1e-3 * err_in
    kernels.matrix_gram_schmidt(noisy, out)
    assert np.allclose(out, drift.gram_schmidt(noisy), atol=1e-14)
    o4 = np.empty_like(q)
    kernels.quaternion_normalize(3.0 * q, o4)
    assert np.allclose(o4, q, atol=1e-15)
    errs = drift.renormalisation_errors(300)
    assert set(errs) == {"quaternion (divide by norm)", "matrix (Gram-Schmidt)",
                         "matrix (Björck step)", "matrix (SVD)"}  # fmt: skip
    assert errs["matrix (SVD)"]["moved"] < 1e-12 < errs["matrix (Gram-Schmidt)"]["moved"]


def test_compiled_integration_follows_a_constant_rotation():
    _, p, _, A, _ = _pairs(2)
    axis = np.array([0.6, 0.0, 0.8])
    omega = np.tile(2.0 * axis, (1000, 1))  # 2 rad/s for 1 s in steps of 1 ms
    exact = rt.matrix_from_axis_angle(axis, 2.0)
    fq, fR = np.empty(4), np.empty((3, 3))
    kernels.integrate_quaternion(p[0], omega, 1e-3, 100, fq)
    kernels.integrate_matrix(A[0], omega, 1e-3, 100, fR)
    assert np.allclose(rt.matrix_from_quaternion(fq), A[0] @ exact, atol=1e-12)
    assert np.allclose(fR, A[0] @ exact, atol=1e-12)


def test_compiled_interpolants_are_the_same_geodesic():
    rng, p, q, A, B = _pairs()
    t = rng.uniform(size=p.shape[0])
    s4, n4, g9 = np.empty_like(p), np.empty_like(p), np.empty_like(A)
    kernels.interpolate_slerp(p, q, t, s4)
    kernels.interpolate_nlerp(p, q, t, n4)
    kernels.interpolate_matrix_geodesic(A, B, t, g9)
    assert np.allclose(rt.matrix_from_quaternion(s4), g9, atol=1e-12)
    assert np.allclose(rt.matrix_from_quaternion(s4), rt.matrix_from_quaternion(rt.slerp(p, q, t)),
                       atol=1e-12)  # fmt: skip
    assert np.allclose(rt.matrix_from_quaternion(n4), rt.matrix_from_quaternion(rt.nlerp(p, q, t)),
                       atol=1e-12)  # fmt: skip
    # Near a half turn the axis comes from the symmetric part.
    h = rt.quaternion_from_axis_angle(rng.normal(size=(p.shape[0], 3)), np.pi - 1e-10)
    q2 = rt.quaternion_multiply(p, h)
    kernels.interpolate_slerp(p, q2, t, s4)
    kernels.interpolate_matrix_geodesic(A, rt.matrix_from_quaternion(q2), t, g9)
    assert np.allclose(rt.matrix_from_quaternion(s4), g9, atol=1e-7)
    quality = path_evenness.geodesic_quality(10, n_samples=9)
    assert quality["variation"]["matrix geodesic"] < 1e-9 < quality["variation"]["nlerp"]


def test_kernel_specs_counts_and_suite_cover_the_same_candidates():
    kc = counts.kernel_counts(100)
    suite = timing.compiled_suite(200)
    for job, cands in suite.items():
        assert timing.COMPILED_GROUPS[job] in cands
        for c in cands:
            assert (job, c) in kernels.KERNELS
            assert (job, c) in kc or c == "matrix (SVD)"
    assert set(kernels.KERNELS) == {(j, c) for j, cands in suite.items() for c in cands}
    # The renormalisation's cost is amortised over the cadence.
    a1 = counts.kernel_counts(1)[("integration step", "quaternion")]["arithmetic"]
    a100 = kc[("integration step", "quaternion")]["arithmetic"]
    qn = counts.arithmetic(counts.count_row("renormalise", "quaternion q"))
    assert a1 - a100 == pytest.approx(qn * 0.99)
    dec = counts.decode_counts()
    assert dec["matrix"]["arithmetic"] == 0 and dec["quaternion"]["trig"] == 0
    assert (
        dec["quaternion"]["arithmetic"]
        == counts.count_row("quaternion to matrix", "unit q")["arithmetic"]
    )
    with pytest.raises(ValueError, match="unknown"):
        timing.compiled_suite(5, ("nonsense",))


def test_prediction_rows_name_the_closer_prediction():
    res = timing.measure_compiled(2000, ("rotate many points",), repeats=3, min_time=1e-4)
    rows = timing.prediction_rows(res)
    assert {r["candidate"] for r in rows} == {"quaternion, per point", "quaternion, convert once"}
    for r in rows:
        assert r["low"] <= r["ratio"] <= r["high"]
        pred = r[r["closer"]]
        other = r["memory" if r["closer"] == "arithmetic" else "arithmetic"]
        assert abs(np.log(r["ratio"] / pred)) <= abs(np.log(r["ratio"] / other))
        assert r["off"] == pytest.approx(r["ratio"] / pred)


# --- bootstrap intervals and the verdict rules ------------------------------------------------


def _side_by_side(samples: dict[str, list[float]], n: int = 1000) -> timing.SideBySide:
    return timing.SideBySide(
        n=n,
        repeats=len(next(iter(samples.values()))),
        seconds={k: float(np.median(v)) for k, v in samples.items()},
        samples=samples,
        number={k: 1 for k in samples},
    )


def test_ratio_interval_is_deterministic_and_brackets_the_ratio():
    rng = np.random.default_rng(0)
    a = list(3.0 * (1 + 0.05 * rng.random(25)))
    b = list(1.0 * (1 + 0.05 * rng.random(25)))
    res = _side_by_side({"a": a, "b": b})
    r, lo, hi = res.ratio_interval("a", "b")
    assert res.ratio_interval("a", "b") == (r, lo, hi)
    assert lo <= r <= hi and 2.7 < lo and hi < 3.3
    assert r == pytest.approx(np.quantile(a, 0.2) / np.quantile(b, 0.2))
    # A disturbed sample (load adds time) barely moves the fast-time ratio.
    a2 = a.copy()
    a2[3] *= 10
    assert _side_by_side({"a": a2, "b": b}).ratio_interval("a", "b")[0] == pytest.approx(
        r, rel=0.05
    )


def test_decide_interval_wins_only_when_the_interval_clears_the_threshold():
    assert verdict.decide_interval(2.1, 3.0, 2.0) == "win"
    assert verdict.decide_interval(1.9, 2.5, 2.0) == "tie"  # straddles
    assert verdict.decide_interval(1.1, 1.3, 2.0) == "tie"  # below
    with pytest.raises(ValueError, match="low <= high"):
        verdict.decide_interval(3.0, 2.0, 2.0)


def test_timing_row_applies_the_interval_rule():
    rng = np.random.default_rng(1)
    fast = list(1 + 0.02 * rng.random(21))
    clear = _side_by_side({"q": fast, "m": list(3 * (1 + 0.02 * rng.random(21)))})
    row = verdict.timing_row("job", clear, {"quaternion": "q", "matrix": "m"}, 2.0, "rule")
    assert row.winner == "quaternion" and "2x" in row.rule and "N = 1,000" in row.reason
    near = _side_by_side({"q": fast, "m": list(2 * (1 + 0.02 * rng.random(21)))})
    row = verdict.timing_row("job", near, {"quaternion": "q", "matrix": "m"}, 2.0, "rule")
    assert row.winner == "tie: quaternion / matrix"
    # A tie reads the same whichever candidate was faster.
    flipped = _side_by_side({"q": list(1.1 * np.array(fast)), "m": fast})
    row = verdict.timing_row("job", flipped, {"quaternion": "q", "matrix": "m"}, 2.0, "rule")
    assert row.winner == "tie: quaternion / matrix"
    with pytest.raises(ValueError, match="two"):
        verdict.timing_row("job", clear, {"quaternion": "q"}, 2.0, "rule")


def test_store_row_is_decided_by_structure():
    m = verdict._measure_store(verdict.Context(verdict.Config(storage_n=10)))
    row = verdict._decide_store(m, verdict.THRESHOLD)
    reps = m["reps"]
    assert row.winner == "quaternion"
    # The three-number rivals of the parametrization table are all in the row.
    assert {"rotation vector", "Gibbs", "MRP", "Cayley", "Euler angles"} <= set(reps)
    for rep in ("rotation vector", "Gibbs", "MRP", "Cayley", "Euler angles"):
        assert rep in row.reason
    # Every three-number representation is singular or jumps (Stuelpnagel 1964): none is
    # global and continuous; the quaternion and the matrix are.
    for rep, v in reps.items():
        if v["numbers"] == 3:
            assert not verdict.continuous(v), rep
    assert verdict.continuous(reps["quaternion"]) and verdict.continuous(reps["matrix"])
    # The table marks the canonical MRP and rotation vector as not singular: they jump instead.
    assert not reps["MRP"]["singular"] and reps["MRP"]["jumps"]
    assert not reps["rotation vector"]["singular"] and reps["rotation vector"]["jumps"]
    # The best three-number choice: MRP (composition closed-form, unlike the rotation vector).
    assert verdict.best_three(reps) == "MRP" and "best three-number choice MRP" in row.reason
    # If the MRP did not have to jump it would win with 3 numbers; if it were singular, the
    # rotation vector would be the best three-number choice.
    m2 = m | {"reps": reps | {"MRP": reps["MRP"] | {"jumps": False}}}
    assert verdict._decide_store(m2, verdict.THRESHOLD).winner == "MRP"
    assert verdict.best_three(reps | {"MRP": reps["MRP"] | {"singular": True}}) == (
        "rotation vector"
    )
    # The storage arrays hold as many numbers as the table says.
    for rep, n in m["stored"].items():
        assert reps[rep]["numbers"] == n


def test_accuracy_guard_turns_a_less_accurate_winner_into_a_tie():
    fast = [1.0, 1.01, 0.99, 1.0, 1.02] * 4
    res = _side_by_side({"quaternion": fast, "matrix": list(3 * np.array(fast))})
    m = {
        "integration_timing": res,
        "integration_angle_error": {"quaternion": 1e-6, "matrix": 1e-6},
        "integration_drift_float32": {"quaternion": 1e-7, "matrix": 1e-5},
        "integration_steps": 100, "integration_gyro_steps": 100,
    }  # fmt: skip
    assert verdict._decide_integrate(m, 2.0).winner == "quaternion"
    worse = m | {"integration_angle_error": {"quaternion": 1e-5, "matrix": 1e-6}}
    assert verdict._decide_integrate(worse, 2.0).winner == "tie: quaternion / matrix"


# The verdict's own timing configuration (a smaller batch puts some ratios close to the
# threshold, where a row can rightly fall either side); the other measurements are small.
SMALL = dataclasses.replace(
    verdict.LIGHT, drift_steps=300, interp_pairs=8, group_samples=50, storage_n=100,
    gyro_seconds=2.0,
)  # fmt: skip


def test_verdict_is_the_same_when_measured_twice():
    first = verdict.build_verdict(verdict.collect_measurements(SMALL))
    second = verdict.build_verdict(verdict.collect_measurements(SMALL))
    assert [r.task for r in first] == [t.name for t in verdict.TASKS]
    differ = [(a.task, a.reason, b.reason) for a, b in zip(first, second, strict=True)
              if a.winner != b.winner]  # fmt: skip
    assert not differ, differ
    for r in first:
        assert r.rule and any(ch.isdigit() for ch in r.reason), r
    # The rows of the later chapters are in the table, decided from per-repeat samples.
    names = [r.task for r in first]
    assert {"estimate from measurements", "average", "integrate angular velocity"} <= set(names)


def test_new_rows_read_the_chapters_measurements():
    m = verdict.collect_measurements(SMALL, tasks=[t for t in verdict.TASKS if t.name in (
        "integrate angular velocity", "estimate from measurements", "average")])  # fmt: skip
    integ = m["integrate angular velocity"]
    res = integ["integration_timing"]
    assert set(res.samples) == {"quaternion", "matrix"} and res.repeats == SMALL.stream_repeats
    assert res.n == SMALL.integration_steps == integ["integration_steps"]
    # The exact schemes of both representations follow the same coning attitude.
    err = integ["integration_angle_error"]
    assert abs(err["quaternion"] - err["matrix"]) < 1e-12
    est, avg = m["estimate from measurements"], m["average"]
    assert est["timing"].n == SMALL.wahba_problems and avg["timing"].n == SMALL.average_sets
    assert set(est["candidates"]["quaternion"]) <= set(est["timing"].samples)
    assert est["max difference"] < 1e-9 and avg["max difference"] < 1e-9
    rows = verdict.build_verdict(m, tasks=[t for t in verdict.TASKS if t.name in m])
    for r in rows:
        assert f"{SMALL.stream_repeats} interleaved repeats" in r.reason, r


def test_a_task_from_elsewhere_joins_the_table():
    def measure(ctx):
        return {"result": _side_by_side({"a": [1.0] * 5, "b": [5.0] * 5}), "n": ctx.config.n_large}

    def decide(m, threshold):
        return verdict.timing_row("new job", m["result"], {"quaternion": "a", "matrix": "b"},
                                  threshold, "cheaper")  # fmt: skip

    tasks = (verdict.Task("new job", measure, decide),)
    m = verdict.collect_measurements(verdict.Config(storage_n=10), tasks=tasks)
    rows = verdict.build_verdict(m, tasks=tasks)
    assert [r.winner for r in rows] == ["quaternion"] and m["new job"]["n"] == 10**6
    assert verdict.build_verdict(m, threshold=10.0, tasks=tasks)[0].winner.startswith("tie")


def test_compiled_figure_draws_one_bar_per_candidate():
    import matplotlib

    matplotlib.use("Agg")
    from rotations.figures import comparison as figures

    res = timing.measure_compiled(500, ("compose", "rotate many points"), repeats=3, min_time=1e-4)
    rows = timing.prediction_rows(res)
    fig = figures.compiled_figure(rows)
    ax = fig.axes[0]
    assert len(ax.patches) == len(rows) == 3
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels[0] == "compose: quaternion / matrix"
