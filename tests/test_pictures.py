"""The pictures in the reports: chosen by what a problem is about, and escaped."""

from __future__ import annotations

from helpers import answer, bank, reference_answer

from grader.grade import grade
from grader.pictures import polygon_svg, shapes_svg
from grader.report import picture_of, render_html


def test_a_fill_is_drawn_on_its_grid_with_y_down():
    p = bank("u1-q05b-flood-fill-8-connected")
    svg = picture_of(grade(p, reference_answer(p)))
    assert 'class="pixels"' in svg and svg.count('class="px both"') == len(p.trace.result["pixels"])


def test_an_inside_test_draws_the_polygon_the_ray_and_the_crossings():
    p = bank("u1-q06b-even-odd-ray-through-vertex")
    counted = [r["edge"] for r in p.trace.rows if r["crosses"]]
    rows = [(r["edge"], not r["crosses"] if r["edge"] == counted[0] else r["crosses"],
             r["x_cross"]) for r in p.trace.rows]
    svg = picture_of(grade(p, answer(("edge", "crosses", "x_cross"), rows)))
    assert 'class="plane polygon"' in svg and 'class="ray"' in svg
    assert svg.count('class="crossing ref"') == len(counted)
    assert svg.count('class="crossing mine"') == len(counted) - 1  # one was missed


def test_a_transformation_draws_each_step_and_the_students_points():
    p = bank("u2-q08-translate-triangle-2-1")
    fields = ("step", "point", "x", "y")
    rows = [[r[f] for f in fields] for r in p.trace.rows]
    rows[0][2] += 1  # A' is off by one
    svg = picture_of(grade(p, answer(fields, rows)))
    assert svg.count('class="stage') == 2  # as given, after step 1
    assert svg.count('class="mine right"') == 2 and svg.count('class="mine wrong"') == 1


def test_picture_text_is_escaped():
    assert "<script>" not in polygon_svg([(0, 0), (2, 0), (2, 2)], (1, 1), [2],
                                         title="<script>x</script>")
    svg = shapes_svg([("<b>", {"<i>": (0, 0), "B": (1, 1)})], {}, title="t")
    assert "<i>" not in svg and "&lt;i&gt;" in svg


def test_every_course_problem_has_a_picture_in_its_report():
    from grader.demo import course_problems

    for p in course_problems():
        html = render_html([grade(p, reference_answer(p))], heading=p.title)
        assert "<svg" in html, p.id
