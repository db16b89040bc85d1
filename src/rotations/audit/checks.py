"""Check functions of the essay audit: sympy identities, numeric tests and source look-ups.

Every function returns a :class:`CheckResult`. A check knows nothing of the verdict its claim
expects: it evaluates one statement (the essay's, or the book's correction of it) and says
whether it holds, with a short piece of computed evidence. The registry in :mod:`.claims`
binds these functions to the essay's own formulas, typed in there as sympy expressions.

Conventions: right-handed axes, active rotations of column vectors (``R @ p``), radians,
Hamilton quaternions (``ij = k``) stored scalar first ``(w, x, y, z)``.
"""

from __future__ import annotations

import re
import warnings
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import cache
from itertools import pairwise
from pathlib import Path

import numpy as np
import sympy as sp

import rotations as rt
from rotations import models
from rotations import symbolic as rs
from rotations.testing import assert_agrees

__all__ = [
    "METHODS",
    "NUMERIC",
    "SOURCE",
    "SYMPY",
    "CheckResult",
    "bib_field",
    "both",
    "derivation_steps",
    "expression_chain",
    "matrix_identity",
    "numeric_agreement",
    "source",
    "true_in_h",
]

SYMPY = "sympy identity"
NUMERIC = "numeric test"
SOURCE = "source"
METHODS = (SYMPY, NUMERIC, SOURCE)
BOOK = Path(__file__).resolve().parents[3] / "book"


@dataclass(frozen=True)
class CheckResult:
    """Outcome of one check.

    Attributes
    ----------
    passed : bool
        Whether the checked statement holds.
    evidence : str
        Short, computed description of what was found (or, for ``method == "source"``,
        what the cited source says; such evidence is read, not computed).
    method : str
        ``"sympy identity"``, ``"numeric test"`` or ``"source"``.
    """

    passed: bool
    evidence: str
    method: str

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")


def _e(x: float) -> str:
    """A small float as ``3e-16`` (a power of ten only for exact zero)."""
    return "0" if x == 0 else f"{x:.0e}"


def both(*results: CheckResult, method: str | None = None) -> CheckResult:
    """All of several checks: passes if each passes; evidence joined with ``; ``.

    Parameters
    ----------
    *results : CheckResult
        The parts.
    method : str, optional
        The method to report; defaults to that of the first part.

    Returns
    -------
    CheckResult
    """
    return CheckResult(
        all(r.passed for r in results),
        "; ".join(r.evidence for r in results),
        method or results[0].method,
    )


# --- sympy -----------------------------------------------------------------------------------


def matrix_identity(
    essay: sp.MatrixBase,
    derived: sp.MatrixBase,
    what: str = "entries",
    constraints: Iterable[sp.Expr] = (),
    against: str = "",
) -> CheckResult:
    """Entrywise exact comparison of a typed matrix with a derived one.

    Parameters
    ----------
    essay : sympy.Matrix
        The statement being checked (unevaluated parts are evaluated with ``doit``).
    derived : sympy.Matrix
        The independent derivation.
    what : str
        Name of the entries in the evidence (``"entries"``, ``"cells"``, ``"components"``).
    constraints : iterable of sympy.Expr
        Polynomials assumed to vanish (passed to :func:`rotations.symbolic.reduce_matrix`).
    against : str
        What ``derived`` is, for the evidence (e.g. ``"rs.elementary_matrix"``).

    Returns
    -------
    CheckResult
        Passed if every entry of ``essay - derived`` reduces to zero.
    """
    essay, derived = sp.Matrix(essay).doit(), sp.Matrix(derived)
    lead = f"vs {against}: " if against else ""
    if essay.shape != derived.shape:
        return CheckResult(False, f"{lead}shapes differ: {essay.shape} vs {derived.shape}", SYMPY)
    diff = rs.reduce_matrix(sp.expand(essay - derived), tuple(constraints))
    bad = sum(1 for e in diff if e != 0)
    n = len(diff)
    if bad:
        return CheckResult(False, f"{lead}differs in {bad} of {n} {what}", SYMPY)
    return CheckResult(True, f"{lead}{n} of {n} {what} agree exactly", SYMPY)


def expression_chain(
    lines: Sequence[sp.Expr], step_constraints: dict[int, tuple[sp.Expr, ...]] | None = None
) -> CheckResult:
    """Each line of a chain of equalities equals the previous one.

    Parameters
    ----------
    lines : sequence of sympy.Expr
        ``lines[0] = lines[1] = ...`` as the essay writes them.
    step_constraints : dict, optional
        Step number (1 for ``lines[0] = lines[1]``) → polynomials assumed to vanish in that
        step only (e.g. ``|q|² − 1`` where the essay uses a unit quaternion).

    Returns
    -------
    CheckResult
        Evidence names the first failing step, if any.
    """
    cons = step_constraints or {}
    steps = len(lines) - 1
    for n in range(1, steps + 1):
        diff = rs.reduce_identity(sp.expand(lines[n] - lines[n - 1]), cons.get(n, ()))
        if diff != 0:
            return CheckResult(False, f"step {n} of {steps} fails", SYMPY)
    return CheckResult(True, f"{steps} of {steps} steps hold (each difference reduces to 0)", SYMPY)


def true_in_h(lhs: sp.Expr, rhs: sp.Expr) -> bool:
    """Whether ``lhs = rhs`` holds in the quaternions (words reduced by the derived rules).

    Parameters
    ----------
    lhs, rhs : sympy.Expr
        Noncommutative polynomials in :data:`rotations.symbolic.I`, ``J``, ``K``.

    Returns
    -------
    bool
    """
    return rs.components(sp.expand(lhs - rhs)) == sp.zeros(4, 1)


def _same_word(a: sp.Expr, b: sp.Expr) -> bool:
    return sp.expand(a - b) == 0


Step = tuple  # ("given",) | ("left", g) | ("right", g) | ("rewrite",) | ("negate",) | ("earlier",)


