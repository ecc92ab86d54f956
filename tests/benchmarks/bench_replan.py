"""Replanning at control rate: omnitraj.Planner's warm replans against cold solves of the same problems,
and the same loop with CasADi + Ipopt (constraints sampled), on a field of moving robots.

Usage: python tests/benchmarks/bench_replan.py [--quick] [--scenes K] [--casadi-scenes K] [--degrees 6 8]
--quick: 4 scenes (2 with CasADi); default: 20 scenes (5 with CasADi).

The scene (seeded, numpy default_rng(seed)). A 9 m x 6 m field (bounds); the robot (radius 0.18 m)
from (0.5, 0.5) at rest to (8.5, 5.5) at rest, arriving at tf = 7 s (a fixed arrival time: each
replan's tf is what remains), vmax = 2.5 m/s, amax = 3 m/s^2, Q = diag(0, 0, 1, 1), R = I2. Eight other robots of radius 0.18 m
(Problem.robot_radius adds the robot's own), moving at 0.3-1.5 m/s: six cross the direct route near
the time the robot would pass, two wander. Each turns now and then (on average every 2 s, by up to
90 degrees, at a new speed) and turns back at the field's edge; a turn that would bring it within
0.1 m of the robot's current plan in the next 1.5 s, or in the 1.5 s before the arrival (at the goal),
is not taken (the others give way as robots do;
where none of 10 tries does, a wanderer keeps its course and an edge still turns it back); at the
start none is within that gap of the robot, nor predicted to be of the goal at the arrival.
The obstacles given to a plan are the others predicted at constant velocity from now; turns happen
only at the replan instants, so between two plans they move as the last plan predicted.

The loop. Every 20 ms the robot plans from the state its last certified plan gives at that time
(perfect tracking), with that plan's acceleration as start_acceleration, and follows the new plan,
or, where it failed, the last certified one (Planner.last_success). Replanning stops when less than
0.1 s remains; the robot then follows its plan to the end. Arrived: at the goal at tf.

Columns. Warm: Planner.plan (Planner.default_options(): no diagnosis, max_time = 50 ms) after the
scene's first plan (made at rest before the robot starts, with max_time = 1 s); cold: omnitraj.solve of the same problem with the same options, timed from
Python. Ipopt from the tail: omnitraj.solve of the same problem from the tail the Planner starts
from (initial_guess), Ipopt's own warm start of the primal point. Certified: plans returned solved (each has passed the exact certificate). Cost: the median
over the plans both solved of (warm J - cold J) / cold J. Executed clearance: the exact minimum over
every executed 20 ms piece of the distance to the others' true motion less the radii, from
omnitraj.certify of the piece (>= 0: no collision); "stale" counts the pieces followed from a plan
older than the last prediction (a replan failed), for which nothing is promised.
CasADi N=50: the same loop with peers.CasadiReplanPeer (built once per degree; the coefficients with
the boundary states as equalities, 50 samples, warm-started from the last plan's tail and multipliers,
Ipopt's max_wall_time = 50 ms, 1 s for the first plan); "violating pieces": executed pieces that the exact certificate finds
entering another robot, leaving the field or exceeding vmax or amax.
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
from peers import CasadiReplanPeer

FIELD = (0.0, 0.0, 9.0, 6.0)
START, GOAL = np.array([0.5, 0.5]), np.array([8.5, 5.5])
RADIUS = 0.18  # the robot's and each other robot's
TF, VMAX, AMAX = 7.0, 2.5, 3.0
PERIOD, LAST_REPLAN, FIRST_PLAN_TIME = 0.02, 0.1, 1.0  # [s]
OTHERS, CROSSING, SPEEDS = 8, 6, (0.3, 1.5)
TURN_RATE, POLITE_HORIZON, POLITE_GAP = 0.5, 1.5, 0.1  # [1/s], [s], [m]
WEIGHTS = np.diag([0.0, 0.0, 1.0, 1.0])  # speed and acceleration (R = I2): the README's advice for robots
SAMPLES = 50
FEASIBILITY_TOLERANCE = 1e-9


# ---------------------------------------------------------------------------------------------------
# The scene


def rotated(velocity, angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * velocity[0] - s * velocity[1], s * velocity[0] + c * velocity[1]])


class Scene:
    """The other robots: rows (x, y, vx, vy), moved and turned by the rules of the module's docstring."""

    def __init__(self, seed):
        self.rng = rng = np.random.default_rng(seed)
        route = GOAL - START
        along = math.atan2(route[1], route[0])
        at_start = omnitraj.Trajectory([START[0]], [START[1]], TF)
        at_goal = omnitraj.Trajectory([GOAL[0]], [GOAL[1]], TF)
        rows = []
        while len(rows) < OTHERS:
            speed = rng.uniform(*SPEEDS)
            if len(rows) < CROSSING:
                s = rng.uniform(0.15, 0.85)
                heading = along + rng.choice([-1.0, 1.0]) * rng.uniform(math.pi / 4, 3 * math.pi / 4)
                velocity = speed * np.array([math.cos(heading), math.sin(heading)])
                position = START + s * route - velocity * (0.8 * s * TF + rng.uniform(-1.0, 1.0))
            else:
                heading = rng.uniform(0.0, 2 * math.pi)
                velocity = speed * np.array([math.cos(heading), math.sin(heading)])
                position = rng.uniform((1.0, 1.0), (8.0, 5.0))
            # Giving way from the start, and not predicted onto the goal at the arrival.
            if self.polite(position, velocity, at_start, 0.0) and self.polite(position, velocity, at_goal, TF):
                rows.append([*position, *velocity])
        self.state = np.array(rows)

    def obstacles(self):
        """The others as the next plan sees them: constant velocity from now."""
        return [omnitraj.Obstacle(x, y, RADIUS, vx, vy) for x, y, vx, vy in self.state]

    @staticmethod
    def polite(position, velocity, plan, remaining=TF):
        """True when the course keeps POLITE_GAP from the plan over the next POLITE_HORIZON and over the
        last before the arrival, `remaining` from now (sampled every 10 ms: a rule of the scene, not a
        certificate; the plan continues at the goal after its end)."""
        t = np.linspace(0.0, POLITE_HORIZON, int(POLITE_HORIZON / 0.01) + 1)
        t = np.concatenate([t, np.maximum(remaining - t, 0.0)])
        gap = np.linalg.norm(plan.position(t) - (position + t[:, None] * velocity), axis=1)
        return gap.min() >= 2 * RADIUS + POLITE_GAP

    def advance(self, dt):
        self.state[:, :2] += dt * self.state[:, 2:]

    def turn(self, plan):
        """The turns at a replan instant; plan: the robot's plan from now to the arrival."""
        low, high = np.array(FIELD[:2]), np.array(FIELD[2:])
        for row in self.state:
            position, velocity = row[:2], row[2:]
            leaving = ((position < low) & (velocity < 0.0)) | ((position > high) & (velocity > 0.0))
            if not leaving.any() and self.rng.random() >= TURN_RATE * PERIOD:
                continue
            back = np.where(leaving, -velocity, velocity)
            for _ in range(10):
                speed = self.rng.uniform(*SPEEDS)
                if leaving.any():
                    heading = rotated(back, self.rng.uniform(-math.pi / 4, math.pi / 4))
                else:
                    heading = rotated(velocity, self.rng.uniform(-math.pi / 2, math.pi / 2))
                candidate = speed * heading / np.linalg.norm(heading)
                if self.polite(position, candidate, plan, plan.duration):
                    row[2:] = candidate
                    break
            else:
                if leaving.any():
                    row[2:] = back


