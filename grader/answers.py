"""Read a student's answer file (CSV, JSON or XLSX) into an `Answer`.

The contract is SPEC.md, "Answer files". Students type these files by hand, copy them
out of documents or save them from a spreadsheet, so the readers are forgiving about
form and strict about meaning:

* an `AnswerError` is raised only when nothing at all can be graded (no such file, an
  empty or binary file, broken JSON, no step table anywhere);
* anything else that is wrong is an `Issue` located at ``source:line:column`` (for
  JSON, the message starts with the JSON path), and the rest is still read;
* columns and lines that are not part of an answer are named in ``Answer.warnings``.

CSV and XLSX share one table reader over rows of ``(line, [(column, text), ...])``;
JSON maps its keys with the same heading rules. Tables written as current points
``(x_k, y_k)`` are shifted into the next-point form of `AnswerRow`.

>>> from grader.problem import problem_from_text
>>> problem = problem_from_text(
...     "kind: bresenham_line\\ngiven: {start: [20, 10], end: [30, 18]}\\n", source="q.yaml")
>>> text = b"Step,p,Next (x, y)\\n0,6,(21, 11)\\n1,6 + 2*8 - 2*10 = 2,(22, 12)\\n"
>>> answer = answer_from_bytes(text, source="a.csv", problem=problem)
>>> answer.fields, answer.layout, answer.rows[1].values()
(('k', 'p', 'x', 'y'), 'next', {'k': 1, 'p': 2, 'x': 22, 'y': 12})
"""

from __future__ import annotations

import codecs
import csv
import io
import json
import math
import re
import stat
import unicodedata
import zipfile
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader.answer import Answer, AnswerRow, Cell, Issue
from grader.cells import CellError, ParsedCell, format_value, parse_cell_detailed
from grader.errors import AnswerError
from grader.problem import Problem
from reference import Kind

__all__ = [
    "MAX_ANSWER_BYTES",
    "MAX_ANSWER_ROWS",
    "MAX_XLSX_RATIO",
    "MAX_XLSX_UNPACKED",
    "HeadingMatch",
    "answer_from_bytes",
    "answer_from_document",
    "match_heading",
    "normalize_heading",
    "read_answer",
]

MAX_ANSWER_BYTES = 32 * 2**20
"""A bigger answer file is refused before it is read."""
MAX_ANSWER_ROWS = 100_000
"""Data rows past this many are not read (one Issue says so); the rest is graded."""
MAX_XLSX_UNPACKED = 200 * 2**20
"""A workbook whose entries would unpack to more than this is refused (a zip bomb)."""
MAX_XLSX_RATIO = 100
"""A workbook that unpacks to more than this many times its packed size is refused..."""
XLSX_RATIO_FLOOR = 2**20
"""... once it unpacks to more than this (tiny entries compress badly or very well)."""
MAX_ISSUES = 1000
"""Issues past this many are counted in one closing Issue instead of listed."""
MAX_WARNINGS = 100

CSV_SUFFIXES = (".csv", ".tsv", ".txt")
JSON_SUFFIXES = (".json",)
XLSX_SUFFIXES = (".xlsx", ".xlsm")

_SNIFF_LINES = 40
_SNIFF_CHARS = 64 * 1024
_CHUNK = 2**20
_DELIMITERS = (",", "\t", ";")  # in order of preference on a tie
_ZIP_MAGIC = b"PK\x03\x04"

Row = tuple[int, list[tuple[int, str]]]
"""One row of a table file: its line (or spreadsheet row) and its (column, text) cells."""


# ---------------------------------------------------------------------------
# Headings


@dataclass(frozen=True)
class HeadingMatch:
    """How one heading (a CSV column, a JSON key) was read for a kind.

    ``role`` is ``field`` (one step field, named in ``fields``), ``point`` (a column of
    ``(x, y)`` points: ``fields`` are the kind's two point fields, or one of them for a
    current point split over two columns, ``axis`` 0 or 1), ``ignored`` (a heading the
    kind knows but does not grade, such as ``p < 0``), ``blank`` or ``unknown``.
    ``place`` says whether a point is the step's pixel (``next``), the point before the
    step (``current``) or cannot tell (``ambiguous``). ``region`` is the ellipse region
    a heading such as ``p2_k`` names.
    """

    role: str
    fields: tuple[str, ...] = ()
    place: str | None = None
    axis: int | None = None
    region: int | None = None


# Look-alike letters from other scripts that reach us through copied documents (the
# course's bank has Cyrillic х, у and р in its headings).
_CONFUSABLES = str.maketrans({
    "\u0430": "a", "\u0435": "e", "\u043e": "o", "\u0440": "p", "\u0441": "c",
    "\u0443": "y", "\u0445": "x", "\u043a": "k", "\u0456": "i", "\u03bf": "o",
    "\u2212": "-", "\u2013": "-",
})
_DROPPED = str.maketrans("", "", "_{}$\\()[]")


def normalize_heading(text: str) -> str:
    """A heading reduced to what identifies it: NFKC (so ² is 2 and ₖ₊₁ is k+1),
    lower case, without spaces, underscores, braces, ``$``, backslashes and brackets.

    >>> normalize_heading("Next Pixel (x_{k+1}, yₖ₊₁)")
    'nextpixelxk+1,yk+1'
    >>> normalize_heading("Decision Parameter (pk)"), normalize_heading("**Points:**")
    ('decisionparameterpk', 'points')
    """
    folded = unicodedata.normalize("NFKC", text).lower().translate(_CONFUSABLES)
    compact = "".join(ch for ch in folded if not ch.isspace()).translate(_DROPPED)
    return compact.strip("*:")  # markdown bold, a trailing colon


_K_ALIASES = ("k", "step", "iteration", "i", "n", "stepk", "iterationk", "stepno", "no")
_DECISION_ALIASES = ("p", "pk", "decision", "decisionparameter")
_CURRENT_WORDS = ("current", "old", "previous")
_NEXT_WORDS = ("next", "new")
_POINT_NOUNS = ("plotted", "plot", "pixels", "pixel", "points", "point", "coordinates",
                "coordinate", "position", "chosen", "selected")
_WORDS = "|".join((*_CURRENT_WORDS, *_NEXT_WORDS, *_POINT_NOUNS))
_SUFFIX = r"(?:k\+1|i\+1|\+1|'|new|next|k|i)?"
_POINT_RE = re.compile(
    rf"(?P<words>(?:{_WORDS})*)"
    rf"(?:(?:round)?x(?P<xs>{_SUFFIX}),(?:round)?y(?P<ys>{_SUFFIX}))?"
)
_REGION_HINT_RE = re.compile(r"p([12])k?$")


@dataclass(frozen=True)
class _Lookup:
    """A kind's headings, normalized once."""

    kind: Kind
    steps: Mapping[str, str]
    setup: Mapping[str, str]
    decision: str | None
    ignored: tuple[str, ...]
    regions: bool


_LOOKUPS: dict[int, _Lookup] = {}


def _lookup(kind: Kind) -> _Lookup:
    cached = _LOOKUPS.get(id(kind))
    if cached is not None and cached.kind is kind:
        return cached
    names = [f.name for f in kind.step_fields]
    decision = "p" if "p" in names else "d" if "d" in names else None
    steps: dict[str, str] = {}
    for f in kind.step_fields:
        for heading in (f.name, f.heading, *f.aliases):
            steps.setdefault(normalize_heading(heading), f.name)
    # The generic aliases of SPEC.md; a kind's own aliases win (DDA's x_k is x itself).
    if "k" in names:
        for heading in _K_ALIASES:
            steps.setdefault(heading, "k")
    regions = "region" in names
    if decision is not None:
        for heading in _DECISION_ALIASES + (("p1", "p2", "p1k", "p2k") if regions else ()):
            steps.setdefault(heading, decision)
    setup: dict[str, str] = {}
    for f in kind.setup_fields:
        for heading in (f.name, f.heading, *f.aliases):
            setup.setdefault(normalize_heading(heading), f.name)
    ignored = tuple(normalize_heading(word) for word in kind.ignored)
    result = _Lookup(kind, steps, setup, decision, ignored, regions)
    _LOOKUPS[id(kind)] = result
    return result


def match_heading(heading: str, kind: Kind) -> HeadingMatch:
    """How a heading reads for ``kind``: a step field, a point column, a known but
    ungraded heading, or unknown.

    >>> from reference.bresenham_line import KIND
    >>> match_heading("Decision Parameter (p_k)", KIND).fields
    ('p',)
    >>> m = match_heading("(x_k, y_k)", KIND)
    >>> m.role, m.fields, m.place
    ('point', ('x', 'y'), 'current')
    >>> match_heading("Condition (p < 0?)", KIND).role, match_heading("Remarks", KIND).role
    ('ignored', 'unknown')
    """
    norm = normalize_heading(heading)
    if not norm:
        return HeadingMatch("blank")
    lookup = _lookup(kind)
    name = lookup.steps.get(norm)
    if name is None and lookup.decision and norm.startswith("decision"):
        if not any(word in norm for word in lookup.ignored):
            name = lookup.decision
    if name is not None:
        region = None
        if lookup.regions and name == lookup.decision:
            hint = _REGION_HINT_RE.search(norm)
            region = int(hint.group(1)) if hint else None
        return HeadingMatch("field", (name,), region=region)
    if any(word in norm for word in _RESULT_COLUMN_WORDS):
        return HeadingMatch("result")  # each row lists its symmetric points: the result
    if any(word in norm for word in lookup.ignored):
        return HeadingMatch("ignored")
    place = _point_place(norm)
    if place is not None:
        return HeadingMatch("point", kind.point, place=place)
    if kind.origin is not None and norm in ("xk", "xi", "yk", "yi"):
        # x_k and y_k in two columns: the current point, split.
        axis = 0 if norm[0] == "x" else 1
        return HeadingMatch("point", (kind.point[axis],), place="current", axis=axis)
    return HeadingMatch("unknown")


