"""grader export: results.json as Canvas, Moodle and Blackboard grade files, byte for byte
against golden files (tests/data/lms/), and the pitfalls of research/lms-formats.md §0, §1.4."""

from __future__ import annotations

import copy
import csv
import io
import json
import zipfile
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
from helpers import BANK

from grader.batch import Student, grade_folder
from grader.errors import UsageError
from grader.lms.export import (
    canvas_number,
    export,
    export_file,
    points_text,
    read_canvas_gradebook,
    read_results,
)
from grader.problem import load_problem
from grader.reports import write_reports
from grader.tables import render_csv

DATA = Path(__file__).resolve().parent / "data" / "lms"
GRADEBOOK = DATA / "canvas_gradebook.csv"
LAB3 = "Lab 3: Bresenham (12345)"
MOODLE_ITEM = "Assignment: Lab 3 - Bresenham"
BB_COLUMN = "Lab 3 Bresenham [Total Pts: 10 Score] |1281892"


def results() -> dict[str, Any]:
    return json.loads((DATA / "results.json").read_text(encoding="utf-8"))


def rows(data: bytes) -> list[list[str]]:
    """An export parsed back (it must be UTF-8 without a BOM, comma-delimited)."""
    return list(csv.reader(io.StringIO(data.decode("utf-8"), newline="")))


def column(data: bytes, name: str) -> dict[str, str]:
    """ID -> the cell under ``name`` for each student row of a Canvas file."""
    table = rows(data)
    i, ident = table[0].index(name), table[0].index("ID")
    return {r[ident]: r[i] for r in table[1:] if r[ident]}


# --- golden files --------------------------------------------------------------------------------

@pytest.mark.parametrize("golden, to, kwargs", [
    ("canvas_filled.csv", "canvas", {"gradebook": GRADEBOOK, "column": LAB3}),
    ("canvas_filled_only.csv", "canvas", {"gradebook": GRADEBOOK, "column": LAB3,
                                          "keep_other_columns": False}),
    ("canvas_minimal.csv", "canvas", {"column": LAB3}),
    ("moodle.csv", "moodle", {"column": MOODLE_ITEM}),
    ("moodle_idnumber.csv", "moodle", {"column": MOODLE_ITEM, "moodle_id": "idnumber"}),
    ("blackboard.csv", "blackboard", {"column": BB_COLUMN}),
])
def test_every_format_matches_its_golden_file(golden, to, kwargs):
    kwargs = dict(kwargs)
    if "gradebook" in kwargs:
        kwargs["gradebook"] = kwargs["gradebook"].read_bytes()
    got = export(results(), to, **kwargs)
    assert got == (DATA / golden).read_bytes()
    assert got == export(results(), to, **kwargs)          # deterministic


def test_the_golden_files_say_what_the_note_says():
    """The golden files themselves, checked against research/lms-formats.md."""
    filled = (DATA / "canvas_filled.csv").read_bytes()
    assert filled.count(b"\r\n") == len(filled.splitlines()) and b"\r\r" not in filled
    first = filled.split(b"\r\n")[:3]
    assert first[0] == (GRADEBOOK.read_bytes().split(b"\r\n")[0])   # the header as exported
    assert first[1] == b",,,,Manual Posting,,,,,"                     # the posting row kept
    assert first[2].startswith(b"    Points Possible,,,,10.00,")      # 4 spaces, kept as is
    assert (DATA / "canvas_minimal.csv").read_bytes().startswith(
        b"Student,ID,SIS User ID,SIS Login ID,Section,Lab 3: Bresenham (12345)\r\n"
        b"    Points Possible,,,,,10\r\n")
    assert (DATA / "moodle.csv").read_bytes().startswith(
        b"Email address,Assignment: Lab 3 - Bresenham (Real),"
        b"Assignment: Lab 3 - Bresenham (Feedback)\r\n")
    assert (DATA / "blackboard.csv").read_bytes().startswith(
        b'"Username","Lab 3 Bresenham [Total Pts: 10 Score] |1281892"\r\n"jdoe","8.5"\r\n')


# --- Canvas with a gradebook ---------------------------------------------------------------------

