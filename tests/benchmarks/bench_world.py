"""What a changing world costs omnitraj: moving circles against static ones, walls against circles,
with CasADi + Ipopt on the same problems in the same process.

Usage: python tests/benchmarks/bench_world.py [--quick] [--seeds K] [--runs R] [--peer-runs R]
                                              [--ipopt-max-wall-time S]
--quick: 5 seeds, few runs (under a minute on 2 cores); default: 10 seeds, more runs.

Problems (seed k, numpy default_rng(k)); the robot goes from (0, 0) to (4, 0), at rest at both ends,
tf = 8 s, vmax = 2 m/s, amax = 3 m/s^2 (loose enough that every problem has a solution):
  static circles   8 circles, radii 0.1-0.2 m, one near each of x = 0.7..3.3 m, |y| <= 0.3 m.
  moving circles   the same 8 circles moving at 0.1-0.5 m/s across the route (within 30 degrees of
                   perpendicular), each at its static centre at the time a straight-line robot passes it.
  10 circles       the room's 10 walls below replaced by circles at the segments' midpoints, radius
                   clearance + 0.05 m.
  room, 10 walls   a 5 m x 2 m room (4 walls) and 3 partitions across it at x ~ 1, 2, 3 m, each 2 wall
                   segments with a 0.5 m gap at a random height; clearance 0.1 m.

Columns. omnitraj: median over the seeds of each problem's median wall time of omnitraj.solve from
Python (after one warm-up), median Ipopt iterations, and how many seeds omnitraj solved with a trajectory
omnitraj.certify finds feasible for all t (the seeds it did not are named with their status).
CasADi N=50: casadi.nlpsol('s', 'ipopt') on the reduced variables of peers.py (exact quadratic cost,
z = 0 start) with every constraint sampled at 50 uniform times (peers.casadi_world_constraints: a moving
centre at each sample's time, a wall's distance to its segment with the projection clamped by fmin/fmax);
the same medians, how many of its results omnitraj.certify calls feasible (and how many Ipopt called
solved), and the deepest entry into a circle or a wall's clearance among the infeasible ones [m]
("crossed": through the wall itself; 0 where only vmax or amax is exceeded, with that limit's least
relative margin, -1e-9 being the certificate's tolerance).
Ratio: omnitraj's median time on this row over its median on the row above (moving / static,
walls / circles); "per it." the same ratio of the median time per Ipopt iteration. The target is <= 1.5.
"""

import argparse
import math
import os
import platform
import statistics
import sys
import time

# OpenBLAS's spinning worker threads take the CPU from both solvers on these small problems (see
# bench_peers.py); one thread unless the caller chose otherwise, set before numpy loads.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import casadi
import numpy as np
import omnitraj

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peers import CasadiWorldPeer, ReducedProblem

SAMPLES = 50
LENGTH, TF, VMAX, AMAX = 4.0, 8.0, 2.0, 3.0
CLEARANCE = 0.1
FEASIBILITY_TOLERANCE = 1e-9


# ---------------------------------------------------------------------------------------------------
# Problems


def problem(degree, obstacles=(), walls=()):
    return omnitraj.Problem(goal=(LENGTH, 0.0), tf=TF, obstacles=list(obstacles), walls=list(walls),
                            vmax=VMAX, amax=AMAX, degree=degree)


def crossing_circles(seed, moving):
    rng = np.random.default_rng(seed)
    xs = np.linspace(0.7, LENGTH - 0.7, 8) + rng.uniform(-0.1, 0.1, 8)
    circles = []
    for x in xs:
        y, radius = rng.uniform(-0.3, 0.3), rng.uniform(0.1, 0.2)
        speed, heading = rng.uniform(0.1, 0.5), math.pi / 2 + rng.uniform(-math.pi / 6, math.pi / 6)
        sign = rng.choice((-1.0, 1.0))
        vx, vy = sign * speed * math.cos(heading), sign * speed * math.sin(heading)
        # Meeting the robot where it would be on the straight line makes every crossing matter.
        meet = TF * x / LENGTH
        if moving:
            circles.append(omnitraj.Obstacle(x - vx * meet, y - vy * meet, radius, vx, vy))
        else:
            circles.append(omnitraj.Obstacle(x, y, radius))
    return circles


