"""Replanning: Trajectory.tail and .state against direct evaluation, Planner's warm plans against cold
solves of the same problems, a loop over a moving scene whose every executed piece is certified, and
last_success through a failing step; the Planner's interface and its misuse."""

import math
import pickle

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense, derivative, passing_sides, problem_like

PERIOD = 0.02
# What is tested is which plans come, not that they come within the default 50 ms a loaded machine
# can exceed.
UNHURRIED = ot.Options(diagnose=False, max_time=10.0)


def random_trajectory(rng):
    degree = int(rng.integers(4, 16))
    tf = float(rng.uniform(0.2, 20.0))
    # Coefficients scaled so that every power contributes over [0, tf].
    x, y = (rng.normal(size=degree + 1) / tf ** np.arange(degree + 1) for _ in range(2))
    return ot.Trajectory(x, y, tf)


@pytest.mark.parametrize("seed", range(40))
def test_tail_agrees_with_direct_evaluation(seed):
    rng = np.random.default_rng(seed)
    whole = random_trajectory(rng)
    tf = whole.duration
    for t0 in [0.0, float(rng.uniform(0.0, tf)), 0.999 * tf]:
        tail = whole.tail(t0)
        assert tail.degree == whole.degree
        assert tail.duration == pytest.approx(tf - t0, rel=1e-12)
        state = whole.state(t0)
        np.testing.assert_allclose(tail.state(0.0), state, rtol=1e-9, atol=1e-9 * np.abs(state).max())
        t = np.linspace(0.0, tf - t0, 31)
        for k in range(4):
            expected = np.column_stack([derivative(whole.x_coeffs, t0 + t, k), derivative(whole.y_coeffs, t0 + t, k)])
            size = np.abs(expected).max()
            np.testing.assert_allclose(tail.derivative(t, k), expected, rtol=0, atol=1e-9 * size)


def test_state_is_position_and_velocity():
    trajectory = random_trajectory(np.random.default_rng(3))
    for t in [0.0, 0.3 * trajectory.duration, trajectory.duration, 2 * trajectory.duration]:
        np.testing.assert_array_equal(trajectory.state(t), np.concatenate([trajectory.position(t), trajectory.velocity(t)]))


@pytest.mark.parametrize("t0", [-1e-3, 1.0, 2.0, math.nan, math.inf])
def test_tail_outside_the_trajectory_names_t0(t0):
    trajectory = ot.Trajectory([0, 1, 0, 0, 0], [0, 0, 0, 0, 0], 1.0)
    with pytest.raises(ot.InvalidInput) as error:
        trajectory.tail(t0)
    assert error.value.field == "t0"


# ---------------------------------------------------------------------------------------------------
# A moving scene: three robots crossing the route; the robot replans every 20 ms from its last plan.

OTHERS = [(2.0, -1.0, 0.1, 0.6), (3.5, 3.5, -0.2, -0.7), (5.0, -0.5, -0.3, 0.5)]


def scene(state, acceleration, t, tf=6.0, degree=7, others=OTHERS):
    obstacles = [ot.Obstacle(x + vx * t, y + vy * t, 0.2, vx, vy) for x, y, vx, vy in others]
    return ot.Problem(start=state, goal=[6.0, 2.0, 0.0, 0.0], tf=tf - t, degree=degree, vmax=2.0, amax=2.5,
                      obstacles=obstacles, robot_radius=0.15, Q=np.diag([0.0, 0.0, 1.0, 1.0]),
                      start_acceleration=acceleration)


def piece(p, result, dt):
    """The plan's first dt seconds as a problem and trajectory of their own, to certify."""
    cut = ot.Trajectory(result.trajectory.x_coeffs, result.trajectory.y_coeffs, dt)
    return ot.Problem(start=cut.state(0.0), goal=cut.state(dt), tf=dt, degree=p.degree, vmax=p.vmax, amax=p.amax,
                      obstacles=p.obstacles, robot_radius=p.robot_radius), cut