def test_the_gradebook_keeps_every_row_and_column_and_fills_by_canvas_id():
    warnings: list[str] = []
    out = export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column=LAB3,
                 warn=warnings.append)
    table, source = rows(out), rows(GRADEBOOK.read_bytes())
    assert len(table) == len(source) and [r[1] for r in table] == [r[1] for r in source]
    assert table[0] == source[0]
    assert column(out, LAB3) == {"4711": "8.5", "4712": "10", "4713": "3.33",
                                 "4714": "7.00",        # no submission: Canvas's cell stays
                                 "4715": "EX",          # excused: kept, with a warning
                                 "4716": "",            # not in the results: blank
                                 "4799": ""}            # the Test Student
    assert column(out, "Quiz, part 1 (2) (555)") == column(GRADEBOOK.read_bytes(),
                                                           "Quiz, part 1 (2) (555)")
    assert any("4715" in w and "excused" in w for w in warnings)
    assert any("4720" in w and "not in the gradebook" in w for w in warnings)


@pytest.mark.parametrize("name", [LAB3, "12345", "(12345)", "Renamed since (12345)",
                                  "Lab 3: Bresenham", f"  {LAB3} "])
def test_the_column_is_matched_exactly_by_its_id_or_by_its_title(name):
    out = export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column=name)
    assert out == (DATA / "canvas_filled.csv").read_bytes()


def test_a_title_that_ends_in_digits_in_brackets_is_matched_by_the_last_ones():
    out = export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column="555")
    assert column(out, "Quiz, part 1 (2) (555)")["4711"] == "8.5"
    assert column(out, LAB3)["4711"] == ""
    with pytest.raises(UsageError, match="no column '2'"):
        export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column="2")


def test_an_unknown_column_is_refused_listing_the_assignment_columns():
    with pytest.raises(UsageError) as info:
        export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column="Lab 4 (999)",
               gradebook_name="gb.csv")
    message = str(info.value)
    assert message.startswith("gb.csv: no column 'Lab 4 (999)' in the gradebook")
    assert f"'{LAB3}'" in message and "'Quiz, part 1 (2) (555)'" in message
    assert "Current Score" not in message


@pytest.mark.parametrize("name, kind", [("Current Score", "total"),
                                        ("Final Score", "total"), ("Notes", "read only")])
def test_totals_and_read_only_columns_are_refused(name, kind):
    book = ("Student,ID,SIS Login ID,Section,Notes,Lab (1),Current Score,Final Score\r\n"
            "    Points Possible,,,,(read only),10.00,(read only),(read only)\r\n"
            "\"Doe, Jane\",4711,jdoe,,,,,\r\n")
    with pytest.raises(UsageError, match=f"is a {kind} column"):
        export(results(), "canvas", gradebook=book, column=name)


def _variant(delimiter: str, *, decimal_comma: bool) -> str:
    table = rows(GRADEBOOK.read_bytes())
    if decimal_comma:
        table = [[c.replace(".", ",") if canvas_number(c) is not None else c for c in r]
                 for r in table]
    out = io.StringIO()
    csv.writer(out, delimiter=delimiter, lineterminator="\r\n").writerows(table)
    return out.getvalue()


@pytest.mark.parametrize("encode", [
    lambda t: t.encode("utf-8"),
    lambda t: b"\xef\xbb\xbf" + t.encode("utf-8"),           # the BOM Canvas may add
    lambda t: t.encode("utf-16"),                            # UTF-16 with its BOM
    lambda t: "\ufeff" + t,                                  # text with a BOM
])
@pytest.mark.parametrize("delimiter", [",", ";", "\t"])
def test_a_bom_and_other_delimiters_in_the_gradebook(encode, delimiter):
    text = _variant(delimiter, decimal_comma=False)
    out = export(results(), "canvas", gradebook=encode(text), column=LAB3)
    assert out == (DATA / "canvas_filled.csv").read_bytes()


def test_a_semicolon_gradebook_with_decimal_commas():
    out = export(results(), "canvas", gradebook=_variant(";", decimal_comma=True).encode(),
                 column=LAB3)
    assert not out.startswith(b"\xef\xbb\xbf")
    table = rows(out)
    assert table[0] == rows(GRADEBOOK.read_bytes())[0]
    assert table[2][:6] == ["    Points Possible", "", "", "", "10,00", "5,00"]
    assert column(out, LAB3)["4711"] == "8.5" and column(out, LAB3)["4714"] == "7,00"
    assert b'"Doe, Jane",4711,jdoe,CG101 Lab A,8.5,"4,00"' in out
    assert b"1,000" not in out


