"""Helpers shared by the omnitraj tests: independent numpy evaluations of trajectories and constraints.

Everything here works from the physical coefficients (ascending powers of t) with numpy.polynomial
and evaluates |p^(k)(t) - c|^2 directly, never through the library's expanded constraint
polynomials, so it is an independent check of the certificate.
"""

import numpy as np
import numpy.polynomial.polynomial as P
import omnitraj as ot
import pytest


def derivative(coeffs, t, k=0):
    """d^k/dt^k of the polynomial with coefficients `coeffs` (ascending powers of t) at t."""
    return P.polyval(t, P.polyder(np.asarray(coeffs, dtype=float), k))


def problem_like(problem, **changes):
    """A new Problem with the fields of `problem`, some of them replaced."""
    fields = {name: getattr(problem, name) for name, *_ in ot.Problem._fields}
    fields.update(changes)
    return ot.Problem(**fields)


def relative_constraints(problem, x, y):
    """name (as in the certificate) -> f(t), the relative margin of that constraint at t.

    f = (d^2 - r^2) / r^2 for an obstacle, (vmax^2 - |v|^2) / vmax^2 and (amax^2 - |a|^2) / amax^2
    for the limits that are set; >= 0 where the constraint holds.
    """
    funcs = {}
    for i, o in enumerate(problem.obstacles):
        r2 = (o.radius + problem.robot_radius) ** 2
        funcs[f"obstacle {i}"] = lambda t, o=o, r2=r2: (
            ((derivative(x, t) - o.x) ** 2 + (derivative(y, t) - o.y) ** 2 - r2) / r2
        )
    for name, k, limit in (("velocity", 1, problem.vmax), ("acceleration", 2, problem.amax)):
        if np.isfinite(limit):
            funcs[name] = lambda t, k=k, l2=limit**2: (
                (l2 - derivative(x, t, k) ** 2 - derivative(y, t, k) ** 2) / l2
            )
    return funcs


def dense_minimum(f, tf, samples=200_001, rounds=4):
    """(min, argmin) of f over [0, tf]: a dense grid, then zooming in on the grid's minimum.

    A sampled value is a real value of f, so the result can only overestimate the true minimum: a
    sampled violation is a real violation. The zoom brings the estimate of the minimum it follows
    to rounding level.
    """
    t = np.linspace(0.0, tf, samples)
    values = f(t)
    best = (float(values.min()), float(t[values.argmin()]))
    for _ in range(rounds):
        i = int(values.argmin())
        t = np.linspace(t[max(i - 1, 0)], t[min(i + 1, len(t) - 1)], 1001)
        values = f(t)
        best = min(best, (float(values.min()), float(t[values.argmin()])))
    return best


def dense_margins(problem, x, y, samples=200_001):
    """name -> (relative margin, time), the minima of relative_constraints over [0, tf]."""
    return {
        name: dense_minimum(f, problem.tf, samples) for name, f in relative_constraints(problem, x, y).items()
    }


def assert_dense_feasible(problem, x, y, tolerance=1e-9):
    """Every constraint holds to `tolerance` relative (of r^2, vmax^2, amax^2) on the dense grid."""
    margins = dense_margins(problem, x, y)
    violated = {name: m for name, m in margins.items() if m[0] < -tolerance}
    assert not violated, f"constraints violated (relative margin, time): {violated}"


def assert_certificate_matches_dense(problem, x, y, certificate, tolerance=1e-6):
    """Each certificate entry's relative margin equals the dense minimum and the value at its time."""
    funcs = relative_constraints(problem, x, y)
    dense = {name: dense_minimum(f, problem.tf)[0] for name, f in funcs.items()}
    certified = {c.name: c.relative_margin for c in certificate}
    assert certified.keys() == dense.keys()
    for c in certificate:
        assert c.relative_margin == pytest.approx(dense[c.name], rel=0, abs=tolerance), c
        assert 0.0 <= c.time <= problem.tf
        assert funcs[c.name](c.time) == pytest.approx(c.relative_margin, rel=0, abs=tolerance), c


def boundary_scale(problem):
    """The size boundary residuals are judged against [m]."""
    s, g = np.asarray(problem.start), np.asarray(problem.goal)
    return max(
        1.0, *np.abs(s[:2]), *np.abs(g[:2]), *(np.abs(s[2:]) * problem.tf), *(np.abs(g[2:]) * problem.tf)
    )


def assert_boundary_conditions(problem, x, y, tolerance=1e-9):
    """x, y meet (x, y, vx, vy) = start at t = 0 and = goal at t = tf (eqs. 3-4)."""
    atol = tolerance * boundary_scale(problem)
    for t, state in ((0.0, problem.start), (problem.tf, problem.goal)):
        got = [derivative(x, t), derivative(y, t), derivative(x, t, 1), derivative(y, t, 1)]
        np.testing.assert_allclose(got[:2], state[:2], rtol=0, atol=atol)
        np.testing.assert_allclose(
            np.multiply(got[2:], problem.tf), np.multiply(state[2:], problem.tf), rtol=0, atol=atol
        )


def eq8_cost(x, y, tf):
    """J = 1/2 integral_0^tf (x^2 + y^2 + vx^2 + vy^2 + ax^2 + ay^2) dt (eq. 8: Q = I4, R = I2), exact."""
    total = 0.0
    for c in (x, y):
        for k in range(3):
            d = P.polyder(np.asarray(c, dtype=float), k)
            total += P.polyval(tf, P.polyint(P.polymul(d, d)))
    return 0.5 * total


def passing_sides(problem, x, y, samples=20_001):
    """Per obstacle, the side it lies on at the closest approach: +1 left of the motion, -1 right.

    Two trajectories with the same sides pass the obstacles the same way (the same local optimum's class).
    """
    t = np.linspace(0.0, problem.tf, samples)
    px, py, vx, vy = derivative(x, t), derivative(y, t), derivative(x, t, 1), derivative(y, t, 1)
    sides = []
    for o in problem.obstacles:
        i = int(np.argmin((px - o.x) ** 2 + (py - o.y) ** 2))
        sides.append(int(np.sign(vx[i] * (o.y - py[i]) - vy[i] * (o.x - px[i]))))
    return sides