def _point_place(norm: str) -> str | None:
    """next / current / ambiguous for a heading of a point column, None for any other."""
    m = _POINT_RE.fullmatch(norm)
    if m is None:
        return None
    words = re.findall(_WORDS, m.group("words"))
    pair = m.group("xs") is not None
    if not pair and not (any(w in _POINT_NOUNS for w in words) or words in (["next"],
                                                                             ["current"])):
        return None
    suffixes = (m.group("xs") or "", m.group("ys") or "")
    if any(w in _CURRENT_WORDS for w in words):
        return "current"
    if any(s.endswith("+1") or s in ("'", "new", "next") for s in suffixes):
        return "next"
    if any(w in _NEXT_WORDS for w in words):
        return "next"
    if any(s in ("k", "i") for s in suffixes):
        return "current"
    return "next" if words else "ambiguous"


# ---------------------------------------------------------------------------
# Entry points


def read_answer(path: str | Path, problem: Problem) -> Answer:
    """Read one answer file; its suffix says the format (others are sniffed)."""
    path = Path(path)
    source = str(path)
    data = _read_bytes(path, source)
    return answer_from_bytes(data, source=source, problem=problem, suffix=path.suffix)


def answer_from_bytes(data: bytes, *, source: str, problem: Problem,
                      suffix: str = ".csv") -> Answer:
    """Read an answer from the bytes of a file named ``source`` with ``suffix``."""
    if len(data) > MAX_ANSWER_BYTES:
        raise AnswerError(_too_large(len(data)), source=source)
    if not data:
        raise AnswerError("the file is empty", source=source)
    fmt = _format(data, suffix.lower(), source)
    if fmt == "xlsx":
        return _read_xlsx(data, source, problem)
    encoding = _encoding(data, source)
    if fmt == "json":
        return _read_json(data, encoding, source, problem)
    return _read_csv(data, encoding, source, problem)


def answer_from_document(doc: Any, *, source: str, problem: Problem) -> Answer:
    """Read an answer from an already-parsed JSON object (batch files hold several)."""
    if not isinstance(doc, dict):
        raise AnswerError(f"not a JSON object: an answer is {{\"steps\": [...], ...}}, not "
                          f"{_json_type(doc)}", source=source)
    try:
        return _JsonReader(source, problem).read(doc)
    except RecursionError:
        raise AnswerError("the JSON is nested too deeply", source=source) from None


def _read_bytes(path: Path, source: str) -> bytes:
    try:
        info = path.stat()
        if stat.S_ISDIR(info.st_mode):
            raise AnswerError("is a folder, not an answer file", source=source)
        if not stat.S_ISREG(info.st_mode):
            raise AnswerError("is not a regular file", source=source)
        if info.st_size > MAX_ANSWER_BYTES:
            raise AnswerError(_too_large(info.st_size), source=source)
        with path.open("rb") as handle:
            data = handle.read(MAX_ANSWER_BYTES + 1)  # the file may have grown since stat
    except FileNotFoundError:
        raise AnswerError("no such file", source=source) from None
    except IsADirectoryError:
        raise AnswerError("is a folder, not an answer file", source=source) from None
    except PermissionError:
        raise AnswerError("cannot be read: permission denied", source=source) from None
    except OSError as exc:
        raise AnswerError(f"cannot be read: {exc.strerror or exc}", source=source) from None
    if len(data) > MAX_ANSWER_BYTES:
        raise AnswerError(_too_large(len(data)), source=source)
    return data


def _too_large(size: int) -> str:
    return f"the file is too large ({size:,} bytes; at most {MAX_ANSWER_BYTES:,})"


def _format(data: bytes, suffix: str, source: str) -> str:
    if suffix in XLSX_SUFFIXES:
        return "xlsx"
    if suffix in JSON_SUFFIXES:
        return "json"
    if suffix in CSV_SUFFIXES:
        return "csv"
    if data.startswith(_ZIP_MAGIC):
        return "xlsx"
    head = _decoded_head(data, _encoding(data, source))
    return "json" if head.lstrip().startswith("{") else "csv"


# ---------------------------------------------------------------------------
# Text: encodings and binary files

_BOMS = (
    (codecs.BOM_UTF32_LE, "utf-32"),  # before UTF-16 LE, whose BOM starts it
    (codecs.BOM_UTF32_BE, "utf-32"),
    (codecs.BOM_UTF8, "utf-8-sig"),
    (codecs.BOM_UTF16_LE, "utf-16"),
    (codecs.BOM_UTF16_BE, "utf-16"),
)
_CONTROL_BYTES = bytes(b for b in range(32) if b not in b"\t\n\r\x0c") + b"\x7f"
_CONTROL_CHARS = frozenset(_CONTROL_BYTES.decode("ascii"))
_BINARY_SHARE = 0.05


def _binary(source: str, hint: str = "") -> AnswerError:
    return AnswerError(f"not a text file (it looks binary{hint})", source=source)


def _encoding(data: bytes, source: str) -> str:
    """The encoding the text is in: a BOM's, else UTF-8, else cp1252."""
    for bom, encoding in _BOMS:
        if data.startswith(bom):
            if not _check_text(data, encoding, source):
                name = encoding.replace("-sig", "").upper()
                raise AnswerError(f"cannot be decoded: it starts with a {name} byte-order "
                                  f"mark but is not {name} text", source=source)
            return encoding
    hint = "; it may be an Excel workbook: save it as .xlsx" if data.startswith(
        _ZIP_MAGIC) else ""
    if b"\x00" in data:
        raise _binary(source, hint)
    head = data[:8192]
    if sum(head.count(b) for b in _CONTROL_BYTES) > _BINARY_SHARE * len(head):
        raise _binary(source, hint)
    for encoding in ("utf-8", "cp1252"):
        if _check_text(data, encoding, source):
            return encoding
    raise AnswerError("cannot be decoded: it is not UTF-8, UTF-16 or cp1252 text",
                      source=source)


def _check_text(data: bytes, encoding: str, source: str) -> bool:
    """Whether ``data`` decodes; raise for text that is binary or only blank space.

    Decodes in chunks so that a large file is never held twice in memory.
    """
    decoder = codecs.getincrementaldecoder(encoding)("strict")
    view = memoryview(data)
    content = False
    try:
        for start in range(0, len(data), _CHUNK):
            chunk = decoder.decode(view[start:start + _CHUNK], final=start + _CHUNK >= len(data))
            if "\x00" in chunk or (start == 0 and _mostly_control(chunk)):
                raise _binary(source)
            content = content or not chunk.isspace() and chunk != ""
    except UnicodeDecodeError:
        return False
    if not content:
        raise AnswerError("the file is empty (it holds only blank space)", source=source)
    return True


def _mostly_control(text: str) -> bool:
    head = text[:8192]
    return sum(ch in _CONTROL_CHARS for ch in head) > _BINARY_SHARE * max(len(head), 1)


def _text_stream(data: bytes, encoding: str) -> io.TextIOWrapper:
    """The text, decoded as it is read; newlines normalized to \\n."""
    return io.TextIOWrapper(io.BytesIO(data), encoding=encoding, newline=None)


def _decoded_head(data: bytes, encoding: str) -> str:
    return _text_stream(data, encoding).read(256)


# ---------------------------------------------------------------------------
# Issues and warnings


