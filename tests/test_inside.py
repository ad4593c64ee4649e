"""The inside-outside kinds (even_odd_test, winding_number) against independent truth: the
oracle's worked examples (research/oracle-tables.md §8), brute force by another ray,
properties over random polygons, bad input, and the recognised mistakes."""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import answer, bank, reference_answer
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from grader.cells import parse_cell
from grader.diagnose import replay
from grader.grade import grade
from reference import KINDS, SolverError, solve
from reference.inside_common import boundary_edges, on_segment
from reference.kind import Mutant

F = Fraction
EVEN_ODD, WINDING = KINDS["even_odd_test"], KINDS["winding_number"]
DATA = Path(__file__).resolve().parent / "data" / "inside"


def even_odd(polygon, point):
    return solve(EVEN_ODD, {"polygon": polygon, "point": point})


def winding(polygon, point, method="crossings"):
    return solve(WINDING, {"polygon": polygon, "point": point}, {"method": method})


def wn(polygon, point, method="crossings"):
    return winding(polygon, point, method).result["winding_number"]


# --- the oracle's examples (§8) ---------------------------------------------------------

SQUARE = [[1, 1], [-1, 1], [-1, -1], [1, -1]]
TWICE = [[1, 2], [-2, 2], [-2, -2], [2, -2], [2, 1], [-1, 1], [-1, -1], [1, -1]]
HOLE = [[2, 2], [-2, 2], [-2, -2], [2, -2], [1, 1], [1, -1], [-1, -1], [-1, 1]]
PENTAGRAM = [[13, 6], [-1, 6], [12, 0], [6, 9], [0, 0]]
TRIANGLE = [[0, 0], [4, 2], [0, 4]]
DIAMOND = [[2, 0], [4, 2], [2, 4], [0, 2]]
BOX = [[0, 0], [4, 0], [4, 4], [0, 4]]


@pytest.mark.parametrize("point, expected", [
    ([0, 0], 1), ([F(1, 2), F(1, 2)], 1), ([F(3, 2), F(1, 2)], 0), ([F(9, 10), F(-1, 10)], 1),
])
def test_congma_square(point, expected):
    assert wn(SQUARE, point) == expected
    assert wn(SQUARE, point, "angles") == expected
    assert even_odd(SQUARE, point).result["inside"] is (expected == 1)


def test_decimal_coordinates_are_read_exactly():
    # 0.9 and -0.1 as written in the oracle, not their binary approximations
    t = even_odd(SQUARE, [0.9, -0.1])
    assert t.params.point == (F(9, 10), F(-1, 10))
    assert [r["x_cross"] for r in t.rows if r["crosses"]] == [1]


def test_self_intersecting_polygon_winds_twice():
    t = winding(TWICE, [0, 0])
    assert [r["contribution"] for r in t.rows] == [0, 0, 0, 1, 0, 0, 0, 1]
    assert t.result == {"winding_number": 2, "inside": True}
    assert wn(TWICE, [0, 0], "angles") == 2
    assert even_odd(TWICE, [0, 0]).result == {"crossings": 2, "inside": False}
    assert wn(TWICE, [F(3, 2), F(3, 2)]) == 0


def test_swapping_x_and_y_reverses_the_orientation():
    swapped = [[y, x] for x, y in TWICE]
    assert wn(swapped, [0, 0]) == -2
    assert wn(swapped, [0, 0], "angles") == -2
    assert winding(swapped, [0, 0]).result["inside"] is True


def test_hole_polygon_has_winding_zero():
    t = winding(HOLE, [0, 0])
    assert [r["contribution"] for r in t.rows] == [0, 0, 0, 1, -1, 0, 0, 0]
    assert t.result == {"winding_number": 0, "inside": False}
    assert wn(HOLE, [0, 0], "angles") == 0
    assert even_odd(HOLE, [0, 0]).result == {"crossings": 2, "inside": False}