def room_walls(seed):
    rng = np.random.default_rng(seed)
    left, right, low, high = -0.5, LENGTH + 0.5, -1.0, 1.0
    segments = [(left, low, right, low), (right, low, right, high), (right, high, left, high),
                (left, high, left, low)]
    for x in (1.0, 2.0, 3.0):
        x += rng.uniform(-0.1, 0.1)
        gap = rng.uniform(-0.5, 0.5)
        segments += [(x, low, x, gap - 0.25), (x, gap + 0.25, x, high)]
    return [omnitraj.Wall(*s, CLEARANCE) for s in segments]


def midpoint_circles(walls):
    return [omnitraj.Obstacle(0.5 * (w.x1 + w.x2), 0.5 * (w.y1 + w.y2), w.clearance + 0.05) for w in walls]


# Each row: label, degree, problem of a seed, and the row its ratio compares with (or None).
def rows():
    listing = []
    for degree in (6, 8):
        listing.append(("8 static circles", degree, lambda s, d=degree: problem(d, crossing_circles(s, False)),
                        None))
        listing.append(("8 moving circles", degree, lambda s, d=degree: problem(d, crossing_circles(s, True)),
                        "moving / static"))
    listing.append(("10 circles at the walls' midpoints", 8,
                    lambda s: problem(8, obstacles=midpoint_circles(room_walls(s))), None))
    listing.append(("room, 10 walls", 8, lambda s: problem(8, walls=room_walls(s)), "walls / circles"))
    return listing


# ---------------------------------------------------------------------------------------------------
# Measuring


def timed(call, runs, budget):
    """Median wall time [s] of call() after one untimed warm-up, the number of timed calls, the last output.

    The warm-up alone is the sample when it exceeds the budget [s]; otherwise timed calls until `runs`
    of them or their sum exceeds the budget."""
    begin = time.perf_counter()
    output = call()
    warm_up = time.perf_counter() - begin
    if warm_up >= budget:
        return warm_up, output
    times = []
    while len(times) < runs and sum(times) < budget:
        begin = time.perf_counter()
        output = call()
        times.append(time.perf_counter() - begin)
    return statistics.median(times), output


def depth(certificate):
    """Deepest entry [m] into a circle or a wall's clearance (margin = d^2 - r^2, scale = r^2) and its kind."""
    worst, kind = 0.0, ""
    for item in certificate.constraints:
        if item.kind in (omnitraj.ConstraintKind.obstacle, omnitraj.ConstraintKind.wall) and item.margin < 0.0:
            entry = math.sqrt(item.scale) - math.sqrt(max(item.margin + item.scale, 0.0))
            if entry > worst:
                worst, kind = entry, str(item.kind)
                # d = 0 on a wall: the path goes through the wall itself, not only into its clearance.
                if item.kind == omnitraj.ConstraintKind.wall and item.margin + item.scale <= 1e-12 * item.scale:
                    kind = "wall, crossed"
    return worst, kind


def measure(make, seed, args):
    p = make(seed)
    seconds, result = timed(lambda: omnitraj.solve(p), args.runs, args.budget)
    certificate = omnitraj.certify(p, omnitraj.Trajectory(result.x_coeffs, result.y_coeffs, p.tf))
    mine = {"time": seconds, "iterations": result.iterations, "status": str(result.status),
            "certified": result.status == omnitraj.Status.solved and certificate.feasible(FEASIBILITY_TOLERANCE)}

    # Built outside the timing, as a CasADi user builds once and solves many times.
    peer = CasadiWorldPeer(ReducedProblem(p), SAMPLES, args.ipopt_max_wall_time)
    seconds, solution = timed(peer.solve, args.peer_runs, args.peer_budget)
    outcome = peer.outcome(solution)
    certificate = omnitraj.certify(p, outcome.trajectory)
    entry, kind = depth(certificate)
    theirs = {"time": seconds, "iterations": outcome.iterations, "status": outcome.status,
              "feasible": certificate.feasible(FEASIBILITY_TOLERANCE), "depth": entry, "kind": kind,
              "worst": certificate.worst(),
              "capped": outcome.status == "Maximum_WallTime_Exceeded"}
    return mine, theirs


# ---------------------------------------------------------------------------------------------------
# Table


def ms(seconds):
    value = 1e3 * seconds
    return f"{value:.0f}" if value >= 100 else f"{value:.1f}"


def median(values):
    return statistics.median(values) if values else math.nan


def per_iteration(results):
    return median([r["time"] / r["iterations"] for r in results if r["iterations"]])


