"""The book's measured comparison of rotation representations.

Every number of the comparison and verdict chapters comes from here, computed when the book
builds: :mod:`.storage` (bytes of real arrays), :mod:`.counts` (operation counts of the derived
formulas beside the published ones), :mod:`.timing` (a side-by-side timing harness and the
operations it times), :mod:`.drift` (long chains of compositions in float32 and float64),
:mod:`.interpolation_quality` (angular-speed variation of four interpolation methods),
:mod:`.singularities` (conditioning of the maps to each representation) and :mod:`.verdict`
(the verdict table, built from those results by stated rules).

Importing this package imports numpy only; :mod:`.counts` imports sympy when called.
"""

from . import (
    counts,
    drift,
    integration,
    interpolation_quality,
    singularities,
    storage,
    timing,
    verdict,
)

__all__ = [
    "counts",
    "drift",
    "integration",
    "interpolation_quality",
    "singularities",
    "storage",
    "timing",
    "verdict",
]
