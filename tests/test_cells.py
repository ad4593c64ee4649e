"""Tests for grader.cells: the safe parser of step-table cells."""

from __future__ import annotations

import builtins
import dataclasses
import io
import math
import pickle
import time
import tokenize
import unicodedata
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

import grader.cells as cells
from grader.cells import CellError, ParsedCell, format_value, parse_cell, parse_cell_detailed

SQRT3_2 = math.sqrt(3) / 2


def check(actual: object, expected: object) -> None:
    """Equal value and the same type (int vs Fraction vs float), also inside points."""
    assert type(actual) is type(expected), (actual, expected)
    if isinstance(expected, tuple):
        assert isinstance(actual, tuple)
        assert len(actual) == len(expected), (actual, expected)
        for a, e in zip(actual, expected, strict=True):
            check(a, e)
    elif isinstance(expected, float):
        assert actual == pytest.approx(expected, rel=1e-12, abs=1e-12)
    else:
        assert actual == expected


# ---------------------------------------------------------------------------
# Values of plain cells

NUMBERS = [
    ("7", 7),
    ("-7", -7),
    ("+7", 7),
    ("007", 7),
    ("0", 0),
    ("-0", 0),
    ("5.5", F(11, 2)),
    ("0.1", F(1, 10)),
    (".5", F(1, 2)),
    ("5.", 5),
    ("5.50", F(11, 2)),
    ("2.0", 2),
    ("-2.25", F(-9, 4)),
    ("1e-3", F(1, 1000)),
    ("1.5e3", 1500),
    ("2E-2", F(1, 50)),
    ("1e+2", 100),
    ("2.5e-1", F(1, 4)),
    ("123456789012345678901234567890", 123456789012345678901234567890),
]

UNICODE_OPERATORS = [
    ("\u22123", -3),  # − minus sign
    ("\u20133", -3),  # – en dash
    ("5 \u2212 2", 3),
    ("5\u20132", 3),
    ("2\u00d73", 6),  # ×
    ("2\u00b73", 6),  # ·
    ("2\u22c53", 6),  # ⋅
    ("6\u00f74", F(3, 2)),  # ÷
    ("2**3", 8),
    ("2^3", 8),
    ("7/2", F(7, 2)),
    ("6/3", 2),
    ("0.1 + 0.2", F(3, 10)),
]

PRECEDENCE = [
    ("2+3*4", 14),
    ("(2+3)*4", 20),
    ("2*3+4", 10),
    ("10-4-3", 3),
    ("100/10/5", 2),
    ("2^3^2", 512),
    ("(2^3)^2", 64),
    ("2**3**2", 512),
    ("-2^2", -4),
    ("(-2)^2", 4),
    ("-2**2", -4),
    ("2^-1", F(1, 2)),
    ("-2^-2", F(-1, 4)),
    ("2*3^2", 18),
    ("-3\u00b2", -9),
    ("2+-3", -1),
    ("2--3", 5),
    ("- -3", 3),
    ("6/2(1+2)", 9),  # implicit multiplication has the precedence of '*'
    ("2^3\u00b2", 512),
    ("3\u00b2^2", 81),
    ("1/2*4", 2),
    ("2*-3", -6),
]

WHITESPACE_AND_QUOTES = [
    (" 3 + 4 ", 7),
    ("3+ 4", 7),
    ("3\t+\n4", 7),
    ("\u00a07\u00a0", 7),
    ("\u200b7\u200b", 7),
    ("\ufeff7", 7),
    ("3\u00a0+\u00a04", 7),
    ("'7'", 7),
    ('"7"', 7),
    ("\u201c7\u201d", 7),
    ("  ' 7 '  ", 7),
    ('"2.5"', F(5, 2)),
]

IMPLICIT_MULTIPLICATION = [
    ("2(3+1)", 8),
    ("(1+2)(3)", 9),
    ("2 sqrt(4)", 4),
    ("3\u221a4", 6),
    ("2[3]", 6),
    ("2(3)(4)", 24),
    ("3\u221a3", 3 * math.sqrt(3)),
    ("2 sqrt(2)", 2 * math.sqrt(2)),
    ("2\u03c0", 2 * math.pi),
    ("2 cos 60", 1),
    ("2cos(60)", 1),
    ("sin 30 cos 60", F(1, 4)),
    ("-2(3)", -6),
]

