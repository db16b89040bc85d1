"""Compiled kernels: one loop per job, whose body is the formula as it reads.

Every kernel takes C-contiguous float64 arrays flattened to ``(n, ...)`` rows, and the output
array(s) to fill (allocated by numpy, whose allocator asks the OS for huge pages: a large
output allocated inside the kernel costs up to twice as much in page faults), and returns its
result with ``bad``, the index of the first row it could not use (``-1`` when every row was
fine): a zero or non-finite quaternion or axis, a non-finite input, a matrix that is not a
rotation, or a result that overflowed. The kernels never raise; the public functions turn
``bad >= 0`` into a ``ValueError`` naming what was expected and what came (the finiteness
checks are thereby fused into the loops, at no extra pass over memory). Inputs of the
"pairing" kernels may have one row or ``n`` rows: a single row is used for every ``i`` (the
common broadcast of one rotation against many), without copying it.

Quaternions are Hamilton, scalar-first ``(w, x, y, z)``; rotations are active, on column
vectors. Every kernel has exactly one signature, compiled when the module is imported (or
loaded from numba's on-disk cache; see :mod:`rotations._jit`).

The module ends with the array-level helpers of the earlier numpy core (``multiply``,
``normalize``, ``rotate``, ``matrix_from_quaternion``, ``norm2_cols``, ``robust_norm``), kept
with their signatures for the modules that use them.
"""

from __future__ import annotations

import math

import numpy as np
from numba import types as nt
from numpy.typing import NDArray

from ._jit import kernel
from ._validation import NORM2_HI, NORM2_LO, check_finite, raise_zero

F64 = NDArray[np.float64]

INF = math.inf
PI = math.pi
HALF_PI = 0.5 * math.pi
TAU = 2.0 * math.pi
INV_TAU = 1.0 / TAU

#: Rows per block of the kernels that vectorise an inner loop of plain arithmetic.
BLOCK = 256

# numba types of the signatures. Inputs are declared read-only: a writable array converts
# to that type, so read-only inputs (broadcast views, say) need no second compilation.
S = nt.float64
I = nt.int64  # noqa: E741
B = nt.boolean
F4 = nt.UniTuple(S, 4)
F5 = nt.UniTuple(S, 5)
F9 = nt.UniTuple(S, 9)
A1 = nt.Array(S, 1, "C", readonly=True)  # rows of scalars
A2 = nt.Array(S, 2, "C", readonly=True)  # rows of vectors
A3 = nt.Array(S, 3, "C", readonly=True)  # rows of matrices
V1 = nt.Array(S, 1, "A", readonly=True)  # a single row, any stride
O1 = nt.Array(S, 1, "C")  # outputs
O2 = nt.Array(S, 2, "C")
O3 = nt.Array(S, 3, "C")


# --------------------------------------------------------------------------------------------
# Scalar building blocks (inlined into the loops by LLVM)
# --------------------------------------------------------------------------------------------

# Cephes' arctangent (S. L. Moshier): a rational approximation on [0, 0.66] after reduction
# by tan(pi/8) and tan(3 pi/8); peak relative error ~2e-16 (2 ulp against numpy's arctan2 on
# 10^6 random pairs). libm's atan2 costs ~10x as much and is not inlined.
_MOREBITS = 6.123233995736765886130e-17
_P0, _P1, _P2, _P3, _P4 = (
    -8.750608600031904122785e-1,
    -1.615753718733365076637e1,
    -7.500855792314704667340e1,
    -1.228866684490136173410e2,
    -6.485021904942025371773e1,
)
_Q0, _Q1, _Q2, _Q3, _Q4 = (
    2.485846490142306297962e1,
    1.650270098316988542046e2,
    4.328810604912902668951e2,
    4.853903996359136964868e2,
    1.945506571482613964425e2,
)


@kernel(S(S, S))
def atan2(y: float, x: float) -> float:
    """``atan2(y, x)`` for finite input, with the signed-zero and quadrant rules of C99."""
    ax = abs(x)
    ay = abs(y)
    swap = ay > ax
    if swap:
        t = ax / ay
    elif ax == 0.0:
        t = 0.0
    else:
        t = ay / ax
    # atan(t) for t in [0, 1]
    if t > 0.66:
        u = (t - 1.0) / (t + 1.0)
        off = 0.25 * PI
        extra = 0.5 * _MOREBITS
    else:
        u = t
        off = 0.0
        extra = 0.0
    z = u * u
    num = (((_P0 * z + _P1) * z + _P2) * z + _P3) * z + _P4
    den = ((((z + _Q0) * z + _Q1) * z + _Q2) * z + _Q3) * z + _Q4
    r = off + (u + u * (z * num / den) + extra)
    if swap:
        r = (HALF_PI - r) + _MOREBITS
    if x < 0.0 or (x == 0.0 and math.copysign(1.0, x) < 0.0):
        r = PI - r
    return math.copysign(r, y)


# Taylor coefficients of sin x = x (1 + c1 x^2 + c2 x^4 + ...), through x^21: on |x| <= π/2
# the first term left out is below 1.2e-18, so the error is that of the rounding (~1 ulp).
_SIN = tuple((-1.0) ** k / math.factorial(2 * k + 1) for k in range(1, 11))


