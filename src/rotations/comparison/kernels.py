"""The comparison's candidates as compiled loops, every one written with the same care.

Each function below is one loop, compiled with :func:`rotations._jit.kernel` (the package's one
set of compiler settings), whose body is the formula as the book derives it, on scalars held in
registers: no temporaries, no argument checks, no allocation (every kernel writes into an
``out`` array the caller prepares). So a ratio of two of these kernels measures the two
representations' arithmetic and memory traffic, and nothing of numpy's way of evaluating a
formula (one pass over memory per elementwise operation). The inputs are assumed valid (unit
quaternions, rotation matrices) and contiguous float64; the comparison prepares them.

Conventions: Hamilton quaternions, scalar first ``(w, x, y, z)``; active rotations of column
vectors ``R @ p``; Euler angles intrinsic ``"ZYX"`` (yaw, pitch, roll), ``Rz(yaw) Ry(pitch)
Rx(roll)``.

:data:`KERNELS` lists, for each job and candidate, which kernel does it and the float64 words it
reads and writes per element (what the memory-traffic prediction of the comparison uses).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._jit import kernel

__all__ = [
    "KERNELS",
    "KernelSpec",
    "euler_compose_via_matrix",
    "euler_compose_via_quaternion",
    "integrate_matrix",
    "integrate_quaternion",
    "interpolate_matrix_geodesic",
    "interpolate_nlerp",
    "interpolate_slerp",
    "matrix_apply_each",
    "matrix_apply_one",
    "matrix_bjorck",
    "matrix_gram_schmidt",
    "matrix_multiply",
    "matrix_polar_svd",
    "quaternion_apply_each",
    "quaternion_apply_each_convert",
    "quaternion_apply_one",
    "quaternion_apply_one_convert",
    "quaternion_multiply",
    "quaternion_normalize",
    "warm_up",
]


# --- compose ----------------------------------------------------------------------------------


@kernel
def quaternion_multiply(p, q, out):  # pragma: no cover - compiled
    """Hamilton product ``p_i q_i`` of ``(n, 4)`` arrays into ``out``."""
    for i in range(p.shape[0]):
        w0, x0, y0, z0 = p[i, 0], p[i, 1], p[i, 2], p[i, 3]
        w1, x1, y1, z1 = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        out[i, 0] = w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1
        out[i, 1] = w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1
        out[i, 2] = w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1
        out[i, 3] = w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1


@kernel
def matrix_multiply(A, B, out):  # pragma: no cover - compiled
    """Matrix product ``A_i B_i`` of ``(n, 3, 3)`` arrays into ``out``."""
    for i in range(A.shape[0]):
        for r in range(3):
            a0, a1, a2 = A[i, r, 0], A[i, r, 1], A[i, r, 2]
            for c in range(3):
                out[i, r, c] = a0 * B[i, 0, c] + a1 * B[i, 1, c] + a2 * B[i, 2, c]


@kernel
def _clip1(x):  # pragma: no cover - compiled
    return -1.0 if x < -1.0 else (1.0 if x > 1.0 else x)


@kernel
def euler_compose_via_matrix(ea, eb, out):  # pragma: no cover - compiled
    """ZYX angles of ``R(ea_i) R(eb_i)``: both matrices, the five entries the angles need."""
    for i in range(ea.shape[0]):
        cy, sy = math.cos(ea[i, 0]), math.sin(ea[i, 0])
        cp, sp = math.cos(ea[i, 1]), math.sin(ea[i, 1])
        cr, sr = math.cos(ea[i, 2]), math.sin(ea[i, 2])
        a00, a01, a02 = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
        a10, a11, a12 = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
        a20, a21, a22 = -sp, cp * sr, cp * cr
        cy, sy = math.cos(eb[i, 0]), math.sin(eb[i, 0])
        cp, sp = math.cos(eb[i, 1]), math.sin(eb[i, 1])
        cr, sr = math.cos(eb[i, 2]), math.sin(eb[i, 2])
        b00, b01, b02 = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
        b10, b11, b12 = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
        b20, b21, b22 = -sp, cp * sr, cp * cr
        c00 = a00 * b00 + a01 * b10 + a02 * b20
        c10 = a10 * b00 + a11 * b10 + a12 * b20
        c20 = a20 * b00 + a21 * b10 + a22 * b20
        c21 = a20 * b01 + a21 * b11 + a22 * b21
        c22 = a20 * b02 + a21 * b12 + a22 * b22
        out[i, 0] = math.atan2(c10, c00)
        out[i, 1] = math.asin(_clip1(-c20))
        out[i, 2] = math.atan2(c21, c22)


@kernel
def euler_compose_via_quaternion(ea, eb, out):  # pragma: no cover - compiled
    """ZYX angles of ``q(ea_i) q(eb_i)``: both quaternions, their product, back to angles."""
    for i in range(ea.shape[0]):
        cy, sy = math.cos(0.5 * ea[i, 0]), math.sin(0.5 * ea[i, 0])
        cp, sp = math.cos(0.5 * ea[i, 1]), math.sin(0.5 * ea[i, 1])
        cr, sr = math.cos(0.5 * ea[i, 2]), math.sin(0.5 * ea[i, 2])
        w0 = cy * cp * cr + sy * sp * sr
        x0 = cy * cp * sr - sy * sp * cr
        y0 = cy * sp * cr + sy * cp * sr
        z0 = sy * cp * cr - cy * sp * sr
        cy, sy = math.cos(0.5 * eb[i, 0]), math.sin(0.5 * eb[i, 0])
        cp, sp = math.cos(0.5 * eb[i, 1]), math.sin(0.5 * eb[i, 1])
        cr, sr = math.cos(0.5 * eb[i, 2]), math.sin(0.5 * eb[i, 2])
        w1 = cy * cp * cr + sy * sp * sr
        x1 = cy * cp * sr - sy * sp * cr
        y1 = cy * sp * cr + sy * cp * sr
        z1 = sy * cp * cr - cy * sp * sr
        w = w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1
        x = w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1
        y = w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1
        z = w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1
        out[i, 0] = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        out[i, 1] = math.asin(_clip1(2.0 * (w * y - z * x)))
        out[i, 2] = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))


# --- rotate -----------------------------------------------------------------------------------


@kernel
def matrix_apply_one(R, v, out):  # pragma: no cover - compiled
    """``R v_i`` for one ``(3, 3)`` matrix and ``(n, 3)`` points."""
    r00, r01, r02 = R[0, 0], R[0, 1], R[0, 2]
    r10, r11, r12 = R[1, 0], R[1, 1], R[1, 2]
    r20, r21, r22 = R[2, 0], R[2, 1], R[2, 2]
    for i in range(v.shape[0]):
        a, b, c = v[i, 0], v[i, 1], v[i, 2]
        out[i, 0] = r00 * a + r01 * b + r02 * c
        out[i, 1] = r10 * a + r11 * b + r12 * c
        out[i, 2] = r20 * a + r21 * b + r22 * c


@kernel
def _rotate_by(w, x, y, z, a, b, c):  # pragma: no cover - compiled
    # t = 2 q_v x v;  v' = v + w t + q_v x t
    tx = 2.0 * (y * c - z * b)
    ty = 2.0 * (z * a - x * c)
    tz = 2.0 * (x * b - y * a)
    return (
        a + w * tx + (y * tz - z * ty),
        b + w * ty + (z * tx - x * tz),
        c + w * tz + (x * ty - y * tx),
    )


@kernel
def quaternion_apply_one(q, v, out):  # pragma: no cover - compiled
    """``q v_i q*`` for one unit quaternion ``(4,)`` and ``(n, 3)`` points, per point."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    for i in range(v.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _rotate_by(w, x, y, z, v[i, 0], v[i, 1], v[i, 2])


