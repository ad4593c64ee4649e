"""Canvas and Moodle bulk downloads: their naming read into ids, names, the late flag and
problems; every other file accounted for; hostile zips refused and attributed."""

from __future__ import annotations

import zipfile
from collections.abc import Iterable, Mapping
from pathlib import Path

import pytest
from helpers import BANK

from grader.archive import extract
from grader.batch import ClassResult, grade_folder
from grader.lms.downloads import canvas_entry, detect, lms_submissions, moodle_entry
from grader.problem import Problem, load_problem
from grader.tables import render_csv

Q13B = BANK / "unit1" / "u1-q13b-bresenham-20-10-30-18.yaml"
Q12A = BANK / "unit1" / "u1-q12a-dda-5-6-8-12.yaml"
PROBLEMS = [Q13B, Q12A]
WRONG = b"k,p,x,y\n0,6,21,11\n1,4,22,12\n"


def right(path: Path) -> bytes:
    """The answer key of a bank problem as an answer file."""
    return render_csv(load_problem(path)).encode()


def make_zip(path: Path, entries: Mapping[str, bytes], *, links: Iterable[str] = (),
             compression: int = zipfile.ZIP_DEFLATED) -> Path:
    """A zip with ``entries`` (written verbatim, hostile names included) and symlinks."""
    with zipfile.ZipFile(path, "w", compression) as zf:
        for name, data in entries.items():
            zf.writestr(zipfile.ZipInfo(name, (2024, 3, 1, 12, 0, 0)), data,
                       compress_type=compression)
        for name in links:
            info = zipfile.ZipInfo(name, (2024, 3, 1, 12, 0, 0))
            info.external_attr = 0o120777 << 16
            zf.writestr(info, "/etc/passwd")
    return path


def by_id() -> dict[str, Problem]:
    problems = [load_problem(p) for p in PROBLEMS]
    return {p.id: p for p in problems}


def files(result: ClassResult) -> dict[str, tuple[str | None, str, str]]:
    return {f.path: (f.student, f.status, f.reason) for f in result.files}


# --- names -------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, student, who, late, order, fname, kind", [
    # research/lms-formats.md §2.1, the test vectors derived from content_zipper.rb
    ("doejane_4711_90001_lab3_steps.csv", "4711", "doejane", False, 90001, "lab3_steps.csv",
     "file"),
    ("doejane_LATE_4711_90001_lab3_steps.csv", "4711", "doejane", True, 90001,
     "lab3_steps.csv", "file"),
    ("obrienseán_7_90001_u1-q13b.csv", "7", "obrienseán", False, 90001, "u1-q13b.csv", "file"),
    ("doejane_4711_text.html", "4711", "doejane", False, 0, "", "text"),
    ("doejane_LATE_4711_link.html", "4711", "doejane", True, 0, "", "link"),
    ("doejane_4711_90001_a_b_.csv", "4711", "doejane", False, 90001, "a_b_.csv", "file"),
    # a file whose own name holds _<digits>_ keeps it; one called text.html is a file
    ("doejane_4711_90001_lab_3_4_x.csv", "4711", "doejane", False, 90001, "lab_3_4_x.csv",
     "file"),
    ("doejane_4711_90001_text.html", "4711", "doejane", False, 90001, "text.html", "file"),
    ("anon_7Hk2p_90002_u1-q13b.csv", "anon_7Hk2p", "", False, 90002, "u1-q13b.csv", "file"),
    ("LATE_anon_7Hk2p_90002_u1-q13b-1.csv", "anon_7Hk2p", "", True, 90002, "u1-q13b-1.csv",
     "file"),
    ("LATE_anon_7Hk2p_text.html", "anon_7Hk2p", "", True, 0, "", "text"),
])
def test_canvas_names(name, student, who, late, order, fname, kind):
    entry = canvas_entry(name)
    assert entry is not None
    assert (entry.student, entry.name, entry.late, entry.order, entry.fname, entry.kind) == \
        (student, who, late, order, fname, kind)


@pytest.mark.parametrize("name", ["u1-q13b.csv", "ann", "doejane_4711.csv",
                                  "doejane_x_1_f.csv", "Jane Doe_12_assignsubmission_file_"])
