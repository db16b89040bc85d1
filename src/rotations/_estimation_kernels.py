"""Compiled kernels behind estimation, averaging, shortest arc and swing-twist.

Every loop here is compiled with :func:`rotations._jit.kernel` (one set of compiler settings).
The inputs are already validated and normalised by the public functions in
:mod:`rotations._alignment`, :mod:`rotations._averaging` and :mod:`rotations._swing_twist`; the
kernels never check. The matrix (SVD) and quaternion (symmetric eigenvalue) paths both call
LAPACK through numba's ``np.linalg`` (``gesdd`` and ``syevd``), so they get the same care; QUEST
calls no LAPACK at all.

Conventions: Hamilton quaternions, scalar first ``(w, x, y, z)``, active rotations. The Wahba
problem is ``min_R ½ Σ wᵢ |aᵢ − R bᵢ|²``; its attitude profile matrix is ``B = Σ wᵢ aᵢ bᵢᵀ``
and the gain ``tr(R Bᵀ) = qᵀ K q`` defines Davenport's symmetric 4x4 ``K``.

This module imports numba (and with it scipy); :mod:`rotations` imports it lazily, inside the
functions that need it, so that ``import rotations`` still imports numpy only.
"""

from __future__ import annotations

import numpy as np

from ._jit import kernel

#: ``|û × v̂|`` at or below which the shortest arc treats unit vectors as (anti)parallel.
PARALLEL_EPS = 1e-15
#: Newton iterations QUEST allows itself on the characteristic quartic.
QUEST_MAX_ITER = 50


@kernel
def profile_matrix(a, b, w):  # pragma: no cover - compiled
    """``B = Σ wᵢ aᵢ bᵢᵀ`` of ``(n, 3)`` vectors and ``(n,)`` weights."""
    B = np.zeros((3, 3))
    for k in range(a.shape[0]):
        for i in range(3):
            wa = w[k] * a[k, i]
            for j in range(3):
                B[i, j] += wa * b[k, j]
    return B


@kernel
def davenport_matrix(B):  # pragma: no cover - compiled
    """Davenport's ``K`` (4x4) with ``qᵀ K q = tr(R(q) Bᵀ)`` for scalar-first ``q``."""
    K = np.empty((4, 4))
    sigma = B[0, 0] + B[1, 1] + B[2, 2]
    K[0, 0] = sigma
    z0 = B[2, 1] - B[1, 2]
    z1 = B[0, 2] - B[2, 0]
    z2 = B[1, 0] - B[0, 1]
    K[0, 1] = z0
    K[0, 2] = z1
    K[0, 3] = z2
    K[1, 0] = z0
    K[2, 0] = z1
    K[3, 0] = z2
    for i in range(3):
        for j in range(3):
            K[1 + i, 1 + j] = B[i, j] + B[j, i]
        K[1 + i, 1 + i] -= sigma
    return K


@kernel
def _det3(M):  # pragma: no cover - compiled
    return (
        M[0, 0] * (M[1, 1] * M[2, 2] - M[1, 2] * M[2, 1])
        - M[0, 1] * (M[1, 0] * M[2, 2] - M[1, 2] * M[2, 0])
        + M[0, 2] * (M[1, 0] * M[2, 1] - M[1, 1] * M[2, 0])
    )


@kernel
def kabsch(B):  # pragma: no cover - compiled
    """Rotation maximising ``tr(R Bᵀ)``: ``U diag(1, 1, d) Vᵀ`` with ``d = det(U Vᵀ)``."""
    u, _, vh = np.linalg.svd(B)
    d = 1.0 if _det3(u) * _det3(vh) > 0 else -1.0
    R = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            R[i, j] = u[i, 0] * vh[0, j] + u[i, 1] * vh[1, j] + d * u[i, 2] * vh[2, j]
    return R


@kernel
def top_eigenvector(K):  # pragma: no cover - compiled
    """Unit eigenvector of the largest eigenvalue of a symmetric 4x4 matrix (LAPACK syevd)."""
    _, v = np.linalg.eigh(K)
    return v[:, 3].copy()


