"""Shared hypothesis strategies, edge cases and the plain entrywise error, for the tests.

Imported as ``from helpers import ...`` (a plain module, not ``conftest``). The sign-blind
comparison of rotations is public: :mod:`rotations.testing`.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

ALL_SEQS = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
]  # fmt: skip
ALL_SEQS = ALL_SEQS + [s.lower() for s in ALL_SEQS]
TAIT_BRYAN = [s for s in ALL_SEQS if len(set(s)) == 3]
PROPER = [s for s in ALL_SEQS if len(set(s)) == 2]


def mat_error(A: np.ndarray, B: np.ndarray) -> float:
    """Largest entrywise difference of two arrays (0 for empty ones)."""
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    return float(np.abs(A - B).max()) if A.size else 0.0


def _axis_angle_q(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    angle = np.asarray(angle, dtype=float)
    return np.concatenate([np.cos(angle / 2)[..., None], np.sin(angle / 2)[..., None] * axis], -1)


def edge_quaternions(rng: np.random.Generator | None = None) -> np.ndarray:
    """Identity, 180° turns about coordinate and random axes, tiny and near-π angles, signs."""
    rng = np.random.default_rng(12345) if rng is None else rng
    eye = np.eye(3)
    rand_axes = rng.normal(size=(6, 3))
    out = [
        [1.0, 0, 0, 0],
        [-1.0, 0, 0, 0],
        [0.0, 1, 0, 0],
        [0.0, 0, 1, 0],
        [0.0, 0, 0, 1],
        [0.0, -1, 0, 0],
        [0.0, 1, 1, 0],
        [0.0, 1, 1, 1],
    ]
    out += list(_axis_angle_q(rand_axes, np.full(6, np.pi)))
    for ang in (1e-15, 1e-12, 1e-9, 1e-6, np.pi - 1e-6, np.pi - 1e-9, np.pi - 1e-12):
        out += list(_axis_angle_q(eye, np.full(3, ang)))
        out += list(_axis_angle_q(rand_axes[:2], np.full(2, ang)))
    for ang in (np.pi / 2, -np.pi / 2, 2 * np.pi + 0.3, 7.0, -9.0):
        out += list(_axis_angle_q(eye, np.full(3, ang)))
    q = np.array(out, dtype=float)
    return np.concatenate([q, -q[::3], 3.5 * q[1::4], 1e-3 * q[2::5]])


def random_quaternions(n: int, rng: np.random.Generator) -> np.ndarray:
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def quaternion_batch(n: int, seed: int = 0) -> np.ndarray:
    """Seeded random unit quaternions followed by all the edge cases."""
    rng = np.random.default_rng(seed)
    return np.concatenate([random_quaternions(n, rng), edge_quaternions(rng)])


finite = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)


@st.composite
def quaternions(draw: st.DrawFn, unit: bool = False) -> np.ndarray:
    """A single quaternion: random, or one of the edge cases (possibly scaled or negated)."""
    if draw(st.booleans()):
        q = np.array([draw(finite) for _ in range(4)])
        if np.linalg.norm(q) < 1e-3:
            q = np.array([1.0, 0.0, 0.0, 0.0])
    else:
        edges = edge_quaternions()
        q = edges[draw(st.integers(0, len(edges) - 1))].copy()
    if draw(st.booleans()):
        q = -q
    if unit:
        q = q / np.linalg.norm(q)
    else:
        q = q * draw(st.sampled_from([1.0, 1.0, 0.25, 4.0]))
    return q


@st.composite
def vectors(draw: st.DrawFn) -> np.ndarray:
    v = np.array([draw(st.floats(-10, 10, allow_nan=False)) for _ in range(3)])
    return v


@st.composite
def euler_triples(draw: st.DrawFn, seq: str) -> np.ndarray:
    """Angles for ``seq`` incl. the middle angle exactly at, or within 1e-9 of, gimbal lock,
    and first/third angles beyond 2π."""
    big = st.floats(-4 * np.pi, 4 * np.pi, allow_nan=False)
    a, c = draw(big), draw(big)
    tb = len(set(seq)) == 3
    lock = [-np.pi / 2, np.pi / 2] if tb else [0.0, np.pi]
    kind = draw(st.sampled_from(["free", "free", "lock", "near"]))
    if kind == "free":
        b = draw(st.floats(-np.pi / 2, np.pi / 2) if tb else st.floats(0, np.pi))
    elif kind == "lock":
        b = draw(st.sampled_from(lock))
    else:
        b = draw(st.sampled_from(lock)) + draw(st.sampled_from([-1e-9, 1e-9, -1e-12, 1e-12]))
    return np.array([a, b, c])
