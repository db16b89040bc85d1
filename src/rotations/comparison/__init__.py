"""The book's measured comparison of rotation representations.

Every number of the comparison and verdict chapters comes from here, computed when the book
builds: :mod:`.storage` (bytes of real arrays), :mod:`.counts` (operation counts of the derived
formulas beside the published ones, and of what each compiled candidate computes),
:mod:`.kernels` (every candidate of every representation as a compiled loop of equal care),
:mod:`.timing` (a side-by-side timing harness, the numpy-level and the compiled candidates it
times, bootstrap intervals of their ratios), :mod:`.drift` (long chains of compositions in
float32 and float64, and the repairs),
:mod:`.path_evenness` (how evenly four interpolation methods move: angular-speed variation),
:mod:`.singularities` (conditioning of the maps to each representation) and :mod:`.verdict`
(the verdict table, built from those results by stated rules).

Importing this package imports numpy only; :mod:`.counts` imports sympy when called, and
:mod:`.kernels` (numba) is imported when a compiled timing or check first needs it.
"""

from . import (
    counts,
    drift,
    integration,
    path_evenness,
    singularities,
    storage,
    timing,
    verdict,
)

__all__ = [
    "counts",
    "drift",
    "integration",
    "path_evenness",
    "singularities",
    "storage",
    "timing",
    "verdict",
]
