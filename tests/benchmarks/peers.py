"""omnitraj's problem as a reduced NLP built with numpy, and the two peer solvers of bench_peers.py.

Variables. z = (alpha_4..alpha_n, beta_4..beta_n): the free coefficients of x and y in NORMALIZED time
tau = t / tf in [0, 1], x(t) = sum_k alpha_k tau^k, y(t) = sum_k beta_k tau^k. So alpha_k = a_k tf^k: a
diagonal rescaling of the paper's a_4..a_n, b_4..b_n (z = 0 is the same zero start) that keeps the
matrices well conditioned at degree 12. The boundary states fix alpha_0..alpha_3 and beta_0..beta_3 as
affine functions of z.

Cost. J = 1/2 int_0^tf (X'QX + U'RU) dt with X = (x, y, vx, vy), U = (ax, ay) is an exact quadratic
0.5 z'Hz + g'z + c: every signal is a polynomial whose coefficients are linear in z, and
int_0^1 tau^k tau^l dtau = 1 / (k + l + 1).

Constraints. Sampled at N uniform times tau_j = j / (N - 1) (both ends included):
(x - xc_i)^2 + (y - yc_i)^2 >= r_i^2 per obstacle, |v|^2 <= vmax^2, |a|^2 <= amax^2.
"""

import math
from dataclasses import dataclass

import casadi
import numpy as np
import omnitraj
from scipy.optimize import minimize


@dataclass
class Outcome:
    """What one solve produced, in a form shared by every method."""

    status: str  # "solved", or the solver's own word for how it stopped
    trajectory: "omnitraj.Trajectory"
    cost: float  # J as the solver reports it
    iterations: object  # int, or None where the solver does not report it


def _axis_map(n, tf, p0, v0, pf, vf):
    """Affine map alpha = E w + e from the free coefficients w = alpha_4..alpha_n of one axis."""
    E = np.zeros((n + 1, n - 3))
    e = np.zeros(n + 1)
    # x(0) = alpha_0, dx/dt(0) = alpha_1 / tf, x(tf) = sum alpha_k, dx/dt(tf) = sum k alpha_k / tf.
    # With r0 = alpha_2 + alpha_3 and r1 = 2 alpha_2 + 3 alpha_3: alpha_2 = 3 r0 - r1, alpha_3 = r1 - 2 r0.
    r0, r1 = pf - p0 - tf * v0, tf * (vf - v0)
    e[:4] = (p0, tf * v0, 3 * r0 - r1, r1 - 2 * r0)
    for j, k in enumerate(range(4, n + 1)):
        E[k, j] = 1.0
        E[2, j] = k - 3.0  # d alpha_2 / d alpha_k = -3 + k
        E[3, j] = 2.0 - k  # d alpha_3 / d alpha_k = -k + 2
    return E, e


