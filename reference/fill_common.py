"""What boundary fill and flood fill share: grids, neighbour orders, the visit order.

A grid is a list of strings, top row first: the character ``grid[y][x]`` is the pixel
(x, y), x the column and y the row (y grows downward, as on a screen). Both fills are
the textbook's recursive procedure, "colour the pixel, then recurse on each neighbour
in ``order``"; `fill_order` reproduces its visit order exactly, without recursion.

>>> fill_order(["#####", "#...#", "#.#.#", "#####"], (1, 1), inside=lambda c: c == ".")
[(1, 1), (2, 1), (3, 1), (3, 2), (1, 2)]
"""

from __future__ import annotations

from array import array
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from reference.kind import (
    POINT_SCHEMA,
    Column,
    Field,
    Kind,
    Mutant,
    Row,
    SolverError,
    integer,
    point,
)

Offset = tuple[int, int]
Pixel = tuple[int, int]

#: Hearn & Baker's boundaryFill4 / floodFill4: right, left, down, up (y grows downward
#: here, so their (x, y+1) is the row below); the 8-connected version adds the diagonals.
HB_4: tuple[Offset, ...] = ((1, 0), (-1, 0), (0, 1), (0, -1))
HB_8: tuple[Offset, ...] = HB_4 + ((1, 1), (-1, 1), (1, -1), (-1, -1))
#: GeeksforGeeks' boundaryFill4 / boundaryFill8 (copied into many lab manuals): right,
#: down, left, up, then the diagonals in their own order.
GFG_4: tuple[Offset, ...] = ((1, 0), (0, 1), (-1, 0), (0, -1))
GFG_8: tuple[Offset, ...] = GFG_4 + ((-1, -1), (-1, 1), (1, -1), (1, 1))

NAMED_ORDERS: Mapping[str, Mapping[int, tuple[Offset, ...]]] = {
    "hb": {4: HB_4, 8: HB_8},
    "gfg": {4: GFG_4, 8: GFG_8},
}
CONNECTIVITIES = (4, 8)

DIRECTIONS: Mapping[Offset, str] = {
    (1, 0): "right", (-1, 0): "left", (0, 1): "down", (0, -1): "up",
    (1, 1): "down-right", (-1, 1): "down-left", (1, -1): "up-right", (-1, -1): "up-left",
}


def neighbour_order(order: str | Sequence[Sequence[int]], connectivity: int
                    ) -> tuple[Offset, ...]:
    """The neighbour offsets, in the order the recursion calls them.

    ``order`` is a name (``hb``, ``gfg``) or a list of [dx, dy] that must hold each of the
    connectivity's neighbours once.

    >>> neighbour_order("gfg", 4)
    ((1, 0), (0, 1), (-1, 0), (0, -1))
    >>> neighbour_order([[0, -1], [0, 1], [-1, 0], [1, 0]], 4)
    ((0, -1), (0, 1), (-1, 0), (1, 0))
    """
    if connectivity not in CONNECTIVITIES:
        raise SolverError(f"connectivity must be 4 or 8, not {connectivity!r}")
    if isinstance(order, str):
        if order not in NAMED_ORDERS:
            raise SolverError(f"option 'order' must be one of {', '.join(NAMED_ORDERS)} or a "
                              f"list of [dx, dy] offsets; got {order!r}")
        return NAMED_ORDERS[order][connectivity]
    if not isinstance(order, (list, tuple)):
        raise SolverError(f"option 'order' must be a name or a list of [dx, dy], not {order!r}")
    offsets = tuple(point(o, f"order[{i}]") for i, o in enumerate(order))
    wanted = set(HB_4 if connectivity == 4 else HB_8)
    if len(offsets) != len(wanted) or set(offsets) != wanted:
        shown = ", ".join(f"[{dx}, {dy}]" for dx, dy in sorted(wanted))
        raise SolverError(f"option 'order' must list each of the {connectivity} neighbours of "
                          f"a {connectivity}-connected fill once ({shown}); got {list(order)!r}")
    return offsets


