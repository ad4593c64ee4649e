"""Class statistics for the summary page: pure functions over a `ClassResult`.

Every number is computed exactly (`fractions.Fraction`) and turned into a float only at
the end; results are lists and tuples in a fixed order, never dict-order dependent.

Definitions (also printed on the page):

* **distribution**: each student's total as a percentage of the maximum, in ``bins``
  equal bins ``[0, 10)``, ``[10, 20)``, ..., ``[90, 100]`` (100 % is in the last bin).
  Students with no submission at all are left out and counted apart.
* **problem statistics** are over the students whose answer to the problem was graded:
  mean, median, **population** SD (divided by n, not n − 1), min, max, mean as % of max.
* **discrimination index** D = (mean item score fraction of the top 27 % of students by
  total) − (that of the bottom 27 %), over every student with at least one graded answer
  (an item not answered scores 0). Group size g = max(1, round(0.27·n)); students tied
  on the total at a group's edge share its remaining places equally, so the order of ids
  never matters. None with fewer than 4 students.
* **item-total correlation**: Pearson (point-biserial for a right/wrong item) correlation
  of the item score with the total minus that item, over the same students; None with
  fewer than 3 students or when either has no spread.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING
from urllib.parse import quote

if TYPE_CHECKING:
    from grader.batch import ClassResult, StudentOutcome
    from grader.problem import Problem

#: fields that number the rows of a table: they label a heatmap's rows
ROW_LABELS = ("region", "k", "edge", "step", "point")
#: the share of students in each of the top and bottom groups of the discrimination index
GROUP_SHARE = Fraction(27, 100)


# --- small exact helpers -----------------------------------------------------------------

def mean(values: Sequence[Fraction]) -> Fraction:
    """The exact mean.

    >>> mean([Fraction(1), Fraction(2), Fraction(4)])
    Fraction(7, 3)
    """
    return sum(values, Fraction(0)) / len(values)


def median(values: Sequence[Fraction]) -> Fraction:
    """The exact median (the mean of the middle two for an even count).

    >>> median([Fraction(3), Fraction(1), Fraction(2)]), median([Fraction(1), Fraction(4)])
    (Fraction(2, 1), Fraction(5, 2))
    """
    ordered = sorted(values)
    mid = len(ordered) // 2
    return ordered[mid] if len(ordered) % 2 else (ordered[mid - 1] + ordered[mid]) / 2


def variance(values: Sequence[Fraction]) -> Fraction:
    """The exact **population** variance (divided by n).

    >>> variance([Fraction(2), Fraction(4), Fraction(4), Fraction(4), Fraction(5),
    ...           Fraction(5), Fraction(7), Fraction(9)])
    Fraction(4, 1)
    """
    # scores have a few decimals at most: sums of them stay small exact fractions
    n = len(values)
    total = sum(values, Fraction(0))
    squares = sum((v * v for v in values), Fraction(0))
    return (squares * n - total * total) / (n * n)


def sqrt(value: Fraction) -> float:
    """The square root of an exact non-negative value, as a float.

    >>> sqrt(Fraction(9, 4))
    1.5
    """
    import numpy as np

    return float(np.sqrt(np.float64(value.numerator) / np.float64(value.denominator)))


def correlation(xs: Sequence[Fraction], ys: Sequence[Fraction]) -> float | None:
    """Pearson's r of two exact samples; None with fewer than 3 values or no spread.

    >>> correlation([Fraction(0), Fraction(1), Fraction(2)], [Fraction(1), Fraction(3),
    ...             Fraction(5)])
    1.0
    >>> correlation([Fraction(1)] * 3, [Fraction(0), Fraction(1), Fraction(2)]) is None
    True
    """
    if len(xs) != len(ys) or len(xs) < 3:
        return None
    if len(set(xs)) < 2 or len(set(ys)) < 2:  # no spread: decided exactly
        return None
    import numpy as np

    x = np.array([float(v) for v in xs])
    y = np.array([float(v) for v in ys])
    dx, dy = x - x.mean(), y - y.mean()
    r = float(np.dot(dx, dy) / np.sqrt(np.dot(dx, dx) * np.dot(dy, dy)))
    return min(1.0, max(-1.0, r))


def percent(part: Fraction, whole: Fraction) -> Fraction:
    """``part`` as an exact percentage of ``whole`` (0 when ``whole`` is 0).

    >>> percent(Fraction(3), Fraction(4)), percent(Fraction(1), Fraction(0))
    (Fraction(75, 1), Fraction(0, 1))
    """
    return Fraction(0) if whole == 0 else 100 * Fraction(part) / Fraction(whole)


def report_link(student: StudentOutcome, problem_id: str | None = None) -> str:
    """The link from ``index.html`` to a student's report (and to one problem in it).

    The report name is already safe for a file name; it is still URL-quoted.
    """
    link = "students/" + quote(student.report_name)
    return link + "#" + quote(problem_id) if problem_id else link


def participants(result: ClassResult) -> list[StudentOutcome]:
    """The students with at least one graded answer, in id order."""
    return [s for s in result.students if s.status != "no submission"]


# --- the score distribution ----------------------------------------------------------------

@dataclass(frozen=True)
class Distribution:
    """The histogram of totals: a count and a label per bin."""

    counts: tuple[int, ...]
    labels: tuple[str, ...]
    counted: int            # students in the histogram
    left_out: int           # students with no submission


def _edge(value: Fraction) -> str:
    return str(value.numerator) if value.denominator == 1 else f"{float(value):g}"


def distribution(result: ClassResult, bins: int = 10) -> Distribution:
    """Counts of total percentages in ``bins`` equal bins, 100 % in the last."""
    if bins < 1:
        raise ValueError("bins must be at least 1")
    counts = [0] * bins
    counted = participants(result)
    for s in counted:
        share = percent(s.total, s.max_total)
        index = int(share * bins // 100)
        counts[max(0, min(index, bins - 1))] += 1
    edges = [Fraction(100 * i, bins) for i in range(bins + 1)]
    labels = tuple(f"{_edge(a)}–{_edge(b)}" for a, b in zip(edges, edges[1:]))
    return Distribution(tuple(counts), labels, len(counted),
                        len(result.students) - len(counted))


# --- per-problem statistics ----------------------------------------------------------------

@dataclass(frozen=True)
class ProblemStats:
    """One problem's statistics; None where undefined (no answers, too few students)."""

    problem: str
    title: str
    max_score: Fraction
    submitted: int                  # answers graded
    unreadable: int                 # answers that could not be read
    mean: float | None
    median: float | None
    sd: float | None                # population SD
    min: float | None
    max: float | None
    mean_percent: float | None
    discrimination: float | None
    item_total: float | None        # corrected item-total correlation


