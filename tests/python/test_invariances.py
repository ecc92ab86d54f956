"""Invariances: the problem transformed as a whole gives the correspondingly transformed solution.

* Translation by d (start, goal, obstacles): positions shift by d, velocities unchanged, J
  unchanged for any weights, since Q weighs the position measured from the start (cost.hpp); the
  cases use the paper's I4 and a general Q with position weights.
* Rotation by an angle and mirroring (orthogonal maps about the origin): positions and velocities
  map by the same matrix; with Q = [[qp I, qc I], [qc I, qv I]] and R = r I (invariant under every
  orthogonal map) J is unchanged.
* Scaling space by s and time by k: x'(t') = s x(t' / k), tf' = k tf, radii * s, vmax * s / k,
  amax * s / k^2. With Q' = D Q D, D = diag(k^-2, k^-2, k^-1, k^-1), and R' = R, every term of the
  integrand scales by s^2 / k^4 and dt by k, so J' = J s^2 / k^3 (Q = 0, R = I is the special case).

Ipopt sees z in units of the motion's size and J in units of its curvature (reduced_nlp.hpp), so
its absolute tol means the same at every s and k; before that, J scaled by s^2 / k^3 <= 1e-6 stopped
early, up to 2e-1 above the optimum, and these cases failed.

Tolerances (stated and checked): each solve is a local optimum to Ipopt's tol = 1e-8, so the two
solutions agree to about that times the problem's conditioning: positions within POSITION_TOL of
the problem's extent (distance, obstacle sizes, |v| tf) times s, velocities within VELOCITY_TOL of
the extent / tf times s / k, costs within COST_TOL relative. Comparisons use reference.py's
evaluation (coefficients converted in mpmath), not the library's.
"""

from __future__ import annotations

import math

import numpy as np
import omnitraj as ot
import pytest
import reference as ref
from generators import chord_problem

POSITION_TOL = 1e-6
VELOCITY_TOL = 1e-6
COST_TOL = 1e-6
SAMPLES = np.linspace(0.0, 1.0, 101)  # tau = t / tf


def base_problems():
    paper = ot.paper_scenario(1).problem  # r = 0.1, vmax = 1, amax = 1.5; obstacle 1 is active
    return {
        "paper1": {
            "start": np.array([0.0, 0.0, 0.0, 0.0]),
            "goal": np.array([1.0, 1.0, 0.0, 0.0]),
            "tf": 3.0,
            "obstacles": [(o.x, o.y, o.radius) for o in paper.obstacles],
            "vmax": 1.0,
            "amax": 1.5,
            "degree": 4,
        },
        "moving": {
            "start": np.array([0.0, 0.0, 0.5, 0.2]),
            "goal": np.array([2.0, 1.0, 0.0, -0.3]),
            "tf": 4.0,
            "obstacles": [(1.0, 0.55, 0.25), (1.6, 0.35, 0.15)],
            "vmax": 0.8,
            "amax": 1.0,
            "degree": 7,
        },
    }


def extent(p):
    """The size of the problem's shape (independent of where it is) [m]."""
    s, g = p["start"], p["goal"]
    return max(
        math.hypot(*(g[:2] - s[:2])),
        math.hypot(*s[2:]) * p["tf"],
        math.hypot(*g[2:]) * p["tf"],
        *(2 * o[2] for o in p["obstacles"]),
    )


def build(p, Q, R):
    return ot.Problem(
        start=p["start"],
        goal=p["goal"],
        tf=p["tf"],
        obstacles=p["obstacles"],
        vmax=p["vmax"],
        amax=p["amax"],
        Q=Q,
        R=R,
        degree=p["degree"],
    )


def affine(p, matrix, shift, s=1.0, k=1.0):
    """p with positions -> s M x + d, velocities -> s/k M v, t -> k t."""
    m = np.asarray(matrix, dtype=float)
    out = dict(p)
    for end in ("start", "goal"):
        x = p[end]
        out[end] = np.concatenate([s * m @ x[:2] + shift, s / k * m @ x[2:]])
    out["obstacles"] = [(*(s * m @ np.array(o[:2]) + shift), s * o[2]) for o in p["obstacles"]]
    out["tf"] = k * p["tf"]
    out["vmax"] = None if p["vmax"] is None else p["vmax"] * s / k
    out["amax"] = None if p["amax"] is None else p["amax"] * s / k**2
    return out


