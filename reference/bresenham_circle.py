"""Bresenham's circle, d0 = 3 − 2r, first octant from (0, r), mirrored and translated.

While x < y: if d < 0 then d += 4x + 6, else d += 4(x − y) + 10 and y −= 1; then x += 1.
The updates use the old x and y (the form that plots the same pixels as the midpoint
circle: d_k = 2·p_k + 1). Row k holds d_k and the next point (x_{k+1}, y_{k+1}).

>>> from reference.kind import solve
>>> t = solve(KIND, {"radius": 8})
>>> [(r["d"], r["x"], r["y"]) for r in t.rows]
[(-13, 1, 8), (-7, 2, 8), (3, 3, 7), (-11, 4, 7), (7, 5, 6), (5, 6, 5)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from reference.circle_common import (
    GIVEN_SCHEMA,
    PLOTS,
    circle_pixels,
    octant_rows,
    radius_and_center,
)
from reference.kind import Column, Field, Kind, Mutant, Row, choice, exact


@dataclass(frozen=True)
class Params:
    radius: int
    center: tuple[int, int]
    plot: str

    @property
    def d0(self) -> int:
        return 3 - 2 * self.radius


@dataclass(frozen=True)
class State:
    params: Params
    k: int
    d: int   # d_k
    x: int   # x_{k+1}
    y: int   # y_{k+1}


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    radius, center = radius_and_center(given)
    return Params(radius, center, choice(options, "plot", PLOTS))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {"d0": p.d0}


def _decide(p: Params, k: int, decision: int, x: int, y: int) -> State:
    return State(p, k, decision, x + 1, y if decision < 0 else y - 1)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State | None:
    if p.radius == 0:
        return None
    d0 = exact(setup["d0"]) if setup and setup.get("d0") is not None else p.d0
    return _decide(p, 0, d0, 0, p.radius)


def step(s: State) -> State | None:
    if s.x >= s.y:
        return None
    # The point this row's decision started from: the update uses the old x and y.
    x, y = s.x - 1, (s.y + 1 if s.d >= 0 else s.y)
    decision = s.d + 4 * x + 6 if s.d < 0 else s.d + 4 * (x - y) + 10
    return _decide(s.params, s.k + 1, decision, s.x, s.y)


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    return State(p, int(values["k"]), exact(values["d"]), exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    return {"k": s.k, "d": s.d, "x": s.x, "y": s.y}


def _new_point_update(s: State) -> State | None:
    """The post-increment form (x += 1 before the update): plots other pixels."""
    if s.x >= s.y:
        return None
    decision = s.d + 4 * s.x + 6 if s.d < 0 else s.d + 4 * (s.x - s.y) + 10
    return _decide(s.params, s.k + 1, decision, s.x, s.y)


def _explain(before: State | None, after: State) -> str:
    if before is None:
        return f"d0 = 3 − 2r = 3 − {2 * after.params.radius} = {after.d}"
    x, y = before.x - 1, (before.y + 1 if before.d >= 0 else before.y)
    if before.d < 0:
        return (f"d_{before.k} = {before.d} < 0: d_{after.k} = d_{before.k} + 4x_{before.k} + 6 = "
                f"{before.d} + {4 * x} + 6 = {after.d}")
    return (f"d_{before.k} = {before.d} >= 0: d_{after.k} = d_{before.k} + 4(x_{before.k} − "
            f"y_{before.k}) + 10 = {before.d} + {4 * (x - y)} + 10 = {after.d}")


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    return {"pixels": circle_pixels(p.radius, p.center, p.plot, rows)}


def estimate(p: Params) -> int:
    return octant_rows(p.radius)


KIND = Kind(
    name="bresenham_circle",
    title="Bresenham circle",
    given_schema=GIVEN_SCHEMA,
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"plot": {"enum": list(PLOTS)}},
    },
    setup_fields=(Field("d0", "d0", aliases=("d_0", "p0", "p_0", "initial d",
                                             "initial decision parameter"),
                        doc="d0 = 3 − 2r"),),
    step_fields=(
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("d", "d_k", aliases=("d_k", "dk", "p", "p_k", "pk", "decision parameter",
                                   "decision")),
        Field("x", "x_{k+1}", weight=0, aliases=("x_k+1", "xk+1", "next x")),
        Field("y", "y_{k+1}", aliases=("y_k+1", "yk+1", "next y")),
    ),
    result_fields=(Field("pixels", "pixels", type="pixels"),),
    columns=(
        Column("k", ("k",)),
        Column("d_k", ("d",)),
        Column("(x_{k+1}, y_{k+1})", ("x", "y")),
    ),
    mutants=(
        Mutant("new_coordinate_in_update",
               "d is updated with the point before the step: d += 4x_k + 6, or "
               "4(x_k − y_k) + 10 when y steps down; x += 1 comes after the update.",
               step=_new_point_update),
        Mutant("wrong_p0", "d0 = 3 − 2r for the Bresenham circle (1 − r is the midpoint "
                           "circle's p0).",
               first=lambda p, setup=None: _decide(p, 0, 1 - p.radius, 0, p.radius)
               if p.radius else None),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate,
    origin=lambda p: (0, p.radius),
    initial={"d0": (None, "d")},
    ignored=("condition", "d<0", "dk<0", "p<0", "pk<0", "update"),
    doc=__doc__ or "",
)
