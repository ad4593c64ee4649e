"""Tests for grader.yamlsafe: safe, bounded YAML loading with source marks."""

from __future__ import annotations

import math
import string
import time
from fractions import Fraction
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.errors import ProblemError
from grader.yamlsafe import load_yaml, locate


def load(text: str | bytes, **kwargs: Any) -> Any:
    return load_yaml(text, source="p.yaml", **kwargs)[0]


def error(text: str | bytes, **kwargs: Any) -> ProblemError:
    with pytest.raises(ProblemError) as info:
        load_yaml(text, source="p.yaml", **kwargs)
    return info.value


def assert_same(actual: Any, expected: Any) -> None:
    """Equal, and of exactly the same types all the way down (Fraction(3) is not 3)."""
    assert type(actual) is type(expected), (actual, expected)
    if isinstance(expected, dict):
        assert list(actual) == list(expected)
        for key in expected:
            assert_same(actual[key], expected[key])
    elif isinstance(expected, list):
        assert len(actual) == len(expected)
        for a, e in zip(actual, expected, strict=True):
            assert_same(a, e)
    else:
        assert actual == expected


def all_paths(value: Any, path: tuple = ()) -> list[tuple]:
    paths = [path]
    if isinstance(value, dict):
        for key, item in value.items():
            paths += all_paths(item, path + (key,))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            paths += all_paths(item, path + (i,))
    return paths


PROBLEM = """\
# Unit 1, question 13b
id: dda-13b
kind: dda_line
title: "DDA from (2, 3) to (10, 8)"
given:
  start: [2, 3]
  end:
    - 10
    - 8
  step: 0.5
options:
  rounding: half_up
  show_table: yes
  note: null
marks: 5
statement: |
  Use the DDA algorithm.
"""


# --------------------------------------------------------------------------- values


def test_problem_document_round_trips_with_exact_types() -> None:
    assert_same(load(PROBLEM), {
        "id": "dda-13b",
        "kind": "dda_line",
        "title": "DDA from (2, 3) to (10, 8)",
        "given": {"start": [2, 3], "end": [10, 8], "step": Fraction(1, 2)},
        "options": {"rounding": "half_up", "show_table": True, "note": None},
        "marks": 5,
        "statement": "Use the DDA algorithm.\n",
    })


@pytest.mark.parametrize(("text", "expected"), [
    ("0.1", Fraction(1, 10)),
    ("2.5e-1", Fraction(1, 4)),
    ("1_000.5", Fraction(2001, 2)),
    ("-1.25", Fraction(-5, 4)),
    ("+3.", Fraction(3)),
    (".5", Fraction(1, 2)),
    ("1.0e+3", Fraction(1000)),
    ("1:30.5", Fraction(181, 2)),
    ("!!float 3", Fraction(3)),
    ("!!float 1e3", Fraction(1000)),
    ("!!float -2E-2", Fraction(-1, 50)),
    ("0.30000000000000004", Fraction(30000000000000004, 10**17)),
])
def test_floats_are_exact_fractions(text: str, expected: Fraction) -> None:
    assert_same(load(f"x: {text}")["x"], expected)


def test_infinities_and_nan_are_floats() -> None:
    value = load("[.inf, -.inf, +.INF, .nan, .NaN]")
    assert all(type(v) is float for v in value)
    assert value[:3] == [math.inf, -math.inf, math.inf]
    assert math.isnan(value[3]) and math.isnan(value[4])


@pytest.mark.parametrize(("text", "expected"), [
    ("12", 12), ("-7", -7), ("+4", 4), ("0", 0), ("0x1F", 31), ("0b101", 5),
    ("1_000", 1000), ("010", 8), ("1:30", 90), ("!!int 0o17", 15), ("!!int '42'", 42),
    ("123456789012345678901234567890", 123456789012345678901234567890),
])
def test_ints(text: str, expected: int) -> None:
    assert_same(load(f"x: {text}")["x"], expected)


