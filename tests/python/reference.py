"""Independent high-precision references for the omnitraj property, invariance and precision tests.

Nothing here calls the library's evaluation, extrema or certificate code: trajectories are taken
from their monomial coefficients (ascending powers of t, as Result.x_coeffs returns them), and

* every value that a verdict rests on is computed with mpmath at REFERENCE_DPS digits from those
  double coefficients, i.e. exactly for the polynomial the doubles represent (our own evaluation
  rounds at 1e-50, far below any tolerance used);
* minima over [0, tf] are located on a dense float64 grid in normalized time tau = t / tf (the
  polynomial converted, in mpmath, to a Chebyshev series on [0, 1], so the grid evaluation is
  well conditioned at any degree and tf), then refined by bisection on the derivative and
  evaluated in mpmath. A located minimum is a true value of the polynomial, so it can only
  overestimate the true minimum: a reported violation is a real violation.

The only allowance (``representation_allowance``) is for the rounding of the output coefficients
themselves: a double a_m carries a relative error up to eps/2 even when correctly rounded, so the
polynomial the library certified (its internal Chebyshev series) and the best one monomial doubles
can represent differ by up to eps/2 * S_k in the k-th derivative, S_k = sum_m |a_m| m!/(m-k)!
t^(m-k). The allowance is ALLOWANCE_FACTOR * eps * S_k = 2 eps S_k (4 times that), carried through
the square in each constraint. Our own evaluation (mpmath, 50 digits) adds nothing measurable. The
allowance is reported beside every failure so that a verdict which rests on it is visible; it is
large exactly where the monomial form cannot carry the trajectory (high degree, long tf, large
excursions: sum |a_m tf^m| up to 1e15 was seen), and then the check is weak by necessity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np
from numpy.polynomial import chebyshev as C

REFERENCE_DPS = 50
EPS = np.finfo(float).eps
# Times eps * sum |a_m| m!/(m-k)! t^(m-k): 4 x the error of correctly rounded coefficients (eps/2).
ALLOWANCE_FACTOR = 2.0

mp = mpmath.mp


def _mpf(value) -> mpmath.mpf:
    return mpmath.mpf(float(value))


@dataclass
class Spec:
    """One constraint g(t) >= 0: obstacle (k = 0), speed (k = 1) or acceleration (k = 2) limit."""

    name: str
    order: int
    centre: tuple[float, float]
    bound2: float  # r^2 (obstacle: g = |p - c|^2 - r^2) or limit^2 (limit: g = limit^2 - |p^(k)|^2)
    sign: int  # +1 obstacle, -1 limit

    @property
    def scale(self) -> float:
        return self.bound2


def constraint_specs(problem) -> list[Spec]:
    """The problem's constraints in the certificate's order and names."""
    grown = problem.robot_radius  # every obstacle counts as its radius plus the robot's
    specs = [Spec(f"obstacle {i}", 0, (o.x, o.y), (o.radius + grown) ** 2, +1) for i, o in enumerate(problem.obstacles)]
    if math.isfinite(problem.vmax):
        specs.append(Spec("velocity", 1, (0.0, 0.0), problem.vmax**2, -1))
    if math.isfinite(problem.amax):
        specs.append(Spec("acceleration", 2, (0.0, 0.0), problem.amax**2, -1))
    return specs


class Reference:
    """x(t), y(t) from monomial coefficients in t on [0, tf], evaluated exactly (mpmath) and fast (float64)."""

    def __init__(self, x_coeffs, y_coeffs, tf, dps: int = REFERENCE_DPS):
        self.x = np.asarray(x_coeffs, dtype=float).copy()
        self.y = np.asarray(y_coeffs, dtype=float).copy()
        assert self.x.shape == self.y.shape and self.x.ndim == 1
        self.tf = float(tf)
        self.n = len(self.x) - 1
        self.dps = dps
        with mp.workdps(dps):
            tfm = _mpf(tf)
            # Coefficients in tau = t / tf: a_m tf^m, exact in mpmath.
            self._tau = [[_mpf(a) * tfm**m for m, a in enumerate(c)] for c in (self.x, self.y)]
            # Their Chebyshev series on [0, 1], computed in mpmath and rounded once.
            self._cheb = [np.array([float(v) for v in _mp_monomial_to_chebyshev01(c)]) for c in self._tau]
        self._cheb_derivs = [[c] for c in self._cheb]
        for axis in range(2):
            for _ in range(3):
                self._cheb_derivs[axis].append(C.chebder(self._cheb_derivs[axis][-1]))

    # -- float64 evaluation in tau (well conditioned), derivatives d^k/dt^k ------------------------------
    def derivative_f(self, axis: int, tau, k: int):
        """d^k/dt^k of axis 0 (x) or 1 (y) at tau = t / tf, float64 via the Chebyshev series."""
        s = 2.0 * np.asarray(tau, dtype=float) - 1.0
        # d/dtau = 2 d/ds, d/dt = d/dtau / tf
        return C.chebval(s, self._cheb_derivs[axis][k]) * (2.0 / self.tf) ** k

    # -- exact evaluation --------------------------------------------------------------------------------
    def derivative_mp(self, axis: int, tau, k: int):
        """d^k/dt^k at tau, in mpmath (exact for the double coefficients to REFERENCE_DPS digits)."""
        with mp.workdps(self.dps):
            tau = mpmath.mpf(tau)
            c = self._tau[axis]
            total = mpmath.mpf(0)
            for m in range(len(c) - 1, k - 1, -1):
                total = total * tau + c[m] * _falling(m, k)
            return total / _mpf(self.tf) ** k

    def magnitude(self, axis: int, tau: float, k: int) -> float:
        """sum_m |a_m| m!/(m-k)! t^(m-k): the size the rounding of the coefficients is relative to."""
        t = tau * self.tf
        c = np.abs(self.x if axis == 0 else self.y)
        return float(sum(c[m] * _falling(m, k) * t ** (m - k) for m in range(k, len(c))))

    # -- constraints ---------------------------------------------------------------------------------
    def g_f(self, spec: Spec, tau):
        px = self.derivative_f(0, tau, spec.order) - spec.centre[0]
        py = self.derivative_f(1, tau, spec.order) - spec.centre[1]
        return spec.sign * (px * px + py * py - spec.bound2)

    def dg_f(self, spec: Spec, tau):
        """d g / dtau, float64 (only used to locate critical points)."""
        k = spec.order
        px = self.derivative_f(0, tau, k) - spec.centre[0]
        py = self.derivative_f(1, tau, k) - spec.centre[1]
        qx = self.derivative_f(0, tau, k + 1) * self.tf
        qy = self.derivative_f(1, tau, k + 1) * self.tf
        return spec.sign * 2.0 * (px * qx + py * qy)

    def g_mp(self, spec: Spec, tau):
        with mp.workdps(self.dps):
            px = self.derivative_mp(0, tau, spec.order) - _mpf(spec.centre[0])
            py = self.derivative_mp(1, tau, spec.order) - _mpf(spec.centre[1])
            return spec.sign * (px * px + py * py - _mpf(spec.bound2))

    def representation_allowance(self, spec: Spec, tau: float, factor: float | None = None) -> float:
        """The rounding of the coefficients carried through g at tau [units of g].

        delta = factor * eps * sum_m |a_m| m!/(m-k)! t^(m-k) bounds the error of p^(k) (factor
        ALLOWANCE_FACTOR by default), and g changes by 2 |p - c| delta + 2 delta^2.
        """
        k = spec.order
        if factor is None:
            factor = ALLOWANCE_FACTOR
        delta = factor * EPS * max(self.magnitude(0, tau, k), self.magnitude(1, tau, k))
        px = abs(float(self.derivative_f(0, tau, k)) - spec.centre[0])
        py = abs(float(self.derivative_f(1, tau, k)) - spec.centre[1])
        return 2.0 * (px + py) * delta + 2.0 * delta * delta

    def minimum(self, spec: Spec, samples: int = 4001, candidates: int = 10):
        """(min g, tau of the min) over tau in [0, 1]: grid (uniform + Chebyshev points), refined, mpmath value."""
        grid = _grid(samples)
        values = self.g_f(spec, grid)
        interior = np.flatnonzero((values[1:-1] <= values[:-2]) & (values[1:-1] <= values[2:])) + 1
        picks = [0, len(grid) - 1] + sorted(interior, key=lambda i: values[i])[:candidates]
        best = None
        for i in picks:
            for tau in _refine(self, spec, grid, i):
                v = self.g_mp(spec, tau)
                if best is None or v < best[0]:
                    best = (v, tau)
        return float(best[0]), float(best[1])


def _falling(m: int, k: int) -> int:
    out = 1
    for j in range(k):
        out *= m - j
    return out


def _grid(samples: int) -> np.ndarray:
    uniform = np.linspace(0.0, 1.0, samples)
    chebyshev = 0.5 - 0.5 * np.cos(np.linspace(0.0, np.pi, samples))
    return np.unique(np.concatenate([uniform, chebyshev]))


def _refine(ref: Reference, spec: Spec, grid: np.ndarray, i: int) -> list[float]:
    """Candidate taus near grid point i: the point itself and the root of dg in its neighbourhood."""
    out = [float(grid[i])]
    lo, hi = float(grid[max(i - 1, 0)]), float(grid[min(i + 1, len(grid) - 1)])
    for a, b in ((lo, float(grid[i])), (float(grid[i]), hi)):
        if b <= a:
            continue
        da, db = float(ref.dg_f(spec, a)), float(ref.dg_f(spec, b))
        if da < 0.0 < db:
            for _ in range(80):
                m = 0.5 * (a + b)
                if m in (a, b):
                    break
                if ref.dg_f(spec, m) < 0.0:
                    a = m
                else:
                    b = m
            out.append(0.5 * (a + b))
    return out


def _mp_monomial_to_chebyshev01(c):
    """Chebyshev series on [0, 1] (in s = 2 tau - 1) of sum c_m tau^m, in mpmath arithmetic."""
    # Horner in the Chebyshev basis: r <- r * tau + c_m, tau = (T_0 + T_1) / 2.
    n = len(c)
    r = [mpmath.mpf(0)] * n
    for m in range(n - 1, -1, -1):
        nxt = [mpmath.mpf(0)] * n
        for j in range(n - 1):
            if r[j] == 0:
                continue
            nxt[j] += r[j] / 2
            if j == 0:
                nxt[1] += r[0] / 2
            else:
                nxt[j + 1] += r[j] / 4
                nxt[j - 1] += r[j] / 4
        nxt[0] += c[m]
        r = nxt
    return r


# ------------------------------------------------------------------------------------------------------
# Verdicts on a solved problem
# ------------------------------------------------------------------------------------------------------


def problem_size(problem) -> float:
    """As the library documents it: the largest of |positions|, |velocities| * tf, |accelerations|
    * tf^2 where given, and the start-goal distance."""
    s, g = np.asarray(problem.start, dtype=float), np.asarray(problem.goal, dtype=float)
    accelerations = [a for a in (problem.start_acceleration, problem.goal_acceleration) if a is not None]
    return max(
        np.hypot(*s[:2]),
        np.hypot(*g[:2]),
        np.hypot(*s[2:]) * problem.tf,
        np.hypot(*g[2:]) * problem.tf,
        np.hypot(*(g[:2] - s[:2])),
        *(np.hypot(*a) * problem.tf**2 for a in accelerations),
        1e-300,
    )


@dataclass
class Check:
    name: str
    value: float  # relative margin, >= 0 where it holds
    allowance: float  # relative allowance for the output's own rounding
    time: float
    ok: bool

    def __str__(self):
        return (
            f"{self.name}: relative {self.value:.3e} (allowance {self.allowance:.1e}) at t = {self.time:.6g}"
        )


def check_constraints(problem, x_coeffs, y_coeffs, tolerance=1e-9, samples=4001) -> list[Check]:
    """Every constraint's exact minimum over [0, tf] for the given coefficients, judged at `tolerance` relative."""
    ref = Reference(x_coeffs, y_coeffs, problem.tf)
    out = []
    for spec in constraint_specs(problem):
        value, tau = ref.minimum(spec, samples=samples)
        allowance = ref.representation_allowance(spec, tau) / spec.scale
        rel = value / spec.scale
        out.append(Check(spec.name, rel, allowance, tau * problem.tf, rel >= -tolerance - allowance))
    return out


