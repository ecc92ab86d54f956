"""How omnitraj's solve time grows with the degree and the obstacle count (omnitraj alone).

Usage: python tests/benchmarks/bench_scaling.py [--seeds N] [--max-time S]
Prints markdown tables: median wall time over seeded random problems (start (0, 0), goal (1, 1)
at rest, tf = 3, vmax = 1, amax = 1.5, radii 0.02-0.06 in the unit square), how many solved
with a clean certificate, and the median Ipopt iterations.
"""

import argparse
import os
import platform
import statistics
import time

import numpy as np
import omnitraj


def random_problem(obstacles, degree, seed):
    rng = np.random.default_rng(seed)
    found = []
    while len(found) < obstacles:
        x, y, r = rng.uniform(0.05, 0.95), rng.uniform(0.05, 0.95), rng.uniform(0.02, 0.06)
        if np.hypot(x, y) > r + 0.02 and np.hypot(x - 1, y - 1) > r + 0.02:
            found.append((x, y, r))
    return omnitraj.Problem(goal=(1, 1), tf=3.0, obstacles=found, vmax=1.0, amax=1.5, degree=degree)


def row(obstacles, degree, seeds, options):
    times, iterations, solved = [], [], 0
    for seed in range(seeds):
        problem = random_problem(obstacles, degree, seed)
        begin = time.perf_counter()
        result = omnitraj.solve(problem, options=options)
        times.append(1e3 * (time.perf_counter() - begin))
        iterations.append(result.iterations)
        solved += result.success and result.certificate.feasible()
    return (f"| {degree} | {obstacles} | {statistics.median(times):.1f} | {max(times):.1f} | "
            f"{solved}/{seeds} | {statistics.median(iterations):.0f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--max-time", type=float, default=60.0, help="wall-time limit per solve [s]")
    args = parser.parse_args()
    options = omnitraj.Options(max_time=args.max_time, diagnose=False)
    print(f"omnitraj {omnitraj.__version__}, {platform.machine()}, {os.cpu_count()} cores, "
          f"{time.strftime('%Y-%m-%d')}, {args.seeds} seeded problems per row")
    header = "| degree | obstacles | median [ms] | max [ms] | certified | median iterations |\n|---|---|---|---|---|---|"
    print("\nTime against degree (8 obstacles):\n" + header)
    for degree in (4, 8, 12, 16, 20):
        print(row(8, degree, args.seeds, options), flush=True)
    print("\nTime against obstacle count (degree 8):\n" + header)
    for obstacles in (1, 4, 16, 32, 64):
        print(row(obstacles, 8, args.seeds, options), flush=True)
    print("\nThe largest case:\n" + header)
    print(row(64, 20, args.seeds, options), flush=True)


if __name__ == "__main__":
    main()
