"""solve_many in C++ threads and solve from Python threads give exactly the sequential results."""

import concurrent.futures

import numpy as np
import omnitraj
import pytest
from generators import unit_square_problem


def random_problems(count, seed=7):
    rng = np.random.default_rng(seed)
    return [unit_square_problem(rng, 6, degree=(4, 10)) for _ in range(count)]


def same(a, b):
    return (a.status == b.status and a.iterations == b.iterations and a.cost == b.cost
            and np.array_equal(a.x_coeffs, b.x_coeffs) and np.array_equal(a.y_coeffs, b.y_coeffs))


@pytest.mark.parametrize("threads", [1, 2, 4])
def test_solve_many_is_identical_to_sequential(threads):
    problems = random_problems(24)
    sequential = [omnitraj.solve(p) for p in problems]
    parallel = omnitraj.solve_many(problems, threads=threads)
    assert len(parallel) == len(problems)
    assert all(same(a, b) for a, b in zip(sequential, parallel))
    assert sum(r.success for r in sequential) >= 20  # the comparison covers solved cases


def test_solve_from_python_threads_is_identical():
    problems = random_problems(16, seed=11)
    sequential = [omnitraj.solve(p) for p in problems]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        threaded = list(pool.map(omnitraj.solve, problems))
    assert all(same(a, b) for a, b in zip(sequential, threaded))


def test_mumps_matches_dense_solver():
    problem = omnitraj.paper_scenario(1).problem
    dense = omnitraj.solve(problem)
    mumps = omnitraj.solve(problem, options=omnitraj.Options(linear_solver=omnitraj.LinearSolver.mumps))
    assert dense.success and mumps.success
    assert abs(dense.cost - mumps.cost) < 1e-9


def test_solve_many_names_the_invalid_problem():
    problems = random_problems(3)
    problems[1].tf = -1.0
    with pytest.raises(ValueError, match=r"^problems\[1\]\.tf: "):
        omnitraj.solve_many(problems)
