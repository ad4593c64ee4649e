"""2D and 3D transformations (and the exact numbers under them) against hand-worked
answers, properties of the geometry, bad input, follow-through and recognised mistakes."""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from helpers import bank, problem
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.answers import answer_from_bytes, read_answer
from grader.cells import parse_cell
from grader.diagnose import replay
from grader.grade import grade
from grader.problem import ProblemFileErrors
from reference import KINDS, SolverError, solve
from reference.matrix import apply, apply_row, identity, inverse, multiply, transpose
from reference.surd import SQRT2, SQRT3, SQRT6, Surd, cos_deg, normalize, sign, sin_deg, sqrt
from reference.transform_common import point_index

F = Fraction
T2, T3 = KINDS["transform_2d"], KINDS["transform_3d"]
DATA = Path(__file__).resolve().parent / "data" / "unit2"


def final(kind, points, operations, options=None):
    return solve(kind, {"points": points, "operations": operations}, options).result["points"]


def coords(kind, points, operations, options=None):
    trace = solve(kind, {"points": points, "operations": operations}, options)
    return [(r["step"], r["point"], *(r[a] for a in "xyz" if a in r)) for r in trace.rows]


def near(a, b, tol=1e-9):
    return all(abs(float(x) - float(y)) <= tol for x, y in zip(a, b, strict=True))


# --- exact numbers ------------------------------------------------------------------------

RATIONALS = st.fractions(min_value=-20, max_value=20, max_denominator=12)
SURDS = st.builds(Surd, RATIONALS, RATIONALS, RATIONALS, RATIONALS)


@settings(max_examples=150, deadline=None)
@given(SURDS, SURDS, SURDS)
def test_surd_field_axioms(a, b, c):
    assert a + b == b + a and a * b == b * a
    assert (a + b) + c == a + (b + c) and (a * b) * c == a * (b * c)
    assert a * (b + c) == a * b + a * c
    assert a - a == 0 and a + 0 == a and a * 1 == a
    if a != 0:
        assert a * (1 / a) == 1 and (b / a) * a == b
    assert near([a * b], [float(a) * float(b)], 1e-6)


@settings(max_examples=150, deadline=None)
@given(SURDS, SURDS)
def test_surd_order_and_sign_agree_with_floats(a, b):
    if abs(float(a) - float(b)) > 1e-9:
        assert (a < b) == (float(a) < float(b))
        assert sign(a - b) == (1 if float(a) > float(b) else -1)
    assert abs(a) >= 0 and float(abs(a)) == pytest.approx(abs(float(a)))


@settings(max_examples=150, deadline=None)
@given(SURDS)
def test_surd_text_reads_back_through_the_cell_parser(s):
    assert parse_cell(str(s)) == pytest.approx(float(s), abs=1e-9)


def test_surd_is_a_fraction_when_rational():
    assert SQRT2 * SQRT2 == 2 and isinstance(SQRT2 * SQRT2, int)
    assert SQRT6 / SQRT3 == SQRT2
    assert (1 + SQRT2) * (1 - SQRT2) == -1
    half = Surd(F(1, 2))
    assert half == F(1, 2) and hash(half) == hash(F(1, 2)) and half == 0.5
    assert {Surd(3): "x"}[3] == "x"
    assert normalize(Surd(F(6, 3))) == 2 and type(normalize(Surd(F(6, 3)))) is int
    assert SQRT2 != 1.4142135623730951  # a float is rational: never √2
    assert isinstance(SQRT2 + 0.5, float)
    with pytest.raises(ZeroDivisionError):
        SQRT2 / (SQRT2 - SQRT2)


def test_surd_text_in_the_cell_grammar():
    assert str(3 * SQRT3 - F(9, 2)) == "3√3 - 9/2"
    assert str(SQRT2 / 2) == "√2/2"
    assert str((SQRT2 - SQRT6) / 4) == "√2/4 - √6/4"
    assert str(-SQRT3 * F(3, 2)) == "-3√3/2"
    assert sign(2 * SQRT6 - F(49, 10)) == -1  # 4.898979... < 4.9


