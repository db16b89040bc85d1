"""Three-number parametrizations compared: conditioning near their singular sets, the MRP shadow
switch along a trajectory, and the comparison table (numbers stored, singular set, cost to and from
a quaternion, composition).

Conventions: Hamilton quaternions scalar first ``(w, x, y, z)``, active rotations, radians.

*Conditioning* is measured as in :mod:`.singularities`: the rotation ``q`` is turned by ``±h``
about each body axis and the change of the parameters divided by ``2h`` gives one column of the
Jacobian of the map rotation → parameters; its largest singular value, the *amplification*, is
the parameter change per radian of rotation.  Here ``h = 10⁻³ d`` at distance ``d`` from the
singular set, so that the finite difference resolves the growth.  The prediction it is checked
against is :func:`rotations.symbolic.parametrizations.inverse_amplification` (``1/σ_min`` of the
derived map).

Importing this module imports numpy only; :func:`table` and :func:`predicted_amplification`
import sympy when called.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np

from .. import (
    GimbalLockWarning,
    cayley_from_matrix,
    euler_from_quaternion,
    gibbs_from_quaternion,
    matrix_from_quaternion,
    mrp_from_quaternion,
    mrp_shadow,
    quaternion_from_euler,
    quaternion_from_mrp,
    quaternion_multiply,
    rotation_vector_from_quaternion,
)
from .singularities import conditioning

__all__ = [
    "ParamSweep",
    "ShadowTrajectory",
    "predicted_amplification",
    "shadow_trajectory",
    "sweeps",
    "switched_rotations_agree",
    "table",
]

Map = Callable[[np.ndarray], np.ndarray]


def _cayley_vector(q: np.ndarray) -> np.ndarray:
    S = cayley_from_matrix(matrix_from_quaternion(q))
    return np.stack([S[..., 2, 1], S[..., 0, 2], S[..., 1, 0]], axis=-1)


def _mrp_branch(q: np.ndarray) -> np.ndarray:
    """``v / (1 + w)`` on the branch ``w < 0`` (the shadow of the canonical MRP)."""
    return mrp_shadow(mrp_from_quaternion(q))


def _rotvec_branch(q: np.ndarray) -> np.ndarray:
    """``θ n`` with ``θ`` in ``(π, 2π)``: the canonical vector continued past the half turn."""
    r = rotation_vector_from_quaternion(q)
    n = np.linalg.norm(r, axis=-1, keepdims=True)
    return r * (1.0 - 2.0 * np.pi / n)


def _euler(q: np.ndarray) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        return euler_from_quaternion(q, "ZYX")


@dataclass(frozen=True)
class ParamSweep:
    """Amplification of the map rotation → parameters along a path towards a singular set.

    Attributes
    ----------
    name : str
        Parametrization (and branch).
    trouble : str
        What is approached.
    distance : ndarray
        Distance ``d`` (radians of rotation) from it.
    angle : ndarray or None
        Rotation angle at each distance (``None`` for Euler angles).
    amplification : ndarray
        Median over random axes of the measured largest singular value.
    predicted : ndarray or None
        The derived ``1/σ_min`` at the same angles (``None`` for Euler angles).
    """

    name: str
    trouble: str
    distance: np.ndarray
    angle: np.ndarray | None
    amplification: np.ndarray
    predicted: np.ndarray | None

    def growth(self) -> float:
        """Log-log slope of the amplification over the last decade of ``distance`` approached."""
        d, a = np.log10(self.distance), np.log10(self.amplification)
        k = d <= d.min() + 1.0
        return float(np.polyfit(d[k], a[k], 1)[0])


def predicted_amplification(name: str) -> Callable[[np.ndarray], np.ndarray]:
    """Numpy function ``θ ↦ 1/σ_min(θ)`` of the derived parametrization ``name``.

    Parameters
    ----------
    name : {"rotation vector", "Gibbs", "MRP"}

    Returns
    -------
    callable
    """
    import sympy as sp

    from ..symbolic.parametrizations import inverse_amplification

    theta = sp.Symbol("theta", positive=True)
    f = sp.lambdify(theta, inverse_amplification(name), modules="numpy")
    return lambda t: np.asarray(f(np.asarray(t, float)), float) * np.ones_like(t, dtype=float)


def _turn(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """``(cos(θ/2), sin(θ/2) u)`` for unit axes: the half-angle formula with its own sign.

    Beyond a half turn this has ``w < 0``: the continuous branch the sweeps approach, which the
    package's conversions (returning the canonical ``w >= 0``) would fold back.
    """
    half = 0.5 * np.asarray(angle, dtype=float)
    return np.concatenate([np.cos(half)[..., None], np.sin(half)[..., None] * axis], axis=-1)


SWEEP_STEP = 1e-3
"""The sweeps' finite-difference step per unit distance: ``h = SWEEP_STEP * d``."""