@kernel(S(S))
def sin_half_pi(x: float) -> float:
    """``sin x`` for ``|x| <= π/2`` by its Taylor series (plain arithmetic, so it vectorises)."""
    z = x * x
    p = _SIN[9]
    p = p * z + _SIN[8]
    p = p * z + _SIN[7]
    p = p * z + _SIN[6]
    p = p * z + _SIN[5]
    p = p * z + _SIN[4]
    p = p * z + _SIN[3]
    p = p * z + _SIN[2]
    p = p * z + _SIN[1]
    p = p * z + _SIN[0]
    return x + x * (z * p)


@kernel(F4(S, S, S, S, S, S, S, S))
def hamilton(w0, x0, y0, z0, w1, x1, y1, z1):  # type: ignore[no-untyped-def]
    """Hamilton product ``(w0, x0, y0, z0) (w1, x1, y1, z1)``."""
    return (
        w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1,
        w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,
        w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1,
        w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1,
    )


@kernel(F4(S, S, S, S))
def canonical(w, x, y, z):  # type: ignore[no-untyped-def]
    """The one of ``±q`` with ``w > 0``, or, when ``w == 0``, its first non-zero entry > 0."""
    if w > 0.0:
        return w, x, y, z
    if w < 0.0 or x < 0.0 or (x == 0.0 and (y < 0.0 or (y == 0.0 and z < 0.0))):
        # 0.0 - a negates a, and turns -0.0 into 0.0
        return 0.0 - w, 0.0 - x, 0.0 - y, 0.0 - z
    return 0.0 - w, x, y, z


@kernel(F5(S, S, S, S))
def scaled4(w, x, y, z):  # type: ignore[no-untyped-def]
    """``(w, x, y, z, |q|^2)``, first divided by the largest ``|entry|`` if ``|q|^2`` would
    underflow or overflow; ``|q|^2 = -1`` flags a zero or non-finite quaternion."""
    n2 = w * w + x * x + y * y + z * z
    if NORM2_LO < n2 < NORM2_HI:
        return w, x, y, z, n2
    m = max(max(abs(w), abs(x)), max(abs(y), abs(z)))
    if n2 != n2 or not (0.0 < m < INF):
        return w, x, y, z, -1.0
    w, x, y, z = w / m, x / m, y / m, z / m
    return w, x, y, z, w * w + x * x + y * y + z * z


@kernel(S(S, S, S))
def norm3(x, y, z):  # type: ignore[no-untyped-def]
    """``|(x, y, z)|`` without underflow or overflow of the squares (NaN or inf if non-finite)."""
    n2 = x * x + y * y + z * z
    if NORM2_LO < n2 < NORM2_HI:
        return math.sqrt(n2)
    m = max(max(abs(x), abs(y)), abs(z))
    if n2 != n2 or not (0.0 < m < INF):
        return n2 if n2 != n2 else (0.0 if m == 0.0 else INF)
    x, y, z = x / m, y / m, z / m
    return m * math.sqrt(x * x + y * y + z * z)


@kernel(F9(S, S, S, S, S))
def matrix_entries(w, x, y, z, n2):  # type: ignore[no-untyped-def]
    """Row-major entries of the rotation matrix of ``q`` with ``|q|^2 = n2 > 0``."""
    s = 2.0 / n2
    xs, ys, zs = x * s, y * s, z * s
    xx, yy, zz = x * xs, y * ys, z * zs
    xy, xz, yz = x * ys, x * zs, y * zs
    wx, wy, wz = w * xs, w * ys, w * zs
    return (
        1.0 - (yy + zz), xy - wz, xz + wy,
        xy + wz, 1.0 - (xx + zz), yz - wx,
        xz - wy, yz + wx, 1.0 - (xx + yy),
    )  # fmt: skip


@kernel(F4(S, S, S, S, S, S, S))
def rotated(w, x, y, z, vx, vy, vz):  # type: ignore[no-untyped-def]
    """``q v q^-1`` for a unit ``q``: ``t = 2 u x v``, ``v' = v + w t + u x t`` (``u = (x, y, z)``).

    Returns ``(v'x, v'y, v'z, check)`` with ``check == 0`` exactly when ``v'`` is finite.
    """
    tx = 2.0 * (y * vz - z * vy)
    ty = 2.0 * (z * vx - x * vz)
    tz = 2.0 * (x * vy - y * vx)
    ox = vx + w * tx + (y * tz - z * ty)
    oy = vy + w * ty + (z * tx - x * tz)
    oz = vz + w * tz + (x * ty - y * tx)
    return ox, oy, oz, (ox - ox) + (oy - oy) + (oz - oz)


