"""The class summary page (``index.html``): who was graded, how the class did, and where.

Sections: the class's counts (students and files by status), the score distribution, a
statistics table per problem, an error heatmap per problem (reference rows × fields), the
most frequent diagnoses with links to the students concerned, the student list (a table
sortable by its headings, in id order without JavaScript) and every input file.

The statistics are `grader.analytics`'s, the charts `grader.charts`'s; this module only
shapes them for ``index.html.j2``. The page has no time stamp, so the same class always
gives the same bytes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from fractions import Fraction
from typing import Any

from grader import __version__
from grader.batch import ClassResult

#: heatmaps of longer traces show their first rows only (the page says so)
MAX_HEATMAP_ROWS = 200
STUDENT_STATUSES = ("graded", "partial", "no submission")
FILE_STATUSES = ("graded", "unreadable", "unmatched", "ignored")


def fixed(value: float | None, places: int = 2) -> str:
    """A statistic for the page: ``places`` decimals, "—" when undefined, never "-0.00".

    >>> fixed(0.5), fixed(None), fixed(-0.0001), fixed(2 / 3, 1)
    ('0.50', '—', '0.00', '0.7')
    """
    if value is None:
        return "—"
    text = f"{value:.{places}f}"
    return text[1:] if text.startswith("-") and not text.strip("-0.") else text


def short_ids(ids: Sequence[str]) -> dict[str, str]:
    """The shortest start of each id (whole kebab-case words, at least two) that no other
    id starts with: column headings that fit (``u1-q13b`` for
    ``u1-q13b-bresenham-20-10-30-18``), and a name `grader grade` also matches.

    >>> short_ids(["u1-q13a-bresenham-9", "u1-q13b-bresenham-20", "u1-q13b-x"])
    {'u1-q13a-bresenham-9': 'u1-q13a', 'u1-q13b-bresenham-20': 'u1-q13b-bresenham', \
'u1-q13b-x': 'u1-q13b-x'}
    """
    short = {}
    for pid in ids:
        parts = pid.split("-")
        for n in range(min(2, len(parts)), len(parts) + 1):
            start = "-".join(parts[:n])
            if not any(o != pid and (o == start or o.startswith(start + "-")) for o in ids):
                break
        short[pid] = start
    return short


def _by_status(statuses: Iterable[str], known: tuple[str, ...]) -> list[dict[str, Any]]:
    counts: dict[str, int] = {}
    for status in statuses:
        counts[status] = counts.get(status, 0) + 1
    order = [s for s in known if s in counts] + sorted(set(counts) - set(known))
    return [{"status": s, "count": counts[s]} for s in order]


def summary_view(result: ClassResult) -> dict[str, Any]:
    """Everything ``index.html.j2`` shows, as plain strings and numbers."""
    from grader.analytics import (
        diagnosis_counts,
        distribution,
        heatmap,
        percent,
        problem_stats,
        report_link,
    )
    from grader.charts import heatmap_svg, histogram_svg
    from grader.report import score_text

    short = short_ids([p.id for p in result.problems])
    dist = distribution(result)
    histogram = histogram_svg(dist.counts, dist.labels, "Score distribution")
    stats = problem_stats(result)
    problems = [{
        "id": s.problem, "short": short[s.problem], "title": s.title,
        "max_score": score_text(s.max_score),
        "submitted": s.submitted, "unreadable": s.unreadable,
        "mean": fixed(s.mean), "median": fixed(s.median), "sd": fixed(s.sd),
        "min": fixed(s.min), "max": fixed(s.max), "mean_percent": fixed(s.mean_percent, 1),
        "discrimination": fixed(s.discrimination), "item_total": fixed(s.item_total),
    } for s in stats]

    heatmaps = []
    for p, s in zip(result.problems, stats):
        if not s.submitted:
            continue
        h = heatmap(result, p.id)
        if not h.fields or not h.rows:
            continue
        shown = min(len(h.rows), MAX_HEATMAP_ROWS)
        heatmaps.append({"id": p.id, "title": p.title, "graded": h.graded,
                         "rows": len(h.rows), "shown": shown, "fields": list(h.fields),
                         "svg": heatmap_svg(h.shares[:shown], h.rows[:shown], h.fields,
                                            f"{p.id}: where the class went wrong")})

    diagnoses = [{"code": d.code, "count": d.count, "message": d.message,
                  "problems": [{"id": pid, "short": short.get(pid, pid), "count": n}
                               for pid, n in d.problems],
                  "students": [{"student": x.student, "link": x.link, "problem": x.problem,
                                "short": short.get(x.problem, x.problem)}
                               for x in d.students]}
                 for d in diagnosis_counts(result)]

    students = []
    for s in result.students:
        scores = []
        for p in result.problems:
            o = s.problems.get(p.id)
            graded = o is not None and o.status == "graded"
            scores.append({"text": score_text(o.score) if graded and o else
                           ("unreadable" if o is not None and o.status == "unreadable"
                            else "—"),
                           "sort": f"{float(Fraction(o.score)):.4f}" if graded and o else "-1"})
        share = percent(s.total, s.max_total)
        students.append({"id": s.student.id, "name": s.student.name,
                         "section": s.student.section,
                         "total": score_text(s.total), "max_total": score_text(s.max_total),
                         "total_sort": f"{float(Fraction(s.total)):.4f}",
                         "percent": fixed(float(share), 1), "status": s.status,
                         "report": report_link(s), "scores": scores})

    return {
        "source": result.source,
        "problems": problems,
        "students": students,
        "sections": any(s["section"] for s in students),
        "student_counts": _by_status((s.status for s in result.students), STUDENT_STATUSES),
        "file_counts": _by_status((f.status for f in result.files), FILE_STATUSES),
        "files": [{"path": f.path, "student": f.student or "", "problem": f.problem or "",
                   "status": f.status, "reason": f.reason} for f in result.files],
        "distribution": {"svg": histogram, "counted": dist.counted, "left_out": dist.left_out,
                         "bins": [{"label": lab, "count": n}
                                  for lab, n in zip(dist.labels, dist.counts)]},
        "heatmaps": heatmaps,
        "diagnoses": diagnoses,
        "max_heatmap_rows": MAX_HEATMAP_ROWS,
    }


def index_page(result: ClassResult) -> str:
    """``index.html``: the class summary (no time stamp: the same input, the same bytes)."""
    from grader.html import render_page

    view = summary_view(result)
    return render_page("index.html.j2", page_title="Class summary", version=__version__,
                       generated_at="", **view)
