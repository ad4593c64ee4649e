"""Submissions from an LMS bulk download: Canvas "Download Submissions" and Moodle
"Download all submissions" zips (``research/lms-formats.md`` §2.1 and §3.2).

**Canvas** puts every file at the top of the zip, named
``<name>[_LATE]_<user id>_<attachment id>_<original file name>``; with anonymous grading
``[LATE_]anon_<anonymous id>_<attachment id>_<original file name>``; text and URL entries
are ``<prefix>_text.html`` / ``<prefix>_link.html``. The name part is the student's sortable
name, lower-cased, without punctuation (``doejane``). A student who re-uploaded a file of
the same name has Canvas's ``-1``, ``-2`` before the suffix (``u1-q13b-1.csv``).

**Moodle** puts each student's files in a folder
``<Full Name>_<participant id>_assignsubmission_file_/`` (Moodle >= 4.1: without the
trailing ``_``), or, with "download as folders" off, flat as
``<Full Name>_<participant id>_assignsubmission_file_<file>``. The participant id is the
per-assignment id of Moodle's ``assign_user_mapping``, not the Moodle user id. Blind marking
writes ``Participant`` for the name.

What comes out (`lms_submissions`):

* student ids as the LMS gives them: the Canvas user id (``4711``), ``anon_<id>`` for an
  anonymous Canvas submission, the Moodle participant id;
* `Student` records with the name from the download and, for Canvas, the late flag as
  ``Student.extra["late"]`` = ``"true"`` / ``"false"`` (Moodle's names carry no late flag,
  so a Moodle student has no ``"late"`` key); `mark_late` then writes
  ``"submitted late (Canvas LATE)"`` as the reason of that student's graded files;
* the problem named by the ORIGINAL file name (`grader.batch.match_problem`), Canvas's
  ``-N`` re-upload suffix dropped when the name with it matches no problem;
* one record for every other file: ``ignored`` (hidden, not an answer file, a text or URL
  entry, a name that is not the LMS's), ``unmatched`` (no such problem), ``unreadable``.

Of two Canvas files for the same problem, the later upload (the larger attachment id) is
graded; the other is ``ignored`` and names the winner. Extraction is `grader.archive.extract`
(no ``..``, absolute paths, links or bombs); its refusals are attributed to the student their
name gives (`read_download`).
"""

from __future__ import annotations

import re
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path, PurePosixPath
from typing import Literal

from grader.archive import Refused
from grader.batch import (
    ANSWER_SUFFIXES,
    ClassResult,
    FileRecord,
    Student,
    Submission,
    match_problem,
)
from grader.problem import Problem

Layout = Literal["canvas", "moodle"]

# research/lms-formats.md §2.1 (Canvas content_zipper.rb): the anonymous forms are tried first.
CANVAS_ANON = re.compile(
    r"^(?P<late>LATE_)?anon_(?P<anon_id>[A-Za-z0-9]+)_(?P<att_id>\d+)_(?P<fname>.+)$", re.S)
CANVAS_NAMED = re.compile(
    r"^(?P<name>.*?)(?P<late>_LATE)?_(?P<user_id>\d+)_(?P<att_id>\d+)_(?P<fname>.+)$", re.S)
CANVAS_ANON_TEXT = re.compile(
    r"^(?P<late>LATE_)?anon_(?P<anon_id>[A-Za-z0-9]+)_(?P<kind>text|link)\.html$")
CANVAS_TEXT = re.compile(
    r"^(?P<name>.*?)(?P<late>_LATE)?_(?P<user_id>\d+)_(?P<kind>text|link)\.html$", re.S)
# §3.2: Moodle's own importer splits the first path component on "_" into at most 5 parts:
# full name (no "_": Moodle turns them into spaces), participant id, plugin type, plugin
# name, the rest ("" for a folder, absent for a Moodle >= 4.1 folder, the file when flat).
MOODLE = re.compile(r"^(?P<name>[^_/]*)_(?P<pid>\d+)_(?P<type>assignsubmission)_"
                    r"(?P<plugin>[A-Za-z0-9]+)(?:_(?P<rest>.*))?$", re.S)
REUPLOAD = re.compile(r"^(?P<stem>.+)-(?P<n>\d+)$")
BLIND_NAME = "Participant"


@dataclass(frozen=True)
class _Entry:
    """What an LMS name says about one file."""

    student: str
    name: str
    late: bool | None          # None: the LMS's names do not say
    fname: str                 # the original file name ("" for a Moodle folder)
    order: int = 0             # Canvas attachment id: a later upload has a larger one
    kind: str = "file"         # file | text | link | onlinetext | ...


def _is_hidden(parts: Sequence[str]) -> bool:
    return any(p.startswith(".") or p == "__MACOSX" for p in parts)


def _parts(name: str) -> tuple[str, ...]:
    return tuple(p for p in PurePosixPath(name.replace("\\", "/")).parts if p not in ("", "/"))