@kernel(F4(S, S, S, S, S, S, S, S, S))
def shepperd(r00, r01, r02, r10, r11, r12, r20, r21, r22):  # type: ignore[no-untyped-def]
    """Unit quaternion (canonical sign) of a rotation matrix, Shepperd (1978).

    The symmetric matrix ``4 q q^T`` has diagonal ``1 + tr``, ``1 + 2 r_ii - tr`` and
    off-diagonal sums and differences of ``R``; its row with the largest diagonal entry is
    ``4 q_i q``, far from zero for every rotation, and is normalised.
    """
    k0 = 1.0 + r00 + r11 + r22
    k1 = 1.0 + r00 - r11 - r22
    k2 = 1.0 - r00 + r11 - r22
    k3 = 1.0 - r00 - r11 + r22
    if k0 >= k1 and k0 >= k2 and k0 >= k3:
        w, x, y, z = k0, r21 - r12, r02 - r20, r10 - r01
    elif k1 >= k2 and k1 >= k3:
        w, x, y, z = r21 - r12, k1, r01 + r10, r02 + r20
    elif k2 >= k3:
        w, x, y, z = r02 - r20, r01 + r10, k2, r12 + r21
    else:
        w, x, y, z = r10 - r01, r02 + r20, r12 + r21, k3
    f = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
    return canonical(w * f, x * f, y * f, z * f)


@kernel(F4(I, S))
def elementary(axis, angle):  # type: ignore[no-untyped-def]
    """Quaternion ``(cos(θ/2), sin(θ/2) e_axis)`` of a turn about coordinate axis 0, 1 or 2."""
    c = math.cos(0.5 * angle)
    s = math.sin(0.5 * angle)
    return c, s if axis == 0 else 0.0, s if axis == 1 else 0.0, s if axis == 2 else 0.0


# --------------------------------------------------------------------------------------------
# Quaternion algebra
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O2, I))(A2, A2, O2))
def multiply_rows(p, q, out):  # type: ignore[no-untyped-def]
    """Hamilton products ``p[i] q[i]``; ``bad`` is the first row with a non-finite entry.

    A non-finite factor always leaves a non-finite entry in the product, so checking the
    products checks the inputs too. Two choices keep the loop as fast as numpy-quaternion's C
    loop (measured in ``make bench``):

    - the rows are read through flat views with the stride 4 written in, which lets the
      compiler schedule the eight loads of a row together (two-dimensional indexing costs
      about a tenth of the time here);
    - the check is one boolean ``and`` per row of ``(w - w) + ... == 0`` (false exactly when an
      entry is NaN or inf). A floating-point running sum would serialise the loop on the
      adder's latency (about a fifth of the time; the sum may not be reordered without
      fast-math), and a branch per row costs as much.
    """
    n = out.shape[0]
    pf = p.reshape(p.shape[0] * 4)
    qf = q.reshape(q.shape[0] * 4)
    of = out.reshape(n * 4)
    finite = True
    if p.shape[0] == n and q.shape[0] == n:
        for i in range(n):  # the constant stride 4 is what lets the loads be scheduled together
            a = 4 * i
            w, x, y, z = hamilton(
                pf[a], pf[a + 1], pf[a + 2], pf[a + 3], qf[a], qf[a + 1], qf[a + 2], qf[a + 3]
            )
            of[a] = w
            of[a + 1] = x
            of[a + 2] = y
            of[a + 3] = z
            finite = finite & (((w - w) + (x - x)) + ((y - y) + (z - z)) == 0.0)
    else:
        sp = 4 if p.shape[0] > 1 else 0  # a single row of p (or q) is used for every i
        sq = 4 if q.shape[0] > 1 else 0
        for i in range(n):
            a, b, c = i * sp, i * sq, i * 4
            w, x, y, z = hamilton(
                pf[a], pf[a + 1], pf[a + 2], pf[a + 3], qf[b], qf[b + 1], qf[b + 2], qf[b + 3]
            )
            of[c] = w
            of[c + 1] = x
            of[c + 2] = y
            of[c + 3] = z
            finite = finite & (((w - w) + (x - x)) + ((y - y) + (z - z)) == 0.0)
    if not finite:
        for i in range(n):
            if (out[i, 0] - out[i, 0]) + (out[i, 1] - out[i, 1]) + (out[i, 2] - out[i, 2]) + (
                out[i, 3] - out[i, 3]
            ) != 0.0:
                return out, i
    return out, -1


@kernel(I(V1, V1, O1))
def multiply_one(p, q, out):  # type: ignore[no-untyped-def]
    """The product of two single quaternions (the same formula as :func:`multiply_rows`)."""
    w, x, y, z = hamilton(p[0], p[1], p[2], p[3], q[0], q[1], q[2], q[3])
    out[0] = w
    out[1] = x
    out[2] = y
    out[3] = z
    return 0 if (w - w) + (x - x) + (y - y) + (z - z) != 0.0 else -1


@kernel(nt.Tuple((O2, I))(A2, O2))
def normalize_rows(v, out):  # type: ignore[no-untyped-def]
    """``v[i] / |v[i]|`` for rows of any width; ``bad``: first zero or non-finite row."""
    n, m = v.shape
    for i in range(n):
        n2 = 0.0
        for j in range(m):
            n2 += v[i, j] * v[i, j]
        if NORM2_LO < n2 < NORM2_HI:
            f = 1.0 / math.sqrt(n2)
        else:
            big = 0.0
            for j in range(m):
                big = max(big, abs(v[i, j]))
            if n2 != n2 or not (0.0 < big < INF):
                return out, i
            n2 = 0.0
            for j in range(m):
                n2 += (v[i, j] / big) ** 2
            f = 1.0 / (math.sqrt(n2) * big)
        for j in range(m):
            out[i, j] = v[i, j] * f
    return out, -1


