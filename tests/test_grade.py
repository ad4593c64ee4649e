"""Grading: statuses, follow-through, alignment, scoring and every diagnosis code, on
small hand-checked tables."""

from __future__ import annotations

from fractions import Fraction

import pytest
from helpers import answer, bank, problem, reference_answer

from grader.answer import Answer, AnswerRow, Cell
from grader.grade import grade
from grader.problem import load_problems
from problems import BANK_DIR

F = Fraction
KPXY = ("k", "p", "x", "y")


def round_2(value):
    return F(int(value * 100 + F(1, 2)), 100)


def statuses(result):
    return [s.status for s in result.steps]


def codes(result):
    return {d.code: list(d.rows) for d in result.diagnoses}


# --- full marks ---------------------------------------------------------------------------

@pytest.mark.parametrize("p", load_problems([BANK_DIR])[0], ids=lambda p: p.id)
def test_the_reference_table_earns_full_marks(p):
    result = grade(p, reference_answer(p))
    assert result.score == result.max_score == p.marks
    assert set(statuses(result)) <= {"correct"}
    assert result.diagnoses == ()


def test_a_correct_table_alone_earns_full_marks():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    bare = answer(KPXY, [[r[f] for f in KPXY] for r in p.trace.rows])
    result = grade(p, bare)
    assert result.score == 3
    assert result.setup["p0"].status == "correct"  # read from the first row
    assert result.parts["setup"].graded


# --- statuses and follow-through ----------------------------------------------------------

def test_a_slip_is_carried_forward_and_the_result_stays_strict():
    # The bank's Q14a: p_6 = 8 + 10 − 18 + 5 written as −5 (it is 5), then on past x >= y.
    p = bank("u1-q14a-midpoint-circle-r10")
    rows = [(0, -9, 1, 10), (1, -6, 2, 10), (2, -1, 3, 10), (3, 6, 4, 9), (4, -3, 5, 9),
            (5, 8, 6, 8), (6, -5, 7, 8), (7, 10, 8, 7), (8, 3, 9, 6), (9, 7, 10, 5)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result) == ["correct"] * 6 + ["wrong", "carried", "extra", "extra"]
    wrong = result.steps[6]
    assert wrong.fields["p"].expected == 5 and wrong.fields["p"].got == -5
    assert "p_6 = p_5 + 2x_6 + 1 − 2y_6 = 8 + 12 + 1 − 16 = 5" in wrong.message
    assert result.follow_through
    assert codes(result) == {"sign_error": [7], "past_termination": [9, 10]}
    # steps: 6 right rows of 7, two extra rows at half a row each: (6 − 1) / 7 of 1.8
    assert result.parts["steps"].score == F(18, 10) * F(5, 7)
    # the result is strict: the pixels of every row, mirrored, against the reference's
    mine = {q for x, y in [(0, 10)] + [(r[2], r[3]) for r in rows]
            for q in [(x, y), (-x, y), (x, -y), (-x, -y), (y, x), (-y, x), (y, -x), (-y, -x)]}
    ref = set(p.trace.result["pixels"])
    assert result.result.credit == F(len(mine & ref), len(mine | ref)) < 1
    assert result.score == round_2(F(6, 10) + F(18, 10) * F(5, 7) + F(6, 10) * result.result.credit)


def test_carried_rows_earn_the_follow_through_share():
    p = problem("kind: bresenham_line\ngiven: {start: [0, 0], end: [4, 2]}\nmarks: 10\n")
    rows = [(0, 0, 1, 1), (1, -4, 2, 0), (2, 0, 3, 1), (3, -4, 4, 1)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result) == ["correct", "wrong", "carried", "carried"]
    # x weighs 0 (it counts), p and y 1 each: the carried rows have p right, y carried
    assert [s.credit for s in result.steps] == [1, F(1, 2), F(3, 4), F(3, 4)]
    assert result.parts["steps"].score == 6 * (1 + F(1, 2) + F(3, 4) + F(3, 4)) / 4


def test_rows_the_students_own_path_needs_after_the_reference_ends_are_carried():
    p = problem("kind: midpoint_circle\ngiven: {radius: 10}\n")
    rows = [(0, -9, 1, 10), (1, -6, 2, 10), (2, -1, 3, 10), (3, 6, 4, 9), (4, -3, 5, 9),
            (5, 8, 6, 8), (6, -5, 7, 8), (7, 10, 8, 7)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result)[-1] == "carried"
    assert result.steps[-1].reference is None and result.steps[-1].credit == 0
    assert "own path still needs" in result.steps[-1].message


