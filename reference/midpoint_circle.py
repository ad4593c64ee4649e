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

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Any

from reference.circle_common import (
    GIVEN_SCHEMA,
    PLOTS,
    circle_pixels,
    octant_rows,
    radius_and_center,
)
from reference.kind import Column, Field, Kind, Mutant, Row, choice, exact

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


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    return State(p, int(values["k"]), exact(values["p"]), exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    return {"k": s.k, "p": s.p, "x": s.x, "y": s.y, "two_x": 2 * s.x, "two_y": 2 * s.y}


def _variant(update: str) -> Callable[[State], State | None]:
    """A wrong update rule, for the diagnosis of the mistake it names."""

    def step_(s: State) -> State | None:
        if s.x >= s.y:
            return None
        moved = s.p >= 0
        if update in ("old", "old_x", "old_y"):  # the point before the step, in part or all
            x = s.x - 1 if update != "old_y" else s.x
            y = s.y + (1 if moved else 0) if update != "old_x" else s.y
            d = s.p + 2 * x + 1 - (2 * y if moved else 0)
        elif update == "no_one":  # the +1 forgotten
            d = s.p + 2 * s.x - (2 * s.y if moved else 0)
        else:                    # "plus_y": + 2y instead of − 2y
            d = s.p + 2 * s.x + 1 + (2 * s.y if moved else 0)
        return _decide(s.params, s.k + 1, exact(d), s.x, s.y)

    return step_


def _ties_horizontal(s: State) -> State | None:
    """The `p <= 0` test some tutorials use: a tie keeps y."""
    if s.x >= s.y:
        return None
    d = exact(s.p + 2 * s.x + 1 - (2 * s.y if s.p > 0 else 0))
    return State(s.params, s.k + 1, d, s.x + 1, s.y if d <= 0 else s.y - 1)


def _explain(before: State | None, after: State) -> str:
    if before is None:
        return f"p0 = {'1 − r' if after.params.p0_rule == 'one_minus_r' else '5/4 − r'} = {after.p}"
    if before.p < 0:
        return (f"p_{before.k} = {before.p} < 0: p_{after.k} = p_{before.k} + 2x_{before.k + 1} + 1"
                f" = {before.p} + {2 * before.x} + 1 = {after.p}")
    return (f"p_{before.k} = {before.p} >= 0: p_{after.k} = p_{before.k} + 2x_{before.k + 1} + 1 − "
            f"2y_{before.k + 1} = {before.p} + {2 * before.x} + 1 − {2 * before.y} = {after.p}")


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
    setup_fields=(Field("p0", "p0", aliases=("p_0", "initial p", "initial decision parameter"),
                        doc="p0 = 1 − r"),),
    step_fields=(
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("p", "p_k", aliases=("p_k", "pk", "decision parameter", "decision")),
        Field("x", "x_{k+1}", weight=0, aliases=("x_k+1", "xk+1", "next x")),
        Field("y", "y_{k+1}", aliases=("y_k+1", "yk+1", "next y")),
        Field("two_x", "2x_{k+1}", weight=0, optional=True, aliases=("2x", "2x_k+1", "2xk+1")),
        Field("two_y", "2y_{k+1}", weight=0.5, optional=True, aliases=("2y", "2y_k+1", "2yk+1")),
    ),
    result_fields=(Field("pixels", "pixels", type="pixels"),),
    columns=(
        Column("k", ("k",)),
        Column("p_k", ("p",)),
        Column("(x_{k+1}, y_{k+1})", ("x", "y")),
        Column("2x_{k+1}", ("two_x",)),
        Column("2y_{k+1}", ("two_y",)),
    ),
    mutants=(
        Mutant("wrong_p0", "p0 = 1 − r (the 5/4 − r of the derivation, rounded for integer r).",
               params=lambda p: replace(p, p0_rule="five_fourths_minus_r")
               if p.p0_rule == "one_minus_r" else None),
        Mutant("wrong_p0", "p0 = 5/4 − r as the problem asks (not the rounded 1 − r).",
               params=lambda p: replace(p, p0_rule="one_minus_r")
               if p.p0_rule != "one_minus_r" else None),
        Mutant("wrong_p0", "p0 = 1 − r for the midpoint circle; 3 − 2r is the Bresenham "
                           "circle's d0.",
               first=lambda p, setup=None: _decide(p, 0, 3 - 2 * p.radius, 0, p.radius)
               if p.radius else None),
        *(Mutant("old_coordinate_in_update",
                 "The update uses the new point: p_{k+1} = p_k + 2x_{k+1} + 1, minus 2y_{k+1} "
                 "when y stepped down (x_{k+1} = x_k + 1, y_{k+1} = y_k − 1).",
                 step=_variant(which)) for which in ("old", "old_x", "old_y")),
        Mutant("missing_term", "The update is p_{k+1} = p_k + 2x_{k+1} + 1 (− 2y_{k+1}): "
                               "the + 1 is missing.", step=_variant("no_one")),
        Mutant("sign_error", "When y steps down the update subtracts 2y_{k+1}: "
                             "p_{k+1} = p_k + 2x_{k+1} + 1 − 2y_{k+1}.", step=_variant("plus_y")),
        Mutant("wrong_tie_rule", "p_k = 0 steps diagonally: y decreases when p_k >= 0 "
                                 "(the test is p_k < 0 for keeping y).", step=_ties_horizontal),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate,
    origin=lambda p: (0, p.radius),
    initial={"p0": (None, "p")},
    ignored=("condition", "p<0", "pk<0", "update"),
    doc=__doc__ or "",
)
