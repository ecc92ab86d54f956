"""Benchmarks omnitraj.solve against CasADi + Ipopt and SciPy SLSQP on the same problems.

Usage: python tests/benchmarks/bench_peers.py [--quick] [--detail] [--repeats R] [--budget S] [--seeds K]
                                             [--timeout S] [--ipopt-max-wall-time S]
Full run: about an hour, mostly CasADi N=500 on 32 obstacles (minutes per solve); --quick: ~10 min.
Each method on each problem runs in a forked child process killed after --timeout seconds
(600; --quick 120).

Methods, each from its default or zero start:
  omnitraj            omnitraj.solve(problem), constraints enforced exactly in continuous time.
  CasADi+Ipopt N=...  casadi.nlpsol('s', 'ipopt') on the reduced variables z (normalized time
                      tau = t / tf, see peers.py), exact quadratic cost, constraints sampled at N
                      uniform times, z = 0 start. Built once per problem and N, outside the timing.
  SLSQP N=100         scipy.optimize.minimize(method='SLSQP') on the same sampled NLP, analytic
                      gradients, vectorized constraint with Jacobian, z = 0 start, default options.

Every result is judged by omnitraj.certify (exact worst margins over [0, tf]): worst relative margin
(negative = violated), truly feasible (>= -1e-9), and the deepest obstacle penetration in metres.
Progress goes to stderr; the tables (markdown) go to stdout.
"""

import argparse
import datetime
import hashlib
import json
import math
import multiprocessing
import os
import platform
import statistics
import sys
import time
import traceback
from dataclasses import dataclass

# OpenBLAS's worker threads keep spinning after each call; on these tiny problems they only take the
# CPU from the solvers (measured on a loaded 2-core machine: SLSQP 1.3 ms -> 50-80 ms, omnitraj slowed
# 2x in the same process). One BLAS thread unless the caller set OPENBLAS_NUM_THREADS; set before numpy.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np
import omnitraj

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import CasadiPeer, Outcome, ReducedProblem, SlsqpPeer

FEASIBILITY_TOLERANCE = 1e-9
CASADI_SAMPLES = (20, 100, 500)
SLSQP_SAMPLES = 100
PAPER_DEGREES = (4, 8, 12)
RANDOM_OBSTACLE_COUNTS = (2, 8, 32)
RANDOM_DEGREE = 8
REFERENCE = "omnitraj"
SUMMARY_PEER = "CasADi+Ipopt N=100"


# ---------------------------------------------------------------------------------------------------
# Problems


@dataclass
class Case:
    label: str
    problem: "omnitraj.Problem"
    group: str  # "paper" or "random k" (k obstacles)


def finite_or_none(limit):
    return limit if math.isfinite(limit) else None


def with_degree(problem, degree):
    """The same problem (fields copied) at another polynomial degree."""
    return omnitraj.Problem(start=list(problem.start), goal=list(problem.goal), tf=problem.tf,
                            obstacles=[(o.x, o.y, o.radius) for o in problem.obstacles],
                            vmax=finite_or_none(problem.vmax), amax=finite_or_none(problem.amax), Q=np.asarray(problem.Q),
                            R=np.asarray(problem.R), degree=degree)


def random_problem(count, seed, degree=RANDOM_DEGREE):
    """Start (0, 0) and goal (1, 1) at rest, tf = 3, vmax = 1, amax = 1.5; `count` circles with radii
    uniform in [0.03, 0.1] and centres uniform in the unit box, each at least 0.02 m clear of start and goal."""
    rng = np.random.default_rng(seed)
    start, goal = np.array([0.0, 0.0]), np.array([1.0, 1.0])
    obstacles = []
    while len(obstacles) < count:
        radius = rng.uniform(0.03, 0.1)
        centre = rng.uniform(0.0, 1.0, size=2)
        if min(np.linalg.norm(centre - start), np.linalg.norm(centre - goal)) > radius + 0.02:
            obstacles.append((float(centre[0]), float(centre[1]), float(radius)))
    return omnitraj.Problem(start=[0.0, 0.0, 0.0, 0.0], goal=[1.0, 1.0, 0.0, 0.0], tf=3.0,
                            obstacles=obstacles, vmax=1.0, amax=1.5, degree=degree)