@pytest.mark.parametrize("degrees", range(-360, 721, 15))
def test_trig_is_exact_at_every_multiple_of_15_degrees(degrees):
    c, s = cos_deg(degrees), sin_deg(degrees)
    assert not isinstance(c, float) and not isinstance(s, float)
    assert c * c + s * s == 1
    assert float(c) == pytest.approx(math.cos(math.radians(degrees)), abs=1e-12)
    assert float(s) == pytest.approx(math.sin(math.radians(degrees)), abs=1e-12)


def test_trig_values_by_hand():
    assert cos_deg(30) == SQRT3 / 2 and sin_deg(30) == F(1, 2)
    assert cos_deg(45) == sin_deg(45) == SQRT2 / 2
    assert sin_deg(15) == (SQRT6 - SQRT2) / 4 and cos_deg(75) == sin_deg(15)
    assert cos_deg(F(30)) == cos_deg(30.0) == cos_deg(30)
    assert isinstance(cos_deg(10), float) and isinstance(sin_deg(F(15, 2)), float)
    assert sqrt(12) == 2 * SQRT3 and sqrt(F(1, 6)) == SQRT6 / 6 and isinstance(sqrt(7), float)


@settings(max_examples=60, deadline=None)
@given(st.lists(SURDS, min_size=9, max_size=9))
def test_matrix_inverse_is_exact(entries):
    m = tuple(tuple(entries[3 * i:3 * i + 3]) for i in range(3))
    try:
        inv = inverse(m)
    except ValueError:
        assert abs(np.linalg.det(np.array(m, dtype=float))) < 1e-6
        return
    assert multiply(m, inv) == identity(3) == multiply(inv, m)
    assert transpose(transpose(m)) == m


# --- hand-worked 2D answers ---------------------------------------------------------------

def test_translate_q8():
    assert coords(T2, {"A": [10, 10], "B": [15, 15], "C": [20, 10]}, [{"translate": [2, 1]}]) \
        == [(1, "A", 12, 11), (1, "B", 17, 16), (1, "C", 22, 11)]


def test_rotate_90_clockwise_q9():
    assert final(T2, {"A": [5, 4], "B": [8, 3], "C": [8, 8]},
                 [{"rotate": 90, "direction": "cw"}]) == {"A": (4, -5), "B": (3, -8),
                                                          "C": (8, -8)}


def test_two_rotations_q10_exactly():
    rows = coords(T2, {"P": [6, 9]}, [{"rotate": 30}, {"rotate": 60}])
    assert rows[0] == (1, "P", 3 * SQRT3 - F(9, 2), 3 + F(9, 2) * SQRT3)
    assert rows[1] == (2, "P", -9, 6) and type(rows[1][2]) is int


def test_rotation_about_a_pivot_and_at_45_degrees():
    assert final(T2, {"B": [4, 2]}, [{"rotate": 90, "about": [2, 2]}]) == {"B": (2, 4)}
    assert final(T2, {"P": [3, 1]}, [{"rotate": 45, "about": [1, 1]}]) == {
        "P": (1 + SQRT2, 1 + SQRT2)}
    (x, y), = final(T2, {"P": [1, 0]}, [{"rotate": 10}]).values()
    assert (x, y) == pytest.approx((math.cos(math.radians(10)), math.sin(math.radians(10))))


def test_scaling_about_a_fixed_point():
    assert final(T2, {"P": [2, 2]}, [{"scale": [2, 3], "about": [1, 1]}]) == {"P": (3, 4)}
    assert final(T2, {"p": [2, 2], "q": [8, 8]}, [{"scale": [2, 2]}, {"scale": 3}]) == {
        "p": (12, 12), "q": (48, 48)}


@pytest.mark.parametrize("axis, expected", [
    ("x", (3, -4)), ("y", (-3, 4)), ("origin", (-3, -4)), ("y=x", (4, 3)), ("y=-x", (-4, -3)),
    ({"axis": "y = -x"}, (-4, -3)), ({"line": {"m": 1, "c": 2}}, (2, 5)),
    ({"line": {"x": 1}}, (-1, 4)), ({"line": {"m": 0, "c": 1}}, (3, -2)),
    # about y = 2x: x' = ((1 − 4)·3 + 4·4)/5, y' = (4·3 − (1 − 4)·4)/5
    ({"line": {"m": 2}}, (F(7, 5), F(24, 5))),
])
def test_reflections(axis, expected):
    assert final(T2, {"P": [3, 4]}, [{"reflect": axis}]) == {"P": expected}


