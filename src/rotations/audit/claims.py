"""The registry of the essay's claims, with the essay's own formulas typed in as sympy.

Every equation, table and factual statement of Velikov's essay is one :class:`Claim`: an id
(``"2.3.2-d"``: essay section and letter), a paraphrase in the book's words, its kind, the
chapters of the book that treat it and, where one does, the labelled section of each (see
:data:`BOOK_SECTIONS`), the verdict it is expected to earn and the checks that earn it. The
verdict itself is computed by :mod:`.report` from the checks, never typed in:

* a claim the essay gets right has one check of the essay's statement, which must pass
  (verdict *confirmed*);
* a claim the essay gets wrong has a check of the essay's statement, which must **fail**, and a
  check of the corrected statement, which must pass (verdict *corrected*);
* an empty or unfinished section has a check of what the book puts in its place, which must
  pass (verdict *incomplete*).

The ``ESSAY_*`` constants below transcribe the essay's formulas exactly as printed (they are the
claims under test); the checks compare them with the independent derivations of
:mod:`rotations.symbolic` and the numeric package :mod:`rotations`.

Conventions: right-handed axes, active rotations of column vectors, radians, Hamilton
quaternions (ij = k) stored scalar first; the essay's angles are ``R_z(γ) R_y(β) R_x(α)``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

import rotations as rt
from rotations import symbolic as rs

from . import checks as ck
from .checks import CheckResult
from .labels import chapters, sections

__all__ = [
    "BOOK_SECTIONS",
    "CHAPTERS",
    "CLAIMS",
    "KINDS",
    "SECTIONS",
    "VERDICTS",
    "Claim",
    "claim",
]

#: Kinds of claim.
KINDS = ("equation", "table", "fact", "definition", "history", "unfinished")
#: Verdicts a claim can be expected to earn.
VERDICTS = ("confirmed", "corrected", "incomplete")
#: The book's chapter labels (top label of each chapter file) -> notebook stem, read from the
#: notebooks (:mod:`.labels`), never copied by hand.
CHAPTERS = chapters()
#: The book's labelled sections (the ``(sec-...)=`` label above each ``##`` heading of a chapter),
#: with the chapter each belongs to, read from the notebooks. Labels are global across the book.
BOOK_SECTIONS = sections()
#: The essay's sections, numbered as in its table of contents ("0" is the title question).
SECTIONS = {
    "0": "Title and research question",
    "1": "Introduction",
    "1.1": "Three dimensional objects",
    "1.1.1": "Vertices",
    "1.1.2": "Edges & faces",
    "1.2": "3D transformations",
    "1.2.1": "Translation",
    "1.2.2": "Scale",
    "1.2.3": "Rotation",
    "2": "Rotation matrices",
    "2.1": "Object & world axes",
    "2.2": "Rotating points",
    "2.2.1": "3×3 matrix form",
    "2.3": "Construction from Euler angles",
    "2.3.1": "Concept",
    "2.3.2": "Deriving rotation matrices for each angle",
    "2.3.3": "Multiplication",
    "2.4": "The gimbal lock problem",
    "2.5": "The spherical linear interpolation problem",
    "3": "Quaternions",
    "3.1": "Axis-angle",
    "3.2": "Standard form",
    "3.3": "Basic quaternions",
    "3.3.1": "Multiplying by real numbers",
    "3.3.2": "Multiplication by other basic quaternions",
    "3.3.3": "Associativity",
    "3.4": "Quaternion operations",
    "3.4.1": "Multiplication of non-basic quaternions",
    "3.4.2": "Conjugation",
    "3.4.3": "Multiplication by conjugate",
    "3.4.4": "Inverse",
    "3.5": "Proof that qpq⁻¹ returns a pure quaternion",
}


@dataclass(frozen=True)
class Claim:
    """One statement of the essay, with the checks that settle it.

    Attributes
    ----------
    id : str
        ``"<essay section>-<letter>"``, e.g. ``"2.3.2-d"``.
    kind : str
        One of :data:`KINDS`.
    paraphrase : str
        What the essay asserts, in the book's words (MyST Markdown, no ``|``).
    chapters : tuple of str
        Labels (``ch-...``) of the chapters that treat it.
    expected : str
        One of :data:`VERDICTS`: the verdict the checks must produce.
    check : callable
        Check of the essay's statement (for an unfinished section: of the book's completion).
    correction : str
        The right statement (corrected claims), what the book supplies (incomplete ones), or a
        qualification (confirmed ones); may be empty for confirmed claims.
    correction_check : callable, optional
        Check of the right statement; required exactly for corrected claims.
    cites : tuple of str
        Citation keys of the sources used.
    book_sections : tuple of str
        Labels (``sec-...``, keys of :data:`BOOK_SECTIONS`) of the sections that treat it, each in
        one of :attr:`chapters`; a chapter with none of them is linked as a whole.
    """

    id: str
    kind: str
    paraphrase: str
    chapters: tuple[str, ...]
    expected: str
    check: Callable[[], CheckResult]
    correction: str = ""
    correction_check: Callable[[], CheckResult] | None = None
    cites: tuple[str, ...] = ()
    book_sections: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.section not in SECTIONS:
            raise ValueError(f"{self.id}: unknown essay section {self.section!r}")
        if self.kind not in KINDS:
            raise ValueError(f"{self.id}: kind must be one of {KINDS}")
        if self.expected not in VERDICTS:
            raise ValueError(f"{self.id}: expected verdict must be one of {VERDICTS}")
        if (self.expected == "corrected") != (self.correction_check is not None):
            raise ValueError(f"{self.id}: a correction check goes with 'corrected', only")
        if (self.kind == "unfinished") != (self.expected == "incomplete"):
            raise ValueError(f"{self.id}: 'unfinished' claims, and only they, are incomplete")
        if self.expected != "confirmed" and not self.correction:
            raise ValueError(f"{self.id}: state the correction or the completion")
        unknown = [c for c in self.chapters if c not in CHAPTERS]
        if unknown or not self.chapters:
            raise ValueError(f"{self.id}: unknown chapter labels {unknown}")
        unknown = [s for s in self.book_sections if s not in BOOK_SECTIONS]
        if unknown or len(set(self.book_sections)) < len(self.book_sections):
            raise ValueError(f"{self.id}: unknown or repeated section labels {unknown}")
        outside = [s for s in self.book_sections if BOOK_SECTIONS[s] not in self.chapters]
        if outside:
            raise ValueError(f"{self.id}: sections {outside} are in none of its chapters")
        if "|" in self.paraphrase + self.correction:
            raise ValueError(f"{self.id}: '|' would break the Markdown tables")

    @property
    def section(self) -> str:
        """The essay section number, e.g. ``"2.3.2"``."""
        return self.id.rsplit("-", 1)[0]

    @property
    def title(self) -> str:
        """The essay section's title."""
        return SECTIONS[self.section]

    @property
    def links(self) -> tuple[tuple[str, str | None], ...]:
        """Where the book treats the claim: ``(chapter, section)`` pairs in chapter order.

        A chapter with sections among :attr:`book_sections` gives one pair per section; a chapter
        with none gives ``(chapter, None)``, a link to the whole chapter.
        """
        pairs: list[tuple[str, str | None]] = []
        for chapter in self.chapters:
            inside = [s for s in self.book_sections if BOOK_SECTIONS[s] == chapter]
            if inside:
                pairs.extend((chapter, s) for s in inside)
            else:
                pairs.append((chapter, None))
        return tuple(pairs)


