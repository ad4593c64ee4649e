"""Reference solvers: each problem kind's algorithm as a step function and its trace.

>>> from reference import solve_problem
>>> trace = solve_problem("midpoint_circle", {"radius": 10})
>>> trace.rows[-1]
{'k': 6, 'p': 5, 'x': 7, 'y': 7, 'two_x': 14, 'two_y': 14}
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from reference.kind import MAX_ROWS, Column, Field, Kind, SolverError, Trace, solve
from reference.registry import KINDS

__all__ = ["KINDS", "MAX_ROWS", "Column", "Field", "Kind", "SolverError", "Trace", "solve",
           "solve_problem"]


def solve_problem(kind: str, given: Mapping[str, Any],
                  options: Mapping[str, Any] | None = None) -> Trace:
    """Solve by kind name; an unknown name is a `SolverError` listing the known ones."""
    if kind not in KINDS:
        raise SolverError(f"unknown kind {kind!r}; expected one of {', '.join(sorted(KINDS))}")
    return solve(KINDS[kind], given, options)
