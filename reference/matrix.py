"""Small exact matrices in homogeneous coordinates: tuples of row tuples.

Entries are ints, Fractions, `reference.surd.Surd` values or, where an angle has no exact
sine, floats; every result is normalised (6, not Fraction(6, 1)). No numpy here: the
exact path must stay exact.

>>> m = multiply(translation((2, 1)), scaling((2, 3)))
>>> m
((2, 0, 2), (0, 3, 1), (0, 0, 1))
>>> apply(m, (1, 1)), apply_row((1, 1), transpose(m))
((4, 4), (4, 4))
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from reference.surd import Number, divide, normalize, sign

Matrix = tuple[tuple[Any, ...], ...]


def _total(values: Sequence[Any]) -> Number:
    """An exact sum (sum() would start from the int 0 anyway; this normalises)."""
    result: Any = 0
    for v in values:
        result = result + v
    return normalize(result)


def identity(n: int) -> Matrix:
    """The n×n identity.

    >>> identity(2)
    ((1, 0), (0, 1))
    """
    return tuple(tuple(1 if i == j else 0 for j in range(n)) for i in range(n))


def size(m: Matrix) -> int:
    """The order of a square matrix; anything else is a ValueError.

    >>> size(identity(3))
    3
    """
    n = len(m)
    if n == 0 or any(not isinstance(r, (tuple, list)) or len(r) != n for r in m):
        raise ValueError(f"not a square matrix: {m!r}")
    return n


def multiply(a: Matrix, b: Matrix) -> Matrix:
    """The product a·b.

    >>> multiply(((0, -1), (1, 0)), ((0, -1), (1, 0)))
    ((-1, 0), (0, -1))
    """
    if not a or not b or len(a[0]) != len(b):
        raise ValueError("matrix sizes do not match")
    columns = list(zip(*b))
    return tuple(tuple(_total([x * y for x, y in zip(row, col)]) for col in columns)
                 for row in a)


def product(matrices: Sequence[Matrix], n: int) -> Matrix:
    """m1·m2·…·mk, left to right; the n×n identity for none.

    >>> product([], 2), product([((2, 0), (0, 1)), ((1, 0), (0, 3))], 2)
    (((1, 0), (0, 1)), ((2, 0), (0, 3)))
    """
    result = identity(n)
    for m in matrices:
        result = multiply(result, m)
    return result


def transpose(m: Matrix) -> Matrix:
    """Rows become columns: the row-vector form (P' = P·Mᵀ) of a column-vector matrix.

    >>> transpose(((1, 2), (3, 4)))
    ((1, 3), (2, 4))
    """
    return tuple(tuple(col) for col in zip(*m))


def apply(m: Matrix, point: Sequence[Any]) -> tuple[Number, ...]:
    """M·(x, y, …, 1) with the point as a column; the first coordinates of the result.

    The homogeneous coordinate is not divided out: every affine matrix keeps it 1, and a
    wrongly transposed matrix should give what a student computing x' and y' gets.

    >>> apply(translation((2, 1)), (10, 10))
    (12, 11)
    """
    column = (*point, 1)
    if len(m) != len(column):
        raise ValueError(f"a {len(m)}×{len(m)} matrix cannot move a point of {len(point)} "
                         "coordinates")
    return tuple(_total([x * y for x, y in zip(row, column)]) for row in m[:len(point)])


def apply_row(point: Sequence[Any], m: Matrix) -> tuple[Number, ...]:
    """(x, y, …, 1)·M with the point as a row (translation in the bottom row).

    >>> apply_row((10, 10), ((1, 0, 0), (0, 1, 0), (2, 1, 1)))
    (12, 11)
    """
    return apply(transpose(m), point)


def translation(offsets: Sequence[Any]) -> Matrix:
    """T(tx, ty[, tz]) for column vectors: the offsets in the last column.

    >>> translation((2, 1))
    ((1, 0, 2), (0, 1, 1), (0, 0, 1))
    """
    n = len(offsets)
    return tuple(tuple(1 if i == j else (normalize(offsets[i]) if j == n and i < n else 0)
                       for j in range(n + 1)) for i in range(n + 1))


def scaling(factors: Sequence[Any]) -> Matrix:
    """S(sx, sy[, sz]): the factors on the diagonal.

    >>> scaling((2, 3))
    ((2, 0, 0), (0, 3, 0), (0, 0, 1))
    """
    diagonal = (*factors, 1)
    return tuple(tuple(normalize(diagonal[i]) if i == j else 0 for j in range(len(diagonal)))
                 for i in range(len(diagonal)))


def inverse(m: Matrix) -> Matrix:
    """M⁻¹ by Gauss-Jordan elimination, exact over exact entries.

    >>> inverse(((2, 0, 2), (0, 3, 1), (0, 0, 1)))
    ((Fraction(1, 2), 0, -1), (0, Fraction(1, 3), Fraction(-1, 3)), (0, 0, 1))
    """
    n = size(m)
    rows = [list(r) + list(e) for r, e in zip(m, identity(n))]
    for col in range(n):
        pivot = next((r for r in range(col, n) if sign(rows[r][col]) != 0), None)
        if pivot is None:
            raise ValueError("the matrix is singular")
        rows[col], rows[pivot] = rows[pivot], rows[col]
        lead = rows[col][col]
        rows[col] = [divide(v, lead) for v in rows[col]]
        for r in range(n):
            factor = rows[r][col]
            if r != col and sign(factor) != 0:
                rows[r] = [normalize(v - factor * p) for v, p in zip(rows[r], rows[col])]
    return tuple(tuple(r[n:]) for r in rows)
