"""Side by side in one run: the Python module against the C++ benchmarks it wraps.

  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py build/release

Catenary solves per second (catenary_bench's SolveCatenaryRandomSweep against one vectorised
marsupial.catenary.solve over the same distribution of problems) and field distance queries
per second with gradients at random points of the teatro_wall workspace (maps_bench's
QueryRandomPoints against World.distance_and_gradient), field builds excluded. Both sides count
CPU time of the calling thread; the Python side includes the arrays it allocates and fills.
"""

import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

import marsupial

SOURCE_DIR = Path(__file__).resolve().parents[1]
TEATRO_WALL = ([-9.0, -10.0, -0.5], [4.7, 10.0, 6.2])


def cpp_items_per_second(build: Path, program: str, name: str) -> float:
    out = subprocess.run(
        [str(build / "bench" / program), f"--benchmark_filter=^{name}$", "--benchmark_format=json"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    (row,) = json.loads(out)["benchmarks"]
    return float(row["items_per_second"])


def best_rate(items: int, call: Callable[[], object], repeats: int = 5) -> float:
    """Items per second of this thread's CPU time (Google Benchmark's items_per_second is per
    CPU second too), the best of `repeats` calls: on a shared machine wall time counts the other
    processes' turns."""
    best = float("inf")
    for _ in range(repeats):
        start = time.thread_time()
        call()
        best = min(best, time.thread_time() - start)
    return items / best


def random_problems(n: int) -> tuple:
    """catenary_bench's sweep: spans log-uniform in [0.1, 50] m, any direction, slack ratios
    1 + 10^U(-6, log10 2)."""
    rng = np.random.default_rng(20240601)
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    distance = 0.1 * 500.0 ** rng.uniform(size=n)
    excess = 10.0 ** (-6.0 + rng.uniform(size=n) * (6.0 + np.log10(2.0)))
    start = rng.uniform(size=(n, 3))
    return start, start + distance[:, None] * direction, distance * (1.0 + excess)


def main() -> None:
    build = Path(sys.argv[1] if len(sys.argv) > 1 else SOURCE_DIR / "build/release")
    start, end, length = random_problems(1 << 16)
    py_solves = best_rate(len(length), lambda: marsupial.catenary.solve(start, end, length))
    cpp_solves = cpp_items_per_second(build, "catenary_bench", "SolveCatenaryRandomSweep")

    scenario = marsupial.Scenario.load(SOURCE_DIR / "examples/scenarios/teatro_wall.yaml")
    world = marsupial.World.load(scenario, workspace=TEATRO_WALL)
    low, high = np.array(TEATRO_WALL[0]), np.array(TEATRO_WALL[1])
    points = np.random.default_rng(2).uniform(low, high, (1 << 20, 3))
    py_queries = best_rate(len(points), lambda: world.distance_and_gradient(points))
    cpp_queries = cpp_items_per_second(build, "maps_bench", "QueryRandomPoints")

    print(f"{'':34} {'C++ bench':>14} {'Python':>14} {'Python/C++':>11}")
    for what, cpp, py in (
        ("catenary solves per second", cpp_solves, py_solves),
        ("field queries per second", cpp_queries, py_queries),
    ):
        print(f"{what:34} {cpp:14.3e} {py:14.3e} {py / cpp:10.0%}")


if __name__ == "__main__":
    main()
