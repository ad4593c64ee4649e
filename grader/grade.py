"""Grade one answer against one problem: statuses, follow-through, partial credit.

Each answer row is paired with a reference row (`grader.align`), then every field is
marked: ``correct`` when it equals the reference, ``carried`` when it is what the
kind's own ``step`` gives from the student's previous row (an earlier slip carried
forward correctly), else ``wrong``. A row is ``correct`` when all its fields are,
``carried`` when each differing field is carried, else ``wrong``; an unpaired reference
row is ``missing``; an answer row past the end of the student's own path is ``extra``.

The Numbas policy: marks are strict where that is higher and carry follow-through credit
where not (a carried field earns ``rubric.follow_through``), and the feedback says when
follow-through was applied. The result part is always strict.

>>> from grader.problem import problem_from_text
>>> from grader.answer import Answer, AnswerRow, Cell
>>> problem = problem_from_text("kind: bresenham_line\\ngiven: {start: [0, 0], end: [4, 2]}",
...                             source="b.yaml")
>>> rows = [(0, 0, 1, 1), (1, -4, 2, 0), (2, 0, 3, 1), (3, -4, 4, 1)]  # y slipped at k = 1
>>> answer = Answer("a.csv", tuple(AnswerRow({f: Cell(v) for f, v in zip("kpxy", r)})
...                               for r in rows), fields=tuple("kpxy"))
>>> [s.status for s in grade(problem, answer).steps]
['correct', 'wrong', 'carried', 'carried']
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from grader.align import NUMBERED, align
from grader.answer import Answer, AnswerRow
from grader.problem import Problem, Tolerance
from reference import Kind

#: fields that number or name rows: shown and checked, never decisive for a row's status
LABELS = ("k", "region", "edge", "step", "point")


@dataclass(frozen=True)
class FieldVerdict:
    """One field of one row (or one setup value)."""

    name: str
    expected: Any
    got: Any
    status: str            # correct | carried | wrong | blank | unreadable | missing
    weight: float = 1.0
    predicted: Any = None  # what follow-through expected from the student's previous row
    text: str = ""         # what the student wrote, as written
    error: str | None = None
    partial: Fraction | None = None  # a wrong matrix's share of right entries

    @property
    def ok(self) -> bool:
        return self.status in ("correct", "carried")


@dataclass(frozen=True)
class StepVerdict:
    """One row of the graded table, in answer order (missing rows at their place)."""

    status: str                  # correct | carried | wrong | missing | extra
    fields: Mapping[str, FieldVerdict]
    credit: Fraction = Fraction(0)
    row: int | None = None       # 1-based position in the answer; None for a missing row
    line: int | None = None      # the line of the answer file
    reference: int | None = None  # index of the paired reference row
    k: Any = None
    region: Any = None
    message: str = ""


@dataclass(frozen=True)
class Part:
    score: Fraction
    max_score: Fraction
    graded: bool = True
    note: str = ""


@dataclass(frozen=True)
class Diagnosis:
    code: str
    message: str
    rows: tuple[int, ...] = ()


@dataclass(frozen=True)
class ResultField:
    """One value of the result: the final pixels, points, a matrix, a verdict."""

    name: str
    type: str
    expected: Any
    got: Any
    credit: Fraction
    derived: bool                # taken from the answer's own rows


@dataclass(frozen=True)
class ResultVerdict:
    fields: Mapping[str, ResultField]
    credit: Fraction

    @property
    def pixels(self) -> ResultField | None:
        return self.fields.get("pixels")

    # The pixels' view, which most kinds' results are.
    @property
    def expected(self) -> tuple[tuple[int, int], ...]:
        f = self.pixels
        return tuple(sorted({tuple(p) for p in f.expected})) if f else ()

    @property
    def got(self) -> tuple[tuple[int, int], ...]:
        f = self.pixels
        if f is None or f.got is None:
            return ()
        return tuple(sorted({tuple(p) for p in f.got
                             if all(isinstance(c, int) and not isinstance(c, bool) for c in p)}))

    @property
    def derived(self) -> bool:
        return all(f.derived for f in self.fields.values())


@dataclass(frozen=True)
class GradeResult:
    problem: Problem = field(repr=False)
    answer: Answer = field(repr=False)
    score: Fraction
    max_score: Fraction
    parts: Mapping[str, Part]
    setup: Mapping[str, FieldVerdict]
    steps: tuple[StepVerdict, ...]
    result: ResultVerdict | None
    diagnoses: tuple[Diagnosis, ...] = ()
    warnings: tuple[str, ...] = ()
    follow_through: bool = False   # follow-through credit was given somewhere
    k_offset: int = 0

    @property
    def first_mistake(self) -> int | None:
        """Index in ``steps`` of the first wrong, missing or extra row."""
        for i, step in enumerate(self.steps):
            if step.status in ("wrong", "missing", "extra"):
                return i
        return None


# --- comparing values --------------------------------------------------------------------

def _number(v: Any) -> Fraction | float | None:
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return None
    if isinstance(v, (int, Fraction)):
        return v  # exact already; ints and Fractions compare and subtract with each other
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    try:  # an exact irrational (a surd) is compared by its value
        value = float(v)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


_EXACT = (int, Fraction)
_ONE = Fraction(1)


def same(got: Any, expected: Any, tolerance: Tolerance, *, rounded_ok: bool = False,
         sign_free: bool = False) -> bool:
    """Is the student's value right? Integers must be exact; other values may be off by
    ``tolerance``; with ``rounded_ok`` a value rounded half up is right too.

    >>> t = Tolerance()
    >>> same(6, 6, t), same(6.5, Fraction(13, 2), t), same(Fraction(533, 100), Fraction(16, 3), t)
    (True, True, True)
    >>> same(-208, Fraction(-831, 4), t), same(-208, Fraction(-831, 4), t, rounded_ok=True)
    (False, True)
    """
    if got is None or expected is None:
        return False
    if type(got) in _EXACT and type(expected) in _EXACT and got == expected:
        return True  # the common case, decided without conversions
    if isinstance(expected, tuple) or isinstance(got, tuple):
        return (isinstance(expected, tuple) and isinstance(got, tuple)
                and len(got) == len(expected)
                and all(same(g, e, tolerance) for g, e in zip(got, expected)))
    if isinstance(expected, bool) or isinstance(got, bool):
        return got is expected
    if isinstance(expected, str) or isinstance(got, str):
        return isinstance(got, str) and isinstance(expected, str) and \
            got.strip().casefold() == expected.strip().casefold()
    g, e = _number(got), _number(expected)
    if g is None or e is None:
        return got == expected
    if sign_free:
        g, e = abs(g), abs(e)
    if g == e:
        return True
    if isinstance(e, Fraction) and e.denominator == 1:
        return False  # an integer answer is exact
    if rounded_ok and isinstance(e, Fraction) and g == math.floor(e + Fraction(1, 2)):
        return True
    ef = float(e)
    bound = tolerance.bounds[0] + tolerance.bounds[1] * abs(ef)
    return abs(float(g) - ef) <= bound + 1e-12


# --- grading -----------------------------------------------------------------------------

def _weights(problem: Problem, ref_row: Mapping[str, Any] | None) -> dict[str, float]:
    kind = problem.definition
    weights = kind.field_weights(problem.trace.params, ref_row or {})
    weights.update({k: v for k, v in problem.rubric.fields.items() if k in weights})
    return weights


def _graded_fields(kind: Kind, answer: Answer, problem: Problem) -> list[str]:
    required = set(problem.rubric.require)
    present = set(answer.fields)
    return [f.name for f in kind.step_fields
            if not f.optional or f.name in present or f.name in required]


def _compare_field(problem: Problem, name: str, got_cell: Any, expected: Any,
                   predicted: Any, weight: float, *, paired: bool = True,
                   foreseen: bool = False) -> FieldVerdict:
    """One field; ``paired`` when a reference row pairs with the answer row, ``foreseen``
    when follow-through predicted a row (whose value for this field is ``predicted``)."""
    kind = problem.definition
    spec = kind.field(name)
    tol = problem.tolerance
    error = got_cell.error if got_cell is not None else None
    if error is not None:
        return FieldVerdict(name, expected, None, "unreadable", weight, predicted,
                            got_cell.text, error)
    if got_cell is None or got_cell.value is None:
        text = got_cell.text if got_cell is not None else ""
        # a blank where the table has nothing to write (x_cross of an edge that does not
        # cross, a step's second row without a matrix) is right
        if paired and expected is None:
            return FieldVerdict(name, None, None, "correct", weight, predicted, text)
        if not paired and foreseen and predicted is None:
            return FieldVerdict(name, None, None, "carried", weight, predicted, text)
        return FieldVerdict(name, expected, None, "blank", weight, predicted, text)
    got, text = got_cell.value, got_cell.text
    if expected is not None and same(got, expected, tol, rounded_ok=spec.rounded_ok):
        status = "correct"
    elif predicted is not None and same(got, predicted, tol, rounded_ok=spec.rounded_ok):
        status = "carried"
    else:
        status = "wrong"
    partial = None
    if status == "wrong" and spec.type == "matrix" and expected is not None:
        partial = _matrix_credit(got, expected, tol)  # entry by entry
    return FieldVerdict(name, expected, got, status, weight, predicted, text, partial=partial)


def _row_status(verdicts: Mapping[str, FieldVerdict]) -> str:
    decisive = [v for name, v in verdicts.items() if name not in LABELS]
    if all(v.status == "correct" for v in decisive):
        return "correct"
    if all(v.status in ("correct", "carried") for v in decisive):
        return "carried"
    return "wrong"


def _credit(verdicts: Mapping[str, FieldVerdict], follow_through: float) -> Fraction:
    """The weighted mean of the fields' credit (1 correct, ``follow_through`` carried)."""
    weighted = [v for v in verdicts.values() if v.weight > 0]
    if not weighted:  # every field is a counter: count them equally
        weighted = [FieldVerdict(v.name, v.expected, v.got, v.status, 1.0)
                    for n, v in verdicts.items() if n not in LABELS] or list(verdicts.values())
    if all(v.status == "correct" for v in weighted):
        return _ONE  # most rows: no arithmetic needed
    total = sum(_exact_weight(v.weight) for v in weighted)
    if total == 0:
        return Fraction(0)
    earned = sum(_exact_weight(v.weight) * (1 if v.status == "correct" else
                                            Fraction(follow_through) if v.status == "carried"
                                            else v.partial or 0)
                 for v in weighted)
    return Fraction(earned) / total