def fill_order(grid: Sequence[str], seed: Pixel, *, connectivity: int = 4,
               inside: Callable[[str], bool],
               order: Sequence[Offset] | None = None) -> list[Pixel]:
    """The pixels the recursive fill colours, in the order it colours them.

    The recursion is ``fill(p): if p is inside and not yet coloured: colour p, then
    fill(p + d) for d in order``. ``inside`` judges a pixel by its original character;
    a pixel once coloured is never inside again, and neighbours off the grid are skipped.
    An explicit stack of (pixel, next neighbour to try) stands in for the call stack,
    so the order is exactly the recursion's, on grids far past any recursion limit.

    The oracle's 4x4 open interior, H&B order (right, left, down, up):

    >>> box = ["999999"] + ["900009"] * 4 + ["999999"]
    >>> fill_order(box, (2, 2), inside=lambda c: c != "9")[:8]
    [(2, 2), (3, 2), (4, 2), (4, 3), (3, 3), (2, 3), (1, 3), (1, 4)]
    >>> fill_order(["..#", "#.."], (0, 0), inside=lambda c: c == ".", order=GFG_4)
    [(0, 0), (1, 0), (1, 1), (2, 1)]
    """
    offsets = tuple(order) if order is not None else neighbour_order("hb", connectivity)
    height = len(grid)
    width = len(grid[0]) if height else 0
    sx, sy = seed
    if not (0 <= sx < width and 0 <= sy < height) or not inside(grid[sy][sx]):
        return []
    # One flat bytearray with a frame of never-inside pixels around the grid: a
    # neighbour is one index addition away and needs no bounds test.
    stride = width + 2
    free = bytearray(stride * (height + 2))
    marks = {ch: b"\x01" if inside(ch) else b"\x00" for ch in set().union(*map(set, grid))}
    for y, line in enumerate(grid):
        start = (y + 1) * stride + 1
        free[start:start + width] = b"".join(marks[ch] for ch in line)
    deltas = tuple(dy * stride + dx for dx, dy in offsets)
    n = len(deltas)
    here = (sy + 1) * stride + sx + 1
    free[here] = 0
    visited = array("q", [here])
    colour = visited.append
    stack = array("q")  # suspended calls: pixel * 16 + the next neighbour it will try
    push, pop = stack.append, stack.pop
    resume = 0
    while True:
        for i in range(resume, n):
            there = here + deltas[i]
            if free[there]:
                free[there] = 0
                colour(there)
                push(here * 16 + i + 1)
                here, resume = there, 0
                break
        else:  # every neighbour tried: the call returns to its caller
            if not stack:
                break
            packed = pop()
            here, resume = packed >> 4, packed & 15
    xs = [None, *range(width), None]   # shared int objects: millions of pixels stay small
    ys = [None, *range(height), None]
    return [(xs[p % stride], ys[p // stride]) for p in visited]


def parent_of(order_index: Mapping[Pixel, int], offsets: Sequence[Offset], k: int,
              pixel: Pixel) -> Pixel | None:
    """The pixel whose call coloured ``pixel`` (the k-th): its latest-coloured neighbour.

    Every pixel coloured after the parent and before ``pixel`` has returned already, and
    none of them could be a neighbour: it would have coloured ``pixel`` itself.
    """
    best: tuple[int, Pixel] | None = None
    for dx, dy in offsets:
        q = (pixel[0] - dx, pixel[1] - dy)
        j = order_index.get(q)
        if j is not None and j < k and (best is None or j > best[0]):
            best = (j, q)
    return None if best is None else best[1]


# --- the kinds' shared machinery ------------------------------------------------------------

@dataclass(frozen=True)
class Params:
    grid: tuple[str, ...]
    seed: Pixel
    connectivity: int
    mode: str                 # "boundary": stop at boundary or fill; "flood": keep to target
    fill: str
    boundary: str | None      # the boundary colour (None for flood fill)
    target: str               # the seed's original colour
    order_name: str | None    # "hb", "gfg", or None for a list of offsets
    order: tuple[Offset, ...]
    grade_order: bool = True
    # the visit order and its index, computed once per params; not copied by replace(),
    # so a mutant's params get their own
    _memo: dict[str, Any] = field(default_factory=dict, init=False, repr=False, compare=False,
                                  hash=False)

    @property
    def width(self) -> int:
        return len(self.grid[0])

    @property
    def height(self) -> int:
        return len(self.grid)

    def inside(self, ch: str) -> bool:
        """Is a pixel of original colour ``ch`` one the fill colours?"""
        if self.mode == "flood":
            return ch == self.target and ch != self.fill
        return ch != self.boundary and ch != self.fill

    @property
    def visits(self) -> list[Pixel]:
        if "order" not in self._memo:
            self._memo["order"] = fill_order(self.grid, self.seed,
                                             connectivity=self.connectivity,
                                             inside=self.inside, order=self.order)
        return self._memo["order"]

    @property
    def index(self) -> dict[Pixel, int]:
        if "index" not in self._memo:
            self._memo["index"] = {p: k for k, p in enumerate(self.visits)}
        return self._memo["index"]


@dataclass(frozen=True)
class State:
    params: Params
    k: int      # the k-th pixel coloured, from 0
    x: int
    y: int


def _one_char(value: Any, what: str) -> str:
    if not isinstance(value, str) or len(value) != 1:
        raise SolverError(f"{what} must be one character, not {value!r}")
    return value


def read_grid(value: Any) -> tuple[str, ...]:
    """The grid as a tuple of rows, refusing an empty or ragged one."""
    if not isinstance(value, (list, tuple)) or not value:
        raise SolverError("grid must be a non-empty list of strings (rows, top row first)")
    rows = []
    for y, line in enumerate(value):
        if not isinstance(line, str):
            raise SolverError(f"grid row {y} must be a string, not {line!r}")
        rows.append(line)
    width = len(rows[0])
    if width == 0:
        raise SolverError("grid rows must not be empty")
    for y, line in enumerate(rows):
        if len(line) != width:
            raise SolverError(f"grid is ragged: row {y} has {len(line)} characters, row 0 "
                              f"has {width}; every row must have the same length")
    return tuple(rows)


def prepare(given: Mapping[str, Any], options: Mapping[str, Any], mode: str) -> Params:
    grid = read_grid(given.get("grid"))
    seed = point(given.get("seed"), "seed")
    x, y = seed
    if not (0 <= x < len(grid[0]) and 0 <= y < len(grid)):
        raise SolverError(f"seed ({x}, {y}) is outside the {len(grid[0])}x{len(grid)} grid "
                          f"(x is 0..{len(grid[0]) - 1}, y is 0..{len(grid) - 1})")
    connectivity = given.get("connectivity", 4)
    if isinstance(connectivity, bool) or connectivity not in CONNECTIVITIES:
        raise SolverError(f"connectivity must be 4 or 8, not {connectivity!r}")
    connectivity = int(connectivity)
    fill = _one_char(given.get("fill", "*"), "fill")
    target = grid[y][x]
    boundary: str | None
    if mode == "boundary":
        boundary = _one_char(given.get("boundary", "#"), "boundary")
        if boundary == fill:
            raise SolverError(f"boundary and fill are both {fill!r}: boundary fill needs two "
                              "different colours")
        if target == boundary:
            raise SolverError(f"the seed ({x}, {y}) is on a boundary pixel {boundary!r}: "
                              "the seed must be inside the region")
    else:
        boundary = None
    if target == fill:
        raise SolverError(f"the seed ({x}, {y}) already has the fill colour {fill!r}: "
                          "there is nothing to fill")
    raw_order = options.get("order", "hb")
    order = neighbour_order(raw_order, connectivity)
    grade_order = options.get("grade_order", True)
    if not isinstance(grade_order, bool):
        raise SolverError(f"option 'grade_order' must be true or false, not {grade_order!r}")
    return Params(grid, seed, connectivity, mode, fill, boundary, target,
                  raw_order if isinstance(raw_order, str) else None, order, grade_order)


def _crossed_boundary_fill(p: Params) -> Params | None:
    """A flood fill's problem read as a boundary fill: the boundary is the colour that,
    stopping a boundary fill from the seed, encloses it most tightly (a '#' outline, not
    the interior's other colour, which a boundary fill would leak past)."""
    found = p.visits
    # only a colour next to the flood region can stop a boundary fill any sooner
    colours = sorted({p.grid[y + dy][x + dx] for x, y in found for dx, dy in p.order
                      if 0 <= x + dx < p.width and 0 <= y + dy < p.height}
                     - {p.target, p.fill})
    best: tuple[int, Params] | None = None
    for colour in colours:
        mutant = replace(p, mode="boundary", boundary=colour)
        size = len(mutant.visits)
        if mutant.visits != found and (best is None or size < best[0]):
            best = (size, mutant)
    return None if best is None else best[1]


def estimate(p: Params) -> int:
    """Every pixel the predicate admits, counted per colour (no fill needed)."""
    if p.mode == "flood" or p.boundary is None:
        return sum(line.count(p.target) for line in p.grid)
    stops = (p.boundary, p.fill)
    return sum(len(line) - sum(line.count(ch) for ch in stops) for line in p.grid)


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    return {}


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State | None:
    visits = p.visits
    return State(p, 0, *visits[0]) if visits else None


def step(s: State) -> State | None:
    visits = s.params.visits
    k = max(s.k, -1) + 1
    return State(s.params, k, *visits[k]) if k < len(visits) else None


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    """The state whose pixel is the row's, so that the next row is "the pixel after yours
    in the recursive order"; a pixel the fill never colours keeps ``like``'s place."""
    x, y = integer(values["x"], "x"), integer(values["y"], "y")
    k = p.index.get((x, y))
    if k is None:
        if like is not None:
            k = like.k
        else:
            raw = values.get("k")
            k = raw if isinstance(raw, int) and not isinstance(raw, bool) else 0
    return State(p, k, x, y)


def row(s: State) -> Row:
    return {"k": s.k, "x": s.x, "y": s.y}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    """The filled set, in reading order (top row first, left to right)."""
    pixels = {(r["x"], r["y"]) for r in rows
              if isinstance(r.get("x"), int) and isinstance(r.get("y"), int)}
    return {"pixels": sorted(pixels, key=lambda q: (q[1], q[0]))}


def order_words(offsets: Sequence[Offset]) -> str:
    """The offsets as words.

    >>> order_words(HB_4)
    'right, left, down, up'
    """
    return ", ".join(DIRECTIONS[o] for o in offsets)


def _rule(p: Params) -> str:
    if p.mode == "flood":
        return f"still has the seed's colour {p.target!r}"
    return f"is neither the boundary {p.boundary!r} nor the fill {p.fill!r}"


def explain(before: State | None, after: State) -> str:
    p = after.params
    words = order_words(p.order)
    if before is None:
        return f"the seed ({after.x}, {after.y}) is coloured first"
    parent = parent_of(p.index, p.order, after.k, (after.x, after.y))
    if parent is None:
        return ""
    if parent == (before.x, before.y):
        return (f"({after.x}, {after.y}) is the first neighbour of ({before.x}, {before.y}), "
                f"trying {words}, that {_rule(p)}")
    return (f"({before.x}, {before.y}) has no neighbour left to colour, so the recursion "
            f"returns to ({parent[0]}, {parent[1]}), whose next neighbour (trying {words}) "
            f"that {_rule(p)} is ({after.x}, {after.y})")


def _same_visits(a: Params, b: Params) -> bool:
    return a.visits == b.visits


def _other_connectivity(p: Params) -> Params | None:
    other = 12 - p.connectivity
    if p.order_name is not None:
        order = NAMED_ORDERS[p.order_name][other]
    elif other == 8:  # a custom 4-order, then H&B's diagonals
        order = p.order + HB_8[4:]
    else:
        order = tuple(o for o in p.order if 0 in o)
    mutant = replace(p, connectivity=other, order=order)
    return None if _same_visits(p, mutant) else mutant


def _other_order(p: Params) -> Params | None:
    if not p.grade_order:
        return None  # the set does not depend on the order
    name = "gfg" if p.order_name == "hb" else "hb"
    mutant = replace(p, order_name=name, order=NAMED_ORDERS[name][p.connectivity])
    return None if _same_visits(p, mutant) else mutant


def _crossed(p: Params) -> Params | None:
    if p.mode == "boundary":
        mutant = replace(p, mode="flood")
    else:
        return _crossed_boundary_fill(p)
    return None if _same_visits(p, mutant) else mutant


def mutants(mode: str) -> tuple[Mutant, ...]:
    if mode == "boundary":
        crossed = ("Boundary fill stops only at the boundary colour (or a pixel already "
                   "filled): it repaints every interior pixel, whatever its colour, not just "
                   "the pixels that have the seed's colour (that is flood fill).")
    else:
        crossed = ("Flood fill repaints only the pixels that have the seed's original colour: "
                   "any other colour stops it, not just the boundary (stopping only at the "
                   "boundary is boundary fill).")
    return (
        Mutant("wrong_connectivity",
               "Use the connectivity the problem asks for: a 4-connected fill moves only "
               "right, left, down and up; an 8-connected fill also moves diagonally (and so "
               "passes through a diagonal gap in the boundary).",
               params=_other_connectivity),
        Mutant("wrong_neighbour_order",
               "The recursion tries the neighbours in the order the problem sets: Hearn & "
               "Baker's right (x+1, y), left (x-1, y), down (x, y+1), up (x, y-1), then the "
               "diagonals, unless it names another (GeeksforGeeks' right, down, left, up). "
               "The next pixel is the first neighbour in that order that can still be "
               "filled; when there is none, the recursion returns to the pixel before.",
               params=_other_order),
        Mutant("crossed_boundary", crossed, params=_crossed),
    )


def given_schema(mode: str) -> dict[str, Any]:
    props: dict[str, Any] = {
        "grid": {"type": "array", "minItems": 1, "maxItems": 2000,
                 "items": {"type": "string", "maxLength": 2000},
                 "description": "rows of the picture, top row first; one character a pixel"},
        "seed": {**POINT_SCHEMA, "description": "[x, y]: x the column, y the row from the top"},
        "connectivity": {"enum": list(CONNECTIVITIES), "default": 4},
    }
    if mode == "boundary":
        props["boundary"] = {"type": "string", "default": "#", "description": "one character"}
    props["fill"] = {"type": "string", "default": "*", "description": "one character"}
    return {"type": "object", "required": ["grid", "seed"], "additionalProperties": False,
            "properties": props}


OPTIONS_SCHEMA: Mapping[str, Any] = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "order": {"oneOf": [
            {"enum": list(NAMED_ORDERS)},
            {"type": "array", "minItems": 4, "maxItems": 8, "items": POINT_SCHEMA},
        ], "description": "the neighbour order of the recursion: hb (right, left, down, up), "
                          "gfg (right, down, left, up), or a list of [dx, dy]"},
        "grade_order": {"type": "boolean", "default": True,
                        "description": "false: only the filled set is marked"},
    },
}

STEP_FIELDS: tuple[Field, ...] = (
    Field("k", "k", weight=0, aliases=("step", "order", "visit", "count", "sr no", "sno", "#")),
    Field("x", "x", aliases=("x coordinate",)),
    Field("y", "y", aliases=("y coordinate",)),
)
RESULT_FIELDS: tuple[Field, ...] = (
    Field("pixels", "pixels", type="pixels", aliases=("filled", "filled pixels"),
          doc="the filled set"),
)
COLUMNS: tuple[Column, ...] = (Column("k", ("k",)), Column("pixel (x, y)", ("x", "y")))


def make_kind(mode: str, name: str, title: str, doc: str) -> Kind:
    """The fill kind of ``mode`` ("boundary" or "flood"): the two differ only in which
    pixels may be filled, so everything else is shared."""

    def prepare_mode(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
        return prepare(given, options, mode)

    return Kind(
        name=name,
        title=title,
        given_schema=given_schema(mode),
        options_schema=OPTIONS_SCHEMA,
        setup_fields=(),
        step_fields=STEP_FIELDS,
        result_fields=RESULT_FIELDS,
        columns=COLUMNS,
        mutants=mutants(mode),
        explain=explain,
        prepare=prepare_mode, setup=setup, first=first, step=step, from_row=from_row,
        row=row, result=result, estimate=estimate,
        steps_graded=lambda p: p.grade_order,
        doc=doc,
    )
