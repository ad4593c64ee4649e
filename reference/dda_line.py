"""DDA (digital differential analyzer) line.

steps = max(|dx|, |dy|); row k holds the exact position x_k = x1 + k·dx/steps,
y_k = y1 + k·dy/steps and the pixel plotted for it, k = 0..steps (k = 0 is the start).
Positions are exact Fractions, so a tie such as 6.5 is never 6.4999999; the plotted
pixel rounds them with the problem's ``rounding`` option (``half_up``: floor(v + 1/2),
the textbook's; ``half_even``; ``floor``).

>>> from reference.kind import solve
>>> t = solve(KIND, {"start": [5, 6], "end": [8, 12]})
>>> t.setup
{'dx': 3, 'dy': 6, 'steps': 6, 'x_inc': Fraction(1, 2), 'y_inc': 1}
>>> [(str(r["x"]), r["plot_x"], r["plot_y"]) for r in t.rows]  # doctest: +NORMALIZE_WHITESPACE
[('5', 5, 6), ('11/2', 6, 7), ('6', 6, 8), ('13/2', 7, 9), ('7', 7, 10),
 ('15/2', 8, 11), ('8', 8, 12)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Any

from reference.kind import (
    LINE_GIVEN_SCHEMA,
    ROUNDING,
    Column,
    Field,
    Kind,
    Mutant,
    Row,
    choice,
    exact,
    point,
)

#: the conventions a problem may choose; the others in `MISTAKEN_ROUNDING` are mistakes
ROUNDINGS = tuple(ROUNDING)
MISTAKEN_ROUNDING = {
    # C's (int)(v + 0.5): truncates towards zero, wrong for negative positions
    "toward_zero": lambda v: int(Fraction(v) + Fraction(1, 2)),
}


@dataclass(frozen=True)
class Params:
    start: tuple[int, int]
    end: tuple[int, int]
    dx: int
    dy: int
    steps: int
    x_inc: int | Fraction
    y_inc: int | Fraction
    rounding: str


@dataclass(frozen=True)
class State:
    params: Params
    k: int
    x: int | Fraction
    y: int | Fraction


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    start, end = point(given.get("start"), "start"), point(given.get("end"), "end")
    dx, dy = end[0] - start[0], end[1] - start[1]
    steps = max(abs(dx), abs(dy))
    # start == end: one pixel, and no increment to divide by.
    x_inc = exact(Fraction(dx, steps)) if steps else 0
    y_inc = exact(Fraction(dy, steps)) if steps else 0
    return Params(start, end, dx, dy, steps, x_inc, y_inc,
                  choice(options, "rounding", tuple(ROUNDING)))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {"dx": p.dx, "dy": p.dy, "steps": p.steps, "x_inc": p.x_inc, "y_inc": p.y_inc}


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State:
    return State(p, 0, p.start[0], p.start[1])


def step(s: State) -> State | None:
    if s.k >= s.params.steps:
        return None
    # Each position is the exact start + k·increment, so a slip in one row's x does
    # not change the increments; follow-through adds the increment to the student's x.
    return State(s.params, s.k + 1, exact(s.x + s.params.x_inc), exact(s.y + s.params.y_inc))


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    return State(p, int(values["k"]), exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    plot = ROUNDING.get(s.params.rounding) or MISTAKEN_ROUNDING[s.params.rounding]
    return {"k": s.k, "x": s.x, "y": s.y, "plot_x": plot(s.x), "plot_y": plot(s.y)}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    pixels = [(r["plot_x"], r["plot_y"]) for r in rows
              if r.get("plot_x") is not None and r.get("plot_y") is not None]
    return {"pixels": pixels}


def _explain(before: State | None, after: State) -> str:
    p = after.params
    if before is None:
        return f"the first row is the start point ({after.x}, {after.y})"
    return (f"x_{after.k} = x_{before.k} + x_inc = {before.x} + {p.x_inc} = {after.x} and "
            f"y_{after.k} = {before.y} + {p.y_inc} = {after.y}, plotted rounded half up")


def _swapped_steps(p: Params) -> Params | None:
    shorter = min(abs(p.dx), abs(p.dy))
    if shorter == 0 or shorter == p.steps:
        return None
    return replace(p, steps=shorter, x_inc=exact(Fraction(p.dx, shorter)),
                   y_inc=exact(Fraction(p.dy, shorter)))


def estimate(p: Params) -> int:
    return p.steps + 1


def weights(p: Params, values: Mapping[str, Any]) -> dict[str, float]:
    # The driving axis advances by exactly 1 each row: counting, not a decision.
    if abs(p.dx) == abs(p.dy):
        return {"x": 0, "y": 0, "plot_x": 1, "plot_y": 1}
    if abs(p.dx) > abs(p.dy):
        return {"x": 0, "plot_x": 0, "y": 0.5, "plot_y": 1}
    return {"y": 0, "plot_y": 0, "x": 0.5, "plot_x": 1}


KIND = Kind(
    name="dda_line",
    title="DDA line",
    given_schema=LINE_GIVEN_SCHEMA,
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"rounding": {"enum": list(ROUNDINGS)}},
    },
    setup_fields=(
        Field("dx", "dx", aliases=("delta x", "Δx"), doc="dx = x2 − x1"),
        Field("dy", "dy", aliases=("delta y", "Δy")),
        Field("steps", "steps", aliases=("step count", "length", "n"),
              doc="steps = max(|dx|, |dy|)"),
        Field("x_inc", "x_inc", aliases=("x increment", "xincrement", "dx/steps", "Δx/steps")),
        Field("y_inc", "y_inc", aliases=("y increment", "yincrement", "dy/steps", "Δy/steps")),
    ),
    step_fields=(
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("x", "x_k", weight=0.5, aliases=("x_k", "xk", "x (exact)")),
        Field("y", "y_k", weight=0.5, aliases=("y_k", "yk", "y (exact)")),
        Field("plot_x", "round(x)", aliases=("round(x)", "plotx", "pixel x", "xplot")),
        Field("plot_y", "round(y)", aliases=("round(y)", "ploty", "pixel y", "yplot")),
    ),
    result_fields=(Field("pixels", "pixels", type="pixels"),),
    columns=(
        Column("k", ("k",)),
        Column("x_k", ("x",)),
        Column("y_k", ("y",)),
        Column("(round(x), round(y))", ("plot_x", "plot_y")),
    ),
    mutants=(
        Mutant("half_even_rounding",
               "Round half up: a position of exactly .5 plots the next pixel up, "
               "floor(v + 1/2) (6.5 plots 7); Python's round() rounds half to even (6).",
               params=lambda p: replace(p, rounding="half_even")
               if p.rounding != "half_even" else None),
        Mutant("truncated_rounding",
               "Round, do not truncate: the pixel is floor(v + 1/2), not floor(v).",
               params=lambda p: replace(p, rounding="floor") if p.rounding != "floor" else None),
        Mutant("truncated_rounding",
               "Round with floor(v + 1/2): (int)(v + 0.5) truncates towards zero and is "
               "off by one for negative positions.",
               params=lambda p: replace(p, rounding="toward_zero")),
        Mutant("swapped_axes",
               "steps = max(|dx|, |dy|): the line is driven along its longer axis, so one "
               "increment is 1 (or -1) and the other |slope| <= 1.",
               params=_swapped_steps),
        Mutant("sign_error",
               "x_inc = dx / steps and y_inc = dy / steps keep their signs: a line going "
               "left or down has negative increments.",
               params=lambda p: replace(p, x_inc=abs(p.x_inc), y_inc=abs(p.y_inc))
               if p.x_inc < 0 or p.y_inc < 0 else None),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate, weights=weights,
    point=("plot_x", "plot_y"),
    doc=__doc__ or "",
)
