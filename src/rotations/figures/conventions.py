"""Figures and probes for the chapter on conventions.

The book's own conventions: right-handed axes, active rotations of column vectors, Hamilton
quaternions (``ij = k``) stored scalar first ``(w, x, y, z)``, Euler strings as scipy spells them
(uppercase intrinsic, lowercase extrinsic). This module also builds the *other* conventions
(JPL's product, scalar-last storage, passive matrices) so the chapter can compare them, and
:func:`probe_conventions`, which finds out from a few calls which conventions a library follows.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import (
    elementary_matrix,
    matrix_from_euler,
    quaternion_from_axis_angle,
    quaternion_from_matrix,
    quaternion_multiply,
    rotate_vectors,
)
from ._side_by_side import side_by_side_scene
from ._style import AXIS_COLORS, new_figure
from .tables import html_table

__all__ = [
    "HAMILTON",
    "JPL",
    "JPL_TOY_ADAPTER",
    "ROTATIONS_ADAPTER",
    "UNITY_STYLE_ADAPTER",
    "Adapter",
    "active_passive_figure",
    "euler_order_scene",
    "jpl_matrix",
    "jpl_multiply",
    "numpy_quaternion_adapter",
    "probe_conventions",
    "probe_table",
    "scipy_adapter",
    "structure_constants",
    "table_multiply",
    "to_scalar_first",
    "to_scalar_last",
]

F64 = NDArray[np.float64]


# ---- two quaternion algebras from their multiplication tables ----


def structure_constants(ij: int) -> NDArray[np.int64]:
    """Multiplication table of a quaternion algebra as a tensor ``M[a, b, c]``.

    Basis ``e_0 = 1, e_1 = i, e_2 = j, e_3 = k`` with ``i² = j² = k² = −1``, distinct imaginary
    units anticommuting, and ``ij = ij_sign · k``, ``jk = ij_sign · i``, ``ki = ij_sign · j``.
    ``e_a e_b = Σ_c M[a, b, c] e_c``.

    Parameters
    ----------
    ij : {+1, −1}
        +1 for Hamilton's algebra (``ij = k``), −1 for the JPL algebra (``ij = −k``).

    Returns
    -------
    ndarray of int, shape (4, 4, 4)
    """
    if ij not in (1, -1):
        raise ValueError(f"ij must be +1 (Hamilton) or -1 (JPL), got {ij!r}")
    M = np.zeros((4, 4, 4), dtype=np.int64)
    for a in range(4):
        M[0, a, a] = M[a, 0, a] = 1
    for a in (1, 2, 3):
        M[a, a, 0] = -1
    for a, b, c in ((1, 2, 3), (2, 3, 1), (3, 1, 2)):
        M[a, b, c] = ij
        M[b, a, c] = -ij
    return M


HAMILTON = structure_constants(+1)
JPL = structure_constants(-1)


def table_multiply(p: ArrayLike, q: ArrayLike, table: NDArray[np.int64]) -> F64:
    """Product ``p q`` of quaternions (components ``(w, x, y, z)``) in the algebra ``table``.

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Components in the order (1, i, j, k); leading axes broadcast.
    table : ndarray, shape (4, 4, 4)
        From :func:`structure_constants`.

    Returns
    -------
    ndarray, shape (..., 4)
    """
    return np.einsum("...a,...b,abc->...c", np.asarray(p, float), np.asarray(q, float), table)


def jpl_multiply(p: ArrayLike, q: ArrayLike) -> F64:
    """JPL product ``p ⊗ q`` (``ij = −k``), components in the order (1, i, j, k).

    Storage is a separate matter: JPL documents store the scalar last; convert with
    :func:`to_scalar_first` before calling.
    """
    return table_multiply(p, q, JPL)


def jpl_matrix(q: ArrayLike) -> F64:
    """JPL's attitude matrix ``C(q) = (2w² − 1) I − 2w [v×] + 2 v vᵀ`` of a unit quaternion.

    Components in the order ``(w, x, y, z)``. ``C`` is the passive matrix (coordinates in the
    rotated frame); it is the transpose of Hamilton's ``R(q)`` for the same four numbers.
    """
    q = np.asarray(q, dtype=float)
    w, v = q[..., 0], q[..., 1:]
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    zero = np.zeros_like(x)
    cross = np.stack(
        [np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)],
        -2,
    )
    eye = np.broadcast_to(np.eye(3), cross.shape)
    outer = v[..., :, None] * v[..., None, :]
    return (2 * w**2 - 1)[..., None, None] * eye - 2 * w[..., None, None] * cross + 2 * outer


def to_scalar_last(q: ArrayLike) -> F64:
    """``(w, x, y, z) → (x, y, z, w)``."""
    return np.roll(np.asarray(q, dtype=float), -1, axis=-1)


def to_scalar_first(q: ArrayLike) -> F64:
    """``(x, y, z, w) → (w, x, y, z)``."""
    return np.roll(np.asarray(q, dtype=float), 1, axis=-1)


# ---- probing a library ----


@dataclass(frozen=True)
class Adapter:
    """The few calls :func:`probe_conventions` needs from a rotation library.

    Quaternions cross this interface as four floats *in the library's own storage order*;
    the probe does not assume which element is the scalar.

    Attributes
    ----------
    name : str
        Shown in result tables.
    identity : callable () -> array (4,)
        The identity rotation's quaternion as stored.
    from_axis_angle : callable (axis (3,), angle) -> array (4,)
        The library's quaternion for a turn by ``angle`` radians about ``axis``.
    multiply : callable (p (4,), q (4,)) -> array (4,)
        The library's quaternion product ``p q`` (its ``*``), sign preserved.
    rotate : callable (q (4,), v (3,)) -> array (3,)
        What the library does to the vector ``v`` when "rotating it by q".
    euler_matrix : callable (seq str, angles (3,)) -> array (3, 3), or None
        Matrix of an Euler sequence string, if the library takes such strings.
    """

    name: str
    identity: Callable[[], ArrayLike]
    from_axis_angle: Callable[[ArrayLike, float], ArrayLike]
    multiply: Callable[[ArrayLike, ArrayLike], ArrayLike]
    rotate: Callable[[ArrayLike, ArrayLike], ArrayLike]
    euler_matrix: Callable[[str, ArrayLike], ArrayLike] | None = None


def _close(a: ArrayLike, b: ArrayLike, tol: float = 1e-9) -> bool:
    return bool(np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=tol))


def _euler_kind(adapter: Adapter, seq: str, angles: NDArray) -> str:
    """Whether ``seq`` is applied about moving axes (intrinsic) or fixed ones (extrinsic)."""
    if adapter.euler_matrix is None:
        return "not offered"
    M = np.asarray(adapter.euler_matrix(seq, angles), dtype=float)
    R = [elementary_matrix(a.lower(), t) for a, t in zip(seq, angles, strict=True)]
    intrinsic, extrinsic = R[0] @ R[1] @ R[2], R[2] @ R[1] @ R[0]
    for matrix, note in ((M, ""), (M.T, " (transposed)")):
        if _close(matrix, intrinsic):
            return "intrinsic" + note
        if _close(matrix, extrinsic):
            return "extrinsic" + note
    return "neither"


def probe_conventions(adapter: Adapter) -> dict[str, str]:
    """Tell a library's conventions from a handful of calls.

    Probes, in order:

    1. ``scalar``: where the 1 of the identity quaternion is stored (``"first"``/``"last"``);
    2. ``ij``: build ``i`` and ``j`` in that layout, multiply, compare with ``±k``
       (``"ij = k"``: Hamilton; ``"ij = −k"``: JPL);
    3. ``z90_x``: rotate the x axis by the library's quarter turn about z (``"+y"``: active,
       counter-clockwise seen from +z; ``"−y"``: the opposite, as a passive rotation does);
    4. ``upper`` and ``lower``: whether ``"XYZ"`` and ``"xyz"`` are intrinsic or extrinsic;
    5. ``compose``: which factor of ``p q`` acts first on a vector.

    Parameters
    ----------
    adapter : Adapter
        The library's calls.

    Returns
    -------
    dict of str to str
        Keys ``name``, ``scalar``, ``ij``, ``z90_x``, ``upper``, ``lower``, ``compose``.
    """
    one = np.asarray(adapter.identity(), dtype=float)
    slot = int(np.argmax(np.abs(one)))
    if not _close(np.abs(one), np.eye(4)[slot]):
        raise ValueError(f"{adapter.name}: identity quaternion is not a unit basis vector: {one}")
    scalar = {0: "first", 3: "last"}.get(slot, f"position {slot}")
    vector_slots = [s for s in range(4) if s != slot]

    def unit(n: int) -> NDArray:
        e = np.zeros(4)
        e[vector_slots[n]] = 1.0
        return e

    i, j, k = unit(0), unit(1), unit(2)
    ij = np.asarray(adapter.multiply(i, j), dtype=float)
    ij_text = "ij = k" if _close(ij, k) else "ij = −k" if _close(ij, -k) else f"ij = {ij}"

    z90 = adapter.from_axis_angle(np.array([0.0, 0.0, 1.0]), np.pi / 2)
    image = np.asarray(adapter.rotate(z90, np.array([1.0, 0.0, 0.0])), dtype=float)
    y = np.array([0.0, 1.0, 0.0])
    z90_text = "+y" if _close(image, y) else "−y" if _close(image, -y) else str(image.round(6))

    angles = np.array([0.3, -0.5, 0.8])
    p = adapter.from_axis_angle(np.array([1.0, 2.0, 2.0]) / 3, 0.7)
    q = adapter.from_axis_angle(np.array([0.0, 0.6, -0.8]), 1.1)
    v = np.array([0.2, -0.7, 0.4])
    pq_v = np.asarray(adapter.rotate(adapter.multiply(p, q), v), dtype=float)
    q_first = np.asarray(adapter.rotate(p, adapter.rotate(q, v)), dtype=float)
    p_first = np.asarray(adapter.rotate(q, adapter.rotate(p, v)), dtype=float)
    compose = (
        "right factor"
        if _close(pq_v, q_first)
        else "left factor"
        if _close(pq_v, p_first)
        else "neither"
    )
    return {
        "name": adapter.name,
        "scalar": scalar,
        "ij": ij_text,
        "z90_x": z90_text,
        "upper": _euler_kind(adapter, "XYZ", angles),
        "lower": _euler_kind(adapter, "xyz", angles),
        "compose": compose,
    }


PROBE_HEADER = (
    "library",
    "scalar stored",
    "i j",
    "z(90°) sends x to",
    '"XYZ" is',
    '"xyz" is',
    "first to act in p q",
)


def probe_table(results: list[dict[str, str]]) -> str:
    """HTML table of :func:`probe_conventions` results, one row per library."""
    keys = ("name", "scalar", "ij", "z90_x", "upper", "lower", "compose")
    rows = [[r[k].replace("ij = ", "ij\u00a0=\u00a0") for k in keys] for r in results]
    return html_table(PROBE_HEADER, rows)


ROTATIONS_ADAPTER = Adapter(
    name="rotations (this book)",
    identity=lambda: np.array([1.0, 0.0, 0.0, 0.0]),
    from_axis_angle=quaternion_from_axis_angle,
    multiply=quaternion_multiply,
    rotate=rotate_vectors,
    euler_matrix=lambda seq, angles: matrix_from_euler(angles, seq),
)


def _toy_euler(seq: str, angles: ArrayLike) -> F64:
    """The toy library's Euler matrices: uppercase applied about fixed axes (on purpose)."""
    return matrix_from_euler(angles, seq.lower() if seq.isupper() else seq.upper())


