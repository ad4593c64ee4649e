"""What 2D and 3D transformations share: points, operations, the step table, follow-through.

A problem gives named ``points`` and a list of ``operations`` applied in order; each
operation is one step. The table has one row per (operation, point), operation-major:
step 1 for every point in the given order, then step 2, and so on. The first row of a
step also carries that step's matrix (``matrix``), written in the problem's convention:
``column`` (P' = M·P, the default) or ``row`` (P' = P·M, translation in the bottom row,
the transpose). The result is every point after the last step and the ``composite``
matrix: M_n···M_2·M_1 for column vectors, M_1·M_2···M_n for row vectors.

Follow-through: a state carries what every point was after each earlier step, as the
student wrote it, so the next row is computed from the student's own coordinates of that
point after the previous step (and, within a step, from the student's own matrix when
they wrote one).

The kind modules `reference.transform_2d` and `reference.transform_3d` parse their own
operations into `Operation` values and build each one's matrix; `make_kind` does the rest.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Any

from reference.kind import Column, Field, Kind, Mutant, Row, SolverError, choice
from reference.matrix import Matrix, apply, multiply, product, translation, transpose
from reference.surd import Number, cos_deg, normalize, show, sin_deg

AXES = ("x", "y", "z")
CONVENTIONS = ("column", "row")
DIRECTIONS = ("ccw", "cw")
OPERATIONS = ("translate", "rotate", "scale", "reflect", "shear")

Coords = tuple[Number, ...]
#: builds an operation's column-vector matrix under a variant ("" is the right rule)
Builder = Callable[["Operation", str], Matrix]

NUMBER_SCHEMA: Mapping[str, Any] = {"type": "number"}


def vector_schema(n: int) -> dict[str, Any]:
    """A list of exactly n numbers.

    >>> vector_schema(2)["maxItems"]
    2
    """
    return {"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n}


def points_schema(n: int) -> dict[str, Any]:
    """``name: [x, y(, z)]`` for one or more points.

    >>> points_schema(3)["additionalProperties"]["minItems"]
    3
    """
    return {"type": "object", "minProperties": 1, "maxProperties": 100,
            "propertyNames": {"minLength": 1, "maxLength": 20},
            "additionalProperties": vector_schema(n)}


@dataclass(frozen=True)
class Operation:
    """One operation of the list, parsed: its name, its arguments (what they mean depends
    on the name and the kind), how it reads, and its rule as a formula."""

    name: str
    args: tuple[Any, ...]
    text: str
    rule: str


@dataclass(frozen=True)
class Params:
    dim: int
    names: tuple[str, ...]
    start: tuple[Coords, ...]
    operations: tuple[Operation, ...]
    #: each operation's matrix for column vectors, whatever the problem's convention
    matrices: tuple[Matrix, ...]
    convention: str
    #: the matrices are written in the other convention's form (a recognised mistake)
    written_transposed: bool = False

    @property
    def composite(self) -> Matrix:
        """M_n···M_1 for column vectors (the first operation rightmost).

        >>> m1, m2 = ((2, 0, 0), (0, 2, 0), (0, 0, 1)), ((1, 0, 1), (0, 1, 0), (0, 0, 1))
        >>> Params(2, ("A",), ((0, 0),), (), (m1, m2), "column").composite
        ((2, 0, 1), (0, 2, 0), (0, 0, 1))
        """
        return product(list(reversed(self.matrices)), self.dim + 1)


@dataclass(frozen=True)
class State:
    params: Params
    step: int        # the operation, from 1
    index: int       # the point's position in params.names
    #: layers[i] = every point after operation i (layers[0] = the given points); the last
    #: layer holds the points 0..index of this step so far
    layers: tuple[tuple[Coords, ...], ...]
    #: the matrix this step's points are computed with (column vectors): the student's own
    #: when they wrote one, so the rest of the step follows from it
    matrix: Matrix

    @property
    def point(self) -> Coords:
        """This row's point after its operation."""
        return self.layers[-1][-1]