@kernel
def _matrix_of(w, x, y, z):  # pragma: no cover - compiled
    # The unit-quaternion matrix, diagonal 1 - 2(y^2 + z^2), as derived.
    return (
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
        2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
        2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y),
    )  # fmt: skip


@kernel
def quaternion_apply_one_convert(q, v, out):  # pragma: no cover - compiled
    """``q v_i q*`` for one unit quaternion: converted to a matrix once, then ``R v_i``."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _matrix_of(q[0], q[1], q[2], q[3])
    for i in range(v.shape[0]):
        a, b, c = v[i, 0], v[i, 1], v[i, 2]
        out[i, 0] = r00 * a + r01 * b + r02 * c
        out[i, 1] = r10 * a + r11 * b + r12 * c
        out[i, 2] = r20 * a + r21 * b + r22 * c


@kernel
def matrix_apply_each(R, v, out):  # pragma: no cover - compiled
    """``R_i v_i`` for ``(n, 3, 3)`` matrices and ``(n, 3)`` vectors."""
    for i in range(v.shape[0]):
        a, b, c = v[i, 0], v[i, 1], v[i, 2]
        out[i, 0] = R[i, 0, 0] * a + R[i, 0, 1] * b + R[i, 0, 2] * c
        out[i, 1] = R[i, 1, 0] * a + R[i, 1, 1] * b + R[i, 1, 2] * c
        out[i, 2] = R[i, 2, 0] * a + R[i, 2, 1] * b + R[i, 2, 2] * c


@kernel
def quaternion_apply_each(q, v, out):  # pragma: no cover - compiled
    """``q_i v_i q_i*`` for ``(n, 4)`` unit quaternions and ``(n, 3)`` vectors, per point."""
    for i in range(v.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _rotate_by(
            q[i, 0], q[i, 1], q[i, 2], q[i, 3], v[i, 0], v[i, 1], v[i, 2]
        )


@kernel
def quaternion_apply_each_convert(q, v, out):  # pragma: no cover - compiled
    """``q_i v_i q_i*``: each quaternion converted to a matrix, then ``R_i v_i``."""
    for i in range(v.shape[0]):
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = _matrix_of(q[i, 0], q[i, 1], q[i, 2], q[i, 3])
        a, b, c = v[i, 0], v[i, 1], v[i, 2]
        out[i, 0] = r00 * a + r01 * b + r02 * c
        out[i, 1] = r10 * a + r11 * b + r12 * c
        out[i, 2] = r20 * a + r21 * b + r22 * c


# --- renormalise ------------------------------------------------------------------------------


@kernel
def quaternion_normalize(q, out):  # pragma: no cover - compiled
    """``q_i / |q_i|`` (one reciprocal square root and four multiplications each)."""
    for i in range(q.shape[0]):
        w, x, y, z = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        s = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = w * s, x * s, y * s, z * s


@kernel
def _gram_schmidt(a0, a1, a2, b0, b1, b2):  # pragma: no cover - compiled
    s = 1.0 / math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
    e0, e1, e2 = a0 * s, a1 * s, a2 * s
    d = e0 * b0 + e1 * b1 + e2 * b2
    b0, b1, b2 = b0 - d * e0, b1 - d * e1, b2 - d * e2
    s = 1.0 / math.sqrt(b0 * b0 + b1 * b1 + b2 * b2)
    f0, f1, f2 = b0 * s, b1 * s, b2 * s
    return e0, e1, e2, f0, f1, f2, e1 * f2 - e2 * f1, e2 * f0 - e0 * f2, e0 * f1 - e1 * f0


@kernel
def matrix_gram_schmidt(R, out):  # pragma: no cover - compiled
    """Gram-Schmidt on the first two columns, the third their cross product."""
    for i in range(R.shape[0]):
        e0, e1, e2, f0, f1, f2, g0, g1, g2 = _gram_schmidt(
            R[i, 0, 0], R[i, 1, 0], R[i, 2, 0], R[i, 0, 1], R[i, 1, 1], R[i, 2, 1]
        )
        out[i, 0, 0], out[i, 1, 0], out[i, 2, 0] = e0, e1, e2
        out[i, 0, 1], out[i, 1, 1], out[i, 2, 1] = f0, f1, f2
        out[i, 0, 2], out[i, 1, 2], out[i, 2, 2] = g0, g1, g2


@kernel
def matrix_bjorck(R, out):  # pragma: no cover - compiled
    """One symmetric Björck step ``R (3I - RᵀR) / 2``."""
    for i in range(R.shape[0]):
        a00, a01, a02 = R[i, 0, 0], R[i, 0, 1], R[i, 0, 2]
        a10, a11, a12 = R[i, 1, 0], R[i, 1, 1], R[i, 1, 2]
        a20, a21, a22 = R[i, 2, 0], R[i, 2, 1], R[i, 2, 2]
        # S = (3I - RᵀR) / 2 is symmetric: six entries, each from a column dot product.
        s00 = 0.5 * (3.0 - (a00 * a00 + a10 * a10 + a20 * a20))
        s11 = 0.5 * (3.0 - (a01 * a01 + a11 * a11 + a21 * a21))
        s22 = 0.5 * (3.0 - (a02 * a02 + a12 * a12 + a22 * a22))
        s01 = -0.5 * (a00 * a01 + a10 * a11 + a20 * a21)
        s02 = -0.5 * (a00 * a02 + a10 * a12 + a20 * a22)
        s12 = -0.5 * (a01 * a02 + a11 * a12 + a21 * a22)
        out[i, 0, 0] = a00 * s00 + a01 * s01 + a02 * s02
        out[i, 0, 1] = a00 * s01 + a01 * s11 + a02 * s12
        out[i, 0, 2] = a00 * s02 + a01 * s12 + a02 * s22
        out[i, 1, 0] = a10 * s00 + a11 * s01 + a12 * s02
        out[i, 1, 1] = a10 * s01 + a11 * s11 + a12 * s12
        out[i, 1, 2] = a10 * s02 + a11 * s12 + a12 * s22
        out[i, 2, 0] = a20 * s00 + a21 * s01 + a22 * s02
        out[i, 2, 1] = a20 * s01 + a21 * s11 + a22 * s12
        out[i, 2, 2] = a20 * s02 + a21 * s12 + a22 * s22


@kernel
def matrix_polar_svd(R, out):  # pragma: no cover - compiled
    """The nearest rotation ``U diag(1, 1, det(U Vᵀ)) Vᵀ`` from LAPACK's SVD of each matrix."""
    for i in range(R.shape[0]):
        u, _, vt = np.linalg.svd(R[i])
        d = np.linalg.det(u) * np.linalg.det(vt)
        if d < 0.0:
            for r in range(3):
                u[r, 2] = -u[r, 2]
        for r in range(3):
            for c in range(3):
                out[i, r, c] = u[r, 0] * vt[0, c] + u[r, 1] * vt[1, c] + u[r, 2] * vt[2, c]


