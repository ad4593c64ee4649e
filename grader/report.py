"""A graded answer as the terminal table, the JSON object of ``check --json``, and HTML.

These only present a `GradeResult`; every number in them was decided by `grader.grade`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import IO, Any

from grader import __version__
from grader.cells import format_value
from grader.grade import LABELS, FieldVerdict, GradeResult, StepVerdict
from grader.tables import to_jsonable

SYMBOL = {"correct": "✓", "carried": "~", "wrong": "✗", "blank": "✗", "unreadable": "?",
          "missing": "✗"}
COLOUR = {"correct": "32", "carried": "33", "wrong": "31", "missing": "31", "extra": "35",
          "blank": "31", "unreadable": "31"}


def score_text(value: Fraction) -> str:
    """A score as people write it: 2 decimals at most, no trailing zeros.

    >>> score_text(Fraction(27, 10)), score_text(Fraction(3)), score_text(Fraction(1, 8))
    ('2.7', '3', '0.13')
    """
    from grader.grade import _round2

    text = f"{float(_round2(value)):.2f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def _share(value: Fraction) -> float | int:
    """A share in [0, 1] for JSON, to 4 decimals (the same on every machine)."""
    if value.denominator == 1:
        return value.numerator
    return round(value.numerator / value.denominator, 4)


def _number(value: Fraction) -> float | int:
    from grader.grade import _round2

    rounded = _round2(value)
    return int(rounded) if rounded.denominator == 1 else float(rounded)


# --- JSON ----------------------------------------------------------------------------------

def _field_doc(v: FieldVerdict) -> dict[str, Any]:
    doc: dict[str, Any] = {"expected": to_jsonable(v.expected), "got": to_jsonable(v.got),
                           "status": v.status}
    if v.status == "carried":
        doc["carried_from"] = to_jsonable(v.predicted)
    if v.error:
        doc["error"] = v.error
        doc["text"] = v.text
    return doc


def result_document(result: GradeResult) -> dict[str, Any]:
    """The object ``grader check --json`` prints (SPEC.md, "Commands")."""
    problem = result.problem
    steps = []
    for s in result.steps:
        steps.append({
            "row": s.row,
            "line": s.line,
            "k": to_jsonable(s.k),
            **({"region": s.region} if s.region is not None else {}),
            "status": s.status,
            "credit": _share(s.credit),
            "fields": {name: _field_doc(v) for name, v in s.fields.items()},
            "message": s.message,
        })
    doc: dict[str, Any] = {
        "problem": problem.id,
        "title": problem.title,
        "kind": problem.kind,
        "answer": result.answer.source,
        "score": _number(result.score),
        "max_score": _number(result.max_score),
        "parts": {name: {"score": _number(part.score), "max_score": _number(part.max_score),
                         "graded": part.graded, **({"note": part.note} if part.note else {})}
                  for name, part in result.parts.items()},
        "setup": {name: _field_doc(v) for name, v in result.setup.items()},
        "steps": steps,
        "result": None if result.result is None else {
            "credit": _share(result.result.credit),
            "derived": result.result.derived,
            "fields": {name: {"expected": to_jsonable(_plain(f.expected)),
                              "got": to_jsonable(_plain(f.got)), "credit": _share(f.credit),
                              "derived": f.derived}
                       for name, f in result.result.fields.items()},
        },
        "diagnoses": [{"code": d.code, "message": d.message, "rows": list(d.rows)}
                      for d in result.diagnoses],
        "follow_through": result.follow_through,
        "first_mistake": _first_mistake_row(result),
        "warnings": list(result.warnings),
        "issues": [str(i) for i in result.answer.issues],
    }
    return doc


def _plain(value: Any) -> Any:
    """Result values for JSON: pixel sets sorted, so the output is the same every run."""
    if isinstance(value, (set, frozenset)):
        return sorted(value)
    return value


def _first_mistake_row(result: GradeResult) -> dict[str, Any] | None:
    index = result.first_mistake
    if index is None:
        return None
    step = result.steps[index]
    return {"index": index, "row": step.row, "k": to_jsonable(step.k), "status": step.status,
            "message": step.message}


def render_json(result: GradeResult) -> str:
    return json.dumps(result_document(result), indent=2, ensure_ascii=False) + "\n"


# --- terminal --------------------------------------------------------------------------------

def use_colour(stream: IO[str]) -> bool:
    """Colour only on a terminal, and never when NO_COLOR is set (no-color.org)."""
    if os.environ.get("NO_COLOR"):
        return False
    return hasattr(stream, "isatty") and stream.isatty()


def _paint(text: str, status: str, colour: bool) -> str:
    code = COLOUR.get(status)
    return f"\033[{code}m{text}\033[0m" if colour and code else text


def _cell_text(step: StepVerdict, names: Sequence[str]) -> tuple[str, str]:
    """What the student wrote in one printed column, with a mark and, where wrong, the
    reference value in brackets; and the column's worst status."""
    verdicts = [step.fields[n] for n in names if n in step.fields]
    if not verdicts:
        return "", ""
    got = [v.got for v in verdicts]
    if step.status == "missing":
        shown = _join([v.expected for v in verdicts])
        return f"[{shown}]", "missing"
    statuses = {v.status for v in verdicts}
    worst = next((s for s in ("unreadable", "wrong", "blank", "carried", "correct")
                  if s in statuses), "correct")
    text = _join(got) if any(g is not None for g in got) else "—"
    if any(v.status == "unreadable" for v in verdicts):
        text = next(v.text for v in verdicts if v.status == "unreadable") or "?"
    if names[0] in LABELS:
        return text, ""
    mark = SYMBOL.get(worst, "")
    if worst in ("wrong", "blank", "unreadable") and any(v.expected is not None
                                                          for v in verdicts):
        return f"{text} {mark} [{_join([v.expected for v in verdicts])}]", worst
    if worst == "carried":
        return f"{text} {mark}", worst
    return text, worst