def test_shears_q13_q14_and_simultaneous():
    square = {"A": [0, 0], "B": [1, 0], "C": [1, 1], "D": [0, 1]}
    assert final(T2, square, [{"shear": {"x": F(1, 2), "ref_y": -1}}]) == {
        "A": (F(1, 2), 0), "B": (F(3, 2), 0), "C": (2, 1), "D": (1, 1)}
    assert final(T2, square, [{"shear": {"y": F(1, 2), "ref_x": -1}}]) == {
        "A": (0, F(1, 2)), "B": (1, 1), "C": (1, 2), "D": (0, F(3, 2))}
    triangle = {"A": [1, 1], "B": [0, 0], "C": [1, 0]}
    assert final(T2, triangle, [{"shear": {"x": 5}}, {"shear": {"y": 3}}]) == {
        "A": (6, 19), "B": (0, 0), "C": (1, 3)}
    assert final(T2, triangle, [{"shear": {"x": 5, "y": 3}}]) == {
        "A": (6, 4), "B": (0, 0), "C": (1, 3)}


def test_the_matrix_is_on_the_first_row_of_each_step_in_the_convention():
    trace = solve(T2, {"points": {"A": [1, 0], "B": [0, 1]},
                       "operations": [{"translate": [2, 1]}, {"rotate": 90}]})
    assert [r["matrix"] is not None for r in trace.rows] == [True, False, True, False]
    assert trace.rows[0]["matrix"] == ((1, 0, 2), (0, 1, 1), (0, 0, 1))
    assert trace.result["composite"] == ((0, -1, -1), (1, 0, 2), (0, 0, 1))
    row = solve(T2, {"points": {"A": [1, 0], "B": [0, 1]},
                     "operations": [{"translate": [2, 1]}, {"rotate": 90}]},
                {"convention": "row"})
    assert row.rows[0]["matrix"] == ((1, 0, 0), (0, 1, 0), (2, 1, 1))
    assert row.result["composite"] == transpose(trace.result["composite"])


# --- hand-worked 3D answers ---------------------------------------------------------------

def test_3d_bank_answers():
    assert final(T3, {"P": [10, 10, 10]}, [{"translate": [10, 20, 5]}]) == {"P": (20, 30, 15)}
    assert final(T3, {"P": [5, 5, 5]}, [{"rotate": 90, "axis": "z"}]) == {"P": (-5, 5, 5)}
    assert final(T3, {"A": [10, 20, 10], "B": [20, 30, 30]}, [{"scale": [3, 2, 4]}]) == {
        "A": (30, 40, 40), "B": (60, 60, 120)}


@pytest.mark.parametrize("axis, expected", [
    ("x", (1, -3, 2)), ("y", (3, 2, -1)), ("z", (-2, 1, 3)),
    ({"through": [[0, 0, 0], [0, 0, 1]]}, (-2, 1, 3)),
    ({"through": [[0, 0, 5], [0, 0, 2]]}, (2, -1, 3)),   # pointing down z: clockwise seen from +z
])
def test_3d_rotations_by_90_degrees(axis, expected):
    assert final(T3, {"P": [1, 2, 3]}, [{"rotate": 90, "axis": axis}]) == {"P": expected}


def test_3d_rotation_about_an_arbitrary_axis():
    # 120° about (1, 1, 1) permutes the axes: x -> y -> z -> x
    assert final(T3, {"P": [1, 2, 3]},
                 [{"rotate": 120, "axis": {"through": [[0, 0, 0], [1, 1, 1]]}}]) == {
        "P": (3, 1, 2)}
    points = final(T3, {"P": [2, 0, 0]},
                   [{"rotate": 90, "axis": {"through": [[1, 0, 0], [2, 1, 1]]}}])
    assert points == {"P": (F(4, 3), F(1, 3) + SQRT3 / 3, F(1, 3) - SQRT3 / 3)}
    assert final(T3, {"P": [1, 2, 3]}, [{"rotate": 90, "axis": "z", "about": [1, 1, 0]}]) == {
        "P": (0, 1, 3)}