# --- integrate angular velocity ---------------------------------------------------------------


@kernel
def integrate_quaternion(q0, omega, dt, renorm_every, out):  # pragma: no cover - compiled
    """``q <- q exp(omega_k dt / 2)`` for each row of ``omega`` (body rates), renormalised
    every ``renorm_every`` steps; the final quaternion into ``out`` ``(4,)``."""
    w, x, y, z = q0[0], q0[1], q0[2], q0[3]
    half = 0.5 * dt
    for k in range(omega.shape[0]):
        ox, oy, oz = omega[k, 0], omega[k, 1], omega[k, 2]
        n = math.sqrt(ox * ox + oy * oy + oz * oz)
        c = math.cos(half * n)
        s = math.sin(half * n) / n if n > 0.0 else half
        dw, dx, dy, dz = c, s * ox, s * oy, s * oz
        w, x, y, z = (
            w * dw - x * dx - y * dy - z * dz,
            w * dx + x * dw + y * dz - z * dy,
            w * dy - x * dz + y * dw + z * dx,
            w * dz + x * dy - y * dx + z * dw,
        )
        if (k + 1) % renorm_every == 0:
            s = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
            w, x, y, z = w * s, x * s, y * s, z * s
    out[0], out[1], out[2], out[3] = w, x, y, z


