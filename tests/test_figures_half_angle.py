"""The half-angle picture: each factor of the sandwich turns two planes by half the angle."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

import rotations as rt
from rotations.figures import half_angle as ha


def _turn(a, b, angle):
    """(a, b) turned by ``angle`` in its plane."""
    c, s = np.cos(angle), np.sin(angle)
    return c * a - s * b, s * a + c * b


def test_each_factor_turns_both_planes_by_half_the_angle():
    rng = np.random.default_rng(19)
    theta = rng.uniform(-2 * np.pi, 2 * np.pi, 100)
    v = rng.normal(size=(100, 3))
    st = ha.sandwich_halves(theta, v)
    half = theta / 2
    # q v: the i-j part and the 1-k part both turn by +theta/2; the real part is -sin(θ/2) v_z.
    assert np.allclose(np.stack(_turn(v[:, 0], v[:, 1], half), -1), st["qv"][:, 1:3], atol=1e-12)
    assert np.allclose(np.stack(_turn(0 * v[:, 2], v[:, 2], half), -1), st["qv"][:, [0, 3]],
                       atol=1e-12)  # fmt: skip
    assert np.allclose(st["qv"][:, 0], -np.sin(half) * v[:, 2], atol=1e-12)
    # q v q*: the i-j part by the full theta, the 1-k part back where it was.
    assert np.allclose(np.stack(_turn(v[:, 0], v[:, 1], theta), -1), st["qvq"][:, 1:3], atol=1e-12)
    assert np.allclose(st["qvq"][:, 0], 0.0, atol=1e-12)
    assert np.allclose(st["qvq"][:, 3], v[:, 2], atol=1e-12)
    assert np.allclose(st["qvq"][:, 1:], rt.rotate_vectors(st["q"], v), atol=1e-12)
    # q follows cos(θ/2) + sin(θ/2) k itself, also past a half turn.
    assert np.allclose(st["q"], np.stack([np.cos(half), 0 * half, 0 * half, np.sin(half)], -1),
                       atol=1e-12)  # fmt: skip


def test_sandwich_halves_rejects_a_bad_vector():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        ha.sandwich_halves(1.0, [1.0, 0.0])


def test_figure_draws_both_planes_with_readable_text():
    fig = ha.half_angle_planes_figure(np.pi / 2)
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["the plane that turns", "the plane that must cancel"]
    fig.canvas.draw()
    sizes = [t.get_fontsize() for t in fig.findobj(matplotlib.text.Text) if t.get_text()]
    assert min(sizes) >= 10  # >= 9 px at a 390 px phone screen (see tests/test_browser.py)
    assert fig.get_size_inches()[0] <= 5.4
    plt.close(fig)
    with pytest.raises(ValueError, match="theta"):
        ha.half_angle_planes_figure(4.0)


def test_animation_steps_theta_and_stays_small():
    player = ha.half_angle_planes_animation(4)
    assert player.labels == ["θ = 30°", "θ = 80°", "θ = 130°", "θ = 180°"]
    assert len(player.frames) == 4 and len(set(player.frames)) == 4  # every frame differs
    assert player.nbytes < 4 * 300_000 / 16  # the 16 default frames stay under 300 KB
    with pytest.raises(ValueError, match="n_frames"):
        ha.half_angle_planes_animation(61)
