"""Operation counts of the derived formulas beside the published ones.

The counts come from :func:`rotations.symbolic.operation_count_table`, which counts the
expressions the symbolic layer *derived* (see :mod:`rotations.symbolic.opcount` for the rules).
This module adds the source of each published figure, whether the two agree, a single
"arithmetic operations" total, and the cost of rotating many vectors by one rotation. sympy is
imported only when a function here is called.
"""

from __future__ import annotations

import re
from functools import cache

__all__ = [
    "ARITHMETIC",
    "arithmetic",
    "break_even_vectors",
    "count_row",
    "count_table",
    "decode_counts",
    "kernel_counts",
    "rotate_many_counts",
]

#: The operations summed into the single ``arithmetic`` figure (each counted as one).
ARITHMETIC = ("mul", "add", "scale", "neg", "div", "sqrt")

# Where each published figure is from (bibliography keys), by the start of the method text.
_SOURCES = {
    "quaternion product": "eberly2008",
    "3x3 matrix product": "eberly2008",
    "matrix-vector": "eberly2008",
    "quaternion sandwich": "giesen2019",
    "two general Hamilton": "giesen2019",
    "t = 2 q_v x v": "giesen2019",
}

_PAIR = re.compile(r"(\d+)\s*mul,\s*(\d+)\s*add")


def arithmetic(counts: dict) -> int:
    """Sum of the arithmetic operations :data:`ARITHMETIC` (trigonometric calls excluded)."""
    return int(sum(counts.get(k, 0) for k in ARITHMETIC))


def _published_pair(text: str) -> tuple[int, int] | None:
    found = _PAIR.findall(text)
    if not found:
        return None
    mul, add = found[-1]
    return int(mul), int(add)


@cache
def _rows() -> tuple[tuple[tuple[str, object], ...], ...]:
    from ..symbolic import operation_count_table

    out = []
    for row in operation_count_table():
        r = dict(row)
        pair = _published_pair(str(r["published"]))
        r["published_mul"], r["published_add"] = pair if pair else (None, None)
        r["source"] = next((v for k, v in _SOURCES.items() if r["method"].startswith(k)), None)
        r["arithmetic"] = arithmetic(r)
        if pair is None:
            r["agrees"] = None
        else:
            r["agrees"] = (r["mul"], r["add"]) == pair
        out.append(tuple(r.items()))
    return tuple(out)


def count_table() -> list[dict]:
    """Derived operation counts beside the published ones.

    Returns
    -------
    list of dict
        The rows of :func:`rotations.symbolic.operation_count_table` with extra keys
        ``published_mul``, ``published_add`` (None where nothing is published), ``source`` (a
        bibliography key or None), ``arithmetic`` (see :func:`arithmetic`) and ``agrees``
        (derived ``mul``/``add`` equal the published pair; None where nothing is published).
    """
    return [dict(r) for r in _rows()]


def count_row(operation: str, method_start: str) -> dict:
    """The row of :func:`count_table` for ``operation`` whose method starts with ``method_start``.

    Raises
    ------
    KeyError
        If there is no such row.
    """
    for r in count_table():
        if r["operation"] == operation and r["method"].startswith(method_start):
            return r
    raise KeyError(f"no count row for {operation!r} / {method_start!r}")


def rotate_many_counts(n_vectors: int) -> dict[str, int]:
    """Arithmetic operations to rotate ``n_vectors`` vectors by one rotation.

    Parameters
    ----------
    n_vectors : int
        Number of vectors.

    Returns
    -------
    dict
        ``matrix`` (the matrix is given: ``n`` matrix-vector products), ``quaternion, per
        vector`` (the optimised formula ``n`` times) and ``quaternion, convert once`` (one unit
        quaternion-to-matrix conversion, then ``n`` matrix-vector products).
    """
    matvec = arithmetic(count_row("rotate one vector", "matrix-vector"))
    quat = arithmetic(count_row("rotate one vector", "t = 2 q_v x v"))
    convert = arithmetic(count_row("quaternion to matrix", "unit q"))
    return {
        "matrix": n_vectors * matvec,
        "quaternion, per vector": n_vectors * quat,
        "quaternion, convert once": convert + n_vectors * matvec,
    }


def break_even_vectors() -> int:
    """Smallest number of vectors for which converting the quaternion to a matrix first is cheaper.

    Returns
    -------
    int
        The least ``n`` with ``rotate_many_counts(n)["quaternion, convert once"]`` below
        ``rotate_many_counts(n)["quaternion, per vector"]``.
    """
    n = 1
    while True:
        c = rotate_many_counts(n)
        if c["quaternion, convert once"] < c["quaternion, per vector"]:
            return n
        n += 1


# --- what each compiled kernel computes -----------------------------------------------------------