def test_canvas_numbers_and_no_score_dashes_are_kept_as_exported():
    book = ("Student;ID;Section;Lab (1);Bonus (2);Quiz (3)\r\n"
            "\"Doe, Jane\";4711;;;-1,50;-\r\n"
            "\"Ng, Bo\";4712;;;+2;-x\r\n")
    table = rows(export(results(), "canvas", gradebook=book, column="1"))
    assert table[1] == ["Doe, Jane", "4711", "", "8.5", "-1,50", "-"]
    assert table[2] == ["Ng, Bo", "4712", "", "10", "+2", "'-x"]      # a number stays


def test_a_gradebook_with_sis_user_ids_matches_by_them_when_the_ids_differ():
    book = ("Student,ID,SIS User ID,SIS Login ID,Integration ID,Section,Lab 3 (12345)\r\n"
            "    Points Possible,,,,,,10.00\r\n"
            "\"Doe, Jane\",9001,S0012345,x,,A,\r\n"
            "\"Ng, Bo\",9002,,bng,,A,\r\n"
            "\"Lee, Kim\",9003,,,,A,\r\n")
    doc = results()
    for s in doc["students"]:
        s["student"] = "s-" + s["student"]          # not Canvas ids: SIS, then login
    got = column(export(doc, "canvas", gradebook=book, column="12345"), "Lab 3 (12345)")
    assert got == {"9001": "8.5", "9002": "10", "9003": ""}


def test_names_never_match_a_student():
    book = "Student,ID,Section,Lab (1)\r\n\"Doe, Jane\",1,,\r\n"
    warnings: list[str] = []
    out = export(results(), "canvas", gradebook=book, column="1", warn=warnings.append)
    assert column(out, "Lab (1)") == {"1": ""}
    assert sum("not in the gradebook" in w for w in warnings) == 5


@pytest.mark.parametrize("book, message", [
    (b"", "not a Canvas gradebook export"),
    (b"Name,ID,Section,Lab (1)\r\n", "not a Canvas gradebook export"),
    (b"Student,ID,SIS User ID,Section,Lab (1)\r\n", "not a Canvas gradebook export"),
    (b"Student,ID,SIS Login ID,Lab (1),Other (2)\r\n", "not a Canvas gradebook export"),
    (b"Student,ID,Section,Lab (1)\r\n\"Doe\xff\",1,,\r\n", "not UTF-8 or UTF-16"),
    (b"Student,ID,Section,Lab (1)\r\n\"" + b"x" * 200_000 + b"\",1,,\r\n",
     "not a readable CSV"),
])
def test_an_unreadable_gradebook_is_a_usage_error_naming_the_file(tmp_path, book, message):
    path = tmp_path / "export.csv"
    path.write_bytes(book)
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "results.json").write_text(json.dumps(results()))
    with pytest.raises(UsageError, match=message) as info:
        export_file(tmp_path / "run", "canvas", tmp_path / "out.csv", gradebook=path,
                    column="1")
    assert info.value.source == str(path) and info.value.exit_code == 2
    assert not (tmp_path / "out.csv").exists()


def test_a_missing_gradebook_is_a_usage_error(tmp_path):
    (tmp_path / "results.json").write_text(json.dumps(results()))
    with pytest.raises(UsageError, match="cannot read the gradebook") as info:
        export_file(tmp_path, "canvas", tmp_path / "o.csv", gradebook=tmp_path / "no.csv",
                    column=LAB3)
    assert info.value.source == str(tmp_path / "no.csv")


def test_the_gradebook_reader_finds_its_columns():
    book = read_canvas_gradebook(GRADEBOOK.read_bytes())
    assert (book.id_col, book.sis_user_col, book.sis_login_col, book.section_col,
            book.points_row) == (1, None, 2, 3, 2)
    assert [book.kind(i) for i in range(len(book.header))] == \
        ["identity"] * 4 + ["assignment"] * 2 + ["total"] * 4
    assert [book.is_student(r) for r in range(len(book.rows))] == \
        [False, False, False] + [True] * 7


# --- Canvas without a gradebook ------------------------------------------------------------------