@pytest.mark.parametrize(("text", "expected"), [
    ("true", True), ("False", False), ("yes", True), ("off", False), ("!!bool 'on'", True),
    ("~", None), ("null", None), ("", None), ("!!null ''", None),
    ("'true'", "true"), ('"12"', "12"), ("!!str 12", "12"), ("1e3", "1e3"), ("-.5", "-.5"),
    ("0o17", "0o17"), ("=", "="),
])
def test_bools_nulls_and_strings_as_pyyaml(text: str, expected: Any) -> None:
    assert_same(load(f"x: {text}")["x"], expected)


@pytest.mark.parametrize("text", [
    "2024-01-01", "2001-12-14t21:59:43.10-05:00", "2001-12-14 21:59:43.10 -5",
])
def test_timestamp_like_scalars_stay_strings(text: str) -> None:
    assert yaml.safe_load(f"x: {text}")["x"] != text  # PyYAML would make a datetime
    assert_same(load(f"x: {text}")["x"], text)


def test_aliased_values_are_independent_copies() -> None:
    value = load("a: &a [1, 2]\nb: *a\n")
    assert value == {"a": [1, 2], "b": [1, 2]}
    value["a"].append(3)
    assert value["b"] == [1, 2]


# --------------------------------------------------------------------------- marks


def test_marks_of_nested_paths() -> None:
    value, marks = load_yaml(PROBLEM, source="p.yaml")
    assert marks[()] == (2, 1)
    assert marks[("kind",)] == (3, 7)
    assert marks[("given", "start")] == (6, 10)
    assert marks[("given", "start", 1)] == (6, 14)
    assert marks[("given", "end", 0)] == (8, 7)
    assert marks[("given", "end", 1)] == (9, 7)
    assert marks[("options", "show_table")] == (13, 15)
    assert marks[("statement",)] == (16, 12)
    assert sorted(marks) == sorted(all_paths(value))


def test_block_collection_values_are_marked_at_their_key() -> None:
    _, marks = load_yaml(PROBLEM, source="p.yaml")
    assert marks[("given",)] == (5, 1)
    assert marks[("given", "end")] == (7, 3)
    assert marks[("options",)] == (11, 1)


def test_flow_collections_on_the_next_line_are_marked_where_they_start() -> None:
    _, marks = load_yaml("a:\n  [1, 2]\nb:\n  text\n", source="p.yaml")
    assert marks[("a",)] == (2, 3)
    assert marks[("b",)] == (4, 3)


def test_alias_values_are_marked_at_the_alias() -> None:
    _, marks = load_yaml("base: &b {x: 1}\nuse:\n  - *b\n", source="p.yaml")
    assert marks[("use", 0)] == (3, 5)
    assert marks[("use", 0, "x")] == (1, 14)  # inside the aliased content: the anchor


def test_locate_falls_back_to_the_nearest_parent() -> None:
    _, marks = load_yaml(PROBLEM, source="p.yaml")
    assert locate(marks, ("given", "start", 1)) == (6, 14)
    assert locate(marks, ("given", "radius")) == (5, 1)
    assert locate(marks, ["given", "end", 7, "x"]) == (7, 3)
    assert locate(marks, ("nothing", "here")) == (2, 1)
    assert locate(marks, ()) == (2, 1)
    assert locate(marks, ("given", ["unhashable"])) == (5, 1)
    assert locate({}, ("given",)) is None


# --------------------------------------------------------------------------- bounds


def billion_laughs() -> str:
    lines = ["a: &a [" + ", ".join(['"lol"'] * 9) + "]"]
    names = "abcdefghi"
    for prev, name in zip(names, names[1:], strict=False):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def test_billion_laughs_is_refused_fast() -> None:
    text = billion_laughs()
    started = time.perf_counter()
    err = error(text)
    elapsed = time.perf_counter() - started
    assert elapsed < 0.5
    assert "YAML bomb" in err.message and "more than 100000" in err.message
    assert err.line == 6  # f: the first anchor whose expansion passes the budget


