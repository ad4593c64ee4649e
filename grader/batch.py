"""Grade a whole class: find every submission, grade it, and account for every file.

Input (SPEC.md, "Batch input"): a folder with one sub-folder per student holding
``<problem-id>.csv|json|xlsx``, or one ``<student>.json`` per student of the form
``{"student": ..., "answers": {"<problem-id>": {...}}}``, or a zip of either. Every roster
student and every file appears in the outcome, graded or with the reason it was not:
``unreadable``, ``unmatched`` (no such problem or student), ``ignored`` (with why).

Two files for the same student and problem: the most recently modified is graded (then
the one whose name sorts last); the other is ``ignored`` and says which one won.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader.errors import AnswerError, GraderError, UsageError
from grader.problem import Problem

ANSWER_SUFFIXES = (".csv", ".tsv", ".txt", ".json", ".xlsx", ".xlsm")
ROSTER_COLUMNS = ("id", "name", "email", "section", "sis_id", "login_id")


@dataclass(frozen=True)
class FileRecord:
    """What became of one input file (``results.json`` "files")."""

    path: str
    student: str | None
    problem: str | None
    status: str          # graded | unreadable | unmatched | ignored
    reason: str = ""


@dataclass(frozen=True)
class Submission:
    """One answer to grade: a file's bytes, or one answer of a student's JSON file."""

    student: str
    problem: str
    path: str
    data: bytes | None = None
    doc: Any = None
    suffix: str = ".csv"
    mtime: float = 0.0


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""
    email: str = ""
    section: str = ""
    sis_id: str = ""
    login_id: str = ""
    extra: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class ProblemOutcome:
    """One student's result on one problem: the ``check --json`` object, or why not."""

    problem: str
    doc: Mapping[str, Any] | None        # the graded result document
    status: str = "graded"               # graded | unreadable | not submitted
    reason: str = ""
    score: Fraction = Fraction(0)
    max_score: Fraction = Fraction(0)
    cells: tuple[tuple[int, str], ...] = ()   # (reference row, field) marked wrong
    codes: tuple[str, ...] = ()
    messages: tuple[str, ...] = ()          # each diagnosis's message, as ``codes``
    doc_json: str = ""  # ``doc`` as JSON text: made in the worker, spliced into results.json

    def document(self) -> Mapping[str, Any] | None:
        if self.doc is not None:
            return self.doc
        return json.loads(self.doc_json) if self.doc_json else None


@dataclass(frozen=True)
class StudentOutcome:
    student: Student
    problems: Mapping[str, ProblemOutcome]
    total: Fraction
    max_total: Fraction
    status: str                          # graded | partial | no submission
    report: str = ""                     # the student's HTML report
    report_name: str = ""                # its file name under students/


@dataclass(frozen=True)
class ClassResult:
    problems: tuple[Problem, ...]
    students: tuple[StudentOutcome, ...]
    files: tuple[FileRecord, ...]
    source: str = ""


# --- finding the submissions -----------------------------------------------------------------

def match_problem(stem: str, problems: Mapping[str, Problem]) -> str | None:
    """The problem a file's name means: its id exactly, in any case, or an id it starts
    (``u1-q13b.csv`` for ``u1-q13b-bresenham-20-10-30-18``) when only one id does."""
    if stem in problems:
        return stem
    lowered = {pid.casefold(): pid for pid in problems}
    if stem.casefold() in lowered:
        return lowered[stem.casefold()]
    key = stem.casefold()
    starts = [pid for low, pid in lowered.items() if low.startswith(key + "-")]
    return starts[0] if len(starts) == 1 else None


