"""`grader.lms.gradescope`: the autograder's results.json and the autograder zip."""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import zipfile
from pathlib import Path
from typing import Any

import jsonschema
import pytest

from grader.errors import ProblemFileErrors
from grader.lms import gradescope
from grader.lms.gradescope import build_bundle, run_gradescope

DATA = Path(__file__).resolve().parent / "data" / "gradescope"
PROBLEMS = DATA / "problems"
ROOT = Path(__file__).resolve().parent.parent

FORMATS = ["text", "html", "simple_format", "md", "ansi"]
VISIBILITY = ["hidden", "after_due_date", "after_published", "visible"]

#: Gradescope's results.json (research note §5.2), as a JSON Schema: every key it lists, of
#: the type it gives, and nothing else.
RESULTS_SCHEMA: dict[str, Any] = {
    "type": "object",
    "additionalProperties": False,
    "properties": {
        "score": {"type": "number"},
        "execution_time": {"type": ["number", "string"]},
        "output": {"type": "string"},
        "output_format": {"enum": FORMATS},
        "test_output_format": {"enum": FORMATS},
        "test_name_format": {"enum": FORMATS},
        "visibility": {"enum": VISIBILITY},
        "stdout_visibility": {"enum": VISIBILITY},
        "extra_data": {"type": "object"},
        "tests": {"type": "array", "items": {
            "type": "object",
            "additionalProperties": False,
            "properties": {
                "score": {"type": "number"},
                "max_score": {"type": "number"},
                "status": {"enum": ["passed", "failed"]},
                "name": {"type": "string"},
                "name_format": {"enum": FORMATS},
                "number": {"type": "string"},
                "output": {"type": "string"},
                "output_format": {"enum": FORMATS},
                "tags": {"type": "array", "items": {"type": "string"}},
                "visibility": {"enum": VISIBILITY},
                "extra_data": {"type": "object"},
            },
        }},
        "leaderboard": {"type": "array"},
    },
    # what our grader promises on top of the spec's optional keys
    "required": ["score", "output", "visibility", "stdout_visibility", "tests"],
}
TEST_REQUIRED = ["name", "score", "max_score", "output", "visibility", "status"]


def check_shape(doc: dict[str, Any]) -> None:
    jsonschema.validate(doc, RESULTS_SCHEMA)
    for test in doc["tests"]:
        assert set(TEST_REQUIRED) <= set(test)
        assert "\r" not in test["output"]


@pytest.fixture
def submission(tmp_path: Path) -> Path:
    folder = tmp_path / "submission"
    shutil.copytree(DATA / "submission", folder)
    return folder