def result_lines(result: GradeResult) -> list[str]:
    """One line per result value: what was expected, what the answer has, the credit."""
    lines = []
    for name, f in (result.result.fields.items() if result.result else ()):
        source = "from your rows" if f.derived else "as you gave it"
        if f.type == "pixels":
            expected = {tuple(p) for p in f.expected}
            got = {tuple(p) for p in (f.got or ())}
            lines.append(f"pixels ({source}): {len(got)}, {len(expected & got)} of the "
                         f"{len(expected)} expected, {len(got - expected)} not expected "
                         f"(overlap {float(f.credit):.2f})")
        elif f.type == "points":
            shown = ", ".join(f"{n} {_join(list(v))}" for n, v in (f.got or {}).items())
            lines.append(f"points ({source}): {shown or 'none'} "
                         f"({score_text(f.credit * 100)}% right)")
        elif f.type == "matrix":
            lines.append(f"{name} ({source}): {score_text(f.credit * 100)}% of the entries "
                         "right")
        else:
            mark = SYMBOL["correct"] if f.credit == 1 else SYMBOL["wrong"]
            wanted = "" if f.credit == 1 else f" [{format_value(f.expected)}]"
            lines.append(f"{name} ({source}): {format_value(f.got)} {mark}{wanted}")
    return lines


def _join(values: Sequence[Any]) -> str:
    if len(values) == 1:
        return format_value(values[0]) if values[0] is not None else "—"
    return "(" + ", ".join(format_value(v) if v is not None else "—" for v in values) + ")"


