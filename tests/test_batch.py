"""Grading a class: every file and every roster student accounted for, safe names,
hostile zips, determinism, parallel = serial."""

from __future__ import annotations

import csv
import io
import json
import os
import zipfile
from pathlib import Path

import pytest
from helpers import BANK

from grader.batch import grade_folder
from grader.cli import main
from grader.problem import load_problem
from grader.reports import write_reports
from grader.tables import render_csv, render_json

Q13B = BANK / "unit1" / "u1-q13b-bresenham-20-10-30-18.yaml"
Q12A = BANK / "unit1" / "u1-q12a-dda-5-6-8-12.yaml"
PROBLEMS = [Q13B, Q12A]


def right(path: Path) -> str:
    return render_csv(load_problem(path))


def make_class(root: Path) -> Path:
    sub = root / "subs"
    (sub / "ann").mkdir(parents=True)
    (sub / "ann" / "u1-q13b-bresenham-20-10-30-18.csv").write_text(right(Q13B))
    (sub / "ann" / "u1-q12a.csv").write_text(right(Q12A))           # matched by prefix
    (sub / "bob").mkdir()
    (sub / "bob" / "u1-q13b.csv").write_text("k,p,x,y\n0,6,21,11\n1,4,22,12\n")
    (sub / "bob" / "u1-q12a.json").write_text("{not json")           # unreadable
    (sub / "bob" / "notes.docx").write_text("hello")                  # ignored
    (sub / "bob" / "q99.csv").write_text("k,p\n")                      # unmatched
    (sub / "cy.json").write_text(json.dumps({"student": "cy", "answers": {
        "u1-q13b-bresenham-20-10-30-18": json.loads(render_json(load_problem(Q13B)))}}))
    (sub / ".DS_Store").write_text("x")
    return sub


def statuses(result):
    return {f.path: (f.status, f.reason) for f in result.files}


def test_every_file_is_accounted_for(tmp_path):
    result = grade_folder(PROBLEMS, make_class(tmp_path), jobs=1)
    files = statuses(result)
    assert files["ann/u1-q13b-bresenham-20-10-30-18.csv"][0] == "graded"
    assert files["ann/u1-q12a.csv"][0] == "graded"
    assert files["bob/u1-q13b.csv"][0] == "graded"
    assert files["bob/u1-q12a.json"][0] == "unreadable"
    assert "bob/u1-q12a.json" in files["bob/u1-q12a.json"][1]
    assert files["bob/notes.docx"] == ("ignored", "not an answer file (.docx)")
    assert files["bob/q99.csv"] == ("unmatched", "no problem with the id 'q99'")
    assert files["cy.json#u1-q13b-bresenham-20-10-30-18"][0] == "graded"
    assert files[".DS_Store"][0] == "ignored"
    by_id = {s.student.id: s for s in result.students}
    assert [s for s in by_id] == ["ann", "bob", "cy"]
    assert by_id["ann"].status == "graded" and by_id["ann"].total == 5
    assert by_id["bob"].status == "partial"
    assert by_id["bob"].problems["u1-q12a-dda-5-6-8-12"].status == "unreadable"
    assert by_id["cy"].problems["u1-q13b-bresenham-20-10-30-18"].score == 3


