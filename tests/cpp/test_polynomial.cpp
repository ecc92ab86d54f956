// omnitraj::poly (monomials: evaluation, derivatives, products) and
// omnitraj::cheb (Chebyshev series on [0, 1], the basis the library computes in), against
// hand-computed values and against references computed independently in long double.

#include <cmath>

#include "check.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/polynomial.hpp>

#include <Eigen/Core>

#include <random>

namespace poly = omnitraj::poly;
using Eigen::VectorXd;

namespace {

std::mt19937 rng(20240611);

double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Coefficients of mixed sign and magnitude: a common factor 10^[-3, 3] so that tolerances
// that are relative to the polynomial's size get exercised, not just absolute ones.
VectorXd random_poly(int degree) {
  const double scale = std::pow(10.0, uniform(-3.0, 3.0));
  VectorXd c(degree + 1);
  for (int m = 0; m <= degree; ++m) c(m) = scale * uniform(-1.0, 1.0);
  return c;
}

// sum |c_m| |x|^m: bounds the value and, times n eps, the rounding error of Horner's rule.
double magnitude(const VectorXd& c, double x) {
  double sum = 0.0, power = 1.0;
  for (Eigen::Index m = 0; m < c.size(); ++m, power *= std::abs(x)) sum += std::abs(c(m)) * power;
  return sum;
}

// p^(k)(x) as a plain sum of monomials in long double: no Horner, no shared code with the library.
double reference_derivative(const VectorXd& c, double x, int k) {
  long double sum = 0.0L;
  for (Eigen::Index m = k; m < c.size(); ++m) {
    long double term = c(m);
    for (int j = 0; j < k; ++j) term *= static_cast<long double>(m - j);
    for (Eigen::Index j = 0; j < m - k; ++j) term *= x;
    sum += term;
  }
  return static_cast<double>(sum);
}

// The same size bound for p^(k): sum m!/(m-k)! |c_m| |x|^(m-k).
double derivative_magnitude(const VectorXd& c, double x, int k) {
  double sum = 0.0;
  for (Eigen::Index m = k; m < c.size(); ++m) {
    double term = std::abs(c(m));
    for (int j = 0; j < k; ++j) term *= static_cast<double>(m - j);
    sum += term * std::pow(std::abs(x), static_cast<double>(m - k));
  }
  return sum;
}

constexpr double eps = 2.220446049250313e-16;

void test_hand_computed() {
  VectorXd c(4);
  c << 1.0, 2.0, 3.0, 4.0;  // 1 + 2x + 3x^2 + 4x^3
  CHECK(poly::evaluate(c, 0.0) == 1.0);
  CHECK(poly::evaluate(c, 1.0) == 10.0);
  CHECK(poly::evaluate(c, -1.0) == -2.0);
  CHECK(poly::evaluate(c, 2.0) == 49.0);
  CHECK(poly::evaluate(c, 0.5) == 3.25);
  // p' = 2 + 6x + 12x^2, p'' = 6 + 24x, p''' = 24, p'''' = 0.
  CHECK(poly::evaluate_derivative(c, 2.0, 0) == 49.0);
  CHECK(poly::evaluate_derivative(c, 2.0, 1) == 62.0);
  CHECK(poly::evaluate_derivative(c, 2.0, 2) == 54.0);
  CHECK(poly::evaluate_derivative(c, 2.0, 3) == 24.0);
  CHECK(poly::evaluate_derivative(c, 2.0, 4) == 0.0);
  CHECK(poly::evaluate_derivative(c, 2.0, 7) == 0.0);

  VectorXd d1(3), d2(2), d3(1), d4(1), d9(1), d0(4);
  poly::derivative(c, 1, d1);
  poly::derivative(c, 2, d2);
  poly::derivative(c, 3, d3);
  poly::derivative(c, 4, d4);  // beyond the degree: the zero polynomial, one coefficient
  d9.setConstant(5.0);         // stale content must be overwritten
  poly::derivative(c, 9, d9);
  poly::derivative(c, 0, d0);
  CHECK(d1 == (VectorXd(3) << 2.0, 6.0, 12.0).finished());
  CHECK(d2 == (VectorXd(2) << 6.0, 24.0).finished());
  CHECK(d3(0) == 24.0);
  CHECK(d4(0) == 0.0);
  CHECK(d9(0) == 0.0);
  CHECK(d0 == c);

  // A constant: its value everywhere, derivative zero.
  VectorXd k(1);
  k << -7.5;
  CHECK(poly::evaluate(k, 123.0) == -7.5);
  CHECK(poly::evaluate_derivative(k, 123.0, 1) == 0.0);
  VectorXd dk(1);
  dk.setConstant(3.0);
  poly::derivative(k, 1, dk);
  CHECK(dk(0) == 0.0);

  // (1 + 2x)(3 + x) = 3 + 7x + 2x^2, scaled by 2 and added to what is there.
  VectorXd p(2), q(2), out(4);
  p << 1.0, 2.0;
  q << 3.0, 1.0;
  out << 1.0, 1.0, 1.0, 1.0;
  poly::multiply_add(p, q, 2.0, out.head(3));
  CHECK(out == (VectorXd(4) << 7.0, 15.0, 5.0, 1.0).finished());
  // Storage beyond p.size() + q.size() - 1 is left alone.
  poly::multiply_add(p, q, -2.0, out);
  CHECK(out == (VectorXd(4) << 1.0, 1.0, 1.0, 1.0).finished());
}

void test_random_evaluation() {
  int cases = 0;
  for (int degree = 0; degree <= 40; ++degree) {
    for (int trial = 0; trial < 25; ++trial, ++cases) {
      const VectorXd c = random_poly(degree);
      const double x = trial < 20 ? uniform(-1.0, 1.0) : uniform(-2.0, 2.0);
      // Horner's rule has a backward error of 2n eps per coefficient.
      const double value_tolerance = 4.0 * (degree + 1) * eps * magnitude(c, x);
      CHECK_NEAR(poly::evaluate(c, x), reference_derivative(c, x, 0), value_tolerance);
      for (int k = 0; k <= 4; ++k) {
        const double tolerance = 4.0 * (degree + 1) * eps * derivative_magnitude(c, x, k) + 1e-300;
        CHECK_NEAR(poly::evaluate_derivative(c, x, k), reference_derivative(c, x, k), tolerance);
        // derivative() and evaluate() give the same p^(k): both build the same coefficients.
        VectorXd d(std::max<Eigen::Index>(1, c.size() - k));
        poly::derivative(c, k, d);
        CHECK_NEAR(poly::evaluate(d, x), reference_derivative(c, x, k), tolerance);
      }
    }
  }
  std::printf("evaluation: %d random polynomials, degrees 0..40, k = 0..4\n", cases);
}

void test_random_multiply_add() {
  for (int trial = 0; trial < 400; ++trial) {
    const int dp = trial % 21, dq = (7 * trial) % 21;
    const VectorXd p = random_poly(dp), q = random_poly(dq), before = random_poly(dp + dq + 2);
    const double scale = uniform(-3.0, 3.0);
    VectorXd out = before;
    poly::multiply_add(p, q, scale, out);
    // Coefficientwise: out_k = before_k + scale sum_{i+j=k} p_i q_j, each summed in long double.
    bool match = true;
    for (int k = 0; k < out.size(); ++k) {
      long double sum = before(k), size = std::abs(before(k));
      for (int i = 0; i <= dp; ++i)
        if (k - i >= 0 && k - i <= dq) {
          sum += static_cast<long double>(scale) * p(i) * q(k - i);
          size += std::abs(scale * p(i) * q(k - i));
        }
      match &= std::abs(out(k) - static_cast<double>(sum)) <= 4.0 * (dp + 2) * eps * static_cast<double>(size);
    }
    CHECK(match);
    // The defining property at a random point: (out - before)(x) == scale p(x) q(x).
    const double x = uniform(-1.0, 1.0);
    const VectorXd added = out - before;
    const double size = std::abs(scale) * magnitude(p, x) * magnitude(q, x);
    CHECK_NEAR(poly::evaluate(added, x), scale * poly::evaluate(p, x) * poly::evaluate(q, x),
               8.0 * (dp + dq + 2) * eps * size + 8.0 * (dp + dq + 2) * eps * magnitude(before, x));
  }
}

// ---- Chebyshev series: p(tau) = sum c_k T_k(2 tau - 1) ----

// T_k(s) = cos(k theta) and T_k'(s) = k sin(k theta) / sin(theta) for s = cos(theta): references
// that share nothing with Clenshaw's recurrence or the library's derivative recurrence.
long double chebyshev_reference(const VectorXd& c, double tau, int k) {
  const long double theta = std::acos(static_cast<long double>(2.0 * tau - 1.0));
  long double sum = 0.0L;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    if (k == 0) sum += c(j) * std::cos(j * theta);
    else sum += c(j) * 2.0L * j * std::sin(j * theta) / std::sin(theta);  // d/dtau = 2 d/ds
  }
  return sum;
}

