"""Safe extraction of a submissions zip: nothing is written outside the target folder.

An entry with ``..`` or an absolute path, a link, or a name that repeats another is
refused and reported; the total size and the compression ratio are capped, so a zip
bomb stops with a clear message instead of filling the disk.
"""

from __future__ import annotations

import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from grader.errors import AnswerError

MAX_ENTRIES = 20_000
MAX_TOTAL_BYTES = 512 * 2**20       # all entries together, uncompressed
MAX_ENTRY_BYTES = 32 * 2**20        # one answer file (the readers' own limit)
MAX_RATIO = 200                     # uncompressed / compressed, for entries over 1 MiB


@dataclass(frozen=True)
class Refused:
    name: str
    reason: str


def extract(archive: str | Path, target: str | Path) -> list[Refused]:
    """Extract ``archive`` into ``target``; return the entries that were refused."""
    archive, target = Path(archive), Path(target).resolve()
    try:
        zf = zipfile.ZipFile(archive)
    except (zipfile.BadZipFile, OSError) as exc:
        raise AnswerError(f"not a readable zip file ({exc})", source=str(archive)) from None
    refused: list[Refused] = []
    with zf:
        infos = zf.infolist()
        if len(infos) > MAX_ENTRIES:
            raise AnswerError(f"the zip has {len(infos):,} entries, at most {MAX_ENTRIES:,}",
                              source=str(archive))
        total = sum(i.file_size for i in infos)
        if total > MAX_TOTAL_BYTES:
            raise AnswerError(f"the zip unpacks to {total:,} bytes, more than "
                              f"{MAX_TOTAL_BYTES:,}: refusing a possible zip bomb",
                              source=str(archive))
        seen: set[str] = set()
        for info in infos:
            reason = _refusal(info, target)
            if reason is None and info.filename.casefold() in seen:
                reason = "repeats another entry's name"
            if reason:
                refused.append(Refused(info.filename, reason))
                continue
            seen.add(info.filename.casefold())
            if info.is_dir():
                continue
            destination = target / PurePosixPath(info.filename)
            destination.parent.mkdir(parents=True, exist_ok=True)
            written = 0
            with zf.open(info) as source, open(destination, "wb") as sink:
                while chunk := source.read(1 << 16):
                    written += len(chunk)
                    if written > MAX_ENTRY_BYTES:  # the header may lie about the size
                        break
                    sink.write(chunk)
            if written > MAX_ENTRY_BYTES:
                destination.unlink()
                refused.append(Refused(info.filename, f"larger than {MAX_ENTRY_BYTES:,} bytes"))
    return refused


def _refusal(info: zipfile.ZipInfo, target: Path) -> str | None:
    name = info.filename
    path = PurePosixPath(name.replace("\\", "/"))
    if name.startswith(("/", "\\")) or path.is_absolute() or (len(name) > 1 and name[1] == ":"):
        return "an absolute path"
    if ".." in path.parts:
        return "a path that leaves the folder (..)"
    mode = info.external_attr >> 16
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    if info.file_size > MAX_ENTRY_BYTES:
        return f"larger than {MAX_ENTRY_BYTES:,} bytes"
    if info.file_size > 2**20 and info.compress_size and \
            info.file_size / info.compress_size > MAX_RATIO:
        return f"compressed more than {MAX_RATIO}:1 (a possible zip bomb)"
    resolved = (target / path).resolve()
    if resolved != target and target not in resolved.parents:
        return "a path that leaves the folder"
    return None
