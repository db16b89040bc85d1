"""Rotations in motion, derived: Exp and Log, the kinematic equations, BCH and the Jacobians.

Convention: right-handed axes, active rotations of column vectors, radians, Hamilton quaternions
scalar first. ``[v]x`` is :func:`hat`; for a unit axis ``u`` and angle ``θ`` the rotation vector is
``φ = θ u``. A body angular velocity satisfies ``Ṙ = R [ω]x``, a world one ``Ṙ = [ω]x R``.

Each function *derives* its result from something more basic and returns the derivation's pieces
together with the defects (expressions that must reduce to zero), so that a chapter can show the
result and a test can check it:

* :func:`matrix_exponential`: the series ``Σ (θK)ⁿ/n!`` collapses by ``K³ = -K`` to Rodrigues;
* :func:`quaternion_exponential`: ``(0, v)² = -|v|²`` collapses ``exp`` to ``cos |v| + sin |v| v̂``,
  and ``Exp(θu/2)`` gives Rodrigues' matrix and the double cover;
* :func:`matrix_logarithm`: the trace and the skew part of Rodrigues' matrix give θ and u back;
* :func:`quaternion_rate`: ``q̇ = ½ q ⊗ (0, ω)`` from ``Ṙ = R [ω]x`` and back (and the world form);
* :func:`euler_rates`: ``θ̇ = E⁻¹ ω`` from the rate matrix of :mod:`.gimbal`;
* :func:`bch`: ``log(e^X e^Y)`` to third order with non-commuting symbols, and
  ``[[a]x, [b]x] = [a × b]x``;
* :func:`right_jacobian`: ``Jr(φ) = ∫₀¹ Exp(-sφ) ds`` in closed form, its inverse checked.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from .euler import euler_symbols
from .gimbal import euler_rate_matrix, vee
from .identities import reduce_identity, reduce_matrix
from .quaternion import conjugate, multiply, pure, quaternion_symbols, vector_symbols
from .rotation import matrix_from_quaternion, rodrigues_matrix

__all__ = [
    "BCHDerivation",
    "ExponentialDerivation",
    "JacobianDerivation",
    "LogarithmDerivation",
    "QuaternionExponential",
    "RateDerivation",
    "bch",
    "euler_rates",
    "hat",
    "matrix_exponential",
    "matrix_logarithm",
    "quaternion_exponential",
    "quaternion_rate",
    "right_jacobian",
]


def hat(v: sp.MatrixBase | list) -> sp.Matrix:
    """``[v]x``, the skew-symmetric matrix with ``[v]x p = v × p``."""
    x, y, z = list(v)
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def _axis_angle() -> tuple[sp.Matrix, sp.Symbol, sp.Expr]:
    u = vector_symbols("u")
    theta = sp.Symbol("theta", positive=True)
    return u, theta, sum(c**2 for c in u) - 1


# ---- Exp ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class ExponentialDerivation:
    """The matrix exponential of ``θ [u]x`` summed in closed form.

    Attributes
    ----------
    u, theta
        The unit axis symbols and the angle.
    cube_defect : ``K³ + K`` reduced with ``|u| = 1`` (the zero matrix).
    odd_series, even_series : the sums ``Σ (-1)^m θ^(2m+1)/(2m+1)!`` and
        ``Σ_(m≥1) (-1)^(m+1) θ^(2m)/(2m)!`` as sympy evaluates them (``sin θ``, ``1 - cos θ``).
    matrix : ``I + sin θ K + (1 - cos θ) K²``.
    rodrigues_defect : ``matrix`` minus ``rotation.rodrigues_matrix``, reduced (zero).
    ode_defect : ``d/dθ matrix - K matrix``, reduced (zero): it solves ``Ṙ = [u]x R``, ``R(0) = I``.
    """

    u: sp.Matrix
    theta: sp.Symbol
    cube_defect: sp.Matrix
    odd_series: sp.Expr
    even_series: sp.Expr
    matrix: sp.Matrix
    rodrigues_defect: sp.Matrix
    ode_defect: sp.Matrix


@cache
def matrix_exponential() -> ExponentialDerivation:
    """Derive Rodrigues' formula as ``exp(θ [u]x)`` for a unit axis ``u``."""
    u, theta, unit = _axis_angle()
    K = hat(u)
    cube = reduce_matrix(K**3 + K, [unit])
    m = sp.Symbol("m", integer=True, nonnegative=True)
    odd = sp.simplify(sp.summation((-1) ** m * theta ** (2 * m + 1) / sp.factorial(2 * m + 1),
                                   (m, 0, sp.oo)))  # fmt: skip
    even = sp.simplify(sp.summation((-1) ** (m + 1) * theta ** (2 * m) / sp.factorial(2 * m),
                                    (m, 1, sp.oo)))  # fmt: skip
    R = sp.eye(3) + odd * K + even * K * K
    defect = reduce_matrix(R - rodrigues_matrix(list(u), theta), [unit])
    ode = reduce_matrix(R.diff(theta) - K * R, [unit])
    return ExponentialDerivation(u, theta, cube, odd, even, R, defect, ode)


