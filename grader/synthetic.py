"""Synthetic classes: answers with the mistakes real students make, for the demo and the
benchmarks.

Each answer is built from the problem's own algorithm: right, a slip carried forward
(one value off, then the kind's ``step`` run on from the wrong row), a mutant (a
recognised mistake of the kind run from the start), a missing or a repeated row, a table
numbered from 1, or no answer at all. A fixed seed makes the class the same every time.
"""

from __future__ import annotations

import csv
import io
import json
import random
from collections.abc import Sequence
from fractions import Fraction
from pathlib import Path
from typing import Any

from grader.cells import format_value
from grader.problem import Problem
from grader.tables import render_csv, to_jsonable

PERSONAS = ("right", "right", "right", "slip", "slip", "mutant", "mutant", "missing",
            "repeated", "from_one", "absent")
FIRST_NAMES = ("Aarav", "Bea", "Chen", "Dana", "Emeka", "Farah", "Goran", "Hana", "Ivan",
               "Jia", "Kofi", "Lena", "Mateo", "Nia", "Omar", "Priya", "Quinn", "Rosa",
               "Sven", "Tara", "Uma", "Victor", "Wen", "Ximena", "Yusuf", "Zara", "Ada",
               "Boris", "Carmen", "Dev")


def _rows(problem: Problem) -> list[dict[str, Any]]:
    return [dict(r) for r in problem.trace.rows]


def _decision(problem: Problem) -> str | None:
    """The field a slip goes into: the weightiest value a student computes."""
    kind = problem.definition
    rows = problem.trace.rows
    if not rows:
        return None
    weights = kind.field_weights(problem.trace.params, rows[0])
    candidates = [f for f in kind.step_fields
                  if f.name not in ("k", "region", "step", "edge") and f.type in ("number", "bool")
                  and weights.get(f.name, 0) > 0]
    return max(candidates, key=lambda f: weights.get(f.name, 0)).name if candidates else None


def _slipped(value: Any, rng: random.Random) -> Any:
    if isinstance(value, bool):
        return not value
    if isinstance(value, (int, Fraction)) and value != 0 and rng.random() < 0.5:
        return -value  # a sign slip
    if isinstance(value, (int, Fraction)):
        return value + rng.choice((-2, -1, 1, 2))
    return value


def _run(problem: Problem, first: Any, step: Any, limit: int) -> list[dict[str, Any]]:
    kind = problem.definition
    rows, state = [], first
    while state is not None and len(rows) < limit:
        rows.append(dict(kind.row(state)))
        try:
            state = step(state)
        except (TypeError, ValueError, KeyError, ArithmeticError):
            break
    return rows


def slip_rows(problem: Problem, rng: random.Random) -> list[dict[str, Any]]:
    """One value off at a random row, then the algorithm carried on from the wrong row."""
    kind, trace = problem.definition, problem.trace
    rows = _rows(problem)
    name = _decision(problem)
    if not rows or name is None:
        return rows
    at = rng.randrange(len(rows))
    wrong = dict(rows[at])
    if wrong.get(name) is None:
        return rows
    wrong[name] = _slipped(wrong[name], rng)
    try:
        state = kind.from_row(trace.params, wrong, trace.states[at])
        after = _run(problem, kind.step(state), kind.step, 3 * len(rows) + 5)
    except (TypeError, ValueError, KeyError, ArithmeticError):
        return rows
    return rows[:at] + [wrong] + after


def mutant_rows(problem: Problem, rng: random.Random) -> list[dict[str, Any]] | None:
    """A recognised mistake of the kind, run from the start (None when none applies)."""
    kind, params = problem.definition, problem.trace.params
    mutants = list(kind.mutants)
    rng.shuffle(mutants)
    for mutant in mutants:
        try:
            mparams = mutant.params(params) if mutant.params else params
            if mparams is None:
                continue
            first = (mutant.first or kind.first)(mparams)
            rows = _run(problem, first, mutant.step or kind.step, 3 * len(problem.trace.rows) + 5)
        except (TypeError, ValueError, KeyError, ArithmeticError, AttributeError):
            continue
        if rows and rows != _rows(problem):
            return rows
    return None


