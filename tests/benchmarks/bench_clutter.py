"""Clutter: certified trajectories among many obstacles, on problems built to be feasible, with CasADi
+ Ipopt multistart on the same problems.

Usage: python tests/benchmarks/bench_clutter.py [--quick] [--seeds K] [--casadi-seeds K]
--quick: 5 seeds per row (2 for CasADi); default: 20 (5 for CasADi).

Problems (tests/python/generators.py, planted_problem): a random polynomial path of the degree from
(0, 0) to (1, 1) at rest in 3 s is drawn first; obstacles of radius 0.02-0.08 m are scattered over
[-0.15, 1.15]^2, each kept only where the exact certificate shows the path clears it by 1 cm; vmax
and amax are 1.2 times the path's peaks. So a certified trajectory exists, and `infeasible` would be
false. The maze rows: the unit square with 64 obstacles of radius 0.03-0.1 m (generators.py,
unit_square_problem), where none may exist.

Columns. omnitraj.solve with Options(max_time=1 s) (the maze rows: 5 s), search local or global:
how many came back solved (each certified for all t), the median and 95th percentile of the wall
time, the other statuses, and how many came back `infeasible`. CasADi: peers.CasadiPeer (the same
reduced variables and exact cost, the constraints sampled at N = 50, Ipopt max_wall_time 1 s per
start) from z = 0 and from 3 random bends of it, the cheapest solution omnitraj's certificate
calls feasible kept; its time is that of all starts.
"""

import argparse
import collections
import os
import platform
import sys
import time

# OpenBLAS's spinning worker threads take the CPU from both solvers on these small problems (see
# bench_peers.py); one thread unless the caller chose otherwise, set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import casadi
import numpy as np
import omnitraj

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "python"))
from generators import planted_problem, unit_square_problem
from peers import CasadiPeer, ReducedProblem

COUNTS, DEGREES = (16, 32, 64, 128, 256), (6, 8)
MAX_TIME, MAZE_TIME = 1.0, 5.0
SAMPLES, STARTS, CASADI_UP_TO = 50, 4, 64


def casadi_multistart(problem, rng):
    """(time [s], certified) of the peer's best certified solution over STARTS starts."""
    peer = CasadiPeer(ReducedProblem(problem), SAMPLES, MAX_TIME)
    begin, feasible = time.perf_counter(), False
    for k in range(STARTS):
        peer.z0 = np.zeros(peer.reduced.nz) if k == 0 else rng.normal(scale=0.3, size=peer.reduced.nz)
        outcome = peer.outcome(peer.solve())
        feasible |= outcome.status == "solved" and omnitraj.certify(problem, outcome.trajectory).feasible()
    return time.perf_counter() - begin, feasible


def row(label, degree, search, results, casadi=None):
    times = [r.solve_time for r in results]
    statuses = collections.Counter(str(r.status) for r in results if not r.success)
    others = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items())) or "-"
    cells = [label, str(degree), search, f"{sum(r.success for r in results)}/{len(results)}",
             f"{1e3 * np.median(times):.0f}", f"{1e3 * np.percentile(times, 95):.0f}", others,
             str(statuses.get("infeasible", 0))]
    if casadi:
        cells += [f"{sum(f for _, f in casadi)}/{len(casadi)}", f"{1e3 * np.median([t for t, _ in casadi]):.0f}"]
    else:
        cells += ["", ""]
    return "| " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="5 seeds per row, 2 for CasADi")
    parser.add_argument("--seeds", type=int, help="problems per row (default 20, --quick 5)")
    parser.add_argument("--casadi-seeds", type=int, help="of them also solved by CasADi (default 5, --quick 2)")
    args = parser.parse_args()
    seeds = args.seeds or (5 if args.quick else 20)
    casadi_seeds = args.casadi_seeds if args.casadi_seeds is not None else (2 if args.quick else 5)
    begin = time.perf_counter()
    lines = []
    for count in COUNTS:
        for degree in DEGREES:
            problems = [planted_problem(seed, count, degree)[0] for seed in range(seeds)]
            peer = None
            if count <= CASADI_UP_TO and casadi_seeds:
                rng = np.random.default_rng(count * 100 + degree)
                peer = [casadi_multistart(p, rng) for p in problems[:casadi_seeds]]
            for search in ("local", "global"):
                results = [omnitraj.solve(p, options=omnitraj.Options(max_time=MAX_TIME, search=search)) for p in problems]
                lines.append(row(f"planted, {count}", degree, search, results, peer if search == "local" else None))
    notes = []
    mazes = [unit_square_problem(np.random.default_rng(seed), 64, 8) for seed in range(3)]
    for search in ("local", "global"):
        results = [omnitraj.solve(p, options=omnitraj.Options(max_time=MAZE_TIME, search=search)) for p in mazes]
        lines.append(row("maze, 64 in the unit square", 8, search, results))
        hints = collections.Counter(str(h.code) for r in results if not r.success for h in r.hints)
        notes.append(f"maze, {search}: the failures' hints: "
                     + (", ".join(f"{code} ({n})" for code, n in sorted(hints.items())) or "none"))
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}, casadi {casadi.__version__}; "
          f"{seeds} planted problems per row (CasADi: the first {casadi_seeds}, {STARTS} starts); "
          f"{time.perf_counter() - begin:.0f} s in all\n")
    print("| problems | degree | search | certified | median [ms] | p95 [ms] | other statuses | infeasible "
          f"| CasADi N={SAMPLES} multistart certified | CasADi [ms] |")
    print("|" + "---|" * 10)
    print("\n".join(lines))
    print("\n" + "\n".join(notes))


if __name__ == "__main__":
    main()