def sweeps(
    distances: np.ndarray | None = None, n_random: int = 12, seed: int = 0
) -> list[ParamSweep]:
    """Measured amplification as each parametrization approaches its singular set.

    Gibbs vector and Cayley transform: ``θ = π - d`` (the half turn); MRPs on the continuous
    branch ``w < 0`` and the rotation vector continued past ``π``: ``θ = 2π - d`` (the full
    turn); the canonical MRP (after the shadow switch) at those same rotations; Euler ZYX: the
    middle angle ``π/2 - d`` (gimbal lock), outer angles random.

    Parameters
    ----------
    distances : ndarray, optional
        Default 17 values from 1e-4 to 1, log spaced (below about 1e-5 the branch formulas
        lose the digits the finite difference needs: ``1 + w`` is ``d²/8``).
    n_random : int
        Random axes (or outer angles) per distance.
    seed : int

    Returns
    -------
    list of ParamSweep
    """
    if distances is None:
        distances = np.logspace(-4, 0, 17)
    rng = np.random.default_rng(seed)

    def axes(n: int) -> np.ndarray:
        u = rng.normal(size=(n, 3))
        return u / np.linalg.norm(u, axis=1, keepdims=True)

    specs: list[tuple[str, str, Map, Callable[[float], float] | None, str | None]] = [
        ("Gibbs", "half turn", gibbs_from_quaternion, lambda d: np.pi - d, "Gibbs"),
        ("Cayley", "half turn", _cayley_vector, lambda d: np.pi - d, "Gibbs"),
        ("MRP, continuous branch", "full turn", _mrp_branch, lambda d: 2 * np.pi - d, "MRP"),
        ("MRP, shadow switch", "full turn", mrp_from_quaternion, lambda d: 2 * np.pi - d, None),
        (
            "rotation vector, past π",
            "full turn",
            _rotvec_branch,
            lambda d: 2 * np.pi - d,
            "rotation vector",
        ),
        ("Euler ZYX", "gimbal lock", _euler, None, None),
    ]
    out = []
    for name, trouble, f, angle_of, pred_name in specs:
        amp = []
        for d in distances:
            if angle_of is None:
                outer = rng.uniform(-np.pi, np.pi, (n_random, 2))
                ang = np.stack([outer[:, 0], np.full(n_random, np.pi / 2 - d), outer[:, 1]], 1)
                q = quaternion_from_euler(ang, "ZYX")
                a, _ = conditioning(f, q, SWEEP_STEP * d, (0, 2))
            else:
                q = _turn(axes(n_random), np.full(n_random, angle_of(d)))
                a, _ = conditioning(f, q, SWEEP_STEP * d)
            amp.append(np.median(a))
        angle = None if angle_of is None else np.array([angle_of(d) for d in distances])
        if pred_name is not None and angle is not None:
            predicted = predicted_amplification(pred_name)(angle)
        elif name == "MRP, shadow switch" and angle is not None:
            # the switched MRP describes the same rotation by the angle 2π - θ = d
            predicted = predicted_amplification("MRP")(2 * np.pi - angle)
        else:
            predicted = None
        out.append(ParamSweep(name, trouble, distances, angle, np.array(amp), predicted))
    return out


