"""The one way this package compiles a kernel.

Every compiled loop in :mod:`rotations` (the representation kernels, and the candidates the
comparison chapter measures) is decorated with :func:`kernel`, so each gets the same compiler
settings: numba's ``njit`` in nopython mode, machine-code cached on disk beside the source, no
fast-math (IEEE results, so kernels agree with numpy to the last bits the tests ask for), and
numpy's error model (division by zero gives inf/nan instead of raising inside the loop; the
public functions validate their input before a kernel sees it).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

from numba import njit

F = TypeVar("F", bound=Callable[..., Any])

#: Compiler settings shared by every kernel of the package.
KERNEL_OPTIONS: dict[str, Any] = {
    "cache": True,
    "nogil": True,
    "fastmath": False,
    "error_model": "numpy",
    "boundscheck": False,
}


def kernel(fn: F) -> F:
    """Compile ``fn`` with the package's shared settings (:data:`KERNEL_OPTIONS`)."""
    return njit(**KERNEL_OPTIONS)(fn)