def canvas_entry(name: str) -> _Entry | None:
    """What a Canvas zip entry's name says, or None when it is not Canvas's naming.

    >>> e = canvas_entry("doejane_LATE_4711_90001_lab_3_steps.csv")
    >>> e.student, e.name, e.late, e.order, e.fname
    ('4711', 'doejane', True, 90001, 'lab_3_steps.csv')
    >>> canvas_entry("LATE_anon_7Hk2p_90002_u1-q13b.csv").student
    'anon_7Hk2p'
    """
    # a file named "text.html" must not read as a text entry: the file forms go first
    m = CANVAS_ANON.match(name)
    if m:
        return _Entry(f"anon_{m['anon_id']}", "", bool(m["late"]), m["fname"], int(m["att_id"]))
    m = CANVAS_NAMED.match(name)
    if m:
        return _Entry(m["user_id"], m["name"], bool(m["late"]), m["fname"], int(m["att_id"]))
    m = CANVAS_ANON_TEXT.match(name)
    if m:
        return _Entry(f"anon_{m['anon_id']}", "", bool(m["late"]), "", 0, m["kind"])
    m = CANVAS_TEXT.match(name)
    if m:
        return _Entry(m["user_id"], m["name"], bool(m["late"]), "", 0, m["kind"])
    return None


def moodle_entry(component: str) -> _Entry | None:
    """What the first path component of a Moodle zip entry says, or None.

    >>> e = moodle_entry("Jane Doe_1234567_assignsubmission_file_")
    >>> e.student, e.name, e.kind, e.fname
    ('1234567', 'Jane Doe', 'file', '')
    >>> moodle_entry("Jane Doe_1234567_assignsubmission_file_lab3.csv").fname
    'lab3.csv'
    """
    m = MOODLE.match(component)
    if not m:
        return None
    name = "" if m["name"] == BLIND_NAME else m["name"]
    return _Entry(m["pid"], name, None, m["rest"] or "", 0, m["plugin"])


def detect(names: Sequence[str]) -> Layout | None:
    """``"canvas"`` or ``"moodle"`` when most of a zip's file entries are named as that LMS
    names them, else None (a plain class folder). Directories, hidden and system entries
    and entries that leave the folder (refused anyway) do not count.

    >>> detect(["doejane_4711_90001_u1-q13b.csv", "__MACOSX/._x"])
    'canvas'
    >>> detect(["Jane Doe_12_assignsubmission_file_/u1-q13b.csv"])
    'moodle'
    >>> detect(["ann/u1-q13b.csv", "cy.json"]) is None
    True
    """
    files = []
    for name in names:
        parts = _parts(name)
        if not parts or name.endswith("/") or _is_hidden(parts) or ".." in parts \
                or name.startswith(("/", "\\")) or (len(name) > 1 and name[1] == ":"):
            continue
        files.append(parts)
    if not files:
        return None
    moodle = sum(1 for parts in files if moodle_entry(parts[0]) is not None)
    canvas = sum(1 for parts in files if len(parts) == 1 and canvas_entry(parts[0]) is not None)
    if moodle and 2 * moodle >= len(files):
        return "moodle"
    if canvas and 2 * canvas >= len(files):
        return "canvas"
    return None


def zip_names(archive: str | Path) -> list[str]:
    """The entry names of a zip ([] when it cannot be read: `extract` reports that)."""
    try:
        with zipfile.ZipFile(archive) as zf:
            return zf.namelist()
    except (zipfile.BadZipFile, OSError):
        return []


def _problem_of(fname: str, problems: Mapping[str, Problem], layout: Layout) -> str | None:
    stem = PurePosixPath(fname).stem
    found = match_problem(stem, problems)
    if found is None and layout == "canvas":
        m = REUPLOAD.match(stem)
        if m:
            found = match_problem(m["stem"], problems)
    return found


def _entry_of(parts: tuple[str, ...], layout: Layout) -> tuple[_Entry | None, str]:
    """The entry a file's path names, with the original file name; or None and why not."""
    if layout == "canvas":
        if len(parts) != 1:
            return None, "not in Canvas's naming (Canvas puts every file at the top of the zip)"
        entry = canvas_entry(parts[0])
        if entry is None:
            return None, "not in Canvas's naming (<name>_<user id>_<file id>_<file>)"
        return entry, entry.fname
    entry = moodle_entry(parts[0])
    if entry is None:
        return None, ("not in Moodle's naming (<Full Name>_<participant id>_"
                      "assignsubmission_file_/<file>)")
    if len(parts) == 1:
        if not entry.fname:
            return None, "not in Moodle's naming (a submission folder's name given to a file)"
        return entry, entry.fname
    if entry.fname:
        return None, "not in Moodle's naming (a flat file name used as a folder)"
    return entry, parts[-1]