class ReducedProblem:
    """The NLP in z for one omnitraj.Problem: exact quadratic cost and sampled constraint maps."""

    def __init__(self, problem):
        self.problem = problem
        n, tf = problem.degree, problem.tf
        self.degree, self.tf = n, tf
        self.free = n - 3  # free coefficients per axis
        self.nz = 2 * self.free
        start, goal = np.asarray(problem.start), np.asarray(problem.goal)
        Ex, ex = _axis_map(n, tf, start[0], start[2], goal[0], goal[2])
        Ey, ey = _axis_map(n, tf, start[1], start[3], goal[1], goal[3])
        # c = (alpha_0..alpha_n, beta_0..beta_n) = E z + e
        self.E = np.block([[Ex, np.zeros_like(Ey)], [np.zeros_like(Ex), Ey]])
        self.e = np.concatenate([ex, ey])

        m = n + 1
        D = np.zeros((m, m))  # d/dtau on ascending coefficients
        for k in range(1, m):
            D[k - 1, k] = k
        Z, I = np.zeros((m, m)), np.eye(m)
        # The six signals (x, y, vx, vy, ax, ay) in physical units as maps from c to tau-coefficients.
        self.signals = [
            np.hstack([I, Z]),
            np.hstack([Z, I]),
            np.hstack([D / tf, Z]),
            np.hstack([Z, D / tf]),
            np.hstack([D @ D / tf**2, Z]),
            np.hstack([Z, D @ D / tf**2]),
        ]
        self.H, self.g, self.c = self._cost_matrices(np.asarray(problem.Q), np.asarray(problem.R))

    def _cost_matrices(self, Q, R):
        m = self.degree + 1
        k = np.arange(m)
        gram = 1.0 / (k[:, None] + k[None, :] + 1)  # int_0^1 tau^k tau^l dtau
        W = np.zeros((6, 6))
        W[:4, :4], W[4:, 4:] = Q, R
        Hc = np.zeros((2 * m, 2 * m))
        for i in range(6):
            for j in range(6):
                if W[i, j] != 0.0:
                    Hc += W[i, j] * self.signals[i].T @ gram @ self.signals[j]
        Hc = 0.5 * self.tf * (Hc + Hc.T)  # dt = tf dtau; symmetrized
        H = self.E.T @ Hc @ self.E
        return 0.5 * (H + H.T), self.E.T @ Hc @ self.e, 0.5 * self.e @ Hc @ self.e

    def cost(self, z):
        return 0.5 * z @ self.H @ z + self.g @ z + self.c

    def cost_and_gradient(self, z):
        Hz = self.H @ z
        return 0.5 * z @ Hz + self.g @ z + self.c, Hz + self.g

    def trajectory(self, z):
        """omnitraj.Trajectory in physical time: a_k = alpha_k / tf^k, a_0..a_3 from the boundary states."""
        c = self.E @ np.asarray(z, dtype=float) + self.e
        m = self.degree + 1
        scale = self.tf ** -np.arange(m, dtype=float)
        return omnitraj.Trajectory(c[:m] * scale, c[m:] * scale, self.tf)

    def sampled(self, N):
        return SampledConstraints(self, N)


class SampledConstraints:
    """x, y, vx, vy, ax, ay at N uniform times as affine maps A z + b; the constraint values and Jacobian."""

    def __init__(self, reduced, N):
        self.N = N
        tau = np.linspace(0.0, 1.0, N)
        V = np.vander(tau, reduced.degree + 1, increasing=True)
        # (A, b) per signal: values at the samples = A z + b.
        self.maps = [(V @ S @ reduced.E, V @ S @ reduced.e) for S in reduced.signals]
        p = reduced.problem
        self.obstacles = [(o.x, o.y, o.radius) for o in p.obstacles]
        self.vmax = p.vmax if math.isfinite(p.vmax) else None
        self.amax = p.amax if math.isfinite(p.amax) else None

    def signals(self, z):
        return [A @ z + b for A, b in self.maps]

    def bounds(self):
        """(lower, upper) of the constraint vector in the form squared clearance >= r^2, |v|^2 <= vmax^2, ..."""
        lower, upper = [], []
        for _, _, r in self.obstacles:
            lower.append(np.full(self.N, r * r))
            upper.append(np.full(self.N, np.inf))
        for limit in (self.vmax, self.amax):
            if limit is not None:
                lower.append(np.full(self.N, -np.inf))
                upper.append(np.full(self.N, limit * limit))
        return (np.concatenate(lower), np.concatenate(upper)) if lower else (np.zeros(0), np.zeros(0))

    def slack(self, z):
        """Constraint values in the form >= 0 (for SLSQP): d^2 - r^2, vmax^2 - |v|^2, amax^2 - |a|^2."""
        x, y, vx, vy, ax, ay = self.signals(z)
        parts = [(x - xc) ** 2 + (y - yc) ** 2 - r * r for xc, yc, r in self.obstacles]
        if self.vmax is not None:
            parts.append(self.vmax**2 - vx**2 - vy**2)
        if self.amax is not None:
            parts.append(self.amax**2 - ax**2 - ay**2)
        return np.concatenate(parts) if parts else np.zeros(0)

    def slack_jacobian(self, z):
        (Ax, _), (Ay, _), (Avx, _), (Avy, _), (Aax, _), (Aay, _) = self.maps
        x, y, vx, vy, ax, ay = self.signals(z)
        rows = [2 * (x - xc)[:, None] * Ax + 2 * (y - yc)[:, None] * Ay for xc, yc, _ in self.obstacles]
        if self.vmax is not None:
            rows.append(-2 * vx[:, None] * Avx - 2 * vy[:, None] * Avy)
        if self.amax is not None:
            rows.append(-2 * ax[:, None] * Aax - 2 * ay[:, None] * Aay)
        return np.vstack(rows) if rows else np.zeros((0, len(z)))