def test_names_that_are_not_canvas(name):
    assert canvas_entry(name) is None


@pytest.mark.parametrize("component, student, who, plugin, fname", [
    ("Jane Doe_1234567_assignsubmission_file_", "1234567", "Jane Doe", "file", ""),
    ("Jane Doe_1234567_assignsubmission_file", "1234567", "Jane Doe", "file", ""),   # >= 4.1
    ("Jane Doe_1234567_assignsubmission_file_lab3_steps.csv", "1234567", "Jane Doe", "file",
     "lab3_steps.csv"),
    ("Seán O'Brien_8_assignsubmission_onlinetext_", "8", "Seán O'Brien", "onlinetext", ""),
    ("Participant_99_assignsubmission_file_", "99", "", "file", ""),              # blind
])
def test_moodle_names(component, student, who, plugin, fname):
    entry = moodle_entry(component)
    assert entry is not None and entry.late is None
    assert (entry.student, entry.name, entry.kind, entry.fname) == (student, who, plugin, fname)


@pytest.mark.parametrize("component", ["Jane Doe_x_assignsubmission_file_", "ann",
                                       "Jane_Doe_12_assignsubmission_file_",
                                       "Jane Doe_12_assignfeedback_file_"])
def test_names_that_are_not_moodle(component):
    assert moodle_entry(component) is None


@pytest.mark.parametrize("names, layout", [
    (["doejane_4711_90001_u1-q13b.csv", "ngbo_LATE_4712_90002_u1-q13b.csv"], "canvas"),
    (["anon_7Hk2p_90002_u1-q13b.csv", "LATE_anon_Q9zz1_text.html", ".DS_Store",
      "__MACOSX/._anon_7Hk2p_90002_u1-q13b.csv"], "canvas"),
    (["../doejane_4711_90001_x.csv", "/etc/passwd", "ngbo_4712_90002_u1-q13b.csv"], "canvas"),
    (["Jane Doe_12_assignsubmission_file_/", "Jane Doe_12_assignsubmission_file_/u1-q13b.csv",
      "Bo Ng_13_assignsubmission_onlinetext_/onlinetext.html"], "moodle"),
    (["Jane Doe_12_assignsubmission_file/u1-q13b.csv"], "moodle"),
    (["Jane Doe_12_assignsubmission_file_u1-q13b.csv"], "moodle"),
    (["ann/u1-q13b.csv", "bob/u1-q12a.csv", "cy.json"], None),
    (["ann/doejane_4711_90001_u1-q13b.csv"], None),        # Canvas files sit at the top
    (["u1-q13b.csv", "notes.txt", "doejane_4711_90001_u1-q13b.csv"], None),
    ([], None),
])
def test_detect(names, layout):
    assert detect(names) == layout


# --- reading a download ------------------------------------------------------------------------