@kernel
def _quest_lambda(B, lam0):  # pragma: no cover - compiled
    """Largest eigenvalue of K(B) by Newton's method on Shuster's quartic, from ``lam0``."""
    sigma = B[0, 0] + B[1, 1] + B[2, 2]
    _, z, kappa, delta, Sz, _ = _quest_terms(B)
    zz = z[0] * z[0] + z[1] * z[1] + z[2] * z[2]
    zSz = z[0] * Sz[0] + z[1] * Sz[1] + z[2] * Sz[2]
    zS2z = Sz[0] * Sz[0] + Sz[1] * Sz[1] + Sz[2] * Sz[2]
    ca = sigma * sigma - kappa
    cb = sigma * sigma + zz
    cc = delta + zSz
    cd = zS2z
    lam = lam0
    for _ in range(QUEST_MAX_ITER):
        lam2 = lam * lam
        f = lam2 * lam2 - (ca + cb) * lam2 - cc * lam + (ca * cb + cc * sigma - cd)
        fp = 4.0 * lam2 * lam - 2.0 * (ca + cb) * lam - cc
        if fp == 0.0:
            break
        step = f / fp
        lam -= step
        if abs(step) <= 1e-15 * abs(lam0):
            break
    return lam


@kernel
def _quest_terms(B):  # pragma: no cover - compiled
    """``S = B + Bᵀ``, ``z``, ``κ = tr adj S``, ``Δ = det S``, ``S z`` and ``S² z``."""
    S = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            S[i, j] = B[i, j] + B[j, i]
    z = np.empty(3)
    z[0] = B[2, 1] - B[1, 2]
    z[1] = B[0, 2] - B[2, 0]
    z[2] = B[1, 0] - B[0, 1]
    kappa = (
        S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]
        + S[0, 0] * S[2, 2] - S[0, 2] * S[2, 0]
        + S[1, 1] * S[2, 2] - S[1, 2] * S[2, 1]
    )  # fmt: skip
    delta = _det3(S)
    Sz = np.zeros(3)
    for i in range(3):
        for j in range(3):
            Sz[i] += S[i, j] * z[j]
    S2z = np.zeros(3)
    for i in range(3):
        for j in range(3):
            S2z[i] += S[i, j] * Sz[j]
    return S, z, kappa, delta, Sz, S2z


@kernel
def _quest_vector(B, lam):  # pragma: no cover - compiled
    """Un-normalised ``(γ, (αI + βS + S²) z)`` of K(B) at the eigenvalue ``lam``.

    It is the first column of ``adj(λI − K)``, whose length is ``|q₀|`` times a factor that
    does not depend on the frame: the longer it is, the better conditioned.
    """
    sigma = B[0, 0] + B[1, 1] + B[2, 2]
    _, z, kappa, delta, Sz, S2z = _quest_terms(B)
    alpha = lam * lam - sigma * sigma + kappa
    beta = lam - sigma
    q = np.empty(4)
    q[0] = (lam + sigma) * alpha - delta
    for i in range(3):
        q[1 + i] = alpha * z[i] + beta * Sz[i] + S2z[i]
    return q


@kernel
def quest(B, lam0):  # pragma: no cover - compiled
    """Shuster's QUEST with sequential rotations: the best conditioned of four frames.

    ``lam0`` is the starting point of Newton's iteration, an upper bound of the largest
    eigenvalue of ``K`` (``Σ wᵢ |aᵢ| |bᵢ|``). The eigenvalue does not depend on the frame; the
    closed-form eigenvector is computed in the given ``b`` frame and in the frames turned by π
    about x, y and z (``b' = Rᵢ b``, ``B' = B Rᵢ``, ``q = q' ⊗ eᵢ``), and the longest of the
    four un-normalised vectors (the largest ``|q₀'|``) is kept.
    """
    lam = _quest_lambda(B, lam0)
    best = _quest_vector(B, lam)
    best_n = best[0] * best[0] + best[1] * best[1] + best[2] * best[2] + best[3] * best[3]
    axis = 0
    for i in range(1, 4):
        Bp = B.copy()
        for c in range(3):
            if c != i - 1:
                for r in range(3):
                    Bp[r, c] = -Bp[r, c]
        p = _quest_vector(Bp, lam)
        pn = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]
        if pn > best_n:
            best, best_n, axis = p, pn, i
    p = best / np.sqrt(best_n)
    out = np.empty(4)
    if axis == 0:
        out[:] = p
    elif axis == 1:  # p ⊗ (0, 1, 0, 0)
        out[0], out[1], out[2], out[3] = -p[1], p[0], p[3], -p[2]
    elif axis == 2:  # p ⊗ (0, 0, 1, 0)
        out[0], out[1], out[2], out[3] = -p[2], -p[3], p[0], p[1]
    else:  # p ⊗ (0, 0, 0, 1)
        out[0], out[1], out[2], out[3] = -p[3], p[2], -p[1], p[0]
    return out


