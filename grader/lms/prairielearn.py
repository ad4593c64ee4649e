"""``grader prairielearn``: run as a PrairieLearn external grader (research note
``lms-formats.md`` §6).

PrairieLearn mounts the question's ``tests/`` folder at ``/grade/tests`` (the problem files go
there), the student's files at ``/grade/student``, and reads ``/grade/results/results.json``,
which the grader must create, folder included, and only when the container exits with 0
(§6.1). The document (§6.2):

* ``gradable``: false when nothing could be read (no answer file, or none readable), or when
  the grader itself failed on an answer: then no points are awarded or lost and no attempt
  is used; ``format_errors`` says why;
* ``score``: the fraction of the marks, in [0, 1];
* ``tests``: one per problem, ``name``, ``description``, ``points``, ``max_points``,
  ``message`` (one line) and ``output`` (the step table with each row's status);
* ``message`` (the total) and ``output`` (the summary with the files not graded).

The file is kept under PrairieLearn's 1 MiB limit by shortening the tests' outputs.
"""

from __future__ import annotations

import json
import math
import sys
import traceback
from collections.abc import Callable, Sequence
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader import __version__
from grader.errors import GraderError
from grader.lms.gradescope import FolderGrade, grade_answers, load_bank, summary_lines

TESTS = "/grade/tests"
STUDENT = "/grade/student"
RESULTS = "/grade/results/results.json"
MAX_BYTES = 1024 * 1024           # PrairieLearn refuses a larger results.json (§6.1)


def _number(value: Fraction) -> int | float:
    from grader.reports import number

    return number(value)


def prairielearn_results(graded: FolderGrade) -> dict[str, Any]:
    """The results.json document for one graded submission (note §6.2)."""
    from grader.report import score_text

    tests = [{
        "name": g.name,
        "description": g.problem.id,
        "points": _number(g.score),
        "max_points": _number(g.max_score),
        "message": g.message,
        "output": g.output,
    } for g in graded.problems]
    readable = [g for g in graded.problems if g.status == "graded"]
    total, maximum = graded.score, graded.max_score
    score = float(total / maximum) if maximum > 0 else 0.0
    score = min(1.0, max(0.0, round(score, 4))) if math.isfinite(score) else 0.0
    doc: dict[str, Any] = {
        "gradable": bool(readable),
        "score": score,
        "message": f"{score_text(total)} / {score_text(maximum)} points",
        "output": "\n".join(summary_lines(graded)) + "\n",
        "tests": tests,
        "grader": f"cg-grader {__version__}",
    }
    failed = [g for g in graded.problems if g.status == "error"]
    if failed:      # a fault of the grader must not cost an attempt
        doc["gradable"] = False
        doc["message"] = "The grader failed on " + ", ".join(g.problem.id for g in failed) + \
            ": this is not a problem with your answers and this attempt does not count. " \
            "Please tell your instructor."
        doc["format_errors"] = [f"{g.problem.id}: {g.message}" for g in failed]
    elif not readable:
        doc["message"] = "Nothing could be graded: no answer file could be read. " \
                         "This attempt does not count."
        doc["format_errors"] = [f"{g.problem.id}: {g.message}" for g in graded.problems] + \
            graded.notes
    return doc


def error_results(message: str) -> dict[str, Any]:
    """Grading could not run: not gradable (no attempt used), with the reason."""
    text = f"The grader could not grade this submission: {message}"
    return {"gradable": False, "score": 0.0, "message": text, "format_errors": [text],
            "output": text + "\nThis is not a problem with your answers: please tell your "
                             "instructor.\n", "tests": [], "grader": f"cg-grader {__version__}"}


def _fit(doc: dict[str, Any]) -> str:
    """``doc`` as JSON under 1 MiB: the tests' outputs are shortened until it fits."""
    text = json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
    limit = 20_000
    while len(text.encode("utf-8")) > MAX_BYTES and limit >= 100:
        if isinstance(doc.get("output"), str) and len(doc["output"]) > limit:
            doc["output"] = doc["output"][:limit] + "\n… (shortened)\n"
        for test in doc.get("tests", []):
            for key in ("output", "message"):
                if isinstance(test.get(key), str) and len(test[key]) > limit:
                    test[key] = test[key][:limit] + "\n… (shortened)\n"
        limit //= 2
        text = json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
    if len(text.encode("utf-8")) > MAX_BYTES:     # still too large: far too many problems
        text = json.dumps(error_results("the results were too large to report"),
                          indent=2) + "\n"
    return text


def run_prairielearn(problems_path: str | Path | Sequence[str | Path] = TESTS,
                     submission_dir: str | Path = STUDENT, results_path: str | Path = RESULTS,
                     *, log: Callable[[str], Any] | None = None) -> dict[str, Any]:
    """Grade ``submission_dir`` against the problems and write PrairieLearn's
    ``results.json`` (its folder created); return the document. A bad problem bank or a bug
    becomes a not-gradable result with the message; only an unwritable ``results_path``
    raises (`GraderError`). The caller must then exit with status 0, or PrairieLearn ignores
    the results."""
    from grader.files import write_atomic

    say = log or (lambda text: print(text, file=sys.stderr))
    try:
        problems = load_bank(problems_path)
        doc = prairielearn_results(grade_answers(problems, submission_dir, log=say))
    except GraderError as exc:
        say(f"error: {exc}")
        doc = error_results(" ".join(str(exc).split())[:500])
    except Exception as exc:  # a crash must still leave a results.json
        say(f"error: {traceback.format_exc()}")
        doc = error_results(f"internal error ({type(exc).__name__}: {exc})"[:500])
    text = _fit(doc)
    try:
        write_atomic(results_path, text)
    except OSError as exc:
        raise GraderError(f"cannot write the results: {exc.strerror or exc}",
                          source=str(results_path)) from None
    return json.loads(text)


def run_prairielearn_default(*, log: Callable[[str], Any] | None = None) -> dict[str, Any]:
    """`run_prairielearn` with PrairieLearn's own paths: ``/grade/tests``,
    ``/grade/student``, ``/grade/results/results.json``."""
    return run_prairielearn(TESTS, STUDENT, RESULTS, log=log)


__all__ = ["error_results", "prairielearn_results", "run_prairielearn",
           "run_prairielearn_default"]