class _Sink:
    """Issues and warnings of one answer, listed up to a limit and counted past it."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.issues: list[Issue] = []
        self.warnings: list[str] = []
        self.extra_issues = 0
        self.extra_warnings = 0

    def issue(self, message: str, line: int | None = None, column: int | None = None) -> None:
        if len(self.issues) < MAX_ISSUES:
            self.issues.append(Issue(message, self.source, line, column))
        else:
            self.extra_issues += 1

    def warn(self, message: str) -> None:
        if message in self.warnings[-3:]:
            return  # the same column or key, again
        if len(self.warnings) < MAX_WARNINGS:
            self.warnings.append(message)
        else:
            self.extra_warnings += 1

    def all_issues(self) -> tuple[Issue, ...]:
        more = ()
        if self.extra_issues:
            more = (Issue(f"{self.extra_issues:,} more problems like these are not listed",
                          self.source),)
        return (*self.issues, *more)

    def all_warnings(self) -> tuple[str, ...]:
        more = (f"{self.extra_warnings:,} more warnings are not listed",) if \
            self.extra_warnings else ()
        return (*self.warnings, *more)


def _show(text: str, limit: int = 60) -> str:
    text = " ".join(text.split())
    return repr(text if len(text) <= limit else text[: limit - 1] + "…")


# ---------------------------------------------------------------------------
# Cells

_INT_RE = re.compile(r"-?[0-9]{1,18}")
_PAIR_RE = re.compile(r"\(\s*(-?[0-9]{1,18})\s*,\s*(-?[0-9]{1,18})\s*\)")
_START_WORDS = frozenset({"start", "initial", "init", "begin"})
_CACHE_LIMIT = 1 << 16


def _parse(text: str) -> ParsedCell:
    """`parse_cell_detailed`, with a fast path for the plain integers and integer points
    that make up most tables (a large table is read in a fraction of the time)."""
    if _INT_RE.fullmatch(text):
        value = int(text)
        return ParsedCell(value, (value,), text)
    m = _PAIR_RE.fullmatch(text)
    if m:
        point = (int(m.group(1)), int(m.group(2)))
        return ParsedCell(point, (point,), text)
    return parse_cell_detailed(text)


def _problem_with(value: Any, want: str) -> str | None:
    """Why ``value`` cannot be a cell of this kind (``want``), or None when it can."""
    if value is None:
        return None
    if want == "point":
        if not isinstance(value, tuple):
            return f"expected a point (x, y), not {format_value(value)}"
        if len(value) != 2:
            return f"expected a point (x, y), not {format_value(value)}"
        return None
    if isinstance(value, tuple):
        return f"expected a number, not a point {format_value(value)}"
    if want == "bool":
        return None if isinstance(value, bool) or value in (0, 1, "boundary") else \
            f"expected yes or no (TRUE/FALSE), not {format_value(value)}"
    if isinstance(value, bool):  # kept for a yes/no field; never a step number or region
        return f"expected a number, not {format_value(value)}" if want != "number" else None
    if want == "k" and not isinstance(value, int):
        return f"a step number is a whole number, not {format_value(value)}"
    if want == "region" and value not in (1, 2):
        return f"the region is 1 or 2, not {format_value(value)}"
    return None


#: yes/no cells as students write them; "boundary" is the inside tests' third answer
_VERDICTS: dict[str, bool | str] = {
    "✓": True, "✔": True, "✗": False, "✘": False, "y": True, "n": False, "t": True,
    "f": False, "inside": True, "in": True, "outside": False, "out": False,
    "boundary": "boundary", "on boundary": "boundary", "on the boundary": "boundary",
    "on edge": "boundary", "on an edge": "boundary", "on the edge": "boundary",
}
_VERDICT_RE = re.compile(r"[\s_.!]+")


def _want(name: str, kind: Kind | None = None) -> str:
    """How a field's cells are read: a step number, a region, text, a yes/no, a number."""
    if name in ("k", "region"):
        return name
    if kind is not None:
        for f in (*kind.step_fields, *kind.setup_fields, *kind.result_fields):
            if f.name == name and f.type in ("text", "bool"):
                return f.type
    return "number"


def _normal(value: Fraction) -> int | Fraction:
    return value.numerator if value.denominator == 1 else value


# ---------------------------------------------------------------------------
# Building rows, shared by the table and JSON readers


class _Reader:
    """What every reader shares: reading cells, assembling rows in next-point form,
    setup values, pixels, and the final `Answer`."""

    def __init__(self, source: str, problem: Problem) -> None:
        self.source = source
        self.problem = problem
        self.kind = problem.definition
        self.lookup = _lookup(self.kind)
        self.origin = None if self.kind.origin is None else tuple(
            self.kind.origin(problem.trace.params))
        self.sink = _Sink(source)
        self.flagged: dict[tuple[int, int], str] = {}  # cells a reader already found bad
        self.readings: dict[tuple[str, str], tuple[Any, tuple[Any, ...], str | None]] = {}
        self.rows: list[AnswerRow] = []
        self.held: tuple[dict[str, Cell | None], int | None,
                         tuple[Cell, Cell] | None] | None = None
        self.fields: set[str] = set()
        self.setup: dict[str, Cell] = {}
        self.setup_lines: dict[str, int | None] = {}
        self.pixels: list[tuple[int, int]] = []
        self.results: dict[str, Any] = {}      # result values other than pixels
        self.matrices: dict[int, tuple[tuple[Any, ...], ...]] = {}  # step -> its matrix
        self.layout: str | None = None
        self.last_region: int | None = None
        self.names = tuple(f.name for f in self.kind.step_fields)
        # result values a `name,value` line may give (crossings, inside, winding_number)
        self.result_names = {normalize_heading(h): f for f in self.kind.result_fields
                             for h in (f.name, f.heading, *f.aliases)
                             if f.type not in ("pixels", "points", "matrix")}

    # --- cells

    def cell(self, text: str, line: int | None, column: int | None, label: str,
             want: str) -> Cell:
        """A cell from its text; an unreadable one is an Issue and a Cell with ``error``."""
        if not text:
            return Cell(None, "", line, column)
        error = self.flagged.get((line or 0, column or 0)) if self.flagged else None
        if error is None and want == "text":
            return Cell(text.strip(), text, line, column)  # a name: kept as written
        if error is None:
            if want not in ("point", "region", "bool") and _INT_RE.fullmatch(text):
                value = int(text)  # most cells: a plain integer
                return Cell(value, text, line, column, parts=(value,))
            value, parts, error = self._reading(text, want)
            if error is None:
                return Cell(value, text, line, column, parts=parts)
        self.sink.issue(f"{label}: {error}", line, column)
        return Cell(None, text, line, column, error=error)

    def _reading(self, text: str, want: str) -> tuple[Any, tuple[Any, ...], str | None]:
        """(value, parts, error) of a cell's text read as ``want``; tables repeat their
        texts, so readings are cached."""
        key = (want, text)
        hit = self.readings.get(key)
        if hit is None:
            if want == "k" and text.lower() in _START_WORDS:
                hit = (0, (0,), None)
            elif want == "bool" and _VERDICT_RE.sub(" ", text).strip().lower() in _VERDICTS:
                value = _VERDICTS[_VERDICT_RE.sub(" ", text).strip().lower()]
                hit = (value, (value,), None)
            else:
                parsed = self._parsed(text)
                if isinstance(parsed, CellError):
                    hit = (None, (), parsed.message)
                else:
                    value = parsed.value
                    if want == "bool" and value in (0, 1) and not isinstance(value, bool):
                        value = bool(value)  # 1 / 0 for yes / no
                    hit = (value, parsed.parts, _problem_with(value, want))
            if len(self.readings) < _CACHE_LIMIT:
                self.readings[key] = hit
        return hit

    def _parsed(self, text: str) -> ParsedCell | CellError:
        try:
            return _parse(text)
        except CellError as err:
            return err

    def point(self, cell: Cell) -> tuple[Cell, Cell]:
        """A point cell as the two Cells of its coordinates."""
        if cell.value is None:
            blank = Cell(None, cell.text, cell.line, cell.column, error=cell.error)
            return blank, blank
        x, y = cell.value
        parts = [p if isinstance(p, tuple) and len(p) == 2 else None for p in cell.parts]
        return (
            Cell(x, cell.text, cell.line, cell.column,
                 parts=tuple(None if p is None else p[0] for p in parts)),
            Cell(y, cell.text, cell.line, cell.column,
                 parts=tuple(None if p is None else p[1] for p in parts)),
        )

    def at_origin(self, pair: tuple[Cell, Cell]) -> bool:
        return self.origin is not None and (pair[0].value, pair[1].value) == self.origin

    # --- rows

    def _layout(self, has_next: bool, has_current: bool) -> None:
        """The answer's layout is that of its first table with a point column."""
        if self.layout is None and (has_next or has_current):
            self.layout = "both" if has_next and has_current else (
                "next" if has_next else "current")

    def full(self) -> bool:
        return len(self.rows) + (self.held is not None) >= MAX_ANSWER_ROWS

    def add_row(self, cells: dict[str, Cell | None], line: int | None,
                current: tuple[Cell, Cell] | None, shift: bool) -> None:
        """Add a row in next-point form, its cells in the kind's field order. A row of
        current points (``shift``) holds None for its pixel until the next row, whose
        current point is that pixel, arrives."""
        if self.held is not None:
            self._flush(current)
        if shift:
            self.held = (cells, line, current)
        else:
            self._append(cells, line, current)

    def _flush(self, pixel: tuple[Cell, Cell] | None) -> None:
        assert self.held is not None
        cells, line, current = self.held
        self.held = None
        a, b = self.kind.point
        if pixel is not None:
            cells[a], cells[b] = pixel
        else:  # the last row of current points: it has no pixel
            cells.pop(a, None)
            cells.pop(b, None)
        self._append(cells, line, current)

    def _append(self, cells: dict[str, Cell | None], line: int | None,
                current: tuple[Cell, Cell] | None) -> None:
        region = cells.get("region")
        if region is not None:
            self.last_region = region.value
        self.rows.append(AnswerRow(cells, line, current))  # type: ignore[arg-type]

    def ordered(self, values: dict[str, Cell], shift: bool) -> dict[str, Cell | None]:
        """``values`` in the kind's field order; a shifted row's pixel is left None."""
        a, b = self.kind.point
        if shift:
            return {n: None if n in (a, b) else values[n] for n in self.names
                    if n in values or n in (a, b)}
        return {n: values[n] for n in self.names if n in values}

    # --- setup and result

    def add_setup(self, name: str, cell: Cell, where: str, line: int | None) -> None:
        if name in self.setup:
            first = self.setup_lines[name]
            at = f" (line {first})" if first is not None else ""
            self.sink.warn(f"{where}: {name} is given again; the first value{at} is used")
            return
        self.setup[name] = cell
        self.setup_lines[name] = line

    def add_pixel(self, value: Any, text: str, label: str, line: int | None,
                  column: int | None) -> None:
        if not isinstance(value, tuple) or len(value) != 2:
            self.sink.issue(f"{label}: expected a point (x, y), not {_show(text)}", line, column)
            return
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            self.sink.issue(f"{label}: {format_value(value)} is not a pixel: its coordinates "
                            "must be whole numbers", line, column)
            return
        self.pixels.append(value)

    def _with_matrices(self, rows: list[AnswerRow]) -> list[AnswerRow]:
        """Each step's matrix (a `matrices` entry or a `matrix N` table) on the first row
        of that step, where the kind has a ``matrix`` field."""
        if not self.matrices or "matrix" not in self.names:
            return rows
        out, seen = [], set()
        for row in rows:
            step = row.value("step")
            if step in self.matrices and step not in seen:
                seen.add(step)
                cells = dict(row.cells)
                matrix = self.matrices[step]
                cells["matrix"] = Cell(matrix, "", row.line)
                row = AnswerRow(cells, row.line, row.current)
            out.append(row)
        for step in sorted(set(self.matrices) - seen):
            self.sink.warn(f"the matrix of step {step} has no rows of that step; ignored")
        self.fields.add("matrix")
        return out

    def add_result(self, name: str, value: Any, where: str) -> None:
        if name in self.results:
            self.sink.warn(f"{where}: {name} is given twice; the first is kept")
            return
        self.results[name] = value

    def answer(self, problem_id: str | None = None) -> Answer:
        if self.held is not None:
            self._flush(None)
        rows = self._with_matrices(self.rows)
        fields = tuple(f.name for f in self.kind.step_fields if f.name in self.fields)
        result = {"pixels": tuple(self.pixels)} if self.pixels else {}
        result.update(self.results)
        return Answer(
            source=self.source,
            rows=tuple(rows),
            setup=dict(self.setup),
            result=result,
            fields=fields,
            problem=problem_id,
            layout=self.layout or "next",
            issues=self.sink.all_issues(),
            warnings=self.sink.all_warnings(),
        )