BRACKETS = [
    ("[2+3]*2", 10),
    ("[(1+1)]", 2),
    ("(5)", 5),
    ("((5))", 5),
    ("(((1+2)*3))", 9),
]

VULGAR_FRACTIONS = [
    ("\u00bd", F(1, 2)),
    ("2\u00bd", F(5, 2)),
    ("-\u00bd", F(-1, 2)),
    ("\u2212\u00bd", F(-1, 2)),
    ("-2\u00bd", F(-5, 2)),
    ("\u00be", F(3, 4)),
    ("1\u2153", F(4, 3)),
    ("2\u2154", F(8, 3)),
    ("\u00bd+\u00bd", 1),
    ("\u00bd\u00b2", F(1, 4)),
    ("3 * \u00bc", F(3, 4)),
    ("1\u20442", F(1, 2)),  # fraction slash
    ("3\u20444", F(3, 4)),
    ("-1\u20442", F(-1, 2)),
    ("(1+1)\u20444", F(1, 2)),  # not between two integers: an ordinary '/'
    ("2^1\u20442", math.sqrt(2)),  # 1⁄2 is one number
]

SUPERSCRIPTS = [
    ("3\u00b2", 9),
    ("2\u00b3", 8),
    ("2\u00b9\u2070", 1024),
    ("10\u207b\u00b2", F(1, 100)),
    ("(1+1)\u00b2", 4),
    ("\u221a2\u00b2", 2.0000000000000004),  # √ takes the atom 2, then ² squares √2
    ("(1/2)\u00b3", F(1, 8)),
    ("5\u2070", 1),
]

ROOTS = [
    ("\u221a4", 2),
    ("\u221a(9/4)", F(3, 2)),
    ("\u221a0.25", F(1, 2)),
    ("\u221a0", 0),
    ("sqrt(16)", 4),
    ("SQRT(16)", 4),
    ("sqrt 9", 3),
    ("sqrt(2)", math.sqrt(2)),
    ("\u221a2", math.sqrt(2)),
    ("\u221a3/2", SQRT3_2),
    ("\u221a(3)/2", SQRT3_2),
    ("1 + \u221a4", 3),
    ("\u221a\u221a16", 2),
    ("\u221a(2)*\u221a(2)", 2.0000000000000004),
    ("\u221a4\u00bd", math.sqrt(4.5)),  # a mixed number is one atom
]

POWERS = [
    ("4^(1/2)", 2),
    ("4^0.5", 2),
    ("8^(2/3)", 4),
    ("(-8)^(1/3)", -2),
    ("(-8)^(2/3)", 4),
    ("(9/4)^(-1/2)", F(2, 3)),
    ("(1/8)^(1/3)", F(1, 2)),
    ("2^(1/2)", math.sqrt(2)),
    ("2^0.5", math.sqrt(2)),
    ("(-2)^3", -8),
    ("(2/3)^2", F(4, 9)),
    ("2^64", 2**64),
    ("0^0", 1),
    ("2^\u03c0", 2**math.pi),
    ("(-27)^(1/3) + 1", -2),
]

TRIG = [
    ("sin 30", F(1, 2)),
    ("sin(30)", F(1, 2)),
    ("sin(30\u00b0)", F(1, 2)),
    ("sin 30\u00b0", F(1, 2)),
    ("sin30", F(1, 2)),
    ("cos 60\u00b0", F(1, 2)),
    ("cos60", F(1, 2)),
    ("cos(60)", F(1, 2)),
    ("cos 90", 0),
    ("cos 0", 1),
    ("cos 180", -1),
    ("cos 120", F(-1, 2)),
    ("cos 240", F(-1, 2)),
    ("cos(-60)", F(1, 2)),
    ("sin 180", 0),
    ("sin 270", -1),
    ("sin 150", F(1, 2)),
    ("sin(-30)", F(-1, 2)),
    ("sin -30", F(-1, 2)),
    ("sin 390", F(1, 2)),
    ("sin 0", 0),
    ("tan 0", 0),
    ("tan 45", 1),
    ("tan(45\u00b0)", 1),
    ("tan 135", -1),
    ("tan 225", 1),
    ("tan 180", 0),
    ("SIN(30)", F(1, 2)),
    ("Cos 60", F(1, 2)),
    ("sin(30)^2", F(1, 4)),
    ("sin(30)\u00b2", F(1, 4)),
    ("sin\u00b230", F(1, 4)),
    ("2sin30", 1),
    ("cos 60 * 2", 1),
    ("sin(15+15)", F(1, 2)),
    ("sin 30 + cos 60", 1),
    ("cos 30", SQRT3_2),
    ("sin 60", SQRT3_2),
    ("sin 45", math.sqrt(2) / 2),
    ("cos 135", -math.sqrt(2) / 2),
    ("tan 60", math.sqrt(3)),
    ("tan 30", math.sqrt(3) / 3),
    ("sin 10", math.sin(math.radians(10))),
    ("cos 22.5", math.cos(math.radians(22.5))),
    ("tan 10", math.tan(math.radians(10))),
    ("cos(\u03c0)", math.cos(math.radians(math.pi))),
    ("10 cos 30", 10 * SQRT3_2),
]

