"""How fast the reference solvers are: rows per second for each kind, and the time (and
memory) to solve a 200,000-step line and an r = 100,000 circle.

Run: python benchmarks/solvers.py
"""

from __future__ import annotations

import sys
import time
import tracemalloc
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # run from a checkout

from reference import solve_problem  # noqa: E402

CASES = {
    "dda_line": {"start": [0, 0], "end": [50_000, 31_111]},
    "bresenham_line": {"start": [0, 0], "end": [50_000, 31_111]},
    "midpoint_circle": {"radius": 50_000},
    "bresenham_circle": {"radius": 50_000},
    "midpoint_ellipse": {"rx": 30_000, "ry": 20_000},
}


def timed(kind: str, given: dict) -> tuple[float, int]:
    start = time.perf_counter()
    trace = solve_problem(kind, given)
    return time.perf_counter() - start, len(trace.rows)


def peak_mib(kind: str, given: dict) -> float:
    tracemalloc.start()
    solve_problem(kind, given)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / 2**20


def main() -> None:
    print(f"{'kind':18} {'rows':>8} {'seconds':>8} {'rows/s':>10}")
    for kind, given in CASES.items():
        seconds, rows = timed(kind, given)
        print(f"{kind:18} {rows:8d} {seconds:8.3f} {rows / seconds:10,.0f}")
    print()
    for label, kind, given in [
        ("200,000-step Bresenham line", "bresenham_line",
         {"start": [0, 0], "end": [200_000, 77_777]}),
        ("200,000-step DDA line", "dda_line", {"start": [0, 0], "end": [200_000, 77_777]}),
        ("r = 100,000 midpoint circle", "midpoint_circle", {"radius": 100_000}),
        ("r = 100,000 Bresenham circle", "bresenham_circle", {"radius": 100_000}),
    ]:
        seconds, rows = timed(kind, given)
        print(f"{label:30} {rows:8d} rows  {seconds:6.2f} s  peak {peak_mib(kind, given):7.1f} MiB")


if __name__ == "__main__":
    main()
