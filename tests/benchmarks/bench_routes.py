"""Long routes: omnitraj's pieces (segments="auto") on seeded mazes, warehouses and corridors, beside
CasADi + Ipopt with multiple shooting over the same pieces and sampled constraints, judged by the
certificate.

Usage: python tests/benchmarks/bench_routes.py [--quick] [--seeds K] [--samples N] [--figure OUT.png] [--scaling] [--budgets]
--quick: 3 seeds per floor; default 10. --figure: draws the routes of the 10 x 6 maze and the
8-rack warehouse of seed 0, and exits. --scaling: a route's time and an SQP iteration's against
5-80 pieces (corridors, segments given), and exits. --budgets: how well max_time (0.5 s, 2 s) is
kept on 10 x 6 mazes, and exits.

Floors (tests/python/floors.py, seed k): a maze of 6 x 4 and of 10 x 6 cells of 2 m, a warehouse of
5 and of 8 racks, corridors through 4 and 8 doors; the robot from rest to rest, vmax = amax = 1, a
robot's weights (Q = diag(0, 0, 1, 1), R = I), tf 1.3 times the stop-and-go time along a witness
polyline that clears every wall; degree 6.

Columns. omnitraj: how many seeds solved with a trajectory omnitraj.certify finds feasible for all t,
the median wall time of omnitraj.solve (max_time 10 s) and the median number of pieces and of route
length [m] (the witness's). CasADi: casadi.nlpsol('s', 'ipopt') over omnitraj's own pieces (the same
count and durations, given to it), each piece a degree-6 polynomial in its normalized time, joined
with position, velocity and acceleration equal, the boundary states as equalities, the exact
quadratic cost, every wall, bound and limit sampled at N times per piece (16 by default, as
GCOPTER/MINCO sample their penalties), started from straight lines through omnitraj's knots; how many
Ipopt called solved, how many of those omnitraj.certify finds feasible, the median time of the
solver call (its building outside the timing) and the ratio of the medians, CasADi over omnitraj.
Default cost: the same floors with Problem's default weights (Q = I4, R = I2; its position weight
pulls the route toward its start) and default options, then with engine="ipopt": certified, median time.
"""

import argparse
import os
import platform
import statistics
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # see bench_peers.py: spinning BLAS threads

import casadi
import numpy as np
import omnitraj

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "python"))
from floors import corridors, maze, warehouse

FLOORS = [
    ("maze 6x4", lambda seed: maze(seed)),
    ("maze 10x6", lambda seed: maze(seed, nx=10, ny=6)),
    ("warehouse 5", lambda seed: warehouse(seed)),
    ("warehouse 8", lambda seed: warehouse(seed, racks=8)),
    ("corridors 4", lambda seed: corridors(seed)),
    ("corridors 8", lambda seed: corridors(seed, doors=8)),
]
DEGREE = 6


def gram(n, k):
    """int_0^1 (d^k/dtau^k p)(d^k/dtau^k q) dtau as a matrix on ascending coefficients of degree n."""
    G = np.zeros((n + 1, n + 1))
    for i in range(k, n + 1):
        for j in range(k, n + 1):
            fi = np.prod(np.arange(i - k + 1, i + 1)) if k else 1.0
            fj = np.prod(np.arange(j - k + 1, j + 1)) if k else 1.0
            G[i, j] = fi * fj / (i + j - 2 * k + 1)
    return G


def derivative_row(n, k, tau):
    """The row r with r @ c = (d^k/dtau^k p)(tau) for ascending coefficients c of degree n."""
    row = np.zeros(n + 1)
    for i in range(k, n + 1):
        row[i] = np.prod(np.arange(i - k + 1, i + 1)) * tau ** (i - k)
    return row