def test_a_wrong_first_decision_is_marked_once_and_carried_after():
    p = problem("kind: bresenham_line\ngiven: {start: [20, 10], end: [30, 18]}\n")
    # p0 = 2dx − dy = 12 by mistake, then the rules applied correctly from it
    rows, x, y, d = [], 20, 10, 12
    for k in range(10):
        x, y = x + 1, y + (1 if d >= 0 else 0)
        rows.append((k, d, x, y))
        d += 16 - (20 if d >= 0 else 0)
    result = grade(p, answer(KPXY, rows))
    assert result.setup["p0"].status == "wrong"
    assert statuses(result)[0] == "carried"  # row 0 follows from the student's own p0
    assert "wrong_p0" in codes(result)


# --- alignment ------------------------------------------------------------------------------

def test_a_table_numbered_from_1_is_read_as_from_0():
    p = bank("u1-q12a-dda-5-6-8-12")
    rows = [(k + 1, r["x"], r["y"], r["plot_x"], r["plot_y"]) for k, r in enumerate(p.trace.rows)]
    result = grade(p, answer(("k", "x", "y", "plot_x", "plot_y"), rows))
    assert result.k_offset == 1
    assert set(statuses(result)) == {"correct"} and result.score == p.marks


def test_a_missing_row_does_not_shift_the_rest():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    rows = [[r[f] for f in KPXY] for r in p.trace.rows]
    del rows[4]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result) == ["correct"] * 4 + ["missing"] + ["correct"] * 5


def test_a_missing_row_without_step_numbers_is_found_too():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    rows = [[r[f] for f in ("p", "x", "y")] for r in p.trace.rows]
    del rows[3]
    result = grade(p, answer(("p", "x", "y"), rows))
    assert statuses(result) == ["correct"] * 3 + ["missing"] + ["correct"] * 6


def test_a_duplicated_row_is_extra():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    rows = [[r[f] for f in KPXY] for r in p.trace.rows]
    rows.insert(3, list(rows[2]))
    result = grade(p, answer(KPXY, rows))
    assert statuses(result).count("extra") == 1
    assert statuses(result).count("correct") == 10
    assert result.parts["steps"].score < result.parts["steps"].max_score


def test_unreadable_and_blank_cells_are_wrong_but_named():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    cells = [{f: Cell(r[f]) for f in KPXY} for r in p.trace.rows]
    cells[2]["p"] = Cell(None, text="six", error="'six' is not a number")
    cells[3]["y"] = Cell(None)
    result = grade(p, Answer("a.csv", tuple(AnswerRow(c) for c in cells), fields=KPXY))
    assert result.steps[2].fields["p"].status == "unreadable"
    assert result.steps[3].fields["y"].status == "blank"
    assert statuses(result)[2:4] == ["wrong", "wrong"]
    assert statuses(result)[4] == "correct"  # the path goes on from the filled-in values


# --- scoring --------------------------------------------------------------------------------

def test_without_setup_lines_the_setup_share_goes_to_the_other_parts():
    p = bank("u1-q12a-dda-5-6-8-12")  # DDA has no decision parameter to read from row 0
    fields = ("k", "x", "y", "plot_x", "plot_y")
    result = grade(p, answer(fields, [[r[f] for f in fields] for r in p.trace.rows]))
    assert not result.parts["setup"].graded
    assert result.parts["steps"].max_score == F(2) * F(6, 8)
    assert result.parts["result"].max_score == F(2) * F(2, 8)
    assert result.score == 2


def test_a_wrong_setup_value_costs_the_setup_part():
    p = bank("u1-q12a-dda-5-6-8-12")
    fields = ("k", "x", "y", "plot_x", "plot_y")
    rows = [[r[f] for f in fields] for r in p.trace.rows]
    result = grade(p, answer(fields, rows, setup={"dx": 3, "dy": 6, "steps": 3}))
    assert result.setup["steps"].status == "wrong"
    assert result.parts["setup"].score == F(4, 10) * F(2, 3)


def test_required_setup_values_that_are_not_given_score_0():
    p = problem("kind: bresenham_line\ngiven: {start: [20, 10], end: [30, 18]}\n"
                "rubric: {require: [dx, dy]}\n")
    result = grade(p, answer(KPXY, [[r[f] for f in KPXY] for r in p.trace.rows]))
    assert result.setup["dx"].status == "missing" and result.setup["dy"].status == "missing"
    assert result.parts["setup"].score == F(2) * F(1, 3)


