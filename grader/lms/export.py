"""``grader export``: a class's ``results.json`` as the grade file an LMS imports
(``research/lms-formats.md`` §0, §1, §3.1, §4, §8).

Every writer: UTF-8 (a BOM only with ``bom=True``), ``,`` delimiters, ``\\r\\n`` line ends,
``.`` decimals with at most 2 places and no thousands separator, every text cell that
starts with ``= + - @`` neutralised (`grader.files.csv_safe`; numbers, Canvas's numeric
cells such as ``8,50`` and a lone ``-`` are kept), the same bytes for the same input. The
grade is the student's total (or one problem's score, ``problem=``), rescaled to
``scale_to`` points when given. Students without a submission get no grade.

* **canvas**, with ``gradebook`` (the instructor's "Export Entire Gradebook" CSV: a BOM,
  ``;`` or tab delimiters and UTF-16 are read): every row is kept (the header, a
  ``Muted`` / ``Manual Posting`` row, ``    Points Possible``, every student, the Test
  Student), every column too, each cell as exported except the ``column`` to fill (matched
  exactly, by its ``(<id>)`` suffix, or by its title when only one column has it). Canvas
  ignores the columns whose cells did not change, so the other assignment and the total
  columns are kept as they were (``keep_other_columns=False`` writes only the identity
  columns and ``column``: safer when the export is old, as Canvas would take its stale
  cells for changes). Rows are matched in Canvas's order: ``ID`` with the student id, then
  ``SIS User ID`` with ``sis_id``, then ``SIS Login ID`` with ``login_id``; never by name.
  A cell of a student without a submission keeps what Canvas exported (blank in a fresh
  column), so an existing grade is never cleared; an ``EX`` (excused) or ``N/A`` (not
  assigned) cell is kept too, with a warning.
* **canvas** without a gradebook: ``Student,ID,SIS User ID,SIS Login ID,Section,<column>``
  (``column`` is ``"<title> (<assignment id>)"``), a ``    Points Possible`` row, one row
  per student with a grade, from the roster fields in ``results.json`` (the student id is
  the Canvas user id).
* **moodle**: ``<identifier>,<item> (Real),<item> (Feedback)`` with the identifier
  ``Email address`` (email), ``Username`` (login_id) or ``ID number`` (sis_id, else the
  student id), headers that Moodle's import maps by itself; ``column`` is the grade item's
  name as Moodle shows it (``Assignment: Lab 3 - Bresenham``). A student without the
  identifier is left out with a warning (Moodle would give the row to the previous student).
* **blackboard**: ``"Username","<column>"``, every field quoted, ``column`` is
  ``"<title> |<column id>"``; the username is ``login_id``, else the student id.
"""

from __future__ import annotations

import csv
import io
import json
import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any, Literal

from grader.batch import Student
from grader.errors import UsageError
from grader.files import csv_safe, write_atomic
from grader.report import score_text

Target = Literal["canvas", "moodle", "blackboard"]
MoodleId = Literal["email", "username", "idnumber"]
TARGETS: tuple[str, ...] = ("canvas", "moodle", "blackboard")
MOODLE_IDS: Mapping[str, str] = {"email": "Email address", "username": "Username",
                                 "idnumber": "ID number"}
MAX_GRADEBOOK_BYTES = 64 * 2**20
MOODLE_GRADEPOINTMAX = 100          # $CFG->gradepointmax's default (§3.1)

# Canvas's importer (§1.2): a header that contains one of these is not an assignment
CANVAS_TOTALS = ("Current Score", "Current Points", "Current Grade", "Final Score",
                 "Final Points", "Final Grade", "Override Score", "Override Grade",
                 "Override Status")