def test_the_minimal_canvas_file_leaves_out_students_without_a_submission():
    out = export(results(), "canvas", column=LAB3)
    table = rows(out)
    assert table[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", LAB3]
    assert table[1] == ["    Points Possible", "", "", "", "", "10"]
    assert [r[1] for r in table[2:]] == ["4711", "4712", "4713", "4715", "4720"]
    assert table[2] == ["Doe, Jane", "4711", "S0012345", "jdoe", "CG101 Lab A", "8.5"]


def test_the_minimal_canvas_file_needs_a_column_canvas_imports():
    with pytest.raises(UsageError, match="name the canvas column"):
        export(results(), "canvas")
    with pytest.raises(UsageError, match="Canvas ignores a column whose name contains"):
        export(results(), "canvas", column="Final Grade Project (12)")
    warnings: list[str] = []
    out = export(results(), "canvas", column="Lab 3", warn=warnings.append)
    assert rows(out)[0][-1] == "Lab 3" and "no '(<assignment id>)'" in warnings[0]


def test_a_roster_fills_identity_fields_the_results_lack():
    roster = [Student("4712", sis_id="S0012346", section="CG101 Lab B", email="x@y")]
    out = export(results(), "canvas", column=LAB3, roster=roster)
    assert rows(out)[3] == ["Ng, Bo", "4712", "S0012346", "bng", "CG101 Lab B", "10"]


def test_one_problem_and_rescaled_grades():
    out = export(results(), "canvas", column=LAB3, problem="u1-q13b")
    assert rows(out)[1][-1] == "6"
    assert {r[1]: r[-1] for r in rows(out)[2:]} == {"4711": "4.5", "4712": "6", "4713": "3.33",
                                                    "4715": "3", "4720": "996.5"}
    out = export(results(), "canvas", column=LAB3, scale_to=20)
    assert rows(out)[1][-1] == "20"
    assert {r[1]: r[-1] for r in rows(out)[2:]}["4713"] == "6.66"
    with pytest.raises(UsageError, match="no problem 'u9'"):
        export(results(), "canvas", column=LAB3, problem="u9")
    with pytest.raises(UsageError, match="positive number"):
        export(results(), "canvas", column=LAB3, scale_to=0)


def test_a_points_possible_that_differs_from_the_results_is_warned_about():
    warnings: list[str] = []
    export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column="555",
           warn=warnings.append)
    assert any("worth 5 points in Canvas and the grades are out of 10" in w for w in warnings)


# --- numbers and cells ---------------------------------------------------------------------------

@pytest.mark.parametrize("value, text", [
    (Fraction(17, 2), "8.5"), (Fraction(333, 100), "3.33"), (Fraction(10), "10"),
    (Fraction(10, 3), "3.33"), (Fraction(667, 200), "3.34"), (Fraction(1, 8), "0.13"),
    (Fraction(20001, 2), "10000.5"), (Fraction(0), "0"), (Fraction(-1, 1000), "0"),
])
def test_points_have_a_dot_at_most_two_places_and_no_separators(value, text):
    assert points_text(value) == text


def test_decimals_in_every_export():
    doc = results()
    doc["students"][0]["total"] = 3.335                    # half up, exactly
    for to, col in (("canvas", LAB3), ("moodle", MOODLE_ITEM), ("blackboard", BB_COLUMN)):
        table = rows(export(doc, to, column=col, moodle_id="idnumber"))
        grades = [r[1] if to == "moodle" or to == "blackboard" else r[-1] for r in table[1:]]
        assert "3.34" in grades and "10" in grades and "1000.5" in grades, to
        assert not any("," in g for g in grades)


def test_formula_cells_are_neutralised_in_every_format():
    outs = [export(results(), "canvas", gradebook=GRADEBOOK.read_bytes(), column=LAB3),
            export(results(), "canvas", column=LAB3),
            export(results(), "moodle", column=MOODLE_ITEM),
            export(results(), "moodle", column=MOODLE_ITEM, moodle_id="username"),
            export(results(), "blackboard", column=BB_COLUMN)]
    for out in outs:
        for row in rows(out):
            for c in row:
                assert c[:1] not in ("=", "+", "@") and not (c[:1] == "-" and c != "-"), c
    assert "'=HYPERLINK(\"http://evil.example\",\"x\")" in rows(outs[0])[5][0]
    assert rows(outs[4])[3][0] == "'=cmd|' /C calc'!A0"
    assert rows(outs[2])[3][0] == "'@evil.example"


def test_every_line_ends_with_crlf_and_feedback_is_one_line():
    for to, col in (("canvas", LAB3), ("moodle", MOODLE_ITEM), ("blackboard", BB_COLUMN)):
        out = export(results(), to, column=col)
        assert out.endswith(b"\r\n") and out.count(b"\n") == out.count(b"\r\n")
        assert out.count(b"\r") == out.count(b"\r\n")


