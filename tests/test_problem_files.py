"""Problem files: the bank validates, and every bad file is refused with its path, its line
and what is wrong, through the CLI with exit 2 and no traceback."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from grader.cli import main
from grader.errors import ProblemFileErrors
from grader.problem import load_problem, load_problems
from grader.schema import build_problem_schema
from problems import BANK_DIR, SCHEMA_PATH, bank_files
from reference import KINDS

ROOT = Path(__file__).resolve().parent.parent


def test_the_shipped_schema_is_generated_from_the_kinds():
    assert json.loads(SCHEMA_PATH.read_text(encoding="utf-8")) == build_problem_schema()
    assert set(build_problem_schema()["properties"]["kind"]["enum"]) == set(KINDS)


def test_the_bank_validates_and_covers_unit_1():
    problems, issues = load_problems([BANK_DIR])
    assert issues == []
    ids = {p.id for p in problems}
    for question in ("q08", "q09", "q10", "q11", "q12a", "q12b", "q12c", "q13a", "q13b",
                     "q14a", "q14b", "q15a", "q15b"):
        assert any(i.startswith(f"u1-{question}-") for i in ids), question
    for path in bank_files():
        assert load_problem(path).id == path.stem  # the file is named after its id


BAD = {
    "syntax": ("kind: bresenham_line\ngiven: {start: [20, 10], end: [30, 18]\n",
               "YAML syntax error", 3),
    "unknown-kind": ("kind: bresenhem_line\ngiven: {start: [1, 1], end: [2, 2]}\n",
                     "kind: 'bresenhem_line' is not allowed; expected one of", 1),
    "missing-given": ("kind: bresenham_line\n", "missing required key 'given'", 1),
    "missing-end": ("kind: bresenham_line\ngiven:\n  start: [1, 1]\n",
                    "given: missing required key 'end'", 2),
    "ill-typed-point": ("kind: bresenham_line\ngiven:\n  start: [1, 1]\n  end: [2, x]\n",
                        "given.end[1]: must be an integer, not a string 'x'", 4),
    "short-point": ("kind: dda_line\ngiven: {start: [1], end: [2, 2]}\n",
                    "given.start: [1] must have at least 2 items", 2),
    "negative-radius": ("kind: midpoint_circle\ngiven: {radius: -3}\n",
                        "given.radius: -3 must be at least 0", 2),
    "typo-key": ("kind: midpoint_circle\ngiven: {radius: 3}\ntolerence: {abs: 0.1}\n",
                 "unknown key 'tolerence' (did you mean 'tolerance'?)", 1),
    "bad-option": ("kind: dda_line\ngiven: {start: [1, 1], end: [5, 2]}\n"
                   "options: {rounding: nearest}\n",
                   "options.rounding: 'nearest' is not allowed; expected one of half_up", 3),
    "flat-ellipse": ("kind: midpoint_ellipse\ngiven: {rx: 0, ry: 4}\n",
                     "given.rx: 0 must be at least 1", 2),
    "runaway": ("kind: midpoint_circle\ngiven: {radius: 100000000}\n",
                "rows, more than the 1,000,000 allowed", 2),
    "shares": ("kind: midpoint_circle\ngiven: {radius: 3}\nrubric: {setup: 0.5}\n",
               "rubric: setup + steps + result must add up to 1, not 1.3", 3),
    "rubric-field": ("kind: midpoint_circle\ngiven: {radius: 3}\nrubric:\n  fields: {q: 2}\n",
                     "rubric.fields.q: unknown field 'q'", 4),
    "python-tag": ("kind: !!python/object/apply:os.system ['touch {canary}']\n"
                   "given: {radius: 3}\n",
                   "tag '!!python/object/apply:os.system' is not allowed", 1),
    "python-name": ("kind: midpoint_circle\ngiven: !!python/name:os.system\n",
                    "is not allowed", 2),
    "not-a-mapping": ("- kind: midpoint_circle\n", "a problem file holds a mapping", 1),
    "empty": ("", "the file is empty", None),
    "bomb": ("a: &a [x, x, x, x, x, x, x, x, x]\n"
             + "".join(f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}, *{chr(97 + i)}, "
                       f"*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}, "
                       f"*{chr(97 + i)}, *{chr(97 + i)}, *{chr(97 + i)}]\n" for i in range(8))
             + "kind: midpoint_circle\ngiven: {radius: 3}\n", "YAML bomb", None),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_problem_files_are_refused_with_path_and_line(name, tmp_path, capsys):
    text, message, line = BAD[name]
    canary = tmp_path / "canary"
    path = tmp_path / f"{name}.yaml"
    path.write_text(text.replace("{canary}", str(canary)), encoding="utf-8")
    started = time.perf_counter()
    code = main(["validate", str(path)])
    elapsed = time.perf_counter() - started
    err = capsys.readouterr().err
    assert code == 2
    assert message in err
    expected_prefix = f"grader: error: {path}:{line}:" if line else f"grader: error: {path}:"
    assert expected_prefix in err
    assert "Traceback" not in err
    assert not canary.exists()  # nothing in the file was executed
    assert elapsed < 1.0


def test_validate_lists_every_bad_file_and_still_passes_the_good(tmp_path, capsys):
    (tmp_path / "good.yaml").write_text("kind: midpoint_circle\ngiven: {radius: 3}\n")
    (tmp_path / "bad-one.yaml").write_text("kind: nope\ngiven: {}\n")
    (tmp_path / "bad-two.yaml").write_text("kind: midpoint_circle\ngiven: {radius: x}\n")
    code = main(["validate", str(tmp_path)])
    captured = capsys.readouterr()
    assert code == 2
    assert "bad-one.yaml:1:" in captured.err and "bad-two.yaml:2:" in captured.err
    assert "ok  " in captured.out and "good.yaml" in captured.out


def test_duplicate_ids_are_refused(tmp_path, capsys):
    for name in ("a", "b"):
        (tmp_path / f"{name}.yaml").write_text(
            "id: same\nkind: midpoint_circle\ngiven: {radius: 3}\n")
    assert main(["validate", str(tmp_path)]) == 2
    assert "id 'same' is already used by" in capsys.readouterr().err


def test_a_file_with_several_problems_reports_all(tmp_path):
    path = tmp_path / "many.yaml"
    path.write_text("kind: bresenham_line\ngiven:\n  start: [1, y]\n  end: [2]\nmarks: -1\n")
    with pytest.raises(ProblemFileErrors) as info:
        load_problem(path)
    lines = str(info.value).splitlines()
    assert len(lines) == 3
    assert [line.split(":")[1] for line in lines] == ["3", "4", "5"]


def test_missing_file_and_missing_path(tmp_path, capsys):
    assert main(["solve", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml: no such file" in capsys.readouterr().err
    assert main(["validate", str(tmp_path / "nothing")]) == 2
    assert "no such file or folder" in capsys.readouterr().err


def test_bad_arguments_exit_2_with_a_message(capsys):
    assert main(["solve"]) == 2
    assert "grader: error:" in capsys.readouterr().err
    assert main(["solve", "x.yaml", "--format", "pdf"]) == 2
    assert "invalid choice: 'pdf'" in capsys.readouterr().err


def test_a_real_process_prints_no_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("kind: !!python/object/new:os.system [echo hi]\n")
    run = subprocess.run([sys.executable, "-m", "grader", "validate", str(path)],
                         capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert run.returncode == 2
    assert run.stderr.startswith(f"grader: error: {path}:1:")
    assert "Traceback" not in run.stderr and run.stdout == ""
