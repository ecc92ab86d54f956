"""The heading theta(t) (Problem.heading): planned with the path, its rate and acceleration limits and
the wheels' rim speed |v| + rho |omega| <= s certified exactly, every success checked again on a dense
grid independently of the certificate; problems without a heading unchanged.

Environment: OMNITRAJ_CASES (default 20) cases per family."""

import math
import os
import pickle
import re

import numpy as np
import omnitraj as ot
import pytest
from conftest import problem_like
from generators import planted_heading_problem

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))
DENSE = 20_001
TOLERANCE = 1e-9  # relative, as the certificate's feasibility_tolerance


def assert_heading_dense_feasible(problem, trajectory):
    """theta's boundary conditions and every limit of the heading, on a dense grid of [0, tf]."""
    h, tf = problem.heading, trajectory.duration
    t = np.linspace(0.0, tf, DENSE)
    theta, omega, alpha = trajectory.heading(t), trajectory.heading_rate(t), trajectory.heading_acceleration(t)
    assert theta[0] == pytest.approx(h.start, abs=1e-7)
    turned = theta[-1] - h.start
    assert abs(turned - 2 * math.pi * h.winding) <= math.pi + 1e-7  # the shorter turn
    assert math.remainder(theta[-1] - h.goal, 2 * math.pi) == pytest.approx(0.0, abs=1e-7)
    assert omega[0] == pytest.approx(h.start_rate, abs=1e-7) and omega[-1] == pytest.approx(h.goal_rate, abs=1e-7)
    if math.isfinite(h.omega_max):
        assert np.abs(omega).max() <= h.omega_max * (1 + TOLERANCE)
    if math.isfinite(h.alpha_max):
        assert np.abs(alpha).max() <= h.alpha_max * (1 + TOLERANCE)
    if math.isfinite(h.wheel_speed_max):
        rim = np.hypot(*trajectory.velocity(t).T) + h.base_radius * np.abs(omega)
        assert rim.max() <= h.wheel_speed_max * (1 + TOLERANCE)


@pytest.mark.parametrize("degree", [6, 8])
def test_planted_headings_certify_and_hold_on_a_dense_grid(degree):
    solved = 0
    for seed in range(CASES):
        problem, planted = planted_heading_problem(seed, degree=degree)
        assert_heading_dense_feasible(problem, planted)  # the generator's promise, checked apart
        result = ot.solve(problem, options=ot.Options(max_time=1.0))
        assert result.status != ot.Status.infeasible, [hint.message for hint in result.hints]
        if result.success:
            solved += 1
            assert_heading_dense_feasible(problem, result.trajectory)
            assert ot.certify(problem, result.trajectory).feasible()
    assert solved >= 0.95 * CASES


def tight(seed):
    """A planted problem whose heading and wheel limits are cut to 0.7-0.98 of the peaks of its own
    unlimited plan, so they bind (or make it infeasible: no promise either way)."""
    problem, _ = planted_heading_problem(seed)
    rng = np.random.default_rng([seed, 31])
    h = problem.heading
    free = problem_like(problem, heading=ot.Heading(h.start, h.goal, start_rate=h.start_rate, goal_rate=h.goal_rate,
                                                     base_radius=h.base_radius))
    plan = ot.solve(free).trajectory
    t = np.linspace(0.0, plan.duration, DENSE)
    omega = np.abs(plan.heading_rate(t))
    rim = np.hypot(*plan.velocity(t).T) + h.base_radius * omega
    cut = rng.uniform(0.7, 0.98, 3)
    problem.heading = ot.Heading(h.start, h.goal, start_rate=h.start_rate, goal_rate=h.goal_rate,
                                 omega_max=max(cut[0] * omega.max(), 1.01 * max(abs(h.start_rate), abs(h.goal_rate))),
                                 alpha_max=cut[1] * np.abs(plan.heading_acceleration(t)).max(),
                                 wheel_speed_max=cut[2] * rim.max(), base_radius=h.base_radius)
    return problem