@kernel(nt.Tuple((O2, I))(A2, O2))
def inverse_rows(q, out):  # type: ignore[no-untyped-def]
    """``q^-1 = conj(q) / |q|^2`` (for rescaled rows ``conj(q/m) / (|q/m|^2 m)``)."""
    n = q.shape[0]
    for i in range(n):
        w, x, y, z = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        n2 = w * w + x * x + y * y + z * z
        if not (NORM2_LO < n2 < NORM2_HI):
            m = max(max(abs(w), abs(x)), max(abs(y), abs(z)))
            if n2 != n2 or not (0.0 < m < INF):
                return out, i
            w, x, y, z = w / m, x / m, y / m, z / m
            n2 = (w * w + x * x + y * y + z * z) * m
        out[i, 0] = w / n2
        out[i, 1] = -x / n2
        out[i, 2] = -y / n2
        out[i, 3] = -z / n2
    return out, -1


# --------------------------------------------------------------------------------------------
# Rotating vectors
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O2, I))(V1, A2, O2))
def rotate_by_one(q, v, out):  # type: ignore[no-untyped-def]
    """``R(q) v[i]`` for one quaternion and many vectors: the matrix once, then ``R v``.

    ``bad == -2``: ``q`` is zero or non-finite; ``bad = i``: ``R v[i]`` is not finite.
    """
    n = v.shape[0]
    w, x, y, z, n2 = scaled4(q[0], q[1], q[2], q[3])
    if n2 < 0.0:
        return out, -2
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = matrix_entries(w, x, y, z, n2)
    for i in range(n):
        vx, vy, vz = v[i, 0], v[i, 1], v[i, 2]
        ox = r00 * vx + r01 * vy + r02 * vz
        oy = r10 * vx + r11 * vy + r12 * vz
        oz = r20 * vx + r21 * vy + r22 * vz
        out[i, 0] = ox
        out[i, 1] = oy
        out[i, 2] = oz
        if (ox - ox) + (oy - oy) + (oz - oz) != 0.0:
            return out, i
    return out, -1


@kernel(nt.Tuple((O2, I))(A2, A2, O2))
def rotate_rows(q, v, out):  # type: ignore[no-untyped-def]
    """``q[i] v[i] q[i]^-1``, one rotation per vector (either side may have one row)."""
    n = out.shape[0]
    sq = 1 if q.shape[0] > 1 else 0
    sv = 1 if v.shape[0] > 1 else 0
    for i in range(n):
        a, b = i * sq, i * sv
        w, x, y, z, n2 = scaled4(q[a, 0], q[a, 1], q[a, 2], q[a, 3])
        if n2 < 0.0:
            return out, i
        f = 1.0 / math.sqrt(n2)
        ox, oy, oz, check = rotated(w * f, x * f, y * f, z * f, v[b, 0], v[b, 1], v[b, 2])
        out[i, 0] = ox
        out[i, 1] = oy
        out[i, 2] = oz
        if check != 0.0:
            return out, i
    return out, -1


@kernel(I(V1, V1, O1))
def rotate_one(q, v, out):  # type: ignore[no-untyped-def]
    """One vector by one quaternion (the formula of :func:`rotate_rows`)."""
    w, x, y, z, n2 = scaled4(q[0], q[1], q[2], q[3])
    if n2 < 0.0:
        return 0
    f = 1.0 / math.sqrt(n2)
    ox, oy, oz, check = rotated(w * f, x * f, y * f, z * f, v[0], v[1], v[2])
    out[0] = ox
    out[1] = oy
    out[2] = oz
    return 0 if check != 0.0 else -1


# --------------------------------------------------------------------------------------------
# Quaternion <-> matrix
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O3, I))(A2, O3))
def matrix_from_quaternion_rows(q, out):  # type: ignore[no-untyped-def]
    """``R(q[i])``; ``bad``: first zero or non-finite quaternion."""
    n = q.shape[0]
    for i in range(n):
        w, x, y, z, n2 = scaled4(q[i, 0], q[i, 1], q[i, 2], q[i, 3])
        if n2 < 0.0:
            return out, i
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = matrix_entries(w, x, y, z, n2)
        out[i, 0, 0] = r00
        out[i, 0, 1] = r01
        out[i, 0, 2] = r02
        out[i, 1, 0] = r10
        out[i, 1, 1] = r11
        out[i, 1, 2] = r12
        out[i, 2, 0] = r20
        out[i, 2, 1] = r21
        out[i, 2, 2] = r22
    return out, -1


@kernel(I(V1, O2))
def matrix_from_quaternion_one(q, out):  # type: ignore[no-untyped-def]
    """``R(q)`` of a single quaternion."""
    w, x, y, z, n2 = scaled4(q[0], q[1], q[2], q[3])
    if n2 < 0.0:
        return 0
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = matrix_entries(w, x, y, z, n2)
    out[0, 0] = r00
    out[0, 1] = r01
    out[0, 2] = r02
    out[1, 0] = r10
    out[1, 1] = r11
    out[1, 2] = r12
    out[2, 0] = r20
    out[2, 1] = r21
    out[2, 2] = r22
    return -1