TITLE_ID = re.compile(r"\A(?P<title>.*)\s\((?P<id>\d+)\)\Z", re.S)   # Assignment.title_and_id
HIDDEN_CELL = re.compile(r"^\s*(Muted|Manual Posting.*)?\s*$", re.I | re.S)
READ_ONLY = re.compile(r"read\s+only")
CANVAS_NUMBER = re.compile(r"-?[0-9.,]+%?")                       # decimal_comma_to_period
BLACKBOARD_ID = re.compile(r"\|\s*\d+\s*\Z")
POINTS_LABEL = "    Points Possible"


@dataclass(frozen=True)
class _Grade:
    """One student's entry of ``results.json``, reduced to what an export needs."""

    student: str
    name: str
    email: str
    section: str
    sis_id: str
    login_id: str
    points: str | None         # the grade as written, None: no submission
    feedback: str


# --- cells ---------------------------------------------------------------------------------------

def cell(value: object) -> str:
    """A CSV cell no spreadsheet runs as a formula (`csv_safe`), keeping Canvas's numeric
    cells (``8,50``, ``-1.5``, ``85%``) and a lone ``-`` (Canvas's and Moodle's "no grade").

    >>> cell("=HYPERLINK(1)"), cell("-"), cell("8,50"), cell("-2"), cell("@x")
    ("'=HYPERLINK(1)", '-', '8,50', '-2', "'@x")
    """
    text = "" if value is None else str(value)
    if text == "-" or CANVAS_NUMBER.fullmatch(text):
        return text
    return csv_safe(text)


def points_text(value: Fraction) -> str:
    """Points as every LMS reads them: ``.`` decimal, at most 2 places, no separators.

    >>> points_text(Fraction(17, 2)), points_text(Fraction(10, 3)), points_text(Fraction(10))
    ('8.5', '3.33', '10')
    """
    return score_text(value)


def _fraction(value: Any, what: str, source: str) -> Fraction:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise UsageError(f"{what} is not a number: {value!r}", source=source)
    try:
        return Fraction(str(value)) if isinstance(value, float) else Fraction(value)
    except (ValueError, OverflowError):
        raise UsageError(f"{what} is not a finite number: {value!r}", source=source) from None


def _rows_text(rows: Iterable[Sequence[str]], *, quote_all: bool = False,
               bom: bool = False) -> bytes:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\r\n",
                        quoting=csv.QUOTE_ALL if quote_all else csv.QUOTE_MINIMAL)
    for row in rows:
        writer.writerow([cell(c) for c in row])
    return (("\ufeff" if bom else "") + out.getvalue()).encode("utf-8")


# --- results.json --------------------------------------------------------------------------------

def read_results(path: str | Path) -> dict[str, Any]:
    """The ``results.json`` of a ``grader grade`` run: ``path`` is its folder or the file."""
    path = Path(path)
    file = path / "results.json" if path.is_dir() else path
    try:
        doc = json.loads(file.read_bytes().decode("utf-8-sig"))
    except OSError as exc:
        raise UsageError(f"cannot read the results: {exc.strerror or exc}",
                         source=str(file)) from None
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise UsageError(f"not a results.json written by 'grader grade': {exc}",
                         source=str(file)) from None
    _check_results(doc, str(file))
    return doc


def _check_results(doc: Any, source: str) -> None:
    if not isinstance(doc, dict) or not isinstance(doc.get("students"), list) \
            or not isinstance(doc.get("problems"), list):
        raise UsageError('not a results.json written by \'grader grade\' (it has '
                         '"problems" and "students" lists)', source=source)
    for i, s in enumerate(doc["students"]):
        if not isinstance(s, dict) or not isinstance(s.get("student"), str) \
                or not isinstance(s.get("problems", {}), dict):
            raise UsageError(f"student #{i + 1} of the results has no \"student\" id",
                             source=source)


def _text(value: Any) -> str:
    return value.strip() if isinstance(value, str) else ""