@pytest.mark.parametrize("seed", range(CASES))
def test_with_binding_limits_every_success_holds_and_infeasible_carries_a_proof(seed):
    problem = tight(seed)
    result = ot.solve(problem, options=ot.Options(max_time=1.0))
    if result.success:
        assert_heading_dense_feasible(problem, result.trajectory)
    else:
        assert not result.certificate.feasible()
        if result.status == ot.Status.infeasible:
            assert any(hint.code in {ot.HintCode.distance_exceeds_vmax_tf, ot.HintCode.rest_to_rest_exceeds_amax,
                                     ot.HintCode.motion_exceeds_limits, ot.HintCode.endpoint_speed_exceeds_vmax}
                       for hint in result.hints), [hint.message for hint in result.hints]


def test_a_heading_without_wheels_leaves_the_paper_path_as_it_was():
    # Without a wheel limit the heading does not touch the path: the same coefficients to the last bit.
    plain = ot.paper_scenario(1).problem
    turning = ot.paper_scenario(1).problem
    turning.heading = ot.Heading(0.0, 3.0, omega_max=2.0, alpha_max=4.0)
    a, b = ot.solve(plain), ot.solve(turning)
    assert a.cost == 2.06631951888365 and b.success
    assert np.array_equal(a.trajectory.x_coeffs, b.trajectory.x_coeffs)
    assert np.array_equal(a.trajectory.y_coeffs, b.trajectory.y_coeffs)
    assert a.trajectory.heading_trajectory is None and b.trajectory.heading(3.0) == pytest.approx(3.0)


def test_the_goal_angle_is_reached_by_the_shorter_turn_or_the_winding_asked():
    problem = ot.paper_scenario(1).problem
    for goal, winding, turned in [(3.0, 0, 3.0), (-3.0, 0, -3.0), (3.0 - 2 * math.pi, 0, 3.0), (0.5, 1, 0.5 + 2 * math.pi)]:
        problem.heading = ot.Heading(0.0, goal, winding=winding)
        trajectory = ot.solve(problem).trajectory
        assert trajectory.heading(problem.tf) == pytest.approx(turned)


def test_a_heading_pickles_and_goes_through_a_scenario_file():
    problem, planted = planted_heading_problem(3)
    assert pickle.loads(pickle.dumps(planted)) == planted
    assert pickle.loads(pickle.dumps(planted)).heading(1.0) == planted.heading(1.0)
    again = ot.Problem.from_json(problem.to_json())
    assert again.heading == problem.heading
    assert pickle.loads(pickle.dumps(problem)).heading == problem.heading
    assert ot.result_to_dict(ot.solve(problem))["heading_coeffs"][0] == pytest.approx(problem.heading.start)


def test_a_start_rate_the_wheels_cannot_turn_is_proven_infeasible():
    problem = ot.paper_scenario(1).problem
    problem.heading = ot.Heading(0.0, 1.0, start_rate=3.0, wheel_speed_max=1.0, base_radius=0.5)  # rho omega = 1.5 > s
    result = ot.solve(problem)
    assert result.status == ot.Status.infeasible
    assert result.message.startswith("heading: ")
    assert any(hint.code == ot.HintCode.endpoint_speed_exceeds_vmax for hint in result.hints)


