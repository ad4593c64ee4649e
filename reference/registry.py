"""Every problem kind, by name. Adding a kind is one module and one line here."""

from __future__ import annotations

from collections.abc import Mapping

from reference import (
    boundary_fill,
    bresenham_circle,
    bresenham_line,
    dda_line,
    even_odd_test,
    flood_fill,
    midpoint_circle,
    midpoint_ellipse,
    transform_2d,
    transform_3d,
    winding_number,
    window_to_viewport,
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
        boundary_fill.KIND,
        flood_fill.KIND,
        even_odd_test.KIND,
        winding_number.KIND,
        transform_2d.KIND,
        transform_3d.KIND,
        window_to_viewport.KIND,
    )
}