_WEIGHTS: dict[Any, Fraction | int] = {}


def _exact_weight(weight: Any) -> Fraction | int:
    """A field weight as an exact number (weights are few: the conversions are cached)."""
    exact = _WEIGHTS.get(weight)
    if exact is None:
        exact = Fraction(repr(weight)) if isinstance(weight, float) else Fraction(weight)
        if exact.denominator == 1:
            exact = exact.numerator
        _WEIGHTS[weight] = exact
    return exact


def _state(kind: Kind, params: Any, values: Mapping[str, Any], fallback: Any) -> Any:
    """The algorithm's state rebuilt from a student's row; fields the row lacks (or that
    do not read as numbers) come from ``fallback``'s row."""
    if fallback is not None:
        merged = dict(kind.row(fallback))
        merged.update({k: v for k, v in values.items() if v is not None})
    else:
        merged = dict(values)
    try:
        return kind.from_row(params, merged, fallback)
    except (TypeError, ValueError, KeyError, ArithmeticError):
        return fallback


def student_setup(problem: Problem, answer: Answer) -> dict[str, Any]:
    """The setup values the student gave, with initial decision parameters read from the
    first row of their region when no setup line gives them."""
    values = {name: cell.value for name, cell in answer.setup.items() if cell.value is not None}
    for name, (region, fieldname) in problem.definition.initial.items():
        if name in values:
            continue
        for row in answer.rows:
            if region is not None and row.value("region") not in (None, region):
                continue
            if row.value(fieldname) is not None:
                values[name] = row.value(fieldname)
            break
    return values


