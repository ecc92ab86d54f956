"""Completeness: of problems built to be feasible, how many each engine certifies within the budget a
user gives it, how fast, and which rung of solve's portfolio certified them.

Usage: python tests/benchmarks/bench_complete.py [--quick] [--sets NAME ...]
  [--engines auto first-rung ipopt sqp] [--max-time S]
--quick: a fifth of the problems. Each set is solved by each engine in turn, in one process, with
Options(max_time=1 s, engine=...) and every other option and weight at its default, as a new user would;
`first-rung` is engine auto with Options(portfolio=False): one local solve from the default starts,
what solve did before it went on through the portfolio.

Sets (tests/python/generators.py; each problem feasible by construction, so `infeasible` is false and
a solve that does not certify is incomplete, not right):
* moving worlds (300): planted_moving_world with a gap of 5 cm and rooms in a third: 2-8 circles
  moving at 0.1-0.8 m/s across the way of a planted degree-6 path, 0-4 static circles, walls, bounds
  in half, a robot radius of 0-4 cm.
* ambushes (300): the same with the moving circles crossing where the unconstrained optimum (the
  way a solver tries first) is, within 0.3 s of it, a planted path that wiggles twice as far, a gap of
  1 cm and rooms in half.
* rooms (100): ambushes, every one in a room of walls with 0-2 partitions and their doors.
* clutter (40): planted_problem with 64 circles, degree 6 and 8 (gap 1 cm).
* random (200, --random N): generators.random_problem (four decades of scale, 0-16 circles, degree
  4-12, tight and loose limits), a robot radius in half, the global search in a fifth, max_time 0.5 s:
  not all feasible; counts solved, proven infeasible, and false "solved".

Columns: certified (of the set), false solved (a solved result that fails an independent check:
omnitraj.certify again, and every constraint evaluated by numpy on a dense grid of 20001 times zoomed
at its minimum, tests/python/conftest.py dense_margins, at 1e-9 relative; of the random problems the
property tests' mpmath reference, tests/python/reference.py), infeasible, the other
statuses, of the failures (not proven infeasible) how many ran every rung of the portfolio
(HintCode.search_exhausted) and how many ended before 95% of max_time without, median and 95th percentile of the solve time, and the rungs that certified (Result.engine
and Result.start: the default starting points are unconstrained, pushed, bent, roadmap; the further
ones space_time and other_side; global_search).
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
from conftest import dense_margins
from generators import planted_moving_world, planted_problem, random_problem
from reference import check_boundary, check_constraints

TOLERANCE = 1e-9


def falsely_solved(problem, result):
    """Whether a solved result fails the independent check: of the random problems (static circles
    and limits, up to 1e3 m and 1e3 s, where a float64 evaluation of the monomial coefficients
    rounds far above 1e-9 near tf) the high-precision reference of the property tests
    (tests/python/reference.py: mpmath at 50 digits, the coefficients' own rounding allowed for),
    else the dense numpy grid."""
    if not omnitraj.certify(problem, result.trajectory).feasible(TOLERANCE):
        return True
    x, y = result.x_coeffs, result.y_coeffs
    static = all(o.vx == o.vy == o.growth == 0 and o.path is None for o in problem.obstacles)
    if static and not problem.walls and problem.bounds is None:
        checks = check_constraints(problem, x, y, TOLERANCE) + check_boundary(problem, x, y, TOLERANCE)
        return not all(c.ok for c in checks)
    return any(margin < -TOLERANCE for margin, _ in dense_margins(problem, x, y, 20_001).values())


def sets(scale, random_count):
    def rng(k):
        return np.random.default_rng([k, 24])

    yield "moving worlds", 1.0, [planted_moving_world(rng(k), gap=0.05, rooms=1 / 3)[0] for k in range(scale(300))]
    yield "ambushes", 1.0, [planted_moving_world(rng(k), wiggle=0.3, ambush=True)[0] for k in range(scale(300))]
    yield "rooms", 1.0, [planted_moving_world(rng(k), wiggle=0.3, ambush=True, rooms=1.0)[0] for k in range(scale(100))]
    yield "clutter", 1.0, [planted_problem(k, 64, degree)[0] for k in range(scale(20)) for degree in (6, 8)]
    problems = []
    for k in range(10 * random_count):
        if len(problems) == random_count:
            break
        r = np.random.default_rng([k, 2024])
        try:  # a draw whose limits fall outside the accepted magnitudes is refused: the next one
            p = random_problem(r)
        except omnitraj.InvalidInput:
            continue
        if r.random() < 0.5:
            p.robot_radius = 0.1 * r.random() * float(np.hypot(*(p.goal[:2] - p.start[:2])))
        problems.append(p)
    yield "random", 0.5, problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a fifth of the problems")
    parser.add_argument("--sets", nargs="+", default=["moving worlds", "ambushes", "rooms", "clutter", "random"])
    parser.add_argument("--engines", nargs="+", default=["auto", "first-rung", "ipopt", "sqp"])
    parser.add_argument("--random", type=int, default=200, help="random problems (default 200)")
    parser.add_argument("--max-time", type=float, help="every set's max_time [s] (default 1, random 0.5)")
    args = parser.parse_args()
    scale = (lambda n: max(1, n // 5)) if args.quick else (lambda n: n)
    begin = time.perf_counter()
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}; default options but "
          "engine and max_time\n")
    print("| set | problems | engine | certified | false solved | infeasible | other statuses | failures: every rung ran "
          "/ ended early | median [ms] | p95 [ms] | certified by (engine: start) |")
    print("|" + "---|" * 11)
    for name, max_time, problems in sets(scale, scale(args.random)):
        if name not in args.sets:
            continue
        max_time = args.max_time or max_time
        for engine in args.engines:
            options = (omnitraj.Options(max_time=max_time, portfolio=False) if engine == "first-rung"
                       else omnitraj.Options(max_time=max_time, engine=engine))
            results = []
            for k, p in enumerate(problems):
                search = "global" if name == "random" and k % 5 == 0 else "local"
                results.append(omnitraj.solve(p, options=options, search=search))
            solved = [r for r in results if r.success]
            false = sum(falsely_solved(p, r) for p, r in zip(problems, results) if r.success)
            statuses = collections.Counter(str(r.status) for r in results if not r.success)
            others = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()) if s != "infeasible") or "-"
            rungs = collections.Counter(f"{r.engine}: {r.start}" for r in solved)
            failed = [r for r in results if not r.success and r.status != "infeasible"]
            ran_all = [any(h.code == "search_exhausted" for h in r.hints) for r in failed]
            exhausted = sum(ran_all)
            early = sum(r.solve_time < 0.95 * max_time and not every for r, every in zip(failed, ran_all))
            times = [1e3 * r.solve_time for r in results]
            print(f"| {name} | {len(problems)} | {engine} | {len(solved)} | {false} | {statuses.get('infeasible', 0)} | "
                  f"{others} | {exhausted} / {early} | {np.median(times):.1f} | {np.percentile(times, 95):.0f} | "
                  + ", ".join(f"{k} {n}" for k, n in rungs.most_common()) + " |", flush=True)
    print(f"\n{time.perf_counter() - begin:.0f} s in all")


if __name__ == "__main__":
    main()
