"""What every problem kind provides, and the trace built from it.

A kind is one algorithm of the course, defined in one module of this package:

* ``prepare(given, options) -> params``: checks the problem's inputs and derives the
  constants (dx, dy, r, ...). Raises `SolverError` for input the algorithm cannot take.
* ``setup(params, rows) -> dict``: the derived values a student writes above the table
  (``rows``, the reference rows, for values found midway such as the ellipse's p2_0).
* ``first(params, setup=None) -> state | None``: the state of the first step-table row.
  ``setup`` overrides the reference setup values (a student's own p0), so that
  follow-through grading can ask "what does row 0 look like from *your* p0?".
* ``step(state) -> state | None``: the next row's state, or None when the algorithm stops.
  It is pure and callable from any valid state, including one rebuilt from a student's
  row by ``from_row``.
* ``from_row(params, row, like=None) -> state``: a state rebuilt from a table row's
  values. ``like`` is the state the algorithm expected at that row: what a row does not
  show (a fill's stack, the points before a transformation) is taken from it.
* ``row(state) -> dict``: the step-table fields of a state.
* ``result(params, rows) -> dict``: the final answer (pixels with symmetry and
  translation) from a list of rows, the reference's or a student's.
* ``estimate(params) -> int``: an upper bound on the number of rows, checked against
  `MAX_ROWS` before anything runs.
* ``weights(params, row) -> dict`` (optional): default credit weights that depend on the
  problem or the row, over the fields' own ``weight``.

States are frozen dataclasses that carry their ``params``, so ``step(state)`` needs nothing
else. Values are exact: ``int``, ``fractions.Fraction``, ``bool`` and tuples of them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

#: The longest trace any problem may have. A problem whose trace would be longer is
#: refused before solving, so a typo such as ``radius: 10000000`` cannot run away.
MAX_ROWS = 1_000_000

Value = Any  # int | Fraction | bool | str | tuple[...]; kept loose for readability
Row = dict[str, Value]


class SolverError(ValueError):
    """The problem's inputs cannot be solved (a degenerate shape, a trace too long)."""


@dataclass(frozen=True)
class Field:
    """One named value of a setup line, a step row or a result.

    ``weight`` is the field's default share of a row's credit: counters that every row
    advances by a fixed amount weigh 0 (credit goes to decisions, not to counting).
    ``aliases`` are the other headings students use for it; matching ignores case,
    spaces, underscores, brackets and subscript marks.
    """

    name: str
    heading: str
    weight: float = 1.0
    aliases: tuple[str, ...] = ()
    doc: str = ""
    #: derived values (2x, 2ry²x): graded when the answer has the column, else left out
    optional: bool = False
    #: a non-integer exact value may also be written rounded half up (the ellipse's p)
    rounded_ok: bool = False
    #: what a cell holds: number | text (a point's name) | bool (yes/no) | point
    #: | matrix (rows of numbers) | pixels (a set of points) | points (name -> coordinates)
    type: str = "number"


@dataclass(frozen=True)
class Mutant:
    """A recognised mistake, written as a variant of the kind's algorithm.

    A diagnosis is made when the variant reproduces a student's wrong rows: ``params``
    rebuilds the problem's constants under a wrong convention (half-even rounding, the
    wrong p0), ``first`` and ``step`` replace the kind's own (an update with the old x).
    ``message`` is student-facing and states the right rule.
    """

    code: str
    message: str
    params: Callable[[Any], Any] | None = None
    first: Callable[..., Any] | None = None
    step: Callable[[Any], Any] | None = None


@dataclass(frozen=True)
class Column:
    """A column of the printed table: one field, or two shown together as a point."""

    heading: str
    fields: tuple[str, ...]


