"""Pair a student's rows with the reference trace's rows.

Students skip a row, repeat one, add one past the end, or number their table from 1.
A row-by-row comparison would then shift every later row to "wrong"; instead the rows
are aligned by dynamic programming (edit distance), where matching two rows costs more
the more their fields differ and the less their step numbers agree, and leaving a row
unpaired (missing or extra) costs a fixed amount. Follow-through rows, which differ from
the reference in every field after an early slip, still pair with the reference row of
the same position, because no shift would make them agree.

>>> ref = [{"k": 0, "p": 6}, {"k": 1, "p": 2}, {"k": 2, "p": -2}]
>>> answer = [{"k": 1, "p": 6}, {"k": 2, "p": 2}, {"k": 3, "p": -2}]
>>> alignment = align(ref, answer, compare=("p",))
>>> alignment.offset, alignment.pairs
(1, ((0, 0), (1, 1), (2, 2)))
>>> align(ref, [{"p": 6}, {"p": -2}], compare=("p",)).pairs
((0, 0), (1, None), (2, 1))
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

#: the fields that number or name a row rather than compute it; the numbered one may be
#: shifted (a table from 1), the others are matched as written
NUMBERED = ("k", "edge", "step")
NAMED = ("region", "point")
GAP = 1.0             # an unpaired row
STEP_MISMATCH = 1.0   # paired rows whose step numbers differ
FIELD_MISMATCH = 0.5  # paired rows that differ in every compared field
MAX_DP_CELLS = 4_000_000  # above this the tables are paired by step number (linear time)


@dataclass(frozen=True)
class Alignment:
    """``pairs`` in table order: (reference index or None, answer index or None).
    ``offset`` is what was subtracted from the answer's step numbers (1 for a table
    numbered from 1)."""

    pairs: tuple[tuple[int | None, int | None], ...]
    offset: int = 0


def _key(row: Mapping[str, Any]) -> tuple[Any, Any, Any]:
    """(region, name, number) of a row: what places it in the table."""
    name = row.get("point")
    number = next((row.get(f) for f in NUMBERED if row.get(f) is not None), None)
    return (row.get("region"), None if name is None else label(name), _int_or_none(number))


def label(name: Any) -> str:
    """A point's name as written, without case or primes (A, a, A' and A'' are A)."""
    return str(name).strip().rstrip("'′″").casefold()


def _k_offset(ref_keys: Sequence[tuple[Any, Any, Any]],
              ans_keys: Sequence[tuple[Any, Any, Any]]) -> int:
    """The shift of the answer's step numbering that makes most of them exist in the
    reference; 0 wins ties (a table from k = 0 with one extra row is not shifted)."""
    known = set(ref_keys)
    best, best_hits = 0, -1
    for offset in (0, 1, -1):
        hits = sum(1 for region, name, k in ans_keys
                   if isinstance(k, int) and (region, name, k - offset) in known)
        if hits > best_hits:
            best, best_hits = offset, hits
    return best


def align(reference: Sequence[Mapping[str, Any]], answer: Sequence[Mapping[str, Any]], *,
          compare: Sequence[str], equal: Callable[[str, Any, Any], bool] | None = None
          ) -> Alignment:
    """Align answer rows to reference rows.

    ``compare`` names the fields whose agreement makes a pairing cheap; ``k`` and
    ``region`` are used when both sides have them (regions never pair across).
    ``equal(field, got, expected)`` compares values (default ``==``).
    """
    eq = equal or (lambda _f, a, b: a == b)
    ref_keys = [_key(r) for r in reference]
    ans_keys = [_key(a) for a in answer]
    numbered = any(k is not None for _, _, k in ans_keys)
    offset = _k_offset(ref_keys, ans_keys) if numbered else 0
    ans_keys = [(region, name, None if k is None else k - offset)
                for region, name, k in ans_keys]

    def cost(i: int, j: int) -> float:
        (a_region, a_name, a_k), (r_region, r_name, r_k) = ans_keys[i], ref_keys[j]
        if a_region is not None and r_region is not None and a_region != r_region:
            return float("inf")
        total = 0.0
        if a_k is not None and r_k is not None and a_k != r_k:
            total += STEP_MISMATCH
        if a_name is not None and r_name is not None and a_name != r_name:
            total += STEP_MISMATCH
        fields = [f for f in compare if answer[i].get(f) is not None]
        if fields:
            wrong = sum(1 for f in fields if not eq(f, answer[i][f], reference[j].get(f)))
            total += FIELD_MISMATCH * wrong / len(fields)
        else:
            total += FIELD_MISMATCH
        return total

    n, m = len(answer), len(reference)
    if n == m and all(a == r for a, r in zip(ans_keys, ref_keys)) and all(
            a_k is not None for _, _, a_k in ans_keys):
        # Numbered one for one with the reference: no row is missing or extra.
        return Alignment(tuple((j, j) for j in range(n)), offset)
    if n * m > MAX_DP_CELLS:
        return Alignment(_pair_by_key(ref_keys, ans_keys), offset)
    # dp[i][j]: cheapest alignment of answer[:i] with reference[:j]
    inf = float("inf")
    dp = [[inf] * (m + 1) for _ in range(n + 1)]
    move = [[0] * (m + 1) for _ in range(n + 1)]  # 0 pair, 1 answer row extra, 2 missing
    dp[0][0] = 0.0
    for i in range(n + 1):
        row, prev = dp[i], dp[i - 1] if i else None
        for j in range(m + 1):
            if i == 0 and j == 0:
                continue
            best, how = inf, 0
            if i and j:
                best = prev[j - 1] + cost(i - 1, j - 1)
            # On a tie a missing reference row is placed after the student's unpaired row,
            # so the student's rows keep their own order on the page.
            if j and row[j - 1] + GAP < best:
                best, how = row[j - 1] + GAP, 2
            if i and prev[j] + GAP < best:
                best, how = prev[j] + GAP, 1
            row[j], move[i][j] = best, how
    pairs: list[tuple[int | None, int | None]] = []
    i, j = n, m
    while i or j:
        how = move[i][j]
        if how == 0:
            pairs.append((j - 1, i - 1))
            i, j = i - 1, j - 1
        elif how == 1:
            pairs.append((None, i - 1))
            i -= 1
        else:
            pairs.append((j - 1, None))
            j -= 1
    pairs.reverse()
    return Alignment(tuple(pairs), offset)


def _pair_by_key(ref_keys: Sequence[tuple[Any, Any, Any]],
                 ans_keys: Sequence[tuple[Any, Any, Any]]
                 ) -> tuple[tuple[int | None, int | None], ...]:
    """Linear-time pairing for huge tables: by (region, name, k) when the answer numbers
    its rows, else by position."""
    if all(k is None for _, _, k in ans_keys):
        n, m = len(ans_keys), len(ref_keys)
        return tuple((j if j < m else None, j if j < n else None) for j in range(max(n, m)))
    index = {key: j for j, key in enumerate(ref_keys)}
    used: Counter[int] = Counter()
    by_ref: dict[int, int] = {}
    pairs: list[tuple[int | None, int | None]] = []
    for i, key in enumerate(ans_keys):
        j = index.get(key)
        if j is not None and not used[j]:
            used[j] += 1
            by_ref[j] = i
    next_ref = 0
    for i in range(len(ans_keys)):
        j = index.get(ans_keys[i])
        if j is not None and by_ref.get(j) == i:
            while next_ref < j:
                if next_ref not in by_ref:
                    pairs.append((next_ref, None))
                next_ref += 1
            pairs.append((j, i))
            next_ref = j + 1
        else:
            pairs.append((None, i))
    pairs.extend((j, None) for j in range(next_ref, len(ref_keys)) if j not in by_ref)
    return tuple(pairs)


def _int_or_none(value: Any) -> int | None:
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, int):
        return value
    try:
        as_int = int(value)
    except (TypeError, ValueError, OverflowError):
        return None
    return as_int if as_int == value else None