# --- the essay's formulas, as printed -----------------------------------------------------------

THETA = sp.Symbol("theta", real=True)
ALPHA, BETA, GAMMA = rs.essay_symbols()
I, J, K = rs.I, rs.J, rs.K  # noqa: E741 - the essay's names
_c, _s = sp.cos, sp.sin
_ct, _st = _c(THETA), _s(THETA)
_ca, _sa, _cb, _sb, _cg, _sg = (f(x) for x in (ALPHA, BETA, GAMMA) for f in (_c, _s))

#: §2.1: the object axes in the identity orientation.
ESSAY_BASIS = (sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1]))
#: §2.3.2: images of the axes under R_x(θ); the z image in both of the essay's forms.
ESSAY_RX_X = sp.Matrix([1, 0, 0])
ESSAY_RX_Y = sp.Matrix([0, _ct, _st])
ESSAY_RX_Z_SHIFTED = sp.Matrix(
    [0, sp.cos(THETA + sp.pi / 2, evaluate=False), sp.sin(THETA + sp.pi / 2, evaluate=False)]
)
ESSAY_RX_Z = sp.Matrix([0, -_st, _ct])
ESSAY_RX = sp.Matrix([[1, 0, 0], [0, _ct, -_st], [0, _st, _ct]])
ESSAY_RY = sp.Matrix([[_ct, 0, _st], [0, 1, 0], [-_st, 0, _ct]])
ESSAY_RZ = sp.Matrix([[_ct, -_st, 0], [_st, _ct, 0], [0, 0, 1]])
#: §2.3.3: the three factors as written, and the expanded product.
ESSAY_FACTORS = (
    sp.Matrix([[_cg, -_sg, 0], [_sg, _cg, 0], [0, 0, 1]]),
    sp.Matrix([[_cb, 0, _sb], [0, 1, 0], [-_sb, 0, _cb]]),
    sp.Matrix([[1, 0, 0], [0, _ca, -_sa], [0, _sa, _ca]]),
)
ESSAY_ZYX = sp.Matrix([
    [_cb * _cg, _sa * _sb * _cg - _ca * _sg, _ca * _sb * _cg + _sa * _sg],
    [_cb * _sg, _sa * _sb * _sg + _ca * _cg, _ca * _sb * _sg - _sa * _cg],
    [-_sb, _sa * _cb, _ca * _cb],
])  # fmt: skip
#: The essay's labels for its angles.
ESSAY_LABELS = {"alpha": "yaw", "beta": "pitch", "gamma": "roll"}
CORRECT_LABELS = {"alpha": "roll", "beta": "pitch", "gamma": "yaw"}
#: §2.4: the three lines of the reduction at β = π/2.
_C0, _S0 = sp.cos(sp.pi / 2, evaluate=False), sp.sin(sp.pi / 2, evaluate=False)
ESSAY_LOCK_1 = sp.Matrix([
    [_C0 * _cg, _sa * _S0 * _cg - _ca * _sg, _ca * _S0 * _cg + _sa * _sg],
    [_C0 * _sg, _sa * _S0 * _sg + _ca * _cg, _ca * _S0 * _sg - _sa * _cg],
    [-_S0, _sa * _C0, _ca * _C0],
])  # fmt: skip
ESSAY_LOCK_2 = sp.Matrix([
    [0, _sa * _cg - _ca * _sg, _ca * _cg + _sa * _sg],
    [0, _sa * _sg + _ca * _cg, _ca * _sg - _sa * _cg],
    [-1, 0, 0],
])  # fmt: skip
ESSAY_LOCK_3 = sp.Matrix([
    [0, _s(ALPHA - GAMMA), _c(ALPHA - GAMMA)],
    [0, _c(ALPHA - GAMMA), -_s(ALPHA - GAMMA)],
    [-1, 0, 0],
])  # fmt: skip
#: §3.3.2, Table 1 as printed (row = left factor).
ESSAY_TABLE = sp.Matrix([[-1, -K, J], [K, -1, -I], [-J, I, -1]])
#: §3.3.2, the two-column derivation, split into its six derivations (line, line, step).
ESSAY_DERIVATIONS = {
    "ij = k": [
        (I * J * K, K**2, ("given",)),
        (I * J * K**2, K**2 * K, ("right", K)),
        (I * J * (-1), (-1) * K, ("rewrite",)),
        (I * J, K, ("negate",)),
    ],
    "jk = i": [
        (I * J * K, I**2, ("given",)),
        (I**2 * J * K, I * I**2, ("left", I)),
        ((-1) * J * K, I * (-1), ("rewrite",)),
        (J * K, I, ("negate",)),
    ],
    "ji = −k": [
        (I, J * K, ("earlier",)),
        (J * I, J**2 * K, ("left", J)),
        (J * I, -K, ("rewrite",)),
    ],
    "kj = −i": [
        (K, I * J, ("earlier",)),
        (K * J, I * J**2, ("right", J)),
        (K * J, -I, ("rewrite",)),
    ],
    "ki = j": [
        (I * J, K, ("earlier",)),
        (K * I * J, K**2, ("left", K)),
        (K * I * J**2, K**2 * J, ("right", J)),
        (K * I * (-1), (-1) * J, ("rewrite",)),
        (K * I, J, ("negate",)),
    ],
    "ik = −j": [
        (K, I * J, ("earlier",)),
        (I * K, I**2 * J, ("left", I)),
        (I * K, -J, ("rewrite",)),
    ],
}
#: What each derivation may quote from earlier ones (the order of the essay's columns).
_EARLIER = {
    "ij = k": [],
    "jk = i": [],
    "ji = −k": [(J * K, I)],
    "kj = −i": [(I * J, K)],
    "ki = j": [(I * J, K)],
    "ik = −j": [(I * J, K)],
}
#: §3.4.1, the product of two general quaternions.
A1, B1, C1, D1, A2, B2, C2, D2 = sp.symbols("a_1 b_1 c_1 d_1 a_2 b_2 c_2 d_2", real=True)
ESSAY_EXPANSION = (
    A1 * A2 + A1 * B2 * I + A1 * C2 * J + A1 * D2 * K
    + B1 * A2 * I + B1 * B2 * I**2 + B1 * C2 * I * J + B1 * D2 * I * K
    + C1 * A2 * J + C1 * B2 * J * I + C1 * C2 * J**2 + C1 * D2 * J * K
    + D1 * A2 * K + D1 * B2 * K * I + D1 * C2 * K * J + D1 * D2 * K**2
)  # fmt: skip
ESSAY_PRODUCT = sp.Matrix([
    A1 * A2 - B1 * B2 - C1 * C2 - D1 * D2,
    A1 * B2 + B1 * A2 + C1 * D2 - D1 * C2,
    A1 * C2 - B1 * D2 + C1 * A2 + D1 * B2,
    A1 * D2 + B1 * C2 - C1 * B2 + D1 * A2,
])  # fmt: skip
#: §3.4.2 to §3.4.4, for q = a + bi + cj + dk.
A, B, C, D = sp.symbols("a b c d", real=True)
ESSAY_CONJUGATE = sp.Matrix([A, -B, -C, -D])
ESSAY_QQSTAR_1 = (
    A**2 - A * B * I - A * C * J - A * D * K
    + B * I * A - (B * I) ** 2 - B * I * C * J - B * I * D * K
    + C * J * A - C * J * B * I - (C * J) ** 2 - C * J * D * K
    + D * K * A - D * K * B * I - D * K * C * J - (D * K) ** 2
)  # fmt: skip
ESSAY_QQSTAR_2 = (
    A**2 - A * B * I - A * C * J - A * D * K
    + A * B * I - B**2 * I**2 - B * C * I * J - B * D * I * K
    + A * C * J - B * C * J * I - C**2 * J**2 - C * D * J * K
    + A * D * K - B * D * K * I - C * D * K * J - D**2 * K**2
)  # fmt: skip
ESSAY_QQSTAR_3 = (
    A**2 - A * B * I - A * C * J - A * D * K
    + A * B * I + B**2 - B * C * K + B * D * J
    + A * C * J + B * C * K + C**2 - C * D * I
    + A * D * K - B * D * J + C * D * I + D**2
)  # fmt: skip
ESSAY_QQSTAR = A**2 + B**2 + C**2 + D**2
ESSAY_INVERSE = ESSAY_CONJUGATE / (A**2 + B**2 + C**2 + D**2)
#: §3.5, q p, its named components, q p q* and the real-part computation.
AQ, BQ, CQ, DQ = sp.symbols("a_q b_q c_q d_q", real=True)
AP, BP, CP, DP = sp.symbols("a_p b_p c_p d_p", real=True)
AQP, BQP, CQP, DQP = sp.symbols("a_qp b_qp c_qp d_qp", real=True)
ESSAY_QP = sp.Matrix([
    AQ * AP - BQ * BP - CQ * CP - DQ * DP,
    AQ * BP + BQ * AP + CQ * DP - DQ * CP,
    AQ * CP - BQ * DP + CQ * AP + DQ * BP,
    AQ * DP + BQ * CP - CQ * BP + DQ * AP,
])  # fmt: skip
ESSAY_QPQSTAR = sp.Matrix([
    AQP * AQ + BQP * BQ + CQP * CQ + DQP * DQ,
    -AQP * BQ + BQP * AQ - CQP * DQ + DQP * CQ,
    -AQP * CQ + BQP * DQ + CQP * AQ - DQP * BQ,
    -AQP * DQ - BQP * CQ + CQP * BQ + DQP * AQ,
])  # fmt: skip
ESSAY_REAL_PART = [
    ESSAY_QPQSTAR[0].subs(dict(zip((AQP, BQP, CQP, DQP), ESSAY_QP, strict=True))),
    AQ * (AQ * AP - BQ * BP - CQ * CP - DQ * DP)
    + BQ * (AQ * BP + BQ * AP + CQ * DP - DQ * CP)
    + CQ * (AQ * CP - BQ * DP + CQ * AP + DQ * BP)
    + DQ * (AQ * DP + BQ * CP - CQ * BP + DQ * AP),
    AQ**2 * AP - AQ * BQ * BP - AQ * CQ * CP - AQ * DQ * DP
    + BQ * AQ * BP + BQ**2 * AP + BQ * CQ * DP - BQ * DQ * CP
    + CQ * AQ * CP - CQ * BQ * DP + CQ**2 * AP + CQ * DQ * BP
    + DQ * AQ * DP + DQ * BQ * CP - DQ * CQ * BP + DQ**2 * AP,
    AQ**2 * AP + BQ**2 * AP + CQ**2 * AP + DQ**2 * AP,
    AP * (AQ**2 + BQ**2 + CQ**2 + DQ**2),
    AP,
    sp.Integer(0),
]  # fmt: skip
#: The essay's list of "main methods", and the representations its own sections use.
ESSAY_METHODS = ("Euler angles", "rotation matrices", "quaternions")
ESSAY_SECTION_TOPICS = ("Rotation matrices", "Euler angles", "Axis-angle", "Quaternions")


