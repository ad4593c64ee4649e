"""The winding number (non-zero winding rule) of a polygon about a point.

Edge i joins vertex i to vertex i + 1 (the last vertex to the first); edges are numbered
from 1, as a textbook table numbers them. The point P is inside when the winding number
is non-zero. Two methods (option ``method``):

* ``crossings`` (the default): a ray goes from P towards +x; row i gives edge i's
  ``contribution`` under the half-open rule: +1 when the edge crosses the ray going up
  (exactly one endpoint has y > py, and that one is its end), −1 going down, 0 when it
  does not cross (the crossing must lie at x > px). The winding number is their sum.
* ``angles`` (as the question bank's Q7 computes it): row i gives the signed ``angle``
  in degrees that edge i subtends at P, counter-clockwise positive, in (−180, 180); the
  winding number is the sum / 360, rounded to the nearest integer (an exact integer up to
  floating point for a point off the boundary). The angle of an edge through P is
  undefined, so a boundary point is refused under this method.

Both step fields are declared and every row has both: the problem's method's value, and
None (a blank cell) for the other, which weighs 0 (see ``weights``), so a table is graded
on its own method's column.

A point on the boundary is reported as such under ``crossings``: ``inside`` is then the
string ``"boundary"``; the rows and the winding number are still the half-open rule's.
Polygons may intersect themselves. A repeated consecutive vertex (an edge of length 0)
is refused, so that the edge numbers are those of the polygon as written.

A self-intersecting polygon that winds twice about the origin:

>>> from reference.kind import solve
>>> twice = [[1, 2], [-2, 2], [-2, -2], [2, -2], [2, 1], [-1, 1], [-1, -1], [1, -1]]
>>> t = solve(KIND, {"polygon": twice, "point": [0, 0]})
>>> [r["contribution"] for r in t.rows], t.result
([0, 0, 0, 1, 0, 0, 0, 1], {'winding_number': 2, 'inside': True})
>>> t.rows[0]
{'edge': 1, 'contribution': 0, 'angle': None}
>>> t = solve(KIND, {"polygon": twice, "point": [0, 0]}, {"method": "angles"})
>>> round(sum(r["angle"] for r in t.rows), 9), t.result
(720.0, {'winding_number': 2, 'inside': True})
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from reference.inside_common import (
    GIVEN_SCHEMA,
    IGNORED,
    Point,
    PolygonParams,
    boundary_edges,
    boundary_refusal,
    crossing,
    edge,
    edge_text,
    polygon_and_point,
    show,
    subtended_angle,
    vertex_on_ray_line,
    why,
)
from reference.kind import Column, Field, Kind, Mutant, Row, SolverError, choice, exact

METHODS = ("crossings", "angles")


@dataclass(frozen=True)
class Params(PolygonParams):
    method: str = "crossings"
    # students' variants, used only by the mutants:
    rule: str = "half_open"     # inside_common.RULES
    sign: int = 1               # −1: the direction of every contribution or angle reversed
    unsigned: bool = False      # every crossing counted +1 (the even-odd count)


@dataclass(frozen=True)
class State:
    params: Params
    edge: int                   # from 1
    contribution: int | None    # method crossings
    angle: float | None         # method angles, degrees
    before: int | float         # the sum over edges 1 .. edge − 1

    @property
    def value(self) -> int | float:
        v = self.contribution if self.params.method == "crossings" else self.angle
        return 0 if v is None else v

    @property
    def total(self) -> int | float:
        """The sum up to and including this edge."""
        return self.before + self.value


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    polygon, p = polygon_and_point(given)
    method = choice(options, "method", METHODS)
    on_edges = boundary_edges(polygon, p)
    if on_edges and method == "angles":
        raise SolverError(boundary_refusal(on_edges, p))
    return Params(polygon, p, on_edges, method)


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {}


def contribution(p: Params, i: int) -> int:
    """Edge ``i``'s crossing contribution under the params' rule: +1 up, −1 down, 0.

    >>> p = prepare({"polygon": [[0, 0], [4, 2], [0, 4]], "point": [-1, 2]}, {})
    >>> [contribution(p, i) for i in (1, 2, 3)]
    [0, 1, -1]
    """
    c = crossing(*edge(p.polygon, i), p.point, p.rule)
    if c is None:
        return 0
    return 1 if p.unsigned else p.sign * (1 if c.up else -1)


def angle(p: Params, i: int) -> float:
    """The signed angle in degrees that edge ``i`` subtends at the point.

    >>> p = prepare({"polygon": [[0, 0], [4, 0], [4, 4], [0, 4]], "point": [2, 2]},
    ...             {"method": "angles"})
    >>> [angle(p, i) for i in (1, 2, 3, 4)]
    [90.0, 90.0, 90.0, 90.0]
    """
    return p.sign * subtended_angle(*edge(p.polygon, i), p.point)


def _at(p: Params, i: int, before: int | float) -> State:
    if p.method == "crossings":
        return State(p, i, contribution(p, i), None, before)
    return State(p, i, None, angle(p, i), before)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State:
    return _at(p, 1, 0 if p.method == "crossings" else 0.0)


def step(s: State) -> State | None:
    if s.edge >= s.params.n:
        return None
    return _at(s.params, s.edge + 1, s.total)


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    """The state of a student's row. Which edge it is about comes from ``like``, the state
    expected there (an edge label numbers rows, as k does); the sum before it is
    ``like``'s, so a slip on an earlier row is carried."""
    if like is not None:
        i, before = like.edge, like.before
    else:
        i = int(values["edge"])
        if not 1 <= i <= p.n:
            raise ValueError(f"no edge {i}")
        before = sum((_at(p, j, 0).value for j in range(1, i)), first(p).before)
    if p.method == "crossings":
        return State(p, i, exact(values["contribution"]), None, before)
    return State(p, i, None, float(values["angle"]), before)