def _item_fraction(student: StudentOutcome, problem: Problem) -> Fraction:
    outcome = student.problems.get(problem.id)
    if outcome is None or outcome.status != "graded" or Fraction(problem.marks) == 0:
        return Fraction(0)
    return Fraction(outcome.score) / Fraction(problem.marks)


def _group_weights(totals: Sequence[Fraction], size: int) -> list[Fraction]:
    """Each student's membership (0..1) of the group of the ``size`` highest totals;
    students tied at the group's edge share its remaining places equally.

    >>> _group_weights([Fraction(5), Fraction(3), Fraction(3), Fraction(1)], 2)
    [Fraction(1, 1), Fraction(1, 2), Fraction(1, 2), Fraction(0, 1)]
    """
    weights = [Fraction(0)] * len(totals)
    by_value: dict[Fraction, list[int]] = {}
    for i, t in enumerate(totals):  # one pass: the class's totals grouped by value
        by_value.setdefault(t, []).append(i)
    left = size
    for value in sorted(by_value, reverse=True):
        if left <= 0:
            break
        tied = by_value[value]
        share = Fraction(min(left, len(tied)), len(tied))
        for i in tied:
            weights[i] = share
        left -= len(tied)
    return weights


def discrimination(items: Sequence[Fraction], totals: Sequence[Fraction]) -> Fraction | None:
    """D = mean item fraction of the top 27 % by total − that of the bottom 27 %.

    >>> discrimination([Fraction(1), Fraction(1), Fraction(0), Fraction(0)],
    ...                [Fraction(9), Fraction(8), Fraction(2), Fraction(1)])
    Fraction(1, 1)
    >>> discrimination([Fraction(1)] * 3, [Fraction(1)] * 3) is None
    True
    """
    n = len(totals)
    if n < 4 or len(items) != n:
        return None
    size = max(1, int(GROUP_SHARE * n + Fraction(1, 2)))
    top = _group_weights(totals, size)
    bottom = _group_weights([-t for t in totals], size)
    high = sum((w * x for w, x in zip(top, items)), Fraction(0)) / size
    low = sum((w * x for w, x in zip(bottom, items)), Fraction(0)) / size
    return high - low