# --- helpers ------------------------------------------------------------------------------------

_REGISTRY: list[Claim] = []


def _add(
    id: str,
    kind: str,
    paraphrase: str,
    treated_in: str | tuple[str, ...],
    check: Callable[[], CheckResult],
    expected: str = "confirmed",
    correction: str = "",
    correction_check: Callable[[], CheckResult] | None = None,
    cites: tuple[str, ...] = (),
) -> None:
    # ``treated_in``: section labels (``sec-...``) where a section treats the claim, chapter
    # labels (``ch-...``) where only the chapter as a whole does; the chapters follow.
    labels = (treated_in,) if isinstance(treated_in, str) else treated_in
    sections = tuple(label for label in labels if label in BOOK_SECTIONS)
    chapters = tuple(dict.fromkeys(BOOK_SECTIONS.get(label, label) for label in labels))
    _REGISTRY.append(
        Claim(id, kind, paraphrase, chapters, expected, check, correction, correction_check, cites,
              sections)
    )


def _q(name: str) -> sp.Matrix:
    return sp.Matrix(sp.symbols(f"a_{name} b_{name} c_{name} d_{name}", real=True))


def _methods_listed() -> CheckResult:
    missing = [t for t in ESSAY_SECTION_TOPICS if t.lower() not in (m.lower() for m in
                                                                   ESSAY_METHODS)]
    return CheckResult(not missing, f"the essay's own §3.1 treats {missing[0]}, not among its "
                       f"three" if missing else "all listed", ck.SOURCE)


def _derivation(name: str) -> Callable[[], CheckResult]:
    return lambda: ck.derivation_steps(ESSAY_DERIVATIONS[name], _EARLIER[name])


def _gimbal_spelling(word: str) -> CheckResult:
    res = ck.bib_says("hoag1963", "title", word)
    return CheckResult(res.passed, res.evidence, ck.SOURCE)


# --- 0 and 1: title, introduction, objects, transformations -------------------------------------

