"""Read one cell of a student's step table: a number, a point, a yes/no answer or a blank.

Students type cells by hand in CSV, JSON or spreadsheet files, so a cell may hold a
small worked calculation (``3 + 2*4 - 2*5 = 1``), a label and a value (``p1 = -6``),
a point (``(10, 19)``), typographic characters (``−½``, ``3√3``, ``cos 60°``) or a
yes/no answer.  This module reads such text with a small hand-written tokenizer and
recursive-descent parser; nothing in a cell is ever run as code.

Exact values stay exact: ``int`` when integral, ``fractions.Fraction`` otherwise.
Irrational results (``√2``, ``cos 30°``, anything with ``π``) are ``float``.

>>> parse_cell("p0 = 1 - 10 = -9")
-9
>>> parse_cell("2½")
Fraction(5, 2)
>>> parse_cell("(10, √9)")
(10, 3)
>>> format_value(parse_cell("√3/2"))
'0.866025'
"""

from __future__ import annotations

import math
import unicodedata
from dataclasses import dataclass
from fractions import Fraction

__all__ = [
    "MAX_BITS",
    "MAX_DEPTH",
    "MAX_DIGITS",
    "MAX_EXPONENT",
    "MAX_LENGTH",
    "CellError",
    "Number",
    "ParsedCell",
    "Value",
    "format_value",
    "parse_cell",
    "parse_cell_detailed",
]

MAX_LENGTH = 200
"""Longest cell text accepted, in characters."""
MAX_DEPTH = 40
"""Deepest nesting of parentheses (and of chained signs, roots and powers)."""
MAX_DIGITS = 30
"""Most digits in one number literal."""
MAX_EXPONENT = 64
"""Largest absolute value of an exponent."""
MAX_BITS = 4096
"""Largest numerator or denominator of an exact result, in bits."""
_MAX_SCI_EXPONENT = 1000  # largest |n| in a literal such as 1e-3

Number = int | Fraction | float
Value = int | Fraction | float | bool | tuple[int | Fraction | float, ...]


class CellError(ValueError):
    """A cell's text could not be read.

    ``message`` is short and meant for the student; ``offset`` is the 0-based index
    in the cell text of the character where the problem is.

    >>> err = CellError("unexpected character '#'", 4)
    >>> str(err), err.offset
    ("unexpected character '#'", 4)
    """

    def __init__(self, message: str, offset: int) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset

    def __reduce__(self) -> tuple[type[CellError], tuple[str, int]]:
        return (CellError, (self.message, self.offset))


class _SyntaxError(CellError):
    """The text of a part is not an expression (such a part may be a label)."""


@dataclass(frozen=True)
class ParsedCell:
    """The result of reading one cell.

    ``value`` is the cell's value (``None`` when blank).  For a worked cell
    ``a = b = c``, ``parts`` holds the value of each part, with ``None`` for a part
    that is a label such as ``p1``; for any other cell it is ``(value,)``.
    ``text`` is the original, unstripped text.

    >>> parse_cell_detailed("p1 = 4 - 10 = -6").parts
    (None, -6, -6)
    """

    value: Value | None
    parts: tuple[Value | None, ...]
    text: str


# ---------------------------------------------------------------------------
# Characters