def test_a_bom_only_when_asked():
    assert not export(results(), "moodle", column=MOODLE_ITEM).startswith(b"\xef\xbb\xbf")
    out = export(results(), "moodle", column=MOODLE_ITEM, bom=True)
    assert out == b"\xef\xbb\xbf" + (DATA / "moodle.csv").read_bytes()


# --- Moodle and Blackboard -----------------------------------------------------------------------

def test_moodle_identifiers_and_students_left_out():
    warnings: list[str] = []
    out = export(results(), "moodle", column=f"{MOODLE_ITEM} (Real)", moodle_id="username",
                 warn=warnings.append)
    table = rows(out)
    assert table[0] == ["Username", f"{MOODLE_ITEM} (Real)", f"{MOODLE_ITEM} (Feedback)"]
    assert [r[0] for r in table[1:]] == ["jdoe", "bng", "'=cmd|' /C calc'!A0", "eexc"]
    assert all(r[0] for r in table[1:])                     # never a blank identifier
    assert any("4720 has no username" in w for w in warnings)
    export(results(), "moodle", column=MOODLE_ITEM, moodle_id="idnumber",
           warn=warnings.append)
    assert any("above 100" in w and "4720" in w for w in warnings)
    with pytest.raises(UsageError, match="one of email, username, idnumber"):
        export(results(), "moodle", column=MOODLE_ITEM, moodle_id="userid")


def test_moodle_feedback_names_each_problem_and_the_first_diagnosis():
    table = rows(export(results(), "moodle", column=MOODLE_ITEM))
    assert table[1][2] == "Total 8.5/10. u1-q13b: 4.5/6 (p0 is 2dy - dx = 6, not 8). " \
                          "u1-q12a: 4/4."
    assert table[3][2] == "Total 3.33/10. u1-q13b: 3.33/6 (row 4: y should be 12, not 13). " \
                          "u1-q12a: unreadable."


def test_blackboard_needs_the_column_id_and_quotes_every_field():
    out = export(results(), "blackboard", column="Lab 3 |664617")
    assert out.splitlines()[0] == b'"Username","Lab 3 |664617"'
    assert all(line.startswith(b'"') and line.endswith(b'"') for line in out.splitlines())
    with pytest.raises(UsageError, match="Column ID"):
        export(results(), "blackboard", column="Lab 3")


@pytest.mark.parametrize("to, kwargs, message", [
    ("d2l", {"column": "x"}, "--to is one of canvas, moodle, blackboard"),
    ("moodle", {}, "name the moodle column"),
    ("blackboard", {"column": "  "}, "name the blackboard column"),
    ("moodle", {"column": "x", "gradebook": "Student,ID,Section,X\r\n"}, "--to canvas only"),
    ("canvas", {"gradebook": "Student,ID,Section,X (1)\r\n"}, "name the gradebook column"),
])
def test_bad_arguments_are_usage_errors(to, kwargs, message):
    with pytest.raises(UsageError, match=message) as info:
        export(results(), to, **kwargs)
    assert info.value.exit_code == 2


@pytest.mark.parametrize("content, message", [
    (None, "cannot read the results"), (b"{not json", "not a results.json"),
    (b"[]", "not a results.json"), (b'{"problems": [], "students": [{"total": 1}]}',
                                    "has no \"student\" id"),
    (b"\xff\xfe\x00", "not a results.json"),
])
def test_unreadable_results_are_usage_errors_naming_the_file(tmp_path, content, message):
    if content is not None:
        (tmp_path / "results.json").write_bytes(content)
    with pytest.raises(UsageError, match=message) as info:
        export_file(tmp_path, "moodle", tmp_path / "o.csv", column="x")
    assert info.value.source == str(tmp_path / "results.json")


def test_bad_numbers_in_the_results_are_usage_errors():
    doc = results()
    doc["students"][0]["total"] = "8.5"
    with pytest.raises(UsageError, match="not a number"):
        export(doc, "moodle", column=MOODLE_ITEM)
    doc = copy.deepcopy(results())
    doc["problems"][0]["max_score"] = True
    with pytest.raises(UsageError, match="not a number"):
        export(doc, "moodle", column=MOODLE_ITEM)