def _summary(student: Mapping[str, Any], max_scores: Mapping[str, Fraction],
             source: str) -> str:
    """Feedback: the total, each problem's score, and its first diagnosis (else its first
    mistake)."""
    def short(text: Any) -> str:
        text = " ".join(str(text).split())
        return text if len(text) <= 160 else text[:157] + "..."

    total = _fraction(student.get("total", 0), "a total", source)
    most = _fraction(student.get("max_total", 0), "a max_total", source)
    parts = [f"Total {points_text(total)}/{points_text(most)}."]
    problems = student.get("problems", {})
    for pid in max_scores:
        doc = problems.get(pid)
        if not isinstance(doc, dict) or "score" not in doc:
            status = doc.get("status", "not submitted") if isinstance(doc, dict) else \
                "not submitted"
            parts.append(f"{pid}: {status}.")
            continue
        score = _fraction(doc["score"], f"the score of {pid}", source)
        text = f"{pid}: {points_text(score)}/{points_text(max_scores[pid])}"
        diagnoses = doc.get("diagnoses") or []
        first = doc.get("first_mistake")
        if diagnoses and isinstance(diagnoses[0], dict) and diagnoses[0].get("message"):
            text += f" ({short(diagnoses[0]['message'])})"
        elif isinstance(first, dict) and first.get("message"):
            where = f"row {first['row']}: " if first.get("row") is not None else ""
            text += f" ({where}{short(first['message'])})"
        parts.append(text + ".")
    return " ".join(parts)


def grades(results: Mapping[str, Any], *, problem: str | None = None,
           scale_to: float | None = None, roster: Sequence[Student] | None = None,
           source: str = "results.json") -> list[_Grade]:
    """Each student of ``results`` with the grade to export (None: no submission)."""
    _check_results(results, source)
    max_scores: dict[str, Fraction] = {}
    for p in results["problems"]:
        if isinstance(p, dict) and isinstance(p.get("id"), str):
            max_scores[p["id"]] = _fraction(p.get("max_score", 0), f"max_score of {p['id']}",
                                            source)
    if problem is not None and problem not in max_scores:
        raise UsageError(f"no problem {problem!r} in the results; they have: "
                         + ", ".join(repr(p) for p in max_scores), source=source)
    scale = None
    if scale_to is not None:
        try:
            scale = Fraction(str(scale_to))
        except ValueError:
            scale = None
        if scale is None or scale <= 0:
            raise UsageError(f"the points to scale to must be a positive number, not "
                             f"{scale_to!r}")
    extra = {s.id: s for s in roster or ()}
    out = []
    for s in results["students"]:
        sid = s["student"]
        known = extra.get(sid)

        def field(name: str, s: Mapping[str, Any] = s, known: Student | None = known) -> str:
            return _text(s.get(name)) or (_text(getattr(known, name)) if known else "")

        points: Fraction | None
        if problem is not None:
            doc = s.get("problems", {}).get(problem)
            points = _fraction(doc["score"], f"the score of {problem}", source) \
                if isinstance(doc, dict) and "score" in doc else None
            most = max_scores[problem]
        else:
            points = None if s.get("status") == "no submission" else \
                _fraction(s.get("total", 0), f"the total of {sid!r}", source)
            most = _fraction(s.get("max_total", 0), f"the max_total of {sid!r}", source)
        if points is not None and scale is not None:
            points = points * scale / most if most else Fraction(0)
        out.append(_Grade(sid, field("name"), field("email"), field("section"),
                          field("sis_id"), field("login_id"),
                          None if points is None else points_text(points),
                          _summary(s, max_scores, source)))
    return out


def max_points(results: Mapping[str, Any], *, problem: str | None = None,
               scale_to: float | None = None) -> str:
    """What the export is out of: ``scale_to``, one problem's marks, or the class total."""
    if scale_to is not None:
        return points_text(Fraction(str(scale_to)))
    total = Fraction(0)
    for p in results["problems"]:
        if problem is None or p.get("id") == problem:
            total += _fraction(p.get("max_score", 0), "a max_score", "results.json")
    return points_text(total)


# --- Canvas --------------------------------------------------------------------------------------

