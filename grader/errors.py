"""The project's exception types.

Every failure a user can cause is one of these. The CLI (`grader.cli`) is the one
place that turns them into a one-line message and an exit code:

* `AnswerError` -> exit 1 (an answer or submission could not be read)
* `ProblemError`, `UsageError` -> exit 2 (a bad problem file or bad arguments)
"""

from __future__ import annotations


class GraderError(Exception):
    """Base of every error the grader reports to a user."""

    exit_code = 2

    def __init__(self, message: str, *, source: str | None = None,
                 line: int | None = None, column: int | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.source = source
        self.line = line
        self.column = column

    def location(self) -> str:
        parts = [p for p in (self.source, self.line, self.column) if p is not None]
        return ":".join(str(p) for p in parts)

    def __str__(self) -> str:
        where = self.location()
        return f"{where}: {self.message}" if where else self.message


class UsageError(GraderError):
    """Bad command-line arguments (a missing file, an unknown format)."""

    exit_code = 2


class ProblemError(GraderError):
    """A problem file is unreadable, invalid against the schema, or unsolvable."""

    exit_code = 2


class ProblemFileErrors(ProblemError):
    """Several problems found in one or more problem files; `issues` lists each."""

    def __init__(self, issues: list[ProblemError]) -> None:
        super().__init__("; ".join(str(i) for i in issues))
        self.issues = issues

    def __str__(self) -> str:
        return "\n".join(str(i) for i in self.issues)


class AnswerError(GraderError):
    """A student's answer or submission could not be read at all."""

    exit_code = 1
