"""``grader gradescope``: run as a Gradescope autograder, and build the autograder zip
(research note ``lms-formats.md`` §5).

Inside Gradescope's container the student's files are in ``/autograder/submission``; each file
whose stem names a problem (`grader.batch.match_problem`) is graded and becomes one test of
``/autograder/results/results.json`` (§5.2): ``name``, ``number``, ``score``, ``max_score``,
``status``, ``output`` (the step table with each row's status) and ``visibility``; the top level
has ``score`` (the sum, set explicitly), an ``output`` summary, ``visibility`` and
``stdout_visibility``. A problem without a file, or with a file that cannot be read, is a test
scoring 0 that says why. Whatever goes wrong, a results.json is written: an autograder that
crashes gives the student nothing.

The folder walk and the per-problem grading (`grade_answers`) are shared with the PrairieLearn
grader (`grader.lms.prairielearn`).
"""

from __future__ import annotations

import io
import json
import os
import stat
import sys
import tempfile
import traceback
import zipfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader import __version__
from grader.errors import GraderError, ProblemFileErrors, UsageError
from grader.problem import Problem

PROBLEMS = "/autograder/source/problems"
SUBMISSION = "/autograder/submission"
RESULTS = "/autograder/results/results.json"
VISIBILITIES = ("hidden", "after_due_date", "after_published", "visible")
VISIBILITY_ENV = "CG_GRADER_VISIBILITY"   # run_autograder may set the tests' visibility here
MAX_FILES = 5000                          # files looked at in one submission at most
MAX_OUTPUT = 100_000                      # characters of one test's output at most
TIMESTAMP = (1980, 1, 1, 0, 0, 0)         # every entry of the bundle zip


# --- finding and grading one student's answers (shared with PrairieLearn) --------------------

@dataclass
class ProblemGrade:
    """One problem of one submission: graded, or why not."""

    problem: Problem
    status: str                  # graded | not submitted | unreadable | error
    score: Fraction
    max_score: Fraction
    file: str | None = None      # the graded file, relative to the submission folder
    output: str = ""             # the step table, or the reason at length
    message: str = ""            # one line

    @property
    def name(self) -> str:
        return f"{self.problem.title} [{self.problem.id}]"


@dataclass
class FolderGrade:
    """Every problem of one submission folder, and notes on the files not graded."""

    problems: list[ProblemGrade]
    notes: list[str] = field(default_factory=list)

    @property
    def score(self) -> Fraction:
        return sum((p.score for p in self.problems), Fraction(0))

    @property
    def max_score(self) -> Fraction:
        return sum((p.max_score for p in self.problems), Fraction(0))


def load_bank(paths: str | Path | Sequence[str | Path]) -> list[Problem]:
    """The problems under ``paths``; any bad problem file is a `ProblemFileErrors`."""
    from grader.problem import load_problems

    if isinstance(paths, (str, Path)):
        paths = [paths]
    problems, issues = load_problems(paths)
    if issues:
        raise ProblemFileErrors(issues)
    if not problems:
        raise UsageError("no problem files (*.yaml) found", source=", ".join(map(str, paths)))
    return problems


def _walk(root: Path) -> Iterable[Path]:
    """Every file under ``root`` in a stable order, without following symbolic links."""
    for folder, dirs, files in os.walk(root, followlinks=False):
        dirs.sort()
        for name in sorted(files):
            yield Path(folder) / name
        for name in dirs:
            if os.path.islink(os.path.join(folder, name)):
                yield Path(folder) / name