def decode_csv(data: bytes | str, source: str) -> str:
    """CSV text: UTF-16 by its BOM, else UTF-8 with or without a BOM."""
    if isinstance(data, str):
        return data[1:] if data.startswith("\ufeff") else data
    if len(data) > MAX_GRADEBOOK_BYTES:
        raise UsageError(f"the gradebook is larger than {MAX_GRADEBOOK_BYTES:,} bytes",
                         source=source)
    try:
        if data.startswith((b"\xff\xfe", b"\xfe\xff")):
            return data.decode("utf-16")
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise UsageError(f"the gradebook is not UTF-8 or UTF-16 text ({exc.reason} at byte "
                         f"{exc.start})", source=source) from None


def _parse(text: str, delimiter: str, source: str) -> list[list[str]]:
    try:
        return [row for row in csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
                if row]
    except csv.Error as exc:
        raise UsageError(f"the gradebook is not a readable CSV file: {exc}",
                         source=source) from None


@dataclass(frozen=True)
class CanvasGradebook:
    """A parsed Canvas gradebook export: its rows and where its columns are."""

    rows: list[list[str]]
    id_col: int
    sis_user_col: int | None
    sis_login_col: int | None
    section_col: int                        # the last identity column
    points_row: int | None                  # the "Points Possible" row

    @property
    def header(self) -> list[str]:
        return self.rows[0]

    def kind(self, i: int) -> str:
        """``identity``, ``total``, ``read only`` or ``assignment``."""
        if i <= self.section_col:
            return "identity"
        title = self.header[i]
        if any(word in title for word in CANVAS_TOTALS):
            return "total"
        if self.points_row is not None:
            row = self.rows[self.points_row]
            if i < len(row) and READ_ONLY.search(row[i]):
                return "read only"
        return "assignment"

    def is_student(self, r: int) -> bool:
        row = self.rows[r]
        if r == 0 or r == self.points_row or "Points Possible" in row[0]:
            return False
        return not all(HIDDEN_CELL.match(c) for c in row if c)


def _canvas_header(header: list[str]) -> tuple[int, int | None, int | None, int] | None:
    """Canvas's importer's header check (§1.2): (ID, SIS User ID, SIS Login ID, Section)
    columns, or None when Canvas would answer "Invalid header row"."""
    if len(header) > 3 and "Student" in header[0] and "ID" in header[1]:
        id_col = 1
    elif len(header) > 3 and "LastName" in header[0] and "FirstName" in header[1] \
            and "ID" in header[2]:
        id_col = 2
    else:
        return None
    i, sis_user, sis_login = id_col + 1, None, None

    def at(j: int, pattern: str) -> bool:
        return j < len(header) and re.search(pattern, header[j]) is not None

    if at(i, r"SIS\s+Login\s+ID"):
        sis_login, i = i, i + 1
    elif at(i, r"SIS\s+User\s+ID") and at(i + 1, r"SIS\s+Login\s+ID"):
        sis_user, sis_login, i = i, i + 1, i + 2
        if at(i, r"Integration ID"):
            i += 1
        if at(i, r"Root Account"):
            i += 1
    if not at(i, "Section"):
        return None
    return id_col, sis_user, sis_login, i


def read_canvas_gradebook(data: bytes | str, source: str = "gradebook") -> CanvasGradebook:
    """Parse a Canvas gradebook export; `UsageError` naming ``source`` when it is not one."""
    text = decode_csv(data, source)
    head = "\n".join(text.splitlines()[:3])
    best: tuple[int, str] | None = None
    for delimiter in (",", ";", "\t"):      # Canvas sniffs the first 3 lines (§0)
        rows = _parse(head, delimiter, source)
        if rows and _canvas_header(rows[0]) is not None:
            if best is None or len(rows[0]) > best[0]:
                best = (len(rows[0]), delimiter)
    if best is None:
        first = text.splitlines()[0][:120] if text.strip() else "(empty)"
        raise UsageError("not a Canvas gradebook export: its header must start with "
                         "'Student,ID' (or 'LastName,FirstName,ID'), then the SIS columns and "
                         f"'Section'; it starts {first!r}", source=source, line=1)
    rows = _parse(text, best[1], source)
    id_col, sis_user, sis_login, section = _canvas_header(rows[0]) or (1, None, None, 3)
    points = next((r for r, row in enumerate(rows) if r and "Points Possible" in row[0]), None)
    return CanvasGradebook(rows, id_col, sis_user, sis_login, section, points)


