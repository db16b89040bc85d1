"""How evenly four interpolation methods move between two rotations.

For seeded random pairs of rotations each method is sampled at evenly spaced parameters
``t``; the angle between consecutive samples over the parameter step is the angular speed. A
constant-speed method has a flat speed profile; the *speed variation* ``(max - min) / mean`` of
the profile measures how far a method is from that, and the *excess length* ``path / geodesic - 1``
how far it strays from the shortest path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import (
    euler_from_quaternion,
    euler_lerp,
    matrix_from_quaternion,
    matrix_lerp,
    nearest_rotation_matrix,
    nlerp,
    quaternion_angle_distance,
    quaternion_from_matrix,
    random_quaternion,
    slerp,
)

__all__ = [
    "METHODS",
    "InterpolationQuality",
    "geodesic_quality",
    "interpolation_paths",
    "interpolation_quality",
]

METHODS = ("Euler-angle lerp", "matrix lerp + SVD", "nlerp", "slerp")


def interpolation_paths(q0: np.ndarray, q1: np.ndarray, t: np.ndarray, seq: str = "ZYX") -> dict:
    """The four interpolated paths between ``q0[i]`` and ``q1[i]`` as quaternions.

    Parameters
    ----------
    q0, q1 : ndarray, shape (n, 4)
        End rotations.
    t : ndarray, shape (m,)
        Parameters in ``[0, 1]``.
    seq : str
        Euler sequence used by the Euler-angle method.

    Returns
    -------
    dict
        Method name (see :data:`METHODS`) to an array of shape ``(n, m, 4)``. The matrix method
        interpolates the matrices entry by entry and projects each result to the nearest rotation
        (:func:`rotations.nearest_rotation_matrix`).
    """
    q0a, q1a = q0[:, None, :], q1[:, None, :]
    tt = t[None, :]
    a0, a1 = euler_from_quaternion(q0, seq), euler_from_quaternion(q1, seq)
    R0, R1 = matrix_from_quaternion(q0), matrix_from_quaternion(q1)
    euler = quaternion_from_matrix(
        euler_lerp(a0[:, None, :], a1[:, None, :], tt, seq=seq), validate=False
    )
    lerped = nearest_rotation_matrix(matrix_lerp(R0[:, None], R1[:, None], tt))
    return {
        "Euler-angle lerp": euler,
        "matrix lerp + SVD": quaternion_from_matrix(lerped, validate=False),
        "nlerp": nlerp(q0a, q1a, tt),
        "slerp": slerp(q0a, q1a, tt),
    }


@dataclass(frozen=True)
class InterpolationQuality:
    """Result of :func:`interpolation_quality`.

    Attributes
    ----------
    t : ndarray, shape (m,)
        Sample parameters.
    geodesic : ndarray, shape (n,)
        Angle between the ends of each pair.
    speed : dict
        Method to ``(n, m - 1)`` angular speeds (radians per unit ``t``).
    variation : dict
        Method to ``(n,)`` speed variations ``(max - min) / mean``.
    excess : dict
        Method to ``(n,)`` excess path lengths ``length / geodesic - 1``.
    """

    t: np.ndarray
    geodesic: np.ndarray
    speed: dict
    variation: dict
    excess: dict

    def median_variation(self, method: str) -> float:
        """Median speed variation of ``method`` over the pairs."""
        return float(np.median(self.variation[method]))

    def worst_variation(self, method: str) -> float:
        """Largest speed variation of ``method`` over the pairs."""
        return float(np.max(self.variation[method]))


def interpolation_quality(
    n_pairs: int = 200, n_samples: int = 65, seed: int = 0, seq: str = "ZYX"
) -> InterpolationQuality:
    """Angular-speed variation and excess length of the four methods over random pairs.

    Parameters
    ----------
    n_pairs : int
        Number of seeded random pairs (uniform on SO(3)).
    n_samples : int
        Samples per path (evenly spaced ``t`` in ``[0, 1]``).
    seed : int
        Seed of the pairs.
    seq : str
        Euler sequence of the Euler-angle method.

    Returns
    -------
    InterpolationQuality
    """
    rng = np.random.default_rng(seed)
    q0, q1 = random_quaternion(n_pairs, rng), random_quaternion(n_pairs, rng)
    t = np.linspace(0.0, 1.0, n_samples)
    geodesic = quaternion_angle_distance(q0, q1)
    speed, variation, excess = {}, {}, {}
    for name, path in interpolation_paths(q0, q1, t, seq).items():
        step = quaternion_angle_distance(path[:, :-1], path[:, 1:])
        s = step / np.diff(t)[None, :]
        speed[name] = s
        variation[name] = (s.max(axis=1) - s.min(axis=1)) / s.mean(axis=1)
        excess[name] = step.sum(axis=1) / geodesic - 1.0
    return InterpolationQuality(
        t=t, geodesic=geodesic, speed=speed, variation=variation, excess=excess
    )


def geodesic_quality(n_pairs: int = 200, n_samples: int = 33, seed: int = 0) -> dict:
    """Speed variation and excess length of the compiled interpolants of the timing comparison.

    The candidates are the kernels of :mod:`.kernels`: ``"slerp"``, ``"nlerp"`` and ``"matrix
    geodesic"`` (``R0 exp(t log(R0ᵀ R1))``, its samples turned into quaternions to measure
    angles), on seeded random pairs.

    Parameters
    ----------
    n_pairs : int
        Random pairs (uniform on SO(3)).
    n_samples : int
        Evenly spaced samples of ``t`` in ``[0, 1]`` per pair.
    seed : int
        Seed of the pairs.

    Returns
    -------
    dict
        ``"variation"`` and ``"excess"``: candidate to the largest speed variation
        ``(max - min) / mean`` and the largest excess length ``length / geodesic - 1`` over the
        pairs; ``"max_difference"``: the largest entrywise difference between the matrix
        geodesic and the matrix of slerp at the same ``t``.
    """
    from .. import matrix_from_quaternion, quaternion_from_matrix
    from . import kernels as K

    rng = np.random.default_rng(seed)
    q0, q1 = random_quaternion(n_pairs, rng), random_quaternion(n_pairs, rng)
    t = np.linspace(0.0, 1.0, n_samples)
    a = np.repeat(q0, n_samples, axis=0)
    b = np.repeat(q1, n_samples, axis=0)
    tt = np.tile(t, n_pairs)
    A, B = matrix_from_quaternion(a), matrix_from_quaternion(b)
    s4, n4, g9 = np.empty_like(a), np.empty_like(a), np.empty_like(A)
    K.interpolate_slerp(a, b, tt, s4)
    K.interpolate_nlerp(a, b, tt, n4)
    K.interpolate_matrix_geodesic(A, B, tt, g9)
    paths = {"slerp": s4, "nlerp": n4, "matrix geodesic": quaternion_from_matrix(g9)}
    geodesic = quaternion_angle_distance(q0, q1)
    variation, excess = {}, {}
    for name, path in paths.items():
        path = path.reshape(n_pairs, n_samples, 4)
        step = quaternion_angle_distance(path[:, :-1], path[:, 1:])
        variation[name] = float(np.max((step.max(axis=1) - step.min(axis=1)) / step.mean(axis=1)))
        excess[name] = float(np.max(step.sum(axis=1) / geodesic - 1.0))
    diff = float(np.abs(matrix_from_quaternion(s4) - g9).max())
    return {"variation": variation, "excess": excess, "max_difference": diff}