# --- reading the problem ----------------------------------------------------------------

def number(v: Any, what: str) -> int | Fraction:
    """An exact number from a problem file; a float is read as the decimal it prints as.

    >>> number(Fraction(1, 2), "shx"), number(0.1, "tx"), number(3, "angle")
    (Fraction(1, 2), Fraction(1, 10), 3)
    """
    if isinstance(v, bool) or not isinstance(v, (int, Fraction, float)):
        raise SolverError(f"{what} must be a number, not {v!r}")
    if isinstance(v, float):
        if v != v or v in (float("inf"), float("-inf")):
            raise SolverError(f"{what} must be a finite number, not {v}")
        v = Fraction(repr(v))
    return normalize(v)  # type: ignore[return-value]


def vector(v: Any, n: int, what: str) -> tuple[int | Fraction, ...]:
    """A list of exactly n numbers.

    >>> vector([2, Fraction(1, 2)], 2, "translate")
    (2, Fraction(1, 2))
    """
    if not isinstance(v, (list, tuple)) or len(v) != n:
        shape = "[x, y]" if n == 2 else "[x, y, z]"
        raise SolverError(f"{what} must be a list of {n} numbers {shape}, not {v!r}")
    return tuple(number(c, f"{what}[{i}]") for i, c in enumerate(v))


def read_points(given: Mapping[str, Any], dim: int) -> tuple[tuple[str, ...], tuple[Coords, ...]]:
    """The named points, in the order given.

    >>> read_points({"points": {"A": [10, 10], "B": [15, 15]}}, 2)
    (('A', 'B'), ((10, 10), (15, 15)))
    """
    points = given.get("points")
    if not isinstance(points, Mapping) or not points:
        raise SolverError("points must map each point's name to its coordinates, "
                          "e.g. {A: [10, 10], B: [15, 15]}")
    names, coords = [], []
    for name, value in points.items():
        label = str(name).strip()
        if not label:
            raise SolverError("a point needs a name")
        if _plain_name(label) in {_plain_name(n) for n in names}:
            raise SolverError(f"points: {label!r} is named twice")
        names.append(label)
        coords.append(vector(value, dim, f"points.{label}"))
    return tuple(names), tuple(coords)


def read_operations(given: Mapping[str, Any], parse: Callable[[Mapping[str, Any], str],
                                                              Operation]) -> tuple[Operation, ...]:
    """Each operation parsed by the kind's ``parse``, which names it ``operations[i]``.

    >>> from reference.transform_2d import parse
    >>> [op.name for op in read_operations({"operations": [{"scale": 2}, {"reflect": "x"}]},
    ...                                    parse)]
    ['scale', 'reflect']
    """
    operations = given.get("operations")
    if not isinstance(operations, (list, tuple)) or not operations:
        raise SolverError("operations must be a list of one or more operations, e.g. "
                          "[{translate: [2, 1]}, {rotate: 90, direction: cw}]")
    parsed = []
    for i, spec in enumerate(operations):
        where = f"operations[{i}]"
        if not isinstance(spec, Mapping):
            raise SolverError(f"{where} must be a mapping such as {{translate: [2, 1]}}, "
                              f"not {spec!r}")
        parsed.append(parse(spec, where))
    return tuple(parsed)