_DIGITS = "0123456789"
# Invisible characters that are ignored like whitespace (str.isspace() covers U+00A0).
_INVISIBLE = "\u200b\u200c\u200d\u200e\u200f\u2060\ufeff\u00ad"
_QUOTES = {'"': '"', "'": "'", "\u201c": "\u201d", "\u2018": "\u2019"}
_BLANKS = {"", "-", "\u2013", "\u2014", "n/a", "na"}
_BOOLEANS = {"true": True, "false": False, "yes": True, "no": False}
_EQUALS = "=\u2248"  # '=' and '≈'
_APPROX = "\u2248"
_OPERATORS = {
    "+": "+",
    "-": "-",
    "\u2212": "-",  # − minus sign
    "\u2013": "-",  # – en dash
    "*": "*",
    "\u00d7": "*",  # ×
    "\u00b7": "*",  # · middle dot
    "\u22c5": "*",  # ⋅ dot operator
    "\u2217": "*",  # ∗ asterisk operator
    "/": "/",
    "\u00f7": "/",  # ÷
    "\u2044": "/",  # ⁄ fraction slash (between two integers it makes one fraction)
    "^": "^",
}
_EXPONENT_SIGNS = "+-\u2212"
_OPEN = {"(": ")", "[": "]"}
_CLOSE = ")]"
_SEPARATORS = ",;"
_SQRT = "\u221a"  # √
_DEGREES = "\u00b0\u00ba\u02da"  # ° and the look-alikes º and ˚
_FRACTION_SLASH = "\u2044"
_VULGAR = {
    "\u00bd": Fraction(1, 2),
    "\u2153": Fraction(1, 3),
    "\u2154": Fraction(2, 3),
    "\u00bc": Fraction(1, 4),
    "\u00be": Fraction(3, 4),
    "\u2155": Fraction(1, 5),
    "\u2156": Fraction(2, 5),
    "\u2157": Fraction(3, 5),
    "\u2158": Fraction(4, 5),
    "\u2159": Fraction(1, 6),
    "\u215a": Fraction(5, 6),
    "\u2150": Fraction(1, 7),
    "\u215b": Fraction(1, 8),
    "\u215c": Fraction(3, 8),
    "\u215d": Fraction(5, 8),
    "\u215e": Fraction(7, 8),
    "\u2151": Fraction(1, 9),
    "\u2152": Fraction(1, 10),
}
_SUPERSCRIPT_DIGITS = {
    "\u2070": "0",
    "\u00b9": "1",
    "\u00b2": "2",
    "\u00b3": "3",
    "\u2074": "4",
    "\u2075": "5",
    "\u2076": "6",
    "\u2077": "7",
    "\u2078": "8",
    "\u2079": "9",
}
_SUPERSCRIPT_SIGNS = {"\u207a": "+", "\u207b": "-"}
_TRIG = ("sin", "cos", "tan")
_PI = ("pi", "\u03c0")
_KNOWN_WORDS = {*_TRIG, *_PI, "sqrt", *_BOOLEANS}


def _is_space(ch: str) -> bool:
    return ch.isspace() or ch in _INVISIBLE


def _is_word_char(ch: str) -> bool:
    return (ch.isalpha() or ch == "_") and ch not in _DEGREES


def _show(ch: str) -> str:
    if ch.isprintable() and not ch.isspace():
        return f"'{ch}'"
    name = unicodedata.name(ch, "")
    return f"U+{ord(ch):04X}" + (f" ({name})" if name else "")


# ---------------------------------------------------------------------------
# Tokens


@dataclass(frozen=True)
class _Token:
    kind: str  # num frac sup op open close sep sqrt deg word err
    text: str
    offset: int
    end: int
    value: object = None


def _lex(text: str, start: int, end: int) -> list[_Token]:
    """Split ``text[start:end]`` into tokens; a bad character becomes an ``err`` token."""
    tokens: list[_Token] = []
    i = start
    while i < end:
        ch = text[i]
        if _is_space(ch):
            i += 1
        elif ch in _DIGITS or (ch == "." and i + 1 < end and text[i + 1] in _DIGITS):
            token = _lex_number(text, i, end)
            tokens.append(token)
            i = token.end
        elif ch in _VULGAR:
            tokens.append(_Token("num", ch, i, i + 1, _VULGAR[ch]))
            i += 1
        elif ch in _SUPERSCRIPT_DIGITS or ch in _SUPERSCRIPT_SIGNS:
            k = i + 1 if ch in _SUPERSCRIPT_SIGNS else i
            digits = ""
            while k < end and text[k] in _SUPERSCRIPT_DIGITS:
                digits += _SUPERSCRIPT_DIGITS[text[k]]
                k += 1
            if not digits:
                tokens.append(_Token("err", ch, i, i + 1, f"unexpected character {_show(ch)}"))
                i += 1
                continue
            sign = -1 if _SUPERSCRIPT_SIGNS.get(ch) == "-" else 1
            tokens.append(_Token("sup", text[i:k], i, k, sign * int(digits)))
            i = k
        elif ch == "*" and i + 1 < end and text[i + 1] == "*":
            tokens.append(_Token("op", "**", i, i + 2, "^"))
            i += 2
        elif ch in _OPERATORS:
            tokens.append(_Token("op", ch, i, i + 1, _OPERATORS[ch]))
            i += 1
        elif ch in _OPEN:
            tokens.append(_Token("open", ch, i, i + 1))
            i += 1
        elif ch in _CLOSE:
            tokens.append(_Token("close", ch, i, i + 1))
            i += 1
        elif ch in _SEPARATORS:
            tokens.append(_Token("sep", ch, i, i + 1))
            i += 1
        elif ch == _SQRT:
            tokens.append(_Token("sqrt", ch, i, i + 1))
            i += 1
        elif ch in _DEGREES:
            tokens.append(_Token("deg", ch, i, i + 1))
            i += 1
        elif _is_word_char(ch):
            k = i + 1
            while k < end and _is_word_char(text[k]):
                k += 1
            tokens.append(_Token("word", text[i:k], i, k))
            i = k
        else:
            tokens.append(_Token("err", ch, i, i + 1, f"unexpected character {_show(ch)}"))
            i += 1
    return tokens


