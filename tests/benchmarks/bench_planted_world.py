"""Completeness in a moving world: of problems built to be feasible, how many omnitraj certifies within
1 s and within 2 s, locally and with the global search, and whether any `solved` fails an independent check.

Usage: python tests/benchmarks/bench_planted_world.py [--quick] [--problems N] [--searches local global]
--quick: 50 problems; default: 300.

Problems (tests/python/generators.py, planted_moving_world(default_rng(k)) for k = 0..N-1): a random
polynomial path of degree 6 from (0, 0) to (1, 1) at rest in 3 s is drawn first; then 2-8 circles
(5-15 cm, 0.1-0.8 m/s) that cross the path where the robot is, 0.1-0.8 s before or after it, 0-4
static circles, in half the problems a room of walls with 0-2 partitions (each with a door where the
path passes), in half bounds, a robot radius of 0-4 cm; every shape is kept only where the exact
certificate shows the path clears it by 1 cm, and vmax and amax are 1.2 times the path's peaks. So
a certified trajectory exists: `infeasible` would be false, and a solve that does not certify is
incomplete, not right.

Columns. omnitraj.solve with Options(max_time=2 s, search=...) and the rest as default (the diagnosis
on, within the same 2 s; the global search on one thread per core): how many came back solved within
1 s and within 2 s (Result.solve_time), false "solved" (a solved result that fails an independent
check: omnitraj.certify of its trajectory called again, and every constraint evaluated by numpy on a
dense grid of 20001 times zoomed in at its minimum (tests/python/conftest.py, dense_margins), at the
certificate's tolerance 1e-9 relative, and both boundary states to 1e-9 of the problem's size),
`infeasible` (must be 0), the other statuses, and the median and 95th percentile of the solve time.
The failures' hints are counted below the table.
"""

import argparse
import collections
import os
import platform
import sys
import time

# OpenBLAS's spinning worker threads take the CPU from omnitraj on these small problems (see
# bench_peers.py); one thread unless the caller chose otherwise, set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np
import omnitraj

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from conftest import boundary_scale, dense_margins
from generators import planted_moving_world

MAX_TIME, EARLY = 2.0, 1.0  # [s]
TOLERANCE = 1e-9
DENSE_SAMPLES = 20_001


def independent_violation(problem, result):
    """What an independent check finds wrong with a solved result (None: nothing)."""
    trajectory = result.trajectory
    if not omnitraj.certify(problem, trajectory).feasible(TOLERANCE):
        return "certify"
    dense = dense_margins(problem, result.x_coeffs, result.y_coeffs, DENSE_SAMPLES)
    violated = [name for name, (margin, _) in dense.items() if margin < -TOLERANCE]
    if violated:
        return "dense: " + ", ".join(violated)
    scale = boundary_scale(problem)
    for t, state in ((0.0, problem.start), (problem.tf, problem.goal)):
        error = np.abs(trajectory.state(t) - state) * [1.0, 1.0, problem.tf, problem.tf]
        if error.max() > TOLERANCE * scale:
            return f"boundary at t = {t:g} s"
    return None


def row(search, results, checks):
    times = [r.solve_time for r in results]
    statuses = collections.Counter(str(r.status) for r in results if not r.success)
    others = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()) if s != "infeasible") or "-"
    false = [c for c in checks if c is not None]
    solved = [r for r in results if r.success]
    return "| " + " | ".join([
        search, str(len(results)), str(sum(r.solve_time <= EARLY for r in solved)), str(len(solved)),
        str(len(false)) + (f" ({'; '.join(false)})" if false else ""), str(statuses.get("infeasible", 0)),
        others,
        f"{1e3 * np.median(times):.0f}", f"{1e3 * np.percentile(times, 95):.0f}"]) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="50 problems")
    parser.add_argument("--problems", type=int, help="problems 0..N-1 (default 300, --quick 50)")
    parser.add_argument("--searches", nargs="+", choices=["local", "global"], default=["local", "global"])
    args = parser.parse_args()
    count = args.problems or (50 if args.quick else 300)
    problems = [planted_moving_world(np.random.default_rng(k))[0] for k in range(count)]
    begin = time.perf_counter()
    lines, notes = [], []
    for search in args.searches:
        options = omnitraj.Options(max_time=MAX_TIME, search=search)
        results = [omnitraj.solve(p, options=options) for p in problems]
        checks = [independent_violation(p, r) if r.success else None for p, r in zip(problems, results)]
        lines.append(row(search, results, checks))
        hints = collections.Counter(str(h.code) for r in results if not r.success for h in r.hints)
        notes.append(f"{search}: the failures' hints: "
                     + (", ".join(f"{code} ({n})" for code, n in sorted(hints.items())) or "none"))
    shapes = np.array([(len(p.obstacles), len(p.walls), p.bounds is not None) for p in problems])
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}; "
          f"planted moving worlds 0-{count - 1} (degree 6; per problem {shapes[:, 0].mean():.1f} circles, "
          f"{shapes[:, 1].mean():.1f} walls, bounds in {shapes[:, 2].sum()}); Options(max_time={MAX_TIME:g} s); "
          f"{time.perf_counter() - begin:.0f} s in all\n")
    print(f"| search | problems | certified within {EARLY:g} s | certified within {MAX_TIME:g} s "
          "| false solved | infeasible | other statuses | median [ms] | p95 [ms] |")
    print("|" + "---|" * 9)
    print("\n".join(lines))
    print("\n" + "\n".join(notes))


if __name__ == "__main__":
    main()
