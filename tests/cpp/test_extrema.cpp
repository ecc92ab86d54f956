// omnitraj::IntervalMinimizer: exact minima over tau in [0, 1] of polynomials given as Chebyshev
// series p(tau) = sum c_k T_k(2 tau - 1) (chebyshev.hpp).
//
// Hand-made cases probe what makes matrix root finding hard (multiple and clustered roots of p',
// negligible leading coefficients, degenerate degrees, minima at the ends); a property test over
// seeded random polynomials, including squared-distance polynomials like the library's constraint
// polynomials, compares minimize() with dense sampling refined in long double.

#include <cmath>

#include "check.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using Eigen::VectorXd;
using omnitraj::Extremum;
using omnitraj::IntervalMinimizer;
namespace cheb = omnitraj::cheb;

namespace {

constexpr int max_degree = 40;
constexpr double eps = 2.220446049250313e-16;

// Clenshaw in long double: the reference is ~2000 times more accurate than the double evaluation.
long double evaluate_ld(const VectorXd& c, long double tau) {
  const long double s = 2.0L * tau - 1.0L;
  long double b1 = 0.0L, b2 = 0.0L;
  for (Eigen::Index k = c.size() - 1; k >= 1; --k) {
    const long double b0 = c(k) + 2.0L * s * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  return c.size() == 0 ? 0.0L : c(0) + s * b1 - b2;
}

// The size values are judged against: |T_k| <= 1, so sum |c_k| bounds |p| on [0, 1], and n eps
// times it bounds the rounding of evaluating p there: no method can be more accurate than that.
double size_of(const VectorXd& c) { return std::max(c.cwiseAbs().sum(), 1e-300); }

// A polynomial written in ascending powers of tau, as a Chebyshev series (a well-conditioned
// conversion: tau^m has positive Chebyshev coefficients summing to 1).
VectorXd mono(std::initializer_list<double> powers) {
  VectorXd m(powers.size());
  std::copy(powers.begin(), powers.end(), m.data());
  return cheb::from_monomial(m);
}

VectorXd multiply(const VectorXd& p, const VectorXd& q) {
  VectorXd out = VectorXd::Zero(p.size() + q.size() - 1);
  cheb::multiply_add(p, q, 1.0, out);
  return out;
}

// p - q for series of any lengths.
VectorXd minus(const VectorXd& p, const VectorXd& q) {
  VectorXd out = VectorXd::Zero(std::max(p.size(), q.size()));
  out.head(p.size()) += p;
  out.head(q.size()) -= q;
  return out;
}

VectorXd linear(double root) { return (VectorXd(2) << 0.5 - root, 0.5).finished(); }  // tau - root

VectorXd power_of(const VectorXd& p, int k) {
  VectorXd out = VectorXd::Ones(1);
  for (int i = 0; i < k; ++i) out = multiply(out, p);
  return out;
}

// An antiderivative in tau with value `at_zero` at tau = 0. In s = 2 tau - 1, dtau = ds / 2 and
// int T_0 = T_1, int T_1 = T_2 / 4, int T_k = T_{k+1} / (2 (k + 1)) - T_{k-1} / (2 (k - 1)).
VectorXd integrate(const VectorXd& d, double at_zero) {
  VectorXd p = VectorXd::Zero(d.size() + 1);
  for (Eigen::Index k = 0; k < d.size(); ++k) {
    const double half = 0.5 * d(k);
    if (k == 0) {
      p(1) += half;
    } else if (k == 1) {
      p(2) += half / 4.0;
    } else {
      p(k + 1) += half / (2.0 * (k + 1));
      p(k - 1) -= half / (2.0 * (k - 1));
    }
  }
  p(0) += at_zero - cheb::evaluate(p, 0.0);
  return p;
}

// p with p' = lead prod (tau - r_i) and p(0) = constant: the critical points are known.
VectorXd from_derivative_roots(const std::vector<double>& roots, double lead, double constant) {
  VectorXd d = VectorXd::Constant(1, lead);
  for (double r : roots) d = multiply(d, linear(r));
  return integrate(d, constant);
}

// The exact minimum over the candidates: both ends and every root of p' inside [0, 1].
long double reference_minimum(const VectorXd& p, const std::vector<double>& roots) {
  long double best = std::min(evaluate_ld(p, 0.0L), evaluate_ld(p, 1.0L));
  for (double r : roots)
    if (r >= 0.0 && r <= 1.0) best = std::min(best, evaluate_ld(p, r));
  return best;
}

// minimize() returns a value that p really takes at the returned tau, with tau in [0, 1].
bool consistent(const Extremum& e, const VectorXd& p) {
  return e.tau >= 0.0 && e.tau <= 1.0 && e.value == cheb::evaluate(p, e.tau);
}

bool has_critical_point_near(IntervalMinimizer& minimizer, const VectorXd& p, double tau, double tolerance) {
  const int count = minimizer.find_critical_points(p);
  for (int i = 0; i < count; ++i)
    if (std::abs(minimizer.critical_point(i) - tau) <= tolerance) return true;
  return false;
}

struct Sampled {
  long double value;
  long double tau;
};

// Dense sampling (20001 points) in long double, then every discrete local minimum refined by golden
// section on its two neighbouring cells to 1e-13 in tau, which brings the value to rounding level
// at any minimum that is resolved by the grid.
Sampled sampled_minimum(const VectorXd& p) {
  constexpr int points = 20001;
  std::vector<long double> values(points);
  for (int i = 0; i < points; ++i) values[i] = evaluate_ld(p, static_cast<long double>(i) / (points - 1));
  Sampled best{values[0], 0.0L};
  for (int i = 0; i < points; ++i) {
    if (values[i] < best.value) best = {values[i], static_cast<long double>(i) / (points - 1)};
    if (i == 0 || i == points - 1 || values[i] > values[i - 1] || values[i] > values[i + 1]) continue;
    long double a = static_cast<long double>(i - 1) / (points - 1), b = static_cast<long double>(i + 1) / (points - 1);
    const long double ratio = 0.6180339887498948482L;
    while (b - a > 1e-13L) {
      const long double c = b - ratio * (b - a), d = a + ratio * (b - a);
      if (evaluate_ld(p, c) < evaluate_ld(p, d)) b = d; else a = c;
    }
    const long double tau = 0.5L * (a + b), value = evaluate_ld(p, tau);
    if (value < best.value) best = {value, tau};
  }
  return best;
}

bool throws_invalid_argument(IntervalMinimizer& minimizer, const VectorXd& p) {
  try {
    minimizer.minimize(p);
  } catch (const omnitraj::InvalidInput&) {
    return true;
  }
  return false;
}

void test_degenerate_degrees() {
  IntervalMinimizer minimizer(max_degree);
  // A constant: its value, at an end.
  const VectorXd constant = VectorXd::Constant(1, 2.5);
  Extremum e = minimizer.minimize(constant);
  CHECK(e.value == 2.5);
  CHECK(e.tau == 0.0 || e.tau == 1.0);
  CHECK(minimizer.find_critical_points(constant) == 0);
  // The zero polynomial, also with trailing zero coefficients.
  e = minimizer.minimize(VectorXd::Zero(7));
  CHECK(e.value == 0.0);
  CHECK(minimizer.find_critical_points(VectorXd::Zero(7)) == 0);
  // Linear, rising and falling: the minimum is at the low end, and there are no critical points.
  const VectorXd rising = mono({1.0, 3.0}), falling = mono({1.0, -3.0});
  e = minimizer.minimize(rising);
  CHECK(e.value == 1.0 && e.tau == 0.0);
  e = minimizer.minimize(falling);
  CHECK(e.value == -2.0 && e.tau == 1.0);
  CHECK(minimizer.find_critical_points(rising) == 0);
  // A linear polynomial stored with zero higher coefficients behaves the same.
  const VectorXd padded = mono({1.0, -3.0, 0.0, 0.0, 0.0});
  e = minimizer.minimize(padded);
  CHECK(e.value == -2.0 && e.tau == 1.0);
  CHECK(minimizer.find_critical_points(padded) == 0);
  // A quadratic, whose p' is linear: the one critical point exactly.
  const VectorXd quadratic = mono({1.0, -0.6, 1.0});  // (tau - 0.3)^2 + 0.91
  CHECK(minimizer.find_critical_points(quadratic) == 1);
  CHECK_NEAR(minimizer.critical_point(0), 0.3, 1e-15);
  e = minimizer.minimize(quadratic);
  CHECK_NEAR(e.value, 0.91, 1e-15);
  CHECK_NEAR(e.tau, 0.3, 1e-15);

  // A workspace of degree 0 serves constants; larger degrees are refused, negative sizes too.
  IntervalMinimizer tiny(0);
  CHECK(tiny.minimize(constant).value == 2.5);
  CHECK(throws_invalid_argument(tiny, rising));
  CHECK(throws_invalid_argument(minimizer, VectorXd::Ones(max_degree + 2)));
  bool threw = false;
  try {
    IntervalMinimizer negative(-1);
  } catch (const omnitraj::InvalidInput&) {
    threw = true;
  }
  CHECK(threw);
  CHECK(minimizer.max_degree() == max_degree);

  // Non-finite coefficients (overflowed squares) have no known extrema: -1 and a NaN minimum,
  // which no caller can mistake for a margin.
  for (const double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    VectorXd p = mono({1.0, -0.6, 1.0, 0.5});
    p(2) = bad;
    CHECK(minimizer.find_critical_points(p) == -1);
    CHECK(std::isnan(minimizer.minimize(p).value));
  }
}

void test_minimum_at_end_points() {
  IntervalMinimizer minimizer(max_degree);
  // (tau - 2)^2: the vertex is outside, the minimum is p(1) = 1; no critical point is reported.
  const VectorXd right = multiply(linear(2.0), linear(2.0));
  Extremum e = minimizer.minimize(right);
  CHECK(e.tau == 1.0);
  CHECK_NEAR(e.value, 1.0, 4 * eps);
  CHECK(minimizer.find_critical_points(right) == 0);
  // (tau + 1)^2: p(0) = 1.
  const VectorXd left = multiply(linear(-1.0), linear(-1.0));
  e = minimizer.minimize(left);
  CHECK(e.tau == 0.0);
  CHECK_NEAR(e.value, 1.0, 4 * eps);
  // Minima at 0.2 and 0.8, a maximum at 0.5, then tilted down so that p(1) is below both.
  const VectorXd tilted = minus(from_derivative_roots({0.2, 0.5, 0.8}, 1.0, 0.0), mono({0.0, 0.1}));
  e = minimizer.minimize(tilted);
  CHECK(consistent(e, tilted));
  CHECK(e.tau == 1.0);
  CHECK_NEAR(e.value, static_cast<double>(reference_minimum(tilted, {0.2, 0.5, 0.8})), 1e-15);
  // Increasing on [0, 1] (p' > 0 there), all critical points outside.
  const VectorXd outside = from_derivative_roots({-0.5, 1.5, 2.0}, 1.0, 0.3);
  e = minimizer.minimize(outside);
  CHECK(e.tau == 0.0);
  CHECK_NEAR(e.value, 0.3, 4 * eps);
  CHECK(minimizer.find_critical_points(outside) == 0);
}

void test_simple_roots() {
  IntervalMinimizer minimizer(max_degree);
  // p' = (tau - 0.25)(tau - 0.5)(tau - 0.75): minima at 0.25 and 0.75, equal by symmetry; a tilt
  // makes the one near 0.75 the lower one.
  const VectorXd p = minus(from_derivative_roots({0.25, 0.5, 0.75}, 1.0, 1.0), mono({0.0, 1e-4}));
  Extremum e = minimizer.minimize(p);
  CHECK(consistent(e, p));
  CHECK(std::abs(e.tau - 0.75) < 0.01);
  // The minimizer satisfies p'(tau) = 0 to rounding level.
  VectorXd d(p.size() - 1);
  cheb::derivative(p, d);
  CHECK(std::abs(cheb::evaluate(d, e.tau)) <= 1e-14 * size_of(d));
  CHECK(minimizer.find_critical_points(p) == 3);

  // Known roots, well separated: each is found to near machine precision, for any scale of p.
  const std::vector<double> roots = {0.05, 0.13, 0.31, 0.42, 0.58, 0.77, 0.96};
  for (double lead : {1.0, -1.0, 1e-6, 1e6}) {
    const VectorXd q = from_derivative_roots(roots, lead, 0.1);
    CHECK(minimizer.find_critical_points(q) == static_cast<int>(roots.size()));
    bool all_found = true;
    for (double r : roots) all_found &= has_critical_point_near(minimizer, q, r, 1e-12);
    CHECK(all_found);
    e = minimizer.minimize(q);
    CHECK(consistent(e, q));
    CHECK_NEAR(e.value, static_cast<double>(reference_minimum(q, roots)), 1e-14 * size_of(q));
  }
}

void test_multiple_roots() {
  IntervalMinimizer minimizer(max_degree);
  // (tau - 0.3)^3: p' = 3 (tau - 0.3)^2 has a double root that is no extremum; the minimum is
  // p(0) = -0.027, and the double root is still reported as a critical point.
  const VectorXd cubic = power_of(linear(0.3), 3);
  Extremum e = minimizer.minimize(cubic);
  CHECK(consistent(e, cubic));
  CHECK(e.tau == 0.0);
  CHECK_NEAR(e.value, -0.027, 4 * eps * size_of(cubic));
  CHECK(has_critical_point_near(minimizer, cubic, 0.3, 1e-6));

  // (tau - 0.4)^2 (tau - 0.7)^2: two minima of value 0 (double roots of p), a maximum at 0.55.
  const VectorXd two_wells = multiply(power_of(linear(0.4), 2), power_of(linear(0.7), 2));
  e = minimizer.minimize(two_wells);
  CHECK(consistent(e, two_wells));
  CHECK(std::abs(e.value) <= 4 * eps * size_of(two_wells));  // 0 up to the coefficients' rounding
  CHECK(std::abs(e.tau - 0.4) < 1e-7 || std::abs(e.tau - 0.7) < 1e-7);
  CHECK(has_critical_point_near(minimizer, two_wells, 0.55, 1e-12));
  // Tilted, the well at 0.7 is lower: the minimum must move there, not stay at the first root.
  const VectorXd tilted = minus(two_wells, mono({0.0, 1e-3}));
  e = minimizer.minimize(tilted);
  CHECK(consistent(e, tilted));
  CHECK(e.tau > 0.65);

  // ((tau - 0.4)(tau - 0.7))^3: p' has double roots at 0.4 and 0.7 (inflections) and a simple one
  // at 0.55, the minimum -0.0225^3.
  const VectorXd cubed = power_of(multiply(linear(0.4), linear(0.7)), 3);
  e = minimizer.minimize(cubed);
  CHECK(consistent(e, cubed));
  CHECK_NEAR(e.value, -std::pow(0.0225, 3), 4 * eps * size_of(cubed));
  CHECK_NEAR(e.tau, 0.55, 1e-8);

  // ((tau - 0.4)(tau - 0.7))^4: triple roots of p' at the minima, of value 0. Eigenvalues of a
  // triple root are off by ~eps^(1/3); the value there is off by the fourth power of that.
  const VectorXd fourth = power_of(multiply(linear(0.4), linear(0.7)), 4);
  e = minimizer.minimize(fourth);
  CHECK(consistent(e, fourth));
  CHECK(std::abs(e.value) <= 4 * eps * size_of(fourth));

  // (tau - 0.5)^8 + 0.01: p' has a root of multiplicity 7, whose eigenvalues scatter by ~eps^(1/7)
  // on a circle, at least one of them real; the minimum 0.01 must still be found (the ends give 0.0139).
  VectorXd eighth = power_of(linear(0.5), 8);
  eighth(0) += 0.01;
  e = minimizer.minimize(eighth);
  CHECK(consistent(e, eighth));
  CHECK_NEAR(e.value, 0.01, 1e-15);
  CHECK(std::abs(e.tau - 0.5) < 0.05);

  // (tau - 0.3)^2 (tau - 0.8)^4, tilted by 1e-6 tau: a simple and a triple root of p' near the minima.
  const VectorXd mixed = minus(multiply(power_of(linear(0.3), 2), power_of(linear(0.8), 4)), mono({0.0, 1e-6}));
  e = minimizer.minimize(mixed);
  CHECK(consistent(e, mixed));
  // Both wells bottom out near 0; the minimum is within the tilt's reach of 0.
  CHECK(e.value <= 0.0 && e.value >= -1e-6);
  CHECK_NEAR(e.value, static_cast<double>(sampled_minimum(mixed).value), 4 * eps * size_of(mixed));
}

void test_near_zero_leading_coefficient() {
  IntervalMinimizer minimizer(max_degree);
  // 1e-17 T_9 on top of a quartic: the negligible top coefficient would put huge roots into an
  // untrimmed colleague matrix; the quartic's minimum must come out unchanged.
  const std::vector<double> roots = {0.2, 0.45, 0.85};
  const VectorXd quartic = from_derivative_roots(roots, 4.0, 0.5);  // degree 4
  const double exact = static_cast<double>(reference_minimum(quartic, roots));
  VectorXd p = VectorXd::Zero(10);
  p.head(5) = quartic;
  p(9) = 1e-17;
  const Extremum e = minimizer.minimize(p);
  CHECK(consistent(e, p));
  CHECK_NEAR(e.value, exact, 1e-15);
  CHECK_NEAR(e.tau, minimizer.minimize(quartic).tau, 1e-9);
  CHECK(minimizer.find_critical_points(p) == 3);
  // Negative and tiny leading coefficients on top of every degree up to the workspace.
  for (int top = 5; top <= max_degree; ++top) {
    VectorXd q = VectorXd::Zero(top + 1);
    q.head(5) = quartic;
    q(top) = (top % 2 ? -1.0 : 1.0) * std::pow(10.0, -15.0 - top % 4);
    const Extremum f = minimizer.minimize(q);
    CHECK(consistent(f, q));
    CHECK_NEAR(f.value, exact, 1e-14);
  }
  // The other way round: a genuinely small leading coefficient 1e-6 T_6 changes the minimum by
  // about its own size and must not be dropped as noise.
  VectorXd small = VectorXd::Zero(7);
  small.head(5) = quartic;
  small(6) = -1e-6;
  const Extremum g = minimizer.minimize(small);
  CHECK(consistent(g, small));
  CHECK(std::abs(g.value - exact) > 1e-8);  // it matters
  CHECK_NEAR(g.value, static_cast<double>(sampled_minimum(small).value), 4 * eps * size_of(small));
}

void test_clustered_roots() {
  IntervalMinimizer minimizer(max_degree);
  // Roots of p' 1e-2 .. 1e-5 apart: the wells between them are shallow but the minimum value
  // still has to be right to rounding level, wherever inside the cluster it is taken.
  for (double spacing : {1e-2, 1e-3, 1e-4, 1e-5}) {
    std::vector<double> roots;
    for (int k = 0; k < 5; ++k) roots.push_back(0.5 + k * spacing);
    roots.push_back(0.1);
    roots.push_back(0.9);
    const VectorXd p = from_derivative_roots(roots, 1.0, 0.0);
    const Extremum e = minimizer.minimize(p);
    CHECK(consistent(e, p));
    CHECK_NEAR(e.value, static_cast<double>(reference_minimum(p, roots)), 1e-14 * size_of(p));
  }
  // A cluster at an end point, where eigenvalues may drift just outside [0, 1].
  for (double spacing : {1e-3, 1e-6}) {
    const std::vector<double> roots = {1.0 - 2 * spacing, 1.0 - spacing, 1.0, 0.3};
    const VectorXd p = from_derivative_roots(roots, -1.0, 0.0);
    const Extremum e = minimizer.minimize(p);
    CHECK(consistent(e, p));
    CHECK_NEAR(e.value, static_cast<double>(reference_minimum(p, roots)), 1e-14 * size_of(p));
  }
}

// Random p' from random roots (some in [0, 1], some outside, some in pairs nearly double), then
// the exact minimum from the known candidates in long double.
void test_random_known_roots(std::mt19937& rng) {
  IntervalMinimizer minimizer(max_degree);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  int cases = 0, found = 0, simple = 0;
  for (int trial = 0; trial < 500; ++trial, ++cases) {
    const int count = 1 + static_cast<int>(unit(rng) * 39);  // p of degree 2..40
    std::vector<double> roots;
    for (int i = 0; i < count; ++i) {
      double r = unit(rng) < 0.7 ? unit(rng) : -0.5 + 2.0 * unit(rng);
      if (!roots.empty() && unit(rng) < 0.15) r = roots.back() + 1e-6 * unit(rng);  // a near-double root
      roots.push_back(r);
    }
    const double lead = (unit(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -2.0 + 4.0 * unit(rng));
    const VectorXd p = from_derivative_roots(roots, lead, unit(rng) - 0.5);
    const Extremum e = minimizer.minimize(p);
    CHECK(consistent(e, p));
    const double error = std::abs(e.value - static_cast<double>(reference_minimum(p, roots))) / size_of(p);
    worst = std::max(worst, error);
    CHECK(error <= 1e-12);
    // Simple roots inside (0, 1), at least 1e-3 from every other root, are found to 1e-9 plus how
    // far rounding the stored coefficients alone moves them. Multiplying out the factors rounds
    // each coefficient by ~count eps |lead| prod sum|factor_i| (the factors' sizes, not the much
    // smaller size of the product, whose values cancel), which moves a root by that over |p''(r)|.
    VectorXd d(p.size() - 1), dd(std::max<Eigen::Index>(1, p.size() - 2));
    cheb::derivative(p, d);
    cheb::derivative(d, dd);
    double product_size = std::abs(lead);
    for (double r : roots) product_size *= std::abs(0.5 - r) + 0.5;
    for (std::size_t i = 0; i < roots.size(); ++i) {
      const double r = roots[i];
      if (r <= 1e-3 || r >= 1.0 - 1e-3) continue;
      double gap = 1e300;
      for (std::size_t j = 0; j < roots.size(); ++j)
        if (j != i) gap = std::min(gap, std::abs(roots[j] - r));
      if (gap < 1e-3) continue;
      const double drift = (count + 1) * eps * product_size / std::abs(cheb::evaluate(dd, r));
      if (drift > 1e-6) continue;  // the root is not a property of the stored polynomial any more
      ++simple;
      if (has_critical_point_near(minimizer, p, r, 1e-9 + 1e3 * drift)) ++found;
      else if (simple - found <= 5) {
        const int n = minimizer.find_critical_points(p);
        double nearest = 1e300;
        for (int c = 0; c < n; ++c) nearest = std::min(nearest, std::abs(minimizer.critical_point(c) - r));
        std::printf("  degree %d: root %.12f (gap %.2g, drift %.2g) not found; nearest critical point %.3g away\n",
                    static_cast<int>(p.size() - 1), r, gap, drift, nearest);
      }
    }
  }
  CHECK(found == simple);
  CHECK(simple >= 1000);
  std::printf("known roots: %d polynomials, worst relative error of the minimum %.3g; %d of %d separated roots found\n",
              cases, worst, found, simple);
}

// ---- the property test against dense sampling ----

// p' sign changes on the grid that rounding cannot explain must each hold a reported critical point.
bool critical_points_complete(IntervalMinimizer& minimizer, const VectorXd& p) {
  VectorXd d(std::max<Eigen::Index>(1, p.size() - 1));
  cheb::derivative(p, d);
  const double noise = 1e-12 * size_of(d);
  const int count = minimizer.find_critical_points(p);
  std::vector<double> critical;
  for (int i = 0; i < count; ++i) critical.push_back(minimizer.critical_point(i));
  constexpr int points = 4001;
  long double previous = evaluate_ld(d, 0.0L);
  for (int i = 1; i < points; ++i) {
    const long double current = evaluate_ld(d, static_cast<long double>(i) / (points - 1));
    if (std::abs(previous) > noise && std::abs(current) > noise && (previous < 0) != (current < 0)) {
      const double lo = static_cast<double>(i - 1) / (points - 1), hi = static_cast<double>(i) / (points - 1);
      if (std::none_of(critical.begin(), critical.end(), [&](double c) { return c >= lo - 1e-9 && c <= hi + 1e-9; }))
        return false;
    }
    previous = current;
  }
  return true;
}

VectorXd random_coefficients(std::mt19937& rng, int degree) {
  std::normal_distribution<double> normal(0.0, 1.0);
  VectorXd c(degree + 1);
  for (auto& x : c) x = normal(rng);
  return c;
}

// One of five families, degree 2..40 in tau:
//   0: random Chebyshev coefficients (wiggly all over [0, 1]);
//   1: random monomial coefficients, converted (flat near 0, steep near 1);
//   2: |x(tau) - c|^2 + |y(tau) - c|^2 - r^2, an obstacle's polynomial (degree 2n, n = 1..20);
//   3: r^2 - |x'(tau)|^2 - |y'(tau)|^2, a limit's polynomial (negative weight: the minimum is a peak);
//   4: a path that passes within 1e-3 of the centre: the minimum is a near-double root, the hard case.
VectorXd random_polynomial(std::mt19937& rng, int family) {
  std::uniform_int_distribution<int> degree_of(2, max_degree), half_degree(1, max_degree / 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (family == 0) return random_coefficients(rng, degree_of(rng));
  if (family == 1) return cheb::from_monomial(random_coefficients(rng, degree_of(rng)));
  const int n = half_degree(rng) + (family == 3 ? 1 : 0);
  VectorXd x = random_coefficients(rng, n), y = random_coefficients(rng, n);
  if (family == 3) {
    VectorXd dx(n), dy(n);
    cheb::derivative(x, dx);
    cheb::derivative(y, dy);
    VectorXd g = VectorXd::Zero(2 * n - 1);
    cheb::multiply_add(dx, dx, -1.0, g);
    cheb::multiply_add(dy, dy, -1.0, g);
    g(0) += 10.0;
    return g;
  }
  Eigen::Vector2d centre(unit(rng), unit(rng));
  if (family == 4) {
    // The centre moved onto the path at a random time, then off it by a little.
    const double t = unit(rng);
    centre << cheb::evaluate(x, t) + 1e-3 * unit(rng), cheb::evaluate(y, t) - 1e-3 * unit(rng);
  }
  x(0) -= centre(0);  // T_0 = 1: the constant term
  y(0) -= centre(1);
  VectorXd g = VectorXd::Zero(2 * n + 1);
  cheb::multiply_add(x, x, 1.0, g);
  cheb::multiply_add(y, y, 1.0, g);
  g(0) -= 0.01;
  return g;
}

void test_property_against_sampling(std::mt19937& rng) {
  IntervalMinimizer minimizer(max_degree);
  constexpr int cases = 1500;
  int above = 0, below = 0, inconsistent = 0, incomplete = 0, pruned_too_much = 0, missed_below = 0;
  double worst_above = 0.0, worst_below = 0.0;
  int per_family[5] = {0, 0, 0, 0, 0};
  for (int trial = 0; trial < cases; ++trial) {
    const int family = trial % 5;
    const VectorXd p = random_polynomial(rng, family);
    ++per_family[family];
    const Extremum e = minimizer.minimize(p);
    const Sampled s = sampled_minimum(p);
    const double size = size_of(p);
    // Relative to the polynomial's size: the exact minimum must not lie above what sampling saw
    // (it would have missed a lower point), and not far below it either (a value p never takes).
    const double excess = (e.value - static_cast<double>(s.value)) / size;
    const double deficit = (static_cast<double>(s.value) - e.value) / size;
    worst_above = std::max(worst_above, excess);
    worst_below = std::max(worst_below, deficit);
    if (excess > 1e-12) {
      ++above;
      std::printf("  family %d degree %d: minimize %.17g at %.17g, sampled %.17g at %.17g\n", family,
                  static_cast<int>(p.size() - 1), e.value, e.tau, static_cast<double>(s.value),
                  static_cast<double>(s.tau));
    }
    // Refined sampling finds every grid-resolved minimum to rounding level, so the gap is only
    // rounding unless a minimum hides between grid points; 1e-6 bounds the latter generously.
    if (deficit > 1e-6) ++below;
    if (!consistent(e, p)) ++inconsistent;
    if (!critical_points_complete(minimizer, p)) ++incomplete;
    // minimize() leaves out the pieces of [0, 1] proven above a candidate: the lowest of every
    // critical point and both ends must not lie below it beyond rounding.
    double lowest = std::min(cheb::evaluate(p, 0.0), cheb::evaluate(p, 1.0));
    for (int i = 0, count = minimizer.find_critical_points(p); i < count; ++i)
      lowest = std::min(lowest, cheb::evaluate(p, minimizer.critical_point(i)));
    if ((e.value - lowest) / size > 1e-13) ++pruned_too_much;
    // find_critical_points_below keeps every critical point below its bound, here the mean of p's
    // lowest and highest critical value.
    std::vector<double> all, kept;
    for (int i = 0, count = minimizer.find_critical_points(p); i < count; ++i) all.push_back(minimizer.critical_point(i));
    if (all.empty()) continue;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const double tau : all) low = std::min(low, cheb::evaluate(p, tau)), high = std::max(high, cheb::evaluate(p, tau));
    const double bound = 0.5 * (low + high);
    for (int i = 0, count = minimizer.find_critical_points_below(p, bound); i < count; ++i) kept.push_back(minimizer.critical_point(i));
    for (const double tau : all)
      if (cheb::evaluate(p, tau) < bound - 1e-12 * size &&
          std::none_of(kept.begin(), kept.end(), [&](double k) { return std::abs(k - tau) < 1e-6; }))
        ++missed_below;
  }
  CHECK(missed_below == 0);
  CHECK(pruned_too_much == 0);
  CHECK(above == 0);
  CHECK(below == 0);
  CHECK(inconsistent == 0);
  CHECK(incomplete == 0);
  std::printf("sampling property: %d polynomials (families %d/%d/%d/%d/%d), worst (exact - sampled) / size %.3g, "
              "worst (sampled - exact) / size %.3g\n",
              cases, per_family[0], per_family[1], per_family[2], per_family[3], per_family[4], worst_above,
              worst_below);
  // The tighter claim the refinement supports: both agree to rounding level.
  CHECK(worst_below <= 1e-12);
}

}  // namespace

int main() {
  std::mt19937 rng(12345);
  test_degenerate_degrees();
  test_minimum_at_end_points();
  test_simple_roots();
  test_multiple_roots();
  test_near_zero_leading_coefficient();
  test_clustered_roots();
  test_random_known_roots(rng);
  test_property_against_sampling(rng);
  return check::report();
}