def check_boundary(problem, x_coeffs, y_coeffs, tolerance=1e-9) -> list[Check]:
    """The boundary conditions (states, and accelerations where given), residuals times tf^k for
    the k-th derivative, relative to the problem size."""
    ref = Reference(x_coeffs, y_coeffs, problem.tf)
    size = problem_size(problem)
    out = []
    ends = ((0.0, problem.start, problem.start_acceleration, "start"), (1.0, problem.goal, problem.goal_acceleration, "goal"))
    for tau, state, acceleration, label in ends:
        targets = [(0, 0, state[0], "x"), (1, 0, state[1], "y"), (0, 1, state[2], "vx"), (1, 1, state[3], "vy")]
        if acceleration is not None:
            targets += [(0, 2, acceleration[0], "ax"), (1, 2, acceleration[1], "ay")]
        for axis, k, target, name in targets:
            got = ref.derivative_mp(axis, tau, k)
            residual = float(abs(got - _mpf(target))) * problem.tf**k / size
            allowance = ALLOWANCE_FACTOR * EPS * ref.magnitude(axis, tau, k) * problem.tf**k / size
            out.append(Check(f"{label} {name}", -residual, allowance, tau * problem.tf, residual <= tolerance + allowance))
    return out


def assert_solution_valid(problem, x_coeffs, y_coeffs, tolerance=1e-9):
    bad = [c for c in check_constraints(problem, x_coeffs, y_coeffs, tolerance) if not c.ok]
    bad += [c for c in check_boundary(problem, x_coeffs, y_coeffs, tolerance) if not c.ok]
    assert not bad, "false 'solved': " + "; ".join(map(str, bad)) + f"\nproblem: {describe_problem(problem)}"


