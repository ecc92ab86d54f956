"""solve's portfolio of local solves: worlds built to defeat the first guess (moving circles that
cross where the unconstrained optimum is, generators.planted_moving_world with ambush) are certified
by default, every solved one dense-feasible; a failing call spends its budget or says that every rung
ran; Result.start and Result.engine name the run that produced a result, and the hints the engine.

Environment: OMNITRAJ_CASES (default 20) cases."""

import os

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense
from generators import planted_moving_world, room

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))


def ambush(k):
    return planted_moving_world(np.random.default_rng([k, 31]), wiggle=0.3, ambush=True)


@pytest.mark.parametrize("k", range(CASES))
def test_ambushed_worlds_are_certified_by_default_and_dense_feasible(k):
    problem, _ = ambush(k)
    result = ot.solve(problem)  # no time limit: the outcome does not depend on the machine's load
    assert result.success, (result.status, [h.message for h in result.hints])
    assert result.engine in ("sqp", "ipopt") and result.start not in ("none", "guess")
    assert_certificate_matches_dense(problem, result.x_coeffs, result.y_coeffs, result.certificate, samples=20_001)


def wall_without_a_gap():
    # A wall of circles across the room: nothing proves it infeasible, nothing passes.
    wall = [(3.0, y, 0.3) for y in np.arange(-0.25, 4.3, 0.5)]
    p = room()
    return ot.Problem(start=p.start, goal=p.goal, tf=p.tf, obstacles=wall, vmax=p.vmax, amax=p.amax)


def test_a_failing_call_spends_its_budget_unless_every_rung_ran():
    problem = wall_without_a_gap()
    for budget in (0.05, 0.3):
        r = ot.solve(problem, options=ot.Options(max_time=budget))
        codes = [h.code for h in r.hints]
        assert not r.success and r.status != "infeasible"
        if "search_exhausted" in codes:
            assert r.status in ("no_solution_found", "max_iterations")
        else:  # stopped by the budget: no earlier than it, and saying what it had not tried
            assert r.status == "time_limit" and r.solve_time >= budget
            (hint,) = [h for h in r.hints if h.code == "time_limit"]
            assert "before it tried" in hint.message
    # Without a time limit every rung runs, and the portfolio ends.
    r = ot.solve(problem, options=ot.Options(diagnose=True))
    assert r.status in ("no_solution_found", "max_iterations")
    (hint,) = [h for h in r.hints if h.code == "search_exhausted"]
    assert hint.value >= 5


def test_the_iteration_limit_hint_names_the_engine_that_ran():
    problem = ot.paper_scenario(1).problem
    for engine in ("sqp", "ipopt", "auto"):
        r = ot.solve(problem, options=ot.Options(engine=engine, max_iterations=1))
        assert r.status == "max_iterations", r.status
        (hint,) = [h for h in r.hints if h.code == "iteration_limit"]
        assert hint.message.startswith("Ipopt" if r.engine == "ipopt" else "the SQP engine"), hint.message
        assert r.engine == (engine if engine != "auto" else r.engine)


def test_result_start_names_the_run_that_produced_it():
    scenario = ot.paper_scenario(1)
    problem = scenario.problem
    solved = ot.solve(problem)
    assert solved.success and solved.start in ("unconstrained", "pushed", "bent") and solved.engine == "sqp"
    published = ot.solve(problem, initial_guess=(scenario.published_x, scenario.published_y))
    assert published.success and published.start == "guess"
    assert ot.solve(ot.Problem(goal=(1, 1), tf=0.5, vmax=1.0)).start == "none"  # proven: no solve ran
    planner = ot.Planner()
    assert planner.plan(problem).start != "last_plan"
    later = ot.Problem(start=planner.last_success.trajectory.state(0.02), goal=problem.goal, tf=problem.tf - 0.02,
                       obstacles=problem.obstacles, vmax=problem.vmax, amax=problem.amax, degree=problem.degree)
    assert planner.plan(later, elapsed=0.02).start == "last_plan"
    # The start goes wherever a result goes.
    assert solved.to_dict()["start"] == str(solved.start)
    import pickle

    assert pickle.loads(pickle.dumps(solved)).start == solved.start
    assert "start=" in repr(solved)


def test_a_guess_that_does_not_certify_is_followed_by_the_other_rungs():
    # A guess bent off the straight way (y + 0.03 t^4), from which the SQP needs six iterations to
    # the published class's optimum: with five, the guess's run stops and a default start certifies.
    problem = ot.paper_scenario(1).problem
    guess = ot.Trajectory([0, 0, 1 / 3, -2 / 27, 0], [0, 0, 1 / 3, -2 / 27, 0.03], 3.0)
    assert ot.solve(problem, initial_guess=guess, options=ot.Options(max_iterations=6)).start == "guess"
    r = ot.solve(problem, initial_guess=guess, options=ot.Options(max_iterations=5))
    assert r.success and r.start not in ("guess", "none") and r.iterations > 5
    # Options.portfolio off: the guess's run alone, which says so.
    alone = ot.solve(problem, initial_guess=guess, options=ot.Options(max_iterations=5, portfolio=False))
    assert alone.status == "max_iterations" and alone.start == "guess" and alone.iterations == 5
    (hint,) = [h for h in alone.hints if h.code == "search_exhausted"]
    assert "Options.portfolio off" in hint.message and hint.value == 1
