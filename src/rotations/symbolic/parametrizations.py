"""Three-number parametrizations of rotations: their maps, singular sets, costs and compositions.

Convention: Hamilton quaternions (ij = k) scalar first ``(w, x, y, z)``, active rotations of
column vectors, radians; a rotation by ``θ`` about the unit axis ``n`` is
``q = (cos(θ/2), sin(θ/2) n)``.  The parametrizations are

* the rotation vector ``r = θ n``;
* the Gibbs vector (classical Rodrigues parameters) ``g = v / w = tan(θ/2) n``;
* the modified Rodrigues parameters (MRPs) ``p = v / (1 + w) = tan(θ/4) n``;
* the Cayley transform ``R = (I - S)⁻¹ (I + S)`` of a skew ``S``, with ``S = [g]×``
  (:func:`cayley_gibbs_factor` derives the factor 1);
* Euler angles, intrinsic ``"ZYX"`` (for reference; derived in :mod:`.euler`, :mod:`.gimbal`).

*Singular set.*  For a map ``x ↦ q(x)`` from three parameters to unit quaternions, the body
angular velocity per parameter rate is ``W(x) = 2 vec(q* ∂q/∂x)`` (a rotation by a small
angle ``δ`` moves a unit quaternion by ``δ/2``).  The singular values of ``W`` are radians of
rotation per unit of parameter; their reciprocals are what the inverse map (rotation to
parameters) amplifies.  The parametrization is singular where ``W`` loses rank, or where the
parameters run off to infinity while the rotation stays finite.  The three vector
parametrizations are ``f(θ) n`` and commute with rotations of the axis, so ``W`` is computed at
``x = (s, 0, 0)`` without loss of generality: one singular value along the axis, two equal ones
across it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from .euler import euler_matrix, euler_quaternion, euler_symbols
from .gimbal import euler_rate_determinant
from .identities import reduce_identity
from .numeric import lambdify_array
from .opcount import count_operations
from .quaternion import conjugate, multiply, quaternion_symbols, vector_symbols
from .rotation import matrix_from_quaternion

__all__ = [
    "PARAMETRIZATIONS",
    "SingularSet",
    "angular_jacobian",
    "cayley_from_matrix_expr",
    "cayley_gibbs_factor",
    "cayley_matrix",
    "cost_table",
    "euler_from_quaternion_expr",
    "from_quaternion",
    "gibbs_composition",
    "inverse_amplification",
    "mrp_composition",
    "mrp_inverse_derivation",
    "numeric_defects",
    "singular_set",
    "singular_values",
    "skew",
    "to_quaternion",
]

#: The vector parametrizations ``f(θ) n`` and their ``f``.
PARAMETRIZATIONS = ("rotation vector", "Gibbs", "MRP")

_THETA = sp.Symbol("theta", positive=True)
_S = sp.Symbol("s", positive=True)


def skew(v: sp.MatrixBase) -> sp.Matrix:
    """``[v]×``, the matrix with ``[v]× u = v × u``.

    Parameters
    ----------
    v : sympy.Matrix
        3x1.

    Returns
    -------
    sympy.Matrix
        3x3 skew-symmetric.
    """
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def mrp_inverse_derivation() -> tuple[sp.Expr, list[sp.Expr]]:
    """Solve ``p = v/(1 + w)`` on the unit sphere for ``w``: the inverse map of the MRPs.

    With ``v = (1 + w) p`` the constraint ``w² + |v|² = 1`` becomes a quadratic in ``w``; its
    roots are ``w = -1`` (the full turn, not a solution of ``p = v/(1 + w)``) and
    ``w = (1 - |p|²)/(1 + |p|²)``.

    Returns
    -------
    tuple
        ``(equation, roots)`` in the symbols ``w`` and ``P`` (``P = |p|²``).
    """
    w = sp.Symbol("w", real=True)
    P = sp.Symbol("P", nonnegative=True)
    equation = sp.Eq(w**2 + P * (1 + w) ** 2, 1)
    return equation, sorted(sp.solve(equation, w), key=sp.default_sort_key)


def to_quaternion(name: str, x: sp.MatrixBase | None = None) -> sp.Matrix:
    """The unit quaternion of a parameter vector.

    Parameters
    ----------
    name : {"rotation vector", "Gibbs", "MRP", "Cayley", "Euler ZYX"}
        Parametrization (Cayley: the Gibbs vector of ``S = [g]×``).
    x : sympy.Matrix, optional
        3x1 parameters (default ``x_x, x_y, x_z``; Euler: ``theta_1..3``).

    Returns
    -------
    sympy.Matrix
        4x1 unit quaternion.
    """
    if name == "Euler ZYX":
        return euler_quaternion("ZYX", None if x is None else list(x))
    x = vector_symbols("x") if x is None else sp.Matrix(list(x))
    n2 = x.dot(x)
    if name == "rotation vector":
        n = sp.sqrt(n2)
        return sp.Matrix([sp.cos(n / 2), *(sp.sin(n / 2) / n * x)])
    if name in ("Gibbs", "Cayley"):
        return sp.Matrix([1, *x]) / sp.sqrt(1 + n2)
    if name == "MRP":
        _, roots = mrp_inverse_derivation()
        w = next(r for r in roots if r != -1).subs(sp.Symbol("P", nonnegative=True), n2)
        return sp.Matrix([w, *((1 + w) * x)]).applyfunc(sp.factor)
    raise ValueError(f"unknown parametrization {name!r}")


def euler_from_quaternion_expr(q: sp.MatrixBase | None = None) -> sp.Matrix:
    """Intrinsic ZYX angles of a unit quaternion, read off the derived matrix entries.

    ``R_z(a) R_y(b) R_x(c)`` has ``R[2,0] = -sin b``, ``R[1,0]/R[0,0] = tan a`` and
    ``R[2,1]/R[2,2] = tan c`` (``euler.euler_matrix``); the same entries of
    ``rotation.matrix_from_quaternion`` give the angles (valid away from gimbal lock).

    Returns
    -------
    sympy.Matrix
        3x1 ``(yaw, pitch, roll)``.
    """
    a, b, c = euler_symbols()
    E = euler_matrix("ZYX", (a, b, c))
    if not (E[2, 0] == -sp.sin(b) and sp.simplify(E[1, 0] / E[0, 0] - sp.tan(a)) == 0):
        raise RuntimeError("unexpected ZYX matrix")  # pragma: no cover
    R = matrix_from_quaternion(q)
    return sp.Matrix([sp.atan2(R[1, 0], R[0, 0]), sp.asin(-R[2, 0]), sp.atan2(R[2, 1], R[2, 2])])


def from_quaternion(name: str, q: sp.MatrixBase | None = None) -> sp.Matrix:
    """The parameters of a unit quaternion (for the rotation vector, the branch ``θ <= π``).

    Parameters
    ----------
    name : {"rotation vector", "Gibbs", "MRP", "Cayley", "Euler ZYX"}
    q : sympy.Matrix, optional
        4x1 (default ``q_w .. q_z``).

    Returns
    -------
    sympy.Matrix
        3x1.
    """
    q = quaternion_symbols("q") if q is None else sp.Matrix(list(q))
    w, v = q[0], q[1:, 0]
    if name == "rotation vector":
        n = sp.sqrt(v.dot(v))
        return 2 * sp.atan2(n, w) / n * v
    if name in ("Gibbs", "Cayley"):
        return v / w
    if name == "MRP":
        return v / (1 + w)
    if name == "Euler ZYX":
        return euler_from_quaternion_expr(q)
    raise ValueError(f"unknown parametrization {name!r}")


def angular_jacobian(name: str, x: sp.MatrixBase | None = None) -> sp.Matrix:
    """``W = 2 vec(q* ∂q/∂x)``: body angular velocity per unit parameter rate (3x3).

    Parameters
    ----------
    name : {"rotation vector", "Gibbs", "MRP"}
    x : sympy.Matrix, optional
        Point; default the generic symbols (the result is then unsimplified).

    Returns
    -------
    sympy.Matrix
    """
    xs = vector_symbols("x")
    q = to_quaternion(name, xs)
    cols = [2 * multiply(conjugate(q), q.diff(xi))[1:, 0] for xi in xs]
    W = sp.Matrix.hstack(*cols)
    if x is not None:
        W = W.subs(dict(zip(xs, list(x), strict=True)))
    return W


@cache
def _singular_values(name: str) -> tuple[sp.Expr, sp.Expr]:
    W = angular_jacobian(name, [_S, 0, 0]).applyfunc(sp.simplify)
    G = W.T * W
    t = sp.Symbol("t", positive=True)
    if G != sp.diag(*[G[i, i] for i in range(3)]) or sp.simplify(G[1, 1] - G[2, 2]) != 0:
        G = G.applyfunc(sp.simplify)
    if G != sp.diag(G[0, 0], G[1, 1], G[2, 2]) or sp.simplify(G[1, 1] - G[2, 2]) != 0:
        raise RuntimeError("W^T W is not diag(a, b, b)")  # pragma: no cover

    def root(e: sp.Expr) -> sp.Expr:
        e = sp.simplify(sp.expand_trig(e.subs(_S, 2 * t))).subs(t, _S / 2)
        return sp.factor(sp.simplify(sp.sqrt(sp.factor(e))))

    return root(G[0, 0]), root(G[1, 1])


def singular_values(name: str, in_angle: bool = False) -> tuple[sp.Expr, sp.Expr]:
    """Singular values of :func:`angular_jacobian` at ``x = (s, 0, 0)``: along and across the axis.

    Parameters
    ----------
    name : {"rotation vector", "Gibbs", "MRP"}
    in_angle : bool
        Express them in the rotation angle ``θ`` (``s = θ``, ``tan(θ/2)``, ``tan(θ/4)``)
        instead of the parameter size ``s``.

    Returns
    -------
    tuple of sympy.Expr
        ``(σ_along, σ_across)`` (the second has multiplicity two).
    """
    along, across = _singular_values(name)
    if not in_angle:
        return along, across
    sub = {"rotation vector": _THETA, "Gibbs": sp.tan(_THETA / 2), "MRP": sp.tan(_THETA / 4)}[name]
    return tuple(sp.simplify(sp.trigsimp(e.subs(_S, sub))) for e in (along, across))  # type: ignore[return-value]


def inverse_amplification(name: str) -> sp.Expr:
    """Radians of parameter change per radian of rotation, ``1/σ_min``, as a function of ``θ``.

    Valid for ``0 < θ < 2π`` (rotation vector, MRP on their continuous branch) or ``θ < π``
    (Gibbs).

    Returns
    -------
    sympy.Expr
        In the symbol ``theta``.
    """
    along, across = singular_values(name, in_angle=True)
    # which is smaller, decided on the open interval by the sign of the difference at one point
    smaller = along if (along - across).subs(_THETA, 1).evalf() <= 0 else across
    return sp.simplify(1 / smaller)


@dataclass(frozen=True)
class SingularSet:
    """Where a parametrization breaks, derived.

    Attributes
    ----------
    name : str
    condition : sympy.Expr
        The expression whose vanishing (or, with ``at_infinity``, whose limit) marks it.
    solutions : object
        The solution set (angles, or quaternions).
    angle : sympy.Expr or None
        The rotation angle of the singular set (``None`` for Euler angles: a middle angle).
    description : str
    """

    name: str
    condition: sp.Expr
    solutions: object
    angle: sp.Expr | None
    description: str


@cache
def singular_set(name: str) -> SingularSet:
    """Derive the singular set of a parametrization.

    * rotation vector: ``det W = 0`` solved for ``s = |r| > 0``;
    * Gibbs, MRP: ``det W`` never vanishes, so the set is at ``s → ∞``: the limit of the angle
      ``θ(s)``; equivalently the zero of the denominator of the inverse map (``w`` for Gibbs,
      ``1 + w`` for MRPs);
    * Cayley: ``det(I - S) = 1 + |g|²`` never vanishes; the inverse needs ``det(I + R)``,
      reduced modulo ``|q| = 1``;
    * Euler ZYX: ``det E`` of the angle-rate matrix (``gimbal.euler_rate_determinant``).

    Returns
    -------
    SingularSet
    """
    if name == "rotation vector":
        det = sp.factor(sp.prod(singular_values(name)[1:]) ** 2 * singular_values(name)[0])
        sols = sp.solveset(sp.sin(_S / 2), _S, sp.Interval.open(0, sp.oo))
        return SingularSet(
            name, det, sols, 2 * sp.pi, "|r| = 2π k (k ≥ 1): the whole sphere maps to q = −1"
        )
    if name in ("Gibbs", "MRP"):
        along, across = singular_values(name)
        det = sp.factor(along * across**2)
        angle = sp.limit({"Gibbs": 2 * sp.atan(_S), "MRP": 4 * sp.atan(_S)}[name], _S, sp.oo)
        q = quaternion_symbols("q")
        den = {"Gibbs": q[0], "MRP": 1 + q[0]}[name]
        sols = sp.solve(den, q[0])
        desc = {"Gibbs": "θ = π: every half turn", "MRP": "θ = 2π: q = −1 (the full turn)"}[name]
        return SingularSet(name, det, {"w": sols}, angle, desc)
    if name == "Cayley":
        q = quaternion_symbols("q")
        w = q[0]
        dplus = (sp.eye(3) + matrix_from_quaternion(q)).det(method="berkowitz")
        reduced = sp.factor(
            reduce_identity(sp.expand(dplus).subs(q[1] ** 2, 1 - w**2 - q[2] ** 2 - q[3] ** 2))
        )
        return SingularSet(
            name, reduced, {"w": sp.solve(reduced, w)}, sp.pi, "θ = π: det(I + R) = 8 w² = 0"
        )
    if name == "Euler ZYX":
        det = euler_rate_determinant("ZYX")
        t2 = euler_symbols()[1]
        sols = sp.solveset(det, t2, sp.Interval(-sp.pi, sp.pi))
        return SingularSet(name, det, sols, None, "middle angle ±π/2 (gimbal lock)")
    raise ValueError(f"unknown parametrization {name!r}")


def cayley_matrix(g: sp.MatrixBase | None = None, factor: sp.Expr = 1) -> sp.Matrix:
    """``(I - S)⁻¹ (I + S)`` for ``S = factor · [g]×``, each entry cancelled to a rational function.

    Returns
    -------
    sympy.Matrix
        3x3.
    """
    g = vector_symbols("g") if g is None else sp.Matrix(list(g))
    S = factor * skew(g)
    return ((sp.eye(3) - S).inv() * (sp.eye(3) + S)).applyfunc(sp.cancel)


@cache
def cayley_gibbs_factor() -> sp.Expr:
    """The constant ``k`` with ``(I - k[g]×)⁻¹ (I + k[g]×) = R(q = (1, g)/|.|)`` for every ``g``.

    Solved on the entry ``[1, 0]`` for ``g = (0, 0, t)``; the solutions that depend on ``t`` are
    not constants and are discarded, and the remaining one is checked on all nine entries for a
    general ``g``.

    Returns
    -------
    sympy.Expr
        ``1``.
    """
    k, t = sp.Symbol("k", real=True), sp.Symbol("t", positive=True)
    g = sp.Matrix([0, 0, t])
    C = cayley_matrix(g, k)
    R = matrix_from_quaternion(sp.Matrix([1, *g]), unit=False)
    sols = [s for s in sp.solve(sp.numer(sp.together(C[1, 0] - R[1, 0])), k) if not s.free_symbols]
    if len(sols) != 1:
        raise RuntimeError(f"expected one constant factor, got {sols}")  # pragma: no cover
    gg = vector_symbols("g")
    defect = cayley_matrix(gg, sols[0]) - matrix_from_quaternion(sp.Matrix([1, *gg]), unit=False)
    if defect.applyfunc(sp.cancel) != sp.zeros(3, 3):
        raise RuntimeError("the factor does not hold for every g")  # pragma: no cover
    return sols[0]


def cayley_from_matrix_expr(R: sp.MatrixBase | None = None) -> sp.Matrix:
    """Closed form of the inverse: ``g = vee(R - Rᵀ) / (1 + trace R)``.

    Returns
    -------
    sympy.Matrix
        3x1 in the entries ``r_ij`` (or of ``R``).
    """
    if R is None:
        R = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"r_{i}{j}", real=True))
    D = R - R.T
    return sp.Matrix([D[2, 1], D[0, 2], D[1, 0]]) / (1 + R.trace())


@cache
def gibbs_composition() -> tuple[sp.Matrix, sp.Expr]:
    """The Gibbs vector of ``R(g₁) R(g₂)`` (``g₂`` acts first) from the Hamilton product.

    ``(1, g₁)(1, g₂) = (1 - g₁·g₂, g₁ + g₂ + g₁ × g₂)``, so
    ``g = (g₁ + g₂ + σ g₁ × g₂)/(1 - g₁·g₂)`` with the sign ``σ`` read off (``+1`` in this
    book's active, Hamilton convention; ``-1`` in Shuster's passive one).

    Returns
    -------
    tuple
        ``(g, sigma)``: 3x1 in the symbols ``a_*`` (``g₁``) and ``b_*`` (``g₂``), and ``σ``.
    """
    a, b = vector_symbols("a"), vector_symbols("b")
    prod = multiply(sp.Matrix([1, *a]), sp.Matrix([1, *b]))
    g = (prod[1:, 0] / prod[0]).applyfunc(sp.factor)
    sigma = sp.Symbol("sigma")
    cand = (a + b + sigma * a.cross(b)) / (1 - a.dot(b))
    sol = sp.solve(sp.numer(sp.together(cand[0] - g[0])), sigma)
    if len(sol) != 1 or (cand.subs(sigma, sol[0]) - g).applyfunc(sp.cancel) != sp.zeros(3, 1):
        raise RuntimeError("no single sign")  # pragma: no cover
    return g, sol[0]


@cache
def mrp_composition() -> tuple[sp.Matrix, sp.Matrix]:
    """The MRP vector of ``R(p₁) R(p₂)`` on the continuous branch (product of the two quaternions).

    Returns
    -------
    tuple
        ``(derived, closed_form)``: the derived ``v/(1 + w)`` of the product, cancelled, and
        ``[(1 - |p₂|²) p₁ + (1 - |p₁|²) p₂ + 2 p₁ × p₂] / (1 + |p₁|²|p₂|² - 2 p₁·p₂)``; they are
        equal (checked).
    """
    a, b = vector_symbols("a"), vector_symbols("b")
    prod = multiply(to_quaternion("MRP", a), to_quaternion("MRP", b))
    derived = (prod[1:, 0] / (1 + prod[0])).applyfunc(sp.cancel)
    A, B = a.dot(a), b.dot(b)
    closed = ((1 - B) * a + (1 - A) * b + 2 * a.cross(b)) / (1 + A * B - 2 * a.dot(b))
    if (derived - closed).applyfunc(sp.cancel) != sp.zeros(3, 1):
        raise RuntimeError("MRP composition formula does not match")  # pragma: no cover
    return derived, closed


def _ops(counts: dict[str, int]) -> int:
    return sum(counts.values())


@cache
def _cost_table() -> tuple[tuple[tuple[str, object], ...], ...]:
    q = quaternion_symbols("q")
    x = vector_symbols("x")
    rows = []
    for name in ("rotation vector", "Gibbs", "MRP", "Cayley", "Euler ZYX"):
        to_q = count_operations(to_quaternion(name, None if name == "Euler ZYX" else x))
        from_q = count_operations(from_quaternion(name, q))
        rows.append({"name": name, "to quaternion": to_q, "from quaternion": from_q})
    # composition, where a closed form exists
    g, _ = gibbs_composition()
    _, mrp = mrp_composition()
    comp = {
        "Gibbs": count_operations(g),
        "MRP": count_operations(mrp),
        "quaternion": count_operations(multiply(quaternion_symbols("p"), q)),
    }
    for r in rows:
        r["compose"] = comp.get(r["name"] if r["name"] != "Cayley" else "Gibbs")
    return (*(tuple(r.items()) for r in rows), tuple({"compose": comp}.items()))


def cost_table() -> dict:
    """Operation counts (rules of :mod:`.opcount`) to and from a unit quaternion, and of composing.

    Returns
    -------
    dict
        ``{name: {"to quaternion": counts, "from quaternion": counts, "compose": counts or None}}``
        for the rotation vector, Gibbs, MRP, Cayley (through its Gibbs vector) and Euler ZYX,
        plus ``"quaternion"`` with the Hamilton product's counts under ``"compose"``.  Each
        ``counts`` is a dict over ``opcount.OPERATIONS``; ``"total"`` adds them.
    """
    *rows, extra = _cost_table()
    out: dict = {}
    for r in rows:
        d = dict(r)
        name = d.pop("name")
        out[name] = {k: (None if v is None else {**v, "total": _ops(v)}) for k, v in d.items()}
    comp = dict(extra)["compose"]
    out["quaternion"] = {"compose": {**comp["quaternion"], "total": _ops(comp["quaternion"])}}
    return out


def numeric_defects(n: int = 200, seed: int = 0) -> dict[str, float]:
    """Largest differences between the derived formulas and the numeric package at seeded points.

    Compares :func:`to_quaternion`, :func:`from_quaternion`, :func:`cayley_matrix`,
    :func:`cayley_from_matrix_expr`, :func:`gibbs_composition` and :func:`mrp_composition` with
    :mod:`rotations` (``quaternion_from_*``, ``*_from_quaternion``, ``matrix_from_cayley``,
    ``cayley_from_matrix``, ``quaternion_multiply``), at ``n`` random rotations with angles below
    ``0.9 π`` (so the Gibbs vectors stay moderate), quaternions up to sign.

    Returns
    -------
    dict
        Name of the check to the largest absolute difference.
    """
    import rotations as rt

    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    theta = rng.uniform(0.01, 0.9 * np.pi, n)
    qn = rt.quaternion_from_axis_angle(u, theta)
    xs, qs = list(vector_symbols("x")), list(quaternion_symbols("q"))

    def sign_err(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.minimum(np.abs(a - b).max(1), np.abs(a + b).max(1)).max())

    params = {
        "rotation vector": rt.rotation_vector_from_quaternion(qn),
        "Gibbs": rt.gibbs_from_quaternion(qn),
        "MRP": rt.mrp_from_quaternion(qn),
    }
    numeric_to = {
        "rotation vector": rt.quaternion_from_rotation_vector,
        "Gibbs": rt.quaternion_from_gibbs,
        "MRP": rt.quaternion_from_mrp,
    }
    out: dict[str, float] = {}
    for name, x in params.items():
        out[f"{name} to quaternion"] = sign_err(
            lambdify_array(to_quaternion(name), xs)(x), numeric_to[name](x)
        )
        out[f"{name} from quaternion"] = float(
            np.abs(lambdify_array(from_quaternion(name), qs)(qn) - x).max()
        )
    # MRP shadow set: the derived inverse accepts |p| > 1 and gives -q
    shadow = rt.mrp_shadow(params["MRP"])
    out["MRP shadow to quaternion"] = sign_err(lambdify_array(to_quaternion("MRP"), xs)(shadow), qn)
    eul = rt.euler_from_quaternion(qn, "ZYX")
    a = list(euler_symbols())
    out["Euler ZYX to quaternion"] = sign_err(
        lambdify_array(to_quaternion("Euler ZYX"), a)(eul), rt.quaternion_from_euler(eul, "ZYX")
    )
    out["Euler ZYX from quaternion"] = float(
        np.abs(lambdify_array(from_quaternion("Euler ZYX"), qs)(qn) - eul).max()
    )
    g = params["Gibbs"]
    gs = list(vector_symbols("g"))
    R = rt.matrix_from_quaternion(qn)
    out["Cayley to matrix"] = float(
        np.abs(lambdify_array(cayley_matrix(), gs)(g) - rt.matrix_from_cayley(_skew_np(g))).max()
    )
    rsyms = [sp.Symbol(f"r_{i}{j}", real=True) for i in range(3) for j in range(3)]
    out["Cayley from matrix"] = float(
        np.abs(
            _skew_np(lambdify_array(cayley_from_matrix_expr(), rsyms)(R.reshape(n, 9)))
            - rt.cayley_from_matrix(R)
        ).max()
    )
    q2 = rt.quaternion_from_axis_angle(u[::-1], theta[::-1])
    ab = [*vector_symbols("a"), *vector_symbols("b")]
    g2 = rt.gibbs_from_quaternion(q2)
    prod = rt.quaternion_multiply(qn, q2)
    ok = np.abs(rt.quaternion_canonical(prod)[:, 0]) > 0.1  # away from the Gibbs half turn
    gc = lambdify_array(gibbs_composition()[0], ab)(np.concatenate([g, g2], 1))
    out["Gibbs composition"] = float(np.abs(gc[ok] - rt.gibbs_from_quaternion(prod[ok])).max())
    p1, p2 = params["MRP"], rt.mrp_from_quaternion(q2)
    pc = lambdify_array(mrp_composition()[1], ab)(np.concatenate([p1, p2], 1))
    # on the continuous branch the composed p is v/(1 + w) of the product of the canonical
    # quaternions (possibly w < 0: the shadow); compare the rotations
    out["MRP composition"] = sign_err(rt.quaternion_from_mrp(pc), prod)
    return out


def _skew_np(g: np.ndarray) -> np.ndarray:
    S = np.zeros((*g.shape[:-1], 3, 3))
    S[..., 0, 1], S[..., 0, 2], S[..., 1, 2] = -g[..., 2], g[..., 1], -g[..., 0]
    return S - np.swapaxes(S, -1, -2)
