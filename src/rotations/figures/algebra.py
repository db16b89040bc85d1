"""Display helpers and figures for the chapter on quaternion algebra.

Convention: Hamilton quaternions (``ij = k``) stored scalar first ``(w, x, y, z)``; in a
multiplication table the row is the left factor and the column the right factor.

The figure shows unit quaternions, the 3-sphere S³ in R⁴, by stereographic projection from
the point ``-1``: ``(w, x, y, z) -> (x, y, z) / (1 + w)``, which sends ``1`` to the origin, the
pure unit quaternions (``w = 0``) to the unit sphere and ``-1`` to infinity. It maps circles
on S³ to circles (or lines, for circles through ``-1``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from .. import quaternion_multiply
from ..symbolic import Derivation
from ._style import new_figure, style_axes_3d

LETTERS = ("i", "j", "k")


def table_latex(table: sp.MatrixBase) -> str:
    """A 3x3 table of products of i, j, k as a LaTeX array (row = left factor).

    Parameters
    ----------
    table : sympy.Matrix
        Entry ``[r, c]`` is the product of letter ``r`` and letter ``c``.

    Returns
    -------
    str
        ``\\begin{array}...\\end{array}`` with a header row and column.
    """
    rows = [r"\times & " + " & ".join(LETTERS)]
    for r, letter in enumerate(LETTERS):
        rows.append(letter + " & " + " & ".join(sp.latex(table[r, c]) for c in range(3)))
    return (
        r"\begin{array}{c|ccc}" + rows[0] + r"\\ \hline " + r"\\ ".join(rows[1:]) + r"\end{array}"
    )


def derivation_latex(derivation: Derivation) -> str:
    """The steps of one derived product as a LaTeX ``aligned`` block with the reasons.

    Parameters
    ----------
    derivation : rotations.symbolic.Derivation
        One entry of :func:`rotations.symbolic.derive_basis_products`.

    Returns
    -------
    str
        One line per step, ``lhs &= rhs && \\text{(reason)}``.
    """
    lines = []
    for step in derivation.steps:
        equation, _, reason = step.partition("   (")
        lhs, _, rhs = equation.partition(" = ")
        reason = reason.rstrip(")")
        if reason.startswith("use "):
            why = r"\text{using }" + reason[4:]
        elif "multiply by " in reason:
            head, _, letter = reason.rpartition(" ")
            why = rf"\text{{{head} }}{letter}"
        else:
            why = rf"\text{{{reason or 'hence'}}}"
        lines.append(f"{lhs.strip()} &= {rhs.strip()} && {why}")
    return r"\begin{aligned}" + r"\\ ".join(lines) + r"\end{aligned}"


def expansion_latex(expr: sp.Expr, left: Any, lhs: str = "pq") -> str:
    """A sum of products as an ``aligned`` block, one line per component of the left factor.

    Parameters
    ----------
    expr : sympy.Expr
        E.g. :func:`rotations.symbolic.unreduced_product`.
    left : sequence of sympy.Symbol
        The left factor's components; the terms containing each make one line.
    lhs : str
        LaTeX of the left-hand side.

    Returns
    -------
    str
        ``\\begin{aligned} lhs &= ... \\\\ &\\quad + ... \\end{aligned}``.
    """
    terms = sp.Add.make_args(sp.expand(expr))
    rows = [sp.latex(sp.Add(*[t for t in terms if t.has(s)])) for s in left]
    body = r"\\ &\quad + ".join(rows)
    return rf"\begin{{aligned}} {lhs} &= {body} \end{{aligned}}"


def differences_latex(
    differences: list[tuple[str, str, sp.Expr, sp.Expr]], per_line: int = 3
) -> str:
    """Cells where two tables differ, ``row col: a -> b``, a few per line (``gathered``)."""
    items = [rf"{row}{col}:\ {sp.latex(a)} \to {sp.latex(b)}" for row, col, a, b in differences]
    lines = [r",\qquad ".join(items[k : k + per_line]) for k in range(0, len(items), per_line)]
    return r"\begin{gathered}" + r"\\ ".join(lines) + r"\end{gathered}"


def stereographic(q: ArrayLike) -> NDArray[np.float64]:
    """Stereographic projection of unit quaternions from ``-1``: ``(x, y, z) / (1 + w)``.

    For ``w < 0`` the same point is computed as ``(x, y, z) (1 - w) / (x² + y² + z²)`` (equal
    for a unit quaternion, as ``1 + w = (1 - w²) / (1 - w)``), which keeps its relative accuracy
    near ``-1``, where ``1 + w`` would cancel and the point runs off to infinity.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Unit quaternions (norm within 1e-9 of 1), none equal to ``-1``.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If the trailing axis is not 4, a component is not finite, a norm is not 1, or a
        quaternion is ``-1`` (which the projection sends to infinity).
    """
    a = np.asarray(q, dtype=float)
    if a.ndim == 0 or a.shape[-1] != 4:
        raise ValueError(f"q must have shape (..., 4), got {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError("q must be finite, got NaN or infinity")
    norms = np.linalg.norm(a, axis=-1)
    if np.any(np.abs(norms - 1) > 1e-9):
        worst = float(norms.flat[np.argmax(np.abs(norms - 1))])
        raise ValueError(f"q must be unit quaternions, got a norm of {worst}")
    w, v = a[..., :1], a[..., 1:]
    v2 = np.sum(v * v, axis=-1, keepdims=True)
    south = w < 0
    if np.any(south & (v2 == 0)):
        raise ValueError(
            "q must not be -1, the centre of the projection, which it sends to infinity; got -1"
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(south, v * (1.0 - w) / np.where(south, v2, 1.0), v / (1.0 + w))


def circles_through_one(axes: ArrayLike, reach: float = 2.0, n: int = 120) -> NDArray[np.float64]:
    """Points ``cos t + sin t u`` for each unit ``u`` with ``|tan(t/2)| <= reach``.

    Returns
    -------
    ndarray, shape (len(axes), n, 4)
    """
    u = np.asarray(axes, dtype=float)
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    t = np.linspace(-2 * np.arctan(reach), 2 * np.arctan(reach), n)
    return np.concatenate(
        [
            np.broadcast_to(np.cos(t)[None, :, None], (len(u), n, 1)),
            np.sin(t)[None, :, None] * u[:, None, :],
        ],
        axis=-1,
    )


def hopf_circles(starts: ArrayLike, n: int = 200) -> NDArray[np.float64]:
    """Great circles ``p (cos t + i sin t)``, ``t`` in ``[0, 2 pi]``, for unit quaternions ``p``.

    Left multiplication by a unit ``p`` preserves norms, so each is a great circle of S³.

    Returns
    -------
    ndarray, shape (len(starts), n, 4)
    """
    p = np.asarray(starts, dtype=float)
    t = np.linspace(0, 2 * np.pi, n)
    unit_complex = np.stack([np.cos(t), np.sin(t), 0 * t, 0 * t], axis=-1)
    return quaternion_multiply(p[:, None, :], unit_complex[None, :, :])


def hopf_starts(
    alphas: ArrayLike = (np.pi / 4, 3 * np.pi / 8), count: int = 4
) -> NDArray[np.float64]:
    """Unit quaternions ``cos a + sin a (cos b j + sin b k)`` for each ``a`` and ``count`` ``b``."""
    out = []
    for a in np.atleast_1d(alphas):
        for b in 2 * np.pi * np.arange(count) / count:
            out.append([np.cos(a), 0.0, np.sin(a) * np.cos(b), np.sin(a) * np.sin(b)])
    return np.asarray(out)


def _sphere(ax: Any) -> None:
    lat = np.linspace(0, np.pi, 13)
    lon = np.linspace(0, 2 * np.pi, 25)
    s = np.linspace(0, 2 * np.pi, 100)
    for a in lat[1:-1]:
        ax.plot(
            np.sin(a) * np.cos(s), np.sin(a) * np.sin(s), np.cos(a) + 0 * s, color="0.85", lw=0.6
        )
    m = np.linspace(0, np.pi, 60)
    for b in lon[::2]:
        ax.plot(np.sin(m) * np.cos(b), np.sin(m) * np.sin(b), np.cos(m), color="0.85", lw=0.6)


def sphere_figure(axes: ArrayLike, starts: ArrayLike) -> Any:
    """Unit quaternions in stereographic projection: two panels.

    Left: the great circles ``cos t + sin t u`` for the given ``axes`` (straight lines through
    the image of ``1``, crossing the unit sphere of pure unit quaternions at ``u``). Right: the
    great circles ``p (cos t + i sin t)`` for the given ``starts`` (round circles).
    """
    colors = [f"C{k}" for k in range(10)]
    fig = new_figure(8.6, 4.2)
    left = fig.add_subplot(1, 2, 1, projection="3d")
    right = fig.add_subplot(1, 2, 2, projection="3d")
    _sphere(left)
    u = np.asarray(axes, dtype=float)
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    for k, curve in enumerate(stereographic(circles_through_one(u))):
        left.plot(*curve.T, color=colors[k % 10], lw=1.8)
        left.scatter(*u[k], color=colors[k % 10], s=18, depthshade=False)
    left.scatter(0, 0, 0, color="k", s=25, depthshade=False)
    left.text(0.08, 0.08, -0.25, "1", fontsize=11)
    left.set_title(r"$\cos t + \sin t\,\mathbf{u}$", fontsize=11)
    style_axes_3d(left, 1.6, labels=("i", "j", "k"))
    _sphere(right)
    for k, curve in enumerate(stereographic(hopf_circles(starts))):
        right.plot(*curve.T, color=colors[k % 10], lw=1.6)
    right.set_title(r"$p\,(\cos t + i \sin t)$", fontsize=11)
    style_axes_3d(right, 2.0, labels=("i", "j", "k"))
    for ax in (left, right):
        ax.view_init(elev=22, azim=-58)
    return fig


def circle_fit_defect(points: ArrayLike) -> float:
    """How far 3D points are from lying on one circle (0 for a circle), relative to its radius.

    Fits the plane by SVD, then a circle in that plane by linear least squares
    (``x² + y² + D x + E y + F = 0``); returns the largest distance of a point from the fitted
    circle (in and out of the plane) divided by the fitted radius.
    """
    p = np.asarray(points, dtype=float)
    d = p - p.mean(axis=0)
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    x, y, h = d @ vt[0], d @ vt[1], d @ vt[2]
    A = np.stack([x, y, np.ones_like(x)], axis=1)
    (D, E, F), *_ = np.linalg.lstsq(A, -(x**2 + y**2), rcond=None)
    cx, cy = -D / 2, -E / 2
    radius = float(np.sqrt(cx**2 + cy**2 - F))
    off = np.hypot(np.hypot(x - cx, y - cy) - radius, h)
    return float(off.max()) / radius


def _style_3d(ax: Any, half: float) -> None:
    """Equal axes from ``-half`` to ``half`` labelled i, j, k, with clear panes."""
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-half, half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("i", labelpad=-12)
    ax.set_ylabel("j", labelpad=-12)
    ax.set_zlabel("k", labelpad=-12)
    for pane in (ax.xaxis, ax.yaxis, ax.zaxis):
        pane.set_pane_color((1, 1, 1, 0))
        pane.set_ticklabels([])


def great_circles_figure(axes: ArrayLike, starts: ArrayLike) -> Any:
    """Fig. 8.1 for a first reading: few great circles of S³ in projection, each labelled.

    Left: the great circles ``cos t + sin t u`` for the given ``axes`` (lines through the image
    of ``1``, the origin, crossing the unit sphere of pure unit quaternions at ``u``, and running
    off to ``-1`` at infinity), each labelled with its ``u``. Right: the circle of unit complex
    numbers ``cos t + i sin t`` (the i axis, black) and its images ``p (cos t + i sin t)`` under
    left multiplication by the unit quaternions ``starts`` (round circles), in a legend.
    """
    u = np.asarray(axes, dtype=float)
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    p = np.asarray(starts, dtype=float)
    fig = new_figure(8.6, 4.9)
    left = fig.add_subplot(1, 2, 1, projection="3d")
    right = fig.add_subplot(1, 2, 2, projection="3d")
    for ax in (left, right):
        _sphere(ax)
    names = [_quaternion_label(np.r_[0.0, v]) for v in u]
    for k, curve in enumerate(stereographic(circles_through_one(u))):
        left.plot(*curve.T, color=f"C{k}", lw=2.2)
        left.scatter(*u[k], color=f"C{k}", s=30, depthshade=False)
        left.text(*(1.22 * u[k]), names[k], color=f"C{k}", fontsize=12, weight="bold")
    left.scatter(0, 0, 0, color="k", s=36, depthshade=False)
    left.text(0.1, -0.1, -0.35, "1", fontsize=12, weight="bold")
    left.set_title("Through 1 and −1: straight lines", fontsize=11)
    left.text2D(0.5, 0.0, "−1 is at infinity, at both ends of every line", fontsize=9,
                ha="center", transform=left.transAxes)  # fmt: skip
    _style_3d(left, 1.6)
    base = stereographic(circles_through_one([[1.0, 0, 0]], reach=2.2))[0]
    right.plot(*base.T, color="k", lw=2.0, label="cos t + i sin t (p = 1)")
    for k, curve in enumerate(stereographic(hopf_circles(p))):
        right.plot(*curve.T, color=f"C{k + 3}", lw=2.0, label=f"p = {_quaternion_label(p[k])}")
    right.set_title("Missing −1: round circles", fontsize=11)
    right.legend(loc="upper center", bbox_to_anchor=(0.5, 0.02), fontsize=9, frameon=False)
    _style_3d(right, 2.2)
    for ax in (left, right):
        ax.view_init(elev=22, azim=-58)
    return fig


def _quaternion_label(q: ArrayLike) -> str:
    """``0.71 + 0.71j`` style text for a quaternion, without its zero parts (``i`` for 0 + 1i)."""
    parts = []
    for value, unit in zip(np.asarray(q, dtype=float), ("", "i", "j", "k"), strict=True):
        if abs(value) < 5e-3:
            continue
        text = "" if unit and abs(abs(value) - 1) < 5e-3 else f"{abs(value):.2f}"
        sign = "−" if value < 0 else "+"
        parts.append((sign, text + unit))
    if not parts:
        return "0"
    head = ("−" if parts[0][0] == "−" else "") + parts[0][1]
    return head + "".join(f" {s} {t}" for s, t in parts[1:])