_add("0-a", "unfinished",
     "The title asks how far quaternions can take over from rotation matrices and Euler angles; "
     "the essay stops before it answers.",
     ("sec-verdict-answer", "ch-comparison"),
     ck.representations_interconvert, "incomplete",
     "The book answers the question in its verdict chapter, from measurements built on the fact "
     "that the three representations convert into one another.")
_add("1-a", "fact",
     "Films (computer-generated imagery) and video games (real-time rendering) make heavy use of "
     "3D computer graphics.",
     "ch-objects", lambda: ck.source(("foley1996",), "standard account of 3D graphics"),
     cites=("foley1996",))
_add("1-b", "fact",
     "Scientific simulation in aerodynamics, astrophysics, weather forecasting and computational "
     "chemistry works in three-dimensional space, so it needs a rigorous way to represent and "
     "move 3D objects.",
     "ch-objects",
     lambda: ck.source(("audit_slotnick2014", "audit_springel2005", "audit_bauer2015",
                        "audit_karplus2002"), "each field's 3D simulation practice"),
     cites=("audit_slotnick2014", "audit_springel2005", "audit_bauer2015", "audit_karplus2002"))
_add("1.1-a", "fact",
     "Simulating every atom of an object is impractical; the essay puts the count at billions "
     "of atoms.",
     "ch-objects", lambda: ck.atom_estimate(1e9, 1e12), "corrected",
     "The conclusion stands, but the count is off by many orders of magnitude: a half-kilogram "
     "object holds about $10^{25}$ atoms, not billions.",
     lambda: ck.atom_estimate(1e24, 1e26), cites=("audit_bipm2019",))
_add("1.1-b", "definition",
     "A scene is split into separate 3D models (the teapot, the table) so that each can be "
     "moved on its own.",
     "ch-objects", lambda: ck.source(("foley1996",), "models as separate objects in a scene"),
     cites=("foley1996",))
_add("1.1.1-a", "definition",
     "An object's shape is described by points on its surface, the vertices.",
     "sec-objects-vertices",
     lambda: ck.source(("botsch2010",), "surface meshes sample the surface"),
     cites=("botsch2010",))
_add("1.1.1-b", "fact",
     "Vertices are best placed where the shape changes most, such as corners and edges.",
     "sec-objects-vertices",
     lambda: ck.source(("botsch2010",), "feature- and curvature-adapted sampling"),
     cites=("botsch2010",))
_add("1.1.1-c", "fact",
     "More vertices give a more detailed model.",
     "sec-objects-detail", ck.detail_increases)
_add("1.1.2-a", "definition",
     "An edge is a straight line joining three vertices; the edges form the wireframe.",
     "sec-objects-edges-faces", lambda: ck.edge_endpoints(3), "corrected",
     "An edge is a straight segment between *two* vertices; the wireframe is the set of edges.",
     lambda: ck.edge_endpoints(2))
_add("1.1.2-b", "definition",
     "A face is a flat piece of plane bounded by three edges and three vertices.",
     "sec-objects-edges-faces", lambda: ck.face_sides(True), "corrected",
     "A face is a flat polygon with three *or more* corners and as many edges: the cube's faces "
     "are squares. Triangles are the common special case; any convex face splits into $n - 2$ "
     "of them.",
     lambda: ck.face_sides(False))
_add("1.1.2-c", "fact",
     "To approximate an intricate shape, the faces needed grow in proportion to the precision "
     "wanted.",
     "sec-objects-detail", ck.precision_proportional,
     correction="Holds for smooth curved surfaces when precision means $1/\\varepsilon$ for the "
     "largest error $\\varepsilon$: the error falls as $1/F$. Measured in decimal digits, each "
     "extra digit costs ten times the faces; flat-faced objects need only a fixed number.")
_add("1.1.2-d", "fact",
     "Nearly any object can be approximated by finitely many vertices, edges and faces.",
     "sec-objects-detail", ck.finite_approximation)
_add("1.2-a", "fact",
     "Objects move, turn and deform over time, and a simulation must apply the same "
     "transformations to its models.",
     "ch-transformations", lambda: ck.source(("foley1996",), "geometric transformations"),
     cites=("foley1996",))
_add("1.2-b", "fact",
     "Transforming a whole object amounts to transforming each of its vertices.",
     "sec-transformations-vertices", lambda: ck.vertices_suffice(False), "corrected",
     "True for affine maps (translations, scalings, rotations, shears), which keep straight "
     "edges straight and midpoints midpoints; a bending map moves the edges' interior points "
     "off the segments between the moved vertices.",
     lambda: ck.vertices_suffice(True))
_add("1.2.1-a", "definition",
     "A translation shifts the object by a vector, e.g. $(1, 2, 3)$ moves it 1, 2 and 3 units "
     "along x, y and z; adding the vector to every vertex does it, and the shape is kept.",
     "sec-transformations-translation", ck.translation_moves)
_add("1.2.2-a", "definition",
     "Scaling stretches each axis by its own factor; a factor 2 along x makes the object twice "
     "as wide.",
     "sec-transformations-scale", ck.scale_width)
_add("1.2.2-b", "fact",
     "Scaling is carried out by multiplying each vertex's coordinates by the factors.",
     "sec-transformations-scale", lambda: ck.scaling_keeps_place(False), "corrected",
     "Multiplying the coordinates scales about the *origin*, so an object away from the origin "
     "also moves; to scale it in place use $\\mathbf{c} + s(\\mathbf{p} - \\mathbf{c})$ about "
     "its centre $\\mathbf{c}$.",
     lambda: ck.scaling_keeps_place(True))
_add("1.2.2-c", "fact",
     "A uniform scale enlarges or shrinks an object and keeps its proportions.",
     "sec-transformations-scale", ck.uniform_scale_proportions)
_add("1.2.3-a", "definition",
     "A rotation moves the vertices so that the object turns while its shape stays the same.",
     ("sec-transformations-rotation", "sec-matrices-so3"), lambda: ck.shape_preserving_maps(False),
     "corrected",
     "Keeping the shape (all distances) is not enough: a mirror keeps it too. A rotation keeps "
     "distances *and* handedness, $R^{\\mathsf T}R = I$ with $\\det R = +1$.",
     lambda: ck.shape_preserving_maps(True))
_add("1.2.3-b", "fact",
     "A rotation needs a centre: the origin, the centre of mass or any other point.",
     "sec-transformations-pivot", ck.rotation_centres)
_add("1.2.3-c", "history",
     "Among those who defined rotation in three dimensions was 'Leonard' Euler.",
     "sec-euler-sequences", lambda: ck.bib_says("euler1776", "author", "Leonard"), "corrected",
     "His name is Leonhard Euler; his 1776 paper on the motion of rigid bodies is cited in the "
     "book.",
     lambda: ck.bib_says("euler1776", "author", "Leonhard"), cites=("euler1776",))