@kernel
def integrate_matrix(R0, omega, dt, renorm_every, out):  # pragma: no cover - compiled
    """``R <- R exp(dt [omega_k]x)`` (Rodrigues) for each row of ``omega`` (body rates),
    renormalised by Gram-Schmidt every ``renorm_every`` steps; the final matrix into ``out``."""
    r00, r01, r02 = R0[0, 0], R0[0, 1], R0[0, 2]
    r10, r11, r12 = R0[1, 0], R0[1, 1], R0[1, 2]
    r20, r21, r22 = R0[2, 0], R0[2, 1], R0[2, 2]
    for k in range(omega.shape[0]):
        ox, oy, oz = omega[k, 0], omega[k, 1], omega[k, 2]
        n = math.sqrt(ox * ox + oy * oy + oz * oz)
        inv = 1.0 / n if n > 0.0 else 0.0
        ux, uy, uz = ox * inv, oy * inv, oz * inv
        th = dt * n
        c, s = math.cos(th), math.sin(th)
        C = 1.0 - c
        # Rodrigues: I cos + [u]x sin + u u^T (1 - cos).
        xC, yC, zC = ux * C, uy * C, uz * C
        xs, ys, zs = ux * s, uy * s, uz * s
        xyC, xzC, yzC = ux * yC, ux * zC, uy * zC
        d00, d01, d02 = c + ux * xC, xyC - zs, xzC + ys
        d10, d11, d12 = xyC + zs, c + uy * yC, yzC - xs
        d20, d21, d22 = xzC - ys, yzC + xs, c + uz * zC
        r00, r01, r02 = (
            r00 * d00 + r01 * d10 + r02 * d20,
            r00 * d01 + r01 * d11 + r02 * d21,
            r00 * d02 + r01 * d12 + r02 * d22,
        )
        r10, r11, r12 = (
            r10 * d00 + r11 * d10 + r12 * d20,
            r10 * d01 + r11 * d11 + r12 * d21,
            r10 * d02 + r11 * d12 + r12 * d22,
        )
        r20, r21, r22 = (
            r20 * d00 + r21 * d10 + r22 * d20,
            r20 * d01 + r21 * d11 + r22 * d21,
            r20 * d02 + r21 * d12 + r22 * d22,
        )
        if (k + 1) % renorm_every == 0:
            r00, r10, r20, r01, r11, r21, r02, r12, r22 = _gram_schmidt(
                r00, r10, r20, r01, r11, r21
            )
    out[0, 0], out[0, 1], out[0, 2] = r00, r01, r02
    out[1, 0], out[1, 1], out[1, 2] = r10, r11, r12
    out[2, 0], out[2, 1], out[2, 2] = r20, r21, r22