@kernel(nt.Tuple((O2, I))(A3, B, S, O2))
def quaternion_from_matrix_rows(R, validate, atol, out):  # type: ignore[no-untyped-def]
    """Shepperd quaternions of ``R[i]``, each first checked to be a rotation if ``validate``.

    The check: every entry of ``R^T R - I`` within ``atol`` and ``det R > 0`` (NaN fails it);
    without it, ``bad`` is the first row whose result is not finite.
    """
    n = R.shape[0]
    for i in range(n):
        r00, r01, r02 = R[i, 0, 0], R[i, 0, 1], R[i, 0, 2]
        r10, r11, r12 = R[i, 1, 0], R[i, 1, 1], R[i, 1, 2]
        r20, r21, r22 = R[i, 2, 0], R[i, 2, 1], R[i, 2, 2]
        if validate:
            # columns c_j: |c_j|^2 = 1 and c_j . c_k = 0
            err = abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0)
            err = max(err, abs(r01 * r01 + r11 * r11 + r21 * r21 - 1.0))
            err = max(err, abs(r02 * r02 + r12 * r12 + r22 * r22 - 1.0))
            err = max(err, abs(r00 * r01 + r10 * r11 + r20 * r21))
            err = max(err, abs(r00 * r02 + r10 * r12 + r20 * r22))
            err = max(err, abs(r01 * r02 + r11 * r12 + r21 * r22))
            det = (
                r00 * (r11 * r22 - r12 * r21)
                - r01 * (r10 * r22 - r12 * r20)
                + r02 * (r10 * r21 - r11 * r20)
            )
            if not (err <= atol and det > 0.0):
                return out, i
        w, x, y, z = shepperd(r00, r01, r02, r10, r11, r12, r20, r21, r22)
        out[i, 0] = w
        out[i, 1] = x
        out[i, 2] = y
        out[i, 3] = z
        if (w - w) + (x - x) + (y - y) + (z - z) != 0.0:
            return out, i
    return out, -1


# --------------------------------------------------------------------------------------------
# Axis-angle and rotation vector
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O2, I))(A2, A1, O2))
def quaternion_from_axis_angle_rows(axis, angle, out):  # type: ignore[no-untyped-def]
    """``(cos(θ/2), sin(θ/2) n/|n|)``, canonical sign; ``bad``: zero/non-finite axis or angle."""
    n = out.shape[0]
    sa = 1 if axis.shape[0] > 1 else 0
    st = 1 if angle.shape[0] > 1 else 0
    for i in range(n):
        a = i * sa
        nx, ny, nz = axis[a, 0], axis[a, 1], axis[a, 2]
        length = norm3(nx, ny, nz)
        if not (0.0 < length < INF):
            return out, i
        half = 0.5 * angle[i * st]
        s = math.sin(half) / length
        w, x, y, z = canonical(math.cos(half), s * nx, s * ny, s * nz)
        out[i, 0] = w
        out[i, 1] = x
        out[i, 2] = y
        out[i, 3] = z
        if w - w != 0.0:  # a non-finite angle
            return out, i
    return out, -1


@kernel(nt.Tuple((O2, O1, I))(A2, O2, O1))
def axis_angle_from_quaternion_rows(q, axis, angle):  # type: ignore[no-untyped-def]
    """Unit axis and angle ``2 atan2(|v|, w)`` in ``[0, π]`` (axis ``e_x`` for angle 0)."""
    n = q.shape[0]
    for i in range(n):
        w, x, y, z, n2 = scaled4(q[i, 0], q[i, 1], q[i, 2], q[i, 3])
        if n2 < 0.0:
            return axis, angle, i
        f = 1.0 / math.sqrt(n2)
        w, x, y, z = canonical(w * f, x * f, y * f, z * f)
        s = norm3(x, y, z)
        angle[i] = 2.0 * atan2(s, w)
        if s > 0.0:
            axis[i, 0] = x / s
            axis[i, 1] = y / s
            axis[i, 2] = z / s
        else:
            axis[i, 0] = 1.0
            axis[i, 1] = 0.0
            axis[i, 2] = 0.0
    return axis, angle, -1


@kernel(nt.Tuple((O2, I))(A2, O2))
def quaternion_from_rotation_vector_rows(r, out):  # type: ignore[no-untyped-def]
    """``(cos(θ/2), sin(θ/2)/θ r)`` with ``θ = |r|`` (Taylor series below 1e-4), canonical."""
    n = r.shape[0]
    for i in range(n):
        rx, ry, rz = r[i, 0], r[i, 1], r[i, 2]
        theta = norm3(rx, ry, rz)
        if not theta < INF:  # NaN or inf
            return out, i
        half = 0.5 * theta
        if theta < 1e-4:
            t2 = theta * theta
            f = 0.5 - t2 / 48.0 + t2 * t2 / 3840.0
        else:
            f = math.sin(half) / theta
        w, x, y, z = canonical(math.cos(half), f * rx, f * ry, f * rz)
        out[i, 0] = w
        out[i, 1] = x
        out[i, 2] = y
        out[i, 3] = z
    return out, -1


