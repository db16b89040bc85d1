"""Figures, tables and scenes for the chapter on Euler angles."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import (
    elementary_matrix,
    matrix_from_axis_angle,
    matrix_from_euler,
    quaternion_angle_distance,
    quaternion_from_euler,
    quaternion_from_matrix,
    quaternion_multiply,
)
from ..scenes import Scene
from ._side_by_side import side_by_side_scene
from ._style import new_figure

#: The six Tait-Bryan sequences (three different axes) and the six proper Euler sequences
#: (first axis repeated last), intrinsic spelling.
TAIT_BRYAN = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
PROPER_EULER = ("XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")


def sequence_kind(seq: str) -> str:
    """``"Tait-Bryan"`` if the three letters differ, ``"proper Euler"`` if the first is repeated."""
    return "proper Euler" if seq[0].lower() == seq[2].lower() else "Tait-Bryan"


def reversed_partner(seq: str) -> str:
    """The extrinsic sequence equal to intrinsic ``seq`` with the angles reversed (and back)."""
    return seq[::-1].swapcase()


def moving_axes_matrices(angles: NDArray[np.float64], seq: str) -> NDArray[np.float64]:
    """Turn about the body's own axes one at a time, each axis taken where the body has put it.

    The turn by ``t`` about the current body axis ``u = Q e_a`` is built as an axis-angle
    matrix about ``u`` and applied after ``Q``; no Euler formula is used.

    Parameters
    ----------
    angles : ndarray, shape (n, 3)
    seq : str
        Three axis letters (case ignored), the order in which the turns are made.

    Returns
    -------
    ndarray, shape (n, 3, 3)
    """
    Q = np.broadcast_to(np.eye(3), (len(angles), 3, 3)).copy()
    for k, letter in enumerate(seq.lower()):
        axis = Q[:, :, "xyz".index(letter)]  # the body's axis now: a column of Q
        Q = matrix_from_axis_angle(axis, angles[:, k]) @ Q
    return Q


def fixed_axes_matrices(angles: NDArray[np.float64], seq: str) -> NDArray[np.float64]:
    """Turn about the fixed world axes one at a time, in the order of the letters of ``seq``."""
    Q = np.broadcast_to(np.eye(3), (len(angles), 3, 3)).copy()
    for k, letter in enumerate(seq.lower()):
        Q = elementary_matrix(letter, angles[:, k]) @ Q
    return Q


def intrinsic_extrinsic_defects(angles: NDArray[np.float64]) -> dict[str, float]:
    """Largest entry difference between intrinsic ``ABC(a, b, c)`` and extrinsic ``cba(c, b, a)``.

    The intrinsic motion is built by :func:`moving_axes_matrices`, the extrinsic one by
    :func:`fixed_axes_matrices`; both are also compared with
    :func:`rotations.matrix_from_euler` for their own spelling.

    Parameters
    ----------
    angles : ndarray, shape (n, 3)
        Angle triples, in the order of the intrinsic sequence's letters.

    Returns
    -------
    dict
        For each of the 12 intrinsic sequences, the largest of ``|moving - fixed|``,
        ``|moving - matrix_from_euler(ABC)|`` and ``|fixed - matrix_from_euler(cba)|``.
    """
    out = {}
    for seq in TAIT_BRYAN + PROPER_EULER:
        partner = reversed_partner(seq)
        moving = moving_axes_matrices(angles, seq)
        fixed = fixed_axes_matrices(angles[:, ::-1], partner)
        out[seq] = float(
            max(
                np.abs(moving - fixed).max(),
                np.abs(moving - matrix_from_euler(angles, seq)).max(),
                np.abs(fixed - matrix_from_euler(angles[:, ::-1], partner)).max(),
            )
        )
    return out


def sequence_table(defects: dict[str, float]) -> str:
    """The 12 sequences as a Markdown table, with the measured intrinsic/extrinsic difference."""
    rows = [
        "| intrinsic | kind | matrix | equal extrinsic | largest difference measured |",
        "|---|---|---|---|---|",
    ]
    for seq, defect in defects.items():
        a, b, c = seq.lower()
        product = rf"$R_{a}(\theta_1) R_{b}(\theta_2) R_{c}(\theta_3)$"
        rows.append(
            f"| `{seq}` | {sequence_kind(seq)} | {product} | `{reversed_partner(seq)}` with "
            rf"$(\theta_3, \theta_2, \theta_1)$ | {defect:.1e} |"
        )
    return "\n".join(rows)


def compact_latex(matrix: Any) -> str:
    """LaTeX of a matrix of sines and cosines with ``sin x -> s_x`` and ``cos x -> c_x``.

    Display glue only: the shorthand keeps the expanded Euler matrices inside a page's width.
    """
    import sympy as sp

    swaps = {}
    for f in matrix.atoms(sp.sin, sp.cos):
        (arg,) = f.args
        if isinstance(arg, sp.Symbol):
            prefix = "s" if isinstance(f, sp.sin) else "c"
            swaps[f] = sp.Symbol(f"{prefix}_{arg.name}")
    return sp.latex(matrix.xreplace(swaps))


# ---- Euler angles do not add --------------------------------------------------------------


def composition_defect(
    scales: NDArray[np.float64], rng: np.random.Generator, n: int = 200
) -> NDArray[np.float64]:
    """Median angle between ``R(s a + s b)`` and ``R(s a) R(s b)`` (ZYX) over random ``a, b``.

    Parameters
    ----------
    scales : ndarray, shape (m,)
        Sizes ``s`` of the angle triples (radians).
    rng : numpy.random.Generator
        Source of the random unit directions ``a`` and ``b``.
    n : int
        Number of random pairs per scale.

    Returns
    -------
    ndarray, shape (m,)
        Median rotation angle (radians) between adding the triples and composing the rotations.
    """
    a = rng.normal(size=(n, 3))
    b = rng.normal(size=(n, 3))
    a /= np.linalg.norm(a, axis=1, keepdims=True)
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    out = np.empty(len(scales))
    for k, s in enumerate(scales):
        added = quaternion_from_euler(s * (a + b), "ZYX")
        composed = quaternion_multiply(
            quaternion_from_euler(s * a, "ZYX"), quaternion_from_euler(s * b, "ZYX")
        )
        out[k] = np.median(quaternion_angle_distance(added, composed))
    return out


def composition_defect_figure(scales: NDArray[np.float64], defect: NDArray[np.float64]) -> Any:
    """Log-log plot of :func:`composition_defect` against the size of the triples."""
    fig = new_figure(5.2, 3.4)
    ax = fig.add_subplot()
    ax.loglog(scales, defect, "o-", color="#4c72b0", label="median over random pairs")
    ref = defect[0] * (scales / scales[0]) ** 2
    ax.loglog(scales, ref, "--", color="0.5", label=r"slope 2 ($\propto s^2$)")
    ax.set_xlabel("size $s$ of each angle triple (rad)")
    ax.set_ylabel("angle between the two results (rad)")
    ax.set_title("Adding Euler triples vs composing their rotations", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    return fig


# ---- three orders, animated -------------------------------------------------------------------

#: The three ways of applying yaw, pitch and roll shown side by side.
ORDERS = {
    "intrinsic": "yaw, pitch, roll about the body's own (moving) axes: intrinsic ZYX",
    "extrinsic": "roll, pitch, yaw about the fixed world axes: extrinsic xyz",
    "world_zyx": "yaw, pitch, roll about the fixed world axes: extrinsic zyx",
}


def staged_matrices(
    angles: tuple[float, float, float], order: str, n_frames: int
) -> NDArray[np.float64]:
    """Matrices of an aircraft receiving its three turns one after another.

    Parameters
    ----------
    angles : tuple of float
        ``(yaw, pitch, roll)`` in radians.
    order : str
        A key of :data:`ORDERS`.
    n_frames : int
        Number of frames; each turn takes a third of them (after a short pause at the start).

    Returns
    -------
    ndarray, shape (n_frames, 3, 3)
    """
    yaw, pitch, roll = angles
    t = np.clip(np.linspace(-0.25, 3.0, n_frames), 0.0, 3.0)
    s1, s2, s3 = (np.clip(t - k, 0.0, 1.0) for k in range(3))
    if order == "intrinsic":  # R_z(yaw) R_y(pitch) R_x(roll), turns about the moving axes
        turns = [("z", yaw * s1), ("y", pitch * s2), ("x", roll * s3)]
        mats = [elementary_matrix(ax, th) for ax, th in turns]
        return mats[0] @ mats[1] @ mats[2]
    if order == "extrinsic":  # roll about world x, then pitch about world y, then yaw about z
        turns = [("x", roll * s1), ("y", pitch * s2), ("z", yaw * s3)]
    elif order == "world_zyx":  # yaw about world z, then pitch about world y, then roll about x
        turns = [("z", yaw * s1), ("y", pitch * s2), ("x", roll * s3)]
    else:
        raise ValueError(f"order must be one of {sorted(ORDERS)}, got {order!r}")
    mats = [elementary_matrix(ax, th) for ax, th in turns]
    return mats[2] @ mats[1] @ mats[0]


def euler_orders_scene(
    angles: tuple[float, float, float] = (np.pi / 2, -np.pi / 4, np.pi / 2),
    n_frames: int = 48,
) -> Scene:
    """Three aircraft turned by the same yaw, pitch and roll, read three ways.

    Left: intrinsic ZYX (yaw, then pitch about the new y, then roll about the newest x).
    Middle: extrinsic xyz (roll, pitch, yaw about the fixed world axes). Right: extrinsic
    zyx (yaw, pitch, roll about the fixed world axes). The first two end alike.
    """
    orders = ("intrinsic", "extrinsic", "world_zyx")
    stage = np.clip(np.linspace(-0.25, 3.0, n_frames), 0.0, 3.0)
    names = ("yaw | roll | yaw", "pitch | pitch | pitch", "roll | yaw | roll")
    labels = ["start" if s == 0 else f"turn {int(np.ceil(s))}: {names[int(np.ceil(s)) - 1]}"
              for s in stage]  # fmt: skip
    return side_by_side_scene(
        {o: quaternion_from_matrix(staged_matrices(angles, o, n_frames)) for o in orders},
        {"intrinsic": "#4c72b0", "extrinsic": "#dd8452", "world_zyx": "#8c8c8c"},
        (0.0, 2.3, 0.0),
        alt="Three aircraft side by side receive a yaw, a pitch and a roll one turn at a time. "
        "The left one turns about its own axes in the order yaw, pitch, roll; the middle one "
        "about the world axes in the order roll, pitch, yaw; the right one about the world axes "
        "in the order yaw, pitch, roll. The left and middle aircraft end in the same attitude, "
        "the right one in a different attitude.",
        caption="Yaw, pitch and roll applied one at a time. Left (blue): about the aircraft's "
        "own axes, yaw first (intrinsic <code>ZYX</code>). Middle (orange): about the fixed "
        "world axes, roll first (extrinsic <code>xyz</code>). Right (grey): about the world axes, "
        "yaw first (extrinsic <code>zyx</code>). Each aircraft carries its body axes (red nose "
        "x, green left-wing y, blue up z). Press Play; drag to turn.",
        height=400,
        view_direction=(2.4, -0.5, 0.9),
        fps=12,
        labels=labels,
        world_axes=(0.6, (-0.4, -1.15, -1.3)),
        body_axes=1.15,
    )


def final_orientation_quaternions(
    angles: tuple[float, float, float],
) -> dict[str, NDArray[np.float64]]:
    """Final orientation (unit quaternion) of each aircraft of :func:`euler_orders_scene`."""
    return {
        order: quaternion_from_matrix(staged_matrices(angles, order, 2)[-1]) for order in ORDERS
    }


def crop_background(image: NDArray[np.uint8], margin: int = 12) -> NDArray[np.uint8]:
    """The image cropped to the box of pixels that differ from its corner (background) colour."""
    differs = np.abs(image.astype(int) - image[0, 0].astype(int)).sum(axis=-1) > 30
    rows, cols = np.flatnonzero(differs.any(axis=1)), np.flatnonzero(differs.any(axis=0))
    if not len(rows):
        return image
    r0, r1 = max(rows[0] - margin, 0), min(rows[-1] + margin + 1, image.shape[0])
    c0, c1 = max(cols[0] - margin, 0), min(cols[-1] + margin + 1, image.shape[1])
    return image[r0:r1, c0:c1]


def scene_still_figure(image: NDArray[np.uint8]) -> Any:
    """A rendered scene frame, cropped to its content, as a matplotlib figure without axes."""
    image = crop_background(image)
    fig = new_figure(6.4, 6.4 * image.shape[0] / image.shape[1])
    ax = fig.add_subplot()
    ax.imshow(image)
    ax.set_axis_off()
    return fig
