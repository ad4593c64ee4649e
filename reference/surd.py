"""Exact numbers of the field Q(√2, √3): a + b√2 + c√3 + d√6 with rational a, b, c, d.

sin and cos of every multiple of 15° lie in this field, so rotations by 30°, 45°, 60°, ...
stay exact: a rotation by 30° then 60° of (6, 9) gives exactly (−9, 6), never
−8.999999999. A `Surd` that has only a rational part equals and hashes like that
`Fraction` (or int), and arithmetic hands back a plain int or `Fraction` whenever the
result is rational, so exact rational work is never disturbed.

>>> x = 6 * cos_deg(30) - 9 * sin_deg(30)
>>> x
Surd<3√3 - 9/2>
>>> x * cos_deg(60) - (6 * sin_deg(30) + 9 * cos_deg(30)) * sin_deg(60)
-9
>>> str(SQRT2 / 2), float(SQRT3 / 2) == 3 ** 0.5 / 2
('√2/2', True)

``str`` writes the cell grammar that `grader.cells.parse_cell` reads (``3√3 - 9/2``).
Arithmetic with a float gives a float: an angle that is not a multiple of 15° has no
exact sine here, and ``cos_deg`` returns a float for it.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

Rational = int | Fraction

_RADICALS = ("√2", "√3", "√6")
_ROOTS = (math.sqrt(2), math.sqrt(3), math.sqrt(6))


def _rational(v: Any) -> Fraction | None:
    """``v`` as a Fraction when it is an exact rational (not a bool, not a float)."""
    if isinstance(v, bool) or not isinstance(v, (int, Fraction)):
        return None
    return Fraction(v)


def _plain(q: Fraction) -> Rational:
    """An integral Fraction as an int: exact values print as 6, not Fraction(6, 1)."""
    return q.numerator if q.denominator == 1 else q


class Surd:
    """An immutable a + b√2 + c√3 + d√6.

    Build one with `surd` (which returns a plain rational when b = c = d = 0) or from the
    constants `SQRT2`, `SQRT3`, `SQRT6`.

    >>> (1 + SQRT2) * (1 - SQRT2)
    -1
    >>> SQRT2 * SQRT3 == SQRT6, hash(Surd(Fraction(1, 2))) == hash(Fraction(1, 2))
    (True, True)
    """

    __slots__ = ("_parts",)

    def __init__(self, a: Rational = 0, b: Rational = 0, c: Rational = 0,
                 d: Rational = 0) -> None:
        parts = tuple(_rational(v) for v in (a, b, c, d))
        if any(v is None for v in parts):
            raise TypeError(f"a Surd's coefficients are rationals, not {(a, b, c, d)!r}")
        object.__setattr__(self, "_parts", parts)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a Surd is immutable")

    @property
    def parts(self) -> tuple[Fraction, Fraction, Fraction, Fraction]:
        """The coefficients (a, b, c, d) of a + b√2 + c√3 + d√6.

        >>> (3 * SQRT3 - Fraction(9, 2)).parts
        (Fraction(-9, 2), Fraction(0, 1), Fraction(3, 1), Fraction(0, 1))
        """
        return self._parts  # type: ignore[return-value]

    # --- conversions -----------------------------------------------------------------

    def is_rational(self) -> bool:
        return not any(self._parts[1:])

    def __float__(self) -> float:
        a, *rest = self._parts
        return float(a) + sum(float(q) * r for q, r in zip(rest, _ROOTS))

    def __bool__(self) -> bool:
        return any(self._parts)

    def __hash__(self) -> int:
        # A rational Surd must hash like the Fraction it equals.
        return hash(self._parts[0]) if self.is_rational() else hash(self._parts)

    def __str__(self) -> str:
        terms = [(q, r) for q, r in zip(self._parts[1:], _RADICALS) if q]
        if self._parts[0] or not terms:
            terms.append((self._parts[0], ""))
        text = ""
        for i, (q, radical) in enumerate(terms):
            body = _term(abs(q), radical)
            if i == 0:
                text = ("-" if q < 0 else "") + body
            else:
                text += (" - " if q < 0 else " + ") + body
        return text

    def __repr__(self) -> str:
        return f"Surd<{self}>"

    # --- arithmetic --------------------------------------------------------------------

    def __add__(self, other: Any) -> Number:
        if isinstance(other, float):
            return float(self) + other
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(tuple(x + y for x, y in zip(self._parts, o)))

    __radd__ = __add__

    def __neg__(self) -> Number:
        return _make(tuple(-x for x in self._parts))

    def __pos__(self) -> Number:
        return _make(self._parts)

    def __sub__(self, other: Any) -> Number:
        if isinstance(other, float):
            return float(self) - other
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(tuple(x - y for x, y in zip(self._parts, o)))

    def __rsub__(self, other: Any) -> Number:
        if isinstance(other, float):
            return other - float(self)
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(tuple(y - x for x, y in zip(self._parts, o)))

    def __mul__(self, other: Any) -> Number:
        if isinstance(other, float):
            return float(self) * other
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(_multiply(self._parts, o))

    __rmul__ = __mul__

    def __truediv__(self, other: Any) -> Number:
        if isinstance(other, float):
            return float(self) / other
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(_multiply(self._parts, _inverse(o)))

    def __rtruediv__(self, other: Any) -> Number:
        if isinstance(other, float):
            return other / float(self)
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return _make(_multiply(o, _inverse(self._parts)))

    def __pow__(self, exponent: int) -> Number:
        if not isinstance(exponent, int) or isinstance(exponent, bool):
            return NotImplemented
        base = self._parts if exponent >= 0 else _inverse(self._parts)
        result = (Fraction(1), Fraction(0), Fraction(0), Fraction(0))
        for _ in range(abs(exponent)):
            result = _multiply(result, base)
        return _make(result)

    def __abs__(self) -> Number:
        return -self if sign(self) < 0 else _make(self._parts)

    # --- comparisons --------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        if isinstance(other, float):
            # a float is rational: it can only equal a Surd without radicals
            return self.is_rational() and self._parts[0] == other
        o = _parts_of(other)
        if o is None:
            return NotImplemented
        return self._parts == o

    def _compare(self, other: Any) -> int | None:
        if isinstance(other, float):
            f = float(self)
            return (f > other) - (f < other)
        if _parts_of(other) is None:
            return None
        return sign(self - other)

    def __lt__(self, other: Any) -> bool:
        c = self._compare(other)
        return NotImplemented if c is None else c < 0

    def __le__(self, other: Any) -> bool:
        c = self._compare(other)
        return NotImplemented if c is None else c <= 0

    def __gt__(self, other: Any) -> bool:
        c = self._compare(other)
        return NotImplemented if c is None else c > 0

    def __ge__(self, other: Any) -> bool:
        c = self._compare(other)
        return NotImplemented if c is None else c >= 0


#: what exact arithmetic here hands back; a float where an angle has no exact sine
Number = int | Fraction | Surd | float


def _term(magnitude: Fraction, radical: str) -> str:
    """One term without its sign: 9/2, √3, 3√3, 3√3/2.

    >>> _term(Fraction(3, 2), "√3"), _term(Fraction(1), "√2"), _term(Fraction(9, 2), "")
    ('3√3/2', '√2', '9/2')
    """
    n, d = magnitude.numerator, magnitude.denominator
    if not radical:
        return str(n) if d == 1 else f"{n}/{d}"
    return (str(n) if n != 1 else "") + radical + (f"/{d}" if d != 1 else "")


_ZERO = Fraction(0)


def _parts_of(v: Any) -> tuple[Fraction, ...] | None:
    """The four coefficients of an exact number, or None for anything else."""
    if isinstance(v, Surd):
        return v.parts
    q = _rational(v)
    return None if q is None else (q, _ZERO, _ZERO, _ZERO)  # Fractions are immutable


def _make(parts: tuple[Fraction, ...]) -> Number:
    """A Surd, or a plain int/Fraction when the radicals vanish."""
    if not any(parts[1:]):
        return _plain(parts[0])
    return Surd(*parts)


def _multiply(x: tuple[Fraction, ...], y: tuple[Fraction, ...]) -> tuple[Fraction, ...]:
    """(a + b√2 + c√3 + d√6)(e + f√2 + g√3 + h√6), with √2√3 = √6, √2√6 = 2√3, √3√6 = 3√2.

    >>> _multiply(SQRT2.parts, SQRT6.parts) == (0, 0, 2, 0)
    True
    """
    a, b, c, d = x
    e, f, g, h = y
    return (a * e + 2 * b * f + 3 * c * g + 6 * d * h,
            a * f + b * e + 3 * (c * h + d * g),
            a * g + c * e + 2 * (b * h + d * f),
            a * h + d * e + b * g + c * f)


def _inverse(x: tuple[Fraction, ...]) -> tuple[Fraction, ...]:
    """1/x through conjugates: x·x̄ (√2 → −√2) lies in Q(√3), and multiplying that by its
    own conjugate (√3 → −√3) leaves a rational norm, non-zero for x ≠ 0.

    >>> _inverse((Fraction(1), Fraction(1), Fraction(0), Fraction(0))) == (-1, 1, 0, 0)
    True
    """
    if not any(x):
        raise ZeroDivisionError("division by zero")
    a, b, c, d = x
    conj2 = (a, -b, c, -d)
    y = _multiply(x, conj2)            # (u, 0, v, 0)
    conj3 = (y[0], y[1], -y[2], -y[3])
    norm = _multiply(y, conj3)[0]      # u² − 3v²
    top = _multiply(conj2, conj3)
    return tuple(t / norm for t in top)


def _sign_q3(u: Fraction, v: Fraction) -> int:
    """The sign of u + v√3, exactly: when the signs differ, the larger square wins.

    >>> _sign_q3(Fraction(-2), Fraction(1)), _sign_q3(Fraction(-1), Fraction(1))
    (-1, 1)
    """
    su, sv = (u > 0) - (u < 0), (v > 0) - (v < 0)
    if su == sv or sv == 0:
        return su
    if su == 0:
        return sv
    return su if u * u > 3 * v * v else sv


def sign(v: Any) -> int:
    """−1, 0 or 1, decided exactly, so values a float cannot tell apart still compare.

    >>> sign(SQRT2 - Fraction(141421, 100000)), sign(2 * SQRT6 - Fraction(49, 10)), sign(0)
    (1, -1, 0)
    """
    if isinstance(v, float):
        return (v > 0) - (v < 0)
    parts = _parts_of(v)
    if parts is None:
        raise TypeError(f"not a number: {v!r}")
    a, b, c, d = parts
    # write v = p + q√2 with p = a + c√3 and q = b + d√3 in Q(√3)
    sp, sq = _sign_q3(a, c), _sign_q3(b, d)
    if sp == sq or sq == 0:
        return sp
    if sp == 0:
        return sq
    # p² − 2q² = (a² + 3c² − 2b² − 6d²) + (2ac − 4bd)√3
    diff = _sign_q3(a * a + 3 * c * c - 2 * b * b - 6 * d * d, 2 * a * c - 4 * b * d)
    return sp if diff > 0 else sq


def surd(a: Rational = 0, b: Rational = 0, c: Rational = 0, d: Rational = 0) -> Number:
    """a + b√2 + c√3 + d√6, as a plain rational when it has no radicals.

    >>> surd(1, 0, 0, 0), surd(0, 1)
    (1, Surd<√2>)
    """
    return _make(Surd(a, b, c, d).parts)


def normalize(v: Any) -> Number:
    """An exact value in its plainest form (6 not Fraction(6, 1), a rational Surd as a
    Fraction); floats stay floats. Booleans and other types are refused.

    >>> normalize(Fraction(6, 3)), normalize(Surd(Fraction(1, 2))), normalize(0.25)
    (2, Fraction(1, 2), 0.25)
    """
    if isinstance(v, bool):
        raise TypeError("a boolean is not a number")
    if type(v) is int:
        return v  # the common case: already plain
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError(f"not a finite number: {v}")
        return v
    parts = _parts_of(v)
    if parts is None:
        raise TypeError(f"not a number: {v!r}")
    return _make(parts)


def divide(x: Any, y: Any) -> Number:
    """x / y, exactly when both are exact (int / int would give a float).

    >>> divide(1, 3), divide(SQRT2, 2), divide(1, SQRT2), divide(1.0, 4)
    (Fraction(1, 3), Surd<√2/2>, Surd<√2/2>, 0.25)
    """
    if _rational(x) is not None and _rational(y) is not None:
        return _plain(Fraction(x) / Fraction(y))
    return normalize(x / y)


def show(v: Any) -> str:
    """A number as a person writes it: 6, 1/2, 3√3 - 9/2, 0.154251 (floats to 6 digits).

    >>> show(Fraction(-1, 2)), show(SQRT3 * 3 - Fraction(9, 2)), show(0.15425144988758405)
    ('-1/2', '3√3 - 9/2', '0.154251')
    """
    if isinstance(v, float):
        text = format(v, ".6g")
        return "0" if text == "-0" else text
    return str(normalize(v))


SQRT2 = Surd(0, 1)
SQRT3 = Surd(0, 0, 1)
SQRT6 = Surd(0, 0, 0, 1)

#: cos of 0°, 15°, ..., 90°: the first quadrant, from which every multiple of 15° follows
_COS_FIRST_QUADRANT: dict[int, Number] = {
    0: 1,
    15: (SQRT6 + SQRT2) / 4,
    30: SQRT3 / 2,
    45: SQRT2 / 2,
    60: Fraction(1, 2),
    75: (SQRT6 - SQRT2) / 4,
    90: 0,
}


def _multiple_of_15(angle: Any) -> int | None:
    """The angle in whole degrees when it is an exact multiple of 15°, else None.

    >>> _multiple_of_15(45.0), _multiple_of_15(Fraction(15, 2)), _multiple_of_15(-30)
    (45, None, -30)
    """
    if isinstance(angle, bool):
        raise TypeError("an angle is a number, not a boolean")
    if isinstance(angle, float):
        if not math.isfinite(angle):
            raise ValueError(f"not a finite angle: {angle}")
        angle = Fraction(angle)
    q = _rational(angle)
    if q is None:
        raise TypeError(f"an angle is a number, not {angle!r}")
    if q.denominator != 1 or q.numerator % 15:
        return None
    return q.numerator


def cos_deg(angle: Any) -> Number:
    """cos of an angle in degrees: exact for multiples of 15°, a float otherwise.

    >>> cos_deg(30), cos_deg(135), cos_deg(-60), cos_deg(15)
    (Surd<√3/2>, Surd<-√2/2>, Fraction(1, 2), Surd<√2/4 + √6/4>)
    >>> round(cos_deg(10), 6)
    0.984808
    """
    whole = _multiple_of_15(angle)
    if whole is None:
        return math.cos(math.radians(float(angle)))
    deg = whole % 360
    if deg > 180:  # cos is even about 0° and 360°
        deg = 360 - deg
    if deg > 90:   # cos(180° − θ) = −cos θ
        return normalize(-_COS_FIRST_QUADRANT[180 - deg])
    return normalize(_COS_FIRST_QUADRANT[deg])


def sin_deg(angle: Any) -> Number:
    """sin of an angle in degrees: exact for multiples of 15°, a float otherwise.

    >>> sin_deg(30), sin_deg(-90), sin_deg(240), round(sin_deg(10), 6)
    (Fraction(1, 2), -1, Surd<-√3/2>, 0.173648)
    """
    if _multiple_of_15(angle) is None:
        return math.sin(math.radians(float(angle)))
    return cos_deg(90 - Fraction(angle))


def sqrt(q: Any) -> Number:
    """√q for a rational q >= 0: exact when q is a square times 1, 2, 3 or 6 (√12 = 2√3,
    √(1/2) = √2/2), else a float.

    >>> sqrt(12), sqrt(Fraction(1, 2)), sqrt(9), round(sqrt(5), 6)
    (Surd<2√3>, Surd<√2/2>, 3, 2.236068)
    """
    r = _rational(q)
    if r is None:
        return math.sqrt(float(q))
    if r < 0:
        raise ValueError(f"square root of a negative number: {r}")
    # √(n/d) = √(n·d)/d, and n·d = k²·m with m square-free
    m = r.numerator * r.denominator
    for free, unit in ((1, 1), (2, SQRT2), (3, SQRT3), (6, SQRT6)):
        if m % free == 0:
            k = math.isqrt(m // free)
            if k * k == m // free:
                return normalize(Fraction(k, r.denominator) * unit)
    return math.sqrt(float(r))