def find_answers(folder: str | Path, problems: Mapping[str, Problem]
                 ) -> tuple[list[Any], dict[str, str], list[str]]:
    """The answer files in a submission folder: `grader.batch.Submission` objects (student
    ``""``), the reason for each one that could not be read (by its path), and one note per
    file that is not an answer."""
    from grader.answers import MAX_ANSWER_BYTES
    from grader.batch import ANSWER_SUFFIXES, Submission, match_problem

    root = Path(folder)
    if not root.is_dir():
        return [], {}, [f"there is no submission folder ({root})"]
    found: list[Any] = []
    unreadable: dict[str, str] = {}
    notes: list[str] = []
    for count, path in enumerate(_walk(root)):
        rel = path.relative_to(root).as_posix()
        if count >= MAX_FILES:
            notes.append(f"more than {MAX_FILES} files: the rest were not looked at")
            break
        if any(part.startswith(".") or part == "__MACOSX" for part in Path(rel).parts):
            continue
        if path.is_symlink():
            notes.append(f"{rel}: ignored (a symbolic link)")
            continue
        suffix = path.suffix.lower()
        if suffix not in ANSWER_SUFFIXES:
            notes.append(f"{rel}: ignored (not an answer file; answers are "
                         f"<problem id>.csv, .json or .xlsx)")
            continue
        pid = match_problem(path.stem, problems)
        try:
            info = path.stat()
        except OSError as exc:
            if pid is not None:
                unreadable[rel] = f"{rel}: cannot be read: {exc.strerror or exc}"
                found.append(Submission("", pid, rel, data=b"", suffix=suffix))
            else:
                notes.append(f"{rel}: ignored (cannot be read)")
            continue
        if pid is None and suffix == ".json" and info.st_size <= MAX_ANSWER_BYTES:
            bundled = _answers_file(path, rel, problems, info.st_mtime, notes)
            if bundled is not None:
                found.extend(bundled)
                continue
        if pid is None:
            notes.append(f"{rel}: ignored (no problem with the id {path.stem!r})")
            continue
        data = b""
        if not stat.S_ISREG(info.st_mode):
            unreadable[rel] = f"{rel}: not a regular file"
        elif info.st_size > MAX_ANSWER_BYTES:
            unreadable[rel] = (f"{rel}: the file is too large ({info.st_size:,} bytes; "
                               f"at most {MAX_ANSWER_BYTES:,})")
        else:
            try:
                data = path.read_bytes()
            except OSError as exc:
                unreadable[rel] = f"{rel}: cannot be read: {exc.strerror or exc}"
        found.append(Submission("", pid, rel, data=data, suffix=suffix, mtime=info.st_mtime))
    return found, unreadable, notes


def _answers_file(path: Path, rel: str, problems: Mapping[str, Problem], mtime: float,
                  notes: list[str]) -> list[Any] | None:
    """A JSON file holding several answers, ``{"answers": {"<problem id>": {...}}}``."""
    from grader.batch import Submission, match_problem

    try:
        doc = json.loads(path.read_bytes().decode("utf-8-sig"), parse_float=Fraction)
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):
        return None
    if not isinstance(doc, dict) or not isinstance(doc.get("answers"), dict):
        return None
    found = []
    for key, answer in doc["answers"].items():
        pid = match_problem(str(key), problems)
        if pid is None:
            notes.append(f"{rel}#{key}: ignored (no problem with the id {str(key)!r})")
            continue
        found.append(Submission("", pid, f"{rel}#{key}", doc=answer, suffix=".json",
                                mtime=mtime))
    return found


def _clip(text: str, limit: int = MAX_OUTPUT) -> str:
    if len(text) <= limit:
        return text
    return text[:limit].rstrip() + "\n… (output shortened)\n"


def _one_line(text: str, limit: int = 300) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit - 1] + "…"


def grade_answers(problems: Sequence[Problem], folder: str | Path, *,
                  log: Callable[[str], Any] | None = None) -> FolderGrade:
    """Grade every problem against the submission folder: one `ProblemGrade` per problem,
    in the problems' order. An exception while grading one answer is caught and becomes that
    problem's ``error`` (its traceback goes to ``log``)."""
    from grader.batch import choose, grade_submission
    from grader.report import render_terminal

    by_id = {p.id: p for p in problems}
    subs, unreadable, notes = find_answers(folder, by_id)
    chosen, duplicates = choose(subs)
    notes += [f"{d.path}: ignored ({d.reason})" for d in duplicates]
    grades = []
    for p in problems:
        marks = Fraction(p.marks)
        sub = chosen.get(("", p.id))
        if sub is None:
            grades.append(ProblemGrade(
                p, "not submitted", Fraction(0), marks, None,
                f"No answer file for this problem. Name your file {p.id}.csv "
                f"(or .json / .xlsx) so that the grader finds it.\n",
                "no answer file for this problem"))
            continue
        if sub.path in unreadable:
            reason = unreadable[sub.path]
            grades.append(ProblemGrade(p, "unreadable", Fraction(0), marks, sub.path,
                                       f"Could not read your file.\n{reason}\n",
                                       _one_line(reason)))
            continue
        try:
            outcome, result = grade_submission(p, sub)
            if result is None:
                reason = outcome.reason or "the file could not be read"
                grades.append(ProblemGrade(p, "unreadable", Fraction(0), marks, sub.path,
                                           f"Could not read your file.\n{reason}\n",
                                           _one_line(reason)))
                continue
            output = render_terminal(result, colour=False)
            mistake = result.first_mistake
            if result.score == result.max_score:
                message = "all correct"
            elif mistake is not None:
                step = result.steps[mistake]
                message = f"first mistake at row {step.row}" + \
                    (f": {step.message}" if step.message else "")
            else:
                message = "some parts are not right: see the table"
            grades.append(ProblemGrade(p, "graded", Fraction(result.score),
                                       Fraction(result.max_score), sub.path, _clip(output),
                                       _one_line(message)))
        except Exception as exc:  # one broken answer must not stop the rest
            if log:
                log(f"error grading {sub.path} for {p.id}:\n{traceback.format_exc()}")
            grades.append(ProblemGrade(
                p, "error", Fraction(0), marks, sub.path,
                f"The grader failed on {sub.path} ({type(exc).__name__}: "
                f"{_one_line(str(exc), 200)}).\nThis is a fault of the grader, not of your "
                f"answer: please tell your instructor.\n",
                "the grader failed on this answer"))
    return FolderGrade(grades, notes)