@dataclass(frozen=True)
class QuaternionExponential:
    """``exp`` of a pure quaternion, and ``q = Exp(θu/2)``.

    Attributes
    ----------
    v
        Symbols of the pure quaternion's vector.
    square : ``(0, v) ⊗ (0, v)``, derived with the Hamilton product: ``(-|v|², 0, 0, 0)``.
    cos_series, sin_series : the even and odd sums ``Σ (-1)^m r^(2m)/(2m)!`` and
        ``Σ (-1)^m r^(2m+1)/(2m+1)!`` in ``r = |v|`` as sympy evaluates them.
    half_angle_quaternion : ``exp((0, θu/2)) = (cos θ/2, sin θ/2 u)``.
    matrix_defect : its rotation matrix minus Rodrigues' ``R(u, θ)``, reduced (zero).
    cover_defect : ``q(θ + 2π) + q(θ)``, simplified (zero): one more turn gives ``-q``.
    matrix_cover_defect : ``R(q(θ + 2π)) - R(q(θ))`` (zero).
    """

    v: sp.Matrix
    square: sp.Matrix
    cos_series: sp.Expr
    sin_series: sp.Expr
    r: sp.Symbol
    u: sp.Matrix
    theta: sp.Symbol
    half_angle_quaternion: sp.Matrix
    matrix_defect: sp.Matrix
    cover_defect: sp.Matrix
    matrix_cover_defect: sp.Matrix


@cache
def quaternion_exponential() -> QuaternionExponential:
    """Derive ``exp((0, v)) = cos|v| + sin|v| v/|v|`` and the half-angle form of a rotation."""
    v = vector_symbols("v")
    square = sp.Matrix([sp.expand(c) for c in multiply(pure(v), pure(v))])
    r = sp.Symbol("r", positive=True)
    m = sp.Symbol("m", integer=True, nonnegative=True)
    cos_s = sp.simplify(sp.summation((-1) ** m * r ** (2 * m) / sp.factorial(2 * m), (m, 0, sp.oo)))
    sin_s = sp.simplify(
        sp.summation((-1) ** m * r ** (2 * m + 1) / sp.factorial(2 * m + 1), (m, 0, sp.oo))
    )
    u, theta, unit = _axis_angle()
    # v = θu/2 has |v| = θ/2 and v/|v| = u; write θ = 2t so no half angles appear
    t = sp.Symbol("t", positive=True)
    q_t = sp.Matrix([cos_s.subs(r, t), *(sin_s.subs(r, t) * c for c in u)])
    R_t = matrix_from_quaternion(list(q_t), unit=True)  # |q| = 1 because |u| = 1
    mdef = reduce_matrix(R_t - rodrigues_matrix(list(u), 2 * t), [unit])
    q = q_t.subs(t, theta / 2)
    q2 = q_t.subs(t, t + sp.pi)  # θ + 2π
    cover = sp.expand(q2 + q_t)
    mcover = reduce_matrix(matrix_from_quaternion(list(q2), unit=True) - R_t, [unit])
    return QuaternionExponential(v, square, cos_s, sin_s, r, u, theta, q, mdef, cover, mcover)