def describe_problem(problem) -> str:
    """A reproducer: the Python expression that builds the problem (repr(Problem) evaluates back)."""
    return "omnitraj." + repr(problem).replace("Obstacle(", "omnitraj.Obstacle(")


# ------------------------------------------------------------------------------------------------------
# High-precision minimum of a constraint polynomial (for the extrema tests)
# ------------------------------------------------------------------------------------------------------


def _mp_mul(p, q):
    out = [mpmath.mpf(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def _mp_der(p):
    return [m * p[m] for m in range(1, len(p))] or [mpmath.mpf(0)]


def _mp_eval(p, x):
    total = mpmath.mpf(0)
    for c in reversed(p):
        total = total * x + c
    return total


def constraint_polynomial_mp(problem, x_coeffs, y_coeffs, spec: Spec, dps=REFERENCE_DPS):
    """g(tau) in ascending powers of tau = t / tf, in mpmath, exact for the double coefficients.

    Also returns the polynomial's size: the largest value over [0, 1] of the sum of the magnitudes of
    its terms, |p^(k) - c|^2 + bound^2 (what rounding in forming g is relative to).
    """
    tf = problem.tf
    with mp.workdps(dps):
        tfm = _mpf(tf)
        axes = [[_mpf(a) * tfm**m for m, a in enumerate(c)] for c in (x_coeffs, y_coeffs)]
        for _ in range(spec.order):
            axes = [_mp_der(p) for p in axes]
        scale = tfm ** (-2 * spec.order)
        shifted = [list(p) for p in axes]
        shifted[0][0] -= _mpf(spec.centre[0])
        shifted[1][0] -= _mpf(spec.centre[1])
        square = [a + b for a, b in zip(_mp_mul(shifted[0], shifted[0]), _mp_mul(shifted[1], shifted[1]))]
        g = [spec.sign * v * scale for v in square]
        g[0] -= spec.sign * _mpf(spec.bound2)
    grid = np.linspace(0.0, 1.0, 2001)
    ref = Reference(x_coeffs, y_coeffs, tf)
    px = ref.derivative_f(0, grid, spec.order) - spec.centre[0]
    py = ref.derivative_f(1, grid, spec.order) - spec.centre[1]
    size = float(np.max(px * px + py * py)) + spec.bound2
    return g, size


def mp_minimum(g, dps=REFERENCE_DPS, grid=4001):
    """(min, argmin) over tau in [0, 1] of the mpmath polynomial g (ascending powers), at `dps` digits.

    Candidates: both ends, the real roots of g' in [0, 1] and the local minima of a dense grid, each
    polished by Newton's method on g' in mpmath. The roots come from mpmath.polyroots (high precision,
    so clustered and multiple roots are found) up to degree 24 of g', beyond that from numpy's
    Chebyshev roots of g' (the series computed in mpmath), which the grid and Newton polish back up.
    """
    with mp.workdps(dps):
        d = _mp_der(g)
        dd = _mp_der(d)
        cands = [mpmath.mpf(0), mpmath.mpf(1)]
        if len(d) >= 2 and any(v != 0 for v in d[1:]):
            while d[-1] == 0:
                d.pop()
            if len(d) - 1 <= 24:
                with mp.workdps(dps * 2):
                    roots = mpmath.polyroots(d, maxsteps=500, extraprec=4 * dps, asc=True)
                cands += [mpmath.re(z) for z in roots if abs(mpmath.im(z)) < mpmath.mpf(10) ** (-dps // 4)]
            else:
                series = np.array([float(v) for v in _mp_monomial_to_chebyshev01(d)])
                for z in C.chebroots(series):
                    if abs(z.imag) < 1e-3:
                        cands.append(mpmath.mpf(0.5 * (float(z.real) + 1.0)))
        taus = np.linspace(0.0, 1.0, grid)
        # float grid for local minima (from the mpmath coefficients converted to Chebyshev once)
        gseries = np.array([float(v) for v in _mp_monomial_to_chebyshev01(g)])
        gv = C.chebval(2.0 * taus - 1.0, gseries)
        interior = np.flatnonzero((gv[1:-1] <= gv[:-2]) & (gv[1:-1] <= gv[2:])) + 1
        cands += [mpmath.mpf(float(taus[i])) for i in interior]
        best = None
        for x in cands:
            if not (-1e-9 <= x <= 1 + 1e-9):
                continue
            x = min(max(x, mpmath.mpf(0)), mpmath.mpf(1))
            v = _mp_eval(g, x)
            if best is None or v < best[0]:
                best = (v, x)
            for _ in range(60):  # Newton on g', kept only while it helps and stays inside
                slope = _mp_eval(dd, x)
                if slope == 0:
                    break
                nxt = x - _mp_eval(d, x) / slope
                if not (0 <= nxt <= 1) or abs(_mp_eval(d, nxt)) >= abs(_mp_eval(d, x)):
                    break
                x = nxt
            v = _mp_eval(g, x)
            if best is None or v < best[0]:
                best = (v, x)
        return best
