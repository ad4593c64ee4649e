"""Boundary fill and flood fill against independent truth: the oracle's visit orders and
examples, a naive recursive fill and a BFS over random grids, bad inputs, follow-through
states, the mutants' diagnoses, and answers drawn as a grid picture."""

from __future__ import annotations

import json
from collections import deque
from pathlib import Path

import pytest
from helpers import answer, bank, problem, reference_answer
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.answers import read_answer
from grader.diagnose import replay
from grader.grade import grade
from grader.grid_picture import read_grid_picture
from reference import MAX_ROWS, SolverError, solve
from reference import boundary_fill as bf
from reference import fill_common as fc
from reference import flood_fill as ff

DATA = Path(__file__).resolve().parent / "data" / "fills"
KXY = ("k", "x", "y")

#: the oracle's 4x4 open interior, border 9, cells (1..4, 1..4)
BOX = ["999999", "900009", "900009", "900009", "900009", "999999"]
HB_BOX = [(2, 2), (3, 2), (4, 2), (4, 3), (3, 3), (2, 3), (1, 3), (1, 4), (2, 4), (3, 4),
          (4, 4), (1, 2), (1, 1), (2, 1), (3, 1), (4, 1)]
GFG_BOX = [(2, 2), (3, 2), (4, 2), (4, 3), (4, 4), (3, 4), (2, 4), (1, 4), (1, 3), (2, 3),
           (3, 3), (1, 2), (1, 1), (2, 1), (3, 1), (4, 1)]
#: TheAlgorithms/Java BoundaryFillTest's image (symmetric, so rows/columns do not matter)
THE_ALGORITHMS = ["0000000", "0333300", "0300300", "0300333", "0333003", "0003003", "0003333"]
#: GeeksforGeeks' flood-fill screen and its result from (4, 4) with colour 3
GFG_SCREEN = ["11111111", "11111100", "10011011", "12222010",
              "11122010", "11122220", "11111211", "11111221"]
GFG_RESULT = ["11111111", "11111100", "10011011", "13333010",
              "11133010", "11133330", "11111311", "11111331"]


def pixels(trace):
    return [(r["x"], r["y"]) for r in trace.rows]


def painted(grid, filled, fill):
    return ["".join(fill if (x, y) in filled else c for x, c in enumerate(line))
            for y, line in enumerate(grid)]


# --- the oracle ---------------------------------------------------------------------------

def test_hearn_baker_and_gfg_orders_on_the_4x4_interior():
    hb = solve(bf.KIND, {"grid": BOX, "seed": [2, 2], "boundary": "9"})
    gfg = solve(bf.KIND, {"grid": BOX, "seed": [2, 2], "boundary": "9"}, {"order": "gfg"})
    assert pixels(hb) == HB_BOX
    assert pixels(gfg) == GFG_BOX
    assert [r["k"] for r in hb.rows] == list(range(16))
    assert pixels(bank("x-boundary-fill-4x4-hb-order").trace) == HB_BOX
    assert pixels(bank("x-boundary-fill-4x4-gfg-order").trace) == GFG_BOX


def test_the_orders_coincide_on_3x3_so_the_order_mutant_does_not_apply():
    box3 = ["99999", "90009", "90009", "90009", "99999"]
    hb = fc.fill_order(box3, (2, 2), inside=lambda c: c != "9", order=fc.HB_4)
    assert hb == fc.fill_order(box3, (2, 2), inside=lambda c: c != "9", order=fc.GFG_4)
    params = bf.prepare({"grid": box3, "seed": [2, 2], "boundary": "9"}, {})
    order_mutant = next(m for m in bf.KIND.mutants if m.code == "wrong_neighbour_order")
    assert order_mutant.params(params) is None


def test_four_connected_stays_in_its_pocket_eight_leaks_through_the_corner():
    given = {"grid": THE_ALGORITHMS, "seed": [2, 2], "boundary": "3", "fill": "5"}
    four = solve(bf.KIND, given)
    eight = solve(bf.KIND, {**given, "connectivity": 8})
    assert set(four.result["pixels"]) == {(2, 2), (2, 3), (3, 2), (3, 3)}
    assert set(eight.result["pixels"]) == {(2, 2), (2, 3), (3, 2), (3, 3),
                                           (4, 4), (4, 5), (5, 4), (5, 5)}
    q04b = bank("u1-q04b-boundary-fill-8-connected").trace
    assert len(q04b.result["pixels"]) == 8