def test_pentagram_centre_splits_the_rules():
    assert wn(PENTAGRAM, [6, 4]) == 2
    assert wn(PENTAGRAM, [6, 4], "angles") == 2
    t = even_odd(PENTAGRAM, [6, 4])
    assert [(r["crosses"], r["x_cross"]) for r in t.rows] == [
        (False, None), (False, None), (True, F(28, 3)), (False, None), (True, F(26, 3))]
    assert t.result == {"crossings": 2, "inside": False}


@pytest.mark.parametrize("point, winding_number", [
    ([2, 5], 1), ([6, 7], 1), ([6, 1], 0), ([6, 10], 0)])
def test_pentagram_arms_and_outside(point, winding_number):
    assert wn(PENTAGRAM, point) == winding_number
    assert wn(PENTAGRAM, point, "angles") == winding_number
    assert even_odd(PENTAGRAM, point).result["inside"] is (winding_number == 1)


def test_ray_through_a_vertex_counts_it_once():
    t = winding(TRIANGLE, [2, 2])
    assert [r["contribution"] for r in t.rows] == [0, 1, 0]
    assert t.result["winding_number"] == 1
    e = even_odd(TRIANGLE, [2, 2])
    assert [(r["crosses"], r["x_cross"]) for r in e.rows] == [
        (False, None), (True, 4), (False, None)]
    assert e.result == {"crossings": 1, "inside": True}


def test_ray_through_a_vertex_from_outside_cancels():
    t = winding(TRIANGLE, [-1, 2])
    assert [r["contribution"] for r in t.rows] == [0, 1, -1]
    assert t.result == {"winding_number": 0, "inside": False}
    e = even_odd(TRIANGLE, [-1, 2])
    assert [r["x_cross"] for r in e.rows] == [None, 4, 0]
    assert e.result == {"crossings": 2, "inside": False}


def test_diamond_grazing_vertices():
    top = winding(DIAMOND, [1, 4])
    assert [r["contribution"] for r in top.rows] == [0, 0, 0, 0]  # counted 0 times
    bottom = winding(DIAMOND, [1, 0])
    assert [r["contribution"] for r in bottom.rows] == [1, 0, 0, -1]  # twice, opposite signs
    assert bottom.result["winding_number"] == 0
    assert even_odd(DIAMOND, [1, 0]).result == {"crossings": 2, "inside": False}
    assert even_odd(DIAMOND, [1, 4]).result == {"crossings": 0, "inside": False}
    assert wn(DIAMOND, [1, 2]) == 1
    assert even_odd(DIAMOND, [1, 2]).result["inside"] is True


@pytest.mark.parametrize("point, half_open", [
    ([0, 0], 1), ([2, 0], 1), ([0, 2], 1),
    ([4, 0], 0), ([4, 2], 0), ([4, 4], 0), ([2, 4], 0), ([0, 4], 0)])
def test_boundary_points_are_reported_with_the_half_open_rows(point, half_open):
    t = winding(BOX, point)
    assert t.result == {"winding_number": half_open, "inside": "boundary"}
    e = even_odd(BOX, point)
    assert e.result == {"crossings": half_open, "inside": "boundary"}


def test_boundary_edges_names_the_edges_through_the_point():
    vertices = tuple(tuple(v) for v in BOX)
    assert boundary_edges(vertices, (2, 0)) == (1,)
    assert boundary_edges(vertices, (4, 4)) == (2, 3)   # a vertex lies on two edges
    assert boundary_edges(vertices, (2, 2)) == ()


def test_the_angles_method_refuses_a_boundary_point():
    with pytest.raises(SolverError, match=r"lies on edge 1 .*\(use method: crossings"):
        winding(BOX, [2, 0], "angles")


# --- the bank's problems ----------------------------------------------------------------

def test_q06a_concave_polygon_point_inside():
    p = bank("u1-q06a-even-odd-concave-inside")
    assert [(r["edge"], r["crosses"], r["x_cross"]) for r in p.trace.rows] == [
        (1, False, None), (2, True, 10), (3, False, None), (4, True, F(11, 2)),
        (5, True, F(9, 2)), (6, False, None), (7, False, None)]
    assert p.trace.result == {"crossings": 3, "inside": True}


