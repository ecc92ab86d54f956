"""Numerical robustness of the exact extrema behind omnitraj.certify, against a 50-digit reference.

Each case is a trajectory built from coefficients in normalized time tau = t / tf (converted to the
physical a_m = c_m / tf^m that omnitraj.Trajectory takes) and a problem whose constraint
polynomial g(tau) has a known awkward shape:

* double, triple and clustered roots of g' (flat minima, several critical points within 1e-6);
* two minima nearly tied (the certificate must pick the lower one);
* minima at the interval's ends, with g' = 0 there or just outside;
* nearly constant g (a margin that is a tiny difference of large terms);
* degree-24 trajectories, whose constraint polynomials have degree 48, including equioscillating
  ones (25 tied extrema) and long and short tf (coefficients a_m spanning 1e-72..1e72).

Reference (reference.mp_minimum): g formed in mpmath from the double coefficients, its minimum over
[0, 1] from the roots of g' (mpmath.polyroots at 100 digits, or numpy's Chebyshev roots polished by
Newton's method in mpmath beyond degree 24), both ends and a dense grid.

Tolerances: |c.margin - reference| <= MARGIN_TOL * size + conversion, where size is the largest
value over [0, tf] of |p^(k) - c|^2 + bound^2 (the terms the library sums to form g, so this is
1e-10 of what rounding is relative to), and conversion = 2 |p^(k) - c|_1 * eps * S + 2 (eps S)^2,
S = sum_m |a_m| m!/(m-k)! t^(m-k) at the minimum: the library must convert the monomial input to
its Chebyshev form in double precision, which no algorithm does better than eps relative to the
monomial terms. For well-scaled input (all but test_degree24_ill_conditioned_input) conversion is
far below MARGIN_TOL * size. Time: the value of g at c.time is within the same tolerance of the
minimum (c.time is a minimizer to that tolerance: at flat or tied minima the minimizer is not well
determined); where the minimum is simple and not tied, also |c.time - reference time| <= TIME_TOL * tf.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import omnitraj as ot
import pytest
import reference as ref
from numpy.polynomial import chebyshev as C
from numpy.polynomial import polynomial as P

MARGIN_TOL = 1e-10
TIME_TOL = 1e-7
DPS = 50


def physical(tau_coeffs, tf):
    """a_m = c_m / tf^m: coefficients in t from coefficients in tau = t / tf."""
    c = np.asarray(tau_coeffs, dtype=float)
    return c / float(tf) ** np.arange(len(c))


def pad(c, degree):
    c = np.asarray(c, dtype=float)
    return np.r_[c, np.zeros(degree + 1 - len(c))]


def cheb01(coeffs):
    """Ascending powers of tau of the Chebyshev series sum coeffs[k] T_k(2 tau - 1)."""
    return P.polycompose(C.cheb2poly(coeffs), [-1.0, 2.0]) if hasattr(P, "polycompose") else _compose(coeffs)


def _compose(coeffs):
    # sum c_k T_k(s), s = 2 tau - 1, in powers of tau
    s = np.array([-1.0, 2.0])
    t_prev, t_cur = np.array([1.0]), s.copy()
    out = coeffs[0] * t_prev
    if len(coeffs) > 1:
        out = P.polyadd(out, coeffs[1] * t_cur)
    for k in range(2, len(coeffs)):
        t_prev, t_cur = t_cur, P.polysub(2 * P.polymul(s, t_cur), t_prev)
        out = P.polyadd(out, coeffs[k] * t_cur)
    return out


def endpoint_state(coeffs, tf):
    c = np.asarray(coeffs)
    return P.polyval(tf, c), P.polyval(tf, P.polyder(c))


def problem_for(x, y, tf, obstacles=(), vmax=None, amax=None, degree=None):
    """A valid Problem whose boundary states are the trajectory's own (so only the constraints matter)."""
    start = (x[0], y[0], x[1] if len(x) > 1 else 0.0, y[1] if len(y) > 1 else 0.0)
    gx, gvx = endpoint_state(x, tf)
    gy, gvy = endpoint_state(y, tf)
    return ot.Problem(
        start=start,
        goal=(gx, gy, gvx, gvy),
        tf=tf,
        obstacles=list(obstacles),
        vmax=vmax,
        amax=amax,
        degree=max(4, min(32, degree or len(x) - 1)),
    )


