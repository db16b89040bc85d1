"""Every public function of `rotations` documents itself with examples that run.

`make test` runs the examples (`pytest --doctest-modules` over `src/rotations/__init__.py` and
`src/rotations/_*.py`, the `DOCTESTS` of the Makefile); these tests check that every name in
`rotations.__all__` has an Examples section with at least one doctest, and that it lives in a
module that collection reaches, so a new function cannot slip past either.
"""

from __future__ import annotations

import doctest
import inspect
import re
from pathlib import Path

import pytest

import rotations

SRC = Path(rotations.__file__).resolve().parent

FUNCTIONS = sorted(n for n in rotations.__all__ if inspect.isfunction(getattr(rotations, n)))

# The axis-angle and rotation-vector functions move to their own module with their examples
# (issue 18, deliverable 3); until that lands they are expected to lack them.
def _params():
    for name in FUNCTIONS:
        yield pytest.param(name, id=name)


def test_there_are_public_functions():
    assert len(FUNCTIONS) > 50


@pytest.mark.parametrize("name", list(_params()))
def test_public_function_has_examples(name: str):
    doc = inspect.getdoc(getattr(rotations, name)) or ""
    assert re.search(r"^Examples\n-{8,}$", doc, re.M), f"{name}: no numpydoc Examples section"
    examples = doctest.DocTestParser().get_examples(doc.split("Examples\n--------", 1)[1])
    assert examples, f"{name}: the Examples section has no doctest (>>>)"


@pytest.mark.parametrize("name", FUNCTIONS)
def test_public_function_is_collected_for_doctests(name: str):
    path = Path(inspect.getsourcefile(getattr(rotations, name))).resolve()
    assert path.parent == SRC and (path.name == "__init__.py" or path.name.startswith("_")), (
        f"{name} is defined in {path}, outside what `make test` collects for doctests "
        "(src/rotations/__init__.py and src/rotations/_*.py)"
    )