def rodrigues(p, a, b, degrees):
    """An independent float rotation of p about the axis a -> b (numpy)."""
    u = np.subtract(b, a) / np.linalg.norm(np.subtract(b, a))
    v, t = np.subtract(p, a), math.radians(degrees)
    return a + v * math.cos(t) + np.cross(u, v) * math.sin(t) + u * u.dot(v) * (1 - math.cos(t))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-5, 5), min_size=9, max_size=9), st.integers(-24, 24),
       st.booleans())
def test_3d_arbitrary_axis_agrees_with_numpy(values, k, fifteens):
    p, a, b = values[:3], values[3:6], values[6:]
    if a == b:
        return
    degrees = 15 * k if fifteens else 7 * k
    (got,) = final(T3, {"P": p}, [{"rotate": degrees, "axis": {"through": [a, b]}}]).values()
    assert near(got, rodrigues(p, a, b, degrees), 1e-9)


def test_3d_reflections_shears_and_scaling_about_a_point():
    assert [final(T3, {"P": [1, 2, 3]}, [{"reflect": plane}])["P"]
            for plane in ("xy", "yz", {"plane": "xz"}, "zx")] == [
        (1, 2, -3), (-1, 2, 3), (1, -2, 3), (1, -2, 3)]
    assert final(T3, {"P": [1, 1, 3]}, [{"shear": {"z": [2, 1], "ref": 1}}]) == {"P": (5, 3, 3)}
    assert final(T3, {"P": [2, 1, 1]}, [{"shear": {"x": [1, 3]}}]) == {"P": (2, 3, 7)}
    assert final(T3, {"P": [2, 2, 2]}, [{"scale": 2, "about": [1, 1, 1]}]) == {"P": (3, 3, 3)}


# --- properties ---------------------------------------------------------------------------

INT = st.integers(-9, 9)
NONZERO = st.sampled_from([-3, -2, F(-1, 2), F(1, 3), 1, 2, 5])
ANGLE = st.integers(-24, 24).map(lambda k: 15 * k)
POINT2 = st.lists(INT, min_size=2, max_size=2)
POINT3 = st.lists(INT, min_size=3, max_size=3)


@st.composite
def op_and_inverse_2d(draw):
    pivot = draw(POINT2)
    choice_ = draw(st.sampled_from(["translate", "rotate", "scale", "shear", "reflect"]))
    if choice_ == "translate":
        t = draw(POINT2)
        return {"translate": t}, {"translate": [-v for v in t]}
    if choice_ == "rotate":
        a, d = draw(ANGLE), draw(st.sampled_from(["ccw", "cw"]))
        return ({"rotate": a, "direction": d, "about": pivot},
                {"rotate": -a, "direction": d, "about": pivot})
    if choice_ == "scale":
        s = [draw(NONZERO), draw(NONZERO)]
        return {"scale": s, "about": pivot}, {"scale": [1 / F(v) for v in s], "about": pivot}
    if choice_ == "shear":
        sh, ref = draw(NONZERO), draw(INT)
        return {"shear": {"x": sh, "ref_y": ref}}, {"shear": {"x": -sh, "ref_y": ref}}
    axis = draw(st.sampled_from(["x", "y", "origin", "y=x", "y=-x", {"line": {"x": 2}},
                                 {"line": {"m": F(1, 2), "c": -3}}]))
    return {"reflect": axis}, {"reflect": axis}  # a reflection is its own inverse


@settings(max_examples=150, deadline=None)
@given(st.dictionaries(st.sampled_from("ABCD"), POINT2, min_size=1), op_and_inverse_2d())
def test_2d_operation_then_its_inverse_is_the_identity(points, ops):
    assert final(T2, points, list(ops)) == {k: tuple(v) for k, v in points.items()}


@settings(max_examples=100, deadline=None)
@given(POINT3, st.sampled_from(["x", "y", "z", {"through": [[1, 0, 2], [2, 1, 3]]},
                                {"through": [[0, 0, 0], [1, 2, 2]]}]), ANGLE, POINT3)