def operation_name(spec: Mapping[str, Any], where: str,
                   modifiers: Mapping[str, tuple[str, ...]]) -> str:
    """The one operation a mapping names, checking its other keys are that operation's.

    ``modifiers`` maps each extra key to the operations it goes with.

    >>> operation_name({"rotate": 90, "direction": "cw"}, "op", {"direction": ("rotate",)})
    'rotate'
    """
    named = [k for k in spec if k in OPERATIONS]
    if len(named) != 1:
        unknown = [k for k in spec if k not in OPERATIONS and k not in modifiers]
        if unknown:
            raise SolverError(f"{where}: unknown operation {unknown[0]!r}; expected one of "
                              f"{', '.join(OPERATIONS)}")
        if not named:
            raise SolverError(f"{where}: no operation; expected one of {', '.join(OPERATIONS)}")
        raise SolverError(f"{where}: one operation per step, not {' and '.join(named)}: "
                          "list them as separate steps")
    name = named[0]
    for key in spec:
        if key == name:
            continue
        if key not in modifiers:
            raise SolverError(f"{where}: unknown key {key!r} for {name}")
        if name not in modifiers[key]:
            raise SolverError(f"{where}: {key!r} goes with {' or '.join(modifiers[key])}, "
                              f"not {name}")
    return name


def direction(spec: Mapping[str, Any], where: str) -> int:
    """+1 for counter-clockwise (the default), −1 for clockwise.

    >>> direction({"rotate": 30}, "op"), direction({"rotate": 30, "direction": "cw"}, "op")
    (1, -1)
    """
    value = spec.get("direction", "ccw")
    if value not in DIRECTIONS:
        raise SolverError(f"{where}.direction must be ccw or cw, not {value!r}")
    return 1 if value == "ccw" else -1


def show_point(coords: Sequence[Any]) -> str:
    """(3√3 - 9/2, 3 + 9√3/2)

    >>> show_point((1, Fraction(1, 2)))
    '(1, 1/2)'
    """
    return "(" + ", ".join(show(c) for c in coords) + ")"


def about(m: Matrix, pivot: Sequence[Any], variant: str) -> Matrix:
    """M about a pivot: T(p)·M·T(−p). Variants: about the origin (``pivot_origin``) and
    the composition reversed (``reversed_pivot``, T(−p)·M·T(p)).

    >>> about(((2, 0, 0), (0, 2, 0), (0, 0, 1)), (1, 1), "")
    ((2, 0, -1), (0, 2, -1), (0, 0, 1))
    """
    if variant == "pivot_origin" or not any(pivot):
        return m
    there, back = translation(pivot), translation([-c for c in pivot])
    if variant == "reversed_pivot":
        there, back = back, there
    return multiply(multiply(there, m), back)


def trig(angle: Any, variant: str) -> tuple[Number, Number]:
    """(cos θ, sin θ) of an angle in degrees; the ``degrees_as_radians`` variant takes the
    number as radians, as a calculator in the wrong mode does.

    >>> trig(30, "")
    (Surd<√3/2>, Fraction(1, 2))
    >>> [round(v, 4) for v in trig(30, "degrees_as_radians")]
    [0.1543, -0.988]
    """
    if variant == "degrees_as_radians":
        return math.cos(float(angle)), math.sin(float(angle))
    return cos_deg(angle), sin_deg(angle)


def angle_text(angle: Any) -> str:
    """30° (cos θ = √3/2, sin θ = 1/2)

    >>> angle_text(90)
    '90° (cos θ = 0, sin θ = 1)'
    """
    c, s = trig(angle, "")
    return f"{show(angle)}° (cos θ = {show(c)}, sin θ = {show(s)})"


def offset_text(axis: str, value: Any) -> str:
    """x − xp as written with numbers: x, (x − 2), (y + 1).

    >>> offset_text("x", 0), offset_text("x", 2), offset_text("y", -1)
    ('x', '(x − 2)', '(y + 1)')
    """
    if not value:
        return axis
    return f"({axis} − {show(value)})" if value > 0 else f"({axis} + {show(-value)})"


def base_text(value: Any) -> str:
    """The pivot's term in front of a rule: '' for 0, '2 + ' for 2.

    >>> base_text(0), base_text(2)
    ('', '2 + ')
    """
    return f"{show(value)} + " if value else ""


# --- the kind ---------------------------------------------------------------------------