def _add(*parts: dict, scale: float = 1.0) -> dict:
    keys = ("mul", "add", "scale", "neg", "div", "sqrt", "trig")
    return {k: scale * sum(p.get(k, 0) for p in parts) for k in keys}


def _count(exprs) -> dict:
    from ..symbolic.opcount import count_operations

    return count_operations(exprs)


@cache
def _kernel_counts() -> tuple:
    import sympy as sp

    from ..symbolic.quaternion import quaternion_symbols, vector_symbols

    q = quaternion_symbols("q")
    w, x, y, z = q
    a = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"a_{i}{j}"))
    b = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"b_{i}{j}"))
    om, t = vector_symbols("omega"), sp.Symbol("t")
    row = lambda op, m: count_row(op, m)  # noqa: E731
    qprod = row("compose two rotations", "quaternion product")
    mprod = row("compose two rotations", "3x3 matrix product")
    matvec = row("rotate one vector", "matrix-vector")
    fast = row("rotate one vector", "t = 2 q_v x v")
    q2m = row("quaternion to matrix", "unit q")
    e2m = row("Euler to matrix", "intrinsic ZYX")
    e2q = row("Euler to quaternion", "intrinsic ZYX")
    qn = row("renormalise", "quaternion q")
    gs = row("renormalise", "matrix: Gram-Schmidt")
    rod = row("axis-angle to matrix", "Rodrigues")
    c = a * b
    five = [c[0, 0], c[1, 0], c[2, 0], c[2, 1], c[2, 2]]
    m2e = _count([sp.atan2(b[1, 0], b[0, 0]), sp.asin(-b[2, 0]), sp.atan2(b[2, 1], b[2, 2])])
    q2e = _count(
        [
            sp.atan2(2 * (w * z + x * y), 1 - 2 * (y**2 + z**2)),
            sp.asin(2 * (w * y - z * x)),
            sp.atan2(2 * (w * x + y * z), 1 - 2 * (x**2 + y**2)),
        ]
    )
    bjorck = _count(a * (3 * sp.eye(3) - a.T * a) / 2)
    n = sp.sqrt(om.dot(om))
    # The increments formed from omega: q = (cos(h n / 2), sin(h n / 2) / n * omega) with h / 2
    # formed once outside the loop; for Rodrigues the unit axis omega / n and the angle h n.
    hh = sp.Symbol("hh")
    dq = _count([sp.cos(hh * n), *(sp.sin(hh * n) / n * om)])
    axis = _add(_count([1 / n]), {"mul": 3}, {"mul": 1})  # 1/n, omega * inv, h * n
    # slerp (the generic branch): dot, acos, 1 / sin, two weights, the blend.
    q1 = quaternion_symbols("p")
    th = sp.Symbol("theta")
    s_ = sp.Symbol("s")
    slerp = _add(
        _count(q.dot(q1)),
        _count([sp.acos(sp.Symbol("d")), 1 / sp.sin(th)]),
        _count([sp.sin((1 - t) * th) * s_, sp.sin(t * th) * s_]),
        _count(sp.Symbol("ka") * q + sp.Symbol("kb") * q1),
    )
    nlerp = _add(
        _count(q.dot(q1)),
        {"add": 1},  # 1 - t
        _count(sp.Symbol("ka") * q + sp.Symbol("kb") * q1),
        qn,
    )
    mm = a.T * b
    cth = (mm.trace() - 1) / 2
    skew = sp.Matrix([mm[2, 1] - mm[1, 2], mm[0, 2] - mm[2, 0], mm[1, 0] - mm[0, 1]]) / 2
    geo_log = _add(
        _count(list(mm)),
        _count([cth, *skew]),
        _count(
            [
                sp.atan2(
                    sp.sqrt(sp.Symbol("wx") ** 2 + sp.Symbol("wy") ** 2 + sp.Symbol("wz") ** 2),
                    sp.Symbol("c"),
                )
            ]
        ),
        {"div": 1, "mul": 3},  # the unit axis from the skew part
    )
    geodesic = _add(geo_log, {"mul": 1}, rod, mprod)  # t * theta, Rodrigues, R0 times it
    out = {
        ("compose", "quaternion"): (qprod, "quaternion product"),
        ("compose", "matrix"): (mprod, "3x3 matrix product"),
        ("compose Euler angles", "matrix"): (mprod, "3x3 matrix product"),
        ("compose Euler angles", "Euler angles, through matrices"): (
            _add(e2m, e2m, _count(five), m2e),
            "2 x Euler to matrix + 5 entries of the 3x3 matrix product + matrix to Euler",
        ),
        ("compose Euler angles", "Euler angles, through quaternions"): (
            _add(e2q, e2q, qprod, q2e),
            "2 x Euler to quaternion + quaternion product + quaternion to Euler",
        ),
        ("rotate many points", "matrix"): (matvec, "matrix-vector"),
        ("rotate many points", "quaternion, per point"): (fast, "t = 2 q_v x v"),
        ("rotate many points", "quaternion, convert once"): (
            matvec,
            "matrix-vector (quaternion to matrix once, amortised to zero)",
        ),
        ("rotate one vector each", "matrix"): (matvec, "matrix-vector"),
        ("rotate one vector each", "quaternion, per point"): (fast, "t = 2 q_v x v"),
        ("rotate one vector each", "quaternion, convert each"): (
            _add(q2m, matvec),
            "quaternion to matrix + matrix-vector",
        ),
        ("renormalise", "quaternion (divide by norm)"): (qn, "quaternion q / |q|"),
        ("renormalise by SVD", "quaternion (divide by norm)"): (qn, "quaternion q / |q|"),
        ("renormalise", "matrix (Gram-Schmidt)"): (gs, "matrix: Gram-Schmidt"),
        ("renormalise", "matrix (Björck step)"): (bjorck, "R (3I - R^T R) / 2"),
        ("integration step", "quaternion"): (
            _add(dq, qprod),
            "quaternion exponential of omega + quaternion product",
        ),
        ("integration step", "matrix"): (
            _add(axis, rod, mprod),
            "axis and angle of omega + Rodrigues + 3x3 matrix product",
        ),
        ("interpolate", "slerp"): (slerp, "dot, acos, three sines, blend"),
        ("interpolate", "nlerp"): (nlerp, "dot, blend, quaternion q / |q|"),
        ("interpolate", "matrix geodesic"): (
            geodesic,
            "R0^T R1, its angle and axis, Rodrigues at t, 3x3 matrix product",
        ),
    }
    return tuple((k, tuple(sorted(_add(v).items())), how) for k, (v, how) in out.items()), (
        tuple(sorted(qn.items())),
        tuple(sorted(gs.items())),
    )


