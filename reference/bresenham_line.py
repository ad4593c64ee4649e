"""Bresenham's line, in every octant, traversed from ``start`` to ``end`` as given.

The driving (major) axis is x when |dx| >= |dy|, else y. With dmajor and dminor the
absolute differences, p0 = 2·dminor − dmajor. Row k holds p_k and the pixel plotted
after deciding on it: the major coordinate always moves one step towards ``end``; the
minor one moves when p_k >= 0 (``tie: p_ge_0_steps``, Hearn & Baker) or, with
``tie: p_gt_0_steps`` (a tutorial convention), only when p_k > 0. Then
p_{k+1} = p_k + 2·dminor, or p_k + 2·dminor − 2·dmajor when the minor axis moved.
k runs 0..dmajor−1; start == end gives no rows and the one start pixel.

Hearn & Baker's example, (20, 10) to (30, 18):

>>> from reference.kind import solve
>>> t = solve(KIND, {"start": [20, 10], "end": [30, 18]})
>>> [r["p"] for r in t.rows]
[6, 2, -2, 14, 10, 6, 2, -2, 14, 10]
>>> t.result["pixels"][:4]
[(20, 10), (21, 11), (22, 12), (23, 12)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from reference.kind import (
    LINE_GIVEN_SCHEMA,
    Column,
    Field,
    Kind,
    Mutant,
    Row,
    choice,
    exact,
    point,
    sign,
)

TIES = ("p_ge_0_steps", "p_gt_0_steps")


@dataclass(frozen=True)
class Params:
    start: tuple[int, int]
    end: tuple[int, int]
    dx: int          # |x2 − x1|, as the textbook writes it
    dy: int          # |y2 − y1|
    x_major: bool    # x is the driving axis
    sx: int          # direction of travel along x: −1, 0 or 1
    sy: int
    tie: str

    @property
    def dmajor(self) -> int:
        return self.dx if self.x_major else self.dy

    @property
    def dminor(self) -> int:
        return self.dy if self.x_major else self.dx

    @property
    def p0(self) -> int:
        return 2 * self.dminor - self.dmajor


@dataclass(frozen=True)
class State:
    params: Params
    k: int
    p: int       # p_k, the decision parameter this row decides on
    x: int       # the pixel plotted after deciding on p_k
    y: int


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    start, end = point(given.get("start"), "start"), point(given.get("end"), "end")
    dx, dy = end[0] - start[0], end[1] - start[1]
    return Params(start, end, abs(dx), abs(dy), abs(dx) >= abs(dy), sign(dx), sign(dy),
                  choice(options, "tie", TIES))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {"dx": p.dx, "dy": p.dy, "p0": p.p0}


def _moves_minor(p: Params, decision: int) -> bool:
    return decision >= 0 if p.tie == "p_ge_0_steps" else decision > 0


def _decide(p: Params, k: int, decision: int, x: int, y: int) -> State:
    """Row k: plot the next pixel from (x, y) after deciding on ``decision``."""
    minor = _moves_minor(p, decision)
    if p.x_major:
        return State(p, k, decision, x + p.sx, y + (p.sy if minor else 0))
    return State(p, k, decision, x + (p.sx if minor else 0), y + p.sy)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State | None:
    if p.dmajor == 0:
        return None
    p0 = exact(setup["p0"]) if setup and setup.get("p0") is not None else p.p0
    return _decide(p, 0, p0, *p.start)


def step(s: State) -> State | None:
    p = s.params
    if s.k + 1 >= p.dmajor:
        return None
    decision = s.p + 2 * p.dminor - (2 * p.dmajor if _moves_minor(p, s.p) else 0)
    return _decide(p, s.k + 1, decision, s.x, s.y)


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    return State(p, int(values["k"]), exact(values["p"]), exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    return {"k": s.k, "p": s.p, "x": s.x, "y": s.y}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    pixels = [p.start] + [(r["x"], r["y"]) for r in rows
                          if r.get("x") is not None and r.get("y") is not None]
    return {"pixels": pixels}


def _no_minus_2dmajor(s: State) -> State | None:
    """The update that forgets the −2·dmajor term when the minor axis moved."""
    p = s.params
    if s.k + 1 >= p.dmajor:
        return None
    return _decide(p, s.k + 1, s.p + 2 * p.dminor, s.x, s.y)


def _explain(before: State | None, after: State) -> str:
    p = after.params
    major, minor = ("x", "y") if p.x_major else ("y", "x")
    if before is None:
        return f"p0 = 2d{minor} − d{major} = 2·{p.dminor} − {p.dmajor} = {p.p0}"
    if _moves_minor(p, before.p):
        return (f"p_{before.k} = {before.p} >= 0, so {minor} stepped: p_{after.k} = p_{before.k} "
                f"+ 2d{minor} − 2d{major} = {before.p} + {2 * p.dminor} − {2 * p.dmajor} = "
                f"{after.p}")
    return (f"p_{before.k} = {before.p} < 0, so {minor} stayed: p_{after.k} = p_{before.k} + "
            f"2d{minor} = {before.p} + {2 * p.dminor} = {after.p}")


def estimate(p: Params) -> int:
    return p.dmajor


def weights(p: Params, values: Mapping[str, Any]) -> dict[str, float]:
    # The major coordinate moves every row: counting, not a decision.
    return {"x": 0, "y": 1} if p.x_major else {"x": 1, "y": 0}


KIND = Kind(
    name="bresenham_line",
    title="Bresenham line",
    given_schema=LINE_GIVEN_SCHEMA,
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"tie": {"enum": list(TIES)}},
    },
    setup_fields=(
        Field("dx", "dx", aliases=("delta x", "Δx", "|dx|")),
        Field("dy", "dy", aliases=("delta y", "Δy", "|dy|")),
        Field("p0", "p0", aliases=("p_0", "initial p", "initial decision parameter"),
              doc="p0 = 2·dminor − dmajor, 2dy − dx for a gentle line"),
    ),
    step_fields=(
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("p", "p_k", aliases=("p_k", "pk", "p", "decision parameter", "decision")),
        Field("x", "x_{k+1}", aliases=("x_k+1", "xk+1", "next x")),
        Field("y", "y_{k+1}", aliases=("y_k+1", "yk+1", "next y")),
    ),
    result_fields=(Field("pixels", "pixels", type="pixels"),),
    columns=(
        Column("k", ("k",)),
        Column("p_k", ("p",)),
        Column("(x_{k+1}, y_{k+1})", ("x", "y")),
    ),
    mutants=(
        Mutant("wrong_tie_rule",
               "A tie p_k = 0 moves the minor axis too: the test is p_k >= 0 (Hearn & Baker).",
               params=lambda p: replace(p, tie="p_gt_0_steps") if p.tie == "p_ge_0_steps"
               else replace(p, tie="p_ge_0_steps")),
        Mutant("swapped_axes",
               "When |dy| > |dx| the line is steep: y is stepped every row, p0 = 2dx − dy, "
               "and p += 2dx (− 2dy when x moves).",
               params=lambda p: replace(p, x_major=not p.x_major) if p.dx != p.dy else None),
        Mutant("sign_error",
               "For a line going down, y decreases by 1 when it moves (y_{k+1} = y_k − 1).",
               params=lambda p: replace(p, sy=1) if p.sy < 0 else None),
        Mutant("sign_error",
               "For a line going left, x decreases by 1 when it moves (x_{k+1} = x_k − 1).",
               params=lambda p: replace(p, sx=1) if p.sx < 0 else None),
        Mutant("missing_term",
               "When the minor axis moves the update is p_{k+1} = p_k + 2dminor − 2dmajor "
               "(2dy − 2dx for a gentle line): the −2dmajor term is missing.",
               step=_no_minus_2dmajor),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate, weights=weights,
    origin=lambda p: p.start,
    initial={"p0": (None, "p")},
    ignored=("condition", "p<0", "pk<0", "p_k<0", "p<0?", "update"),
    doc=__doc__ or "",
)