def _scan_digits(text: str, k: int, end: int) -> int:
    while k < end and text[k] in _DIGITS:
        k += 1
    return k


def _lex_number(text: str, start: int, end: int) -> _Token:
    """One number literal: ``12``, ``.5``, ``5.``, ``1.5e3``, ``2½`` or ``1⁄2``."""
    k = _scan_digits(text, start, end)
    whole = text[start:k]
    fraction = ""
    plain_integer = True
    if k < end and text[k] == ".":
        plain_integer = False
        f_end = _scan_digits(text, k + 1, end)
        fraction = text[k + 1 : f_end]
        k = f_end
    exponent = 0
    exponent_digits = ""
    if k < end and text[k] in "eE":
        m = k + 1
        sign = 1
        if m < end and text[m] in _EXPONENT_SIGNS:
            sign = 1 if text[m] == "+" else -1
            m += 1
        if m < end and text[m] in _DIGITS:
            e_end = _scan_digits(text, m, end)
            exponent_digits = text[m:e_end]
            exponent = sign * int(exponent_digits)
            plain_integer = False
            k = e_end
    if len(whole) + len(fraction) + len(exponent_digits) > MAX_DIGITS:
        raise CellError(f"number has too many digits (more than {MAX_DIGITS})", start)
    if abs(exponent) > _MAX_SCI_EXPONENT:
        raise CellError("number too large", start)
    value = Fraction(int(whole + fraction or "0")) * Fraction(10) ** (exponent - len(fraction))

    if plain_integer and k < end and text[k] in _VULGAR:  # mixed number: 2½
        value += _VULGAR[text[k]]
        return _Token("num", text[start : k + 1], start, k + 1, value)
    if (
        plain_integer and k + 1 < end and text[k] == _FRACTION_SLASH and text[k + 1] in _DIGITS
    ):  # 1⁄2 is one number
        d_end = _scan_digits(text, k + 1, end)
        if d_end - (k + 1) > MAX_DIGITS:
            raise CellError(f"number has too many digits (more than {MAX_DIGITS})", k + 1)
        denominator = Fraction(int(text[k + 1 : d_end]))
        return _Token("frac", text[start:d_end], start, d_end, (value, denominator, k))
    return _Token("num", text[start:k], start, k, value)


# ---------------------------------------------------------------------------
# Syntax tree


@dataclass(frozen=True)
class _Num:
    offset: int
    value: Fraction | float


@dataclass(frozen=True)
class _Neg:
    offset: int
    operand: _Node


@dataclass(frozen=True)
class _Bin:
    offset: int
    op: str
    left: _Node
    right: _Node


@dataclass(frozen=True)
class _Pow:
    offset: int
    base: _Node
    exponent: _Node


@dataclass(frozen=True)
class _Sqrt:
    offset: int
    operand: _Node


@dataclass(frozen=True)
class _Trig:
    offset: int
    name: str
    angle: _Node


@dataclass(frozen=True)
class _Point:
    offset: int
    items: tuple[_Node, ...]


