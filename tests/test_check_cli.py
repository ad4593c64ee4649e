"""`grader check` end to end: exit codes, the named file, never a traceback; the JSON
and HTML outputs; `solve` output graded back to full marks; validate's self-test."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import BANK

from grader.cli import main

ROOT = Path(__file__).resolve().parent.parent
Q13B = BANK / "unit1" / "u1-q13b-bresenham-20-10-30-18.yaml"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "grader", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_what_solve_prints_is_an_answer_with_full_marks(fmt, tmp_path, capsys):
    assert main(["solve", str(Q13B), "--format", fmt]) == 0
    path = tmp_path / f"key.{fmt}"
    path.write_text(capsys.readouterr().out, encoding="utf-8")
    assert main(["check", str(Q13B), str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["score"] == doc["max_score"] == 3


def test_check_prints_the_table_and_writes_html(tmp_path, capsys):
    answer = tmp_path / "mine.csv"
    answer.write_text("k,p,x,y\n0,6,21,11\n1,2,22,12\n2,-2,23,13\n3,14,24,13\n", encoding="utf-8")
    report = tmp_path / "out" / "report.html"
    assert main(["check", str(Q13B), str(answer), "--html", str(report)]) == 0
    out = capsys.readouterr().out
    assert "first mistake" in out and "missing" in out and "score:" in out
    html = report.read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>") and "<svg" in html


BAD_ANSWERS = {
    "empty.csv": (b"", "the file is empty"),
    "binary.csv": (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + bytes(range(256)), "not a text file"),
    "noheader.csv": (b"hello,world\n1,2\n", "no step table found"),
    "bad.json": (b'{"steps": [1, 2', ""),
}


@pytest.mark.parametrize("name", sorted(BAD_ANSWERS))
def test_unreadable_answers_exit_1_naming_the_file(name, tmp_path):
    data, message = BAD_ANSWERS[name]
    path = tmp_path / name
    path.write_bytes(data)
    run_ = run("check", str(Q13B), str(path))
    assert run_.returncode == 1
    assert run_.stderr.startswith(f"grader: error: {path}")
    assert message in run_.stderr
    assert "Traceback" not in run_.stderr and run_.stdout == ""


def test_a_missing_answer_file_exits_1(tmp_path):
    run_ = run("check", str(Q13B), str(tmp_path / "nope.csv"))
    assert run_.returncode == 1 and "nope.csv" in run_.stderr and "Traceback" not in run_.stderr


def test_a_bad_problem_exits_2_even_with_a_good_answer(tmp_path):
    problem = tmp_path / "p.yaml"
    problem.write_text("kind: nope\n")
    answer = tmp_path / "a.csv"
    answer.write_text("k,p,x,y\n0,6,21,11\n")
    run_ = run("check", str(problem), str(answer))
    assert run_.returncode == 2 and "p.yaml:1:" in run_.stderr


def test_cells_that_cannot_be_read_are_named_and_the_rest_is_graded(tmp_path, capsys):
    answer = tmp_path / "a.csv"
    answer.write_text("k,p,x,y\n0,6,21,11\n1,six,22,12\n2,__import__('os').system('x'),23,12\n")
    assert main(["check", str(Q13B), str(answer), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert any(f"{answer}:3:" in issue for issue in doc["issues"])
    assert any(f"{answer}:4:" in issue for issue in doc["issues"])
    assert doc["steps"][0]["status"] == "correct"
    assert doc["steps"][1]["fields"]["p"]["status"] == "unreadable"


def test_validate_grades_each_problems_own_answer_key(capsys):
    assert main(["validate", str(BANK)]) == 0
    out = capsys.readouterr().out
    assert "answer key earns full marks" in out
