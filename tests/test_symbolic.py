"""rotations.symbolic: package surface, lambdify helper, R_x/R_y/R_z, Euler matrices, gimbal lock.

Every builder is lambdified and compared with the numeric ``rotations`` function at
128 seeded random points to 1e-12; identities are checked exactly
(``simplify``/``expand``, or the Gröbner normal form of ``reduce_identity``).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import rotations
import rotations.symbolic as rs

N = 128
TOL = 1e-12
TAIT_BRYAN = [s for s in rs.EULER_SEQUENCES if len(set(s)) == 3]
PROPER = [s for s in rs.EULER_SEQUENCES if len(set(s)) == 2]


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20240611)


def test_import_rotations_does_not_import_sympy() -> None:
    code = "import sys, rotations; assert 'sympy' not in sys.modules, 'sympy imported'"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_public_names_exported() -> None:
    for name in rs.__all__:
        assert hasattr(rs, name), name


@pytest.mark.parametrize("module", ["estimation", "kinematics", "parametrizations", "splines"])
def test_chapter_modules_reexported(module: str) -> None:
    import importlib

    mod = importlib.import_module(f"rotations.symbolic.{module}")
    for name in mod.__all__:
        assert name in rs.__all__, f"{module}.{name} not in rotations.symbolic.__all__"
        assert getattr(rs, name) is getattr(mod, name), f"{module}.{name} is shadowed"


def test_lambdify_array_shapes_and_broadcasting() -> None:
    x, y = sp.symbols("x y")
    f = rs.lambdify_array(sp.Matrix([[x, 1], [0, y]]), (x,), (y,))
    out = f(np.ones((5, 1)), np.full((1, 1), 2.0))
    assert out.shape == (5, 2, 2)
    assert np.all(out[:, 1, 0] == 0) and np.all(out[:, 1, 1] == 2)
    assert rs.lambdify_array(x * y, (x, y))(np.array([2.0, 3.0])).shape == ()
    with pytest.raises(ValueError, match="not bound"):
        rs.lambdify_array(x * y, (x,))
    with pytest.raises(ValueError, match="last axis"):
        f(np.ones(3), np.ones(1))


def test_basis_images_show_the_quarter_turn() -> None:
    theta = sp.Symbol("theta", real=True)
    shown = rs.basis_images("x", theta, evaluate=False)
    assert shown[2][1] == sp.cos(sp.Add(theta, sp.pi / 2, evaluate=False), evaluate=False)
    assert sp.simplify(sp.Matrix.hstack(*shown) - rs.elementary_matrix("x", theta)) == sp.zeros(3)
    # the essay's R_x, R_y, R_z (section 2.3.2), transcribed, equal the derived ones
    c, s = sp.cos(theta), sp.sin(theta)
    essay = {
        "x": sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }
    for axis, m in essay.items():
        assert rs.elementary_matrix(axis, theta) - m == sp.zeros(3)
    with pytest.raises(ValueError):
        rs.elementary_matrix("w")


@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_elementary_matrix_matches_numeric(axis: str, rng: np.random.Generator) -> None:
    theta = sp.Symbol("theta", real=True)
    f = rs.lambdify_array(rs.elementary_matrix(axis, theta), (theta,))
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, N)
    np.testing.assert_allclose(
        f(angles[:, None]), rotations.elementary_matrix(axis, angles), rtol=0, atol=TOL
    )


@pytest.mark.parametrize("seq", rs.EULER_SEQUENCES)
def test_euler_matrix_matches_numeric(seq: str, rng: np.random.Generator) -> None:
    f = rs.lambdify_array(rs.euler_matrix(seq), rs.euler_symbols())
    angles = rng.uniform(-np.pi, np.pi, (N, 3))
    np.testing.assert_allclose(
        f(angles), rotations.matrix_from_euler(angles, seq), rtol=0, atol=TOL
    )


def test_euler_sequence_validation() -> None:
    assert len(TAIT_BRYAN) == len(PROPER) == 12
    for bad in ["ZZX", "xyZ", "xy", "abc", "xyzx"]:
        with pytest.raises(ValueError):
            rs.euler_matrix(bad)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yzy"])
def test_euler_matrices_are_rotations(seq: str) -> None:
    r = rs.euler_matrix(seq)
    assert rs.orthogonality_defect(r) == sp.zeros(3)
    assert rs.determinant(r) == 1
    if seq == "ZYX":  # plain sympy agrees (slower, so once)
        assert sp.simplify(r.T * r - sp.eye(3)) == sp.zeros(3)


def test_essay_zyx_expansion(rng: np.random.Generator) -> None:
    a, b, g = rs.essay_symbols()
    ca, sa, cb, sb, cg, sg = sp.cos(a), sp.sin(a), sp.cos(b), sp.sin(b), sp.cos(g), sp.sin(g)
    essay = sp.Matrix(  # section 2.3.3, transcribed
        [
            [cb * cg, sa * sb * cg - ca * sg, ca * sb * cg + sa * sg],
            [cb * sg, sa * sb * sg + ca * cg, ca * sb * sg - sa * cg],
            [-sb, sa * cb, ca * cb],
        ]
    )
    m = rs.essay_zyx_matrix()
    assert sp.expand(m - essay) == sp.zeros(3)
    assert sp.expand(
        m
        - rs.elementary_matrix("z", g) * rs.elementary_matrix("y", b) * rs.elementary_matrix("x", a)
    ) == sp.zeros(3)
    f = rs.lambdify_array(m, (a, b, g))
    angles = rng.uniform(-np.pi, np.pi, (N, 3))
    np.testing.assert_allclose(f(angles), rotations.matrix_from_euler(angles, "xyz"), atol=TOL)
    np.testing.assert_allclose(
        f(angles), rotations.matrix_from_euler(angles[:, ::-1], "ZYX"), atol=TOL
    )


@pytest.mark.parametrize("sign", [1, -1])
def test_gimbal_lock_matrix(sign: int, rng: np.random.Generator) -> None:
    a, b, g = rs.essay_symbols()
    m, combination = rs.gimbal_lock_matrix(sign)
    assert combination == (a - g if sign == 1 else a + g)
    assert m.free_symbols == {a, g}
    assert sp.simplify(m - rs.essay_zyx_matrix().subs(b, sign * sp.pi / 2)) == sp.zeros(3)
    if sign == 1:  # the essay's reduced matrix (section 2.4)
        s, c = sp.sin(a - g), sp.cos(a - g)
        assert m == sp.Matrix([[0, s, c], [0, c, -s], [-1, 0, 0]])
    f = rs.lambdify_array(m, (a, g))
    ag = rng.uniform(-np.pi, np.pi, (N, 2))
    angles = np.stack([ag[:, 0], np.full(N, sign * np.pi / 2), ag[:, 1]], axis=-1)
    np.testing.assert_allclose(f(ag), rotations.matrix_from_euler(angles, "xyz"), atol=TOL)
    # only the combination matters: shifting both angles by the same amount changes nothing
    shift = rng.uniform(-1, 1, N)
    ag2 = np.stack([ag[:, 0] + shift, ag[:, 1] + sign * shift], axis=-1)
    np.testing.assert_allclose(f(ag2), f(ag), atol=TOL)
    with pytest.raises(ValueError):
        rs.gimbal_lock_matrix(0)


def _body_rates_numeric(seq: str, angles: np.ndarray) -> np.ndarray:
    """Columns ω_n = (F_{k+1} ... F_3)ᵀ e_axis of R = F_1 F_2 F_3, from numeric R_x, R_y, R_z."""
    axes = seq.lower()
    order = [0, 1, 2] if seq.isupper() else [2, 1, 0]
    factors = [rotations.elementary_matrix(axes[n], angles[:, n]) for n in order]
    cols = [None, None, None]
    tail = np.broadcast_to(np.eye(3), (len(angles), 3, 3))
    for k in (2, 1, 0):
        n = order[k]
        e = np.eye(3)["xyz".index(axes[n])]
        cols[n] = np.einsum("...ji,j->...i", tail, e)
        tail = factors[k] @ tail
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "zxz", "YXY"])
def test_euler_rate_matrix_matches_numeric(seq: str, rng: np.random.Generator) -> None:
    e = rs.euler_rate_matrix(seq)
    f = rs.lambdify_array(e, rs.euler_symbols())
    angles = rng.uniform(-np.pi, np.pi, (N, 3))
    np.testing.assert_allclose(f(angles), _body_rates_numeric(seq, angles), atol=TOL)
    # space-frame rates are R times body rates
    fs = rs.lambdify_array(rs.euler_rate_matrix(seq, frame="space"), rs.euler_symbols())
    r = rotations.matrix_from_euler(angles, seq)
    np.testing.assert_allclose(fs(angles), r @ f(angles), atol=TOL)


def test_euler_jacobian_matches_finite_differences(rng: np.random.Generator) -> None:
    f = rs.lambdify_array(rs.euler_jacobian("ZYX"), rs.euler_symbols())
    angles = rng.uniform(-np.pi, np.pi, (N, 3))
    h = 1e-6
    for n in range(3):
        d = np.zeros(3)
        d[n] = h
        fd = (
            rotations.matrix_from_euler(angles + d, "ZYX")
            - rotations.matrix_from_euler(angles - d, "ZYX")
        ) / (2 * h)
        np.testing.assert_allclose(f(angles)[:, :, n], fd.reshape(N, 9), atol=1e-8)


def test_rate_determinant_is_cos_or_sin_of_middle_angle() -> None:
    t2 = rs.euler_symbols()[1]
    assert rs.euler_rate_determinant("ZYX") == -sp.cos(t2)
    for seq in ["ZYX", "xyz", "XZY", "yxz"]:
        assert sp.simplify(rs.euler_rate_determinant(seq) ** 2 - sp.cos(t2) ** 2) == 0
    for seq in ["ZXZ", "xyx"]:
        assert sp.simplify(rs.euler_rate_determinant(seq) ** 2 - sp.sin(t2) ** 2) == 0


@pytest.mark.parametrize("which", ["rate", "entries"])
def test_jacobian_rank_drops_at_gimbal_lock(which: str) -> None:
    t1, t2, t3 = rs.euler_symbols()
    assert rs.euler_jacobian_rank("ZYX", which=which) == 3
    generic = {t1: sp.Rational(3, 10), t2: sp.Rational(7, 10), t3: sp.Rational(-11, 10)}
    assert rs.euler_jacobian_rank("ZYX", generic, which=which) == 3
    for lock in (sp.pi / 2, -sp.pi / 2):
        assert rs.euler_jacobian_rank("ZYX", {t2: lock}, which=which) == 2
        assert rs.euler_jacobian_rank("ZYX", {**generic, t2: lock}, which=which) == 2
    assert rs.euler_jacobian_rank("ZXZ", {t2: 0}, which=which) == 2


def test_every_elementary_and_locked_matrix_is_a_rotation() -> None:
    mats = [rs.elementary_matrix(a) for a in "xyz"]
    mats += [rs.gimbal_lock_matrix(s)[0] for s in (1, -1)]
    for m in mats:
        assert rs.orthogonality_defect(m) == sp.zeros(3)
        assert rs.determinant(m) == 1


def test_outputs_are_latex_friendly() -> None:
    assert r"\cos" in sp.latex(rs.essay_zyx_matrix())
    assert "k" in sp.latex(rs.ESSAY_MULTIPLICATION_TABLE)
    assert "q_{w}" in sp.latex(rs.product_formula())


@pytest.mark.parametrize("sign", [1, -1])
def test_gimbal_lock_directions_for_every_roll(sign: int, rng: np.random.Generator) -> None:
    from rotations.figures.gimbal import numeric_rate_matrix
    from rotations.symbolic.gimbal import gimbal_lock_directions

    psi, theta, phi = sp.symbols("psi theta phi", real=True)
    rates, lost = gimbal_lock_directions(sign, (psi, theta, phi))
    assert rates.T * sp.Matrix([1, 0, -sign]) == sp.zeros(1, 1)  # yaw and roll rates cancel
    n = rs.lambdify_array(lost, [phi])
    yr = rng.uniform(-np.pi, np.pi, (128, 2))
    yr[:3, 1] = [np.pi / 2, -np.pi / 2, 0.0]
    angles = np.stack([yr[:, 0], np.full(128, sign * np.pi / 2), yr[:, 1]], -1)
    nb = n(yr[:, 1:])
    e = numeric_rate_matrix(angles)
    np.testing.assert_allclose(np.einsum("nji,nj->ni", e, nb), 0, atol=1e-12)
    body = rotations.elementary_matrix("x", -yr[:, 1]) @ [0, 0, 1]
    np.testing.assert_allclose(nb, body, atol=1e-12)
    world = np.einsum("nij,nj->ni", rotations.matrix_from_euler(angles, "ZYX"), nb)
    expected = sign * rotations.elementary_matrix("z", yr[:, 0]) @ [1, 0, 0]
    np.testing.assert_allclose(world, expected, atol=1e-12)
    with pytest.raises(ValueError, match="sign"):
        gimbal_lock_directions(0)


def test_skew_is_the_cross_product() -> None:
    from rotations.symbolic.gimbal import skew

    w, v = sp.Matrix(sp.symbols("a b c")), sp.Matrix(sp.symbols("d e f"))
    assert skew(w) * v == w.cross(v) and rs.vee(skew(w)) == w
