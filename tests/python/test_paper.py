"""The paper's scenarios 1 and 2 at degree 4 (Table I; eqs. 28-29, 38-39), read as in docs/paper-notes.md."""

import numpy as np
import numpy.polynomial.polynomial as P
import omnitraj as ot
import pytest
from conftest import assert_certificate_matches_dense, dense_margins, eq8_cost, passing_sides

# From docs/paper-notes.md: the exact local optimum in the published class (a4, b4, J by eq. 8), the bound on
# J, and the obstacle the published trajectory comes closest to, with that clearance and its J.
NOTES = {
    1: {
        "a4": -0.03448,
        "b4": 0.01657,
        "cost": 2.08173,
        "max_cost": 2.09,
        "closest": 2,
        "clearance": 0.0982,
        "published_cost": 2.077,
    },
    2: {
        "a4": -0.03673,
        "b4": 0.02918,
        "cost": 2.22226,
        "max_cost": 2.23,
        "closest": 3,
        "clearance": 0.0966,
        "published_cost": 2.211,
    },
}
# Measured here from the coefficients exactly as printed (see test_printed_coefficients_violate_an_obstacle).
PRINTED_CLEARANCE = {1: 0.09803, 2: 0.09644}
TABLE_1 = {
    1: [(0.3, 0.4), (0.6, 0.5), (0.7, 0.75)],
    2: [(0.2, 0.3), (0.4, 0.35), (0.65, 0.55), (0.7, 0.8)],
}


@pytest.fixture(scope="module", params=[1, 2], ids=["scenario1", "scenario2"])
def scenario(request):
    return ot.paper_scenario(request.param)


@pytest.fixture(scope="module")
def solved(scenario):
    """The local solve started from the published coefficients."""
    return ot.solve(scenario.problem, initial_guess=(scenario.published_x, scenario.published_y))


def meeting_boundary(coeffs, p0, v0, pf, vf, tf):
    """coeffs with a_0..a_3 recomputed so that p(0) = p0, p'(0) = v0, p(tf) = pf, p'(tf) = vf."""
    c = np.array(coeffs, dtype=float)
    high = np.r_[np.zeros(4), c[4:]]
    A = [[1, 0, 0, 0], [0, 1, 0, 0], [1, tf, tf**2, tf**3], [0, 1, 2 * tf, 3 * tf**2]]
    c[:4] = np.linalg.solve(A, [p0, v0, pf - P.polyval(tf, high), vf - P.polyval(tf, P.polyder(high))])
    return c


def clearances(certificate, problem):
    """Per obstacle, min over t of the distance to its centre, sqrt(margin + r^2) [m]."""
    return [
        np.sqrt(c.margin + problem.obstacles[c.index].radius ** 2)
        for c in certificate
        if c.kind == ot.ConstraintKind.obstacle
    ]


def test_scenario_matches_table_1(scenario):
    p = scenario.problem
    np.testing.assert_array_equal(p.start, [0, 0, 0, 0])
    np.testing.assert_array_equal(p.goal, [1, 1, 0, 0])
    assert (p.tf, p.degree, p.vmax, p.amax) == (3.0, 4, 1.0, 1.5)
    assert [(o.x, o.y) for o in p.obstacles] == TABLE_1[scenario.number]
    assert all(o.radius == 0.1 for o in p.obstacles)
    assert len(scenario.published_x) == len(scenario.published_y) == 5


def test_solve_from_published_guess_is_certified(scenario, solved):
    assert solved.success, solved
    assert solved.status == ot.Status.solved
    certificate = solved.certificate
    assert certificate.feasible()
    assert certificate.boundary_error < 1e-12
    assert min(c.relative_margin for c in certificate) >= -1e-9
    assert_certificate_matches_dense(scenario.problem, solved.x_coeffs, solved.y_coeffs, certificate)


def test_solve_from_published_guess_stays_in_published_class(scenario, solved):
    p = scenario.problem
    assert passing_sides(p, solved.x_coeffs, solved.y_coeffs) == passing_sides(
        p, scenario.published_x, scenario.published_y
    )


def test_solve_from_published_guess_lands_near_published_coefficients(scenario, solved):
    # Not closer than 0.002: the published solutions come up to 3.4 mm too close to the obstacles
    # at r = 0.1 (docs/paper-notes.md), so an exact solver cannot reproduce them to the printed digits; it
    # lands on the exact local optimum of the same class, which docs/paper-notes.md gives to five digits.
    a4, b4 = solved.x_coeffs[4], solved.y_coeffs[4]
    assert a4 == pytest.approx(scenario.published_x[4], abs=0.002)
    assert b4 == pytest.approx(scenario.published_y[4], abs=0.002)
    expected = NOTES[scenario.number]
    assert (a4, b4) == pytest.approx((expected["a4"], expected["b4"]), abs=1e-5)


def test_solve_from_published_guess_cost_by_eq8(scenario, solved):
    expected = NOTES[scenario.number]
    cost = eq8_cost(solved.x_coeffs, solved.y_coeffs, scenario.problem.tf)
    assert cost <= expected["max_cost"]
    assert cost == pytest.approx(expected["cost"], abs=1e-5)
    assert solved.cost == pytest.approx(cost, rel=1e-9)


def test_printed_coefficients_violate_an_obstacle(scenario):
    p = scenario.problem
    trajectory = ot.Trajectory(scenario.published_x, scenario.published_y, p.tf)
    certificate = ot.certify(p, trajectory)
    closest = NOTES[scenario.number]["closest"]
    obstacle = certificate[closest]
    assert (obstacle.kind, obstacle.index) == (ot.ConstraintKind.obstacle, closest)
    assert obstacle.relative_margin < -0.03
    assert certificate.worst().name == obstacle.name
    assert not certificate.feasible()
    # Taken literally, the printed digits come 0.2 mm closer than docs/paper-notes.md's 0.0982 / 0.0966,
    # which are those of the published a4, b4 with a0..a3 from the boundary conditions (next test).
    assert min(clearances(certificate, p)) == pytest.approx(PRINTED_CLEARANCE[scenario.number], abs=1e-4)
    assert_certificate_matches_dense(p, scenario.published_x, scenario.published_y, certificate)
    # The printed digits miss the boundary conditions by about 2 mm (4 decimals times t^4 = 81).
    assert 0.0 < certificate.boundary_error < 5e-3
    assert ot.trajectory_cost(p, trajectory) == pytest.approx(
        eq8_cost(scenario.published_x, scenario.published_y, p.tf)
    )


def test_published_a4_b4_clearance_and_cost_match_notes(scenario):
    p = scenario.problem
    x = meeting_boundary(scenario.published_x, p.start[0], p.start[2], p.goal[0], p.goal[2], p.tf)
    y = meeting_boundary(scenario.published_y, p.start[1], p.start[3], p.goal[1], p.goal[3], p.tf)
    certificate = ot.certify(p, ot.Trajectory(x, y, p.tf))
    expected = NOTES[scenario.number]
    assert certificate.boundary_error < 1e-12
    assert not certificate.feasible()
    assert certificate.worst().index == expected["closest"]
    assert min(clearances(certificate, p)) == pytest.approx(expected["clearance"], abs=1e-4)
    dense = dense_margins(p, x, y)[f"obstacle {expected['closest']}"][0]
    assert np.sqrt((dense + 1) * 0.1**2) == pytest.approx(expected["clearance"], abs=1e-4)
    assert eq8_cost(x, y, p.tf) == pytest.approx(expected["published_cost"], abs=5e-4)