def render_terminal(result: GradeResult, *, colour: bool = False) -> str:
    """The graded table: each row's status, the first mistake, diagnoses and the score."""
    problem, kind = result.problem, result.problem.definition
    lines = [f"{problem.title}  [{problem.id}]", f"answer: {result.answer.source}"]
    if result.k_offset:
        lines.append(f"note: your table numbers its steps from {result.k_offset}; "
                     f"read as k = 0, 1, ...")
    if result.setup:
        shown = []
        for name, v in result.setup.items():
            got = "not given" if v.got is None else format_value(v.got)
            text = f"{name} = {got} {SYMBOL.get(v.status, '')}"
            if v.status != "correct":
                text += f" [{format_value(v.expected)}]"
            shown.append(_paint(text, v.status, colour))
        lines.append("setup: " + "   ".join(shown))
    lines.append("")
    columns = [c for c in kind.columns if any(f in {n for s in result.steps for n in s.fields}
                                              for f in c.fields)]
    headings = ["row", *[c.heading for c in columns], "status"]
    body: list[tuple[list[str], list[str], StepVerdict]] = []
    for s in result.steps:
        cells, states = [str(s.row) if s.row is not None else "—"], [""]
        for c in columns:
            text, status = _cell_text(s, c.fields)
            cells.append(text)
            states.append(status)
        cells.append(s.status)
        states.append(s.status)
        body.append((cells, states, s))
    widths = [max(len(h), *(len(b[0][i]) for b in body)) if body else len(h)
              for i, h in enumerate(headings)]
    lines.append("  ".join(h.ljust(w) for h, w in zip(headings, widths)).rstrip())
    first = result.first_mistake
    for index, (cells, states, s) in enumerate(body):
        text = "  ".join(_paint(c.ljust(w), st, colour) for c, w, st in zip(cells, widths, states))
        note = ""
        if index == first:
            note = "  ← first mistake" + (f": {s.message}" if s.message else "")
        elif s.status in ("extra", "missing") or (s.status == "wrong" and s.message):
            note = f"  {s.message}" if s.message else ""
        lines.append((text + note).rstrip())
    if not body:
        lines.append("(no rows)")
    if result.result is not None:
        lines.append("")
        lines += [f"result: {line}" for line in result_lines(result)]
    if result.diagnoses:
        lines += ["", "diagnoses:"]
        for d in result.diagnoses:
            rows = f" (rows {_ranges(d.rows)})" if d.rows else ""
            lines.append(f"  {d.code}{rows}: {d.message}")
    if result.follow_through:
        lines += ["", f"follow-through: rows marked ~ carry an earlier mistake forward "
                      f"correctly and earn {score_text(Fraction(problem.rubric.follow_through))}"
                      " of their credit."]
    for warning in result.warnings:
        lines.append(f"warning: {warning}")
    for issue in result.answer.issues:
        lines.append(f"could not read: {issue}")
    parts = ", ".join(f"{name} {score_text(p.score)}/{score_text(p.max_score)}"
                      for name, p in result.parts.items() if p.graded)
    lines += ["", _paint(f"score: {score_text(result.score)} / {score_text(result.max_score)}",
                         "correct" if result.score == result.max_score else "wrong", colour)
              + f"   ({parts})"]
    return "\n".join(lines) + "\n"


def _ranges(rows: Sequence[int]) -> str:
    """1, 2, 3, 5 -> '1-3, 5'."""
    out: list[str] = []
    for r in rows:
        if out and "-" not in out[-1].split(", ")[-1] and int(out[-1].split("-")[-1]) == r - 1:
            out[-1] = f"{out[-1]}-{r}"
        elif out and "-" in out[-1] and int(out[-1].split("-")[-1]) == r - 1:
            out[-1] = f"{out[-1].rsplit('-', 1)[0]}-{r}"
        else:
            out.append(str(r))
    return ", ".join(out)


# --- HTML ----------------------------------------------------------------------------------

