"""CONTRIBUTING's placement rule, checked on the package as it is.

* ``X_from_Y`` lives in ``_Y.py`` and its inverse ``Y_from_X`` beside it, where ``Y`` is the
  representation that is not one of the two hubs (quaternion, matrix); the conversions between
  the two hubs live in ``_matrix.py``.
* A module of the numeric core never imports another module's private (``_name``) helper:
  argument helpers live in ``_validation.py``, compiled loops in ``_kernels.py``.
"""

from __future__ import annotations

import ast
import importlib
import re
from pathlib import Path

import pytest

import rotations as rt

SRC = Path(rt.__file__).parent

#: Representation (as spelled in function names) -> the private module that holds it.
MODULE_OF = {
    "quaternion": "_quaternion",
    "matrix": "_matrix",
    "axis_angle": "_axis_angle",
    "rotation_vector": "_axis_angle",  # the compact form of axis-angle
    "euler": "_euler",
    "gibbs": "_gibbs",
    "mrp": "_mrp",
    "cayley": "_cayley",
}
HUBS = ("quaternion", "matrix")
CONVERSION = re.compile(rf"^({'|'.join(MODULE_OF)})_from_({'|'.join(MODULE_OF)})$")


def home(name: str) -> str | None:
    """The module the rule puts ``name`` in; None if it converts no pair of representations."""
    m = CONVERSION.match(name)
    if not m:
        return None
    x, y = m.groups()
    if x in HUBS and y in HUBS:
        return "_matrix"
    return MODULE_OF[y] if y not in HUBS else MODULE_OF[x]


CONVERSIONS = [n for n in rt.__all__ if home(n)]


def test_the_rule_covers_the_conversions():
    # Every direction of every representation is there, so the rule is checked on all of them.
    assert len(CONVERSIONS) >= 16
    for rep in MODULE_OF:
        assert any(rep in n for n in CONVERSIONS), rep


@pytest.mark.parametrize("name", CONVERSIONS)
def test_conversion_lives_in_its_module(name):
    assert getattr(rt, name).__module__ == f"rotations.{home(name)}"


@pytest.mark.parametrize("name", CONVERSIONS)
def test_inverse_lives_beside_it(name):
    x, y = CONVERSION.match(name).groups()
    inverse = f"{y}_from_{x}"
    if inverse in rt.__all__:
        assert getattr(rt, inverse).__module__ == getattr(rt, name).__module__


CORE = sorted(p for p in SRC.glob("*.py") if p.name != "__init__.py")


@pytest.mark.parametrize("path", CORE, ids=lambda p: p.name)
def test_no_private_helper_crosses_modules(path):
    tree = ast.parse(path.read_text())
    crossing = [
        f"from {'.' * node.level}{node.module} import {alias.name}"
        for node in ast.walk(tree)
        if isinstance(node, ast.ImportFrom) and node.level >= 1 and node.module  # not a module
        for alias in node.names
        if alias.name.startswith("_") and alias.name != "__version__"
    ]
    assert not crossing, f"{path.name} imports private helpers of another module: {crossing}"


def test_argument_helpers_live_in_validation():
    validation = importlib.import_module("rotations._validation")
    for helper in ("quaternion_arg", "vector_arg", "scalar_arg", "matrix_arg", "euler_arg",
                   "explain_quaternion", "pair_rows", "as_rows", "check_rotation_block",
                   "parse_choice", "positive_arg", "sequence_arg"):  # fmt: skip
        assert helper in validation.__all__
    for mod in ("_quaternion", "_matrix", "_axis_angle", "_euler", "_interpolation"):
        names = vars(importlib.import_module(f"rotations.{mod}"))
        assert not any(n in names for n in ("_quat", "_vec", "_scalar", "_mat", "_rows", "_pair"))