_add("1.2.3-d", "history",
     "Euler, Hamilton and Rodrigues each contributed a way of describing rotations.",
     ("sec-axis-euler-theorem", "sec-axis-rodrigues", "sec-quat-standard-form"),
     lambda: ck.source(("euler1776", "rodrigues1840", "hamilton1844"),
                       "rigid motions 1776, rotation formula 1840, quaternions 1844"),
     cites=("euler1776", "rodrigues1840", "hamilton1844"))
_add("1.2.3-e", "fact",
     "There are three main ways to describe a 3D rotation: Euler angles, rotation matrices and "
     "quaternions.",
     ("sec-axis-rotation-vector", "sec-comparison-storage"), _methods_listed, "corrected",
     "At least a fourth is in common use, and the essay's own §3.1 introduces it: the axis-angle "
     "pair or rotation vector (Rodrigues and Gibbs parameters are further ones).",
     lambda: ck.both(ck.source(("shuster1993", "diebel2006"), "surveys list rotation vectors "
                               "and more"), ck.rotation_vector_round_trip(), method=ck.SOURCE),
     cites=("shuster1993", "diebel2006"))
_add("1.2.3-f", "unfinished",
     "The essay sets out to compare these representations and judge how useful quaternions are "
     "in graphics and simulation, but never reaches the comparison.",
     ("ch-comparison", "sec-verdict-answer"), ck.composition_costs, "incomplete",
     "The comparison chapter measures the representations side by side (costs, accuracy, "
     "interpolation) and the verdict chapter draws the conclusions.")

# --- 2: rotation matrices and Euler angles ------------------------------------------------------

_add("2.1-a", "fact",
     "Every transformation of an object is recorded by the final positions of the object's "
     "three axes.",
     ("sec-transformations-homogeneous", "sec-matrices-rotating-points"),
     lambda: ck.axis_images_determine(True),
     "corrected",
     "Only linear maps (rotations, scalings, shears) are fixed by the images of the axes; a "
     "translation leaves every axis direction unchanged and needs a fourth, homogeneous column.",
     lambda: ck.axis_images_determine(False))
_add("2.1-b", "fact",
     "Each transformed axis direction is a unit vector.",
     "sec-matrices-so3", ck.rotation_columns_unit,
     correction="True of rotations, whose columns are orthonormal; a scaling changes the "
     "lengths.")
_add("2.1-c", "definition",
     "World axes belong to the scene; object axes belong to the object, may be turned relative "
     "to the world, and that difference is what a transformation records.",
     "sec-matrices-world-object-axes",
     lambda: ck.source(("foley1996",), "world and object coordinates"),
     cites=("foley1996",))
_add("2.1-d", "equation",
     "In the identity orientation the axes are $(1,0,0)$, $(0,1,0)$, $(0,0,1)$: mutually "
     "perpendicular and coinciding with the world's.",
     "sec-matrices-world-object-axes", lambda: ck.identity_axes(ESSAY_BASIS))
_add("2.2-a", "equation",
     "A point is rotated by scaling each rotated object axis by the matching coordinate and "
     "adding the three vectors.",
     "sec-matrices-rotating-points", ck.column_combination_numeric)
_add("2.2.1-a", "equation",
     "With the axes as the columns of $M$, the rotated point is $M\\mathbf{p} = M_1 p_x + M_2 p_y "
     "+ M_3 p_z$, the same as the sum above.",
     "sec-matrices-rotating-points", ck.column_combination_identity)
_add("2.2.1-b", "equation",
     "The untransformed axes, written as a matrix, give the identity $I$.",
     "sec-matrices-rotating-points", ck.identity_matrix_check)
_add("2.3.1-a", "fact",
     "Aircraft and ships display yaw, pitch and roll on their instruments so the crew can judge "
     "the attitude of the vehicle.",
     ("ch-euler-angles", "sec-comparison-practice"),
     lambda: ck.source(("kuipers1999",), "the aerospace yaw-pitch-roll sequence"),
     cites=("kuipers1999",))
_add("2.3.1-b", "definition",
     "Euler angles (yaw, pitch, roll relative to a reference frame) form a vector in 3D.",
     "sec-euler-not-vector", lambda: ck.euler_angles_add(True), "corrected",
     "Euler angles are three coordinates of a rotation, not a vector: they do not add like "
     "vectors. Rotations compose by multiplying their matrices (or quaternions), and the angles "
     "of the product are not the sums.",
     lambda: ck.euler_angles_add(False))
_add("2.3.1-c", "fact",
     "The angles are measured from a reference frame: the Earth's surface for aircraft, stars "
     "or other celestial objects in space.",
     ("sec-euler-aircraft", "sec-gimbal-apollo"),
     lambda: ck.source(("hoag1963", "alsj_gimbal"), "Apollo's platform held an inertial, "
                       "star-aligned frame"), cites=("hoag1963", "alsj_gimbal"),
     correction="In space the reference is an inertial frame fixed relative to the stars, "
     "found by star sightings.")
_add("2.3.2-a", "equation",
     "Under $R_x(\\theta)$ the x axis does not move: the first column is $(1, 0, 0)$.",
     "sec-matrices-elementary",
     lambda: ck.matrix_identity(ESSAY_RX_X, rs.basis_images("x")[0], "components",
                                against="derived image of x"))
_add("2.3.2-b", "equation",
     "The y axis moves on the unit circle of the y-z plane to $(0, \\cos\\theta, \\sin\\theta)$.",
     "sec-matrices-elementary",
     lambda: ck.matrix_identity(ESSAY_RX_Y, rs.basis_images("x")[1], "components",
                                against="derived image of y"))
_add("2.3.2-c", "equation",
     "The z axis starts a quarter turn further round: $(0, \\cos(\\theta + \\pi/2), "
     "\\sin(\\theta + \\pi/2)) = (0, -\\sin\\theta, \\cos\\theta)$.",
     "sec-matrices-elementary",
     lambda: ck.both(ck.matrix_identity(ESSAY_RX_Z_SHIFTED, rs.basis_images("x")[2],
                                        "components", against="derived image of z"),
                     ck.matrix_identity(ESSAY_RX_Z, ESSAY_RX_Z_SHIFTED, "components",
                                        against="the shifted form")))
_add("2.3.2-d", "equation",
     "Assembling the three columns gives the matrix $R_x(\\theta)$.",
     "sec-matrices-elementary",
     lambda: ck.both(ck.matrix_identity(ESSAY_RX, rs.elementary_matrix("x"),
                                        against="rs.elementary_matrix"),
                     ck.numeric_agreement(ESSAY_RX, (THETA,),
                                          lambda x: _np_elementary("x", x), seed=1,
                                          what="random angles vs rt.elementary_matrix"),
                     method=ck.SYMPY))
