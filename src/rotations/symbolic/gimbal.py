"""Gimbal lock: the reduced matrix at pitch ±π/2 and the rank of the Euler-angle map.

Convention: as :mod:`.euler`.  The *body* angular velocity ω of ``R(t)`` is defined by
``Rᵀ Ṙ = [ω]×`` and the *space* one by ``Ṙ Rᵀ = [ω]×``; both are linear in the angle
rates, ``ω = E(angles) · (θ̇₁, θ̇₂, θ̇₃)``.  ``E`` is computed by differentiating the
derived matrix, not from a table.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy as sp

from .euler import _angles, essay_symbols, essay_zyx_matrix, euler_matrix
from .identities import reduce_identity, reduce_matrix

__all__ = [
    "euler_jacobian",
    "euler_jacobian_rank",
    "euler_rate_determinant",
    "euler_rate_matrix",
    "gimbal_lock_directions",
    "gimbal_lock_matrix",
    "skew",
    "vee",
]


def skew(w: Sequence[sp.Expr]) -> sp.Matrix:
    """The skew-symmetric ``[ω]×`` with ``[ω]× v = ω × v`` (the inverse of :func:`vee`).

    Parameters
    ----------
    w : sequence of 3 sympy.Expr

    Returns
    -------
    sympy.Matrix
        3x3 ``[[0, -w_z, w_y], [w_z, 0, -w_x], [-w_y, w_x, 0]]``.
    """
    x, y, z = (sp.sympify(c) for c in w)
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def vee(skew: sp.MatrixBase) -> sp.Matrix:
    """The vector ``ω`` of a skew-symmetric ``[ω]×``.

    Parameters
    ----------
    skew : sympy.Matrix
        3x3 skew-symmetric matrix.

    Returns
    -------
    sympy.Matrix
        3x1 ``(S[2,1], S[0,2], S[1,0])``.
    """
    return sp.Matrix([skew[2, 1], skew[0, 2], skew[1, 0]])


def gimbal_lock_matrix(sign: int = 1) -> tuple[sp.Matrix, sp.Expr]:
    """The essay's ``R_z(γ) R_y(β) R_x(α)`` at β = ±π/2 as a function of one angle combination.

    The combination is found, not assumed: the matrix depends on ``α + m γ`` only iff
    ``∂R/∂γ = m ∂R/∂α``; ``m`` is read off one entry and verified on all nine.  The
    matrix is then rewritten with α = φ − m γ and reduced, and γ drops out.

    Parameters
    ----------
    sign : int
        ``+1`` for β = π/2 (result depends on α − γ), ``−1`` for β = −π/2 (α + γ).

    Returns
    -------
    tuple
        ``(matrix, combination)``; the matrix entries are sines/cosines of ``combination``.
    """
    if sign not in (1, -1):
        raise ValueError("sign must be +1 or -1")
    alpha, beta, gamma = essay_symbols()
    locked = essay_zyx_matrix().subs(beta, sign * sp.pi / 2)
    d_alpha, d_gamma = locked.diff(alpha), locked.diff(gamma)
    entry = next(n for n in range(9) if reduce_identity(d_alpha[n]) != 0)
    m = sp.simplify(d_gamma[entry] / d_alpha[entry])
    if m.free_symbols or reduce_matrix(d_gamma - m * d_alpha) != sp.zeros(3, 3):
        raise RuntimeError(
            "the locked matrix does not depend on a single combination"
        )  # pragma: no cover
    phi = sp.Symbol("phi", real=True)
    reduced = reduce_matrix(locked.subs(alpha, phi - m * gamma))
    if gamma in reduced.free_symbols:  # pragma: no cover - guards the derivation
        raise RuntimeError("gamma did not drop out")
    combination = alpha + m * gamma
    return reduced.subs(phi, combination), combination


def gimbal_lock_directions(
    sign: int = 1, angles: Sequence[sp.Expr] | None = None
) -> tuple[sp.Matrix, sp.Matrix]:
    """The two null spaces of the ZYX body rate matrix ``E`` at pitch ``sign · π/2``.

    ``E`` has rank 2 there (:func:`euler_jacobian_rank`).  Its null space is the combination
    of angle rates that does not move the attitude; the null space of ``Eᵀ`` is the body
    direction that no angle rates reach (the lost direction).  The lost direction is computed as
    the cross product of the two columns of ``E`` that stay independent (the pitch and roll
    columns), so it is valid for every roll, including ``cos φ = 0``.

    Parameters
    ----------
    sign : int
        ``+1`` for pitch π/2, ``-1`` for -π/2.
    angles : sequence of 3 sympy.Expr, optional
        ``(yaw, pitch, roll)`` symbols; default ``theta_1, theta_2, theta_3``.

    Returns
    -------
    tuple of sympy.Matrix
        ``(rates, lost)``, both 3x1: ``rates`` spans the null space of ``E`` (yaw, pitch, roll
        rates), ``lost`` is a unit vector in body axes spanning the null space of ``Eᵀ``.
    """
    if sign not in (1, -1):
        raise ValueError(f"sign must be +1 or -1, got {sign!r}")
    a = _angles(angles)
    locked = euler_rate_matrix("ZYX", a).subs(a[1], sign * sp.pi / 2)
    rates = locked.nullspace()
    if len(rates) != 1:  # pragma: no cover - guards the derivation
        raise RuntimeError("E at lock should have a one-dimensional null space")
    lost = reduce_matrix(locked[:, 2].cross(locked[:, 1]))
    unit = reduce_identity(lost.dot(lost)) == 1
    if reduce_matrix(locked.T * lost) != sp.zeros(3, 1) or not unit:  # pragma: no cover
        raise RuntimeError("the lost direction is not a unit null vector of E^T")
    return rates[0], lost


def euler_jacobian(seq: str, angles: Sequence[sp.Expr] | None = None) -> sp.Matrix:
    """The 9x3 Jacobian of the (row-major flattened) matrix entries w.r.t. the angles.

    Parameters
    ----------
    seq : str
        Euler sequence (scipy convention).
    angles : sequence of 3 sympy.Expr, optional
        Defaults to ``theta_1, theta_2, theta_3``.

    Returns
    -------
    sympy.Matrix
        9x3.
    """
    a = _angles(angles)
    return euler_matrix(seq, a).reshape(9, 1).jacobian(sp.Matrix(a))


def euler_rate_matrix(
    seq: str, angles: Sequence[sp.Expr] | None = None, frame: str = "body"
) -> sp.Matrix:
    """``E`` with ``ω = E · angle rates``, from ``Rᵀ ∂R/∂θₙ`` (body) or ``∂R/∂θₙ Rᵀ`` (space).

    For Tait–Bryan sequences ``det E = ±cos θ₂``, for proper Euler sequences
    ``det E = ±sin θ₂``: the map from angles to rotations loses rank where it vanishes.

    Parameters
    ----------
    seq : str
        Euler sequence.
    angles : sequence of 3 sympy.Expr, optional
        Defaults to ``theta_1, theta_2, theta_3``.
    frame : {"body", "space"}
        Which angular velocity.

    Returns
    -------
    sympy.Matrix
        3x3, reduced with sin² + cos² = 1.
    """
    if frame not in ("body", "space"):
        raise ValueError("frame must be 'body' or 'space'")
    a = _angles(angles)
    r = euler_matrix(seq, a)
    columns = []
    for angle in a:
        d = r.diff(angle)
        columns.append(vee(r.T * d if frame == "body" else d * r.T))
    return reduce_matrix(sp.Matrix.hstack(*columns))


def euler_rate_determinant(seq: str, angles: Sequence[sp.Expr] | None = None) -> sp.Expr:
    """``det E`` of :func:`euler_rate_matrix` (body frame), reduced: ``±cos θ₂`` or ``±sin θ₂``.

    Parameters
    ----------
    seq : str
        Euler sequence.
    angles : sequence of 3 sympy.Expr, optional
        Defaults to ``theta_1, theta_2, theta_3``.

    Returns
    -------
    sympy.Expr
        The determinant; it vanishes exactly at gimbal lock.
    """
    return reduce_identity(euler_rate_matrix(seq, angles).det(method="berkowitz"))


def euler_jacobian_rank(
    seq: str, values: Mapping[sp.Symbol, sp.Expr] | None = None, which: str = "rate"
) -> int:
    """Rank of the Euler-angle map, generically (symbolic) or at a point.

    Parameters
    ----------
    seq : str
        Euler sequence.
    values : mapping, optional
        Substitutions for ``theta_1..3`` (e.g. ``{theta_2: pi/2}``); missing angles stay
        symbolic (rank then is the generic rank in them).
    which : {"rate", "entries"}
        ``"rate"``: the 3x3 :func:`euler_rate_matrix`; ``"entries"``: the 9x3
        :func:`euler_jacobian` (same rank, since ``∂R/∂θₙ = R [ωₙ]×``).

    Returns
    -------
    int
        3 generically, 2 at gimbal lock.
    """
    if which not in ("rate", "entries"):
        raise ValueError("which must be 'rate' or 'entries'")
    if which == "rate":
        m = euler_rate_matrix(seq)
    else:  # a real matrix J has the rank of its 3x3 Gram matrix JᵀJ (cheaper to reduce)
        j = euler_jacobian(seq)
        m = j.T * j
    if values:
        m = m.subs(dict(values))
    return reduce_matrix(m).rank(simplify=True)
