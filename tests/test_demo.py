"""`grader demo`: the bundled example class grades cleanly into its reports."""

from __future__ import annotations

import json

from grader.cli import main
from grader.demo import DEMO_CLASS, course_problems


def test_the_demo_grades_the_bundled_class(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out)]) == 0
    assert f"Open {out / 'index.html'}" in capsys.readouterr().out
    doc = json.loads((out / "results.json").read_text(encoding="utf-8"))
    assert {f["status"] for f in doc["files"]} == {"graded"}  # nothing unreadable or stray
    students = {s["student"]: s for s in doc["students"]}
    assert len(students) == 31 and "worked-answers" in students
    assert {p["id"] for p in doc["problems"]} == {p.id for p in course_problems()}
    for s in students.values():
        assert (out / s["report"]).is_file()
    assert (out / "index.html").read_text(encoding="utf-8").count("<svg") >= 2
    assert (out / "answer-keys.html").is_file()
    # the class has the course's mistakes in it, not only right answers
    codes = {d["code"] for s in students.values() for r in s["problems"].values()
             for d in r.get("diagnoses", [])}
    assert {"past_termination", "sign_error", "wrong_p0"} <= codes
    assert 0 < min(s["total"] for s in students.values()) < max(s["total"]
                                                                for s in students.values())


def test_the_bundled_class_answers_the_course_problems():
    ids = {p.id for p in course_problems()}
    files = [p for p in (DEMO_CLASS / "submissions").rglob("*") if p.is_file()]
    assert len(files) > 500
    assert {f.stem for f in files} <= ids