def find_column(book: CanvasGradebook, column: str, source: str = "gradebook") -> int:
    """The index of the assignment column ``column`` names: the header exactly, its
    ``(<id>)`` (``"Lab 3 (12345)"``, ``"12345"``, ``"(12345)"``), or its title when only
    one column has that title."""
    header = book.header
    others = range(book.section_col + 1, len(header))
    wanted = column.strip()
    hits = [i for i in others if header[i].strip() == wanted]
    if not hits:
        m = TITLE_ID.match(wanted) or re.fullmatch(r"\(?(?P<id>\d+)\)?", wanted)
        if m:
            hits = [i for i in others if (t := TITLE_ID.match(header[i].strip()))
                    and t["id"] == m["id"]]
    if not hits:
        hits = [i for i in others if (t := TITLE_ID.match(header[i].strip()))
                and t["title"].strip() == wanted]
    assignments = [header[i] for i in others if book.kind(i) == "assignment"]
    if len(hits) != 1:
        how = "no" if not hits else "more than one"
        raise UsageError(f"{how} column {column!r} in the gradebook; its assignment columns "
                         f"are: " + (", ".join(repr(a) for a in assignments) or "(none)"),
                         source=source)
    kind = book.kind(hits[0])
    if kind != "assignment":
        raise UsageError(f"column {header[hits[0]]!r} is a {kind} column, which Canvas does "
                         f"not import; its assignment columns are: "
                         + (", ".join(repr(a) for a in assignments) or "(none)"), source=source)
    return hits[0]


def canvas_filled(book: CanvasGradebook, target: int, graded: Sequence[_Grade], *,
                  keep_other_columns: bool = True,
                  warn: Callable[[str], None] = lambda message: None) -> list[list[str]]:
    """The gradebook's rows with ``target`` filled from ``graded``."""
    by_id = {g.student: g for g in graded}
    by_sis = {g.sis_id: g for g in graded if g.sis_id}
    by_login = {g.login_id: g for g in graded if g.login_id}
    width = len(book.header)
    used: set[str] = set()
    rows = []
    title = book.header[target]
    for r, source_row in enumerate(book.rows):
        row = source_row + [""] * (width - len(source_row))
        if book.is_student(r):
            g = by_id.get(row[book.id_col].strip())
            if g is None and book.sis_user_col is not None and row[book.sis_user_col].strip():
                g = by_sis.get(row[book.sis_user_col].strip())
            if g is None and book.sis_login_col is not None and row[book.sis_login_col].strip():
                g = by_login.get(row[book.sis_login_col].strip())
            if g is not None:
                used.add(g.student)
                now = row[target].strip()
                if g.points is None:
                    pass                    # no submission: Canvas's cell stays as it was
                elif now.upper() in ("EX", "N/A"):
                    what = "excused" if now.upper() == "EX" else "not assigned this assignment"
                    warn(f"student {g.student} is {what} in Canvas ({now}); their cell in "
                         f"{title!r} is left as it is")
                else:
                    row[target] = g.points
        if not keep_other_columns:
            row = row[:book.section_col + 1] + [row[target]]
        rows.append(row)
    for g in graded:
        if g.points is not None and g.student not in used:
            warn(f"student {g.student} is not in the gradebook; their grade {g.points} is not "
                 "exported")
    return rows