def lms_submissions(root: Path, layout: Layout, problems: Mapping[str, Problem]
                    ) -> tuple[list[Submission], list[FileRecord], dict[str, Student]]:
    """Every answer in an extracted Canvas or Moodle download, a record of every file that
    is not one, and every student the download names (keyed by the LMS's id)."""
    found: list[Submission] = []
    records: list[FileRecord] = []
    students: dict[str, Student] = {}
    late: dict[str, bool] = {}
    for path in sorted(root.rglob("*")):
        if path.is_dir() and not path.is_symlink():
            continue
        rel = path.relative_to(root)
        shown = rel.as_posix()
        if path.is_symlink():
            records.append(FileRecord(shown, None, None, "ignored",
                                      "a symbolic link (not followed)"))
            continue
        if _is_hidden(rel.parts):
            records.append(FileRecord(shown, None, None, "ignored", "a hidden or system file"))
            continue
        entry, fname = _entry_of(tuple(rel.parts), layout)
        if entry is None:
            records.append(FileRecord(shown, None, None, "ignored", fname))
            continue
        sid = entry.student
        if sid not in students or (entry.name and not students[sid].name):
            students[sid] = Student(sid, entry.name)
        if entry.late is not None:
            late[sid] = late.get(sid, False) or entry.late
        if entry.kind in ("text", "link", "onlinetext"):
            what = {"text": "a text entry", "link": "a URL entry",
                    "onlinetext": "an online text"}[entry.kind]
            records.append(FileRecord(shown, sid, None, "ignored",
                                      f"{what} submission, not an answer file"))
            continue
        if entry.kind != "file":
            records.append(FileRecord(shown, sid, None, "ignored",
                                      f"not a file submission (assignsubmission_{entry.kind})"))
            continue
        suffix = PurePosixPath(fname).suffix.lower()
        if suffix not in ANSWER_SUFFIXES:
            records.append(FileRecord(shown, sid, None, "ignored",
                                      f"not an answer file ({suffix or 'no suffix'})"))
            continue
        problem = _problem_of(fname, problems, layout)
        if problem is None:
            records.append(FileRecord(shown, sid, None, "unmatched",
                                      f"no problem with the id {PurePosixPath(fname).stem!r}"))
            continue
        try:
            data = path.read_bytes()
        except OSError as exc:
            records.append(FileRecord(shown, sid, problem, "unreadable",
                                      f"cannot be read: {exc.strerror or exc}"))
            continue
        found.append(Submission(sid, problem, shown, data=data, suffix=suffix,
                                mtime=float(entry.order)))
    for sid, flag in late.items():
        students[sid] = replace(students[sid], extra={"late": "true" if flag else "false"})
    return found, records, dict(sorted(students.items()))


def _refused(refused: Sequence[Refused], layout: Layout
             ) -> list[tuple[FileRecord, _Entry | None]]:
    out = []
    for r in refused:
        parts = _parts(r.name)
        entry = None
        if parts:
            entry = canvas_entry(parts[-1]) if layout == "canvas" else moodle_entry(parts[0])
        out.append((FileRecord(r.name, entry.student if entry else None, None, "ignored",
                               f"refused: {r.reason}"), entry))
    return out


def refused_records(refused: Sequence[Refused], layout: Layout) -> list[FileRecord]:
    """``ignored`` records for the entries `extract` refused, with the student their name
    gives when it gives one."""
    return [record for record, _ in _refused(refused, layout)]


def merge_roster(roster: Sequence[Student] | None, found: Mapping[str, Student]
                 ) -> list[Student]:
    """The students to grade: the roster when there is one (its names win; a blank name
    and the late flag come from the download), else every student the download names."""
    if roster is None:
        return list(found.values())
    merged = []
    for s in roster:
        lms = found.get(s.id)
        if lms is not None:
            s = replace(s, name=s.name or lms.name, extra={**s.extra, **lms.extra})
        merged.append(s)
    return merged


def read_download(archive: str | Path, root: Path, problems: Mapping[str, Problem],
                  refused: Sequence[Refused], roster: Sequence[Student] | None
                  ) -> tuple[list[Submission], list[FileRecord], list[Student]] | None:
    """For `grader.batch.grade_folder`: when ``archive`` (already extracted into ``root``)
    is a Canvas or Moodle download, its submissions, every file's record (the refused
    entries included) and the students to grade; None when it is not one."""
    layout = detect(zip_names(archive))
    if layout is None:
        return None
    found, records, students = lms_submissions(root, layout, problems)
    for record, entry in _refused(refused, layout):
        records.append(record)
        if entry is not None and entry.student not in students:   # listed, with no submission
            students[entry.student] = Student(entry.student, entry.name)
    students = dict(sorted(students.items()))
    return found, records, merge_roster(roster, students)


def mark_late(result: ClassResult) -> ClassResult:
    """The result with ``"submitted late (Canvas LATE)"`` as the reason of each graded file
    of a student whose download was marked late (``Student.extra["late"] == "true"``)."""
    late = {o.student.id for o in result.students if o.student.extra.get("late") == "true"}
    if not late:
        return result
    files = tuple(replace(f, reason=f.reason or "submitted late (Canvas LATE)")
                  if f.status == "graded" and f.student in late else f for f in result.files)
    return replace(result, files=files)


__all__ = ["Layout", "canvas_entry", "detect", "lms_submissions", "mark_late", "merge_roster",
           "moodle_entry", "read_download", "refused_records", "zip_names"]
