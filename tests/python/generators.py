"""The seeded random problems the tests share. Each takes a numpy Generator (or builds one from its
seed), so a case is reproduced from its seed alone."""

import math

import numpy as np
import omnitraj as ot


def unit_square_problem(rng, obstacles, degree, radius=(0.03, 0.1), inside=(0.1, 0.9), margin=0.01):
    """From (0, 0) to (1, 1) at rest in tf = 3 s, vmax = 1, amax = 1.5 (the paper's setting) with
    `obstacles` circles, centres uniform in `inside`^2, radii uniform in `radius`, each at least
    `margin` clear of both ends. degree: an int, or (low, high) to draw one after the obstacles."""
    found = []
    while len(found) < obstacles:
        x, y, r = rng.uniform(*inside), rng.uniform(*inside), rng.uniform(*radius)
        if np.hypot(x, y) > r + margin and np.hypot(x - 1, y - 1) > r + margin:
            found.append((x, y, r))
    if not isinstance(degree, int):
        degree = int(rng.integers(*degree))
    return ot.Problem(goal=(1, 1), tf=3.0, obstacles=found, vmax=1.0, amax=1.5, degree=degree)


def chord_problem(seed, case):
    """Start and goal with random velocities, obstacles near the chord that do not contain start or
    goal, limits that are unset or random (vmax above both boundary speeds), degree 4..10."""
    rng = np.random.default_rng([seed, case])
    # Velocities are zero or random (times 0 or 1).
    start = np.r_[rng.uniform(-1, 1, 2), rng.uniform(-0.5, 0.5, 2) * rng.integers(0, 2)]
    goal = np.r_[start[:2] + rng.uniform(0.8, 2.5, 2), rng.uniform(-0.5, 0.5, 2) * rng.integers(0, 2)]
    tf = rng.uniform(1.5, 5.0)
    obstacles = []
    for _ in range(rng.integers(0, 5)):
        centre = start[:2] + rng.uniform(0.1, 0.9) * (goal[:2] - start[:2]) + rng.normal(0, 0.3, 2)
        radius = rng.uniform(0.05, 0.3)
        if min(np.hypot(*(centre - start[:2])), np.hypot(*(centre - goal[:2]))) > radius + 0.05:
            obstacles.append((*centre, radius))
    mean_speed = np.hypot(*(goal[:2] - start[:2])) / tf
    boundary_speed = max(np.hypot(*start[2:]), np.hypot(*goal[2:]))
    vmax = None if rng.random() < 0.3 else max(mean_speed * rng.uniform(1.3, 3.0), 1.2 * boundary_speed)
    amax = None if rng.random() < 0.3 else mean_speed / tf * rng.uniform(4.0, 12.0)
    degree = int(rng.integers(4, 11))
    return ot.Problem(start=start, goal=goal, tf=tf, obstacles=obstacles, vmax=vmax, amax=amax, degree=degree)


def any_problem(rng):
    """A valid problem with every field drawn at random: 2- or 4-number states, 0-5 obstacles
    that keep clear of start and goal, limits set or not, symmetric PSD Q, PD R, degree 4-12."""

    def state():
        return list(rng.uniform(-2, 2, size=rng.choice([2, 4])))

    start, goal = state(), state()
    count, obstacles = rng.integers(0, 6), []
    while len(obstacles) < count:
        x, y, r = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.05, 0.5)
        if min(np.hypot(x - s[0], y - s[1]) for s in (start, goal)) > r + 0.01:
            obstacles.append((x, y, r))
    A, B = rng.normal(size=(4, 4)), rng.normal(size=(2, 2))
    Q, R = A @ A.T, B @ B.T + np.eye(2)
    return ot.Problem(
        start=start,
        goal=goal,
        tf=rng.uniform(0.5, 10),
        obstacles=obstacles,
        vmax=rng.choice([None, rng.uniform(0.5, 3)]),
        amax=rng.choice([None, rng.uniform(0.5, 3)]),
        Q=(Q + Q.T) / 2,
        R=(R + R.T) / 2,
        degree=int(rng.integers(4, 13)),
    )