def same(a, b):
    """Two results of the same plan: equal coefficients and cost."""
    return (a.cost == b.cost and np.array_equal(a.x_coeffs, b.x_coeffs) and np.array_equal(a.y_coeffs, b.y_coeffs))


def run(planner, steps, degree=7):
    """The loop: (problem, warm result) per step; the robot follows each plan for one period."""
    state, acceleration, out = np.zeros(4), np.zeros(2), []
    for step in range(steps):
        p = scene(state, acceleration, step * PERIOD, degree=degree)
        result = planner.plan(p, None if step == 0 else PERIOD)
        if result.success:  # last_success is the result just returned
            assert same(planner.last_success, result)
        out.append((p, result))
        plan = planner.last_success.trajectory
        state, acceleration = plan.state(planner.age + PERIOD), plan.acceleration(planner.age + PERIOD)
    return out


@pytest.mark.parametrize("degree", [6, 8])
def test_warm_plans_equal_cold_solves(degree):
    # Where the warm plan and the cold solve pass the others on the same sides they are the same local
    # optimum: the same cost and path. Where a cold solve lands in another class, the warm plans keep
    # to theirs: the robot does not flip between ways round while the scene goes as predicted.
    planner, compared, classes = ot.Planner(UNHURRIED), 0, set()
    for p, warm in run(planner, 40, degree):
        cold = ot.solve(p, options=UNHURRIED)
        assert warm.status == ot.Status.solved and cold.status == ot.Status.solved
        classes.add(tuple(passing_sides(p, warm.x_coeffs, warm.y_coeffs)))
        if passing_sides(p, warm.x_coeffs, warm.y_coeffs) != passing_sides(p, cold.x_coeffs, cold.y_coeffs):
            continue
        compared += 1
        assert warm.cost == pytest.approx(cold.cost, rel=1e-6)
        t = np.linspace(0.0, p.tf, 101)
        np.testing.assert_allclose(warm.trajectory.position(t), cold.trajectory.position(t), atol=1e-5)
    assert len(classes) == 1 and compared >= 20


def test_every_executed_piece_is_certified():
    planner = ot.Planner(UNHURRIED)
    results = run(planner, 60)
    by_sqp = 0
    for k, (p, result) in enumerate(results):
        assert result.success and result.certificate.feasible()
        if k % 10 == 0:  # the certificate of a warm plan, against an independent dense evaluation
            assert_certificate_matches_dense(p, result.x_coeffs, result.y_coeffs, result.certificate)
        piece_problem, cut = piece(p, result, PERIOD)
        certificate = ot.certify(piece_problem, cut)
        assert certificate.feasible(), certificate.worst()
        by_sqp += result.message.startswith("SQP")
    # The warm start is what serves the loop: most replans converge in its few Newton steps.
    assert by_sqp >= 50


def test_start_acceleration_is_filled_in_from_the_last_plan():
    planner = ot.Planner(UNHURRIED)
    first = planner.plan(scene(np.zeros(4), None, 0.0))
    state = first.trajectory.state(PERIOD)
    second = planner.plan(scene(state, None, PERIOD), PERIOD)
    assert second.success
    np.testing.assert_allclose(second.trajectory.acceleration(0.0), first.trajectory.acceleration(PERIOD), atol=1e-9)


