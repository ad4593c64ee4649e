"""The LMS commands through the CLI: export, upload --dry-run, gradescope, prairielearn."""

from __future__ import annotations

import json
import zipfile
from pathlib import Path

import pytest
from helpers import BANK

from grader.cli import main
from grader.problem import load_problem
from grader.tables import render_csv

Q13B = BANK / "unit1" / "u1-q13b-bresenham-20-10-30-18.yaml"


@pytest.fixture()
def graded(tmp_path: Path) -> Path:
    sub = tmp_path / "subs" / "4711"
    sub.mkdir(parents=True)
    (sub / "u1-q13b.csv").write_text(render_csv(load_problem(Q13B)))
    (tmp_path / "roster.csv").write_text("id,name,sis_id,login_id\n4711,Jane Doe,S1,jdoe\n")
    out = tmp_path / "out"
    assert main(["grade", "--problems", str(Q13B), "--submissions", str(tmp_path / "subs"),
                 "--roster", str(tmp_path / "roster.csv"), "--out", str(out), "--jobs", "1"]) == 0
    return out


def test_export_canvas_minimal_file(graded, tmp_path, capsys):
    target = tmp_path / "canvas.csv"
    assert main(["export", "--results", str(graded), "--to", "canvas",
                 "--column", "Lab 3 (123)", "-o", str(target)]) == 0
    lines = target.read_bytes().decode("utf-8").split("\r\n")
    assert lines[0] == "Student,ID,SIS User ID,SIS Login ID,Section,Lab 3 (123)"
    assert lines[2] == "Jane Doe,4711,S1,jdoe,,3"


def test_export_moodle_and_blackboard_to_stdout(graded, capsys):
    assert main(["export", "--results", str(graded), "--to", "moodle", "--moodle-id",
                 "username", "--column", "Lab 3", "-o", "-"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("Username,Lab 3 (Real),Lab 3 (Feedback)") and "jdoe,3," in out
    assert main(["export", "--results", str(graded), "--to", "blackboard", "--column",
                 "Lab 3 |99", "-o", "-"]) == 0
    assert capsys.readouterr().out.startswith('"Username","Lab 3 |99"')


def test_export_errors_exit_2(graded, tmp_path, capsys):
    assert main(["export", "--results", str(tmp_path / "nope"), "--to", "canvas",
                 "--column", "x", "-o", "-"]) == 2
    assert "grader: error:" in capsys.readouterr().err


def test_upload_dry_run_sends_nothing(graded, capsys, monkeypatch):
    monkeypatch.setenv("CANVAS_TOKEN", "secret-token-123")
    assert main(["upload", "canvas", "--results", str(graded), "--api-url",
                 "http://127.0.0.1:9", "--course", "1", "--assignment", "2", "--dry-run"]) == 0
    captured = capsys.readouterr()
    assert "4711" in captured.out and "dry run" in captured.out
    assert "secret-token-123" not in captured.out + captured.err


def test_gradescope_and_prairielearn_modes(tmp_path, capsys):
    problems = tmp_path / "problems"
    problems.mkdir()
    problems.joinpath(Q13B.name).write_bytes(Q13B.read_bytes())
    submission = tmp_path / "submission"
    submission.mkdir()
    (submission / "u1-q13b-bresenham-20-10-30-18.csv").write_text(
        render_csv(load_problem(Q13B)))
    results = tmp_path / "results" / "results.json"
    assert main(["gradescope", "--problems", str(problems), "--submission", str(submission),
                 "--results", str(results)]) == 0
    doc = json.loads(results.read_text())
    assert doc["score"] == 3 and doc["tests"][0]["max_score"] == 3
    pl = tmp_path / "pl" / "results.json"
    assert main(["prairielearn", "--problems", str(problems), "--submission", str(submission),
                 "--results", str(pl)]) == 0
    assert json.loads(pl.read_text())["score"] == 1


def test_gradescope_bundle(tmp_path, capsys):
    target = tmp_path / "autograder.zip"
    assert main(["gradescope-bundle", "--problems", str(Q13B), "-o", str(target)]) == 0
    names = zipfile.ZipFile(target).namelist()
    assert "setup.sh" in names and "run_autograder" in names
    assert any(n.startswith("source/problems/") for n in names)