def _assign_places(places: list[str], next_fields: bool, has_origin: bool) -> list[str]:
    """What each point column of a table is: ``next``, ``current``, ``origin`` (a lone
    ``(x, y)`` column, decided by its first row) or ``extra`` (a repeat, ignored).

    >>> _assign_places(["ambiguous", "next"], False, True)
    ['current', 'next']
    >>> _assign_places(["ambiguous"], False, True), _assign_places(["current"], False, False)
    (['origin'], ['next'])
    """
    if not has_origin:  # DDA: a point column is the plotted pixel, whatever its heading
        return ["extra" if next_fields or i else "next" for i in range(len(places))]
    if places == ["ambiguous"] and not next_fields:
        return ["origin"]
    have = {"next": next_fields or "next" in places, "current": "current" in places}
    taken = {"next": next_fields, "current": False}
    out: list[str] = []
    for place in places:
        if place == "ambiguous":
            # A plain (x, y) is whichever point the table lacks; of two plain ones, the
            # first is the current point and the second the next.
            place = ("current" if not have["current"] else
                     "next" if not have["next"] else "extra")
            if place != "extra":
                have[place] = True
        if place != "extra":
            if taken[place]:
                place = "extra"
            else:
                taken[place] = True
        out.append(place)
    return out


# ---------------------------------------------------------------------------
# Tables (CSV and XLSX)

#: a step-table column whose cells list points plotted at that step (a circle's 8
#: symmetric points): together they are the answer's result
_RESULT_COLUMN_WORDS = ("symmetricpoints", "symmetricpixels", "±x,±y", "plottedpoints",
                        "pointsplotted")
_PIXEL_HEADINGS = frozenset({"pixels", "points", "result", "results", "plottedpixels",
                             "plottedpoints", "allpoints", "allpixels", "symmetricpoints"})
_AXIS_HEADINGS = frozenset({"x", "y", "x,y"})
_INLINE_PIXELS_RE = re.compile(
    r"[\s*_]*(?:points|pixels|plotted\s*pixels|all\s*points|result|symmetric\s*points)"
    r"[\s*_]*:[\s*_]*(.*)", re.I | re.S)
_REGION_TITLE_RE = re.compile(r"\bregion\s*[-:#]?\s*(1|2|ii|i|one|two)\b", re.I)
_REGION_WORDS = {"1": 1, "i": 1, "one": 1, "2": 2, "ii": 2, "two": 2}
_POINT_TEXT_RE = re.compile(r"[(\[][^()\[\]]*[)\]]")
_LEFTOVER_RE = re.compile(r"(?:[\s,;]|and)*", re.I)
_LETTER_RE = re.compile(r"[^\W\d_]")


@dataclass
class _Table:
    """One step table: what each position of its rows holds."""

    line: int
    width: int
    columns: list[int]                              # each heading's column
    specs: list[tuple[str, Any] | None]             # per position: what its cells hold
    region: int | None = None
    inferred: bool = False                          # region from table order only
    has_region_column: bool = False
    shift: bool = False
    undecided: bool = False                         # a lone (x, y): decided by row 1
    last_k: int | None = None
    plan: list[tuple[int, str, Any, str, str]] | None = None  # (position, role, what, label, want)
    split: tuple[int, int] | None = None            # positions of separate x, y columns
    order: tuple[str, ...] = ()                     # a row's fields, in the kind's order

    def make_plan(self, point: tuple[str, str], names: tuple[str, ...], regions: bool,
                  kind: Kind | None = None) -> None:
        """What to read from each position of a data row, worked out once per table."""
        plan = []
        for i, spec in enumerate(self.specs):
            if spec is None:
                continue
            role, what = spec
            if role == "field":
                plan.append((i, role, what, what, _want(what, kind)))
            elif role == "point":
                plan.append((i, role, what, f"{point[0]}, {point[1]}", "point"))
            elif role == "result":
                plan.append((i, role, what, "pixels", "points"))
            else:
                plan.append((i, role, what, point[what], "number"))
        self.plan = plan
        present = {what for _, role, what, _, _ in plan if role == "field"}
        if any(role in ("point", "axis") for _, role, _, _, _ in plan):
            present.update(point)
        if regions:
            present.add("region")
        self.order = tuple(n for n in names if n in present)
        positions = {spec[1]: i for i, spec in enumerate(self.specs)
                     if spec is not None and spec[0] == "field" and spec[1] in point}
        self.split = (positions[point[0]], positions[point[1]]) if len(positions) == 2 else None


