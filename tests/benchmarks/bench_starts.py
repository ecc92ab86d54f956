"""The engines from the same starts: of starting trajectories near a plan that exists, from how many
each engine certifies, and why the SQP stops where Ipopt certifies.

Usage: python tests/benchmarks/bench_starts.py [--quick] [--problems N]
--quick: 60 problems a set; default: 300.

Problems: the planted moving worlds of bench_complete.py (tests/python/generators.py,
planted_moving_world: a gap of 5 cm and rooms in a third; and its ambushes, with every world in a room
too). Starts: the planted path itself (feasible) and the planted path bent at its middle by 5, 10 and
20 cm in a random direction (ReducedNlp's bump: the boundary states kept), so each start lies near a
certified plan. Each engine solves from each start alone (Options(portfolio=False), the diagnosis off,
max_time 1 s): the SQP with Engine::automatic's iteration limit (omnitraj.automatic_sqp_iterations),
Ipopt with the default 500.

Columns: starts, both certify, the SQP alone, Ipopt alone (by how the SQP stopped), neither, and
the median time of each engine over the starts both certify.
"""

import argparse
import collections
import os
import platform
import sys

# OpenBLAS's spinning worker threads take the CPU from omnitraj on these small problems (see
# bench_peers.py); one thread unless the caller chose otherwise, set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np
import omnitraj

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from generators import planted_moving_world

BENDS = (0.05, 0.1, 0.2)  # [m]


def bent(path, height, rng):
    """The path plus 16 tau^2 (1 - tau)^2 times a vector of the height in a random direction."""
    angle = rng.uniform(0.0, 2.0 * np.pi)
    tf, n = path.duration, path.degree
    # 16 tau^2 (1 - tau)^2 = 16 (tau^2 - 2 tau^3 + tau^4) in powers of t.
    bump = np.zeros(n + 1)
    bump[2:5] = 16.0 * np.array([1.0, -2.0, 1.0]) / tf ** np.arange(2, 5)
    return omnitraj.Trajectory(path.x_coeffs + height * np.cos(angle) * bump,
                               path.y_coeffs + height * np.sin(angle) * bump, tf)


def sets(count):
    def rng(k):
        return np.random.default_rng([k, 24])

    yield "moving worlds", [planted_moving_world(rng(k), gap=0.05, rooms=1 / 3) for k in range(count)]
    yield "rooms", [planted_moving_world(rng(k), wiggle=0.3, ambush=True, rooms=1.0) for k in range(count)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="60 problems a set")
    parser.add_argument("--problems", type=int, help="problems a set (default 300, --quick 60)")
    args = parser.parse_args()
    count = args.problems or (60 if args.quick else 300)
    engines = {
        "sqp": omnitraj.Options(engine="sqp", max_iterations=omnitraj.automatic_sqp_iterations, portfolio=False,
                                diagnose=False, max_time=1.0),
        "ipopt": omnitraj.Options(engine="ipopt", portfolio=False, diagnose=False, max_time=1.0),
    }
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}; starts: the planted path "
          f"and it bent by {', '.join(f'{1e2 * b:g}' for b in BENDS)} cm\n")
    print("| set | starts | both certify | the SQP alone | Ipopt alone (how the SQP stopped) | neither | "
          "median SQP [ms] | median Ipopt [ms] |")
    print("|" + "---|" * 8)
    for name, worlds in sets(count):
        outcome = collections.Counter()
        causes = collections.Counter()
        times = {e: [] for e in engines}
        for k, (problem, path) in enumerate(worlds):
            rng = np.random.default_rng([k, 7])
            for start in [path] + [bent(path, b, rng) for b in BENDS]:
                r = {e: omnitraj.solve(problem, initial_guess=start, options=o) for e, o in engines.items()}
                key = (r["sqp"].success, r["ipopt"].success)
                outcome[key] += 1
                if key == (False, True):
                    causes[str(r["sqp"].status)] += 1
                if all(key):
                    for e in engines:
                        times[e].append(1e3 * r[e].solve_time)
        starts = sum(outcome.values())
        why = ", ".join(f"{n} {s}" for s, n in causes.most_common()) or "-"
        print(f"| {name} | {starts} | {outcome[(True, True)]} | {outcome[(True, False)]} | "
              f"{outcome[(False, True)]} ({why}) | {outcome[(False, False)]} | {np.median(times['sqp']):.2f} | "
              f"{np.median(times['ipopt']):.2f} |", flush=True)


if __name__ == "__main__":
    main()
