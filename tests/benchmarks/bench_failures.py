"""Times requests that cannot succeed, with their status and hints, and prints one table.

Usage: python tests/benchmarks/bench_failures.py [--runs N] [--before PYTHON]

--before runs the same cases, in the same run, under another interpreter where an earlier omnitraj
is installed (this script is run there as a worker), for a before/after table. Each time is the
median of N calls with the default options (the diagnosis on), wall time from Python.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import omnitraj
from generators import room


def fields_of(problem):
    """The problem as keyword arguments an earlier omnitraj also takes."""
    return {
        "start": [float(v) for v in problem.start], "goal": [float(v) for v in problem.goal], "tf": float(problem.tf),
        "obstacles": [[o.x, o.y, o.radius] for o in problem.obstacles], "vmax": float(problem.vmax),
        "amax": float(problem.amax), "degree": int(problem.degree),
    }


def cases():
    base = fields_of(room())
    wall = [[3.0, float(y), 0.3] for y in np.arange(-0.25, 4.3, 0.5)]
    return {
        "room, tf = 2 s (6 m at 1.2 m/s)": {**base, "tf": 2.0},
        "room, tf = 5.5 s (vmax and amax)": {**base, "tf": 5.5},
        "room, start at 1.5 m/s > vmax": {**base, "start": [0.5, 0.5, 1.5, 0.0]},
        "room, goal inside a chair": {**base, "obstacles": base["obstacles"] + [[5.4, 3.4, 0.3]]},
        "room, a wall without a gap": {**base, "obstacles": wall},
        "1 m in 1.2 s, amax 3 (not degree 4)": {"goal": [1.0, 0.0], "tf": 1.2, "amax": 3.0},
        "paper 1, tf = 1.2 s": {**fields_of(omnitraj.paper_scenario(1).problem), "tf": 1.2},
    }


def measure(runs):
    """{case: (median seconds, status, hint codes)} with this interpreter's omnitraj."""
    out = {}
    for name, fields in cases().items():
        fields = {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in fields.items()}
        times = []
        for _ in range(runs):
            try:
                problem = omnitraj.Problem(**fields)
            except ValueError as error:  # an earlier omnitraj refused some of these as misuse
                out[name] = (0.0, "ValueError", [str(error).split(":")[0]])
                break
            started = time.perf_counter()
            result = omnitraj.solve(problem)
            times.append(time.perf_counter() - started)
            out[name] = (statistics.median(times), str(result.status), [str(h.code) for h in result.hints])
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--before", metavar="PYTHON", help="an interpreter with an earlier omnitraj")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print(json.dumps(measure(args.runs)))
        return
    before = {}
    if args.before:
        env = {**os.environ, "PYTHONPATH": ""}
        text = subprocess.run([args.before, __file__, "--worker", "--runs", str(args.runs)], capture_output=True,
                              text=True, check=True, cwd="/", env=env).stdout
        before = json.loads(text)
    after = measure(args.runs)

    def codes(hints):
        return ", ".join(dict.fromkeys(h for h in hints if h != "violated_constraint")) or "-"

    print(f"omnitraj {omnitraj.__version__}, median of {args.runs} calls with the default options")
    if before:
        print("| request | before: status, time | after: status, time | after: hint |")
        print("|---|---|---|---|")
        for name, (seconds, status, hints) in after.items():
            b_seconds, b_status, _ = before[name]
            b_time = "refused as misuse" if b_status == "ValueError" else f"{b_status}, {1e3 * b_seconds:.0f} ms"
            print(f"| {name} | {b_time} | {status}, {1e3 * seconds:.1f} ms | {codes(hints)} |")
    else:
        print("| request | status | time [ms] | hints |")
        print("|---|---|---|---|")
        for name, (seconds, status, hints) in after.items():
            print(f"| {name} | {status} | {1e3 * seconds:.1f} | {codes(hints)} |")


if __name__ == "__main__":
    main()
