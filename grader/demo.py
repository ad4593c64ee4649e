"""`grader demo`: the bundled problems' answer keys as one HTML page."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from grader import __version__
from grader.files import inside, write_atomic
from grader.problem import Problem, load_problems
from grader.tables import table_cells

ROWS_SHOWN = 200


def problem_view(problem: Problem) -> dict[str, Any]:
    """What a report shows of a problem's answer key (plain values for the template)."""
    from grader.pictures import pixel_grid_svg

    headings, rows = table_cells(problem)
    pixels = problem.trace.result.get("pixels")
    return {
        "id": problem.id,
        "title": problem.title,
        "kind_title": problem.definition.title,
        "marks": problem.marks,
        "source": problem.source,
        "statement": problem.statement,
        "setup": {k: v for k, v in problem.trace.setup.items() if v is not None},
        "headings": headings,
        "rows": rows[:ROWS_SHOWN],
        "rows_hidden": max(0, len(rows) - ROWS_SHOWN),
        "pixels": pixels,
        "picture": pixel_grid_svg(pixels, title=problem.title) if pixels is not None else "",
    }


def answer_keys_page(problems: Sequence[Problem], *, heading: str = "Answer keys") -> str:
    from grader.html import render_page

    return render_page("answer_keys.html.j2", page_title=heading, heading=heading,
                       problems=[problem_view(p) for p in problems], version=__version__,
                       generated_at="")


DEMO_CLASS = Path(__file__).resolve().parent / "demo" / "class"


def bundled_problems() -> list[Problem]:
    """The bank's problems, the course's questions first."""
    from problems import BANK_DIR

    problems, issues = load_problems([BANK_DIR])
    if issues:  # the bundled bank is tested; this would be a packaging fault
        from grader.errors import ProblemFileErrors

        raise ProblemFileErrors(issues)
    problems.sort(key=lambda p: (p.id.startswith("x-"), p.id))
    return problems


def course_problems() -> list[Problem]:
    return [p for p in bundled_problems() if not p.id.startswith("x-")]


def run_demo(out: str | Path = Path("reports") / "demo", *, jobs: int | None = None,
             progress: Any = None) -> Path:
    """Grade the bundled example class into ``out`` (``index.html``, a report per student,
    ``grades.csv``, ``results.json``) with the bank's answer keys beside them in
    ``answer-keys.html``; return the path of ``index.html``."""
    from grader.batch import discover, grade_class, read_roster
    from grader.reports import write_reports

    problems = course_problems()
    found, records = discover(DEMO_CLASS / "submissions", {p.id: p for p in problems})
    result = grade_class(problems, found, records,
                         roster=read_roster(DEMO_CLASS / "roster.csv"), jobs=jobs,
                         progress=progress, source="the bundled example class")
    write_reports(result, out)
    write_atomic(inside(out, "answer-keys.html"),
                 answer_keys_page(problems, heading="Answer keys of the course's questions"))
    return Path(out) / "index.html"


def build_demo_class() -> Path:
    """Regenerate the bundled class (``python -m grader.demo``): 30 synthetic students
    with the course's typical mistakes, and the question bank's own worked answers."""
    import shutil

    from grader.synthetic import build_class

    if DEMO_CLASS.exists():
        shutil.rmtree(DEMO_CLASS)
    data = Path(__file__).resolve().parent.parent / "tests" / "data"
    return build_class(course_problems(), DEMO_CLASS, students=30,
                       bank_answers=[data / "bank", data / "unit2", data / "unit3"])


if __name__ == "__main__":
    print(f"wrote {build_demo_class()}")