# ---------------------------------------------------------------------------------------------------
# Peer 1: CasADi + Ipopt


class CasadiPeer:
    """casadi.nlpsol('s', 'ipopt', ...) built once (outside the timing); solve() is the timed call."""

    def __init__(self, reduced, N, max_wall_time=None):
        self.reduced = reduced
        sampled = reduced.sampled(N)
        z = casadi.SX.sym("z", reduced.nz)
        x, y, vx, vy, ax, ay = [casadi.mtimes(casadi.DM(A), z) + casadi.DM(b) for A, b in sampled.maps]
        parts = [(x - xc) ** 2 + (y - yc) ** 2 for xc, yc, _ in sampled.obstacles]
        if sampled.vmax is not None:
            parts.append(vx**2 + vy**2)
        if sampled.amax is not None:
            parts.append(ax**2 + ay**2)
        H, g = casadi.DM(reduced.H), casadi.DM(reduced.g)
        objective = 0.5 * casadi.mtimes([z.T, H, z]) + casadi.mtimes(g.T, z) + reduced.c
        nlp = {"x": z, "f": objective, "g": casadi.vertcat(*parts)}
        options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"}
        if max_wall_time is not None:
            options["ipopt.max_wall_time"] = float(max_wall_time)
        self.solver = casadi.nlpsol("s", "ipopt", nlp, options)
        self.lbg, self.ubg = sampled.bounds()
        self.z0 = np.zeros(reduced.nz)

    def solve(self):
        return self.solver(x0=self.z0, lbg=self.lbg, ubg=self.ubg)

    def outcome(self, solution):
        stats = self.solver.stats()
        z = np.asarray(solution["x"]).ravel()
        status = "solved" if stats.get("success") else str(stats.get("return_status", "failed"))
        return Outcome(status, self.reduced.trajectory(z), float(solution["f"]), stats.get("iter_count"))


# ---------------------------------------------------------------------------------------------------
# Peer 2: SciPy SLSQP


class SlsqpPeer:
    """scipy.optimize.minimize(method='SLSQP') with analytic cost gradient and a vectorized constraint
    with its Jacobian; SciPy's default options (maxiter 100, ftol 1e-6)."""

    def __init__(self, reduced, N):
        self.reduced = reduced
        self.sampled = reduced.sampled(N)
        self.constraints = [{"type": "ineq", "fun": self.sampled.slack, "jac": self.sampled.slack_jacobian}]
        self.z0 = np.zeros(reduced.nz)

    def solve(self):
        return minimize(self.reduced.cost_and_gradient, self.z0, jac=True, method="SLSQP",
                        constraints=self.constraints)

    def outcome(self, result):
        status = "solved" if result.success else str(result.message)
        return Outcome(status, self.reduced.trajectory(result.x), float(result.fun), int(result.nit))


# ---------------------------------------------------------------------------------------------------
# CasADi + Ipopt in a changing world: moving (or growing) circles, walls and bounds, sampled


