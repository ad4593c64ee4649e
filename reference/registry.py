"""Every problem kind, by name. Adding a kind is one module and one line here."""

from __future__ import annotations

from collections.abc import Mapping

from reference import (
    bresenham_circle,
    bresenham_line,
    dda_line,
    midpoint_circle,
    midpoint_ellipse,
)
from reference.kind import Kind

KINDS: Mapping[str, Kind] = {
    k.name: k
    for k in (
        dda_line.KIND,
        bresenham_line.KIND,
        midpoint_circle.KIND,
        bresenham_circle.KIND,
        midpoint_ellipse.KIND,
    )
}
