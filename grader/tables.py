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


def _matrices(problem: Problem) -> dict[int, Any]:
    """Each step's matrix, for kinds whose rows carry one (on a step's first row)."""
    return {row.get("step"): row["matrix"] for row in problem.trace.rows
            if row.get("matrix") is not None}


def _matrix_lines(matrix: Sequence[Sequence[Any]]) -> list[str]:
    cells = [[format_value(v) for v in row] for row in matrix]
    width = max(len(c) for row in cells for c in row)
    return ["[ " + "  ".join(c.rjust(width) for c in row) + " ]" for row in cells]


def _result_text(name: str, value: Any) -> list[str]:
    if name == "pixels":
        return [f"pixels ({len(value)}): {_pixels_text(value)}"]
    if isinstance(value, Mapping):
        return [f"{name}: " + "  ".join(f"{n}{_point_text(v)}" for n, v in value.items())]
    if _is_matrix(value):
        return [f"{name}:", *("  " + line for line in _matrix_lines(value))]
    return [f"{name}: {format_value(value)}"]


def _point_text(value: Sequence[Any]) -> str:
    return "(" + ", ".join(format_value(v) for v in value) + ")"


def _is_matrix(value: Any) -> bool:
    return isinstance(value, (list, tuple)) and bool(value) and all(
        isinstance(r, (list, tuple)) for r in value)


def _pixels_text(pixels: Sequence[Sequence[int]]) -> str:
    return " ".join(f"({x}, {y})" for x, y in pixels)


def _setup_text(setup: Mapping[str, Any]) -> str:
    return "   ".join(f"{name} = {format_value(value)}" for name, value in setup.items()
                      if value is not None)


def table_cells(problem: Problem) -> tuple[list[str], list[list[str]]]:
    columns = [c for c in problem.definition.columns if c.fields != ("matrix",)]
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
    for step, matrix in _matrices(problem).items():
        lines += [f"matrix of step {step}:", *("  " + m for m in _matrix_lines(matrix))]
    for name, value in trace.result.items():
        lines += _result_text(name, value)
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
    for step, matrix in _matrices(problem).items():
        lines += [f"matrix of step {step}:", "", "```", *_matrix_lines(matrix), "```", ""]
    for name, value in trace.result.items():
        text = _result_text(name, value)
        if len(text) > 1:
            lines += [f"**{name}**:", "", "```", *(t.strip() for t in text[1:]), "```"]
        else:
            lines.append("**" + text[0].replace(":", "**:", 1))
    return "\n".join(lines) + "\n"


def render_csv(problem: Problem) -> str:
    """The answer key as an answer file: setup lines, the step table, a pixels table."""
    trace = problem.trace
    fields = [f.name for f in problem.definition.step_fields if f.type != "matrix"]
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
    for step, matrix in _matrices(problem).items():
        writer.writerow([])
        writer.writerow([f"matrix {step}"])
        writer.writerows([format_value(v) for v in row] for row in matrix)
    for name, value in trace.result.items():
        if name == "pixels":
            writer.writerow([])
            writer.writerow(["pixels"])
            for x, y in value:
                writer.writerow([f"({x}, {y})"])
        elif name == "composite" and _is_matrix(value):
            writer.writerow([])
            writer.writerow(["composite"])
            writer.writerows([format_value(v) for v in row] for row in value)
        elif not isinstance(value, Mapping) and not _is_matrix(value):
            writer.writerow([])
            writer.writerow([name, format_value(value)])
        # named final points are the last step's rows: nothing more to write
    return out.getvalue()


def trace_document(problem: Problem) -> dict[str, Any]:
    """The answer key as the JSON object of SPEC.md (``solve --format json``)."""
    trace = problem.trace
    doc = {
        "problem": problem.id,
        "kind": problem.kind,
        "setup": {k: to_jsonable(v) for k, v in trace.setup.items() if v is not None},
        "steps": [to_jsonable({k: v for k, v in r.items() if k != "matrix"})
                  for r in trace.rows],
        "result": to_jsonable(trace.result),
    }
    matrices = _matrices(problem)
    if matrices:
        doc["matrices"] = {str(step): to_jsonable(m) for step, m in matrices.items()}
    return doc


def render_json(problem: Problem) -> str:
    return json.dumps(trace_document(problem), indent=2, ensure_ascii=False) + "\n"


RENDERERS = {"text": render_text, "csv": render_csv, "json": render_json, "md": render_markdown}


def render(problem: Problem, fmt: str) -> str:
    return RENDERERS[fmt](problem)


def render_template(problem: Problem, fmt: str) -> str:
    """A blank answer file with the right headings for the problem's kind."""
    definition = problem.definition
    setup_names = [f.name for f in definition.setup_fields]
    step_names = [f.name for f in definition.step_fields if f.type != "matrix"]
    if fmt == "json":
        blank = {"pixels": [], "points": {}, "matrix": []}
        doc = {
            "problem": problem.id,
            "setup": {name: None for name in setup_names},
            "steps": [],
            "result": {f.name: blank.get(f.type) for f in definition.result_fields},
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