def test_3d_rotation_then_minus_theta_and_translation_back(p, axis, angle, t):
    ops = [{"rotate": angle, "axis": axis}, {"translate": t}, {"translate": [-v for v in t]},
           {"rotate": -angle, "axis": axis}, {"reflect": "xy"}, {"reflect": "xy"}]
    assert final(T3, {"P": p}, ops) == {"P": tuple(p)}


@st.composite
def problems_2d(draw):
    points = draw(st.dictionaries(st.sampled_from(["A", "B", "C"]), POINT2, min_size=1))
    ops = draw(st.lists(op_and_inverse_2d().map(lambda pair: pair[0]), min_size=1,
                        max_size=4))
    return {"points": points, "operations": ops}


@settings(max_examples=100, deadline=None)
@given(problems_2d())
def test_composite_is_the_steps_one_by_one_and_row_is_the_transpose(problem_):
    column = solve(T2, problem_)
    row = solve(T2, problem_, {"convention": "row"})
    for name, start in problem_["points"].items():
        assert apply(column.result["composite"], start) == column.result["points"][name]
        assert apply_row(start, row.result["composite"]) == column.result["points"][name]
    assert row.result["composite"] == transpose(column.result["composite"])
    for c, r in zip(column.rows, row.rows, strict=True):
        assert {k: v for k, v in c.items() if k != "matrix"} == \
            {k: v for k, v in r.items() if k != "matrix"}
        assert (c["matrix"] is None and r["matrix"] is None) or r["matrix"] == transpose(
            c["matrix"])


@st.composite
def problems_3d(draw):
    points = draw(st.dictionaries(st.sampled_from(["A", "B"]), POINT3, min_size=1))
    ops = draw(st.lists(st.one_of(
        st.builds(lambda t: {"translate": t}, POINT3),
        st.builds(lambda a, axis, p: {"rotate": a, "axis": axis, "about": p}, ANGLE,
                  st.sampled_from("xyz"), POINT3),
        st.builds(lambda a, ends: {"rotate": a, "axis": {"through": ends}}, ANGLE,
                  st.sampled_from([[[0, 0, 0], [1, 1, 1]], [[1, 2, 3], [1, 3, 4]]])),
        st.builds(lambda s, p: {"scale": s, "about": p}, st.lists(NONZERO, min_size=3,
                                                                  max_size=3), POINT3),
        st.builds(lambda plane: {"reflect": plane}, st.sampled_from(["xy", "yz", "xz"])),
        st.builds(lambda f, axis, ref: {"shear": {axis: f, "ref": ref}},
                  st.lists(NONZERO, min_size=2, max_size=2), st.sampled_from("xyz"), INT),
    ), min_size=1, max_size=3))
    return {"points": points, "operations": ops}


@settings(max_examples=60, deadline=None)
@given(problems_3d())
def test_3d_composite_is_the_steps_one_by_one(problem_):
    column = solve(T3, problem_)
    row = solve(T3, problem_, {"convention": "row"})
    assert row.result["composite"] == transpose(column.result["composite"])
    for name, start in problem_["points"].items():
        assert apply(column.result["composite"], start) == column.result["points"][name]
        assert apply_row(start, row.result["composite"]) == column.result["points"][name]


# --- follow-through: the state machine ------------------------------------------------------

MY_PROBLEMS = sorted(p for p in (Path(__file__).resolve().parent.parent / "problems").rglob(
    "*.yaml") if "transform" in p.name or p.parent.name == "unit2")


@pytest.mark.parametrize("path", MY_PROBLEMS, ids=[p.stem for p in MY_PROBLEMS])
def test_from_row_and_step_round_trip_over_whole_traces(path):
    p = bank(path.stem)
    kind, params = p.definition, p.trace.params
    for state, nxt in zip(p.trace.states, (*p.trace.states[1:], None)):
        rebuilt = kind.from_row(params, kind.row(state), state)
        assert rebuilt == state
        assert kind.from_row(params, kind.row(state)) == state  # without `like` too
        assert kind.step(rebuilt) == nxt