@kernel(nt.Tuple((O2, I))(A2, O2))
def rotation_vector_from_quaternion_rows(q, out):  # type: ignore[no-untyped-def]
    """``θ v/|v|`` with ``θ = 2 atan2(|v|, w)`` in ``[0, π]`` (series for ``|v| < 1e-6``)."""
    n = q.shape[0]
    for i in range(n):
        w, x, y, z, n2 = scaled4(q[i, 0], q[i, 1], q[i, 2], q[i, 3])
        if n2 < 0.0:
            return out, i
        f = 1.0 / math.sqrt(n2)
        w, x, y, z = canonical(w * f, x * f, y * f, z * f)
        s = norm3(x, y, z)
        if s < 1e-6:  # then w >= sqrt(1 - 1e-12), so 2/w is safe
            g = 2.0 / w * (1.0 - (s * s) / (3.0 * w * w))
        else:
            g = 2.0 * atan2(s, w) / s
        out[i, 0] = g * x
        out[i, 1] = g * y
        out[i, 2] = g * z
    return out, -1


# --------------------------------------------------------------------------------------------
# Euler angles: every sequence through the same two loops
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O2, I))(A2, I, I, I, I, I, I, O2))
def quaternion_from_euler_rows(ang, e0, e1, e2, c0, c1, c2, out):  # type: ignore[no-untyped-def]
    """``q = q_e0(θ_c0) q_e1(θ_c1) q_e2(θ_c2)``: three elementary turns, multiplied.

    Intrinsic ``"ABC"`` with angles ``(a, b, c)`` is ``q_A(a) q_B(b) q_C(c)``; extrinsic
    ``"abc"`` is ``q_c(c) q_b(b) q_a(a)``; the caller passes the axes ``e`` and the angle
    columns ``c`` in product order. The result has the canonical sign.
    """
    n = ang.shape[0]
    for i in range(n):
        aw, ax, ay, az = elementary(e0, ang[i, c0])
        bw, bx, by, bz = elementary(e1, ang[i, c1])
        cw, cx, cy, cz = elementary(e2, ang[i, c2])
        w, x, y, z = hamilton(aw, ax, ay, az, bw, bx, by, bz)
        w, x, y, z = hamilton(w, x, y, z, cw, cx, cy, cz)
        w, x, y, z = canonical(w, x, y, z)
        out[i, 0] = w
        out[i, 1] = x
        out[i, 2] = y
        out[i, 3] = z
        if w - w != 0.0:  # a non-finite angle
            return out, i
    return out, -1


@kernel(I(V1, I, I, I, I, I, I, O1))
def quaternion_from_euler_one(ang, e0, e1, e2, c0, c1, c2, out):  # type: ignore[no-untyped-def]
    """One triple (the formula of :func:`quaternion_from_euler_rows`)."""
    aw, ax, ay, az = elementary(e0, ang[c0])
    bw, bx, by, bz = elementary(e1, ang[c1])
    cw, cx, cy, cz = elementary(e2, ang[c2])
    w, x, y, z = hamilton(aw, ax, ay, az, bw, bx, by, bz)
    w, x, y, z = hamilton(w, x, y, z, cw, cx, cy, cz)
    w, x, y, z = canonical(w, x, y, z)
    out[0] = w
    out[1] = x
    out[2] = y
    out[3] = z
    return 0 if w - w != 0.0 else -1


@kernel(nt.Tuple((O2, I, I))(A2, I, I, I, B, B, S, O2))
def euler_from_quaternion_rows(q, i, j, k, symmetric, extrinsic, lock_tol, out):  # type: ignore[no-untyped-def]
    """Euler angles by Bernardes & Viollet (2022), the method of scipy.

    ``(i, j, k)`` are the extrinsic axis order (``k`` the third axis for a proper sequence).
    With ``(a, b, c, d)`` the permuted (for Tait-Bryan, also rotated) quaternion, the middle
    angle is ``2 atan2(|(c, d)|, |(a, b)|)`` and the outer ones ``θ+ ∓ θ-`` with
    ``θ+ = atan2(b, a)``, ``θ- = atan2(d, c)``. At gimbal lock (middle angle within
    ``lock_tol`` of 0 or π) the third angle is 0 and the first carries the rotation.
    Returns the angles, the number of locked rows, and ``bad``.

    The rows go in blocks of :data:`BLOCK`: gather ``(a, b, c, d)``, then the three
    arctangents in a loop of plain arithmetic that the compiler vectorises, then the
    gimbal-lock rule and the wrap to ``[-π, π]``.
    """
    n = q.shape[0]
    sign = (i - j) * (j - k) * (k - i) // 2
    first_col = 0 if extrinsic else 2
    third_col = 2 if extrinsic else 0
    qa = np.empty(BLOCK)
    qb = np.empty(BLOCK)
    qc = np.empty(BLOCK)
    qd = np.empty(BLOCK)
    nlock = 0
    for start in range(0, n, BLOCK):
        m = min(BLOCK, n - start)
        for t in range(m):
            r = start + t
            w, qi, qj, qk = q[r, 0], q[r, 1 + i], q[r, 1 + j], q[r, 1 + k]
            n2 = w * w + qi * qi + qj * qj + qk * qk
            if not (NORM2_LO < n2 < NORM2_HI):  # rescale (angles do not depend on |q|)
                big = max(max(abs(w), abs(qi)), max(abs(qj), abs(qk)))
                if n2 != n2 or not (0.0 < big < INF):
                    return out, nlock, r
                w, qi, qj, qk = w / big, qi / big, qj / big, qk / big
            if symmetric:
                qa[t], qb[t], qc[t], qd[t] = w, qi, qj, qk * sign
            else:
                qa[t], qb[t], qc[t], qd[t] = w - qj, qi + qk * sign, qj + w, qk * sign - qi
        for t in range(m):
            a, b, c, d = qa[t], qb[t], qc[t], qd[t]
            qa[t] = atan2(b, a)  # θ+
            qb[t] = atan2(d, c)  # θ-
            qc[t] = 2.0 * atan2(math.sqrt(c * c + d * d), math.sqrt(a * a + b * b))
        for t in range(m):
            hs, hd, mid = qa[t], qb[t], qc[t]
            first = hs - hd
            third = hs + hd
            if mid <= lock_tol or mid >= PI - lock_tol:
                nlock += 1
                if mid <= lock_tol:
                    locked = 2.0 * hs
                else:
                    locked = -2.0 * hd if extrinsic else 2.0 * hd
                if extrinsic:
                    first, third = locked, 0.0
                else:
                    first, third = 0.0, locked
            if not symmetric:
                third = third * sign
                mid -= HALF_PI
            r = start + t
            out[r, first_col] = first - np.rint(first * INV_TAU) * TAU
            out[r, third_col] = third - np.rint(third * INV_TAU) * TAU
            out[r, 1] = mid
    return out, nlock, -1


