"""The even-odd (odd parity, crossing number) inside-outside test.

A ray goes from the point P = (px, py) towards +x. Edge i joins vertex i to vertex i + 1
(the last vertex to the first); edges are numbered from 1, as a textbook table numbers
them. Row i says whether edge i crosses the ray under the half-open rule (exactly one
endpoint has y > py, and the edge meets the line y = py at x > px) and, when it does,
``x_cross``, the exact x where it meets that line (blank otherwise). The result counts the
crossings; P is inside when the count is odd.

A point on the boundary (on an edge or at a vertex) is reported as such: ``inside`` is
then the string ``"boundary"``; the rows are still the half-open rule's. Polygons may
intersect themselves (a pentagram's centre has an even count: outside under this rule).
A repeated consecutive vertex (an edge of length 0) is refused, so that the edge numbers
are those of the polygon as written.

The ray through a vertex, triangle (0, 0) (4, 2) (0, 4) and P = (2, 2): edge 1 ends on the
ray and is not counted, edge 2 starts on it and goes up, so it is; the vertex counts once.

>>> from reference.kind import solve
>>> t = solve(KIND, {"polygon": [[0, 0], [4, 2], [0, 4]], "point": [2, 2]})
>>> [(r["edge"], r["crosses"], r["x_cross"]) for r in t.rows]
[(1, False, None), (2, True, 4), (3, False, None)]
>>> t.result
{'crossings': 1, 'inside': True}
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from reference.inside_common import (
    GIVEN_SCHEMA,
    IGNORED,
    Number,
    PolygonParams,
    boundary_edges,
    crossing,
    edge,
    polygon_and_point,
    vertex_on_ray_line,
    why,
)
from reference.kind import Column, Field, Kind, Mutant, Row, exact


@dataclass(frozen=True)
class Params(PolygonParams):
    rule: str = "half_open"      # another rule only in a mutant (inside_common.RULES)


@dataclass(frozen=True)
class State:
    params: Params
    edge: int                  # from 1
    crosses: bool
    x_cross: Number | None     # where the edge meets y = py, when it crosses
    before: int                # crossings counted on edges 1 .. edge − 1

    @property
    def count(self) -> int:
        """Crossings counted up to and including this edge."""
        return self.before + (1 if self.crosses else 0)


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    polygon, p = polygon_and_point(given)
    return Params(polygon, p, boundary_edges(polygon, p))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {}


def _at(p: Params, i: int, before: int) -> State:
    """The row of edge ``i`` under the params' rule."""
    c = crossing(*edge(p.polygon, i), p.point, p.rule)
    return State(p, i, c is not None, None if c is None else c.x, before)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State:
    return _at(p, 1, 0)


def step(s: State) -> State | None:
    if s.edge >= s.params.n:
        return None
    return _at(s.params, s.edge + 1, s.count)


def _bool(v: Any) -> bool:
    if isinstance(v, bool):
        return v
    if isinstance(v, int) and v in (0, 1):  # a 1/0 column
        return bool(v)
    raise ValueError(f"not a yes/no value: {v!r}")


def _number_or_none(v: Any) -> Number | float | None:
    if v is None or isinstance(v, float):
        return v
    return exact(v)


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    """The state of a student's row. Which edge the row is about comes from ``like``, the
    state expected there (an edge label numbers rows, as k does); the count before it is
    ``like``'s, so a count slipped on an earlier row is carried."""
    if like is not None:
        i, before = like.edge, like.before
    else:
        i = int(values["edge"])
        if not 1 <= i <= p.n:
            raise ValueError(f"no edge {i}")
        before = sum(1 for j in range(1, i) if _at(p, j, 0).crosses)
    return State(p, i, _bool(values["crosses"]), _number_or_none(values.get("x_cross")), before)


def row(s: State) -> Row:
    return {"edge": s.edge, "crosses": s.crosses, "x_cross": s.x_cross}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    """The count of rows that cross; inside when it is odd (or "boundary").

    >>> p = prepare({"polygon": [[0, 0], [4, 0], [4, 4], [0, 4]], "point": [2, 0]}, {})
    >>> result(p, [{"crosses": True}, {"crosses": False}])
    {'crossings': 1, 'inside': 'boundary'}
    """
    crossings = sum(1 for r in rows if r.get("crosses") is True or r.get("crosses") == 1)
    return {"crossings": crossings, "inside": "boundary" if p.boundary else crossings % 2 == 1}


def estimate(p: Params) -> int:
    return p.n


def _explain(before: State | None, after: State) -> str:
    p = after.params
    text = why(p.polygon, after.edge, p.point)
    if after.edge in p.on_edges:
        text += f"; the point lies on edge {after.edge}: it is on the boundary"
    return f"{text} (crossings so far: {after.count})"


def _vertex_rule(rule: str) -> Callable[[Params], Params | None]:
    """A student's vertex rule, when a vertex lies where it makes a difference."""
    def params(p: Params) -> Params | None:
        return replace(p, rule=rule) if vertex_on_ray_line(p.polygon, p.point) else None
    return params


VERTEX_RULE = ("An edge crosses the ray when exactly one endpoint has y > py (half-open): "
               "a vertex on the ray is counted once where the polygon passes through the "
               "ray and zero or two times where it only touches it, never by a closed "
               "test y1 <= py <= y2 on both edges.")

KIND = Kind(
    name="even_odd_test",
    title="Even-odd inside-outside test",
    given_schema=GIVEN_SCHEMA,
    options_schema={"type": "object", "additionalProperties": False, "properties": {}},
    setup_fields=(),
    step_fields=(
        Field("edge", "edge", weight=0,
              aliases=("edge no", "edge number", "side", "segment", "e", "i", "#"),
              doc="edge i joins vertex i to vertex i + 1 (the last to the first), from 1"),
        Field("crosses", "crosses", type="bool",
              aliases=("crosses ray", "crosses the ray", "crossing", "intersects",
                       "intersects ray", "intersection", "cuts", "counted", "cross"),
              doc="exactly one endpoint has y > py and the crossing lies at x > px"),
        Field("x_cross", "x_cross",
              aliases=("x", "x crossing", "x intersection", "intersection x", "x_int",
                       "xint", "x at y = py", "crossing x", "xi"),
              doc="the exact x where the edge meets y = py, when it crosses; blank otherwise"),
    ),
    result_fields=(
        Field("crossings", "crossings",
              aliases=("number of crossings", "crossing number", "intersections",
                       "total crossings", "cn")),
        Field("inside", "inside", type="bool",
              aliases=("inside?", "verdict", "position", "inside/outside"),
              doc="True when the count is odd, False when even, 'boundary' on the boundary"),
    ),
    columns=(
        Column("edge", ("edge",)),
        Column("crosses", ("crosses",)),
        Column("x_cross", ("x_cross",)),
    ),
    mutants=(
        Mutant("wrong_vertex_rule", VERTEX_RULE, params=_vertex_rule("closed")),
        Mutant("wrong_vertex_rule", VERTEX_RULE, params=_vertex_rule("open")),
        Mutant("left_ray",
               "The ray goes from the point towards +x: only crossings at x > px (to the "
               "point's right) are counted.",
               params=lambda p: replace(p, rule="left")),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate,
    ignored=IGNORED,
    doc=__doc__ or "",
)