_add("2.3.2-e", "equation",
     "The same construction about y gives the matrix $R_y(\\theta)$.",
     "sec-matrices-elementary",
     lambda: ck.both(ck.matrix_identity(ESSAY_RY, rs.elementary_matrix("y"),
                                        against="rs.elementary_matrix"),
                     ck.numeric_agreement(ESSAY_RY, (THETA,),
                                          lambda x: _np_elementary("y", x), seed=2,
                                          what="random angles vs rt.elementary_matrix"),
                     method=ck.SYMPY))
_add("2.3.2-f", "equation",
     "The same construction about z gives the matrix $R_z(\\theta)$.",
     "sec-matrices-elementary",
     lambda: ck.both(ck.matrix_identity(ESSAY_RZ, rs.elementary_matrix("z"),
                                        against="rs.elementary_matrix"),
                     ck.numeric_agreement(ESSAY_RZ, (THETA,),
                                          lambda x: _np_elementary("z", x), seed=3,
                                          what="random angles vs rt.elementary_matrix"),
                     method=ck.SYMPY))
_add("2.3.2-g", "fact",
     "For y and z the construction is the same except for the plane of rotation, spanned by "
     "the two remaining axes.",

     "sec-matrices-elementary", lambda: ck.plane_order_construction(ESSAY_RY, THETA),
     correction="The plane must be taken in cyclic order, (z, x) for $R_y$; in the order (x, z) "
     "the recipe gives $R_y(-\\theta)$. The essay's $R_y$ is the right one.")
_add("2.3.3-a", "definition",
     "In $R(\\alpha, \\beta, \\gamma) = R_z(\\gamma) R_y(\\beta) R_x(\\alpha)$ the angles "
     "$\\alpha$, $\\beta$, $\\gamma$ are yaw, pitch and roll.",
     ("sec-euler-zyx", "sec-conv-euler"),
     lambda: ck.angle_axes(rs.essay_zyx_matrix(), ESSAY_LABELS), "corrected",
     "$\\alpha$ turns about x and is the roll, $\\gamma$ turns about z and is the yaw; "
     "$\\beta$ (about y) is the pitch. The book writes $R_z(\\text{yaw}) R_y(\\text{pitch}) "
     "R_x(\\text{roll})$.",
     lambda: ck.angle_axes(rs.essay_zyx_matrix(), CORRECT_LABELS))
_add("2.3.3-b", "equation",
     "The three factor matrices of that product are $R_z(\\gamma)$, $R_y(\\beta)$ and "
     "$R_x(\\alpha)$ as derived above.",
     "sec-euler-elementary",
     lambda: ck.both(*(ck.matrix_identity(m, rs.elementary_matrix(a, t), against=f"R_{a}")
                       for m, a, t in zip(ESSAY_FACTORS, "zyx", (GAMMA, BETA, ALPHA),
                                          strict=True))))
_add("2.3.3-c", "equation",
     "The expanded product $R_z(\\gamma) R_y(\\beta) R_x(\\alpha)$ (nine entries).",
     "sec-euler-zyx",
     lambda: ck.both(ck.matrix_identity(ESSAY_ZYX, sp.expand(ESSAY_FACTORS[0] * ESSAY_FACTORS[1]
                                                             * ESSAY_FACTORS[2]),
                                        against="product of its factors"),
                     ck.matrix_identity(ESSAY_ZYX, rs.essay_zyx_matrix(),
                                        against="rs.essay_zyx_matrix")))
_add("2.3.3-d", "fact",
     "Every rotation matrix can be built this way from three angles.",
     ("ch-euler-angles", "sec-gimbal-recovery"), ck.every_rotation_reached)
_add("2.3.3-e", "fact",
     "Matrix products do not commute, so turning about A then B can differ from B then A, and "
     "the order of the three factors matters.",
     ("sec-matrices-composition-order", "sec-euler-intrinsic-extrinsic"),
     ck.rotations_do_not_commute)
_add("2.3.3-f", "definition",
     "The order used throughout, z then y then x, is the Tait-Bryan sequence ZYX.",
     ("sec-euler-sequences", "sec-conv-euler"), lambda: ck.sequence_name(ESSAY_ZYX),
     correction="Right as intrinsic (body-axis) order; read as turns about the fixed world "
     "axes the same product applies x first, then y, then z (extrinsic xyz).")
_add("2.4-a", "equation",
     "Setting $\\beta = \\pi/2$ in the expanded matrix gives its first line.",
     "sec-gimbal-algebra",
     lambda: ck.matrix_identity(ESSAY_LOCK_1, rs.essay_zyx_matrix().subs(BETA, sp.pi / 2),
                                against="derived matrix at β = π/2"))
_add("2.4-b", "equation",
     "With $\\cos(\\pi/2) = 0$ and $\\sin(\\pi/2) = 1$ it becomes the second line.",
     "sec-gimbal-algebra", lambda: ck.matrix_identity(ESSAY_LOCK_2, ESSAY_LOCK_1,
                                                  against="first line"))
_add("2.4-c", "equation",
     "Angle-difference identities turn it into a matrix of $\\sin(\\alpha - \\gamma)$ and "
     "$\\cos(\\alpha - \\gamma)$ only.",
     "sec-gimbal-algebra",
     lambda: ck.both(ck.matrix_identity(ESSAY_LOCK_3, ESSAY_LOCK_2, against="second line"),
                     ck.matrix_identity(ESSAY_LOCK_3, rs.gimbal_lock_matrix(1)[0],
                                        against="rs.gimbal_lock_matrix")))
_add("2.4-d", "fact",
     "At this pitch, changing $\\alpha$ or $\\gamma$ turns the object about the world z axis, "
     "because the first column (the body x axis) is $(0, 0, -1)$.",
     "sec-gimbal-algebra", ck.lock_axes,
     correction="Confirmed with the sense made explicit: $\\alpha$ turns about $-z$, "
     "$\\gamma$ about $+z$, so only $\\alpha - \\gamma$ matters.")
_add("2.4-e", "fact",
     "The orientation loses a degree of freedom: through $\\alpha$ and $\\gamma$ only turns "
     "about the world z axis remain.",
     ("sec-gimbal-algebra", "sec-gimbal-jacobian"), ck.lock_dof)
_add("2.4-f", "fact",
     "The lock happens whenever a rotation by 90 degrees about an axis lines it up with another.",
     "sec-gimbal-middle", lambda: ck.lock_rank(True), "corrected",
     "Only the middle angle locks: the map loses rank exactly where $\\cos\\beta = 0$, at "
     "$\\beta = \\pm\\pi/2$; quarter turns in $\\alpha$ or $\\gamma$ are harmless.",
     lambda: ck.lock_rank(False))
_add("2.4-g", "fact",
     "Because of this flaw, Euler angles, intuitive as they are, are sometimes the wrong tool "
     "for rotations.",
     ("sec-gimbal-mechanical", "sec-comparison-singularities"), ck.lock_ambiguity)