def _setup_verdicts(problem: Problem, answer: Answer) -> dict[str, FieldVerdict]:
    kind = problem.definition
    given = student_setup(problem, answer)
    required = set(problem.rubric.require)
    verdicts: dict[str, FieldVerdict] = {}
    for spec in kind.setup_fields:
        expected = problem.trace.setup.get(spec.name)
        if expected is None:
            continue  # not part of this problem's trace (no region 2, say)
        weight = problem.rubric.fields.get(spec.name, spec.weight)
        cell = answer.setup.get(spec.name)
        if spec.name not in given and cell is None:
            if spec.name in required or spec.name in kind.initial:
                verdicts[spec.name] = FieldVerdict(spec.name, expected, None, "missing", weight)
            continue
        got = given.get(spec.name)
        if cell is not None and cell.error is not None:
            verdicts[spec.name] = FieldVerdict(spec.name, expected, None, "unreadable", weight,
                                               text=cell.text, error=cell.error)
            continue
        ok = same(got, expected, problem.tolerance, rounded_ok=spec.rounded_ok,
                  sign_free=spec.name in ("dx", "dy") and kind.name == "bresenham_line")
        verdicts[spec.name] = FieldVerdict(spec.name, expected, got, "correct" if ok else "wrong",
                                           weight, text=cell.text if cell else "")
    return verdicts