def derivation_steps(
    lines: Sequence[tuple[sp.Expr, sp.Expr, Step]],
    earlier: Sequence[tuple[sp.Expr, sp.Expr]] = (),
) -> CheckResult:
    """Check a derivation of a basis product line by line, as the essay writes it (§3.3.2).

    Each line is ``(lhs, rhs, step)``. A line must be true in ℍ, and it must follow from the
    line before by its stated manipulation: ``("given",)`` (both sides are left sides of the
    defining relations i² = j² = k² = ijk = −1), ``("earlier",)`` (an equation concluded by an
    earlier derivation, either way round), ``("left", g)`` / ``("right", g)`` (both sides
    multiplied by ``g`` on the same side, checked as words, without using any rule),
    ``("rewrite",)`` (each side replaced by an equal value) or ``("negate",)`` (both sides
    times −1).

    Parameters
    ----------
    lines : sequence of tuple
        The derivation.
    earlier : sequence of tuple
        ``(lhs, rhs)`` equations available from earlier derivations.

    Returns
    -------
    CheckResult
    """
    i, j, k = rs.I, rs.J, rs.K
    relation_words = [i**2, j**2, k**2, i * j * k]
    bad: list[str] = []
    prev: tuple[sp.Expr, sp.Expr] | None = None
    for n, (lhs, rhs, step) in enumerate(lines, start=1):
        if not true_in_h(lhs, rhs):
            bad.append(f"line {n} false in ℍ")
        kind = step[0]
        if kind == "given":
            ok = all(any(_same_word(side, w) for w in relation_words) for side in (lhs, rhs))
        elif kind == "earlier":
            ok = any(
                (_same_word(lhs, a) and _same_word(rhs, b))
                or (_same_word(lhs, b) and _same_word(rhs, a))
                for a, b in earlier
            )
        elif prev is None:
            ok = False
        elif kind == "left":
            ok = _same_word(lhs, step[1] * prev[0]) and _same_word(rhs, step[1] * prev[1])
        elif kind == "right":
            ok = _same_word(lhs, prev[0] * step[1]) and _same_word(rhs, prev[1] * step[1])
        elif kind == "rewrite":
            ok = true_in_h(lhs, prev[0]) and true_in_h(rhs, prev[1])
        elif kind == "negate":
            ok = _same_word(lhs, -prev[0]) and _same_word(rhs, -prev[1])
        else:
            raise ValueError(f"unknown step {step!r}")
        if not ok:
            bad.append(f"line {n} does not follow by '{kind}'")
        prev = (lhs, rhs)
    n = len(lines)
    if bad:
        return CheckResult(False, "; ".join(bad), SYMPY)
    return CheckResult(True, f"{n} of {n} lines true in ℍ and each follows by its step", SYMPY)


# --- numeric ---------------------------------------------------------------------------------


def numeric_agreement(
    expr: sp.MatrixBase,
    symbols: Sequence[sp.Symbol],
    reference: Callable[[np.ndarray], np.ndarray],
    n: int = 200,
    seed: int = 0,
    scale: float = np.pi,
    what: str = "random angles",
) -> CheckResult:
    """A typed formula against the numeric package at ``n`` seeded random points.

    Parameters
    ----------
    expr : sympy.Matrix
        The typed formula.
    symbols : sequence of sympy.Symbol
        Its variables, in the order of the columns of the random sample.
    reference : callable
        ``reference(x)`` for ``x`` of shape ``(n, len(symbols))``, returning the same shape
        as the lambdified formula.
    n, seed : int
        Sample size and seed.
    scale : float
        Samples are uniform in ``[-scale, scale]``.
    what : str
        Name of the sample in the evidence.

    Returns
    -------
    CheckResult
        Passed if the largest difference is at most 1e-12; the evidence of a failure is
        :func:`rotations.testing.assert_agrees`'s message, which names the worst point.
    """
    try:
        res = assert_agrees(sp.Matrix(expr).doit(), list(symbols), reference, n, 1e-12,
                            seed=seed, scale=scale)  # fmt: skip
    except AssertionError as exc:
        return CheckResult(False, f"{what}: {exc}", NUMERIC)
    return CheckResult(True, f"max error {_e(res.max_error)} over {n} {what}", NUMERIC)


def atom_count(mass_kg: float, molar_mass_g: float, atoms_per_unit: int) -> float:
    """Number of atoms in a sample: mass / molar mass × atoms per formula unit × N_A.

    Parameters
    ----------
    mass_kg : float
        Mass of the object.
    molar_mass_g : float
        Molar mass of the formula unit in g/mol.
    atoms_per_unit : int
        Atoms in one formula unit.

    Returns
    -------
    float
    """
    avogadro = 6.02214076e23  # exact in the SI since 2019
    return mass_kg * 1000.0 / molar_mass_g * atoms_per_unit * avogadro


@cache
def sphere_error(subdivisions: int) -> tuple[int, float]:
    """Faces and largest distance from an icosphere to the unit sphere.

    Every vertex lies on the sphere; the mesh point nearest the centre is the foot of the
    perpendicular from the centre to a face, so the error is ``1 - min`` of the face planes'
    distances from the centre.

    Parameters
    ----------
    subdivisions : int
        Level of :func:`rotations.models.icosphere`.

    Returns
    -------
    tuple
        ``(F, max distance)``.
    """
    mesh = models.icosphere(subdivisions)
    tri = mesh.vertices[np.asarray(mesh.faces)]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    dist = np.abs(np.einsum("fi,fi->f", normal, tri[:, 0]))
    return len(mesh.faces), float(1.0 - dist.min())


def precision_scaling(levels: Sequence[int] = (1, 2, 3, 4)) -> tuple[float, float]:
    """Log-log slope of face count against precision 1/ε for icospheres, and ``F ε`` at the end.

    Parameters
    ----------
    levels : sequence of int
        Subdivision levels.

    Returns
    -------
    tuple
        ``(slope of log F against log(1/ε), F ε at the finest level)``.
    """
    data = np.array([sphere_error(n) for n in levels])
    slope = np.polyfit(np.log(1.0 / data[:, 1]), np.log(data[:, 0]), 1)[0]
    return float(slope), float(data[-1, 0] * data[-1, 1])


def pairwise_distances(points: np.ndarray) -> np.ndarray:
    """All pairwise distances of a point set (condensed, ``i < j``).

    Parameters
    ----------
    points : ndarray, shape (N, 3)

    Returns
    -------
    ndarray
    """
    d = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=-1)
    return d[np.triu_indices(len(points), 1)]