def summary_lines(graded: FolderGrade) -> list[str]:
    """The totals per problem and the notes, as plain lines."""
    from grader.report import score_text

    lines = [f"Total: {score_text(graded.score)} / {score_text(graded.max_score)}"]
    for g in graded.problems:
        state = "" if g.status == "graded" else f" ({g.message})"
        lines.append(f"  {g.problem.id}: {score_text(g.score)} / {score_text(g.max_score)}"
                     f"{state}")
    if graded.notes:
        lines += ["", "Files not graded:"] + [f"  {n}" for n in graded.notes]
    return lines


# --- results.json ----------------------------------------------------------------------------

def _number(value: Fraction) -> int | float:
    from grader.reports import number

    return number(value)


def _visibility(value: str | None, fallback: str, log: Callable[[str], Any]) -> str:
    value = value if value is not None else os.environ.get(VISIBILITY_ENV) or fallback
    if value not in VISIBILITIES:
        log(f"unknown visibility {value!r}; using {fallback!r}")
        return fallback
    return value


def gradescope_results(graded: FolderGrade, *, visibility: str = "visible",
                       stdout_visibility: str = "hidden") -> dict[str, Any]:
    """The results.json document for one graded submission (note §5.2)."""
    tests = []
    for number, g in enumerate(graded.problems, start=1):
        tests.append({
            "name": g.name,
            "number": str(number),
            "score": _number(g.score),
            "max_score": _number(g.max_score),
            "status": "passed" if g.status == "graded" and g.score >= g.max_score
            else "failed",
            "output": g.output,
            "output_format": "text",
            "visibility": visibility,
            "extra_data": {"problem": g.problem.id, "file": g.file, "state": g.status},
        })
    return {
        "score": _number(sum((Fraction(t["score"]) for t in tests), Fraction(0))),
        "output": "\n".join(summary_lines(graded)) + "\n",
        "output_format": "text",
        "test_output_format": "text",
        "visibility": visibility,
        "stdout_visibility": stdout_visibility,
        "tests": tests,
        "extra_data": {"grader": f"cg-grader {__version__}",
                       "max_score": _number(graded.max_score)},
    }


def error_results(message: str, problems: Sequence[Problem] = (), *,
                  visibility: str = "visible", stdout_visibility: str = "hidden"
                  ) -> dict[str, Any]:
    """The results.json written when grading could not run: score 0 and the reason; one
    test per known problem, so the points out of which it counts stay the same."""
    text = (f"The autograder could not grade this submission: {message}\n"
            f"This is not a problem with your answers: please tell your instructor.\n")
    tests = [{"name": f"{p.title} [{p.id}]", "number": str(i), "score": 0,
              "max_score": _number(Fraction(p.marks)), "status": "failed",
              "output": "Not graded: the autograder failed (see the message above).\n",
              "visibility": visibility} for i, p in enumerate(problems, start=1)]
    return {"score": 0, "output": text, "output_format": "text", "visibility": visibility,
            "stdout_visibility": stdout_visibility, "tests": tests,
            "extra_data": {"grader": f"cg-grader {__version__}", "error": message}}


def _write_json(path: str | Path, doc: Mapping[str, Any]) -> None:
    from grader.files import write_atomic

    try:
        write_atomic(path, json.dumps(doc, indent=2, ensure_ascii=False) + "\n")
    except OSError as exc:
        raise GraderError(f"cannot write the results: {exc.strerror or exc}",
                          source=str(path)) from None