def discover(root: Path, problems: Mapping[str, Problem],
             display: Callable[[Path], str] | None = None
             ) -> tuple[list[Submission], list[FileRecord]]:
    """Every answer under ``root``, and a record of every file that is not one."""
    show = display or (lambda p: p.relative_to(root).as_posix())
    found: list[Submission] = []
    records: list[FileRecord] = []
    for path in sorted(root.rglob("*")):
        if path.is_dir() and not path.is_symlink():
            continue
        rel = path.relative_to(root)
        name = show(path)
        if path.is_symlink():
            records.append(FileRecord(name, None, None, "ignored",
                                      "a symbolic link (not followed)"))
            continue
        if any(part.startswith(".") or part == "__MACOSX" for part in rel.parts):
            records.append(FileRecord(name, None, None, "ignored", "a hidden or system file"))
            continue
        if len(rel.parts) == 1:
            if path.suffix.lower() == ".json":
                found_here, recs = _student_json(path, name, problems)
                found.extend(found_here)
                records.extend(recs)
            else:
                records.append(FileRecord(name, None, None, "ignored",
                                          "not in a student's folder and not a student's "
                                          "JSON file"))
            continue
        student = rel.parts[0]
        if path.suffix.lower() not in ANSWER_SUFFIXES:
            records.append(FileRecord(name, student, None, "ignored",
                                      f"not an answer file ({path.suffix or 'no suffix'})"))
            continue
        problem = match_problem(path.stem, problems)
        if problem is None:
            records.append(FileRecord(name, student, None, "unmatched",
                                      f"no problem with the id {path.stem!r}"))
            continue
        try:
            data = path.read_bytes()
            mtime = path.stat().st_mtime
        except OSError as exc:
            records.append(FileRecord(name, student, problem, "unreadable",
                                      f"cannot be read: {exc.strerror or exc}"))
            continue
        found.append(Submission(student, problem, name, data=data, suffix=path.suffix.lower(),
                                mtime=mtime))
    return found, records


def _student_json(path: Path, name: str, problems: Mapping[str, Problem]
                  ) -> tuple[list[Submission], list[FileRecord]]:
    try:
        doc = json.loads(path.read_bytes().decode("utf-8-sig"), parse_float=Fraction)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        return [], [FileRecord(name, path.stem, None, "unreadable",
                               f"not a student's JSON file: {exc}")]
    if not isinstance(doc, dict) or not isinstance(doc.get("answers"), dict):
        return [], [FileRecord(name, path.stem, None, "unreadable",
                               'a student\'s JSON file is {"student": ..., "answers": {...}}')]
    student = doc.get("student", path.stem)
    if not isinstance(student, (str, int)) or isinstance(student, bool) or str(student) == "":
        return [], [FileRecord(name, path.stem, None, "unreadable",
                               "its \"student\" is not an id")]
    student = str(student)
    found, records = [], []
    for key, answer in doc["answers"].items():
        problem = match_problem(str(key), problems)
        where = f"{name}#{key}"
        if problem is None:
            records.append(FileRecord(where, student, None, "unmatched",
                                      f"no problem with the id {key!r}"))
            continue
        found.append(Submission(student, problem, where, doc=answer, suffix=".json",
                                mtime=path.stat().st_mtime))
    return found, records


def choose(submissions: Sequence[Submission]) -> tuple[dict[tuple[str, str], Submission],
                                                       list[FileRecord]]:
    """One submission per (student, problem): the newest, then the last by name."""
    chosen: dict[tuple[str, str], Submission] = {}
    for sub in sorted(submissions, key=lambda s: (s.mtime, s.path)):
        chosen[(sub.student, sub.problem)] = sub
    records = [FileRecord(s.path, s.student, s.problem, "ignored",
                          f"another file for the same problem was graded: "
                          f"{chosen[(s.student, s.problem)].path}")
               for s in submissions if chosen[(s.student, s.problem)] is not s]
    return chosen, records


