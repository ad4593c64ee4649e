"""How fast one answer is graded: answers per second in-process (read + grade), and the
wall time of whole `grader check` processes (start-up included).

Run: python benchmarks/check.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # run from a checkout

from grader.answers import answer_from_bytes  # noqa: E402
from grader.grade import grade  # noqa: E402
from grader.problem import load_problems  # noqa: E402
from grader.tables import render_csv  # noqa: E402
from problems import BANK_DIR  # noqa: E402


def main() -> None:
    problems, _ = load_problems([BANK_DIR])
    answers = [(p, render_csv(p).encode("utf-8")) for p in problems]
    rounds, start = 0, time.perf_counter()
    while time.perf_counter() - start < 3:
        for problem, data in answers:
            grade(problem, answer_from_bytes(data, source="a.csv", problem=problem))
        rounds += 1
    seconds = time.perf_counter() - start
    graded = rounds * len(answers)
    print(f"in-process: {graded} answers in {seconds:.2f} s = {graded / seconds:,.0f} answers/s "
          f"({len(answers)} bank problems, read from CSV and graded)")

    problem = next(p for p in problems if p.id == "u1-q13b-bresenham-20-10-30-18")
    with tempfile.TemporaryDirectory() as tmp:
        answer = Path(tmp) / "answer.csv"
        answer.write_text(render_csv(problem), encoding="utf-8")
        command = [sys.executable, "-m", "grader", "check", problem.path, str(answer)]
        times = []
        for _ in range(10):
            start = time.perf_counter()
            subprocess.run(command, cwd=ROOT, check=True, capture_output=True)
            times.append(time.perf_counter() - start)
        times.sort()
        bare = []
        for _ in range(5):
            start = time.perf_counter()
            subprocess.run([sys.executable, "-c", "pass"], check=True)
            bare.append(time.perf_counter() - start)
    print(f"grader check process: median {times[len(times) // 2]:.3f} s, best {times[0]:.3f} s "
          f"(bare python start-up: {min(bare):.3f} s)")


if __name__ == "__main__":
    main()
