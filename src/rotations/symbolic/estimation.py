"""Estimation, averaging and decomposition of rotations, derived with sympy.

* **Davenport's matrix.** With the homogeneous rotation matrix ``H(q) = |q|² R(q)`` (entries
  quadratic in ``q``, derived from ``q v q*``), Wahba's gain ``tr(H(q) Bᵀ)`` is a quadratic form
  ``qᵀ K q``; ``K`` is read off as half its Hessian and compared with the closed form
  ``[[σ, zᵀ], [z, S − σI]]``, ``σ = tr B``, ``S = B + Bᵀ``, ``z = (B₂₁ − B₁₂, B₀₂ − B₂₀,
  B₁₀ − B₀₁)``. For one pair, ``½|a − H b|² = ½|a|² + ½|q|⁴|b|² − qᵀ K(a bᵀ) q``: on the unit
  sphere the loss is ``λ₀ − qᵀ K q``.
* **QUEST.** ``det(λI − K)`` equals Shuster's quartic ``λ⁴ − (a + b)λ² − cλ + (ab + cσ − d)``
  and the adjugate ``adj(ρI − S) = S² + (ρ − tr S) S + (ρ² − ρ tr S + κ) I`` of the 3x3 block,
  which gives the eigenvector in closed form.
* **The chordal mean.** ``tr(H(p)ᵀ H(q)) = 4 (p·q)² − |p|²|q|²``: the Frobenius distance of
  rotation matrices is a function of ``(p·q)²``, so the quaternion and matrix chordal means
  coincide.
* **Shortest arc.** ``q = (|u||v| + u·v, u × v)`` turns ``u`` into a multiple of ``v``: the
  vector part of ``q u q*`` crossed with ``v`` reduces to zero modulo ``s² = |u|²|v|²``;
  ``|u + v|²/4 = cos²(θ/2)`` for unit vectors at angle θ.
* **Swing-twist.** With ``t = (w, (v·n) n)`` the swing ``q t*`` has vector part ``· n`` equal
  to ``w (v·n)(1 − |n|²)``, zero for a unit axis, and ``(q t*) t = |t|² q`` exactly.

Conventions: Hamilton quaternions, scalar first ``(w, x, y, z)``, active rotations, ``a ≈ R b``
and ``B = Σ wᵢ aᵢ bᵢᵀ``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from .identities import reduce_identity
from .quaternion import conjugate, multiply, norm_squared, quaternion_symbols, vector_symbols
from .rotation import matrix_from_quaternion, sandwich

__all__ = [
    "DavenportDerivation",
    "chordal_trace_identity",
    "davenport_derivation",
    "homogeneous_rotation_matrix",
    "profile_symbols",
    "quest_adjugate_defect",
    "quest_characteristic_defect",
    "shortest_arc_defects",
    "swing_twist_defects",
    "wahba_loss_defect",
]


def profile_symbols() -> sp.Matrix:
    """The 3x3 matrix of real symbols ``B_ij`` (Wahba's attitude profile matrix)."""
    return sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"B_{i}{j}", real=True))


@cache
def homogeneous_rotation_matrix() -> sp.ImmutableMatrix:
    """``H(q) = |q|² R(q)``, quadratic in the symbols ``q_w, ..., q_z`` (``H = R`` for unit q)."""
    q = quaternion_symbols("q")
    H = matrix_from_quaternion(unit=False) * norm_squared(q)
    return sp.ImmutableMatrix(H.applyfunc(sp.cancel).applyfunc(sp.expand))


@dataclass(frozen=True)
class DavenportDerivation:
    """Davenport's K read off from Wahba's gain.

    Attributes
    ----------
    q : sympy.Matrix
        The quaternion symbols (4x1).
    B : sympy.Matrix
        The profile-matrix symbols (3x3).
    gain : sympy.Expr
        ``tr(H(q) Bᵀ)``.
    K : sympy.Matrix
        Half the Hessian of the gain in ``q``.
    closed_form : sympy.Matrix
        ``[[σ, zᵀ], [z, S − σI]]``.
    defect : sympy.Matrix
        ``K − closed_form``, expanded (the zero matrix).
    form_defect : sympy.Expr
        ``gain − qᵀ K q``, expanded (zero: the gain is exactly the quadratic form).
    """

    q: sp.Matrix
    B: sp.Matrix
    gain: sp.Expr
    K: sp.Matrix
    closed_form: sp.Matrix
    defect: sp.Matrix
    form_defect: sp.Expr