def answer_rows(problem: Problem, persona: str, rng: random.Random) -> list[dict[str, Any]]:
    rows = _rows(problem)
    if persona == "slip":
        return slip_rows(problem, rng)
    if persona == "mutant":
        return mutant_rows(problem, rng) or slip_rows(problem, rng)
    if persona == "missing" and len(rows) > 2:
        del rows[rng.randrange(1, len(rows) - 1)]
    elif persona == "repeated" and rows:
        at = rng.randrange(len(rows))
        rows.insert(at, dict(rows[at]))
    elif persona == "from_one" and rows and "k" in rows[0]:
        for r in rows:
            if r.get("k") is not None:
                r["k"] += 1
    return rows


def answer_text(problem: Problem, rows: Sequence[dict[str, Any]], fmt: str) -> str:
    """An answer file holding ``rows`` (the setup lines the student would write too)."""
    kind = problem.definition
    names = [f.name for f in kind.step_fields if f.type != "matrix"]
    setup = {k: v for k, v in problem.trace.setup.items() if v is not None}
    if fmt == "json":
        steps = [{k: to_jsonable(v) for k, v in r.items() if k != "matrix" and v is not None}
                 for r in rows]
        return json.dumps({"problem": problem.id, "setup": to_jsonable(setup), "steps": steps},
                          indent=1) + "\n"
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for name, value in setup.items():
        writer.writerow([name, format_value(value)])
    if setup:
        writer.writerow([])
    writer.writerow(names)
    for r in rows:
        writer.writerow([format_value(r.get(n)) for n in names])
    return out.getvalue()


def build_class(problems: Sequence[Problem], target: str | Path, *, students: int = 30,
                seed: int = 2026, bank_answers: Sequence[Path] = ()) -> Path:
    """Write a class of ``students`` into ``target`` (a folder per student) and a roster
    ``roster.csv`` beside it; return the submissions folder."""
    rng = random.Random(seed)
    target = Path(target)
    subs = target / "submissions"
    subs.mkdir(parents=True, exist_ok=True)
    roster = ["id,name,email,section"]
    for n in range(1, students + 1):
        sid = f"s{n:03d}"
        name = f"{FIRST_NAMES[(n - 1) % len(FIRST_NAMES)]} {chr(65 + (n * 7) % 26)}."
        roster.append(f"{sid},{name},{sid}@example.edu,{'AB'[n % 2]}")
        folder = subs / sid
        folder.mkdir(exist_ok=True)
        for problem in problems:
            persona = rng.choice(PERSONAS)
            if persona == "absent":
                continue
            fmt = "json" if rng.random() < 0.3 else "csv"
            if persona == "right":
                text = render_csv(problem)
                fmt = "csv"
            else:
                text = answer_text(problem, answer_rows(problem, persona, rng), fmt)
            (folder / f"{problem.id}.{fmt}").write_text(text, encoding="utf-8")
    if bank_answers:
        # The question bank's own worked answers (files named u1-q13b.csv and so on), as
        # one more student.
        from grader.batch import match_problem

        by_id = {p.id: p for p in problems}
        folder = subs / "worked-answers"
        folder.mkdir(exist_ok=True)
        for directory in bank_answers:
            for path in sorted(Path(directory).glob("u*-q*.*")):
                pid = match_problem(path.stem, by_id)
                if pid is not None:
                    (folder / f"{pid}{path.suffix}").write_bytes(path.read_bytes())
        roster.append("worked-answers,Question bank (worked answers),,A")
    (target / "roster.csv").write_text("\n".join(roster) + "\n", encoding="utf-8")
    return subs
