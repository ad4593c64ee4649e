"""What the two inside-outside kinds share: their inputs, the ray's crossing rule and the
boundary test.

The ray goes from the test point P = (px, py) towards +x. Edge i (numbered from 1, as a
textbook table numbers them) joins vertex i to vertex i + 1, the last vertex to the first.
Under the half-open rule an edge crosses the ray when exactly one of its endpoints has
y > py and it meets the line y = py at x > px. A vertex lying on the ray is then counted
by exactly one of its two edges when the polygon passes through the line there, and by
none or both when the polygon only touches the line, so parity and winding sums come out
right without choosing another ray.

Coordinates are exact: ints and `fractions.Fraction`s (a YAML decimal such as 0.5 arrives
as a Fraction), so a crossing x like 66/7 is never rounded.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from decimal import Decimal, localcontext
from fractions import Fraction
from typing import Any

from reference.kind import SolverError, exact

Number = int | Fraction
Point = tuple[Number, Number]

#: The most vertices a problem's polygon may have: one row per edge, and a textbook
#: polygon has a handful.
MAX_VERTICES = 10_000

#: half_open is the rule of the algorithm; the others are students' variants, kept here so
#: that a mistake is the same code path with another rule (see the kinds' mutants):
#: ``closed`` counts an edge whose endpoint lies on the line (a vertex on the ray counted by
#: both its edges), ``open`` counts neither, ``left`` counts crossings at x < px.
RULES = ("half_open", "closed", "open", "left")

_COORD: Mapping[str, Any] = {"type": "number"}
_VERTEX: Mapping[str, Any] = {"type": "array", "items": _COORD, "minItems": 2, "maxItems": 2}

GIVEN_SCHEMA: Mapping[str, Any] = {
    "type": "object",
    "required": ["polygon", "point"],
    "additionalProperties": False,
    "properties": {
        "polygon": {"type": "array", "items": _VERTEX, "minItems": 3,
                    "maxItems": MAX_VERTICES,
                    "description": "the vertices [x, y] in order; the last joins the first"},
        "point": {**_VERTEX, "description": "the point to test, [x, y]"},
    },
}

#: headings students write beside the graded columns (the endpoints, a running count)
IGNORED = ("vertices", "endpoints", "from", "to", "edge endpoints", "y range", "y1", "y2",
           "count", "running count", "total", "running total", "sum", "running sum",
           "direction", "up/down", "remark", "remarks", "reason")


def coordinate(v: Any, what: str) -> Number:
    """An exact coordinate; a float is read as the decimal it prints as.

    >>> coordinate(3, "x"), coordinate(0.1, "x"), coordinate(Fraction(5, 2), "x")
    (3, Fraction(1, 10), Fraction(5, 2))
    """
    if isinstance(v, float):
        if not math.isfinite(v):
            raise SolverError(f"{what} must be a finite number, not {v}")
        v = Fraction(repr(v))
    try:
        return exact(v)
    except TypeError:
        raise SolverError(f"{what} must be a number, not {v!r}") from None


def vertex(v: Any, what: str) -> Point:
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise SolverError(f"{what} must be a point [x, y], not {v!r}")
    return coordinate(v[0], f"{what}[0]"), coordinate(v[1], f"{what}[1]")


@dataclass(frozen=True)
class PolygonParams:
    """What both inside tests are given: the polygon, the point, and where the point
    lies on the boundary (the edges through it; empty when it is off the boundary)."""

    polygon: tuple[Point, ...]
    point: Point
    on_edges: tuple[int, ...]

    @property
    def n(self) -> int:
        return len(self.polygon)

    @property
    def boundary(self) -> bool:
        return bool(self.on_edges)


def polygon_and_point(given: Mapping[str, Any]) -> tuple[tuple[Point, ...], Point]:
    """The polygon's vertices and the test point, checked.

    A vertex repeated by the next one (the first repeated at the end, as some books write
    a closed polygon) would make an edge of length 0 and shift the edge numbers: it is
    refused rather than silently skipped, so that edge i is always the i-th written.

    >>> polygon_and_point({"polygon": [[0, 0], [4, 0], [0, 4]], "point": [1, 1]})
    (((0, 0), (4, 0), (0, 4)), (1, 1))
    >>> polygon_and_point({"polygon": [[0, 0], [4, 0], [0, 4], [0, 0]], "point": [1, 1]})
    Traceback (most recent call last):
    ...
    reference.kind.SolverError: polygon vertex 4 (0, 0) repeats vertex 1: edge 4 would have \
