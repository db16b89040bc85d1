"""The one way this package compiles a kernel.

Every compiled loop in :mod:`rotations` (the representation kernels, and the candidates the
comparison chapter measures) is decorated with :func:`kernel`, so each gets the same compiler
settings: numba's ``njit`` in nopython mode, machine code cached on disk beside the source, no
fast-math (IEEE results, so kernels agree with numpy to the last bits the tests ask for), and
numpy's error model (division by zero gives inf/nan instead of raising inside the loop; the
public functions validate their input before, or from a flag returned by, the kernel).

Two forms::

    @kernel                      # lazy: compiled for the argument types of the first call
    def f(x): ...

    @kernel("float64(float64[::1])")   # eager: compiled (or loaded from the cache) at import
    def g(x): ...

The package's own kernels use the eager form with exactly one signature each. Two processes
that compile the same kernel at once (chapters executed in parallel on a fresh clone) then
write the same single entry of that kernel's cache index; numba writes every cache file to a
temporary name and renames it into place (``os.replace``, atomic on POSIX), so a reader sees
either no entry or a whole one. A lazy kernel compiled for several argument types in several
processes at once could, by contrast, lose or cross index entries (numba's index update is a
read-modify-write); :func:`warm_up` compiles everything once, in one process, before a
parallel run, which avoids that and the duplicated compile work.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any, TypeVar, overload

from numba import njit

F = TypeVar("F", bound=Callable[..., Any])

__all__ = ["KERNEL_OPTIONS", "inline_kernel", "kernel", "warm_up"]

#: Compiler settings shared by every kernel of the package.
KERNEL_OPTIONS: dict[str, Any] = {
    "cache": True,
    "nogil": True,
    "fastmath": False,
    "error_model": "numpy",
    "boundscheck": False,
}


@overload
def kernel(fn: F) -> F: ...


@overload
def kernel(fn: str | list[str]) -> Callable[[F], F]: ...


def kernel(fn: F | str | list[str]) -> F | Callable[[F], F]:
    """Compile a function with the package's shared settings (:data:`KERNEL_OPTIONS`).

    Parameters
    ----------
    fn : callable or str or list of str
        The function (compiled lazily, for the types of its first call), or numba
        signature(s), in which case a decorator is returned that compiles eagerly.
    """
    if callable(fn):
        return njit(**KERNEL_OPTIONS)(fn)
    return njit(fn, **KERNEL_OPTIONS)


def inline_kernel(fn: F) -> F:
    """Compile a small step with the shared settings, inlined into every kernel that calls it.

    numba inlines the function at its intermediate representation (``inline="always"``), so a
    step shared by several loops (:func:`rotations._kinematics_kernels.rk4_step`, say) costs
    each of them what writing it out in place would: a fair comparison of loops that share it.

    Parameters
    ----------
    fn : callable
        The function, compiled lazily for the types it is called with.
    """
    return njit(inline="always", **KERNEL_OPTIONS)(fn)


def warm_up(env: dict[str, str] | None = None, timeout: float = 900.0) -> float:
    """Compile (or load from the cache) every kernel of the package in one fresh process.

    Run this once before several processes import :mod:`rotations` at the same time (the
    book's parallel execution of chapters does), so that none of them compiles.

    Parameters
    ----------
    env : dict, optional
        Environment of the process (default: this one's).
    timeout : float
        Seconds before giving up.

    Returns
    -------
    float
        Wall-clock seconds the import took.

    Raises
    ------
    RuntimeError
        If the import fails or writes anything to stderr (a numba warning, say).
    """
    start = time.perf_counter()
    res = subprocess.run(
        [sys.executable, "-c", "import rotations"],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=dict(os.environ) if env is None else env,
        check=False,
    )
    if res.returncode != 0 or res.stderr.strip():
        raise RuntimeError(
            f"compiling the rotations kernels failed (exit {res.returncode}):\n{res.stderr}"
        )
    return time.perf_counter() - start