JPL_TOY_ADAPTER = Adapter(
    name="toy JPL-style (made up)",
    identity=lambda: np.array([0.0, 0.0, 0.0, 1.0]),
    from_axis_angle=lambda axis, angle: to_scalar_last(quaternion_from_axis_angle(axis, angle)),
    multiply=lambda p, q: to_scalar_last(jpl_multiply(to_scalar_first(p), to_scalar_first(q))),
    rotate=lambda q, v: jpl_matrix(to_scalar_first(q)) @ np.asarray(v, dtype=float),
    euler_matrix=_toy_euler,
)


def _unity_multiply(p: ArrayLike, q: ArrayLike) -> F64:
    """Unity's ``lhs * rhs`` on scalar-last ``(x, y, z, w)`` arrays, component by component."""
    x1, y1, z1, w1 = np.asarray(p, dtype=float)
    x2, y2, z2, w2 = np.asarray(q, dtype=float)
    return np.array(
        [
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 + y1 * w2 + z1 * x2 - x1 * z2,
            w1 * z2 + z1 * w2 + x1 * y2 - y1 * x2,
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        ]
    )


def _unity_rotate(q: ArrayLike, v: ArrayLike) -> F64:
    """Unity's ``rotation * point``: the matrix of a unit scalar-last quaternion times ``v``."""
    x, y, z, w = np.asarray(q, dtype=float)
    m = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    return m @ np.asarray(v, dtype=float)