def prepare_with(given: Mapping[str, Any], options: Mapping[str, Any], dim: int,
                 parse: Callable[[Mapping[str, Any], str], Operation],
                 build: Builder) -> Params:
    """Params from the problem: points, operations and each operation's matrix.

    >>> from reference.transform_2d import build, parse
    >>> prepare_with({"points": {"A": [1, 2]}, "operations": [{"translate": [1, 1]}]},
    ...              {"convention": "row"}, 2, parse, build).matrices
    (((1, 0, 1), (0, 1, 1), (0, 0, 1)),)
    """
    if not isinstance(given, Mapping):
        raise SolverError("given must be a mapping with points and operations")
    names, start = read_points(given, dim)
    operations = read_operations(given, parse)
    matrices = tuple(build(op, "") for op in operations)
    return Params(dim, names, start, operations, matrices,
                  choice(options, "convention", CONVENTIONS))


def shown(p: Params, m: Matrix) -> Matrix:
    """A column-vector matrix as the problem's convention writes it (and back: the
    transpose is its own inverse).

    >>> p = Params(2, ("A",), ((0, 0),), (), (), "row")
    >>> shown(p, ((1, 0, 2), (0, 1, 1), (0, 0, 1)))
    ((1, 0, 0), (0, 1, 0), (2, 1, 1))
    """
    return transpose(m) if (p.convention == "row") != p.written_transposed else m


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State:
    """Step 1 for the first point (there are no setup values to override).

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0]}, "operations": [{"rotate": 90}]}, {})
    >>> first(p).point
    (0, 1)
    """
    m = p.matrices[0]
    return State(p, 1, 0, (p.start, (apply(m, p.start[0]),)), m)


def step(s: State) -> State | None:
    """The next (operation, point): from the point's coordinates after the previous
    operation, as this state (the student's rows) has them.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0]},
    ...                   "operations": [{"rotate": 90}, {"translate": [2, 0]}]}, {})
    >>> step(first(p)).point, step(step(first(p)))
    ((2, 1), None)
    """
    p = s.params
    if s.index + 1 < len(p.names):
        j = s.index + 1
        coords = apply(s.matrix, s.layers[-2][j])
        return State(p, s.step, j, (*s.layers[:-1], (*s.layers[-1], coords)), s.matrix)
    if s.step == len(p.operations):
        return None
    m = p.matrices[s.step]
    return State(p, s.step + 1, 0, (*s.layers, (apply(m, s.layers[-1][0]),)), m)


def _plain_name(name: Any) -> str:
    """A point's name without primes, case or spaces: A'' and a are both A.

    >>> _plain_name("A''"), _plain_name(" a′ ")
    ('a', 'a')
    """
    text = unicodedata.normalize("NFKC", str(name)).strip().casefold()
    return text.rstrip("'′″‴`’\" ").strip()


def name_index(names: Sequence[str], name: Any) -> int:
    """The position of a point's name as a student writes it (A, A', a″).

    >>> name_index(("A", "B"), "B'"), name_index(("A", "B"), " a ")
    (1, 0)
    """
    wanted = _plain_name(name)
    for i, known in enumerate(names):
        if _plain_name(known) == wanted:
            return i
    raise ValueError(f"no point named {name!r}")


def point_index(p: Params, name: Any) -> int:
    """`name_index` among the problem's points.

    >>> point_index(Params(2, ("P", "Q"), ((0, 0), (1, 1)), (), (), "column"), "q'")
    1
    """
    return name_index(p.names, name)


def _step_number(p: Params, value: Any) -> int:
    """A row's step number, which must name one of the operations."""
    n = normalize(value)
    if n != int(n) or not 1 <= int(n) <= len(p.operations):
        raise ValueError(f"no step {value!r}")
    return int(n)


