"""Small builders shared by the grading tests."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from grader.answer import Answer, AnswerRow, Cell
from grader.problem import Problem, load_problem, problem_from_text

BANK = Path(__file__).resolve().parent.parent / "problems"


def bank(problem_id: str) -> Problem:
    """A problem of the bundled bank by id."""
    for path in BANK.rglob(f"{problem_id}.yaml"):
        return load_problem(path)
    raise KeyError(problem_id)


def problem(text: str) -> Problem:
    return problem_from_text(text, source="test.yaml")


def answer(fields: Sequence[str], rows: Sequence[Sequence[Any]], *,
           setup: dict[str, Any] | None = None, pixels: Sequence[tuple[int, int]] | None = None,
           source: str = "answer.csv") -> Answer:
    """An answer table: ``fields`` name the columns, ``None`` is a blank cell."""
    built = tuple(AnswerRow({f: Cell(v) for f, v in zip(fields, row) if v is not ...},
                            line=i + 2) for i, row in enumerate(rows))
    return Answer(source, built,
                  setup={k: Cell(v) for k, v in (setup or {}).items()},
                  result={"pixels": tuple(pixels)} if pixels is not None else {},
                  fields=tuple(fields))


def reference_answer(p: Problem) -> Answer:
    fields = [f.name for f in p.definition.step_fields]
    rows = [[r.get(f) for f in fields] for r in p.trace.rows]
    return answer(fields, rows, setup={k: v for k, v in p.trace.setup.items() if v is not None})


#: The question bank's Q14a table (midpoint circle r = 10): p_6 slips to −5, then it runs on.
KPXY_ROWS_Q14A = [(0, -9, 1, 10), (1, -6, 2, 10), (2, -1, 3, 10), (3, 6, 4, 9), (4, -3, 5, 9),
                  (5, 8, 6, 8), (6, -5, 7, 8), (7, 10, 8, 7), (8, 3, 9, 6), (9, 7, 10, 5),
                  (10, 12, 11, 4)]