def test_q06b_point_in_the_notch_ray_through_a_vertex():
    p = bank("u1-q06b-even-odd-ray-through-vertex")
    assert (6, 4) in p.trace.params.polygon and p.trace.params.point[1] == 4
    assert [r["x_cross"] for r in p.trace.rows] == [None, F(66, 7), None, 6, None]
    assert p.trace.result == {"crossings": 2, "inside": False}


def test_q07a_angles_sum_to_360_with_one_negative_angle():
    p = bank("u1-q07a-winding-number-angles")
    angles = [r["angle"] for r in p.trace.rows]
    assert all(isinstance(a, float) for a in angles)
    assert math.isclose(sum(angles), 360, abs_tol=1e-9)
    assert [a < 0 for a in angles] == [False, False, True, False, False]
    # edge 4 seen from P: from (2, -2), at -45°, to (-1, 2), at 180° - atan(2)
    assert angles[3] == pytest.approx(180 - math.degrees(math.atan(2)) + 45)
    assert p.trace.result == {"winding_number": 1, "inside": True}
    assert float(p.tolerance.abs) == 0.5


def test_q07b_pentagram_by_crossings():
    p = bank("u1-q07b-winding-number-pentagram")
    assert [r["contribution"] for r in p.trace.rows] == [0, 0, 1, 0, 1]
    assert p.trace.result == {"winding_number": 2, "inside": True}
    assert even_odd(PENTAGRAM, [6, 4]).result["inside"] is False


# --- properties ---------------------------------------------------------------------------

def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


@st.composite
def star_polygons(draw):
    """A simple polygon, star-shaped about an integer centre: one vertex in each of n equal
    sectors around it, each turn about the centre strictly between 0 and 180 degrees."""
    cx, cy = draw(st.integers(-20, 20)), draw(st.integers(-20, 20))
    n = draw(st.integers(4, 10))
    vertices = []
    for i in range(n):
        theta = 2 * math.pi * (i + draw(st.floats(0.05, 0.95))) / n
        r = draw(st.floats(2, 30))
        vertices.append((cx + round(r * math.cos(theta)), cy + round(r * math.sin(theta))))
    c = (cx, cy)
    assume(all(cross(c, a, b) > 0 for a, b in zip(vertices, vertices[1:] + vertices[:1])))
    return vertices, c


half_points = st.tuples(st.integers(-70, 70), st.integers(-70, 70)).map(
    lambda q: (F(q[0], 2), F(q[1], 2)))


def off_boundary(vertices, q):
    return not boundary_edges(tuple(vertices), q)