def room(seed=0, chairs=10, tf=8.0):
    """A 6 m x 4 m room: from (0.5, 0.5) moving at (0.5, 0) m/s to (5.5, 3.5) at rest in tf, vmax
    = 1.2 m/s, amax = 1 m/s^2, `chairs` circles of radius 0.25-0.4 m at least 0.3 m clear of both
    ends and 0.1 m of each other."""
    rng = np.random.default_rng(seed)
    start, goal = np.array([0.5, 0.5]), np.array([5.5, 3.5])
    found = []
    while len(found) < chairs:
        centre, radius = rng.uniform([0.5, 0.5], [5.5, 3.5]), rng.uniform(0.25, 0.4)
        clear = min(np.hypot(*(centre - start)), np.hypot(*(centre - goal))) > radius + 0.3
        if clear and all(np.hypot(*(centre - (x, y))) > radius + r + 0.1 for x, y, r in found):
            found.append((*centre, radius))
    return ot.Problem(start=(*start, 0.5, 0.0), goal=(*goal, 0, 0), tf=tf, obstacles=found, vmax=1.2, amax=1.0)


def world_problem(rng, kind):
    """From (0, 0) to (4, 0) at rest in 6 s, degree 8, vmax = 2, amax = 2, with shapes of one kind
    (or all) around the straight path, clear of both ends at the times the robot is there:
    "moving" and "growing" circles, "held" ones that grow until a time within tf and then hold,
    "following-short"/"-long" circles that follow a path of 3 s or 8 s, "walls" (one of zero
    length), "bounds", or "everything" together."""
    start, goal, tf = np.array([0.0, 0.0]), np.array([4.0, 0.0]), 6.0
    obstacles, walls, bounds = [], [], None

    def clear(centre, radius, t):
        end = start if t == 0 else goal
        return np.hypot(*(np.asarray(centre) - end)) > radius + 0.15

    def circles(count, growth=0.0, speed=0.4, until=math.inf):
        while len(obstacles) < count:
            x, y, r = rng.uniform(0.8, 3.2), rng.uniform(-1.0, 1.0), rng.uniform(0.15, 0.35)
            vx, vy = rng.uniform(-speed, speed, 2)
            g = rng.uniform(0.0, growth)
            if clear((x, y), r, 0) and clear((x + vx * tf, y + vy * tf), r + g * min(tf, until), tf):
                obstacles.append({"x": x, "y": y, "radius": r, "vx": vx, "vy": vy, "growth": g, "growth_until": until})

    def following(duration):
        path = ot.solve(ot.Problem(start=(2.0, -2.5), goal=(rng.uniform(1.0, 3.0), 2.5), tf=duration, degree=5))
        obstacles.append(ot.Obstacle.following(path.trajectory, rng.uniform(0.15, 0.3)))

    if kind in ("moving", "everything"):
        circles(2 if kind == "moving" else 1)
    if kind == "growing":
        circles(2, growth=0.04)
    if kind == "held":
        circles(2, growth=0.1, until=rng.uniform(1.0, 5.0))
    if kind in ("following-short", "everything"):
        following(3.0)
    if kind == "following-long":
        following(8.0)
    if kind in ("walls", "everything"):
        walls = [(1.0, rng.uniform(0.2, 0.6), 3.0, rng.uniform(0.2, 0.6), 0.05), (2.0, -0.6, 2.0, -1.5, 0.05)]
        walls.append((rng.uniform(1.5, 2.5), -0.3, None, None, 0.1))
        walls[-1] = (walls[-1][0], -0.3, walls[-1][0], -0.3, 0.1)  # zero length: a circle
    if kind in ("bounds", "everything"):
        bounds = (-0.5, rng.uniform(-0.4, -0.2), 4.5, rng.uniform(0.2, 0.4))
        if kind == "bounds":
            obstacles.append({"x": 2.0, "y": 0.0, "radius": 0.12})
    return ot.Problem(start=start, goal=goal, tf=tf, obstacles=obstacles, walls=walls, bounds=bounds, vmax=2.0, amax=2.0,
                      degree=8)