def result_view(result: GradeResult) -> dict[str, Any]:
    """Plain values a template shows for one graded answer."""
    kind = result.problem.definition
    present = {n for s in result.steps for n in s.fields}
    columns = [c for c in kind.columns if any(f in present for f in c.fields)]
    rows = []
    for s in result.steps:
        cells = []
        for c in columns:
            text, status = _cell_text(s, c.fields)
            cells.append({"text": text, "status": status})
        rows.append({"row": s.row if s.row is not None else "—", "status": s.status,
                     "cells": cells, "message": s.message})
    picture = picture_of(result)
    return {
        "id": result.problem.id,
        "title": result.problem.title,
        "statement": result.problem.statement,
        "answer": result.answer.source,
        "score": score_text(result.score),
        "max_score": score_text(result.max_score),
        "full": result.score == result.max_score,
        "parts": [{"name": n, "score": score_text(p.score), "max_score": score_text(p.max_score),
                   "graded": p.graded, "note": p.note} for n, p in result.parts.items()],
        "setup": [{"name": n, "got": "not given" if v.got is None else format_value(v.got),
                   "expected": format_value(v.expected), "status": v.status}
                  for n, v in result.setup.items()],
        "headings": [c.heading for c in columns],
        "rows": rows,
        "first_mistake": result.first_mistake,
        "diagnoses": [{"code": d.code, "message": d.message, "rows": _ranges(d.rows)}
                      for d in result.diagnoses],
        "follow_through": result.follow_through,
        "follow_through_share": score_text(Fraction(result.problem.rubric.follow_through)),
        "k_offset": result.k_offset,
        "result": None if result.result is None else {
            "lines": result_lines(result),
        },
        "picture": picture,
        "pixel_picture": 'class="pixels"' in picture[:120],
        "warnings": list(result.warnings),
        "issues": [str(i) for i in result.answer.issues],
    }


def picture_of(result: GradeResult) -> str:
    """The picture a report shows for an answer, chosen by what the problem is about:
    pixels on a grid, a polygon with its test ray, or points before and after."""
    from grader.pictures import pixel_grid_svg, polygon_svg, shapes_svg

    problem, verdict = result.problem, result.result
    given, trace = problem.given, problem.trace
    try:
        if verdict is not None and verdict.pixels is not None:
            return pixel_grid_svg(verdict.expected, verdict.got, y_down="grid" in given,
                                  title=f"{problem.title}: reference and your pixels")
        if "polygon" in given and "point" in given:
            def counted(values: Mapping[str, Any]) -> bool:
                return values.get("crosses") is True or values.get("contribution") not in (
                    None, 0)

            ref = [r["edge"] for r in trace.rows if counted(r)]
            mine = [trace.rows[s.reference]["edge"] for s in result.steps
                    if s.reference is not None and s.row is not None
                    and counted({n: v.got for n, v in s.fields.items()})]
            return polygon_svg(given["polygon"], given["point"], ref, mine,
                               title=f"{problem.title}: the ray and the crossings")
        points = verdict.fields.get("points") if verdict is not None else None
        if points is None:
            return ""
        stages: list[tuple[str, Mapping[str, Any]]] = []
        if "window" in given and "viewport" in given:
            v = given["viewport"]
            stages.append(("viewport", {"": (v["xmin"], v["ymin"]), " ": (v["xmax"], v["ymin"]),
                                        "  ": (v["xmax"], v["ymax"]),
                                        "   ": (v["xmin"], v["ymax"])}))
        elif isinstance(given.get("points"), Mapping):
            stages.append(("as given", {n: tuple(c) for n, c in given["points"].items()}))
            steps: dict[Any, dict[str, Any]] = {}
            for r in trace.rows:
                coords = tuple(r[a] for a in ("x", "y", "z") if r.get(a) is not None)
                steps.setdefault(r.get("step"), {})[str(r.get("point"))] = coords
            stages += [(f"after step {k}", pts) for k, pts in steps.items()]
        if not stages or "after" not in stages[-1][0]:
            stages.append(("reference", {str(n): tuple(c) for n, c in points.expected.items()}))
        mine = {str(n): tuple(c) for n, c in (points.got or {}).items()
                if isinstance(c, (list, tuple))}
        return shapes_svg(stages, mine, title=f"{problem.title}: reference and your points")
    except (TypeError, ValueError, KeyError, IndexError, ArithmeticError):
        return ""  # a picture is a help, never a reason for a report to fail


def render_html(results: Sequence[GradeResult], *, heading: str,
                context: Mapping[str, Any] | None = None) -> str:
    """One page with each graded answer's table, picture and diagnoses."""
    from grader.html import render_page

    return render_page("check.html.j2", page_title=heading, heading=heading,
                       results=[result_view(r) for r in results], version=__version__,
                       generated_at="", **(context or {}))