class CasadiRoute:
    """Multiple shooting over fixed pieces: each piece's coefficients in its normalized time are variables."""

    def __init__(self, problem, durations, knot_points, samples):
        n, K = problem.degree, len(durations)
        Q, R = np.asarray(problem.Q), np.asarray(problem.R)
        assert np.count_nonzero(Q - np.diag(np.diag(Q))) == 0 and np.count_nonzero(R - np.diag(np.diag(R))) == 0
        self.problem, self.durations, self.n = problem, np.asarray(durations), n
        w = casadi.SX.sym("w", 2 * K * (n + 1))
        coefficient = [[w[(2 * k + a) * (n + 1):(2 * k + a + 1) * (n + 1)] for a in (0, 1)] for k in range(K)]
        G = [casadi.DM(gram(n, k)) for k in range(3)]
        cost = 0
        for k, T in enumerate(durations):
            for a in (0, 1):
                c = coefficient[k][a]
                weights = (Q[a, a], Q[a + 2, a + 2], R[a, a])  # position, velocity, acceleration
                for order, q in enumerate(weights):
                    if q:
                        cost += 0.5 * q * T ** (1 - 2 * order) * casadi.mtimes([c.T, G[order], c])
        equal, lower, upper = [], [], []

        def state(k, a, tau, order):
            return casadi.mtimes(casadi.DM(derivative_row(n, order, tau)).T, coefficient[k][a]) / durations[k] ** order

        start, goal = np.asarray(problem.start), np.asarray(problem.goal)
        for a in (0, 1):
            equal += [state(0, a, 0.0, 0) - start[a], state(0, a, 0.0, 1) - start[a + 2],
                      state(K - 1, a, 1.0, 0) - goal[a], state(K - 1, a, 1.0, 1) - goal[a + 2]]
            for k in range(K - 1):
                equal += [state(k, a, 1.0, order) - state(k + 1, a, 0.0, order) for order in range(3)]
        inequality = []
        rr = problem.robot_radius
        for k in range(K):
            for tau in np.linspace(0.0, 1.0, samples):
                x, y = state(k, 0, tau, 0), state(k, 1, tau, 0)
                for wall in problem.walls:
                    dx, dy = wall.x2 - wall.x1, wall.y2 - wall.y1
                    s = casadi.fmin(casadi.fmax(((x - wall.x1) * dx + (y - wall.y1) * dy) / (dx * dx + dy * dy), 0), 1)
                    inequality.append((x - wall.x1 - s * dx) ** 2 + (y - wall.y1 - s * dy) ** 2)
                    lower.append((wall.clearance + rr) ** 2)
                    upper.append(np.inf)
                xmin, ymin, xmax, ymax = problem.bounds
                inequality += [x, y]
                lower += [xmin + rr, ymin + rr]
                upper += [xmax - rr, ymax - rr]
                v2 = state(k, 0, tau, 1) ** 2 + state(k, 1, tau, 1) ** 2
                a2 = state(k, 0, tau, 2) ** 2 + state(k, 1, tau, 2) ** 2
                inequality += [v2, a2]
                lower += [-np.inf, -np.inf]
                upper += [problem.vmax**2, problem.amax**2]
        g = casadi.vertcat(*equal, *inequality)
        self.lbg = np.concatenate([np.zeros(len(equal)), lower])
        self.ubg = np.concatenate([np.zeros(len(equal)), upper])
        options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_wall_time": 10.0}
        self.solver = casadi.nlpsol("s", "ipopt", {"x": w, "f": cost, "g": g}, options)
        # Straight lines through the knots: each piece from its first knot's point to the next.
        self.w0 = np.zeros(2 * K * (n + 1))
        for k in range(K):
            for a in (0, 1):
                base = (2 * k + a) * (n + 1)
                self.w0[base] = knot_points[k][a]
                self.w0[base + 1] = knot_points[k + 1][a] - knot_points[k][a]

    def solve(self):
        started = time.perf_counter()
        solution = self.solver(x0=self.w0, lbg=self.lbg, ubg=self.ubg)
        elapsed = time.perf_counter() - started
        return elapsed, bool(self.solver.stats().get("success")), np.asarray(solution["x"]).ravel()

    def trajectory(self, w):
        """The pieces in physical time: a_j = c_j / T^j."""
        n, pieces = self.n, []
        for k, T in enumerate(self.durations):
            scale = T ** -np.arange(n + 1.0)
            x = w[2 * k * (n + 1):(2 * k + 1) * (n + 1)] * scale
            y = w[(2 * k + 1) * (n + 1):(2 * k + 2) * (n + 1)] * scale
            pieces.append(omnitraj.Trajectory(x, y, float(T)))
        return omnitraj.Trajectory.from_pieces(pieces)