def grade(problem: Problem, answer: Answer) -> GradeResult:
    """Grade ``answer`` against ``problem``'s reference trace."""
    from grader.diagnose import diagnose  # diagnosis is the stage after marking

    kind, trace = problem.definition, problem.trace
    params, tol = trace.params, problem.tolerance
    ref_rows, ref_states = trace.rows, trace.states
    graded = _graded_fields(kind, answer, problem)
    ans_values = [row.values() for row in answer.rows]
    compare = [f for f in graded if f not in LABELS]

    def eq(name: str, got: Any, expected: Any) -> bool:
        return same(got, expected, tol, rounded_ok=kind.field(name).rounded_ok)

    alignment = align(ref_rows, ans_values, compare=compare, equal=eq)
    setup_given = student_setup(problem, answer)
    steps: list[StepVerdict] = []
    prev_state: Any = None      # the state of the student's previous row
    started = False             # has the student's path begun (row 0 predicted from setup)
    path_ended = False
    follow_through = False
    for ref_i, ans_i in alignment.pairs:
        ref_row = ref_rows[ref_i] if ref_i is not None else None
        if not started:
            predicted_state = kind.first(params, setup_given)
            started = True
        else:
            predicted_state = None if prev_state is None else kind.step(prev_state)
        predicted = kind.row(predicted_state) if predicted_state is not None else None
        weights = _weights(problem, ref_row or predicted)
        if ans_i is None:
            fields = {name: FieldVerdict(name, ref_row.get(name), None, "missing",
                                         weights.get(name, 1.0)) for name in graded}
            steps.append(StepVerdict("missing", fields, Fraction(0), None, None, ref_i,
                                     ref_row.get("k"), ref_row.get("region"),
                                     "this step is missing from your table"))
            # the student's path goes on as the algorithm would from their last row
            prev_state = predicted_state if predicted_state is not None else ref_states[ref_i]
            continue
        row: AnswerRow = answer.rows[ans_i]
        fields = {}
        for name in graded:
            expected = ref_row.get(name) if ref_row is not None else None
            fields[name] = _compare_field(problem, name, row.cells.get(name), expected,
                                          predicted.get(name) if predicted else None,
                                          weights.get(name, 1.0), paired=ref_row is not None,
                                          foreseen=predicted is not None)
        for numbered in NUMBERED:  # a table numbered from 1 is read as from 0
            verdict = fields.get(numbered)
            if verdict and alignment.offset and isinstance(verdict.got, int) and ref_row:
                fields[numbered] = _compare_field(
                    problem, numbered, _shifted(row, numbered, alignment.offset),
                    ref_row.get(numbered), None, verdict.weight)
        if ref_row is not None:
            status = _row_status(fields)
            credit = _credit(fields, problem.rubric.follow_through)
            message = _message(problem, status, fields, ref_i, steps)
        else:
            status, credit, message = _unpaired(fields, predicted_state, path_ended,
                                                answer.rows, ans_i)
        if status == "extra" and predicted_state is None:
            path_ended = True
        if any(f.status == "carried" for f in fields.values()):
            follow_through = True
        steps.append(StepVerdict(status, fields, credit, ans_i + 1, row.line, ref_i,
                                 ref_row.get("k") if ref_row else row.value("k"),
                                 ref_row.get("region") if ref_row else row.value("region"),
                                 message))
        fallback = predicted_state if predicted_state is not None else (
            ref_states[ref_i] if ref_i is not None else prev_state)
        prev_state = _state(kind, params, ans_values[ans_i], fallback)

    setup = _setup_verdicts(problem, answer)
    result = _result_verdict(problem, answer)
    parts = _parts(problem, setup, steps, result)
    score = sum((p.score for p in parts.values()), Fraction(0))
    partial = GradeResult(problem=problem, answer=answer, score=_round2(score),
                          max_score=Fraction(problem.marks), parts=parts, setup=setup,
                          steps=tuple(steps), result=result, warnings=answer.warnings,
                          follow_through=follow_through, k_offset=alignment.offset)
    return GradeResult(**{**partial.__dict__, "diagnoses": tuple(diagnose(partial))})