def test_a_point_after_step_i_follows_from_the_students_own_point_after_step_i_minus_1():
    p = bank("u2-q11-two-scalings-line-pq")
    kind, params = p.definition, p.trace.params
    s = kind.first(params)                                       # step 1, p
    wrong = kind.from_row(params, {**kind.row(s), "x": 5, "y": 5}, s)
    q = kind.step(wrong)                                         # step 1, q: untouched
    assert (q.step, params.names[q.index], q.point) == (1, "q", (16, 16))
    p2 = kind.step(q)                                            # step 2, p: from (5, 5)
    assert (p2.step, params.names[p2.index], p2.point) == (2, "p", (15, 15))
    assert kind.step(p2).point == (48, 48)


def test_the_students_own_matrix_carries_to_the_other_points_of_its_step():
    p = bank("u2-q08-translate-triangle-2-1")
    kind, params = p.definition, p.trace.params
    s = kind.first(params)
    theirs = kind.from_row(params, {**kind.row(s), "x": 13, "y": 11,
                                    "matrix": ((1, 0, 3), (0, 1, 1), (0, 0, 1))}, s)
    assert kind.step(theirs).point == (18, 16)


def answer_csv(p, text):
    return answer_from_bytes(text.encode(), source="answer.csv", problem=p)


def statuses(result):
    return [s.status for s in result.steps]


def test_grading_carries_a_slip_forward_to_the_next_step():
    p = bank("u2-q11-two-scalings-line-pq")
    result = grade(p, answer_csv(p, "step,point,x,y\n1,p,5,5\n1,q,16,16\n2,p,15,15\n"
                                    "2,q,48,48\n"))
    assert statuses(result) == ["wrong", "correct", "carried", "correct"]


def test_a_student_value_written_with_a_surd_is_graded_exactly_enough():
    p = bank("u2-q10-two-rotations-30-60-ccw")
    result = grade(p, answer_csv(p, "step,point,x,y\n1,P,3√3 - 4.5,3 + 4.5√3\n2,P,-9,6\n"))
    assert statuses(result) == ["correct", "correct"] and result.score == p.marks
    rounded = grade(p, answer_csv(p, "step,point,x,y\n1,P,0.70,10.79\n2,P,-9,6\n"))
    assert statuses(rounded) == ["correct", "correct"]


def test_point_names_are_read_as_students_write_them():
    p = bank("u2-q12-reflect-x-axis-triangle").trace.params
    assert [point_index(p, n) for n in ("A'", "b", " C″ ")] == [0, 1, 2]
    with pytest.raises(ValueError):
        point_index(p, "D")


# --- recognised mistakes -------------------------------------------------------------------

def diagnosed(problem_id, table):
    p = bank(problem_id)
    result = grade(p, answer_csv(p, table))
    return {d.code: list(d.rows) for d in result.diagnoses}, result


def mutant_rows(result, code):
    """The rows each of the kind's mutants with ``code`` reproduces, replayed directly."""
    rows = set()
    for mutant in result.problem.definition.mutants:
        if mutant.code == code:
            rows |= set(replay(result.problem, result, mutant)[0])
    return sorted(rows)