def test_gfg_flood_fill_example():
    trace = solve(ff.KIND, {"grid": GFG_SCREEN, "seed": [4, 4], "fill": "3"})
    assert painted(GFG_SCREEN, set(trace.result["pixels"]), "3") == GFG_RESULT
    eight = solve(ff.KIND, {"grid": GFG_SCREEN, "seed": [4, 4], "fill": "3",
                            "connectivity": 8})
    assert set(eight.result["pixels"]) == set(trace.result["pixels"])  # they agree here
    assert pixels(bank("u1-q05a-flood-fill-4-connected").trace) == pixels(trace)


def test_flood_and_boundary_fill_differ_on_a_two_coloured_interior():
    q05b = bank("u1-q05b-flood-fill-8-connected")
    flood = set(q05b.trace.result["pixels"])
    grid = q05b.given["grid"]
    assert {grid[y][x] for x, y in flood} == {"a"}
    assert (3, 4) in flood and (4, 5) in flood  # reached only diagonally
    four = solve(ff.KIND, {**q05b.given, "connectivity": 4})
    assert (3, 4) not in four.result["pixels"]
    boundary = bank("x-boundary-fill-repaints-two-colours").trace
    assert len(boundary.result["pixels"]) == 30 > len(flood)
    assert {grid[y][x] for x, y in boundary.result["pixels"]} == {"a", "b"}


def test_boundary_fill_repaints_other_colours_and_stops_at_pre_filled_pixels():
    q04a = bank("u1-q04a-boundary-fill-4-connected").trace
    assert (4, 1) in q04a.result["pixels"]            # the 'o' pixel is repainted
    assert (3, 3) not in q04a.result["pixels"]        # the hole inside the inner '#'
    given = {"grid": ["#####", "#.*.#", "#####"], "seed": [1, 1]}
    assert solve(bf.KIND, given).result["pixels"] == [(1, 1)]


def test_out_of_grid_neighbours_are_skipped():
    trace = bank("x-flood-fill-set-only-grid-edge").trace
    assert pixels(trace)[:4] == [(0, 0), (1, 0), (2, 0), (3, 0)]
    assert all(0 <= x < 6 and 0 <= y < 5 for x, y in pixels(trace))


# --- properties over random grids ---------------------------------------------------------

def naive(grid, seed, inside, order):
    """The textbook recursion, literally."""
    coloured: dict[tuple[int, int], None] = {}

    def fill(x, y):
        if not (0 <= y < len(grid) and 0 <= x < len(grid[0])):
            return
        if (x, y) in coloured or not inside(grid[y][x]):
            return
        coloured[(x, y)] = None
        for dx, dy in order:
            fill(x + dx, y + dy)

    fill(*seed)
    return list(coloured)


def bfs(grid, seed, inside, connectivity):
    offsets = fc.HB_4 if connectivity == 4 else fc.HB_8
    if not inside(grid[seed[1]][seed[0]]):
        return set()
    seen, queue = {seed}, deque([seed])
    while queue:
        x, y = queue.popleft()
        for dx, dy in offsets:
            q = (x + dx, y + dy)
            if (0 <= q[1] < len(grid) and 0 <= q[0] < len(grid[0]) and q not in seen
                    and inside(grid[q[1]][q[0]])):
                seen.add(q)
                queue.append(q)
    return seen


@st.composite
def fill_problems(draw):
    width, height = draw(st.integers(1, 8)), draw(st.integers(1, 8))
    grid = [draw(st.text(alphabet="#.o*", min_size=width, max_size=width))
            for _ in range(height)]
    seed = (draw(st.integers(0, width - 1)), draw(st.integers(0, height - 1)))
    connectivity = draw(st.sampled_from([4, 8]))
    order = draw(st.sampled_from(["hb", "gfg"]))
    if draw(st.booleans()):
        order = [list(o) for o in draw(st.permutations(fc.NAMED_ORDERS["hb"][connectivity]))]
    return grid, seed, connectivity, order


