"""A problem's own answer key must earn full marks: the check `grader validate` runs.

Like STACK's question tests, this catches a problem whose conventions the grader would
read differently from the solver (a column that does not parse back, an option that the
grading ignores) before any student meets it.
"""

from __future__ import annotations

from grader.errors import ProblemError
from grader.problem import Problem


def self_test(problem: Problem) -> list[ProblemError]:
    """Grade what ``grader solve`` prints as CSV and as JSON; each must get full marks."""
    from grader.answers import answer_from_bytes
    from grader.errors import AnswerError
    from grader.grade import grade
    from grader.report import score_text
    from grader.tables import render_csv, render_json

    failures = []
    for suffix, render in ((".csv", render_csv), (".json", render_json)):
        try:
            answer = answer_from_bytes(render(problem).encode("utf-8"),
                                       source=f"{problem.id}{suffix}", problem=problem,
                                       suffix=suffix)
            result = grade(problem, answer)
        except AnswerError as exc:
            failures.append(ProblemError(f"self-test: its own {suffix[1:]} answer key could "
                                         f"not be read back: {exc}", source=problem.path))
            continue
        if result.score != result.max_score:
            failures.append(ProblemError(
                f"self-test: its own {suffix[1:]} answer key scores "
                f"{score_text(result.score)} / {score_text(result.max_score)}, not full marks",
                source=problem.path))
    return failures