def student_matrix(p: Params, value: Any) -> Matrix | None:
    """A matrix the student wrote (in the problem's convention), for column vectors;
    None when it is not a square matrix of numbers of the right size.

    >>> p = Params(2, ("A",), ((0, 0),), (), (), "row")
    >>> student_matrix(p, [[1, 0, 0], [0, 1, 0], [2, 1, 1]]), student_matrix(p, [[1, 0]])
    (((1, 0, 2), (0, 1, 1), (0, 0, 1)), None)
    """
    size = p.dim + 1
    if not isinstance(value, (tuple, list)) or len(value) != size:
        return None
    try:
        rows = tuple(tuple(normalize(v) for v in r) for r in value
                     if isinstance(r, (tuple, list)) and len(r) == size)
    except (TypeError, ValueError):
        return None
    return shown(p, rows) if len(rows) == size else None


def _reference_state(p: Params, at_step: int, index: int) -> State:
    """The reference trace's state at (step, point), for a row read without ``like``."""
    state: State | None = first(p)
    while state is not None and (state.step, state.index) < (at_step, index):
        state = step(state)
    if state is None:
        raise ValueError(f"no row for step {at_step}, point {index}")
    return state


def _layers_before(p: Params, base: State, at_step: int, index: int) -> list[tuple[Coords, ...]]:
    """Every point after operations 0..at_step−1 and points 0..index−1 after at_step: what
    ``base`` knows, the rest computed from it as the algorithm would.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0], "B": [0, 1]},
    ...                   "operations": [{"scale": 2}, {"scale": 3}]}, {})
    >>> _layers_before(p, first(p), 2, 1)  # step 1 completed from what first() knows
    [((1, 0), (0, 1)), ((2, 0), (0, 2)), ((6, 0),)]
    """
    layers = [base.layers[0]]
    for i in range(1, at_step + 1):
        want = len(p.names) if i < at_step else index
        have = base.layers[i] if i < len(base.layers) else ()
        m = base.matrix if i == base.step else p.matrices[i - 1]
        layer = list(have[:want])
        while len(layer) < want:
            layer.append(apply(m, layers[i - 1][len(layer)]))
        layers.append(tuple(layer))
    return layers


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    """The state of a table row: its step, point and coordinates (and matrix, on a step's
    first row); the other points come from ``like``, the state expected there.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0], "B": [0, 1]},
    ...                   "operations": [{"scale": 2}, {"translate": [1, 1]}]}, {})
    >>> mine = from_row(p, {"step": 1, "point": "B'", "x": 0, "y": 3})
    >>> mine.layers, step(step(mine)).point  # B after step 2 comes from my (0, 3)
    ((((1, 0), (0, 1)), ((2, 0), (0, 3))), (1, 4))
    """
    if like is None and (values.get("step") is None or values.get("point") is None):
        raise KeyError("a row without its step and point needs the state expected there")
    at_step = _step_number(p, values["step"]) if values.get("step") is not None else like.step
    index = (point_index(p, values["point"]) if values.get("point") is not None
             else like.index)
    coords = tuple(normalize(values[axis]) for axis in AXES[:p.dim])
    base = like if like is not None else _reference_state(p, at_step, index)
    layers = _layers_before(p, base, at_step, index)
    matrix = student_matrix(p, values.get("matrix")) if index == 0 else None
    if matrix is None:
        matrix = base.matrix if base.step == at_step else p.matrices[at_step - 1]
    return State(p, at_step, index, (*layers[:-1], (*layers[-1], coords)), matrix)


def row(s: State) -> Row:
    """The table row: step, point, coordinates, and the matrix on a step's first row.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0]}, "operations": [{"translate": [2, 1]}]}, {})
    >>> row(first(p))
    {'step': 1, 'point': 'A', 'x': 3, 'y': 1, 'matrix': ((1, 0, 2), (0, 1, 1), (0, 0, 1))}
    """
    p = s.params
    values: Row = {"step": s.step, "point": p.names[s.index]}
    values.update(zip(AXES, s.point))
    values["matrix"] = shown(p, s.matrix) if s.index == 0 else None
    return values


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    """No setup values: each step's matrix is on the step's first row."""
    return {}