def inside_of(mode, grid, seed):
    if mode == "boundary":
        return lambda c: c not in "#*"
    target = grid[seed[1]][seed[0]]
    return lambda c: c == target and c != "*"


@settings(max_examples=300, deadline=None)
@given(fill_problems(), st.sampled_from(["boundary", "flood"]))
def test_fill_order_is_the_recursion_and_its_set_the_component(case, mode):
    grid, seed, connectivity, order = case
    inside = inside_of(mode, grid, seed)
    offsets = fc.neighbour_order(order, connectivity)
    got = fc.fill_order(grid, seed, connectivity=connectivity, inside=inside, order=offsets)
    assert got == naive(grid, seed, inside, offsets)
    assert len(got) == len(set(got))
    assert set(got) == bfs(grid, seed, inside, connectivity)
    if mode == "boundary":
        assert all(grid[y][x] not in "#*" for x, y in got)
    if connectivity == 4:
        eight = fc.fill_order(grid, seed, connectivity=8, inside=inside)
        assert set(eight) >= set(got)


@settings(max_examples=200, deadline=None)
@given(fill_problems(), st.sampled_from([bf.KIND, ff.KIND]))
def test_from_row_and_step_round_trip_over_whole_traces(case, kind):
    grid, seed, connectivity, order = case
    try:
        trace = solve(kind, {"grid": grid, "seed": list(seed), "connectivity": connectivity},
                      {"order": order})
    except SolverError:
        return  # a seed on the boundary or already filled: refused, tested below
    params = trace.params
    assert len(trace.rows) <= kind.estimate(params)
    assert [r["k"] for r in trace.rows] == list(range(len(trace.rows)))
    for state in trace.states:
        again = kind.from_row(params, kind.row(state), state)
        assert again == state
        assert kind.step(again) == kind.step(state)


# --- large grids ----------------------------------------------------------------------------

def test_a_600x600_open_grid_needs_no_recursion_and_fills_the_component():
    grid = ["." * 600] * 600
    trace = solve(ff.KIND, {"grid": grid, "seed": [300, 300]})
    assert len(trace.rows) == 360_000
    assert set(trace.result["pixels"]) == bfs(grid, (300, 300), lambda c: c == ".", 4)
    assert pixels(trace)[:3] == [(300, 300), (301, 300), (302, 300)]  # right first


def test_an_over_long_fill_is_refused_before_it_runs():
    grid = ["." * 1001] * 1000
    with pytest.raises(SolverError, match="more than the 1,000,000 allowed"):
        solve(bf.KIND, {"grid": grid, "seed": [0, 0]})
    assert 1001 * 1000 > MAX_ROWS


# --- bad input ------------------------------------------------------------------------------

@pytest.mark.parametrize("kind, given, options, message", [
    (bf.KIND, {"grid": ["###", "#.", "###"], "seed": [1, 1]}, {}, "ragged: row 1 has 2"),
    (bf.KIND, {"grid": [], "seed": [0, 0]}, {}, "non-empty list"),
    (ff.KIND, {"grid": [""], "seed": [0, 0]}, {}, "rows must not be empty"),
    (ff.KIND, {"grid": "#.#", "seed": [0, 0]}, {}, "non-empty list"),
    (bf.KIND, {"grid": ["#.#"], "seed": [3, 0]}, {}, r"seed \(3, 0\) is outside the 3x1"),
    (ff.KIND, {"grid": ["#.#"], "seed": [1, -1]}, {}, "outside"),
    (bf.KIND, {"grid": ["#.#"], "seed": [0, 0]}, {}, "on a boundary pixel '#'"),
    (bf.KIND, {"grid": ["#*#"], "seed": [1, 0]}, {}, "already has the fill colour '\\*'"),
    (ff.KIND, {"grid": ["#*#"], "seed": [1, 0]}, {}, "already has the fill colour"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "connectivity": 6}, {}, "4 or 8, not 6"),
    (ff.KIND, {"grid": ["#.#"], "seed": [1, 0], "connectivity": True}, {}, "4 or 8"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "boundary": "##"}, {}, "boundary must be one"),
    (ff.KIND, {"grid": ["#.#"], "seed": [1, 0], "fill": ""}, {}, "fill must be one character"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "fill": 5}, {}, "fill must be one character"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "boundary": "x", "fill": "x"}, {},
     "boundary and fill are both 'x'"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0]}, {"order": "zigzag"}, "must be one of hb, gfg"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0]}, {"order": [[1, 0], [1, 0], [0, 1], [0, -1]]},
     "each of the 4 neighbours"),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "connectivity": 8}, {"order": "hb"}, None),
    (bf.KIND, {"grid": ["#.#"], "seed": [1, 0], "connectivity": 8},
     {"order": [[1, 0], [-1, 0], [0, 1], [0, -1]]}, "each of the 8 neighbours"),
    (ff.KIND, {"grid": ["#.#"], "seed": [1, 0]}, {"grade_order": "no"}, "true or false"),
])
def test_bad_input_is_refused_with_its_reason(kind, given, options, message):
    if message is None:
        solve(kind, given, options)  # the control case: accepted
        return
    with pytest.raises(SolverError, match=message):
        solve(kind, given, options)


