"""A changing world: obstacles that move at constant velocity, grow, or follow another robot's plan;
walls; the field's bounds. Every constraint's certified margin is checked against an independent
evaluation: dense sampling of the margin from the shapes' own definitions (conftest: numpy from
the coefficients) and mpmath at the time the certificate names; every solved plan keeps every
shape on a dense grid; robot B's plan around robot A's is checked by sampling both."""

import math

import mpmath
import numpy as np
import omnitraj as ot
import pytest
from conftest import (
    assert_certificate_matches_dense,
    assert_dense_feasible,
    centre_of,
    dense_minimum,
    derivative,
    grown_by,
    relative_constraints,
    segment_distance,
)
from generators import world_problem

KINDS = ["moving", "growing", "held", "following-short", "following-long", "walls", "bounds", "everything"]


def random_trajectory(rng, problem):
    """A trajectory of the problem's degree and duration near the chord, not necessarily feasible."""
    n, tf = problem.degree, problem.tf
    tau = np.linspace(0, 1, n + 1)
    start, goal = np.asarray(problem.start[:2]), np.asarray(problem.goal[:2])
    points = start + np.outer(tau, goal - start) + rng.normal(scale=0.3, size=(n + 1, 2))
    coeffs = [np.polynomial.polynomial.polyfit(tau * tf, points[:, axis], n) for axis in (0, 1)]
    return ot.Trajectory(*coeffs, tf)


def mp_margin(problem, trajectory, name, t):
    """The relative margin of constraint `name` at time t in 50-digit arithmetic, from the
    trajectory's coefficients and the shapes' own fields."""
    mpmath.mp.dps = 50
    t = mpmath.mpf(t)

    def poly(coeffs, k=0):
        return mpmath.polyval(np.polynomial.polynomial.polyder(coeffs, k).tolist(), t, asc=True)

    px, py = poly(trajectory.x_coeffs), poly(trajectory.y_coeffs)
    kind, _, index = name.partition(" ")
    grown = mpmath.mpf(problem.robot_radius)
    if kind == "obstacle":
        o = problem.obstacles[int(index)]
        if o.path is None:
            cx, cy = o.x + o.vx * t, o.y + o.vy * t
        else:
            end = mpmath.mpf(o.path.duration)
            inside, beyond = min(t, end), max(t - end, 0)
            cx, cy = (
                mpmath.polyval(c.tolist(), inside, asc=True)
                + beyond * mpmath.polyval(np.polynomial.polynomial.polyder(c, 1).tolist(), end, asc=True)
                for c in (o.path.x_coeffs, o.path.y_coeffs)
            )
        r0 = o.radius + grown
        largest = r0 + grown_by(o, mpmath.mpf(problem.tf))
        return ((px - cx) ** 2 + (py - cy) ** 2 - (r0 + grown_by(o, t)) ** 2) / largest**2
    if kind == "wall":
        w = problem.walls[int(index)]
        c = w.clearance + grown
        dx, dy = mpmath.mpf(w.x2) - w.x1, mpmath.mpf(w.y2) - w.y1
        length2 = dx * dx + dy * dy
        s = min(max(((px - w.x1) * dx + (py - w.y1) * dy) / length2, 0), 1) if length2 > 0 else 0
        return ((px - w.x1 - s * dx) ** 2 + (py - w.y1 - s * dy) ** 2 - c**2) / c**2
    if kind == "bound":
        xmin, ymin, xmax, ymax = (mpmath.mpf(v) for v in problem.bounds)
        size = max(xmax - xmin, ymax - ymin)
        side = {"xmin": px - xmin - grown, "ymin": py - ymin - grown, "xmax": xmax - grown - px, "ymax": ymax - grown - py}
        return side[index] / size
    k, limit = (1, problem.vmax) if kind == "velocity" else (2, problem.amax)
    v2 = poly(trajectory.x_coeffs, k) ** 2 + poly(trajectory.y_coeffs, k) ** 2
    return (mpmath.mpf(limit) ** 2 - v2) / mpmath.mpf(limit) ** 2


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("seed", range(6))
def test_certificate_of_a_random_trajectory_matches_dense_and_mpmath(kind, seed):
    rng = np.random.default_rng([seed, KINDS.index(kind)])
    problem = world_problem(rng, kind)
    trajectory = random_trajectory(rng, problem)
    certificate = ot.certify(problem, trajectory)
    x, y = trajectory.x_coeffs, trajectory.y_coeffs
    funcs = relative_constraints(problem, x, y)
    assert [c.name for c in certificate] == list(funcs)
    for c in certificate:
        dense, at = dense_minimum(funcs[c.name], problem.tf)
        # Exact: never above a sampled value (up to rounding), never below what sampling can miss.
        # (The sampled value is numpy's monomial evaluation of a degree-8 path over 6 s, which rounds
        # at 1e-10 of the margin: 1.3e-10 below the 50-digit value in following-long's seed 2. The
        # mpmath check below holds the certificate to 1e-10.)
        assert c.relative_margin <= dense + 1e-9 * (1 + abs(dense)), (c, dense, at)
        assert dense - c.relative_margin <= 1e-6 * (1 + abs(dense)), (c, dense, at)
        # And it is the margin's value at the time it names, in 50 digits.
        assert c.relative_margin == pytest.approx(float(mp_margin(problem, trajectory, c.name, c.time)), rel=1e-10, abs=1e-10), c