def run_gradescope(problems_path: str | Path | Sequence[str | Path] = PROBLEMS,
                   submission: str | Path = SUBMISSION, results: str | Path = RESULTS, *,
                   visibility: str | None = None, stdout_visibility: str = "hidden",
                   log: Callable[[str], Any] | None = None) -> dict[str, Any]:
    """Grade ``submission`` against the problems and write Gradescope's ``results.json``;
    return the document. Never raises for anything but an unwritable ``results`` file: a
    bad problem bank or a bug becomes a results.json with the error message.

    ``visibility`` (default: the environment's ``CG_GRADER_VISIBILITY``, else "visible") is
    every test's and the top level's; "after_published" hides the results until the grades
    are published. ``log`` receives notes for the instructor (Gradescope keeps stdout hidden).
    """
    say = log or (lambda text: print(text, file=sys.stdout))
    vis = _visibility(visibility, "visible", say)
    out_vis = _visibility(stdout_visibility, "hidden", say)
    problems: list[Problem] = []
    try:
        problems = load_bank(problems_path)
        graded = grade_answers(problems, submission, log=say)
        doc = gradescope_results(graded, visibility=vis, stdout_visibility=out_vis)
    except GraderError as exc:
        say(f"error: {exc}")
        doc = error_results(_one_line(str(exc), 500), problems, visibility=vis,
                            stdout_visibility=out_vis)
    except Exception as exc:  # a crash must still leave a results.json
        say(f"error: {traceback.format_exc()}")
        doc = error_results(f"internal error ({type(exc).__name__}: {_one_line(str(exc))})",
                            problems, visibility=vis, stdout_visibility=out_vis)
    _write_json(results, doc)
    return doc


# --- the autograder zip ----------------------------------------------------------------------

SETUP_SH = """\
#!/usr/bin/env bash
# Gradescope runs this once, as root, while it builds the autograder image (Ubuntu).
# It makes sure Python 3.10 or newer is there, then installs cg-grader from the bundled source.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

python_ok() {
    command -v "$1" >/dev/null 2>&1 &&
        "$1" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 10) else 1)'
}

PYTHON=python3
if ! python_ok python3 || ! python3 -m pip --version >/dev/null 2>&1; then
    apt-get update
    apt-get install -y python3 python3-pip python3-venv
fi
if ! python_ok python3; then
    # older images (Ubuntu 18.04, 20.04) have a Python older than 3.10
    apt-get install -y software-properties-common
    add-apt-repository -y ppa:deadsnakes/ppa
    apt-get update
    apt-get install -y python3.11 python3.11-venv
    python3.11 -m ensurepip --upgrade || true
    PYTHON=python3.11
fi

if [ "$PYTHON" = python3 ] && command -v pip3 >/dev/null 2>&1; then
    pip3 install /autograder/source/cg-grader ||
        pip3 install --break-system-packages /autograder/source/cg-grader
else
    "$PYTHON" -m pip install /autograder/source/cg-grader ||
        "$PYTHON" -m pip install --break-system-packages /autograder/source/cg-grader
fi
"$PYTHON" -c 'import grader, sys; print("cg-grader", grader.__version__, "on", sys.version)'
"""

RUN_AUTOGRADER = """\
#!/usr/bin/env bash
# Gradescope runs this for every submission, as root, in /autograder.
# cg-grader writes /autograder/results/results.json itself, whatever happens; should it not
# start at all, a results.json that says so is written here.
cd /autograder
mkdir -p /autograder/results
{env}ARGS=(gradescope --problems /autograder/source/problems --submission /autograder/submission \\
      --results /autograder/results/results.json)
if command -v grader >/dev/null 2>&1; then
    grader "${{ARGS[@]}}" || echo "grader exited with status $?"
else
    python3 -m grader "${{ARGS[@]}}" || echo "grader exited with status $?"
fi
if [ ! -s /autograder/results/results.json ]; then
    cat > /autograder/results/results.json <<'EOF'
{fallback}
EOF
fi
"""

FALLBACK = {"score": 0, "output": "The autograder could not start (cg-grader is not installed "
            "or failed to run). This is not a problem with your answers: please tell your "
            "instructor.", "visibility": "visible", "stdout_visibility": "visible", "tests": []}

PACKAGE_FILES = ("pyproject.toml", "README.md", "LICENSE", "LICENSE.txt", "setup.cfg")
PACKAGE_TREES = ("grader", "reference", "problems")