def random_seeds(count, per_count):
    return [1000 * count + k for k in range(per_count)]


def build_cases(seeds_per_count):
    cases = []
    for number in (1, 2):
        base = omnitraj.paper_scenario(number).problem
        for degree in PAPER_DEGREES:
            cases.append(Case(f"paper {number}, n={degree}", with_degree(base, degree), "paper"))
    for count in RANDOM_OBSTACLE_COUNTS:
        for seed in random_seeds(count, seeds_per_count):
            cases.append(Case(f"random {count} obst., seed {seed}", random_problem(count, seed), f"random {count}"))
    return cases


# ---------------------------------------------------------------------------------------------------
# Methods: each builds (outside the timing) a zero-argument solve call and a converter to an Outcome.


def omnitraj_method(problem):
    def convert(result):
        return Outcome(str(result.status), result.trajectory, result.cost, result.iterations)

    return (lambda: omnitraj.solve(problem)), convert


def casadi_method(N, max_wall_time=None):
    def build(problem):
        peer = CasadiPeer(ReducedProblem(problem), N, max_wall_time)
        return peer.solve, peer.outcome

    return build


def slsqp_method(N):
    def build(problem):
        peer = SlsqpPeer(ReducedProblem(problem), N)
        return peer.solve, peer.outcome

    return build


DEFAULT_IPOPT_MAX_WALL_TIME = 0.0  # no cap: Ipopt's default; the cell timeout bounds a hung solve
DEFAULT_CELL_TIMEOUT = 600.0
QUICK_CELL_TIMEOUT = 120.0
IPOPT_MAX_WALL_TIME = None  # set from --ipopt-max-wall-time


def methods():
    listing = [(REFERENCE, omnitraj_method)]
    listing += [(f"CasADi+Ipopt N={N}", casadi_method(N, IPOPT_MAX_WALL_TIME)) for N in CASADI_SAMPLES]
    listing.append((f"SLSQP N={SLSQP_SAMPLES}", slsqp_method(SLSQP_SAMPLES)))
    return listing


# ---------------------------------------------------------------------------------------------------
# Timing and certification


def time_solves(call, repeats, budget):
    """Median wall time [s] of `call` from Python, the number of timed calls, and the last output.

    One untimed warm-up call first; if it alone exceeds the budget [s] it is the only sample. Otherwise
    timed calls until there are `repeats` of them or their total exceeds the budget."""
    begin = time.perf_counter()
    output = call()
    warm_up = time.perf_counter() - begin
    if warm_up >= budget:
        return warm_up, 1, output
    times = []
    while len(times) < repeats and sum(times) < budget:
        begin = time.perf_counter()
        output = call()
        times.append(time.perf_counter() - begin)
    return statistics.median(times), len(times), output


@dataclass
class Verdict:
    """omnitraj.certify's judgement of a trajectory."""

    worst_margin: float  # least relative margin over every constraint; negative = violated
    worst_name: str
    feasible: bool
    penetration: float  # deepest obstacle penetration [m]; 0 if none


def certify(problem, trajectory):
    certificate = omnitraj.certify(problem, trajectory)
    worst = certificate.worst()
    penetration = 0.0
    for item in certificate.constraints:
        if item.kind == omnitraj.ConstraintKind.obstacle and item.margin < 0.0:
            radius = math.sqrt(item.scale)  # scale = r^2, margin = min d^2 - r^2
            penetration = max(penetration, radius - math.sqrt(max(item.margin + item.scale, 0.0)))
    return Verdict(worst.relative_margin, worst.name, certificate.feasible(FEASIBILITY_TOLERANCE), penetration)


@dataclass
class Row:
    case: Case
    method: str
    median: float = math.nan  # [s]
    runs: int = 0
    status: str = "error"
    cost: float = math.nan
    iterations: object = None
    verdict: Verdict = None
    error: str = ""
    ratio: float = math.nan  # median / omnitraj's median on the same case
    timed_out: bool = False  # killed after the cell timeout; median is then that timeout (a lower bound)