class _TableReader(_Reader):
    """Reads rows of (line, [(column, text)]) into an answer, one row at a time."""

    def __init__(self, source: str, problem: Problem) -> None:
        super().__init__(source, problem)
        self.state = "outside"
        self.table: _Table | None = None
        self.heading_line: int | None = None
        self.pending_region: int | None = None
        self.matches: dict[str, HeadingMatch] = {}
        self.last_line = 0
        self.resumable = False  # the last row read was a table's data row
        self.wants_matrices = "matrix" in self.names or any(
            f.type == "matrix" for f in self.kind.result_fields)
        self.matrix_target: int | str = 0
        self.matrix_rows: list[tuple[Any, ...]] = []
        self.matrix_line = 0

    def match(self, text: str) -> HeadingMatch:
        hit = self.matches.get(text)
        if hit is None:
            hit = match_heading(text, self.kind)
            if len(self.matches) < _CACHE_LIMIT:
                self.matches[text] = hit
        return hit

    # --- the loop

    def read(self, rows: Iterable[Row]) -> Answer:
        for line, cells in rows:
            if not self.feed(line, cells):
                break
        return self.finish()

    def feed(self, line: int, cells: list[tuple[int, str]]) -> bool:
        """Read one row; False once the row limit is reached (stop reading)."""
        nonblank = [(col, text) for col, text in cells if text]
        if not nonblank:
            if self.state == "matrix":
                self.end_matrix()
            if self.state != "outside":
                self.state = "outside"
            return True
        wordy = False
        for _, text in nonblank:
            if _LETTER_RE.search(text):
                wordy = True
                break
        if self.state == "table":
            if wordy and self.special(line, cells, nonblank, in_table=True):
                return True
            return self.data_row(line, cells, nonblank)
        if self.state == "matrix":
            if not wordy or all(self._reads_as_value(t) for _, t in nonblank):
                self.matrix_row(line, nonblank)
                return True
            self.end_matrix()
        if self.state == "pixels":
            if wordy and all(normalize_heading(t) in _AXIS_HEADINGS for _, t in nonblank):
                return True  # the x, y headings of a pixels table
            if not _LETTER_RE.match(nonblank[0][1]):
                self.pixel_row(line, nonblank)
                return True
            self.state = "outside"  # a word: the pixels are over
        if wordy and self.special(line, cells, nonblank, in_table=False):
            return True
        if self.setup_row(line, nonblank):
            self.resumable = False
            return True
        if self.resumable and self.table is not None:
            # A blank line inside a table (copied tables often have them): the table goes on.
            self.resume()
            return self.data_row(line, cells, nonblank)
        self.resumable = False
        self.sink.warn(f"line {line} ignored: {_show(', '.join(t for _, t in nonblank))}")
        return True

    def resume(self) -> None:
        table = self.table
        assert table is not None
        if self.pending_region is not None and self.lookup.regions \
                and not table.has_region_column:
            table.region, table.inferred = self.pending_region, False
        self.pending_region = None
        self.state = "table"

    def special(self, line: int, cells: list[tuple[int, str]], nonblank: list[tuple[int, str]],
                in_table: bool) -> bool:
        """A row that is not data: inline pixels, a pixels heading, a step-table heading
        or a title. Reads it and says True; else False."""
        first_col, first = nonblank[0]
        target = _matrix_title(first) if len(nonblank) == 1 and self.wants_matrices else None
        if target is not None:
            if self.state == "matrix":
                self.end_matrix()
            self.state, self.resumable = "matrix", False
            self.matrix_target, self.matrix_rows, self.matrix_line = target, [], line
            return True
        inline = _INLINE_PIXELS_RE.fullmatch(first)
        if inline and (inline.group(1).strip() or len(nonblank) > 1):
            self.state, self.resumable = "outside", False
            texts = [(first_col, inline.group(1).strip())] + nonblank[1:]
            self.pixel_row(line, [(c, t) for c, t in texts if t])
            return True
        if normalize_heading(first) in _PIXEL_HEADINGS and all(
                normalize_heading(t) in _AXIS_HEADINGS for _, t in nonblank[1:]):
            self.state, self.resumable = "pixels", False
            return True
        # Only a cell with a letter and no '=' can be a heading: worked cells are not.
        matches = [self.match(text) if _LETTER_RE.search(text) and "=" not in text else None
                   for _, text in cells]
        # A data row that happens to hold the words "x" and "y" is still data.
        values = sum(1 for _, text in nonblank if self._reads_as_value(text))
        heads = sum(1 for m in matches if m is not None and m.role in ("field", "point"))
        if _is_heading(matches) and values < heads:
            self.start_table(line, cells)
            return True
        if len(nonblank) == 1 and not self._reads_as_value(first):
            region = _REGION_TITLE_RE.search(first) if self.lookup.regions else None
            if region is None:
                if in_table:
                    self.sink.warn(f"line {line} ignored: {_show(first)}")
                    return True
                return False  # outside a table: perhaps a setup line `dx: 4`
            number = _REGION_WORDS[region.group(1).lower()]
            # For the rows that follow, in this table or the next one.
            self.pending_region = number
            if in_table and self.table is not None and not self.table.has_region_column:
                self.table.region, self.table.inferred = number, False
            return True
        return False

    def _reads_as_value(self, text: str) -> bool:
        return not isinstance(self._parsed(text), CellError)

    # --- setup lines

    def setup_row(self, line: int, nonblank: list[tuple[int, str]]) -> bool:
        """``name,value`` or a single cell ``name = value``; True when it is one."""
        column, first = nonblank[0]
        result = self.result_names.get(normalize_heading(first.rstrip("=: ")))
        if result is not None and len(nonblank) >= 2:
            col, text = nonblank[1]
            cell = self.cell(text, line, col, result.name, _want(result.name, self.kind))
            if cell.value is not None:
                self.add_result(result.name, cell.value, f"line {line}")
            return True
        name = self.lookup.setup.get(normalize_heading(first.rstrip("=: ")))
        if len(nonblank) >= 2 or name is not None:
            if name is None:
                return False
            if len(nonblank) == 1:
                return True  # `p0,` with no value: a blank template
            column, text = nonblank[1]
            where = f"line {line}"
        else:
            m = re.match(r"([^=:]*)([=:])(.*)", first, re.S)
            if m is None:
                return False
            name = self.lookup.setup.get(normalize_heading(m.group(1)))
            if name is None:
                return False
            # `p0 = 1 - 10 = -9` is a worked cell: its value is its last part.
            text = first if m.group(2) == "=" else m.group(3).strip()
            where = f"line {line}"
        cell = self.cell(text, line, column, name, "number")
        if cell.value is not None or cell.error is not None:
            self.add_setup(name, cell, where, line)
        return True

    # --- step tables

    def start_table(self, line: int, cells: list[tuple[int, str]]) -> None:
        kind = self.kind
        specs: list[tuple[str, Any] | None] = [None] * len(cells)
        seen: dict[str, int] = {}
        places: list[str] = []
        point_positions: list[int] = []
        axes: dict[int, int] = {}
        hint = None
        for i, (col, text) in enumerate(cells):
            m = self.match(text) if text else None
            if m is None or m.role in ("blank", "ignored"):
                continue
            if m.role == "unknown":
                self.sink.warn(f"column {col} {text!r} is not part of a {kind.name} table; "
                               "ignored")
            elif m.role == "result":
                specs[i] = ("result", None)
            elif m.role == "field":
                name = m.fields[0]
                if name in seen:
                    self._repeat(col, text, name)
                    continue
                seen[name] = i
                specs[i] = ("field", name)
                hint = hint or m.region
            elif m.axis is not None:
                if m.axis in axes.values():
                    self._repeat(col, text, m.fields[0])
                    continue
                axes[i] = m.axis
            else:
                places.append(m.place or "ambiguous")
                point_positions.append(i)
        next_fields = all(name in seen for name in kind.point)
        if len(axes) == 2:  # x_k and y_k in two columns: one more current point
            places.append("current")
        else:
            for i in axes:
                self.sink.warn(f"column {cells[i][0]} {cells[i][1]!r}: the other coordinate "
                               "of the current point has no column; ignored")
        assigned = _assign_places(places, next_fields, kind.origin is not None)
        if len(axes) == 2:
            if assigned.pop() == "extra":
                for i in axes:
                    self._repeat(cells[i][0], cells[i][1], "the current point")
            else:
                for i, axis in axes.items():
                    specs[i] = ("axis", axis)
        for i, place in zip(point_positions, assigned):
            if place == "extra":
                self._repeat(cells[i][0], cells[i][1], ", ".join(kind.point))
            else:
                specs[i] = ("point", place)
        kinds_of = {spec for spec in specs if spec is not None}
        has_next = next_fields or ("point", "next") in kinds_of
        has_current = ("point", "current") in kinds_of or ("axis", 0) in kinds_of
        width = max(i + 1 for i, (_, text) in enumerate(cells) if text)
        table = _Table(line, width, [c for c, _ in cells], specs)
        table.make_plan(kind.point, self.names, self.lookup.regions, kind)
        table.undecided = ("point", "origin") in kinds_of
        table.shift = has_current and not has_next
        if not table.undecided:
            self._layout(has_next, has_current)
        self.fields.update(name for name in seen if name != "region")
        if has_next or has_current or table.undecided:
            self.fields.update(kind.point)
        self._table_region(table, "region" in seen, hint)
        self.table = table
        self.state = "table"
        self.resumable = False
        if self.heading_line is None:
            self.heading_line = line

    def _repeat(self, column: int, text: str, what: str) -> None:
        self.sink.warn(f"column {column} {text!r} repeats {what}; ignored")

    def _table_region(self, table: _Table, column: bool, hint: int | None) -> None:
        """The region of a table's rows (midpoint_ellipse), by the rules of SPEC.md."""
        if not self.lookup.regions:
            return
        table.has_region_column = column
        if column:
            self.fields.add("region")
        if self.pending_region is not None:
            table.region = self.pending_region
        elif hint is not None:
            table.region = hint
        else:
            table.region = 1 if self.last_region is None else min(2, self.last_region + 1)
            table.inferred = table.region == 1
        self.pending_region = None

    def data_row(self, line: int, cells: list[tuple[int, str]],
                 nonblank: list[tuple[int, str]]) -> bool:
        table = self.table
        assert table is not None
        if self.full():
            self.sink.issue(f"rows after line {self.last_line} are not read "
                            f"(at most {MAX_ANSWER_ROWS:,} rows)", line)
            return False
        self.last_line = line
        self.resumable = True
        self.pending_region = None
        last = len(cells) - 1
        while not cells[last][1]:
            last -= 1
        if last >= table.width:
            self.sink.issue(f"line {line} has {last + 1} cells, the headings have {table.width}; "
                            f"cells after column {table.width} are ignored", line,
                            cells[table.width][0])
        a, b = self.kind.point
        values: dict[str, Cell | None] = dict.fromkeys(table.order)  # filled in place
        pairs: dict[str, tuple[Cell, Cell]] = {}
        axes: list[Cell | None] = [None, None]
        region: Cell | None = None
        split = self._split_point(table, line, cells) if table.split else None
        n = len(cells)
        assert table.plan is not None
        for i, role, what, label, want in table.plan:
            column, text = cells[i] if i < n else (table.columns[i], "")
            if role == "field":
                if what == "region":
                    region = self.cell(text, line, column, label, want)
                elif split is None or what not in (a, b):
                    values[what] = self.cell(text, line, column, label, want)
            elif role == "point":
                if what not in pairs:
                    pairs[what] = self.point(self.cell(text, line, column, label, want))
            elif role == "result":
                if text:
                    self.pixel_row(line, [(column, text)])
            else:
                axes[what] = self.cell(text, line, column, label, want)
        if split is not None:
            values[a], values[b] = split
        if axes[0] is not None and axes[1] is not None:
            pairs["current"] = (axes[0], axes[1])
        if "origin" in pairs:
            self._decide(table, pairs["origin"])
            pairs["current" if table.shift else "next"] = pairs.pop("origin")
        if "next" in pairs:
            values[a], values[b] = pairs["next"]
        self._region(table, values, region, line)
        self.add_row(values, line, pairs.get("current"), table.shift)
        return True

    def _split_point(self, table: _Table, line: int, cells: list[tuple[int, str]]
                     ) -> tuple[Cell, Cell] | None:
        """``round(x),round(y)`` split by the delimiter over two headings while the rows
        hold one unquoted point: the point in the x column, nothing in the y column."""
        assert table.split is not None
        a, b = self.kind.point
        i, j = table.split
        text = cells[i][1] if i < len(cells) else ""
        other = cells[j][1] if j < len(cells) else ""
        if not text.startswith(("(", "[")) or other:
            return None
        parsed = self._parsed(text)
        if isinstance(parsed, CellError) or not isinstance(parsed.value, tuple):
            return None
        return self.point(self.cell(text, line, cells[i][0], f"{a}, {b}", "point"))

    def _decide(self, table: _Table, pair: tuple[Cell, Cell]) -> None:
        """A lone (x, y) column, at its first row: current points when that row is the
        start point, else each row's pixel."""
        # A row of the previous table still waiting for its pixel: that table was of
        # current points, and so is this one (the ellipse's region 2 goes on from region 1).
        place = "current" if self.at_origin(pair) or self.held is not None else "next"
        table.shift = place == "current"
        table.undecided = False
        self._layout(place == "next", place == "current")
        table.specs = [("point", place) if spec == ("point", "origin") else spec
                       for spec in table.specs]
        table.make_plan(self.kind.point, self.names, self.lookup.regions, self.kind)

    def _region(self, table: _Table, values: dict[str, Cell | None], region: Cell | None,
                line: int) -> None:
        if not self.lookup.regions:
            return
        k = values.get("k")
        k_value = k.value if k is not None and isinstance(k.value, int) else None
        if region is not None and region.value is not None:
            table.region = region.value
        else:
            if (table.inferred and table.region == 1 and k_value is not None
                    and table.last_k is not None and k_value < table.last_k):
                table.region = 2  # k restarts: region 2 begins
            region = Cell(table.region, "", line) if region is None or region.error is None \
                else region
        if k_value is not None:
            table.last_k = k_value
        values["region"] = region

    # --- matrices: a title row `matrix 1` (or `M2`, `composite`), then rows of numbers

    def matrix_row(self, line: int, nonblank: list[tuple[int, str]]) -> None:
        row = []
        for column, text in nonblank:
            cell = self.cell(text, line, column, "matrix", "number")
            row.append(cell.value)
        self.matrix_rows.append(tuple(row))

    def end_matrix(self) -> None:
        self.state = "outside"
        rows = tuple(self.matrix_rows)
        if not rows:
            return
        if len({len(r) for r in rows}) != 1:
            self.sink.issue(f"the matrix under line {self.matrix_line} has rows of different "
                            "lengths", self.matrix_line)
            return
        if self.matrix_target == "composite":
            self.add_result("composite", rows, f"line {self.matrix_line}")
        else:
            self.matrices.setdefault(self.matrix_target, rows)

    # --- pixels

    def pixel_row(self, line: int, nonblank: list[tuple[int, str]]) -> None:
        if any("(" in text or "[" in text for _, text in nonblank):
            for column, text in nonblank:
                found = _POINT_TEXT_RE.findall(text)
                leftover = _POINT_TEXT_RE.sub(" ", text)
                if not _LEFTOVER_RE.fullmatch(leftover):
                    self.sink.issue(f"pixels: cannot read {_show(leftover.strip(' ,;'))} in "
                                    f"{_show(text)}", line, column)
                for point_text in found:
                    self._pixel(point_text, line, column)
        elif len(nonblank) == 2:
            (column, x_text), (_, y_text) = nonblank
            x = self.cell(x_text, line, column, "pixels", "number")
            y = self.cell(y_text, line, nonblank[1][0], "pixels", "number")
            if x.error is None and y.error is None:
                self.add_pixel((x.value, y.value), f"{x_text}, {y_text}", "pixels", line, column)
        else:
            text = ", ".join(t for _, t in nonblank)
            self.sink.issue(f"pixels: expected a point (x, y), not {_show(text)}", line,
                            nonblank[0][0])

    def _pixel(self, text: str, line: int, column: int) -> None:
        parsed = self._parsed(text)
        if isinstance(parsed, CellError):
            self.sink.issue(f"pixels: {parsed.message} in {_show(text)}", line, column)
            return
        self.add_pixel(parsed.value, text, "pixels", line, column)

    # --- the end

    def finish(self) -> Answer:
        if self.state == "matrix":
            self.end_matrix()
        names = ", ".join(f.name for f in self.kind.step_fields)
        if self.heading_line is None:
            if not self.setup and not self.pixels and not self.results:
                raise AnswerError(f"no step table found: no row of headings such as {names} "
                                  f"(the fields of a {self.kind.name} table)", source=self.source)
            self.sink.warn("no step table found; only the setup values and pixels are read")
        elif not self.rows and self.held is None and not self.setup and not self.pixels \
                and not self.results:
            raise AnswerError("the table has headings but no rows", source=self.source,
                              line=self.heading_line)
        return self.answer()