def test_an_entry_into_a_walls_band_is_found_where_its_line_is_crossed_beyond_the_wall():
    # The band's polynomial (distance to the wall's line) is lowest where the path crosses the line
    # past the wall's end, where the band does not apply; its minimum over the stretch where it
    # applies, a shallow entry near x = 0.2, is the wall's (pruned by
    # the band's lower values elsewhere, the certificate would call it clear).
    t = np.array([0.0, 0.25, 0.5, 0.75, 0.875, 1.0])
    y = np.polynomial.polynomial.polyfit(t, [0.5, 0.095, 0.3, 0.2, -0.1, -0.3], 5)
    # Degree 8, so that the band's series (degree 16) is searched by pieces.
    trajectory = ot.Trajectory([-0.5, 4.0] + [0.0] * 7, [*y, 0.0, 0.0, 0.0], 1.0)
    problem = ot.Problem(start=trajectory.state(0.0), goal=trajectory.state(1.0), tf=1.0, degree=8,
                         walls=[(0.0, 0.0, 1.0, 0.0, 0.1)])
    (margin,) = ot.certify(problem, trajectory)
    dense, at = dense_minimum(relative_constraints(problem, trajectory.x_coeffs, trajectory.y_coeffs)["wall 0"], 1.0)
    assert dense < -0.05 and 0.0 < trajectory.position(at)[0] < 1.0  # within the band: the path enters it
    assert margin.relative_margin == pytest.approx(dense, abs=1e-6) and margin.time == pytest.approx(at, abs=1e-3)


@pytest.mark.parametrize("until", [1.0, 2.5, 5.0])
def test_a_held_growth_is_certified_in_each_piece_of_a_route(until):
    # Each piece is certified in its own time window, where the growth has run for the piece's start.
    held = ot.Obstacle(2.0, 0.3, 0.2, vx=0.0, vy=-0.05, growth=0.2, growth_until=until)
    problem = ot.Problem(goal=(4, 0), tf=6.0, degree=6, obstacles=[held], vmax=2.0, amax=2.0, segments=3)
    result = ot.solve(problem)
    assert result.success and len(result.trajectory.knots) == 4
    t = np.linspace(0.0, problem.tf, 60_001)
    (px, py), (cx, cy) = result.trajectory.position(t).T, centre_of(held, t)
    r, largest = held.radius + grown_by(held, t), held.radius + grown_by(held, problem.tf)
    dense = (((px - cx) ** 2 + (py - cy) ** 2 - r**2) / largest**2).min()
    margin = result.certificate.constraints[0]
    assert margin.name == "obstacle 0" and margin.relative_margin <= dense + 1e-9
    assert dense - margin.relative_margin <= 1e-6


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("seed", range(5))
def test_every_solved_plan_keeps_every_moving_obstacle_wall_and_bound(kind, seed):
    rng = np.random.default_rng([seed, 100 + KINDS.index(kind)])
    problem = world_problem(rng, kind)
    r = ot.solve(problem)
    if r.success:
        assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)
        assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate, tolerance=1e-6)
    else:
        assert r.status != "solved" and r.hints


