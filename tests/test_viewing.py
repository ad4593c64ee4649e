"""Window-to-viewport mapping: hand-worked answers, the corners property, the row-vector
workstation form VT = T·S·T1, bad input, follow-through from a student's own sx and sy,
and the recognised mistakes."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest
from helpers import bank
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.answers import answer_from_bytes, read_answer
from grader.grade import grade
from reference import KINDS, SolverError, solve
from reference.matrix import apply, multiply, transpose

F = Fraction
W2V = KINDS["window_to_viewport"]
DATA = Path(__file__).resolve().parent / "data" / "unit3"
Q3 = {"window": {"xmin": 20, "ymin": 40, "xmax": 80, "ymax": 80},
      "viewport": {"xmin": 30, "ymin": 40, "xmax": 60, "ymax": 70},
      "points": {"P": [30, 80], "Q": [50, 60], "R": [80, 40]}}


def rect(xmin, ymin, xmax, ymax):
    return {"xmin": xmin, "ymin": ymin, "xmax": xmax, "ymax": ymax}


def test_hand_worked_mapping():
    trace = solve(W2V, Q3)
    assert trace.setup == {"sx": F(1, 2), "sy": F(3, 4)}
    assert [(r["point"], r["xv"], r["yv"]) for r in trace.rows] == [
        ("P", 35, 70), ("Q", 45, 55), ("R", 60, 40)]
    assert trace.result["composite"] == ((F(1, 2), 0, 20), (0, F(3, 4), 10), (0, 0, 1))


def test_workstation_row_form_is_t_s_t1_and_the_transpose():
    given_ = {"window": rect(F(1, 2), F(1, 4), 1, F(3, 4)),
              "viewport": rect(100, 200, 500, 500), "points": {"C": [F(3, 4), F(1, 2)]}}
    row = solve(W2V, given_, {"convention": "row"})
    column = solve(W2V, given_)
    t = ((1, 0, 0), (0, 1, 0), (F(-1, 2), F(-1, 4), 1))      # window to the origin
    s = ((800, 0, 0), (0, 600, 0), (0, 0, 1))
    t1 = ((1, 0, 0), (0, 1, 0), (100, 200, 1))               # to the viewport's place
    assert row.result["composite"] == multiply(multiply(t, s), t1)
    assert row.result["composite"] == transpose(column.result["composite"])
    assert row.result["points"] == column.result["points"] == {"C": (300, 350)}


@settings(max_examples=150, deadline=None)
@given(st.lists(st.integers(-50, 50), min_size=8, max_size=8),
       st.sampled_from(["column", "row"]))
def test_window_corners_map_to_viewport_corners(edges, convention):
    w, v = edges[:4], edges[4:]
    if w[0] == w[2] or w[1] == w[3] or v[0] == v[2] or v[1] == v[3]:
        return
    corners = {"LL": [w[0], w[1]], "UR": [w[2], w[3]], "LR": [w[2], w[1]],
               "UL": [w[0], w[3]], "MID": [F(w[0] + w[2], 2), F(w[1] + w[3], 2)]}
    trace = solve(W2V, {"window": rect(*w), "viewport": rect(*v), "points": corners},
                  {"convention": convention})
    assert trace.result["points"] == {
        "LL": (v[0], v[1]), "UR": (v[2], v[3]), "LR": (v[2], v[1]), "UL": (v[0], v[3]),
        "MID": (F(v[0] + v[2], 2), F(v[1] + v[3], 2))}
    composite = trace.result["composite"]
    if convention == "row":
        composite = transpose(composite)
    for name, point in corners.items():
        assert apply(composite, point) == trace.result["points"][name]


def test_a_point_outside_the_window_is_mapped_and_said_to_be_outside():
    p = bank("x-viewport-point-outside-window")
    assert p.trace.result["points"] == {"P": (150, 125), "Q": (220, 90)}
    states = p.trace.states
    assert "outside the window" in W2V.explain(None, states[1])
    assert "outside" not in W2V.explain(None, states[0])


@pytest.mark.parametrize("given_, message", [
    ({**Q3, "window": rect(20, 40, 20, 80)}, "the window has no width"),
    ({**Q3, "window": rect(20, 40, 80, 40)}, "the window has no height"),
    ({**Q3, "viewport": rect(30, 40, 30, 70)}, "the viewport has no width"),
    ({**Q3, "window": {"xmin": 0, "ymin": 0, "xmax": 1}}, "window must be"),
    ({**Q3, "points": {"P": ["a", 1]}}, "must be a number"),
    ({**Q3, "points": {}}, "points must map"),
])
def test_bad_windows_and_points_are_refused(given_, message):
    with pytest.raises(SolverError, match=message):
        solve(W2V, given_)


def test_a_flipped_viewport_is_allowed():
    trace = solve(W2V, {**Q3, "viewport": rect(30, 70, 60, 40)})  # y grows downwards
    assert trace.setup["sy"] == F(-3, 4) and trace.rows[0]["yv"] == 40


def test_round_trip_over_the_trace():
    for problem_id in ("u3-q03-window-to-viewport-mapping", "u3-q04-workstation-row-convention",
                       "u3-q05-window-to-viewport-step-by-step"):
        p = bank(problem_id)
        states = p.trace.states
        for state, nxt in zip(states, (*states[1:], None)):
            rebuilt = W2V.from_row(p.trace.params, W2V.row(state), state)
            assert rebuilt == state and W2V.step(rebuilt) == nxt


def check(problem_id, text):
    p = bank(problem_id)
    result = grade(p, answer_from_bytes(text.encode(), source="a.csv", problem=p))
    return result, {d.code: list(d.rows) for d in result.diagnoses}


def test_rows_from_the_students_own_sx_are_carried():
    # sx = 1 (a slip), sy right: xv = 30 + (xw − 20)·1
    result, _ = check("u3-q03-window-to-viewport-mapping",
                      "sx,1\nsy,0.75\n\npoint,xv,yv\nP,40,70\nQ,60,55\nR,90,40\n")
    assert [s.status for s in result.steps] == ["carried", "carried", "carried"]
    assert result.setup["sx"].status == "wrong" and result.setup["sy"].status == "correct"


@pytest.mark.parametrize("code, table", [
    # sx = 60/30 = 2, sy = 40/30 = 4/3: window over viewport
    ("inverted_scale", "point,xv,yv\nP,50,93.33\nQ,90,66.67\nR,150,40\n"),
    # xv = 30 + xw·sx: the − xwmin forgotten
    ("missing_term", "point,xv,yv\nP,45,100\nQ,55,85\nR,70,70\n"),
    # sx = 3/4 and sy = 1/2 exchanged
    ("swapped_axes", "point,xv,yv\nP,37.5,60\nQ,52.5,50\nR,75,40\n"),
])
def test_each_mistake_is_recognised(code, table):
    result, found = check("u3-q03-window-to-viewport-mapping", table)
    assert found.get(code) == [1, 2, 3]
    assert all(s.status == "wrong" for s in result.steps)


def test_no_mistake_in_a_right_answer_and_each_mistake_has_a_rule():
    result, found = check("u3-q05-window-to-viewport-step-by-step",
                          "point,xv,yv\nA,320,240\nB,480,360\nC,0,480\nD,560,120\n")
    assert found == {} and result.score == result.max_score
    assert all("=" in m.message for m in W2V.mutants)


# --- the bank's Unit 3 explanations, applied to the problems' numbers -------------------------

CASES = [
    # Q3's first formula as printed ((xw − xvmin)/(xvmax − xvmin) on the window's side)
    # gives xv = xw: every xv is wrong, every yv and the setup right.
    ("u3-q03.csv", "u3-q03-window-to-viewport-mapping", ["wrong"] * 3, "2"),
    # Q4's VT = T·S·T1 with row vectors: right.
    ("u3-q04.json", "u3-q04-workstation-row-convention", ["correct"] * 2, "6"),
    # Q5's step-by-step formulas: right.
    ("u3-q05.csv", "u3-q05-window-to-viewport-step-by-step", ["correct"] * 4, "5"),
]


@pytest.mark.parametrize("name, problem_id, expected, score", CASES, ids=[c[0] for c in CASES])
def test_the_banks_unit_3_methods(name, problem_id, expected, score):
    p = bank(problem_id)
    result = grade(p, read_answer(DATA / name, p))
    assert [s.status for s in result.steps] == expected
    assert f"{float(result.score):g}" == score
    assert result.answer.issues == ()


def test_every_unit_3_fixture_is_a_case():
    assert sorted(p.name for p in DATA.iterdir()) == sorted(c[0] for c in CASES)