_add("2.4-h", "unfinished",
     "A paragraph on gimbal lock in the Apollo 11 mission is only a placeholder.",
     "sec-gimbal-apollo",
     lambda: ck.source(("hoag1963", "alsj_gimbal", "apollo11_transcript"),
                       "Apollo's three-gimbal platform and the crew's warnings near lock"),
     "incomplete",
     "The gimbal-lock chapter tells the Apollo story from the design report, the Apollo Lunar "
     "Surface Journal and the mission transcript.",
     cites=("hoag1963", "alsj_gimbal", "apollo11_transcript"))
_add("2.4-i", "history",
     "The section title spells the device 'gimball'.",
     "ch-gimbal-lock", lambda: _gimbal_spelling("Gimball"), "corrected",
     "The word is *gimbal*, as in the Apollo design report's title.",
     lambda: _gimbal_spelling("Gimbal"), cites=("hoag1963",))
_add("2.5-a", "unfinished",
     "The section on interpolating between orientations is empty; its title names slerp, "
     "which is really the solution rather than the problem.",
     ("sec-interp-speed", "sec-slerp-constant-speed"), ck.slerp_uniform, "incomplete",
     "The book states the problem (interpolated Euler angles turn at uneven speed) and solves "
     "it with slerp.",
     cites=("shoemake1985",))

# --- 3: quaternions -----------------------------------------------------------------------------

_add("3.1-a", "unfinished",
     "The axis-angle section breaks off after its first half-sentence.",
     ("sec-axis-euler-theorem", "sec-axis-rodrigues"), ck.euler_rotation_theorem, "incomplete",
     "The axis-angle chapter supplies it: every rotation turns about one fixed axis (Euler's "
     "theorem), and Rodrigues' formula builds the matrix.",
     cites=("euler1776", "rodrigues1840"))
_add("3.2-a", "definition",
     "A quaternion $q = a + bi + cj + dk$ ($a, b, c, d$ real) has a real part and an imaginary "
     "part, like a complex number, and the quaternions generalise $\\mathbb{C}$ to four real "
     "dimensions.",
     "sec-quat-standard-form", ck.complex_subalgebra,
     correction="The extension gives up commutativity.")
_add("3.2-b", "history",
     "The symbol $\\mathbb{H}$ for the quaternions honours their inventor, the Irish "
     "mathematician W. R. Hamilton.",
     "sec-quat-standard-form",
     lambda: ck.source(("hamilton1844",), "Hamilton of Dublin published the quaternions in "
                       "1844; ℍ for them is the later, standard notation in his honour"),
     cites=("hamilton1844",))
_add("3.2-c", "equation",
     "The units obey $i^2 = j^2 = k^2 = ijk = -1$.",
     "sec-quat-standard-form", ck.hamilton_rules, cites=("hamilton1844",))
_add("3.2-d", "definition",
     "$i$, $j$, $k$ have no value of their own; they are defined only by how they multiply.",
     "sec-quat-standard-form", ck.relations_have_model,
     correction="A consistent choice: the relations are satisfied by concrete objects, e.g. "
     "$2\\times 2$ complex matrices, or the 4-tuples the book stores.")
_add("3.3.1-a", "equation",
     "Real numbers commute with $i$, $j$, $k$ and so with every quaternion.",
     "sec-quat-scalars", ck.real_scalars_commute)
_add("3.3.2-a", "equation",
     "From the defining relations: $ijk = k^2$, multiply on the right by $k$, hence $ij = k$.",
     "sec-quat-basis-products", _derivation("ij = k"))
_add("3.3.2-b", "equation",
     "From $ijk = i^2$, multiply on the left by $i$, hence $jk = i$.",
     "sec-quat-basis-products", _derivation("jk = i"))
_add("3.3.2-c", "equation",
     "From $i = jk$, multiply on the left by $j$: $ji = -k$.",
     "sec-quat-basis-products", _derivation("ji = −k"))
_add("3.3.2-d", "equation",
     "From $k = ij$, multiply on the right by $j$: $kj = -i$.",
     "sec-quat-basis-products", _derivation("kj = −i"))
_add("3.3.2-e", "equation",
     "From $ij = k$, multiply on the left by $k$ and on the right by $j$: $ki = j$.",
     "sec-quat-basis-products", _derivation("ki = j"))
_add("3.3.2-f", "equation",
     "From $k = ij$, multiply on the left by $i$: $ik = -j$.",
     "sec-quat-basis-products", _derivation("ik = −j"))
_add("3.3.2-g", "fact",
     "Quaternion multiplication is not commutative: $ij = k$ but $ji = -k$.",
     "sec-quat-noncommutative", ck.basis_anticommute)
_add("3.3.2-h", "table",
     "Table 1, the multiplication table of $i$, $j$, $k$.",
     "sec-quat-basis-products",
     lambda: ck.matrix_identity(ESSAY_TABLE, rs.multiplication_table(), "cells",
                                against="derived table"), "corrected",
     "The printed table is the transpose of the right one, and contradicts the essay's own "
     "derivation (row $i$, column $j$ must read $k$). Read row times column: "
     "$ij = k$, $jk = i$, $ki = j$, $ji = -k$, $kj = -i$, $ik = -j$.",
     lambda: ck.matrix_identity(ESSAY_TABLE.T, rs.multiplication_table(), "cells",
                                against="derived table (essay table transposed)"))
_add("3.3.3-a", "equation",
     "Quaternion multiplication is associative, $(q_1q_2)q_3 = q_1(q_2q_3)$.",
     "sec-quat-associativity", ck.associative_product)
_add("3.3.3-b", "equation",
     "Quaternion addition is associative.",
     "sec-quat-associativity", ck.associative_sum)
_add("3.3.3-c", "fact",
     "Associativity is what allows the distributive law to be used.",
     "sec-quat-associativity", lambda: ck.associativity_gives_distributivity(False), "corrected",
     "Distributivity is a separate property, not a consequence of associativity; the "
     "quaternion product has it because it is bilinear.",
     lambda: ck.associativity_gives_distributivity(True))
_add("3.4.1-a", "equation",
     "Multiplying out $q_1 q_2$ by the distributive law gives sixteen terms.",
     "sec-quat-product",
     lambda: ck.word_expansion(ESSAY_EXPANSION,
                               rs.unreduced_product((A1, B1, C1, D1), (A2, B2, C2, D2)), 16))
_add("3.4.1-b", "equation",
     "Applying the unit rules gives the four components of $q_1 q_2$.",
     "sec-quat-product",
     lambda: ck.both(ck.matrix_identity(ESSAY_PRODUCT, rs.multiply((A1, B1, C1, D1),
                                                                   (A2, B2, C2, D2)),
                                        "components", against="rs.multiply"),
                     ck.numeric_agreement(ESSAY_PRODUCT, (A1, B1, C1, D1, A2, B2, C2, D2),
                                          _np_product, seed=4, scale=2.0,
                                          what="random pairs vs rt.quaternion_multiply")))