_Node = _Num | _Neg | _Bin | _Pow | _Sqrt | _Trig | _Point


def _number(node: _Node) -> _Node:
    """``node`` itself, unless it is a point (which cannot take part in arithmetic)."""
    if isinstance(node, _Point):
        raise _SyntaxError("a point cannot be used in a calculation", node.offset)
    return node


class _Parser:
    """Recursive descent over the tokens of one '='-separated part.

    part    := expr                      (a point only as a whole part)
    expr    := term (('+' | '-') term)*
    term    := unary (('*' | '/') unary | <implicit *> power)*
    unary   := ('+' | '-') unary | power
    power   := postfix ('^' unary)?
    postfix := atom (superscript | '°')*
    atom    := number | group | '√' root | 'sqrt' root | trig | 'pi'
    """

    def __init__(self, tokens: list[_Token], end: int) -> None:
        self.tokens = tokens
        self.pos = 0
        self.end = end
        self.depth = 0

    def peek(self) -> _Token | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def advance(self) -> _Token:
        token = self.tokens[self.pos]
        self.pos += 1
        return token

    def enter(self, offset: int) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise CellError(f"too deeply nested (more than {MAX_DEPTH} levels)", offset)

    def leave(self) -> None:
        self.depth -= 1

    def unexpected(self, token: _Token, *, operand: bool = False) -> _SyntaxError:
        if token.kind == "err":
            return _SyntaxError(str(token.value), token.offset)
        if token.kind in ("num", "frac") and not operand:
            return _SyntaxError(f"missing operator before '{token.text}'", token.offset)
        if token.kind == "close" and not operand:
            return _SyntaxError(f"unmatched '{token.text}'", token.offset)
        if token.kind == "sep" and not operand and self.depth == 0:
            return _SyntaxError(
                f"unexpected '{token.text}' (write a point in parentheses, like (x, y))",
                token.offset,
            )
        return _SyntaxError(f"unexpected '{token.text}'", token.offset)

    def parse(self) -> _Node:
        node = self.expr()
        token = self.peek()
        if token is not None:
            raise self.unexpected(token)
        return node

    def _is_op(self, token: _Token | None, ops: str) -> bool:
        return token is not None and token.kind == "op" and str(token.value) in ops

    def expr(self) -> _Node:
        node = self.term()
        while self._is_op(token := self.peek(), "+-"):
            assert token is not None
            self.advance()
            right = self.term()
            node = _Bin(token.offset, str(token.value), _number(node), _number(right))
        return node

    def term(self) -> _Node:
        node = self.unary()
        while (token := self.peek()) is not None:
            if self._is_op(token, "*/"):
                self.advance()
                right = self.unary()
                node = _Bin(token.offset, str(token.value), _number(node), _number(right))
            elif token.kind in ("open", "sqrt", "word"):  # 2(3+1), 3√3, 2 cos 60
                right = self.power()
                node = _Bin(token.offset, "*", _number(node), _number(right))
            else:
                break
        return node

    def unary(self) -> _Node:
        token = self.peek()
        if self._is_op(token, "+-"):
            assert token is not None
            self.advance()
            self.enter(token.offset)
            operand = _number(self.unary())
            self.leave()
            return _Neg(token.offset, operand) if token.value == "-" else operand
        return self.power()

    def power(self) -> _Node:
        base = self.postfix()
        token = self.peek()
        if self._is_op(token, "^"):
            assert token is not None
            self.advance()
            self.enter(token.offset)
            exponent = self.unary()
            self.leave()
            return _Pow(token.offset, _number(base), _number(exponent))
        return base

    def postfix(self) -> _Node:
        node = self.atom()
        degree_seen = False
        while (token := self.peek()) is not None:
            if token.kind == "sup":
                self.advance()
                exponent = _Num(token.offset, Fraction(int(str(token.value))))
                node = _Pow(token.offset, _number(node), exponent)
            elif token.kind == "deg" and not degree_seen:  # 90° is 90
                self.advance()
                degree_seen = True
                node = _number(node)
            else:
                break
        return node

    def atom(self) -> _Node:
        token = self.peek()
        if token is None:
            raise _SyntaxError("unexpected end of cell", self.end)
        if token.kind == "num":
            self.advance()
            assert isinstance(token.value, Fraction)
            return _Num(token.offset, token.value)
        if token.kind == "frac":
            self.advance()
            numerator, denominator, slash = token.value  # type: ignore[misc]
            return _Bin(slash, "/", _Num(token.offset, numerator), _Num(slash + 1, denominator))
        if token.kind == "open":
            return self.group()
        if token.kind == "sqrt":
            self.advance()
            return _Sqrt(token.offset, self.root_operand(token))
        if token.kind == "word":
            return self.word()
        raise self.unexpected(token, operand=True)

    def root_operand(self, root: _Token) -> _Node:
        """What '√' or 'sqrt' applies to: the next atom (or a signed operand, √-4)."""
        self.enter(root.offset)
        operand = self.unary() if self._is_op(self.peek(), "+-") else self.atom()
        self.leave()
        return _number(operand)

    def word(self) -> _Node:
        token = self.advance()
        name = token.text.lower()
        if name in _PI:
            return _Num(token.offset, math.pi)
        if name == "sqrt":
            return _Sqrt(token.offset, self.root_operand(token))
        if name in _TRIG:
            self.enter(token.offset)
            square = None
            if (nxt := self.peek()) is not None and nxt.kind == "sup":  # sin²30
                square = self.advance()
            nxt = self.peek()
            angle = self.group() if nxt is not None and nxt.kind == "open" else self.unary()
            self.leave()
            node: _Node = _Trig(token.offset, name, _number(angle))
            if square is not None:
                exponent = _Num(square.offset, Fraction(int(str(square.value))))
                node = _Pow(square.offset, node, exponent)
            return node
        if name in _BOOLEANS:
            raise _SyntaxError(f"'{token.text}' can only be the whole cell", token.offset)
        raise _SyntaxError(f"unknown word '{token.text}'", token.offset)

    def group(self) -> _Node:
        """``( expr )`` or a point ``( expr , expr [, ...] )``; also with ``[ ]`` and ``;``."""
        opening = self.advance()
        close = _OPEN[opening.text]
        self.enter(opening.offset)
        nxt = self.peek()
        if nxt is not None and nxt.kind == "close":
            raise _SyntaxError("empty parentheses", opening.offset)
        items = [self.expr()]
        separator: str | None = None
        while (token := self.peek()) is not None and token.kind == "sep":
            if separator is None:
                separator = token.text
            elif token.text != separator:
                raise _SyntaxError("a point uses either ',' or ';', not both", token.offset)
            self.advance()
            nxt = self.peek()
            if nxt is None or nxt.kind in ("close", "sep"):
                raise _SyntaxError(f"missing number after '{token.text}'", token.offset)
            items.append(self.expr())
        token = self.peek()
        if token is None:
            raise _SyntaxError(f"unexpected end of cell (missing '{close}')", self.end)
        if token.kind != "close":
            raise self.unexpected(token)
        if token.text != close:
            raise _SyntaxError(f"expected '{close}' but found '{token.text}'", token.offset)
        self.advance()
        self.leave()
        if separator is None:
            return items[0]
        for item in items:
            if isinstance(item, _Point):
                raise _SyntaxError("points may not nest", item.offset)
        return _Point(opening.offset, tuple(items))