def _closed_form_k(B: sp.Matrix) -> sp.Matrix:
    sigma = B.trace()
    S = B + B.T
    z = sp.Matrix([B[2, 1] - B[1, 2], B[0, 2] - B[2, 0], B[1, 0] - B[0, 1]])
    top = sp.Matrix([[sigma, *z]])
    bottom = sp.Matrix.hstack(z, S - sigma * sp.eye(3))
    return sp.Matrix.vstack(top, bottom)


@cache
def davenport_derivation() -> DavenportDerivation:
    """Derive Davenport's K from the gain ``tr(H(q) Bᵀ)`` (see the module docstring)."""
    q = quaternion_symbols("q")
    B = profile_symbols()
    H = sp.Matrix(homogeneous_rotation_matrix())
    gain = sp.expand(sum(H[i, j] * B[i, j] for i in range(3) for j in range(3)))
    K = sp.hessian(gain, list(q)) / 2
    closed = _closed_form_k(B)
    defect = (K - closed).applyfunc(sp.expand)
    form_defect = sp.expand(gain - (q.T * K * q)[0, 0])
    return DavenportDerivation(q, B, gain, sp.Matrix(K), closed, defect, form_defect)


@cache
def wahba_loss_defect() -> sp.Expr:
    """``½|a − H b|² − (½|a|² + ½|q|⁴|b|² − qᵀ K(a bᵀ) q)``, expanded: zero for every q, a, b."""
    q = quaternion_symbols("q")
    a, b = vector_symbols("a"), vector_symbols("b")
    H = sp.Matrix(homogeneous_rotation_matrix())
    r = a - H * b
    loss = (r.T * r)[0, 0] / 2
    K = _closed_form_k(a * b.T)
    n2 = norm_squared(q)
    model = (a.T * a)[0, 0] / 2 + n2**2 * (b.T * b)[0, 0] / 2 - (q.T * K * q)[0, 0]
    return sp.expand(loss - model)


def _symmetric(name: str) -> sp.Matrix:
    s = {(i, j): sp.Symbol(f"{name}_{min(i, j)}{max(i, j)}", real=True) for i in range(3)
         for j in range(3)}  # fmt: skip
    return sp.Matrix(3, 3, lambda i, j: s[(i, j)])


@cache
def quest_characteristic_defect() -> tuple[sp.Expr, sp.Expr]:
    """``det(λI − K)`` and its difference from Shuster's quartic (expanded: zero).

    ``K = [[σ, zᵀ], [z, S − σI]]`` with symbolic symmetric ``S``, ``z`` and ``σ = tr S / 2``;
    ``a = σ² − κ``, ``b = σ² + zᵀz``, ``c = Δ + zᵀSz``, ``d = zᵀS²z``, ``κ = tr adj S``,
    ``Δ = det S``.
    """
    lam = sp.Symbol("lambda", real=True)
    S = _symmetric("S")
    z = vector_symbols("z")
    sigma = S.trace() / 2
    K = sp.Matrix.vstack(sp.Matrix([[sigma, *z]]), sp.Matrix.hstack(z, S - sigma * sp.eye(3)))
    charpoly = sp.expand((lam * sp.eye(4) - K).det(method="berkowitz"))
    kappa = S.adjugate().trace()
    delta = S.det()
    ca = sigma**2 - kappa
    cb = sigma**2 + (z.T * z)[0, 0]
    cc = delta + (z.T * S * z)[0, 0]
    cd = (z.T * S * S * z)[0, 0]
    quartic = lam**4 - (ca + cb) * lam**2 - cc * lam + (ca * cb + cc * sigma - cd)
    return charpoly, sp.expand(charpoly - quartic)


