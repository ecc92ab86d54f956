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


def centre_of(obstacle, t):
    """An obstacle's centre at times t, from its own fields: (x + vx t, y + vy t), or its path's
    polynomial (numpy, from the coefficients) and past the path's duration its end state moving on."""
    t = np.asarray(t, dtype=float)
    if obstacle.path is None:
        return obstacle.x + obstacle.vx * t, obstacle.y + obstacle.vy * t
    path, end = obstacle.path, obstacle.path.duration
    inside = np.minimum(t, end)
    beyond = np.maximum(t - end, 0.0)
    return tuple(
        derivative(c, inside) + beyond * derivative(c, end, 1) for c in (path.x_coeffs, path.y_coeffs)
    )


def grown_by(obstacle, t):
    """How much an obstacle's radius has grown by time t [s] (an array, or a scalar of any type):
    growth min(t, growth_until)."""
    if obstacle.growth_until is None:
        return obstacle.growth * t
    return obstacle.growth * (np.minimum(t, obstacle.growth_until) if isinstance(t, np.ndarray) else min(t, obstacle.growth_until))


def segment_distance(px, py, wall):
    """Distance from points (px, py) to a wall's segment [m]."""
    ax, ay, dx, dy = wall.x1, wall.y1, wall.x2 - wall.x1, wall.y2 - wall.y1
    length2 = dx * dx + dy * dy
    s = np.clip(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) if length2 > 0 else 0.0
    return np.hypot(px - ax - s * dx, py - ay - s * dy)


def relative_constraints(problem, x, y):
    """name (as in the certificate) -> f(t), the relative margin of that constraint at t.

    f = (d^2 - r^2) / R^2 for an obstacle (d from its centre at t, r its radius at t and R at tf,
    the robot's radius included), (d^2 - c^2) / c^2 for a wall (d to its segment, c its clearance
    plus the robot's radius), the distance inside a bound over the bounds' larger side, and
    (vmax^2 - |v|^2) / vmax^2 and (amax^2 - |a|^2) / amax^2 for the limits that are set; >= 0
    where the constraint holds.
    """
    funcs = {}
    grown = problem.robot_radius
    for i, o in enumerate(problem.obstacles):
        r0 = o.radius + grown

        def obstacle(t, o=o, r0=r0, largest=r0 + grown_by(o, problem.tf)):
            cx, cy = centre_of(o, t)
            return ((derivative(x, t) - cx) ** 2 + (derivative(y, t) - cy) ** 2 - (r0 + grown_by(o, t)) ** 2) / largest**2

        funcs[f"obstacle {i}"] = obstacle
    for i, w in enumerate(problem.walls):
        c = w.clearance + grown
        funcs[f"wall {i}"] = lambda t, w=w, c=c: (segment_distance(derivative(x, t), derivative(y, t), w) ** 2 - c**2) / c**2
    if problem.bounds is not None:
        xmin, ymin, xmax, ymax = problem.bounds
        size = max(xmax - xmin, ymax - ymin)
        for name, coeffs, low, high in (("x", x, xmin, xmax), ("y", y, ymin, ymax)):
            funcs[f"bound {name}min"] = lambda t, c=coeffs, low=low: (derivative(c, t) - low - grown) / size
            funcs[f"bound {name}max"] = lambda t, c=coeffs, high=high: (high - grown - derivative(c, t)) / size
        order = ["bound xmin", "bound ymin", "bound xmax", "bound ymax"]  # the certificate's order
        funcs.update({name: funcs.pop(name) for name in order})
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


def assert_certificate_matches_dense(problem, x, y, certificate, tolerance=1e-6, samples=200_001):
    """Each certificate entry's relative margin equals the dense minimum and the value at its time."""
    funcs = relative_constraints(problem, x, y)
    dense = {name: dense_minimum(f, problem.tf, samples)[0] for name, f in funcs.items()}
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
    """Per obstacle, the side it lies on at the closest approach: +1 left of the motion relative to it
    (of the motion itself for a static one), -1 right.

    Two trajectories with the same sides pass the obstacles the same way (the same local optimum's class).
    """
    t = np.linspace(0.0, problem.tf, samples)
    px, py, vx, vy = derivative(x, t), derivative(y, t), derivative(x, t, 1), derivative(y, t, 1)
    sides = []
    for o in problem.obstacles:
        cx, cy = (np.broadcast_to(c, t.shape) for c in centre_of(o, t))
        ux, uy = vx - np.gradient(cx, t), vy - np.gradient(cy, t)
        i = int(np.argmin((px - cx) ** 2 + (py - cy) ** 2))
        sides.append(int(np.sign(ux[i] * (cy[i] - py[i]) - uy[i] * (cx[i] - px[i]))))
    return sides
