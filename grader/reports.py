"""The outputs of `grader grade`: ``grades.csv``, ``results.json``, ``index.html`` and
``students/<id>.html``, written atomically into one folder and nowhere else.

Identical inputs give byte-identical files, except the one ``generated_at`` time stamp
in ``results.json`` and in the pages' footers.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Mapping, Sequence
from datetime import datetime, timezone
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader import __version__
from grader.batch import ClassResult, ProblemOutcome, Student
from grader.files import csv_safe, inside, write_atomic
from grader.problem import Problem


def number(value: Fraction | int | float) -> int | float:
    """A score as a JSON number: at most 2 decimals, an int when whole."""
    from grader.grade import _round2

    rounded = _round2(Fraction(value))
    return int(rounded) if rounded.denominator == 1 else float(rounded)


def score_cell(value: Fraction) -> str:
    """A score for a CSV cell: '.' decimals, at most 2 places, no thousands separator."""
    from grader.report import score_text

    return score_text(value)


def grades_csv(result: ClassResult) -> str:
    """One row per student: student, name, a column per problem, total, max_total, status."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n")
    ids = [p.id for p in result.problems]
    writer.writerow(["student", "name", *ids, "total", "max_total", "status"])
    for s in result.students:
        cells = [score_cell(s.problems[pid].score) if s.problems[pid].status == "graded" else ""
                 for pid in ids]
        writer.writerow([csv_safe(s.student.id), csv_safe(s.student.name), *cells,
                         score_cell(s.total), score_cell(s.max_total), s.status])
    return out.getvalue()


def _problem_entry(outcome: ProblemOutcome) -> Mapping[str, Any]:
    doc = outcome.document() if outcome.status == "graded" else None
    if doc is not None:
        return doc
    return {"status": outcome.status, "reason": outcome.reason or outcome.status}


def _dump(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False, separators=(",", ":"))


def _entry_text(outcome: ProblemOutcome) -> str:
    """A problem's entry as JSON text: the worker's own text where it made one."""
    if outcome.status == "graded" and outcome.doc is None and outcome.doc_json:
        return outcome.doc_json
    return _dump(_problem_entry(outcome))


def _student_head(s: Any) -> dict[str, Any]:
    return {
        "student": s.student.id,
        "name": s.student.name,
        **{k: getattr(s.student, k) for k in ("email", "section", "sis_id", "login_id")
           if getattr(s.student, k)},
        **({"extra": dict(sorted(s.student.extra.items()))} if s.student.extra else {}),
        "total": number(s.total),
        "max_total": number(s.max_total),
        "status": s.status,
        "report": f"students/{s.report_name}",
    }


def results_text(result: ClassResult, *, generated_at: str) -> str:
    """``results.json``: one line per student and per file, built from the JSON text each
    worker made (parsing and re-encoding every answer's object would double the time)."""
    head = results_document(result, generated_at=generated_at, students=False)
    lines = ["{" + ",\n".join(f"{_dump(k)}:{_dump(v)}" for k, v in head.items()
                               if k != "files") + ","]
    students = []
    for s in result.students:
        problems = ",".join(f"{_dump(pid)}:{_entry_text(o)}" for pid, o in s.problems.items())
        students.append(_dump(_student_head(s))[:-1] + ',"problems":{' + problems + "}}")
    lines.append('"students":[')
    lines.append(",\n".join(students))
    lines.append('],\n"files":[')
    lines.append(",\n".join(_dump(f) for f in head["files"]))
    lines.append("]}")
    return "\n".join(lines) + "\n"


def results_document(result: ClassResult, *, generated_at: str,
                     students: bool = True) -> dict[str, Any]:
    """``results.json`` as a Python object (SPEC.md, "Outputs of grade")."""
    return {
        "generated_at": generated_at,
        "grader": f"cg-grader {__version__}",
        "source": result.source,
        "problems": [{"id": p.id, "title": p.title, "max_score": number(p.marks)}
                     for p in result.problems],
        "students": [{
            **_student_head(s),
            "problems": {pid: _problem_entry(o) for pid, o in s.problems.items()},
        } for s in result.students] if students else [],
        "files": [{"path": f.path, "student": f.student, "problem": f.problem,
                   "status": f.status, "reason": f.reason} for f in result.files],
    }


def student_page(student: Student, problems: Sequence[Problem],
                 outcomes: Mapping[str, ProblemOutcome], results: Sequence[Any],
                 total: Fraction, max_total: Fraction, status: str) -> str:
    """One student's report: every problem's graded table, or why it was not graded."""
    from grader.html import render_page
    from grader.report import result_view, score_text

    views = {r.problem.id: result_view(r) for r in results}
    sections = []
    for p in problems:
        o = outcomes[p.id]
        sections.append({"id": p.id, "title": p.title, "status": o.status, "reason": o.reason,
                         "max_score": score_text(Fraction(p.marks)), "view": views.get(p.id)})
    return render_page("student.html.j2", page_title=f"{student.id}: results",
                       student=student, sections=sections, total=score_text(total),
                       max_total=score_text(max_total), status=status, version=__version__,
                       generated_at="")


def write_reports(result: ClassResult, out: str | Path, *, generated_at: str | None = None,
                  html: bool = True) -> Path:
    """Write every output into ``out`` (created if need be); return ``out``."""
    from grader.summary import index_page

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    stamp = generated_at or datetime.now(timezone.utc).replace(microsecond=0).isoformat()
    if html:
        folder = inside(out, "students")
        folder.mkdir(exist_ok=True)
        keep = {s.report_name for s in result.students}
        for old in folder.glob("*.html"):  # a re-run replaces the folder's reports cleanly
            if old.name not in keep:
                old.unlink()
        for s in result.students:
            write_atomic(inside(out, f"students/{s.report_name}"), s.report)
        write_atomic(inside(out, "index.html"), index_page(result))
    write_atomic(inside(out, "grades.csv"), grades_csv(result))
    write_atomic(inside(out, "results.json"), results_text(result, generated_at=stamp))
    return out