@dataclass(frozen=True)
class ShadowTrajectory:
    """MRPs along a tumbling motion that passes close to a full turn.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Time (s).
    q : ndarray, shape (n, 4)
        The motion as a continuous quaternion path (not made canonical).
    raw : ndarray, shape (n, 3)
        ``v / (1 + w)`` along the continuous path: no switch.
    switched : ndarray, shape (n, 3)
        The MRPs with the shadow switch applied whenever ``|p| > 1``.
    switches : ndarray of int
        Sample indices where the switch happened.
    """

    t: np.ndarray
    q: np.ndarray
    raw: np.ndarray
    switched: np.ndarray
    switches: np.ndarray


def shadow_trajectory(
    n: int = 801,
    duration: float = 4.0,
    precession: float = 0.25 * np.pi,
    spin: float = 0.75 * np.pi,
    nutation: float = 0.5,
) -> ShadowTrajectory:
    """A tumbling motion ``q(t) = q_z(precession t) q_y(nutation) q_z(spin t)`` over ``duration`` s.

    This is the torque-free motion of an axisymmetric body: a spin about its own axis, tilted by
    the nutation angle, precessing about z.  The quaternion path is continuous (not made
    canonical).  When ``(precession + spin) t = 2π`` (at ``t = 2`` by default), ``q`` is ``-1``
    times a turn by ``nutation``: the path passes within ``nutation`` of the full turn
    ``q = -1``, where ``v / (1 + w)`` is about ``4 / nutation``.  The switch is applied as an
    attitude filter would: at each sample, if ``|p| > 1`` use the shadow.

    Returns
    -------
    ShadowTrajectory
    """
    t = np.linspace(0.0, duration, n)
    # Built from the half-angle formula, not from the conversions, which return the canonical
    # sign and so would cut the continuous path at every half turn.
    zero = np.zeros_like(t)
    qz_pre = np.stack([np.cos(precession * t / 2), zero, zero, np.sin(precession * t / 2)], -1)
    qz_spin = np.stack([np.cos(spin * t / 2), zero, zero, np.sin(spin * t / 2)], -1)
    qy_nut = np.array([np.cos(nutation / 2), 0.0, np.sin(nutation / 2), 0.0])
    q = quaternion_multiply(quaternion_multiply(qz_pre, qy_nut), qz_spin)
    raw = q[:, 1:] / (1.0 + q[:, 0])[:, None]
    switched = raw.copy()
    big = np.linalg.norm(raw, axis=1) > 1.0
    switched[big] = mrp_shadow(raw[big])
    flips = np.flatnonzero(np.diff(big.astype(int)) != 0) + 1
    return ShadowTrajectory(t, q, raw, switched, flips)


def switched_rotations_agree(tr: ShadowTrajectory) -> float:
    """Largest matrix difference between the switched MRPs' rotations and the motion's."""
    return float(
        np.abs(
            matrix_from_quaternion(quaternion_from_mrp(tr.switched)) - matrix_from_quaternion(tr.q)
        ).max()
    )