def read_roster(path: str | Path) -> list[Student]:
    """A roster CSV: an ``id`` column, optional name, email, section, sis_id, login_id."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        raise UsageError(f"cannot read the roster: {exc.strerror or exc}", source=str(path)) \
            from None
    except UnicodeDecodeError:
        raise UsageError("the roster is not UTF-8 text", source=str(path)) from None
    reader = csv.DictReader(io.StringIO(text))
    headings = {h.strip().lower(): h for h in (reader.fieldnames or [])}
    if "id" not in headings:
        raise UsageError("the roster has no 'id' column", source=str(path), line=1)
    students, seen = [], {}
    for line, row in enumerate(reader, start=2):
        values = {k: (row.get(h) or "").strip() for k, h in headings.items()}
        sid = values.get("id", "")
        if not sid:
            continue
        if sid in seen:
            raise UsageError(f"student id {sid!r} is on the roster twice (line {seen[sid]})",
                             source=str(path), line=line)
        seen[sid] = line
        extra = {k: v for k, v in values.items() if k not in ROSTER_COLUMNS}
        students.append(Student(sid, *(values.get(c, "") for c in ROSTER_COLUMNS[1:]),
                                extra=extra))
    return students


# --- grading ---------------------------------------------------------------------------------

_PROBLEMS: dict[str, Problem] = {}


def _init_worker(problems: dict[str, Problem]) -> None:
    global _PROBLEMS
    _PROBLEMS = problems


def grade_submission(problem: Problem, sub: Submission) -> tuple[ProblemOutcome, Any]:
    """Grade one submission; an unreadable one becomes an outcome with its reason."""
    from grader.answers import answer_from_bytes, answer_from_document
    from grader.grade import grade
    from grader.report import result_document

    try:
        if sub.doc is not None:
            answer = answer_from_document(sub.doc, source=sub.path, problem=problem)
        else:
            answer = answer_from_bytes(sub.data or b"", source=sub.path, problem=problem,
                                       suffix=sub.suffix)
    except AnswerError as exc:
        return ProblemOutcome(problem.id, None, "unreadable", str(exc),
                              max_score=Fraction(problem.marks)), None
    try:
        result = grade(problem, answer)
    except Exception as exc:  # a bug must cost one answer, not the class's batch
        if os.environ.get("GRADER_DEBUG"):
            raise
        return ProblemOutcome(problem.id, None, "unreadable",
                              f"{sub.path}: could not be graded (internal error "
                              f"{type(exc).__name__}: {exc}; please report it)",
                              max_score=Fraction(problem.marks)), None
    cells = tuple(sorted({(s.reference, name) for s in result.steps if s.reference is not None
                          for name, v in s.fields.items()
                          if name not in ("k", "region") and not v.ok}))
    doc_json = json.dumps(result_document(result), ensure_ascii=False, separators=(",", ":"))
    outcome = ProblemOutcome(problem.id, None, "graded", "", result.score, result.max_score,
                             cells, tuple(d.code for d in result.diagnoses),
                             tuple(d.message for d in result.diagnoses), doc_json)
    return outcome, result


def _grade_student(task: tuple[Student, list[Submission], bool]) -> StudentOutcome:
    from grader.files import safe_filename

    student, subs, with_report = task
    problems = _PROBLEMS
    outcomes: dict[str, ProblemOutcome] = {}
    results = []
    for sub in sorted(subs, key=lambda s: s.problem):
        outcome, result = grade_submission(problems[sub.problem], sub)
        outcomes[sub.problem] = outcome
        if result is not None:
            results.append(result)
    for pid, problem in problems.items():
        outcomes.setdefault(pid, ProblemOutcome(pid, None, "not submitted",
                                                max_score=Fraction(problem.marks)))
    ordered = {pid: outcomes[pid] for pid in problems}
    total = sum((o.score for o in ordered.values()), Fraction(0))
    max_total = sum((Fraction(p.marks) for p in problems.values()), Fraction(0))
    graded = [o for o in ordered.values() if o.status == "graded"]
    status = ("no submission" if not graded else
              "graded" if len(graded) == len(ordered) else "partial")
    report = ""
    if with_report:
        from grader.reports import student_page  # rendered here, in the worker

        report = student_page(student, list(problems.values()), ordered, results, total,
                              max_total, status)
    return StudentOutcome(student, ordered, total, max_total, status, report,
                          safe_filename(student.id) + ".html")


def grade_class(problems: Sequence[Problem], submissions: Sequence[Submission],
                records: Sequence[FileRecord] = (), *, roster: Sequence[Student] | None = None,
                jobs: int | None = None, reports: bool = True,
                progress: Callable[[int, int], None] | None = None,
                source: str = "") -> ClassResult:
    """Grade every chosen submission, in parallel over ``jobs`` processes."""
    by_id = {p.id: p for p in problems}
    chosen, duplicates = choose(submissions)
    files = list(records) + duplicates
    roster_ids = {s.id: s for s in roster} if roster is not None else None
    per_student: dict[str, list[Submission]] = {}
    for (student, _), sub in sorted(chosen.items()):
        if roster_ids is not None and student not in roster_ids:
            files.append(FileRecord(sub.path, student, sub.problem, "unmatched",
                                    f"student {student!r} is not on the roster"))
            continue
        per_student.setdefault(student, []).append(sub)
        files.append(FileRecord(sub.path, student, sub.problem, "graded"))
    students = list(roster) if roster is not None else [Student(s) for s in per_student]
    students.sort(key=lambda s: s.id)
    tasks = [(s, per_student.get(s.id, []), reports) for s in students]
    outcomes = list(_run(tasks, by_id, jobs, progress))
    # a file that could not be read is "unreadable", whatever it was chosen for
    unreadable = {(o.student.id, pid): p.reason for o in outcomes
                  for pid, p in o.problems.items() if p.status == "unreadable"}
    files = [FileRecord(f.path, f.student, f.problem, "unreadable",
                        unreadable[(f.student, f.problem)])
             if f.status == "graded" and (f.student, f.problem) in unreadable else f
             for f in files]
    files.sort(key=lambda f: (f.path, f.status))
    return ClassResult(tuple(problems), tuple(outcomes), tuple(files), source)


def _run(tasks: list, problems: dict[str, Problem], jobs: int | None,
         progress: Callable[[int, int], None] | None) -> Iterable[StudentOutcome]:
    total = len(tasks)
    jobs = max(1, min(jobs or os.cpu_count() or 1, total or 1))
    if jobs == 1:
        _init_worker(problems)
        for done, task in enumerate(tasks, start=1):
            yield _grade_student(task)
            if progress:
                progress(done, total)
        return
    import multiprocessing

    context = multiprocessing.get_context("fork" if "fork" in
                                          multiprocessing.get_all_start_methods() else "spawn")
    with context.Pool(jobs, initializer=_init_worker, initargs=(problems,)) as pool:
        chunk = max(1, min(32, total // (jobs * 8) or 1))
        for done, outcome in enumerate(pool.imap(_grade_student, tasks, chunksize=chunk),
                                       start=1):
            yield outcome
            if progress:
                progress(done, total)


# --- the whole job ---------------------------------------------------------------------------

def grade_folder(problem_paths: Sequence[str | Path], submissions: str | Path, *,
                 roster: str | Path | None = None, jobs: int | None = None,
                 reports: bool = True,
                 progress: Callable[[int, int], None] | None = None) -> ClassResult:
    """Load the problems, read ``submissions`` (a folder or a zip), grade the class."""
    import tempfile

    from grader.errors import ProblemFileErrors
    from grader.problem import load_problems

    problems, issues = load_problems(problem_paths)
    if issues:
        raise ProblemFileErrors(issues)
    if not problems:
        raise UsageError("no problems to grade", source=" ".join(map(str, problem_paths)))
    by_id = {p.id: p for p in problems}
    source = Path(submissions)
    students = read_roster(roster) if roster is not None else None
    if source.is_file() and source.suffix.lower() == ".zip":
        from grader.archive import extract
        from grader.lms.downloads import mark_late, read_download

        with tempfile.TemporaryDirectory(prefix="grader-") as tmp:
            refused = extract(source, tmp)
            # a Canvas or Moodle download: ids, names and the late flag from its naming
            download = read_download(source, Path(tmp), by_id, refused, students)
            if download is None:
                found, records = discover(Path(tmp), by_id)
                records += [FileRecord(r.name, None, None, "ignored", f"refused: {r.reason}")
                            for r in refused]
            else:
                found, records, students = download
            result = grade_class(problems, found, records, roster=students, jobs=jobs,
                                 reports=reports, progress=progress, source=str(source))
            return result if download is None else mark_late(result)
    if not source.is_dir():
        raise UsageError("no such folder or zip file", source=str(source))
    found, records = discover(source, by_id)
    return grade_class(problems, found, records, roster=students, jobs=jobs, reports=reports,
                       progress=progress, source=str(source))


__all__ = ["ClassResult", "FileRecord", "GraderError", "ProblemOutcome", "Student",
           "StudentOutcome", "Submission", "choose", "discover", "grade_class", "grade_folder",
           "match_problem", "read_roster"]
