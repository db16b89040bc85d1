"""The lock file is the single source of versions; environment.yml must match it."""

from __future__ import annotations

import importlib.metadata as md
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import sync_environment  # noqa: E402

PIN = re.compile(r"^([A-Za-z0-9_.\-]+)==([A-Za-z0-9_.+\-]+)$")


def test_every_lock_line_is_an_exact_pin():
    for pin in sync_environment.lock_pins():
        assert PIN.match(pin), f"requirements.lock line is not 'name==version': {pin!r}"


def test_environment_yml_matches_the_lock():
    actual = (ROOT / "environment.yml").read_text()
    assert actual == sync_environment.render(), (
        "environment.yml has drifted from requirements.lock; run python tools/sync_environment.py"
    )


@pytest.mark.parametrize(
    "name",
    [
        "numpy",
        "sympy",
        "matplotlib",
        "pyvista",
        "jupyter-book",
        "myst-nb",
        "scipy",
        "numba",
        "llvmlite",
    ],
)
def test_installed_versions_are_the_locked_ones(name):
    pins = dict(PIN.match(p).groups() for p in sync_environment.lock_pins())
    canonical = {k.lower().replace("_", "-"): v for k, v in pins.items()}
    assert md.version(name) == canonical[name], (
        f"{name}: installed {md.version(name)}, lock {canonical[name]}"
    )


def test_jupyter_book_is_version_one():
    assert md.version("jupyter-book").startswith("1."), "the book needs Jupyter Book 1.x (Sphinx)"