def problem(state, acceleration, tf, obstacles, degree):
    return omnitraj.Problem(start=state, goal=[GOAL[0], GOAL[1], 0.0, 0.0], tf=tf, degree=degree, vmax=VMAX,
                            amax=AMAX, obstacles=obstacles, bounds=FIELD, robot_radius=RADIUS,
                            start_acceleration=acceleration, Q=WEIGHTS)


def piece_of(trajectory, t0, dt):
    """The trajectory on [t0, t0 + dt] as a trajectory of its own (its monomials cut at dt)."""
    tail = trajectory.tail(t0)
    return omnitraj.Trajectory(tail.x_coeffs, tail.y_coeffs, dt)


def executed(piece, scene):
    """Exact certificate of an executed piece against the others' true motion over it: (clearance [m],
    whether every other constraint (bounds, vmax, amax) holds)."""
    dt = piece.duration
    check = omnitraj.Problem(start=piece.state(0.0), goal=piece.state(dt), tf=dt, degree=max(4, piece.degree),
                             vmax=VMAX, amax=AMAX, obstacles=scene.obstacles(), bounds=FIELD, robot_radius=RADIUS)
    clearance, rest = math.inf, True
    for item in omnitraj.certify(check, piece).constraints:
        if item.kind == omnitraj.ConstraintKind.obstacle:
            clearance = min(clearance, math.sqrt(max(item.margin + item.scale, 0.0)) - math.sqrt(item.scale))
        else:
            rest &= item.relative_margin >= -FEASIBILITY_TOLERANCE
    return clearance, rest


# ---------------------------------------------------------------------------------------------------
# The loops


