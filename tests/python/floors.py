"""Seeded floors for long routes: a maze, a warehouse of racks, corridors with doors (the layouts of
tests/cpp/floors.hpp). Each returns (problem, witness): a Problem from rest to rest and a polyline,
a (k, 2) array from its start to its goal, that keeps clear of every wall and the bounds. tf is 1.3
times the time to follow the witness stopping at each vertex with |v| <= vmax and |a| <= amax, so a
feasible plan exists (a multi-segment one: a single polynomial need not pass). The weights are a
robot's, on speed and acceleration: a position weight would pull the route back through the walls."""

import numpy as np
import omnitraj as ot

VMAX, AMAX = 1.0, 1.0


def stop_and_go_time(witness, vmax=VMAX, amax=AMAX):
    """From rest to rest along the polyline, stopping at each vertex, |v| <= vmax, |a| <= amax [s]."""
    lengths = np.hypot(*np.diff(np.asarray(witness, dtype=float), axis=0).T)
    cruise = lengths >= vmax**2 / amax
    return float(np.sum(np.where(cruise, lengths / vmax + vmax / amax, 2.0 * np.sqrt(lengths / amax))))


def _point_segment(p, a, b):
    d = b - a
    s = np.clip(np.dot(p - a, d) / np.dot(d, d), 0.0, 1.0) if np.dot(d, d) > 0 else 0.0
    return float(np.hypot(*(a + s * d - p)))


def _segment_segment(p, q, a, b):
    """Distance between segments pq and ab [m]: 0 where they cross, else the least end-to-segment one."""

    def side(u, v, w):
        return np.sign((v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]))

    if side(p, q, a) * side(p, q, b) < 0 and side(a, b, p) * side(a, b, q) < 0:
        return 0.0
    return min(_point_segment(a, p, q), _point_segment(b, p, q), _point_segment(p, a, b),
               _point_segment(q, a, b))


def _floor(witness, walls, bounds, robot_radius):
    """The problem along the witness, after checking that the witness clears every wall and bound."""
    witness = np.asarray(witness, dtype=float)
    xmin, ymin, xmax, ymax = bounds
    inside = witness - robot_radius >= (xmin, ymin)
    assert inside.all() and (witness + robot_radius <= (xmax, ymax)).all()
    for p, q in zip(witness[:-1], witness[1:]):
        for x1, y1, x2, y2, clearance in walls:
            assert _segment_segment(p, q, np.array([x1, y1]), np.array([x2, y2])) >= clearance + robot_radius
    tf = 1.3 * stop_and_go_time(witness)
    problem = ot.Problem(start=(*witness[0], 0, 0), goal=(*witness[-1], 0, 0), tf=tf, walls=walls,
                         bounds=bounds, vmax=VMAX, amax=AMAX, robot_radius=robot_radius,
                         Q=np.diag([0.0, 0.0, 1.0, 1.0]))
    return problem, witness


def maze(seed, nx=6, ny=4, cell=2.0):
    """nx x ny cells of `cell` m, walls (0.1 m) where a random spanning tree does not cross, robot 0.2 m."""
    rng = np.random.default_rng(seed)
    sides = [(j * nx + i, j * nx + i + 1) for j in range(ny) for i in range(nx - 1)]
    sides += [(j * nx + i, (j + 1) * nx + i) for j in range(ny - 1) for i in range(nx)]
    part = list(range(nx * ny))

    def root(c):
        while part[c] != c:
            part[c] = part[part[c]]
            c = part[c]
        return c

    walls, open_sides = [], {c: [] for c in range(nx * ny)}
    for k in rng.permutation(len(sides)):  # Kruskal: a side joining two parts of the tree opens
        a, b = sides[k]
        if root(a) != root(b):
            part[root(a)] = root(b)
            open_sides[a].append(b)
            open_sides[b].append(a)
            continue
        x, y = (b % nx) * cell, (b // nx) * cell  # the lower left corner of b
        walls.append((x, y, x, y + cell, 0.1) if b == a + 1 else (x, y, x + cell, y, 0.1))
    parent, queue = {0: 0}, [0]
    for c in queue:
        for n in open_sides[c]:
            if n not in parent:
                parent[n] = c
                queue.append(n)
    cells = [nx * ny - 1]
    while cells[-1] != 0:
        cells.append(parent[cells[-1]])
    witness = [((c % nx + 0.5) * cell, (c // nx + 0.5) * cell) for c in reversed(cells)]
    return _floor(witness, walls, (0.0, 0.0, nx * cell, ny * cell), 0.2)


def warehouse(seed, racks=5):
    """`racks` racks (4 walls, 1 x 6-10 m) between aisles 2-3 m, cross aisles 3 m, robot 0.3 m, two aisles."""
    rng = np.random.default_rng(seed)
    depth, cross, clearance = 1.0, 3.0, 0.05
    widths, lengths = rng.uniform(2.0, 3.0, racks + 1), rng.uniform(6.0, 10.0, racks)
    lefts = np.cumsum(widths[:-1]) + depth * np.arange(racks)  # each rack's left side
    aisles = lefts - 0.5 * widths[:-1]
    aisles = np.append(aisles, lefts[-1] + depth + 0.5 * widths[-1])
    longest = lengths.max()
    walls = []
    for left, length in zip(lefts, lengths):
        y0, right = cross + 0.5 * (longest - length), left + depth
        y1 = y0 + length
        walls += [(left, y0, right, y0, clearance), (right, y0, right, y1, clearance),
                  (right, y1, left, y1, clearance), (left, y1, left, y0, clearance)]
    start, goal = rng.choice(racks + 1, size=2, replace=False)
    y_cross = 0.5 * cross if rng.random() < 0.5 else longest + 1.5 * cross
    along = rng.uniform(cross, cross + longest, 2)
    witness = [(aisles[start], along[0]), (aisles[start], y_cross), (aisles[goal], y_cross),
               (aisles[goal], along[1])]
    return _floor(witness, walls, (0.0, 0.0, lefts[-1] + depth + widths[-1], longest + 2 * cross), 0.3)


def corridors(seed, doors=4):
    """Rooms 3 x 6 m in a row, partitions with doors 1.2 m wide at random heights, robot 0.25 m."""
    rng = np.random.default_rng(seed)
    room, height, door, clearance, step = 3.0, 6.0, 1.2, 0.05, 0.5
    walls, witness = [], [(0.5 * room, rng.uniform(1.0, height - 1.0))]
    for k in range(1, doors + 1):
        x, y = k * room, rng.uniform(1.0, height - 1.0)
        walls += [(x, 0.0, x, y - 0.5 * door, clearance), (x, y + 0.5 * door, x, height, clearance)]
        witness += [(x - step, y), (x + step, y)]  # straight through the door
    witness.append(((doors + 0.5) * room, rng.uniform(1.0, height - 1.0)))
    return _floor(witness, walls, (0.0, 0.0, room * (doors + 1), height), 0.25)
