"""The ledger of the book's own claims: each key sentence of a chapter, and the check behind it.

The essay is audited claim by claim (:mod:`.claims`); this module holds the book to the same
rule. Every entry is one sentence a chapter states as a checkable fact (a direction, a sign, a
number, "only", "every", an exercise's answer), paraphrased, with

* ``anchor``: a string that occurs in a ``remove-cell`` code cell of that chapter, the hidden
  assertion that ties the sentence to the code when the chapter executes (a test checks that
  the anchor is there, so an entry cannot point at a check that was deleted);
* ``check``: the same fact recomputed here, independently of the chapter, from the package;
  the audit chapter runs every check when the book builds and shows the computed evidence.

``issue`` marks the entries added when an error in the prose was found and fixed (the items of
the prose review); ``needs`` names a change the check depends on that lives on another branch.

Conventions: as the book (right-handed axes, active rotations of column vectors, radians,
Hamilton quaternions stored scalar first; intrinsic ``"ZYX"`` is ``R_z(yaw) R_y(pitch) R_x(roll)``).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import rotations as rt

from .checks import NUMERIC, SYMPY, CheckResult, _e

__all__ = [
    "BOOK_CLAIMS",
    "NOTEBOOKS",
    "BookClaim",
    "anchor_problems",
    "ledger_table",
    "run_ledger",
]

NOTEBOOKS = Path(__file__).resolve().parents[3] / "notebooks"


@dataclass(frozen=True)
class BookClaim:
    """One checkable sentence of the book.

    Attributes
    ----------
    chapter : str
        The chapter's label (a key of :data:`rotations.audit.claims.CHAPTERS`).
    section : str
        The label of the section that states it.
    statement : str
        The sentence, paraphrased (MyST Markdown).
    anchor : str
        A string that occurs in a ``remove-cell`` cell of the chapter: the hidden assertion.
    check : callable () -> CheckResult
        The fact recomputed from the package.
    issue : int or None
        The item of the prose review (issue 12) the entry fixed, if any.
    needs : str
        A change on another branch the check depends on ("" if none).
    """

    chapter: str
    section: str
    statement: str
    anchor: str
    check: Callable[[], CheckResult]
    issue: int | None = None
    needs: str = ""


def _rng(seed: int) -> np.random.Generator:
    return np.random.default_rng(seed)


def _ok(passed: bool, evidence: str, method: str = NUMERIC) -> CheckResult:
    return CheckResult(bool(passed), evidence, method)


# ---- the checks ---------------------------------------------------------------------------


def _cube_counts() -> CheckResult:
    from ..figures.objects import topology
    from ..models import cube, icosphere

    c, s = topology(cube()), topology(icosphere(2))
    chi = (c.euler_characteristic, s.euler_characteristic)
    return _ok(
        (c.V, c.E, c.F) == (8, 12, 6) and chi == (2, 2),
        f"cube V, E, F = {c.V}, {c.E}, {c.F}; chi = {chi[0]} (cube), {chi[1]} (icosphere)",
    )


def _icosphere_on_sphere() -> CheckResult:
    from ..models import icosphere

    gap = max(
        float(np.abs(np.linalg.norm(icosphere(n).vertices, axis=1) - 1).max()) for n in range(5)
    )
    return _ok(gap < 1e-15, f"largest | |v| - 1 | over levels 0-4: {_e(gap)}")


def _order_differs() -> CheckResult:
    rng = _rng(21)
    t, p = rng.normal(size=3), rng.normal(size=(100, 3))
    R = rt.elementary_matrix("z", np.pi / 2)
    d = (p + t) @ R.T - (p @ R.T + t)
    err = float(np.abs(d - (R - np.eye(3)) @ t).max())
    return _ok(err < 1e-12, f"(R - I) t matches at 100 points to {_e(err)}")


def _pivot_exercise() -> CheckResult:
    rng = _rng(22)
    worst = 0.0
    for theta in rng.uniform(0.1, 2 * np.pi - 0.1, 50):
        R2 = rt.elementary_matrix("z", theta)[:2, :2]
        worst = max(worst, abs(np.linalg.det(np.eye(2) - R2) - 2 * (1 - np.cos(theta))))
    at_turn = abs(np.linalg.det(np.eye(2) - rt.elementary_matrix("z", 2 * np.pi)[:2, :2]))
    return _ok(
        worst < 1e-12 and at_turn < 1e-15,
        f"det(I - R) = 2(1 - cos) to {_e(worst)}; at a whole turn {_e(at_turn)}",
    )


def _so3() -> CheckResult:
    rng = _rng(23)
    a = rng.uniform(-np.pi, np.pi, (100, 3))
    R = (
        rt.elementary_matrix("x", a[:, 0])
        @ rt.elementary_matrix("y", a[:, 1])
        @ rt.elementary_matrix("z", a[:, 2])
    )
    orth = float(np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max())
    det = float(np.abs(np.linalg.det(R) - 1).max())
    return _ok(orth < 1e-12 and det < 1e-12, f"|RᵀR - I| {_e(orth)}, |det R - 1| {_e(det)}")


def _commuting_pairs() -> CheckResult:
    def commute(a: float, b: float) -> bool:
        Rz, Rx = rt.elementary_matrix("z", a), rt.elementary_matrix("x", b)
        return bool(np.abs(Rz @ Rx - Rx @ Rz).max() < 1e-12)

    rng = _rng(24)
    pairs = rng.uniform(0.01, np.pi - 0.01, (100, 2))
    ok = commute(np.pi, np.pi) and commute(0.0, 1.0) and commute(1.0, 0.0)
    ok = ok and not any(commute(a, b) for a, b in pairs) and not commute(np.pi, np.pi / 2)
    return _ok(ok, "commute at (0, b), (a, 0), (π, π); not at 100 random pairs nor (π, π/2)")


def _signs_of_the_angles() -> CheckResult:
    yaw = (rt.elementary_matrix("z", 0.1) @ [1.0, 0, 0])[1]
    pitch = (rt.elementary_matrix("y", 0.1) @ [1.0, 0, 0])[2]
    roll = (rt.elementary_matrix("x", 0.1) @ [0, 1.0, 0])[2]
    return _ok(
        yaw > 0 and pitch < 0 and roll > 0,
        f"nose y after +yaw {yaw:+.3f}, nose z after +pitch {pitch:+.3f}, "
        f"left wing z after +roll {roll:+.3f}",
    )


def _ned_enu() -> CheckResult:
    rng = _rng(25)
    a = rng.uniform(-np.pi, np.pi, (100, 3))
    F = np.diag([1.0, -1.0, -1.0])
    G = np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, -1]])
    R = rt.matrix_from_euler(a, "ZYX")
    nwu = float(np.abs(F @ R @ F - rt.matrix_from_euler(a * [-1, -1, 1], "ZYX")).max())
    enu = float(
        np.abs(G @ R @ F - rt.matrix_from_euler(a * [-1, -1, 1] + [np.pi / 2, 0, 0], "ZYX")).max()
    )
    return _ok(
        nwu < 1e-12 and enu < 1e-12 and np.isclose(np.linalg.det(G), 1),
        f"F R F (north-west-up to NED) to {_e(nwu)}; G R F (ENU to NED) to {_e(enu)}",
    )


def _intrinsic_extrinsic() -> CheckResult:
    rng = _rng(26)
    a = rng.uniform(-np.pi, np.pi, (100, 3))
    err = float(
        np.abs(rt.matrix_from_euler(a, "ZYX") - rt.matrix_from_euler(a[:, ::-1], "xyz")).max()
    )
    return _ok(err < 1e-12, f"ZYX (ψ, θ, φ) = xyz (φ, θ, ψ) to {_e(err)} at 100 triples")


def _skew_generator() -> CheckResult:
    from scipy.linalg import expm

    h, worst = 1e-6, 0.0
    for k, axis in enumerate("xyz"):
        K = (rt.elementary_matrix(axis, h) - rt.elementary_matrix(axis, -h)) / (2 * h)
        cross = np.stack([np.cross(np.eye(3)[k], e) for e in np.eye(3)], axis=1)
        worst = max(
            worst,
            float(np.abs(K - cross).max()),
            float(np.abs(expm(0.7 * K) - rt.elementary_matrix(axis, 0.7)).max()),
        )
    return _ok(worst < 1e-8, f"dR_k/dt at 0 = [e_k]×, e^(0.7 K_k) = R_k(0.7), to {_e(worst)}")


def _rate_rank() -> CheckResult:
    import sympy as sp

    from .. import symbolic as rs

    t2 = rs.euler_symbols()[1]
    ranks = (rs.euler_jacobian_rank("ZYX"), rs.euler_jacobian_rank("ZYX", {t2: sp.pi / 2}))
    det = rs.euler_rate_determinant("ZYX")
    return _ok(
        ranks == (3, 2) and sp.simplify(det + sp.cos(t2)) == 0,
        f"det E = {det}; rank {ranks[0]} generically, {ranks[1]} at pitch π/2",
        SYMPY,
    )


def _lost_direction() -> CheckResult:
    from ..figures.gimbal import numeric_rate_matrix

    rng = _rng(27)
    yaw, roll = rng.uniform(-np.pi, np.pi, (2, 100))
    roll[:2] = [np.pi / 2, 0.0]
    angles = np.stack([yaw, np.full(100, np.pi / 2), roll], -1)
    n = np.stack([np.zeros(100), np.sin(roll), np.cos(roll)], -1)  # R_x(-roll) e_z
    null = float(np.abs(np.einsum("nji,nj->ni", numeric_rate_matrix(angles), n)).max())
    world = np.einsum("nij,nj->ni", rt.matrix_from_euler(angles, "ZYX"), n)
    to_world = float(np.abs(world - rt.elementary_matrix("z", yaw) @ [1.0, 0, 0]).max())
    # At the still (yaw 40°, pitch 90°, roll 30°): the left singular vector of the zero singular
    # value of E, found by the SVD, against the body z axis.
    u, sigma, _ = np.linalg.svd(numeric_rate_matrix(np.radians([40.0, 90.0, 30.0])))
    still = float(np.degrees(np.arccos(abs(u[:, -1] @ [0.0, 0.0, 1.0]))))
    return _ok(
        null < 1e-12 and to_world < 1e-12 and abs(still - 30) < 1e-9 and sigma[-1] < 1e-12,
        f"Eᵀ n = 0 to {_e(null)} for every roll (cos φ = 0 included); R n = R_z(ψ) e_x to "
        f"{_e(to_world)}; angle to body z at roll 30°: {still:.0f}°",
    )


def _gain(deg: float, yaw: float = 0.0, roll: float = 0.0) -> float:
    from ..figures.gimbal import numeric_rate_matrix

    E = numeric_rate_matrix([yaw, np.radians(deg), roll])
    return float(np.linalg.norm(np.linalg.inv(E), 2))


def _apollo_gain() -> CheckResult:
    from ..figures.gimbal import APOLLO_LOCK_DEG, APOLLO_WARNING_DEG

    warn, lock = _gain(APOLLO_WARNING_DEG, 1.0, -2.0), _gain(APOLLO_LOCK_DEG, 0.3, 0.4)
    formula = [
        1 / np.sqrt(1 - np.sin(np.radians(d))) for d in (APOLLO_WARNING_DEG, APOLLO_LOCK_DEG)
    ]
    ok = np.allclose([warn, lock], formula, rtol=0, atol=1e-9)
    return _ok(
        ok and (round(warn, 2), round(lock, 1)) == (4.07, 16.2),
        f"‖E⁻¹‖₂ = {warn:.3g} at {APOLLO_WARNING_DEG:.0f}°, {lock:.3g} at {APOLLO_LOCK_DEG:.0f}°"
        f" (1/cos θ would give {1 / np.cos(np.radians(APOLLO_WARNING_DEG)):.2g}, "
        f"{1 / np.cos(np.radians(APOLLO_LOCK_DEG)):.3g})",
    )


def _apollo_exercise() -> CheckResult:
    from ..figures.gimbal import APOLLO_LOCK_DEG, APOLLO_WARNING_DEG

    angle = float(np.degrees(np.arcsin(0.99)))
    return _ok(
        abs(_gain(angle) - 10) < 1e-9 and APOLLO_WARNING_DEG < angle < APOLLO_LOCK_DEG,
        f"‖E⁻¹‖₂ = 10 at {angle:.1f}°",
    )


def _every_sequence_locks() -> CheckResult:
    import sympy as sp

    from .. import symbolic as rs

    t2 = rs.euler_symbols()[1]
    bad = []
    for seq in ("XYZ", "ZYX", "XYX", "ZXZ"):
        zeros = sorted(
            sp.solveset(
                rs.euler_rate_determinant(seq),
                t2,
                sp.Interval(0, sp.pi) if seq[0] == seq[2] else sp.Interval(-sp.pi / 2, sp.pi / 2),
            ),
            key=float,
        )
        expected = [0, sp.pi] if seq[0] == seq[2] else [-sp.pi / 2, sp.pi / 2]
        if zeros != expected:
            bad.append(seq)
    return _ok(
        not bad, "Tait-Bryan det E = 0 at ±π/2, proper Euler at 0 and π (XYZ, ZYX, XYX, ZXZ)", SYMPY
    )


def _three_numbers() -> CheckResult:
    u = np.array([0.6, 0.0, 0.8])
    before = rt.rotation_vector_from_matrix(rt.matrix_from_axis_angle(u, np.pi - 1e-6))
    after = rt.rotation_vector_from_matrix(rt.matrix_from_axis_angle(u, np.pi + 1e-6))
    jump = float(np.linalg.norm(before - after))

    def rank(r: np.ndarray, h: float = 1e-6) -> int:
        cols = [
            (
                rt.matrix_from_rotation_vector(r + h * e)
                - rt.matrix_from_rotation_vector(r - h * e)
            ).ravel()
            / (2 * h)
            for e in np.eye(3)
        ]
        return int(np.linalg.matrix_rank(np.stack(cols, -1), tol=1e-6))

    ranks = (rank(np.pi * u), rank(2 * np.pi * u))
    shift = np.linspace(-3, 3, 7)[:, None] * [1, 0, 1]
    line = rt.matrix_from_euler(np.array([0.3, np.pi / 2, -0.2]) + shift, "ZYX")
    same = float(np.abs(line - line[0]).max())
    return _ok(
        abs(jump - 2 * np.pi) < 1e-5 and ranks == (3, 1) and same < 1e-12,
        f"rotation-vector jump {jump:.4g} across a half turn; exp rank {ranks[0]} at |r| = π, "
        f"{ranks[1]} at 2π; a circle of ZYX triples at lock gives one matrix ({_e(same)})",
    )


def _lerp_determinant() -> CheckResult:
    t = np.linspace(0, 1, 201)
    worst = 0.0
    for theta in (0.5, 2.0, np.pi):
        M = rt.matrix_lerp(np.eye(3), rt.elementary_matrix("z", theta), t)
        det = np.linalg.det(M)
        worst = max(worst, float(np.abs(det - (1 - 2 * t * (1 - t) * (1 - np.cos(theta)))).max()))
        if t[np.argmin(det)] != 0.5:
            worst = np.inf
    half = float(np.linalg.det(rt.matrix_lerp(np.eye(3), rt.elementary_matrix("z", np.pi), 0.5)))
    return _ok(
        worst < 1e-12 and abs(half) < 1e-15,
        f"det M(t) = 1 - 2t(1-t)(1 - cos θ) to {_e(worst)}, smallest at t = 1/2; "
        f"{abs(half):.0e} for a half turn",
    )


def _no_sequence_shortest() -> CheckResult:
    from ..figures.keyframe_paths import sequence_lengths

    lengths = sequence_lengths()
    shortest = min(min(v) for v in lengths.values())
    return _ok(
        shortest > 1 + 1e-3,
        f"shortest Euler-lerp path over {len(lengths)} sequences: {shortest:.3f} × the geodesic",
    )


def _exponential() -> CheckResult:
    from scipy.linalg import expm

    rng = _rng(28)
    r = rng.normal(size=(50, 3)) * 3

    def cross(v: np.ndarray) -> np.ndarray:
        return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])

    err = max(float(np.abs(expm(cross(v)) - rt.matrix_from_rotation_vector(v)).max()) for v in r)
    return _ok(
        err < 1e-12,
        f"expm([r]×) = matrix_from_rotation_vector(r) to {_e(err)}, |r| up to "
        f"{np.linalg.norm(r, axis=1).max():.1f}",
    )


def _common_axis() -> CheckResult:
    u = np.array([1.0, 2.0, -2.0]) / 3
    small = rt.rotation_vector_from_matrix(
        rt.matrix_from_rotation_vector(0.9 * u) @ rt.matrix_from_rotation_vector(0.4 * u)
    )
    big = rt.rotation_vector_from_matrix(
        rt.matrix_from_rotation_vector(2.0 * u) @ rt.matrix_from_rotation_vector(1.5 * u)
    )
    ok = np.allclose(small, 1.3 * u, atol=1e-12) and np.allclose(
        big, (3.5 - 2 * np.pi) * u, atol=1e-12
    )
    return _ok(ok, "0.4 + 0.9 rad about one axis: 1.3 rad; 2 + 1.5 rad: reported as 3.5 - 2π")


def _hamilton_table() -> CheckResult:
    e = np.eye(4)
    cyc = all(
        np.allclose(rt.quaternion_multiply(e[a], e[b]), e[c])
        for a, b, c in ((1, 2, 3), (2, 3, 1), (3, 1, 2))
    )
    anti = all(
        np.allclose(rt.quaternion_multiply(e[b], e[a]), -e[c])
        for a, b, c in ((1, 2, 3), (2, 3, 1), (3, 1, 2))
    )
    return _ok(cyc and anti, "ij = k, jk = i, ki = j and ji = -k, kj = -i, ik = -j")


def _commute_parallel() -> CheckResult:
    rng = _rng(29)
    p = rng.normal(size=(100, 4))
    q = np.hstack([rng.normal(size=(100, 1)), rng.normal(size=(100, 1)) * p[:, 1:]])
    comm = rt.quaternion_multiply(p, q) - rt.quaternion_multiply(q, p)
    r = rt.random_quaternion(100, rng)
    gap = np.linalg.norm(rt.quaternion_multiply(p, r) - rt.quaternion_multiply(r, p), axis=1)
    two_cross = 2 * np.linalg.norm(np.cross(p[:, 1:], r[:, 1:]), axis=1)
    ok = np.abs(comm).max() < 1e-12 and np.allclose(gap, two_cross, atol=1e-12)
    return _ok(ok, "pq - qp = 2 p_v × q_v: zero for parallel vector parts, at 100 pairs each")


def _canonical_conversions() -> CheckResult:
    rng = _rng(30)

    def canonical(q: np.ndarray) -> bool:
        return bool(np.array_equal(rt.quaternion_canonical(q), q))

    outputs = {
        "euler": rt.quaternion_from_euler(rng.uniform(-np.pi, np.pi, (200, 3)), "ZYX"),
        "matrix": rt.quaternion_from_matrix(
            rt.matrix_from_quaternion(rt.random_quaternion(200, rng))
        ),
        "axis_angle": rt.quaternion_from_axis_angle(
            rng.normal(size=(200, 3)), rng.uniform(-4 * np.pi, 4 * np.pi, 200)
        ),
        "rotation_vector": rt.quaternion_from_rotation_vector(rng.normal(size=(200, 3))),
    }
    failing = [k for k, q in outputs.items() if not canonical(q)]
    return _ok(
        not failing,
        "every quaternion_from_* output canonical at 200 inputs each"
        + (f"; not yet: {', '.join(failing)}" if failing else ""),
    )


def _double_cover() -> CheckResult:
    # The path followed continuously, (cos(a/2), sin(a/2) z): the conversions return the
    # canonical sign, which would hide the double cover.
    q0, q360, q720 = (
        np.array([np.cos(a / 2), 0, 0, np.sin(a / 2)]) for a in (0, 2 * np.pi, 4 * np.pi)
    )
    qs = rt.random_quaternion(100, _rng(31))
    same = float(np.abs(rt.matrix_from_quaternion(-qs) - rt.matrix_from_quaternion(qs)).max())
    ok = abs(np.linalg.norm(q360 - q0) - 2) < 1e-12 and np.linalg.norm(q720 - q0) < 1e-12
    return _ok(
        ok and same < 1e-15,
        f"R(-q) = R(q) to {_e(same)}; |q(360°) - q(0)| = "
        f"{np.linalg.norm(q360 - q0):.3g}, |q(720°) - q(0)| = {np.linalg.norm(q720 - q0):.0e}",
    )


def _shepperd() -> CheckResult:
    from ..figures.quaternion_rotation import inverse_error_sweep

    sweep = inverse_error_sweep(np.logspace(-12, 0, 25), n_axes=10, seed=9)
    finite = ~np.isnan(sweep["naive"])
    first_fail = float(sweep["delta"][~finite].max())
    ok = sweep["shepperd"].max() < 1e-15 and (~finite[sweep["delta"] <= first_fail]).all()
    return _ok(
        ok,
        f"Shepperd's error at most {sweep['shepperd'].max():.0e}; the naive formula "
        f"fails for every δ ≤ {_e(first_fail)}",
    )


def _costs() -> CheckResult:
    from ..symbolic.costs import operation_cost

    names = (
        "quaternion product",
        "matrix product",
        "matrix times vector",
        "cross-product form of the sandwich",
        "sandwich with a pure vector (zero parts skipped)",
        "two full Hamilton products",
    )
    c = {n: operation_cost(n) for n in names}
    got = [(c[n]["mul"], c[n]["add"]) for n in names]
    ok = got == [(16, 12), (27, 18), (9, 6), (15, 12), (24, 17), (32, 24)]
    return _ok(
        ok and c["cross-product form of the sandwich"]["scale"] == 3,
        "; ".join(f"{n}: {m}/{a}" for n, (m, a) in zip(names, got, strict=True)),
        SYMPY,
    )


def _jpl_product() -> CheckResult:
    from ..figures.conventions import jpl_multiply

    rng = _rng(32)
    p, q = rng.normal(size=(2, 100, 4))
    gap = float(np.abs(jpl_multiply(p, q) - rt.quaternion_multiply(q, p)).max())
    return _ok(gap < 1e-12, f"p ⊗ q = q p (Hamilton) to {_e(gap)} at 100 pairs")


def _handedness_probe() -> CheckResult:
    from ..figures.conventions import UNITY_STYLE_ADAPTER, probe_conventions, scipy_adapter

    unity, scipy = probe_conventions(UNITY_STYLE_ADAPTER), probe_conventions(scipy_adapter())
    keys = ("scalar", "ij", "z90_x", "compose")
    same = all(unity[k] == scipy[k] for k in keys)
    return _ok(
        same and unity["z90_x"] == "+y",
        "Unity's left-handed formulas and SciPy answer alike: "
        + ", ".join(f"{k}: {unity[k]}" for k in keys),
    )


def _row_vectors_and_direction() -> CheckResult:
    t = 0.7
    M = np.array([[np.cos(t), np.sin(t), 0.0], [-np.sin(t), np.cos(t), 0.0], [0.0, 0.0, 1.0]])
    rows = np.allclose(M, rt.elementary_matrix("z", t).T)
    image = np.array([1.0, 0, 0]) @ M
    qs = rt.random_quaternion(100, _rng(33))
    inverse = np.allclose(
        np.swapaxes(rt.matrix_from_quaternion(qs), -1, -2),
        rt.matrix_from_quaternion(rt.quaternion_conjugate(qs)),
        atol=1e-12,
    )
    return _ok(
        rows and inverse and np.allclose(image, [np.cos(t), np.sin(t), 0]),
        f"XMMatrixRotationZ(0.7) = R_z(0.7)ᵀ, (1, 0, 0) M = ({image[0]:.3f}, {image[1]:.3f}, 0); "
        "R(q*) = R(q)ᵀ",
    )


def _mirror() -> CheckResult:
    qs = rt.random_quaternion(100, _rng(34))
    F = np.diag([1.0, 1.0, -1.0])
    err = float(
        np.abs(
            F @ rt.matrix_from_quaternion(qs) @ F - rt.matrix_from_quaternion(qs * [1, -1, -1, 1])
        ).max()
    )
    return _ok(
        err < 1e-12, f"M R(w, x, y, z) M = R(w, -x, -y, z) for M = diag(1, 1, -1), to {_e(err)}"
    )


# ---- the ledger ---------------------------------------------------------------------------

_B = BookClaim
BOOK_CLAIMS: tuple[BookClaim, ...] = (
    _B(
        "ch-objects",
        "sec-objects-euler",
        "The cube has 8 vertices, 12 edges and 6 faces, and $V - E + F = 2$ for "
        "it and the icosphere.",
        'tops["cube"].euler_characteristic == 2',
        _cube_counts,
    ),
    _B(
        "ch-objects",
        "sec-objects-detail",
        "Every vertex of the icosphere lies exactly on the unit sphere, at every level.",
        "Every vertex then lies exactly on the sphere",
        _icosphere_on_sphere,
    ),
    _B(
        "ch-transformations",
        "sec-transformations-order",
        "Translating then rotating differs from rotating then translating by the "
        "constant $(R - I)t$.",
        "The differences are the constant vectors",
        _order_differs,
    ),
    _B(
        "ch-transformations",
        "sec-transformations-pivot",
        "A turn about $z$ then an in-plane translation is a turn about one "
        "pivot, unless the angle is a "
        "whole number of turns ($\\det(I - R) = 2(1 - \\cos\\theta)$).",
        "A turn about z then an in-plane translation",
        _pivot_exercise,
    ),
    _B(
        "ch-rotation-matrices",
        "sec-matrices-so3",
        "Every product of elementary rotations is orthogonal with determinant $+1$.",
        "np.abs(np.linalg.det(mats) - 1).max()",
        _so3,
    ),
    _B(
        "ch-rotation-matrices",
        "sec-matrices-composition-order",
        "$R_z(\\alpha)$ and $R_x(\\beta)$ commute exactly when $\\alpha \\equiv "
        "0$, $\\beta \\equiv 0$, or "
        "both are half turns.",
        "R_z(a) and R_x(b) commute exactly when",
        _commuting_pairs,
    ),
    _B(
        "ch-euler-angles",
        "sec-euler-aircraft",
        "Positive yaw swings the nose left, positive pitch lowers it, positive "
        "roll lifts the left wing.",
        "positive yaw: nose to the left",
        _signs_of_the_angles,
    ),
    _B(
        "ch-euler-angles",
        "sec-euler-aircraft",
        "The flip to NED assumes a north-west-up world; REP 103's world is ENU, "
        "and from it NED has "
        "heading $90° - \\psi$, pitch $-\\theta$, the same roll.",
        "eq-euler-enu-ned from",
        _ned_enu,
        issue=7,
    ),
    _B(
        "ch-euler-angles",
        "sec-euler-intrinsic-extrinsic",
        'Intrinsic `"ZYX"` with (yaw, pitch, roll) is extrinsic `"xyz"` with (roll, pitch, yaw).',
        "ZYX is R_z R_y R_x, and equals extrinsic xyz",
        _intrinsic_extrinsic,
    ),
    _B(
        "ch-euler-angles",
        "sec-euler-not-vector",
        "The skew generator $K_k = dR_k/dt|_0$ is the cross product with the axis, and "
        "$R_k(t) = e^{tK_k}$.",
        "The exercise's skew generators",
        _skew_generator,
        issue=5,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-jacobian",
        "$\\det E = -\\cos\\theta$: the rate matrix has rank 3, and rank 2 at pitch $\\pm 90°$.",
        "assert (rank_generic, rank_lock) == (3, 2)",
        _rate_rank,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-jacobian",
        "At lock the lost direction is $R_x(-\\phi)e_z$ in the body, "
        "$R_z(\\psi)e_x$ in the world, for "
        "every roll; it is body $z$ only for roll $\\equiv 0 \\pmod \\pi$ (30° away at the still).",
        "The lost direction, for every roll",
        _lost_direction,
        issue=1,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-apollo",
        "By the one measure $\\|E^{-1}\\|_2 = 1/\\sqrt{1 - |\\sin\\theta|}$ the "
        "rates are amplified "
        "4.07 times at the warning angle and 16.2 times at the lock angle.",
        "The amplification is ||E^-1||_2",
        _apollo_gain,
        issue=2,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-apollo",
        "Exercise 5.3: $\\|E^{-1}\\|_2$ reaches 10 at $\\arcsin 0.99 \\approx 81.9°$, between the "
        "thresholds.",
        "assert abs(rate_gain(ten_angle) - 10)",
        _apollo_exercise,
        issue=2,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-every-sequence",
        "Every sequence locks: Tait-Bryan at a middle angle of $\\pm\\pi/2$, "
        "proper Euler at $0$ and "
        "$\\pi$.",
        "assert zeros == expected and ranks == {2}",
        _every_sequence_locks,
    ),
    _B(
        "ch-gimbal-lock",
        "sec-gimbal-every-sequence",
        "No three-number description is global and non-singular: Euler angles repeat at lock, the "
        "rotation vector jumps at $|r| = \\pi$, its exponential is singular at $|r| = 2\\pi$.",
        "Part 1 seen on the two descriptions",
        _three_numbers,
        issue=8,
    ),
    _B(
        "ch-interpolation-problem",
        "sec-interp-matrix-lerp",
        "Matrix lerp has $\\det M(t) = 1 - 2t(1-t)(1 - \\cos\\theta_{01})$, smallest at $t = 1/2$, "
        "zero for a half turn.",
        "falls to ... at t = 1/2",
        _lerp_determinant,
    ),
    _B(
        "ch-interpolation-problem",
        "sec-interp-sequence",
        "No Euler sequence, as reported or unwrapped, reaches the shortest path.",
        "no sequence reaches the shortest path",
        _no_sequence_shortest,
    ),
    _B(
        "ch-axis-angle",
        "sec-axis-rotation-vector",
        "The rotation vector's map is the matrix exponential $e^{[r]_\\times}$.",
        "eq-axis-exponential: expm",
        _exponential,
        issue=5,
    ),
    _B(
        "ch-axis-angle",
        "sec-axis-composition",
        "For a common axis rotation vectors add; a sum beyond the ball is reported shortened by a "
        "whole turn.",
        "when the sum leaves the principal ball",
        _common_axis,
    ),
    _B(
        "ch-quaternion-algebra",
        "sec-quat-basis-products",
        "Round the cycle $i \\to j \\to k$ the product is the third unit, "
        "against it minus the third.",
        "quaternion_multiply(basis[a], basis[b])",
        _hamilton_table,
    ),
    _B(
        "ch-quaternion-algebra",
        "sec-quat-noncommutative",
        "Two quaternions commute exactly when their vector parts are parallel.",
        "Commute exactly when the vector parts are parallel",
        _commute_parallel,
    ),
    _B(
        "ch-rotating-quaternions",
        "sec-rotq-double-cover",
        "$q$ and $-q$ give one matrix; after one full turn the quaternion is 2 "
        "away, after two it is "
        "back.",
        "abs(np.linalg.norm(q_360 - q_0) - 2)",
        _double_cover,
    ),
    _B(
        "ch-rotating-quaternions",
        "sec-rotq-double-cover",
        "Every `quaternion_from_*` conversion returns the canonical representative ($w > 0$, or at "
        "$w = 0$ the first non-zero component positive).",
        "The canonical rule, tested on the functions themselves",
        _canonical_conversions,
        issue=3,
        needs="the core branch's canonical conversions",
    ),
    _B(
        "ch-rotating-quaternions",
        "sec-rotq-from-matrix",
        "Shepperd's method never errs by more than rounding; the naive formula "
        "fails for every angle "
        "closer to a half turn than the first failure.",
        "downwards it returns no finite number",
        _shepperd,
    ),
    _B(
        "ch-rotating-quaternions",
        "sec-rotq-compose",
        "One vocabulary of operation counts (`rotations.symbolic.costs`): the sandwich with a pure "
        "vector 24/17, two full Hamilton products 32/24.",
        'cost["rotate-q2"]["mul"] < cost["rotate-q4"]["mul"]',
        _costs,
        issue=6,
    ),
    _B(
        "ch-conventions",
        "sec-conv-products",
        "The JPL product is Hamilton's with the factors swapped, $p \\otimes q = qp$.",
        "jpl_gap < 1e-12",
        _jpl_product,
    ),
    _B(
        "ch-conventions",
        "sec-conv-probe",
        "The probes cannot tell handedness: Unity's left-handed formulas answer "
        "every probe as SciPy "
        "does.",
        "Unity's left-handed formulas answer every probe",
        _handedness_probe,
        issue=4,
    ),
    _B(
        "ch-conventions",
        "sec-conv-active-passive",
        "Row-vector libraries store the transpose (DirectXMath's "
        "`XMMatrixRotationZ` is $R_z^{\\mathsf T}$);"
        " a passive quaternion's two directions are inverse.",
        "Frame direction: the two readings are inverse",
        _row_vectors_and_direction,
        issue=9,
    ),
    _B(
        "ch-conventions",
        "sec-conv-libraries",
        "Mirroring $z$ turns the quaternion $(w, x, y, z)$ into $(w, -x, -y, z)$.",
        "A mirror (the change of handedness)",
        _mirror,
        issue=4,
    ),
)


def run_ledger(claims: Sequence[BookClaim] = BOOK_CLAIMS) -> list[tuple[BookClaim, CheckResult]]:
    """Run every ledger check.

    Parameters
    ----------
    claims : sequence of BookClaim

    Returns
    -------
    list of (BookClaim, CheckResult)
    """
    return [(c, c.check()) for c in claims]


def _remove_cells(chapter_file: Path) -> str:
    text = chapter_file.read_text(encoding="utf-8")
    cells = re.findall(r"```\{code-cell\}[^\n]*\n(.*?)\n```", text, flags=re.S)
    return "\n".join(c for c in cells if re.search(r":tags: \[[^\]]*remove-cell", c))


def anchor_problems(claims: Sequence[BookClaim] = BOOK_CLAIMS) -> list[str]:
    """Entries whose anchor is not in a hidden cell of their chapter, or whose section is not there.

    Returns
    -------
    list of str
        One message per problem (empty when every entry points at a real hidden assertion).
    """
    from .claims import CHAPTERS

    problems = []
    for c in claims:
        if c.chapter not in CHAPTERS:
            problems.append(f"{c.chapter}: not a chapter label")
            continue
        path = NOTEBOOKS / f"{CHAPTERS[c.chapter]}.md"
        if c.anchor not in _remove_cells(path):
            problems.append(f"{c.chapter}: anchor {c.anchor!r} is in no remove-cell cell")
        if f"({c.section})=" not in path.read_text(encoding="utf-8"):
            problems.append(f"{c.chapter}: no section {c.section}")
    return problems


def ledger_table(
    results: Sequence[tuple[BookClaim, CheckResult]], chapter: str | None = None
) -> str:
    """MyST ``list-table`` of the ledger (one chapter, or all): claim, check, evidence, status.

    Parameters
    ----------
    results : sequence of (BookClaim, CheckResult)
        From :func:`run_ledger`.
    chapter : str, optional
        A chapter label; default every chapter.

    Returns
    -------
    str
    """

    def plain(s: str) -> str:
        return " ".join(s.split())

    lines = [
        "```{list-table}",
        ":header-rows: 1",
        ":widths: 12 38 34 16",
        ":class: rot-audit-table",
        "",
        "* - Where",
        "  - The book says",
        "  - Evidence (computed)",
        "  - Status",
    ]
    for c, r in results:
        if chapter is not None and c.chapter != chapter:
            continue
        status = "holds" if r.passed else "**FAILS**" + (f" (needs {c.needs})" if c.needs else "")
        if c.issue is not None:
            status += f"; fixed in review item {c.issue}"
        lines += [
            f"* - {{ref}}`{c.chapter}`, {{ref}}`{c.section}`",
            f"  - {plain(c.statement)}",
            f"  - {plain(r.evidence)} ({r.method})",
            f"  - {status}",
        ]
    return "\n".join([*lines, "```"]) + "\n"
