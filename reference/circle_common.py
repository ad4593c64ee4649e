"""What the two circle kinds share: their inputs and their 8-way symmetric result."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from reference.kind import (
    POINT_SCHEMA,
    SolverError,
    integer,
    octant_symmetry,
    point,
    translate,
    unique_sorted,
)

PLOTS = ("full", "octant")

GIVEN_SCHEMA: Mapping[str, Any] = {
    "type": "object",
    "required": ["radius"],
    "additionalProperties": False,
    "properties": {"radius": {"type": "integer", "minimum": 0}, "center": POINT_SCHEMA},
}


def radius_and_center(given: Mapping[str, Any]) -> tuple[int, tuple[int, int]]:
    radius = integer(given.get("radius"), "radius")
    if radius < 0:
        raise SolverError(f"radius must be 0 or more, not {radius}")
    return radius, point(given.get("center", [0, 0]), "center")


def circle_pixels(radius: int, center: tuple[int, int], plot: str,
                  rows: Sequence[Mapping[str, Any]]) -> list[tuple[int, int]]:
    """The start (0, r) and each row's point, mirrored into all octants unless ``plot`` is
    ``octant``, then translated to ``center``."""
    octant = [(0, radius)] + [(r["x"], r["y"]) for r in rows
                              if r.get("x") is not None and r.get("y") is not None]
    if plot == "octant":
        return translate(octant, center)
    return translate(unique_sorted([q for x, y in octant for q in octant_symmetry(x, y)]), center)


def octant_rows(radius: int) -> int:
    # x runs from 1 to about r/√2; one row more covers the last step across x = y.
    return int(radius * 0.7072) + 2
