"""Completeness in a moving world: problems built to be feasible (generators.planted_moving_world: a
polynomial path drawn first, moving circles across its way, static ones, rooms of walls and bounds
kept only where the exact certificate shows it clears them) are never reported infeasible, locally or
by the global search, and every solved one holds under an independent dense evaluation.

Environment: OMNITRAJ_CASES (default 20) cases per search."""

import os

import numpy as np
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense
from generators import planted_moving_world

CASES = int(os.environ.get("OMNITRAJ_CASES", "20"))


def case(k):
    return planted_moving_world(np.random.default_rng([k, 19]))


@pytest.mark.parametrize("k", range(CASES))
def test_the_planted_path_clears_every_shape_on_a_dense_grid(k):
    # The generator's promise, checked independently of the certificate that kept each shape.
    problem, path = case(k)
    certificate = ot.certify(problem, path)
    assert certificate.feasible()
    assert_certificate_matches_dense(problem, path.x_coeffs, path.y_coeffs, certificate, samples=20_001)
    assert len(problem.obstacles) >= 2 and 0.0 <= problem.robot_radius <= 0.04 and problem.degree == 6


@pytest.mark.parametrize("search", ["local", "global"])
@pytest.mark.parametrize("k", range(CASES))
def test_planted_moving_worlds_are_never_infeasible_and_every_solved_one_is_dense_feasible(k, search):
    problem, _ = case(k)
    result = ot.solve(problem, options=ot.Options(max_time=1.0, search=search))
    assert result.status != ot.Status.infeasible, [h.message for h in result.hints]
    if result.success:
        assert ot.certify(problem, result.trajectory).feasible()
        # Every shape and limit evaluated by numpy on a dense grid, zoomed in at its minimum: the
        # certificate's margins are those minima (1e-6 relative: the grid's resolution), none below 0.
        assert_certificate_matches_dense(problem, result.x_coeffs, result.y_coeffs, result.certificate,
                                         samples=20_001)
        assert all(c.relative_margin >= -ot.feasibility_tolerance for c in result.certificate)


def test_most_planted_moving_worlds_solve():
    # A floor, not the benchmark's figure (tests/benchmarks/bench_complete.py); no time limit,
    # so the count does not depend on the machine's load.
    solved = sum(ot.solve(case(k)[0]).success for k in range(CASES))
    assert solved >= 0.8 * CASES