def _tests(doc: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {t["extra_data"]["problem"]: t for t in doc["tests"]}


def test_right_wrong_missing_and_unreadable(submission: Path, tmp_path: Path) -> None:
    results = tmp_path / "results" / "results.json"
    logged: list[str] = []
    doc = run_gradescope(PROBLEMS, submission, results, log=logged.append)
    assert json.loads(results.read_text(encoding="utf-8")) == doc
    check_shape(doc)
    tests = _tests(doc)
    assert list(tests) == ["u1-q08-dda-2-2-6-6", "u1-q09-bresenham-2-2-6-6",
                           "x-bresenham-horizontal-1-4-7-4", "x-bresenham-steep-3-2-6-11"]
    assert [t["number"] for t in doc["tests"]] == ["1", "2", "3", "4"]
    right, wrong = tests["u1-q09-bresenham-2-2-6-6"], tests["u1-q08-dda-2-2-6-6"]
    assert (right["score"], right["max_score"], right["status"]) == (4, 4, "passed")
    assert "correct" in right["output"] and "score: 4 / 4" in right["output"]
    assert 0 < wrong["score"] < wrong["max_score"] == 3 and wrong["status"] == "failed"
    assert "wrong" in wrong["output"] and "first mistake" in wrong["output"]
    assert "\033[" not in wrong["output"]                  # no colour codes
    unreadable = tests["x-bresenham-horizontal-1-4-7-4"]
    assert unreadable["score"] == 0 and unreadable["max_score"] == 2
    assert "Could not read your file" in unreadable["output"] and "binary" in unreadable["output"]
    missing = tests["x-bresenham-steep-3-2-6-11"]
    assert missing["score"] == 0 and missing["max_score"] == 4
    assert "No answer file" in missing["output"]
    assert "x-bresenham-steep-3-2-6-11.csv" in missing["output"]
    assert doc["score"] == pytest.approx(4 + wrong["score"])
    assert sum(t["max_score"] for t in doc["tests"]) == 13
    assert doc["visibility"] == "visible" and doc["stdout_visibility"] == "hidden"
    assert all(t["visibility"] == "visible" for t in doc["tests"])
    assert "README.md: ignored" in doc["output"] and "Total:" in doc["output"]
    assert logged == []


def test_after_published_visibility(submission: Path, tmp_path: Path,
                                    monkeypatch: pytest.MonkeyPatch) -> None:
    doc = run_gradescope(PROBLEMS, submission, tmp_path / "r.json",
                         visibility="after_published", log=lambda _: None)
    check_shape(doc)
    assert doc["visibility"] == "after_published"
    assert {t["visibility"] for t in doc["tests"]} == {"after_published"}
    monkeypatch.setenv(gradescope.VISIBILITY_ENV, "hidden")
    doc = run_gradescope(PROBLEMS, submission, tmp_path / "r.json", log=lambda _: None)
    assert doc["visibility"] == "hidden"


def test_a_crash_inside_grading_still_writes_results(submission: Path, tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    import grader.batch

    real = grader.batch.grade_submission

    def broken(problem: Any, sub: Any) -> Any:
        if problem.id == "u1-q08-dda-2-2-6-6":
            raise ZeroDivisionError("boom")
        return real(problem, sub)

    monkeypatch.setattr(grader.batch, "grade_submission", broken)
    logged: list[str] = []
    results = tmp_path / "results.json"
    doc = run_gradescope(PROBLEMS, submission, results, log=logged.append)
    check_shape(doc)
    tests = _tests(json.loads(results.read_text(encoding="utf-8")))
    assert tests["u1-q08-dda-2-2-6-6"]["score"] == 0
    assert "The grader failed" in tests["u1-q08-dda-2-2-6-6"]["output"]
    assert "ZeroDivisionError" in tests["u1-q08-dda-2-2-6-6"]["output"]
    assert tests["u1-q09-bresenham-2-2-6-6"]["score"] == 4      # the others still graded
    assert any("Traceback" in line for line in logged)


def test_a_crash_outside_grading_still_writes_results(submission: Path, tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError("unexpected")

    monkeypatch.setattr(gradescope, "gradescope_results", broken)
    results = tmp_path / "out" / "results.json"
    doc = run_gradescope(PROBLEMS, submission, results, log=lambda _: None)
    check_shape(doc)
    assert doc["score"] == 0 and "internal error (RuntimeError: unexpected)" in doc["output"]
    assert [t["max_score"] for t in doc["tests"]] == [3, 4, 2, 4]   # the points stay the same
    assert json.loads(results.read_text(encoding="utf-8")) == doc


def test_bad_problem_bank_and_no_submission(tmp_path: Path) -> None:
    bad = tmp_path / "problems"
    bad.mkdir()
    (bad / "broken.yaml").write_text("id: [unclosed\n")
    doc = run_gradescope(bad, tmp_path / "nothing", tmp_path / "r.json", log=lambda _: None)
    check_shape(doc)
    assert doc["score"] == 0 and "broken.yaml" in doc["output"]
    doc = run_gradescope(tmp_path / "no-such-folder", tmp_path, tmp_path / "r.json",
                         log=lambda _: None)
    assert doc["score"] == 0 and "could not grade" in doc["output"]
    doc = run_gradescope(PROBLEMS, tmp_path / "no-submission", tmp_path / "r.json",
                         log=lambda _: None)
    check_shape(doc)
    assert doc["score"] == 0 and len(doc["tests"]) == 4
    assert "there is no submission folder" in doc["output"]


def test_nested_duplicate_json_and_symlinked_answers(tmp_path: Path) -> None:
    folder = tmp_path / "sub"
    (folder / "lab").mkdir(parents=True)
    shutil.copy(DATA / "submission" / "u1-q09-bresenham-2-2-6-6.csv", folder / "lab" /
                "U1-Q09-BRESENHAM-2-2-6-6.csv")
    old = folder / "u1-q09-bresenham-2-2-6-6.csv"
    old.write_text("k,p,x,y\n0,1,1,1\n")
    os.utime(old, (1_000_000, 1_000_000))                     # older: not graded
    (folder / "answers.json").write_text(json.dumps({"answers": {
        "x-bresenham-steep-3-2-6-11": {"steps": [{"k": 0, "p": -3, "x": 3, "y": 3}]},
        "nope": {}}}))
    (folder / ".hidden.csv").write_text("k\n")
    (folder / "link.csv").symlink_to(DATA / "submission" / "u1-q08.csv")
    doc = run_gradescope(PROBLEMS, folder, tmp_path / "r.json", log=lambda _: None)
    check_shape(doc)
    tests = _tests(doc)
    assert tests["u1-q09-bresenham-2-2-6-6"]["score"] == 4
    assert tests["u1-q09-bresenham-2-2-6-6"]["extra_data"]["file"] == \
        "lab/U1-Q09-BRESENHAM-2-2-6-6.csv"
    assert "u1-q09-bresenham-2-2-6-6.csv: ignored (another file" in doc["output"]
    assert tests["x-bresenham-steep-3-2-6-11"]["extra_data"]["state"] == "graded"
    assert "answers.json#nope: ignored" in doc["output"]
    assert "link.csv: ignored (a symbolic link)" in doc["output"]
    assert ".hidden" not in doc["output"]


def test_too_large_and_unpermitted_files(submission: Path, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch) -> None:
    import grader.answers

    monkeypatch.setattr(grader.answers, "MAX_ANSWER_BYTES", 80)
    doc = run_gradescope(PROBLEMS, submission, tmp_path / "r.json", log=lambda _: None)
    test = _tests(doc)["u1-q09-bresenham-2-2-6-6"]              # 109 bytes
    assert test["score"] == 0 and "the file is too large" in test["output"]
    assert _tests(doc)["u1-q08-dda-2-2-6-6"]["score"] > 0       # 70 bytes: still graded
    monkeypatch.undo()
    target = submission / "u1-q08.csv"
    target.chmod(0)
    try:
        if os.access(target, os.R_OK):                          # root reads anything
            return
        doc = run_gradescope(PROBLEMS, submission, tmp_path / "r.json", log=lambda _: None)
        test = _tests(doc)["u1-q08-dda-2-2-6-6"]
        assert test["score"] == 0 and "permission denied" in test["output"].lower()
    finally:
        target.chmod(0o644)


# --- the bundle ------------------------------------------------------------------------------

def test_bundle_layout_modes_and_determinism(tmp_path: Path) -> None:
    first = build_bundle([PROBLEMS], tmp_path / "a" / "autograder.zip")
    second = build_bundle(PROBLEMS, tmp_path / "b.zip")
    assert first.read_bytes() == second.read_bytes()
    with zipfile.ZipFile(first) as bundle:
        infos = bundle.infolist()
        names = [i.filename for i in infos]
        assert names == sorted(names)
        assert {"setup.sh", "run_autograder", "source/cg-grader/pyproject.toml",
                "source/cg-grader/README.md", "source/cg-grader/grader/__init__.py",
                "source/cg-grader/grader/cli.py", "source/cg-grader/grader/lms/gradescope.py",
                "source/cg-grader/problems/__init__.py",
                "source/problems/u1-q08-dda-2-2-6-6.yaml",
                "source/problems/x-bresenham-steep-3-2-6-11.yaml"} <= set(names)
        assert any(n.startswith("source/cg-grader/reference/") for n in names)
        assert any(n.startswith("source/cg-grader/grader/templates/") for n in names)
        assert [n for n in names if n.startswith("source/problems/")] == [
            f"source/problems/{p.name}" for p in sorted(PROBLEMS.glob("*.yaml"))]
        assert not [n for n in names if "__pycache__" in n or n.endswith(".pyc")
                    or ".egg-info" in n or "/." in n or n.startswith(".")]
        for info in infos:
            assert info.date_time == (1980, 1, 1, 0, 0, 0)
            mode = info.external_attr >> 16
            assert stat.S_ISREG(mode)
            want = 0o755 if info.filename in ("setup.sh", "run_autograder") else 0o644
            assert stat.S_IMODE(mode) == want, info.filename
        run = bundle.read("run_autograder").decode()
        setup = bundle.read("setup.sh").decode()
    assert run.startswith("#!/usr/bin/env bash\n")
    assert "grader" in run and "gradescope --problems /autograder/source/problems " \
        "--submission /autograder/submission" in run
    assert "--results /autograder/results/results.json" in run
    assert "cd /autograder" in run and "mkdir -p /autograder/results" in run
    assert json.loads(run.split("<<'EOF'\n")[1].split("\nEOF")[0])["score"] == 0
    assert gradescope.VISIBILITY_ENV not in run
    assert setup.startswith("#!/usr/bin/env bash\n")
    assert "pip3 install /autograder/source/cg-grader" in setup
    assert "apt-get install -y python3" in setup
    assert "\r" not in run + setup
    if shutil.which("bash"):
        for script in (run, setup):
            subprocess.run(["bash", "-n"], input=script, text=True, check=True)


def test_bundle_visibility_and_bad_problems(tmp_path: Path) -> None:
    out = build_bundle(PROBLEMS, tmp_path / "v.zip", visibility="after_published")
    with zipfile.ZipFile(out) as bundle:
        run = bundle.read("run_autograder").decode()
    assert f"export {gradescope.VISIBILITY_ENV}=after_published" in run
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "broken.yaml").write_text("kind: nonsense\n")
    with pytest.raises(ProblemFileErrors):
        build_bundle(bad, tmp_path / "x.zip")
    assert not (tmp_path / "x.zip").exists()
    with pytest.raises(Exception, match="not the cg-grader source"):
        build_bundle(PROBLEMS, tmp_path / "y.zip", package_source=tmp_path)


def test_bundled_source_grades_on_its_own(tmp_path: Path, submission: Path) -> None:
    """The zip's source is complete: unpacked elsewhere, it imports and grades."""
    bundle = build_bundle(PROBLEMS, tmp_path / "autograder.zip")
    root = tmp_path / "autograder"
    with zipfile.ZipFile(bundle) as z:
        z.extractall(root)
    code = ("import sys, grader; from grader.lms.gradescope import run_gradescope; "
            "assert grader.__file__.startswith(sys.argv[1]), grader.__file__; "
            "d = run_gradescope(sys.argv[2], sys.argv[3], sys.argv[4], log=print); "
            "print(d['score'])")
    env = {**os.environ, "PYTHONPATH": str(root / "source" / "cg-grader")}
    done = subprocess.run([sys.executable, "-c", code, str(root / "source" / "cg-grader"),
                           str(root / "source" / "problems"), str(submission),
                           str(root / "results" / "results.json")], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    doc = json.loads((root / "results" / "results.json").read_text(encoding="utf-8"))
    check_shape(doc)
    assert doc["score"] > 4