def test_the_plan_followed_survives_a_step_where_nothing_certifies():
    planner = ot.Planner(UNHURRIED)
    (_, first), = run(planner, 1)
    assert same(planner.last_success, first) and same(planner.following, first)
    # An obstacle on the robot itself: the goal, a slipped arrival and a stop from this start are all
    # proven infeasible, twice in a row; nothing tried keeps more clearance than the plan followed.
    for k in (1, 2):
        state = first.trajectory.state(k * PERIOD)
        engulfed = problem_like(scene(state, None, PERIOD), obstacles=[ot.Obstacle(state[0], state[1], 0.3)])
        failed = planner.plan(engulfed, PERIOD)
        assert failed.status == ot.Status.infeasible and failed.rung == "last_success"
        assert same(planner.last_success, first) and same(planner.following, first)
        assert planner.age == pytest.approx(k * PERIOD, abs=1e-15)
    # The next plan starts from the plan followed advanced by all three periods.
    t = 3 * PERIOD
    p = scene(first.trajectory.state(t), first.trajectory.acceleration(t), t)
    again = planner.plan(p, PERIOD)
    assert again.success and again.rung == "goal" and planner.age == 0.0
    cold = ot.solve(p, options=UNHURRIED)
    assert again.cost == pytest.approx(cold.cost, rel=1e-6)


def stopped(planner):
    """A first plan, then a step whose goal is inside an obstacle at the arrival, at every tf, from
    which a stop from the same start certifies: (the blocked problem, the stop)."""
    (_, first), = run(planner, 1)
    blocked = problem_like(scene(first.trajectory.state(PERIOD), None, PERIOD), obstacles=[ot.Obstacle(6.0, 2.0, 0.3)])
    return blocked, planner.plan(blocked, PERIOD)


def test_a_failing_goal_falls_back_to_a_certified_stop():
    planner = ot.Planner(UNHURRIED)
    blocked, stop = stopped(planner)
    assert stop.success and stop.rung == "stop"
    assert same(planner.following, stop) and same(planner.last_success, stop) and planner.age == 0.0
    stopping = ot.Planner.stop_problem(blocked)
    assert stopping.free_goal_position and stopping.tf <= blocked.tf
    assert_certificate_matches_dense(stopping, stop.x_coeffs, stop.y_coeffs, stop.certificate, samples=20_001)
    end = stop.trajectory.state(stop.trajectory.duration)
    assert np.hypot(*end[2:]) <= 1e-9 * stopping.vmax  # at rest where it ends
    assert not np.allclose(end[:2], blocked.goal[:2])  # not at the goal: the end is the plan's


def test_a_stop_followed_past_its_end_is_held_where_it_ends():
    planner = ot.Planner(UNHURRIED)
    blocked, stop = stopped(planner)
    assert stop.rung == "stop"
    # A period past the stop's end the robot rests where it ended; an obstacle there fails every rung
    # (each proven infeasible) and the plan followed is that rest, not a tail past the stop's end.
    duration = stop.trajectory.duration
    end = stop.trajectory.state(duration)
    engulfed = problem_like(blocked, start=end, start_acceleration=None, obstacles=[ot.Obstacle(end[0], end[1], 0.3)])
    failed = planner.plan(engulfed, duration + PERIOD)
    assert failed.status == ot.Status.infeasible and failed.rung in ("last_success", "evasive")
    assert planner.age == pytest.approx(duration + PERIOD) or failed.rung == "evasive"


def replan_beside(**growing):
    """A first plan, then a replan with one obstacle of radius 0.2 m growing as given, 5 cm beside
    the robot (radius 0.15 m) to the left of its line of motion: (that problem, the replan)."""
    planner = ot.Planner(UNHURRIED)
    (_, first), = run(planner, 1)
    state = first.trajectory.state(PERIOD)
    v = np.asarray(state[2:])
    x, y = np.asarray(state[:2]) + 0.4 * np.array([-v[1], v[0]]) / np.hypot(*v)
    grown = problem_like(scene(state, None, PERIOD), obstacles=[ot.Obstacle(x, y, 0.2, **growing)])
    result = planner.plan(grown, PERIOD)
    if result.success:
        assert same(planner.following, result)
    return grown, result