def _final_points(p: Params, rows: Sequence[Mapping[str, Any]]) -> dict[str, Coords]:
    """Each point's coordinates in the latest step a row gives for it.

    >>> p = Params(2, ("A", "B"), ((0, 0), (0, 0)), (), (), "column")
    >>> _final_points(p, [{"step": 1, "point": "A", "x": 1, "y": 1},
    ...                   {"step": 2, "point": "a'", "x": 2, "y": 2}])
    {'A': (2, 2)}
    """
    latest: dict[str, tuple[int, Coords]] = {}
    for r in rows:
        try:
            name = p.names[point_index(p, r.get("point"))]
            at_step = int(normalize(r.get("step")))
            coords = tuple(normalize(r.get(axis)) for axis in AXES[:p.dim])
        except (TypeError, ValueError):
            continue
        if name not in latest or at_step >= latest[name][0]:
            latest[name] = (at_step, coords)
    return {name: latest[name][1] for name in p.names if name in latest}


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    """The last step's points, and the composite: from the rows' matrices when every step
    has one (a student's own), else from the problem.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0]}, "operations": [{"scale": 2}]}, {})
    >>> result(p, [{"step": 1, "point": "A", "x": 2, "y": 0,
    ...             "matrix": ((2, 0, 0), (0, 3, 0), (0, 0, 1))}])
    {'points': {'A': (2, 0)}, 'composite': ((2, 0, 0), (0, 3, 0), (0, 0, 1))}
    """
    written: dict[int, Matrix] = {}
    for r in rows:
        if r.get("matrix") is None or r.get("step") is None:
            continue
        try:
            m = student_matrix(p, r["matrix"])
            at_step = _step_number(p, r["step"])
        except (TypeError, ValueError):
            continue
        if m is not None:
            written.setdefault(at_step, m)
    matrices = [written.get(i + 1) for i in range(len(p.operations))]
    column = (product(list(reversed(matrices)), p.dim + 1)
              if all(m is not None for m in matrices) else p.composite)
    return {"points": _final_points(p, rows), "composite": shown(p, column)}


def estimate(p: Params) -> int:
    """One row per operation and point."""
    return len(p.operations) * len(p.names)


def explain(before: State | None, after: State) -> str:
    """The step's operation and rule with this point's numbers.

    >>> from reference.transform_2d import KIND
    >>> p = KIND.prepare({"points": {"A": [1, 0]}, "operations": [{"translate": [2, 1]}]}, {})
    >>> explain(None, first(p))
    "step 1, translate by (2, 1): A(1, 0) → A'(3, 1), by x' = x + tx, y' = y + ty"
    """
    p = after.params
    op = p.operations[after.step - 1]
    name = p.names[after.index]
    old = after.layers[-2][after.index]
    return (f"step {after.step}, {op.text}: {name}{show_point(old)} → "
            f"{name}'{show_point(after.point)}, by {op.rule}")


# --- recognised mistakes ---------------------------------------------------------------

def with_variant(p: Params, variant: str, build: Builder) -> Params | None:
    """The problem solved with a wrong rule; None when no operation is affected.

    >>> from reference.transform_2d import KIND, build
    >>> p = KIND.prepare({"points": {"A": [1, 0]}, "operations": [{"rotate": 90}]}, {})
    >>> with_variant(p, "rotation_direction", build).matrices[0][0]
    (0, 1, 0)
    >>> with_variant(p, "pivot_origin", build) is None  # no pivot to forget
    True
    """
    matrices = tuple(build(op, variant) for op in p.operations)
    return None if matrices == p.matrices else replace(p, matrices=matrices)


def _symmetric(p: Params) -> bool:
    """Every step's matrix is its own transpose (writing it transposed changes nothing)."""
    return all(transpose(m) == m for m in p.matrices)