def canvas_minimal(graded: Sequence[_Grade], column: str, points_possible: str,
                   warn: Callable[[str], None] = lambda message: None) -> list[list[str]]:
    """The minimal import file of §1.3: identity columns, Points Possible, graded rows."""
    rows = [["Student", "ID", "SIS User ID", "SIS Login ID", "Section", column],
            [POINTS_LABEL, "", "", "", "", points_possible]]
    for g in graded:
        if g.points is None:
            continue
        if not g.student.isdigit():
            warn(f"student id {g.student!r} is not a Canvas user id; Canvas will match the row "
                 "by its SIS User ID or SIS Login ID, if any")
        rows.append([g.name, g.student, g.sis_id, g.login_id, g.section, g.points])
    return rows


def canvas_number(text: str) -> Fraction | None:
    """A cell as Canvas's importer reads a number: ``,`` or ``.`` before the last part is
    the decimal point (``8,50`` is 8.5; ``1,000`` is 1). None when it is not a number.

    >>> canvas_number("10.00"), canvas_number("8,50"), canvas_number("EX")
    (Fraction(10, 1), Fraction(17, 2), None)
    """
    text = text.strip()
    if not CANVAS_NUMBER.fullmatch(text) or text.endswith("%"):
        return None
    sign = -1 if text.startswith("-") else 1
    parts = re.split(r"[.,]", text.lstrip("-"))
    whole = "".join(parts[:-1]) if len(parts) > 1 else parts[0]
    frac = parts[-1] if len(parts) > 1 else ""
    if not (whole + frac).isdigit():
        return None
    return sign * (Fraction(int(whole or "0")) + (Fraction(int(frac), 10 ** len(frac))
                                                   if frac else 0))


def _check_canvas_title(column: str) -> None:
    for word in CANVAS_TOTALS:
        if word in column:
            raise UsageError(f"Canvas ignores a column whose name contains {word!r}: "
                             f"{column!r}; rename the assignment")


# --- Moodle and Blackboard -----------------------------------------------------------------------

def moodle_rows(graded: Sequence[_Grade], item: str, moodle_id: MoodleId,
                warn: Callable[[str], None] = lambda message: None) -> list[list[str]]:
    """Moodle's grade import (§3.1): identifier, ``<item> (Real)``, ``<item> (Feedback)``."""
    if moodle_id not in MOODLE_IDS:
        raise UsageError(f"the Moodle identifier is one of {', '.join(MOODLE_IDS)}, not "
                         f"{moodle_id!r}")
    item = re.sub(r"\s\((Real|Feedback)\)\Z", "", item.strip())
    rows = [[MOODLE_IDS[moodle_id], f"{item} (Real)", f"{item} (Feedback)"]]
    for g in graded:
        if g.points is None:
            continue
        ident = {"email": g.email, "username": g.login_id,
                 "idnumber": g.sis_id or g.student}[moodle_id]
        if not ident:
            warn(f"student {g.student} has no {MOODLE_IDS[moodle_id].lower()}; left out")
            continue
        if Fraction(g.points) > MOODLE_GRADEPOINTMAX:
            warn(f"student {g.student}'s grade {g.points} is above {MOODLE_GRADEPOINTMAX}, "
                 "Moodle's default gradepointmax: the import fails unless the site allows "
                 "unlimited grades")
        rows.append([ident, g.points, g.feedback])
    return rows


def blackboard_rows(graded: Sequence[_Grade], column: str) -> list[list[str]]:
    """Blackboard's Grade Center upload (§4): ``Username`` and ``<title> |<column id>``."""
    rows = [["Username", column.strip()]]
    rows += [[g.login_id or g.student, g.points] for g in graded if g.points is not None]
    return rows


# --- the command ---------------------------------------------------------------------------------