DEGREES_AND_PI = [
    ("90\u00b0", 90),
    ("45.5\u00b0", F(91, 2)),
    ("(30+60)\u00b0", 90),
    ("-90\u00b0", -90),
    ("pi", math.pi),
    ("PI", math.pi),
    ("\u03c0", math.pi),
    ("\u03c0/2", math.pi / 2),
    ("2\u03c0", 2 * math.pi),
]


@pytest.mark.parametrize(
    ("text", "expected"),
    NUMBERS
    + UNICODE_OPERATORS
    + PRECEDENCE
    + WHITESPACE_AND_QUOTES
    + IMPLICIT_MULTIPLICATION
    + BRACKETS
    + VULGAR_FRACTIONS
    + SUPERSCRIPTS
    + ROOTS
    + POWERS
    + TRIG
    + DEGREES_AND_PI,
)
def test_number_value(text: str, expected: object) -> None:
    check(parse_cell(text), expected)


@pytest.mark.parametrize("char", "½⅓⅔¼¾⅕⅖⅗⅘⅙⅚⅛⅜⅝⅞")
def test_every_vulgar_fraction(char: str) -> None:
    expected = F(unicodedata.numeric(char)).limit_denominator(10)
    check(parse_cell(char), expected)
    check(parse_cell("1" + char), 1 + expected)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("TRUE", True),
        ("true", True),
        ("False", False),
        ("FALSE", False),
        ("Yes", True),
        ("YES", True),
        (" no ", False),
        ("No", False),
        ("'TRUE'", True),
        ('"no"', False),
        ("\u00a0yes\u00a0", True),
    ],
)
def test_boolean(text: str, expected: bool) -> None:
    value = parse_cell(text)
    assert type(value) is bool
    assert value is expected


@pytest.mark.parametrize(
    "text",
    [
        "",
        "   ",
        "\t\n",
        "-",
        "\u2013",
        "\u2014",
        " - ",
        "n/a",
        "N/A",
        "NA",
        "na",
        "\u00a0",
        '""',
        "''",
        "\u200b",
    ],
)
def test_blank(text: str) -> None:
    cell = parse_cell_detailed(text)
    assert cell.value is None
    assert cell.parts == (None,)
    assert cell.text == text


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("(10, 19)", (10, 19)),
        ("(10,19)", (10, 19)),
        ("[10, 19]", (10, 19)),
        ("(10; 19)", (10, 19)),
        ("[10;19]", (10, 19)),
        ("( -1.5 , \u221a3/2 )", (F(-3, 2), SQRT3_2)),
        ("(1, 2, 3)", (1, 2, 3)),
        ("(2.5, 0)", (F(5, 2), 0)),
        ("(\u22121, \u22122)", (-1, -2)),
        ("(3+1, 2*2)", (4, 4)),
        ("(\u00bd, cos 60)", (F(1, 2), F(1, 2))),
        ("((1, 2))", (1, 2)),
        ("' (1, 2) '", (1, 2)),
        ("(1, 2, 3, 1)", (1, 2, 3, 1)),
        ("(-0, 0.0)", (0, 0)),
    ],
)
def test_point(text: str, expected: tuple[object, ...]) -> None:
    check(parse_cell(text), expected)