# ---- Log ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class LogarithmDerivation:
    """What Rodrigues' matrix gives back: its angle from the trace, its axis from the skew part.

    Attributes
    ----------
    trace : ``tr R`` reduced (``1 + 2 cos θ``).
    skew : ``vee(R - Rᵀ)`` reduced (``2 sin θ u``).
    symmetric_defect : ``R + Rᵀ - 2 cos θ I - 2 (1 - cos θ) u uᵀ`` reduced (zero): near π,
        where the skew part vanishes, the axis comes from the symmetric part.
    """

    u: sp.Matrix
    theta: sp.Symbol
    trace: sp.Expr
    skew: sp.Matrix
    symmetric_defect: sp.Matrix


@cache
def matrix_logarithm() -> LogarithmDerivation:
    """Derive ``Log`` from Rodrigues' matrix (and the quaternion angle from the half-angle form)."""
    u, theta, unit = _axis_angle()
    R = rodrigues_matrix(list(u), theta)
    trace = reduce_identity(R.trace(), [unit])
    skew = reduce_matrix(vee(R - R.T), [unit])
    sym = reduce_matrix(
        R + R.T - 2 * sp.cos(theta) * sp.eye(3) - 2 * (1 - sp.cos(theta)) * u * u.T, [unit]
    )
    return LogarithmDerivation(u, theta, trace, skew, sym)


# ---- kinematics ------------------------------------------------------------------------------


@dataclass(frozen=True)
class RateDerivation:
    """``q̇`` from ``Ṙ``, and ``Ṙ`` from ``q̇``, for one frame.

    Attributes
    ----------
    frame : ``"body"`` or ``"world"``.
    q, qdot, omega
        Symbols.
    omega_from_R : ``vee(Rᵀ Ṙ)`` (body) or ``vee(Ṙ Rᵀ)`` (world) in terms of ``q``, ``q̇``.
    omega_from_q : the vector part of ``2 q* ⊗ q̇`` (body) or ``2 q̇ ⊗ q*`` (world).
    omega_defect : ``[omega_from_R]x - Rᵀ Ṙ`` plus ``omega_from_R - omega_from_q``, reduced modulo
        ``|q|² = 1`` and ``q·q̇ = 0`` (zero: the skew matrix is exactly the quaternion formula).
    scalar_part : scalar part of ``2 q* ⊗ q̇`` reduced the same way (zero).
    qdot_formula : ``½ q ⊗ (0, ω)`` (body) or ``½ (0, ω) ⊗ q`` (world).
    R_defect : ``Ṙ(q, qdot_formula) - R [ω]x`` (body) or ``- [ω]x R`` (world), reduced with
        ``|q|² = 1`` (zero): the quaternion equation moves ``R`` as the matrix equation says.
    """

    frame: str
    q: sp.Matrix
    qdot: sp.Matrix
    omega: sp.Matrix
    omega_from_R: sp.Matrix
    omega_from_q: sp.Matrix
    omega_defect: sp.Matrix
    scalar_part: sp.Expr
    qdot_formula: sp.Matrix
    R_defect: sp.Matrix


def _rdot(R: sp.Matrix, q: sp.Matrix, qd: sp.Matrix) -> sp.Matrix:
    return sum((R.diff(q[i]) * qd[i] for i in range(4)), sp.zeros(3, 3))


@cache
def quaternion_rate(frame: str = "body") -> RateDerivation:
    """Derive ``q̇ = ½ q ⊗ (0, ω)`` (body) or ``½ (0, ω) ⊗ q`` (world) from ``Ṙ``, and back.

    Parameters
    ----------
    frame : {"body", "world"}
    """
    if frame not in ("body", "world"):
        raise ValueError(f"frame: expected 'body' or 'world', got {frame!r}")
    q = quaternion_symbols("q")
    qd = quaternion_symbols(r"\dot{q}")
    w = vector_symbols(r"\omega")
    unit = sum(c**2 for c in q) - 1
    tangent = sum(a * b for a, b in zip(q, qd, strict=True))
    R = matrix_from_quaternion(list(q))  # unit form, valid on |q| = 1
    Rd = _rdot(R, q, qd)
    S = R.T * Rd if frame == "body" else Rd * R.T
    from_R = vee(S)
    prod = multiply(conjugate(q), qd) if frame == "body" else multiply(qd, conjugate(q))
    from_q = sp.Matrix(2 * prod[1:, 0])
    cons = [unit, tangent]
    defect = reduce_matrix(sp.Matrix.vstack((hat(from_R) - S).reshape(9, 1), from_R - from_q), cons)
    scalar = reduce_identity(2 * prod[0, 0], cons)
    formula = (multiply(q, pure(w)) if frame == "body" else multiply(pure(w), q)) / 2
    Rd2 = _rdot(R, q, formula)
    target = R * hat(w) if frame == "body" else hat(w) * R
    r_defect = reduce_matrix(Rd2 - target, [unit])
    return RateDerivation(frame, q, qd, w, from_R, from_q, defect, scalar, formula, r_defect)


