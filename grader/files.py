"""Writing output files: atomically, and only inside the folder they belong to."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from grader.errors import UsageError


def write_atomic(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` through a temporary file and a rename, so a reader (or an
    interrupted run) never sees a half-written file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as handle:
            handle.write(text)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private; reports are to share
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def inside(folder: str | Path, relative: str) -> Path:
    """``folder / relative``, refusing anything that would land outside ``folder``."""
    base = Path(folder).resolve()
    target = (base / relative).resolve()
    if target != base and base not in target.parents:
        raise UsageError(f"refusing to write outside {base}: {relative!r}")
    return target


_SAFE_CHARS = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-")
_RESERVED = frozenset({"con", "prn", "aux", "nul", *(f"com{i}" for i in range(10)),
                       *(f"lpt{i}" for i in range(10))})


def safe_filename(name: str, *, limit: int = 80) -> str:
    """A file name for a student id: the id itself where it is plain, else its safe
    characters plus a short hash of the whole id, so distinct ids never collide (also on
    case-insensitive file systems) and the same id always gives the same name.

    >>> safe_filename("s1234"), safe_filename("../../etc/passwd")[:12], safe_filename("S1234")
    ('s1234', 'etc_passwd-3', 'S1234-322814fc')
    """
    import hashlib

    plain = "".join(c if c in _SAFE_CHARS else "_" for c in name).strip("._-")[:limit]
    digest = hashlib.sha256(name.encode("utf-8")).hexdigest()[:8]
    needs_hash = (plain != name or not plain or plain.lower() in _RESERVED
                  or any(c.isupper() for c in plain))
    return f"{plain or 'student'}-{digest}" if needs_hash else plain


def csv_safe(cell: object) -> str:
    """A CSV cell that a spreadsheet will not run as a formula: text starting with
    = + - @ (or a tab / carriage return) gets a leading apostrophe; numbers are kept.

    >>> csv_safe("=HYPERLINK(1)"), csv_safe(-2.5), csv_safe("-2.5"), csv_safe("Ann")
    ("'=HYPERLINK(1)", '-2.5', '-2.5', 'Ann')
    """
    text = "" if cell is None else str(cell)
    if text[:1] in ("=", "+", "-", "@", "\t", "\r") and not _is_number(text):
        return "'" + text
    return text


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return text.strip() == text and text.lower() not in ("nan", "inf", "-inf", "+inf")