@pytest.mark.parametrize(
    ("text", "value", "parts"),
    [
        ("3 + 2*4 - 2*5 = 1", 1, (1, 1)),
        ("4 + 2*4 - 2*4 = 4", 4, (4, 4)),
        ("p1 = -6", -6, (None, -6)),
        ("p0 = 1 - 10 = -9", -9, (None, -9, -9)),
        ("p_k+1 = 3", 3, (None, 3)),
        ("p_(k+1) = 4 - 2 = 2", 2, (None, 2, 2)),
        ("P(k+1) = 2", 2, (None, 2)),
        ("d1 = 5", 5, (None, 5)),
        ("x' = 5", 5, (None, 5)),
        ("\u0394x = 2.5", F(5, 2), (None, F(5, 2))),
        ("2+2 = 5", 5, (4, 5)),  # parts are recorded, not checked against each other
        ("(3+1, 2) = (4, 2)", (4, 2), ((4, 2), (4, 2))),
        ("P1 = (4, 2)", (4, 2), (None, (4, 2))),
        ("\u221a3/2 \u2248 0.866", F(433, 500), (SQRT3_2, F(433, 500))),
        ("x \u2248 0.5", F(1, 2), (None, F(1, 2))),
        ("\u2248 0.5", F(1, 2), (F(1, 2),)),  # a leading ≈ is dropped
        ("7", 7, (7,)),
        ("yes", True, (True,)),
        ("p1=-6", -6, (None, -6)),
        ("x = 1 = y = 2", 2, (None, 1, None, 2)),
    ],
)
def test_worked_cell(text: str, value: object, parts: tuple[object, ...]) -> None:
    cell = parse_cell_detailed(text)
    check(cell.value, value)
    check(cell.parts, parts)
    assert cell.text == text
    check(parse_cell(text), value)


def test_parsed_cell_is_frozen() -> None:
    cell = parse_cell_detailed(" 7 ")
    assert cell == ParsedCell(7, (7,), " 7 ")
    with pytest.raises(dataclasses.FrozenInstanceError):
        cell.value = 8  # type: ignore[misc]


# ---------------------------------------------------------------------------
# Errors

