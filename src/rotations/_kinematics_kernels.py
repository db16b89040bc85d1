"""Compiled kernels of :mod:`rotations._kinematics` (imported on first use: numba imports SciPy).

Every kernel is compiled by :func:`rotations._jit.kernel`. Quaternions are scalar-first
``(w, x, y, z)``; the kernels compute in the dtype of their arrays (constants are passed in an
array of that dtype, so a float32 run stays float32).
"""

from __future__ import annotations

import math

from ._jit import inline_kernel, kernel

__all__ = ["integrate_quaternion", "qdot", "rk4_step"]


@kernel
def qdot(w, x, y, z, a, b, c, s, half):
    """``½ q ⊗ (0, ω)`` (s = 1) or ``½ (0, ω) ⊗ q`` (s = -1): ``(w', x', y', z')``."""
    # q ⊗ (0, v) = (-u·v, w v + u × v); (0, v) ⊗ q = (-u·v, w v - u × v)
    cx = y * c - z * b
    cy = z * a - x * c
    cz = x * b - y * a
    return (
        -half * (x * a + y * b + z * c),
        half * (w * a + s * cx),
        half * (w * b + s * cy),
        half * (w * c + s * cz),
    )


@inline_kernel
def rk4_step(w, x, y, z, a0, b0, c0, am, bm, cm, a1, b1, c1, s, half, dt, dt2, dt6, two):
    """One classical Runge-Kutta step of ``q̇ = qdot(q, ω)``, before renormalising.

    The rate is ``(a0, b0, c0)`` at the step's start, ``(am, bm, cm)`` at its middle and
    ``(a1, b1, c1)`` at its end (all three alike for a rate held over the step); ``dt2 = dt/2``
    and ``dt6 = dt/6``. Returns the new ``(w, x, y, z)``, not yet of unit norm.
    """
    k1w, k1x, k1y, k1z = qdot(w, x, y, z, a0, b0, c0, s, half)
    k2w, k2x, k2y, k2z = qdot(
        w + dt2 * k1w, x + dt2 * k1x, y + dt2 * k1y, z + dt2 * k1z, am, bm, cm, s, half
    )
    k3w, k3x, k3y, k3z = qdot(
        w + dt2 * k2w, x + dt2 * k2x, y + dt2 * k2y, z + dt2 * k2z, am, bm, cm, s, half
    )
    k4w, k4x, k4y, k4z = qdot(
        w + dt * k3w, x + dt * k3x, y + dt * k3y, z + dt * k3z, a1, b1, c1, s, half
    )
    return (
        w + dt6 * (k1w + two * (k2w + k3w) + k4w),
        x + dt6 * (k1x + two * (k2x + k3x) + k4x),
        y + dt6 * (k1y + two * (k2y + k3y) + k4y),
        z + dt6 * (k1z + two * (k2z + k3z) + k4z),
    )


@kernel
def integrate_quaternion(q0, omega, k, method, s, out):
    """Step ``q0`` through the rows of ``omega``; ``k`` holds constants in the arrays' dtype.

    ``k = (dt, dt/2, dt/6, 1/2, 2, 1, 1/48, 1/3840, small)``. Every step ends by dividing by
    the norm.
    """
    dt, dt2, dt6, half, two, one = k[0], k[1], k[2], k[3], k[4], k[5]
    c48, c3840, small = k[6], k[7], k[8]
    w, x, y, z = q0[0], q0[1], q0[2], q0[3]
    for i in range(omega.shape[0]):
        a, b, c = omega[i, 0], omega[i, 1], omega[i, 2]
        if method == 0:
            # q ⊗ Exp(ω dt) (body) or Exp(ω dt) ⊗ q (world), Exp(v) = (cos θ/2, sin(θ/2) v/θ)
            va, vb, vc = a * dt, b * dt, c * dt
            th = math.sqrt(va * va + vb * vb + vc * vc)
            if th < small:
                t2 = th * th
                f = half - t2 * c48 + t2 * t2 * c3840
            else:
                f = math.sin(half * th) / th
            dw, dx, dy, dz = math.cos(half * th), f * va, f * vb, f * vc
            if s == 1:
                pw, px, py, pz = w, x, y, z
                rw, rx, ry, rz = dw, dx, dy, dz
            else:
                pw, px, py, pz = dw, dx, dy, dz
                rw, rx, ry, rz = w, x, y, z
            nw = pw * rw - px * rx - py * ry - pz * rz
            nx = pw * rx + px * rw + py * rz - pz * ry
            ny = pw * ry - px * rz + py * rw + pz * rx
            nz = pw * rz + px * ry - py * rx + pz * rw
        elif method == 1:
            k1w, k1x, k1y, k1z = qdot(w, x, y, z, a, b, c, s, half)
            nw, nx, ny, nz = w + dt * k1w, x + dt * k1x, y + dt * k1y, z + dt * k1z
        elif method == 2:
            k1w, k1x, k1y, k1z = qdot(w, x, y, z, a, b, c, s, half)
            k2w, k2x, k2y, k2z = qdot(
                w + dt2 * k1w, x + dt2 * k1x, y + dt2 * k1y, z + dt2 * k1z, a, b, c, s, half
            )
            nw, nx, ny, nz = w + dt * k2w, x + dt * k2x, y + dt * k2y, z + dt * k2z
        else:
            nw, nx, ny, nz = rk4_step(
                w, x, y, z, a, b, c, a, b, c, a, b, c, s, half, dt, dt2, dt6, two
            )
        r = one / math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
        w, x, y, z = nw * r, nx * r, ny * r, nz * r
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = w, x, y, z
    return out
