"""Curves of orientations through many keyframes: slerp, squad, Bézier and B-splines.

Conventions: scalar-first Hamilton unit quaternions ``(w, x, y, z)``; active rotations.
Keyframe ``q_i`` is placed at time ``t_i`` (``times``; ``None`` means ``t_i = i``), times
strictly increasing; the curve is defined on ``[t_0, t_{n-1}]``. Angular velocities are in
the world frame, in radians per unit of time.

Write ``L_i = log(q_i⁻¹ q_{i+1})`` for the half rotation vector of segment ``i`` (in the
body frame, where it is the same at both ends) and ``Δ_i = t_{i+1} - t_i`` for its duration.
Every curve below is built from slerp arcs, :func:`rotations.quaternion_log` and
:func:`rotations.quaternion_exp`:

* :func:`piecewise_slerp`: slerp on each segment. Interpolates; the angular velocity is
  constant on a segment and jumps at every interior keyframe (C⁰).
* :func:`squad_spline`: Shoemake's squad with the control points of Dam, Koch and Lillholm
  (1998), :func:`squad_control_points`. Interpolates; C¹ for equally spaced times only.
* :func:`timed_squad_spline`: squad with control points solved from the C¹ condition for the
  given durations (:func:`timed_squad_control_points`). Interpolates; C¹ for any times.
* :func:`bezier_spline`: cubic spherical Bézier segments evaluated by Shoemake's de Casteljau
  construction (:func:`de_casteljau`), inner control points from the key tangents
  :func:`key_tangents`. Interpolates; C¹ for any times.
* :func:`cumulative_bspline`: the cumulative cubic B-spline of Kim, Kim and Shin (1995), with
  the keys as control points. C² for any times, but it approximates: it does not pass
  through the interior keys.

End conditions: squad's end control points are the end keys (``s_0 = q_0``), and the Bézier
curve's end tangents are those of the end segments, ``L_0 / Δ_0`` and ``L_{n-2} / Δ_{n-2}``:
both curves leave the first key and reach the last one with the angular velocity of
piecewise slerp there. The B-spline adds one ghost control point at each end, by default the
reflection of the neighbouring key (``ends="reflect"``: ``q_{-1} = q_0 exp(-L_0)``), with ghost
knots that continue the end spacing; for equally spaced times it then starts at ``q_0`` and
ends at ``q_{n-1}`` with zero angular acceleration there. ``ends="repeat"`` repeats the end
keys instead, and the curve then reaches neither.

Every curve first makes the signs of the keys continuous (:func:`make_continuous`), so each
segment is the shorter arc. Only numpy is needed.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._axis_angle import rotation_vector_from_quaternion
from ._quaternion import quaternion_conjugate, quaternion_multiply, quaternion_normalize
from ._quaternion_exp import quaternion_exp, quaternion_log, quaternion_power
from ._validation import as_float_array, parse_choice, positive_arg, sequence_arg

F64 = NDArray[np.float64]
Curve = Callable[..., F64]

__all__ = [
    "angular_acceleration",
    "angular_velocity",
    "bezier_control_points",
    "bezier_spline",
    "cumulative_bspline",
    "cumulative_bspline_basis",
    "de_casteljau",
    "key_tangents",
    "make_continuous",
    "piecewise_slerp",
    "slerp_no_flip",
    "squad",
    "squad_control_points",
    "squad_spline",
    "timed_squad_control_points",
    "timed_squad_spline",
    "velocity_jumps",
]

#: End conditions of :func:`cumulative_bspline`.
BSPLINE_ENDS = ("reflect", "repeat")


# --------------------------------------------------------------------------- validation
def _unit(q: ArrayLike, name: str) -> F64:
    """Finite, non-zero quaternions of shape (..., 4), normalised (the package's own checks)."""
    return quaternion_normalize(as_float_array(q, name, (4,), "quaternion"))


def _keys(keys: ArrayLike) -> F64:
    q = _unit(keys, "keys")
    if q.ndim != 2 or len(q) < 2:
        raise ValueError(f"keys must have shape (n, 4) with n >= 2, got {q.shape}")
    return make_continuous(q)


def _times(times: ArrayLike | None, n: int) -> F64:
    """Key times, shape (n,), finite and strictly increasing; ``None`` gives ``0, 1, ..., n-1``."""
    if times is None:
        return np.arange(n, dtype=np.float64)
    ta = as_float_array(times, "times", (), "key time")
    if ta.shape != (n,):
        raise ValueError(
            f"times must have shape ({n},), one time per key, got shape {ta.shape}"
        )
    steps = np.diff(ta)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0))
        raise ValueError(
            "times must increase strictly, got "
            f"times[{i + 1}] = {ta[i + 1]!r} after times[{i}] = {ta[i]!r}"
        )
    return ta