def written_transposed(p: Params) -> Params | None:
    """Every step's matrix written in the other convention's form, the points still
    computed right; None when every matrix is symmetric.

    >>> p = Params(2, ("A",), ((0, 0),), (), (((1, 0, 2), (0, 1, 1), (0, 0, 1)),), "column")
    >>> shown(written_transposed(p), p.matrices[0])
    ((1, 0, 0), (0, 1, 0), (2, 1, 1))
    """
    return None if _symmetric(p) else replace(p, written_transposed=True)


def applied_transposed(p: Params) -> Params | None:
    """Every step's matrix written in the other convention's form and multiplied out as
    it stands (a row-vector matrix times a column vector).

    >>> p = Params(2, ("A",), ((0, 0),), (), (((1, 0, 2), (0, 1, 1), (0, 0, 1)),), "column")
    >>> apply(applied_transposed(p).matrices[0], (10, 10))  # the translation is lost
    (10, 10)
    """
    if _symmetric(p):
        return None
    return replace(p, matrices=tuple(transpose(m) for m in p.matrices))


def reversed_order(p: Params) -> Params | None:
    """The operations composed in the reverse order.

    >>> m1, m2 = ((2, 0, 0), (0, 2, 0), (0, 0, 1)), ((1, 0, 1), (0, 1, 0), (0, 0, 1))
    >>> p = Params(2, ("A",), ((0, 0),), ("o1", "o2"), (m1, m2), "column")
    >>> reversed_order(p).matrices == (m2, m1), reversed_order(replace(p, matrices=(m1, m1)))
    (True, None)
    """
    if p.matrices[::-1] == p.matrices:
        return None
    return replace(p, operations=p.operations[::-1], matrices=p.matrices[::-1])


def mutants(build: Builder) -> tuple[Mutant, ...]:
    """The recognised mistakes of both kinds, each one variant of the operations' rules.

    >>> from reference.transform_2d import build
    >>> sorted({m.code for m in mutants(build)})[:3]
    ['degrees_as_radians', 'reversed_composition', 'rotation_direction']
    """

    def variant(name: str) -> Callable[[Params], Params | None]:
        """The mutant's params: the problem under the variant ``name`` of the rules."""
        return lambda p: with_variant(p, name, build)

    return (
        Mutant("rotation_direction",
               "A positive angle turns counter-clockwise: x' = x·cos θ − y·sin θ, "
               "y' = x·sin θ + y·cos θ; clockwise is the angle −θ: x' = x·cos θ + y·sin θ, "
               "y' = −x·sin θ + y·cos θ.", params=variant("rotation_direction")),
        *(Mutant("transposed_matrix",
                 "The matrix is the other convention's: with column vectors (P' = M·P) the "
                 "translation is in the last column and R(θ) has −sin θ above the diagonal; "
                 "with row vectors (P' = P·M) it is the transpose, translation in the "
                 "bottom row.", params=which) for which in (written_transposed,
                                                             applied_transposed)),
        Mutant("reversed_composition",
               "The operations apply in the order listed, each to the points the step "
               "before produced; for column vectors the composite is M_n···M_2·M_1, the "
               "first operation rightmost.", params=reversed_order),
        Mutant("reversed_composition",
               "About a pivot p the matrix is T(p)·M·T(−p): move the pivot to the origin "
               "first, transform, then move it back.", params=variant("reversed_pivot")),
        Mutant("degrees_as_radians",
               "The angles are in degrees: cos 30° = √3/2 ≈ 0.866, not cos(30 radians) ≈ "
               "0.154; set the calculator to degrees.", params=variant("degrees_as_radians")),
        Mutant("wrong_pivot",
               "A rotation or scaling about a pivot p is T(p)·M·T(−p), "
               "x' = xp + (x − xp)·cos θ − (y − yp)·sin θ for a rotation: it is about the "
               "origin only when no pivot is given.", params=variant("pivot_origin")),
        Mutant("wrong_pivot",
               "A shear relative to the line y = yref is x' = x + shx·(y − yref) (and "
               "y' = y + shy·(x − xref)): the reference line matters.",
               params=variant("shear_no_ref")),
        Mutant("wrong_pivot",
               "A line y = m·x + c with c ≠ 0 does not pass through the origin: translate by "
               "(0, −c), reflect about y = m·x, and translate back by (0, c).",
               params=variant("line_through_origin")),
        Mutant("sign_error",
               "R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]]: the two sin θ terms have opposite "
               "signs (x' = x·cos θ − y·sin θ, y' = x·sin θ + y·cos θ).",
               params=variant("sin_sign")),
        Mutant("sign_error",
               "Relative to the line y = yref the shear is x' = x + shx·(y − yref): for "
               "yref = −1 that is shx·(y + 1).", params=variant("shear_ref_sign")),
        Mutant("sign_error",
               "A translation adds its offsets: x' = x + tx, y' = y + ty.",
               params=variant("translate_sign")),
    )