def check(problem, x, y, simple=(), label=""):
    """Compares every certificate entry with the reference; `simple`: names whose minimum is simple and untied."""
    t = ot.Trajectory(np.asarray(x, float), np.asarray(y, float), problem.tf)
    cert = ot.certify(problem, t)
    specs = {s.name: s for s in ref.constraint_specs(problem)}
    assert [c.name for c in cert] == list(specs)
    report = []
    e = ref.Reference(t.x_coeffs, t.y_coeffs, problem.tf)
    for c in cert:
        g, size = ref.constraint_polynomial_mp(problem, t.x_coeffs, t.y_coeffs, specs[c.name], dps=DPS)
        value, tau = ref.mp_minimum(g, dps=DPS)
        value, tau = float(value), float(tau)
        with mpmath.mp.workdps(DPS):
            at_time = float(ref._mp_eval(g, mpmath.mpf(c.time) / mpmath.mpf(problem.tf)))
        conversion = max(  # at both candidate minimizers: the library's and the reference's
            e.representation_allowance(specs[c.name], tau, factor=1.0),
            e.representation_allowance(specs[c.name], c.time / problem.tf, factor=1.0),
        )
        tolerance = MARGIN_TOL * size + conversion
        err = abs(c.margin - value)
        report.append(
            f"{c.name}: margin {c.margin!r} vs {value!r} (error {err / size:.1e} of size {size:.3g}, "
            f"conversion allowance {conversion / size:.1e}); time {c.time!r} vs {tau * problem.tf!r}"
        )
        assert err <= tolerance, f"{label} " + report[-1]
        assert 0.0 <= c.time <= problem.tf, report[-1]
        assert at_time - value <= tolerance, f"{label} value at c.time {at_time!r} " + report[-1]
        if c.name in simple:
            assert abs(c.time - tau * problem.tf) <= TIME_TOL * problem.tf, f"{label} " + report[-1]
    return report


TFS = pytest.mark.parametrize("tf", [1e-2, 1.0, 30.0, 1e3], ids=["tf0.01", "tf1", "tf30", "tf1000"])


def along_line(p_tau, tf, centre=(0.3, 0.5), h=0.5, r=0.4, degree=None, extra_y=None):
    """x(tau) = xc + p(tau), y = yc + h (constant): obstacle margin g = p(tau)^2 + h^2 - r^2."""
    xc, yc = centre
    xt = np.array(p_tau, dtype=float)
    xt[0] += xc
    yt = np.array([yc + h])
    degree = degree or max(4, len(xt) - 1)
    xt, yt = pad(xt, degree), pad(yt, degree)
    if extra_y is not None:
        yt = yt + pad(extra_y, degree)
    x, y = physical(xt, tf), physical(yt, tf)
    return problem_for(x, y, tf, obstacles=[(xc, yc, r)]), x, y


# g' roots: simple (control), double/triple/clustered, at the ends ------------------------------------------


@TFS
def test_simple_crossing(tf):
    p, x, y = along_line(P.polyfromroots([0.4]), tf)
    check(p, x, y, simple={"obstacle 0"})


@TFS
@pytest.mark.parametrize("multiplicity", [2, 3, 4], ids=["double", "triple", "quadruple"])
def test_multiple_root_flat_minimum(tf, multiplicity):
    # p = (tau - 0.37)^m (1 + tau): g = p^2 + h^2 - r^2 has g' with a root of multiplicity 2m - 1
    p_tau = P.polymul(P.polyfromroots([0.37] * multiplicity), [1.0, 1.0])
    p, x, y = along_line(p_tau, tf)
    check(p, x, y, label=f"multiplicity {multiplicity}")


@TFS
@pytest.mark.parametrize("gap", [1e-3, 1e-5, 1e-7], ids=["gap1e-3", "gap1e-5", "gap1e-7"])
def test_clustered_roots(tf, gap):
    # three roots of p within 2 gap: g' has five critical points in a cluster
    p_tau = P.polyfromroots([0.3, 0.3 + gap, 0.3 + 2 * gap])
    p, x, y = along_line(30.0 * p_tau, tf, degree=6)
    check(p, x, y, label=f"gap {gap}")


@TFS
@pytest.mark.parametrize(
    "delta", [1e-6, 1e-9, -1e-9], ids=["left-lower-1e-6", "left-lower-1e-9", "right-lower-1e-9"]
)
def test_two_nearly_tied_minima(tf, delta):
    # g = q^2 + h^2 - r^2 with q = 10 (tau - 0.2)(tau - 0.8) + delta (tau - 0.5): two minima at about
    # 0.2 and 0.8 whose values differ by ~ delta^2 * 0.09 (both near zero): the lower must be found.
    q = P.polyadd(10.0 * P.polyfromroots([0.2, 0.8]), delta * np.array([-0.5, 1.0]))
    p, x, y = along_line(q, tf)
    check(p, x, y, label=f"delta {delta}")