def test_most_world_problems_solve():
    outcomes = [ot.solve(world_problem(np.random.default_rng([seed, 7]), kind)) for kind in KINDS for seed in range(3)]
    assert sum(r.success for r in outcomes) >= 0.8 * len(outcomes), [str(r.status) for r in outcomes]


@pytest.mark.parametrize("a_duration", [6.0, 4.0], ids=["A-as-long", "A-ends-first"])
def test_robot_b_plans_around_robot_a_and_they_never_come_closer_than_their_radii(a_duration):
    # A crosses the field from left to right; B from bottom to top, through A's path. B treats A's
    # plan as an obstacle of radius rA + rB (its own radius folded in), which past A's arrival
    # stands at A's goal (A ends at rest).
    ra, rb = 0.2, 0.15
    a = ot.solve(ot.Problem(start=(0, 2), goal=(4, 2), tf=a_duration, vmax=2.0, amax=2.0, degree=6))
    assert a.success
    b_problem = ot.Problem(start=(2, 0), goal=(2, 4), tf=6.0, vmax=2.0, amax=2.0, degree=8,
                           obstacles=[ot.Obstacle.following(a.trajectory, ra + rb)])
    b = ot.solve(b_problem, search="global")
    assert b.success
    margin = b.certificate[0]
    assert margin.name == "obstacle 0" and margin.relative_margin >= -ot.feasibility_tolerance
    # Sampled, both robots: the distance between the centres never falls below rA + rB.
    t = np.linspace(0, b_problem.tf, 200_001)
    gap = np.hypot(*(a.trajectory.position(t) - b.trajectory.position(t)).T) - (ra + rb)
    assert gap.min() >= -1e-9 * (ra + rb), (gap.min(), t[gap.argmin()])
    # The certificate's time is where they come closest.
    assert abs(t[gap.argmin()] - margin.time) < 1e-3 or gap.min() > 1e-6


def test_a_moving_obstacle_that_would_hit_the_plan_without_it_is_dodged():
    # Velocity-only weights: the plan without the obstacle runs along y = 0, at x = 2 at t = 2 s,
    # where the obstacle, rising at 1 m/s from (2, -2), then is.
    Q = np.diag([0.0, 0.0, 1.0, 1.0])
    problem = ot.Problem(goal=(4, 0), tf=4.0, degree=6, obstacles=[(2.0, -2.0, 0.3, 0.0, 1.0)], Q=Q)
    static = ot.solve(ot.Problem(goal=(4, 0), tf=4.0, degree=6, Q=Q))
    assert not ot.certify(problem, static.trajectory).feasible()
    r = ot.solve(problem)
    assert r.success
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)


def test_walls_make_a_room_and_the_plan_leaves_through_the_door():
    # A 4 m x 4 m room with a 1 m door in its right wall; the goal is outside.
    walls = [(0, 0, 4, 0, 0.05), (4, 0, 4, 1.5, 0.05), (4, 2.5, 4, 4, 0.05), (4, 4, 0, 4, 0.05), (0, 4, 0, 0, 0.05)]
    problem = ot.Problem(start=(1, 2), goal=(6, 2), tf=6.0, degree=8, walls=walls, vmax=2.0)
    r = ot.solve(problem)
    assert r.success
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)
    door = np.linspace(0, problem.tf, 20001)
    x = derivative(r.x_coeffs, door)
    crossing = door[np.argmin(np.abs(x - 4.0))]
    assert 1.5 + 0.05 <= derivative(r.y_coeffs, crossing) <= 2.5 - 0.05


def test_a_zero_length_wall_is_a_circle():
    wall = ot.Problem(goal=(2, 0), tf=3.0, degree=6, walls=[(1.0, 0.05, 1.0, 0.05, 0.3)])
    circle = ot.Problem(goal=(2, 0), tf=3.0, degree=6, obstacles=[(1.0, 0.05, 0.3)])
    a, b = ot.solve(wall), ot.solve(circle)
    assert a.success and b.success and a.cost == pytest.approx(b.cost, rel=1e-9)
    assert a.certificate[0].relative_margin == pytest.approx(b.certificate[0].relative_margin, abs=1e-9)