def _message(problem: Problem, status: str, fields: Mapping[str, FieldVerdict],
             ref_i: int, steps: Sequence[StepVerdict]) -> str:
    """What a student reads about a paired row: the right value and the rule behind it."""
    from grader.cells import format_value

    if status == "correct":
        return ""
    if status == "carried":
        source = next((s.row for s in reversed(steps) if s.row is not None), None)
        where = f"your row {source}" if source else "your setup values"
        return f"follows correctly from {where} (an earlier mistake carried forward)"
    kind = problem.definition
    wrong = [v for n, v in fields.items() if n not in LABELS and not v.ok]

    def shown(v: FieldVerdict) -> str:
        if v.status == "unreadable":
            return f"{v.text!r}, which could not be read"
        return "nothing" if v.got is None else format_value(v.got)

    parts = []
    point = [fields[n] for n in kind.point if n in fields]
    if len(point) == 2 and any(v in wrong for v in point):
        expected = ", ".join(format_value(v.expected) for v in point)
        got = ", ".join(shown(v) for v in point)
        what = "pixel" if "pixels" in problem.trace.result else "point"
        parts.append(f"the {what} should be ({expected}), not ({got})")
    for v in wrong:
        if v in point and len(point) == 2:
            continue
        want = "blank" if v.expected is None else format_value(v.expected)
        parts.append(f"{kind.field(v.name).heading} should be {want}, not {shown(v)}")
    text = "; ".join(parts)
    states = problem.trace.states
    if kind.explain is not None and ref_i < len(states):
        try:
            rule = kind.explain(states[ref_i - 1] if ref_i else None, states[ref_i])
        except (TypeError, ValueError, AttributeError, ArithmeticError):
            rule = ""
        if rule:
            text += f" ({rule})"
    return text


def _shifted(row: AnswerRow, name: str, offset: int) -> Any:
    from grader.answer import Cell

    cell = row.cells[name]
    return Cell(cell.value - offset, cell.text, cell.line, cell.column)


def _unpaired(fields: Mapping[str, FieldVerdict], predicted_state: Any, path_ended: bool,
              rows: Sequence[AnswerRow], index: int) -> tuple[str, Fraction, str]:
    """Status of an answer row that no reference row pairs with."""
    if predicted_state is None or path_ended:
        return "extra", Fraction(0), "past the end of your own path: the algorithm stops here"
    values = rows[index].values()
    if index > 0 and values == rows[index - 1].values():
        return "extra", Fraction(0), "repeats the row before"
    if index + 1 < len(rows) and values == rows[index + 1].values():
        return "extra", Fraction(0), "repeats the row after"
    if all(v.status in ("carried", "correct") for n, v in fields.items() if n not in LABELS):
        return "carried", Fraction(0), ("a step your own path still needs after the "
                                        "reference has ended (no credit, no penalty)")
    return "wrong", Fraction(0), "not a step of the algorithm from your previous row"


def _result_verdict(problem: Problem, answer: Answer) -> ResultVerdict | None:
    """The result part, always strict: each result value the answer gives, or else derives
    from its own rows, against the reference's."""
    kind, expected = problem.definition, problem.trace.result
    if not expected:
        return None
    derived: Mapping[str, Any] = {}
    if answer.rows:
        try:
            derived = kind.result(problem.trace.params, [row.values() for row in answer.rows])
        except (TypeError, ValueError, KeyError, AttributeError, ArithmeticError):
            derived = {}
    types = {f.name: f.type for f in kind.result_fields}
    fields: dict[str, ResultField] = {}
    for name, want in expected.items():
        if name in answer.result:
            got, from_rows = answer.result[name], False
        elif derived.get(name) is not None and answer.rows and (
                types.get(name) != "matrix" or "matrix" in answer.fields):
            # a composite matrix comes from the rows only when they give the step matrices
            got, from_rows = derived[name], True
        else:
            continue
        credit = _result_credit(types.get(name, "number"), got, want, problem.tolerance)
        fields[name] = ResultField(name, types.get(name, "number"), want, got, credit, from_rows)
    if not fields:  # nothing given and nothing to derive it from
        name = next(iter(expected))
        fields[name] = ResultField(name, types.get(name, "number"), expected[name], None,
                                   Fraction(0), True)
    credit = sum((f.credit for f in fields.values()), Fraction(0)) / len(fields)
    return ResultVerdict(fields, credit)