def run_method(case, name, build, repeats, budget):
    """Builds, times and certifies one method on one case; any exception becomes status 'error'."""
    row = Row(case, name)
    try:
        call, convert = build(case.problem)
        row.median, row.runs, output = time_solves(call, repeats, budget)
        outcome = convert(output)
        row.status, row.cost, row.iterations = outcome.status, outcome.cost, outcome.iterations
        row.verdict = certify(case.problem, outcome.trajectory)
    except Exception as exc:  # noqa: BLE001 (a peer failing must not stop the benchmark)
        row.status = "error"
        row.error = f"{type(exc).__name__}: {exc}".splitlines()[0][:120]
        traceback.print_exc(file=sys.stderr)
    return row


def _cell_child(sender, case, name, build, repeats, budget):
    row = run_method(case, name, build, repeats, budget)
    iterations = None if row.iterations is None else int(row.iterations)
    sender.send((row.median, row.runs, row.status, float(row.cost), iterations, row.verdict, row.error))
    sender.close()


def run_cell(case, name, build, repeats, budget, timeout):
    """run_method in a forked child process killed after `timeout` seconds, so that a solver that hangs
    (one CasADi/Ipopt iteration has spent over 20 minutes in MUMPS memory reallocations, where Ipopt's
    max_wall_time cannot stop it) or crashes costs one cell, not the benchmark."""
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    child = context.Process(target=_cell_child, args=(sender, case, name, build, repeats, budget), daemon=True)
    child.start()
    sender.close()
    row = Row(case, name)
    try:
        if receiver.poll(timeout):
            (row.median, row.runs, row.status, row.cost, row.iterations, row.verdict, row.error) = receiver.recv()
        else:
            row.status, row.median, row.timed_out = f"timeout (> {timeout:g} s)", timeout, True
    except EOFError:  # the child died without an answer
        row.error = "worker died without an answer"
    finally:
        receiver.close()
        child.join(1.0)
        if child.is_alive():
            child.kill()
            child.join()
    if row.error and child.exitcode not in (0, None):
        row.error = f"worker exited with code {child.exitcode}"
    return row


class Checkpoint:
    """Finished cells as JSON lines, so that a run that was stopped can resume (--checkpoint PATH).

    A cell is reused only if it was measured with the same settings and the same omnitraj build, and its
    worker did not die (a killed worker is measured again)."""

    def __init__(self, path, settings):
        self.path, self.settings, self.done, self.reused = path, settings, {}, 0
        if path and os.path.exists(path):
            with open(path) as handle:
                for line in handle:
                    record = json.loads(line)
                    if record["settings"] == settings and not record["error"].startswith("worker "):
                        self.done[(record["case"], record["method"])] = record

    def lookup(self, case, method):
        record = self.done.get((case.label, method))
        if record is None:
            return None
        self.reused += 1
        verdict = Verdict(**record["verdict"]) if record["verdict"] else None
        return Row(case, method, record["median"], record["runs"], record["status"], record["cost"],
                   record["iterations"], verdict, record["error"], timed_out=record["timed_out"])

    def save(self, row):
        if not self.path:
            return
        record = {"settings": self.settings, "case": row.case.label, "method": row.method,
                  "median": row.median, "runs": row.runs, "status": row.status, "cost": row.cost,
                  "iterations": row.iterations, "verdict": row.verdict.__dict__ if row.verdict else None,
                  "error": row.error, "timed_out": row.timed_out}
        with open(self.path, "a") as handle:
            handle.write(json.dumps(record) + "\n")


def run_all(cases, repeats, budget, timeout, checkpoint):
    rows = []
    for case in cases:
        for name, build in methods():
            began = time.perf_counter()
            row = checkpoint.lookup(case, name)
            source = "checkpoint"
            if row is None:
                row = run_cell(case, name, build, repeats, budget, timeout)
                checkpoint.save(row)
                source = f"{time.perf_counter() - began:.1f} s"
            print(f"  {case.label:32s} {name:20s} {fmt_ms(row.median):>10s} ms x{row.runs:<3d} {row.status}"
                  f"  ({source})", file=sys.stderr, flush=True)
            rows.append(row)
    set_ratios(rows)
    return rows