length 0 (list each vertex once; the last vertex joins the first by itself)
    """
    raw = given.get("polygon")
    if not isinstance(raw, (list, tuple)):
        raise SolverError(f"polygon must be a list of vertices [x, y], not {raw!r}")
    if len(raw) < 3:
        raise SolverError(f"a polygon needs at least 3 vertices, not {len(raw)}")
    if len(raw) > MAX_VERTICES:
        raise SolverError(f"a polygon may have at most {MAX_VERTICES:,} vertices, "
                          f"not {len(raw):,}")
    vertices = tuple(vertex(v, f"polygon vertex {i}") for i, v in enumerate(raw, 1))
    n = len(vertices)
    for i in range(n):
        j = (i + 1) % n
        if vertices[i] == vertices[j]:
            later, earlier = (j, i) if j else (i, j)
            raise SolverError(
                f"polygon vertex {later + 1} {show_point(vertices[later])} repeats vertex "
                f"{earlier + 1}: edge {i + 1} would have length 0 (list each vertex once; "
                "the last vertex joins the first by itself)")
    return vertices, vertex(given.get("point"), "point")


def edge(vertices: Sequence[Point], i: int) -> tuple[Point, Point]:
    """Edge ``i`` (from 1): vertex i to vertex i + 1, the last back to the first."""
    return vertices[i - 1], vertices[i % len(vertices)]


@dataclass(frozen=True)
class Crossing:
    x: Number     # where the edge meets the line y = py
    up: bool      # the edge goes upward (towards +y) through the line


def crossing(a: Point, b: Point, p: Point, rule: str = "half_open") -> Crossing | None:
    """Where edge a→b crosses the ray from ``p`` towards +x under ``rule``, or None.

    The half-open rule: exactly one endpoint has y > py, and the crossing is at x > px.

    >>> crossing((0, 0), (4, 2), (2, 2)) is None   # ends on the ray: not above, not counted
    True
    >>> crossing((4, 2), (0, 4), (2, 2))           # starts on the ray, goes up: counted
    Crossing(x=4, up=True)
    >>> crossing((0, 0), (4, 2), (2, 2), "closed") # the closed rule counts the vertex again
    Crossing(x=4, up=True)
    >>> crossing((9, 1), (10, 8), (3, 4))
    Crossing(x=Fraction(66, 7), up=True)
    """
    (_, ay), (_, by), (px, py) = a, b, p
    if rule in ("half_open", "left"):
        meets = (ay > py) != (by > py)
    elif rule == "closed":
        meets = ay != by and min(ay, by) <= py <= max(ay, by)
    elif rule == "open":
        meets = min(ay, by) < py < max(ay, by)
    else:
        raise ValueError(f"unknown crossing rule {rule!r}")
    if not meets:
        return None
    x = meet_x(a, b, py)
    if not (x < px if rule == "left" else x > px):
        return None
    return Crossing(x, by > ay)


def meet_x(a: Point, b: Point, y: Number) -> Number:
    """The x where the line through a and b (not horizontal) meets the line at ``y``.

    >>> meet_x((7, 8), (5, 4), 5)
    Fraction(11, 2)
    """
    (ax, ay), (bx, by) = a, b
    return exact(ax + Fraction(y - ay) * (bx - ax) / (by - ay))


def on_segment(a: Point, b: Point, p: Point) -> bool:
    """Is ``p`` on the closed segment a–b?

    >>> on_segment((0, 0), (4, 2), (2, 1)), on_segment((0, 0), (4, 2), (6, 3))
    (True, False)
    """
    (ax, ay), (bx, by), (px, py) = a, b, p
    if (bx - ax) * (py - ay) != (by - ay) * (px - ax):
        return False
    return min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by)


def boundary_edges(vertices: Sequence[Point], p: Point) -> tuple[int, ...]:
    """The edges (from 1) that ``p`` lies on; empty when ``p`` is off the boundary."""
    return tuple(i for i in range(1, len(vertices) + 1) if on_segment(*edge(vertices, i), p))


def vertex_on_ray_line(vertices: Sequence[Point], p: Point) -> bool:
    """Does a vertex lie on the line y = py? Only then do the vertex rules differ."""
    return any(v[1] == p[1] for v in vertices)


def subtended_angle(a: Point, b: Point, p: Point) -> float:
    """The signed angle in degrees that edge a→b subtends at ``p``, counter-clockwise
    positive, in (−180, 180). ``p`` must not lie on the edge.

    >>> subtended_angle((1, 0), (0, 1), (0, 0)), subtended_angle((0, 1), (1, 0), (0, 0))
    (90.0, -90.0)
    """
    ux, uy = a[0] - p[0], a[1] - p[1]
    vx, vy = b[0] - p[0], b[1] - p[1]
    cross, dot = ux * vy - uy * vx, ux * vx + uy * vy
    if cross == 0 and dot <= 0:
        raise ValueError("the point lies on the edge: its angle is undefined")
    return math.degrees(math.atan2(float(cross), float(dot)))


def boundary_refusal(edges: Sequence[int], p: Point) -> str:
    return (f"the point {show_point(p)} lies on edge {edges[0]} of the polygon: the angle an "
            "edge through the point subtends is undefined (use method: crossings, which "
            "reports a boundary point as such)")


def show(v: Any) -> str:
    """A number as a student writes it: 6, 5.5, 66/7.

    >>> show(Fraction(11, 2)), show(Fraction(66, 7)), show(-3)
    ('5.5', '66/7', '-3')
    """
    if isinstance(v, Fraction):
        if v.denominator == 1:
            return str(v.numerator)
        d = v.denominator
        while d % 2 == 0:
            d //= 2
        while d % 5 == 0:
            d //= 5
        if d == 1:  # a finite decimal: write it out exactly
            digits = max(len(str(v.denominator)), 1) * 4
            with localcontext() as ctx:
                ctx.prec = len(str(abs(v.numerator))) + digits
                return format(Decimal(v.numerator) / Decimal(v.denominator), "f")
        return f"{v.numerator}/{v.denominator}"
    if isinstance(v, float):
        return format(v, ".6g")
    return str(v)


def show_point(p: Sequence[Any]) -> str:
    return "(" + ", ".join(show(c) for c in p) + ")"


def edge_text(vertices: Sequence[Point], i: int) -> str:
    a, b = edge(vertices, i)
    return f"edge {i} {show_point(a)}→{show_point(b)}"


def why(vertices: Sequence[Point], i: int, p: Point) -> str:
    """Why edge ``i`` does or does not cross the ray under the half-open rule, for
    feedback.

    >>> why(((0, 0), (4, 2), (0, 4)), 3, (2, 2))
    'edge 3 (0, 4)→(0, 0): only (0, 4) has y > 2; it meets y = 2 at x = 0 < 2: left of the \
point: not counted'
    >>> why(((0, 0), (4, 2), (0, 4)), 1, (2, 2))
    'edge 1 (0, 0)→(4, 2) ((4, 2) lies on the line y = 2: not above it): no endpoint has \
y > 2, so it does not cross'
    """
    a, b = edge(vertices, i)
    px, py = p
    head = edge_text(vertices, i)
    on_line = [v for v in (a, b) if v[1] == py]
    if on_line and a[1] != b[1]:
        head += f" ({show_point(on_line[0])} lies on the line y = {show(py)}: not above it)"
    above = [v for v in (a, b) if v[1] > py]
    if a[1] == b[1]:
        return f"{head}: horizontal, so it never crosses a horizontal ray"
    if not above:
        return f"{head}: no endpoint has y > {show(py)}, so it does not cross"
    if len(above) == 2:
        return f"{head}: both endpoints have y > {show(py)}, so it does not cross"
    x = meet_x(a, b, py)
    side = ">" if x > px else "<" if x < px else "="
    verdict = "it crosses" if x > px else (
        "the point is on this edge" if x == px else "left of the point: not counted")
    return (f"{head}: only {show_point(above[0])} has y > {show(py)}; it meets y = {show(py)} "
            f"at x = {show(x)} {side} {show(px)}: {verdict}")
