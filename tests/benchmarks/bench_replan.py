"""Replanning at control rate: omnitraj.Planner's warm replans against cold solves of the same problems,
and the same loop with CasADi + Ipopt (constraints sampled), on a field of moving robots; and, in a
world of robots that never give way, how dependable the replans are.

Usage: python tests/benchmarks/bench_replan.py [--quick] [--scenes K] [--casadi-scenes K] [--degrees 6 8]
       python tests/benchmarks/bench_replan.py --world noncooperative [--quick] [--scenes K] [--degrees 6]
              [--period S] [--budget S] [--robots K] [--radius M] [--cold-every K] [--explain]
--quick: 4 scenes (2 with CasADi); default: 20 scenes (5 with CasADi). Noncooperative: 10 and 50 scenes.

THE COOPERATIVE WORLD (--world cooperative, the default).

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
Python (the default engine, the SQP). Ipopt from the tail: omnitraj.solve of the same problem from the
tail the Planner starts from (initial_guess, engine="ipopt"), Ipopt's own warm start of the primal point. Certified: plans returned solved (each has passed the exact certificate). Cost: the median
over the plans both solved of (warm J - cold J) / cold J. Executed clearance: the exact minimum over
every executed 20 ms piece of the distance to the others' true motion less the radii, from
omnitraj.certify of the piece (>= 0: no collision); "stale" counts the pieces followed from a plan
older than the last prediction (a replan failed), for which nothing is promised.
CasADi N=50: the same loop with peers.CasadiReplanPeer (built once per degree; the coefficients with
the boundary states as equalities, 50 samples, warm-started from the last plan's tail and multipliers,
Ipopt's max_wall_time = 50 ms, 1 s for the first plan); "violating pieces": executed pieces that the exact certificate finds
entering another robot, leaving the field or exceeding vmax or amax.

THE NON-COOPERATIVE WORLD (--world noncooperative): replanning among robots that never give way.

The scene (seeded, default_rng(seed)). The same field, start and goal; the robot (radius 0.18 m)
arrives at a fixed time, 9 s (each replan's tf is what remains of the plan it follows, so a plan
that moved its arrival would move the next problem's), vmax = amax = 3 (a robot that can dodge,
and amax low enough that it cannot always). `--robots` others (8) of radius `--radius` (0.36 m:
larger than the robot, the centres keep 0.54 m apart) at 0.3-1.5 m/s: three quarters (6) aimed
across the route, placed as in the cooperative world; the rest wander from anywhere in the field.
None ever gives way. Each turns about once a second (a chance 1 - exp(-period / 1 s) at each replan
instant) by up to +-60 degrees, its speed times 0.7-1.3 (kept in 0.3-1.5 m/s), and turns back at the
field's edge; the last `--chasers` (by default the wanderers) are chasers: half their turns head for
the robot's position at that instant instead. The random draws are the same at every instant
whatever the robot does, so two planners see the same others but for where the chasers aim (with
--chasers 0, exactly the same others: a replan's wall-time budget makes the robot's path depend on
the machine's speed, and with chasers so does the scene after the first replan that ran out of time). A scene is drawn again (the same
generator going on) until the robot's first problem certifies within a long budget (5 s): every
scene is feasible at the start. Degree 6 (others with --degrees).

The loop. Every `--period` (0.1 s) the robot plans from the state the plan it follows gives then
(perfect tracking; its acceleration as start_acceleration), with the others predicted from now
(`--prediction`, a row each): "constant", at constant velocity; "turning", as a robot that knows the
others' top speed (1.5 m/s) would, each disc also growing at |v| + 1.5 m/s until the next replan
and then held (Obstacle.growth_until): where a turn at the next replan can take the other by the
one after, so the plan followed keeps out of it whatever it does then. The others turn only at
these instants, after the robot's piece, so the constant-velocity prediction holds over the next
piece exactly and fails beyond it. The Planner's first plan has max_time = 5 s, each replan
Options(max_time=`--budget`) (0.25 s; the diagnosis on, within it); the robot follows
Planner.following (its ladder's rung: the goal, a fallback, or the plan followed so far).
Replanning stops when less than 0.1 s remains.

Columns. Replans: the plans after the first; failed: not solved; cold certifies: of the failed, those
whose problem omnitraj.solve certifies cold with the same options (computed only where the Planner
failed, and at every `--cold-every`-th replan for the cost column). Collisions: executed pieces
(between two replans) whose exact certificate (omnitraj.certify, with the others' true motion over
the piece: straight at constant velocity) enters another robot's disc; excused where the robot's
position at the piece's start was already inside every disc it enters (another robot drove into
it), otherwise unexcused (with the deepest entry). Latency: Planner.plan from Python. At the time
limit: failures whose status is time_limit or whose latency reached the budget. Ends well: no
unexcused collision, and the robot arrived at the goal or every failed replan was proven infeasible.
Arrival slips: solved replans whose plan is longer than the problem's tf (none can be today). Cost:
the median of (warm J - cold J) / cold J over the replans both solved, and how many.
--explain probes every failed replan (each 2 s, printed as it goes, counted at the end): a cold solve
with a long budget, the global search, tf 2 s longer, and a stop (to rest on the line of motion in
max(0.5 s, 2 |v| / amax)); also whether the start was inside a disc and whether the plan followed
conflicts with the new prediction.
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

import numpy as np
import omnitraj

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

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
    """The robot's motion on [t0, t0 + dt] as a trajectory of its own: the plan's tail cut at dt, and
    where the plan ends before t0 + dt (a stop of 1 s followed for a while) its end state continued
    at its velocity after it (Trajectory.state's convention: at rest after a stop), a second piece.
    A tail within rounding of the plan's end is that state alone: its monomials, stretched to dt,
    would hold powers of 1/1e-16."""
    remaining = trajectory.duration - t0
    if remaining >= dt:
        tail = trajectory.tail(t0)
        return omnitraj.Trajectory(tail.x_coeffs, tail.y_coeffs, dt)
    x, y, vx, vy = trajectory.state(trajectory.duration)
    zeros = np.zeros(trajectory.degree - 1)

    def continued(duration):
        return omnitraj.Trajectory(np.r_[x, vx, zeros], np.r_[y, vy, zeros], duration)

    if remaining <= 1e-9 * trajectory.duration:
        return continued(dt)
    tail = trajectory.tail(t0)
    return omnitraj.Trajectory.from_pieces([omnitraj.Trajectory(tail.x_coeffs, tail.y_coeffs, remaining),
                                            continued(dt - remaining)])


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
        tail = planner.following.trajectory.tail(planner.age + PERIOD) if elapsed is not None else None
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
            record["ipopt"] = omnitraj.solve(p, options=options, initial_guess=tail, engine="ipopt")
            record["ipopt_time"] = time.perf_counter() - begin
        plans.append(record)
        plan = planner.following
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


# ---------------------------------------------------------------------------------------------------
# The non-cooperative world (--world noncooperative): the others turn at random and never give way.

HOSTILE_TF, HOSTILE_VMAX, HOSTILE_AMAX = 9.0, 3.0, 3.0
TURN_EVERY, TURN_ANGLE, SPEED_FACTOR = 1.0, math.pi / 3, (0.7, 1.3)  # [s] on average, [rad] at most, [-]
CHASE = 0.5  # of a chaser's turns, the share that head for the robot
LONG_BUDGET = 5.0  # [s]: the first plan's, and what a scene's start must certify within
OVERTIME = 6.0  # [s] after the arrival time: a scene not arrived by then ends
RUNGS = ("goal", "slipped", "stop", "nominal_goal", "nominal_stop", "evasive", "last_success")  # omnitraj.Rung's
PROBE_TIME = 2.0  # [s]: each probe of --explain


class HostileScene:
    """The others of the non-cooperative world, rows (x, y, vx, vy): the first `crossing` aimed at the
    robot's route, the rest wandering; the last `chasers` now and then head for the robot (the docstring)."""

    def __init__(self, seed, robots, chasers, radius, degree):
        self.rng = rng = np.random.default_rng(seed)
        self.radius = radius
        self.crossing = round(0.75 * robots)
        self.chasing = robots - chasers  # the first chaser's row
        route = GOAL - START
        along = math.atan2(route[1], route[0])
        self.redrawn = -1
        while True:  # until the start is feasible: a certified plan exists within a long budget
            self.redrawn += 1
            rows = []
            for i in range(robots):
                speed = rng.uniform(*SPEEDS)
                if i < self.crossing:
                    s = rng.uniform(0.15, 0.85)
                    heading = along + rng.choice([-1.0, 1.0]) * rng.uniform(math.pi / 4, 3 * math.pi / 4)
                    velocity = speed * np.array([math.cos(heading), math.sin(heading)])
                    position = START + s * route - velocity * (0.8 * s * HOSTILE_TF + rng.uniform(-1.0, 1.0))
                else:
                    heading = rng.uniform(0.0, 2 * math.pi)
                    velocity = speed * np.array([math.cos(heading), math.sin(heading)])
                    position = rng.uniform((1.0, 1.0), (8.0, 5.0))
                rows.append([*position, *velocity])
            self.state = np.array(rows)
            first = hostile_problem(np.array([*START, 0.0, 0.0]), np.zeros(2), HOSTILE_TF, self.obstacles(),
                                    degree)
            if omnitraj.solve(first, options=omnitraj.Options(max_time=LONG_BUDGET)).success:
                return

    def obstacles(self):
        """The others as they move until the next turn: constant velocity."""
        return [omnitraj.Obstacle(x, y, self.radius, vx, vy) for x, y, vx, vy in self.state]

    def predicted(self, prediction, period):
        """The others as the robot predicts them: at constant velocity ("constant"), or ("turning")
        each disc also growing by where a turn at the next replan could take it by the one after:
        at |v| + the others' top speed until the period, then held (Obstacle.growth_until)."""
        if prediction == "constant":
            return self.obstacles()
        return [omnitraj.Obstacle(x, y, self.radius, vx, vy, growth=math.hypot(vx, vy) + SPEEDS[1], growth_until=period)
                for x, y, vx, vy in self.state]

    def gaps(self, position):
        """Per other, the distance [m] from the robot at `position` less both radii."""
        return np.hypot(*(self.state[:, :2] - position).T) - self.radius - RADIUS

    def inside(self, position):
        """The others whose disc (both radii) holds the robot's position."""
        return set(np.flatnonzero(self.gaps(position) < 0.0).tolist())

    def advance(self, dt):
        self.state[:, :2] += dt * self.state[:, 2:]

    def turn(self, robot, dt):
        """The turns at a replan instant, dt after the last; robot: the robot's position now. The same
        draws at every instant, so the others' motion depends on the robot only through the chasers' aim."""
        low, high = np.array(FIELD[:2]), np.array(FIELD[2:])
        chance = 1.0 - math.exp(-dt / TURN_EVERY)
        for i, row in enumerate(self.state):
            turns, chases = self.rng.random(), self.rng.random() < CHASE
            angle, factor = self.rng.uniform(-1.0, 1.0), self.rng.uniform(*SPEED_FACTOR)
            position, velocity = row[:2], row[2:]
            leaving = ((position < low) & (velocity < 0.0)) | ((position > high) & (velocity > 0.0))
            if leaving.any():
                row[2:] = rotated(np.where(leaving, -velocity, velocity), angle * math.pi / 4)
            elif turns < chance:
                heading = rotated(velocity, angle * TURN_ANGLE)
                if i >= self.chasing and chases and np.any(robot != position):
                    heading = robot - position
                speed = np.clip(np.linalg.norm(velocity) * factor, *SPEEDS)
                row[2:] = speed * heading / np.linalg.norm(heading)


def hostile_problem(state, acceleration, tf, obstacles, degree, goal=(*GOAL, 0.0, 0.0)):
    return omnitraj.Problem(start=state, goal=goal, tf=tf, degree=degree, vmax=HOSTILE_VMAX,
                            amax=HOSTILE_AMAX, obstacles=obstacles, bounds=FIELD, robot_radius=RADIUS,
                            start_acceleration=acceleration, Q=WEIGHTS)


def entered(piece, obstacles):
    """{index: depth [m]} of the others an executed piece enters, from the exact certificate of the
    piece against their true motion over it (the obstacles)."""
    dt = piece.duration
    check = omnitraj.Problem(start=piece.state(0.0), goal=piece.state(dt), tf=dt, degree=max(4, piece.degree),
                             obstacles=obstacles, robot_radius=RADIUS)
    obstacle = omnitraj.ConstraintKind.obstacle
    return {item.index: math.sqrt(item.scale) - math.sqrt(max(item.margin + item.scale, 0.0))
            for item in omnitraj.certify(check, piece).constraints
            if item.kind == obstacle and item.relative_margin < -FEASIBILITY_TOLERANCE}


def explain(p, result, planner, scene):
    """Why a replan failed, as a few probes find it: a line of text and {finding: true or not}."""
    found = {}
    for name, probe, search in (("long", p, "local"), ("global", p, "global"),
                                ("tf+2s", replaced(p, tf=p.tf + 2.0), "local"), ("stop", stop(p), "local")):
        options = omnitraj.Options(max_time=PROBE_TIME, search=search, diagnose=False)
        found[name] = omnitraj.solve(probe, options=options).success
    # The plan the robot goes on following, against the new prediction (its end state continued
    # where it has ended).
    plan = planner.following.trajectory
    followed = omnitraj.certify(p, piece_of(plan, min(planner.age, plan.duration), p.tf)).worst()
    worst = result.certificate.worst()
    nearest = scene.gaps(p.start[:2]).min()
    found["start inside"] = bool(nearest < 0.0)
    found["followed conflicts"] = followed is not None and followed.relative_margin < -FEASIBILITY_TOLERANCE

    def margin(m):
        return f"{m.name} {m.relative_margin:+.2e} at {m.time:.2f} s" if m else "no constraint"

    hints = ",".join(sorted({str(h.code) for h in result.hints})) or "-"
    text = (f"{result.status} ({hints}); returned: {margin(worst)}; followed plan: {margin(followed)}; "
            f"nearest other {nearest:+.3f} m; certified: "
            + " ".join(f"{k}={'yes' if found[k] else 'no'}" for k in ("long", "global", "tf+2s", "stop")))
    return text, found


def stop(p):
    """A stop from p's start: to rest on its line of motion in max(0.5 s, 2 |v| / amax), where the
    goal is in the field."""
    velocity = np.asarray(p.start[2:])
    tf = max(0.5, 2.0 * np.linalg.norm(velocity) / HOSTILE_AMAX)
    low, high = np.array(FIELD[:2]) + RADIUS + 1e-3, np.array(FIELD[2:]) - RADIUS - 1e-3
    goal = np.clip(p.start[:2] + 0.5 * tf * velocity, low, high)
    return replaced(p, goal=(*goal, 0.0, 0.0), tf=tf)


def replaced(p, tf, goal=(*GOAL, 0.0, 0.0)):
    """p with another tf and goal."""
    return hostile_problem(p.start, p.start_acceleration, tf, p.obstacles, p.degree, goal)


def least_tf(state):
    """The shortest tf a replan to the goal is given [s]: the straight way at half vmax, and a second."""
    return np.hypot(*(GOAL - state[:2])) / (0.5 * HOSTILE_VMAX) + 1.0


def hostile_loop(seed, degree, args, prediction):
    """One scene of the non-cooperative world with omnitraj.Planner, the others predicted as
    `prediction` says (HostileScene.predicted). Returns (replans, pieces, ended well or how not, the
    scene's draws rejected as infeasible at the start)."""
    budget = omnitraj.Options(max_time=args.budget)
    scene = HostileScene(seed, args.robots, args.chasers, args.radius, degree)
    planner = omnitraj.Planner(omnitraj.Options(max_time=LONG_BUDGET))
    state, acceleration = np.array([*START, 0.0, 0.0]), np.zeros(2)
    t, elapsed, arrival, aiming = 0.0, None, HOSTILE_TF, True
    replans, pieces = [], []
    while True:
        # The arrival a replan aims at: the plan followed's (moved by a slipped arrival), and after a
        # stop or an evasive move no sooner than the straight way at half vmax allows.
        tf = arrival - t if aiming else max(arrival - t, least_tf(state))
        p = hostile_problem(state, acceleration, tf, scene.predicted(prediction, args.period), degree)
        begin = time.perf_counter()
        result = planner.plan(p, elapsed)
        latency = time.perf_counter() - begin
        if elapsed is None:
            if not result.success:  # HostileScene made sure a long budget certifies it
                raise RuntimeError(f"scene {seed}: the first plan failed: {result.status}")
            planner.options = budget
        else:
            record = {"status": result.status, "latency": latency, "rung": str(result.rung),
                      "slip": result.success and result.trajectory.duration > p.tf * (1 + 1e-12)}
            if result.rung in ("evasive", "last_success"):  # could a stop be certified, given 2 s?
                stop = omnitraj.Planner.stop_problem(p)
                record["stop exists"] = omnitraj.solve(stop, options=omnitraj.Options(max_time=PROBE_TIME)).success
            if not result.success or len(replans) % args.cold_every == 0:
                cold = omnitraj.solve(p, options=budget)
                record["cold"] = cold.success
                if result.success and cold.success:
                    record["cost"] = (result.cost - cold.cost) / abs(cold.cost)
            if not result.success and args.explain:
                record["explained"], record["probes"] = explain(p, result, planner, scene)
                print(f"  scene {seed}, n={degree}, t = {t:.1f} s: {record['explained']}", file=sys.stderr,
                      flush=True)
            replans.append(record)
        following = planner.following
        plan, age = following.trajectory, planner.age
        to_goal = aiming = following.rung in ("goal", "slipped", "nominal_goal")
        if to_goal:
            arrival = t - age + plan.duration
        last = to_goal and plan.duration - age - args.period < LAST_REPLAN
        dt = plan.duration - age if last else args.period
        piece = piece_of(plan, age, dt)
        inside = scene.inside(state[:2])
        entries = entered(piece, scene.obstacles())
        pieces.append({"unexcused": bool(set(entries) - inside),
                       "excused": bool(entries) and set(entries) <= inside,
                       "depth": max(entries.values(), default=0.0), "rung": str(following.rung),
                       "avoidable": bool(set(entries) - inside and replans) and replans[-1].get("stop exists", False)})
        state, acceleration = piece.state(dt), piece.acceleration(dt)
        scene.advance(dt)
        t += dt
        if last:
            return replans, pieces, bool(np.abs(state - [*GOAL, 0.0, 0.0]).max() < 1e-6), scene.redrawn
        if t >= HOSTILE_TF + OVERTIME:  # not arrived: at rest, clear of every robot, ends it well
            at_rest = np.hypot(*state[2:]) < 1e-6 and not scene.inside(state[:2])
            return replans, pieces, "stopped clear" if at_rest else False, scene.redrawn
        scene.turn(state[:2], args.period)
        elapsed = args.period


def hostile_row(prediction, degree, scenes, budget):
    replans = [r for s in scenes for r in s[0]]
    pieces = [q for s in scenes for q in s[1]]
    failed = [r for r in replans if r["status"] != omnitraj.Status.solved]
    latency = [r["latency"] for r in replans]
    limited = [r for r in failed if r["status"] == omnitraj.Status.time_limit or r["latency"] >= budget]
    costs = [r["cost"] for r in replans if "cost" in r]
    rungs = {name: sum(r["rung"] == name for r in replans) for name in RUNGS}
    evading = [r for r in replans if r["rung"] in ("evasive", "last_success")]

    def ends_well(scene):
        plans, steps, ended, _ = scene
        return not any(q["unexcused"] for q in steps) and bool(ended)

    unexcused = [q for q in pieces if q["unexcused"]]
    return ("| " + " | ".join([
        prediction, str(degree), str(len(replans)), str(len(failed)),
        str(sum(r["cold"] for r in failed)), " / ".join(str(rungs[name]) for name in RUNGS),
        f"{len(evading)} ({sum(r['stop exists'] for r in evading)})",
        str(len(unexcused)) + (f" (deepest {max(q['depth'] for q in unexcused):.3f} m, "
                               f"{sum(q['avoidable'] for q in unexcused)} avoidable)" if unexcused else ""),
        str(sum(q["excused"] for q in pieces)), ms(median(latency)), ms(p99(latency)),
        f"{100 * len(limited) / len(failed):.0f}" if failed else "-",
        f"{sum(map(ends_well, scenes))}/{len(scenes)} ({sum(s[2] == 'stopped clear' for s in scenes)} stopped)",
        str(sum(r["slip"] for r in replans)), f"{median(costs):+.1e} ({len(costs)})"]) + " |")


def noncooperative(args):
    args.scenes = args.scenes or (10 if args.quick else 50)
    degrees = args.degrees or [6]
    if args.chasers is None:
        args.chasers = args.robots - round(0.75 * args.robots)  # the wanderers
    begin = time.perf_counter()
    rows = [(prediction, degree) for prediction in args.prediction for degree in degrees]
    scenes = {row: [hostile_loop(seed, row[1], args, row[0]) for seed in range(args.scenes)] for row in rows}
    print(f"{platform.machine()}, {os.cpu_count()} cores, omnitraj {omnitraj.__version__}; "
          f"scenes 0-{args.scenes - 1}, {args.robots} others ({args.chasers} chasing), "
          f"a replan every {1e3 * args.period:.0f} ms with Options(max_time={args.budget:g}); "
          f"{sum(s[3] for runs in scenes.values() for s in runs)} draws rejected as infeasible at the start; "
          f"{time.perf_counter() - begin:.0f} s in all\n")
    print("| prediction | degree | replans | failed | failed, cold certifies | rung: " + " / ".join(RUNGS)
          + " | evasive or kept (a stop certifies in 2 s) | unexcused collisions | excused collisions | p50 [ms] "
          "| p99 [ms] | failures at the time limit [%] | scenes that end well | arrival slips "
          "| cost warm vs cold (median, of) |")
    print("|" + "---|" * 15)
    for row in rows:
        print(hostile_row(*row, scenes[row], args.budget))
    if args.explain:
        probes = [r["probes"] for s in scenes.values() for scene in s for r in scene[0] if "probes" in r]
        print(f"\nThe {len(probes)} failed replans, probed ({PROBE_TIME:g} s each): "
              + ", ".join(f"{name} {sum(p[name] for p in probes)}" for name in probes[0]) if probes else "")


# ---------------------------------------------------------------------------------------------------


def cooperative(args):
    import casadi
    from peers import CasadiReplanPeer

    args.scenes = args.scenes or (4 if args.quick else 20)
    args.casadi_scenes = args.casadi_scenes if args.casadi_scenes is not None else (2 if args.quick else 5)
    args.degrees = args.degrees or [6, 8]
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", choices=["cooperative", "noncooperative"], default="cooperative")
    parser.add_argument("--quick", action="store_true",
                        help="cooperative: 4 scenes, 2 of them with CasADi; noncooperative: 10 scenes")
    parser.add_argument("--scenes", type=int,
                        help="scenes 0..K-1 (default 20, --quick 4; noncooperative 50, 10)")
    parser.add_argument("--casadi-scenes", type=int,
                        help="scenes with the CasADi loop (default 5, --quick 2)")
    parser.add_argument("--degrees", type=int, nargs="+", help="default 6 8 (noncooperative: 6)")
    parser.add_argument("--period", type=float, default=0.1, help="noncooperative: between replans [s]")
    parser.add_argument("--budget", type=float, default=0.25,
                        help="noncooperative: Options.max_time of a replan [s]")
    parser.add_argument("--robots", type=int, default=8, help="noncooperative: the other robots")
    parser.add_argument("--chasers", type=int, help="noncooperative: of the others, how many chase the robot "
                        "(default: the quarter that wander)")
    parser.add_argument("--radius", type=float, default=0.36,
                        help="noncooperative: the others' radius [m] (the robot's own: 0.18 m)")
    parser.add_argument("--cold-every", type=int, default=10,
                        help="noncooperative: a cold solve of every K-th replan, for the cost column")
    parser.add_argument("--explain", action="store_true", help="noncooperative: probe every failed replan")
    parser.add_argument("--prediction", choices=["turning", "constant"], nargs="+", default=["turning", "constant"],
                        help="noncooperative: how the robot predicts the others (the docstring), a row each")
    args = parser.parse_args()
    (noncooperative if args.world == "noncooperative" else cooperative)(args)


if __name__ == "__main__":
    main()
