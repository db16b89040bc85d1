"""The parametrizations derived in sympy: maps, singular sets, compositions, counts, and the
comparison measurements built on them."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotations as rt
from rotations import symbolic as rs
from rotations.comparison import parametrizations as cp
from rotations.symbolic import parametrizations as P

THETA = sp.Symbol("theta", positive=True)


def test_derived_formulas_agree_with_the_package_at_seeded_points() -> None:
    defects = P.numeric_defects(n=150, seed=3)
    assert len(defects) >= 13
    assert max(defects.values()) < 1e-12, defects


def test_mrp_inverse_is_derived_not_assumed() -> None:
    _, roots = P.mrp_inverse_derivation()
    P_ = sp.Symbol("P", nonnegative=True)
    assert -1 in roots
    assert [r for r in roots if r != -1] == [(1 - P_) / (1 + P_)]


def test_singular_values_in_closed_form() -> None:
    along, across = P.singular_values("Gibbs", in_angle=True)
    assert sp.simplify(along - 2 * sp.cos(THETA / 2) ** 2) == 0
    along, across = P.singular_values("MRP", in_angle=True)
    assert sp.simplify(along - across) == 0  # the MRPs are conformal
    assert sp.simplify(P.inverse_amplification("MRP") - 1 / (4 * sp.cos(THETA / 4) ** 2)) == 0
    amp_rv = P.inverse_amplification("rotation vector")
    assert sp.simplify(amp_rv.subs(THETA, sp.pi) - sp.pi / 2) == 0


@pytest.mark.parametrize(
    ("name", "angle"),
    [("rotation vector", 2 * sp.pi), ("Gibbs", sp.pi), ("MRP", 2 * sp.pi), ("Cayley", sp.pi)],
)
def test_singular_sets(name: str, angle: sp.Expr) -> None:
    assert P.singular_set(name).angle == angle


def test_euler_singular_set_is_gimbal_lock() -> None:
    assert P.singular_set("Euler ZYX").solutions == sp.FiniteSet(-sp.pi / 2, sp.pi / 2)


def test_cayley_factor_and_gibbs_composition_sign() -> None:
    assert P.cayley_gibbs_factor() == 1
    _, sigma = P.gibbs_composition()
    assert sigma == 1


def test_cost_table_counts_are_the_opcount_of_the_expressions() -> None:
    costs = P.cost_table()
    gibbs_from = costs["Gibbs"]["from quaternion"]
    q = rs.quaternion_symbols("q")
    direct = rs.count_operations(q[1:, 0] / q[0])
    assert {k: gibbs_from[k] for k in direct} == direct
    assert gibbs_from["total"] == sum(direct.values()) and direct["div"] >= 1
    assert (
        costs["quaternion"]["compose"]["mul"] == 16 and costs["quaternion"]["compose"]["add"] == 12
    )
    assert costs["rotation vector"]["to quaternion"]["trig"] == 2
    assert costs["Euler ZYX"]["compose"] is None


def test_sweeps_match_the_derived_amplification() -> None:
    sweeps = cp.sweeps(np.logspace(-3, 0, 7), n_random=4, seed=1)
    by = {s.name: s for s in sweeps}
    for s in sweeps:
        if s.predicted is not None:
            np.testing.assert_allclose(s.amplification, s.predicted, rtol=1e-3)
    assert by["Gibbs"].growth() == pytest.approx(-2, abs=0.02)
    assert by["rotation vector, past π"].growth() == pytest.approx(-1, abs=0.02)
    assert by["MRP, shadow switch"].amplification.max() <= 0.5


def test_shadow_trajectory_is_bounded_and_the_same_motion() -> None:
    tr = cp.shadow_trajectory(n=401, nutation=0.1)
    assert np.linalg.norm(tr.raw, axis=1).max() > 30  # about 4 / nutation
    assert np.linalg.norm(tr.switched, axis=1).max() <= 1 + 1e-12
    assert cp.switched_rotations_agree(tr) < 1e-12
    assert len(tr.switches) == 2


def test_table_rows() -> None:
    T = {r["representation"]: r for r in cp.table()}
    assert T["quaternion"]["numbers"] == 4 and T["rotation matrix"]["numbers"] == 9
    assert T["Gibbs"]["singular"] and not T["MRP"]["singular"]
    assert not T["rotation vector"]["compose closed form"] and T["MRP"]["compose closed form"]
    assert T["Gibbs"]["from quaternion"] < T["rotation vector"]["from quaternion"]


def test_numeric_gibbs_and_mrp_agree_with_their_angle_formulas_from_sympy() -> None:
    f = sp.lambdify(THETA, P.inverse_amplification("Gibbs"))
    assert f(np.pi - 1e-3) == pytest.approx(2e6, rel=1e-6)
    q = rt.quaternion_from_axis_angle([1, 0, 0], 3.0)
    assert np.linalg.norm(rt.gibbs_from_quaternion(q)) == pytest.approx(np.tan(1.5))