def casadi_world_constraints(reduced, N, z):
    """(g, lbg, ubg) for casadi.nlpsol: every constraint of reduced.problem at N uniform times as a
    CasADi expression in z, the form a CasADi user writes:

      moving circle  |p(t_j) - c(t_j)|^2 >= (r + growth t_j + robot_radius)^2, c(t) = (x + vx t, y + vy t)
      wall           |p - q|^2 >= (clearance + robot_radius)^2, q = a + s (b - a) the nearest point of
                     the segment, s the projection parameter clamped to [0, 1] with fmin/fmax
      bounds         xmin + robot_radius <= x <= xmax - robot_radius, and so for y
      limits         |v|^2 <= vmax^2, |a|^2 <= amax^2
    """
    problem = reduced.problem
    sampled = reduced.sampled(N)
    t = reduced.tf * np.linspace(0.0, 1.0, N)
    x, y, vx, vy, ax, ay = [casadi.mtimes(casadi.DM(A), z) + casadi.DM(b) for A, b in sampled.maps]
    parts, lower, upper = [], [], []

    def add(expression, lo, hi):
        parts.append(expression)
        lower.append(np.broadcast_to(lo, (N,)))
        upper.append(np.broadcast_to(hi, (N,)))

    rr = problem.robot_radius
    for o in problem.obstacles:
        if o.path is not None:
            raise ValueError("casadi_world_constraints: obstacles that follow a path are not sampled here")
        cx, cy = casadi.DM(o.x + o.vx * t), casadi.DM(o.y + o.vy * t)
        add((x - cx) ** 2 + (y - cy) ** 2, (o.radius + o.growth * t + rr) ** 2, np.inf)
    for w in problem.walls:
        dx, dy = w.x2 - w.x1, w.y2 - w.y1
        length2 = dx * dx + dy * dy
        if length2 > 0.0:
            s = casadi.fmin(casadi.fmax(((x - w.x1) * dx + (y - w.y1) * dy) / length2, 0.0), 1.0)
        else:
            s = 0.0 * x  # a point: its one end is the nearest point
        add((x - w.x1 - s * dx) ** 2 + (y - w.y1 - s * dy) ** 2, (w.clearance + rr) ** 2, np.inf)
    if problem.bounds is not None:
        xmin, ymin, xmax, ymax = np.asarray(problem.bounds, dtype=float)
        add(x, xmin + rr, xmax - rr)
        add(y, ymin + rr, ymax - rr)
    if sampled.vmax is not None:
        add(vx**2 + vy**2, -np.inf, sampled.vmax**2)
    if sampled.amax is not None:
        add(ax**2 + ay**2, -np.inf, sampled.amax**2)
    if not parts:
        return casadi.SX(0, 1), np.zeros(0), np.zeros(0)
    return casadi.vertcat(*parts), np.concatenate(lower), np.concatenate(upper)


class CasadiWorldPeer(CasadiPeer):
    """CasadiPeer on casadi_world_constraints: moving circles, walls and bounds as well as static circles
    (where it has only static circles it builds the same NLP as CasadiPeer)."""

    def __init__(self, reduced, N, max_wall_time=None):
        self.reduced = reduced
        z = casadi.SX.sym("z", reduced.nz)
        constraints, self.lbg, self.ubg = casadi_world_constraints(reduced, N, z)
        H, g = casadi.DM(reduced.H), casadi.DM(reduced.g)
        objective = 0.5 * casadi.mtimes([z.T, H, z]) + casadi.mtimes(g.T, z) + reduced.c
        options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"}
        if max_wall_time is not None:
            options["ipopt.max_wall_time"] = float(max_wall_time)
        self.solver = casadi.nlpsol("s", "ipopt", {"x": z, "f": objective, "g": constraints}, options)
        self.z0 = np.zeros(reduced.nz)


# ---------------------------------------------------------------------------------------------------
# CasADi + Ipopt in a replanning loop


