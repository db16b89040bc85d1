"""The book's conventions, stated once, as data (the card, the package and CONTRIBUTING cite it).

Each :class:`Convention` is one row of the conventions card (``book/conventions.md``), whose
reference table is generated from :data:`CARD` (``python -m rotations.conventions`` rewrites it)
and checked row by row against the code by ``tests/test_conventions.py``. The constants below
are the same facts in a form code can use.

Importing this module imports only numpy.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "AIRCRAFT_BODY_AXES",
    "CANONICAL_SIGN",
    "CARD",
    "EULER_EXAMPLE",
    "QUATERNION_LAYOUT",
    "Convention",
    "card_table",
    "is_canonical",
    "write_card",
]

#: Components of a stored quaternion, in storage order (scalar first).
QUATERNION_LAYOUT = ("w", "x", "y", "z")

#: The canonical sign of ``±q``, as the compiled kernels (``rotations._kernels.canonical``) and
#: :func:`rotations.quaternion_canonical` implement it. :func:`is_canonical` is the same rule.
CANONICAL_SIGN = (
    "w > 0; or, when w = 0 (a half turn), w is +0.0 (never -0.0) and the first non-zero of "
    "x, y, z is positive"
)

#: The aircraft's body axes (``rotations.models.aircraft``): x forward, y left, z up.
AIRCRAFT_BODY_AXES = {
    "x": "forward, out of the nose",
    "y": "out of the left wing",
    "z": "up, along the fin",
}

#: Intrinsic ``"ZYX"`` with ``(yaw, pitch, roll)`` is ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``, and
#: equals extrinsic ``"xyz"`` with ``(roll, pitch, yaw)``.
EULER_EXAMPLE = ("ZYX", ("yaw", "pitch", "roll"), "xyz", ("roll", "pitch", "yaw"))


@dataclass(frozen=True)
class Convention:
    """One row of the conventions card."""

    key: str  #: short identifier, used by the tests that check the row
    topic: str  #: the card's first column
    statement: str  #: the card's second column (MyST Markdown, may span lines)


CARD: tuple[Convention, ...] = (
    Convention("axes", "Axes", r"Right-handed: $\mathbf{x} \times \mathbf{y} = \mathbf{z}$."),
    Convention(
        "angles", "Angles", "Radians everywhere in code; degrees only in prose, marked with °."
    ),
    Convention(
        "vectors",
        "Points and vectors",
        r"Column vectors $\mathbf{p} \in \mathbb{R}^3$; arrays of points have shape `(..., 3)`.",
    ),
    Convention(
        "active",
        "Active rotations",
        r"A rotation moves the points: $\mathbf{p}' = R\,\mathbf{p}$ (`R @ p`). A positive angle "
        "turns\ncounter-clockwise when the axis points at the viewer, so $R_z(\\pi/2)$ maps "
        r"$\mathbf{x}$ to" "\n" r"$\mathbf{y}$.",
    ),
    Convention(
        "composition",
        "Composition",
        "$R_2 R_1$ applies $R_1$ first. For quaternions $q_2 q_1$ likewise applies $q_1$ first.",
    ),
    Convention(
        "quaternions",
        "Quaternions",
        "Hamilton's product, $ij = k$, $i^2 = j^2 = k^2 = ijk = -1$. Stored scalar first,\n"
        "$q = (w, x, y, z) = w + xi + yj + zk$, arrays of shape `(..., 4)`. A unit quaternion "
        "rotates a\nvector by $\\mathbf{p} \\mapsto q\\,\\mathbf{p}\\,q^{-1}$.",
    ),
    Convention(
        "double-cover",
        "Double cover",
        "$q$ and $-q$ are the same rotation. Every conversion to a quaternion "
        "(`quaternion_from_*`)\nreturns the canonical representative: $w > 0$; or, for a half "
        "turn, where $w = 0$, $w$ is\nstored as `+0.0` (never `-0.0`) and the first non-zero of "
        "$x, y, z$ is positive\n(`quaternion_canonical` applies the same rule to any quaternion). "
        "\"$w \\ge 0$\" alone\nwould not decide a half turn: $q$ and $-q$ both have $w = 0$. "
        "Products and the other\nalgebraic operations keep the sign their formula gives, so their "
        "results need not be canonical.",
    ),
    Convention(
        "euler",
        "Euler angles",
        "A sequence is a three-letter string as in `scipy.spatial.transform.Rotation`:\n"
        "uppercase is intrinsic (about the moving body axes, `\"ZYX\"`), lowercase is extrinsic\n"
        "(about the fixed world axes, `\"xyz\"`); angles are listed in the order of the letters.\n"
        "Intrinsic `\"ZYX\"` with angles $(\\psi, \\theta, \\phi)$ is "
        "$R_z(\\psi) R_y(\\theta) R_x(\\phi)$:\nyaw $\\psi$, pitch $\\theta$, roll $\\phi$, and "
        "equals extrinsic `\"xyz\"` with $(\\phi, \\theta, \\psi)$.",
    ),
    Convention(
        "aircraft",
        "Aircraft body axes",
        "The aircraft (`rotations.models.aircraft`): $\\mathbf{x}$ forward, out of the nose;\n"
        "$\\mathbf{y}$ out of the left wing; $\\mathbf{z}$ up, along the fin. Yaw turns about "
        "$\\mathbf{z}$,\npitch about $\\mathbf{y}$, roll about $\\mathbf{x}$.",
    ),
    Convention(
        "matrices",
        "Matrices",
        "Shape `(..., 3, 3)`; the columns of $R$ are the images of the basis vectors.",
    ),
)

#: First line of the card's generated part (a MyST comment, not rendered).
BEGIN = "% BEGIN generated by rotations.conventions (python -m rotations.conventions); do not edit"
#: Last line of the card's generated part.
END = "% END generated by rotations.conventions"


def card_table() -> str:
    """The card's reference table, a MyST ``list-table`` generated from :data:`CARD`.

    Returns
    -------
    str
        The table between the :data:`BEGIN` and :data:`END` markers, markers included.
    """
    rows = ["```{list-table}", ":header-rows: 1", ":widths: 25 75", "", "* - Topic",
            "  - Convention in this book"]  # fmt: skip
    for c in CARD:
        lines = c.statement.split("\n")
        rows += [f"* - {c.topic}", f"  - {lines[0]}", *(f"    {ln}" for ln in lines[1:])]
    return "\n".join([BEGIN, *rows, "```", END])


def write_card(path: Path) -> bool:
    """Replace the generated part of the card at ``path``; True if the file changed.

    Raises
    ------
    ValueError
        If the card has not exactly one pair of :data:`BEGIN` / :data:`END` markers.
    """
    text = path.read_text(encoding="utf-8")
    pattern = re.compile(re.escape(BEGIN) + r".*?" + re.escape(END), re.S)
    if len(pattern.findall(text)) != 1:
        raise ValueError(f"{path} must hold one generated part between {BEGIN!r} and {END!r}")
    new = pattern.sub(lambda _: card_table(), text)
    if new != text:
        path.write_text(new, encoding="utf-8")
    return new != text


def is_canonical(q: ArrayLike) -> NDArray[np.bool_]:
    """Whether each quaternion follows :data:`CANONICAL_SIGN`.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Scalar-first quaternions ``(w, x, y, z)``.

    Returns
    -------
    ndarray of bool, shape (...)

    Examples
    --------
    >>> from rotations.conventions import is_canonical
    >>> is_canonical([[0.5, -0.5, 0.5, 0.5], [0.0, 0.0, 1.0, 0.0], [-0.0, 1.0, 0.0, 0.0]])
    array([ True,  True, False])
    """
    a = np.asarray(q, dtype=np.float64)
    w, v = a[..., 0], a[..., 1:]
    nonzero = v != 0
    first = np.take_along_axis(v, np.argmax(nonzero, axis=-1)[..., None], axis=-1)[..., 0]
    half_turn = (w == 0) & ~np.signbit(w) & nonzero.any(axis=-1) & (first > 0)
    return np.asarray((w > 0) | half_turn)


if __name__ == "__main__":  # pragma: no cover - the card's generator
    card = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("book/conventions.md")
    print(f"{card}: {'rewritten' if write_card(card) else 'already up to date'}")