def _locate(t: ArrayLike, times: F64) -> tuple[NDArray[np.intp], F64]:
    """Segment index and local parameter ``h`` in [0, 1] of times ``t``."""
    ta = as_float_array(t, "t", (), "curve time")
    if ta.size and (ta.min() < times[0] or ta.max() > times[-1]):
        raise ValueError(
            f"t must lie in [{times[0]:g}, {times[-1]:g}] (the first and last key times), "
            f"got values from {ta.min():g} to {ta.max():g}"
        )
    seg = np.clip(np.searchsorted(times, ta, side="right") - 1, 0, len(times) - 2)
    h = (ta - times[seg]) / (times[seg + 1] - times[seg])
    return seg, h


def _chords(q: F64) -> F64:
    """``L_i = log(q_i⁻¹ q_{i+1})``, shape (n - 1, 3)."""
    return quaternion_log(quaternion_multiply(quaternion_conjugate(q[:-1]), q[1:]))


# --------------------------------------------------------------------------- basics
def slerp_no_flip(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> F64:
    """Slerp along the great circle from ``q0`` to ``q1`` as given, ``q0 (q0⁻¹ q1)^t``.

    Unlike :func:`rotations.slerp` this does not replace ``q1`` by ``-q1`` when
    ``q0 · q1 < 0``: it is the arc squad needs between its control points, and the
    long way round when used on keyframes of opposite sign.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        Non-zero quaternions (normalised internally).
    t : array_like, shape (...)
        Interpolation parameters; everything broadcasts over the leading axes.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions.
    """
    a = _unit(q0, "q0")
    b = _unit(q1, "q1")
    return quaternion_multiply(
        a, quaternion_power(quaternion_multiply(quaternion_conjugate(a), b), t)
    )


def make_continuous(q: ArrayLike) -> F64:
    """Flip signs along a sequence so that consecutive quaternions have ``dot >= 0``.

    ``q`` and ``-q`` are the same rotation; choosing the signs this way makes every arc
    between neighbours the shorter one.

    Parameters
    ----------
    q : array_like, shape (..., n, 4)
        Sequences of non-zero quaternions (normalised internally).

    Returns
    -------
    q_cont : ndarray, shape (..., n, 4)
        The same rotations, unit length, the first of each sequence unchanged in sign.
    """
    u = quaternion_normalize(sequence_arg(q, "q", 1))
    dots = np.einsum("...i,...i->...", u[..., 1:, :], u[..., :-1, :])
    flips = np.cumprod(np.where(dots < 0, -1.0, 1.0), axis=-1)
    u[..., 1:, :] *= flips[..., None]
    return u


def piecewise_slerp(keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Slerp between consecutive keyframes.

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; angular velocity constant on each segment, jumping at keyframes.
    """
    q = _keys(keys)
    seg, h = _locate(t, _times(times, len(q)))
    return slerp_no_flip(q[seg], q[seg + 1], h)


# --------------------------------------------------------------------------- squad
def squad(q0: ArrayLike, q1: ArrayLike, s0: ArrayLike, s1: ArrayLike, h: ArrayLike) -> F64:
    """One squad segment, ``slerp(slerp(q0, q1, h), slerp(s0, s1, h), 2h(1 - h))``.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        End keyframes of the segment (``q0 · q1 >= 0`` expected).
    s0, s1 : array_like, shape (..., 4)
        Their control points (:func:`squad_control_points`).
    h : array_like, shape (...)
        Local parameter in ``[0, 1]``; everything broadcasts over the leading axes.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; ``q0`` at ``h = 0``, ``q1`` at ``h = 1``.
    """
    ha = np.asarray(h, dtype=np.float64)
    outer = slerp_no_flip(q0, q1, ha)
    inner = slerp_no_flip(s0, s1, ha)
    return slerp_no_flip(outer, inner, 2 * ha * (1 - ha))


def squad_control_points(keys: ArrayLike) -> F64:
    """Squad's intermediate control points ``s_i`` for equally spaced keyframes.

    ``s_i = q_i exp(-(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i-1})) / 4)`` at interior keyframes
    (Dam, Koch and Lillholm 1998, after Shoemake 1987), which makes the curve's derivative
    continuous there when the keys are equally spaced in time; ``s_0 = q_0`` and
    ``s_{n-1} = q_{n-1}`` (the end condition).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2``; signs are made continuous first
        (:func:`make_continuous`).

    Returns
    -------
    s : ndarray, shape (n, 4)
        Unit control quaternions.
    """
    q = _keys(keys)
    s = q.copy()
    if len(q) > 2:
        inv = quaternion_conjugate(q[1:-1])
        tangent = quaternion_log(quaternion_multiply(inv, q[2:])) + quaternion_log(
            quaternion_multiply(inv, q[:-2])
        )
        s[1:-1] = quaternion_multiply(q[1:-1], quaternion_exp(-tangent / 4))
    return s


def timed_squad_control_points(keys: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Squad's control points solved from the C¹ condition for the given key times.

    ``s_i = q_i exp(T_i)`` with ``T_i = (Δ_i L_{i-1} - Δ_{i-1} L_i) / (2 (Δ_{i-1} + Δ_i))``
    at interior keyframes (``L_i = log(q_i⁻¹ q_{i+1})``, ``Δ_i = t_{i+1} - t_i``); the end
    control points are the end keys. For equal durations this is
    :func:`squad_control_points`. The angular velocity at key ``i`` is then
    ``2 q_i (L_{i-1} + L_i) q_i* / (Δ_{i-1} + Δ_i)``, the same from both sides
    (:func:`rotations.symbolic.squad_c1_solution` derives both).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    s : ndarray, shape (n, 4)
        Unit control quaternions.
    """
    q = _keys(keys)
    dt = np.diff(_times(times, len(q)))
    s = q.copy()
    if len(q) > 2:
        L = _chords(q)
        d0, d1 = dt[:-1, None], dt[1:, None]
        T = (d1 * L[:-1] - d0 * L[1:]) / (2 * (d0 + d1))
        s[1:-1] = quaternion_multiply(q[1:-1], quaternion_exp(T))
    return s