def set_ratios(rows):
    """ratio = median / omnitraj's median on the same case (nan if omnitraj has no time there)."""
    references = {r.case.label: r for r in rows if r.method == REFERENCE}
    for row in rows:
        reference = references.get(row.case.label)
        usable = reference is not None and reference.median > 0 and not reference.timed_out
        row.ratio = row.median / reference.median if usable else math.nan


# ---------------------------------------------------------------------------------------------------
# Tables


def fmt_ms(seconds):
    if not math.isfinite(seconds):
        return "-"
    ms = 1e3 * seconds
    return f"{ms:.0f}" if ms >= 100 else f"{ms:.1f}" if ms >= 1 else f"{ms:.3f}"


def fmt_ratio(ratio):
    return "-" if not math.isfinite(ratio) else f"{ratio:.2f}" if ratio < 10 else f"{ratio:.0f}"


def fmt_margin(value):
    return f"{value:.2e}" if abs(value) < 1e-2 else f"{value:.3f}"


def fmt_depth(metres):
    return "0" if metres == 0.0 else f"{metres:.1e}"


def row_cells(row):
    v = row.verdict
    status = row.status if not row.error else f"error ({row.error})"
    bound = ">" if row.timed_out else ""
    return [row.method, bound + fmt_ms(row.median), str(row.runs), bound + fmt_ratio(row.ratio), status,
            "-" if not math.isfinite(row.cost) else f"{row.cost:.5f}",
            "-" if row.iterations is None else str(row.iterations),
            "-" if v is None else f"{fmt_margin(v.worst_margin)} ({v.worst_name})",
            "-" if v is None else ("yes" if v.feasible else "NO"),
            "-" if v is None else fmt_depth(v.penetration)]


def markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cells) + " |" for cells in rows]
    return "\n".join(lines)


DETAIL_HEADER = ["problem", "method", "median [ms]", "runs", "x omnitraj", "status", "J", "iterations",
                 "worst rel. margin (constraint)", "truly feasible", "penetration [m]"]


def detail_table(rows):
    return markdown(DETAIL_HEADER, [[row.case.label] + row_cells(row) for row in rows])


def aggregate_table(rows):
    header = ["obstacles", "method", "median of medians [ms]", "median ratio to omnitraj", "solved",
              "truly feasible", "solved & truly feasible", "least worst rel. margin", "max penetration [m]"]
    body = []
    for count in RANDOM_OBSTACLE_COUNTS:
        group = [r for r in rows if r.case.group == f"random {count}"]
        for name, _ in methods():
            mine = [r for r in group if r.method == name]
            times = [r.median for r in mine if math.isfinite(r.median)]
            ratios = [r.ratio for r in mine if math.isfinite(r.ratio)]
            judged = [r for r in mine if r.verdict is not None]
            solved = sum(r.status == "solved" for r in mine)
            feasible = sum(r.verdict.feasible for r in judged)
            both = sum(r.status == "solved" and r.verdict.feasible for r in judged)
            errors = sum(r.status == "error" for r in mine)
            timeouts = sum(r.timed_out for r in mine)
            bound = ">=" if timeouts else ""  # timeouts enter the medians as the timeout, a lower bound
            failures = ", ".join(f"{k} {word}" for k, word in ((errors, "error"), (timeouts, "timeout")) if k)
            body.append([str(count), name,
                         bound + fmt_ms(statistics.median(times)) if times else "-",
                         bound + fmt_ratio(statistics.median(ratios)) if ratios else "-",
                         f"{solved}/{len(mine)}" + (f" ({failures})" if failures else ""),
                         f"{feasible}/{len(mine)}", f"{both}/{len(mine)}",
                         fmt_margin(min(r.verdict.worst_margin for r in judged)) if judged else "-",
                         fmt_depth(max(r.verdict.penetration for r in judged)) if judged else "-"])
    return markdown(header, body)


