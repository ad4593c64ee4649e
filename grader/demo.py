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


def run_demo(out: str | Path = Path("reports") / "demo") -> Path:
    """Render every bundled problem's answer key into ``out/index.html``; return its path."""
    from problems import BANK_DIR

    problems, issues = load_problems([BANK_DIR])
    if issues:  # the bundled bank is tested; this would be a packaging fault
        from grader.errors import ProblemFileErrors

        raise ProblemFileErrors(issues)
    problems.sort(key=lambda p: (p.id.startswith("x-"), p.id))  # the course's questions first
    page = answer_keys_page(problems, heading="cg-grader demo: the bundled problem bank")
    return write_atomic(inside(out, "index.html"), page)