def _unity_axis_angle(axis: ArrayLike, angle: float) -> F64:
    """``Quaternion.AngleAxis`` (in radians here): ``(sin(θ/2) u, cos(θ/2))``, scalar last."""
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    return np.append(np.sin(angle / 2) * u, np.cos(angle / 2))


#: Unity's quaternion formulas, as its C# reference source writes them (scalar-last storage,
#: Hamilton's product, the usual rotation matrix), for axes that Unity declares *left-handed*.
#: The probe answers exactly as for a right-handed library with the same storage: handedness is
#: not in the numbers.
UNITY_STYLE_ADAPTER = Adapter(
    name="Unity's formulas (left-handed axes)",
    identity=lambda: np.array([0.0, 0.0, 0.0, 1.0]),
    from_axis_angle=_unity_axis_angle,
    multiply=_unity_multiply,
    rotate=_unity_rotate,
    euler_matrix=None,
)


def scipy_adapter() -> Adapter:
    """``scipy.spatial.transform.Rotation`` behind the probe (default scalar-last storage)."""
    from scipy.spatial.transform import Rotation

    return Adapter(
        name="SciPy Rotation",
        identity=lambda: Rotation.identity().as_quat(),
        from_axis_angle=lambda axis, angle: Rotation.from_rotvec(
            np.asarray(axis, float) * angle
        ).as_quat(canonical=False),
        multiply=lambda p, q: (Rotation.from_quat(p) * Rotation.from_quat(q)).as_quat(
            canonical=False
        ),
        rotate=lambda q, v: Rotation.from_quat(q).apply(v),
        euler_matrix=lambda seq, angles: Rotation.from_euler(seq, angles).as_matrix(),
    )