def _float(value: Fraction | None) -> float | None:
    return None if value is None else float(value)


def problem_stats(result: ClassResult) -> list[ProblemStats]:
    """One `ProblemStats` per problem, in the problems' order."""
    people = participants(result)
    totals = [Fraction(s.total) for s in people]
    stats = []
    for p in result.problems:
        top = Fraction(p.marks)
        outcomes = [s.problems[p.id] for s in result.students if p.id in s.problems]
        scores = [Fraction(o.score) for o in outcomes if o.status == "graded"]
        unreadable = sum(1 for o in outcomes if o.status == "unreadable")
        items = [_item_fraction(s, p) for s in people]
        marks = [x * top for x in items]
        rest = [t - m for t, m in zip(totals, marks)]
        if scores:
            m = mean(scores)
            summary = (float(m), float(median(scores)), sqrt(variance(scores)),
                       float(min(scores)), float(max(scores)), float(percent(m, top)))
        else:
            summary = (None,) * 6
        answered = bool(scores)  # D and r mean nothing for a problem no one answered
        stats.append(ProblemStats(p.id, p.title, top, len(scores), unreadable, *summary,
                                  _float(discrimination(items, totals)) if answered else None,
                                  correlation(marks, rest) if answered else None))
    return stats


# --- the error heatmap ---------------------------------------------------------------------

@dataclass(frozen=True)
class Heatmap:
    """Where a problem's graded answers went wrong: reference rows × fields."""

    problem: str
    rows: tuple[str, ...]           # one label per reference row
    fields: tuple[str, ...]
    #: the share of graded answers wrong in each cell; None where the row has no such
    #: field or the field is a counter in that row (x in an ellipse's region 1)
    shares: tuple[tuple[float | None, ...], ...]
    wrong: tuple[tuple[int, ...], ...]             # the counts behind the shares
    graded: int


def _row_weights(problem: Problem, row: dict) -> dict[str, float]:
    """A reference row's default field weights, after the rubric's own weights."""
    weights = problem.definition.field_weights(problem.trace.params, row)
    weights.update({k: float(v) for k, v in problem.rubric.fields.items() if k in weights})
    return weights


def _decisions(problem: Problem) -> set[str]:
    """The decision parameters (p, d): the step fields the initial setup values are read
    from."""
    return {name for _, name in problem.definition.initial.values()}


def heatmap_fields(problem: Problem) -> tuple[str, ...]:
    """The step fields a heatmap shows: those with a nonzero default weight in some row
    (after the rubric's own weights), and the decision parameter (p, d), whatever its
    weight. Counters (k, the driving axis) are left out.

    >>> from grader.problem import problem_from_text
    >>> heatmap_fields(problem_from_text("kind: bresenham_line\\ngiven: {start: [20, 10], "
    ...                                  "end: [30, 18]}\\n", source="b.yaml"))
    ('p', 'y')
    """
    from grader.grade import LABELS

    decisions = _decisions(problem)
    weighted: set[str] = set()
    for row in problem.trace.rows or ({},):
        weighted |= {name for name, w in _row_weights(problem, dict(row)).items() if w}
    return tuple(f.name for f in problem.definition.step_fields
                 if f.name not in LABELS and f.type != "matrix"
                 and (f.name in weighted or f.name in decisions))