def table(measured, seeds):
    header = ["problem", "degree", "omnitraj [ms]", "omnitraj iterations", "omnitraj certified",
              f"CasADi N={SAMPLES} [ms]", "CasADi iterations", "CasADi feasible (Ipopt solved)",
              "CasADi worst depth [m]", "omnitraj ratio"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    previous = None
    for (label, degree, _, compare), results in measured:
        mine = [m for m, _ in results]
        theirs = [t for _, t in results]
        failed = [f"seed {s}: {m['status']}" for s, m in zip(seeds, mine) if not m["certified"]]
        certified = f"{sum(m['certified'] for m in mine)}/{len(mine)}" + (f" ({', '.join(failed)})" if failed else "")
        infeasible = [t for t in theirs if not t["feasible"]]
        deepest = max(infeasible, key=lambda t: t["depth"], default=None)
        if deepest is None:
            worst = "-"
        elif deepest["depth"] > 0.0:
            worst = f"{deepest['depth']:.1e} ({deepest['kind']})"
        else:
            # Only a limit is exceeded; its relative margin tells a sampling gap from Ipopt's tolerance.
            least = min((t["worst"] for t in infeasible), key=lambda m: m.relative_margin)
            worst = f"0 (only {least.name}, rel. margin {least.relative_margin:.1e})"
        capped = sum(t["capped"] for t in theirs)
        peer_time = (">=" if capped else "") + ms(median([t["time"] for t in theirs]))
        feasible = (f"{sum(t['feasible'] for t in theirs)}/{len(theirs)} "
                    f"({sum(t['status'] == 'solved' for t in theirs)} solved"
                    + (f", {capped} at the wall-time cap" if capped else "") + ")")
        ratio = "-"
        if compare and previous:
            before = [m for m, _ in previous]
            ratio = (f"{compare} = {median([m['time'] for m in mine]) / median([m['time'] for m in before]):.2f} "
                     f"(per it. {per_iteration(mine) / per_iteration(before):.2f})")
        lines.append("| " + " | ".join([
            label, str(degree), ms(median([m["time"] for m in mine])),
            f"{median([m['iterations'] for m in mine]):g}", certified, peer_time,
            f"{median([t['iterations'] for t in theirs if t['iterations'] is not None]):g}", feasible, worst,
            ratio]) + " |")
        previous = results
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="5 seeds and few runs")
    parser.add_argument("--seeds", type=int, help="seeds 0..K-1 per row (default 10, --quick 5)")
    parser.add_argument("--runs", type=int, help="timed omnitraj solves per problem (default 30, --quick 10)")
    parser.add_argument("--peer-runs", type=int, help="timed CasADi solves per problem (default 5, --quick 2)")
    parser.add_argument("--ipopt-max-wall-time", type=float,
                        help="cap on one CasADi/Ipopt solve [s] (default 60, --quick 15)")
    args = parser.parse_args()
    args.seeds = args.seeds or (5 if args.quick else 10)
    args.runs = args.runs or (10 if args.quick else 30)
    args.peer_runs = args.peer_runs or (2 if args.quick else 5)
    args.ipopt_max_wall_time = args.ipopt_max_wall_time or (15.0 if args.quick else 60.0)
    # Seconds of timed solves per problem beyond which fewer runs are taken: slow seeds must not
    # dominate the run time, and a median of a few slow solves is as telling as of many.
    args.budget = 2.0 if args.quick else 5.0
    args.peer_budget = 5.0 if args.quick else 20.0
    seeds = list(range(args.seeds))

    began = time.perf_counter()
    measured = []
    for row in rows():
        label, degree, make, _ = row
        results = []
        for seed in seeds:
            mine, theirs = measure(make, seed, args)
            print(f"  {label}, n={degree}, seed {seed}: omnitraj {ms(mine['time'])} ms {mine['status']}, "
                  f"CasADi {ms(theirs['time'])} ms {theirs['status']}", file=sys.stderr, flush=True)
            results.append((mine, theirs))
        measured.append((row, results))

    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}, "
          f"casadi {casadi.__version__}; seeds {seeds[0]}-{seeds[-1]}; per problem the median of up to "
          f"{args.runs} omnitraj solves ({args.budget:g} s budget) and {args.peer_runs} CasADi solves "
          f"({args.peer_budget:g} s budget, Ipopt max_wall_time {args.ipopt_max_wall_time:g} s), each after a "
          f"warm-up; {time.perf_counter() - began:.0f} s in all\n")
    print(table(measured, seeds))


if __name__ == "__main__":
    main()