def test_a_bad_problem_file_names_the_reason():
    from grader.errors import ProblemFileErrors

    with pytest.raises(ProblemFileErrors, match="ragged"):
        problem("kind: flood_fill\ngiven: {grid: ['..', '...'], seed: [0, 0]}")
    with pytest.raises(ProblemFileErrors, match="connectivity"):
        problem("kind: flood_fill\ngiven: {grid: ['..'], seed: [0, 0], connectivity: 6}")


# --- follow-through states ------------------------------------------------------------------

def test_from_row_places_a_pixel_at_its_place_in_the_order():
    params = bf.prepare({"grid": BOX, "seed": [2, 2], "boundary": "9"}, {})
    like = bf.KIND.first(params)
    # the student skipped ahead to (1, 3): the next pixel is the one after it
    state = bf.KIND.from_row(params, {"k": 1, "x": 1, "y": 3}, like)
    assert state.k == HB_BOX.index((1, 3))
    assert (bf.KIND.step(state).x, bf.KIND.step(state).y) == (1, 4)
    # a pixel the fill never colours keeps the expected place
    wall = bf.KIND.from_row(params, {"k": 1, "x": 0, "y": 0}, like)
    assert (wall.k, wall.x, wall.y) == (0, 0, 0)
    assert (bf.KIND.step(wall).x, bf.KIND.step(wall).y) == HB_BOX[1]
    assert bf.KIND.from_row(params, {"k": 5, "x": 0, "y": 0}).k == 5
    last = bf.KIND.from_row(params, {"k": 15, "x": 4, "y": 1}, like)
    assert bf.KIND.step(last) is None
    with pytest.raises(ValueError, match="x must be an integer"):  # the grader falls back
        bf.KIND.from_row(params, {"k": 1, "x": 2.5, "y": 3}, like)


def test_explain_says_why_the_next_pixel_is_next():
    trace = solve(bf.KIND, {"grid": BOX, "seed": [2, 2], "boundary": "9"})
    s = trace.states
    assert "first neighbour of (4, 2)" in fc.explain(s[2], s[3])
    back = fc.explain(s[10], s[11])  # (4, 4) is a dead end: back to (1, 3), then up
    assert "returns to (1, 3)" in back and back.endswith("is (1, 2)")
    assert fc.explain(None, s[0]).startswith("the seed (2, 2)")


def test_steps_graded_follows_grade_order():
    assert bf.KIND.steps_graded(bank("x-boundary-fill-4x4-hb-order").trace.params) is True
    assert ff.KIND.steps_graded(bank("x-flood-fill-set-only-grid-edge").trace.params) is False


# --- mutants and diagnoses ------------------------------------------------------------------

def codes(result):
    return {d.code: list(d.rows) for d in result.diagnoses}


def mutant(kind, code):
    return next(m for m in kind.mutants if m.code == code)