def test_every_alias_visit_counts_against_the_node_budget() -> None:
    # root 1 + key 'a' 1 + [1, 2, 3] 4 + key 'b' 1 + list 1 + three copies of 4 = 20
    text = "a: &a [1, 2, 3]\nb: [*a, *a, *a]\n"
    assert load(text, max_nodes=20)["b"] == [[1, 2, 3]] * 3
    assert "YAML bomb" in error(text, max_nodes=19).message


def test_too_many_written_values_are_refused_while_parsing() -> None:
    text = "[" + ", ".join(["1"] * 30) + "]"
    assert len(load(text, max_nodes=31)) == 30
    err = error(text, max_nodes=30)
    assert err.message == "too many values (more than 30)"
    assert (err.line, err.column) == (1, 89)  # the 31st node: the 30th item


def test_merged_content_counts_against_the_node_budget() -> None:
    text = "a: &a {x: 1, y: 2}\nb: {<<: [*a, *a, *a, *a]}\n"
    assert load(text)["b"] == {"x": 1, "y": 2}
    assert "YAML bomb" in error(text, max_nodes=20).message


@pytest.mark.parametrize("text", ["a: &a [1, *a]\n", "a: &a {x: {y: *a}}\n", "&a {<<: *a}\n"])
def test_recursive_alias_is_refused(text: str) -> None:
    err = error(text)
    assert "recursive alias" in err.message
    assert err.line == 1


def test_deep_nesting_is_refused_without_recursion_error() -> None:
    err = error("[" * 200 + "]" * 200)
    assert "nesting is too deep" in err.message
    assert (err.line, err.column) == (1, 101)
    block = "".join("  " * i + f"k{i}:\n" for i in range(150)) + "  " * 150 + "v\n"
    assert "nesting is too deep" in error(block).message
    assert "nesting is too deep" in error("[" * 5000 + "]" * 5000).message


def test_nesting_of_100_is_accepted() -> None:
    value = load("[" * 100 + "]" * 100)
    for _ in range(99):
        value = value[0]
    assert value == []


def test_deep_nesting_through_aliases_is_refused() -> None:
    lines = ["a0: &a0 []"] + [f"a{i}: &a{i} [*a{i - 1}]" for i in range(1, 120)]
    err = error("\n".join(lines))
    assert "nesting is too deep through aliases" in err.message


def test_oversize_input_is_refused_before_parsing() -> None:
    text = "]" * 2_000_000  # not even YAML: the size is checked first
    assert str(error(text)) == "p.yaml: file is too large (2000000 bytes, at most 1048576)"
    assert error(text.encode()).message.startswith("file is too large (2000000 bytes")
    assert error("é" * 600_000).message == "file is too large (1200000 bytes, at most 1048576)"
    assert load("a: 1", max_bytes=4) == {"a": 1}
    assert error("a: 1", max_bytes=3).message == "file is too large (4 bytes, at most 3)"


# --------------------------------------------------------------------------- refusals


def test_python_tags_are_refused_and_nothing_runs(tmp_path: Path) -> None:
    target = tmp_path / "pwned-yamlsafe-test"
    texts = [
        f"given: !!python/object/apply:os.system ['echo pwned > {target}']\n",
        f"given: !!python/object/new:os.system ['echo pwned > {target}']\n",
        "given: !!python/name:os.system\n",
        f"- !!python/object/apply:subprocess.check_call [['touch', '{target}']]\n",
    ]
    for text in texts:
        err = error(text)
        assert "is not allowed (plain YAML only)" in err.message
        assert "!!python/" in err.message
        assert err.line == 1
    err = error(texts[0])
    assert err.message == "tag '!!python/object/apply:os.system' is not allowed (plain YAML only)"
    assert not target.exists()