def planted_path(rng, degree, tf=3.0, wiggle=0.15):
    """A random polynomial path of the degree from (0, 0) to (1, 1), at rest at both ends: through
    degree - 3 waypoints scattered `wiggle` m about the chord, the boundary states exact (a least
    squares fit under the four end conditions per axis)."""
    n = degree
    tau = np.linspace(0.0, 1.0, n - 1)[1:-1]  # interior waypoint times, normalized
    powers = np.arange(n + 1)
    V = tau[:, None] ** powers  # x(tau) = sum c_k tau^k
    ends = np.array([[1.0] + [0.0] * n,                              # x(0)
                     [0.0, 1.0] + [0.0] * (n - 1),                   # x'(0)
                     np.ones(n + 1),                                 # x(1)
                     powers.astype(float)])                          # x'(1)
    coefficients = []
    for axis in range(2):
        target = tau + rng.normal(scale=wiggle, size=tau.size) * np.sin(np.pi * tau)
        # min |V c - target|^2 subject to ends c = (0, 0, 1, 0): the KKT system.
        K = np.block([[2 * V.T @ V, ends.T], [ends, np.zeros((4, 4))]])
        c = np.linalg.solve(K, np.concatenate([2 * V.T @ target, [0.0, 0.0, 1.0, 0.0]]))[: n + 1]
        coefficients.append(c / tf ** powers)
    return ot.Trajectory(coefficients[0], coefficients[1], tf)


def planted_problem(seed, obstacles, degree, walls=0, bounded=False, radius=(0.02, 0.08), gap=0.01, headroom=1.2):
    """A problem built to be feasible: the path of planted_path first, then `obstacles` circles of
    radii in `radius` and `walls` segments 5-20 cm long scattered over the path's surroundings,
    each kept only where the exact certificate shows the path clears it by `gap` [m], bounds (if
    `bounded`) 5 cm outside the path's extent, and limits `headroom` times the path's peaks.
    Returns (problem, path); certify(problem, path) is feasible, so `infeasible` is never true."""
    rng = np.random.default_rng([seed, obstacles, degree, walls, bounded])
    path = planted_path(rng, degree)
    tf = path.duration

    def clears(**shape):
        probe = ot.Problem(goal=(1, 1), tf=tf, degree=degree, **shape)
        return ot.certify(probe, path)[0].margin >= 0.0

    kept, segments = [], []
    while len(kept) < obstacles:
        x, y, r = *rng.uniform(-0.15, 1.15, 2), rng.uniform(*radius)
        if clears(obstacles=[(x, y, r + gap)]):  # d^2 - (r + gap)^2 >= 0: the path clears it by gap
            kept.append((x, y, r))
    while len(segments) < walls:
        (x, y), length, angle = rng.uniform(-0.15, 1.15, 2), rng.uniform(0.05, 0.2), rng.uniform(0, np.pi)
        wall = ot.Wall(x, y, x + length * np.cos(angle), y + length * np.sin(angle), 0.01)
        if clears(walls=[ot.Wall(wall.x1, wall.y1, wall.x2, wall.y2, wall.clearance + gap)]):
            segments.append(wall)
    bounds = None
    if bounded:
        xy = path.position(np.linspace(0.0, tf, 2001))
        bounds = (*(xy.min(axis=0) - 0.05), *(xy.max(axis=0) + 0.05))
    problem = ot.Problem(goal=(1, 1), tf=tf, degree=degree, obstacles=kept, walls=segments, bounds=bounds,
                         vmax=headroom * ot.peak_norm(path, 1), amax=headroom * ot.peak_norm(path, 2))
    assert ot.certify(problem, path).feasible()
    return problem, path


