"""A student's answer as the grader sees it, whatever file it came from.

Readers (`grader.answers`) produce these plain values; alignment and grading consume
them. Nothing here reads files.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Issue:
    """Something in an answer file that could not be read; ``str()`` is
    ``source:line:column: message``."""

    message: str
    source: str
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        where = ":".join(str(p) for p in (self.source, self.line, self.column) if p is not None)
        return f"{where}: {self.message}"


@dataclass(frozen=True)
class Cell:
    """One value of an answer, with where it was written.

    ``value`` is the parsed value (`grader.cells`), None when the cell is blank or could
    not be read; ``error`` then says why. ``parts`` holds each side of a worked cell
    (``3 + 2*4 - 2*5 = 1`` -> (1, 1)) for the diagnosis of arithmetic slips.
    """

    value: Any
    text: str = ""
    line: int | None = None
    column: int | None = None
    error: str | None = None
    parts: tuple[Any, ...] = ()


@dataclass(frozen=True)
class AnswerRow:
    """One row of the student's step table, in next-point form: the row's pixel fields
    hold the pixel chosen at this step. ``current`` is the current point (x_k, y_k) when
    the answer also wrote it, for a consistency check."""

    cells: Mapping[str, Cell]
    line: int | None = None
    current: tuple[Cell, Cell] | None = None

    def value(self, name: str) -> Any:
        cell = self.cells.get(name)
        return None if cell is None else cell.value

    def values(self) -> dict[str, Any]:
        return {name: cell.value for name, cell in self.cells.items()}


@dataclass(frozen=True)
class Answer:
    """A whole answer file.

    ``fields`` are the step fields the answer has a column for (an optional field is
    graded only when present). ``result`` holds a result the answer gives itself
    (``pixels``: a tuple of (x, y)); it is empty when the answer gives none.
    ``layout`` says how the table was read: ``next`` (each row's pixel), ``current``
    (rows of current points, shifted into next-point form), or ``both``.
    """

    source: str
    rows: tuple[AnswerRow, ...]
    setup: Mapping[str, Cell] = field(default_factory=dict)
    result: Mapping[str, Any] = field(default_factory=dict)
    fields: tuple[str, ...] = ()
    problem: str | None = None
    layout: str = "next"
    issues: tuple[Issue, ...] = ()
    warnings: tuple[str, ...] = ()
