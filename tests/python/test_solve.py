"""Beyond the paper: default starts, higher degrees, active limits, moving boundary states, the
Trajectory and Result API, and a property test over random problems, all checked against
independent numpy evaluations (conftest.py)."""

import functools

import numpy as np
import omnitraj as ot
import pytest
from conftest import (
    assert_boundary_conditions,
    assert_certificate_matches_dense,
    assert_dense_feasible,
    dense_margins,
    dense_minimum,
    derivative,
    problem_like,
    relative_constraints,
)
from generators import chord_problem
from numpy.polynomial import Chebyshev, Polynomial

SCENARIOS = pytest.mark.parametrize("number", [1, 2], ids=["scenario1", "scenario2"])
HIGHER_DEGREES = pytest.mark.parametrize("degree", range(5, 13), ids=lambda d: f"degree{d}")


@functools.cache
def solved(number, degree=4, warm=False):
    """A paper scenario at a degree, from the default guess or warm-started from its degree-4 solution."""
    problem = problem_like(ot.paper_scenario(number).problem, degree=degree)
    guess = (solved(number)[1].x_coeffs, solved(number)[1].y_coeffs) if warm else None
    return problem, ot.solve(problem, initial_guess=guess)


def describe(result):
    return f"{result.status} ({result.message}), worst: {result.certificate.worst()}"


@SCENARIOS
def test_default_guess_solves_paper_scenario(number):
    problem, r = solved(number)
    assert r.success, describe(r)
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)
    assert_boundary_conditions(problem, r.x_coeffs, r.y_coeffs)


@SCENARIOS
def test_certificate_matches_dense_numpy(number):
    problem, r = solved(number)
    assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate, tolerance=1e-6)


@SCENARIOS
@HIGHER_DEGREES
def test_higher_degree_solves_feasibly(number, degree):
    problem, r = solved(number, degree)
    assert len(r.x_coeffs) == len(r.y_coeffs) == degree + 1
    assert r.success, describe(r)
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)
    assert_certificate_matches_dense(problem, r.x_coeffs, r.y_coeffs, r.certificate, tolerance=1e-6)


@SCENARIOS
@HIGHER_DEGREES
def test_warm_start_from_degree_4_never_costs_more(number, degree):
    # The degree-4 solution is a feasible point of every higher degree (missing coefficients are zero).
    problem, r = solved(number, degree, warm=True)
    cost4 = solved(number)[1].cost
    assert r.success, describe(r)
    assert r.cost <= cost4 * (1 + 1e-9)
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)


@SCENARIOS
@HIGHER_DEGREES
def test_certificate_is_exact_to_its_own_tolerance(number, degree):
    # feasible() judges margins at 1e-9 relative, so the certified minima of the constraints near
    # their bound must be that accurate. Both checks are one-sided proofs: a direct evaluation at
    # the certificate's own time, and a sampled value below the certified minimum.
    problem, r = solved(number, degree, warm=True)
    funcs = relative_constraints(problem, r.x_coeffs, r.y_coeffs)
    wrong = []
    for c in r.certificate:
        direct = float(funcs[c.name](c.time))
        sampled = dense_minimum(funcs[c.name], problem.tf)[0]
        if abs(direct) < 0.01 and (
            abs(c.relative_margin - direct) > 1e-9 or sampled < c.relative_margin - 1e-9
        ):
            wrong.append(
                f"{c.name}: certified {c.relative_margin:.3e}, direct {direct:.3e} at t = {c.time:.6f}"
            )
    assert not wrong, wrong


def wiggly_path(degree, tf=3.0):
    """x = tau + 0.01 T_n(2 tau - 1), y = tau^2 + 0.01 T_(n-1)(2 tau - 1), tau = t / tf: smooth and
    within 1.01 m, but its monomial coefficients in tau grow like 4^n (about 5e3 m at n = 12)."""
    x = 0.01 * Chebyshev.basis(degree, domain=[0, 1]).convert(kind=Polynomial).coef
    y = np.r_[0.01 * Chebyshev.basis(degree - 1, domain=[0, 1]).convert(kind=Polynomial).coef, 0.0]
    x[1] += 1.0
    y[2] += 1.0
    powers = tf ** np.arange(degree + 1)
    return x / powers, y / powers


@pytest.mark.parametrize("degree", [6, 8, 10, 12], ids=lambda d: f"degree{d}")
def test_certify_is_exact_at_high_degree(degree):
    # vmax and amax are the path's own peaks, found by sampling: the true margins lie in
    # [-1e-12, 0], so exact worst margins must be 0 to well within feasible()'s 1e-9.
    tf = 3.0
    x, y = wiggly_path(degree, tf)
    peak = {
        k: np.sqrt(
            -dense_minimum(lambda t, k=k: -(derivative(x, t, k) ** 2) - derivative(y, t, k) ** 2, tf)[0]
        )
        for k in (1, 2)
    }
    problem = ot.Problem(goal=(1, 1), tf=tf, vmax=peak[1], amax=peak[2], degree=degree)
    trajectory = ot.Trajectory(x, y, tf)
    margins = {c.name: c.relative_margin for c in ot.certify(problem, trajectory)}
    assert margins == pytest.approx({"velocity": 0.0, "acceleration": 0.0}, abs=1e-9)
    assert [ot.peak_norm(trajectory, k) for k in (1, 2)] == pytest.approx([peak[1], peak[2]], rel=1e-9)