def euler_rates(seq: str = "ZYX", frame: str = "body") -> tuple[tuple, sp.Matrix, sp.Matrix]:
    """``E`` and ``E⁻¹`` with ``ω = E θ̇`` and ``θ̇ = E⁻¹ ω``, from ``gimbal.euler_rate_matrix``.

    Parameters
    ----------
    seq : str
        Euler sequence (scipy convention).
    frame : {"body", "world"}

    Returns
    -------
    tuple
        ``(angles, E, E⁻¹)``; ``E⁻¹ = adj(E) / det E`` simplified, so its ``1/cos θ₂`` (or
        ``1/sin θ₂``) shows where it fails.
    """
    angles = euler_symbols()
    E = euler_rate_matrix(seq, angles, "body" if frame == "body" else "space")
    det = reduce_identity(E.det(method="berkowitz"))
    E_inv = sp.simplify(reduce_matrix(E.adjugate()) / det)
    return angles, E, E_inv


# ---- BCH ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BCHDerivation:
    """``log(e^X e^Y)`` to third order, with ``X`` and ``Y`` non-commuting.

    Attributes
    ----------
    terms : dict
        Order (1, 2, 3) to the term of that order in ``X`` and ``Y``.
    defects : dict
        Order to the term minus the textbook form (``X + Y``, ``[X, Y]/2``,
        ``([X, [X, Y]] + [Y, [Y, X]])/12``), expanded (zero).
    bracket_defect : ``[[a]x, [b]x] - [a × b]x``, expanded (the zero matrix).
    """

    X: sp.Symbol
    Y: sp.Symbol
    terms: dict
    defects: dict
    bracket_defect: sp.Matrix


def _truncate(expr: sp.Expr, eps: sp.Symbol, order: int) -> sp.Expr:
    expr = sp.expand(expr)
    return sum((expr.coeff(eps, k) * eps**k for k in range(order + 1)), sp.Integer(0))


@cache
def bch(order: int = 3) -> BCHDerivation:
    """Expand ``log(exp(εX) exp(εY))`` in powers of ``ε`` up to ``order`` (at most 3)."""
    if order not in (2, 3):
        raise ValueError(f"order: expected 2 or 3, got {order!r}")
    X, Y = sp.symbols("X Y", commutative=False)
    eps = sp.Symbol("epsilon")

    def exp_series(A: sp.Expr) -> sp.Expr:
        return sum((eps**k * A**k / sp.factorial(k) for k in range(order + 1)), sp.Integer(0))

    Z = _truncate(exp_series(X) * exp_series(Y) - 1, eps, order)
    log = sp.Integer(0)
    power = sp.Integer(1)
    for k in range(1, order + 1):
        power = _truncate(power * Z, eps, order)
        log += sp.Rational((-1) ** (k + 1), k) * power
    log = _truncate(log, eps, order)
    terms = {k: sp.expand(log.coeff(eps, k)) for k in range(1, order + 1)}

    def br(A: sp.Expr, B: sp.Expr) -> sp.Expr:
        return A * B - B * A

    expected = {1: X + Y, 2: br(X, Y) / 2, 3: (br(X, br(X, Y)) + br(Y, br(Y, X))) / 12}
    defects = {k: sp.expand(terms[k] - expected[k]) for k in terms}
    a, b = vector_symbols("a"), vector_symbols("b")
    bracket = sp.expand(hat(a) * hat(b) - hat(b) * hat(a) - hat(a.cross(b)))
    return BCHDerivation(X, Y, terms, defects, bracket)