def row_label(row: dict, index: int) -> str:
    """A reference row's label from its numbering fields.

    >>> row_label({"region": 2, "k": 3, "p": 1}, 7), row_label({"p": 1}, 0)
    ('region 2, k = 3', 'row 1')
    """
    parts = []
    for name in ROW_LABELS:
        if name in row and row[name] is not None:
            parts.append(f"region {row[name]}" if name == "region" else f"{name} = {row[name]}")
    return ", ".join(parts) or f"row {index + 1}"


def heatmap(result: ClassResult, problem_id: str) -> Heatmap:
    """For each reference row × shown field, the share of graded students whose cell was
    wrong (or missing), from `ProblemOutcome.cells`."""
    problem = next((p for p in result.problems if p.id == problem_id), None)
    if problem is None:
        raise KeyError(f"no problem {problem_id!r} in this class")
    fields = heatmap_fields(problem)
    decisions = _decisions(problem)
    rows = [dict(r) for r in problem.trace.rows]
    outcomes = [s.problems[problem_id] for s in result.students
                if problem_id in s.problems and s.problems[problem_id].status == "graded"]
    counts = {(i, f): 0 for i in range(len(rows)) for f in fields}
    for o in outcomes:
        for cell in set(o.cells):
            if cell in counts:
                counts[cell] += 1
    graded = len(outcomes)
    shares = []
    for i, row in enumerate(rows):
        weights = _row_weights(problem, row)
        shares.append(tuple(
            None if not graded or f not in row or (not weights.get(f) and f not in decisions)
            else float(Fraction(counts[(i, f)], graded)) for f in fields))
    wrong = tuple(tuple(counts[(i, f)] for f in fields) for i in range(len(rows)))
    return Heatmap(problem_id, tuple(row_label(r, i) for i, r in enumerate(rows)), fields,
                   tuple(shares), wrong, graded)


# --- diagnoses -----------------------------------------------------------------------------

@dataclass(frozen=True)
class StudentLink:
    """A student with a diagnosis on a problem, and the link to that part of the report."""

    student: str
    link: str
    problem: str


@dataclass(frozen=True)
class DiagnosisCount:
    """One diagnosis code over the class."""

    code: str
    count: int                          # students with the diagnosis, on any problem
    problems: tuple[tuple[str, int], ...]   # (problem id, students), in problem order
    students: tuple[StudentLink, ...]   # sorted by student id, then problem order
    message: str                        # the most frequent message (ties: the first by text)


def diagnosis_counts(result: ClassResult) -> list[DiagnosisCount]:
    """Every diagnosis code made: how many students, on which problems, and who; sorted by
    the count of students (most first), then by code."""
    order = {p.id: i for i, p in enumerate(result.problems)}
    found: dict[str, list[StudentLink]] = {}
    messages: dict[str, dict[str, int]] = {}
    for s in result.students:
        for pid, o in s.problems.items():
            if o.status != "graded":
                continue
            for code in sorted(set(o.codes)):
                found.setdefault(code, []).append(StudentLink(s.student.id,
                                                              report_link(s, pid), pid))
            for code, text in zip(o.codes, o.messages):
                texts = messages.setdefault(code, {})
                texts[text] = texts.get(text, 0) + 1
    counts = []
    for code, links in found.items():
        links.sort(key=lambda x: (x.student, order.get(x.problem, len(order)), x.problem))
        per_problem: dict[str, set[str]] = {}
        for x in links:
            per_problem.setdefault(x.problem, set()).add(x.student)
        problems = tuple((pid, len(per_problem[pid]))
                         for pid in sorted(per_problem, key=lambda q: (order.get(q, 0), q)))
        texts = messages.get(code, {})
        message = min(texts, key=lambda t: (-texts[t], t)) if texts else ""
        counts.append(DiagnosisCount(code, len({x.student for x in links}), problems,
                                     tuple(links), message))
    counts.sort(key=lambda d: (-d.count, d.code))
    return counts


__all__ = ["Distribution", "DiagnosisCount", "Heatmap", "ProblemStats", "StudentLink",
           "correlation", "diagnosis_counts", "discrimination", "distribution", "heatmap",
           "heatmap_fields", "mean", "median", "participants", "percent", "problem_stats",
           "report_link", "row_label", "variance"]