def summary(rows):
    lines = [f"Ratio = median wall time of {SUMMARY_PEER} / omnitraj's (> 1: omnitraj is faster).", ""]
    for number in (1, 2):
        label = f"paper {number}, n=4"
        ref = next((r for r in rows if r.case.label == label and r.method == REFERENCE), None)
        peer = next((r for r in rows if r.case.label == label and r.method == SUMMARY_PEER), None)
        if ref is None or peer is None:
            continue
        lines.append(f"- Paper scenario {number}, degree 4: {SUMMARY_PEER} {fmt_ms(peer.median)} ms vs omnitraj "
                     f"{fmt_ms(ref.median)} ms, ratio {fmt_ratio(peer.ratio)}; {SUMMARY_PEER} {peer.status}, "
                     f"truly feasible: {describe_feasible(peer)}; omnitraj {ref.status}, "
                     f"truly feasible: {describe_feasible(ref)}.")
    group = [r for r in rows if r.case.group == "random 8"]
    peers = [r for r in group if r.method == SUMMARY_PEER]
    refs = [r for r in group if r.method == REFERENCE]
    ratios = [r.ratio for r in peers if math.isfinite(r.ratio)]
    if ratios:
        lines.append(f"- Random, 8 obstacles, degree 8 ({len(peers)} seeds): median ratio {fmt_ratio(statistics.median(ratios))} "
                     f"(range {fmt_ratio(min(ratios))} to {fmt_ratio(max(ratios))}); truly feasible: "
                     f"{SUMMARY_PEER} {sum(bool(r.verdict and r.verdict.feasible) for r in peers)}/{len(peers)}, "
                     f"omnitraj {sum(bool(r.verdict and r.verdict.feasible) for r in refs)}/{len(refs)}.")
    return "\n".join(lines)


def describe_feasible(row):
    if row.verdict is None:
        return "-"
    v = row.verdict
    return "yes" if v.feasible else f"NO (worst {fmt_margin(v.worst_margin)} at {v.worst_name})"


def build_digest():
    with open(omnitraj._core.__file__, "rb") as handle:
        return hashlib.md5(handle.read()).hexdigest()[:12]


def module_identity():
    """Which build of omnitraj this process loaded: the extension's path, mtime and md5 (read at start)."""
    path, digest = omnitraj._core.__file__, build_digest()
    mtime = datetime.datetime.fromtimestamp(os.path.getmtime(path)).astimezone().isoformat(timespec="seconds")
    return f"{path} (modified {mtime}, md5 {digest})"


def load_average():
    try:
        return "/".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def machine_header(repeats, budget, seeds_per_count, identity, load_before, started, timeout):
    import casadi
    import scipy

    return "\n".join([
        "# omnitraj vs CasADi + Ipopt and SciPy SLSQP",
        "",
        f"- date: started {started}, finished {datetime.datetime.now().astimezone().isoformat(timespec='seconds')}",
        (f"- machine: {platform.platform()}, {platform.processor() or platform.machine()}, "
         f"{os.cpu_count()} CPUs (os.cpu_count); load average (1/5/15 min) at start {load_before}, "
         f"at end {load_average()}"),
        f"- omnitraj build: {identity}",
        f"- OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')} (numpy/scipy BLAS threads)",
        (f"- Python {platform.python_version()}, omnitraj {omnitraj.__version__}, casadi {casadi.__version__}, "
         f"scipy {scipy.__version__}, numpy {np.__version__}"),
        (f"- median of up to {repeats} timed solves after one warm-up, fewer once they add up to {budget:g} s "
         f"(the runs column; 1 may be the warm-up alone when it took longer); wall time from Python; each method on each problem runs in a forked child "
         f"process, killed after {timeout:g} s (timeout: the time shown is a lower bound)"),
        (f"- peers: variables z = (alpha_4..alpha_n, beta_4..beta_n) in normalized time tau = t/tf "
         f"(alpha_k = a_k tf^k), zero start, exact quadratic cost, constraints at N uniform samples; "
         f"Ipopt defaults except print_level 0, print_time False, sb yes"
         f"{'' if IPOPT_MAX_WALL_TIME is None else f', max_wall_time {IPOPT_MAX_WALL_TIME:g}'}; SLSQP defaults"),
        "- x omnitraj = the method's median / omnitraj's median on the same problem (> 1: omnitraj is faster)",
        (f"- truly feasible: omnitraj.certify relative margin >= -{FEASIBILITY_TOLERANCE:g} for every constraint "
         f"over [0, tf]; penetration = max over obstacles of r - min distance [m] (0 if no obstacle is entered; "
         f"values below ~1e-10 m are within the tolerance)"),
        (f"- random problems: seeds {', '.join(str(s) for c in RANDOM_OBSTACLE_COUNTS for s in random_seeds(c, seeds_per_count))} "
         f"(numpy default_rng(seed)), degree {RANDOM_DEGREE}"),
    ])