def test_roster_students_without_submissions_and_strangers(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("id,name,email\nann,Ann A,ann@x\nzoe,Zoe Z,zoe@x\n")
    result = grade_folder(PROBLEMS, make_class(tmp_path), roster=roster, jobs=1)
    by_id = {s.student.id: s for s in result.students}
    assert sorted(by_id) == ["ann", "zoe"]
    assert by_id["zoe"].status == "no submission" and by_id["zoe"].total == 0
    assert by_id["ann"].student.name == "Ann A"
    files = statuses(result)
    assert files["bob/u1-q13b.csv"] == ("unmatched", "student 'bob' is not on the roster")


def test_a_roster_with_a_duplicate_id_is_refused(tmp_path, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("id,name\nann,A\nann,B\n")
    code = main(["grade", "--problems", str(Q13B), "--submissions", str(make_class(tmp_path)),
                 "--roster", str(roster), "--out", str(tmp_path / "out")])
    assert code == 2
    assert "student id 'ann' is on the roster twice" in capsys.readouterr().err


def test_two_files_for_one_problem_the_newest_is_graded(tmp_path):
    sub = tmp_path / "subs" / "ann"
    sub.mkdir(parents=True)
    old, new = sub / "u1-q13b.csv", sub / "u1-q13b-bresenham-20-10-30-18.csv"
    old.write_text("k,p,x,y\n0,6,21,11\n")
    new.write_text(right(Q13B))
    os.utime(old, (1_000_000, 1_000_000))
    os.utime(new, (2_000_000, 2_000_000))
    result = grade_folder([Q13B], tmp_path / "subs", jobs=1)
    files = statuses(result)
    assert files["ann/u1-q13b-bresenham-20-10-30-18.csv"][0] == "graded"
    assert files["ann/u1-q13b.csv"] == (
        "ignored", "another file for the same problem was graded: "
                   "ann/u1-q13b-bresenham-20-10-30-18.csv")
    assert result.students[0].total == 3


def test_outputs_are_written_and_identical_across_runs_and_job_counts(tmp_path):
    sub = make_class(tmp_path)
    one = write_reports(grade_folder(PROBLEMS, sub, jobs=1), tmp_path / "one",
                        generated_at="T")
    two = write_reports(grade_folder(PROBLEMS, sub, jobs=2), tmp_path / "two",
                        generated_at="T")
    names = sorted(p.relative_to(one).as_posix() for p in one.rglob("*") if p.is_file())
    assert names == ["grades.csv", "index.html", "results.json", "students/ann.html",
                     "students/bob.html", "students/cy.html"]
    for name in names:
        assert (one / name).read_bytes() == (two / name).read_bytes(), name
    rows = list(csv.reader(io.StringIO((one / "grades.csv").read_text())))
    assert rows[0] == ["student", "name", "u1-q13b-bresenham-20-10-30-18",
                       "u1-q12a-dda-5-6-8-12", "total", "max_total", "status"]
    assert rows[1] == ["ann", "", "3", "2", "5", "5", "graded"]
    assert rows[2][3] == "" and rows[2][-1] == "partial"
    doc = json.loads((one / "results.json").read_text())
    assert doc["generated_at"] == "T"
    assert [p["id"] for p in doc["problems"]] == ["u1-q13b-bresenham-20-10-30-18",
                                                  "u1-q12a-dda-5-6-8-12"]
    bob = next(s for s in doc["students"] if s["student"] == "bob")
    assert bob["problems"]["u1-q12a-dda-5-6-8-12"]["status"] == "unreadable"
    assert {f["status"] for f in doc["files"]} == {"graded", "unreadable", "ignored",
                                                   "unmatched"}


def test_a_rerun_replaces_the_folder_cleanly(tmp_path):
    sub = make_class(tmp_path)
    out = tmp_path / "out"
    write_reports(grade_folder(PROBLEMS, sub, jobs=1), out)
    (sub / "ann").rename(sub / "anne")
    write_reports(grade_folder(PROBLEMS, sub, jobs=1), out)
    assert sorted(p.name for p in (out / "students").iterdir()) == ["anne.html", "bob.html",
                                                                     "cy.html"]


def test_hostile_ids_and_names_are_escaped_and_neutralised(tmp_path):
    sub = tmp_path / "subs"
    sub.mkdir()
    evil = "../../<script>alert(1)</script>"
    (sub / "x.json").write_text(json.dumps({"student": evil, "answers": {
        "u1-q13b": {"steps": [{"k": 0, "p": 6, "x": 21, "y": 11}]}}}))
    (sub / "=cmd").mkdir()
    (sub / "=cmd" / "u1-q13b.csv").write_text(right(Q13B))
    roster = tmp_path / "roster.csv"
    roster.write_text(f'id,name\n"{evil}",<b>Eve</b>\n=cmd,@SUM(A1)\n')
    out = write_reports(grade_folder([Q13B], sub, roster=roster, jobs=1), tmp_path / "out")
    reports = sorted(p.name for p in (out / "students").iterdir())
    assert all("/" not in name and not name.startswith(".") for name in reports)
    assert all(p.resolve().parent == (out / "students").resolve()
               for p in (out / "students").iterdir())
    assert not (tmp_path / "script").exists()
    for page in [out / "index.html", *(out / "students").iterdir()]:
        html = page.read_text()
        assert "<script>alert(1)</script>" not in html and "<b>Eve</b>" not in html
    grades = (out / "grades.csv").read_text()
    assert "'=cmd" in grades and "'@SUM(A1)" in grades
    assert "\n=cmd" not in grades


def _zip(path: Path, entries: dict[str, bytes], links: tuple[str, ...] = ()) -> Path:
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in entries.items():
            zf.writestr(name, data)
        for name in links:
            info = zipfile.ZipInfo(name)
            info.external_attr = (0o120777 << 16)
            zf.writestr(info, "/etc/passwd")
    return path


def test_a_zip_of_the_class_with_hostile_entries(tmp_path):
    archive = _zip(tmp_path / "class.zip", {
        "ann/u1-q13b.csv": right(Q13B).encode(),
        "../escape/u1-q13b.csv": b"k,p,x,y\n",
        "/abs/u1-q13b.csv": b"k,p,x,y\n",
        "bomb/u1-q13b.csv": b"0" * (40 * 2**20),
    }, links=("bob/u1-q13b.csv",))
    result = grade_folder([Q13B], archive, jobs=1)
    files = statuses(result)
    assert files["ann/u1-q13b.csv"][0] == "graded"
    assert files["../escape/u1-q13b.csv"] == ("ignored", "refused: a path that leaves the "
                                                         "folder (..)")
    assert files["/abs/u1-q13b.csv"] == ("ignored", "refused: an absolute path")
    assert files["bob/u1-q13b.csv"] == ("ignored", "refused: a symbolic link")
    assert files["bomb/u1-q13b.csv"][0] == "ignored" and "larger than" in \
        files["bomb/u1-q13b.csv"][1]
    assert not (tmp_path / "escape").exists() and not Path("/abs").exists()


def test_the_grade_command_writes_the_reports(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["grade", "--problems", str(Q13B), str(Q12A), "--submissions",
                 str(make_class(tmp_path)), "--out", str(out), "--jobs", "2"])
    assert code == 0
    printed = capsys.readouterr()
    assert "Graded 3 students; files:" in printed.out and str(out) in printed.out
    assert "graded 3/3 students" in printed.err
    assert (out / "index.html").exists() and (out / "students" / "ann.html").exists()


@pytest.mark.parametrize("args, message", [
    (["--submissions", "nope"], "no such folder or zip file"),
    (["--submissions", "{sub}", "--jobs", "0"], "--jobs must be 1 or more"),
])
def test_bad_grade_arguments_exit_2(args, message, tmp_path, capsys):
    sub = make_class(tmp_path)
    args = [a.replace("{sub}", str(sub)) for a in args]
    assert main(["grade", "--problems", str(Q13B), *args, "--out", str(tmp_path / "o")]) == 2
    assert message in capsys.readouterr().err


def test_an_internal_error_on_one_answer_does_not_stop_the_batch(tmp_path, monkeypatch):
    import grader.grade

    sub = make_class(tmp_path)
    real = grader.grade.grade

    def flaky(problem, answer):
        if answer.source.startswith("bob/"):
            raise RuntimeError("boom")
        return real(problem, answer)

    monkeypatch.setattr(grader.grade, "grade", flaky)
    result = grade_folder(PROBLEMS, sub, jobs=1)
    files = statuses(result)
    assert files["bob/u1-q13b.csv"][0] == "unreadable"
    assert "internal error RuntimeError: boom" in files["bob/u1-q13b.csv"][1]
    assert files["ann/u1-q12a.csv"][0] == "graded"