def test_a_canvas_download_is_read_with_ids_names_and_the_late_flag(tmp_path):
    archive = make_zip(tmp_path / "cg101-lab3_submissions.zip", {
        "doejane_4711_90001_u1-q13b-bresenham-20-10-30-18.csv": right(Q13B),
        "doejane_4711_90002_U1-Q12A.csv": right(Q12A),
        "ngbo_LATE_4712_90003_u1-q13b.csv": WRONG,
        "ngbo_LATE_4712_90004_report.pdf": b"%PDF",
        "leekim_4714_text.html": b"<p>my answer</p>",
        "LATE_anon_7Hk2p_90005_u1-q99.csv": b"k\n",
        "README.txt": b"not from Canvas",
        "__MACOSX/._doejane_4711_90001_u1-q13b.csv": b"x",
    })
    out = tmp_path / "x"
    assert extract(archive, out) == []
    found, records, students = lms_submissions(out, "canvas", by_id())
    assert sorted((s.student, s.problem, s.path, s.mtime) for s in found) == [
        ("4711", "u1-q12a-dda-5-6-8-12", "doejane_4711_90002_U1-Q12A.csv", 90002.0),
        ("4711", "u1-q13b-bresenham-20-10-30-18",
         "doejane_4711_90001_u1-q13b-bresenham-20-10-30-18.csv", 90001.0),
        ("4712", "u1-q13b-bresenham-20-10-30-18", "ngbo_LATE_4712_90003_u1-q13b.csv", 90003.0),
    ]
    assert {r.path: (r.student, r.status, r.reason) for r in records} == {
        "ngbo_LATE_4712_90004_report.pdf": ("4712", "ignored", "not an answer file (.pdf)"),
        "leekim_4714_text.html": ("4714", "ignored", "a text entry submission, not an answer "
                                                     "file"),
        "LATE_anon_7Hk2p_90005_u1-q99.csv": ("anon_7Hk2p", "unmatched",
                                             "no problem with the id 'u1-q99'"),
        "README.txt": (None, "ignored",
                       "not in Canvas's naming (<name>_<user id>_<file id>_<file>)"),
        "__MACOSX/._doejane_4711_90001_u1-q13b.csv": (None, "ignored",
                                                      "a hidden or system file"),
    }
    assert list(students) == ["4711", "4712", "4714", "anon_7Hk2p"]
    assert students["4711"].name == "doejane"
    assert {sid: s.extra.get("late") for sid, s in students.items()} == {
        "4711": "false", "4712": "true", "4714": "false", "anon_7Hk2p": "true"}


def test_a_canvas_class_is_graded_by_user_id_and_late_files_say_so(tmp_path):
    archive = make_zip(tmp_path / "subs.zip", {
        "doejane_4711_90001_u1-q13b.csv": right(Q13B),
        "ngbo_LATE_4712_90003_u1-q13b.csv": right(Q13B),
        "leekim_4714_link.html": b"<a href=x>x</a>",
    })
    result = grade_folder(PROBLEMS, archive, jobs=1)
    assert [(o.student.id, o.student.name, o.status) for o in result.students] == [
        ("4711", "doejane", "partial"), ("4712", "ngbo", "partial"),
        ("4714", "leekim", "no submission")]
    got = files(result)
    assert got["doejane_4711_90001_u1-q13b.csv"] == ("4711", "graded", "")
    assert got["ngbo_LATE_4712_90003_u1-q13b.csv"] == ("4712", "graded",
                                                       "submitted late (Canvas LATE)")
    assert got["leekim_4714_link.html"] == ("4714", "ignored",
                                            "a URL entry submission, not an answer file")
    assert result.students[1].student.extra == {"late": "true"}


def test_a_repeated_upload_the_later_attachment_is_graded(tmp_path):
    # Canvas names a re-upload of the same file "-1", "-2"; the attachment id orders them,
    # whatever the names' order ("-1" sorts before ".csv")
    archive = make_zip(tmp_path / "subs.zip", {
        "doejane_4711_90001_u1-q13b.csv": WRONG,
        "doejane_4711_90007_u1-q13b-1.csv": right(Q13B),
        # a later upload first in the zip, and with an id that sorts first as text
        "ngbo_4712_10001_u1-q13b-2.csv": right(Q13B),
        "ngbo_4712_9999_u1-q13b-1.csv": WRONG,
    })
    result = grade_folder([Q13B], archive, jobs=1)
    got = files(result)
    assert got["doejane_4711_90007_u1-q13b-1.csv"][1] == "graded"
    assert got["doejane_4711_90001_u1-q13b.csv"] == (
        "4711", "ignored", "another file for the same problem was graded: "
                           "doejane_4711_90007_u1-q13b-1.csv")
    assert got["ngbo_4712_10001_u1-q13b-2.csv"][1] == "graded"
    assert got["ngbo_4712_9999_u1-q13b-1.csv"][1] == "ignored"
    scores = {o.student.id: o.total for o in result.students}
    assert scores == {"4711": 3, "4712": 3}