def downward_ray_inside(vertices, q):
    """Parity of crossings of a ray from q towards −y (half-open in x): another method."""
    qx, qy = q
    count = 0
    for a, b in zip(vertices, vertices[1:] + vertices[:1]):
        if (a[0] > qx) != (b[0] > qx):
            y = a[1] + F(qx - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
            count += y < qy
    return count % 2 == 1


@settings(max_examples=300, deadline=None)
@given(star_polygons(), half_points)
def test_simple_polygons_even_odd_agrees_with_winding_and_another_ray(star, q):
    vertices, centre = star
    q = (q[0] + centre[0], q[1] + centre[1])
    assume(off_boundary(vertices, q))
    inside = even_odd(vertices, q).result["inside"]
    w = wn(vertices, q)
    assert w in (0, 1)  # counter-clockwise and simple
    assert inside == (w != 0)
    assert inside == downward_ray_inside(vertices, q)
    assert wn(vertices, q, "angles") == w
    assert wn(vertices, centre) == 1


near_points = st.tuples(st.integers(-20, 20), st.integers(-20, 20)).map(
    lambda q: (F(q[0], 2), F(q[1], 2)))
polygons = st.lists(st.tuples(st.integers(-8, 8), st.integers(-8, 8)), min_size=3,
                    max_size=8).filter(
    lambda vs: all(a != b for a, b in zip(vs, vs[1:] + vs[:1])))


@settings(max_examples=300, deadline=None)
@given(polygons, near_points)
def test_any_polygon_angles_equal_crossings_and_parity_matches(vertices, q):
    assume(off_boundary(vertices, q))
    t = winding(vertices, q)
    w = t.result["winding_number"]
    assert wn(vertices, q, "angles") == w
    angles = sum(r["angle"] for r in winding(vertices, q, "angles").rows)
    assert abs(angles - 360 * w) < 1e-6
    assert even_odd(vertices, q).result["crossings"] % 2 == w % 2
    assert wn(list(reversed(vertices)), q) == -w


@settings(max_examples=200, deadline=None)
@given(polygons, near_points, st.sampled_from(["even_odd", "crossings", "angles"]))
def test_from_row_and_step_round_trip_over_whole_traces(vertices, q, how):
    if how == "angles":
        assume(off_boundary(vertices, q))
    t = even_odd(vertices, q) if how == "even_odd" else winding(vertices, q, how)
    kind = KINDS[t.kind]
    assert len(t.states) == len(vertices)
    assert [s.edge for s in t.states] == list(range(1, len(vertices) + 1))
    for s in t.states:
        again = kind.from_row(t.params, kind.row(s), s)
        assert again == s
        assert kind.from_row(t.params, kind.row(s)) == s  # rebuilt without the expectation
        assert kind.step(again) == kind.step(s)
    assert kind.result(t.params, t.rows) == t.result


def test_from_row_carries_a_students_count():
    t = even_odd(TRIANGLE, [2, 2])
    s0 = t.states[0]
    slipped = EVEN_ODD.from_row(t.params, {"edge": 1, "crosses": True, "x_cross": 4}, s0)
    assert slipped.count == 1 and s0.count == 0
    nxt = EVEN_ODD.step(slipped)
    assert (nxt.edge, nxt.crosses, nxt.count) == (2, True, 2)


def test_crossing_x_is_exact():
    t = even_odd([[0, 0], [7, 3], [0, 3]], [-1, 1])
    assert t.rows[0]["x_cross"] == F(7, 3)
    assert isinstance(t.rows[0]["x_cross"], Fraction)


def test_on_segment_is_exact():
    assert on_segment((0, 0), (3, 1), (F(3, 2), F(1, 2)))
    assert not on_segment((0, 0), (3, 1), (F(3, 2), F(1, 2) + F(1, 10**12)))


# --- bad input --------------------------------------------------------------------------

@pytest.mark.parametrize("given_, message", [
    ({"polygon": [[0, 0], [1, 1]], "point": [0, 0]}, "at least 3 vertices, not 2"),
    ({"polygon": [[0, 0], [0, 0], [1, 1], [2, 0]], "point": [5, 5]},
     "vertex 2 \\(0, 0\\) repeats vertex 1: edge 1 would have length 0"),
    ({"polygon": [[0, 0], [4, 0], [0, 4], [0, 0]], "point": [1, 1]},
     "vertex 4 \\(0, 0\\) repeats vertex 1: edge 4"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]], "point": [1]}, "point must be a point \\[x, y\\]"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]], "point": [1, 2, 3]}, "point must be a point"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]], "point": "1, 2"}, "point must be a point"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]]}, "point must be a point"),
    ({"polygon": [[0, 0], [4, "a"], [0, 4]], "point": [1, 1]},
     "polygon vertex 2\\[1\\] must be a number, not 'a'"),
    ({"polygon": [[0, 0], [4, True], [0, 4]], "point": [1, 1]}, "must be a number, not True"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]], "point": [None, 1]}, "point\\[0\\] must be a number"),
    ({"polygon": [[0, 0], [4, 0], [0, 4]], "point": [float("nan"), 1]}, "finite number"),
    ({"polygon": [[0, 0], [float("inf"), 0], [0, 4]], "point": [1, 1]}, "finite number"),
    ({"polygon": "square", "point": [1, 1]}, "polygon must be a list of vertices"),
    ({"polygon": [[0, 0], [4], [0, 4]], "point": [1, 1]}, "polygon vertex 2 must be a point"),
])
@pytest.mark.parametrize("kind", [EVEN_ODD, WINDING])
def test_bad_input_is_refused(kind, given_, message):
    with pytest.raises(SolverError, match=message):
        solve(kind, given_)