def test_where_a_shapes_growth_leaves_no_plan_the_goal_keeps_out_of_where_it_is_predicted():
    # Growing by 0.5 m within 0.05 s, 5 cm beside the robot: no plan keeps out of all of it.
    grown, result = replan_beside(growth=10.0, growth_until=0.05)
    assert result.success and result.rung == "nominal_goal"
    nominal = problem_like(grown, obstacles=[ot.Obstacle(o.x, o.y, o.radius) for o in grown.obstacles])
    assert_certificate_matches_dense(nominal, result.x_coeffs, result.y_coeffs, result.certificate, samples=20_001)
    assert not ot.certify(grown, result.trajectory).feasible()  # the growth is entered
    end = result.trajectory.state(result.trajectory.duration)
    np.testing.assert_allclose(end, grown.goal, atol=1e-9)


def test_a_growth_a_plan_keeps_out_of_is_kept_out_of():
    grown, result = replan_beside(growth=0.2, growth_until=0.5)
    assert result.success and result.rung == "goal"
    assert_certificate_matches_dense(grown, result.x_coeffs, result.y_coeffs, result.certificate, samples=20_001)


def test_receding_horizon():
    # tf constant: the goal recedes in time; every plan certified.
    planner = ot.Planner(UNHURRIED)
    state, acceleration = np.zeros(4), np.zeros(2)
    for step in range(20):
        p = scene(state, acceleration, step * PERIOD, tf=6.0 + step * PERIOD)
        result = planner.plan(p, None if step == 0 else PERIOD)
        assert result.success and p.tf == pytest.approx(6.0)
        state, acceleration = result.trajectory.state(PERIOD), result.trajectory.acceleration(PERIOD)


# ---------------------------------------------------------------------------------------------------
# Interface


def test_options_positional_or_keyword_and_defaults():
    options = ot.Options(max_time=0.01, diagnose=False)
    assert ot.Planner(options).options == options
    assert ot.Planner(options=options).options == options
    assert ot.Planner().options == ot.Planner.default_options()
    assert ot.Planner.default_options().max_time == 0.05 and not ot.Planner.default_options().diagnose
    planner = ot.Planner()
    planner.options = options
    assert planner.options == options


def test_reset_forgets_the_last_plan():
    planner = ot.Planner()
    run(planner, 2)
    assert planner.last_success is not None
    planner.reset()
    assert planner.last_success is None and planner.age == 0.0


@pytest.mark.parametrize("elapsed", [-0.01, math.nan, math.inf])
def test_bad_elapsed_names_the_field(elapsed):
    planner = ot.Planner()
    with pytest.raises(ot.InvalidInput) as error:
        planner.plan(scene(np.zeros(4), None, 0.0), elapsed)
    assert error.value.field == "elapsed"


@pytest.mark.parametrize(("call", "field"), [
    (lambda: ot.Planner(3), "options"),
    (lambda: ot.Planner(options="fast"), "options"),
    (lambda: ot.Planner(ot.Options(), 2), "Planner"),
    (lambda: ot.Planner().plan("problem"), "problem"),
    (lambda: ot.Planner().plan(scene(np.zeros(4), None, 0.0), "soon"), "elapsed"),
    (lambda: ot.Planner().plan(problem=None), "problem"),
    (lambda: ot.Planner().plan(scene(np.zeros(4), None, 0.0), elapsed=0.1, when=1), "when"),
])
def test_misuse_names_the_argument(call, field):
    with pytest.raises((TypeError, ValueError)) as error:
        call()
    assert str(error.value).startswith(field) or getattr(error.value, "field", None) == field


def test_solve_takes_a_trajectory_or_a_result_as_guess():
    p = scene(np.zeros(4), np.zeros(2), 0.0)
    result = ot.solve(p)
    for guess in (result, result.trajectory):
        again = ot.solve(p, initial_guess=guess)
        assert again.success and again.cost == pytest.approx(result.cost, rel=1e-9)


def test_results_pickle_but_planners_are_local():
    planner = ot.Planner()
    (_, result), = run(planner, 1)
    assert same(pickle.loads(pickle.dumps(planner.last_success)), result)
    with pytest.raises(TypeError):
        pickle.dumps(planner)