@kernel
def wahba_svd_batch(a, b, w):  # pragma: no cover - compiled
    """Kabsch rotation matrices ``(m, 3, 3)`` of ``m`` problems ``(m, n, 3)``, ``(m, n)``."""
    m = a.shape[0]
    out = np.empty((m, 3, 3))
    for k in range(m):
        out[k] = kabsch(profile_matrix(a[k], b[k], w[k]))
    return out


@kernel
def wahba_davenport_batch(a, b, w):  # pragma: no cover - compiled
    """Davenport q-method quaternions ``(m, 4)`` of ``m`` problems."""
    m = a.shape[0]
    out = np.empty((m, 4))
    for k in range(m):
        out[k] = top_eigenvector(davenport_matrix(profile_matrix(a[k], b[k], w[k])))
    return out


@kernel
def _gain_bound(a, b, w):  # pragma: no cover - compiled
    lam0 = 0.0
    for k in range(a.shape[0]):
        na = np.sqrt(a[k, 0] * a[k, 0] + a[k, 1] * a[k, 1] + a[k, 2] * a[k, 2])
        nb = np.sqrt(b[k, 0] * b[k, 0] + b[k, 1] * b[k, 1] + b[k, 2] * b[k, 2])
        lam0 += w[k] * na * nb
    return lam0


@kernel
def wahba_quest_batch(a, b, w):  # pragma: no cover - compiled
    """QUEST quaternions ``(m, 4)`` of ``m`` problems."""
    m = a.shape[0]
    out = np.empty((m, 4))
    for k in range(m):
        out[k] = quest(profile_matrix(a[k], b[k], w[k]), _gain_bound(a[k], b[k], w[k]))
    return out


@kernel
def quaternion_scatter(q, w):  # pragma: no cover - compiled
    """``Σ wᵢ qᵢ qᵢᵀ`` (4x4) of ``(n, 4)`` quaternions; only the sign-free products enter."""
    M = np.zeros((4, 4))
    for k in range(q.shape[0]):
        for i in range(4):
            wq = w[k] * q[k, i]
            for j in range(i, 4):
                M[i, j] += wq * q[k, j]
    for i in range(4):
        for j in range(i):
            M[i, j] = M[j, i]
    return M


@kernel
def chordal_mean_batch(q, w):  # pragma: no cover - compiled
    """Chordal mean quaternions ``(m, 4)`` of ``m`` sets ``(m, n, 4)``, weights ``(m, n)``."""
    m = q.shape[0]
    out = np.empty((m, 4))
    for k in range(m):
        out[k] = top_eigenvector(quaternion_scatter(q[k], w[k]))
    return out


@kernel
def projected_matrix_mean_batch(R, w):  # pragma: no cover - compiled
    """``m`` weighted sums of ``(m, n, 3, 3)`` rotation matrices, projected onto SO(3)."""
    m = R.shape[0]
    out = np.empty((m, 3, 3))
    for k in range(m):
        S = np.zeros((3, 3))
        for t in range(R.shape[1]):
            for i in range(3):
                for j in range(3):
                    S[i, j] += w[k, t] * R[k, t, i, j]
        out[k] = kabsch(S)
    return out