def run(name, make, seed, samples):
    problem, witness = make(seed)
    problem.degree, problem.segments = DEGREE, "auto"
    length = float(np.sum(np.hypot(*np.diff(np.asarray(witness), axis=0).T)))
    omnitraj.solve(problem, options=omnitraj.Options(max_time=10.0))  # warm-up: first-call costs
    result = omnitraj.solve(problem, options=omnitraj.Options(max_time=10.0))
    mine = {"time": result.solve_time, "pieces": result.trajectory.piece_count, "length": length,
            "certified": result.success and omnitraj.certify(problem, result.trajectory).feasible()}
    # The same floor with Problem's default cost (Q = I4: a position weight that pulls the route
    # toward the start, through the walls).
    default = omnitraj.Problem(**{name: getattr(problem, name) for name, *_ in omnitraj.Problem._fields if name != "Q"})
    for key, engine in (("default", "auto"), ("default ipopt", "ipopt")):
        plain = omnitraj.solve(default, options=omnitraj.Options(max_time=10.0, engine=engine))
        mine[key] = {"time": plain.solve_time, "status": plain.status,
                     "certified": plain.success and omnitraj.certify(default, plain.trajectory).feasible()}
    theirs = None
    if result.trajectory.piece_count > 1:
        pieces = result.trajectory.pieces
        points = [p.position(0.0) for p in pieces] + [pieces[-1].position(pieces[-1].duration)]
        peer = CasadiRoute(problem, [p.duration for p in pieces], points, samples)
        elapsed, solved, w = peer.solve()
        certified = solved and omnitraj.certify(problem, peer.trajectory(w)).feasible()
        theirs = {"time": elapsed, "solved": solved, "certified": certified}
    print(f"  {name} seed {seed}: omnitraj {1e3 * mine['time']:.0f} ms {result.status} {mine['pieces']} pieces, "
          f"default cost {1e3 * mine['default']['time']:.0f} ms {mine['default']['status']}, "
          f"with ipopt {1e3 * mine['default ipopt']['time']:.0f} ms {mine['default ipopt']['status']}"
          + (f"; casadi {1e3 * theirs['time']:.0f} ms solved={theirs['solved']} certified={theirs['certified']}"
             if theirs else ""), file=sys.stderr, flush=True)
    return mine, theirs


def table(rows, seeds, samples):
    header = (f"| floor | omnitraj certified | median ms | pieces | route m | CasADi N={samples}/piece solved "
              "| certified | median ms | ratio | default cost: omnitraj certified | median ms "
              "| engine=ipopt certified | median ms |")
    lines = [header, "|---" * 13 + "|"]
    for name, results in rows:
        mine = [m for m, _ in results]
        theirs = [t for _, t in results if t is not None]
        my_time = statistics.median(m["time"] for m in mine)
        peer_time = statistics.median(t["time"] for t in theirs) if theirs else float("nan")
        lines.append(
            f"| {name} | {sum(m['certified'] for m in mine)}/{seeds} | {1e3 * my_time:.0f} "
            f"| {statistics.median(m['pieces'] for m in mine):g} | {statistics.median(m['length'] for m in mine):.0f} "
            f"| {sum(t['solved'] for t in theirs)}/{len(theirs)} | {sum(t['certified'] for t in theirs)}/{len(theirs)} "
            f"| {1e3 * peer_time:.0f} | {peer_time / my_time:.1f} "
            f"| {sum(m['default']['certified'] for m in mine)}/{seeds} "
            f"| {1e3 * statistics.median(m['default']['time'] for m in mine):.0f} "
            f"| {sum(m['default ipopt']['certified'] for m in mine)}/{seeds} "
            f"| {1e3 * statistics.median(m['default ipopt']['time'] for m in mine):.0f} |")
    return "\n".join(lines)