# ---- Jacobians ------------------------------------------------------------------------------


@dataclass(frozen=True)
class JacobianDerivation:
    """``Jr(φ) = ∫₀¹ Exp(-sφ) ds`` for ``φ = θu``, its coefficients and its inverse.

    Attributes
    ----------
    right : ``Jr`` as ``I + a [φ]x + b [φ]x²``, with the integrated coefficients.
    a, b : the coefficients of ``[φ]x`` and ``[φ]x²`` (``-(1 - cos θ)/θ²``, ``(θ - sin θ)/θ³``).
    a_series, b_series : their Taylor series about ``θ = 0`` to ``O(θ⁸)``.
    inverse : ``I + [φ]x/2 + c [φ]x²`` with ``c = 1/θ² - (1 + cos θ)/(2 θ sin θ)``.
    inverse_defect : ``Jr · inverse - I``, reduced with ``|u| = 1`` (zero).
    left_defect : ``∫₀¹ Exp(sφ) ds - Jrᵀ``, reduced (zero: ``Jl = Jrᵀ``).
    """

    u: sp.Matrix
    theta: sp.Symbol
    right: sp.Matrix
    a: sp.Expr
    b: sp.Expr
    a_series: sp.Expr
    b_series: sp.Expr
    c: sp.Expr
    inverse: sp.Matrix
    inverse_defect: sp.Matrix
    left_defect: sp.Matrix


@cache
def right_jacobian() -> JacobianDerivation:
    """Integrate ``Exp(-sφ)`` over ``s`` in ``[0, 1]`` to get the right Jacobian of SO(3)."""
    u, theta, unit = _axis_angle()
    s = sp.Symbol("s", positive=True)
    K = hat(u)
    # Exp(-sθu) = I - sin(sθ) K + (1 - cos(sθ)) K²  (Rodrigues with the angle -sθ)
    cK = sp.simplify(sp.integrate(-sp.sin(s * theta), (s, 0, 1)))
    cK2 = sp.simplify(sp.integrate(1 - sp.cos(s * theta), (s, 0, 1)))
    # in terms of [φ]x = θK: coefficients of [φ]x and [φ]x²
    a = sp.simplify(cK / theta)
    b = sp.simplify(cK2 / theta**2)
    Phi = theta * K
    Jr = sp.eye(3) + a * Phi + b * Phi * Phi
    left = (
        sp.eye(3)
        + sp.simplify(sp.integrate(sp.sin(s * theta), (s, 0, 1)) / theta) * Phi
        + b * (Phi * Phi)
    )
    c = 1 / theta**2 - (1 + sp.cos(theta)) / (2 * theta * sp.sin(theta))
    inv = sp.eye(3) + Phi / 2 + c * Phi * Phi
    inv_defect = reduce_matrix(Jr * inv - sp.eye(3), [unit])
    left_defect = reduce_matrix(left - Jr.T, [unit])
    a_ser = sp.series(a, theta, 0, 8).removeO()
    b_ser = sp.series(b, theta, 0, 8).removeO()
    return JacobianDerivation(u, theta, Jr, a, b, a_ser, b_ser, c, inv, inv_defect, left_defect)


# ---- the derivations against the numeric package ------------------------------------------


def _sample_angles(rng, n: int):
    """``n`` generic angles in (0, π), ``n`` near 0 and ``n`` near π."""
    import numpy as np

    generic = rng.uniform(1e-3, np.pi - 1e-3, n)
    near0 = 10.0 ** rng.uniform(-9, -3, n)
    nearpi = np.pi - 10.0 ** rng.uniform(-9, -3, n)
    return generic, near0, nearpi