def random_problem(rng, max_obstacles=16, max_degree=12):
    """A problem as the property tests draw them (test_properties.problems), from a numpy Generator:
    start-goal distance 1e-3..1e3 m and tf 1e-2..1e3 s (log-uniform), the start at the origin, near
    it or up to 1e3 m away, ends at rest or moving, 0..max_obstacles circles (on the path, large,
    overlapping, touching or covering an end, far away), vmax and amax unset or a multiple of what
    the boundary data need (usually ample, sometimes tight), random PSD Q and PD R, degree
    4..max_degree."""

    def log_uniform(lo, hi):
        return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))

    def direction():
        a = rng.uniform(0.0, 2.0 * np.pi)
        return np.array([np.cos(a), np.sin(a)])

    distance, tf = log_uniform(1e-3, 1e3), log_uniform(1e-2, 1e3)
    where = rng.choice(["origin", "near", "far"])
    start = {"origin": np.zeros(2), "near": distance * rng.uniform(-1, 1, 2), "far": rng.uniform(-1e3, 1e3, 2)}[where]
    goal = start + distance * direction()
    speed = distance / tf
    velocities = [np.zeros(2) if rng.random() < 0.5 else speed * log_uniform(1e-2, 10.0) * direction() for _ in range(2)]
    chord, normal = goal - start, np.array([-(goal - start)[1], (goal - start)[0]]) / distance
    obstacles = []
    count = int(rng.integers(0, 5)) if rng.random() < 0.5 else int(rng.integers(0, max_obstacles + 1))
    for _ in range(count):
        kind = rng.choice(["path", "path", "big", "overlap", "touch_start", "touch_goal", "far", "cover_end"])
        radius = log_uniform(1e-3, 10.0)
        if kind in ("path", "big") or (kind == "overlap" and not obstacles):
            centre = start + rng.uniform() * chord + rng.uniform(-0.5, 0.5) * distance * normal
            if kind != "big":  # small beside the distance: a detour exists
                radius = min(radius, distance * log_uniform(0.01, 0.3))
        elif kind == "overlap":
            x, y, r = obstacles[int(rng.integers(len(obstacles)))]
            centre = np.array([x, y]) + r * rng.uniform() * direction()
        elif kind == "cover_end":  # an end inside: an outcome (proven infeasible), not misuse
            centre = (start if rng.random() < 0.5 else goal) + 0.5 * radius * direction()
            obstacles.append((float(centre[0]), float(centre[1]), radius))
            continue
        elif kind in ("touch_start", "touch_goal"):
            end = start if kind == "touch_start" else goal
            centre = end + min(radius, distance * log_uniform(1e-2, 1.0)) * direction()
            radius = np.inf  # shrunk to the distance below: touching the end exactly
        else:
            centre = start + distance * log_uniform(3.0, 1e3) * direction()
        radius = min(radius, np.hypot(*(centre - start)), np.hypot(*(centre - goal)))
        if 1e-3 <= radius <= 10.0:
            obstacles.append((float(centre[0]), float(centre[1]), float(radius)))
    end_speed = max(np.hypot(*velocities[0]), np.hypot(*velocities[1]))
    need_v, need_a = max(speed, end_speed), max(4.0 * distance / tf**2, 6.0 * end_speed / tf)

    def limit(need):
        if rng.random() < 0.5:
            return None
        return need * (log_uniform(2.0, 30.0) if rng.random() < 0.5 else log_uniform(0.9, 2.0))

    def psd(size, definite):
        a = rng.normal(size=(size, size)) * (rng.random() < 0.8)
        m = a @ a.T * log_uniform(1e-2, 1e2)
        return m + (log_uniform(1e-3, 1.0) * np.eye(size) if definite else 0.0)

    return ot.Problem(start=(*start, *velocities[0]), goal=(*goal, *velocities[1]), tf=tf, obstacles=obstacles,
                      vmax=limit(need_v), amax=limit(need_a), Q=psd(4, False), R=psd(2, True),
                      degree=int(rng.integers(4, max_degree + 1)))


