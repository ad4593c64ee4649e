"""The class summary (``index.html``) and the statistics behind it (`grader.analytics`).

Each class is written into ``tmp_path`` as one folder per student and graded by
`grader.batch.grade_folder` (or the ``grade`` command), so the numbers checked here are the
ones a real run shows. The two problems used: u1-q09 (Bresenham (2,2)-(6,6), 4 marks,
rows k = 0..3 all with p = 4) and u1-q13b (Bresenham (20,10)-(30,18), 3 marks).
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from grader.analytics import (
    diagnosis_counts,
    discrimination,
    distribution,
    heatmap,
    heatmap_fields,
    problem_stats,
)
from grader.batch import ClassResult, Student, StudentOutcome, grade_folder
from grader.charts import heatmap_svg, histogram_svg
from grader.problem import Problem, load_problem
from grader.summary import index_page, short_ids
from grader.tables import render_csv

ROOT = Path(__file__).resolve().parent.parent
UNIT1 = ROOT / "problems" / "unit1"
Q09_PATH = UNIT1 / "u1-q09-bresenham-2-2-6-6.yaml"
Q13B_PATH = UNIT1 / "u1-q13b-bresenham-20-10-30-18.yaml"
PATHS = [Q09_PATH, Q13B_PATH]
Q09: Problem = load_problem(Q09_PATH)
Q13B: Problem = load_problem(Q13B_PATH)
RIGHT = {Q09.id: render_csv(Q09), Q13B.id: render_csv(Q13B)}
#: q09 with its last pixel left out of the pixels table: result 4/5 of 0.8 marks -> 3.84
Q09_FOUR_PIXELS = RIGHT[Q09.id].replace('"(6, 6)"\n', "")
#: q09 with row k = 3's p wrong (5 for 4): that row's p credit lost -> 3.7
Q09_ROW3_P = RIGHT[Q09.id].replace("3,4,6,6", "3,5,6,6")
BANK_Q09 = (ROOT / "tests" / "data" / "bank" / "u1-q09.csv").read_text(encoding="utf-8")


def write_class(root: Path, answers: dict[str, dict[str, str]]) -> Path:
    """One folder per student holding ``<problem-id>.csv``."""
    for student, files in answers.items():
        folder = root / student
        folder.mkdir(parents=True)
        for pid, text in files.items():
            (folder / f"{pid}.csv").write_text(text, encoding="utf-8")
    return root


def grade(tmp_path: Path, answers: dict[str, dict[str, str]], **options) -> ClassResult:
    return grade_folder(PATHS, write_class(tmp_path / "class", answers), jobs=1, **options)


def stats_of(result: ClassResult, pid: str):
    return next(s for s in problem_stats(result) if s.problem == pid)


def outcome(total: Fraction, max_total: Fraction = Fraction(10), sid: str = "s",
            status: str = "graded") -> StudentOutcome:
    return StudentOutcome(Student(sid), {}, total, max_total, status, "", f"{sid}.html")


# --- the score distribution --------------------------------------------------------------------

def test_histogram_counts_by_hand(tmp_path: Path) -> None:
    roster = tmp_path / "roster.csv"
    roster.write_text("id,name\na,A\nb,B\nc,C\nd,D\nz,Absent\n", encoding="utf-8")
    result = grade(tmp_path, {
        "a": RIGHT,                               # 7 / 7 = 100 %   -> the last bin
        "b": {Q09.id: RIGHT[Q09.id]},             # 4 / 7 = 57.1 %  -> 50-60
        "c": {Q13B.id: RIGHT[Q13B.id]},           # 3 / 7 = 42.9 %  -> 40-50
        "d": {Q13B.id: RIGHT[Q13B.id]},
    }, roster=roster)
    assert [s.total for s in result.students] == [7, 4, 3, 3, 0]
    dist = distribution(result)
    assert dist.counts == (0, 0, 0, 0, 2, 1, 0, 0, 0, 1)
    assert dist.labels[0] == "0–10" and dist.labels[-1] == "90–100"
    assert (dist.counted, dist.left_out) == (4, 1)   # z has no submission


def test_histogram_bin_edges() -> None:
    students = tuple(outcome(Fraction(t), sid=f"s{i}") for i, t in
                     enumerate([0, Fraction(999, 1000), 1, Fraction(9999, 1000), 10, 5]))
    result = ClassResult((), students, ())
    # of 10 marks: 0 and 9.99 % in the first bin, 10 % in the second, 99.99 % and 100 % in the last
    assert distribution(result).counts == (2, 1, 0, 0, 0, 1, 0, 0, 0, 2)
    assert distribution(result, bins=4).counts == (3, 0, 1, 2)
    assert distribution(result, bins=4).labels == ("0–25", "25–50", "50–75", "75–100")
    assert distribution(result, bins=3).labels[0] == "0–33.3333"


# --- per-problem statistics ---------------------------------------------------------------------

def test_mean_median_sd_by_hand(tmp_path: Path) -> None:
    result = grade(tmp_path, {"a": RIGHT, "b": RIGHT, "c": {Q09.id: Q09_FOUR_PIXELS},
                              "d": {Q13B.id: RIGHT[Q13B.id]}})
    scores = sorted(s.problems[Q09.id].score for s in result.students
                    if s.problems[Q09.id].status == "graded")
    assert scores == [Fraction(96, 25), 4, 4]
    q09 = stats_of(result, Q09.id)
    assert q09.submitted == 3 and q09.unreadable == 0
    mean = (3.84 + 4 + 4) / 3
    assert q09.mean == pytest.approx(3.946666666666667)
    assert q09.median == 4
    sd = math.sqrt(((3.84 - mean) ** 2 + 2 * (4 - mean) ** 2) / 3)   # population SD
    assert sd == pytest.approx(0.0754247, abs=1e-6)
    assert q09.sd == pytest.approx(sd, rel=1e-12)
    assert (q09.min, q09.max) == (3.84, 4.0)
    assert q09.mean_percent == pytest.approx(100 * mean / 4)
    q13b = stats_of(result, Q13B.id)
    assert (q13b.submitted, q13b.mean, q13b.median, q13b.sd) == (3, 3.0, 3.0, 0.0)


def test_no_answers_no_statistics(tmp_path: Path) -> None:
    result = grade(tmp_path, {"a": {Q13B.id: RIGHT[Q13B.id]}, "b": {Q13B.id: ""}})
    q09 = stats_of(result, Q09.id)
    assert (q09.submitted, q09.mean, q09.sd, q09.discrimination, q09.item_total) == \
        (0, None, None, None, None)
    assert stats_of(result, Q13B.id).unreadable == 1
    assert "Where in the table" in index_page(result)


def test_discrimination_separating_and_not(tmp_path: Path) -> None:
    # totals 7, 7, 4, 3, 3: q09 is right for the top students and missing for the bottom
    result = grade(tmp_path, {"a": RIGHT, "b": RIGHT, "c": {Q09.id: RIGHT[Q09.id]},
                              "d": {Q13B.id: RIGHT[Q13B.id]}, "e": {Q13B.id: RIGHT[Q13B.id]}})
    assert [s.total for s in result.students] == [7, 7, 4, 3, 3]
    q09, q13b = stats_of(result, Q09.id), stats_of(result, Q13B.id)
    assert q09.discrimination == 1.0          # top 27 % all right, bottom 27 % all wrong
    assert q13b.discrimination == 0.0         # the top and the bottom both got it right
    # item [4, 4, 4, 0, 0] against the rest [3, 3, 0, 3, 3]: r = -4.8 / sqrt(19.2 * 7.2)
    assert q09.item_total == pytest.approx(-1 / math.sqrt(6))


def test_discrimination_small_classes_and_ties() -> None:
    f = [Fraction(x) for x in (1, 0, 1)]
    assert discrimination(f, [Fraction(3), Fraction(2), Fraction(1)]) is None   # n < 4
    ones = [Fraction(1)] * 4
    assert discrimination(ones, [Fraction(1)] * 4) == 0
    # everyone tied: the groups are the same mixture, whatever the ids' order
    items = [Fraction(1), Fraction(0), Fraction(0), Fraction(1)]
    assert discrimination(items, [Fraction(5)] * 4) == 0
    assert discrimination(items, [Fraction(9), Fraction(1), Fraction(2), Fraction(8)]) == 1


def test_statistics_are_deterministic(tmp_path: Path) -> None:
    answers = {"a": RIGHT, "b": {Q09.id: Q09_FOUR_PIXELS}, "c": {Q13B.id: RIGHT[Q13B.id]},
               "d": {Q09.id: Q09_ROW3_P, Q13B.id: RIGHT[Q13B.id]}}
    first = grade(tmp_path / "1", answers)
    second = grade(tmp_path / "2", dict(reversed(list(answers.items()))))
    assert problem_stats(first) == problem_stats(second)
    assert diagnosis_counts(first) == diagnosis_counts(second)


# --- the heatmap ------------------------------------------------------------------------------

def test_heatmap_two_of_four_wrong_at_row_3(tmp_path: Path) -> None:
    result = grade(tmp_path, {"a": {Q09.id: RIGHT[Q09.id]}, "b": {Q09.id: Q09_ROW3_P},
                              "c": {Q09.id: Q09_ROW3_P}, "d": {Q09.id: RIGHT[Q09.id]},
                              "e": {Q13B.id: RIGHT[Q13B.id]}})
    assert result.students[1].problems[Q09.id].cells == ((3, "p"),)
    h = heatmap(result, Q09.id)
    assert h.graded == 4                      # e did not answer q09: not counted
    assert "p" in h.fields and "k" not in h.fields
    assert h.fields == heatmap_fields(Q09)
    assert h.rows == ("k = 0", "k = 1", "k = 2", "k = 3")
    p = h.fields.index("p")
    assert h.shares[3][p] == 0.5 and h.wrong[3][p] == 2
    assert all(share == 0 for i, row in enumerate(h.shares) for j, share in enumerate(row)
               if (i, j) != (3, p))
    page = index_page(result)
    assert "k = 3, p: 50% wrong" in page
    assert "k = 2, p: 0% wrong" in page


def test_heatmap_skips_counters_per_row() -> None:
    ellipse = load_problem(UNIT1 / "u1-q11-midpoint-ellipse-8-6.yaml")
    result = ClassResult((ellipse,), (), ())
    fields = heatmap_fields(ellipse)
    assert fields[0] == "p" and "k" not in fields and "region" not in fields
    h = heatmap(result, ellipse.id)
    assert h.graded == 0 and all(s is None for row in h.shares for s in row)
    assert h.rows[0] == "region 1, k = 0"


# --- diagnoses ----------------------------------------------------------------------------------

def test_diagnosis_counts_and_links(tmp_path: Path) -> None:
    result = grade(tmp_path, {"b2": {Q09.id: BANK_Q09}, "a1": {Q09.id: BANK_Q09},
                              "c3": RIGHT, "D4": {Q09.id: BANK_Q09, Q13B.id: RIGHT[Q13B.id]}})
    counts = diagnosis_counts(result)
    top = counts[0]
    assert top.code == "past_termination" and top.count == 3
    assert top.problems == ((Q09.id, 3),)
    assert [x.student for x in top.students] == ["D4", "a1", "b2"]
    by_id = {s.student.id: s for s in result.students}
    assert [x.link for x in top.students] == \
        [f"students/{by_id[x].report_name}#{Q09.id}" for x in ("D4", "a1", "b2")]
    assert by_id["D4"].report_name != "D4.html"   # an upper-case id gets a hashed name
    assert top.message
    page = index_page(result)
    for x in top.students:
        assert f'<a href="{x.link}">{x.student}</a>' in page
    assert 'id="diag-past_termination"' in page


def test_diagnoses_sorted_by_count_then_code(tmp_path: Path) -> None:
    bank = ROOT / "tests" / "data" / "bank"
    folder = tmp_path / "bank"
    for path in sorted(bank.iterdir()):
        (folder / path.stem).mkdir(parents=True)
        shutil.copy(path, folder / path.stem / path.name)
    result = grade_folder([UNIT1], folder, jobs=1)
    counts = diagnosis_counts(result)
    assert len(counts) >= 3
    keys = [(-d.count, d.code) for d in counts]
    assert keys == sorted(keys)
    for d in counts:
        assert d.count == len({x.student for x in d.students})
        assert sum(n for _, n in d.problems) >= d.count


# --- the page ---------------------------------------------------------------------------------

def run_grade(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "grader", "grade", *args],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)


def test_hostile_ids_and_names_are_escaped(tmp_path: Path) -> None:
    hostile = "<script>alert(1)"
    write_class(tmp_path / "class", {hostile: {Q09.id: BANK_Q09},
                                     "ok": {Q09.id: RIGHT[Q09.id]}})
    (tmp_path / "class" / '"><b>x').mkdir()
    (tmp_path / "class" / '"><b>x' / "notes.txt").write_text("hi", encoding="utf-8")
    roster = tmp_path / "roster.csv"
    roster.write_text('id,name\n"<script>alert(1)","<script>alert(""name"")</script>"\n'
                      'ok,"Ann & <i>Bee</i>"\n', encoding="utf-8")
    run = run_grade("--problems", str(Q09_PATH), "--submissions", str(tmp_path / "class"),
                    "--roster", str(roster), "--out", str(tmp_path / "out"))
    assert run.returncode == 0, run.stderr
    page = (tmp_path / "out" / "index.html").read_text(encoding="utf-8")
    assert "<script>alert" not in page and "<i>Bee" not in page and '"><b>' not in page
    assert "&lt;script&gt;alert(1)" in page
    assert "&lt;script&gt;alert(&#34;name&#34;)&lt;/script&gt;" in page
    assert "Ann &amp; &lt;i&gt;Bee&lt;/i&gt;" in page
    assert "&#34;&gt;&lt;b&gt;x" in page                   # the files table, escaped too
    assert page.count("<script") == 1                      # the page's own, and no other
    for href in re.findall(r'href="([^"]*)"', page):
        assert "<" not in href and ">" not in href and " " not in href, href


def test_sortable_student_table(tmp_path: Path) -> None:
    result = grade(tmp_path, {"b": RIGHT, "a": {Q09.id: Q09_ROW3_P}, "c": {Q13B.id: ""}})
    page = index_page(result)
    table = page[page.index('<table class="steps sortable" id="students">'):]
    table = table[:table.index("</table>")]
    heads = re.findall(r"<th scope=\"col\"[^>]*data-type=\"(\w+)\"[^>]*><button "
                       r"type=\"button\">([^<]*)</button>", table)
    assert [h[1] for h in heads] == ["student", "name", "u1-q09", "u1-q13b", "total", "%",
                                     "status"]
    assert [h[0] for h in heads] == ["text", "text", "number", "number", "number", "number",
                                     "text"]
    rows = re.findall(r'<tr><td class="name" data-sort="([^"]*)"><a href="([^"]*)">', table)
    assert [r[0] for r in rows] == ["a", "b", "c"]         # id order without JavaScript
    assert [r[1] for r in rows] == ["students/a.html", "students/b.html", "students/c.html"]
    assert 'data-sort="3.7000">3.7</td>' in table           # a's q09 score, sortable
    assert "unreadable" in table and 'data-sort="-1"' in table
    assert 'aria-sort="ascending"' in table
    script = page[page.index("<script>"):page.index("</script>")]
    assert "addEventListener" in script and "sortBy" in script and "src=" not in script


def test_page_sections_and_files(tmp_path: Path) -> None:
    write_class(tmp_path / "class", {"a": RIGHT, "b": {Q09.id: BANK_Q09}})
    (tmp_path / "class" / "b" / "readme.md").write_text("x", encoding="utf-8")
    (tmp_path / "class" / "b" / "u9-nothing.csv").write_text("x", encoding="utf-8")
    result = grade_folder(PATHS, tmp_path / "class", jobs=1)
    page = index_page(result)
    for anchor in ("distribution", "problems", "heatmaps", "diagnoses", "student-list",
                   "files"):
        assert f'id="{anchor}"' in page
    assert page.count('<svg xmlns="http://www.w3.org/2000/svg" class="chart histogram"') == 1
    assert page.count('class="chart heatmap"') == 2
    assert 'role="img"' in page and "aria-label=" in page
    for f in result.files:                                   # every file, with its reason
        assert f.path in page
        if f.reason:
            assert f.reason.replace("'", "&#39;") in page
    assert "2 graded" in page and "1 unmatched" in page and "1 ignored" in page
    assert "@media print" in page
    assert "http://" not in page.replace('xmlns="http://www.w3.org/2000/svg"', "")


def test_index_is_byte_identical_across_runs(tmp_path: Path) -> None:
    write_class(tmp_path / "class", {"a": RIGHT, "b": {Q09.id: BANK_Q09},
                                     "c": {Q09.id: Q09_ROW3_P, Q13B.id: ""}})
    pages = []
    for n, jobs in enumerate(("1", "2")):
        out = tmp_path / f"out{n}"
        run = run_grade("--problems", str(Q09_PATH), str(Q13B_PATH), "--submissions",
                        str(tmp_path / "class"), "--out", str(out), "--jobs", jobs)
        assert run.returncode == 0, run.stderr
        pages.append((out / "index.html").read_bytes())
    assert pages[0] == pages[1]
    text = pages[0].decode("utf-8")
    assert re.search(r"Generated by cg-grader [^<]*\.</footer>", text)
    assert " on 20" not in text[text.index("<footer>"):]


# --- charts and small helpers -------------------------------------------------------------------

def test_histogram_svg() -> None:
    svg = histogram_svg([0, 3, 1], ["0–50", "50–99", "<100>"], 'Scores "&" more')
    assert svg.startswith('<svg xmlns="http://www.w3.org/2000/svg"') and svg.endswith("</svg>")
    assert 'aria-label="Scores &quot;&amp;&quot; more: 0–50 0, 50–99 3, &lt;100&gt; 1"' in svg
    assert "<title>50–99: 3 students</title>" in svg
    assert "<title>&lt;100&gt;: 1 student</title>" in svg
    assert svg == histogram_svg([0, 3, 1], ["0–50", "50–99", "<100>"], 'Scores "&" more')
    assert "<script" not in svg and "<100>" not in svg
    with pytest.raises(ValueError):
        histogram_svg([1], ["a", "b"], "t")


def test_heatmap_svg() -> None:
    svg = heatmap_svg([[0.0, 1.0], [None, 0.5]], ["k = 0", "<k> = 1"], ["p", "y"], "Q & A")
    assert svg.count('class="cell') == 4
    assert 'fill="#ffffff"' in svg and 'fill="#cf222e"' in svg
    assert "<title>&lt;k&gt; = 1, p: not graded in this row</title>" in svg
    assert "<title>&lt;k&gt; = 1, y: 50% wrong</title>" in svg
    assert 'role="img"' in svg and 'aria-label="Q &amp; A:' in svg
    assert re.fullmatch(r"[^<]*(<[^<]*)*", svg) and "<k>" not in svg
    with pytest.raises(ValueError):
        heatmap_svg([[0.5]], ["a", "b"], ["p"], "t")


def test_short_ids() -> None:
    ids = [p.stem for p in sorted(UNIT1.glob("*.yaml"))]
    short = short_ids(ids)
    assert short["u1-q13b-bresenham-20-10-30-18"] == "u1-q13b"
    assert len(set(short.values())) == len(ids)
    assert short_ids(["solo"]) == {"solo": "solo"}
