"""Name the mistakes behind a graded answer.

Each kind lists its recognised mistakes as mutants (`reference.kind.Mutant`): a variant
of its algorithm. A mutant is reported when it reproduces rows the student got wrong,
replayed from the student's own previous rows, with the rows it explains and a message
that states the right rule. A few mistakes are the same for every kind and are checked
here: an initial decision parameter that is off (``wrong_p0``), rows past the end of the
student's own path (``past_termination``), x and y exchanged (``swapped_axes``), a value
with the wrong sign (``sign_error``), working that does not give the value written
(``arithmetic_error``), and a result without its symmetry or translation
(``missing_symmetry``, ``not_translated``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING, Any

from grader.grade import LABELS, Diagnosis, GradeResult, StepVerdict, same
from reference import Kind
from reference.kind import Mutant

if TYPE_CHECKING:
    from grader.problem import Problem


def diagnose(result: GradeResult) -> list[Diagnosis]:
    """Every recognised mistake in ``result``, in a stable order, one per code."""
    found: dict[str, Diagnosis] = {}

    def add(d: Diagnosis) -> None:
        if d.code in found:  # several variants of one mistake: keep one, merge the rows
            old = found[d.code]
            rows = tuple(sorted(set(old.rows) | set(d.rows)))
            found[d.code] = dataclasses.replace(old, rows=rows)
        else:
            found[d.code] = d

    for d in _mutants(result):
        add(d)
    for check in (_wrong_p0, _past_termination, _swapped_axes, _sign_error, _arithmetic,
                  _result_shape):
        for d in check(result):
            add(d)
    return sorted(found.values(), key=lambda d: (d.rows[:1] or (10**9,), d.code))


# --- mutants -------------------------------------------------------------------------------

def _decisive(step: StepVerdict) -> list[str]:
    return [n for n, v in step.fields.items() if n not in LABELS and v.got is not None]


def _matches(problem: Problem, step: StepVerdict, row: dict[str, Any]) -> bool:
    names = _decisive(step)
    if not names:
        return False
    kind = problem.definition
    return all(same(step.fields[n].got, row.get(n), problem.tolerance,
                    rounded_ok=kind.field(n).rounded_ok) for n in names)


def replay(problem: Problem, result: GradeResult, mutant: Mutant) -> tuple[list[int], int]:
    """Answer rows (1-based) that ``mutant`` reproduces from the student's previous row
    where the student's row is not right under the reference; and the number of rows it
    contradicts (the student got them right where the mutant's rule differs)."""
    kind: Kind = problem.definition
    params = mutant.params(problem.trace.params) if mutant.params else problem.trace.params
    if params is None:  # the mutant does not apply to this problem
        return [], 0
    first = mutant.first or kind.first
    step_fn = mutant.step or kind.step
    explained: list[int] = []
    contradicted = 0
    prev: Any = None
    started = False
    first_row = next((s.row for s in result.steps if s.row is not None), None)
    for step in result.steps:
        try:
            if not started:
                predicted = first(params)
                started = True
            else:
                predicted = step_fn(prev) if prev is not None else None
        except (TypeError, ValueError, KeyError, ArithmeticError):
            predicted = None
        if step.row is None:  # a missing row: the path goes on as the mutant would
            prev = predicted
            continue
        row = kind.row(predicted) if predicted is not None else None
        # A first row "carried" from the student's own wrong p0 still needs explaining.
        unexplained = step.status in ("wrong", "extra") or (
            step.row == first_row and step.status == "carried")
        if row is not None and unexplained and _matches(problem, step, row):
            explained.append(step.row)
        elif row is not None and step.status == "correct" and not _matches(problem, step, row):
            contradicted += 1
        values = result.answer.rows[step.row - 1].values()
        prev = _rebuild(kind, params, values, predicted)
    return explained, contradicted


def _rebuild(kind: Kind, params: Any, values: dict[str, Any], fallback: Any) -> Any:
    merged = dict(kind.row(fallback)) if fallback is not None else {}
    merged.update({k: v for k, v in values.items() if v is not None})
    try:
        return kind.from_row(params, merged, fallback)
    except (TypeError, ValueError, KeyError, ArithmeticError):
        return fallback


def _mutants(result: GradeResult) -> Iterator[Diagnosis]:
    problem = result.problem
    if not any(s.status in ("wrong", "extra") for s in result.steps):
        return
    for mutant in problem.definition.mutants:
        rows, contradicted = replay(problem, result, mutant)
        # a misconception is systematic: where the student followed the right rule as
        # often as the wrong one, the wrong rule is not shown to be theirs
        if rows and len(rows) > contradicted:
            yield Diagnosis(mutant.code, mutant.message, tuple(rows))


# --- mistakes every kind can make ----------------------------------------------------------

def _wrong_p0(result: GradeResult) -> Iterator[Diagnosis]:
    kind = result.problem.definition
    for name in kind.initial:
        verdict = result.setup.get(name)
        if verdict is None or verdict.status != "wrong":
            continue
        spec = kind.field(name)
        rule = f" ({spec.doc})" if spec.doc else ""
        first = next((s.row for s in result.steps if s.row is not None), None)
        yield Diagnosis("wrong_p0", f"{name} should be {_show(verdict.expected)}{rule}; "
                                    f"you used {_show(verdict.got)}.",
                        (first,) if first else ())


def _past_termination(result: GradeResult) -> Iterator[Diagnosis]:
    rows = tuple(s.row for s in result.steps
                 if s.status == "extra" and s.row is not None and "past the end" in s.message)
    if rows:
        yield Diagnosis("past_termination",
                        f"The algorithm stops {_stop_rule(result.problem.kind)}; the rows "
                        "after that point are not part of the answer.", rows)


def _stop_rule(kind: str) -> str:
    return {
        "midpoint_circle": "once x >= y (the end of the octant)",
        "bresenham_circle": "once x >= y (the end of the octant)",
        "midpoint_ellipse": "when y reaches 0 at the end of region 2",
        "bresenham_line": "when the end point is plotted (max(|dx|, |dy|) steps)",
        "dda_line": "at the end point (k = steps)",
        "boundary_fill": "when no coloured pixel has a neighbour left to fill",
        "flood_fill": "when no coloured pixel has a neighbour left to fill",
    }.get(kind, "at its end condition")


def _swapped_axes(result: GradeResult) -> Iterator[Diagnosis]:
    xf, yf = result.problem.definition.point
    rows = []
    for s in result.steps:
        if s.status != "wrong" or s.row is None:
            continue
        fx, fy = s.fields.get(xf), s.fields.get(yf)
        if fx is None or fy is None or fx.ok and fy.ok or fx.got is None or fy.got is None:
            continue
        for ex, ey in ((fx.expected, fy.expected), (fx.predicted, fy.predicted)):
            if ex is not None and ex != ey and fx.got == ey and fy.got == ex:
                rows.append(s.row)
                break
    if rows:
        yield Diagnosis("swapped_axes", "x and y are exchanged: write the point as (x, y), "
                                        "x first.", tuple(rows))


def _sign_error(result: GradeResult) -> Iterator[Diagnosis]:
    rows = []
    for s in result.steps:
        if s.status != "wrong" or s.row is None:
            continue
        for name, v in s.fields.items():
            if name in LABELS or v.status != "wrong" or not _is_number(v.got):
                continue
            if any(_is_number(e) and e != 0 and v.got == -e for e in (v.expected, v.predicted)):
                rows.append(s.row)
                break
    if rows:
        yield Diagnosis("sign_error", "A value has the wrong sign: check each term's sign "
                                      "(and that the decision is tested on the signed value).",
                        tuple(rows))


def _arithmetic(result: GradeResult) -> Iterator[Diagnosis]:
    rows = []
    for s in result.steps:
        if s.row is None:
            continue
        row = result.answer.rows[s.row - 1]
        for cell in row.cells.values():
            numbers = [p for p in cell.parts if _is_number(p)]
            if len(numbers) >= 2 and any(p != numbers[-1] for p in numbers[:-1]):
                rows.append(s.row)
                break
    if rows:
        yield Diagnosis("arithmetic_error", "The working in a cell does not give the value "
                                            "written after its '=': recompute it.", tuple(rows))


def _result_shape(result: GradeResult) -> Iterator[Diagnosis]:
    verdict = result.result
    if verdict is None or verdict.derived or verdict.credit == 1:
        return
    params = result.problem.trace.params
    center = getattr(params, "center", None)
    got, expected = set(verdict.got), set(verdict.expected)
    if center and tuple(center) != (0, 0):
        cx, cy = center
        if {(x - cx, y - cy) for x, y in expected} == got or \
                ({(x + cx, y + cy) for x, y in got} < expected and len(got) < len(expected)):
            yield Diagnosis("not_translated", f"Translate every pixel to the centre: add "
                                              f"({cx}, {cy}) to each (x, y) of the circle's "
                                              "own frame.")
            return
    missing = expected - got
    if not got or not missing:
        return
    cx, cy = center or (0, 0)
    swap = "circle" in result.problem.kind  # a circle mirrors about the diagonals too

    def orbit(p: tuple[int, int]) -> tuple[int, ...]:
        a, b = abs(p[0] - cx), abs(p[1] - cy)
        return tuple(sorted((a, b))) if swap else (a, b)

    have = {orbit(p) for p in got}
    mirrored = sorted(p for p in missing if orbit(p) in have)
    if mirrored and (len(mirrored) == len(missing) or len(got) * 2 <= len(expected)):
        shown = ", ".join(f"({x}, {y})" for x, y in mirrored[:8])
        more = f" and {len(mirrored) - 8} more" if len(mirrored) > 8 else ""
        rule = "(±x, ±y) and (±y, ±x)" if swap else "(±x, ±y)"
        yield Diagnosis("missing_symmetry", f"Every computed point (x, y) also gives {rule} "
                                            f"about the centre; missing: {shown}{more}.")


def _is_number(v: Any) -> bool:
    from fractions import Fraction

    return isinstance(v, (int, Fraction, float)) and not isinstance(v, bool)


def _show(v: Any) -> str:
    from grader.cells import format_value

    return format_value(v) if v is not None else "nothing"


__all__: Sequence[str] = ["diagnose", "replay"]