@cache
def _table() -> tuple[tuple[tuple[str, object], ...], ...]:
    from ..symbolic import count_operations
    from ..symbolic import matrix_from_quaternion as sym_matrix
    from ..symbolic.parametrizations import cost_table, singular_set

    costs = cost_table()
    tot = lambda c: None if c is None else sum(v for k, v in c.items() if k != "total")  # noqa: E731
    # matrix -> quaternion, Shepperd's w branch: w = sqrt(1 + tr R)/2, v = vee(R - R^T)/(4w)
    import sympy as sp

    R = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"r_{i}{j}", real=True))
    w = sp.sqrt(1 + R.trace()) / 2
    D = R - R.T
    shepperd = count_operations([w, D[2, 1] / (4 * w), D[0, 2] / (4 * w), D[1, 0] / (4 * w)])
    A = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"a_{i}{j}"))
    B = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"b_{i}{j}"))
    rows = [
        {
            "representation": "quaternion",
            "numbers": 4,
            "singular set": "none (q and -q: one rotation, two quaternions)",
            "singular": False,
            "cut": "none needed: every path of rotations lifts to a continuous path of q",
            "jumps": False,
            "to quaternion": 0,
            "from quaternion": 0,
            "compose": "closed form: Hamilton product, "
            f"{costs['quaternion']['compose']['total']} ops",
            "compose closed form": True,
        },
        {
            "representation": "rotation matrix",
            "numbers": 9,
            "singular set": "none",
            "singular": False,
            "cut": "none",
            "jumps": False,
            "to quaternion": tot(shepperd),
            "from quaternion": tot(count_operations(sym_matrix())),
            "compose": f"closed form: matrix product, {tot(count_operations(A * B))} ops",
            "compose closed form": True,
        },
    ]
    text = {
        "rotation vector": (
            "|r| = 2π (q = -1), where the map loses rank",
            False,
            "|r| = π: r and -r are the same half turn",
            "no: trigonometric, through the quaternion",
            False,
        ),
        "Gibbs": ("θ = π: every half turn (g infinite)", True, "-", None, True),
        "MRP": (
            "θ = 2π: the full turn q = -1 (p infinite)",
            False,
            "|p| = 1: the shadow switch p -> -p/|p|^2",
            None,
            True,
        ),
        "Cayley": ("θ = π: every half turn (R + I singular)", True, "-", None, True),
        "Euler ZYX": (
            "middle angle ±π/2 (gimbal lock), where the map loses rank",
            True,
            "angles wrap at ±π",
            "no: through a matrix or quaternion, then atan2",
            False,
        ),
    }
    # Whether the stored values must jump somewhere to stay bounded and single-valued (the
    # canonical rotation vector at |r| = π, the MRP's shadow switch at |p| = 1, the wrap of the
    # Euler angles at ±π); Gibbs and Cayley do not jump, they blow up at the half turn.
    jumps = {"rotation vector": True, "Gibbs": False, "MRP": True, "Cayley": False,
             "Euler ZYX": True}  # fmt: skip
    for name, (sing, is_sing, cut, comp, closed) in text.items():
        c = costs[name]
        if comp is None:
            comp = f"closed form: rational, {c['compose']['total']} ops"
        rows.append(
            {
                "representation": name if name != "Cayley" else "Cayley (S = [g]x)",
                "numbers": 3,
                "singular set": sing,
                "singular": is_sing,
                "cut": cut,
                "jumps": jumps[name],
                "to quaternion": c["to quaternion"]["total"],
                "from quaternion": c["from quaternion"]["total"],
                "compose": comp,
                "compose closed form": closed,
            }
        )
        # the derived singular sets agree with the text
        s = singular_set(name)
        expect = {"rotation vector": 2 * sp.pi, "Gibbs": sp.pi, "MRP": 2 * sp.pi, "Cayley": sp.pi}
        if name in expect and s.angle != expect[name]:
            raise RuntimeError(f"{name}: derived singular angle {s.angle}")  # pragma: no cover
    return tuple(tuple(r.items()) for r in rows)


def table() -> list[dict]:
    """The comparison of parametrizations, one dict per representation.

    Operation counts are totals over all kinds (:mod:`rotations.symbolic.opcount`) of the derived
    formulas to and from a unit quaternion (:func:`rotations.symbolic.parametrizations.cost_table`;
    the Cayley row is its Gibbs vector, since ``S = [g]×`` stores those three numbers; the matrix
    row's "to quaternion" is one branch of Shepperd's method).

    Returns
    -------
    list of dict
        Keys ``representation``, ``numbers`` (stored per rotation), ``singular set`` (derived),
        ``singular`` (True if the singular set lies inside the parameters' usual range: the
        canonical rotation vector ``|r| <= π`` and MRP ``|p| <= 1`` avoid theirs),
        ``cut`` (where the canonical parameters jump instead), ``jumps`` (True if the stored
        values must jump somewhere to stay bounded: such a representation is not global and
        continuous even where it is not singular), ``to quaternion`` and
        ``from quaternion`` (operation counts), ``compose`` (text) and ``compose closed form``
        (bool).
    """
    return [dict(r) for r in _table()]