# --------------------------------------------------------------------------------------------
# Interpolation
# --------------------------------------------------------------------------------------------


@kernel(nt.Tuple((O2, I))(A2, A2, A1, O2))
def slerp_rows(q0, q1, t, out):  # type: ignore[no-untyped-def]
    """``sin((1-t)Ω)/sin Ω a + sin(tΩ)/sin Ω σb`` on the shorter arc, ``a, b`` the unit ends.

    ``Ω = 2 atan2(|a - σb|, |a + σb|)`` (accurate for nearby ends) and
    ``sin Ω = |a - σb| |a + σb| / 2``; for ``Ω = 0`` the weights are ``1 - t`` and ``t``.
    Rows go in blocks of :data:`BLOCK`: the unit ends first, then the weights in a loop of
    plain arithmetic that the compiler vectorises (``Ω <= π/2``, so for ``t`` in ``[0, 1]``
    both sines take the series of :func:`sin_half_pi`), then the blend.
    """
    n = out.shape[0]
    s0 = 1 if q0.shape[0] > 1 else 0
    s1 = 1 if q1.shape[0] > 1 else 0
    st = 1 if t.shape[0] > 1 else 0
    ends = np.empty((8, BLOCK))  # a and σb, one component per row
    chord = np.empty(BLOCK)
    other = np.empty(BLOCK)
    tb = np.empty(BLOCK)
    wa = np.empty(BLOCK)
    wb = np.empty(BLOCK)
    for start in range(0, n, BLOCK):
        m = min(BLOCK, n - start)
        inside = True
        for k in range(m):
            i = start + k
            r0, r1 = i * s0, i * s1
            aw, ax, ay, az, na = scaled4(q0[r0, 0], q0[r0, 1], q0[r0, 2], q0[r0, 3])
            bw, bx, by, bz, nb = scaled4(q1[r1, 0], q1[r1, 1], q1[r1, 2], q1[r1, 3])
            tt = t[i * st]
            if na < 0.0 or nb < 0.0 or tt - tt != 0.0:
                return out, i
            inside = inside and 0.0 <= tt <= 1.0
            fa = 1.0 / math.sqrt(na)
            fb = 1.0 / math.sqrt(nb)
            aw, ax, ay, az = aw * fa, ax * fa, ay * fa, az * fa
            if aw * bw + ax * bx + ay * by + az * bz < 0.0:
                fb = -fb
            bw, bx, by, bz = bw * fb, bx * fb, by * fb, bz * fb
            dw, dx, dy, dz = aw - bw, ax - bx, ay - by, az - bz
            sw, sx, sy, sz = aw + bw, ax + bx, ay + by, az + bz
            chord[k] = math.sqrt(dw * dw + dx * dx + dy * dy + dz * dz)
            other[k] = math.sqrt(sw * sw + sx * sx + sy * sy + sz * sz)
            ends[0, k], ends[1, k], ends[2, k], ends[3, k] = aw, ax, ay, az
            ends[4, k], ends[5, k], ends[6, k], ends[7, k] = bw, bx, by, bz
            tb[k] = tt
        if inside:
            for k in range(m):
                omega = 2.0 * atan2(chord[k], other[k])
                sin_omega = 0.5 * chord[k] * other[k]
                tw = tb[k] * omega
                if sin_omega == 0.0:
                    wa[k], wb[k] = 1.0 - tb[k], tb[k]
                else:
                    wa[k] = sin_half_pi(omega - tw) / sin_omega
                    wb[k] = sin_half_pi(tw) / sin_omega
        else:  # extrapolation: any angle
            for k in range(m):
                omega = 2.0 * atan2(chord[k], other[k])
                sin_omega = 0.5 * chord[k] * other[k]
                tw = tb[k] * omega
                if sin_omega == 0.0:
                    wa[k], wb[k] = 1.0 - tb[k], tb[k]
                else:
                    wa[k] = math.sin(omega - tw) / sin_omega
                    wb[k] = math.sin(tw) / sin_omega
        for k in range(m):
            i = start + k
            for c in range(4):
                out[i, c] = wa[k] * ends[c, k] + wb[k] * ends[4 + c, k]
    return out, -1