def test_bounds_keep_the_centre_inside_shrunk_by_the_robot():
    # Unbounded, the plan around the obstacle swings down to y = -0.21; bounds at -0.2 (with the
    # robot's 0.05 m, -0.15 for its centre) keep it above.
    free = ot.solve(ot.Problem(goal=(4, 0), tf=4.0, degree=6, obstacles=[(2.0, 0.3, 0.5)]))
    assert derivative(free.y_coeffs, np.linspace(0, 4, 2001)).min() < -0.2
    problem = ot.Problem(goal=(4, 0), tf=4.0, degree=6, obstacles=[(2.0, 0.3, 0.45)], bounds=(-1, -0.2, 5, 3),
                         robot_radius=0.05)
    r = ot.solve(problem)
    assert r.success and derivative(r.y_coeffs, np.linspace(0, 4, 20001)).min() >= -0.2 + 0.05 - 1e-9
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)


def test_global_search_judges_sides_of_walls_and_moving_obstacles():
    problem = ot.Problem(goal=(4, 0), tf=4.0, degree=6, walls=[(2.0, -0.3, 2.0, 0.3, 0.1)],
                         obstacles=[(3.0, 1.0, 0.2, 0.0, -0.3)], vmax=2.0)
    r = ot.solve(problem, search="global")
    assert r.success and len(r.optima) >= 2  # around either end of the wall
    assert all(len(o.sides) == 2 for o in r.optima)  # per obstacle, then per wall
    assert len({tuple(o.sides) for o in r.optima}) == len(r.optima)
    assert r.cost <= ot.solve(problem).cost + 1e-9


# ---- input forms and misuse -------------------------------------------------------------------------


def test_obstacles_mix_3_and_5_tuples_arrays_dicts_and_following_items():
    path = ot.Trajectory([1.0, 0.5], [1.0, 0.0], 2.0)
    p = ot.Problem(goal=(5, 5), tf=5.0, obstacles=[(1, 2, 0.1), (2, 2, 0.1, 0.5, 0.0), ot.Obstacle.following(path, 0.2),
                                                    {"x": 3, "y": 3, "radius": 0.2, "growth": 0.1}])
    assert [(o.vx, o.growth, o.path is not None) for o in p.obstacles] == [
        (0, 0, False), (0.5, 0, False), (0, 0, True), (0, 0.1, False)]
    assert p.obstacles[2].path == path and (p.obstacles[2].x, p.obstacles[2].y) == (1.0, 1.0)
    as_array = ot.Problem(goal=(5, 5), tf=5.0, obstacles=np.array([[1, 2, 0.1, 0, 0], [2, 2, 0.1, 0.5, 0]]))
    assert as_array.obstacles == p.obstacles[:2]
    walls = ot.Problem(goal=(5, 5), tf=5.0, walls=np.array([[0, 1, 3, 1, 0.1]]), bounds=())
    assert walls.walls == (ot.Wall(0, 1, 3, 1, 0.1),) and walls.bounds is None
    assert ot.Problem(goal=(5, 5), tf=5.0, bounds=None).bounds is None
    np.testing.assert_array_equal(ot.Problem(goal=(5, 5), tf=5.0, bounds=[-1, -1, 6, 6]).bounds, [-1, -1, 6, 6])