def planted_moving_world(rng, degree=6, gap=0.01, headroom=1.2, rooms=0.5, wiggle=0.15, ambush=False):
    """A changing world built to be feasible around a planted path (planted_path with `wiggle`, from
    (0, 0) to (1, 1) at rest in 3 s): 2-8 circles moving across the path's way, 0-4 static ones, in a
    part `rooms` of the cases a room of walls, in half the cases bounds, a robot radius of 0-4 cm.
    Each shape is kept only where the exact certificate shows the path clears it by `gap` [m] (the
    robot's radius included), and limits are `headroom` times the path's peaks, as in planted_problem.

    A moving circle (radius 5-15 cm, 0.1-0.8 m/s: the path's mean speed is 0.47 m/s) crosses the
    path where the robot is at a random time, 0.1-0.8 s before or after the robot, within 30 degrees
    of square to the path's direction there: each is in the robot's way shortly before or after it.
    With `ambush`, each crosses instead where the unconstrained optimum (the plan without shapes, a
    solver's first guess) is at that time, within 0.3 s of it: the planted path clears it, the way a
    solver tries first does not.
    The room: four walls 5-15 cm outside the path's extent and 0-2 partitions square to the path
    where it passes, each two segments 60 cm long either side of a door whose half width is 2-8 cm
    more than the robot, the wall's clearance and `gap` need.
    Returns (problem, path); certify(problem, path) is feasible, so `infeasible` is never true."""
    path = planted_path(rng, degree, wiggle=wiggle)
    tf = path.duration
    free = ot.solve(ot.Problem(goal=(1, 1), tf=tf, degree=degree)).trajectory if ambush else path
    robot = rng.uniform(0.0, 0.04)
    xy = path.position(np.linspace(0.0, tf, 2001))
    low, high = xy.min(axis=0), xy.max(axis=0)

    def clears(**shape):
        probe = ot.Problem(goal=(1, 1), tf=tf, degree=degree, robot_radius=robot, **shape)
        return all(c.margin >= 0.0 for c in ot.certify(probe, path))

    def across(t):
        """The path's position at t and the unit vector square to its direction there."""
        v = path.velocity(t)
        return path.position(t), np.array([-v[1], v[0]]) / np.hypot(*v)

    moving, static, walls = [], [], []
    for _ in range(rng.integers(2, 9)):
        while True:
            t = rng.uniform(0.15, 0.85) * tf
            point, normal = across(t)
            point = free.position(t)
            r, speed = rng.uniform(0.05, 0.15), rng.choice((-1.0, 1.0)) * rng.uniform(0.1, 0.8)
            angle = rng.uniform(-np.pi / 6, np.pi / 6)
            c, s = np.cos(angle), np.sin(angle)
            velocity = speed * np.array([c * normal[0] - s * normal[1], s * normal[0] + c * normal[1]])
            # At `point` at t + delta: the centre at time 0 is point - velocity (t + delta).
            delta = rng.choice((-1.0, 1.0)) * (rng.uniform(0.0, 0.3) if ambush else rng.uniform(0.1, 0.8))
            x, y = point - velocity * (t + delta)
            if clears(obstacles=[ot.Obstacle(x, y, r + gap, *velocity)]):
                moving.append(ot.Obstacle(x, y, r, *velocity))
                break
    count = rng.integers(0, 5)
    while len(static) < count:
        x, y, r = *rng.uniform(-0.15, 1.15, 2), rng.uniform(0.02, 0.08)
        if clears(obstacles=[(x, y, r + gap)]):
            static.append((x, y, r))
    if rng.random() < rooms:
        clearance = 0.01
        xmin, ymin = low - rng.uniform(0.05, 0.15, 2) - robot - clearance
        xmax, ymax = high + rng.uniform(0.05, 0.15, 2) + robot + clearance
        corners = [(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)]
        segments = [(*corners[i], *corners[(i + 1) % 4]) for i in range(4)]
        for _ in range(rng.integers(0, 3)):
            point, normal = across(rng.uniform(0.25, 0.75) * tf)
            door = robot + clearance + gap + rng.uniform(0.02, 0.08)  # half the door's width
            for side in (-1.0, 1.0):
                a, b = point + side * door * normal, point + side * 0.6 * normal
                segments.append((*a, *b))
        for segment in segments:
            if clears(walls=[ot.Wall(*segment, clearance + gap)]):
                walls.append(ot.Wall(*segment, clearance))
    bounds = None
    if rng.random() < 0.5:
        bounds = (*(low - 0.05 - robot), *(high + 0.05 + robot))
    problem = ot.Problem(goal=(1, 1), tf=tf, degree=degree, obstacles=moving + static, walls=walls,
                         bounds=bounds, robot_radius=robot, vmax=headroom * ot.peak_norm(path, 1),
                         amax=headroom * ot.peak_norm(path, 2))
    assert ot.certify(problem, path).feasible()
    return problem, path