def test_rubric_field_weights_override_the_kinds():
    p = problem("kind: bresenham_line\ngiven: {start: [0, 0], end: [4, 2]}\n"
                "rubric: {fields: {p: 3, y: 1}}\n")
    rows = [(0, 0, 1, 1), (1, -4, 2, 2), (2, 0, 3, 2), (3, -4, 4, 2)]  # y slip at k = 1
    result = grade(p, answer(KPXY, rows))
    assert result.steps[1].credit == F(3, 4)


def test_extra_rows_never_push_the_steps_part_below_zero():
    p = problem("kind: bresenham_line\ngiven: {start: [0, 0], end: [2, 1]}\n")
    rows = [(0, 0, 1, 1), (1, -2, 2, 1)] + [(k, 0, 3 + k, 2) for k in range(2, 12)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result).count("extra") == 10
    assert result.parts["steps"].score == 0


def test_scores_round_half_up_to_2_decimals():
    p = problem("kind: bresenham_line\ngiven: {start: [0, 0], end: [4, 2]}\nmarks: 1\n")
    result = grade(p, answer(KPXY, [(0, 0, 1, 1), (1, -4, 2, 0)]))
    assert result.score == F(round(float(result.score) * 100), 100)
    assert result.score.denominator in (1, 2, 4, 5, 10, 20, 25, 50, 100)


def test_the_same_inputs_give_the_same_score():
    p = bank("u1-q14a-midpoint-circle-r10")
    rows = [(0, -9, 1, 10), (1, -6, 2, 10), (2, -1, 3, 10), (3, 6, 4, 9), (4, -3, 5, 9)]
    first = grade(p, answer(KPXY, rows))
    assert all(grade(p, answer(KPXY, rows)).score == first.score for _ in range(5))


# --- diagnoses: one test per code ------------------------------------------------------------

def dda_answer(p, plots):
    fields = ("k", "x", "y", "plot_x", "plot_y")
    return answer(fields, [(r["k"], r["x"], r["y"], px, py)
                           for r, (px, py) in zip(p.trace.rows, plots)])


def test_half_even_rounding():
    p = bank("u1-q12a-dda-5-6-8-12")
    plots = [(5, 6), (6, 7), (6, 8), (6, 9), (7, 10), (8, 11), (8, 12)]  # round(6.5) = 6
    result = grade(p, dda_answer(p, plots))
    assert statuses(result)[3] == "wrong"
    assert codes(result) == {"half_even_rounding": [4]}
    assert "6.5 plots 7" in result.diagnoses[0].message


def test_truncated_rounding():
    p = bank("x-dda-steep-1-1-4-9")  # x = 1.375, 1.75, 2.125, 2.5 ...
    plots = [(int(r["x"]), r["plot_y"]) for r in p.trace.rows]
    result = grade(p, dda_answer(p, plots))
    assert "truncated_rounding" in codes(result)
    assert codes(result)["truncated_rounding"] == [s.row for s in result.steps
                                                  if s.status == "wrong"]


def test_truncated_rounding_towards_zero_for_negative_positions():
    p = bank("x-dda-negative-0-0-m5-m3")
    half = F(1, 2)
    plots = [(int(r["x"] + half), int(r["y"] + half)) for r in p.trace.rows]  # (int)(v + .5)
    result = grade(p, dda_answer(p, plots))
    assert codes(result) == {"truncated_rounding": [2, 3, 4, 5, 6]}
    assert "truncates towards zero" in result.diagnoses[0].message


def test_wrong_p0_five_fourths_where_one_minus_r_is_set():
    p = problem("kind: midpoint_circle\ngiven: {radius: 10}\n")
    quarter = F(1, 4)
    rows = [(k, r["p"] + quarter, r["x"], r["y"]) for k, r in enumerate(p.trace.rows)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result) == ["carried"] * 7
    assert result.setup["p0"].status == "wrong"
    assert codes(result) == {"wrong_p0": [1]}
    assert result.diagnoses[0].message.startswith("p0 should be -9 (p0 = 1 − r)")


def test_old_coordinate_in_update():
    p = bank("u1-q14a-midpoint-circle-r10")
    # p_{k+1} = p_k + 2x_k + 1 (− 2y_k), worked by hand from (0, 10)
    rows = [(0, -9, 1, 10), (1, -8, 2, 10), (2, -5, 3, 10), (3, 0, 4, 9), (4, -13, 5, 9),
            (5, -4, 6, 9), (6, 7, 7, 8), (7, 2, 8, 7)]
    result = grade(p, answer(KPXY, rows))
    assert codes(result)["old_coordinate_in_update"] == [2, 3, 4, 5, 6, 7, 8]


