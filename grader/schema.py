"""The JSON Schema (draft 2020-12) that problem files obey.

The shipped file ``problems/problem.schema.json`` is generated from the kinds' own
``given`` and ``options`` schemas, so each kind is still defined in one place; a test
checks that the file is up to date. Regenerate with ``python -m grader.schema``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

SCHEMA_ID = "https://cg-grader.invalid/schemas/problem.schema.json"
SCHEMA_FILE = Path(__file__).resolve().parent.parent / "problems" / "problem.schema.json"

_SHARE = {"type": "number", "minimum": 0, "maximum": 1}


def build_problem_schema() -> dict[str, Any]:
    """The problem schema, assembled from `reference.KINDS`."""
    from reference import KINDS

    kinds = sorted(KINDS)
    branches = []
    defs: dict[str, Any] = {}
    for name in kinds:
        kind = KINDS[name]
        defs[f"given_{name}"] = dict(kind.given_schema)
        defs[f"options_{name}"] = dict(kind.options_schema)
        branches.append({
            "if": {"properties": {"kind": {"const": name}}, "required": ["kind"]},
            "then": {"properties": {
                "given": {"$ref": f"#/$defs/given_{name}"},
                "options": {"$ref": f"#/$defs/options_{name}"},
            }},
        })
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "CG autograder problem",
        "description": "One question of the problem bank: the kind of algorithm, its given "
                       "values, conventions (options) and how it is marked. See SPEC.md.",
        "type": "object",
        "required": ["kind", "given"],
        "additionalProperties": False,
        "properties": {
            "id": {"type": "string", "pattern": "^[a-z0-9]+(-[a-z0-9]+)*$", "maxLength": 100,
                   "description": "unique, kebab-case; defaults to the file stem"},
            "title": {"type": "string", "maxLength": 200},
            "statement": {"type": "string", "maxLength": 10000,
                          "description": "the question as the students see it"},
            "source": {"type": "string", "maxLength": 200,
                       "description": "where the question comes from, e.g. 'Unit 1 Q13b'"},
            "kind": {"enum": kinds},
            "given": {"type": "object"},
            "options": {"type": "object"},
            "marks": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000},
            "rubric": {
                "type": "object",
                "additionalProperties": False,
                "properties": {
                    "setup": _SHARE,
                    "steps": _SHARE,
                    "result": _SHARE,
                    "follow_through": _SHARE,
                    "extra_row_penalty": {"type": "number", "minimum": 0, "maximum": 10},
                    "fields": {
                        "type": "object",
                        "additionalProperties": {"type": "number", "minimum": 0},
                    },
                    "require": {"type": "array", "items": {"type": "string"},
                                "uniqueItems": True},
                },
            },
            "tolerance": {
                "type": "object",
                "additionalProperties": False,
                "properties": {
                    "abs": {"type": "number", "minimum": 0},
                    "rel": {"type": "number", "minimum": 0},
                },
            },
        },
        "allOf": branches,
        "$defs": defs,
    }


def render_schema() -> str:
    return json.dumps(build_problem_schema(), indent=2, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if args == ["--check"]:
        current = SCHEMA_FILE.read_text(encoding="utf-8") if SCHEMA_FILE.exists() else ""
        if current != render_schema():
            print(f"{SCHEMA_FILE} is out of date: run python -m grader.schema", file=sys.stderr)
            return 1
        return 0
    SCHEMA_FILE.write_text(render_schema(), encoding="utf-8")
    print(f"wrote {SCHEMA_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