def planted_heading(rng, tf, degree, turn=np.pi, rate=1.0, wiggle=0.3):
    """A random heading theta(t) [rad] as a trajectory whose x(t) is theta (y = 0), of the degree on
    [0, tf]: from an angle in (-pi, pi] at a rate in [-rate, rate] to one `turn` at most away (the
    shorter turn) at another such rate, the cubic that meets those four conditions plus a bubble
    t^2 (tf - t)^2 times a random polynomial of `wiggle` rad."""
    start, change = rng.uniform(-np.pi, np.pi), rng.uniform(-turn, turn) * 0.999
    w0, w1 = rng.uniform(-rate, rate, 2)
    # The cubic a + b t + c t^2 + d t^3 with theta(0) = start, theta'(0) = w0, theta(tf) = start + change, theta'(tf) = w1.
    a, b = start, w0
    c = (3 * change - (2 * w0 + w1) * tf) / tf**2
    d = (-2 * change + (w0 + w1) * tf) / tf**3
    theta = np.polynomial.Polynomial([a, b, c, d])
    t = np.polynomial.Polynomial([0.0, 1.0])
    bubble = (t * (tf - t)) ** 2 / (tf / 2) ** 4
    theta = theta + bubble * np.polynomial.Polynomial(rng.normal(scale=wiggle, size=degree - 3))
    coefficients = np.zeros(degree + 1)
    coefficients[: theta.coef.size] = theta.coef
    return ot.Trajectory(coefficients, np.zeros(degree + 1), tf)


def planted_heading_problem(seed, degree=6, headroom=1.2, wheel_headroom=1.05):
    """A problem with a heading built to be feasible: planted_problem's path and shapes, a heading
    of planted_heading, omega_max and alpha_max `headroom` times its peaks, a base radius in
    [0.05, 0.3] m and a rim speed limit `wheel_headroom` times the largest |v| + rho |omega| of the
    plan (so the wheels bound it). Returns (problem, planted trajectory with its heading); certify
    of the two is feasible."""
    rng = np.random.default_rng([seed, 29])
    problem, path = planted_problem(seed, int(rng.integers(0, 4)), degree)
    theta = planted_heading(rng, path.duration, degree)
    rho = rng.uniform(0.05, 0.3)
    times = np.linspace(0.0, path.duration, 20_001)
    rim = (np.hypot(*path.velocity(times).T) + rho * np.abs(theta.velocity(times)[:, 0])).max()
    goal = np.angle(np.exp(1j * theta.position(path.duration)[0]))
    problem.heading = ot.Heading(theta.position(0.0)[0], goal, start_rate=theta.velocity(0.0)[0],
                                 goal_rate=theta.velocity(path.duration)[0],
                                 omega_max=headroom * ot.peak_norm(theta, 1), alpha_max=headroom * ot.peak_norm(theta, 2),
                                 wheel_speed_max=wheel_headroom * rim, base_radius=rho)
    planted = path.with_heading(theta)
    assert ot.certify(problem, planted).feasible()
    return problem, planted