@SCENARIOS
@HIGHER_DEGREES
@pytest.mark.parametrize("warm", [False, True], ids=["default-guess", "warm-start"])
def test_status_agrees_with_certificate(number, degree, warm):
    # solved only with a feasible certificate; uncertified and infeasible only without one.
    r = solved(number, degree, warm)[1]
    if r.status in (ot.Status.solved, ot.Status.uncertified, ot.Status.infeasible):
        assert r.certificate.feasible() == (r.status == ot.Status.solved), describe(r)


LIMIT_CASES = [
    pytest.param(
        {"tf": 2.0, "degree": 5, "vmax": 0.95, "amax": None}, "vmax", "velocity", 1, id="vmax-active"
    ),
    pytest.param({"tf": 3.0, "vmax": None, "amax": 1.2}, "amax", "acceleration", 2, id="amax-active"),
]


@pytest.mark.parametrize("changes, field, name, k", LIMIT_CASES)
def test_limit_is_active(changes, field, name, k):
    limited = problem_like(ot.paper_scenario(1).problem, **changes)
    unlimited = problem_like(limited, **{field: None})
    free = ot.solve(unlimited)
    assert free.success, describe(free)
    # The limit binds: without it, the solution exceeds it (a sampled violation is real).
    assert dense_margins(limited, free.x_coeffs, free.y_coeffs)[name][0] < -0.01

    r = ot.solve(limited)
    assert r.success, describe(r)
    (entry,) = [c for c in r.certificate if c.name == name]
    assert entry.kind == (ot.ConstraintKind.velocity if k == 1 else ot.ConstraintKind.acceleration)
    assert abs(entry.relative_margin) < 1e-6
    assert ot.peak_norm(r.trajectory, k) == pytest.approx(changes[field], rel=1e-6)
    margin = dense_margins(limited, r.x_coeffs, r.y_coeffs)[name][0]
    assert -1e-9 <= margin < 1e-6


MOVING_STATES = [
    pytest.param({"start": (0, 0, 0.5, 0), "goal": (1, 1, 0, 0.5)}, id="moving-start-and-goal"),
    pytest.param({"start": (-0.5, 0.2, 0.3, -0.4), "goal": (1.2, 0.9, -0.2, 0.3), "degree": 7}, id="degree7"),
    pytest.param({"start": (0.2, -0.1), "goal": (1, 1, 0.4, 0.4), "tf": 2.5}, id="rest-to-moving"),
]


@pytest.mark.parametrize("changes", MOVING_STATES)
def test_boundary_conditions_hold_for_moving_states(changes):
    problem = problem_like(ot.paper_scenario(1).problem, **changes)
    r = ot.solve(problem)
    assert r.success, describe(r)
    assert r.certificate.boundary_error < 1e-12
    assert_boundary_conditions(problem, r.x_coeffs, r.y_coeffs)
    np.testing.assert_allclose(r.trajectory.velocity(problem.tf), problem.goal[2:], rtol=0, atol=1e-12)
    assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs)


INFEASIBLE = [
    # Rest to rest over sqrt(2) m in 1.5 s: a degree-4 speed profile peaks at >= 1.5 times the mean.
    pytest.param({"tf": 1.5, "vmax": 1.0, "amax": None}, id="too-fast-for-vmax"),
    pytest.param({"start": (0, 0, 1.2, 0)}, id="start-speed-above-vmax"),
]


@pytest.mark.parametrize("changes", INFEASIBLE)
def test_infeasible_problem_is_not_reported_solved(changes):
    problem = problem_like(ot.paper_scenario(1).problem, **changes)
    r = ot.solve(problem)
    assert not r.success
    assert r.status != ot.Status.solved
    assert not r.certificate.feasible()
    assert r.certificate.worst().name == "velocity"
    assert r.certificate.worst().relative_margin < -1e-3


X, Y, TF = np.array([0.1, -0.2, 0.3, 0.05, -0.01, 0.002]), np.array([1.0, 0.0, -0.4, 0.2, 0.0, -0.003]), 2.5