def test_export_file_reads_a_folder_or_the_file_and_writes_atomically(tmp_path):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "results.json").write_text(json.dumps(results()))
    out = export_file(tmp_path / "run", "canvas", tmp_path / "o" / "canvas.csv",
                      gradebook=GRADEBOOK, column=LAB3)
    assert out.read_bytes() == (DATA / "canvas_filled.csv").read_bytes()
    out = export_file(tmp_path / "run" / "results.json", "blackboard", tmp_path / "bb.csv",
                      column=BB_COLUMN)
    assert out.read_bytes() == (DATA / "blackboard.csv").read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bb.csv", "o", "run"]
    assert read_results(tmp_path / "run")["students"][0]["student"] == "4711"


# --- end to end ----------------------------------------------------------------------------------

def test_a_canvas_download_graded_and_exported_into_the_gradebook(tmp_path):
    q13b = BANK / "unit1" / "u1-q13b-bresenham-20-10-30-18.yaml"
    q12a = BANK / "unit1" / "u1-q12a-dda-5-6-8-12.yaml"
    right = {p: render_csv(load_problem(p)).encode() for p in (q13b, q12a)}
    archive = tmp_path / "cg101-lab_3_submissions.zip"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("doejane_4711_90001_u1-q13b-bresenham-20-10-30-18.csv", right[q13b])
        zf.writestr("doejane_4711_90002_u1-q12a.csv", right[q12a])
        zf.writestr("ngbo_LATE_4712_90003_u1-q13b.csv", b"k,p,x,y\n0,6,21,11\n1,4,22,12\n")
        zf.writestr("ngbo_LATE_4712_90004_u1-q13b-1.csv", right[q13b])       # re-uploaded
        zf.writestr("leekim_4714_text.html", b"<p>see attached</p>")
    result = grade_folder([q13b, q12a], archive, jobs=1)
    out = write_reports(result, tmp_path / "report", generated_at="2025-01-01T00:00:00+00:00",
                        html=False)
    doc = json.loads((out / "results.json").read_text(encoding="utf-8"))
    assert {s["student"]: (s["total"], s["status"]) for s in doc["students"]} == {
        "4711": (5, "graded"), "4712": (3, "partial"), "4714": (0, "no submission")}
    reasons = {f["path"]: (f["status"], f["reason"]) for f in doc["files"]}
    assert reasons["ngbo_LATE_4712_90004_u1-q13b-1.csv"] == ("graded",
                                                            "submitted late (Canvas LATE)")
    assert reasons["ngbo_LATE_4712_90003_u1-q13b.csv"][0] == "ignored"
    book = tmp_path / "export.csv"
    book.write_bytes(b"\xef\xbb\xbfStudent;ID;SIS User ID;SIS Login ID;Section;"
                     b"Lab 3: Bresenham (12345);Current Score\r\n"
                     b"    Points Possible;;;;;5,00;(read only)\r\n"
                     b"\"Doe, Jane\";4711;S1;jdoe;A;;\r\n"
                     b"\"Ng, Bo\";4712;S2;bng;A;;\r\n"
                     b"\"Lee, Kim\";4714;S3;klee;A;;\r\n"
                     b"\"Student, Test\";4799;;;;;\r\n")
    written = export_file(out, "canvas", tmp_path / "canvas.csv", gradebook=book,
                          column="12345")
    assert written.read_bytes() == (
        b"Student,ID,SIS User ID,SIS Login ID,Section,Lab 3: Bresenham (12345),Current Score\r\n"
        b"    Points Possible,,,,,\"5,00\",(read only)\r\n"
        b"\"Doe, Jane\",4711,S1,jdoe,A,5,\r\n"
        b"\"Ng, Bo\",4712,S2,bng,A,3,\r\n"
        b"\"Lee, Kim\",4714,S3,klee,A,,\r\n"
        b"\"Student, Test\",4799,,,,,\r\n")
    minimal = export_file(out, "moodle", tmp_path / "moodle.csv", column=MOODLE_ITEM,
                          moodle_id="idnumber")
    assert rows(minimal.read_bytes())[1:] == [
        ["4711", "5", "Total 5/5. u1-q13b-bresenham-20-10-30-18: 3/3. "
                      "u1-q12a-dda-5-6-8-12: 2/2."],
        ["4712", "3", "Total 3/5. u1-q13b-bresenham-20-10-30-18: 3/3. "
                      "u1-q12a-dda-5-6-8-12: not submitted."]]