def test_unknown_method_is_refused():
    with pytest.raises(SolverError, match="option 'method' must be one of crossings, angles"):
        solve(WINDING, {"polygon": TRIANGLE, "point": [1, 1]}, {"method": "areas"})


def test_a_problem_file_with_a_closing_repeat_names_the_vertex():
    from grader.errors import ProblemFileErrors
    from grader.problem import problem_from_text

    text = ("kind: even_odd_test\ngiven:\n  polygon: [[0, 0], [4, 0], [0, 4], [0, 0]]\n"
            "  point: [1, 1]\n")
    with pytest.raises(ProblemFileErrors, match="repeats vertex 1"):
        problem_from_text(text, source="p.yaml")


# --- recognised mistakes ----------------------------------------------------------------

def _cell(v):
    return parse_cell(v) if isinstance(v, str) else v


def _fixture(name):
    doc = json.loads((DATA / name).read_text(encoding="utf-8"))
    problem = bank(doc["problem"])
    fields = [f.name for f in problem.definition.step_fields]
    rows = [[_cell(r.get(f)) for f in fields] for r in doc["steps"]]
    return problem, doc, answer(fields, rows)


def mutant_rows(problem, mutant, student_rows):
    """The rows the mutant's rule gives, each from the student's own previous row."""
    kind = problem.definition
    params = mutant.params(problem.trace.params) if mutant.params else problem.trace.params
    assert params is not None, f"{mutant.code} does not apply"
    first, step = mutant.first or kind.first, mutant.step or kind.step
    out, prev = [], None
    for i, values in enumerate(student_rows):
        predicted = first(params) if i == 0 else step(prev)
        out.append(kind.row(predicted))
        prev = kind.from_row(params, {**kind.row(predicted), **values}, predicted)
    return out


def same_rows(got, expected, tol) -> bool:
    """Do the rows agree: exactly, or within ``tol`` for floats (angles)?"""
    if len(got) != len(expected):
        return False
    for g, e in zip(got, expected):
        for name, value in e.items():
            if isinstance(value, float):
                if g.get(name) is None or abs(g[name] - value) > tol:
                    return False
            elif g.get(name) != value:
                return False
    return True


# fixture, the mistake, its message's rule, the answer rows it explains (1-based)
MISTAKES = [
    ("u1-q06b-closed-vertex-rule.json", "wrong_vertex_rule", "exactly one endpoint", {5}),
    ("u1-q06b-open-vertex-rule.json", "wrong_vertex_rule", "half-open", {4}),
    ("u1-q06a-left-ray.json", "left_ray", "x > px", {2, 4, 5, 7}),
    ("u1-q07b-wrong-direction.json", "wrong_direction", "going up", {3, 5}),
    ("u1-q07a-clockwise-angles.json", "wrong_direction", "counter-clockwise", {1, 2, 3, 4, 5}),
    ("x-hole-polygon-even-odd-count.json", "even_odd_for_nonzero", "non-zero", {5}),
    ("x-ray-through-vertex-closed-rule.json", "wrong_vertex_rule", "exactly one endpoint", {1}),
]