def _parse_part(text: str, start: int, end: int) -> _Node:
    tokens = _lex(text, start, end)
    if len(tokens) == 1 and tokens[0].kind == "word":
        word = tokens[0]
        if word.text.lower() not in _KNOWN_WORDS:
            raise _SyntaxError(f"'{word.text}' is not a number", word.offset)
    return _Parser(tokens, tokens[-1].end if tokens else start).parse()


# ---------------------------------------------------------------------------
# Evaluation


def _finish(value: Fraction | float, offset: int) -> Fraction | float:
    """Reject infinities and exact results too large to work with."""
    if isinstance(value, float):
        if not math.isfinite(value):
            raise CellError("number too large", offset)
    elif value.numerator.bit_length() > MAX_BITS or value.denominator.bit_length() > MAX_BITS:
        raise CellError("number too large", offset)
    return value


def _normalize(value: Fraction | float) -> int | Fraction | float:
    if isinstance(value, float):
        return value + 0.0  # -0.0 becomes 0.0
    return value.numerator if value.denominator == 1 else value


def _evaluate(node: _Node) -> Value:
    if isinstance(node, _Point):
        return tuple(_normalize(_eval(item)) for item in node.items)
    return _normalize(_eval(node))


def _eval(node: _Node) -> Fraction | float:
    try:
        if isinstance(node, _Num):
            return node.value
        if isinstance(node, _Neg):
            return -_eval(node.operand)
        if isinstance(node, _Bin):
            return _binary(node.op, _eval(node.left), _eval(node.right), node.offset)
        if isinstance(node, _Pow):
            return _power(_eval(node.base), _eval(node.exponent), node.offset)
        if isinstance(node, _Sqrt):
            return _sqrt(_eval(node.operand), node.offset)
        if isinstance(node, _Trig):
            return _trig(node.name, _eval(node.angle), node.offset)
    except OverflowError:
        raise CellError("number too large", node.offset) from None
    except ZeroDivisionError:
        raise CellError("division by zero", node.offset) from None
    raise _SyntaxError("a point cannot be used in a calculation", node.offset)