def test_reference_answers_earn_full_marks_with_no_diagnosis():
    for pid in ("u1-q04a-boundary-fill-4-connected", "u1-q04b-boundary-fill-8-connected",
                "u1-q05a-flood-fill-4-connected", "u1-q05b-flood-fill-8-connected"):
        p = bank(pid)
        result = grade(p, reference_answer(p))
        assert result.score == p.marks and result.diagnoses == ()


def test_wrong_neighbour_order_is_diagnosed_from_a_gfg_table():
    p = bank("x-boundary-fill-4x4-hb-order")
    wrong = answer(KXY, [(k, x, y) for k, (x, y) in enumerate(GFG_BOX)])
    result = grade(p, wrong)
    expected_rows = [k + 1 for k, (a, b) in enumerate(zip(HB_BOX, GFG_BOX)) if a != b]
    explained, contradicted = replay(p, result, mutant(bf.KIND, "wrong_neighbour_order"))
    assert explained == expected_rows and contradicted == 0
    assert codes(result)["wrong_neighbour_order"] == expected_rows
    assert result.score < p.marks


def test_the_gfg_fixture_csv_reads_and_is_diagnosed():
    p = bank("x-boundary-fill-4x4-hb-order")
    result = grade(p, read_answer(DATA / "x-boundary-fill-4x4-hb-order-gfg-answer.csv", p))
    assert [(s.fields["x"].got, s.fields["y"].got) for s in result.steps] == GFG_BOX
    assert "wrong_neighbour_order" in codes(result)


def test_wrong_connectivity_is_diagnosed_from_a_4_connected_table():
    # 8-connected, the fill jumps diagonally to (4, 1) before returning; 4-connected
    # cannot, so its table goes back to (1, 2) at row 5.
    text = ("kind: boundary_fill\ngiven: {grid: ['######', '#..#.#', '#...##', '######',"
            " '#....#', '######'], seed: [1, 1], connectivity: 8}\n")
    p = problem(text)
    assert pixels(p.trace) == [(1, 1), (2, 1), (2, 2), (3, 2), (4, 1), (1, 2)]
    four = [(1, 1), (2, 1), (2, 2), (3, 2), (1, 2)]
    result = grade(p, answer(KXY, [(k, x, y) for k, (x, y) in enumerate(four)]))
    explained, _ = replay(p, result, mutant(bf.KIND, "wrong_connectivity"))
    assert explained == [5]
    assert "wrong_connectivity" in codes(result)
    # and the mutant's own trace is the 4-connected fill
    params = mutant(bf.KIND, "wrong_connectivity").params(p.trace.params)
    assert params.connectivity == 4 and params.visits == four


def test_crossed_boundary_in_a_boundary_fill_is_a_flood_fill():
    text = ("kind: boundary_fill\ngiven: {grid: ['########', '#aaabbb#', '#aaabbb#',"
            " '#aabbbb#', '#bbabbb#', '#bbbaab#', '########'], seed: [1, 1]}\n")
    p = problem(text)
    flood = fc.fill_order(p.given["grid"], (1, 1), inside=lambda c: c == "a")
    result = grade(p, answer(KXY, [(k, x, y) for k, (x, y) in enumerate(flood)]))
    explained, contradicted = replay(p, result, mutant(bf.KIND, "crossed_boundary"))
    assert explained and contradicted == 0
    assert "crossed_boundary" in codes(result)


def test_crossed_boundary_in_a_flood_fill_is_a_boundary_fill():
    p = bank("u1-q05b-flood-fill-8-connected")
    doc = json.loads((DATA / "u1-q05b-boundary-fill-answer.json").read_text())
    result = grade(p, read_answer(DATA / "u1-q05b-boundary-fill-answer.json", p))
    assert len(result.answer.rows) == len(doc["steps"]) == 30
    crossed = mutant(ff.KIND, "crossed_boundary")
    assert crossed.params(p.trace.params).boundary == "#"  # not the interior's 'b'
    explained, contradicted = replay(p, result, crossed)
    assert 4 in explained and 30 in explained and contradicted == 0
    assert "crossed_boundary" in codes(result)