MISTAKES = [
    # 90° counter-clockwise instead of clockwise
    ("rotation_direction", "u2-q09-rotate-90-cw-triangle",
     "step,point,x,y\n1,A,-4,5\n1,B,-3,8\n1,C,-8,8\n", [1, 2, 3]),
    # the matrix written in the row form (translation in the bottom row), points right
    ("transposed_matrix", "u2-q08-translate-triangle-2-1",
     "step,point,x,y\n1,A,12,11\n1,B,17,16\n1,C,22,11\n\nmatrix 1\n1,0,0\n0,1,0\n2,1,1\n",
     [1]),
    # the row-form matrix multiplied as a column: the translation is lost (w = 2x + y + 1);
    # B and C then follow from the student's own matrix (carried), so only row 1 is wrong
    ("transposed_matrix", "u2-q08-translate-triangle-2-1",
     "step,point,x,y\n1,A,10,10\n1,B,15,15\n1,C,20,10\n\nmatrix 1\n1,0,0\n0,1,0\n2,1,1\n",
     [1]),
    # Rz(−90°) for Rz(90°)
    ("rotation_direction", "u2-q16-rotate-3d-90-about-z",
     "step,point,x,y,z\n1,P,5,-5,5\n", [1]),
    # translate first, then rotate: the order reversed
    ("reversed_composition", None,
     "step,point,x,y\n1,P,3,0\n2,P,0,3\n", [1, 2]),
    # about the pivot with T(−p)·R·T(p)
    ("reversed_composition", "x-transform-rotate-about-pivot",
     "step,point,x,y\n1,A,-6,2\n1,B,-6,4\n1,C,-8,4\n", [1, 2, 3]),
    # cos 30 and sin 30 in radians, then 60 in radians from there
    ("degrees_as_radians", "u2-q10-two-rotations-30-60-ccw",
     "step,point,x,y\n1,P,9.82,-4.54\n2,P,-10.74,1.33\n", [1, 2]),
    # rotated about the origin, not the pivot (2, 2)
    ("wrong_pivot", "x-transform-rotate-about-pivot",
     "step,point,x,y\n1,A,-2,2\n1,B,-2,4\n1,C,-4,4\n", [1, 2, 3]),
    # the shear's reference line y = −1 forgotten: x' = x + y/2
    ("wrong_pivot", "u2-q13-shear-x-half-ref-y-minus-1",
     "step,point,x,y\n1,A,0,0\n1,B,1,0\n1,C,1.5,1\n1,D,0.5,1\n", [1, 2, 3, 4]),
    # reflected about y = x, not y = x + 2
    ("wrong_pivot", "x-transform-reflect-about-y-equals-x-plus-2",
     "step,point,x,y\n1,A,1,1\n1,B,2,4\n1,C,0,2\n", [1, 2, 3]),
    # R(−90°) written with both sin terms positive: (x, y) -> (y, x)
    ("sign_error", "u2-q09-rotate-90-cw-triangle",
     "step,point,x,y\n1,A,4,5\n1,B,3,8\n1,C,8,8\n", [1, 2, 3]),
    # x' = x + shx·(y + yref): the reference's sign
    ("sign_error", "u2-q13-shear-x-half-ref-y-minus-1",
     "step,point,x,y\n1,A,-0.5,0\n1,B,0.5,0\n1,C,1,1\n1,D,0,1\n", [1, 2, 3, 4]),
    # the translation subtracted
    ("sign_error", "u2-q08-translate-triangle-2-1",
     "step,point,x,y\n1,A,8,9\n1,B,13,14\n1,C,18,9\n", [1, 2, 3]),
]

ORDER_PROBLEM = """
kind: transform_2d
given:
  points: {P: [1, 0]}
  operations: [{rotate: 90}, {translate: [2, 0]}]
"""


@pytest.mark.parametrize("code, problem_id, table, rows", MISTAKES,
                         ids=[f"{m[0]}-{m[1]}" for m in MISTAKES])
def test_each_mistake_is_recognised_from_a_hand_made_wrong_table(code, problem_id, table, rows):
    if problem_id is None:
        p = problem(ORDER_PROBLEM)
        result = grade(p, answer_csv(p, table))
        found = {d.code: list(d.rows) for d in result.diagnoses}
    else:
        found, result = diagnosed(problem_id, table)
    assert mutant_rows(result, code) == rows
    assert found.get(code) == rows
    assert all(s != "correct" for s in statuses(result)[rows[0] - 1:rows[-1]])


def test_a_right_table_reproduces_no_mistake():
    p = bank("x-transform-rotate-about-pivot")
    result = grade(p, answer_csv(p, "step,point,x,y\n1,A,2,2\n1,B,2,4\n1,C,0,4\n"))
    assert result.diagnoses == () and result.score == p.marks
    assert all(m.message.strip() for m in p.definition.mutants)


def test_mistakes_that_do_not_apply_are_not_tried():
    params = bank("u2-q12-reflect-x-axis-triangle").trace.params
    applicable = {m.code for m in T2.mutants if m.params is None or m.params(params)}
    assert applicable == set()  # one symmetric reflection about an axis: nothing to confuse


# --- bad input ----------------------------------------------------------------------------