def scaling(pieces=(5, 10, 20, 40, 80), seed=0):
    """One route's time and one SQP iteration's against the number of pieces: corridors through
    pieces / 2 doors, segments = pieces (equal times), the robot's weights, omnitraj alone."""
    lines = ["| pieces | doors | status | route ms | SQP iterations | ms per iteration |", "|---" * 6 + "|"]
    for count in pieces:
        problem, _ = corridors(seed, doors=count // 2)
        problem.degree, problem.segments = DEGREE, count
        result = omnitraj.solve(problem, options=omnitraj.Options(max_time=60.0, engine="sqp"))
        per = result.solve_time / max(1, result.iterations)
        lines.append(f"| {count} | {count // 2} | {result.status} | {1e3 * result.solve_time:.0f} | {result.iterations} "
                     f"| {1e3 * per:.1f} |")
        print(lines[-1], file=sys.stderr, flush=True)
    return "\n".join(lines)


def budgets(seeds=(1, 3, 5, 7), limits=(0.5, 2.0)):
    """How well max_time is kept on routes too large for it: 10 x 6 mazes, default options but the
    budget, with the default cost and with the robot's weights; wall time over max_time."""
    weights = [("default cost", np.eye(4)), ("robot's weights", np.diag([0.0, 0.0, 1.0, 1.0]))]
    lines = ["| cost | max_time [s] | statuses | wall time / max_time: median | largest | within max_time + 5% + 10 ms |",
             "|---" * 6 + "|"]
    for name, Q in weights:
        for limit in limits:
            ratios, statuses = [], []
            for seed in seeds:
                problem, _ = maze(seed, nx=10, ny=6)
                problem.degree, problem.segments, problem.Q = DEGREE, "auto", Q
                begin = time.perf_counter()
                result = omnitraj.solve(problem, options=omnitraj.Options(max_time=limit))
                ratios.append((time.perf_counter() - begin) / limit)
                statuses.append(str(result.status))
            within = sum(r * limit <= 1.05 * limit + 0.01 for r in ratios)
            lines.append(f"| {name} | {limit:g} | {', '.join(sorted(set(statuses)))} | {statistics.median(ratios):.3f} "
                         f"| {max(ratios):.3f} | {within}/{len(ratios)} |")
            print(lines[-1], file=sys.stderr, flush=True)
    return "\n".join(lines)


def figure(path):
    """The 10 x 6 maze's and the 8-rack warehouse's routes of seed 0, side by side."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from omnitraj.plot import plot_path

    _, axes = plt.subplots(1, 2, figsize=(13, 5), layout="constrained")
    for ax, (name, make) in zip(axes, [FLOORS[1], FLOORS[3]]):
        problem, _ = make(0)
        problem.degree, problem.segments = DEGREE, "auto"
        result = omnitraj.solve(problem, options=omnitraj.Options(max_time=10.0))
        plot_path(problem, result.trajectory, ax=ax)
        ax.set_title(f"{name}: {result.status}, {result.trajectory.piece_count} pieces, "
                     f"{1e3 * result.solve_time:.0f} ms")
    plt.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seeds", type=int)
    parser.add_argument("--samples", type=int, default=16)
    parser.add_argument("--figure")
    parser.add_argument("--scaling", action="store_true", help="the time against the number of pieces, and exit")
    parser.add_argument("--budgets", action="store_true", help="max_time kept on 10 x 6 mazes, and exit")
    args = parser.parse_args()
    if args.figure:
        figure(args.figure)
        return
    if args.scaling:
        print(scaling())
        return
    if args.budgets:
        print(budgets())
        return
    seeds = args.seeds or (3 if args.quick else 10)
    rows = [(name, [run(name, make, seed, args.samples) for seed in range(seeds)]) for name, make in FLOORS]
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}, "
          f"casadi {casadi.__version__}; seeds 0-{seeds - 1}; degree {DEGREE}")
    print(table(rows, seeds, args.samples))


if __name__ == "__main__":
    main()