def _result_credit(kind: str, got: Any, expected: Any, tolerance: Tolerance) -> Fraction:
    """How much of a result value is right: pixels as a set (|A∩B| / |A∪B|), named points
    one by one, matrices entry by entry, anything else all or nothing."""
    if got is None:
        return Fraction(0)
    if kind == "pixels":
        want = {tuple(p) for p in expected}
        have = {tuple(p) for p in got
                if all(isinstance(c, int) and not isinstance(c, bool) for c in p)}
        union = want | have
        return Fraction(len(want & have), len(union)) if union else Fraction(1)
    if kind == "points":
        if not isinstance(got, Mapping):
            return Fraction(0)
        names = {_name(n) for n in expected} | {_name(n) for n in got}
        mine = {_name(n): v for n, v in got.items()}
        right = sum(1 for n, v in expected.items()
                    if same(_coords(mine.get(_name(n))), tuple(v), tolerance))
        return Fraction(right, len(names)) if names else Fraction(1)
    if kind == "matrix":
        return _matrix_credit(got, expected, tolerance)
    return Fraction(1) if same(got, expected, tolerance) else Fraction(0)


def _matrix_credit(got: Any, expected: Any, tolerance: Tolerance) -> Fraction:
    rows_e = [tuple(r) for r in expected]
    try:
        rows_g = [tuple(r) for r in got]
    except TypeError:
        return Fraction(0)
    if len(rows_g) != len(rows_e) or any(len(a) != len(b) for a, b in zip(rows_g, rows_e)):
        return Fraction(0)
    entries = [(g, e) for a, b in zip(rows_g, rows_e) for g, e in zip(a, b)]
    return Fraction(sum(1 for g, e in entries if same(g, e, tolerance)), len(entries))


def _name(name: Any) -> str:
    return str(name).strip().rstrip("'′").casefold()


def _coords(value: Any) -> Any:
    return tuple(value) if isinstance(value, (list, tuple)) else value


def _parts(problem: Problem, setup: Mapping[str, FieldVerdict], steps: Sequence[StepVerdict],
           result: ResultVerdict | None) -> dict[str, Part]:
    rubric = problem.rubric
    credits: dict[str, Fraction | None] = {}
    if setup:
        total = sum(Fraction(v.weight) for v in setup.values())
        credits["setup"] = (sum(Fraction(v.weight) for v in setup.values() if v.ok) / total
                            if total else Fraction(0))
    else:
        credits["setup"] = None
    n_ref = len(problem.trace.rows)
    kind = problem.definition
    if kind.steps_graded is not None and not kind.steps_graded(problem.trace.params):
        n_ref = 0
    if n_ref:
        earned = sum((s.credit for s in steps if s.reference is not None), Fraction(0))
        extra = sum(1 for s in steps if s.status == "extra")
        credits["steps"] = max(Fraction(0),
                               (earned - Fraction(rubric.extra_row_penalty) * extra) / n_ref)
    else:
        credits["steps"] = None
    credits["result"] = result.credit if result is not None else None
    shares = {"setup": Fraction(rubric.setup), "steps": Fraction(rubric.steps),
              "result": Fraction(rubric.result)}
    graded_share = sum(shares[name] for name, c in credits.items() if c is not None)
    marks = Fraction(problem.marks)
    parts: dict[str, Part] = {}
    for name, credit in credits.items():
        if credit is None or graded_share == 0:
            note = {"setup": "no setup values given (not graded)",
                    "steps": "the steps are not graded for this problem",
                    "result": "no result to grade"}[name]
            parts[name] = Part(Fraction(0), Fraction(0), False, note)
            continue
        max_score = marks * shares[name] / graded_share
        parts[name] = Part(max_score * credit, max_score)
    return parts


def _round2(value: Fraction | int) -> Fraction:
    """Half up to 2 decimals, exactly (so 0.125 -> 0.13 on every machine)."""
    value = Fraction(value)
    n, d = value.numerator * 100, value.denominator
    return Fraction((2 * n + d) // (2 * d), 100)  # floor(n/d + 1/2) in integers