def row(s: State) -> Row:
    # Both columns, the other method's blank: a table has the same headings either way.
    return {"edge": s.edge, "contribution": s.contribution, "angle": s.angle}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    """The winding number from the rows: the sum of the contributions, or the sum of the
    angles / 360 rounded to the nearest integer; inside when non-zero (or "boundary").

    >>> p = prepare({"polygon": [[0, 0], [4, 0], [4, 4], [0, 4]], "point": [2, 2]},
    ...             {"method": "angles"})
    >>> result(p, [{"angle": 90.0}, {"angle": 89.9}, {"angle": 90.1}, {"angle": 90}])
    {'winding_number': 1, 'inside': True}
    """
    if p.method == "crossings":
        wn = sum(exact(r["contribution"]) for r in rows if r.get("contribution") is not None)
    else:
        total = sum(float(r["angle"]) for r in rows if r.get("angle") is not None)
        wn = math.floor(total / 360 + 0.5)
    return {"winding_number": wn, "inside": "boundary" if p.boundary else wn != 0}


def estimate(p: Params) -> int:
    return p.n


def weights(p: Params, values: Mapping[str, Any]) -> dict[str, float]:
    # Only the problem's own method's column is marked.
    if p.method == "crossings":
        return {"contribution": 1, "angle": 0}
    return {"contribution": 0, "angle": 1}


def _direction(degrees: float) -> str:
    return format(degrees % 360, ".2f")


def _explain(before: State | None, after: State) -> str:
    p = after.params
    if p.method == "angles":
        a, b = edge(p.polygon, after.edge)
        px, py = p.point
        start = math.degrees(math.atan2(float(a[1] - py), float(a[0] - px)))
        end = math.degrees(math.atan2(float(b[1] - py), float(b[0] - px)))
        turn = "counter-clockwise: positive" if after.value > 0 else (
            "clockwise: negative" if after.value < 0 else "no turn")
        return (f"{edge_text(p.polygon, after.edge)} seen from {_show_point(p.point)}: from "
                f"{_direction(start)}° to {_direction(end)}°, {after.value:+.2f}° ({turn}); "
                f"sum so far {after.total:.2f}°")
    text = why(p.polygon, after.edge, p.point)
    if after.contribution:
        text += (", going up: +1" if after.contribution > 0 else ", going down: −1")
    if after.edge in p.on_edges:
        text += f"; the point lies on edge {after.edge}: it is on the boundary"
    return f"{text} (sum so far: {after.total})"