def run_autograder_script(visibility: str = "visible") -> str:
    """The ``run_autograder`` script: calls ``grader gradescope`` with the default paths."""
    if visibility not in VISIBILITIES:
        raise UsageError(f"visibility must be one of {', '.join(VISIBILITIES)}, "
                         f"not {visibility!r}")
    env = "" if visibility == "visible" else f"export {VISIBILITY_ENV}={visibility}\n"
    return RUN_AUTOGRADER.format(env=env, fallback=json.dumps(FALLBACK))


def package_root(package_source: str | Path | None = None) -> Path:
    """The folder holding this package's source (``pyproject.toml``, ``grader/``, ...)."""
    import grader

    root = Path(package_source) if package_source is not None else \
        Path(grader.__file__).resolve().parent.parent
    missing = [name for name in ("pyproject.toml", *PACKAGE_TREES)
               if not (root / name).exists()]
    if missing:
        raise UsageError(f"not the cg-grader source folder (no {', '.join(missing)}); "
                         f"build the bundle from a checkout of cg-grader", source=str(root))
    return root


def _skip(rel: Path) -> bool:
    return any(part.startswith(".") or part == "__pycache__" or part.endswith(".egg-info")
               for part in rel.parts) or rel.suffix in (".pyc", ".pyo", ".tmp")


def _package_entries(root: Path) -> dict[str, Path]:
    entries: dict[str, Path] = {}
    for name in PACKAGE_FILES:
        if (root / name).is_file():
            entries[f"source/cg-grader/{name}"] = root / name
    for tree in PACKAGE_TREES:
        for path in sorted((root / tree).rglob("*")):
            rel = path.relative_to(root)
            if path.is_symlink() or not path.is_file() or _skip(rel):
                continue
            entries[f"source/cg-grader/{rel.as_posix()}"] = path
    return entries


def _problem_entries(problems_paths: Sequence[str | Path]) -> dict[str, Path]:
    from grader.problem import PROBLEM_SUFFIXES

    load_bank(problems_paths)            # a bundle with a bad problem file is refused
    entries: dict[str, Path] = {}
    for raw in problems_paths:
        base = Path(raw)
        files = sorted(p for p in base.rglob("*") if p.suffix in PROBLEM_SUFFIXES and
                       p.is_file()) if base.is_dir() else [base]
        for path in files:
            rel = path.relative_to(base).as_posix() if base.is_dir() else path.name
            arcname = f"source/problems/{rel}"
            if arcname in entries and entries[arcname].resolve() != path.resolve():
                raise UsageError(f"two problem files would both be {rel} in the bundle: "
                                 f"{entries[arcname]} and {path}")
            entries[arcname] = path
    return entries


def _info(name: str, mode: int) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, date_time=TIMESTAMP)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.create_system = 3                      # Unix, so that the modes below count
    info.external_attr = (stat.S_IFREG | mode) << 16
    return info


def build_bundle(problems_paths: str | Path | Sequence[str | Path], out_zip: str | Path, *,
                 package_source: str | Path | None = None,
                 visibility: str = "visible") -> Path:
    """Write the Gradescope autograder zip to ``out_zip`` and return its path.

    At its root: ``setup.sh`` (installs Python if need be, then
    ``pip3 install /autograder/source/cg-grader``) and ``run_autograder`` (mode 755, calls
    ``grader gradescope`` with the default paths); under ``source/cg-grader/`` the package's
    source (``pyproject.toml``, ``grader/``, ``reference/``, ``problems/``); under
    ``source/problems/`` the problem files to grade against (checked first: a bad one is a
    `ProblemFileErrors`). Entries are sorted and time-stamped 1980-01-01, so the same inputs
    give the same bytes.
    """
    if isinstance(problems_paths, (str, Path)):
        problems_paths = [problems_paths]
    texts = {"setup.sh": SETUP_SH, "run_autograder": run_autograder_script(visibility)}
    files = {**_package_entries(package_root(package_source)),
             **_problem_entries(problems_paths)}
    out = Path(out_zip)
    out.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as bundle:
        for name in sorted({*texts, *files}):
            if name in texts:
                bundle.writestr(_info(name, 0o755), texts[name].encode("utf-8"))
            else:
                bundle.writestr(_info(name, 0o644), files[name].read_bytes())
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(buffer.getvalue())
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out


__all__ = ["FolderGrade", "ProblemGrade", "build_bundle", "error_results", "find_answers",
           "grade_answers", "gradescope_results", "load_bank", "package_root",
           "run_autograder_script", "run_gradescope", "summary_lines"]