def test_new_coordinate_in_update_bresenham_circle_post_increment():
    # The GfG post-increment form; the same numbers are printed in course slides.
    p = problem("kind: bresenham_circle\ngiven: {radius: 10}\n")
    rows = [(0, -17, 1, 10), (1, -7, 2, 10), (2, 7, 3, 9), (3, -7, 4, 9), (4, 15, 5, 8),
            (5, 13, 6, 7), (6, 19, 7, 6)]
    result = grade(p, answer(("k", "d", "x", "y"), rows))
    assert codes(result)["new_coordinate_in_update"] == [2, 3, 4, 5, 6, 7]


def test_missing_term_in_the_ellipse_update():
    p = problem("kind: midpoint_ellipse\ngiven: {rx: 8, ry: 6}\n")
    # region 1 without the + ry² term: −332, −332 + 72 = −260, −260 + 144 = −116 ...
    rows = [(1, 0, -332, 1, 6), (1, 1, -260, 2, 6), (1, 2, -116, 3, 6), (1, 3, 100, 4, 5)]
    result = grade(p, answer(("region", "k", "p", "x", "y"), rows))
    assert codes(result)["missing_term"] == [2, 3, 4]


def test_sign_error_bresenham_going_down():
    p = bank("x-bresenham-negative-slope-2-9-10-4")
    rows = [(0, 2, 3, 10), (1, -4, 4, 10), (2, 6, 5, 11)]  # y moved up instead of down
    result = grade(p, answer(KPXY, rows))
    assert codes(result)["sign_error"] == [1, 3]


def test_swapped_axes_steep_line_driven_along_x():
    p = bank("x-bresenham-steep-3-2-6-11")
    rows = [(0, 15, 4, 3), (1, 27, 5, 4), (2, 39, 6, 5)]
    result = grade(p, answer(KPXY, rows))
    assert statuses(result) == ["carried", "wrong", "wrong"] + ["missing"] * 6
    assert codes(result)["swapped_axes"] == [1, 2, 3]
    assert "wrong_p0" in codes(result)


def test_swapped_axes_in_a_point():
    p = bank("u1-q14a-midpoint-circle-r10")
    rows = [(0, -9, 1, 10), (1, -6, 10, 2)]
    assert codes(grade(p, answer(KPXY, rows)))["swapped_axes"] == [2]


def test_wrong_tie_rule():
    p = bank("x-bresenham-tie-2-3-12-8")
    rows, x, y, d = [], 2, 3, 0
    for k in range(10):  # the `p > 0` rule
        x, y = x + 1, y + (1 if d > 0 else 0)
        rows.append((k, d, x, y))
        d += 10 - (20 if d > 0 else 0)
    result = grade(p, answer(KPXY, rows))
    assert "wrong_tie_rule" in codes(result)


def test_past_termination():
    p = bank("u1-q15a-bresenham-circle-r8")
    rows = [(0, -13, 1, 8), (1, -7, 2, 8), (2, 3, 3, 7), (3, -11, 4, 7), (4, 7, 5, 6),
            (5, 5, 6, 5), (6, 11, 7, 4), (7, 25, 8, 3)]
    result = grade(p, answer(("k", "d", "x", "y"), rows))
    assert statuses(result) == ["correct"] * 6 + ["extra", "extra"]
    assert codes(result) == {"past_termination": [7, 8]}


def test_not_translated():
    p = bank("u1-q14b-midpoint-circle-r10-center-4-m4")
    own_frame = [(x - 4, y + 4) for x, y in p.trace.result["pixels"]]
    result = grade(p, answer(KPXY, [[r[f] for f in KPXY] for r in p.trace.rows],
                             pixels=own_frame))
    assert "not_translated" in codes(result)
    assert result.parts["result"].score == 0 or result.result.credit < 1


def test_missing_symmetry():
    p = bank("u1-q14a-midpoint-circle-r10")
    octant = [(0, 10)] + [(r["x"], r["y"]) for r in p.trace.rows]
    result = grade(p, answer(KPXY, [[r[f] for f in KPXY] for r in p.trace.rows],
                             pixels=octant))
    assert "missing_symmetry" in codes(result)


def test_arithmetic_error_in_a_worked_cell():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    cells = [{f: Cell(r[f]) for f in KPXY} for r in p.trace.rows]
    cells[1]["p"] = Cell(-2, text="6 + 2*8 - 2*10 = -2", parts=(2, -2))
    result = grade(p, Answer("a.csv", tuple(AnswerRow(c) for c in cells), fields=KPXY))
    assert codes(result)["arithmetic_error"] == [2]
