"""Compiled kernels of :mod:`.integration` (imported on first use: numba imports SciPy).

The matrix schemes mirror the quaternion kernel of :mod:`rotations._kinematics_kernels` step for
step; every kernel is compiled by :func:`rotations._jit.kernel` and computes in its arrays' dtype.
"""

from __future__ import annotations

import math

import numpy as np

from .._jit import kernel
from .._kinematics_kernels import rk4_step

__all__ = ["gram_schmidt", "integrate_matrix", "mdot", "rk4_sampled"]


@kernel
def mdot(R, a, b, c, s, out):
    """``out = R [ω]x`` (s = 1: every row r becomes r x ω) or ``[ω]x R`` (s = -1: every column
    c becomes ω x c)."""
    if s == 1:
        for i in range(3):
            r0, r1, r2 = R[i, 0], R[i, 1], R[i, 2]
            out[i, 0] = r1 * c - r2 * b
            out[i, 1] = r2 * a - r0 * c
            out[i, 2] = r0 * b - r1 * a
    else:
        for j in range(3):
            c0, c1, c2 = R[0, j], R[1, j], R[2, j]
            out[0, j] = b * c2 - c * c1
            out[1, j] = c * c0 - a * c2
            out[2, j] = a * c1 - b * c0


@kernel
def gram_schmidt(R, one):
    """Re-orthonormalise ``R`` in place: e1 = c0/|c0|, e2 = the unit rest of c1, e3 = e1 x e2."""
    x0, y0, z0 = R[0, 0], R[1, 0], R[2, 0]
    r = one / math.sqrt(x0 * x0 + y0 * y0 + z0 * z0)
    x0, y0, z0 = x0 * r, y0 * r, z0 * r
    x1, y1, z1 = R[0, 1], R[1, 1], R[2, 1]
    d = x0 * x1 + y0 * y1 + z0 * z1
    x1, y1, z1 = x1 - d * x0, y1 - d * y0, z1 - d * z0
    r = one / math.sqrt(x1 * x1 + y1 * y1 + z1 * z1)
    x1, y1, z1 = x1 * r, y1 * r, z1 * r
    R[0, 0], R[1, 0], R[2, 0] = x0, y0, z0
    R[0, 1], R[1, 1], R[2, 1] = x1, y1, z1
    R[0, 2] = y0 * z1 - z0 * y1
    R[1, 2] = z0 * x1 - x0 * z1
    R[2, 2] = x0 * y1 - y0 * x1


@kernel
def integrate_matrix(R0, omega, k, method, s, out):
    """Step ``R0`` through the rows of ``omega``; ``k`` as in the quaternion kernel.

    ``k = (dt, dt/2, dt/6, 1/2, 2, 1, 1/6, 1/24, small)``.
    """
    dt, dt2, dt6, half, two, one = k[0], k[1], k[2], k[3], k[4], k[5]
    c6, c24, small = k[6], k[7], k[8]
    R = R0.copy()
    k1 = np.empty_like(R)
    k2 = np.empty_like(R)
    k3 = np.empty_like(R)
    k4 = np.empty_like(R)
    T = np.empty_like(R)
    D = np.empty_like(R)
    for n in range(omega.shape[0]):
        a, b, c = omega[n, 0], omega[n, 1], omega[n, 2]
        if method == 0:
            # Rodrigues: D = I + (sin θ/θ) K + ((1 - cos θ)/θ²) K², K = [ω dt]x
            va, vb, vc = a * dt, b * dt, c * dt
            t2 = va * va + vb * vb + vc * vc
            th = math.sqrt(t2)
            if th < small:
                f1 = one - t2 * c6
                f2 = half - t2 * c24
            else:
                f1 = math.sin(th) / th
                sh = math.sin(half * th)
                f2 = two * sh * sh / t2
            D[0, 0] = one - f2 * (vb * vb + vc * vc)
            D[1, 1] = one - f2 * (va * va + vc * vc)
            D[2, 2] = one - f2 * (va * va + vb * vb)
            D[0, 1] = f2 * va * vb - f1 * vc
            D[1, 0] = f2 * va * vb + f1 * vc
            D[0, 2] = f2 * va * vc + f1 * vb
            D[2, 0] = f2 * va * vc - f1 * vb
            D[1, 2] = f2 * vb * vc - f1 * va
            D[2, 1] = f2 * vb * vc + f1 * va
            for i in range(3):
                for j in range(3):
                    if s == 1:
                        T[i, j] = R[i, 0] * D[0, j] + R[i, 1] * D[1, j] + R[i, 2] * D[2, j]
                    else:
                        T[i, j] = D[i, 0] * R[0, j] + D[i, 1] * R[1, j] + D[i, 2] * R[2, j]
            for i in range(3):
                for j in range(3):
                    R[i, j] = T[i, j]
        elif method == 1:
            mdot(R, a, b, c, s, k1)
            for i in range(3):
                for j in range(3):
                    R[i, j] = R[i, j] + dt * k1[i, j]
        elif method == 2:
            mdot(R, a, b, c, s, k1)
            for i in range(3):
                for j in range(3):
                    T[i, j] = R[i, j] + dt2 * k1[i, j]
            mdot(T, a, b, c, s, k2)
            for i in range(3):
                for j in range(3):
                    R[i, j] = R[i, j] + dt * k2[i, j]
        else:
            mdot(R, a, b, c, s, k1)
            for i in range(3):
                for j in range(3):
                    T[i, j] = R[i, j] + dt2 * k1[i, j]
            mdot(T, a, b, c, s, k2)
            for i in range(3):
                for j in range(3):
                    T[i, j] = R[i, j] + dt2 * k2[i, j]
            mdot(T, a, b, c, s, k3)
            for i in range(3):
                for j in range(3):
                    T[i, j] = R[i, j] + dt * k3[i, j]
            mdot(T, a, b, c, s, k4)
            for i in range(3):
                for j in range(3):
                    R[i, j] = R[i, j] + dt6 * (k1[i, j] + two * (k2[i, j] + k3[i, j]) + k4[i, j])
        gram_schmidt(R, one)
        for i in range(3):
            for j in range(3):
                out[n, i, j] = R[i, j]
    return out


@kernel
def rk4_sampled(q0, omega, k, s, out):
    """RK4 on ``q̇`` with the rate sampled at each step's start, middle and end.

    ``omega`` has ``2n + 1`` rows: the rate at ``t_0, t_0 + h/2, t_1, t_1 + h/2, ..., t_n``.
    """
    dt, dt2, dt6, half, two, one = k[0], k[1], k[2], k[3], k[4], k[5]
    w, x, y, z = q0[0], q0[1], q0[2], q0[3]
    for i in range(out.shape[0]):
        a0, b0, c0 = omega[2 * i, 0], omega[2 * i, 1], omega[2 * i, 2]
        am, bm, cm = omega[2 * i + 1, 0], omega[2 * i + 1, 1], omega[2 * i + 1, 2]
        a1, b1, c1 = omega[2 * i + 2, 0], omega[2 * i + 2, 1], omega[2 * i + 2, 2]
        nw, nx, ny, nz = rk4_step(
            w, x, y, z, a0, b0, c0, am, bm, cm, a1, b1, c1, s, half, dt, dt2, dt6, two
        )
        r = one / math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
        w, x, y, z = nw * r, nx * r, ny * r, nz * r
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = w, x, y, z
    return out
