"""Problem files: loading, validation against the schema, and the solved reference.

A problem file is YAML (loaded safely, with line marks, by `grader.yamlsafe`). Every
problem found is reported as ``path:line:column: where: what is wrong``; a file with
several problems reports all of them at once (`ProblemFileErrors`).

>>> p = problem_from_text("kind: bresenham_line\\ngiven: {start: [20, 10], end: [30, 18]}\\n",
...                       source="b.yaml")
>>> p.id, p.marks, p.trace.setup["p0"]
('b', 10, 6)
"""

from __future__ import annotations

import difflib
import json
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Any

from grader.errors import ProblemError, ProblemFileErrors
from grader.yamlsafe import load_yaml, locate
from reference import KINDS, Kind, SolverError, Trace, solve

ID_PATTERN = r"^[a-z0-9]+(-[a-z0-9]+)*$"
DEFAULT_MARKS = 10
PROBLEM_SUFFIXES = (".yaml", ".yml")


@dataclass(frozen=True)
class Rubric:
    """How a problem's marks are shared out (SPEC.md, "Problem files")."""

    setup: Fraction = Fraction(1, 5)
    steps: Fraction = Fraction(3, 5)
    result: Fraction = Fraction(1, 5)
    follow_through: Fraction = Fraction(1, 2)
    extra_row_penalty: Fraction = Fraction(1, 2)
    fields: Mapping[str, Fraction] = field(default_factory=dict)
    require: tuple[str, ...] = ()


@dataclass(frozen=True)
class Tolerance:
    """How far a non-integer answer may be from the exact value and still be right."""

    abs: Fraction = Fraction(1, 100)
    rel: Fraction = Fraction(0)

    @property
    def bounds(self) -> tuple[float, float]:
        """(abs, rel) as floats, for comparing floats (computed once per tolerance)."""
        cached = self.__dict__.get("_bounds")
        if cached is None:
            cached = (float(self.abs), float(self.rel))
            object.__setattr__(self, "_bounds", cached)
        return cached


@dataclass(frozen=True)
class Problem:
    id: str
    title: str
    kind: str
    given: Mapping[str, Any]
    options: Mapping[str, Any]
    marks: int | Fraction
    rubric: Rubric
    tolerance: Tolerance
    trace: Trace = field(repr=False, compare=False)
    statement: str = ""
    source: str = ""
    path: str = ""

    @property
    def definition(self) -> Kind:
        return KINDS[self.kind]


# --- loading -----------------------------------------------------------------------------