def test_a_problem_id_that_ends_in_digits_is_not_taken_for_a_reupload(tmp_path):
    archive = make_zip(tmp_path / "subs.zip", {
        "doejane_4711_90001_u1-q12a-dda-5-6-8-12.csv": right(Q12A),
        "doejane_4711_90002_u1-q12a-dda-5-6-8-12-1.csv": right(Q12A),
    })
    out = tmp_path / "x"
    extract(archive, out)
    found, records, _ = lms_submissions(out, "canvas", by_id())
    assert [s.problem for s in found] == ["u1-q12a-dda-5-6-8-12"] * 2
    assert records == []


def test_an_anonymous_canvas_download(tmp_path):
    archive = make_zip(tmp_path / "subs.zip", {
        "anon_7Hk2p_90001_u1-q13b.csv": right(Q13B),
        "LATE_anon_Q9zz1_90002_u1-q13b.csv": WRONG,
    })
    result = grade_folder([Q13B], archive, jobs=1)
    assert [(o.student.id, o.student.name, o.student.extra["late"]) for o in result.students] \
        == [("anon_7Hk2p", "", "false"), ("anon_Q9zz1", "", "true")]
    assert files(result)["LATE_anon_Q9zz1_90002_u1-q13b.csv"][2] == \
        "submitted late (Canvas LATE)"


def test_a_moodle_download_folders_both_forms_flat_blind_and_online_text(tmp_path):
    archive = make_zip(tmp_path / "CG101-Lab 3-41.zip", {
        "Jane Doe_1234567_assignsubmission_file_/u1-q13b.csv": right(Q13B),
        "Jane Doe_1234567_assignsubmission_file_/work/u1-q12a.csv": right(Q12A),
        "Bo Ng_1234568_assignsubmission_file/u1-q13b.csv": WRONG,                # Moodle 4.1
        "Kim Lee_1234569_assignsubmission_file_u1-q12a.csv": right(Q12A),        # flat
        "Participant_1234570_assignsubmission_file_/u1-q13b.csv": right(Q13B),   # blind
        "Ed Ex_1234571_assignsubmission_onlinetext_/onlinetext.html": b"<p>hi</p>",
        "Jane Doe_1234567_assignsubmission_file_/notes.docx": b"PK",
        "grading worksheet.csv": b"Identifier\n",
    })
    result = grade_folder(PROBLEMS, archive, jobs=1)
    students = {o.student.id: (o.student.name, o.status) for o in result.students}
    assert students == {"1234567": ("Jane Doe", "graded"), "1234568": ("Bo Ng", "partial"),
                        "1234569": ("Kim Lee", "partial"), "1234570": ("", "partial"),
                        "1234571": ("Ed Ex", "no submission")}
    assert all("late" not in o.student.extra for o in result.students)
    got = files(result)
    assert got["Jane Doe_1234567_assignsubmission_file_/work/u1-q12a.csv"][1:] == ("graded", "")
    assert got["Kim Lee_1234569_assignsubmission_file_u1-q12a.csv"][1] == "graded"
    assert got["Ed Ex_1234571_assignsubmission_onlinetext_/onlinetext.html"] == (
        "1234571", "ignored", "an online text submission, not an answer file")
    assert got["Jane Doe_1234567_assignsubmission_file_/notes.docx"] == (
        "1234567", "ignored", "not an answer file (.docx)")
    assert got["grading worksheet.csv"][1] == "ignored"
    assert "Moodle's naming" in got["grading worksheet.csv"][2]