@cache
def quest_adjugate_defect() -> sp.Matrix:
    """``(ρI − S)(S² + (ρ − tr S)S + (ρ² − ρ tr S + κ)I) − det(ρI − S) I`` (zero matrix)."""
    rho = sp.Symbol("rho", real=True)
    S = _symmetric("S")
    kappa = S.adjugate().trace()
    tr = S.trace()
    adj = S * S + (rho - tr) * S + (rho**2 - rho * tr + kappa) * sp.eye(3)
    M = rho * sp.eye(3) - S
    return (M * adj - M.det() * sp.eye(3)).applyfunc(sp.expand)


@cache
def chordal_trace_identity() -> sp.Expr:
    """``tr(H(p)ᵀ H(q)) − (4 (p·q)² − |p|²|q|²)``, expanded: zero."""
    p, q = quaternion_symbols("p"), quaternion_symbols("q")
    H = sp.Matrix(homogeneous_rotation_matrix())
    Hp = H.xreplace(dict(zip(quaternion_symbols("q"), p, strict=True)))
    tr = (Hp.T * H).trace()
    dot = (p.T * q)[0, 0]
    return sp.expand(tr - (4 * dot**2 - norm_squared(p) * norm_squared(q)))


@cache
def shortest_arc_defects() -> tuple[sp.Matrix, sp.Expr]:
    """Checks of the shortest-arc quaternion ``q = (s + u·v, u × v)``, ``s = |u||v|``.

    Returns
    -------
    parallel : sympy.Matrix
        ``vec(q u q*) × v`` reduced modulo ``s² − |u|²|v|²`` (zero: ``q`` turns ``u`` onto the
        line of ``v``).
    half_angle : sympy.Expr
        ``|u + v|²/4 − cos²(θ/2)`` for ``u = (1, 0, 0)``, ``v = (cos θ, sin θ, 0)`` (zero).
    """
    u, v = vector_symbols("u"), vector_symbols("v")
    s = sp.Symbol("s", positive=True)
    q = sp.Matrix([s + (u.T * v)[0, 0], *u.cross(v)])
    image = sandwich(q, list(u))[1:, 0]
    constraint = s**2 - (u.T * u)[0, 0] * (v.T * v)[0, 0]
    cross = image.cross(v)
    parallel = cross.applyfunc(lambda e: reduce_identity(sp.expand(e), [constraint]))
    th = sp.Symbol("theta", real=True)
    uu = sp.Matrix([1, 0, 0])
    vv = sp.Matrix([sp.cos(th), sp.sin(th), 0])
    half = ((uu + vv).T * (uu + vv))[0, 0] / 4 - sp.cos(th / 2) ** 2
    return parallel, sp.simplify(sp.expand_trig(half))


@cache
def swing_twist_defects() -> tuple[sp.Matrix, sp.Expr, sp.Matrix]:
    """The swing-twist projection, with ``t = (w, (v·n) n)`` and ``swing = q ⊗ t*``.

    Returns
    -------
    twist : sympy.Matrix
        ``t`` (4x1), un-normalised.
    perpendicular : sympy.Expr
        ``vec(q t*) · n − w (v·n)(1 − |n|²)``, expanded (zero): the swing axis is perpendicular
        to a unit ``n``.
    recomposition : sympy.Matrix
        ``(q t*) t − |t|² q``, expanded (zero).
    """
    q = quaternion_symbols("q")
    n = vector_symbols("n")
    w, vec = q[0], sp.Matrix(q[1:])
    d = (vec.T * n)[0, 0]
    t = sp.Matrix([w, *(d * n)])
    swing = multiply(q, conjugate(t))
    perp = sp.expand((sp.Matrix(swing[1:]).T * n)[0, 0] - w * d * (1 - (n.T * n)[0, 0]))
    recomposition = (multiply(swing, t) - norm_squared(t) * q).applyfunc(sp.expand)
    return t, perp, recomposition
