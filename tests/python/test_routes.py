"""Routes of pieces (Problem(segments=K | "auto")): on seeded mazes, warehouses and corridors every
success certifies, its pieces join with position, velocity and acceleration continuous and it clears
every wall and the bounds on a dense grid; a wall of circles with no way round in tf is proven
infeasible by the route; one segment is the single polynomial it was; a route's trajectory pickles,
compares, writes to JSON and scenario files and is followed as an obstacle.

Environment: OMNITRAJ_CASES (default 20) sets the floors per kind to a fifth of it (at least 1)."""

import json
import os
import pickle

import numpy as np
import omnitraj as ot
import pytest
from conftest import problem_like
from floors import corridors, maze, warehouse

FLOORS = max(1, int(os.environ.get("OMNITRAJ_CASES", "20")) // 5)


def joins(trajectory):
    """The largest jump of (position, velocity, acceleration) where pieces meet, relative to the state."""
    worst = 0.0
    pieces = trajectory.pieces
    for a, b in zip(pieces[:-1], pieces[1:]):
        end = np.concatenate([a.position(a.duration), a.velocity(a.duration), a.acceleration(a.duration)])
        start = np.concatenate([b.position(0.0), b.velocity(0.0), b.acceleration(0.0)])
        worst = max(worst, float(np.max(np.abs(end - start))) / max(1.0, float(np.max(np.abs(end)))))
    return worst


def wall_distance(points, wall):
    """Each point's distance to the wall's segment [m]."""
    a, b = np.array([wall.x1, wall.y1]), np.array([wall.x2, wall.y2])
    d = b - a
    s = np.clip((points - a) @ d / max(d @ d, 1e-300), 0.0, 1.0)
    return np.hypot(*(a + s[:, None] * d - points).T)


def assert_dense_clear(problem, trajectory, samples=4001):
    """Walls, bounds and vmax hold at every sample (an independent check of the certificate)."""
    t = np.linspace(0.0, problem.tf, samples)
    p = np.array([trajectory.position(s) for s in t])
    v = np.array([trajectory.velocity(s) for s in t])
    for wall in problem.walls:
        assert wall_distance(p, wall).min() >= wall.clearance + problem.robot_radius - 1e-9
    xmin, ymin, xmax, ymax = problem.bounds
    r = problem.robot_radius
    assert (p[:, 0] >= xmin + r - 1e-9).all() and (p[:, 0] <= xmax - r + 1e-9).all()
    assert (p[:, 1] >= ymin + r - 1e-9).all() and (p[:, 1] <= ymax - r + 1e-9).all()
    assert np.hypot(*v.T).max() <= problem.vmax * (1 + 1e-9)


@pytest.mark.parametrize("make", [maze, warehouse, corridors])
@pytest.mark.parametrize("seed", range(FLOORS))
def test_every_solved_route_certifies_joins_and_clears_a_dense_grid(make, seed):
    problem, _ = make(seed)
    problem.degree, problem.segments = 6, "auto"
    result = ot.solve(problem, options=ot.Options(max_time=10.0))
    assert result.status == ot.Status.solved, result.message
    trajectory = result.trajectory
    assert trajectory.piece_count >= 2 and len(trajectory.pieces) == trajectory.piece_count
    assert ot.certify(problem, trajectory).feasible()
    knots = trajectory.knots
    assert knots[0] == 0.0 and knots[-1] == pytest.approx(problem.tf, rel=1e-12)
    np.testing.assert_allclose(np.diff(knots), [p.duration for p in trajectory.pieces], rtol=1e-12)
    assert joins(trajectory) <= 1e-9
    assert_dense_clear(problem, trajectory)


@pytest.mark.parametrize("make", [maze, warehouse, corridors])
@pytest.mark.parametrize("seed", range(FLOORS))
def test_a_routes_certificate_is_the_least_of_its_pieces_own(make, seed):
    # The route's certificate skips the pieces whose bound lies above a constraint's worst found;
    # each piece certified alone (a single polynomial: nothing skipped) must give the same worst.
    problem, _ = make(seed)
    problem.degree, problem.segments = 6, "auto"
    trajectory = ot.solve(problem, options=ot.Options(max_time=2.0, diagnose=False)).trajectory
    assert trajectory.piece_count >= 2
    whole = ot.certify(problem, trajectory).constraints
    least = [(np.inf, 0.0)] * len(whole)
    for knot, piece in zip(trajectory.knots, trajectory.pieces):
        alone = problem_like(problem, start=piece.state(0.0), goal=piece.state(piece.duration), tf=piece.duration,
                             segments=1, start_acceleration=None, goal_acceleration=None)
        for j, c in enumerate(ot.certify(alone, piece).constraints):
            if c.margin < least[j][0]:
                least[j] = (c.margin, knot + c.time)
    for c, (margin, time) in zip(whole, least):
        assert c.margin == margin and c.time == pytest.approx(time, abs=1e-9), c


def test_with_the_default_cost_most_floors_certify_and_every_certified_route_holds():
    # Problem's default Q = I4 pulls a route toward its start, through the walls its way went round:
    # the pieces then hold a wider set of walls and start from the route of the speed weights. Measured
    # on seeds 0-9: 17 of 20; the floor asked is 15, and every one certified must hold on a dense grid.
    certified = 0
    for make in (maze, warehouse):
        for seed in range(10):
            floor, _ = make(seed)
            problem = problem_like(floor, Q=np.eye(4), degree=6, segments="auto")  # Problem's default Q
            result = ot.solve(problem, options=ot.Options(max_time=20.0))
            assert result.status != ot.Status.infeasible
            if result.success:
                certified += 1
                assert joins(result.trajectory) <= 1e-9
                assert_dense_clear(problem, result.trajectory)
    assert certified >= 15


def wall_of_circles(tf):
    """A room 10 x 6 m, a wall of circles (r 0.4 m, 0.6 m apart) from the floor to 4.5 m at x = 5."""
    circles = [ot.Obstacle(5.0, y, 0.4) for y in np.arange(0.0, 4.5, 0.6)]
    return ot.Problem(start=(2, 2, 0, 0), goal=(8, 2, 0, 0), tf=tf, obstacles=circles, bounds=(0, 0, 10, 6),
                      vmax=1.0, amax=1.0, degree=6, segments="auto")


def test_a_wall_of_circles_is_proven_by_the_route_and_solved_in_pieces_with_time_enough():
    proof = ot.solve(wall_of_circles(7.0))
    assert proof.status == ot.Status.infeasible
    least = [h.value for h in proof.hints if h.code == ot.HintCode.shortest_path_exceeds_vmax_tf]
    assert least and least[0] > 7.0
    problem = wall_of_circles(2.0 * least[0])
    result = ot.solve(problem)
    assert result.status == ot.Status.solved and result.trajectory.piece_count >= 2
    assert joins(result.trajectory) <= 1e-9


def test_one_segment_is_the_single_polynomial():
    for number in (1, 2):
        problem = ot.paper_scenario(number).problem
        plain = ot.solve(problem)
        problem.segments = 1
        one = ot.solve(problem)
        assert one.cost == plain.cost and one.trajectory.piece_count == 1
        np.testing.assert_array_equal(one.x_coeffs, plain.x_coeffs)


@pytest.fixture(scope="module")
def route():
    problem, _ = corridors(0)
    problem.degree, problem.segments = 6, "auto"
    return problem, ot.solve(problem)


def test_a_route_pickles_compares_and_names_its_pieces(route):
    _, result = route
    trajectory = result.trajectory
    again = pickle.loads(pickle.dumps(result))
    assert again.trajectory == trajectory and hash(again.trajectory) == hash(trajectory)
    assert again.cost == result.cost
    rebuilt = ot.Trajectory.from_pieces(list(trajectory.pieces))
    assert rebuilt == trajectory
    assert f"pieces={trajectory.piece_count}" in repr(trajectory)
    with pytest.raises(ot.InvalidInput, match="x_coeffs"):
        _ = trajectory.x_coeffs
    with pytest.raises(ot.InvalidInput, match="pieces"):
        ot.Trajectory.from_pieces([])
    with pytest.raises(TypeError, match="pieces"):
        ot.Trajectory.from_pieces(3)


def test_a_route_writes_to_json_and_scenario_files(route, tmp_path):
    problem, result = route
    data = json.loads(ot.result_to_json(result))
    assert len(data["pieces"]) == result.trajectory.piece_count
    assert len(data["knots"]) == len(data["pieces"]) + 1
    assert "x_coeffs" not in data
    path = tmp_path / "route.json"
    ot.save_scenario(path, problem)
    loaded, _, _ = ot.load_scenario(path)
    assert loaded.segments == "auto" and loaded == problem
    # A robot following the route, as an obstacle of another problem, is written piece by piece.
    other = pickle.loads(pickle.dumps(problem))
    other.obstacles = [ot.Obstacle.following(result.trajectory, 0.3)]
    ot.save_scenario(path, other)
    loaded, _, _ = ot.load_scenario(path)
    read = loaded.obstacles[0].path  # through monomial coefficients: equal to rounding
    assert read.piece_count == result.trajectory.piece_count
    np.testing.assert_allclose(read.knots, result.trajectory.knots, rtol=1e-14)
    t = np.linspace(0.0, read.duration, 101)
    np.testing.assert_allclose(read.position(t), result.trajectory.position(t), rtol=0, atol=1e-9)


def test_segments_is_checked_by_name():
    problem = ot.paper_scenario(1).problem
    for bad in (-1, 257, "many", 2.5):
        with pytest.raises((ot.InvalidInput, TypeError), match="segments"):
            problem.segments = bad
            problem.validate()
    problem.segments = 2  # degree 4: a join's three conditions leave nothing free
    with pytest.raises(ot.InvalidInput, match="degree: must be at least 5 for a route"):
        ot.solve(problem)


def test_a_robot_following_a_route_is_an_obstacle_along_each_piece(route):
    problem, result = route
    trajectory = result.trajectory
    other = ot.Obstacle.following(trajectory, 0.3)
    assert other.path == trajectory and other.path.piece_count == trajectory.piece_count
    # The route against a robot on itself: distance 0 throughout, so the margin is -(0.3 + r0)^2.
    problem = pickle.loads(pickle.dumps(problem))  # the fixture stays as it was
    problem.obstacles = [other]
    (margin,) = [c for c in ot.certify(problem, trajectory) if c.name.startswith("obstacle")]
    assert margin.margin == pytest.approx(-((0.3 + problem.robot_radius) ** 2), rel=1e-9)


def test_the_minimum_time_of_a_route_is_certified_and_no_shorter_than_its_way_at_vmax():
    problem, _ = warehouse(3)
    problem.degree, problem.segments = 6, "auto"
    shortest = ot.minimum_time(problem, options=ot.Options(max_time=20.0))
    assert shortest.result.status == ot.Status.solved and shortest.result.trajectory.piece_count >= 2
    assert shortest.tf < problem.tf
    faster = pickle.loads(pickle.dumps(problem))
    faster.tf = shortest.tf
    assert ot.certify(faster, shortest.result.trajectory).feasible()
    # The start-goal distance at vmax: a bound every trajectory obeys.
    assert shortest.tf >= np.hypot(*np.subtract(problem.goal[:2], problem.start[:2])) / problem.vmax