@TFS
@pytest.mark.parametrize(
    "shape",
    ["zero-slope-at-0", "zero-slope-at-1", "decreasing-to-1", "root-just-outside-0", "root-just-outside-1"],
)
def test_minimum_at_an_end(tf, shape):
    p_tau = {
        "zero-slope-at-0": [0.05, 0.0, 1.0],  # p = tau^2 + 0.05: g'(0) = 0
        "zero-slope-at-1": P.polyadd(P.polyfromroots([1.0, 1.0]), [0.05]),  # g'(1) = 0
        "decreasing-to-1": [1.0 + 1e-7, -1.0],  # p = 1 + 1e-7 - tau, positive, least at 1
        "root-just-outside-0": [1e-9, 1.0],  # root of p at -1e-9
        "root-just-outside-1": [-(1 + 1e-9), 1.0],  # root of p at 1 + 1e-9
    }[shape]
    p, x, y = along_line(p_tau, tf)
    check(p, x, y, label=shape)


@TFS
def test_acceleration_limit_minimum_at_the_ends(tf):
    # x''(tau) = 1 + 4 (tau - 0.5)^2: |a| largest at both ends (tied), g' nonzero there.
    xt = P.polyint(P.polyint(P.polyadd([1.0], 4.0 * P.polyfromroots([0.5, 0.5]))))
    amax = 2.0 / tf**2
    x, y = physical(pad(xt, 6), tf), physical(pad([0.0], 6), tf)
    check(problem_for(x, y, tf, amax=amax), x, y, label="acceleration ends")


# nearly constant polynomials -------------------------------------------------------------------------------------


@TFS
@pytest.mark.parametrize("eps", [1e-4, 1e-7, 1e-10], ids=["eps1e-4", "eps1e-7", "eps1e-10"])
def test_nearly_constant_speed_at_the_limit(tf, eps):
    # x'(t) = v (1 + eps T_5(2 tau - 1)), vmax = v: g = vmax^2 - |v|^2 ~ -2 eps v^2 T_5, a margin that
    # is a tiny difference of two large terms; min at the 3 maxima of T_5 (tied).
    v = 2.0
    velocity_tau = v * tf * cheb01(np.r_[1.0, np.zeros(4), eps])  # dx/dtau
    xt = P.polyint(velocity_tau)
    x, y = physical(pad(xt, 8), tf), physical(pad([1.0], 8), tf)
    check(problem_for(x, y, tf, vmax=v), x, y, label=f"eps {eps}")


@TFS
@pytest.mark.parametrize("eps", [1e-6, 1e-9], ids=["eps1e-6", "eps1e-9"])
def test_nearly_constant_clearance(tf, eps):
    # Tangent to the obstacle at tau = 0.5 with curvature matching it to second order (osculating
    # parabola): g ~ c (tau - 0.5)^4 + eps-sized wobble; the margin is a difference of r^2-sized terms.
    r, L = 0.5, 0.2
    s = np.array([-0.5, 1.0])  # tau - 0.5
    xt = L * s
    yt = P.polyadd([r], -(L**2) / (2 * r) * P.polymul(s, s))
    yt = P.polyadd(yt, eps * cheb01([0.0, 0.0, 0.0, 1.0]))
    x, y = physical(pad(xt, 6), tf), physical(pad(yt, 6), tf)
    check(problem_for(x, y, tf, obstacles=[(0.0, 0.0, r)]), x, y, label=f"eps {eps}")


# degree 24: constraint polynomials of degree 48 ------------------------------------------------------------------


def random_degree24(seed, tf, basis="monomial"):
    """Random x(tau), y(tau) of degree 24: monomial coefficients N(0, 1) * 0.85^m (well scaled in the
    monomial basis), or a Chebyshev series N(0, 1) * 0.75^k written in monomials (coefficients up to
    1e15 that cancel: ill-conditioned input)."""
    rng = np.random.default_rng(seed)
    if basis == "monomial":
        decay = 0.85 ** np.arange(25)
        xt, yt = rng.normal(size=25) * decay, rng.normal(size=25) * decay
    else:
        decay = 0.75 ** np.arange(25)
        xt, yt = cheb01(rng.normal(size=25) * decay), cheb01(rng.normal(size=25) * decay)
    x, y = physical(xt, tf), physical(yt, tf)
    return xt, yt, x, y