class CasadiReplanPeer:
    """A replanning loop's NLP as a CasADi user writes it: built once per degree, the start state,
    start acceleration, goal, tf and the obstacles' positions and velocities as parameters.

    Variables: the coefficients alpha_0..alpha_n, beta_0..beta_n of x and y in normalized time
    tau = t / tf, the boundary states as equality constraints (x, v and a at the start; x and v at the
    goal). Cost: 1/2 int (|v|^2 + |a|^2) dt (Q = diag(0, 0, 1, 1), R = I2) exactly (the Gram matrix
    of the monomials). Constraints sampled at N uniform times: each moving circle
    |p - c(t)|^2 >= radius^2, the field's bounds shrunk by robot_radius, |v|^2 <= vmax^2 and
    |a|^2 <= amax^2. solve() warm-starts Ipopt from a given trajectory (for example the last plan's
    tail) and from the last call's multipliers."""

    def __init__(self, degree, obstacles, radius, robot_radius, bounds, vmax, amax, N, max_wall_time):
        n = degree
        self.degree, self.count = n, obstacles
        alpha, beta = casadi.SX.sym("alpha", n + 1), casadi.SX.sym("beta", n + 1)
        start, acceleration, goal = casadi.SX.sym("start", 4), casadi.SX.sym("a0", 2), casadi.SX.sym("goal", 4)
        tf, world = casadi.SX.sym("tf"), casadi.SX.sym("obstacles", 4 * obstacles)
        k = np.arange(n + 1)
        D = np.zeros((n + 1, n + 1))  # d/dtau on ascending coefficients
        D[k[:-1], k[1:]] = k[1:]
        gram = casadi.DM(1.0 / (k[:, None] + k[None, :] + 1))
        D = casadi.DM(D)

        def quadratic(c):
            return casadi.mtimes([c.T, gram, c])

        cost = 0.0
        for c in (alpha, beta):
            dc = casadi.mtimes(D, c)
            cost += quadratic(dc) / tf**2 + quadratic(casadi.mtimes(D, dc)) / tf**4
        cost = 0.5 * tf * cost

        ones = casadi.DM.ones(n + 1)
        g, lower, upper = [], [], []

        def add(expression, lo, hi):
            g.append(expression)
            lower.append(np.full(expression.shape[0], lo))
            upper.append(np.full(expression.shape[0], hi))

        for c, p0, v0, a0, pf, vf in ((alpha, start[0], start[2], acceleration[0], goal[0], goal[2]),
                                      (beta, start[1], start[3], acceleration[1], goal[1], goal[3])):
            add(casadi.vertcat(c[0] - p0, c[1] - v0 * tf, 2 * c[2] - a0 * tf**2,
                               casadi.dot(ones, c) - pf, casadi.dot(casadi.DM(k), c) - vf * tf), 0.0, 0.0)
        tau = np.linspace(0.0, 1.0, N)
        V = casadi.DM(tau[:, None] ** k[None, :])  # rows: tau_j^k
        x, y = casadi.mtimes(V, alpha), casadi.mtimes(V, beta)
        vx, vy = casadi.mtimes(V, casadi.mtimes(D, alpha)) / tf, casadi.mtimes(V, casadi.mtimes(D, beta)) / tf
        ax = casadi.mtimes(V, casadi.mtimes(D, casadi.mtimes(D, alpha))) / tf**2
        ay = casadi.mtimes(V, casadi.mtimes(D, casadi.mtimes(D, beta))) / tf**2
        t = tf * casadi.DM(tau)
        for i in range(obstacles):
            ox, oy, ovx, ovy = world[4 * i], world[4 * i + 1], world[4 * i + 2], world[4 * i + 3]
            add((x - ox - ovx * t) ** 2 + (y - oy - ovy * t) ** 2, (radius + robot_radius) ** 2, np.inf)
        xmin, ymin, xmax, ymax = bounds
        add(x, xmin + robot_radius, xmax - robot_radius)
        add(y, ymin + robot_radius, ymax - robot_radius)
        add(vx**2 + vy**2, -np.inf, vmax**2)
        add(ax**2 + ay**2, -np.inf, amax**2)
        options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                   "ipopt.max_wall_time": float(max_wall_time), "ipopt.warm_start_init_point": "yes"}
        nlp = {"x": casadi.vertcat(alpha, beta), "p": casadi.vertcat(start, acceleration, goal, tf, world),
               "f": cost, "g": casadi.vertcat(*g)}
        self.solver = casadi.nlpsol("replan", "ipopt", nlp, options)
        self.lbg, self.ubg = np.concatenate(lower), np.concatenate(upper)
        self.lam_g = np.zeros(self.lbg.size)

    def solve(self, start, acceleration, goal, tf, obstacles, guess):
        """One plan: Outcome with the trajectory in physical time; obstacles: rows (x, y, vx, vy) at
        t = 0; guess: an omnitraj.Trajectory of duration tf to start from."""
        k = np.arange(self.degree + 1)
        x0 = np.concatenate([guess.x_coeffs * tf**k, guess.y_coeffs * tf**k])
        p = np.concatenate([start, acceleration, goal, [tf], np.asarray(obstacles, dtype=float).ravel()])
        solution = self.solver(x0=x0, p=p, lbg=self.lbg, ubg=self.ubg, lam_g0=self.lam_g)
        stats = self.solver.stats()
        self.lam_g = np.asarray(solution["lam_g"]).ravel()
        c = np.asarray(solution["x"]).ravel()
        m = self.degree + 1
        trajectory = omnitraj.Trajectory(c[:m] / tf**k, c[m:] / tf**k, tf)
        status = "solved" if stats.get("success") else str(stats.get("return_status", "failed"))
        return Outcome(status, trajectory, float(solution["f"]), stats.get("iter_count"))