def omnitraj_loop(seed, degree, options):
    """One scene with omnitraj.Planner, every problem also solved cold. Returns (plans, pieces, arrived)."""
    first = omnitraj.Options(max_time=FIRST_PLAN_TIME, diagnose=False)
    scene, planner = Scene(seed), omnitraj.Planner(first)
    state, acceleration, t, elapsed = np.array([*START, 0.0, 0.0]), np.zeros(2), 0.0, None
    plans, pieces = [], []
    while True:
        p = problem(state, acceleration, TF - t, scene.obstacles(), degree)
        # Ipopt's own warm start for comparison: from the same tail the Planner starts from.
        tail = planner.last_success.trajectory.tail(planner.age + PERIOD) if elapsed is not None else None
        begin = time.perf_counter()
        warm = planner.plan(p, elapsed)
        warm_time = time.perf_counter() - begin
        planner.options = options
        begin = time.perf_counter()
        cold = omnitraj.solve(p, options=options if elapsed is not None else first)
        cold_time = time.perf_counter() - begin
        record = {"first": elapsed is None, "warm": warm, "warm_time": warm_time, "cold": cold, "cold_time": cold_time}
        if tail is not None:
            begin = time.perf_counter()
            record["ipopt"] = omnitraj.solve(p, options=options, initial_guess=tail)
            record["ipopt_time"] = time.perf_counter() - begin
        plans.append(record)
        plan = planner.last_success
        if plan is None:
            return plans, pieces, False
        age = planner.age
        last = TF - t - PERIOD < LAST_REPLAN
        dt = plan.trajectory.duration - age if last else PERIOD
        piece = piece_of(plan.trajectory, age, dt)
        clearance, rest = executed(piece, scene)
        pieces.append({"clearance": clearance, "rest": rest, "stale": not warm.success, "path": piece,
                       "others": scene.state.copy()})
        state, acceleration = piece.state(dt), piece.acceleration(dt)
        scene.advance(dt)
        t += dt
        if last:
            return plans, pieces, bool(np.abs(state - [GOAL[0], GOAL[1], 0.0, 0.0]).max() < 1e-6)
        scene.turn(plan.trajectory.tail(age + dt))
        elapsed = PERIOD


def straight_line(state, tf, degree):
    """A first guess for the peer: the straight segment to the goal at constant speed."""
    x = np.zeros(degree + 1)
    y = np.zeros(degree + 1)
    x[:2] = state[0], (GOAL[0] - state[0]) / tf
    y[:2] = state[1], (GOAL[1] - state[1]) / tf
    return omnitraj.Trajectory(x, y, tf)


def casadi_loop(seed, degree, peers):
    """The same scene with CasADi + Ipopt: the robot follows the last plan Ipopt called solved; peers:
    the first plan's and the replans'."""
    scene = Scene(seed)
    state, acceleration, t = np.array([*START, 0.0, 0.0]), np.zeros(2), 0.0
    plans, pieces, plan, age = [], [], None, 0.0
    while True:
        tf = TF - t
        guess = plan.tail(age) if plan is not None else straight_line(state, tf, degree)
        begin = time.perf_counter()
        outcome = peers[plan is not None].solve(state, acceleration, [GOAL[0], GOAL[1], 0.0, 0.0], tf, scene.state, guess)
        plans.append({"time": time.perf_counter() - begin, "outcome": outcome, "first": plan is None})
        if outcome.status == "solved":
            plan, age = outcome.trajectory, 0.0
        if plan is None:
            return plans, pieces, False
        last = tf - PERIOD < LAST_REPLAN
        dt = plan.duration - age if last else PERIOD
        piece = piece_of(plan, age, dt)
        clearance, rest = executed(piece, scene)
        pieces.append({"clearance": clearance, "rest": rest, "stale": outcome.status != "solved"})
        state, acceleration = piece.state(dt), piece.acceleration(dt)
        scene.advance(dt)
        t += dt
        age += dt
        if last:
            return plans, pieces, bool(np.abs(state - [GOAL[0], GOAL[1], 0.0, 0.0]).max() < 1e-6)
        scene.turn(plan.tail(age))


# ---------------------------------------------------------------------------------------------------
# Tables


def ms(seconds):
    return f"{1e3 * seconds:.2f}"


def metres(value):
    """A clearance [m]; a graze (a contact the certificate accepts) keeps its sign and size."""
    return f"{value:.3f}" if abs(value) >= 1e-3 else f"{value:.1e}"


def p99(values):
    return float(np.percentile(values, 99)) if values else math.nan


def median(values):
    return statistics.median(values) if values else math.nan