def rotation(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def solve(problem):
    r = ot.solve(problem, options=ot.Options(diagnose=False))
    assert r.success, (r.status, r.message, [str(c) for c in r.certificate])
    ref.assert_solution_valid(problem, r.x_coeffs, r.y_coeffs)
    return r


def states(problem, r):
    """(positions, velocities) at SAMPLES, rows (x, y) [m], [m/s], by the reference evaluation."""
    e = ref.Reference(r.x_coeffs, r.y_coeffs, problem.tf)
    pos = np.stack([e.derivative_f(axis, SAMPLES, 0) for axis in (0, 1)], axis=1)
    vel = np.stack([e.derivative_f(axis, SAMPLES, 1) for axis in (0, 1)], axis=1)
    return pos, vel


def compare(base, transformed, matrix, shift, s=1.0, k=1.0, cost_factor=1.0, Q=None, R=None):
    """Solves both and checks the transformed solution; returns the errors for the report."""
    Q = np.eye(4) if Q is None else Q
    R = np.eye(2) if R is None else R
    p0 = build(base, Q, R)
    D = np.diag([k**-2, k**-2, k**-1, k**-1])
    p1 = build(transformed, D @ Q @ D, R)
    r0, r1 = solve(p0), solve(p1)
    pos0, vel0 = states(p0, r0)
    pos1, vel1 = states(p1, r1)
    m = np.asarray(matrix, dtype=float)
    expect_pos = s * pos0 @ m.T + shift
    expect_vel = s / k * vel0 @ m.T
    size = extent(base)
    pos_err = np.abs(pos1 - expect_pos).max() / (s * size)
    vel_err = np.abs(vel1 - expect_vel).max() / (s / k * size / base["tf"])
    cost_err = abs(r1.cost - cost_factor * r0.cost) / abs(cost_factor * r0.cost)
    detail = f"position error {pos_err:.2e}, velocity error {vel_err:.2e}, cost {r0.cost!r} -> {r1.cost!r} (error {cost_err:.2e})"
    assert pos_err <= POSITION_TOL, detail
    assert vel_err <= VELOCITY_TOL, detail
    assert cost_err <= COST_TOL, detail
    return pos_err, vel_err, cost_err


# A general Q with position and cross weights (translation), and a rotation-invariant Q.
Q_GENERAL = np.array([[0.7, 0.1, 0.2, 0], [0.1, 0.4, 0, 0.1], [0.2, 0, 1.0, 0.3], [0, 0.1, 0.3, 0.5]])
R_GENERAL = np.array([[1.0, 0.2], [0.2, 0.7]])
Q_ISOTROPIC = np.array([[0.8, 0, 0.2, 0], [0, 0.8, 0, 0.2], [0.2, 0, 0.5, 0], [0, 0.2, 0, 0.5]])


@pytest.mark.parametrize("name", ["paper1", "moving"])
@pytest.mark.parametrize(
    "shift",
    [(1.0, -2.0), (-37.5, 12.25), (100.0, 100.0), (1e3, 1e3), (-1e4, 3e3), (1e5, -1e5)],
    ids=["shift1", "shift40", "shift100", "shift1e3", "shift1e4", "shift1e5"],
)
@pytest.mark.parametrize("weights", ["paper", "general"])
def test_translation(name, shift, weights):
    base = base_problems()[name]
    Q, R = (None, None) if weights == "paper" else (Q_GENERAL, R_GENERAL)
    compare(base, affine(base, np.eye(2), np.array(shift)), np.eye(2), np.array(shift), Q=Q, R=R)


@pytest.mark.parametrize("name", ["paper1", "moving"])
@pytest.mark.parametrize("angle", [0.3, math.pi / 2, 2.5, -1.0], ids=["a0.3", "a90deg", "a2.5", "a-1"])
def test_rotation(name, angle):
    base = base_problems()[name]
    m = rotation(angle)
    compare(base, affine(base, m, np.zeros(2)), m, np.zeros(2), Q=Q_ISOTROPIC, R=0.6 * np.eye(2))


@pytest.mark.parametrize("name", ["paper1", "moving"])
@pytest.mark.parametrize("axis", [0.0, math.pi / 4, 1.1], ids=["x-axis", "diagonal", "axis1.1"])
def test_mirror(name, axis):
    base = base_problems()[name]
    c, s = math.cos(2 * axis), math.sin(2 * axis)
    m = np.array([[c, s], [s, -c]])  # reflection across the line at angle `axis`
    compare(base, affine(base, m, np.zeros(2)), m, np.zeros(2), Q=Q_ISOTROPIC, R=0.6 * np.eye(2))


@pytest.mark.parametrize("name", ["paper1", "moving"])
def test_rotation_and_translation_together(name):
    base = base_problems()[name]
    m, d = rotation(0.7), np.array([5.0, -3.0])
    compare(base, affine(base, m, d), m, d, Q=Q_ISOTROPIC, R=0.6 * np.eye(2))


@pytest.mark.parametrize("case", range(12))
def test_random_problems_moved_and_turned_give_moved_and_turned_plans(case):
    # Seeded random problems (generators.chord_problem: moving ends, obstacles, limits, the paper's
    # weights I4 and I2, which are isotropic): moved by a random vector and turned by a random
    # angle about the origin, each must end as its original does, at the moved and turned plan.
    problem = chord_problem(SEED, case)
    rng = np.random.default_rng([SEED, case, 1])
    m, d = rotation(rng.uniform(-math.pi, math.pi)), rng.uniform(-50.0, 50.0, 2)
    fields = {
        "start": problem.start, "goal": problem.goal, "tf": problem.tf, "degree": problem.degree,
        "obstacles": [(o.x, o.y, o.radius) for o in problem.obstacles],
        "vmax": None if math.isinf(problem.vmax) else problem.vmax,
        "amax": None if math.isinf(problem.amax) else problem.amax,
    }
    original = ot.solve(problem, options=ot.Options(diagnose=False))
    if not original.success:
        moved = ot.solve(build(affine(fields, m, d), None, None), options=ot.Options(diagnose=False))
        assert moved.status == original.status
        return
    compare(fields, affine(fields, m, d), m, d)


SEED = 20261215


def scale_id(s, k):
    return f"s{s:g}-k{k:g}"


SCALES = [
    pytest.param(s, k, id=scale_id(s, k))
    for s, k in [
        (1.0, 1.0),
        (2.0, 1.0),
        (1.0, 3.0),
        (0.5, 0.25),
        (1e-3, 1.0),
        (1e3, 1.0),
        (1.0, 1e-2),
        (1.0, 1e2),
        (1e-3, 1e-2),
        (1e3, 1e2),
        (1e3, 1e-2),
        (1e-3, 1e2),
    ]
]


@pytest.mark.parametrize("name", ["paper1", "moving"])
@pytest.mark.parametrize("weights", ["R-only", "general"])
@pytest.mark.parametrize("s, k", SCALES)
def test_space_and_time_scaling(name, weights, s, k):
    base = base_problems()[name]
    Q = np.zeros((4, 4)) if weights == "R-only" else Q_ISOTROPIC
    R = np.eye(2) if weights == "R-only" else R_GENERAL
    compare(
        base, affine(base, np.eye(2), np.zeros(2), s, k), np.eye(2), np.zeros(2), s, k, s**2 / k**3, Q=Q, R=R
    )


# --- the certificate alone: a fixed trajectory, the problem transformed ------------------------------


def paper_solution():
    p = ot.paper_scenario(1).problem
    r = ot.solve(p)
    assert r.success
    return p, r


@pytest.mark.parametrize("offset", [1.0, 100.0, 1e3, 1e4, 1e5])
def test_certificate_is_translation_invariant(offset):
    # A fixed trajectory and its problem moved by (offset, -offset): every margin unchanged to 1e-9
    # relative, the certificate's own tolerance (the margins are "exact").
    p, r = paper_solution()
    x, y = r.x_coeffs.copy(), r.y_coeffs.copy()
    x[0] += offset
    y[0] -= offset
    moved = ot.Problem(
        start=(offset, -offset),
        goal=(1 + offset, 1 - offset),
        tf=p.tf,
        obstacles=[(o.x + offset, o.y - offset, o.radius) for o in p.obstacles],
        vmax=p.vmax,
        amax=p.amax,
    )
    c0, c1 = ot.certify(p, r.trajectory), ot.certify(moved, ot.Trajectory(x, y, p.tf))
    for a, b in zip(c0, c1):
        assert b.relative_margin == pytest.approx(a.relative_margin, rel=0, abs=1e-9), (a, b)


@pytest.mark.parametrize("offset", [1e3, 1e4, 1e5])
def test_certificate_far_from_origin_is_not_fooled(offset):
    # The paper's solution (touching obstacle 1) moved far away, obstacle radii grown by 1e-7: it
    # really enters obstacle 1 by 2e-7 relative, and the certificate must say so. (Before the centre
    # was subtracted before squaring, constraint.cpp, this reported +6.5e-6 at 1e4 m: feasible.)
    p, r = paper_solution()
    x, y = r.x_coeffs.copy(), r.y_coeffs.copy()
    x[0] += offset
    y[0] += offset
    grown = [(o.x + offset, o.y + offset, o.radius * (1 + 1e-7)) for o in p.obstacles]
    moved = ot.Problem(start=(offset, offset), goal=(1 + offset, 1 + offset), tf=p.tf, obstacles=grown)
    truth = ref.check_constraints(moved, x, y)
    assert truth[1].value < -1e-7
    c = ot.certify(moved, ot.Trajectory(x, y, p.tf))
    assert c[1].relative_margin == pytest.approx(truth[1].value, rel=0, abs=1e-9), (c[1], str(truth[1]))
    assert not c.feasible()