_add("3.4.2-a", "definition",
     "The conjugate of $a + bi + cj + dk$ is $a - bi - cj - dk$.",
     "sec-quat-conjugate",
     lambda: ck.both(ck.matrix_identity(ESSAY_CONJUGATE, rs.conjugate((A, B, C, D)),
                                        "components", against="rs.conjugate"),
                     ck.numeric_agreement(ESSAY_CONJUGATE, (A, B, C, D), _np_conjugate, seed=5,
                                          what="random q vs rt.quaternion_conjugate")))
_add("3.4.3-a", "equation",
     "$q q^*$ multiplied out term by term (first line).",
     "sec-quat-conjugate",
     lambda: ck.word_expansion(ESSAY_QQSTAR_1,
                               rs.unreduced_product((A, B, C, D), (A, -B, -C, -D))))
_add("3.4.3-b", "equation",
     "The same with the real coefficients moved to the front (second line).",
     "sec-quat-conjugate", lambda: ck.word_expansion(ESSAY_QQSTAR_2, ESSAY_QQSTAR_1))
_add("3.4.3-c", "equation",
     "The same after applying the unit rules (third line).",
     "sec-quat-conjugate", lambda: ck.reduced_line(ESSAY_QQSTAR_3, ESSAY_QQSTAR_2))
_add("3.4.3-d", "equation",
     "Hence $q q^* = a^2 + b^2 + c^2 + d^2$, a real number.",
     "sec-quat-conjugate",
     lambda: ck.matrix_identity(sp.Matrix([ESSAY_QQSTAR, 0, 0, 0]),
                                rs.components(ESSAY_QQSTAR_3), "components",
                                against="third line collected"),
     correction="The essay leaves the cancelling pairs of the third line ($\\pm ab\\,i$, "
     "$\\pm bc\\,k$ and so on) to the reader.")

_add("3.4.4-a", "fact",
     "A quaternion has an inverse $q^{-1}$ with $q q^{-1} = 1$.",
     "sec-quat-conjugate", lambda: ck.inverse_exists(False), "corrected",
     "Every *nonzero* quaternion has one, and it works on both sides, $q^{-1}q = qq^{-1} = 1$; "
     "$0$ has none.",
     lambda: ck.inverse_exists(True))
_add("3.4.4-b", "equation",
     "$q^{-1} = q^*/(a^2 + b^2 + c^2 + d^2)$.",
     "sec-quat-conjugate",
     lambda: ck.both(ck.matrix_identity(ESSAY_INVERSE, rs.inverse((A, B, C, D)), "components",
                                        against="rs.inverse"),
                     ck.numeric_agreement(ESSAY_INVERSE, (A, B, C, D), _np_inverse, seed=6,
                                          what="random q vs rt.quaternion_inverse")))
_add("3.4.4-c", "equation",
     "It is found by writing $q^{-1} = 1/q$ and multiplying top and bottom by $q^*$.",
     "sec-quat-conjugate", ck.conjugate_commutes,
     correction="Informal, since division is one-sided in a non-commutative algebra; it is "
     "sound here because $qq^* = q^*q$ is real. The book verifies $q\\,q^*/\\lVert q\\rVert^2 = 1$ "
     "directly.")
_add("3.5-a", "fact",
     "A rotation quaternion times a pure quaternion is never pure again: the product always "
     "gains a nonzero real part.",
     "sec-rotq-one-product", lambda: ck.pure_product_real_part(True), "corrected",
     "Not always: the real part of $qp$ is $-\\mathbf{q}_v\\cdot\\mathbf{p}$, zero whenever the "
     "rotation axis is perpendicular to $\\mathbf{p}$.",
     lambda: ck.pure_product_real_part(False))
_add("3.5-b", "equation",
     "The components of $qp$.",
     "sec-rotq-one-product",
     lambda: ck.matrix_identity(ESSAY_QP, rs.multiply(_q("q"), _q("p")), "components",
                                against="rs.multiply"))
_add("3.5-c", "equation",
     "For $\\lVert q\\rVert = 1$, $q^{-1} = q^*$.",
     ("sec-rotq-pure", "sec-quat-unit-sphere"), ck.unit_inverse_is_conjugate)
_add("3.5-d", "equation",
     "The four components of $q p q^*$ in terms of those of $qp$.",
     "sec-rotq-pure",
     lambda: ck.matrix_identity(ESSAY_QPQSTAR, rs.multiply((AQP, BQP, CQP, DQP),
                                                           rs.conjugate(_q("q"))), "components",
                                against="rs.multiply with rs.conjugate"))
_add("3.5-e", "equation",
     "The real part of $q p q^*$ worked out step by step down to $a_p$, which is $0$ for pure $p$.",
     "sec-rotq-pure",
     lambda: ck.expression_chain(ESSAY_REAL_PART, {
         5: (AQ**2 + BQ**2 + CQ**2 + DQ**2 - 1,), 6: (AP,)}))
_add("3.5-f", "equation",
     "Hence $q p q^{-1}$ is pure when $\\lVert q\\rVert = 1$ and $p$ is pure.",
     "sec-rotq-pure", ck.real_part_any_q,
     correction="True, and more generally: the real part of $qpq^*$ is $a_p\\lVert q\\rVert^2$ "
     "for every $q$, so $qpq^{-1}$ is pure for every nonzero $q$.")
_add("3.5-g", "unfinished",
     "The essay ends before showing what the vector part of $q p q^{-1}$ is, i.e. that it is "
     "the rotated vector.",
     ("sec-rotq-half-angle", "sec-rotq-rodrigues"), ck.sandwich_rotates, "incomplete",
     "The chapter on rotating with quaternions shows that the vector part is $R(q)\\mathbf{p}$, "
     "a rotation by $\\theta$ about $\\mathbf{u}$ for $q = \\cos(\\theta/2) + "
     "\\sin(\\theta/2)\\mathbf{u}$.")


def _np_elementary(axis: str, x: np.ndarray) -> np.ndarray:
    return rt.elementary_matrix(axis, x[:, 0])


def _np_product(x: np.ndarray) -> np.ndarray:
    return rt.quaternion_multiply(x[:, :4], x[:, 4:])


def _np_conjugate(x: np.ndarray) -> np.ndarray:
    return rt.quaternion_conjugate(x)


def _np_inverse(x: np.ndarray) -> np.ndarray:
    return rt.quaternion_inverse(x)


#: The registry, in essay order.
CLAIMS: tuple[Claim, ...] = tuple(_REGISTRY)


def claim(claim_id: str) -> Claim:
    """The claim with this id.

    Parameters
    ----------
    claim_id : str
        E.g. ``"3.3.2-h"``.

    Returns
    -------
    Claim
    """
    for c in CLAIMS:
        if c.id == claim_id:
            return c
    raise KeyError(claim_id)