def test_mutants_that_change_nothing_do_not_apply():
    params = ff.prepare({"grid": ["....", "...."], "seed": [0, 0]}, {"grade_order": False})
    assert mutant(ff.KIND, "wrong_neighbour_order").params(params) is None
    assert mutant(ff.KIND, "crossed_boundary").params(params) is None  # one colour only
    open_box = bf.prepare({"grid": BOX, "seed": [2, 2], "boundary": "9"}, {})
    assert mutant(bf.KIND, "wrong_connectivity").params(open_box) is None  # same visits
    assert mutant(bf.KIND, "crossed_boundary").params(open_box) is None


def test_the_wrong_connectivity_mutant_keeps_a_custom_order():
    params = bf.prepare({"grid": THE_ALGORITHMS, "seed": [2, 2], "boundary": "3"},
                        {"order": [[0, -1], [0, 1], [-1, 0], [1, 0]]})
    eight = fc._other_connectivity(params)
    assert eight is not None and eight.connectivity == 8
    assert eight.order == ((0, -1), (0, 1), (-1, 0), (1, 0)) + fc.HB_8[4:]
    params8 = bf.prepare({"grid": THE_ALGORITHMS, "seed": [2, 2], "boundary": "3",
                          "connectivity": 8},
                         {"order": [list(o) for o in reversed(fc.HB_8)]})
    four = fc._other_connectivity(params8)
    assert four is not None and four.order == tuple(reversed(fc.HB_4))


# --- answers drawn as a grid picture ----------------------------------------------------------

Q04A = ["########", "#...o..#", "#.####.#", "#.#  #.#", "#.####.#", "#......#", "#......#",
        "########"]


def test_the_picture_fixture_reads_as_the_filled_set():
    lines = (DATA / "u1-q04a-picture.txt").read_text().split("\n")
    got = read_grid_picture(lines, grid=Q04A, fill="*")
    assert got is not None
    filled, warnings = got
    assert set(filled) == set(bank("u1-q04a-boundary-fill-4-connected").trace.result["pixels"])
    assert warnings == []


def test_a_picture_with_trailing_spaces_and_a_blank_line():
    grid = ["#..#", "#..#"]
    assert read_grid_picture(["#**#  ", "#.*#", "", "  "], grid=grid, fill="*") == (
        [(1, 0), (2, 0), (2, 1)], [])


def test_a_grid_with_spaces_as_pixels_is_read_as_written():
    grid = ["#  #", "####"]
    assert read_grid_picture(["#* #", "####"], grid=grid, fill="*") == ([(1, 0)], [])


def test_not_a_picture():
    grid = ["#..#", "#..#"]
    assert read_grid_picture(["#**#"], grid=grid, fill="*") is None            # too few rows
    assert read_grid_picture(["#**#", "#..#", "#..#"], grid=grid, fill="*") is None
    assert read_grid_picture(["#***#", "#..#"], grid=grid, fill="*") is None   # too wide
    assert read_grid_picture(["k,x,", "0,1,"], grid=grid, fill="*") is None    # a table
    assert read_grid_picture([], grid=grid, fill="*") is None


def test_strange_characters_are_warned_about_and_not_filled():
    grid = ["#....#"]
    filled, warnings = read_grid_picture(["#*?*.#"], grid=grid, fill="*")
    assert filled == [(1, 0), (3, 0)]
    assert warnings == ["pixel (2, 0) is '?', neither the fill '*' nor the grid's '.'; "
                        "read as not filled"]
    many = read_grid_picture(["#*abcdefg*#", "#.........#"], grid=["#.........#"] * 2,
                             fill="*")
    assert many is not None and len(many[1]) == 6 and "2 more pixels" in many[1][-1]


def test_another_fill_character_is_read_as_the_fill_with_a_warning():
    filled, warnings = read_grid_picture(["1 1 1", "1 3 1"], grid=["111", "121"], fill="5")
    assert filled == [(1, 1)]
    assert "with '3', not '5'" in warnings[0]


def test_pixels_already_of_the_fill_colour_are_not_counted():
    assert read_grid_picture(["#**#"], grid=["#.*#"], fill="*") == ([(1, 0)], [])