@pytest.mark.parametrize("name, code, rule, rows", MISTAKES)
def test_each_mistake_is_reproduced_by_its_mutant(name, code, rule, rows):
    problem, doc, _ = _fixture(name)
    kind = problem.definition
    student = [{k: _cell(v) for k, v in r.items()} for r in doc["steps"]]
    tol = float(problem.tolerance.abs)
    # the table is really wrong under the algorithm, even from the student's own rows ...
    assert not same_rows(list(problem.trace.rows), student, tol)
    assert not same_rows(mutant_rows(problem, Mutant("none", ""), student), student, tol)
    # ... and a mutant named ``code`` gives every row of it, from the student's own rows
    candidates = [m for m in kind.mutants if m.code == code
                  and (m.params is None or m.params(problem.trace.params) is not None)]
    reproduced = [m for m in candidates
                  if same_rows(mutant_rows(problem, m, student), student, tol)]
    assert reproduced, f"no {code} mutant reproduces {name}"
    assert all(rule in m.message for m in reproduced)
    # no other mistake explains the whole table
    others = [m for m in kind.mutants if m.code != code
              and (m.params is None or m.params(problem.trace.params) is not None)]
    assert not [m.code for m in others if same_rows(mutant_rows(problem, m, student),
                                                       student, tol)]
    # the result the student gave is what the kind computes from their own rows
    assert kind.result(problem.trace.params, student) == doc["result"]
    assert kind.result(problem.trace.params, student) != problem.trace.result


@pytest.mark.parametrize("name, code, rule, rows", MISTAKES)
def test_the_grader_diagnoses_each_mistake(name, code, rule, rows):
    problem, _, ans = _fixture(name)
    result = grade(problem, ans)
    diagnoses = {d.code: d for d in result.diagnoses}
    assert code in diagnoses
    assert rows <= set(diagnoses[code].rows)
    explained = set()
    for m in problem.definition.mutants:
        if m.code == code:
            explained |= set(replay(problem, result, m)[0])
    assert rows <= explained


INSIDE_PROBLEMS = ["u1-q06a-even-odd-concave-inside", "u1-q06b-even-odd-ray-through-vertex",
                   "u1-q07a-winding-number-angles", "u1-q07b-winding-number-pentagram",
                   "x-even-odd-point-on-boundary", "x-winding-hole-polygon-zero"]


@pytest.mark.parametrize("problem_id", INSIDE_PROBLEMS)
def test_a_correct_table_gets_full_marks_and_no_diagnosis(problem_id):
    p = bank(problem_id)
    result = grade(p, reference_answer(p))
    assert result.score == result.max_score
    assert [d.code for d in result.diagnoses] == []


def test_mutants_that_cannot_differ_do_not_apply():
    square = solve(EVEN_ODD, {"polygon": BOX, "point": [1, 1]}).params  # no vertex on y = 1
    vertex_rules = [m for m in EVEN_ODD.mutants if m.code == "wrong_vertex_rule"]
    assert vertex_rules and all(m.params(square) is None for m in vertex_rules)
    angles = solve(WINDING, {"polygon": BOX, "point": [1, 1]}, {"method": "angles"}).params
    applicable = {m.code for m in WINDING.mutants if m.params(angles) is not None}
    assert applicable == {"wrong_direction"}


def test_feedback_states_the_rule_with_the_numbers():
    p = bank("u1-q06b-even-odd-ray-through-vertex")
    states = p.trace.states
    assert EVEN_ODD.explain(None, states[4]) == (
        "edge 5 (6, 4)→(1, 0) ((6, 4) lies on the line y = 4: not above it): no endpoint has "
        "y > 4, so it does not cross (crossings so far: 2)")
    assert "horizontal, so it never crosses" in EVEN_ODD.explain(None, states[2])
    assert "x = 66/7 > 3: it crosses" in EVEN_ODD.explain(None, states[1])
    w = winding(TRIANGLE, [-1, 2]).states
    assert WINDING.explain(w[1], w[2]).endswith("going down: −1 (sum so far: 0)")
    a = bank("u1-q07a-winding-number-angles").trace.states
    assert "-66.80° (clockwise: negative)" in WINDING.explain(a[1], a[2])
    b = even_odd(BOX, [2, 0]).states
    assert "on the boundary" in EVEN_ODD.explain(None, b[0])