def load_problem(path: str | Path) -> Problem:
    """Load, validate and solve one problem file; raise `ProblemFileErrors` listing every
    problem found in it."""
    path = Path(path)
    source = str(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ProblemError("no such file", source=source) from None
    except IsADirectoryError:
        raise ProblemError("is a folder, not a problem file", source=source) from None
    except OSError as exc:
        raise ProblemError(f"cannot read: {exc.strerror or exc}", source=source) from None
    return problem_from_text(data, source=source, stem=path.stem)


def problem_from_text(data: str | bytes, *, source: str, stem: str | None = None) -> Problem:
    """A `Problem` from YAML text; ``stem`` (default: from ``source``) is the default id."""
    try:
        doc, marks = load_yaml(data, source=source)
    except ProblemError as exc:
        raise ProblemFileErrors([exc]) from None
    if stem is None:
        stem = Path(source).stem
    issues = list(_schema_issues(doc, marks, source))
    if issues:
        raise ProblemFileErrors(issues)
    return _build(doc, marks, source, stem)


def _issue(message: str, source: str, marks: Mapping, path: Sequence) -> ProblemError:
    line, column = locate(marks, path) or (None, None)
    where = _dotted(path)
    return ProblemError(f"{where}: {message}" if where else message, source=source,
                        line=line, column=column)


def _build(doc: Mapping[str, Any], marks: Mapping, source: str, stem: str) -> Problem:
    issues: list[ProblemError] = []
    problem_id = doc.get("id", stem)
    if "id" not in doc and not _is_id(stem):
        issues.append(_issue(f"the file name {stem!r} is not a kebab-case id "
                             "(like 'u1-q13b-bresenham'); add an 'id:' line", source, marks, ()))
    kind = KINDS[doc["kind"]]
    rubric_doc = doc.get("rubric", {})
    rubric = Rubric(
        setup=_exact(rubric_doc.get("setup", Rubric.setup)),
        steps=_exact(rubric_doc.get("steps", Rubric.steps)),
        result=_exact(rubric_doc.get("result", Rubric.result)),
        follow_through=_exact(rubric_doc.get("follow_through", Rubric.follow_through)),
        extra_row_penalty=_exact(rubric_doc.get("extra_row_penalty", Rubric.extra_row_penalty)),
        fields={k: _exact(v) for k, v in rubric_doc.get("fields", {}).items()},
        require=tuple(rubric_doc.get("require", ())),
    )
    total = rubric.setup + rubric.steps + rubric.result
    if total != 1:
        issues.append(_issue(f"setup + steps + result must add up to 1, not {float(total):g}",
                             source, marks, ("rubric",)))
    known = [f.name for f in (*kind.setup_fields, *kind.step_fields, *kind.result_fields)]
    for name in rubric.fields:
        if name not in known:
            issues.append(_issue(_unknown(name, known, "field"), source, marks,
                                 ("rubric", "fields", name)))
    setup_names = [f.name for f in kind.setup_fields]
    for i, name in enumerate(rubric.require):
        if name not in setup_names:
            issues.append(_issue(_unknown(name, setup_names, "setup field"), source, marks,
                                 ("rubric", "require", i)))
    tolerance_doc = doc.get("tolerance", {})
    tolerance = Tolerance(abs=_exact(tolerance_doc.get("abs", Tolerance.abs)),
                          rel=_exact(tolerance_doc.get("rel", Tolerance.rel)))
    given, options = doc["given"], doc.get("options", {})
    try:
        trace = solve(kind, given, options)
    except SolverError as exc:
        issues.append(_issue(str(exc), source, marks, ("given",)))
        trace = None
    if issues:
        raise ProblemFileErrors(issues)
    return Problem(
        id=problem_id,
        title=doc.get("title") or f"{kind.title} ({problem_id})",
        kind=kind.name,
        given=given,
        options=options,
        marks=doc.get("marks", DEFAULT_MARKS),
        rubric=rubric,
        tolerance=tolerance,
        trace=trace,
        statement=doc.get("statement", ""),
        source=doc.get("source", ""),
        path=source,
    )


# --- schema validation -------------------------------------------------------------------

@lru_cache(maxsize=1)
def _validator() -> Any:
    import jsonschema  # heavy: imported only when a problem is loaded

    from problems import SCHEMA_PATH

    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    return jsonschema.Draft202012Validator(schema)


def _schema_issues(doc: Any, marks: Mapping, source: str) -> Iterator[ProblemError]:
    if not isinstance(doc, dict):
        yield _issue(f"a problem file holds a mapping (key: value lines), not {_type(doc)}",
                     source, marks, ())
        return
    errors = sorted(_validator().iter_errors(doc),
                    key=lambda e: (locate(marks, list(e.absolute_path)) or (0, 0),
                                   list(map(str, e.absolute_path)), e.message))
    for error in errors:
        if error.validator in ("allOf", "if", "then"):
            continue  # the branch's own errors are reported one by one
        yield _issue(_message(error), source, marks, list(error.absolute_path))


def _message(error: Any) -> str:
    """jsonschema's message, reworded where it would show Python internals."""
    v, instance, schema = error.validator, error.instance, error.validator_value
    if v == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(k for k in instance if k not in error.schema.get("properties", {}))
        return "; ".join(_unknown(k, allowed, "key") for k in extra)
    if v == "enum":
        return f"{_show(instance)} is not allowed; expected one of {', '.join(map(str, schema))}"
    if v == "required":
        missing = [k for k in schema if k not in instance]
        return f"missing required key {', '.join(repr(k) for k in missing)}"
    if v == "type":
        wanted = schema if isinstance(schema, str) else " or ".join(schema)
        return f"must be {_article(wanted)}, not {_type(instance)} {_show(instance)}"
    if v in ("minItems", "maxItems"):
        return f"{_show(instance)} must have {'at least' if v == 'minItems' else 'at most'} " \
               f"{schema} item{'s' if schema != 1 else ''}"
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"):
        words = {"minimum": "at least", "maximum": "at most",
                 "exclusiveMinimum": "more than", "exclusiveMaximum": "less than"}[v]
        return f"{_show(instance)} must be {words} {_show(schema)}"
    if v == "pattern":
        return f"{_show(instance)} is not a kebab-case id (lower-case words joined by '-')"
    return error.message


def _unknown(name: Any, allowed: Sequence[str], what: str) -> str:
    close = difflib.get_close_matches(str(name), allowed, n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    return f"unknown {what} {str(name)!r}{hint}; expected one of {', '.join(allowed)}"


def _show(value: Any) -> str:
    if isinstance(value, Fraction):
        return str(value) if value.denominator != 1 else str(value.numerator)
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, list):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{...}"
    return str(value)


def _type(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int):
        return "an integer"
    if isinstance(value, (float, Fraction)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


def _article(word: str) -> str:
    names = {"object": "a mapping", "array": "a list", "integer": "an integer",
             "number": "a number", "string": "a string", "boolean": "a boolean"}
    return names.get(word, word)


def _dotted(path: Sequence) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _exact(value: Any) -> Fraction:
    """A rubric number as an exact fraction (a float as the decimal it prints as)."""
    return Fraction(repr(value)) if isinstance(value, float) else Fraction(value)


def _is_id(text: str) -> bool:
    import re

    return re.fullmatch(ID_PATTERN, text) is not None


# --- many files --------------------------------------------------------------------------

def problem_files(paths: Iterable[str | Path]) -> list[Path]:
    """Problem files named by ``paths``: files as given, folders searched recursively for
    ``*.yaml`` / ``*.yml``, in a stable order. A path that does not exist is an error."""
    found: list[Path] = []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            found.extend(sorted(p for p in path.rglob("*") if p.suffix in PROBLEM_SUFFIXES
                                and p.is_file()))
        elif path.exists():
            found.append(path)
        else:
            raise ProblemError("no such file or folder", source=str(path))
    return found


def load_problems(paths: Iterable[str | Path]) -> tuple[list[Problem], list[ProblemError]]:
    """Load every problem under ``paths``; return the good ones and every problem found
    (bad files, duplicate ids), so a caller can report them all at once."""
    problems: list[Problem] = []
    issues: list[ProblemError] = []
    seen: dict[str, str] = {}
    for path in problem_files(paths):
        try:
            problem = load_problem(path)
        except ProblemFileErrors as exc:
            issues.extend(exc.issues)
            continue
        except ProblemError as exc:
            issues.append(exc)
            continue
        if problem.id in seen:
            issues.append(ProblemError(f"id {problem.id!r} is already used by {seen[problem.id]}",
                                       source=str(path)))
            continue
        seen[problem.id] = str(path)
        problems.append(problem)
    return problems, issues