def numeric_checks(n: int = 200, seed: int = 14) -> dict[str, float]:
    """Largest difference between each derivation and the numeric code of :mod:`rotations`.

    Every check uses ``n`` seeded random points (``3n`` for Exp and Log: generic angles, angles
    near 0 and angles near π).

    Parameters
    ----------
    n : int
        Points per check.
    seed : int
        Seed.

    Returns
    -------
    dict
        Name of the check to the largest absolute difference found. Those ending in ``"_fd"`` are
        against central finite differences (expect about 1e-9), ``"bch_order2"`` and
        ``"bch_order3"`` are the fitted orders of the residuals of the second- and third-order
        BCH formulas (expect 3 and 4); all others compare formulas and code (expect < 1e-12).
    """
    import numpy as np

    import rotations as rt

    from .numeric import lambdify_array

    rng = np.random.default_rng(seed)
    out: dict[str, float] = {}
    axes = rng.normal(size=(3 * n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    generic, near0, nearpi = _sample_angles(rng, n)
    theta = np.concatenate([generic, near0, nearpi])
    phi = axes * theta[:, None]
    # Exp
    ex = matrix_exponential()
    f = lambdify_array(ex.matrix, list(ex.u), [ex.theta])
    out["exp_matrix"] = float(
        np.abs(f(axes, theta[:, None]) - rt.matrix_from_rotation_vector(phi)).max()
    )
    qe = quaternion_exponential()
    f = lambdify_array(qe.half_angle_quaternion, list(qe.u), [qe.theta])
    out["exp_quaternion"] = float(
        np.abs(f(axes, theta[:, None]) - rt.quaternion_from_rotation_vector(phi)).max()
    )
    # Log: angle from the trace, axis from the skew part (away from π) ...
    R = rt.matrix_from_rotation_vector(phi)
    skew = rt.vee(R - np.swapaxes(R, -1, -2))  # vee(R - Rᵀ) = 2 sin θ u
    s = np.linalg.norm(skew, axis=1)
    ang = np.arctan2(s, np.trace(R, axis1=1, axis2=2) - 1.0)
    away = slice(0, 2 * n)
    log_skew = (ang / s)[:, None] * skew
    out["log_matrix"] = float(
        np.abs(log_skew[away] - rt.rotation_vector_from_matrix(R[away])).max()
    )
    # ... and near π the axis from the symmetric part
    Rpi = R[2 * n :]
    c = (np.trace(Rpi, axis1=1, axis2=2) - 1.0) / 2.0
    uu = (Rpi + np.swapaxes(Rpi, -1, -2) - 2 * c[:, None, None] * np.eye(3)) / (2 * (1 - c))[
        :, None, None
    ]
    rv = rt.rotation_vector_from_matrix(R[2 * n :])
    un = rv / np.linalg.norm(rv, axis=1, keepdims=True)
    out["log_matrix_near_pi_axis"] = float(np.abs(uu - un[:, :, None] * un[:, None, :]).max())
    q = rt.quaternion_from_rotation_vector(phi)
    v = np.linalg.norm(q[:, 1:], axis=1)
    log_q = (2 * np.arctan2(v, q[:, 0]) / v)[:, None] * q[:, 1:]
    out["log_quaternion"] = float(np.abs(log_q - rt.rotation_vector_from_quaternion(q)).max())
    out["log_exp_roundtrip"] = float(np.abs(rt.rotation_vector_from_quaternion(q) - phi).max())
    # kinematics
    qs = rt.random_quaternion(n, rng)
    omega = rng.normal(size=(n, 3))
    for frame in ("body", "world"):
        d = quaternion_rate(frame)
        f = lambdify_array(d.qdot_formula, list(d.q), list(d.omega))
        qdot = rt.quaternion_rate_from_angular_velocity(qs, omega, frame)
        out[f"qdot_{frame}"] = float(np.abs(f(qs, omega) - qdot).max())
        g = lambdify_array(d.omega_from_R, list(d.q), list(d.qdot))
        out[f"omega_from_R_{frame}"] = float(np.abs(g(qs, qdot) - omega).max())
        h = lambdify_array(d.omega_from_q, list(d.q), list(d.qdot))
        out[f"omega_from_q_{frame}"] = float(
            np.abs(h(qs, qdot) - rt.angular_velocity_from_quaternion_rate(qs, qdot, frame)).max()
        )
    # Euler-angle rates, away from gimbal lock
    eul = np.column_stack([rng.uniform(-np.pi, np.pi, n), rng.uniform(-1.3, 1.3, n),
                           rng.uniform(-np.pi, np.pi, n)])  # fmt: skip
    rates = rng.normal(size=(n, 3))
    for frame in ("body", "world"):
        angles, E, E_inv = euler_rates("ZYX", frame)
        w = rt.angular_velocity_from_euler_rates(eul, rates, "ZYX", frame)
        E_num = lambdify_array(E, list(angles))(eul)
        out[f"euler_E_{frame}"] = float(np.abs(np.einsum("nij,nj->ni", E_num, rates) - w).max())
        Ei = lambdify_array(E_inv, list(angles))(eul)
        out[f"euler_E_inv_{frame}"] = float(np.abs(np.einsum("nij,nj->ni", Ei, w) - rates).max())
    # Jacobians
    jd = right_jacobian()
    th = rng.uniform(1e-3, 3.0, n)
    ax = axes[:n]
    f = lambdify_array(jd.right, list(jd.u), [jd.theta])
    out["right_jacobian"] = float(
        np.abs(f(ax, th[:, None]) - rt.right_jacobian(ax * th[:, None])).max()
    )
    fi = lambdify_array(jd.inverse, list(jd.u), [jd.theta])
    out["right_jacobian_inverse"] = float(
        np.abs(fi(ax, th[:, None]) - rt.right_jacobian_inverse(ax * th[:, None])).max()
    )
    small = 10.0 ** rng.uniform(-9, -2, n)
    Jser = (
        sp.eye(3) + jd.a_series * jd.theta * hat(jd.u) + jd.b_series * (jd.theta * hat(jd.u)) ** 2
    )
    fs = lambdify_array(Jser, list(jd.u), [jd.theta])
    out["right_jacobian_near_0"] = float(
        np.abs(fs(ax, small[:, None]) - rt.right_jacobian(ax * small[:, None])).max()
    )
    p = ax * th[:, None]
    out["left_is_transpose"] = float(
        np.abs(rt.left_jacobian(p) - np.swapaxes(rt.right_jacobian(p), -1, -2)).max()
    )
    out["left_inverse"] = float(
        np.abs(rt.left_jacobian(p) @ rt.left_jacobian_inverse(p) - np.eye(3)).max()
    )
    # finite differences of the defining property Exp(φ + δ) = Exp(φ) Exp(Jr δ)
    hstep = 1e-6
    Rp = rt.matrix_from_rotation_vector(p)
    Rpt = np.swapaxes(Rp, -1, -2)
    fd_r = np.empty((n, 3, 3))
    fd_l = np.empty((n, 3, 3))
    for i in range(3):
        e = np.zeros(3)
        e[i] = hstep
        Rplus, Rminus = rt.matrix_from_rotation_vector(p + e), rt.matrix_from_rotation_vector(p - e)
        fd_r[:, :, i] = (rt.rotation_vector_from_matrix(Rpt @ Rplus)
                         - rt.rotation_vector_from_matrix(Rpt @ Rminus)) / (2 * hstep)  # fmt: skip
        fd_l[:, :, i] = (rt.rotation_vector_from_matrix(Rplus @ Rpt)
                         - rt.rotation_vector_from_matrix(Rminus @ Rpt)) / (2 * hstep)  # fmt: skip
    out["right_jacobian_fd"] = float(np.abs(fd_r - rt.right_jacobian(p)).max())
    out["left_jacobian_fd"] = float(np.abs(fd_l - rt.left_jacobian(p)).max())
    # BCH: residuals shrink as the cube (second order) and fourth power (third order)
    a = rng.normal(size=(n, 3))
    b = rng.normal(size=(n, 3))
    scales = np.logspace(-3, -1, 7)
    r2, r3 = [], []
    for sc in scales:
        A, B = sc * a, sc * b
        Z = rt.rotation_vector_from_matrix(
            rt.matrix_from_rotation_vector(A) @ rt.matrix_from_rotation_vector(B)
        )
        second = A + B + 0.5 * np.cross(A, B)
        third = second + (np.cross(A, np.cross(A, B)) + np.cross(B, np.cross(B, A))) / 12.0
        r2.append(np.abs(Z - second).max())
        r3.append(np.abs(Z - third).max())
    out["bch_order2"] = float(np.polyfit(np.log(scales), np.log(r2), 1)[0])
    out["bch_order3"] = float(np.polyfit(np.log(scales[2:]), np.log(r3[2:]), 1)[0])
    return out