@dataclass(frozen=True)
class Kind:
    """A problem kind: its schema, its fields and its step function."""

    name: str
    title: str
    given_schema: Mapping[str, Any]
    options_schema: Mapping[str, Any]
    setup_fields: tuple[Field, ...]
    step_fields: tuple[Field, ...]
    result_fields: tuple[Field, ...]
    columns: tuple[Column, ...]
    prepare: Callable[[Mapping[str, Any], Mapping[str, Any]], Any]
    setup: Callable[[Any, Sequence[Mapping[str, Value]]], Row]
    first: Callable[..., Any]
    step: Callable[[Any], Any]
    from_row: Callable[..., Any]
    row: Callable[[Any], Row]
    result: Callable[[Any, Sequence[Mapping[str, Value]]], Row]
    estimate: Callable[[Any], int]
    weights: Callable[[Any, Mapping[str, Value]], Mapping[str, float]] | None = None
    #: the step fields that hold the row's pixel
    point: tuple[str, str] = ("x", "y")
    #: the point before row 0 in the table's frame, for tables of current points (x_k, y_k);
    #: None when rows are positions themselves (DDA)
    origin: Callable[[Any], tuple[int, int]] | None = None
    #: setup values read from a table's first row: name -> (region or None, step field)
    initial: Mapping[str, tuple[int | None, str]] = field(default_factory=dict)
    #: headings of columns that students write but that are not graded ("p < 0?")
    ignored: tuple[str, ...] = ()
    mutants: tuple[Mutant, ...] = ()
    #: steps_graded(params) -> False when only the result is marked (a fill's visit order
    #: with ``grade_order: false``)
    steps_graded: Callable[[Any], bool] | None = None
    #: explain(before, after) -> the rule that gives ``after`` with the numbers filled in
    explain: Callable[[Any, Any], str] | None = None
    doc: str = ""

    def field_weights(self, params: Any, row: Mapping[str, Value]) -> dict[str, float]:
        """Default credit weights of a row's fields; a kind may make them depend on the
        problem (a steep line drives y, not x) or on the row (the ellipse's regions)."""
        weights = {f.name: f.weight for f in self.step_fields}
        if self.weights is not None:
            weights.update(self.weights(params, row))
        return weights

    def field(self, name: str) -> Field:
        index = self.__dict__.get("_fields")
        if index is None:  # built once: grading asks for fields many times per row
            index = {}
            for f in (*self.result_fields, *self.step_fields, *self.setup_fields):
                index[f.name] = f
            object.__setattr__(self, "_fields", index)
        return index[name]


@dataclass(frozen=True)
class Trace:
    """The reference answer: setup values, the step table and the result."""

    kind: str
    params: Any
    setup: Row
    rows: tuple[Row, ...]
    result: Row
    states: tuple[Any, ...] = field(default=(), repr=False, compare=False)


def solve(kind: Kind, given: Mapping[str, Any], options: Mapping[str, Any] | None = None,
          *, max_rows: int = MAX_ROWS) -> Trace:
    """Run a kind's algorithm from its first state to the end.

    >>> from reference.bresenham_line import KIND
    >>> trace = solve(KIND, {"start": [20, 10], "end": [30, 18]})
    >>> trace.setup
    {'dx': 10, 'dy': 8, 'p0': 6}
    >>> [(r["p"], r["x"], r["y"]) for r in trace.rows[:3]]
    [(6, 21, 11), (2, 22, 12), (-2, 23, 12)]
    """
    params = kind.prepare(given, options or {})
    estimate = kind.estimate(params)
    if estimate > max_rows:
        raise SolverError(
            f"the trace would have about {estimate:,} rows, more than the {max_rows:,} allowed"
        )
    states = []
    state = kind.first(params)
    while state is not None:
        states.append(state)
        if len(states) > max_rows:  # a safety net behind the estimate
            raise SolverError(f"the trace has more than {max_rows:,} rows")
        state = kind.step(state)
    rows = tuple(kind.row(s) for s in states)
    return Trace(kind=kind.name, params=params, setup=kind.setup(params, rows), rows=rows,
                 result=kind.result(params, rows), states=tuple(states))


# --- small exact helpers shared by the kinds -------------------------------------------

def sign(v: int | Fraction) -> int:
    """-1, 0 or 1.

    >>> sign(-5), sign(0), sign(Fraction(1, 3))
    (-1, 0, 1)
    """
    return (v > 0) - (v < 0)