def kernel_counts(renorm_every: int = 100) -> dict[tuple[str, str], dict]:
    """Operations per element that each compiled candidate of the comparison computes.

    Built from the rows of :func:`count_table` (named as there) and, for the pieces the table has
    no row for (the Björck step, the increments formed from an angular velocity, the steps of
    slerp and of the matrix geodesic, reading angles off), counts of the same kind from
    :func:`rotations.symbolic.opcount.count_operations` on the kernel's formula. The SVD has no
    count (it is iterative).

    Parameters
    ----------
    renorm_every : int
        Cadence of the integration step's renormalisation, whose cost is amortised over it.

    Returns
    -------
    dict
        ``(group, candidate)`` (the keys of :data:`rotations.comparison.kernels.KERNELS`) to
        ``{"arithmetic": float, "trig": float, "how": str}``.
    """
    rows, (qn, gs) = _kernel_counts()
    qn, gs = dict(qn), dict(gs)
    out = {}
    for key, counts, how in rows:
        c = dict(counts)
        if key == ("integration step", "quaternion"):
            c = _add(c, _add(qn, scale=1 / renorm_every))
            how += f" + (quaternion q / |q|) / {renorm_every}"
        elif key == ("integration step", "matrix"):
            c = _add(c, _add(gs, scale=1 / renorm_every))
            how += f" + (matrix: Gram-Schmidt) / {renorm_every}"
        total = float(sum(c.get(k, 0) for k in ARITHMETIC))
        out[key] = {"arithmetic": total, "trig": float(c["trig"]), "how": how}
    return out


@cache
def _decode_counts() -> tuple:
    import sympy as sp

    from ..symbolic.quaternion import vector_symbols

    r = vector_symbols("r")
    rod = count_row("axis-angle to matrix", "Rodrigues")
    norm = _count([sp.sqrt(r.dot(r))])
    rows = {
        "matrix": ({}, "nothing: it is the matrix"),
        "quaternion": (count_row("quaternion to matrix", "unit q"), "quaternion to matrix"),
        "Euler angles": (count_row("Euler to matrix", "intrinsic ZYX"), "Euler to matrix"),
        "axis-angle": (rod, "axis-angle to matrix (Rodrigues)"),
        "rotation vector": (
            _add(norm, {"div": 1, "mul": 3}, rod),
            "|r|, the unit axis r / |r|, then axis-angle to matrix (Rodrigues)",
        ),
    }
    return tuple((k, tuple(sorted(_add(c).items())), how) for k, (c, how) in rows.items())


def decode_counts() -> dict[str, dict]:
    """Operations to turn one rotation of each representation into a matrix.

    Returns
    -------
    dict
        Representation to ``{"arithmetic": int, "trig": int, "how": str}``, named after the rows
        of :func:`count_table` they are built from.
    """
    out = {}
    for k, c, how in _decode_counts():
        c = dict(c)
        out[k] = {
            "arithmetic": int(sum(c.get(n, 0) for n in ARITHMETIC)),
            "trig": int(c["trig"]),
            "how": how,
        }
    return out