# --- interpolate ------------------------------------------------------------------------------


@kernel
def interpolate_slerp(q0, q1, t, out):  # pragma: no cover - compiled
    """Slerp from ``q0_i`` to ``q1_i`` (shorter arc) at ``t_i``."""
    for i in range(q0.shape[0]):
        a0, a1, a2, a3 = q0[i, 0], q0[i, 1], q0[i, 2], q0[i, 3]
        b0, b1, b2, b3 = q1[i, 0], q1[i, 1], q1[i, 2], q1[i, 3]
        d = a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3
        if d < 0.0:
            d, b0, b1, b2, b3 = -d, -b0, -b1, -b2, -b3
        ti = t[i]
        if d > 0.9995:
            # Nearly equal: the normalised linear blend agrees with slerp to rounding.
            ka, kb = 1.0 - ti, ti
        else:
            th = math.acos(d)
            s = 1.0 / math.sin(th)
            ka, kb = math.sin((1.0 - ti) * th) * s, math.sin(ti * th) * s
        w, x, y, z = ka * a0 + kb * b0, ka * a1 + kb * b1, ka * a2 + kb * b2, ka * a3 + kb * b3
        if d > 0.9995:
            s = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
            w, x, y, z = w * s, x * s, y * s, z * s
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = w, x, y, z


@kernel
def interpolate_nlerp(q0, q1, t, out):  # pragma: no cover - compiled
    """Normalised linear blend of ``q0_i`` and ``q1_i`` (shorter arc) at ``t_i``."""
    for i in range(q0.shape[0]):
        a0, a1, a2, a3 = q0[i, 0], q0[i, 1], q0[i, 2], q0[i, 3]
        b0, b1, b2, b3 = q1[i, 0], q1[i, 1], q1[i, 2], q1[i, 3]
        ti = t[i]
        kb = ti if a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3 >= 0.0 else -ti
        ka = 1.0 - ti
        w, x, y, z = ka * a0 + kb * b0, ka * a1 + kb * b1, ka * a2 + kb * b2, ka * a3 + kb * b3
        s = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = w * s, x * s, y * s, z * s


@kernel
def _axis_near_half_turn(m00, m01, m02, m10, m11, m12, m20, m21, m22, cth, wx, wy, wz):
    # pragma: no cover - compiled
    # Near a half turn the skew part vanishes: the axis from the symmetric part,
    # u u^T = (M - cos I) / (1 - cos), its sign from the skew part.
    k = 1.0 / (1.0 - cth)
    ux = math.sqrt(max((m00 - cth) * k, 0.0))
    uy = math.sqrt(max((m11 - cth) * k, 0.0))
    uz = math.sqrt(max((m22 - cth) * k, 0.0))
    if ux >= uy and ux >= uz:
        uy = math.copysign(uy, m01 + m10)
        uz = math.copysign(uz, m02 + m20)
        sgn = wx
    elif uy >= uz:
        ux = math.copysign(ux, m01 + m10)
        uz = math.copysign(uz, m12 + m21)
        sgn = wy
    else:
        ux = math.copysign(ux, m02 + m20)
        uy = math.copysign(uy, m12 + m21)
        sgn = wz
    nu = 1.0 / math.sqrt(ux * ux + uy * uy + uz * uz)
    if sgn < 0.0:
        nu = -nu
    return ux * nu, uy * nu, uz * nu