def omnitraj_row(degree, scenes):
    plans = [p for s in scenes for p in s[0] if not p["first"]]
    pieces = [q for s in scenes for q in s[1]]
    warm, cold = [p["warm_time"] for p in plans], [p["cold_time"] for p in plans]
    both = [p for p in plans if p["warm"].success and p["cold"].success]
    costs = [(p["warm"].cost - p["cold"].cost) / abs(p["cold"].cost) for p in both]
    unarrived = [str(i) for i, s in enumerate(scenes) if not s[2]]
    arrived = f"{len(scenes) - len(unarrived)}/{len(scenes)}" + (f" (not: {', '.join(unarrived)})" if unarrived else "")
    stale = sum(q["stale"] for q in pieces)
    fresh = [q["clearance"] for q in pieces if not q["stale"]]
    return ("| " + " | ".join([
        str(degree), str(len(plans)), ms(median(warm)), ms(p99(warm)), ms(median(cold)), ms(p99(cold)),
        f"{median(warm) / median(cold):.2f}",
        f"{ms(median([p['ipopt_time'] for p in plans]))} ({median([p['ipopt'].iterations for p in plans]):g})",
        f"{median([p['warm'].iterations for p in plans]):g} / {median([p['cold'].iterations for p in plans]):g}",
        f"{sum(p['warm'].success for p in plans)} / {sum(p['cold'].success for p in plans)}",
        f"{median(costs):+.1e} (largest {max(costs, key=abs, default=math.nan):+.1e})", arrived,
        metres(min(fresh, default=math.nan)) + (f" ({stale} stale: {metres(min(q['clearance'] for q in pieces))})"
                                                if stale else ""),
        str(sum(not q["rest"] for q in pieces))]) + " |")


def casadi_row(degree, scenes):
    plans = [p for s in scenes for p in s[0] if not p["first"]]
    pieces = [q for s in scenes for q in s[1]]
    times = [p["time"] for p in plans]
    violating = [q for q in pieces if q["clearance"] < 0.0 or not q["rest"]]
    deepest = min((q["clearance"] for q in pieces), default=math.nan)
    unarrived = [f"{i}" + ("" if s[0][1:] else f": first plan {s[0][0]['outcome'].status}") for i, s in enumerate(scenes)
                 if not s[2]]
    arrived = f"{len(scenes) - len(unarrived)}/{len(scenes)}" + (f" (not: {', '.join(unarrived)})" if unarrived else "")
    return ("| " + " | ".join([
        str(degree), str(len(plans)), ms(median(times)), ms(p99(times)),
        f"{median([p['outcome'].iterations for p in plans if p['outcome'].iterations is not None]):g}",
        f"{sum(p['outcome'].status == 'solved' for p in plans)}", f"{len(violating)} of {len(pieces)}",
        metres(min(0.0, deepest)), arrived]) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="4 scenes, 2 of them with CasADi")
    parser.add_argument("--scenes", type=int, help="scenes 0..K-1 (default 20, --quick 4)")
    parser.add_argument("--casadi-scenes", type=int, help="scenes with the CasADi loop (default 5, --quick 2)")
    parser.add_argument("--degrees", type=int, nargs="+", default=[6, 8])
    args = parser.parse_args()
    args.scenes = args.scenes or (4 if args.quick else 20)
    args.casadi_scenes = args.casadi_scenes if args.casadi_scenes is not None else (2 if args.quick else 5)
    options = omnitraj.Planner.default_options()
    begin = time.perf_counter()
    mine, theirs = {}, {}
    for degree in args.degrees:
        mine[degree] = [omnitraj_loop(seed, degree, options) for seed in range(args.scenes)]
        if args.casadi_scenes:
            peers = [CasadiReplanPeer(degree, OTHERS, RADIUS, RADIUS, FIELD, VMAX, AMAX, SAMPLES, limit)
                     for limit in (FIRST_PLAN_TIME, options.max_time)]
            theirs[degree] = [casadi_loop(seed, degree, peers) for seed in range(args.casadi_scenes)]
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}, casadi {casadi.__version__}; "
          f"scenes 0-{args.scenes - 1} (CasADi: 0-{args.casadi_scenes - 1}), a plan every {1e3 * PERIOD:.0f} ms; "
          f"{time.perf_counter() - begin:.0f} s in all\n")
    print("| degree | replans | warm median [ms] | warm p99 [ms] | cold median [ms] | cold p99 [ms] | warm / cold "
          "| Ipopt from the tail [ms] (iterations) | iterations warm / cold (median) | certified warm / cold "
          "| cost warm vs cold (median) | arrived | executed clearance [m] | pieces over a limit |")
    print("|" + "---|" * 14)
    for degree in args.degrees:
        print(omnitraj_row(degree, mine[degree]))
    if theirs:
        print(f"\nCasADi N={SAMPLES}, the same loop:\n")
        print("| degree | replans | median [ms] | p99 [ms] | iterations (median) | Ipopt solved | violating pieces "
              "| deepest entry [m] | arrived |")
        print("|" + "---|" * 9)
        for degree in args.degrees:
            print(casadi_row(degree, theirs[degree]))


if __name__ == "__main__":
    main()
