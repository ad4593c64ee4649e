"""A reference trace as text, Markdown, CSV or JSON, and blank answer templates.

What ``csv`` and ``json`` produce is itself a valid answer file (SPEC.md, "Answer files").
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any

from grader.cells import format_value
from grader.problem import Problem
from reference import Column

FORMATS = ("text", "csv", "json", "md")
TEMPLATE_FORMATS = ("csv", "json")


def to_jsonable(value: Any) -> Any:
    """A value as JSON: numbers stay numbers when a JSON number says them exactly; other
    exact values become strings in the cell grammar ("1/3").

    >>> to_jsonable(Fraction(13, 2)), to_jsonable(Fraction(1, 3)), to_jsonable((1, Fraction(1, 5)))
    (6.5, '1/3', [1, 0.2])
    """
    if isinstance(value, bool) or value is None or isinstance(value, (int, str)):
        return value
    if isinstance(value, Fraction):
        if value.denominator == 1:
            return value.numerator
        as_float = float(value)
        if Fraction(repr(as_float)) == value:
            return as_float
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, float):
        return value
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    return str(value)


def _cell(row: Mapping[str, Any], column: Column) -> str:
    values = [row.get(name) for name in column.fields]
    if len(values) == 1:
        return format_value(values[0])
    if all(v is None for v in values):
        return ""
    return "(" + ", ".join(format_value(v) for v in values) + ")"


def _pixels_text(pixels: Sequence[Sequence[int]]) -> str:
    return " ".join(f"({x}, {y})" for x, y in pixels)


def _setup_text(setup: Mapping[str, Any]) -> str:
    return "   ".join(f"{name} = {format_value(value)}" for name, value in setup.items()
                      if value is not None)


def table_cells(problem: Problem) -> tuple[list[str], list[list[str]]]:
    columns = problem.definition.columns
    headings = [c.heading for c in columns]
    return headings, [[_cell(row, c) for c in columns] for row in problem.trace.rows]


def render_text(problem: Problem) -> str:
    """The answer key as an aligned table shaped like the course's."""
    trace = problem.trace
    headings, body = table_cells(problem)
    widths = [max([len(h)] + [len(r[i]) for r in body]) for i, h in enumerate(headings)]
    lines = [problem.title, "=" * len(problem.title)]
    if problem.statement:
        lines += [problem.statement.strip(), ""]
    if trace.setup:
        lines += [_setup_text(trace.setup), ""]
    lines.append("  ".join(h.rjust(w) for h, w in zip(headings, widths)).rstrip())
    lines.append("  ".join("-" * w for w in widths))
    for r in body:
        lines.append("  ".join(c.rjust(w) for c, w in zip(r, widths)).rstrip())
    if not body:
        lines.append("(no steps)")
    lines.append("")
    for name, value in trace.result.items():
        if name == "pixels":
            lines.append(f"pixels ({len(value)}): {_pixels_text(value)}")
        else:
            lines.append(f"{name}: {format_value(value)}")
    return "\n".join(lines) + "\n"


def render_markdown(problem: Problem) -> str:
    trace = problem.trace
    headings, body = table_cells(problem)

    def md_row(cells: Sequence[str]) -> str:
        return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

    lines = [f"### {problem.title}", ""]
    if problem.statement:
        lines += [problem.statement.strip(), ""]
    if trace.setup:
        lines += [", ".join(f"`{n}` = {format_value(v)}" for n, v in trace.setup.items()
                            if v is not None), ""]
    lines += [md_row(headings), "|" + "|".join("---:" for _ in headings) + "|"]
    lines += [md_row(r) for r in body]
    lines.append("")
    for name, value in trace.result.items():
        if name == "pixels":
            lines.append(f"**pixels** ({len(value)}): {_pixels_text(value)}")
        else:
            lines.append(f"**{name}**: {format_value(value)}")
    return "\n".join(lines) + "\n"


def render_csv(problem: Problem) -> str:
    """The answer key as an answer file: setup lines, the step table, a pixels table."""
    trace = problem.trace
    fields = [f.name for f in problem.definition.step_fields]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for name, value in trace.setup.items():
        if value is not None:
            writer.writerow([name, format_value(value)])
    if trace.setup:
        writer.writerow([])
    writer.writerow(fields)
    for row in trace.rows:
        writer.writerow([format_value(row.get(f)) for f in fields])
    pixels = trace.result.get("pixels")
    if pixels is not None:
        writer.writerow([])
        writer.writerow(["pixels"])
        for x, y in pixels:
            writer.writerow([f"({x}, {y})"])
    return out.getvalue()


def trace_document(problem: Problem) -> dict[str, Any]:
    """The answer key as the JSON object of SPEC.md (``solve --format json``)."""
    trace = problem.trace
    return {
        "problem": problem.id,
        "kind": problem.kind,
        "setup": {k: to_jsonable(v) for k, v in trace.setup.items() if v is not None},
        "steps": [to_jsonable(r) for r in trace.rows],
        "result": to_jsonable(trace.result),
    }


def render_json(problem: Problem) -> str:
    return json.dumps(trace_document(problem), indent=2, ensure_ascii=False) + "\n"


RENDERERS = {"text": render_text, "csv": render_csv, "json": render_json, "md": render_markdown}


def render(problem: Problem, fmt: str) -> str:
    return RENDERERS[fmt](problem)


def render_template(problem: Problem, fmt: str) -> str:
    """A blank answer file with the right headings for the problem's kind."""
    definition = problem.definition
    setup_names = [f.name for f in definition.setup_fields]
    step_names = [f.name for f in definition.step_fields]
    if fmt == "json":
        doc = {
            "problem": problem.id,
            "setup": {name: None for name in setup_names},
            "steps": [],
            "result": {f.name: [] for f in definition.result_fields},
        }
        return json.dumps(doc, indent=2) + "\n"
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for name in setup_names:
        writer.writerow([name, ""])
    if setup_names:
        writer.writerow([])
    writer.writerow(step_names)
    return out.getvalue()