@kernel
def interpolate_matrix_geodesic(R0, R1, t, out):  # pragma: no cover - compiled
    """The matrix geodesic ``R0_i exp(t_i log(R0_iᵀ R1_i))`` (principal logarithm)."""
    for i in range(R0.shape[0]):
        a00, a01, a02 = R0[i, 0, 0], R0[i, 0, 1], R0[i, 0, 2]
        a10, a11, a12 = R0[i, 1, 0], R0[i, 1, 1], R0[i, 1, 2]
        a20, a21, a22 = R0[i, 2, 0], R0[i, 2, 1], R0[i, 2, 2]
        b00, b01, b02 = R1[i, 0, 0], R1[i, 0, 1], R1[i, 0, 2]
        b10, b11, b12 = R1[i, 1, 0], R1[i, 1, 1], R1[i, 1, 2]
        b20, b21, b22 = R1[i, 2, 0], R1[i, 2, 1], R1[i, 2, 2]
        # M = R0^T R1
        m00 = a00 * b00 + a10 * b10 + a20 * b20
        m01 = a00 * b01 + a10 * b11 + a20 * b21
        m02 = a00 * b02 + a10 * b12 + a20 * b22
        m10 = a01 * b00 + a11 * b10 + a21 * b20
        m11 = a01 * b01 + a11 * b11 + a21 * b21
        m12 = a01 * b02 + a11 * b12 + a21 * b22
        m20 = a02 * b00 + a12 * b10 + a22 * b20
        m21 = a02 * b01 + a12 * b11 + a22 * b21
        m22 = a02 * b02 + a12 * b12 + a22 * b22
        # log: the angle from the trace and the skew part, the axis from the skew part.
        cth = 0.5 * (m00 + m11 + m22 - 1.0)
        wx, wy, wz = 0.5 * (m21 - m12), 0.5 * (m02 - m20), 0.5 * (m10 - m01)
        sth = math.sqrt(wx * wx + wy * wy + wz * wz)
        th = math.atan2(sth, cth)
        if cth > -0.99:
            inv = 1.0 / sth if sth > 0.0 else 0.0
            ux, uy, uz = wx * inv, wy * inv, wz * inv
        else:
            ux, uy, uz = _axis_near_half_turn(
                m00, m01, m02, m10, m11, m12, m20, m21, m22, cth, wx, wy, wz
            )
        # exp(t th [u]x) by Rodrigues, then R0 times it.
        c, s = math.cos(t[i] * th), math.sin(t[i] * th)
        C = 1.0 - c
        xC, yC, zC = ux * C, uy * C, uz * C
        xs, ys, zs = ux * s, uy * s, uz * s
        xyC, xzC, yzC = ux * yC, ux * zC, uy * zC
        d00, d01, d02 = c + ux * xC, xyC - zs, xzC + ys
        d10, d11, d12 = xyC + zs, c + uy * yC, yzC - xs
        d20, d21, d22 = xzC - ys, yzC + xs, c + uz * zC
        out[i, 0, 0] = a00 * d00 + a01 * d10 + a02 * d20
        out[i, 0, 1] = a00 * d01 + a01 * d11 + a02 * d21
        out[i, 0, 2] = a00 * d02 + a01 * d12 + a02 * d22
        out[i, 1, 0] = a10 * d00 + a11 * d10 + a12 * d20
        out[i, 1, 1] = a10 * d01 + a11 * d11 + a12 * d21
        out[i, 1, 2] = a10 * d02 + a11 * d12 + a12 * d22
        out[i, 2, 0] = a20 * d00 + a21 * d10 + a22 * d20
        out[i, 2, 1] = a20 * d01 + a21 * d11 + a22 * d21
        out[i, 2, 2] = a20 * d02 + a21 * d12 + a22 * d22


# --- what each kernel reads and writes --------------------------------------------------------