def _binary(op: str, a: Fraction | float, b: Fraction | float, offset: int) -> Fraction | float:
    if op == "+":
        result = a + b
    elif op == "-":
        result = a - b
    elif op == "*":
        result = a * b
    else:
        if b == 0:
            raise CellError("division by zero", offset)
        result = a / b
    return _finish(result, offset)


def _too_large_exponent(offset: int) -> CellError:
    return CellError(f"number too large (exponents are limited to {MAX_EXPONENT})", offset)


def _power(base: Fraction | float, exponent: Fraction | float, offset: int) -> Fraction | float:
    if abs(exponent) > MAX_EXPONENT:
        raise _too_large_exponent(offset)
    if isinstance(base, Fraction) and isinstance(exponent, Fraction):
        if exponent.denominator == 1:
            return _integer_power(base, exponent.numerator, offset)
        exact = _exact_root_power(base, exponent, offset)
        if exact is not None:
            return exact
    return _float_power(float(base), exponent, offset)


def _integer_power(base: Fraction, exponent: int, offset: int) -> Fraction:
    if base == 0 and exponent < 0:
        raise CellError("division by zero", offset)
    bits = max(base.numerator.bit_length(), base.denominator.bit_length())
    if (bits - 1) * abs(exponent) > MAX_BITS:  # a lower bound on the result's size
        raise CellError("number too large", offset)
    result = _finish(base**exponent, offset)
    assert isinstance(result, Fraction)
    return result


