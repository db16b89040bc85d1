"""Squad's control points from the C¹ condition, and the cumulative B-spline basis.

Squad. A squad segment from key ``q_i`` to ``q_{i+1}`` (local parameter ``h`` in [0, 1]) is
``slerp(slerp(q_i, q_{i+1}; h), slerp(s_i, s_{i+1}; h); w(h))`` with the blend
``w(h) = 2h(1 − h)``. At ``h = 0`` and ``h = 1`` the blend is 0, so the curve is at the key and
(by the product rule, ``d/dh slerp(a, b; w) = a′ + w′ a log(a⁻¹ b)`` where ``w = 0``) its
body-frame tangent ``q⁻¹ dq/dh`` is ``L_i + w′(0) T_i`` leaving ``q_i`` and
``L_{i−1} + w′(1) T_i`` arriving there from the previous segment, with
``L_i = log(q_i⁻¹ q_{i+1})`` and ``T_i = log(q_i⁻¹ s_i)`` (pure quaternions, as 3-vectors).
Dividing by the durations ``Δ_{i−1}``, ``Δ_i`` gives the tangent per unit time; asking the two
to agree is three linear equations for ``T_i``, which :func:`squad_c1_solution` solves.

Cumulative B-spline. :func:`cumulative_bspline_basis_uniform` builds the uniform cubic
B-splines with ``sympy.bspline_basis_set``, sums them from the right (Kim, Kim and Shin 1995)
and checks that the sums join with two continuous derivatives at the knots.

Convention: Hamilton quaternions, scalar first; vectors are the vector parts of pure
quaternions in the body frame of the key.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

__all__ = [
    "CumulativeBasis",
    "SquadC1",
    "cumulative_bspline_basis_uniform",
    "squad_c1_solution",
]


@dataclass(frozen=True)
class SquadC1:
    """The C¹ condition of squad at an interior key and its solution.

    Attributes
    ----------
    h : sympy.Symbol
        Local parameter of a segment.
    blend : sympy.Expr
        ``w(h) = 2h(1 − h)``.
    blend_slopes : tuple of sympy.Expr
        ``(w′(0), w′(1)) = (2, −2)``.
    L_in, L_out, T : sympy.Matrix, shape (3, 1)
        ``L_{i−1}``, ``L_i`` and the unknown ``T_i = log(q_i⁻¹ s_i)``.
    d_in, d_out : sympy.Symbol
        Durations ``Δ_{i−1}`` and ``Δ_i`` (positive).
    arriving, leaving : sympy.Matrix, shape (3, 1)
        Body tangents per unit time at the key from the previous and the next segment.
    solution : sympy.Matrix, shape (3, 1)
        ``T_i`` solved from ``arriving = leaving``.
    uniform : sympy.Matrix, shape (3, 1)
        The solution at ``Δ_{i−1} = Δ_i``: ``(L_{i−1} − L_i) / 4``.
    velocity : sympy.Matrix, shape (3, 1)
        The common tangent at the key, ``(L_{i−1} + L_i) / (Δ_{i−1} + Δ_i)``.
    classic_jump : sympy.Matrix, shape (3, 1)
        ``leaving − arriving`` when the uniform ``T_i`` is used with unequal durations.
    """

    h: sp.Symbol
    blend: sp.Expr
    blend_slopes: tuple[sp.Expr, sp.Expr]
    L_in: sp.Matrix
    L_out: sp.Matrix
    T: sp.Matrix
    d_in: sp.Symbol
    d_out: sp.Symbol
    arriving: sp.Matrix
    leaving: sp.Matrix
    solution: sp.Matrix
    uniform: sp.Matrix
    velocity: sp.Matrix
    classic_jump: sp.Matrix


def _vector(name: str) -> sp.Matrix:
    return sp.Matrix(sp.symbols(f"{name}_x {name}_y {name}_z", real=True))


@lru_cache(maxsize=1)
def squad_c1_solution() -> SquadC1:
    """Solve squad's C¹ condition at an interior key for its control point.

    Returns
    -------
    SquadC1
        The tangents from both sides, the solved ``T_i``, its uniform special case, the
        tangent at the key and the jump left by the uniform control points at unequal
        durations.
    """
    h = sp.Symbol("h", real=True)
    blend = 2 * h * (1 - h)
    slopes = (sp.diff(blend, h).subs(h, 0), sp.diff(blend, h).subs(h, 1))
    L_in, L_out, T = _vector("L_in"), _vector("L_out"), _vector("T")
    d_in, d_out = sp.symbols("Delta_in Delta_out", positive=True)
    arriving = (L_in + slopes[1] * T) / d_in
    leaving = (L_out + slopes[0] * T) / d_out
    sol = sp.solve(list(arriving - leaving), list(T), dict=True)[0]
    solution = sp.Matrix([sp.factor(sol[c]) for c in T])
    uniform = sp.simplify(solution.subs({d_in: 1, d_out: 1}))
    velocity = sp.simplify(leaving.subs(dict(zip(T, solution, strict=True))))
    classic = dict(zip(T, (L_in - L_out) / 4, strict=True))
    classic_jump = sp.simplify((leaving - arriving).subs(classic))
    return SquadC1(
        h, blend, slopes, L_in, L_out, T, d_in, d_out, arriving, leaving,
        solution, uniform, velocity, classic_jump,
    )  # fmt: skip


@dataclass(frozen=True)
class CumulativeBasis:
    """Uniform cubic B-splines on one segment and their cumulative sums.

    Attributes
    ----------
    u : sympy.Symbol
        Local parameter in [0, 1].
    basis : tuple of sympy.Expr
        The four B-splines non-zero on the segment, ``N_{j−1}, …, N_{j+2}``, as cubics in ``u``.
    cumulative : tuple of sympy.Expr
        ``B̃_j, B̃_{j+1}, B̃_{j+2}`` (``B̃_k = Σ_{l ≥ k} N_l``; ``B̃_{j−1} = 1``).
    at_start, at_end : tuple of sympy.Expr
        The cumulative values at ``u = 0`` and ``u = 1``.
    joins : tuple of sympy.Expr
        For derivative orders 0, 1, 2: the largest mismatch (0 if they join) between each
        cumulative function at the end of one segment and the same function at the start of
        the next, where the window has moved on by one key.
    """

    u: sp.Symbol
    basis: tuple[sp.Expr, ...]
    cumulative: tuple[sp.Expr, ...]
    at_start: tuple[sp.Expr, ...]
    at_end: tuple[sp.Expr, ...]
    joins: tuple[sp.Expr, ...]


def _piece_on_unit_interval(f: sp.Expr, x: sp.Symbol) -> sp.Expr:
    half = sp.Rational(1, 2)
    for expr, cond in sp.piecewise_fold(f).args:
        if bool(cond.subs(x, half)):
            return sp.expand(expr)
    raise AssertionError("no piece covers (0, 1)")  # pragma: no cover


@lru_cache(maxsize=1)
def cumulative_bspline_basis_uniform() -> CumulativeBasis:
    """The uniform cubic B-spline basis on [0, 1] from sympy, summed cumulatively.

    Returns
    -------
    CumulativeBasis
        The four basis cubics, the three cumulative ones, their end values and the
        continuity checks of orders 0, 1 and 2 across a knot.
    """
    u = sp.Symbol("u", real=True)
    basis = tuple(
        _piece_on_unit_interval(f, u) for f in sp.bspline_basis_set(3, list(range(-3, 5)), u)
    )
    cumulative = tuple(sp.expand(sum(basis[k:])) for k in range(1, 4))
    start = tuple(c.subs(u, 0) for c in cumulative)
    end = tuple(c.subs(u, 1) for c in cumulative)
    full = (sp.Integer(1), *cumulative)  # B̃_{j−1}, ..., B̃_{j+2}
    # B̃_j, B̃_{j+1}, B̃_{j+2}, B̃_{j+3} (= 0) at the end of segment j must equal the same
    # functions at the start of segment j + 1, where they are its 1, B̃, B̃, B̃.
    before = (*cumulative, sp.Integer(0))
    joins = []
    for order in range(3):
        gaps = [
            sp.diff(a, u, order).subs(u, 1) - sp.diff(b, u, order).subs(u, 0)
            for a, b in zip(before, full, strict=True)
        ]
        joins.append(max(abs(g) for g in gaps))
    return CumulativeBasis(u, basis, cumulative, start, end, tuple(joins))
