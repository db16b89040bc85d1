"""The hypothesis profile and the fixtures; shared strategies live in ``helpers.py``."""

from __future__ import annotations

import os

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "rotations",
    max_examples=40,
    deadline=None,
    # The same examples on every run, so CI is reproducible; edge cases found while exploring
    # are kept as explicit tests.
    # HYPOTHESIS_EXPLORE=1 draws fresh examples instead, to hunt for new edge cases.
    derandomize=os.environ.get("HYPOTHESIS_EXPLORE") != "1",
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("rotations")

@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(2024)