_MATRIX_TITLE_RE = re.compile(
    r"(?:(?:step|operation)\s*(\d+)\s*(?:matrix|m)|(?:matrix|m)\s*[_(]?\s*(\d+)\s*\)?"
    r"|(composite)(?:\s*matrix)?)\s*:?", re.I)


def _matrix_title(text: str) -> int | str | None:
    """The step a matrix title names (`matrix 1`, `M2`, `step 3 matrix`), "composite",
    or None."""
    m = _MATRIX_TITLE_RE.fullmatch(text.strip())
    if m is None:
        return None
    if m.group(3):
        return "composite"
    return int(m.group(1) or m.group(2))


def _is_heading(matches: list[HeadingMatch | None]) -> bool:
    """At least two step fields, or a point column (a table of points alone)."""
    found = [m for m in matches if m is not None and m.role in ("field", "point")]
    return len(found) >= 2 or any(m.role == "point" and m.axis is None for m in found)


# ---------------------------------------------------------------------------
# CSV


def _read_csv(data: bytes, encoding: str, source: str, problem: Problem) -> Answer:
    picture = _grid_picture(data, encoding, source, problem)
    if picture is not None:
        return picture
    reader = _TableReader(source, problem)
    delimiter = _sniff_delimiter(data, encoding, reader)
    rows = _csv_rows(_text_stream(data, encoding), delimiter, reader.sink)
    try:
        return reader.read(rows)
    except UnicodeDecodeError:  # checked before reading; a safety net
        raise AnswerError("cannot be decoded", source=source) from None


def _grid_picture(data: bytes, encoding: str, source: str, problem: Problem) -> Answer | None:
    """A fill answered as the final grid, drawn with the fill character."""
    grid = problem.given.get("grid")
    if not isinstance(grid, list) or len(data) > 1 << 20:
        return None
    from grader.grid_picture import read_grid_picture

    lines = data.decode(encoding, errors="replace").splitlines()
    fill = problem.given.get("fill", "*")
    found = read_grid_picture(lines, grid=grid, fill=fill)
    if found is None:
        return None
    pixels, warnings = found
    return Answer(source, (), result={"pixels": tuple(pixels)}, layout="picture",
                  warnings=tuple(warnings))


def _csv_rows(stream: io.TextIOBase, delimiter: str, sink: _Sink) -> Iterator[Row]:
    """Rows with the physical line each starts on, cells stripped, and points typed
    without quotes (``0,6,(21, 11)``) joined back together."""
    reader = csv.reader(stream, delimiter=delimiter)
    start = 1
    while True:
        try:
            raw = next(reader)
        except StopIteration:
            return
        except csv.Error as err:
            sink.issue(f"cannot be read as CSV: {err}", start)
            if reader.line_num + 1 <= start:
                return
            start = reader.line_num + 1
            continue
        line, start = start, reader.line_num + 1
        if delimiter == ",":
            joined = "".join(raw)
            if "(" in joined or "[" in joined:
                yield line, [(column, text.strip())
                             for column, text in _rejoin(list(enumerate(raw, 1)), delimiter)]
                continue
        yield line, [(column, text.strip()) for column, text in enumerate(raw, 1)]


def _depth(text: str) -> int:
    return text.count("(") + text.count("[") - text.count(")") - text.count("]")


