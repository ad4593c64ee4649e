"""The problem bank (YAML files, one per question) and the JSON Schema they obey.

This package holds data only; `grader.problem` loads it.
"""

from __future__ import annotations

from pathlib import Path

BANK_DIR = Path(__file__).resolve().parent
SCHEMA_PATH = BANK_DIR / "problem.schema.json"


def bank_files() -> list[Path]:
    """Every problem file of the bundled bank, in a stable order."""
    return sorted(BANK_DIR.rglob("*.yaml"))