@TFS
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("basis", ["monomial", "chebyshev"], ids=["well-scaled", "ill-conditioned-input"])
def test_degree24_touching_obstacle_and_limits(tf, seed, basis):
    _, _, x, y = random_degree24(seed, tf, basis)
    e = ref.Reference(x, y, tf)
    # an obstacle touching the path at tau0 from the side of its normal, radius 0.1
    tau0 = 0.37
    px, py = e.derivative_f(0, tau0, 0), e.derivative_f(1, tau0, 0)
    vx, vy = e.derivative_f(0, tau0, 1), e.derivative_f(1, tau0, 1)
    n = np.array([-vy, vx]) / math.hypot(vx, vy)
    r = 0.1
    centre = (float(px + r * n[0]), float(py + r * n[1]))
    # limits at the peak speed and acceleration sampled on a coarse grid (so they are slightly violated)
    taus = np.linspace(0, 1, 40)
    vmax = float(np.max(np.hypot(e.derivative_f(0, taus, 1), e.derivative_f(1, taus, 1))))
    amax = float(np.max(np.hypot(e.derivative_f(0, taus, 2), e.derivative_f(1, taus, 2))))
    if basis != "monomial":  # conversion error is amplified by each derivative: positions only
        vmax = amax = None
    try:
        p = problem_for(
            x, y, tf, obstacles=[centre + (r,), (float(px) + 5.0, float(py), 0.2)], vmax=vmax, amax=amax
        )
    except ValueError:
        pytest.skip("constructed obstacle contains an end")  # not expected for these seeds
    report = check(p, x, y, label=f"seed {seed}")
    if basis == "monomial":  # well scaled: the conversion allowance plays no part
        assert all(
            float(r.split("conversion allowance ")[1].split(")")[0]) < 1e-2 * MARGIN_TOL for r in report
        ), report


@TFS
@pytest.mark.parametrize("degree", [8, 24])
@pytest.mark.parametrize("constraint", ["obstacle", "velocity", "acceleration"])
def test_equioscillation(tf, degree, constraint):
    # The constrained quantity is 1 + 0.01 T_m(2 tau - 1) (or 0.01 T_m for the obstacle): every
    # extremum of g is tied (m + 1 of them). In monomials T_m(2 tau - 1) has coefficients summing
    # to T_m(3) (1e6 for m = 8, 6e17 for m = 24): at degree 24 the input is ill-conditioned and the
    # conversion allowance, not MARGIN_TOL, bounds the error (degree 8: negligible, asserted).
    k = {"obstacle": 0, "velocity": 1, "acceleration": 2}[constraint]
    cheb = np.zeros(degree - k + 1)
    cheb[-1] = 0.01
    q = cheb01(cheb)  # d^k x / dtau^k - (1 or 0), degree - k
    if constraint == "obstacle":
        xt = P.polyadd(q, [0.3])
        x, y = physical(pad(xt, degree), tf), physical(pad([0.55], degree), tf)
        p = problem_for(x, y, tf, obstacles=[(0.3, 0.5, 0.05)])
    else:
        dk = P.polyadd(q, [1.0]) * tf**k  # d^k x / dtau^k = tf^k (1 + 0.01 T): |d^k x / dt^k| = 1 + 0.01 T
        xt = dk
        for _ in range(k):
            xt = P.polyint(xt)
        x, y = physical(pad(xt, degree), tf), physical(pad([0.0], degree), tf)
        p = problem_for(x, y, tf, **({"vmax": 1.005} if k == 1 else {"amax": 1.005}))
    report = check(p, x, y, label=f"{constraint} degree {degree}")
    if degree == 8:
        assert all(float(r.split("conversion allowance ")[1].split(")")[0]) < MARGIN_TOL for r in report), (
            report
        )


@pytest.mark.parametrize("tf", [1e-2, 1.0, 1e3], ids=["tf0.01", "tf1", "tf1000"])
def test_degree24_clustered_roots_and_double_root(tf):
    # p with a double root at 0.6 and a cluster at 0.25 (gap 1e-6), padded by high-degree terms
    q = P.polyfromroots([0.6, 0.6, 0.25, 0.25 + 1e-6, 0.25 + 2e-6])
    q = P.polymul(q, cheb01(np.r_[1.0, 0.2 * 0.8 ** np.arange(1, 20)]))  # degree 5 + 19 = 24
    p, x, y = along_line(10.0 * q, tf, degree=24)
    check(p, x, y, label="degree-24 cluster")


