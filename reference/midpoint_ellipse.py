"""Midpoint ellipse, first quadrant in two regions, then mirrored and translated.

Region 1 starts at (0, ry) with p1_0 = ry² − rx²·ry + rx²/4 (``p1_0: exact``, the formula
as taught) and runs while 2ry²x < 2rx²y: x += 1; if p1 < 0 then p1 += 2ry²x + ry², else
y −= 1 and p1 += 2ry²x − 2rx²y + ry² (new x and y). Region 2 starts from the last point
with p2_0 = ry²(x + ½)² + rx²(y − 1)² − rx²ry² and runs while y > 0: y −= 1; if p2 > 0
then p2 += rx² − 2rx²y, else x += 1 and p2 += 2ry²x − 2rx²y + rx².

``p1_0: rounded`` rounds the start values half up as Hearn & Baker's C code does; the
code rounds p2_0 too, which is what changes a pixel at rx = 6, ry = 5 (the exact p2_0 is
+1/4). ``p2_0`` may be set on its own; by default it follows ``p1_0``.

Each row holds its region, k (from 0 in each region), p_k, the point (x_{k+1}, y_{k+1})
chosen from it and the two increments 2ry²x_{k+1}, 2rx²y_{k+1}.

Hearn & Baker's example, rx = 8, ry = 6:

>>> from reference.kind import solve
>>> t = solve(KIND, {"rx": 8, "ry": 6})
>>> [(r["region"], r["p"], r["x"], r["y"]) for r in t.rows]  # doctest: +NORMALIZE_WHITESPACE
[(1, -332, 1, 6), (1, -224, 2, 6), (1, -44, 3, 6), (1, 208, 4, 5), (1, -108, 5, 5),
 (1, 288, 6, 4), (1, 244, 7, 3), (2, -23, 8, 2), (2, 361, 8, 1), (2, 297, 8, 0)]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from reference.kind import (
    POINT_SCHEMA,
    Column,
    Field,
    Kind,
    Mutant,
    Row,
    SolverError,
    choice,
    exact,
    integer,
    point,
    quadrant_symmetry,
    round_half_up,
    translate,
    unique_sorted,
)

STARTS = ("exact", "rounded")
PLOTS = ("full", "quadrant")


@dataclass(frozen=True)
class Params:
    rx: int
    ry: int
    center: tuple[int, int]
    p1_rule: str
    p2_rule: str
    plot: str

    @property
    def rx2(self) -> int:
        return self.rx * self.rx

    @property
    def ry2(self) -> int:
        return self.ry * self.ry

    @property
    def p1_0(self) -> int | Fraction:
        value = exact(self.ry2 - self.rx2 * self.ry + Fraction(self.rx2, 4))
        return round_half_up(value) if self.p1_rule == "rounded" else value

    def p2_0(self, x: int, y: int) -> int | Fraction:
        value = exact(self.ry2 * (x + Fraction(1, 2)) ** 2 + self.rx2 * (y - 1) ** 2
                      - self.rx2 * self.ry2)
        return round_half_up(value) if self.p2_rule == "rounded" else value


@dataclass(frozen=True)
class State:
    params: Params
    region: int
    k: int
    p: int | Fraction   # p1_k or p2_k
    x: int              # x_{k+1}
    y: int              # y_{k+1}


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    rx, ry = integer(given.get("rx"), "rx"), integer(given.get("ry"), "ry")
    if rx < 1 or ry < 1:
        raise SolverError(f"rx and ry must be 1 or more (got rx = {rx}, ry = {ry}); "
                          "a flat ellipse is a line: use a line problem")
    p1_rule = choice(options, "p1_0", STARTS)
    p2_rule = choice({"p2_0": p1_rule, **options}, "p2_0", STARTS)
    return Params(rx, ry, point(given.get("center", [0, 0]), "center"), p1_rule, p2_rule,
                  choice(options, "plot", PLOTS))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    p2 = next((r["p"] for r in rows if r.get("region") == 2 and r.get("k") == 0), None)
    return {"p1_0": p.p1_0, "p2_0": p2}


def _region1(p: Params, k: int, decision: int | Fraction, x: int, y: int) -> State:
    return State(p, 1, k, decision, x + 1, y if decision < 0 else y - 1)


def _region2(p: Params, k: int, decision: int | Fraction, x: int, y: int) -> State:
    return State(p, 2, k, decision, x if decision > 0 else x + 1, y - 1)


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State:
    p1 = exact(setup["p1_0"]) if setup and setup.get("p1_0") is not None else p.p1_0
    return _region1(p, 0, p1, 0, p.ry)


def step(s: State) -> State | None:
    p = s.params
    if s.region == 1 and 2 * p.ry2 * s.x < 2 * p.rx2 * s.y:
        decision = s.p + 2 * p.ry2 * s.x + p.ry2 - (2 * p.rx2 * s.y if s.p >= 0 else 0)
        return _region1(p, s.k + 1, exact(decision), s.x, s.y)
    if s.y <= 0:
        return None
    if s.region == 1:
        return _region2(p, 0, p.p2_0(s.x, s.y), s.x, s.y)
    decision = s.p + p.rx2 - 2 * p.rx2 * s.y + (2 * p.ry2 * s.x if s.p <= 0 else 0)
    return _region2(p, s.k + 1, exact(decision), s.x, s.y)


def _variant(mistake: str) -> Callable[[State], State | None]:
    """A wrong update rule, for the diagnosis of the mistake it names."""

    def step_(s: State) -> State | None:
        p = s.params
        if s.region == 1 and 2 * p.ry2 * s.x < 2 * p.rx2 * s.y:
            x = s.x - 1 if mistake == "old" else s.x
            y = s.y + (1 if s.p >= 0 else 0) if mistake == "old" else s.y
            plus = 0 if mistake == "no_term" else p.ry2
            decision = s.p + 2 * p.ry2 * x + plus - (2 * p.rx2 * y if s.p >= 0 else 0)
            return _region1(p, s.k + 1, exact(decision), s.x, s.y)
        if s.y <= 0:
            return None
        if s.region == 1:
            return _region2(p, 0, p.p2_0(s.x, s.y), s.x, s.y)
        x = s.x - (0 if s.p > 0 else 1) if mistake == "old" else s.x
        y = s.y + 1 if mistake == "old" else s.y
        plus = 0 if mistake == "no_term" else p.rx2
        decision = s.p + plus - 2 * p.rx2 * y + (2 * p.ry2 * x if s.p <= 0 else 0)
        if mistake == "flipped":
            return State(p, 2, s.k + 1, exact(s.p + p.rx2 - 2 * p.rx2 * s.y
                                               + (2 * p.ry2 * s.x if s.p > 0 else 0)),
                         s.x + 1 if s.p > 0 else s.x, s.y - 1)
        return _region2(p, s.k + 1, exact(decision), s.x, s.y)

    return step_


def _explain(before: State | None, after: State) -> str:
    p = after.params
    if before is None:
        return (f"p1_0 = ry² − rx²·ry + rx²/4 = {p.ry2} − {p.rx2 * p.ry} + {Fraction(p.rx2, 4)}"
                f" = {after.p}")
    if after.region == 2 and before.region == 1:
        return (f"p2_0 = ry²(x + ½)² + rx²(y − 1)² − rx²ry² at ({before.x}, {before.y}) = "
                f"{after.p}")
    if after.region == 1:
        if before.p < 0:
            return (f"p1_{before.k} = {before.p} < 0: p1_{after.k} = p1_{before.k} + 2ry²x + ry² ="
                    f" {before.p} + {2 * p.ry2 * before.x} + {p.ry2} = {after.p}")
        return (f"p1_{before.k} = {before.p} >= 0: p1_{after.k} = p1_{before.k} + 2ry²x − 2rx²y "
                f"+ ry² = {before.p} + {2 * p.ry2 * before.x} − {2 * p.rx2 * before.y} + "
                f"{p.ry2} = {after.p}")
    if before.p > 0:
        return (f"p2_{before.k} = {before.p} > 0: p2_{after.k} = p2_{before.k} − 2rx²y + rx² = "
                f"{before.p} − {2 * p.rx2 * before.y} + {p.rx2} = {after.p}")
    return (f"p2_{before.k} = {before.p} <= 0: p2_{after.k} = p2_{before.k} + 2ry²x − 2rx²y + rx²"
            f" = {before.p} + {2 * p.ry2 * before.x} − {2 * p.rx2 * before.y} + {p.rx2} = "
            f"{after.p}")


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    return State(p, int(values["region"]), int(values["k"]), exact(values["p"]),
                 exact(values["x"]), exact(values["y"]))


def row(s: State) -> Row:
    p = s.params
    return {"region": s.region, "k": s.k, "p": s.p, "x": s.x, "y": s.y,
            "two_ry2_x": 2 * p.ry2 * s.x, "two_rx2_y": 2 * p.rx2 * s.y}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    quadrant = [(0, p.ry)] + [(r["x"], r["y"]) for r in rows
                              if r.get("x") is not None and r.get("y") is not None]
    if p.plot == "quadrant":
        return {"pixels": translate(quadrant, p.center)}
    mirrored = unique_sorted([q for x, y in quadrant for q in quadrant_symmetry(x, y)])
    return {"pixels": translate(mirrored, p.center)}


def estimate(p: Params) -> int:
    # Every row moves x or y one step towards (rx, 0).
    return p.rx + p.ry + 1


def weights(p: Params, values: Mapping[str, Any]) -> dict[str, float]:
    # x advances every row of region 1, y every row of region 2: counting, not decisions.
    if values.get("region") == 2:
        return {"x": 1, "y": 0, "two_ry2_x": 0.5, "two_rx2_y": 0}
    return {"x": 0, "y": 1, "two_ry2_x": 0, "two_rx2_y": 0.5}


KIND = Kind(
    name="midpoint_ellipse",
    title="Midpoint ellipse",
    given_schema={
        "type": "object",
        "required": ["rx", "ry"],
        "additionalProperties": False,
        "properties": {
            "rx": {"type": "integer", "minimum": 1},
            "ry": {"type": "integer", "minimum": 1},
            "center": POINT_SCHEMA,
        },
    },
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {
            "p1_0": {"enum": list(STARTS)},
            "p2_0": {"enum": list(STARTS)},
            "plot": {"enum": list(PLOTS)},
        },
    },
    setup_fields=(
        Field("p1_0", "p1_0", rounded_ok=True, aliases=("p10", "p1", "initial p1"),
              doc="p1_0 = ry² − rx²·ry + rx²/4"),
        Field("p2_0", "p2_0", rounded_ok=True, aliases=("p20", "p2", "initial p2"),
              doc="p2_0 = ry²(x + ½)² + rx²(y − 1)² − rx²ry² at the last point of region 1"),
    ),
    step_fields=(
        Field("region", "region", weight=0, optional=True, aliases=("reg", "r")),
        Field("k", "k", weight=0, aliases=("step", "iteration", "i")),
        Field("p", "p_k", rounded_ok=True, aliases=("p_k", "pk", "p1_k", "p2_k", "p1k", "p2k",
                                   "decision parameter")),
        Field("x", "x_{k+1}", aliases=("x_k+1", "xk+1", "next x")),
        Field("y", "y_{k+1}", aliases=("y_k+1", "yk+1", "next y")),
        Field("two_ry2_x", "2ry²x_{k+1}", optional=True,
              aliases=("2ry^2x", "2ry2x", "2ry²x", "2*ry^2*x")),
        Field("two_rx2_y", "2rx²y_{k+1}", optional=True,
              aliases=("2rx^2y", "2rx2y", "2rx²y", "2*rx^2*y")),
    ),
    result_fields=(Field("pixels", "pixels", type="pixels"),),
    columns=(
        Column("region", ("region",)),
        Column("k", ("k",)),
        Column("p_k", ("p",)),
        Column("(x_{k+1}, y_{k+1})", ("x", "y")),
        Column("2ry²x_{k+1}", ("two_ry2_x",)),
        Column("2rx²y_{k+1}", ("two_rx2_y",)),
    ),
    mutants=(
        Mutant("missing_term",
               "Each update ends with a constant term: + ry² in region 1 "
               "(p1 += 2ry²x (− 2rx²y) + ry²), + rx² in region 2.", step=_variant("no_term")),
        Mutant("old_coordinate_in_update",
               "The updates use the new point: p1_{k+1} = p1_k + 2ry²x_{k+1} (− 2rx²y_{k+1}) "
               "+ ry², with x_{k+1} = x_k + 1.", step=_variant("old")),
        Mutant("sign_error",
               "In region 2, p2 > 0 keeps x (the midpoint is outside) and p2 <= 0 moves x "
               "one step right.", step=_variant("flipped")),
        Mutant("wrong_p0", "p1_0 = ry² − rx²·ry + rx²/4: the rx²/4 term is part of it.",
               first=lambda p, setup=None: _region1(p, 0, p.ry2 - p.rx2 * p.ry, 0, p.ry)),
    ),
    explain=_explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate, weights=weights,
    origin=lambda p: (0, p.ry),
    initial={"p1_0": (1, "p"), "p2_0": (2, "p")},
    ignored=("condition", "p<0", "p1<0", "p2>0", "update"),
    doc=__doc__ or "",
)