@pytest.mark.parametrize("method, k", [("position", 0), ("velocity", 1), ("acceleration", 2)])
def test_trajectory_evaluation_matches_numpy(method, k):
    trajectory = ot.Trajectory(X, Y, TF)
    evaluate = getattr(trajectory, method)
    for t in (0.0, 1.3, np.float64(TF), 2):
        value = evaluate(t)
        assert isinstance(value, np.ndarray) and value.dtype == np.float64 and value.shape == (2,)
        np.testing.assert_allclose(value, [derivative(X, t, k), derivative(Y, t, k)], rtol=1e-13, atol=1e-15)
    times = np.linspace(0.0, TF, 101)
    values = evaluate(times)
    assert isinstance(values, np.ndarray) and values.dtype == np.float64 and values.shape == (101, 2)
    np.testing.assert_allclose(
        values, np.column_stack([derivative(X, times, k), derivative(Y, times, k)]), rtol=1e-13, atol=1e-15
    )
    assert evaluate(np.array([], dtype=float)).shape == (0, 2)
    np.testing.assert_array_equal(trajectory.derivative(times, k), values)


@pytest.mark.parametrize("k", [0, 1, 2, 3])
def test_trajectory_continues_its_end_states_outside_its_duration(k):
    # Before 0 the start state, after tf the end state, each moving on at its velocity with zero
    # acceleration (not the polynomial's extrapolation, which runs away: x(20) is 76770 m below).
    trajectory = ot.Trajectory(X, Y, TF)
    for end, times in ((0.0, np.array([-3.0, -0.5, -1e-9])), (TF, np.array([TF + 1e-9, TF + 0.5, 20.0]))):
        p, v = np.array([derivative(X, end), derivative(Y, end)]), np.array([derivative(X, end, 1), derivative(Y, end, 1)])
        expected = {0: p + np.outer(times - end, v), 1: np.tile(v, (3, 1))}.get(k, np.zeros((3, 2)))
        np.testing.assert_allclose(trajectory.derivative(times, k), expected, rtol=1e-12, atol=1e-12)
    # Continuous in position and velocity at both ends.
    for end, outside in ((0.0, -1e-12), (TF, TF + 1e-12)):
        for order in (0, 1):
            np.testing.assert_allclose(trajectory.derivative(outside, order), trajectory.derivative(end, order), atol=1e-9)
    # A plan that ends at rest stays at its goal.
    r = ot.solve(ot.paper_scenario(1).problem)
    np.testing.assert_allclose(r.trajectory.position(20.0), [1.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(r.trajectory.velocity(20.0), [0.0, 0.0], atol=1e-12)


def test_trajectory_properties():
    trajectory = ot.Trajectory(X, Y, TF)
    assert (trajectory.degree, trajectory.duration) == (5, TF)
    np.testing.assert_array_equal(trajectory.x_coeffs, X)
    np.testing.assert_array_equal(trajectory.y_coeffs, Y)


@pytest.mark.parametrize("degree", [4, 7])
def test_result_fields_have_documented_types(degree):
    problem, r = solved(1, degree)
    assert isinstance(r.status, ot.Status) and str(r.status) == "solved"
    assert isinstance(r.success, bool) and r.success
    assert isinstance(r.cost, float) and np.isfinite(r.cost) and r.cost > 0
    assert isinstance(r.iterations, int) and r.iterations > 0
    assert isinstance(r.solve_time, float) and 0 < r.solve_time < 10
    assert isinstance(r.message, str) and r.message
    assert isinstance(r.certificate, ot.Certificate) and isinstance(r.trajectory, ot.Trajectory)
    for coeffs, same in ((r.x_coeffs, r.trajectory.x_coeffs), (r.y_coeffs, r.trajectory.y_coeffs)):
        assert isinstance(coeffs, np.ndarray) and coeffs.dtype == np.float64 and coeffs.shape == (degree + 1,)
        np.testing.assert_array_equal(coeffs, same)
    assert r.trajectory.duration == problem.tf


SEED = 20240611
RANDOM_CASES = range(30)


@functools.cache
def random_problem(case):
    return chord_problem(SEED, case)


@functools.cache
def random_result(case):
    return ot.solve(random_problem(case))


@pytest.mark.parametrize("case", RANDOM_CASES, ids=lambda c: f"case{c}")
def test_random_problem_outcome_is_truthful(case):
    problem, r = random_problem(case), random_result(case)
    if r.success:
        assert r.certificate.feasible()
        assert_dense_feasible(problem, r.x_coeffs, r.y_coeffs, tolerance=1e-9)
        assert_boundary_conditions(problem, r.x_coeffs, r.y_coeffs)
    else:
        assert r.status != ot.Status.solved and r.message
        clear = r.status in (ot.Status.infeasible, ot.Status.no_solution_found, ot.Status.max_iterations, ot.Status.numerical_error)
        assert len(r.certificate) >= 1 or clear, describe(r)
        if r.status in (ot.Status.uncertified, ot.Status.infeasible, ot.Status.no_solution_found):
            assert not r.certificate.feasible(), describe(r)


def test_most_random_problems_solve():
    outcomes = [random_result(case) for case in RANDOM_CASES]
    assert sum(r.success for r in outcomes) >= 20, [str(r.status) for r in outcomes]
