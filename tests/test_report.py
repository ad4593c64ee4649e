"""What a graded answer looks like: the JSON object (against its shipped schema), the
terminal table, and the HTML report (escaped, with the pixel picture)."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
from helpers import KPXY_ROWS_Q14A, answer, bank, reference_answer

from grader.answer import Answer, AnswerRow, Cell
from grader.grade import grade
from grader.report import render_html, render_terminal, result_document, use_colour

SCHEMA = json.loads((Path(__file__).resolve().parent.parent / "grader" / "schemas"
                     / "check.schema.json").read_text(encoding="utf-8"))
KPXY = ("k", "p", "x", "y")


def q14a():
    return grade(bank("u1-q14a-midpoint-circle-r10"), answer(KPXY, KPXY_ROWS_Q14A))


def test_the_json_object_obeys_its_schema():
    for result in (q14a(), grade(bank("u1-q11-midpoint-ellipse-8-6"),
                                 reference_answer(bank("u1-q11-midpoint-ellipse-8-6")))):
        doc = json.loads(json.dumps(result_document(result)))
        jsonschema.Draft202012Validator(SCHEMA).validate(doc)


def test_the_json_object_says_what_spec_promises():
    doc = result_document(q14a())
    assert doc["problem"] == "u1-q14a-midpoint-circle-r10"
    assert doc["max_score"] == 3 and 0 < doc["score"] < 3
    assert set(doc["parts"]) == {"setup", "steps", "result"}
    row7 = doc["steps"][6]
    assert row7["status"] == "wrong" and row7["row"] == 7 and row7["k"] == 6
    assert row7["fields"]["p"] == {"expected": 5, "got": -5, "status": "wrong"}
    assert doc["steps"][7]["fields"]["p"]["status"] == "carried"
    assert {d["code"] for d in doc["diagnoses"]} == {"sign_error", "past_termination"}
    assert doc["first_mistake"]["row"] == 7


def test_the_terminal_table_marks_rows_and_the_first_mistake():
    text = render_terminal(q14a(), colour=False)
    lines = text.splitlines()
    row7 = next(line for line in lines if line.startswith("7 "))
    assert "-5 ✗ [5]" in row7 and "wrong" in row7 and "← first mistake" in row7
    assert "\033[" not in text
    assert "score: 2.11 / 3   (setup 0.6/0.6, steps 1.16/1.8, result 0.35/0.6)" in text
    assert "follow-through:" in text
    coloured = render_terminal(q14a(), colour=True)
    assert "\033[31m" in coloured


def test_no_colour_when_not_a_terminal_or_no_color_is_set(monkeypatch):
    class Tty:
        def isatty(self):
            return True

    assert use_colour(Tty())
    monkeypatch.setenv("NO_COLOR", "1")
    assert not use_colour(Tty())


def test_the_html_report_escapes_student_text_and_draws_pixels():
    p = bank("u1-q13b-bresenham-20-10-30-18")
    cells = [{f: Cell(r[f]) for f in KPXY} for r in p.trace.rows]
    cells[2]["p"] = Cell(None, text="<script>alert(1)</script>", error="not a number")
    evil = Answer("<img src=x onerror=alert(1)>.csv", tuple(AnswerRow(c) for c in cells),
                  fields=KPXY, warnings=("column 'x<b>' ignored",))
    html = render_html([grade(p, evil)], heading="Your answer <b>")
    assert "<script>alert(1)</script>" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "<img src=x" not in html and "Your answer &lt;b&gt;" in html
    assert "<svg" in html and 'class="px both"' in html
    assert "First mistake:" in html