def test_a_roster_keeps_its_names_and_adds_the_late_flag(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("id,name,login_id\n4711,\"Doe, Jane\",jdoe\n9999,\"Away, Al\",aaway\n"
                      "4714,,klee\n")
    archive = make_zip(tmp_path / "subs.zip", {
        "doejane_LATE_4711_90001_u1-q13b.csv": right(Q13B),
        "ngbo_4712_90002_u1-q13b.csv": right(Q13B),
        "leekim_4714_text.html": b"x",
    })
    result = grade_folder([Q13B], archive, roster=roster, jobs=1)
    assert [(o.student.id, o.student.name, o.student.login_id, o.student.extra, o.status)
            for o in result.students] == [
        ("4711", "Doe, Jane", "jdoe", {"late": "true"}, "graded"),
        ("4714", "leekim", "klee", {"late": "false"}, "no submission"),
        ("9999", "Away, Al", "aaway", {}, "no submission")]
    assert files(result)["ngbo_4712_90002_u1-q13b.csv"] == (
        "4712", "unmatched", "student '4712' is not on the roster")


def test_a_plain_class_zip_is_still_read_as_folders(tmp_path):
    archive = make_zip(tmp_path / "subs.zip", {"ann/u1-q13b.csv": right(Q13B)})
    result = grade_folder([Q13B], archive, jobs=1)
    assert [o.student.id for o in result.students] == ["ann"]
    assert files(result)["ann/u1-q13b.csv"] == ("ann", "graded", "")


# --- hostile downloads -------------------------------------------------------------------------

BOMB = b"0" * (3 * 2**20)          # deflates far past 200:1


def test_a_hostile_canvas_zip_is_refused_entry_by_entry(tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    archive = make_zip(work / "subs.zip", {
        "doejane_4711_90001_u1-q13b.csv": right(Q13B),
        "../ngbo_4712_90002_u1-q13b.csv": right(Q13B),
        "/tmp/leekim_4714_90003_u1-q13b.csv": right(Q13B),
        "..\\..\\edex_4715_90004_u1-q13b.csv": right(Q13B),
        "bomb_4716_90005_u1-q13b.csv": BOMB,
    }, links=("link_4717_90006_u1-q13b.csv",))
    result = grade_folder([Q13B], archive, jobs=1)
    got = files(result)
    assert got["doejane_4711_90001_u1-q13b.csv"][1] == "graded"
    assert got["../ngbo_4712_90002_u1-q13b.csv"] == (
        "4712", "ignored", "refused: a path that leaves the folder (..)")
    assert got["/tmp/leekim_4714_90003_u1-q13b.csv"] == ("4714", "ignored",
                                                         "refused: an absolute path")
    assert got["..\\..\\edex_4715_90004_u1-q13b.csv"] == (
        "4715", "ignored", "refused: a path that leaves the folder (..)")
    assert got["bomb_4716_90005_u1-q13b.csv"] == (
        "4716", "ignored", "refused: compressed more than 200:1 (a possible zip bomb)")
    assert got["link_4717_90006_u1-q13b.csv"] == ("4717", "ignored",
                                                  "refused: a symbolic link")
    # a student whose every file was refused is listed, with no submission
    assert [(o.student.id, o.student.name, o.status) for o in result.students] == [
        ("4711", "doejane", "graded"), ("4712", "ngbo", "no submission"),
        ("4714", "leekim", "no submission"), ("4715", "edex", "no submission"),
        ("4716", "bomb", "no submission"), ("4717", "link", "no submission")]
    assert not (tmp_path / "ngbo_4712_90002_u1-q13b.csv").exists()
    assert not Path("/tmp/leekim_4714_90003_u1-q13b.csv").exists()


def test_a_hostile_moodle_zip_is_refused_entry_by_entry(tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    folder = "Jane Doe_12_assignsubmission_file_"
    archive = make_zip(work / "subs.zip", {
        f"{folder}/u1-q13b.csv": right(Q13B),
        f"{folder}/../../u1-q12a.csv": right(Q12A),
        f"/{folder}/u1-q12a.csv": right(Q12A),
        "Bo Ng_13_assignsubmission_file_/u1-q13b.csv": BOMB,
    }, links=("Kim Lee_14_assignsubmission_file_/u1-q13b.csv",))
    result = grade_folder(PROBLEMS, archive, jobs=1)
    got = files(result)
    assert got[f"{folder}/u1-q13b.csv"][1] == "graded"
    assert got[f"{folder}/../../u1-q12a.csv"] == (
        "12", "ignored", "refused: a path that leaves the folder (..)")
    assert got[f"/{folder}/u1-q12a.csv"] == ("12", "ignored", "refused: an absolute path")
    assert got["Bo Ng_13_assignsubmission_file_/u1-q13b.csv"][:2] == ("13", "ignored")
    assert got["Kim Lee_14_assignsubmission_file_/u1-q13b.csv"] == (
        "14", "ignored", "refused: a symbolic link")
    assert not (tmp_path / "u1-q12a.csv").exists()