# ---------------------------------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help=f"5 repeats, 2 s budget per cell, 2 seeds, {QUICK_CELL_TIMEOUT:g} s timeout")
    parser.add_argument("--repeats", type=int, help="timed solves per cell (default 20, --quick 5)")
    parser.add_argument("--budget", type=float, help="seconds of timed solves per cell, about (default 10, --quick 2)")
    parser.add_argument("--seeds", type=int, help="random problems per obstacle count (default 5, --quick 2)")
    parser.add_argument("--ipopt-max-wall-time", type=float, default=DEFAULT_IPOPT_MAX_WALL_TIME,
                        help="cap each CasADi/Ipopt solve [s] (Ipopt's max_wall_time; default "
                             f"{DEFAULT_IPOPT_MAX_WALL_TIME:g}; 0: no cap)")
    parser.add_argument("--timeout", type=float,
                        help="seconds after which one method on one problem (build, warm-up and timed solves, "
                             f"run in a child process) is killed and reported as timeout "
                             f"(default {DEFAULT_CELL_TIMEOUT:g}, --quick {QUICK_CELL_TIMEOUT:g})")
    parser.add_argument("--checkpoint", metavar="PATH",
                        help="append each finished cell to PATH (JSON lines) and reuse the cells already there "
                             "(same settings and omnitraj build) to resume a stopped run")
    parser.add_argument("--detail", action="store_true", help="also print every random problem's rows")
    args = parser.parse_args()
    repeats = args.repeats or (5 if args.quick else 20)
    budget = args.budget or (2.0 if args.quick else 10.0)
    seeds = args.seeds or (2 if args.quick else 5)
    timeout = args.timeout or (QUICK_CELL_TIMEOUT if args.quick else DEFAULT_CELL_TIMEOUT)
    global IPOPT_MAX_WALL_TIME
    IPOPT_MAX_WALL_TIME = args.ipopt_max_wall_time if args.ipopt_max_wall_time > 0 else None

    began = time.perf_counter()
    started = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    identity, load_before = module_identity(), load_average()
    cases = build_cases(seeds)
    settings = {"build": build_digest(), "repeats": repeats, "budget": budget, "timeout": timeout,
                "ipopt_max_wall_time": IPOPT_MAX_WALL_TIME, "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS")}
    checkpoint = Checkpoint(args.checkpoint, settings)
    rows = run_all(cases, repeats, budget, timeout, checkpoint)

    print(machine_header(repeats, budget, seeds, identity, load_before, started, timeout))
    if checkpoint.reused:
        print(f"- {checkpoint.reused} of {len(rows)} cells reused from {args.checkpoint} (an earlier session, "
              f"same settings and omnitraj build); the date and load above are this session's")
    print("\n## Paper scenarios (Table I), degrees " + ", ".join(map(str, PAPER_DEGREES)) + "\n")
    print(detail_table([r for r in rows if r.case.group == "paper"]))
    print(f"\n## Random problems, degree {RANDOM_DEGREE}, {seeds} seeds per obstacle count\n")
    print(aggregate_table(rows))
    if args.detail:
        print("\n### Every random problem\n")
        print(detail_table([r for r in rows if r.case.group.startswith("random")]))
    print("\n## Summary\n")
    print(summary(rows))
    print(f"\nTotal runtime: {time.perf_counter() - began:.0f} s" + (" (this session)" if checkpoint.reused else ""))


if __name__ == "__main__":
    main()
