"""Batch grading speed: submissions per second with and without reports, and a bare loop
that only reads and CSV-parses the same files, all in one run on the same class.

Run: python benchmarks/batch.py [students]   (default 200 students x the course's problems)
"""

from __future__ import annotations

import csv
import io
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # run from a checkout

from grader.batch import discover, grade_class  # noqa: E402
from grader.demo import course_problems  # noqa: E402
from grader.reports import write_reports  # noqa: E402
from grader.synthetic import build_class  # noqa: E402


def main() -> None:
    students = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    problems = course_problems()
    by_id = {p.id: p for p in problems}
    jobs = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as tmp:
        subs = build_class(problems, Path(tmp) / "class", students=students)
        files = [p for p in subs.rglob("*") if p.is_file()]

        start = time.perf_counter()
        for path in files:
            list(csv.reader(io.StringIO(path.read_text(encoding="utf-8"))))
        bare = time.perf_counter() - start

        start = time.perf_counter()
        found, records = discover(subs, by_id)
        result = grade_class(problems, found, records, jobs=jobs, reports=False)
        plain = time.perf_counter() - start

        start = time.perf_counter()
        found, records = discover(subs, by_id)
        result = grade_class(problems, found, records, jobs=jobs, reports=True)
        write_reports(result, Path(tmp) / "out")
        full = time.perf_counter() - start

    n = len(found)
    print(f"{students} students x {len(problems)} problems: {n} submissions, {jobs} processes")
    print(f"bare read + CSV parse:      {n / bare:10,.0f} files/s        ({bare:.2f} s)")
    print(f"graded, no reports:         {n / plain:10,.0f} submissions/s  ({plain:.2f} s)")
    print(f"graded, with every report:  {n / full:10,.0f} submissions/s  ({full:.2f} s, "
          f"{full / max(1, students) * 1000:.1f} ms per student report)")


if __name__ == "__main__":
    main()
