"""Midpoint circle, first octant from (0, r) to x = y, then mirrored and translated.

p0 = 1 − r (``p0: one_minus_r``) or exactly 5/4 − r (``five_fourths_minus_r``). While
x < y: x += 1; if p < 0 then p += 2x + 1, else y −= 1 and p += 2x + 1 − 2y, with the new
x and y. Row k holds p_k and the point (x_{k+1}, y_{k+1}) chosen from it, in the circle's
own frame; the last row may have x >= y (r = 10 ends at (7, 7)). r = 0 gives no rows and
the one centre pixel.

Hearn & Baker's example, r = 10:

>>> from reference.kind import solve
>>> t = solve(KIND, {"radius": 10})
>>> [(r["p"], r["x"], r["y"]) for r in t.rows]
[(-9, 1, 10), (-6, 2, 10), (-1, 3, 10), (6, 4, 9), (-3, 5, 9), (8, 6, 8), (5, 7, 7)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from reference.circle_common import (
    GIVEN_SCHEMA,
    PLOTS,
    circle_pixels,
    octant_rows,
    radius_and_center,
)
from reference.kind import Column, Field, Kind, Row, choice, exact

P0S = ("one_minus_r", "five_fourths_minus_r")


@dataclass(frozen=True)
class Params:
    radius: int
    center: tuple[int, int]
    p0_rule: str
    plot: str

    @property
    def p0(self) -> int | Fraction:
        return 1 - self.radius if self.p0_rule == "one_minus_r" else Fraction(5, 4) - self.radius


@dataclass(frozen=True)
class State:
    params: Params
    k: int
    p: int | Fraction   # p_k
    x: int              # x_{k+1}
    y: int              # y_{k+1}


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    radius, center = radius_and_center(given)
    return Params(radius, center, choice(options, "p0", P0S), choice(options, "plot", PLOTS))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {"p0": p.p0}


def _decide(p: Params, k: int, decision: int | Fraction, x: int, y: int) -> State:
    return State(p, k, decision, x + 1, y if decision < 0 else y - 1)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State | None:
    if p.radius == 0:
        return None
    p0 = exact(setup["p0"]) if setup and setup.get("p0") is not None else p.p0
    return _decide(p, 0, p0, 0, p.radius)


def step(s: State) -> State | None:
    if s.x >= s.y:
        return None
    decision = s.p + 2 * s.x + 1 - (2 * s.y if s.p >= 0 else 0)
    return _decide(s.params, s.k + 1, exact(decision), s.x, s.y)


def from_row(p: Params, values: Mapping[str, Any]) -> State:
    return State(p, int(values["k"]), exact(values["p"]), exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    return {"k": s.k, "p": s.p, "x": s.x, "y": s.y, "two_x": 2 * s.x, "two_y": 2 * s.y}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    return {"pixels": circle_pixels(p.radius, p.center, p.plot, rows)}


def estimate(p: Params) -> int:
    return octant_rows(p.radius)


KIND = Kind(
    name="midpoint_circle",
    title="Midpoint circle",
    given_schema=GIVEN_SCHEMA,
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"p0": {"enum": list(P0S)}, "plot": {"enum": list(PLOTS)}},
    },
    setup_fields=(Field("p0", "p0", aliases=("p_0", "initial p", "initial decision parameter")),),
    step_fields=(
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("p", "p_k", aliases=("p_k", "pk", "decision parameter", "decision")),
        Field("x", "x_{k+1}", weight=0, aliases=("x_k+1", "xk+1", "next x")),
        Field("y", "y_{k+1}", aliases=("y_k+1", "yk+1", "next y")),
        Field("two_x", "2x_{k+1}", weight=0, aliases=("2x", "2x_k+1", "2xk+1")),
        Field("two_y", "2y_{k+1}", weight=0.5, aliases=("2y", "2y_k+1", "2yk+1")),
    ),
    result_fields=(Field("pixels", "pixels"),),
    columns=(
        Column("k", ("k",)),
        Column("p_k", ("p",)),
        Column("(x_{k+1}, y_{k+1})", ("x", "y")),
        Column("2x_{k+1}", ("two_x",)),
        Column("2y_{k+1}", ("two_y",)),
    ),
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate,
    doc=__doc__ or "",
)