MISUSE = [
    ({"walls": [(0, 0, 1, 0, 0.1), (0, 1, 1, 1, 0.1), (2, 0, 2, 1, -0.1)]}, ot.InvalidInput, "walls[2].clearance"),
    ({"walls": [(0, 0, 1, 0, math.nan)]}, ot.InvalidInput, "walls[0].clearance"),
    ({"walls": [(0, 0, 1, 0, 0.0)]}, ot.InvalidInput, "walls[0].clearance"),
    ({"walls": [(0, 0, 1, 0)]}, ot.InvalidInput, "walls[0]"),
    ({"walls": [(0, 0, math.inf, 0, 0.1)]}, ot.InvalidInput, "walls[0]"),
    ({"walls": "room"}, TypeError, "walls"),
    ({"bounds": (2, 0, 1, 3)}, ot.InvalidInput, "bounds"),
    ({"bounds": (0, 0, 3)}, ot.InvalidInput, "bounds"),
    ({"bounds": (0, 0, 0.2, 5), "robot_radius": 0.2}, ot.InvalidInput, "bounds"),
    ({"obstacles": [(1, 1, 0.1), (2, 2, 0.1, 0.0, math.inf)]}, ot.InvalidInput, "obstacles[1].vy"),
    ({"obstacles": [(1, 1, 0.1, 0.0)]}, ot.InvalidInput, "obstacles[0]"),
    ({"obstacles": [{"x": 1, "y": 1, "radius": 0.1, "growth": -1}]}, ot.InvalidInput, "obstacles[0].growth"),
    ({"obstacles": [{"x": 1, "y": 1, "radius": 0.1, "growth_until": -1}]}, ot.InvalidInput, "obstacles[0].growth_until"),
    ({"obstacles": [{"x": 1, "y": 1, "radius": 0.1, "growth_until": math.nan}]}, ot.InvalidInput, "obstacles[0].growth_until"),
    ({"obstacles": [{"x": 1, "y": 1, "radius": 0.1, "path": "A"}]}, TypeError, "obstacles[0].path"),
]


@pytest.mark.parametrize("changes, error, field", MISUSE, ids=[m[2] + f"-{i}" for i, m in enumerate(MISUSE)])
def test_misuse_names_the_field(changes, error, field):
    with pytest.raises(error) as info:
        ot.Problem(goal=(5, 5), tf=5.0, **changes)
    assert str(info.value).startswith(field + ": "), str(info.value)


def test_a_followed_path_of_too_high_a_degree_is_named():
    # Made here, not in MISUSE: parametrize values live as long as pytest's session, which pytest
    # and hypothesis together keep past the interpreter's last garbage collection, so nanobind
    # would report this Obstacle as leaked at exit.
    obstacle = ot.Obstacle.following(ot.Trajectory(np.ones(40), np.ones(40), 1.0), 0.1)
    with pytest.raises(ot.InvalidInput) as info:
        ot.Problem(goal=(5, 5), tf=5.0, obstacles=[obstacle])
    assert str(info.value).startswith("obstacles[0].path: "), str(info.value)


@pytest.mark.parametrize(
    "changes, code",
    [
        ({"walls": [(-1, 0.05, 1, 0.05, 0.1)]}, "start_inside_wall"),
        ({"walls": [(4, 5, 6, 5, 0.1)]}, "goal_inside_wall"),
        ({"bounds": (0.5, -1, 6, 6)}, "start_out_of_bounds"),
        ({"bounds": (-1, -1, 4, 6)}, "goal_out_of_bounds"),
        ({"obstacles": [(5, 0, 0.3, 0, 1.0)]}, "goal_inside_obstacle"),  # at (5, 5) when the robot arrives
    ],
    ids=["start-wall", "goal-wall", "start-bounds", "goal-bounds", "moving-onto-goal"],
)
def test_ends_inside_shapes_are_proven_infeasible_at_the_time_the_robot_is_there(changes, code):
    r = ot.solve(ot.Problem(goal=(5, 5), tf=5.0, **changes))
    assert r.status == "infeasible" and code in [h.code for h in r.hints]


def test_segment_distance_helper_is_right():
    # The tests' own evaluator, on hand cases: beside, beyond each end, and a zero-length wall.
    w = ot.Wall(0, 0, 2, 0, 0.1)
    np.testing.assert_allclose(segment_distance(np.array([1, -1, 3, 1]), np.array([1, 0, 0, 0]), w), [1, 1, 1, 0])
    assert segment_distance(1.0, 1.0, ot.Wall(0, 0, 0, 0, 0.1)) == pytest.approx(math.sqrt(2))
    o = ot.Obstacle.following(ot.Trajectory([0, 1, 0], [0, 0, 0.5], 2.0), 0.1)  # ends at (2, 2) moving (1, 2)
    np.testing.assert_allclose(np.array(centre_of(o, np.array([1.0, 3.0]))).T, [[1, 0.5], [3, 4]])
