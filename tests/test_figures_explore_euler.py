"""The Euler sequence explorer's Python side: sequences, rate matrix, rig mounts, cases."""

from __future__ import annotations

import numpy as np
import pytest

import rotations as rt
from rotations.figures import explore_euler as ee
from rotations.symbolic import EULER_SEQUENCES


def test_sequences_are_the_24_of_scipy():
    assert ee.SEQUENCES == EULER_SEQUENCES and len(set(ee.SEQUENCES)) == 24


@pytest.mark.parametrize("bad", ["ZZX", "xYz", "ABC", "", None, "ZYXZ"])
def test_bad_sequence_raises(bad):
    with pytest.raises(ValueError, match="24 Euler sequences"):
        ee.rate_matrix([0.1, 0.2, 0.3], bad)


@pytest.mark.parametrize("seq", ee.SEQUENCES)
def test_rate_matrix_is_the_body_angular_velocity(seq):
    """Column k of E is the vee of R^T dR/dθ_k (central differences of the core's matrix)."""
    angles = np.random.default_rng(7).uniform(-np.pi, np.pi, (100, 3))
    E = ee.rate_matrix(angles, seq)
    R = rt.matrix_from_euler(angles, seq)
    for k in range(3):
        h = 1e-6 * np.eye(3)[k]
        dR = (rt.matrix_from_euler(angles + h, seq) - rt.matrix_from_euler(angles - h, seq)) / 2e-6
        S = np.swapaxes(R, -1, -2) @ dR
        omega = np.stack([S[:, 2, 1], S[:, 0, 2], S[:, 1, 0]], -1)
        assert np.abs(omega - E[:, :, k]).max() < 1e-8


@pytest.mark.parametrize("seq", ee.SEQUENCES)
def test_rig_is_the_sequence(seq):
    """The aircraft's pose is the sequence's quaternion; each ring holds its child's pins."""
    angles = np.random.default_rng(8).uniform(-np.pi, np.pi, (50, 3))
    poses = ee.part_poses(angles, seq)
    q = rt.quaternion_from_euler(angles, seq)
    assert rt.quaternion_angle_distance(poses["aircraft"], q).max() < 1e-12
    axes, order = ee.ring_axes(seq)
    assert sorted(order) == [0, 1, 2] and order[0] == (0 if seq.isupper() else 2)
    unit = {a: np.eye(3)["xyz".index(a)] for a in "xyz"}
    mounts = ee.ring_mounts(seq)
    x, y = np.eye(3)[0], np.eye(3)[1]
    for k, ring in enumerate(ee.RINGS):
        # The model ring turns about x and lies in the x-z plane (normal y).
        axis = rt.rotate_vectors(mounts[ring], x)
        normal = rt.rotate_vectors(mounts[ring], y)
        assert np.allclose(axis, unit[axes[k]], atol=1e-12)
        if k < 2:  # the child's axis lies in the ring's plane
            assert abs(normal @ unit[axes[k + 1]]) < 1e-12
    # The stand's bracket holds the outer ring's pins and stays below the centre.
    pin = rt.rotate_vectors(mounts["bracket"], x)
    assert np.allclose(np.abs(pin), unit[axes[0]], atol=1e-12)
    assert rt.rotate_vectors(mounts["bracket"], [0.0, 0.0, -1.0])[2] <= 1e-12


def test_cases_cover_the_edges():
    cases = ee.reference_cases()
    assert len(cases) >= 20 and {c["sequence"] for c in cases} == set(ee.SEQUENCES)
    states = {(c["warn"], c["locked"]) for c in cases}
    assert states == {(False, False), (True, False), (True, True)}
    for c in cases:
        a = np.radians(c["degrees"])
        sigma = np.linalg.svd(ee.rate_matrix(a, c["sequence"]), compute_uv=False)[-1]
        assert c["warn"] == (sigma < ee.WARN_SIGMA) and c["locked"] == (sigma < ee.LOCK_SIGMA)
        assert np.array_equal(c["quaternion"], rt.quaternion_from_euler(a, c["sequence"]))
        assert c["quaternion"][0] >= 0
