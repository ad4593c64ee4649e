"""How fast the fills' visit order is on large open regions: `fill_order` directly,
since a 4,000,000-pixel trace is over MAX_ROWS. The order is the recursive algorithm's,
computed with an explicit stack, so these sizes are far past any recursion limit.

Run: python benchmarks/fills.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # run from a checkout

from reference.fill_common import fill_order  # noqa: E402


def timed(size: int, connectivity: int) -> tuple[float, int]:
    grid = ["." * size] * size
    start = time.perf_counter()
    order = fill_order(grid, (size // 2, size // 2), connectivity=connectivity,
                       inside=lambda ch: ch == ".")
    return time.perf_counter() - start, len(order)


def main() -> None:
    print(f"{'open grid':>11} {'connectivity':>12} {'pixels':>10} {'seconds':>8} {'pixels/s':>11}")
    for size in (1000, 2000):
        for connectivity in (4, 8):
            seconds, pixels = timed(size, connectivity)
            print(f"{size:>5}x{size:<5} {connectivity:>12} {pixels:>10,} {seconds:8.2f} "
                  f"{pixels / seconds:>11,.0f}")


if __name__ == "__main__":
    main()