def numpy_quaternion_adapter() -> Adapter:
    """numpy-quaternion (``import quaternion``); it takes no Euler sequence strings."""
    import quaternion as nq

    return Adapter(
        name="numpy-quaternion",
        identity=lambda: nq.as_float_array(nq.one),
        from_axis_angle=lambda axis, angle: nq.as_float_array(
            nq.from_rotation_vector(np.asarray(axis, float) * angle)
        ),
        multiply=lambda p, q: nq.as_float_array(nq.as_quat_array(p) * nq.as_quat_array(q)),
        rotate=lambda q, v: nq.rotate_vectors(nq.as_quat_array(q), np.asarray(v, float)),
        euler_matrix=None,
    )


# ---- figures ----


def _arrow(ax, vec: ArrayLike, color: str, label: str, **kw) -> None:
    v = np.asarray(vec, dtype=float)
    ax.annotate("", xy=tuple(v), xytext=(0, 0),
                arrowprops={"arrowstyle": "->", "color": color, "lw": kw.get("lw", 2)})  # fmt: skip
    ax.text(*(1.13 * v + kw.get("offset", (0, 0))), label, color=color, ha="center", va="center")


def active_passive_figure(theta: float = np.pi / 2, p: ArrayLike = (1.0, 0.0)):
    """Left: the vector turns by θ (active). Right: the axes turn by θ, the vector stays (passive).

    Both panels are the x-y plane seen from +z; the numbers under each panel are the
    coordinates the two readings produce, ``R p`` and ``Rᵀ p``.
    """
    R = elementary_matrix("z", theta)
    p3 = np.array([*p, 0.0])
    fig = new_figure(6.4, 2.6)
    left, right = fig.subplots(1, 2)
    for ax in (left, right):
        ax.set_xlim(-1.5, 1.5)
        ax.set_ylim(-0.7, 1.4)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    for name, e in (("x", (1, 0)), ("y", (0, 1))):
        _arrow(left, e, AXIS_COLORS[name], f"${name}$", lw=1.2)
    active = R @ p3
    _arrow(left, p, "0.6", r"$\mathbf{p}$", offset=(0, -0.15))
    _arrow(left, active[:2], "#dd8452", r"$R\mathbf{p}$", offset=(0.2, 0))
    left.set_title(f"active: the vector turns by {np.degrees(theta):.0f}°", fontsize=9)
    left.set_xlabel(f"new coordinates R p = {np.round(active[:2], 3).tolist()}", fontsize=8)
    for n, name in enumerate("xy"):
        _arrow(right, np.eye(3)[n][:2], "0.8", f"${name}$", lw=1)
        _arrow(right, R[:2, n], AXIS_COLORS[name], f"${name}'$", lw=1.6)
    passive = R.T @ p3
    _arrow(right, p, "#4c72b0", r"$\mathbf{p}$", offset=(0, -0.15))
    right.set_title(f"passive: the axes turn by {np.degrees(theta):.0f}°", fontsize=9)
    right.set_xlabel(f"coordinates in x', y': Rᵀ p = {np.round(passive[:2], 3).tolist()}",
                     fontsize=8)  # fmt: skip
    return fig


