"""The analytic catenary through two points, vectorised over arrays of problems."""

from marsupial._core import catenary as _catenary

Solution = _catenary.Solution
solve = _catenary.solve

__all__ = ["Solution", "solve"]
