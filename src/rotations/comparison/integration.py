"""Integrating angular velocity as quaternions and as matrices: accuracy, order, cost and drift.

The matrix schemes here mirror :func:`rotations.integrate_angular_velocity` step for step, with
the same care: one compiled kernel (:func:`rotations._jit.kernel`, in
:mod:`._integration_kernels`, imported on first use) per representation, the same
constants in the arrays' own dtype, the same four schemes on ``Ṙ = R [ω]x`` (body) or
``Ṙ = [ω]x R`` (world), and a re-projection after every step (Gram-Schmidt on the columns for a
matrix, division by the norm for a quaternion).

The test motion is *coning* (Bortz 1971; Savage 1998): ``R(t) = Rz(Ωt) Rx(β) Rz(-Ωt)``, whose
body axis sweeps a cone of half-angle ``β`` about the world z axis at the rate ``Ω``. Its body
angular velocity ``Ω (-sin β sin Ωt, sin β cos Ωt, cos β - 1)`` has a constant size and a turning
direction, so successive rotations do not commute and any scheme that holds ``ω`` constant over a
step makes an error; the attitude is known in closed form, so that error can be measured.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._axis_angle import quaternion_from_axis_angle
from .._kinematics import (
    check_frame,
    check_method,
    check_steps,
    integrate_quaternion_kernel,
)
from .._matrix import matrix_from_quaternion, quaternion_from_matrix
from .._quaternion import quaternion_angle_distance, quaternion_multiply
from .._validation import as_float_array
from .timing import SideBySide, single_threaded_blas, time_side_by_side

F64 = NDArray[np.float64]

__all__ = [
    "ConingMotion",
    "ConvergenceResult",
    "convergence_study",
    "cost_accuracy",
    "fit_order",
    "gyro_drift",
    "integrate_angular_velocity_matrix",
    "matrix_angle_error",
    "sampled_rk4_study",
    "verdict_measurements",
]


def matrix_constants(dt: float, dtype: type = np.float64) -> np.ndarray:
    """The constants array ``k`` of the matrix kernel, in ``dtype``."""
    return np.array([dt, dt / 2, dt / 6, 0.5, 2.0, 1.0, 1.0 / 6.0, 1.0 / 24.0, 1e-4], dtype=dtype)


def integrate_matrix_kernel(
    R0: np.ndarray, omega: np.ndarray, dt: float, method: int, sign: int
) -> np.ndarray:
    """Run the compiled matrix kernel on validated arrays, in their dtype."""
    from ._integration_kernels import integrate_matrix

    dtype = omega.dtype.type
    out = np.empty((omega.shape[0], 3, 3), dtype=dtype)
    R = np.ascontiguousarray(R0, dtype=dtype)
    return integrate_matrix(R, np.ascontiguousarray(omega), matrix_constants(dt, dtype), method,
                             sign, out)  # fmt: skip


def integrate_angular_velocity_matrix(
    R0: ArrayLike,
    omega: ArrayLike,
    dt: float,
    frame: str = "body",
    method: str = "exact",
) -> F64:
    """The schemes of :func:`rotations.integrate_angular_velocity`, on rotation matrices.

    Convention: active rotations of column vectors, radians, seconds; ``frame="body"``:
    ``Ṙ = R [ω]x``, ``frame="world"``: ``Ṙ = [ω]x R``.

    Parameters
    ----------
    R0 : array_like, shape (3, 3)
        Initial attitude (a rotation matrix; re-orthonormalised by Gram-Schmidt first).
    omega : array_like, shape (n, 3)
        Angular velocity (rad/s) during each step, held constant over the step.
    dt : float
        Step length (s), positive.
    frame : {"body", "world"}
    method : {"exact", "euler", "midpoint", "rk4"}
        ``"exact"`` multiplies by Rodrigues' ``Exp(ω dt)``; the others are the Runge-Kutta
        schemes on ``Ṙ``. Every step ends with Gram-Schmidt on the columns.

    Returns
    -------
    ndarray, shape (n, 3, 3)
        Attitude after each step.

    Raises
    ------
    ValueError
        As :func:`rotations.integrate_angular_velocity`, and ``R0`` not of shape (3, 3).
    """
    code = check_method(method)
    sign = check_frame(frame)
    w, h = check_steps(omega, dt)
    R = as_float_array(R0, "R0", (3, 3), "rotation matrix")
    if R.shape != (3, 3):
        raise ValueError(f"R0: expected one matrix of shape (3, 3), got shape {R.shape}")
    from ._integration_kernels import gram_schmidt

    R = R.copy()
    gram_schmidt(R, 1.0)
    return integrate_matrix_kernel(R, w, h, code, sign)


def matrix_angle_error(R: ArrayLike, q: ArrayLike) -> F64:
    """Angle (rad) between rotation matrices ``R`` and quaternions ``q`` (via Shepperd)."""
    Ra = np.asarray(R, dtype=np.float64)
    return quaternion_angle_distance(quaternion_from_matrix(Ra, validate=False), q)


# ---- coning motion ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ConingMotion:
    """``R(t) = Rz(Ωt) Rx(β) Rz(-Ωt)``: the body z axis sweeps a cone of half-angle β.

    Attributes
    ----------
    beta : float
        Cone half-angle (rad).
    rate : float
        Coning rate Ω (rad/s).
    """

    beta: float = 0.3
    rate: float = 2 * np.pi

    def attitude(self, t: ArrayLike) -> F64:
        """Closed-form attitude quaternions at times ``t`` (shape (..., 4))."""
        t = np.asarray(t, dtype=np.float64)
        z = np.array([0.0, 0.0, 1.0])
        a = quaternion_from_axis_angle(z, self.rate * t)
        b = quaternion_from_axis_angle(np.array([1.0, 0.0, 0.0]), self.beta)
        return quaternion_multiply(
            quaternion_multiply(a, b), quaternion_from_axis_angle(z, -self.rate * t)
        )

    def angular_velocity(self, t: ArrayLike, frame: str = "body") -> F64:
        """Instantaneous ``ω(t)`` (rad/s, shape (..., 3)) in the body or world frame."""
        check_frame(frame)
        t = np.asarray(t, dtype=np.float64)
        sb, cb, W = math.sin(self.beta), math.cos(self.beta), self.rate
        z = (cb - 1.0) if frame == "body" else (1.0 - cb)
        return W * np.stack([-sb * np.sin(W * t), sb * np.cos(W * t), np.full_like(t, z)], axis=-1)

    def mean_rates(self, dt: float, n: int, frame: str = "body", t0: float = 0.0) -> F64:
        """Average of ``ω`` over each of ``n`` steps of length ``dt`` from ``t0``: ``Δθ / dt``.

        This is what an ideal rate-integrating gyroscope reports, the increment of the
        integrated rate over each sample period (closed form: the integral of sines).
        """
        check_frame(frame)
        t = t0 + dt * np.arange(n + 1)
        sb, cb, W = math.sin(self.beta), math.cos(self.beta), self.rate
        ct, st = np.cos(W * t), np.sin(W * t)
        z = (cb - 1.0) if frame == "body" else (1.0 - cb)
        return np.stack([sb * np.diff(ct) / dt, sb * np.diff(st) / dt, np.full(n, W * z)], axis=-1)


def fit_order(steps: ArrayLike, errors: ArrayLike, floor: float = 1e-11) -> float:
    """Slope of ``log(error)`` against ``log(step)``, fitted where the error is above ``floor``.

    Parameters
    ----------
    steps, errors : array_like, shape (m,)
    floor : float
        Errors at or below this are taken to be rounding, not truncation, and left out.

    Returns
    -------
    float
        The fitted order (nan if fewer than 3 points are above the floor).
    """
    h = np.asarray(steps, dtype=float)
    e = np.asarray(errors, dtype=float)
    keep = e > floor
    if keep.sum() < 3:
        return float("nan")
    return float(np.polyfit(np.log(h[keep]), np.log(e[keep]), 1)[0])


@dataclass(frozen=True)
class ConvergenceResult:
    """Errors at the final time of each scheme, for each step size.

    Attributes
    ----------
    steps : ndarray, shape (m,)
        Step sizes (s).
    duration : float
        Simulated time (s).
    truth : dict
        ``(representation, method)`` to the angle error (rad) against the closed-form coning
        attitude, shape (m,).
    held : dict
        Same keys: error against the exact solution of the *held* (piecewise-constant) rates,
        i.e. the quaternion ``"exact"`` scheme on the same input; the scheme's own truncation.
    orders_truth, orders_held : dict
        Fitted orders (:func:`fit_order`) of each.
    """

    steps: F64
    duration: float
    truth: dict
    held: dict
    orders_truth: dict
    orders_held: dict


def convergence_study(
    motion: ConingMotion | None = None,
    duration: float = 1.3,
    counts: ArrayLike | None = None,
    frame: str = "body",
) -> ConvergenceResult:
    """Every scheme, on both representations, on coning motion, at a range of step sizes.

    The input is :meth:`ConingMotion.mean_rates` (the gyroscope's increments), held constant
    over each step. The start attitude is the closed form at ``t = 0``.

    Parameters
    ----------
    motion : ConingMotion, optional
    duration : float
        Simulated time (s).
    counts : array_like of int, optional
        Numbers of steps; default 12 values from 8 to 16384, spaced by factors of two.
    frame : {"body", "world"}

    Returns
    -------
    ConvergenceResult
    """
    motion = motion or ConingMotion()
    counts = np.asarray(counts if counts is not None else 2 ** np.arange(3, 15), dtype=int)
    sign = check_frame(frame)
    q0 = motion.attitude(0.0)
    R0 = matrix_from_quaternion(q0)
    q_true = motion.attitude(duration)
    truth: dict = {}
    held: dict = {}
    for n in counts:
        h = duration / n
        w = motion.mean_rates(h, int(n), frame)
        q_held = integrate_quaternion_kernel(q0, w, h, 0, sign)[-1]
        for method, code in (("exact", 0), ("euler", 1), ("midpoint", 2), ("rk4", 3)):
            q = integrate_quaternion_kernel(q0, w, h, code, sign)[-1]
            R = integrate_matrix_kernel(R0, w, h, code, sign)[-1]
            dq = quaternion_angle_distance
            for rep, et, eh in (
                ("quaternion", dq(q, q_true), dq(q, q_held)),
                ("matrix", matrix_angle_error(R, q_true), matrix_angle_error(R, q_held)),
            ):
                truth.setdefault((rep, method), []).append(float(et))
                held.setdefault((rep, method), []).append(float(eh))
    steps = duration / counts
    truth = {k: np.asarray(v) for k, v in truth.items()}
    held = {k: np.asarray(v) for k, v in held.items()}
    return ConvergenceResult(
        steps=steps,
        duration=duration,
        truth=truth,
        held=held,
        orders_truth={k: fit_order(steps, v) for k, v in truth.items()},
        orders_held={k: fit_order(steps, v) for k, v in held.items() if k[1] != "exact"},
    )


def sampled_rk4_study(
    motion: ConingMotion | None = None, duration: float = 1.3, counts: ArrayLike | None = None
) -> dict:
    """RK4 on the quaternion, fed the *instantaneous* coning rate at its stage times.

    Unlike the schemes of :func:`integrate_angular_velocity`, which hold one rate per step,
    this one sees how the rate changes inside the step, so its error against the closed form
    can fall as ``h⁴``.

    Returns
    -------
    dict
        ``"steps"`` (s), ``"errors"`` (rad, against the closed form at ``duration``), ``"order"``.
    """
    from .._kinematics import quaternion_constants
    from ._integration_kernels import rk4_sampled

    motion = motion or ConingMotion()
    counts = np.asarray(counts if counts is not None else 2 ** np.arange(3, 15), dtype=int)
    q0 = motion.attitude(0.0)
    q_true = motion.attitude(duration)
    errors = []
    for n in counts:
        h = duration / n
        w = motion.angular_velocity(0.5 * h * np.arange(2 * n + 1))
        out = np.empty((int(n), 4))
        q = rk4_sampled(q0, w, quaternion_constants(h), 1, out)[-1]
        errors.append(float(quaternion_angle_distance(q, q_true)))
    steps = duration / counts
    return {"steps": steps, "errors": np.asarray(errors), "order": fit_order(steps, errors)}


# ---- cost against accuracy -------------------------------------------------------------------


def cost_accuracy(
    n_steps: int = 2_000,
    dt: float = 1e-3,
    repeats: int = 60,
    motion: ConingMotion | None = None,
    min_time: float = 1e-3,
    blocks_of: int = 5,
    methods: tuple[str, ...] = ("exact", "euler", "midpoint", "rk4"),
) -> dict:
    """Time every scheme on both representations side by side, and measure its accuracy.

    All eight kernels (two per method of ``methods``) integrate the same ``n_steps`` coning
    rates (body frame) at step ``dt``;
    :func:`~rotations.comparison.timing.time_side_by_side` interleaves their repeats. What is
    timed is the compiled loop alone (inputs prepared beforehand, validation excluded), i.e. the
    arithmetic and memory traffic of each representation's scheme, re-projection included.

    Parameters
    ----------
    n_steps : int
        Steps per call.
    dt : float
        Step (s).
    repeats : int
        Interleaved samples per kernel.
    motion : ConingMotion, optional
    min_time : float
        Target seconds per sample (short samples are less often interrupted by other load).
    blocks_of : int
        Number of blocks the repeats are split into for the interval.
    methods : tuple of str
        The schemes timed (default all four).

    Returns
    -------
    dict
        ``"ns_per_step"``: ``(rep, method)`` to the fastest sample's ns per step;
        ``"ratio"``: method to (matrix time / quaternion time) from the fastest samples;
        ``"ratio_interval"``: method to the (min, max) of the same ratio computed within each of
        ``blocks_of`` consecutive blocks of repeats; ``"ratio_median"``: method to the median of
        the per-repeat ratios (sensitive to load, kept for transparency);
        ``"error"``: ``(rep, method)`` to the angle error (rad) against the closed form after
        ``n_steps``; ``"n_steps"``, ``"dt"``, ``"repeats"``; ``"timing"``: the
        :class:`~rotations.comparison.timing.SideBySide` itself (candidates named
        ``"representation|method"``), whose interleaved per-repeat samples the verdict's
        bootstrap rule reads.
    """
    motion = motion or ConingMotion()
    w = motion.mean_rates(dt, n_steps)
    q0 = motion.attitude(0.0)
    R0 = matrix_from_quaternion(q0)
    q_true = motion.attitude(dt * n_steps)
    thunks = {}
    error = {}
    for method in methods:
        code = check_method(method)
        kq, km = (
            _thunk(integrate_quaternion_kernel, q0, w, dt, code),
            _thunk(integrate_matrix_kernel, R0, w, dt, code),
        )
        thunks[("quaternion", method)] = kq
        thunks[("matrix", method)] = km
        error[("quaternion", method)] = float(quaternion_angle_distance(kq()[-1], q_true))
        error[("matrix", method)] = float(matrix_angle_error(km()[-1], q_true))
    names = {f"{r}|{m}": f for (r, m), f in thunks.items()}
    with single_threaded_blas():
        res = time_side_by_side(names, n=n_steps, repeats=repeats, min_time=min_time)
    ratio, interval, median = {}, {}, {}
    for method in methods:
        tq = np.asarray(res.samples[f"quaternion|{method}"])
        tm = np.asarray(res.samples[f"matrix|{method}"])
        # On a shared machine a sample can only be slowed down, never sped up, so the fastest
        # sample of each kernel is the best estimate of its own cost; the blocks of repeats give
        # the spread of that estimate.
        ratio[method] = float(tm.min() / tq.min())
        blocks = np.array_split(np.arange(len(tq)), min(blocks_of, len(tq)))
        per_block = [tm[b].min() / tq[b].min() for b in blocks]
        interval[method] = (float(min(per_block)), float(max(per_block)))
        median[method] = float(np.median(tm / tq))
    ns = {k: min(res.samples[f"{k[0]}|{k[1]}"]) * 1e9 / n_steps for k in thunks}
    return {
        "ns_per_step": ns,
        "ratio": ratio,
        "ratio_interval": interval,
        "ratio_median": median,
        "error": error,
        "n_steps": n_steps,
        "dt": dt,
        "repeats": repeats,
        "timing": res,
    }


def _thunk(fn, start, w, dt, code):
    def run():
        return fn(start, w, dt, code, 1)

    return run


# ---- a simulated gyroscope -------------------------------------------------------------------


def gyro_drift(
    duration: float = 600.0,
    rate_hz: float = 1000.0,
    noise: float = 1e-3,
    bias: float = 2e-4,
    seed: int = 14,
    motion: ConingMotion | None = None,
    checkpoints: int = 60,
) -> dict:
    """Integrate a simulated gyroscope trace as quaternion and matrix, in float32 and float64.

    The gyroscope reports, every ``1/rate_hz`` seconds, the mean body rate of the coning motion
    over the sample period, plus a constant bias (a random direction, size ``bias`` rad/s) and
    white noise (``noise`` rad/s per axis per sample). Each trace is integrated by the exact
    (zeroth-order-hold) scheme of each representation and dtype.

    Parameters
    ----------
    duration : float
        Simulated seconds.
    rate_hz : float
        Sample rate.
    noise, bias : float
        Sensor noise (standard deviation per axis per sample) and bias size, rad/s.
    seed : int
        Seed of the noise and the bias direction.
    motion : ConingMotion, optional
        Default: half-angle 0.2 rad at 0.5 Hz.
    checkpoints : int
        Times at which the errors are recorded (evenly spaced, the last at ``duration``).

    Returns
    -------
    dict
        ``"t"``: checkpoint times; ``"truth_error"``: ``(rep, dtype)`` to the angle (rad) from
        the true attitude at each checkpoint; ``"arithmetic_error"``: the angle from the float64
        quaternion integration of the same trace (what the representation and dtype add);
        ``"clean_error"``: float64 quaternion integration of the noise- and bias-free trace
        against the truth (the zeroth-order hold's own coning error); ``"n_steps"``, ``"dt"``.
    """
    motion = motion or ConingMotion(beta=0.2, rate=np.pi)
    dt = 1.0 / rate_hz
    n = round(duration * rate_hz)
    rng = np.random.default_rng(seed)
    b = rng.normal(size=3)
    b *= bias / np.linalg.norm(b)
    clean = motion.mean_rates(dt, n)
    measured = clean + b + noise * rng.normal(size=(n, 3))
    idx = np.linspace(0, n, checkpoints + 1).astype(int)[1:] - 1
    t = (idx + 1) * dt
    q_true = motion.attitude(t)
    q0 = motion.attitude(0.0)
    R0 = matrix_from_quaternion(q0)
    ref = integrate_quaternion_kernel(q0, measured, dt, 0, 1)[idx]
    clean_q = integrate_quaternion_kernel(q0, clean, dt, 0, 1)[idx]
    truth_error, arithmetic_error = {}, {}
    for dname, dtype in (("float32", np.float32), ("float64", np.float64)):
        w = measured.astype(dtype)
        q = integrate_quaternion_kernel(q0.astype(dtype), w, dt, 0, 1)[idx].astype(np.float64)
        R = integrate_matrix_kernel(R0.astype(dtype), w, dt, 0, 1)[idx].astype(np.float64)
        truth_error[("quaternion", dname)] = quaternion_angle_distance(q, q_true)
        truth_error[("matrix", dname)] = matrix_angle_error(R, q_true)
        arithmetic_error[("quaternion", dname)] = quaternion_angle_distance(q, ref)
        arithmetic_error[("matrix", dname)] = matrix_angle_error(R, ref)
    return {
        "t": t,
        "truth_error": truth_error,
        "arithmetic_error": arithmetic_error,
        "clean_error": quaternion_angle_distance(clean_q, q_true),
        "n_steps": n,
        "dt": dt,
        "bias": bias,
        "noise": noise,
    }


# ---- the verdict's row -----------------------------------------------------------------------


def verdict_measurements(
    n_steps: int = 2_000,
    dt: float = 1e-3,
    repeats: int = 60,
    gyro_seconds: float = 600.0,
    cost: dict | None = None,
    gyro: dict | None = None,
    min_time: float = 1e-3,
) -> dict:
    """Measurements for the verdict's "integrate angular velocity" row, as a plain dict.

    The exact (zeroth-order-hold) scheme of each representation, compiled with the same care,
    timed side by side (:func:`cost_accuracy`), its error on coning motion, and the arithmetic
    drift of a long float32 gyroscope run (:func:`gyro_drift`).

    Parameters
    ----------
    n_steps, dt, repeats
        As :func:`cost_accuracy`.
    gyro_seconds : float
        Simulated seconds of :func:`gyro_drift`.
    min_time : float
        As :func:`cost_accuracy` (only the exact schemes are timed when measured here).
    cost, gyro : dict, optional
        Results of :func:`cost_accuracy` and :func:`gyro_drift` already computed (the chapter's),
        used instead of measuring again.

    Returns
    -------
    dict
        ``"integration_ns"``: ``{"quaternion": ns, "matrix": ns}`` per step (fastest sample);
        ``"integration_ratio"``: matrix time over quaternion time (fastest samples);
        ``"integration_ratio_interval"``: its (min, max) over blocks of repeats;
        ``"integration_angle_error"``: ``{"quaternion": rad, "matrix": rad}``, the angle from
        the closed-form coning attitude after ``n_steps`` noise-free float64 steps of ``dt``;
        ``"integration_drift_float32"``: ``{"quaternion": rad, "matrix": rad}``, the angle
        between the float32 and the float64 integration of the same ``gyro_seconds`` gyroscope
        trace at 1 kHz (the arithmetic drift of each representation in single precision);
        ``"integration_steps"``, ``"integration_gyro_steps"``, ``"integration_repeats"``;
        ``"integration_timing"``: the exact schemes' interleaved samples as a
        :class:`~rotations.comparison.timing.SideBySide` with candidates ``"quaternion"`` and
        ``"matrix"`` (for :func:`rotations.comparison.verdict.timing_row`).
    """
    if cost is None:
        cost = cost_accuracy(n_steps=n_steps, dt=dt, repeats=repeats, min_time=min_time,
                             methods=("exact",))  # fmt: skip
    ca = cost
    g = gyro if gyro is not None else gyro_drift(duration=gyro_seconds)
    res = ca["timing"]
    names = {r: f"{r}|exact" for r in ("quaternion", "matrix")}
    timing = SideBySide(
        n=res.n,
        repeats=res.repeats,
        seconds={r: res.seconds[k] for r, k in names.items()},
        samples={r: list(res.samples[k]) for r, k in names.items()},
        number={r: res.number[k] for r, k in names.items()},
    )
    return {
        "integration_ns": {r: ca["ns_per_step"][(r, "exact")] for r in ("quaternion", "matrix")},
        "integration_ratio": ca["ratio"]["exact"],
        "integration_ratio_interval": ca["ratio_interval"]["exact"],
        "integration_angle_error": {r: ca["error"][(r, "exact")] for r in ("quaternion", "matrix")},
        "integration_drift_float32": {
            r: float(g["arithmetic_error"][(r, "float32")][-1]) for r in ("quaternion", "matrix")
        },
        "integration_steps": ca["n_steps"],
        "integration_gyro_steps": g["n_steps"],
        "integration_repeats": ca["repeats"],
        "integration_timing": timing,
    }