@pytest.mark.parametrize("seed", range(CASES))
def test_a_layout_of_wheels_at_a_constant_heading_limits_each_wheel_exactly(seed):
    # Three or four wheels at random angles, the heading held: each wheel's rim speed |d_i . v|
    # within the limit on a dense grid, the certificate's least margin the grid's. Where |v| <= the
    # limit solves (a disc inside every wheel's band), the layout must solve too.
    rng = np.random.default_rng([seed, 37])
    problem = ot.paper_scenario(1).problem
    problem.degree = 6
    theta, count = rng.uniform(-np.pi, np.pi), int(rng.integers(3, 5))
    angles = rng.uniform(0.0, 2 * np.pi) + 2 * np.pi * np.arange(count) / count + rng.normal(scale=0.1, size=count)
    free = ot.solve(problem).trajectory
    limit = rng.uniform(0.8, 0.95) * ot.peak_norm(free, 1)
    disc = ot.paper_scenario(1).problem
    disc.degree, disc.vmax = 6, limit
    problem.heading = ot.Heading(theta, theta, wheel_speed_max=limit, wheel_angles=angles)
    result = ot.solve(problem, options=ot.Options(max_time=1.0))
    if not result.success:
        assert not ot.solve(disc, options=ot.Options(max_time=1.0)).success, result.message
        assert not result.certificate.feasible()
        return
    t = np.linspace(0.0, problem.tf, DENSE)
    directions = np.array([[-np.sin(b + theta), np.cos(b + theta)] for b in angles]).T
    rims = np.abs(result.trajectory.velocity(t) @ directions)
    assert rims.max() <= limit * (1 + TOLERANCE)
    wheels = [c for c in result.certificate if c.kind == ot.ConstraintKind.wheel_speed]
    assert [c.name for c in wheels] == [f"wheel {i}" for i in range(count)]
    assert min(c.relative_margin for c in wheels) == pytest.approx((limit**2 - rims.max() ** 2) / limit**2, abs=1e-7)
    assert result.trajectory.heading_rate(t).max() == pytest.approx(0.0, abs=1e-12)


def test_the_minimum_time_with_a_heading_plans_it_at_every_tf_and_is_no_shorter_than_without():
    plain = ot.paper_scenario(1).problem
    plain.degree = 6
    turning = ot.Problem.from_json(plain.to_json())
    turning.heading = ot.Heading(0.0, 2.0, omega_max=2.0, alpha_max=3.0, wheel_speed_max=1.0, base_radius=0.25)
    fastest = ot.minimum_time(turning)
    assert fastest.result.success and fastest.tf >= ot.minimum_time(plain).tf
    assert fastest.result.trajectory.heading(fastest.tf) == pytest.approx(2.0)
    turning.tf = fastest.tf
    assert_heading_dense_feasible(turning, fastest.result.trajectory)


def test_a_start_whose_rim_speed_is_over_the_limit_is_proven_infeasible():
    problem = ot.paper_scenario(1).problem
    problem.start = (0.0, 0.0, 0.5, 0.0)
    problem.heading = ot.Heading(0.0, 1.0, start_rate=1.6, wheel_speed_max=0.8, base_radius=0.25)  # 0.5 + 0.4 > 0.8
    result = ot.solve(problem)
    assert result.status == ot.Status.infeasible
    proof = next(hint for hint in result.hints if hint.code == ot.HintCode.endpoint_rim_speed_exceeds_limit)
    assert proof.value == pytest.approx(0.9) and "start" in proof.message
    problem.heading = ot.Heading(0.0, 1.0, start_rate=1.2, wheel_speed_max=0.8, base_radius=0.25)  # 0.5 + 0.3 = 0.8: at it
    assert ot.solve(problem).status != ot.Status.infeasible


@pytest.mark.parametrize(
    "fields, field",
    [({"base_radius": -0.1}, "heading.base_radius"), ({"omega_max": 0.0}, "heading.omega_max"),
     ({"alpha_max": -1.0}, "heading.alpha_max"), ({"wheel_speed_max": 0.0}, "heading.wheel_speed_max"),
     ({"acceleration_weight": 0.0}, "heading.acceleration_weight"), ({"start": math.nan}, "heading.start"),
     ({"wheel_angles": [1.0]}, "heading.wheel_angles"), ({"goal": 1.0, "wheel_speed_max": 1.0, "wheel_angles": [1.0]}, "heading.wheel_angles"),
     ({"wheel_speed_max": 1.0, "wheel_angles": [0.0, math.inf]}, r"heading.wheel_angles[1]")])
def test_misuse_of_a_heading_is_named(fields, field):
    problem = ot.paper_scenario(1).problem
    with pytest.raises(ot.InvalidInput, match=re.escape(field)):
        problem.heading = ot.Heading(**fields)
        ot.solve(problem)