def test_reference_agrees_with_dense_sampling():
    # The reference itself: its minimum is never above a dense sampled minimum (a sampled value is a
    # true value), and within rounding of it.
    _, _, x, y = random_degree24(5, 1.0, "monomial")
    p = problem_for(x, y, 1.0, obstacles=[(0.0, 0.0, 0.05)], vmax=50.0, amax=500.0)
    e = ref.Reference(x, y, 1.0)
    for spec in ref.constraint_specs(p):
        g, size = ref.constraint_polynomial_mp(p, x, y, spec, dps=DPS)
        value, _ = ref.mp_minimum(g, dps=DPS)
        sampled = float(np.min(e.g_f(spec, np.linspace(0, 1, 200_001))))
        assert float(value) <= sampled + 1e-13 * size
        assert sampled - float(value) <= 1e-8 * size


# random trajectories (hypothesis) ------------------------------------------------------------------------------

import os

from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st

_SEED = os.environ.get("OMNITRAJ_SEED")


def _settings(test):
    test = settings(
        max_examples=int(os.environ.get("OMNITRAJ_EXTREMA_CASES", "8")),
        deadline=None,
        derandomize=_SEED is None,
        database=None,
        phases=[p for p in Phase if p != Phase.shrink],
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
    )(test)
    return seed(int(_SEED))(test) if _SEED is not None else test


@_settings
@given(
    degree=st.integers(4, 24),
    tf=st.sampled_from([1e-2, 0.3, 1.0, 7.0, 1e3]),
    seed_=st.integers(0, 2**31),
    tau0=st.floats(0.0, 1.0),
    side=st.sampled_from([-1.0, 1.0]),
    clearance=st.sampled_from([0.0, 1e-9, -1e-9, 1e-3, -0.05]),
)
def test_random_well_scaled_trajectories(degree, tf, seed_, tau0, side, clearance):
    # Random monomial coefficients in tau (well scaled); an obstacle of radius 0.1 at distance
    # (1 + clearance) r from the path's point at tau0 along its normal; limits near the peaks.
    rng = np.random.default_rng(seed_)
    decay = 0.85 ** np.arange(degree + 1)
    xt, yt = rng.normal(size=degree + 1) * decay, rng.normal(size=degree + 1) * decay
    x, y = physical(xt, tf), physical(yt, tf)
    e = ref.Reference(x, y, tf)
    px, py = float(e.derivative_f(0, tau0, 0)), float(e.derivative_f(1, tau0, 0))
    vx, vy = float(e.derivative_f(0, tau0, 1)), float(e.derivative_f(1, tau0, 1))
    if math.hypot(vx, vy) == 0.0:
        return
    n = side * np.array([-vy, vx]) / math.hypot(vx, vy)
    r = 0.1
    centre = (px + (1 + clearance) * r * n[0], py + (1 + clearance) * r * n[1])
    taus = np.linspace(0, 1, 30)
    vmax = float(np.max(np.hypot(e.derivative_f(0, taus, 1), e.derivative_f(1, taus, 1))))
    amax = float(np.max(np.hypot(e.derivative_f(0, taus, 2), e.derivative_f(1, taus, 2))))
    try:
        p = problem_for(x, y, tf, obstacles=[(*centre, r)], vmax=vmax, amax=amax)
    except ValueError:
        return  # the obstacle contains an end: not a certify() case
    check(p, x, y, label=f"degree {degree} tf {tf} seed {seed_}")


# accuracy relative to the constraint's own scale ---------------------------------------------------------------


@pytest.mark.parametrize("grow", [1e-6, -1e-6], ids=["enters", "clears"])
def test_small_obstacle_beside_a_long_path(grow):
    # x = 0.1 + 1234.567 tau, y = 0.2 + 229.6 tau over tf = 1 s; the obstacle touches the line at
    # tau = 0.4321 from its left, radius grown by `grow` (true relative margin about -2 grow).
    x = np.array([0.1, 1234.567, 0.0, 0.0, 0.0])
    y = np.array([0.2, 0.7654321 * 1000.0 * 0.3, 0.0, 0.0, 0.0])
    tau0, r = 0.4321, 1e-3
    px, py = P.polyval(tau0, x), P.polyval(tau0, y)
    n = np.array([-y[1], x[1]]) / math.hypot(x[1], y[1])
    p = problem_for(x, y, 1.0, obstacles=[(px + r * n[0], py + r * n[1], r * (1 + grow))])
    truth = ref.check_constraints(p, x, y)[0]
    assert truth.value == pytest.approx(-2 * grow, rel=1e-3)
    c = ot.certify(p, ot.Trajectory(x, y, 1.0))
    # the certificate's own tolerance, relative to r^2: feasibility is decided at 1e-9 of it
    assert c[0].relative_margin == pytest.approx(truth.value, rel=0, abs=1e-9), (c[0], str(truth))
    assert c.feasible() == (truth.value >= -1e-9)