void test_chebyshev_hand_computed() {
  // T_0 = 1, T_1 = s, T_2 = 2 s^2 - 1, T_3 = 4 s^3 - 3 s with s = 2 tau - 1.
  const VectorXd t2 = VectorXd::Unit(3, 2), t3 = VectorXd::Unit(4, 3);
  CHECK(omnitraj::cheb::evaluate(t2, 0.0) == 1.0);
  CHECK(omnitraj::cheb::evaluate(t2, 0.5) == -1.0);
  CHECK(omnitraj::cheb::evaluate(t2, 0.75) == -0.5);  // s = 1/2
  CHECK(omnitraj::cheb::evaluate(t3, 0.75) == -1.0);  // 4/8 - 3/2
  CHECK(omnitraj::cheb::evaluate(VectorXd(), 0.3) == 0.0);
  // tau = (T_0 + T_1) / 2, tau^2 = 3/8 T_0 + 1/2 T_1 + 1/8 T_2: exact in binary.
  CHECK(omnitraj::cheb::from_monomial((VectorXd(2) << 0.0, 1.0).finished()) == (VectorXd(2) << 0.5, 0.5).finished());
  CHECK(omnitraj::cheb::from_monomial((VectorXd(3) << 0.0, 0.0, 1.0).finished()) ==
        (VectorXd(3) << 0.375, 0.5, 0.125).finished());
  CHECK(omnitraj::cheb::to_monomial((VectorXd(3) << 0.375, 0.5, 0.125).finished()) ==
        (VectorXd(3) << 0.0, 0.0, 1.0).finished());
  CHECK(omnitraj::cheb::to_monomial(t3) == (VectorXd(4) << -1.0, 18.0, -48.0, 32.0).finished());  // T_3(2 tau - 1)
  // d/dtau T_3(2 tau - 1) = 2 (12 s^2 - 3) = 2 (6 T_2 + 3 T_0) = 6 T_0 + 12 T_2.
  VectorXd d3(3);
  d3.setConstant(9.0);  // stale content must be overwritten
  omnitraj::cheb::derivative(t3, d3);
  CHECK(d3 == (VectorXd(3) << 6.0, 0.0, 12.0).finished());
  VectorXd d0(1);
  d0.setConstant(9.0);
  omnitraj::cheb::derivative(VectorXd::Constant(1, 4.0), d0);
  CHECK(d0(0) == 0.0);
  // T_2 T_3 = (T_5 + T_1) / 2, added with scale 2 to what is there.
  VectorXd product = VectorXd::Ones(7);
  omnitraj::cheb::multiply_add(t2, t3, 2.0, product.head(6));
  CHECK(product == (VectorXd(7) << 1.0, 2.0, 1.0, 1.0, 1.0, 2.0, 1.0).finished());
}