def _rejoin(cells: list[tuple[int, str]], delimiter: str) -> list[tuple[int, str]]:
    """Join consecutive cells while their brackets are open: ``(21``, `` 11)`` is the one
    cell ``(21, 11)`` at the first one's column. An unclosed bracket joins nothing.

    >>> _rejoin([(1, "0"), (2, "(21"), (3, " 11)"), (4, "x")], ",")
    [(1, '0'), (2, '(21, 11)'), (4, 'x')]
    """
    out: list[tuple[int, str]] = []
    i = 0
    while i < len(cells):
        column, text = cells[i]
        depth = _depth(text)
        j = i
        while depth > 0 and j + 1 < len(cells):
            j += 1
            depth += _depth(cells[j][1])
        if j > i and depth <= 0:
            out.append((column, delimiter.join(t for _, t in cells[i:j + 1])))
            i = j + 1
        else:
            out.append((column, text))
            i += 1
    return out


def _sniff_delimiter(data: bytes, encoding: str, reader: _TableReader) -> str:
    """The delimiter under which a heading row matches the most headings (then: the most
    consistent cell counts; then: the comma)."""
    lines: list[str] = []
    size = 0
    for text in _text_stream(data, encoding):
        if text.strip():
            lines.append(text)
            size += len(text)
            if len(lines) >= _SNIFF_LINES or size >= _SNIFF_CHARS:
                break
    sample = "".join(lines)
    present = [d for d in _DELIMITERS if d in sample]
    if len(present) <= 1:  # nothing to choose between: skip the trial reads
        return present[0] if present else ","
    best: tuple[int, int, int] | None = None
    chosen = ","
    for rank, delimiter in enumerate(_DELIMITERS):
        if delimiter not in present:
            continue
        rows = [cells for _, cells in _csv_rows(io.StringIO("".join(lines)), delimiter,
                                                _Sink(reader.source))]
        score = 0
        for cells in rows:
            matches = [reader.match(text) if text else None for _, text in cells]
            found = sum(1 for m in matches if m is not None and m.role in ("field", "point"))
            if _is_heading(matches):
                score = max(score, found)
        counts = [len(c) for c in rows if len(c) > 1]
        consistency = max((counts.count(n) for n in set(counts)), default=0)
        key = (score, consistency, -rank)
        if best is None or key > best:
            best, chosen = key, delimiter
    return chosen


# ---------------------------------------------------------------------------
# XLSX


def _read_xlsx(data: bytes, source: str, problem: Problem) -> Answer:
    _check_zip(data, source)
    reader = _TableReader(source, problem)
    try:
        import openpyxl  # heavy: imported only for workbooks

        values_book = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=True)
        formula_book = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=False)
    except Exception as exc:  # openpyxl raises many kinds of error for a damaged file
        raise AnswerError(f"not a readable Excel workbook ({_reason(exc)})",
                          source=source) from None
    try:
        if not values_book.worksheets:
            raise AnswerError("the workbook has no worksheet", source=source)
        return reader.read(_xlsx_rows(values_book.worksheets[0],
                                      formula_book.worksheets[0], reader, source))
    finally:
        values_book.close()
        formula_book.close()


def _reason(exc: Exception) -> str:
    text = str(exc).strip() or type(exc).__name__
    return text if len(text) <= 120 else text[:119] + "…"


def _check_zip(data: bytes, source: str) -> None:
    """Refuse what is not a workbook, and a workbook that unpacks to far more than it
    holds (a zip bomb), before openpyxl reads any of it."""
    if not data.startswith(_ZIP_MAGIC):
        raise AnswerError("not an Excel workbook (it is not a zip file); a CSV file should be "
                          "named .csv", source=source)
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            entries = archive.infolist()
    except (zipfile.BadZipFile, zipfile.LargeZipFile, OSError, ValueError, EOFError) as exc:
        raise AnswerError(f"not an Excel workbook (a damaged zip file: {_reason(exc)})",
                          source=source) from None
    unpacked = sum(e.file_size for e in entries)
    packed = sum(e.compress_size for e in entries)
    if unpacked > MAX_XLSX_UNPACKED:
        raise AnswerError(f"refused: the workbook would unpack to {unpacked / 2**20:,.0f} MiB "
                          f"(at most {MAX_XLSX_UNPACKED / 2**20:,.0f} MiB); it looks like a "
                          "zip bomb", source=source)
    if unpacked > XLSX_RATIO_FLOOR and unpacked > MAX_XLSX_RATIO * max(packed, 1):
        raise AnswerError(f"refused: the workbook would unpack to {unpacked // max(packed, 1):,} "
                          f"times its size (at most {MAX_XLSX_RATIO}); it looks like a zip bomb",
                          source=source)
    if not any(e.filename == "xl/workbook.xml" for e in entries):
        raise AnswerError("not an Excel workbook (a zip file without xl/workbook.xml)",
                          source=source)


def _xlsx_rows(values: Any, formulas: Any, reader: _TableReader, source: str) -> Iterator[Row]:
    """The first worksheet's rows as texts; a formula without a saved value is flagged."""
    values.reset_dimensions()  # a wrong <dimension> tag would cut rows off
    formulas.reset_dimensions()
    pairs = zip(values.iter_rows(min_row=1, values_only=True),
                formulas.iter_rows(min_row=1, values_only=True))
    line = 0
    while True:
        try:
            row_values, row_formulas = next(pairs)
        except StopIteration:
            return
        except Exception as exc:  # a damaged worksheet, found while streaming it
            raise AnswerError(f"the worksheet is damaged after row {line} ({_reason(exc)})",
                              source=source) from None
        line += 1
        cells: list[tuple[int, str]] = []
        for column, value in enumerate(row_values, 1):
            if value is None:
                formula = row_formulas[column - 1] if column <= len(row_formulas) else None
                if isinstance(formula, str) and formula.startswith("="):
                    reader.flagged[(line, column)] = ("formula with no saved value; type the "
                                                      "value")
                    cells.append((column, formula))
                    continue
            cells.append((column, _xlsx_text(value)))
        yield line, cells


