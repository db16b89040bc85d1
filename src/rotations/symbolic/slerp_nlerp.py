"""Slerp and nlerp derived on the 3-sphere.

Slerp: in the plane of unit quaternions ``q0`` and ``q1`` (angle ``Ω`` apart, ``cos Ω = q0·q1``)
look for ``q(t) = a q0 + b q1`` whose angle to ``q0`` is ``tΩ`` and to ``q1`` is ``(1 − t)Ω``.
The two conditions are linear in ``a`` and ``b``; solving them gives Shoemake's weights, which
are then checked to give ``|q(t)| = 1`` and the constant speed ``|q′(t)| = Ω``.

Nlerp: the normalised chord point sits at angle ``φ(t) = atan(t sin Ω / (1 − t + t cos Ω))``
from ``q0``; its derivative is the angular speed of nlerp on the sphere.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp


@dataclass(frozen=True)
class SlerpDerivation:
    """The symbols, conditions, solved weights and the checks of the slerp derivation."""

    t: sp.Symbol
    omega: sp.Symbol
    a: sp.Symbol
    b: sp.Symbol
    conditions: tuple[sp.Eq, sp.Eq]
    solution: dict[sp.Symbol, sp.Expr]
    weights: dict[sp.Symbol, sp.Expr]
    norm_squared: sp.Expr
    speed_squared: sp.Expr


@lru_cache(maxsize=1)
def slerp_derivation() -> SlerpDerivation:
    """Solve the two angle conditions for the slerp weights, and check unit norm and speed.

    Returns
    -------
    SlerpDerivation
        ``solution`` is what ``sympy.solve`` returns; ``weights`` the same in Shoemake's form
        ``sin((1 − t)Ω)/sin Ω`` and ``sin(tΩ)/sin Ω`` (``solution − weights`` simplifies to 0);
        ``norm_squared`` and ``speed_squared`` are ``|q(t)|²`` (= 1) and ``|q′(t)|²`` (= Ω²)
        computed from the weights with ``q0·q1 = cos Ω``.
    """
    t, W = sp.symbols("t Omega", positive=True)
    a, b = sp.symbols("a b", real=True)
    conditions = (
        sp.Eq(a + b * sp.cos(W), sp.cos(t * W)),
        sp.Eq(a * sp.cos(W) + b, sp.cos((1 - t) * W)),
    )
    solution = sp.solve(conditions, [a, b], dict=True)[0]
    weights = {a: sp.sin((1 - t) * W) / sp.sin(W), b: sp.sin(t * W) / sp.sin(W)}
    A, B = weights[a], weights[b]
    dA, dB = sp.diff(A, t), sp.diff(B, t)
    norm2 = sp.simplify(A**2 + B**2 + 2 * A * B * sp.cos(W))
    speed2 = sp.simplify(dA**2 + dB**2 + 2 * dA * dB * sp.cos(W))
    return SlerpDerivation(t, W, a, b, conditions, solution, weights, norm2, speed2)


def slerp_weight_defects() -> dict[sp.Symbol, sp.Expr]:
    """``solution − weights`` for each weight, simplified (both zero)."""
    d = slerp_derivation()
    return {k: sp.simplify(sp.expand_trig(d.solution[k] - d.weights[k])) for k in (d.a, d.b)}


@lru_cache(maxsize=1)
def nlerp_angle_rate() -> tuple[sp.Expr, sp.Expr]:
    """Angle ``φ(t)`` of the normalised chord point from ``q0``, and ``dφ/dt`` simplified.

    Uses the symbols ``t`` and ``Omega`` of :func:`slerp_derivation`.
    """
    d = slerp_derivation()
    t, W = d.t, d.omega
    phi = sp.atan(t * sp.sin(W) / (1 - t + t * sp.cos(W)))
    return phi, sp.simplify(sp.diff(phi, t))