void test_chebyshev_random() {
  int cases = 0;
  for (int degree = 0; degree <= 40; ++degree) {
    for (int trial = 0; trial < 20; ++trial) {
      const VectorXd c = random_poly(degree);
      // |T_k| <= 1, so sum |c_k| bounds p and its rounding on [0, 1]; p' is up to 2 n^2 larger.
      const double size = c.cwiseAbs().sum();
      VectorXd d(std::max(1, degree));
      omnitraj::cheb::derivative(c, d);
      for (int point = 0; point < 6; ++point, ++cases) {
        const double tau = point == 0 ? 0.5 : uniform(1e-3, 1.0 - 1e-3);  // sin(theta) > 0 for the reference
        CHECK_NEAR(omnitraj::cheb::evaluate(c, tau), static_cast<double>(chebyshev_reference(c, tau, 0)),
                   8.0 * (degree + 1) * eps * size);
        CHECK_NEAR(omnitraj::cheb::evaluate(d, tau), static_cast<double>(chebyshev_reference(c, tau, 1)),
                   16.0 * (degree + 1) * (degree + 1) * (degree + 1) * eps * size + 1e-300);
      }
      // The product, at a random point.
      const VectorXd q = random_poly(degree % 13);
      VectorXd product = VectorXd::Zero(c.size() + q.size() - 1);
      const double scale = uniform(-2.0, 2.0);
      omnitraj::cheb::multiply_add(c, q, scale, product);
      const double tau = uniform(0.0, 1.0);
      CHECK_NEAR(omnitraj::cheb::evaluate(product, tau),
                 scale * omnitraj::cheb::evaluate(c, tau) * omnitraj::cheb::evaluate(q, tau),
                 16.0 * (degree + 14) * eps * std::abs(scale) * size * q.cwiseAbs().sum());
      // Monomial -> Chebyshev is well conditioned (tau^m has positive coefficients summing to 1);
      // the value of the converted series is the monomial's.
      const VectorXd m = random_poly(degree);
      const VectorXd converted = omnitraj::cheb::from_monomial(m);
      CHECK(converted.size() == m.size());
      CHECK_NEAR(omnitraj::cheb::evaluate(converted, tau), reference_derivative(m, tau, 0),
                 8.0 * (degree + 1) * eps * m.cwiseAbs().sum());
      // Chebyshev -> monomial is not (coefficients grow like 5.8^n), but for low degree the round
      // trip is exact to rounding of the monomial coefficients' size.
      if (degree <= 12) {
        const VectorXd monomial = omnitraj::cheb::to_monomial(c);
        const VectorXd back = omnitraj::cheb::from_monomial(monomial);
        CHECK((back - c).cwiseAbs().maxCoeff() <= 8.0 * (degree + 1) * eps * monomial.cwiseAbs().sum());
        CHECK_NEAR(poly::evaluate(monomial, tau), omnitraj::cheb::evaluate(c, tau),
                   8.0 * (degree + 1) * eps * monomial.cwiseAbs().sum());
      }
    }
  }
  std::printf("chebyshev: %d point comparisons, degrees 0..40\n", cases);
}

}  // namespace

int main() {
  test_hand_computed();
  test_random_evaluation();
  test_random_multiply_add();
  test_chebyshev_hand_computed();
  test_chebyshev_random();
  return check::report();
}
