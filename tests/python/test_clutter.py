"""Clutter: problems built to be feasible (generators.planted_problem: a polynomial path drawn first,
obstacles, walls and bounds kept only where the exact certificate shows it clears them) are never
reported infeasible, locally or by the global search; what is solved is certified against every
obstacle, also where the NLP held only the ones near the path.

Environment: OMNITRAJ_CASES (default 20) cases per test."""

import os

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense
from generators import planted_problem

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))
# Up to 128 obstacles (the exchange of obstacles in the NLP starts at 32), degrees 6 and 8, walls
# and bounds in every third case.
SHAPES = [(count, degree) for count in (16, 48, 128) for degree in (6, 8)]


def case(k):
    count, degree = SHAPES[k % len(SHAPES)]
    return planted_problem(k, count, degree, walls=8 if k % 3 == 2 else 0, bounded=k % 3 == 2)


@pytest.mark.parametrize("search", ["local", "global"])
@pytest.mark.parametrize("k", range(CASES))
def test_planted_problems_are_never_infeasible(k, search):
    problem, path = case(k)
    assert ot.certify(problem, path).feasible()  # the generator's promise
    result = ot.solve(problem, options=ot.Options(max_time=1.0, search=search))
    assert result.status != ot.Status.infeasible, [h.message for h in result.hints]
    # Every constraint of the whole problem is in the certificate, exactly as certify finds it: the
    # exchange of obstacles reuses the exact minima it found on the same trajectory, so the numbers
    # are the same to the last bit, not only close.
    again = ot.certify(problem, result.trajectory)
    assert len(result.certificate) == len(again) == len(problem.obstacles) + len(problem.walls) + 2 + 4 * (
        problem.bounds is not None)
    assert [(c.margin, c.time) for c in result.certificate] == [(c.margin, c.time) for c in again]
    if result.success:
        assert again.feasible()
        # And against an independent dense evaluation of every shape (a coarser grid, zoomed in).
        assert_certificate_matches_dense(problem, result.x_coeffs, result.y_coeffs, result.certificate, samples=20_001)


def test_most_planted_problems_solve():
    # A floor, not the benchmark's figure (tests/benchmarks/bench_clutter.py): 1 s each.
    solved = sum(ot.solve(case(k)[0], options=ot.Options(max_time=1.0)).success for k in range(CASES))
    assert solved >= 0.9 * CASES


def test_planted_path_is_exact_at_the_ends():
    problem, path = planted_problem(3, 16, 7)
    np.testing.assert_allclose(path.state(0.0), problem.start, atol=1e-12)
    np.testing.assert_allclose(path.state(path.duration), problem.goal, atol=1e-12)
    assert path.degree == problem.degree