@kernel
def shortest_arc(u, v):  # pragma: no cover - compiled
    """Unit quaternions ``(n, 4)`` of the smallest rotations taking unit ``u[i]`` to ``v[i]``.

    ``w = |u + v| / 2`` and the vector part ``|u − v| / 2`` along ``u × v`` (with its rounding
    component along ``u`` removed): accurate near parallel and antiparallel input. When
    ``|u × v| <= PARALLEL_EPS`` the vectors are parallel (identity) or antiparallel to rounding;
    then the axis is ``eₖ × u`` normalised, with ``k`` the index of the smallest ``|uₖ|`` (the
    choice scipy's ``align_vectors`` makes).
    """
    n = u.shape[0]
    out = np.empty((n, 4))
    for i in range(n):
        ux, uy, uz = u[i, 0], u[i, 1], u[i, 2]
        vx, vy, vz = v[i, 0], v[i, 1], v[i, 2]
        cx = uy * vz - uz * vy
        cy = uz * vx - ux * vz
        cz = ux * vy - uy * vx
        # Remove the rounding component along u, which would tilt the axis by ~eps/|u × v|
        # near antiparallel input.
        cu = cx * ux + cy * uy + cz * uz
        cx -= cu * ux
        cy -= cu * uy
        cz -= cu * uz
        cn = np.sqrt(cx * cx + cy * cy + cz * cz)
        sx, sy, sz = ux + vx, uy + vy, uz + vz
        dx, dy, dz = ux - vx, uy - vy, uz - vz
        half_sum = 0.5 * np.sqrt(sx * sx + sy * sy + sz * sz)
        half_diff = 0.5 * np.sqrt(dx * dx + dy * dy + dz * dz)
        if cn > PARALLEL_EPS:
            f = half_diff / cn
            w, x, y, z = half_sum, f * cx, f * cy, f * cz
        elif ux * vx + uy * vy + uz * vz >= 0.0:
            w, x, y, z = 1.0, 0.0, 0.0, 0.0
        else:
            k = 0
            if abs(uy) < abs(ux):
                k = 1
            if abs(uz) < min(abs(ux), abs(uy)):
                k = 2
            if k == 0:  # e_x × u
                x, y, z = 0.0, -uz, uy
            elif k == 1:  # e_y × u
                x, y, z = uz, 0.0, -ux
            else:  # e_z × u
                x, y, z = -uy, ux, 0.0
            r = np.sqrt(x * x + y * y + z * z)
            w, x, y, z = 0.0, x / r, y / r, z / r
        norm = np.sqrt(w * w + x * x + y * y + z * z)
        out[i, 0] = w / norm
        out[i, 1] = x / norm
        out[i, 2] = y / norm
        out[i, 3] = z / norm
    return out


@kernel
def swing_twist(q, n):  # pragma: no cover - compiled
    """Swing and twist ``(k, 4)`` of unit ``q`` ``(k, 4)`` about unit axes ``n`` ``(k, 3)``.

    ``twist = (w, (v·n) n) / |(w, (v·n) n)|`` with ``w >= 0`` (and ``v·n > 0`` when ``w = 0``, so
    that the twist angle is in ``(−π, π]``), ``swing = q ⊗ twist*``; when
    ``w = v·n = 0`` (a half turn about an axis perpendicular to ``n``) the twist is the
    identity and the swing is ``q``.
    """
    k = q.shape[0]
    swing = np.empty((k, 4))
    twist = np.empty((k, 4))
    for i in range(k):
        w, x, y, z = q[i, 0], q[i, 1], q[i, 2], q[i, 3]
        nx, ny, nz = n[i, 0], n[i, 1], n[i, 2]
        d = x * nx + y * ny + z * nz
        r = np.sqrt(w * w + d * d)
        if r == 0.0:
            tw, tx, ty, tz = 1.0, 0.0, 0.0, 0.0
        else:
            # w > 0, or w = 0 with v·n > 0: the twist angle 2 atan2(t·n, t_w) lies in (−π, π]
            s = 1.0 / r if (w > 0.0 or (w == 0.0 and d > 0.0)) else -1.0 / r
            tw, tx, ty, tz = w * s, d * nx * s, d * ny * s, d * nz * s
        twist[i, 0], twist[i, 1], twist[i, 2], twist[i, 3] = tw, tx, ty, tz
        # swing = q ⊗ conj(twist)
        swing[i, 0] = w * tw + x * tx + y * ty + z * tz
        swing[i, 1] = -w * tx + x * tw - y * tz + z * ty
        swing[i, 2] = -w * ty + x * tz + y * tw - z * tx
        swing[i, 3] = -w * tz - x * ty + y * tx + z * tw
    return swing, twist
