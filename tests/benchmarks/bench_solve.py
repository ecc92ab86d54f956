"""Times omnitraj.solve on the paper's scenarios from Python and from C++ and prints one table.

Usage: python tests/benchmarks/bench_solve.py [--runs N] [--cpp PATH_TO_bench_solve]
The C++ column needs the bench_solve program (built by CMake into the build folder).
"""

import argparse
import os
import platform
import statistics
import subprocess
import time

import omnitraj


def python_rows(runs):
    rows = {}
    for number in (1, 2):
        scenario = omnitraj.paper_scenario(number)
        for start in ("default", "published"):
            guess = (scenario.published_x, scenario.published_y) if start == "published" else None
            times = []
            for _ in range(runs):
                begin = time.perf_counter()
                result = omnitraj.solve(scenario.problem, initial_guess=guess)
                times.append(1e3 * (time.perf_counter() - begin))
            rows[(number, start)] = (statistics.median(times), result.iterations, str(result.status), result.cost)
    return rows


def cpp_rows(program, runs):
    output = subprocess.run([program, str(runs)], check=True, capture_output=True, text=True).stdout
    rows = {}
    for line in output.splitlines():
        number, start, _, median, iterations, status = line.split()
        rows[(int(number), start)] = (float(median), int(iterations), status)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--cpp", default=os.path.join("build", "cpp", "tests", "benchmarks", "bench_solve"))
    args = parser.parse_args()
    py = python_rows(args.runs)
    cpp = cpp_rows(args.cpp, args.runs) if os.path.exists(args.cpp) else {}
    print(f"omnitraj {omnitraj.__version__}, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cores, median of {args.runs} solves")
    print("| scenario | start | status | J | iterations | Python [ms] | C++ [ms] |")
    print("|---|---|---|---|---|---|---|")
    for key, (median, iterations, status, cost) in py.items():
        cpp_ms = f"{cpp[key][0]:.2f}" if key in cpp else "-"
        print(f"| {key[0]} | {key[1]} | {status} | {cost:.5f} | {iterations} | {median:.2f} | {cpp_ms} |")


if __name__ == "__main__":
    main()