def export(results: Mapping[str, Any], to: Target, *, gradebook: bytes | str | None = None,
           column: str | None = None, gradebook_name: str = "gradebook",
           moodle_id: MoodleId = "email", problem: str | None = None,
           scale_to: float | None = None, keep_other_columns: bool = True,
           roster: Sequence[Student] | None = None, bom: bool = False,
           warn: Callable[[str], None] | None = None) -> bytes:
    """The grade file for ``to`` (``canvas``, ``moodle``, ``blackboard``) as bytes.

    ``results`` is the ``results.json`` document; ``gradebook`` the Canvas export's bytes
    or text (Canvas only); ``column`` the column to fill or to write; ``roster`` fills
    identity fields the results lack; ``warn`` receives one line per student that could not
    be exported as asked. Bad arguments raise `UsageError`.
    """
    say = warn or (lambda message: None)
    if to not in TARGETS:
        raise UsageError(f"--to is one of {', '.join(TARGETS)}, not {to!r}")
    graded = grades(results, problem=problem, scale_to=scale_to, roster=roster)
    if to == "canvas" and gradebook is not None:
        if column is None:
            raise UsageError("name the gradebook column to fill (--column 'Title (id)')")
        book = read_canvas_gradebook(gradebook, gradebook_name)
        target = find_column(book, column, gradebook_name)
        if book.points_row is not None:
            row = book.rows[book.points_row]
            possible = canvas_number(row[target]) if target < len(row) else None
            most = max_points(results, problem=problem, scale_to=scale_to)
            if possible is not None and possible != Fraction(most):
                say(f"{book.header[target]!r} is worth {points_text(possible)} points in "
                    f"Canvas and the grades are out of {most}; scale them with "
                    f"scale_to={points_text(possible)} if they should be")
        return _rows_text(canvas_filled(book, target, graded,
                                        keep_other_columns=keep_other_columns, warn=say),
                          bom=bom)
    if gradebook is not None:
        raise UsageError(f"--gradebook is read for --to canvas only, not --to {to}")
    if column is None or not column.strip():
        example = {"canvas": "'Lab 3: Bresenham (12345)'",
                   "moodle": "'Assignment: Lab 3 - Bresenham'",
                   "blackboard": "'Lab 3 [Total Pts: 10 Score] |1281892'"}[to]
        raise UsageError(f"name the {to} column to write (--column {example})")
    most = max_points(results, problem=problem, scale_to=scale_to)
    if to == "canvas":
        _check_canvas_title(column)
        if not TITLE_ID.match(column.strip()):
            say(f"column {column!r} has no '(<assignment id>)': Canvas will match it by its "
                "title or create a new assignment")
        return _rows_text(canvas_minimal(graded, column.strip(), most, say), bom=bom)
    if to == "moodle":
        return _rows_text(moodle_rows(graded, column, moodle_id, say), bom=bom)
    if not BLACKBOARD_ID.search(column):
        raise UsageError(f"a Blackboard column ends with its Column ID, e.g. 'Lab 3 |1281892' "
                         f"(without it Blackboard makes a new text column): {column!r}")
    return _rows_text(blackboard_rows(graded, column), quote_all=True, bom=bom)


def export_file(results_dir: str | Path, to: Target, out: str | Path, *,
                gradebook: str | Path | None = None, column: str | None = None,
                **options: Any) -> Path:
    """Read ``results_dir``'s ``results.json`` (and the gradebook file), write the export
    to ``out`` atomically, return ``out``. ``options`` are `export`'s."""
    results = read_results(results_dir)
    data = None
    if gradebook is not None:
        try:
            data = Path(gradebook).read_bytes()
        except OSError as exc:
            raise UsageError(f"cannot read the gradebook: {exc.strerror or exc}",
                             source=str(gradebook)) from None
    content = export(results, to, gradebook=data, column=column,
                     gradebook_name=str(gradebook or "gradebook"), **options)
    return write_atomic(out, content.decode("utf-8"))


__all__ = ["CANVAS_TOTALS", "MOODLE_IDS", "TARGETS", "CanvasGradebook", "blackboard_rows",
           "canvas_filled", "canvas_minimal", "canvas_number", "cell", "decode_csv", "export",
           "export_file", "find_column", "grades", "max_points", "moodle_rows", "points_text",
           "read_canvas_gradebook", "read_results"]