BAD = [
    (T2, {"points": {"A": [1, 1]}, "operations": [{"rotat": 90}]}, "unknown operation 'rotat'"),
    (T2, {"points": {"A": [1, 1]}, "operations": [{"reflect": "z"}]}, "reflect about 'z'"),
    (T3, {"points": {"A": [1, 1, 1]}, "operations": [{"rotate": 90, "axis": "w"}]},
     "needs an axis"),
    (T3, {"points": {"A": [1, 1, 1]}, "operations": [{"rotate": 90}]}, "needs an axis"),
    (T2, {"points": {"A": [1, "x"]}, "operations": [{"translate": [1, 1]}]},
     "points.A[1] must be a number"),
    (T2, {"points": {"A": [1, True]}, "operations": [{"translate": [1, 1]}]},
     "must be a number"),
    (T3, {"points": {"A": [1, 1, 1]}, "operations": [{"translate": [2, 1]}]},
     "translate must be a list of 3 numbers"),
    (T3, {"points": {"A": [1, 1, 1]}, "operations": [{"shear": {"x": 0.5, "ref_y": -1}}]},
     "shear must name one axis"),
    (T2, {"points": {"A": [1, 1, 1]}, "operations": [{"translate": [2, 1]}]},
     "points.A must be a list of 2 numbers"),
    (T2, {"points": {"A": [1, 1]}, "operations": [{"translate": [1, 1], "rotate": 90}]},
     "one operation per step"),
    (T2, {"points": {"A": [1, 1]}, "operations": [{"translate": [1, 1], "about": [0, 0]}]},
     "'about' goes with rotate or scale"),
    (T2, {"points": {"A": [1, 1]}, "operations": [{"shear": {"ref_y": 1}}]},
     "shear must be"),
    (T2, {"points": {"A": [1, 1]}, "operations": [{"rotate": 90, "direction": "left"}]},
     "direction must be ccw or cw"),
    (T3, {"points": {"A": [1, 1, 1]},
          "operations": [{"rotate": 9, "axis": {"through": [[1, 2, 3], [1, 2, 3]]}}]},
     "the two points are the same"),
    (T2, {"points": {}, "operations": [{"translate": [1, 1]}]}, "points must map"),
    (T2, {"points": {"A": [1, 1], "A'": [2, 2]}, "operations": [{"translate": [1, 1]}]},
     "named twice"),
    (T2, {"points": {"A": [1, 1]}, "operations": []}, "operations must be a list"),
    (T2, {"points": {"A": [1, 1]}, "operations": ["rotate 90"]}, "must be a mapping"),
]


@pytest.mark.parametrize("kind, given_, message", BAD, ids=[b[2] for b in BAD])
def test_bad_input_is_refused_with_a_clear_reason(kind, given_, message):
    with pytest.raises(SolverError, match=message.replace("(", r"\(").replace("[", r"\[")):
        solve(kind, given_)


def test_a_bad_problem_file_names_the_line(tmp_path):
    with pytest.raises(ProblemFileErrors) as err:
        problem("kind: transform_2d\ngiven:\n  points: {A: [1, 1]}\n  operations:\n"
                "    - {rotat: 90}\n")
    assert "unknown key 'rotat' (did you mean 'rotate'?)" in str(err.value)
    assert ":5:" in str(err.value)


# --- the bank's worked answers -----------------------------------------------------------

BANK_FILES = sorted(DATA.glob("*.csv"))


@pytest.mark.parametrize("path", BANK_FILES, ids=[p.stem for p in BANK_FILES])
def test_the_banks_worked_unit_2_answers_are_right(path):
    (problem_path,) = (Path(__file__).resolve().parent.parent / "problems" / "unit2").glob(
        f"{path.stem}-*.yaml")
    p = bank(problem_path.stem)
    result = grade(p, read_answer(path, p))
    assert result.answer.issues == ()
    assert set(statuses(result)) == {"correct"} and len(result.steps) == len(p.trace.rows)
    assert result.score == p.marks and result.diagnoses == ()


def test_every_numerical_unit_2_question_is_a_problem_and_a_fixture():
    questions = [f"u2-q{n:02d}" for n in range(8, 21)]
    problems_ = [p.stem for p in (DATA.parent.parent.parent / "problems" / "unit2").glob("*")]
    assert sorted(p[:6] for p in problems_) == questions
    assert [p.stem for p in BANK_FILES] == questions
    assert all(p.read_text(encoding="utf-8").startswith("# Unit 2 Q") for p in BANK_FILES)
