"""A free goal position (Problem.free_goal_position): the end point is the plan's to choose, its
velocity (and acceleration) imposed, every constraint holding there as along the way; certified
exactly, seeded random cases checked by a dense independent evaluation; misuse named."""

import os

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense, derivative, problem_like

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))


def stopping(rng):
    """A robot moving at 0.3-1.2 m/s that must stop within 1.5-3 s among 2-6 moving circles, some of
    them crossing where it would coast to, in a field's bounds."""
    speed, heading = rng.uniform(0.3, 1.2), rng.uniform(0.0, 2.0 * np.pi)
    velocity = speed * np.array([np.cos(heading), np.sin(heading)])
    tf = rng.uniform(1.5, 3.0)
    obstacles = []
    while len(obstacles) < rng.integers(2, 7):
        t = rng.uniform(0.3, 1.0) * tf
        point = velocity * t * rng.uniform(0.3, 0.9) + rng.normal(0.0, 0.2, 2)
        v = rng.uniform(-0.6, 0.6, 2)
        centre = point - v * t
        radius = rng.uniform(0.05, 0.2)
        if np.hypot(*centre) > radius + 0.15:  # clear of the robot at the start
            obstacles.append(ot.Obstacle(*centre, radius, *v))
    return ot.Problem(start=(0.0, 0.0, *velocity), goal=(0.0, 0.0, 0.0, 0.0), tf=tf, degree=7,
                      goal_acceleration=(0.0, 0.0), free_goal_position=True, obstacles=obstacles,
                      vmax=1.5, amax=3.0, bounds=(-3.0, -3.0, 3.0, 3.0), robot_radius=0.1,
                      Q=np.diag([0.0, 0.0, 1.0, 1.0]))


@pytest.mark.parametrize("k", range(CASES))
def test_a_free_end_is_certified_at_rest_and_clear_of_every_shape(k):
    problem = stopping(np.random.default_rng([k, 26]))
    r = ot.solve(problem)
    assert r.status != "infeasible", [h.message for h in r.hints]
    if not r.success:
        return
    x, y, tf = r.x_coeffs, r.y_coeffs, problem.tf
    # The imposed end: at rest, zero acceleration; the start as given.
    for k_ in (1, 2):
        assert np.hypot(derivative(x, tf, k_), derivative(y, tf, k_)) <= 1e-9 * (problem.vmax + problem.amax)
    np.testing.assert_allclose([derivative(x, 0.0), derivative(y, 0.0), derivative(x, 0.0, 1), derivative(y, 0.0, 1)],
                               problem.start, atol=1e-9)
    # Every shape, the bounds and the limits, the end point included, on a dense grid.
    assert_certificate_matches_dense(problem, x, y, r.certificate, samples=20_001)
    assert all(c.relative_margin >= -ot.feasibility_tolerance for c in r.certificate)


def test_most_stops_certify():
    # A floor, no time limit: of 100 seeded cases 96 certified where measured.
    solved = sum(ot.solve(stopping(np.random.default_rng([k, 26]))).success for k in range(CASES))
    assert solved >= 0.85 * CASES


def test_the_end_point_keeps_clear_of_a_shape_where_the_robot_would_stop():
    # Coasting from 1 m/s to rest the robot stops about 0.75 m on: a circle there, at rest, makes the
    # plan stop before it or pass it, never end inside.
    free = ot.Problem(start=(0, 0, 1.0, 0), goal=(0, 0, 0, 0), tf=1.5, free_goal_position=True, degree=6,
                      Q=np.diag([0.0, 0.0, 1.0, 1.0]))
    coasting = ot.solve(free)
    assert coasting.success
    end = coasting.trajectory.position(free.tf)
    blocked = problem_like(free, obstacles=[(end[0], end[1], 0.2)])
    r = ot.solve(blocked)
    assert r.success
    assert np.hypot(*(r.trajectory.position(blocked.tf) - end)) >= 0.2 - 1e-9
    # No proof is made of the goal's position: a shape on it does not make the problem infeasible.
    on_goal = problem_like(free, obstacles=[(0.0, 0.0, 0.5)], start=(1.0, 0.0, 1.0, 0.0))
    assert ot.solve(on_goal).success


def test_the_goal_velocity_is_still_imposed_and_the_position_is_not():
    p = ot.Problem(start=(0, 0, 0, 0), goal=(5.0, 5.0, 0.2, -0.1), tf=2.0, free_goal_position=True, degree=5)
    r = ot.solve(p)
    assert r.success and r.certificate.boundary_error <= 1e-9
    np.testing.assert_allclose(r.trajectory.velocity(2.0), (0.2, -0.1), atol=1e-9)
    assert np.hypot(*(r.trajectory.position(2.0) - (5.0, 5.0))) > 1.0  # the cost keeps it near the start


def test_misuse_is_named():
    with pytest.raises(ot.InvalidInput) as e:
        ot.Problem(goal=(1, 1), tf=3.0, degree=6, segments=2, free_goal_position=True)
    assert e.value.field == "free_goal_position" and "segments" in str(e.value)
    with pytest.raises(ot.InvalidInput) as e:
        ot.minimum_time(ot.Problem(goal=(1, 1), tf=3.0, vmax=1.0, free_goal_position=True))
    assert e.value.field == "free_goal_position"
    with pytest.raises(TypeError):
        ot.Problem(goal=(1, 1), tf=3.0, free_goal_position="yes")
