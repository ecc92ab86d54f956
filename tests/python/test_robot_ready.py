"""Plans a robot can follow: its own size, smooth ends, statuses that tell the truth, failures
that come back at once in physical units, and degree="auto" that climbs from a failing degree.

The room is a user's first try: 6 m x 4 m, ten chairs, from (0.5, 0.5) moving at 0.5 m/s to
(5.5, 3.5) at rest in 8 s, vmax = 1.2 m/s, amax = 1 m/s^2 (generators.room)."""

import math
import time

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_dense_feasible, dense_margins, derivative, problem_like
from generators import room


def test_robot_radius_grows_every_obstacle_and_the_certificate_judges_the_grown_shape():
    problem = problem_like(room(), degree=6)
    grown = problem_like(problem, robot_radius=0.1)
    r = ot.solve(grown)
    assert r.success
    # The margins are against radius + 0.15, checked by dense sampling of the returned plan.
    assert_dense_feasible(grown, r.x_coeffs, r.y_coeffs)
    for c, o in zip(r.certificate, grown.obstacles):
        assert c.scale == pytest.approx((o.radius + 0.1) ** 2, rel=1e-15)
    # The robot's centre keeps 0.1 m more than the chairs' circles at every sampled time.
    t = np.linspace(0, grown.tf, 20001)
    xy = np.c_[derivative(r.x_coeffs, t), derivative(r.y_coeffs, t)]
    gaps = [np.hypot(*(xy - (o.x, o.y)).T).min() - o.radius for o in grown.obstacles]
    assert min(gaps) >= 0.1 - 1e-9
    # Without the radius the same plan is feasible, with margin to spare; with a bigger one it is not.
    assert ot.certify(problem, r.trajectory).feasible()
    assert not ot.certify(problem_like(problem, robot_radius=0.5), r.trajectory).feasible()


@pytest.mark.parametrize("which", ["start", "goal", "both"])
def test_boundary_accelerations_are_met_exactly(which):
    given = {"start": (0.1, 0.1), "goal": (0.0, 0.0)}
    fields = {f"{end}_acceleration": given[end] for end in given if which in (end, "both")}
    problem = problem_like(room(), degree=8, **fields)
    r = ot.solve(problem)
    assert r.success and r.certificate.boundary_error < 1e-12
    for end, t in (("start", 0.0), ("goal", problem.tf)):
        if f"{end}_acceleration" in fields:
            np.testing.assert_allclose(r.trajectory.acceleration(t), given[end], atol=1e-9)
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)


def test_free_end_acceleration_steps_and_a_given_one_does_not():
    # At rest at the goal, a free acceleration is what the optimum leaves there: the command steps
    # to zero at arrival. Asking for zero makes the plan end smoothly.
    free = ot.solve(room())
    smooth = ot.solve(problem_like(room(), degree=5, goal_acceleration=(0.0, 0.0)))
    assert np.linalg.norm(free.trajectory.acceleration(8.0)) > 0.1
    assert smooth.success and np.linalg.norm(smooth.trajectory.acceleration(8.0)) < 1e-9
    np.testing.assert_array_equal(smooth.trajectory.acceleration(8.5), [0.0, 0.0])


@pytest.mark.parametrize(
    "fields, lowest",
    [({"start_acceleration": (0, 0)}, 5), ({"goal_acceleration": (0, 0)}, 5),
     ({"start_acceleration": (0, 0), "goal_acceleration": (1, 0)}, 6)],
    ids=["start", "goal", "both"],
)
def test_a_degree_too_low_for_the_boundary_accelerations_names_the_lowest_that_works(fields, lowest):
    with pytest.raises(ot.InvalidInput, match=rf"^degree: must be at least {lowest} with ") as info:
        ot.Problem(goal=(1, 1), tf=3.0, degree=lowest - 1, **fields)
    assert info.value.field == "degree"
    assert ot.Problem(goal=(1, 1), tf=3.0, degree=lowest, **fields).min_degree == lowest


# Requests that cannot succeed, each for a reason the data prove: infeasible at once, no solve.
PROVEN = [
    pytest.param({"tf": 2.0}, "distance_exceeds_vmax_tf", id="tf-2s"),
    pytest.param({"tf": 5.5}, "motion_exceeds_limits", id="tf-5.5s"),
    pytest.param({"start": (0.5, 0.5, 1.5, 0.0)}, "endpoint_speed_exceeds_vmax", id="start-speed"),
    pytest.param({"start": (0.5, 0.5, 0.5, 0.0), "obstacles": [(0.6, 0.5, 0.3)]}, "start_inside_obstacle", id="start-inside"),
    pytest.param({"goal": (5.5, 3.5), "obstacles": [(5.4, 3.4, 0.3)]}, "goal_inside_obstacle", id="goal-inside"),
    pytest.param({"degree": 5, "goal_acceleration": (0.0, 1.5)}, "endpoint_acceleration_exceeds_amax", id="goal-accel"),
]


@pytest.mark.parametrize("changes, code", PROVEN)
def test_what_the_data_prove_returns_infeasible_at_once_with_the_proof(changes, code):
    r = ot.solve(problem_like(room(), **changes))
    assert r.status == "infeasible" and r.iterations == 0 and r.solve_time < 0.05
    assert code in [h.code for h in r.hints]
    assert all(h.code.is_proof or h.code == "violated_constraint" for h in r.hints)
    assert "raise it or give an initial guess" not in " ".join(h.message for h in r.hints)