def step_fields(dim: int) -> tuple[Field, ...]:
    """step, point, x, y(, z) and the step's optional matrix.

    >>> [f.name for f in step_fields(3)]
    ['step', 'point', 'x', 'y', 'z', 'matrix']
    """
    coordinates = tuple(
        Field(axis, f"{axis}'", aliases=(f"{axis}'", f"{axis}′", f"{axis}''", f"new {axis}",
                                         f"{axis} new", f"{axis}_new", f"{axis}1"))
        for axis in AXES[:dim])
    return (
        Field("step", "step", weight=0, aliases=("operation", "op", "transformation", "stage",
                                                  "step no", "no")),
        Field("point", "point", weight=0, type="text",
              aliases=("vertex", "name", "label", "point name")),
        *coordinates,
        Field("matrix", "matrix", optional=True, type="matrix",
              aliases=("m", "step matrix", "transformation matrix"),
              doc="the step's matrix, on the first row of the step, in the problem's "
                  "convention"),
    )


RESULT_FIELDS = (
    Field("points", "points", type="points",
          aliases=("final points", "final coordinates", "vertices", "new coordinates")),
    Field("composite", "composite matrix", type="matrix",
          aliases=("composite matrix", "net matrix", "net transformation")),
)


def make_kind(*, name: str, title: str, dim: int, operation_schema: Mapping[str, Any],
              parse: Callable[[Mapping[str, Any], str], Operation], build: Builder,
              doc: str) -> Kind:
    """A transformation kind from its operations' parser and matrix builder.

    >>> from reference.transform_2d import KIND
    >>> KIND.name, [c.heading for c in KIND.columns]
    ('transform_2d', ['step', 'point', "(x', y')"])
    """
    axes = AXES[:dim]
    return Kind(
        name=name,
        title=title,
        given_schema={
            "type": "object",
            "required": ["points", "operations"],
            "additionalProperties": False,
            "properties": {
                "points": points_schema(dim),
                "operations": {"type": "array", "minItems": 1, "maxItems": 100,
                               "items": operation_schema},
            },
        },
        options_schema={
            "type": "object",
            "additionalProperties": False,
            "properties": {"convention": {"enum": list(CONVENTIONS)}},
        },
        setup_fields=(),
        step_fields=step_fields(dim),
        result_fields=RESULT_FIELDS,
        columns=(
            Column("step", ("step",)),
            Column("point", ("point",)),
            Column("(" + ", ".join(f"{a}'" for a in axes) + ")", axes),
        ),
        prepare=lambda given, options: prepare_with(given, options, dim, parse, build),
        setup=setup, first=first, step=step, from_row=from_row, row=row, result=result,
        estimate=estimate, explain=explain, mutants=mutants(build),
        point=("x", "y"),
        doc=doc,
    )
