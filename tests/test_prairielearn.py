"""`grader.lms.prairielearn`: the external grader's results.json (research note §6)."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from grader.lms import gradescope, prairielearn
from grader.lms.prairielearn import run_prairielearn

DATA = Path(__file__).resolve().parent / "data" / "gradescope"
PROBLEMS = DATA / "problems"

#: PrairieLearn's results.json (note §6.2) with what our grader promises in it.
RESULTS_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["gradable", "score", "message", "output", "tests"],
    "properties": {
        "gradable": {"type": "boolean"},
        "score": {"type": "number", "minimum": 0, "maximum": 1},
        "format_errors": {"oneOf": [{"type": "string"},
                                    {"type": "array", "items": {"type": "string"}}]},
        "succeeded": {"type": "boolean"},
        "message": {"type": "string"},
        "output": {"type": "string"},
        "images": {"type": "array"},
        "tests": {"type": "array", "items": {
            "type": "object",
            "required": ["name", "points", "max_points", "output", "message"],
            "properties": {
                "name": {"type": "string"},
                "description": {"type": "string"},
                "points": {"type": "number", "minimum": 0},
                "max_points": {"type": "number", "minimum": 0},
                "message": {"type": "string"},
                "output": {"type": "string"},
                "images": {"type": "array"},
            },
        }},
    },
}


def check_shape(doc: dict[str, Any]) -> None:
    jsonschema.validate(doc, RESULTS_SCHEMA)
    assert math.isfinite(doc["score"])
    for test in doc["tests"]:
        assert test["points"] <= test["max_points"]
        assert "\n" not in test["message"]


@pytest.fixture
def student(tmp_path: Path) -> Path:
    folder = tmp_path / "student"
    shutil.copytree(DATA / "submission", folder)
    return folder


def test_right_wrong_missing_and_unreadable(student: Path, tmp_path: Path) -> None:
    results = tmp_path / "grade" / "results" / "results.json"     # folder created
    doc = run_prairielearn(PROBLEMS, student, results, log=lambda _: None)
    assert json.loads(results.read_text(encoding="utf-8")) == doc
    check_shape(doc)
    assert doc["gradable"] is True
    tests = {t["description"]: t for t in doc["tests"]}
    assert list(tests) == ["u1-q08-dda-2-2-6-6", "u1-q09-bresenham-2-2-6-6",
                           "x-bresenham-horizontal-1-4-7-4", "x-bresenham-steep-3-2-6-11"]
    right, wrong = tests["u1-q09-bresenham-2-2-6-6"], tests["u1-q08-dda-2-2-6-6"]
    assert (right["points"], right["max_points"], right["message"]) == (4, 4, "all correct")
    assert 0 < wrong["points"] < 3 and wrong["message"].startswith("first mistake at row 3")
    assert "wrong" in wrong["output"]
    assert tests["x-bresenham-horizontal-1-4-7-4"]["points"] == 0
    assert "binary" in tests["x-bresenham-horizontal-1-4-7-4"]["message"]
    assert tests["x-bresenham-steep-3-2-6-11"]["message"] == "no answer file for this problem"
    assert doc["score"] == pytest.approx((4 + wrong["points"]) / 13, abs=1e-4)
    assert doc["message"] == f"{4 + wrong['points']:g} / 13 points"
    assert "format_errors" not in doc


def test_nothing_readable_is_not_gradable(tmp_path: Path) -> None:
    folder = tmp_path / "student"
    folder.mkdir()
    shutil.copy(DATA / "submission" / "x-bresenham-horizontal-1-4-7-4.csv", folder)
    doc = run_prairielearn(PROBLEMS, folder, tmp_path / "r.json", log=lambda _: None)
    check_shape(doc)
    assert doc["gradable"] is False and doc["score"] == 0
    assert any("binary" in e for e in doc["format_errors"])
    assert "does not count" in doc["message"]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert run_prairielearn(PROBLEMS, empty, tmp_path / "r.json")["gradable"] is False


def test_a_crash_still_writes_results(student: Path, tmp_path: Path,
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    import grader.batch

    def broken(*args: Any) -> Any:
        raise KeyError("boom")

    monkeypatch.setattr(grader.batch, "grade_submission", broken)
    doc = run_prairielearn(PROBLEMS, student, tmp_path / "r.json", log=lambda _: None)
    check_shape(doc)
    assert doc["gradable"] is False                # a fault of the grader: no attempt used
    assert all("grader failed" in t["message"] for t in doc["tests"][:2])
    monkeypatch.undo()
    original = grader.batch.grade_submission

    def one_broken(problem: Any, sub: Any) -> Any:
        if problem.id == "u1-q08-dda-2-2-6-6":
            raise ValueError("bad")
        return original(problem, sub)

    monkeypatch.setattr(grader.batch, "grade_submission", one_broken)
    doc = run_prairielearn(PROBLEMS, student, tmp_path / "r.json", log=lambda _: None)
    check_shape(doc)
    assert doc["gradable"] is False and "u1-q08-dda-2-2-6-6" in doc["message"]
    assert doc["format_errors"] == ["u1-q08-dda-2-2-6-6: the grader failed on this answer"]

    def worse(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError("unexpected")

    monkeypatch.setattr(prairielearn, "grade_answers", worse)
    results = tmp_path / "r2.json"
    doc = run_prairielearn(PROBLEMS, student, results, log=lambda _: None)
    check_shape(doc)
    assert doc["gradable"] is False and "RuntimeError: unexpected" in doc["message"]
    assert json.loads(results.read_text(encoding="utf-8")) == doc


def test_bad_problems_are_not_gradable(tmp_path: Path, student: Path) -> None:
    doc = run_prairielearn(tmp_path / "no-tests", student, tmp_path / "r.json",
                           log=lambda _: None)
    check_shape(doc)
    assert doc["gradable"] is False and "no such file or folder" in doc["message"]


def test_results_stay_under_one_mebibyte(student: Path, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    real = gradescope.grade_answers

    def verbose(*args: Any, **kwargs: Any) -> Any:
        graded = real(*args, **kwargs)
        for g in graded.problems:
            g.output = "x" * 600_000
        return graded

    monkeypatch.setattr(prairielearn, "grade_answers", verbose)
    results = tmp_path / "r.json"
    doc = run_prairielearn(PROBLEMS, student, results, log=lambda _: None)
    assert results.stat().st_size <= prairielearn.MAX_BYTES
    check_shape(doc)
    assert doc["gradable"] is True and "shortened" in doc["tests"][0]["output"]


def test_default_paths(monkeypatch: pytest.MonkeyPatch, tmp_path: Path, student: Path) -> None:
    assert (prairielearn.TESTS, prairielearn.STUDENT, prairielearn.RESULTS) == \
        ("/grade/tests", "/grade/student", "/grade/results/results.json")
    monkeypatch.setattr(prairielearn, "TESTS", str(PROBLEMS))
    monkeypatch.setattr(prairielearn, "STUDENT", str(student))
    monkeypatch.setattr(prairielearn, "RESULTS", str(tmp_path / "results" / "results.json"))
    doc = prairielearn.run_prairielearn_default(log=lambda _: None)
    assert doc["gradable"] is True
    assert (tmp_path / "results" / "results.json").is_file()
