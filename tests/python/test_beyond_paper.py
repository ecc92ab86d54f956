"""Global search across obstacle sides, degree continuation, minimum time and infeasibility hints."""

import numpy as np
import omnitraj
import pytest
from generators import unit_square_problem

# Cheaper class (passing below-right) at r = 0.1, degree 4 (docs/paper-notes.md). The published
# class's local optima are test_paper.py's.
CHEAPER = {1: 2.0663, 2: 2.0843}


@pytest.mark.parametrize("number", [1, 2])
def test_global_search_finds_the_cheaper_class(number):
    scenario = omnitraj.paper_scenario(number)
    result = omnitraj.solve(scenario.problem, search="global")
    assert result.success and result.certificate.feasible()
    assert result.cost == pytest.approx(CHEAPER[number], abs=1e-4)
    assert result.optima and result.optima[0].cost == pytest.approx(result.cost, rel=1e-12)
    assert all(a.cost <= b.cost for a, b in zip(result.optima, result.optima[1:]))


def random_start(rng, problem):
    """A random point of the problem's polynomial space: the default solution's coefficients bent."""
    base = omnitraj.solve(problem)
    x, y = base.x_coeffs.copy(), base.y_coeffs.copy()
    x[4:] += rng.normal(scale=0.05, size=x.size - 4) / problem.tf ** np.arange(4, x.size)
    y[4:] += rng.normal(scale=0.05, size=y.size - 4) / problem.tf ** np.arange(4, y.size)
    return x, y


@pytest.mark.parametrize("seed", range(6))
def test_global_is_never_worse_than_many_local_solves(seed):
    rng = np.random.default_rng(seed)
    problem = unit_square_problem(rng, 4, degree=6, radius=(0.05, 0.12), inside=(0.15, 0.85), margin=0.02)
    best_local = min((r.cost for r in (omnitraj.solve(problem, initial_guess=random_start(rng, problem))
                                       for _ in range(12)) if r.success), default=np.inf)
    result = omnitraj.solve(problem, search="global")
    assert result.success or best_local == np.inf
    assert result.cost <= best_local + 1e-7 * abs(best_local)


@pytest.mark.parametrize("number", [1, 2])
def test_cost_never_rises_along_degree_continuation(number):
    problem = omnitraj.paper_scenario(number).problem
    result = omnitraj.solve(problem)
    costs = [result.cost]
    for degree in range(5, 13):
        problem.degree = degree
        result = omnitraj.solve(problem, initial_guess=(result.x_coeffs, result.y_coeffs))
        assert result.success
        costs.append(result.cost)
    assert all(b <= a + 1e-9 * abs(a) for a, b in zip(costs, costs[1:])), costs


def test_auto_degree_stops_where_the_cost_stops_improving():
    problem = omnitraj.paper_scenario(1).problem
    fixed = omnitraj.solve(problem)
    auto = omnitraj.solve(problem, degree="auto")
    assert auto.success and auto.trajectory.degree > 4
    assert auto.cost <= fixed.cost


@pytest.mark.parametrize("number", [1, 2])
def test_minimum_time_is_certified_and_a_little_less_fails(number):
    problem = omnitraj.paper_scenario(number).problem
    shortest = omnitraj.minimum_time(problem, tf_tolerance=1e-3)
    assert shortest.result.success and shortest.result.certificate.feasible()
    assert shortest.result.trajectory.duration == pytest.approx(shortest.tf)
    assert shortest.tf < problem.tf
    problem.tf = shortest.tf * (1 - 3e-3)
    assert not omnitraj.solve(problem).success


def hint_codes(result):
    return {h.code for h in result.hints}


@pytest.mark.parametrize(
    "kwargs, code",
    [
        ({"goal": (10, 0), "tf": 1.0, "vmax": 0.1}, "distance_exceeds_vmax_tf"),
        ({"start": (0, 0, 2, 0), "goal": (1, 0), "tf": 1.0, "vmax": 1.0}, "endpoint_speed_exceeds_vmax"),
        ({"goal": (1, 0), "tf": 1.0, "amax": 1.0}, "rest_to_rest_exceeds_amax"),
        # Not provable (1 m from rest to rest with |a| <= 3 needs 1.15 s), but degree 4 peaks at
        # 6 d / tf^2 = 4.2 m/s^2: no solve, and a longer tf solves.
        ({"goal": (1, 0), "tf": 1.2, "amax": 3.0}, "longer_tf_solves"),
    ],
    ids=["distance", "endpoint-speed", "rest-to-rest", "longer-tf"],
)
def test_each_hint_on_a_case_that_needs_it(kwargs, code):
    result = omnitraj.solve(omnitraj.Problem(**kwargs))
    assert not result.success
    assert code in hint_codes(result)
    assert "violated_constraint" in hint_codes(result)


def test_higher_degree_hint():
    # Degree 4 cannot stay under amax = 2.2 over 1 m in 1.35 s (its |a| peaks above 6 d / tf^2),
    # a higher degree can shape the acceleration closer to bang-bang.
    result = omnitraj.solve(omnitraj.Problem(goal=(1, 0), tf=1.35, amax=2.5))
    assert not result.success
    assert "higher_degree_solves" in hint_codes(result)


@pytest.mark.parametrize("number", [1, 2])
def test_no_hints_on_feasible_cases(number):
    assert omnitraj.solve(omnitraj.paper_scenario(number).problem).hints == []