@dataclass(frozen=True)
class KernelSpec:
    """One compiled candidate of the comparison.

    Attributes
    ----------
    group : str
        The job (``"compose"``, ``"rotate many points"``, ...).
    candidate : str
        Its name within the job.
    representation : str
        ``"quaternion"``, ``"matrix"`` or ``"Euler angles"``.
    words_read, words_written : int
        float64 numbers read and written per element (per point, per rotation, per step), the
        memory traffic the prediction uses; one rotation applied to every point is read once
        and counts zero per point.
    """

    group: str
    candidate: str
    representation: str
    words_read: int
    words_written: int

    @property
    def words(self) -> int:
        """Numbers moved per element."""
        return self.words_read + self.words_written


#: Every compiled candidate: (group, candidate) -> spec.
KERNELS = {
    (s.group, s.candidate): s
    for s in (
        KernelSpec("compose", "quaternion", "quaternion", 8, 4),
        KernelSpec("compose", "matrix", "matrix", 18, 9),
        KernelSpec("compose Euler angles", "matrix", "matrix", 18, 9),
        KernelSpec("compose Euler angles", "Euler angles, through matrices", "Euler angles", 6, 3),
        KernelSpec(
            "compose Euler angles", "Euler angles, through quaternions", "Euler angles", 6, 3
        ),
        KernelSpec("rotate many points", "matrix", "matrix", 3, 3),
        KernelSpec("rotate many points", "quaternion, per point", "quaternion", 3, 3),
        KernelSpec("rotate many points", "quaternion, convert once", "quaternion", 3, 3),
        KernelSpec("rotate one vector each", "matrix", "matrix", 12, 3),
        KernelSpec("rotate one vector each", "quaternion, per point", "quaternion", 7, 3),
        KernelSpec("rotate one vector each", "quaternion, convert each", "quaternion", 7, 3),
        KernelSpec("renormalise", "quaternion (divide by norm)", "quaternion", 4, 4),
        KernelSpec("renormalise", "matrix (Gram-Schmidt)", "matrix", 6, 9),
        KernelSpec("renormalise", "matrix (Björck step)", "matrix", 9, 9),
        KernelSpec("renormalise by SVD", "quaternion (divide by norm)", "quaternion", 4, 4),
        KernelSpec("renormalise by SVD", "matrix (SVD)", "matrix", 9, 9),
        KernelSpec("integration step", "quaternion", "quaternion", 3, 0),
        KernelSpec("integration step", "matrix", "matrix", 3, 0),
        KernelSpec("interpolate", "slerp", "quaternion", 9, 4),
        KernelSpec("interpolate", "nlerp", "quaternion", 9, 4),
        KernelSpec("interpolate", "matrix geodesic", "matrix", 19, 9),
    )
}


def warm_up() -> float:
    """Compile (or load from the cache) every kernel on tiny inputs; the seconds it took.

    Timings must never include compilation: the comparison calls this before timing.
    """
    import time

    t0 = time.perf_counter()
    q = np.array([[1.0, 0.0, 0.0, 0.0]])
    R = np.eye(3)[None].copy()
    v = np.ones((1, 3))
    e = np.zeros((1, 3))
    t = np.array([0.5])
    quaternion_multiply(q, q, np.empty((1, 4)))
    matrix_multiply(R, R, np.empty((1, 3, 3)))
    euler_compose_via_matrix(e, e, np.empty((1, 3)))
    euler_compose_via_quaternion(e, e, np.empty((1, 3)))
    matrix_apply_one(R[0], v, np.empty((1, 3)))
    quaternion_apply_one(q[0], v, np.empty((1, 3)))
    quaternion_apply_one_convert(q[0], v, np.empty((1, 3)))
    matrix_apply_each(R, v, np.empty((1, 3)))
    quaternion_apply_each(q, v, np.empty((1, 3)))
    quaternion_apply_each_convert(q, v, np.empty((1, 3)))
    quaternion_normalize(q, np.empty((1, 4)))
    matrix_gram_schmidt(R, np.empty((1, 3, 3)))
    matrix_bjorck(R, np.empty((1, 3, 3)))
    matrix_polar_svd(R, np.empty((1, 3, 3)))
    integrate_quaternion(q[0], v, 0.01, 100, np.empty(4))
    integrate_matrix(R[0], v, 0.01, 100, np.empty((3, 3)))
    interpolate_slerp(q, q, t, np.empty((1, 4)))
    interpolate_nlerp(q, q, t, np.empty((1, 4)))
    interpolate_matrix_geodesic(R, R, t, np.empty((1, 3, 3)))
    return time.perf_counter() - t0