def _xlsx_text(value: Any) -> str:
    """A spreadsheet value as the text a student would have typed."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else str(value)
    return str(value).strip()


# ---------------------------------------------------------------------------
# JSON


class _JsonNumber(str):
    """The text of a JSON number literal, read exactly by the cell grammar."""


def _json_int(text: str) -> Any:
    # A huge literal goes to the cell grammar, which refuses it with a reason.
    return int(text) if len(text) <= 40 else _JsonNumber(text)


def _read_json(data: bytes, encoding: str, source: str, problem: Problem) -> Answer:
    text = data.decode(encoding)
    try:
        doc = json.loads(text, parse_int=_json_int, parse_float=_JsonNumber,
                         parse_constant=_JsonNumber)
    except json.JSONDecodeError as err:
        raise AnswerError(f"invalid JSON: {err.msg}", source=source, line=err.lineno,
                          column=err.colno) from None
    except RecursionError:
        raise AnswerError("the JSON is nested too deeply", source=source) from None
    return answer_from_document(doc, source=source, problem=problem)


_JSON_KEYS = ("problem", "kind", "setup", "steps", "matrices", "result", "title", "student")
_KEY_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _json_type(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float, Fraction, _JsonNumber)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "an object"
    return type(value).__name__


def _path(base: str, key: Any) -> str:
    if isinstance(key, int):
        return f"{base}[{key}]"
    key = str(key)
    step = f".{key}" if _KEY_RE.fullmatch(key) else f"[{json.dumps(key, ensure_ascii=False)}]"
    return f"{base}{step}" if base else key


class _JsonReader(_Reader):
    """Reads the JSON answer of SPEC.md (and what `grader solve --format json` prints)."""

    def read(self, doc: Mapping[str, Any]) -> Answer:
        problem_id = doc.get("problem")
        if problem_id is not None and (not isinstance(problem_id, str)
                                       or isinstance(problem_id, _JsonNumber)):
            self.sink.issue(f"problem: must be a string, not {_json_type(problem_id)}")
            problem_id = None
        for key in doc:
            if key not in _JSON_KEYS:
                self.sink.warn(f"key {key!r} is not part of an answer file; ignored")
        self.read_setup(doc.get("setup"))
        steps = doc.get("steps")
        if steps is None:
            self.sink.issue("steps: missing; expected a list of steps")
        elif not isinstance(steps, list):
            self.sink.issue(f"steps: must be a list of steps, not {_json_type(steps)}")
        else:
            self.read_steps(steps)
        self.read_matrices(doc.get("matrices"))
        self.read_result(doc.get("result"))
        if not self.rows and self.held is None and not self.setup and not self.pixels \
                and not self.results:
            raise AnswerError("the answer has no steps, setup values or pixels",
                              source=self.source)
        return self.answer(problem_id)

    # --- values

    def value(self, value: Any, label: str, want: str) -> Cell:
        if value is None:
            return Cell(None)
        if isinstance(value, str):
            return self.cell(value.strip(), None, None, label, want)
        if want == "point" and isinstance(value, (list, tuple)):
            if len(value) != 2:
                return self._bad(label, f"expected a point [x, y], not a list of {len(value)}")
            x = self.value(value[0], f"{label}[0]", "number")
            y = self.value(value[1], f"{label}[1]", "number")
            if x.error or y.error:
                return Cell(None, error=x.error or y.error)
            if x.value is None or y.value is None:
                return Cell(None)
            point = (x.value, y.value)
            return Cell(point, format_value(point), parts=(point,))
        if isinstance(value, bool) or isinstance(value, int):
            number: Any = value
        elif isinstance(value, Fraction):
            number = _normal(value)
        elif isinstance(value, float):
            if not math.isfinite(value):
                return self._bad(label, f"{value} is not a number")
            number = _normal(Fraction(repr(value)))  # the shortest decimal, exactly
        else:
            return self._bad(label, f"expected {'a point' if want == 'point' else 'a number'}, "
                                    f"not {_json_type(value)}")
        error = _problem_with(number, want)
        if error:
            return self._bad(label, error)
        return Cell(number, format_value(number), parts=(number,))

    def _bad(self, label: str, error: str) -> Cell:
        self.sink.issue(f"{label}: {error}")
        return Cell(None, error=error)

    # --- parts

    def read_setup(self, setup: Any) -> None:
        if setup is None:
            return
        if not isinstance(setup, dict):
            self.sink.issue(f"setup: must be an object, not {_json_type(setup)}")
            return
        for key, raw in setup.items():
            name = self.lookup.setup.get(normalize_heading(str(key)))
            if name is None:
                self.sink.warn(f"setup key {key!r} is not part of a {self.kind.name} answer; "
                               "ignored")
                continue
            if raw is None:
                continue  # a blank template
            label = _path("setup", key)
            self.add_setup(name, self.value(raw, label, "number"), label, None)

    def read_steps(self, steps: list[Any]) -> None:
        kind = self.kind
        roles = self._roles(steps)
        places = [place for role, place in roles.values() if role == "point"]
        next_fields = all(any(role == ("field", name) for role in roles.values())
                          for name in kind.point)
        distinct = sorted(set(places), key=places.index)
        if kind.origin is None:  # DDA: any point key is the plotted pixel
            place_of = {place: "next" for place in distinct}
        else:
            # Steps may differ in their keys: a next-point key is used in a step without x
            # and y keys, so it is never a repeat.
            place_of = {raw: "next" if raw == "next" else place for raw, place in
                        zip(distinct, _assign_places(distinct, next_fields, True))}
        has_next = next_fields or "next" in place_of.values()
        has_current = "current" in place_of.values()
        undecided = "origin" in place_of.values()
        shift = has_current and not has_next
        if not undecided:
            self._layout(has_next, has_current)
        for role, what in roles.values():
            if role == "field":
                self.fields.add(what)
            elif role == "point" and place_of.get(what) != "extra":
                self.fields.update(kind.point)
        region_state = {"region": 1, "inferred": True, "last_k": None}
        for index, step in enumerate(steps):
            if self.full():
                self.sink.issue(f"steps after steps[{index - 1}] are not read "
                                f"(at most {MAX_ANSWER_ROWS:,} rows)")
                break
            label = _path("steps", index)
            if not isinstance(step, dict):
                self.sink.issue(f"{label}: a step must be an object, not {_json_type(step)}")
                continue
            values: dict[str, Cell] = {}
            pairs: dict[str, tuple[Cell, Cell]] = {}
            region: Cell | None = None
            for key, raw in step.items():
                role, what = roles[key]
                key_label = _path(label, key)
                if role == "field" and what == "region":
                    region = self.value(raw, key_label, "region")
                elif role == "field" and what not in values:
                    values[what] = self.value(raw, key_label, _want(what, kind))
                elif role == "point":
                    place = place_of[what]
                    if place != "extra" and place not in pairs:
                        pairs[place] = self.point(self.value(raw, key_label, "point"))
            if undecided and "origin" in pairs:
                undecided = False
                shift = self.at_origin(pairs["origin"])
                self._layout(not shift, shift)
                place_of = {k: ("current" if shift else "next") if v == "origin" else v
                            for k, v in place_of.items()}
                pairs[("current" if shift else "next")] = pairs.pop("origin")
            a, b = kind.point
            if "next" in pairs and a not in values and b not in values:
                values[a], values[b] = pairs["next"]
            self._json_region(values, region, region_state)
            self.add_row(self.ordered(values, shift), None, pairs.get("current"), shift)

    def _roles(self, steps: list[Any]) -> dict[Any, tuple[str, Any]]:
        """Each key used in the steps: ("field", name), ("point", place) or ignored."""
        roles: dict[Any, tuple[str, Any]] = {}
        for step in steps[:MAX_ANSWER_ROWS]:
            if not isinstance(step, dict):
                continue
            for key in step:
                if key in roles:
                    continue
                m = match_heading(str(key), self.kind)
                if m.role == "field":
                    roles[key] = ("field", m.fields[0])
                elif m.role == "point" and m.axis is None:
                    roles[key] = ("point", m.place or "ambiguous")
                else:
                    if m.role != "ignored":
                        self.sink.warn(f"step key {key!r} is not part of a {self.kind.name} "
                                       "answer; ignored")
                    roles[key] = ("ignored", None)
        if any(role == ("field", "region") for role in roles.values()):
            self.fields.add("region")
        return roles

    def _json_region(self, values: dict[str, Cell], region: Cell | None,
                     state: dict[str, Any]) -> None:
        if not self.lookup.regions:
            return
        k = values.get("k")
        k_value = k.value if k is not None and isinstance(k.value, int) else None
        if region is not None and region.value is not None:
            state["region"], state["inferred"] = region.value, False
        else:
            if (state["inferred"] and state["region"] == 1 and k_value is not None
                    and state["last_k"] is not None and k_value < state["last_k"]):
                state["region"] = 2
            if region is None or region.error is None:
                region = Cell(state["region"], "")
        if k_value is not None:
            state["last_k"] = k_value
        values["region"] = region

    def matrix(self, raw: Any, label: str) -> tuple[tuple[Any, ...], ...] | None:
        """A matrix written as a list of rows of numbers (or cell-grammar strings)."""
        if not isinstance(raw, list) or not raw or not all(isinstance(r, list) for r in raw):
            self.sink.issue(f"{label}: a matrix is a list of rows, each a list of numbers")
            return None
        if len({len(r) for r in raw}) != 1:
            self.sink.issue(f"{label}: the matrix's rows have different lengths")
            return None
        rows = []
        for i, r in enumerate(raw):
            cells = [self.value(v, f"{label}[{i}][{j}]", "number") for j, v in enumerate(r)]
            rows.append(tuple(c.value for c in cells))
        return tuple(rows)

    def read_matrices(self, matrices: Any) -> None:
        if matrices is None:
            return
        if not isinstance(matrices, dict) or "matrix" not in self.names:
            self.sink.warn(f"matrices: not part of a {self.kind.name} answer; ignored")
            return
        for key, raw in matrices.items():
            try:
                step = int(str(key))
            except ValueError:
                self.sink.issue(f"matrices: {key!r} is not a step number")
                continue
            matrix = self.matrix(raw, _path("matrices", key))
            if matrix is not None:
                self.matrices[step] = matrix
        if self.matrices:
            self.rows = self._with_matrices(self.rows)
            self.matrices = {}

    def read_result_field(self, spec: Any, raw: Any) -> None:
        label = _path("result", spec.name)
        if spec.type == "matrix":
            value = self.matrix(raw, label)
        elif spec.type == "points":
            if not isinstance(raw, dict):
                self.sink.issue(f"{label}: expected an object of name: [x, y]")
                return
            value = {}
            for name, coords in raw.items():
                if not isinstance(coords, list) or not coords:
                    self.sink.issue(f"{_path(label, name)}: expected a list of coordinates")
                    continue
                cells = [self.value(c, f"{_path(label, name)}[{i}]", "number")
                         for i, c in enumerate(coords)]
                value[str(name)] = tuple(c.value for c in cells)
        else:
            cell = self.value(raw, label, _want(spec.name, self.kind))
            value = cell.value
        if value is not None:
            self.add_result(spec.name, value, label)

    def read_result(self, result: Any) -> None:
        if result is None:
            return
        if not isinstance(result, dict):
            self.sink.issue(f"result: must be an object, not {_json_type(result)}")
            return
        specs = {normalize_heading(h): f for f in self.kind.result_fields
                 for h in (f.name, f.heading, *f.aliases) if f.type != "pixels"}
        for key, raw in result.items():
            if key == "pixels":
                continue
            spec = specs.get(normalize_heading(str(key)))
            if spec is None:
                self.sink.warn(f"result key {key!r} is not part of a {self.kind.name} answer; "
                               "ignored")
            elif raw is not None:
                self.read_result_field(spec, raw)
        pixels = result.get("pixels")
        if pixels is None:
            return
        if not isinstance(pixels, list):
            self.sink.issue(f"result.pixels: must be a list of [x, y], not {_json_type(pixels)}")
            return
        for index, item in enumerate(pixels):
            label = f"result.pixels[{index}]"
            cell = self.value(item, label, "point")
            if cell.error is None:
                self.add_pixel(cell.value, cell.text, label, None, None)