def _show_point(pt: Point) -> str:
    return f"({show(pt[0])}, {show(pt[1])})"


def _crossings_only(p: Params, **changes: Any) -> Params | None:
    return replace(p, **changes) if p.method == "crossings" else None


def _vertex_rule(rule: str) -> Callable[[Params], Params | None]:
    """A student's vertex rule, when a vertex lies where it makes a difference."""
    def params(p: Params) -> Params | None:
        if not vertex_on_ray_line(p.polygon, p.point):
            return None
        return _crossings_only(p, rule=rule)
    return params


VERTEX_RULE = ("An edge crosses the ray when exactly one endpoint has y > py (half-open): "
               "a vertex on the ray is counted once where the polygon passes through the "
               "ray and zero or two times (with opposite signs) where it only touches it, "
               "never by a closed test y1 <= py <= y2 on both edges.")

KIND = Kind(
    name="winding_number",
    title="Winding number (non-zero rule)",
    given_schema=GIVEN_SCHEMA,
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"method": {"enum": list(METHODS)}},
    },
    setup_fields=(),
    step_fields=(
        Field("edge", "edge", weight=0,
              aliases=("edge no", "edge number", "side", "segment", "e", "i", "#"),
              doc="edge i joins vertex i to vertex i + 1 (the last to the first), from 1"),
        Field("contribution", "contribution",
              aliases=("winding contribution", "contrib", "wn contribution", "crossing",
                       "+1/-1", "±1"),
              doc="method crossings: +1 upward crossing, −1 downward, 0 none"),
        Field("angle", "angle",
              aliases=("angle (degrees)", "angle (deg)", "angle subtended", "subtended angle",
                       "θ", "theta", "Δθ", "dθ", "delta theta", "signed angle"),
              doc="method angles: the signed angle edge i subtends at the point, "
                  "counter-clockwise positive, in degrees"),
    ),
    result_fields=(
        Field("winding_number", "winding number",
              aliases=("winding number", "wn", "w", "winding"),
              doc="the sum of the contributions (or of the angles / 360)"),
        Field("inside", "inside", type="bool",
              aliases=("inside?", "verdict", "position", "inside/outside"),
              doc="True when the winding number is non-zero, 'boundary' on the boundary"),
    ),
    columns=(
        Column("edge", ("edge",)),
        Column("contribution", ("contribution",)),
        Column("angle (°)", ("angle",)),
    ),
    mutants=(
        Mutant("wrong_direction",
               "Each contribution is signed by the edge's direction: +1 for an edge that "
               "crosses the ray going up (its end has y > py), −1 for one going down.",
               params=lambda p: _crossings_only(p, sign=-1)),
        Mutant("wrong_direction",
               "Each angle is signed: positive when the edge turns counter-clockwise about "
               "the point (from its start vertex to its end vertex), negative when clockwise.",
               params=lambda p: replace(p, sign=-1) if p.method == "angles" else None),
        Mutant("even_odd_for_nonzero",
               "The winding number adds +1 for each upward crossing and −1 for each downward "
               "one, and the point is inside when the sum is non-zero; counting every "
               "crossing as +1 and testing its parity is the even-odd rule.",
               params=lambda p: _crossings_only(p, unsigned=True)),
        Mutant("left_ray",
               "The ray goes from the point towards +x: only crossings at x > px (to the "
               "point's right) contribute.",
               params=lambda p: _crossings_only(p, rule="left")),
        Mutant("wrong_vertex_rule", VERTEX_RULE, params=_vertex_rule("closed")),
        Mutant("wrong_vertex_rule", VERTEX_RULE, params=_vertex_rule("open")),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate, weights=weights,
    ignored=IGNORED,
    doc=__doc__ or "",
)