@pytest.mark.parametrize(("value", "tag"), [
    ("!!binary aGVsbG8=", "!!binary"),
    ("!!set {a, b}", "!!set"),
    ("!!omap [{a: 1}]", "!!omap"),
    ("!!pairs [{a: 1}]", "!!pairs"),
    ("!!timestamp 2024-01-01", "!!timestamp"),
    ("!foo bar", "!foo"),
    ("!<tag:example.com,2000:thing> 1", "tag:example.com,2000:thing"),
])
def test_non_standard_tags_are_refused(value: str, tag: str) -> None:
    err = error(f"kind: dda_line\ngiven: {value}\n")
    assert err.message == f"tag '{tag}' is not allowed (plain YAML only)"
    assert (err.line, err.column) == (2, 8)


@pytest.mark.parametrize(("text", "message"), [
    ("x: !!str [1]", "tag '!!str' cannot be used on a list"),
    ("x: !!int {a: 1}", "tag '!!int' cannot be used on a mapping"),
    ("x: !!seq abc", "tag '!!seq' cannot be used on a single value"),
    ("x: !!int abc", "invalid int value 'abc'"),
    ("x: !!int ''", "invalid int value ''"),
    ("x: !!bool maybe", "invalid bool value 'maybe'"),
    ("x: !!float 1/3", "invalid float value '1/3'"),
    ("x: !!float .", "invalid float value '.'"),
    ("x: !!float 1e99999", "float value '1e99999' is out of range (exponent beyond 1000)"),
    ("x: " + "9" * 1001, "number is too long (1001 characters, at most 1000)"),
])
def test_invalid_scalars_are_refused(text: str, message: str) -> None:
    err = error(text)
    assert err.message == message
    assert (err.line, err.column) == (1, 4)


def test_duplicate_key_names_both_lines() -> None:
    err = error("kind: dda_line\ngiven:\n  start: [0, 0]\n  end: [1, 1]\n  start: [2, 2]\n")
    assert str(err) == "p.yaml:5:3: duplicate key 'start' (first at line 3)"
    assert error("a: 1\nb: 2\n1: x\n1.0: y\n").message == "duplicate key '1.0' (first at line 3)"


@pytest.mark.parametrize("text", ["? [1, 2]\n: x\n", "{? {a: 1} : x}", "a: &k [1]\n*k : 2\n"])
def test_collection_keys_are_refused(text: str) -> None:
    assert "a mapping key must be a single value" in error(text).message


@pytest.mark.parametrize(("text", "expected"), [
    ("a: b: c\n", "p.yaml:1:5: YAML syntax error: mapping values are not allowed here"),
    ("a: [1, 2\nb: 3\n", "p.yaml:2:2: YAML syntax error: expected ',' or ']', but got ':'"
     " (while parsing a flow sequence at line 1)"),
    ("a:\n  - 1\n - 2\n", "p.yaml:3:2: YAML syntax error: expected <block end>, but found"
     " '<block sequence start>' (while parsing a block mapping at line 1)"),
    ("a: 'x\n", "p.yaml:2:1: YAML syntax error: found unexpected end of stream"
     " (while scanning a quoted scalar at line 1)"),
    ("a: *nope\n", "p.yaml:1:4: YAML error: found undefined alias 'nope'"),
    ("a: &x 1\nb: &x 2\n", "p.yaml:2:4: YAML error: found duplicate anchor 'x' (first at line 1)"),
    ("a: ok\nb: \x07\n", "p.yaml:2:4: YAML syntax error: character U+0007 is not allowed in"
     " YAML text"),
])
def test_syntax_errors_give_path_line_column(text: str, expected: str) -> None:
    assert str(error(text)) == expected


def test_not_utf8() -> None:
    err = error(b"kind: dda_line\ntitle: caf\xe9\n")
    assert str(err) == "p.yaml:2:11: not UTF-8 text (byte 0xe9 cannot be decoded)"


def test_byte_order_marks() -> None:
    value, marks = load_yaml(b"\xef\xbb\xbfa: 1\n", source="p.yaml")
    assert value == {"a": 1} and marks[("a",)] == (1, 4)
    assert load("\ufeffa: 1\n") == {"a": 1}
    assert load("a: é\n".encode("utf-16")) == {"a": "é"}
    assert load("a: é\n".encode("utf-32")) == {"a": "é"}
    assert "not valid UTF-16 text" in error(b"\xff\xfea").message