def test_a_proof_holds_for_every_degree_and_a_longer_tf_lifts_it():
    # tf = 5.5 s: vmax and amax together cannot carry the robot 6.4 m from 0.5 m/s to rest; no
    # degree changes that, and the tf that the proof's direction leaves possible solves.
    for degree in (4, 8, 16):
        assert ot.solve(problem_like(room(), tf=5.5, degree=degree)).status == "infeasible"
    assert ot.solve(problem_like(room(), tf=8.0)).success


def test_local_infeasibility_without_a_proof_is_no_solution_found():
    # Reachable in 1.2 s (1.15 s suffice from rest to rest with |a| <= 3), not at degree 4.
    r = ot.solve(ot.Problem(goal=(1, 0), tf=1.2, amax=3.0))
    assert r.status == "no_solution_found"
    assert not any(h.code.is_proof for h in r.hints)
    assert "longer_tf_solves" in [h.code for h in r.hints]


def test_violations_are_told_in_physical_units():
    problem = ot.Problem(goal=(1, 0), tf=1.2, amax=3.0, vmax=1.0)
    r = ot.solve(problem, options=ot.Options(diagnose=False, max_iterations=0))
    messages = {str(h.code): h.message for h in ot.solve(problem, options=ot.Options(max_iterations=0)).hints}
    peak = {k: max(math.hypot(derivative(r.x_coeffs, t, k), derivative(r.y_coeffs, t, k))
                   for t in np.linspace(0, 1.2, 2001)) for k in (1, 2)}
    text = messages["violated_constraint"]
    assert text.startswith(("speed ", "acceleration ")) and " exceeds " in text and " at t = " in text
    hints = ot.solve(problem, options=ot.Options(max_iterations=0)).hints
    for h in (h for h in hints if h.code == "violated_constraint"):
        kind, value, unit = h.message.split()[:3]
        assert float(value) == pytest.approx(peak[1 if kind == "speed" else 2], rel=1e-3), h.message
        assert unit == ("m/s" if kind == "speed" else "m/s^2")
    # An obstacle: how deep, in metres. The way round it (1.08 m) is longer than vmax tf, so the
    # problem is proven infeasible at once and the hints are of the guess itself (a guess that does
    # not certify is otherwise followed by solve's other starting points, which clear the obstacle).
    blocked = ot.Problem(goal=(1, 0), tf=3.0, obstacles=[(0.5, 0.0, 0.2)], vmax=0.35)
    straight = ot.Trajectory([0, 0, 1 / 3, -2 / 27], [0, 0, 0, 0], 3.0)  # x = 3 s^2 - 2 s^3, y = 0
    result = ot.solve(blocked, initial_guess=straight)
    assert result.status == "infeasible" and "shortest_path_exceeds_vmax_tf" in [h.code for h in result.hints]
    (hint,) = [h for h in result.hints if h.code == "violated_constraint" and h.message.startswith("the path")]
    assert hint.message.startswith("the path enters obstacle 0 (radius 0.2 m) 0.2 m deep at t = 1.5 s"), hint.message


def test_failures_are_bounded_by_the_diagnosis_budget():
    # A wall across the room with no gap: not provable, the probes (a higher degree, a longer tf)
    # get Options.diagnosis_time and say so when it ends them.
    wall = [(3.0, y, 0.3) for y in np.arange(-0.25, 4.3, 0.5)]
    problem = problem_like(room(), obstacles=wall)
    # Compared in the process's CPU time, which other processes on a loaded machine do not stretch
    # (wall time did: CI's concurrent builds made the same work take half as long again).
    def timed(options):
        begin = time.process_time()
        result = ot.solve(problem, options=options)
        return result, time.process_time() - begin

    for budget in (0.02, 0.2):
        r, seconds = timed(ot.Options(diagnosis_time=budget))
        assert r.status in ("no_solution_found", "max_iterations")
        plain, plain_seconds = timed(ot.Options(diagnose=False))
        assert seconds < plain_seconds + budget + 0.1
        if budget == 0.02:
            assert "diagnosis_time_limit" in [h.code for h in r.hints]


def test_auto_degree_climbs_from_a_failing_degree_and_keeps_the_cheaper_of_warm_and_cold():
    # Degree 4 cannot pass the chairs at amax = 0.4; degree "auto" must climb until one solves and
    # end no worse than a cold solve at the degree it ends on.
    problem = problem_like(room(), amax=0.4, Q=np.diag([0, 0, 1.0, 1.0]))
    assert not ot.solve(problem).success
    auto = ot.solve(problem, degree="auto")
    assert auto.success and auto.trajectory.degree > 4
    cold = ot.solve(problem, degree=auto.trajectory.degree)
    assert not cold.success or auto.cost <= cold.cost * (1 + 1e-9)
    assert_dense_feasible(problem_like(problem, degree=auto.trajectory.degree), auto.x_coeffs, auto.y_coeffs)


def test_dense_margins_of_a_proven_case_show_the_violation_the_hints_name():
    problem = problem_like(room(), tf=5.5)
    r = ot.solve(problem)
    dense = dense_margins(problem, r.x_coeffs, r.y_coeffs)
    violated = {c.name for c in r.certificate if c.relative_margin < -1e-9}
    assert violated == {name for name, (margin, _) in dense.items() if margin < -1e-9}
    assert len([h for h in r.hints if h.code == "violated_constraint"]) == len(violated)