ERRORS = [
    ("#", "unexpected character '#'", 0),
    ("3 + #", "unexpected character '#'", 4),
    ('"#"', "unexpected character '#'", 1),
    ("5\x07", "unexpected character U+0007", 1),
    ("3 +", "unexpected end of cell", 3),
    ("3 + ", "unexpected end of cell", 3),
    ("(3 + 4", "unexpected end of cell (missing ')')", 6),
    ("sin", "unexpected end of cell", 3),
    ("\u221a", "unexpected end of cell", 1),
    ("six", "'six' is not a number", 0),
    ("foo", "'foo' is not a number", 0),
    (" Seven ", "'Seven' is not a number", 1),
    ("2 foo", "unknown word 'foo'", 2),
    ("3 + foo", "unknown word 'foo'", 4),
    ("3x4", "unknown word 'x'", 1),
    ("=3+4", "formula cells are not read; type the value", 0),
    ("  =3+4", "formula cells are not read; type the value", 2),
    ("=A1", "formula cells are not read", 0),
    ("p1 =", "missing value after '='", 3),
    ("p1 = ", "missing value after '='", 3),
    ("1 \u2248", "missing value after '\u2248'", 2),
    ("1 == 1", "empty part between '=' and '='", 3),
    ("p1 = six", "'six' is not a number", 5),
    ("3 = 4 = p", "'p' is not a number", 8),
    ("x = TRUE", "'TRUE' can only be the whole cell", 4),
    ("TRUE + 1", "'TRUE' can only be the whole cell", 0),
    ("\u221a-4", "square root of a negative number", 0),
    ("\u221a(1-2)", "square root of a negative number", 0),
    ("sqrt(-1)", "square root of a negative number", 0),
    ("1 + \u221a(0 - \u03c0)", "square root of a negative number", 4),
    ("1/0", "division by zero", 1),
    ("1/(2-2)", "division by zero", 1),
    ("1\u20440", "division by zero", 1),
    ("0^-1", "division by zero", 1),
    ("1/0 = 5", "division by zero", 1),  # an earlier part that fails to evaluate
    ("tan 90", "tan(90°) is undefined", 0),
    ("tan(270\u00b0)", "tan(270°) is undefined", 0),
    ("tan(-90)", "tan(-90°) is undefined", 0),
    ("2 + tan 90", "is undefined", 4),
    ("(-1)^(1/2)", "cannot raise a negative number to a fractional power", 4),
    ("(-2)^\u03c0", "cannot raise a negative number to a fractional power", 4),
    ("9^9^9", "number too large", 1),
    ("2^65", "number too large", 1),
    ("2^-65", "number too large", 1),
    ("(2^64)^64", "number too large", 6),
    ("2^64^64", "number too large", 1),
    (
        "10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 *"
        " 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64 * 10^64",
        "number too large",
        None,
    ),
    ("1e1001", "number too large", 0),
    ("1" * 31, "number has too many digits (more than 30)", 0),
    ("2 + 0." + "0" * 30, "number has too many digits", 4),
    ("(1, 2]", "expected ')' but found ']'", 5),
    ("[1)", "expected ']' but found ')'", 2),
    ("1)", "unmatched ')'", 1),
    ("()", "empty parentheses", 0),
    ("2 + []", "empty parentheses", 4),
    ("(1+)", "unexpected ')'", 3),
    ("2 3", "missing operator before '3'", 2),
    ("2 \u00bd", "missing operator before '\u00bd'", 2),
    ("5.5.5", "missing operator before '.5'", 3),
    ("(2)3", "missing operator before '3'", 3),
    ("2 * * 3", "unexpected '*'", 4),
    ("*3", "unexpected '*'", 0),
    ("\u00b0", "unexpected '\u00b0'", 0),
    ("90\u00b0\u00b0", "unexpected '\u00b0'", 3),
    ("\u00b2", "unexpected '\u00b2'", 0),
    ("2\u207b", "unexpected character '\u207b'", 1),
    ("(1, (2, 3))", "points may not nest", 4),
    ("(TRUE, 1)", "'TRUE' can only be the whole cell", 1),
    ("(1, no)", "'no' can only be the whole cell", 4),
    ("(1, 2) + 1", "a point cannot be used in a calculation", 0),
    ("2(1, 2)", "a point cannot be used in a calculation", 1),
    ("-(1, 2)", "a point cannot be used in a calculation", 1),
    ("sin(30, 60)", "a point cannot be used in a calculation", 3),
    ("(1, 2; 3)", "a point uses either ',' or ';', not both", 5),
    ("(1,)", "missing number after ','", 2),
    ("(1,,2)", "missing number after ','", 2),
    ("1, 2", "unexpected ',' (write a point in parentheses, like (x, y))", 1),
    ("1,5", "unexpected ','", 1),
    ("50%", "unexpected character '%'", 2),
    ("\u2014 5", "unexpected character '\u2014'", 0),
]


@pytest.mark.parametrize(("text", "message", "offset"), ERRORS)
def test_error(text: str, message: str, offset: int | None) -> None:
    with pytest.raises(CellError) as info:
        parse_cell(text)
    err = info.value
    assert type(err) is CellError
    assert isinstance(err, ValueError)
    assert message in err.message
    assert str(err) == err.message
    if offset is not None:
        assert err.offset == offset
    assert 0 <= err.offset <= len(text)


def test_error_offsets_point_into_the_original_text() -> None:
    text = '  "3 + $"  '
    with pytest.raises(CellError) as info:
        parse_cell(text)
    assert text[info.value.offset] == "$"


def test_cell_error_pickles() -> None:
    err = pickle.loads(pickle.dumps(CellError("unexpected end of cell", 3)))
    assert (err.message, err.offset, str(err)) == (
        "unexpected end of cell",
        3,
        "unexpected end of cell",
    )


def test_non_string_is_a_type_error() -> None:
    with pytest.raises(TypeError):
        parse_cell(7)  # type: ignore[arg-type]


# ---------------------------------------------------------------------------
# Code-looking input

CODE = [
    "__import__('os').system('x')",
    'os.system("rm -rf /")',
    "lambda: 1",
    "{{7*7}}",
    "${7*7}",
    "__import__",
    "().__class__.__bases__[0].__subclasses__()",
    "exec('1')",
    "eval('1+1')",
    "open('/etc/passwd').read()",
    "import os",
    "1; import os",
    "[x for x in (1,)]",
    "7*7 = {{7*7}}",
    "p1 = __import__('os')",
    "%(x)s",
    "<script>alert(1)</script>",
    "1 if 1 else 2",
    "0x10",
    "1_000",
    "f'{1}'",
    "b'1'",
    "True",  # is a boolean, parsed as such (not Python's True)
]