def _integer_root(n: int, k: int) -> int:
    """The integer part of the ``k``-th root of ``n`` (``n >= 0``, ``k >= 2``)."""
    if n < 2:
        return n
    if k >= n.bit_length():
        return 1
    x = 1 << -(-n.bit_length() // k)  # at least the root
    while True:
        y = ((k - 1) * x + n // x ** (k - 1)) // k
        if y >= x:
            return x
        x = y


def _exact_root_power(base: Fraction, exponent: Fraction, offset: int) -> Fraction | None:
    """``base ** exponent`` when the result is rational, else None (4^(1/2) = 2)."""
    q = exponent.denominator
    if base < 0 and q % 2 == 0:
        return None
    numerator, denominator = abs(base.numerator), base.denominator
    root_n = _integer_root(numerator, q)
    if root_n**q != numerator:
        return None
    root_d = _integer_root(denominator, q)
    if root_d**q != denominator:
        return None
    root = Fraction(-root_n if base < 0 else root_n, root_d)
    return _integer_power(root, exponent.numerator, offset)


def _float_power(base: float, exponent: Fraction | float, offset: int) -> float:
    if base == 0 and exponent < 0:
        raise CellError("division by zero", offset)
    if base < 0:
        if isinstance(exponent, Fraction) and exponent.denominator % 2 == 1:
            magnitude = (-base) ** float(exponent)  # an odd root of a negative number
            result = -magnitude if exponent.numerator % 2 else magnitude
        elif isinstance(exponent, float) and exponent.is_integer():
            result = base**exponent
        else:
            raise CellError("cannot raise a negative number to a fractional power", offset)
    else:
        result = base ** float(exponent)
    value = _finish(result, offset)
    assert isinstance(value, float)
    return value


def _sqrt(value: Fraction | float, offset: int) -> Fraction | float:
    if value < 0:
        raise CellError("square root of a negative number", offset)
    if isinstance(value, Fraction):
        root_n = math.isqrt(value.numerator)
        root_d = math.isqrt(value.denominator)
        if root_n * root_n == value.numerator and root_d * root_d == value.denominator:
            return Fraction(root_n, root_d)
        return _finish(math.sqrt(float(value)), offset)
    return math.sqrt(value)


_SIN_OF = {
    0: Fraction(0),
    30: Fraction(1, 2),
    45: math.sqrt(2) / 2,
    60: math.sqrt(3) / 2,
    90: Fraction(1),
}
_TAN_OF = {0: Fraction(0), 30: math.sqrt(3) / 3, 45: Fraction(1), 60: math.sqrt(3)}


def _special_angle(name: str, degrees: int) -> Fraction | float | None:
    """sin/cos/tan of a whole angle in [0, 360) when it is a multiple of 30° or 45°."""
    if name == "cos":
        name, degrees = "sin", (90 - degrees) % 360
    if name == "sin":
        sign = 1
        if degrees >= 180:
            sign, degrees = -1, degrees - 180
        if degrees > 90:
            degrees = 180 - degrees
        value = _SIN_OF.get(degrees)
    else:
        degrees %= 180
        sign = 1
        if degrees > 90:
            sign, degrees = -1, 180 - degrees
        value = _TAN_OF.get(degrees)
    return None if value is None else sign * value


def _trig(name: str, angle: Fraction | float, offset: int) -> Fraction | float:
    """sin, cos or tan of an angle in degrees."""
    reduced = angle % 360
    if name == "tan" and reduced % 180 == 90:
        raise CellError(f"tan({format_value(_normalize(angle))}°) is undefined", offset)
    if isinstance(reduced, Fraction) and reduced.denominator == 1:
        special = _special_angle(name, reduced.numerator)
        if special is not None:
            return special
    function = {"sin": math.sin, "cos": math.cos, "tan": math.tan}[name]
    return _finish(function(math.radians(float(reduced))), offset)


# ---------------------------------------------------------------------------
# Public functions


def _strip(text: str) -> tuple[int, int]:
    """Bounds of ``text`` without surrounding space and one pair of surrounding quotes."""
    start, end = 0, len(text)

    def strip_space() -> None:
        nonlocal start, end
        while start < end and _is_space(text[start]):
            start += 1
        while end > start and _is_space(text[end - 1]):
            end -= 1

    strip_space()
    if end - start >= 2 and _QUOTES.get(text[start]) == text[end - 1]:
        start, end = start + 1, end - 1
        strip_space()
    return start, end


def _read(text: str) -> tuple[Value | None, tuple[Value | None, ...]]:
    if len(text) > MAX_LENGTH:
        raise CellError(
            f"cell is too long ({len(text)} characters, at most {MAX_LENGTH})", MAX_LENGTH
        )
    start, end = _strip(text)
    body = text[start:end].lower()
    if body in _BLANKS:
        return None, (None,)
    if body in _BOOLEANS:
        return _BOOLEANS[body], (_BOOLEANS[body],)
    if text[start] == "=":
        raise CellError("formula cells are not read; type the value", start)

    # Split on '=' and '≈': (start, end, offset of the sign before the part).
    segments: list[tuple[int, int, int]] = []
    segment_start, sign = start, -1
    for k in range(start, end):
        if text[k] in _EQUALS:
            segments.append((segment_start, k, sign))
            segment_start, sign = k + 1, k
    segments.append((segment_start, end, sign))
    if text[start] == _APPROX:  # "≈ 0.87" reads as 0.87
        segments.pop(0)

    parts: list[Value | None] = []
    for index, (s, e, sign) in enumerate(segments):
        last = index == len(segments) - 1
        if all(_is_space(ch) for ch in text[s:e]):
            if last:
                raise CellError(f"missing value after '{text[sign]}'", sign)
            raise CellError(f"empty part between '{text[sign]}' and '{text[e]}'", e)
        if last:
            parts.append(_evaluate(_parse_part(text, s, e)))
            continue
        try:
            node = _parse_part(text, s, e)
        except _SyntaxError:
            parts.append(None)  # a label such as p1 or P(k+1)
            continue
        parts.append(_evaluate(node))
    return parts[-1], tuple(parts)


def parse_cell_detailed(text: str) -> ParsedCell:
    """Read a cell's text into its value and the values of the parts of a worked cell.

    Raises `CellError` (with the offending character's offset) when the text cannot
    be read.

    >>> cell = parse_cell_detailed("3 + 2*4 - 2*5 = 1")
    >>> cell.value, cell.parts
    (1, (1, 1))
    >>> parse_cell_detailed("P(k+1) = cos 60°").parts
    (None, Fraction(1, 2))
    """
    if not isinstance(text, str):
        raise TypeError(f"cell text must be a str, not {type(text).__name__}")
    try:
        value, parts = _read(text)
    except CellError as err:
        if type(err) is CellError:
            raise
        raise CellError(err.message, err.offset) from None
    return ParsedCell(value, parts, text)


def parse_cell(text: str) -> Value | None:
    """Read a cell's text into its value: a number, a point, a bool, or None if blank.

    >>> parse_cell("5.5"), parse_cell("3√4"), parse_cell("Yes"), parse_cell("n/a")
    (Fraction(11, 2), 6, True, None)
    >>> parse_cell("cos 30")
    0.8660254037844386
    >>> try:
    ...     parse_cell("1 + #")
    ... except CellError as err:
    ...     print(err, "at", err.offset)
    unexpected character '#' at 4
    """
    return parse_cell_detailed(text).value


def _format_fraction(value: Fraction) -> str:
    if value.denominator == 1:
        return str(value.numerator)
    rest, twos, fives = value.denominator, 0, 0
    while rest % 2 == 0:
        rest, twos = rest // 2, twos + 1
    while rest % 5 == 0:
        rest, fives = rest // 5, fives + 1
    if rest == 1:  # a finite decimal
        places = max(twos, fives)
        scaled = abs(value.numerator) * 10**places // value.denominator
        whole, decimals = divmod(scaled, 10**places)
        if len(str(whole)) + places <= MAX_DIGITS:
            sign = "-" if value < 0 else ""
            return f"{sign}{whole}.{decimals:0{places}d}"
    return f"{value.numerator}/{value.denominator}"


def _exact_irrational(value: object) -> bool:
    """An exact number of another type (reference.surd) that converts to float."""
    return not isinstance(value, (int, Fraction, float, str, bool, tuple)) and hasattr(
        value, "__float__")


def format_value(value: Value | None) -> str:
    """Canonical text for a value; `parse_cell` reads it back (floats to 6 digits).

    >>> format_value(Fraction(13, 2)), format_value(Fraction(1, 3)), format_value(7)
    ('6.5', '1/3', '7')
    >>> format_value((10, 19)), format_value(True), format_value(0.8660254037844386)
    ('(10, 19)', 'TRUE', '0.866025')
    """
    if value is None:
        return ""
    if isinstance(value, str):
        return value  # a name, such as a point's label
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, tuple) and value and all(isinstance(r, tuple) for r in value):
        # a matrix, row by row
        return "[" + "; ".join(", ".join(format_value(v) for v in row) for row in value) + "]"
    if isinstance(value, tuple):
        for item in value:
            if isinstance(item, (bool, tuple)) or not (
                    isinstance(item, (int, Fraction, float)) or _exact_irrational(item)):
                raise TypeError(f"a point's components must be numbers, not {item!r}")
        return "(" + ", ".join(format_value(item) for item in value) + ")"
    if _exact_irrational(value):
        return str(value)  # an exact surd prints itself in the cell grammar (3√3 - 9/2)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, Fraction):
        return _format_fraction(value)
    if isinstance(value, float):
        text = format(value, ".6g")
        return "0" if text == "-0" else text
    raise TypeError(f"cannot format a {type(value).__name__} as a cell")
