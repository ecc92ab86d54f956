"""The engines side by side: Options(engine="auto") (omnitraj's own SQP, Ipopt where it does not solve)
against engine="ipopt" (Ipopt alone), in one process, each problem solved by both in turn.

Usage: python tests/benchmarks/bench_engine.py [--quick] [--rows paper planted random]
  [--cpp PATH_TO_bench_engine]

Rows:
* paper: the paper's scenarios 1 and 2 at degrees 4, 8 and 12, default options: the median wall time
  of each engine over repeated solves (interleaved), their ratio and both costs J; the C++ columns
  are the bench_engine program's (built by CMake into build/cpp/tests/benchmarks), which does the same
  from C++.
* planted: problems built to be feasible (tests/python/generators.py), so that `infeasible` would be
  false: moving worlds (planted_moving_world: moving and static circles, rooms of walls, bounds, a
  robot radius), walls and bounds (planted_problem with 8 circles, 4 walls, bounds), fields of 16,
  32, 64 and 128 circles (planted_problem, degree 8); Options(max_time=2 s) for both: how many each
  certifies, the median time, the ratio of the medians over the problems both certify, and false
  "solved" (a solved result whose trajectory an independent dense evaluation finds violating:
  tests/python/conftest.py, dense_margins, at 1e-9 relative).
* random: problems as the property tests draw them (generators.random_problem: four decades of
  scale, 0-16 obstacles, degree 4-12, tight and loose limits, moving ends), diagnosis off: the share
  of engine="auto" solves that end (any status but time_limit) within 0.1 s with no time limit set,
  how many it solves, and how many Ipopt alone solves with 5 s each.
"""

import argparse
import os
import platform
import subprocess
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

ENGINES = ("auto", "ipopt")
TOLERANCE = 1e-9


def paper_rows(runs, program):
    cpp = {}
    if program and os.path.exists(program):
        for line in subprocess.run([program, str(runs)], check=True, capture_output=True, text=True).stdout.splitlines():
            number, degree, _, auto_ms, ipopt_ms, *_ = line.split()
            cpp[(int(number), int(degree))] = (float(auto_ms), float(ipopt_ms))
    lines = []
    for degree in (4, 8, 12):
        for number in (1, 2):
            problem = omnitraj.paper_scenario(number).problem
            problem.degree = degree
            options = {e: omnitraj.Options(engine=e) for e in ENGINES}
            times = {e: [] for e in ENGINES}
            results = {}
            for _ in range(runs):
                for e in ENGINES:
                    begin = time.perf_counter()
                    results[e] = omnitraj.solve(problem, options=options[e])
                    times[e].append(1e3 * (time.perf_counter() - begin))
            median = {e: float(np.median(times[e])) for e in ENGINES}
            a, i = results["auto"], results["ipopt"]
            c = cpp.get((number, degree))
            cpp_text = f"{c[0]:.3f} | {c[1]:.2f} | {c[0] / c[1]:.3f}" if c else "- | - | -"
            lines.append(f"| paper {number} | {degree} | {median['auto']:.3f} | {median['ipopt']:.2f} | "
                         f"{median['auto'] / median['ipopt']:.3f} | {cpp_text} | {a.cost:.7f} ({a.engine}, "
                         f"{a.iterations} it.) | {i.cost:.7f} ({i.iterations} it.) | {abs(a.cost - i.cost) / i.cost:.1e} |")
    print("| problem | degree | auto [ms] | ipopt [ms] | auto / ipopt | C++ auto [ms] | C++ ipopt [ms] | C++ ratio "
          "| J auto | J ipopt | J relative difference |")
    print("|" + "---|" * 11)
    print("\n".join(lines))


def falsely_solved(problem, result):
    dense = dense_margins(problem, result.x_coeffs, result.y_coeffs, 20_001)
    return any(margin < -TOLERANCE for margin, _ in dense.values())


def planted_sets(count):
    yield "moving worlds", [planted_moving_world(np.random.default_rng(k))[0] for k in range(count)]
    yield "walls and bounds", [planted_problem(k, 8, 8, walls=4, bounded=True)[0] for k in range(count)]
    for obstacles in (16, 32, 64, 128):
        yield f"{obstacles} circles", [planted_problem(k, obstacles, 8)[0] for k in range(count)]


def planted_rows(count):
    print("| planted set | problems | certified auto | certified ipopt | median auto [ms] | median ipopt [ms] "
          "| ratio (both certified) | false solved | infeasible |")
    print("|" + "---|" * 9)
    for name, problems in planted_sets(count):
        results = {e: [] for e in ENGINES}
        for problem in problems:
            for e in ENGINES:
                results[e].append(omnitraj.solve(problem, options=omnitraj.Options(engine=e, max_time=2.0)))
        solved = {e: [r.success for r in results[e]] for e in ENGINES}
        both = [k for k in range(len(problems)) if solved["auto"][k] and solved["ipopt"][k]]
        ratio = (np.median([results["auto"][k].solve_time for k in both])
                 / np.median([results["ipopt"][k].solve_time for k in both])) if both else float("nan")
        false = sum(falsely_solved(p, r) for e in ENGINES for p, r in zip(problems, results[e]) if r.success)
        infeasible = sum(str(r.status) == "infeasible" for e in ENGINES for r in results[e])
        print(f"| {name} | {len(problems)} | {sum(solved['auto'])} | {sum(solved['ipopt'])} | "
              f"{1e3 * np.median([r.solve_time for r in results['auto']]):.1f} | "
              f"{1e3 * np.median([r.solve_time for r in results['ipopt']]):.1f} | {ratio:.2f} | {false} | {infeasible} |")


def random_rows(count, seed=20261217):
    auto, ipopt = [], []
    for k in range(count):
        problem = random_problem(np.random.default_rng([seed, k]))
        auto.append(omnitraj.solve(problem, options=omnitraj.Options(engine="auto", diagnose=False)))
        ipopt.append(omnitraj.solve(problem, options=omnitraj.Options(engine="ipopt", diagnose=False, max_time=5.0)))
    times = np.array([r.solve_time for r in auto])
    ended = sum(t <= 0.1 and str(r.status) != "time_limit" for t, r in zip(times, auto))
    proven = sum(str(r.status) == "infeasible" for r in auto)
    print("| random problems | ended within 0.1 s (auto) | solved auto | solved ipopt (5 s) | proven infeasible "
          "| auto median [ms] | auto p99 [ms] | ipopt median [ms] |")
    print("|" + "---|" * 8)
    print(f"| {count} | {ended} ({100 * ended / count:.1f}%) | {sum(r.success for r in auto)} | "
          f"{sum(r.success for r in ipopt)} | {proven} | {1e3 * np.median(times):.2f} | "
          f"{1e3 * np.percentile(times, 99):.1f} | {1e3 * np.median([r.solve_time for r in ipopt]):.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats and problems")
    parser.add_argument("--rows", nargs="+", choices=["paper", "planted", "random"], default=["paper", "planted", "random"])
    parser.add_argument("--cpp", default=os.path.join("build", "cpp", "tests", "benchmarks", "bench_engine"))
    args = parser.parse_args()
    print(f"omnitraj {omnitraj.__version__}, {platform.machine()}, {os.cpu_count()} cores\n")
    if "paper" in args.rows:
        paper_rows(50 if args.quick else 300, args.cpp)
        print()
    if "planted" in args.rows:
        planted_rows(5 if args.quick else 20)
        print()
    if "random" in args.rows:
        random_rows(100 if args.quick else 1000)


if __name__ == "__main__":
    main()