def test_a_replan_is_never_proven_infeasible_by_the_start_acceleration_it_filled_in():
    # The Planner fills the start acceleration in from its last plan; a limit lowered below it made
    # the filled-in problem provably infeasible, but the problem as given (acceleration free) solves.
    planner = ot.Planner(ot.Options(max_time=1.0))
    first = planner.plan(ot.Problem(start=(0, 0, 0, 0), goal=(2, 0, 0, 0), tf=3.0, degree=6, vmax=3.0, amax=3.0))
    assert first.success
    acceleration = first.trajectory.acceleration(0.1)
    given = ot.Problem(start=first.trajectory.state(0.1), goal=(2, 0, 0, 0), tf=6.0, degree=6, vmax=3.0,
                       amax=0.8 * np.hypot(*acceleration))
    assert ot.solve(given).success
    replan = planner.plan(given, elapsed=0.1)
    assert replan.status == ot.Status.solved, [h.message for h in replan.hints]
    assert ot.certify(given, replan.trajectory).feasible()


def test_a_robot_out_of_the_bounds_plans_back():
    # An evasive move can leave the field: from there solve() proves every plan infeasible (the start
    # out of bounds), while the Planner widens the bounds to hold the start and its braking room and
    # plans back to the goal (the widened field's, which the cost may use a while: back within the
    # given field in the last quarter).
    field = (0.0, 0.0, 9.0, 6.0)
    out = ot.Problem(start=[-0.3, 3.0, -1.0, 0.5], goal=[8.0, 3.0, 0.0, 0.0], tf=8.0, degree=6, vmax=3.0, amax=3.0,
                     bounds=field, robot_radius=0.18)
    assert ot.solve(out).status == ot.Status.infeasible
    result = ot.Planner(UNHURRIED).plan(out)
    assert result.success and result.rung == "goal"
    traj = result.trajectory
    np.testing.assert_allclose(traj.state(traj.duration), out.goal, atol=1e-9)
    failing = {c.kind for c in ot.certify(out, traj) if c.relative_margin < -1e-9}
    assert failing == {ot.ConstraintKind.bound}  # the given field's, near the start alone
    t = np.linspace(0.75 * traj.duration, traj.duration, 201)
    x, y = np.array([traj.position(s) for s in t]).T
    assert x.min() >= 0.18 - 1e-9 and y.min() >= 0.18 - 1e-9


@pytest.mark.parametrize("seed", range(6))
def test_an_evasive_move_stays_within_the_robots_limits(seed):
    # A robot that cannot escape a robot driving into it, its replan's budget too short for most of
    # the ladder: whatever it returns, the move it follows keeps |v| <= vmax and |a| <= amax (checked
    # densely), so the next plan is not proven infeasible by a start over a limit.
    rng = np.random.default_rng(seed)
    planner = ot.Planner(UNHURRIED)
    calm = ot.Problem(start=[1.0, 1.0, 0.0, 0.0], goal=[6.0, 1.0, 0.0, 0.0], tf=5.0, degree=6, vmax=2.0, amax=2.0,
                      robot_radius=0.15)
    assert planner.plan(calm).success
    planner.options = ot.Options(diagnose=False, max_time=0.002)  # too short for most of the ladder's solves
    state = planner.following.trajectory.state(0.1)
    speed = rng.uniform(2.0, 4.0)
    ahead = state[:2] + np.array([0.55 + rng.uniform(0.0, 0.1), rng.uniform(-0.1, 0.1)])
    chaser = ot.Obstacle(ahead[0], ahead[1], 0.3, -speed, 0.0)
    result = planner.plan(problem_like(calm, start=state, obstacles=[chaser]), 0.1)
    traj = planner.following.trajectory
    t = np.linspace(0.0, min(traj.duration, 1.0), 2001)
    assert max(np.hypot(*traj.velocity(s)) for s in t) <= calm.vmax * (1 + 1e-9)
    assert max(np.hypot(*traj.acceleration(s)) for s in t) <= calm.amax * (1 + 1e-9), result.rung