def exact(v: Any) -> int | Fraction:
    """An exact number: ints stay ints, integral Fractions become ints.

    >>> exact(Fraction(6, 3)), exact(Fraction(1, 2)), exact(4)
    (2, Fraction(1, 2), 4)
    """
    if isinstance(v, bool):
        raise TypeError("a boolean is not a number")
    if isinstance(v, int):
        return v
    if isinstance(v, Fraction):
        return int(v) if v.denominator == 1 else v
    if isinstance(v, float):
        return exact(Fraction(v))
    raise TypeError(f"not a number: {v!r}")


def integer(v: Any, what: str) -> int:
    """``v`` as an int, or a `SolverError` naming ``what``."""
    try:
        n = exact(v)
    except TypeError:
        raise SolverError(f"{what} must be an integer, not {v!r}") from None
    if not isinstance(n, int):
        raise SolverError(f"{what} must be an integer, not {v}")
    return n


def point(v: Any, what: str) -> tuple[int, int]:
    """An integer point ``(x, y)`` from a 2-item list."""
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise SolverError(f"{what} must be a point [x, y], not {v!r}")
    return integer(v[0], f"{what}[0]"), integer(v[1], f"{what}[1]")


def choice(options: Mapping[str, Any], name: str, allowed: Sequence[str]) -> str:
    """The option ``name``, which must be one of ``allowed`` (the first is the default)."""
    value = options.get(name, allowed[0])
    if value not in allowed:
        raise SolverError(f"option {name!r} must be one of {', '.join(allowed)}; got {value!r}")
    return value


def round_half_up(v: int | Fraction) -> int:
    """floor(v + 1/2), the textbook's rounding (also right for negative values).

    >>> [round_half_up(Fraction(n, 2)) for n in (1, 3, 5, -1, -3, -5)]
    [1, 2, 3, 0, -1, -2]
    """
    return (Fraction(v) + Fraction(1, 2)).__floor__()


def round_half_even(v: int | Fraction) -> int:
    """Python's round(): ties to the even neighbour.

    >>> [round_half_even(Fraction(n, 2)) for n in (1, 3, 5, 13)]
    [0, 2, 2, 6]
    """
    return round(Fraction(v))


def round_floor(v: int | Fraction) -> int:
    """Truncation towards minus infinity.

    >>> round_floor(Fraction(13, 2)), round_floor(Fraction(-1, 2))
    (6, -1)
    """
    return Fraction(v).__floor__()


ROUNDING: Mapping[str, Callable[[int | Fraction], int]] = {
    "half_up": round_half_up,
    "half_even": round_half_even,
    "floor": round_floor,
}


def translate(pixels: Sequence[tuple[int, int]], center: tuple[int, int]) -> list[tuple[int, int]]:
    cx, cy = center
    return [(x + cx, y + cy) for x, y in pixels]


def unique_sorted(pixels: Sequence[tuple[int, int]]) -> list[tuple[int, int]]:
    """Pixels as a sorted list without repeats (results are compared as sets)."""
    return sorted(set(pixels))


def octant_symmetry(x: int, y: int) -> list[tuple[int, int]]:
    """The 8 points symmetric to (x, y) about the axes and the diagonals.

    >>> sorted(set(octant_symmetry(0, 2)))
    [(-2, 0), (0, -2), (0, 2), (2, 0)]
    """
    return [(x, y), (-x, y), (x, -y), (-x, -y), (y, x), (-y, x), (y, -x), (-y, -x)]


def quadrant_symmetry(x: int, y: int) -> list[tuple[int, int]]:
    """The 4 points symmetric to (x, y) about the axes."""
    return [(x, y), (-x, y), (x, -y), (-x, -y)]


POINT_SCHEMA: Mapping[str, Any] = {
    "type": "array",
    "items": {"type": "integer"},
    "minItems": 2,
    "maxItems": 2,
}

#: the ``given`` of the line kinds: a start and an end point
LINE_GIVEN_SCHEMA: Mapping[str, Any] = {
    "type": "object",
    "required": ["start", "end"],
    "additionalProperties": False,
    "properties": {"start": POINT_SCHEMA, "end": POINT_SCHEMA},
}
