"""The question bank's own worked Unit-1 answers, typed as a student would (their own
headings, worked cells), graded. Several are wrong; each case says where.

Legend for the statuses: C correct, ~ carried, W wrong, M missing, X extra.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from helpers import bank

from grader.answers import read_answer
from grader.grade import grade
from grader.report import score_text

DATA = Path(__file__).resolve().parent / "data" / "bank"
LETTER = {"correct": "C", "carried": "~", "wrong": "W", "missing": "M", "extra": "X"}

CASES = [
    # Q8 gives dx, dy, steps, increments and the point list, but no step table.
    ("u1-q08.csv", "u1-q08-dda-2-2-6-6", "M M M M M", {}, "1.2"),
    # Q9: right, but its table of current points has a 5th decision, p_4, at the end point.
    ("u1-q09.csv", "u1-q09-bresenham-2-2-6-6", "C C C C X", {"past_termination": [5]}, "3.7"),
    # Q10: p_6 = 3 (it is 5; 3 is what the update gives with the old y and the new x, but
    # the same table uses the new y at k = 4, so no systematic mistake is claimed); then a
    # row past x >= y. The pixel (7, 7) is still right.
    ("u1-q10.tsv", "u1-q10-midpoint-circle-r10-center-1-1", "C C C C C C W X",
     {"past_termination": [8]}, "5.35"),
    # Q11: p1_1 = -260 (the + ry² is missing), p1_2 = -152 (old x), then slips on every row;
    # region 1 runs one row too far and region 2 is never done.
    ("u1-q11.tsv", "u1-q11-midpoint-ellipse-8-6", "C W W W W W W W M M M",
     {"missing_term": [2], "old_coordinate_in_update": [3]}, "2.08"),
    # Q12 a-c: right (6.5 plots 7 with round half up); numbered from 1.
    ("u1-q12a.csv", "u1-q12a-dda-5-6-8-12", "C C C C C C C", {}, "2"),
    ("u1-q12b.csv", "u1-q12b-dda-5-6-13-10", "C C C C C C C C C", {}, "2"),
    ("u1-q12c.csv", "u1-q12c-dda-1-7-11-17", "C C C C C C C C C C C", {}, "2"),
    # Q13 a-b: right.
    ("u1-q13a.csv", "u1-q13a-bresenham-9-18-14-22", "C C C C C", {}, "3"),
    ("u1-q13b.csv", "u1-q13b-bresenham-20-10-30-18", "C C C C C C C C C C", {}, "3"),
    # Q14a: p_6 = 8 + 10 - 18 + 5 written as -5 (it is 5), carried to (8, 7), then three
    # rows past x >= y.
    ("u1-q14a.csv", "u1-q14a-midpoint-circle-r10", "C C C C C C W ~ X X X",
     {"sign_error": [7], "past_termination": [9, 10, 11]}, "2.11"),
    # Q14b: the same slip; its table stops where its own path ends.
    ("u1-q14b.csv", "u1-q14b-midpoint-circle-r10-center-4-m4", "C C C C C C W ~",
     {"sign_error": [7]}, "2.63"),
    # Q15a: right up to (6, 5), then two rows past x >= y; its list of symmetric points
    # misses (-8, 0) at the start.
    ("u1-q15a.csv", "u1-q15a-bresenham-circle-r8", "C C C C C C X X",
     {"past_termination": [7, 8], "missing_symmetry": []}, "2.69"),
]


@pytest.mark.parametrize("name, problem_id, expected, diagnoses, score", CASES,
                         ids=[c[0] for c in CASES])
def test_bank_answer(name, problem_id, expected, diagnoses, score):
    problem = bank(problem_id)
    result = grade(problem, read_answer(DATA / name, problem))
    assert " ".join(LETTER[s.status] for s in result.steps) == expected
    assert {d.code: list(d.rows) for d in result.diagnoses} == diagnoses
    assert score_text(result.score) == score
    assert result.answer.issues == ()


def test_every_worked_unit_1_answer_is_a_fixture():
    assert sorted(p.name for p in DATA.iterdir()) == sorted(c[0] for c in CASES)