def turning(start, tf, theta, omega, goal=2.5):
    """Scenario 1's world at degree 6 from `start` (x, y, vx, vy) with tf left, the heading from
    (theta, omega) to `goal` [rad] within its limits and the wheels'."""
    paper = ot.paper_scenario(1).problem
    return ot.Problem(start=start, goal=paper.goal, tf=tf, degree=6, obstacles=paper.obstacles, vmax=paper.vmax,
                      amax=paper.amax, heading=ot.Heading(theta, goal, start_rate=omega, omega_max=2.0, alpha_max=3.0,
                                                          wheel_speed_max=1.0, base_radius=0.25))


def test_a_replanning_loop_turns_on_from_the_heading_it_follows_and_arrives_facing_the_goal():
    planner = ot.Planner()
    result = planner.plan(turning((0, 0, 0, 0), 3.0, 0.0, 0.0))
    period = 0.1
    for k in range(1, 26):  # a fixed arrival: tf shrinks by the period
        plan, age = planner.following.trajectory, planner.age
        theta, omega = plan.heading(age + period), plan.heading_rate(age + period)
        problem = turning(plan.state(age + period), 3.0 - k * period, theta, omega)
        result = planner.plan(problem, period)
        assert result.success and result.rung == ot.Rung.goal, result.message
        assert result.trajectory.heading(0.0) == pytest.approx(theta, abs=1e-12)
        assert result.trajectory.heading_rate(0.0) == pytest.approx(omega, abs=1e-9)
        assert_heading_dense_feasible(problem, result.trajectory)
        kinds = {c.kind for c in result.certificate}
        assert {ot.ConstraintKind.heading_rate, ot.ConstraintKind.wheel_speed} <= kinds
    assert result.trajectory.heading(result.trajectory.duration) == pytest.approx(2.5)


def test_where_the_goal_fails_the_fallback_carries_a_heading_and_its_certificate():
    # 0.3 s are far too short for the way (proven): a slipped arrival or a stop, each with its heading.
    planner = ot.Planner()
    planner.plan(turning((0, 0, 0, 0), 3.0, 0.0, 0.0))
    plan = planner.following.trajectory
    problem = turning(plan.state(0.5), 0.3, plan.heading(0.5), plan.heading_rate(0.5))
    result = planner.plan(problem, 0.5)
    assert result.rung in (ot.Rung.slipped, ot.Rung.stop) and result.success, (result.rung, result.message)
    assert result.trajectory.heading(0.0) == pytest.approx(plan.heading(0.5), abs=1e-12)
    assert {ot.ConstraintKind.heading_rate, ot.ConstraintKind.wheel_speed} <= {c.kind for c in result.certificate}
    assert result.certificate.feasible()


def test_a_turn_the_time_left_cannot_make_falls_back_to_a_stop_that_holds_the_heading():
    planner = ot.Planner()
    problem = turning((0, 0, 0, 0), 0.5, 0.0, 0.0, goal=math.pi)
    problem.heading = ot.Heading(0.0, math.pi, omega_max=1.0)  # pi rad in 0.5 s (or 1.5 s, slipped) at 1 rad/s: no
    result = planner.plan(problem)
    assert result.rung == ot.Rung.stop and result.success, (result.rung, result.message)
    assert result.trajectory.heading(result.trajectory.duration) == pytest.approx(0.0, abs=1e-12)


def test_what_does_not_plan_a_heading_says_so():
    problem = ot.paper_scenario(1).problem
    problem.heading = ot.Heading(0.0, 1.0)
    problem.degree, problem.segments = 6, 2
    with pytest.raises(ot.InvalidInput, match="heading.*segments"):
        ot.solve(problem)
    problem.segments, problem.degree = 1, 3
    with pytest.raises(ot.InvalidInput, match="degree"):
        ot.solve(problem)
    with pytest.raises(ot.InvalidInput, match="heading"):
        ot.paper_scenario(1).problem and ot.solve(ot.paper_scenario(1).problem).trajectory.heading(0.0)