def euler_order_scene(angles: ArrayLike = (np.pi / 3, -np.pi / 5, np.pi / 2.5), n: int = 16):
    """Two aircraft reaching one orientation: intrinsic ``"ZYX"`` and extrinsic ``"xyz"``.

    Left: yaw about z, then pitch about the *new* y, then roll about the newest x (intrinsic
    ``"ZYX"`` with ``(yaw, pitch, roll)``). Right: roll about the *world* x, then pitch about the
    world y, then yaw about the world z (extrinsic ``"xyz"`` with ``(roll, pitch, yaw)``). Each
    stage takes ``n`` frames; both end at ``Rz(yaw) Ry(pitch) Rx(roll)``.
    """
    yaw, pitch, roll = (float(a) for a in angles)
    ramp = np.linspace(0, 1, n)

    def Rz(t: float) -> F64:
        return elementary_matrix("z", t)

    def Ry(t: float) -> F64:
        return elementary_matrix("y", t)

    def Rx(t: float) -> F64:
        return elementary_matrix("x", t)

    intr = [Rz(yaw * t) for t in ramp]
    intr += [Rz(yaw) @ Ry(pitch * t) for t in ramp]
    intr += [Rz(yaw) @ Ry(pitch) @ Rx(roll * t) for t in ramp]
    extr = [Rx(roll * t) for t in ramp]
    extr += [Ry(pitch * t) @ Rx(roll) for t in ramp]
    extr += [Rz(yaw * t) @ Ry(pitch) @ Rx(roll) for t in ramp]
    stages = ["yaw / roll", "pitch / pitch", "roll / yaw"]
    return side_by_side_scene(
        {
            "intrinsic": quaternion_from_matrix(np.array(intr)),
            "extrinsic": quaternion_from_matrix(np.array(extr)),
        },
        {"intrinsic": "#4c72b0", "extrinsic": "#dd8452"},
        (0.0, -2.4, 0.0),
        alt="Two aircraft, blue on the left and orange on the right, turn in three stages about "
        "different axes and end in the same orientation.",
        caption='Intrinsic <code>"ZYX"</code> (left, blue: yaw, then pitch about the new y, then '
        'roll about the newest x) and extrinsic <code>"xyz"</code> (right, orange: roll, pitch, '
        "yaw about the fixed world axes) reach the same orientation. Press Play; drag to turn.",
        length=1.5,
        fps=12,
        labels=[f"stage {s + 1}: {stages[s]}" for s in range(3) for _ in range(n)],
        world_axes=(0.8, (0, 0, -0.9)),
    )