def _squad_curve(q: F64, s: F64, t: ArrayLike, times: F64) -> F64:
    seg, h = _locate(t, times)
    return squad(q[seg], q[seg + 1], s[seg], s[seg + 1], h)


def squad_spline(keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Squad through all keyframes with the classic control points (:func:`squad_control_points`).

    Each segment runs its local parameter ``h = (t - t_i) / Δ_i`` from 0 to 1. With equally
    spaced times the angular velocity is continuous at the keys; with unequal times it
    jumps there, by a factor ``Δ_i / Δ_{i-1}`` in size (use :func:`timed_squad_spline`).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; the curve passes through every keyframe.
    """
    q = _keys(keys)
    tk = _times(times, len(q))
    return _squad_curve(q, squad_control_points(q), t, tk)


def timed_squad_spline(keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Squad with control points fitted to the key times (:func:`timed_squad_control_points`).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; the curve passes through every keyframe and its angular velocity
        is continuous there for any spacing of the times.
    """
    q = _keys(keys)
    tk = _times(times, len(q))
    return _squad_curve(q, timed_squad_control_points(q, tk), t, tk)


# --------------------------------------------------------------------------- Bézier
def key_tangents(keys: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Body-frame tangents ``v_i = q_i⁻¹ dq/dt`` at the keys (pure quaternions, vector parts).

    ``v_i = (L_{i-1} + L_i) / (Δ_{i-1} + Δ_i)`` at interior keys, the spherical analogue of
    the Catmull–Rom tangent; ``v_0 = L_0 / Δ_0`` and ``v_{n-1} = L_{n-2} / Δ_{n-2}`` at the
    ends. The body angular velocity is ``2 v_i``.

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    v : ndarray, shape (n, 3)
        Tangents in radians per unit time (half the body angular velocity).
    """
    q = _keys(keys)
    dt = np.diff(_times(times, len(q)))
    L = _chords(q)
    v = np.empty((len(q), 3))
    v[0] = L[0] / dt[0]
    v[-1] = L[-1] / dt[-1]
    v[1:-1] = (L[:-1] + L[1:]) / (dt[:-1] + dt[1:])[:, None]
    return v


def bezier_control_points(keys: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Control points of the cubic spherical Bézier segments through the keys.

    Segment ``i`` has control points ``q_i, a_i, b_{i+1}, q_{i+1}`` with
    ``a_i = q_i exp(Δ_i v_i / 3)`` and ``b_i = q_i exp(-Δ_{i-1} v_i / 3)``
    (:func:`key_tangents`), so that the de Casteljau curve leaves and enters each key with
    the tangent ``v_i`` per unit time.

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    control : ndarray, shape (n - 1, 4, 4)
        For each segment its four control quaternions in order.
    """
    q = _keys(keys)
    tk = _times(times, len(q))
    dt = np.diff(tk)
    v = key_tangents(q, tk)
    a = quaternion_multiply(q[:-1], quaternion_exp(dt[:, None] * v[:-1] / 3))
    b = quaternion_multiply(q[1:], quaternion_exp(-dt[:, None] * v[1:] / 3))
    return np.stack([q[:-1], a, b, q[1:]], axis=1)


def de_casteljau(control: ArrayLike, h: ArrayLike) -> F64:
    """Spherical Bézier curve by de Casteljau's construction with slerp (Shoemake 1985).

    Each round replaces the ``N`` points by the ``N - 1`` points
    ``slerp(p_k, p_{k+1}; h)`` (as given, :func:`slerp_no_flip`) until one is left.

    Parameters
    ----------
    control : array_like, shape (..., N, 4)
        Control quaternions, ``N >= 2`` (a curve of degree ``N - 1``).
    h : array_like, shape (...)
        Curve parameters in ``[0, 1]``; broadcast with the leading axes of ``control``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; the first control point at ``h = 0``, the last at ``h = 1``.
    """
    pts = quaternion_normalize(sequence_arg(control, "control", 2))
    ha = as_float_array(h, "h", (), "curve parameter")[..., None]
    while pts.shape[-2] > 1:
        pts = slerp_no_flip(pts[..., :-1, :], pts[..., 1:, :], ha)
    return pts[..., 0, :]


def bezier_spline(keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None) -> F64:
    """Cubic spherical Bézier spline through the keys (:func:`bezier_control_points`).

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 2`` (signs made continuous first).
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions; the curve passes through every keyframe and its angular velocity
        is continuous there.
    """
    q = _keys(keys)
    tk = _times(times, len(q))
    control = bezier_control_points(q, tk)
    seg, h = _locate(t, tk)
    return de_casteljau(control[seg], h)


# --------------------------------------------------------------------------- B-spline
def _bspline_knots(times: F64) -> F64:
    """Knots ``t_{-3}, ..., t_{n+2}``: the key times with three ghost knots at each end."""
    d0, d1 = times[1] - times[0], times[-1] - times[-2]
    ghost = np.arange(1.0, 4.0)
    return np.concatenate([times[0] - d0 * ghost[::-1], times, times[-1] + d1 * ghost])


def cumulative_bspline_basis(t: ArrayLike, times: ArrayLike) -> tuple[NDArray[np.intp], F64]:
    """Cumulative cubic B-spline basis at ``t`` for knots at the key times.

    With three ghost knots at each end continuing the end spacing, segment ``j``
    (``t_j <= t <= t_{j+1}``) has four non-zero B-splines ``N_{j-1}, ..., N_{j+2}`` (by the
    Cox–de Boor recursion; index = key, ``-1`` and ``n`` the ghosts). The cumulative basis
    is ``B̃_k = Σ_{l >= k} N_l``: ``B̃_{j-1} = 1`` and the three returned values
    ``B̃_j, B̃_{j+1}, B̃_{j+2}``. For unit spacing they are ``(5 + 3u - 3u² + u³) / 6``,
    ``(1 + 3u + 3u² - 2u³) / 6`` and ``u³ / 6`` with ``u = t - t_j``.

    Parameters
    ----------
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,)
        Strictly increasing key times, ``n >= 2``.

    Returns
    -------
    seg : ndarray of int, shape (...)
        Segment index ``j``.
    basis : ndarray, shape (..., 3)
        ``B̃_j, B̃_{j+1}, B̃_{j+2}`` at ``t``.
    """
    ta0 = as_float_array(times, "times", (), "key time")
    if ta0.ndim != 1 or len(ta0) < 2:
        raise ValueError(f"times must have shape (n,) with n >= 2, got shape {ta0.shape}")
    tk = _times(ta0, len(ta0))
    seg, _ = _locate(t, tk)
    x = as_float_array(t, "t", (), "curve time")
    knots = _bspline_knots(tk)
    s = seg + 3  # span index in the knot vector: knots[s] = t_j
    n_basis = [np.ones_like(x)]
    left, right = [None], [None]
    for j in range(1, 4):
        left.append(x - knots[s + 1 - j])
        right.append(knots[s + j] - x)
        saved = np.zeros_like(x)
        new = []
        for r in range(j):
            temp = n_basis[r] / (right[r + 1] + left[j - r])
            new.append(saved + right[r + 1] * temp)
            saved = left[j - r] * temp
        new.append(saved)
        n_basis = new
    nb = np.stack(n_basis, axis=-1)  # N_{j-1}, N_j, N_{j+1}, N_{j+2}
    cumulative = np.cumsum(nb[..., ::-1], axis=-1)[..., ::-1]
    return seg, cumulative[..., 1:]


def cumulative_bspline(
    keys: ArrayLike, t: ArrayLike, times: ArrayLike | None = None, ends: str = "reflect"
) -> F64:
    """Cumulative cubic B-spline of unit quaternions (Kim, Kim and Shin 1995).

    ``q(t) = q_{j-1} Π_{k=j}^{j+2} exp(B̃_k(t) log(q_{k-1}⁻¹ q_k))`` on segment ``j``, with
    the cumulative basis :func:`cumulative_bspline_basis` and the keys as control points. It
    is twice continuously differentiable for any key times but does not, in general, pass
    through the interior keys.

    Parameters
    ----------
    keys : array_like, shape (n, 4)
        Control quaternions, ``n >= 2`` (signs made continuous first).
    t : array_like, shape (...)
        Curve times in ``[t_0, t_{n-1}]``.
    times : array_like, shape (n,), optional
        Strictly increasing key times (the knots); default ``0, 1, ..., n - 1``.
    ends : {"reflect", "repeat"}
        Ghost control points: ``q_{-1} = q_0 exp(-L_0)`` and ``q_n = q_{n-1} exp(L_{n-2})``
        (reflections; the curve then starts and ends on the end keys for equal spacing), or
        the end keys repeated.

    Returns
    -------
    q : ndarray, shape (..., 4)
        Unit quaternions.
    """
    parse_choice(ends, "ends", BSPLINE_ENDS)
    q = _keys(keys)
    tk = _times(times, len(q))
    L = _chords(q)
    if ends == "reflect":
        first = quaternion_multiply(q[0], quaternion_exp(-L[0]))
        last = quaternion_multiply(q[-1], quaternion_exp(L[-1]))
    else:
        first, last = q[0], q[-1]
    P = np.concatenate([first[None], q, last[None]])  # P[k] is key k - 1
    omega = quaternion_log(quaternion_multiply(quaternion_conjugate(P[:-1]), P[1:]))  # key k
    seg, basis = cumulative_bspline_basis(t, tk)
    out = P[seg]
    for m in range(3):
        out = quaternion_multiply(out, quaternion_exp(basis[..., m, None] * omega[seg + m]))
    return out


# --------------------------------------------------------------------------- measuring
def angular_velocity(q: ArrayLike, dt: float | ArrayLike = 1.0) -> F64:
    """World-frame angular velocity of sampled orientations, by finite differences.

    ``ω_k = rotvec(q_{k+1} q_k⁻¹) / dt``: the rotation vector of the step from sample
    ``k`` to ``k + 1`` divided by the time step (exact for a constant angular velocity).

    Parameters
    ----------
    q : array_like, shape (..., n, 4)
        Orientation samples, ``n >= 2`` (normalised internally; signs do not matter).
    dt : float or array_like, shape (..., n - 1)
        Time step(s), positive.

    Returns
    -------
    omega : ndarray, shape (..., n - 1, 3)
        Angular velocity of each step, radians per unit time.
    """
    u = quaternion_normalize(sequence_arg(q, "q", 2))
    step = positive_arg(dt, "dt", "time step")
    rel = quaternion_multiply(u[..., 1:, :], quaternion_conjugate(u[..., :-1, :]))
    return rotation_vector_from_quaternion(rel) / step[..., None]


def angular_acceleration(q: ArrayLike, dt: float) -> F64:
    """World-frame angular acceleration of orientations sampled every ``dt``.

    Second differences: the change of :func:`angular_velocity` between consecutive steps
    divided by ``dt``. Where the angular velocity jumps (at a corner of piecewise slerp)
    this is ``jump / dt``: it grows without bound as ``dt`` shrinks.

    Parameters
    ----------
    q : array_like, shape (..., n, 4)
        Orientation samples, ``n >= 3``, equally spaced in time.
    dt : float
        The time step, positive.

    Returns
    -------
    alpha : ndarray, shape (..., m, 3)
        Angular acceleration at the ``m = n - 2`` interior samples, radians per unit time
        squared.
    """
    omega = angular_velocity(q, dt)
    if omega.shape[-2] < 2:
        raise ValueError(f"q must have shape (..., n, 4) with n >= 3, got {np.shape(q)}")
    return np.diff(omega, axis=-2) / dt


def velocity_jumps(
    curve: Curve, keys: ArrayLike, times: ArrayLike | None = None, eps: float = 1e-6
) -> F64:
    """Size of the jump in world angular velocity at each interior key.

    The angular velocity just before and just after ``t_i``, each extrapolated to ``t_i`` from
    one side by second-order one-sided differences: with ``ω_{±1/2}`` and ``ω_{±3/2}`` the
    :func:`angular_velocity` of the steps of length ``eps`` next to ``t_i`` and one further,
    ``ω(t_i^±) ≈ (3 ω_{±1/2} - ω_{±3/2}) / 2``. A curve whose angular velocity is continuous
    at ``t_i`` gives a value of the order of ``eps²`` times its third derivative (plus
    rounding, about ``1e-16 / eps``); a corner gives the jump itself.

    Parameters
    ----------
    curve : callable
        ``curve(keys, t, times)``, e.g. :func:`squad_spline`.
    keys : array_like, shape (n, 4)
        Keyframe quaternions, ``n >= 3``.
    times : array_like, shape (n,), optional
        Strictly increasing key times; default ``0, 1, ..., n - 1``.
    eps : float
        Difference step, positive and below a quarter of the shortest segment.

    Returns
    -------
    jumps : ndarray, shape (m,)
        ``|ω(t_i⁺) - ω(t_i⁻)|`` at the ``m = n - 2`` interior keys, radians per unit time.
    """
    q = _keys(keys)
    if len(q) < 3:
        raise ValueError(
            f"keys must have shape (n, 4) with n >= 3 for interior keys, got {q.shape}"
        )
    tk = _times(times, len(q))
    if not (np.isfinite(eps) and 0 < eps < np.diff(tk).min() / 4):
        raise ValueError(
            f"eps must be positive and below a quarter of the shortest segment, got {eps!r}"
        )
    inner = tk[1:-1, None] + eps * np.arange(-2.0, 3.0)
    w = angular_velocity(curve(q, inner, tk), eps)  # steps -3/2, -1/2, +1/2, +3/2
    before = 1.5 * w[:, 1] - 0.5 * w[:, 0]
    after = 1.5 * w[:, 2] - 0.5 * w[:, 3]
    return np.linalg.norm(after - before, axis=-1)