@pytest.mark.parametrize("text", ["", b"", "\n\n  \n", "# only\n# comments\n", "---\n", "\ufeff"])
def test_empty_file(text: str | bytes) -> None:
    assert str(error(text)) == "p.yaml: the file is empty"


def test_an_explicit_null_document_is_not_empty() -> None:
    assert load("~\n") is None


@pytest.mark.parametrize(("text", "line"), [
    ("a: 1\n---\nb: 2\n", 2), ("---\na: 1\n...\n---\nb: 2\n", 4), ("a: 1\n---\n", 2),
])
def test_more_than_one_document(text: str, line: int) -> None:
    err = error(text)
    assert err.message == "more than one YAML document (only one is allowed)"
    assert err.line == line


def test_wrong_argument_type_is_a_type_error() -> None:
    with pytest.raises(TypeError):
        load_yaml(12, source="p.yaml")  # type: ignore[arg-type]


# --------------------------------------------------------------------------- merge keys


MERGE = """\
base: &base
  x: 1
  y: 2
  z: 3
extra: &extra {y: 20, w: 40}
one:
  <<: *base
  y: 200
list:
  x: 100
  <<: [*extra, *base]
"""


def test_merge_keys_follow_pyyaml() -> None:
    value = load(MERGE)
    assert value["one"] == {"x": 1, "y": 200, "z": 3}
    assert value["list"] == {"x": 100, "y": 20, "w": 40, "z": 3}
    assert value == yaml.safe_load(MERGE)


def test_merged_values_are_marked_where_written() -> None:
    value, marks = load_yaml(MERGE, source="p.yaml")
    assert marks[("one", "x")] == (2, 6)
    assert marks[("one", "y")] == (8, 6)  # the explicit key wins, and so does its mark
    assert marks[("list", "y")] == (5, 19)
    assert marks[("list", "z")] == (4, 6)
    assert sorted(marks) == sorted(all_paths(value))


@pytest.mark.parametrize("text", ["a: {<<: 1}", "a: {<<: [1]}", "a: {<<: [[{x: 1}]]}"])
def test_merge_of_a_non_mapping_is_refused(text: str) -> None:
    assert "a merge key '<<' needs a mapping or a list of mappings" in error(text).message


# --------------------------------------------------------------------------- properties


SAFE_TEXT = st.text(alphabet=string.ascii_letters + string.digits + " _-.", max_size=12)
JSON_LIKE = st.recursive(
    st.none() | st.booleans() | st.integers(-(10**30), 10**30) | SAFE_TEXT
    | st.floats(allow_nan=False),
    lambda inner: st.lists(inner, max_size=5) | st.dictionaries(SAFE_TEXT, inner, max_size=5),
    max_leaves=30,
)


def expected_value(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isinf(value) else Fraction(repr(value))
    if isinstance(value, list):
        return [expected_value(v) for v in value]
    if isinstance(value, dict):
        return {k: expected_value(v) for k, v in value.items()}
    return value


@settings(deadline=None, max_examples=150, database=None)
@given(JSON_LIKE, st.booleans())
def test_safe_dump_round_trips(value: Any, flow: bool) -> None:
    text = yaml.safe_dump(value, default_flow_style=flow, sort_keys=False)
    loaded, marks = load_yaml(text, source="p.yaml")
    expected = expected_value(value)
    assert loaded == expected
    assert_same(loaded, expected)
    assert sorted(marks, key=repr) == sorted(all_paths(loaded), key=repr)


@settings(deadline=None, max_examples=200, database=None)
@given(st.one_of(st.text(max_size=60), st.binary(max_size=60),
                 st.text(alphabet="[]{}:-,&*!|>'\"#?<= \n\tab1.", max_size=60)))
def test_only_problem_errors_escape(data: str | bytes) -> None:
    try:
        load_yaml(data, source="p.yaml")
    except ProblemError as err:
        assert str(err).startswith("p.yaml")