@pytest.mark.parametrize("text", CODE)
def test_code_is_never_run(text: str, monkeypatch: pytest.MonkeyPatch) -> None:
    def forbidden(*args: object, **kwargs: object) -> None:
        raise AssertionError("the parser called a code-running builtin")

    for name in ("eval", "exec", "compile"):
        monkeypatch.setattr(builtins, name, forbidden)
    if text == "True":
        assert parse_cell(text) is True
        return
    with pytest.raises(CellError) as info:
        parse_cell(text)
    assert 0 <= info.value.offset < len(text)


def test_module_has_no_code_running_calls() -> None:
    source = Path(cells.__file__).read_text(encoding="utf-8")
    names = {
        tok.string
        for tok in tokenize.generate_tokens(io.StringIO(source).readline)
        if tok.type == tokenize.NAME
    }
    assert not names & {"eval", "exec", "compile", "literal_eval", "__import__", "getattr"}


# ---------------------------------------------------------------------------
# Limits: each must fail fast

LIMITS = [
    ("1+" * 100 + "1", "cell is too long (201 characters, at most 200)", 200),
    ("1" * 10_000, "cell is too long (10000 characters, at most 200)", 200),
    (" " * 201, "cell is too long (201 characters, at most 200)", 200),
    ("(" * 100 + "1" + ")" * 100, "cell is too long", 200),
    ("(" * 41 + "1" + ")" * 41, "too deeply nested (more than 40 levels)", 40),
    ("[" * 50 + "1" + "]" * 50, "too deeply nested", 40),
    ("-" * 60 + "1", "too deeply nested", 40),
    ("\u221a" * 60 + "16", "too deeply nested", 40),
    ("2" + "^2" * 60, "too deeply nested", None),
    ("p = " + "(" * 45 + "1" + ")" * 45 + " = 1", "too deeply nested", None),
    ("9^9^9", "number too large", 1),
    ("9^9^9^9", "number too large", None),
    ("(((2^64)^64)^64)^64", "number too large", None),
    ("99^64^64", "number too large", None),
    ("1e999999", "number too large", 0),
    ("9" * 31 + "^64", "too many digits", 0),
    ("(9^64)^(9^64)", "number too large", None),
    ("2^64.5", "number too large", None),
    ("(\u03c0*10^60)^6", "number too large", None),  # float overflow
]


@pytest.mark.parametrize(("text", "message", "offset"), LIMITS)
def test_limits_fail_fast(text: str, message: str, offset: int | None) -> None:
    began = time.perf_counter()
    with pytest.raises(CellError) as info:
        parse_cell(text)
    assert time.perf_counter() - began < 1.0
    assert message in info.value.message
    if offset is not None:
        assert info.value.offset == offset


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("(" * 40 + "1" + ")" * 40, 1),
        ("1+" * 99 + "1", 100),  # 199 characters
        (" " * 190 + "7", 7),
        ("2^64 * 2^64", 2**128),
        ("(2^64)^63", 2**4032),
        ("(1/2)^64", F(1, 2**64)),
        ("1" * 30, int("1" * 30)),
        ("1e1000", 10**1000),
        ("-" * 39 + "1", -1),
    ],
)
def test_within_limits(text: str, expected: object) -> None:
    check(parse_cell(text), expected)


# ---------------------------------------------------------------------------
# format_value

FORMATS = [
    (None, ""),
    (7, "7"),
    (-7, "-7"),
    (0, "0"),
    (F(13, 2), "6.5"),
    (F(1, 10), "0.1"),
    (F(-1, 8), "-0.125"),
    (F(5, 4), "1.25"),
    (F(1, 3), "1/3"),
    (F(-1, 3), "-1/3"),
    (F(22, 7), "22/7"),
    (F(6, 3), "2"),
    (F(1, 2**40), "1/1099511627776"),  # the decimal would have 40 digits
    (SQRT3_2, "0.866025"),
    (math.pi, "3.14159"),
    (2.0, "2"),
    (-0.0, "0"),
    (0.1 + 0.2, "0.3"),
    (1234567.0, "1.23457e+06"),
    (True, "TRUE"),
    (False, "FALSE"),
    ((10, 19), "(10, 19)"),
    ((F(-3, 2), SQRT3_2), "(-1.5, 0.866025)"),
    ((1, F(1, 3), 0), "(1, 1/3, 0)"),
]