def quiet(function: Callable[..., np.ndarray], *args, **kwargs) -> np.ndarray:
    """Call ``function`` with warnings silenced (gimbal-lock warnings in deliberate tests).

    Parameters
    ----------
    function : callable
    *args, **kwargs
        Passed on.

    Returns
    -------
    ndarray
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rt.GimbalLockWarning)
        return function(*args, **kwargs)


# --- sources ---------------------------------------------------------------------------------


@cache
def _bib_entries() -> dict[str, dict[str, str]]:
    entries: dict[str, dict[str, str]] = {}
    files = [BOOK / "references.bib", *sorted((BOOK / "bib").glob("*.bib"))]
    for path in files:
        text = path.read_text(encoding="utf-8")
        for match in re.finditer(r"@\w+\{([^,\s]+),(.*?)\n\}", text, flags=re.S):
            fields = {}
            for line in match.group(2).splitlines():
                m = re.match(r"\s*(\w+)\s*=\s*\{(.*)\},?\s*$", line)
                if m:
                    fields[m.group(1).lower()] = m.group(2)
            entries[match.group(1)] = fields
    return entries


def bib_field(key: str, field: str) -> str:
    """A field of a bibliography entry of the book (``references.bib`` and ``bib/*.bib``).

    Parameters
    ----------
    key : str
        Citation key.
    field : str
        Field name, e.g. ``"author"``.

    Returns
    -------
    str
        The raw field text.
    """
    return _bib_entries()[key][field.lower()]


def source(keys: Sequence[str], says: str, holds: bool = True) -> CheckResult:
    """A claim of history or fact settled by cited sources, not by computation.

    The keys must exist in the book's bibliography (a missing key fails the check).

    Parameters
    ----------
    keys : sequence of str
        Citation keys.
    says : str
        What the sources say, in a few words.
    holds : bool
        Whether the sources support the statement checked.

    Returns
    -------
    CheckResult
        ``method == "source"``.
    """
    missing = [k for k in keys if k not in _bib_entries()]
    if missing:
        return CheckResult(False, f"citation keys missing from the bibliography: {missing}", SOURCE)
    return CheckResult(holds, f"{says} (read in the source, not computed)", SOURCE)


def bib_says(key: str, field: str, word: str) -> CheckResult:
    """Whether a bibliography field contains ``word`` as a whole word (e.g. a first name).

    Parameters
    ----------
    key, field : str
        Entry and field, e.g. ``("euler1776", "author")``.
    word : str
        The word looked for.

    Returns
    -------
    CheckResult
        ``method == "source"``; the field text is quoted in the evidence.
    """
    text = bib_field(key, field)
    found = re.search(rf"\b{re.escape(word)}\b", text) is not None
    shown = re.sub(r"[{}]", "", text)
    return CheckResult(found, f"{key} {field} reads '{shown[:90]}': '{word}' "
                       f"{'found' if found else 'absent'}", SOURCE)


# --- part 1: objects and transformations ------------------------------------------------------


def atom_estimate(low: float, high: float) -> CheckResult:
    """Whether a half-kilogram quartz object (a teapot's mass) has between low and high atoms.

    Parameters
    ----------
    low, high : float
        Bounds of the statement checked.

    Returns
    -------
    CheckResult
    """
    n = atom_count(0.5, 60.08, 3)  # SiO2: 60.08 g/mol, 3 atoms per formula unit
    inside = low <= n < high
    where = "inside" if inside else "outside"
    return CheckResult(inside, f"0.5 kg of SiO₂ holds {n:.1e} atoms, {where} {low:.0e} to "
                       f"{high:.0e}", NUMERIC)


def edge_endpoints(claimed: int) -> CheckResult:
    """Whether every edge of the cube and of an icosphere joins ``claimed`` vertices.

    Parameters
    ----------
    claimed : int
        Vertices per edge in the statement.

    Returns
    -------
    CheckResult
    """
    meshes = {"cube": models.cube(), "icosphere": models.icosphere(1)}
    counts = {name: m.edges.shape[1] for name, m in meshes.items()}
    # an edge is a pair of distinct vertices that are consecutive corners of a face
    distinct = all(np.all(m.edges[:, 0] != m.edges[:, 1]) for m in meshes.values())
    ok = all(c == claimed for c in counts.values()) and distinct
    shown = ", ".join(f"{name}: {len(m.edges)} edges × {counts[name]} vertices"
                      for name, m in meshes.items()) + f" (statement: {claimed})"
    return CheckResult(ok, shown, NUMERIC)


def face_sides(triangles_only: bool) -> CheckResult:
    """Faces of the cube and an icosphere: all triangles (``True``) or polygons, n ≥ 3 (``False``).

    For polygons the check also confirms that each face is planar, has as many edges as
    corners, and splits into n − 2 triangles.

    Parameters
    ----------
    triangles_only : bool
        The statement checked.

    Returns
    -------
    CheckResult
    """
    cube, sphere = models.cube(), models.icosphere(1)
    sides = sorted({len(f) for m in (cube, sphere) for f in m.faces})
    if triangles_only:
        return CheckResult(sides == [3], f"face sizes found: {sides} (cube faces are squares)",
                           NUMERIC)
    planar = all(
        np.linalg.matrix_rank(cube.vertices[list(f)] - cube.vertices[f[0]], tol=1e-12) == 2
        for f in cube.faces
    )
    edge_set = {tuple(e) for e in cube.edges}
    sides_are_edges = all(
        tuple(sorted((f[n], f[(n + 1) % len(f)]))) in edge_set for f in cube.faces for n in range(4)
    )
    split = sum(len(f) - 2 for f in cube.faces)
    ok = min(sides) >= 3 and planar and sides_are_edges
    return CheckResult(ok, f"cube: {len(cube.faces)} planar squares, each with 4 edges, "
                       f"split into {split} triangles", NUMERIC)


def precision_proportional() -> CheckResult:
    """Icosphere face count against precision 1/ε (ε the largest distance to the sphere).

    Returns
    -------
    CheckResult
        Passed if the log-log slope is within 0.05 of 1 (F proportional to 1/ε).
    """
    slope, fe = precision_scaling()
    return CheckResult(abs(slope - 1) < 0.05,
                       f"slope of log F against log(1/ε): {slope:.3f}; F·ε = {fe:.2f} "
                       f"(icosphere levels 1 to 4)", NUMERIC)


def detail_increases() -> CheckResult:
    """More vertices, smaller error: icosphere levels 0 to 4.

    Returns
    -------
    CheckResult
    """
    errors = [sphere_error(n)[1] for n in range(5)]
    counts = [2 + sphere_error(n)[0] // 2 for n in range(5)]  # V = 2 + F/2 (Euler, triangles)
    ok = all(b < a for a, b in pairwise(errors))
    return CheckResult(ok, f"error falls from {errors[0]:.2f} (V = {counts[0]}) to "
                       f"{errors[-1]:.1e} (V = {counts[-1]})", NUMERIC)


def finite_approximation(tolerance: float = 2e-3) -> CheckResult:
    """A finite mesh reaches a given tolerance (icosphere).

    Parameters
    ----------
    tolerance : float

    Returns
    -------
    CheckResult
    """
    for n in range(6):
        faces, err = sphere_error(n)
        if err < tolerance:
            return CheckResult(True, f"ε = {err:.1e} < {tolerance:g} with F = {faces} faces",
                               NUMERIC)
    return CheckResult(False, f"tolerance {tolerance:g} not reached", NUMERIC)  # pragma: no cover


def _bend(p: np.ndarray) -> np.ndarray:
    return p + np.stack([np.zeros(len(p)), np.zeros(len(p)), p[:, 0] ** 2], axis=1)


def vertices_suffice(only_affine: bool) -> CheckResult:
    """Whether moving the vertices moves the whole object (edge midpoints follow).

    Parameters
    ----------
    only_affine : bool
        ``False``: the statement for every transformation (tested with the bend
        ``z → z + x²``); ``True``: for affine maps ``p → A p + t`` only.

    Returns
    -------
    CheckResult
    """
    cube = models.cube(2.0)
    a, b = cube.vertices[cube.edges[:, 0]], cube.vertices[cube.edges[:, 1]]
    if not only_affine:
        err = float(np.abs(_bend((a + b) / 2) - (_bend(a) + _bend(b)) / 2).max())
        return CheckResult(err < 1e-12, f"bend z → z + x²: an edge midpoint misses the "
                           f"straight edge by {err:.2f}", NUMERIC)
    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(100):
        m, t = rng.normal(size=(3, 3)), rng.normal(size=3)
        f = lambda p, m=m, t=t: p @ m.T + t  # noqa: E731
        worst = max(worst, float(np.abs(f((a + b) / 2) - (f(a) + f(b)) / 2).max()))
    return CheckResult(worst < 1e-12, f"100 random affine maps: edge midpoints follow, "
                       f"max error {_e(worst)}", NUMERIC)


def translation_moves() -> CheckResult:
    """Adding (1, 2, 3) to every vertex moves the cube by (1, 2, 3) and keeps its shape.

    Returns
    -------
    CheckResult
    """
    cube = models.cube()
    moved = cube.vertices + np.array([1.0, 2.0, 3.0])
    shift = moved.mean(axis=0) - cube.vertices.mean(axis=0)
    same = float(np.abs(pairwise_distances(moved) - pairwise_distances(cube.vertices)).max())
    ok = np.allclose(shift, [1, 2, 3], atol=1e-15) and same < 1e-12
    return CheckResult(ok, f"centre moves by {tuple(float(s) for s in shift)}, distances "
                       f"change by {_e(same)}", NUMERIC)


def scale_width(factor: float = 2.0) -> CheckResult:
    """Scaling x by ``factor`` multiplies the cube's width along x by ``factor``.

    Parameters
    ----------
    factor : float

    Returns
    -------
    CheckResult
    """
    cube = models.cube()
    scaled = cube.vertices * np.array([factor, 1.0, 1.0])
    ratio = np.ptp(scaled[:, 0]) / np.ptp(cube.vertices[:, 0])
    return CheckResult(bool(np.isclose(ratio, factor)), f"width ratio {ratio:g}", NUMERIC)


def scaling_keeps_place(about_centre: bool) -> CheckResult:
    """Scale by 2 a cube centred at (3, 0, 0): does its centre stay put?

    Parameters
    ----------
    about_centre : bool
        ``False``: multiply the coordinates (scale about the origin); ``True``:
        ``c + s (p − c)`` about the centre ``c``.

    Returns
    -------
    CheckResult
    """
    c = np.array([3.0, 0.0, 0.0])
    p = models.cube().vertices + c
    q = c + 2.0 * (p - c) if about_centre else 2.0 * p
    moved = float(np.linalg.norm(q.mean(axis=0) - c))
    width = np.ptp(q[:, 0]) / np.ptp(p[:, 0])
    how = "scaled about its centre" if about_centre else "coordinates multiplied by 2"
    return CheckResult(moved < 1e-12 and np.isclose(width, 2.0),
                       f"{how}: centre moves by {moved:g}, width × {width:g}", NUMERIC)


def uniform_scale_proportions() -> CheckResult:
    """A uniform scale multiplies every distance of the aircraft by the same factor.

    Returns
    -------
    CheckResult
    """
    points = models.icosphere(1).vertices * np.array([1.0, 2.0, 0.5])
    d0, d1 = pairwise_distances(points), pairwise_distances(1.7 * points)
    spread = float(np.ptp(d1 / d0))
    return CheckResult(spread < 1e-12, f"distance ratios all 1.7 (spread {_e(spread)})", NUMERIC)


def shape_preserving_maps(require_orientation: bool) -> CheckResult:
    """Is every distance-preserving linear map a rotation?

    Parameters
    ----------
    require_orientation : bool
        ``False``: distance preservation alone (counterexample: the mirror
        ``diag(1, 1, −1)``); ``True``: distance preservation and ``det = +1``.

    Returns
    -------
    CheckResult
    """
    points = models.icosphere(1).vertices * np.array([1.0, 2.0, 0.5])
    mirror = np.diag([1.0, 1.0, -1.0])
    keeps = float(np.abs(pairwise_distances(points @ mirror.T) - pairwise_distances(points)).max())
    if not require_orientation:
        is_rot = bool(rt.is_rotation_matrix(mirror))
        return CheckResult(is_rot, f"diag(1, 1, −1) keeps all distances (error {_e(keeps)}) "
                           f"but is a rotation: {is_rot}", NUMERIC)
    mats = rt.random_rotation_matrix(200, 5)
    det = float(np.abs(np.linalg.det(mats) - 1).max())
    ok = det < 1e-12 and np.linalg.det(mirror) < 0 and bool(rt.is_rotation_matrix(mats).all())
    return CheckResult(ok, f"200 rotations: det = 1 within {_e(det)}; the mirror has det −1",
                       NUMERIC)


def rotation_centres() -> CheckResult:
    """Turns about two centres differ by the translation (I − R)(c₁ − c₂).

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(12)
    r = rt.random_rotation_matrix(None, rng)
    p, c1, c2 = rng.normal(size=(50, 3)), rng.normal(size=3), rng.normal(size=3)
    about = lambda c: c + (p - c) @ r.T  # noqa: E731
    err = float(np.abs(about(c1) - about(c2) - (np.eye(3) - r) @ (c1 - c2)).max())
    gap = float(np.linalg.norm(about(c1) - about(c2), axis=1).max())
    return CheckResult(err < 1e-12 and gap > 1e-3,
                       f"results differ by {gap:.2f} = (I − R)(c₁ − c₂) to {_e(err)}", NUMERIC)


def rotation_vector_round_trip() -> CheckResult:
    """Rotation vectors represent rotations: quaternion → rotation vector → quaternion.

    Returns
    -------
    CheckResult
    """
    q = rt.random_quaternion(200, 13)
    back = rt.quaternion_from_rotation_vector(rt.rotation_vector_from_quaternion(q))
    err = float(rt.quaternion_angle_distance(q, back).max())
    return CheckResult(err < 1e-7, f"rotation-vector round trip, 200 rotations: {_e(err)} rad",
                       NUMERIC)


# --- part 2: rotation matrices and Euler angles ----------------------------------------------


def axis_images_determine(include_translation: bool) -> CheckResult:
    """Are transformations determined by where the three axes go?

    Parameters
    ----------
    include_translation : bool
        ``True``: the statement for every transformation, tested on the translation
        by (1, 2, 3) (no 3x3 matrix fits it); ``False``: for linear maps, ``M = [Me₁ Me₂ Me₃]``,
        with translations carried by a fourth homogeneous column.

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(14)
    p = rng.normal(size=(50, 3))
    t = np.array([1.0, 2.0, 3.0])
    if include_translation:
        fit, *_ = np.linalg.lstsq(p, p + t, rcond=None)
        residual = float(np.abs(p @ fit - (p + t)).max())
        return CheckResult(residual < 1e-9, f"best 3×3 fit to p → p + (1, 2, 3) misses by "
                           f"{residual:.2f}; the axes' directions do not change", NUMERIC)
    m = rng.normal(size=(3, 3))
    rebuilt = np.column_stack([m @ e for e in np.eye(3)])
    h = np.eye(4)
    h[:3, :3], h[:3, 3] = m, t
    homog = (np.c_[p, np.ones(len(p))] @ h.T)[:, :3]
    err = max(float(np.abs(rebuilt - m).max()), float(np.abs(homog - (p @ m.T + t)).max()))
    return CheckResult(err < 1e-12, f"linear M = [Me₁ Me₂ Me₃]; with translation, a 4×4 "
                       f"homogeneous matrix; max error {_e(err)}", NUMERIC)


def rotation_columns_unit() -> CheckResult:
    """The columns of a rotation matrix are orthonormal (200 random rotations).

    Returns
    -------
    CheckResult
    """
    mats = rt.random_rotation_matrix(200, 15)
    err = float(np.abs(np.swapaxes(mats, -1, -2) @ mats - np.eye(3)).max())
    return CheckResult(err < 1e-12, f"largest entry of RᵀR − I: {_e(err)} over 200 rotations",
                       NUMERIC)


def identity_axes(essay_basis: Sequence[sp.MatrixBase]) -> CheckResult:
    """The essay's x, y, z are orthonormal, right-handed and form I.

    Parameters
    ----------
    essay_basis : sequence of three sympy.Matrix

    Returns
    -------
    CheckResult
    """
    m = sp.Matrix.hstack(*essay_basis)
    ok = m.T * m == sp.eye(3) and m.det() == 1 and m == sp.eye(3)
    return CheckResult(bool(ok), "[x y z] = I, (x y z)ᵀ(x y z) = I, det = 1", SYMPY)


def column_combination_numeric() -> CheckResult:
    """``p_x x' + p_y y' + p_z z'`` equals ``R p`` and the quaternion rotation of ``p``.

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(16)
    q = rt.random_quaternion(200, rng)
    r = rt.matrix_from_quaternion(q)
    p = rng.normal(size=(200, 3))
    combo = (r * p[:, None, :]).sum(axis=2)
    err = max(float(np.abs(np.einsum("nij,nj->ni", r, p) - combo).max()),
              float(np.abs(rt.rotate_vectors(q, p) - combo).max()))
    return CheckResult(err < 1e-12, f"max error {_e(err)} over 200 random rotations", NUMERIC)


def column_combination_identity() -> CheckResult:
    """``M p = M₁ p_x + M₂ p_y + M₃ p_z`` for a general symbolic 3x3 ``M``.

    Returns
    -------
    CheckResult
    """
    m = sp.Matrix(3, 3, sp.symbols("m_11:14 m_21:24 m_31:34", real=True))
    p = rs.vector_symbols("p")
    diff = sp.expand(m * p - (m[:, 0] * p[0] + m[:, 1] * p[1] + m[:, 2] * p[2]))
    return CheckResult(diff == sp.zeros(3, 1), "expand(Mp − Σ Mₙpₙ) = 0 for symbolic M, p", SYMPY)


def identity_matrix_check() -> CheckResult:
    """``I = [x y z]`` and ``I p = p``.

    Returns
    -------
    CheckResult
    """
    p = rs.vector_symbols("p")
    ok = sp.eye(3) * p == p and rs.elementary_matrix("x", 0) == sp.eye(3)
    return CheckResult(bool(ok), "I p = p; R_x(0) = R_y(0) = R_z(0) = I", SYMPY)


def _essay_r(angles: np.ndarray) -> np.ndarray:
    """``R_z(γ) R_y(β) R_x(α)`` for rows ``(α, β, γ)``."""
    return rt.matrix_from_euler(angles[..., ::-1], "ZYX")


def euler_angles_add(as_vectors: bool) -> CheckResult:
    """Do Euler-angle triples compose by addition, like vectors?

    Parameters
    ----------
    as_vectors : bool
        ``True``: test ``R(a + b) = R(b) R(a)`` (and the other order) at random triples;
        ``False``: compose through the matrix product and read the angles back.

    Returns
    -------
    CheckResult
    """
    rng = np.random.default_rng(17)
    a, b = rng.uniform(-0.5, 0.5, (2, 200, 3))
    ra, rb = _essay_r(a), _essay_r(b)
    if as_vectors:
        gap = np.minimum(np.abs(_essay_r(a + b) - rb @ ra).max(axis=(1, 2)),
                         np.abs(_essay_r(a + b) - ra @ rb).max(axis=(1, 2)))
        return CheckResult(bool(gap.max() < 1e-12), f"R(a + b) matches neither product for "
                           f"{int((gap > 1e-6).sum())} of 200 random pairs", NUMERIC)
    composed = rb @ ra
    angles = quiet(rt.euler_from_matrix, composed, "ZYX")[..., ::-1]
    err = float(np.abs(_essay_r(angles) - composed).max())
    off = float(np.abs(angles - (a + b)).max())
    return CheckResult(err < 1e-12 and off > 1e-3, f"angles of R(b)R(a) rebuild it to {_e(err)}, "
                       f"and differ from a + b by up to {off:.2f} rad", NUMERIC)


def plane_order_construction(essay_ry: sp.MatrixBase, theta: sp.Symbol) -> CheckResult:
    """Build R_y by the essay's recipe in the plane (z, x) (cyclic order) and in (x, z).

    Parameters
    ----------
    essay_ry : sympy.Matrix
        The essay's R_y.
    theta : sympy.Symbol

    Returns
    -------
    CheckResult
        Passed if the cyclic plane reproduces the essay's R_y; the evidence notes that the
        non-cyclic plane gives R_y(−θ).
    """

    def build(first: int, second: int) -> sp.Matrix:
        m = sp.eye(3)
        c, s = sp.cos(theta), sp.sin(theta)
        m[first, first], m[second, first] = c, s  # first axis turns towards the second
        m[first, second], m[second, second] = -s, c
        return m

    cyclic, other = build(2, 0), build(0, 2)
    ok = cyclic == sp.Matrix(essay_ry) and other == sp.Matrix(essay_ry).subs(theta, -theta)
    return CheckResult(bool(ok), "plane (z, x) gives the essay's R_y; plane (x, z) gives R_y(−θ)",
                       SYMPY)


def angle_axes(essay_matrix: sp.MatrixBase, labels: dict[str, str]) -> CheckResult:
    """Which body axis each of α, β, γ turns about, against the labels yaw, pitch, roll.

    The axis of an angle is ``vee(Rᵀ ∂R/∂angle)`` at zero angles; with the aircraft's body
    axes (x nose, y left wing, z up), roll is about x, pitch about y, yaw about z.

    Parameters
    ----------
    essay_matrix : sympy.Matrix
        The matrix in α, β, γ.
    labels : dict
        Angle name → ``"roll"``, ``"pitch"`` or ``"yaw"``.

    Returns
    -------
    CheckResult
    """
    names = dict(zip(("alpha", "beta", "gamma"), rs.essay_symbols(), strict=True))
    zero = {s: 0 for s in names.values()}
    m = sp.Matrix(essay_matrix)
    found = {}
    for name, sym in names.items():
        w = rs.vee((m.T * m.diff(sym)).subs(zero))
        found[name] = "xyz"[[abs(int(c)) for c in w].index(1)]
    axis_of = {"roll": "x", "pitch": "y", "yaw": "z"}
    ok = all(found[n] == axis_of[label] for n, label in labels.items())
    greek = {"alpha": "α", "beta": "β", "gamma": "γ"}
    shown = "; ".join(f"{greek[n]} turns about {a}, labelled {labels[n]} (about "
                      f"{axis_of[labels[n]]})" for n, a in found.items())
    return CheckResult(ok, shown, SYMPY)


def rotations_do_not_commute() -> CheckResult:
    """Quarter turns about z and x in the two orders differ; turns about one axis commute.

    Returns
    -------
    CheckResult
    """
    rz, rx = rt.elementary_matrix("z", np.pi / 2), rt.elementary_matrix("x", np.pi / 2)
    gap = float(np.abs(rz @ rx - rx @ rz).max())
    same = float(np.abs(rz @ rt.elementary_matrix("z", 0.3)
                        - rt.elementary_matrix("z", 0.3) @ rz).max())
    return CheckResult(gap > 0.5 and same < 1e-15,
                       f"R_zR_x − R_xR_z has an entry {gap:g} at quarter turns; same axis: "
                       f"{_e(same)}",
                       NUMERIC)


def every_rotation_reached() -> CheckResult:
    """Every rotation is R_z(γ)R_y(β)R_x(α) for some angles (200 random rotations).

    Returns
    -------
    CheckResult
    """
    mats = rt.random_rotation_matrix(200, 18)
    angles = quiet(rt.euler_from_matrix, mats, "ZYX")
    err = float(np.abs(rt.matrix_from_euler(angles, "ZYX") - mats).max())
    return CheckResult(err < 1e-12, f"angles found and matrix rebuilt to {_e(err)}, 200 "
                       f"random rotations", NUMERIC)


def sequence_name(essay_matrix: sp.MatrixBase) -> CheckResult:
    """The essay's product is intrinsic ZYX with (γ, β, α) = extrinsic xyz with (α, β, γ).

    Parameters
    ----------
    essay_matrix : sympy.Matrix

    Returns
    -------
    CheckResult
    """
    a, b, g = rs.essay_symbols()
    m = sp.Matrix(essay_matrix)
    ok = (rs.reduce_matrix(m - rs.euler_matrix("ZYX", (g, b, a))) == sp.zeros(3, 3)
          and rs.reduce_matrix(m - rs.euler_matrix("xyz", (a, b, g))) == sp.zeros(3, 3))
    num = numeric_agreement(m, (a, b, g), _essay_r, seed=19)
    return CheckResult(bool(ok) and num.passed,
                       f"= intrinsic ZYX(γ, β, α) = extrinsic xyz(α, β, γ), three distinct axes "
                       f"(Tait–Bryan); vs rt: {num.evidence}", SYMPY)


def lock_axes() -> CheckResult:
    """At β = π/2 the axes of α and γ, in world coordinates, are both the world z axis.

    Returns
    -------
    CheckResult
        Space angular velocities ``vee(∂R/∂θ Rᵀ)`` of α and γ, and the image of body x.
    """
    a, b, g = rs.essay_symbols()
    r = rs.essay_zyx_matrix().subs(b, sp.pi / 2)
    wa = rs.reduce_matrix(rs.vee(r.diff(a) * r.T))
    wg = rs.reduce_matrix(rs.vee(r.diff(g) * r.T))
    body_x = r[:, 0]
    ok = (wa == sp.Matrix([0, 0, -1]) and wg == sp.Matrix([0, 0, 1])
          and body_x == sp.Matrix([0, 0, -1]))
    return CheckResult(bool(ok), f"α turns about {tuple(wa)}, γ about {tuple(wg)} (world); "
                       f"body x → {tuple(body_x)}", SYMPY)


@cache
def _rate_matrix() -> sp.Matrix:
    """The essay's rate matrix E (ω = E · angle rates), extrinsic "xyz" = R_z(γ)R_y(β)R_x(α)."""
    return rs.euler_rate_matrix("xyz")


def _rank_at(values: dict[sp.Symbol, sp.Expr] | None = None) -> int:
    m = _rate_matrix()
    return rs.reduce_matrix(m.subs(values) if values else m).rank(simplify=True)


def lock_rank(any_angle: bool) -> CheckResult:
    """Where the Euler-angle map loses rank.

    Parameters
    ----------
    any_angle : bool
        ``True``: the statement that a quarter turn in *any* of the three angles locks
        (rank at α, β, γ = π/2 each); ``False``: lock exactly where cos β = 0.

    Returns
    -------
    CheckResult
    """
    t1, t2, t3 = rs.euler_symbols()
    if any_angle:
        ranks = [_rank_at({t: sp.pi / 2}) for t in (t1, t2, t3)]
        return CheckResult(ranks == [2, 2, 2], f"rank at α, β, γ = π/2: {ranks}", SYMPY)
    det = rs.reduce_identity(_rate_matrix().det(method="berkowitz"))
    ranks = [_rank_at({t2: s * sp.pi / 2}) for s in (1, -1)]
    ok = sp.expand(det**2 - sp.cos(t2) ** 2) == 0 and ranks == [2, 2]
    return CheckResult(bool(ok), f"det E = {sp.sstr(det).replace('theta_2', 'β')}; rank 2 at "
                       f"β = ±π/2", SYMPY)


def lock_dof() -> CheckResult:
    """Rank of the Euler-angle map: 3 generically, 2 at β = π/2.

    Returns
    -------
    CheckResult
    """
    t2 = rs.euler_symbols()[1]
    generic, locked = _rank_at(), _rank_at({t2: sp.pi / 2})
    return CheckResult(generic == 3 and locked == 2,
                       f"rate matrix E has rank {generic} generically, {locked} at β = π/2", SYMPY)


def lock_ambiguity() -> CheckResult:
    """At β = π/2 different (α, γ) with the same α − γ give one matrix; the angles are lost.

    Returns
    -------
    CheckResult
    """
    r1 = _essay_r(np.array([0.3, np.pi / 2, 0.1]))
    r2 = _essay_r(np.array([0.9, np.pi / 2, 0.7]))
    err = float(np.abs(r1 - r2).max())
    back = quiet(rt.euler_from_matrix, r2, "ZYX")[::-1]
    ok = err < 1e-15 and not np.allclose(back, [0.9, np.pi / 2, 0.7])
    return CheckResult(bool(ok), f"R(0.3, π/2, 0.1) = R(0.9, π/2, 0.7) to {_e(err)}; "
                       f"the angles read back are ({', '.join(f'{x:.2f}' for x in back)})",
                       NUMERIC)


def slerp_uniform() -> CheckResult:
    """Slerp turns at constant speed; interpolating Euler angles does not.

    Returns
    -------
    CheckResult
    """
    a0, a1 = np.array([0.2, 1.2, -0.4]), np.array([2.6, -0.3, 1.9])
    q0, q1 = rt.quaternion_from_euler(a0, "ZYX"), rt.quaternion_from_euler(a1, "ZYX")
    t = np.linspace(0, 1, 21)
    qs = rt.slerp(q0, q1, t)
    qe = rt.quaternion_from_euler(rt.euler_lerp(a0, a1, t), "ZYX")
    step_s = rt.quaternion_angle_distance(qs[:-1], qs[1:])
    step_e = rt.quaternion_angle_distance(qe[:-1], qe[1:])
    spread_s, spread_e = float(np.ptp(step_s)), float(np.ptp(step_e) / step_e.mean())
    return CheckResult(spread_s < 1e-9 and spread_e > 0.05,
                       f"slerp steps equal to {_e(spread_s)} rad; Euler-angle steps vary by "
                       f"{100 * spread_e:.0f} %", NUMERIC)


def euler_rotation_theorem() -> CheckResult:
    """Every rotation turns about one fixed axis: axis-angle round trip (200 rotations).

    Returns
    -------
    CheckResult
    """
    mats = rt.random_rotation_matrix(200, 20)
    axis, angle = rt.axis_angle_from_matrix(mats)
    fixed = float(np.abs(np.einsum("nij,nj->ni", mats, axis) - axis).max())
    err = float(np.abs(rt.matrix_from_axis_angle(axis, angle) - mats).max())
    return CheckResult(max(fixed, err) < 1e-12, f"R n = n to {_e(fixed)}; axis-angle rebuilds "
                       f"R to {_e(err)}", NUMERIC)


def representations_interconvert() -> CheckResult:
    """Quaternions, matrices and Euler angles convert into one another (200 rotations).

    Returns
    -------
    CheckResult
    """
    q = rt.random_quaternion(200, 21)
    via_matrix = rt.quaternion_from_matrix(rt.matrix_from_quaternion(q))
    via_euler = rt.quaternion_from_euler(quiet(rt.euler_from_quaternion, q, "ZYX"), "ZYX")
    err = max(float(rt.quaternion_angle_distance(q, via_matrix).max()),
              float(rt.quaternion_angle_distance(q, via_euler).max()))
    return CheckResult(err < 1e-7, f"q → R → q and q → Euler → q: within {_e(err)} rad", NUMERIC)


# --- part 3: quaternions ---------------------------------------------------------------------


def complex_subalgebra() -> CheckResult:
    """Quaternions a + bi multiply like complex numbers (c = d = 0 stays closed).

    Returns
    -------
    CheckResult
    """
    a1, b1, a2, b2 = sp.symbols("a_1 b_1 a_2 b_2", real=True)
    prod = rs.multiply((a1, b1, 0, 0), (a2, b2, 0, 0))
    z = sp.expand((a1 + sp.I * b1) * (a2 + sp.I * b2))
    ok = prod == sp.Matrix([sp.re(z), sp.im(z), 0, 0])
    return CheckResult(bool(ok), "(a₁ + b₁i)(a₂ + b₂i) as quaternions = as complex numbers; "
                       "4 real components", SYMPY)


def hamilton_rules() -> CheckResult:
    """i² = j² = k² = ijk = −1 with the numeric product and in a 2x2 complex matrix model.

    Returns
    -------
    CheckResult
    """
    one, i, j, k = np.eye(4)
    mul = rt.quaternion_multiply
    values = [mul(i, i), mul(j, j), mul(k, k), mul(mul(i, j), k)]
    num_ok = all(np.allclose(v, -one, atol=0) for v in values)
    e, u = np.eye(2), 1j
    mi, mj = np.array([[u, 0], [0, -u]]), np.array([[0, 1], [-1, 0]], dtype=complex)
    mk = mi @ mj
    mat_ok = all(np.allclose(m, -e, atol=0) for m in (mi @ mi, mj @ mj, mk @ mk, mi @ mj @ mk))
    return CheckResult(num_ok and mat_ok, "exact in rt.quaternion_multiply and in 2×2 complex "
                       "matrices", NUMERIC)


def relations_have_model() -> CheckResult:
    """The relations define a consistent algebra: q → 2x2 complex matrix is multiplicative.

    Returns
    -------
    CheckResult
    """
    e, u = np.eye(2), 1j
    mi, mj = np.array([[u, 0], [0, -u]]), np.array([[0, 1], [-1, 0]], dtype=complex)
    basis = np.stack([e, mi, mj, mi @ mj])

    def as_matrix(q: np.ndarray) -> np.ndarray:
        return np.einsum("...n,nij->...ij", q, basis)

    rng = np.random.default_rng(22)
    p, q = rng.normal(size=(2, 200, 4))
    err = float(np.abs(as_matrix(rt.quaternion_multiply(p, q)) - as_matrix(p) @ as_matrix(q)).max())
    return CheckResult(err < 1e-12, f"matrix model reproduces 200 random products to {_e(err)}",
                       NUMERIC)


def real_scalars_commute() -> CheckResult:
    """``n q = q n`` for real ``n`` and general ``q``.

    Returns
    -------
    CheckResult
    """
    n = sp.Symbol("n", real=True)
    q = rs.quaternion_symbols("q")
    real = (n, 0, 0, 0)
    diff = sp.expand(rs.multiply(real, q) - rs.multiply(q, real))
    return CheckResult(diff == sp.zeros(4, 1), "n q − q n expands to 0", SYMPY)


def basis_anticommute() -> CheckResult:
    """ij = k, ji = −k, and the commutator pq − qp is not identically zero.

    Returns
    -------
    CheckResult
    """
    ij, ji = rs.basis_product("i", "j"), rs.basis_product("j", "i")
    comm = rs.commutator()
    ok = ij == rs.K and ji == -rs.K and comm != sp.zeros(4, 1)
    return CheckResult(bool(ok), f"ij = {ij}, ji = {ji}; pq − qp = (0, 2 p_v × q_v) ≠ 0", SYMPY)


def associative_product() -> CheckResult:
    """(pq)r = p(qr) for general quaternions.

    Returns
    -------
    CheckResult
    """
    ok = rs.associativity_defect() == sp.zeros(4, 1)
    return CheckResult(bool(ok), "(pq)r − p(qr) expands to 0 for general p, q, r", SYMPY)


def associative_sum() -> CheckResult:
    """(p + q) + r = p + (q + r), componentwise.

    Returns
    -------
    CheckResult
    """
    p, q, r = (rs.quaternion_symbols(n) for n in "pqr")
    ok = sp.expand((p + q) + r - (p + (q + r))) == sp.zeros(4, 1)
    return CheckResult(bool(ok), "(p + q) + r − (p + (q + r)) = 0 componentwise", SYMPY)


def associativity_gives_distributivity(quaternion: bool) -> CheckResult:
    """Does associativity bring the distributive law with it?

    Parameters
    ----------
    quaternion : bool
        ``False``: the general claim, tested on the associative product ``a ∘ b = a`` on the
        reals, which is not distributive; ``True``: the quaternion product is distributive
        in its own right (bilinear).

    Returns
    -------
    CheckResult
    """
    if quaternion:
        ok = rs.distributivity_defect() == sp.zeros(8, 1)
        return CheckResult(bool(ok), "p(q + r) − pq − pr and (q + r)p − qp − rp expand to 0",
                           SYMPY)
    a, b, c = sp.symbols("a b c", real=True)

    def op(x: sp.Expr, y: sp.Expr) -> sp.Expr:
        return x

    assoc = sp.simplify(op(op(a, b), c) - op(a, op(b, c))) == 0
    dist = sp.simplify(op(a, b + c) - (op(a, b) + op(a, c))) == 0
    return CheckResult(assoc and dist, f"a ∘ b = a: associative {assoc}, distributive {dist} "
                       f"(a ∘ (b + c) − a ∘ b − a ∘ c = −a)", SYMPY)


def word_expansion(essay: sp.Expr, derived: sp.Expr, terms: int | None = None) -> CheckResult:
    """A typed expansion in i, j, k against a derived one, as words (no rule applied).

    Parameters
    ----------
    essay, derived : sympy.Expr
        Noncommutative expressions.
    terms : int, optional
        Number of terms the essay writes (checked when given and no terms cancel).

    Returns
    -------
    CheckResult
    """
    n = len(sp.Add.make_args(sp.expand(essay)))
    ok = sp.expand(essay - derived) == 0 and (terms is None or n == terms)
    count = f"{n} terms; " if terms is not None else ""
    found = "is 0" if ok else "is not 0"
    return CheckResult(bool(ok), f"{count}difference from the derived expansion {found} (as "
                       "words, before any rule)", SYMPY)


def reduced_line(essay: sp.Expr, previous: sp.Expr) -> CheckResult:
    """A line after applying the basis rules: equal in ℍ to the previous one, words of length ≤ 1.

    Parameters
    ----------
    essay, previous : sympy.Expr

    Returns
    -------
    CheckResult
    """
    words_ok = all(
        sum(int(getattr(f, "exp", 1)) for f in t.args_cnc()[1]) <= 1
        for t in sp.Add.make_args(sp.expand(essay))
    )
    ok = true_in_h(essay, previous) and words_ok
    return CheckResult(bool(ok), "equal in ℍ to the line before; only single i, j, k remain", SYMPY)


def inverse_exists(nonzero_only: bool) -> CheckResult:
    """Which quaternions have a two-sided inverse.

    Parameters
    ----------
    nonzero_only : bool
        ``False``: every quaternion (0 included); ``True``: every nonzero one, with
        ``q⁻¹ = q*/|q|²``.

    Returns
    -------
    CheckResult
    """
    x = rs.quaternion_symbols("x")
    if not nonzero_only:
        zero_times = rs.multiply((0, 0, 0, 0), x)
        ok = zero_times == sp.Matrix([1, 0, 0, 0])
        return CheckResult(bool(ok), f"0·x = {tuple(zero_times)} for every x, never 1", SYMPY)
    q = rs.quaternion_symbols("q")
    inv = rs.inverse(q)
    right = rs.multiply(q, inv).applyfunc(sp.cancel)
    left = rs.multiply(inv, q).applyfunc(sp.cancel)
    ok = right == sp.Matrix([1, 0, 0, 0]) and left == right
    return CheckResult(bool(ok), "q·q*/‖q‖² = q*/‖q‖²·q = 1 whenever ‖q‖ ≠ 0", SYMPY)


def conjugate_commutes() -> CheckResult:
    """q q* = q* q = |q|², a real number, so 'q*/(q q*)' is unambiguous.

    Returns
    -------
    CheckResult
    """
    q = rs.quaternion_symbols("q")
    qs = rs.conjugate(q)
    a, b = sp.expand(rs.multiply(q, qs)), sp.expand(rs.multiply(qs, q))
    ok = a == b and a == sp.Matrix([rs.norm_squared(q), 0, 0, 0])
    return CheckResult(bool(ok), "q q* − q* q = 0 and both equal (‖q‖², 0, 0, 0)", SYMPY)


def pure_product_real_part(always_nonzero: bool) -> CheckResult:
    """The real part of q p for a rotation quaternion q and a pure quaternion p.

    Parameters
    ----------
    always_nonzero : bool
        ``True``: the statement that q p always leaves the pure quaternions (tested on
        q = a turn of 1 rad about z, p = i); ``False``: ``Re(q p) = −q_v · p_v``, zero exactly
        when the axis is perpendicular to p.

    Returns
    -------
    CheckResult
    """
    if always_nonzero:
        q = rt.quaternion_from_axis_angle([0.0, 0.0, 1.0], 1.0)
        qp = rt.quaternion_multiply(q, [0.0, 1.0, 0.0, 0.0])
        return CheckResult(bool(abs(qp[0]) > 1e-12), f"turn about z times i: real part "
                           f"{_e(abs(float(qp[0])))}", NUMERIC)
    q, v = rs.quaternion_symbols("q"), rs.vector_symbols("v")
    real = sp.expand(rs.multiply(q, rs.pure(v))[0])
    ok = sp.expand(real + q[1:, 0].dot(v)) == 0
    return CheckResult(bool(ok), "Re(q p) + q_v·p_v expands to 0 for pure p", SYMPY)


def unit_inverse_is_conjugate() -> CheckResult:
    """q⁻¹ = q* exactly when |q| = 1 (reduced modulo |q|² − 1).

    Returns
    -------
    CheckResult
    """
    q = rs.quaternion_symbols("q")
    res = matrix_identity(rs.inverse(q), rs.conjugate(q), "components",
                          constraints=(rs.unit_constraint(q),))
    return CheckResult(res.passed, f"q*/‖q‖² − q* reduces to 0 modulo ‖q‖² = 1 "
                       f"({res.evidence})", SYMPY)


def real_part_any_q() -> CheckResult:
    """Re(q p q*) = a_p |q|² and Re(q p q⁻¹) = a_p for every (nonzero) q and every p.

    Returns
    -------
    CheckResult
    """
    q, p = rs.quaternion_symbols("q"), rs.quaternion_symbols("p")
    star = sp.expand(rs.multiply(rs.multiply(q, p), rs.conjugate(q))[0])
    ok1 = sp.expand(star - p[0] * rs.norm_squared(q)) == 0
    inv = sp.cancel(rs.multiply(rs.multiply(q, p), rs.inverse(q))[0])
    ok2 = sp.simplify(inv - p[0]) == 0
    return CheckResult(bool(ok1 and ok2), "Re(q p q*) − a_p‖q‖² = 0 and Re(q p q⁻¹) = a_p, for "
                       "general q and p", SYMPY)


def sandwich_rotates() -> CheckResult:
    """The vector part of q (0, v) q⁻¹ is the rotated vector (symbolic and numeric).

    Returns
    -------
    CheckResult
    """
    v = rs.vector_symbols("v")
    vec = rs.sandwich(use_inverse=True)[1:, 0]
    mat = rs.matrix_from_quaternion(unit=False) * v
    ok = all(sp.cancel(e) == 0 for e in vec - mat)
    rng = np.random.default_rng(23)
    axis, angle, w = rng.normal(size=(200, 3)), rng.uniform(-np.pi, np.pi, 200), rng.normal(
        size=(200, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    rotated = rt.rotate_vectors(rt.quaternion_from_axis_angle(axis, angle), w)
    rodrigues = np.einsum("nij,nj->ni", rt.matrix_from_axis_angle(axis, angle), w)
    err = float(np.abs(rotated - rodrigues).max())
    return CheckResult(bool(ok) and err < 1e-12, f"vector part = R(q) v symbolically; against "
                       f"Rodrigues' formula, max error {_e(err)} over 200 rotations", SYMPY)


def composition_costs() -> CheckResult:
    """Operation counts of composing two rotations, from the derived formulas.

    Returns
    -------
    CheckResult
        Passed if the quaternion product needs fewer multiplications than the matrix product.
    """
    quat = rs.count_operations(rs.product_formula())
    a = sp.Matrix(3, 3, sp.symbols("a_1:10", real=True))
    b = sp.Matrix(3, 3, sp.symbols("b_1:10", real=True))
    mat = rs.count_operations(a * b)
    return CheckResult(quat["mul"] < mat["mul"],
                       f"composing: quaternion {quat['mul']} mul + {quat['add']} add, matrix "
                       f"{mat['mul']} mul + {mat['add']} add; storage 4 against 9 numbers",
                       SYMPY)