@kernel(nt.Tuple((O2, I, I))(A2, A2, A1, O2))
def nlerp_rows(q0, q1, t, out):  # type: ignore[no-untyped-def]
    """``normalize((1 - t) a + t σ b)``; ``bad``: a zero end (kind 0) or a zero blend (kind 1)."""
    n = out.shape[0]
    s0 = 1 if q0.shape[0] > 1 else 0
    s1 = 1 if q1.shape[0] > 1 else 0
    st = 1 if t.shape[0] > 1 else 0
    for i in range(n):
        r0, r1 = i * s0, i * s1
        aw, ax, ay, az, na = scaled4(q0[r0, 0], q0[r0, 1], q0[r0, 2], q0[r0, 3])
        bw, bx, by, bz, nb = scaled4(q1[r1, 0], q1[r1, 1], q1[r1, 2], q1[r1, 3])
        tt = t[i * st]
        if na < 0.0 or nb < 0.0 or tt - tt != 0.0:
            return out, i, 0
        fa = 1.0 / math.sqrt(na)
        fb = 1.0 / math.sqrt(nb)
        if aw * bw + ax * bx + ay * by + az * bz < 0.0:
            fb = -fb
        ua = (1.0 - tt) * fa
        ub = tt * fb
        w, x, y, z, n2 = scaled4(
            ua * aw + ub * bw, ua * ax + ub * bx, ua * ay + ub * by, ua * az + ub * bz
        )
        if n2 < 0.0:
            return out, i, 1
        f = 1.0 / math.sqrt(n2)
        out[i, 0] = w * f
        out[i, 1] = x * f
        out[i, 2] = y * f
        out[i, 3] = z * f
    return out, -1, 0


# --------------------------------------------------------------------------------------------
# Array-level helpers of the earlier numpy core (validated, finite input; raise on zero rows)
# --------------------------------------------------------------------------------------------


def _c(a: F64) -> F64:
    return np.ascontiguousarray(a, dtype=np.float64)


def _n(a: int, b: int) -> int:
    """Rows of the broadcast of ``a`` rows with ``b`` rows (each 1 or n)."""
    return 0 if min(a, b) == 0 else max(a, b)


def norm2_cols(q: F64) -> F64:
    """Squared norm of each row of a ``(k, 4)`` (or ``(k, 3)``) block."""
    with np.errstate(over="ignore", under="ignore"):
        return np.asarray(np.einsum("ij,ij->i", q, q))


def robust_norm(v: F64) -> F64:
    """Row norms of ``(k, m)`` without underflow or overflow of the squares."""
    n2 = norm2_cols(v)
    out = np.sqrt(n2)
    bad = ~((n2 > NORM2_LO) & (n2 < NORM2_HI))
    if bad.any():
        vb = v[bad]
        scale = np.abs(vb).max(axis=1)
        safe = np.where(scale > 0, scale, 1.0)
        out[bad] = np.sqrt(norm2_cols(vb / safe[:, None])) * scale
    return out


def multiply(p: F64, q: F64) -> F64:
    """Hamilton product of ``(n, 4)`` arrays, row by row."""
    pc, qc = _c(p), _c(q)
    out, bad = multiply_rows(pc, qc, np.empty((_n(len(pc), len(qc)), 4)))
    if bad >= 0:
        check_finite(p, "p", "quaternion")
        check_finite(q, "q", "quaternion")
    return out


def normalize(q: F64, name: str = "q", what: str = "quaternion") -> F64:
    """Unit rows of a ``(n, m)`` array of non-zero vectors."""
    flat = _c(q)
    out, bad = normalize_rows(flat, np.empty(flat.shape))
    if bad >= 0:
        check_finite(flat, name, what)
        raise_zero(name, what, bad)
    return out


def matrix_from_quaternion(q: F64, name: str = "q") -> F64:
    """Rotation matrices ``(n, 3, 3)`` of non-zero quaternions ``(n, 4)``."""
    flat = _c(q)
    out, bad = matrix_from_quaternion_rows(flat, np.empty((len(flat), 3, 3)))
    if bad >= 0:
        check_finite(flat, name, "quaternion")
        raise_zero(name, "quaternion", bad)
    return out


def rotate(q: F64, v: F64, name: str = "q") -> F64:
    """Rotate ``v[i]`` (``(n, 3)``) by non-zero quaternion ``q[i]`` (``(n, 4)``)."""
    qf, vf = _c(q), _c(v)
    out, bad = rotate_rows(qf, vf, np.empty((_n(len(qf), len(vf)), 3)))
    if bad >= 0:
        check_finite(qf, name, "quaternion")
        check_finite(vf, "v", "vector")
        if not qf[bad if qf.shape[0] > 1 else 0].any():
            raise_zero(name, "quaternion", bad)
        raise_overflow("v")
    return out


def raise_overflow(name: str) -> None:
    """A finite input whose result overflowed to inf."""
    raise ValueError(
        f"{name}: the result must be finite, got an overflow to inf for finite input of "
        f"magnitude near the float64 limit"
    )