@pytest.mark.parametrize(("value", "text"), FORMATS)
def test_format_value(value: object, text: str) -> None:
    assert format_value(value) == text  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "value",
    [
        7,
        -7,
        0,
        F(13, 2),
        F(-1, 3),
        F(1, 2**40),
        F(10**20 + 1, 10**7),
        True,
        False,
        None,
        (10, 19),
        (F(-3, 2), 4),
        (1, 2, 3),
        (F(1, 3), F(-5, 8)),
    ],
)
def test_format_round_trip(value: object) -> None:
    check(parse_cell(format_value(value)), value)  # type: ignore[arg-type]


@pytest.mark.parametrize("value", [SQRT3_2, math.pi, 1e-7, 1234567.0, -2.5e10])
def test_format_float_is_close(value: float) -> None:
    back = parse_cell(format_value(value))
    assert float(back) == pytest.approx(value, rel=1e-5)  # type: ignore[arg-type]


def test_format_shows_names_matrices_and_exact_surds() -> None:
    class Surd:  # the shape of reference.surd's numbers: exact, printable, float-able
        def __float__(self) -> float:
            return 3 * math.sqrt(3) - 4.5

        def __str__(self) -> str:
            return "3√3 - 9/2"

    assert format_value("A") == "A"
    assert format_value(((1, 0), (F(1, 2), 1))) == "[1, 0; 0.5, 1]"
    assert format_value(Surd()) == "3√3 - 9/2"
    back = parse_cell(format_value(Surd()))
    assert float(back) == pytest.approx(float(Surd()))  # type: ignore[arg-type]
    assert format_value((Surd(), 1)) == "(3√3 - 9/2, 1)"


@pytest.mark.parametrize("value", [object(), [1, 2], ((1, 2), 3), (True, 1), 1j])
def test_format_rejects_other_types(value: object) -> None:
    with pytest.raises(TypeError):
        format_value(value)  # type: ignore[arg-type]


# ---------------------------------------------------------------------------
# Properties


def _exact(v: F) -> int | F:
    return v.numerator if v.denominator == 1 else v


@given(st.fractions(min_value=-(10**9), max_value=10**9, max_denominator=10**6))
def test_property_fraction_round_trip(v: F) -> None:
    check(parse_cell(format_value(v)), _exact(v))


@given(st.integers(min_value=-(10**30) + 1, max_value=10**30 - 1))
def test_property_int_round_trip(v: int) -> None:
    check(parse_cell(format_value(v)), v)


@given(
    st.integers(min_value=-(10**9), max_value=10**9),
    st.integers(min_value=0, max_value=12),
    st.integers(min_value=0, max_value=12),
)
def test_property_finite_decimal_round_trip(n: int, twos: int, fives: int) -> None:
    v = F(n, 2**twos * 5**fives)
    text = format_value(v)
    if v.denominator != 1:
        assert "/" not in text
    check(parse_cell(text), _exact(v))


@given(st.integers(), st.integers())
def test_property_integer_point(a: int, b: int) -> None:
    if len(str(abs(a))) > 30 or len(str(abs(b))) > 30:
        with pytest.raises(CellError):
            parse_cell(f"({a}, {b})")
        return
    check(parse_cell(f"({a}, {b})"), (a, b))
    check(parse_cell(f"[{a};{b}]"), (a, b))


@given(
    st.tuples(
        st.fractions(max_denominator=1000, min_value=-1000, max_value=1000),
        st.fractions(max_denominator=1000, min_value=-1000, max_value=1000),
    )
)
def test_property_point_round_trip(point: tuple[F, F]) -> None:
    check(parse_cell(format_value(point)), tuple(_exact(c) for c in point))


@given(st.text(max_size=60))
def test_property_any_text_is_a_value_or_a_cell_error(text: str) -> None:
    try:
        value = parse_cell(text)
    except CellError as err:
        assert 0 <= err.offset <= len(text)
        assert err.message
    else:
        assert value is None or isinstance(value, (int, F, float, bool, tuple))
