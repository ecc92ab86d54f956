// omnitraj::detail::ReducedNlp, the NLP Ipopt sees: its boundary conditions, its exact quadratic
// cost, and its constraint "slots" with their first and second derivatives.
//
// Every reference is computed independently of the library: boundary states from the trajectory,
// the cost by Gauss-Legendre quadrature of the integrand, derivatives by central finite differences.

#include <cmath>

#include "check.hpp"

#include "plan/reduced_nlp.hpp"

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using omnitraj::Problem;
using omnitraj::detail::ReducedNlp;

namespace {

// OMNITRAJ_QUICK (set by the sanitizer run, where every evaluation is ~20x slower): a quarter of
// the random cases of the slot tests, the same properties.
int cases(int count) { return std::getenv("OMNITRAJ_QUICK") ? count / 4 : count; }

std::mt19937 rng(7);

double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng); }
int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

VectorXd random_vector(Eigen::Index size, double scale) {
  VectorXd v(size);
  for (auto& x : v) x = scale * normal();
  return v;
}

// Random start and goal (positions and velocities), duration and degree; the default weights.
Problem random_problem(int degree) {
  Problem p;
  p.degree = degree;
  p.tf = uniform(0.5, 10.0);
  p.start << uniform(-2.0, 2.0), uniform(-2.0, 2.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0);
  p.goal << uniform(-2.0, 2.0), uniform(-2.0, 2.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0);
  return p;
}

// ---- (a) boundary conditions ----

void test_boundary_conditions() {
  int cases = 0;
  double worst = 0.0;
  for (int degree = 4; degree <= 16; ++degree) {
    for (int trial = 0; trial < 40; ++trial, ++cases) {
      const Problem p = random_problem(degree);
      const ReducedNlp nlp(p, 1);
      CHECK(nlp.num_free() == 2 * (degree - 3));
      // z of the problem's own size: the boundary conditions must hold for every z, not just near
      // the optimum; larger z only scale the rounding of the sums that meet them.
      const double size = omnitraj::problem_size(p);
      const VectorXd z = random_vector(nlp.num_free(), size);
      const omnitraj::Trajectory t = nlp.trajectory(z);
      CHECK(t.degree() == degree);
      CHECK(t.duration() == p.tf);
      const double tf = p.tf;
      Eigen::Matrix<double, 8, 1> residual;
      residual << t.position(0.0) - p.start.head<2>(), tf * (t.velocity(0.0) - p.start.tail<2>()),
          t.position(tf) - p.goal.head<2>(), tf * (t.velocity(tf) - p.goal.tail<2>());
      const double error = residual.cwiseAbs().maxCoeff() / size;
      worst = std::max(worst, error);
      CHECK(error <= 1e-12);
      CHECK(omnitraj::certify(p, t).boundary_error <= 1e-12);
      // z is an affine parametrization of all trajectories that meet the conditions: distinct z,
      // distinct trajectories (the basis has full rank).
      VectorXd other = z;
      other(trial % nlp.num_free()) += size;
      const omnitraj::Trajectory u = nlp.trajectory(other);
      double difference = 0.0;
      for (int i = 1; i < 10; ++i) difference = std::max(difference, (u.position(tf * i / 10.0) - t.position(tf * i / 10.0)).norm());
      CHECK(difference > 1e-6 * size);
    }
  }
  std::printf("(a) boundary conditions: %d cases, degrees 4..16, worst relative residual %.3g\n", cases, worst);
}

// ---- (b) the cost against quadrature ----

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n; exact for degree 2n - 1.
void gauss_legendre(int n, VectorXd& nodes, VectorXd& weights) {
  nodes.resize(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) {
    long double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    long double derivative = 0.0L;
    for (int iteration = 0; iteration < 100; ++iteration) {
      long double p0 = 1.0L, p1 = x;  // P_0, P_1; the recurrence gives P_n and P_{n-1}
      for (int k = 2; k <= n; ++k) {
        const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0L);
      const long double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-19L) break;
    }
    nodes(i) = static_cast<double>(x);
    weights(i) = static_cast<double>(2.0L / ((1.0L - x * x) * derivative * derivative));
  }
}

// J = 1/2 integral_0^tf ((X - X_ref)'Q(X - X_ref) + U'RU) dt, X_ref = (start position, 0, 0), by
// 64-point Gauss-Legendre: the integrand is a polynomial of degree 2n <= 32 in t, well below the
// rule's exact degree 127, so only rounding remains.
double quadrature_cost(const Problem& p, const omnitraj::Trajectory& t) {
  static VectorXd nodes, weights;
  if (nodes.size() == 0) gauss_legendre(64, nodes, weights);
  double sum = 0.0;
  for (int i = 0; i < nodes.size(); ++i) {
    const double time = 0.5 * p.tf * (nodes(i) + 1.0);
    Eigen::Vector4d X;
    X << t.position(time) - p.start.head<2>(), t.velocity(time);
    const Eigen::Vector2d U = t.acceleration(time);
    sum += weights(i) * (X.dot(p.Q * X) + U.dot(p.R * U));
  }
  return 0.5 * 0.5 * p.tf * sum;
}

void test_quadrature_rule() {
  // The rule itself: weights sum to 2, and x^62 integrates to 2 / 63 exactly.
  VectorXd nodes, weights;
  gauss_legendre(64, nodes, weights);
  CHECK_NEAR(weights.sum(), 2.0, 1e-14);
  double moment = 0.0;
  for (int i = 0; i < 64; ++i) moment += weights(i) * std::pow(nodes(i), 62);
  CHECK_NEAR(moment, 2.0 / 63.0, 1e-14);
}

// Random symmetric PSD Q with cross terms (rank 1..4, so also singular) and random SPD R.
void random_weights(Problem& p) {
  const int rank = integer(1, 4);
  Eigen::MatrixXd A(4, rank);
  for (auto& a : A.reshaped()) a = normal();
  p.Q = A * A.transpose();
  Eigen::Matrix2d B;
  for (auto& b : B.reshaped()) b = normal();
  p.R = B * B.transpose() + 0.1 * Eigen::Matrix2d::Identity();
}

void test_cost() {
  int cases = 0, asymmetric = 0;
  double worst = 0.0, worst_cost = 0.0, worst_asymmetry = 0.0;
  for (int degree = 4; degree <= 16; ++degree) {
    for (int trial = 0; trial < 20; ++trial, ++cases) {
      Problem p = random_problem(degree);
      if (trial > 0) random_weights(p);  // trial 0 keeps the paper's I4, I2
      const ReducedNlp nlp(p, 1);
      const VectorXd z = random_vector(nlp.num_free(), omnitraj::problem_size(p));
      const omnitraj::Trajectory t = nlp.trajectory(z);
      const double reference = quadrature_cost(p, t);
      const double error = std::abs(nlp.cost(z) - reference) / reference;
      worst = std::max(worst, error);
      CHECK(error <= 1e-10);
      const double public_error = std::abs(omnitraj::trajectory_cost(p, t) - reference) / reference;
      worst_cost = std::max(worst_cost, public_error);
      CHECK(public_error <= 1e-10);
      // cost_gradient is the gradient of cost: a quadratic, so central differences are exact up to
      // rounding, whatever the step.
      VectorXd gradient(nlp.num_free());
      nlp.cost_gradient(z, gradient);
      bool gradient_ok = true;
      const double h = 1e-3 * omnitraj::problem_size(p);
      for (int j = 0; j < nlp.num_free(); ++j) {
        VectorXd plus = z, minus = z;
        plus(j) += h;
        minus(j) -= h;
        const double fd = (nlp.cost(plus) - nlp.cost(minus)) / (2 * h);
        gradient_ok &= std::abs(fd - gradient(j)) <= 1e-9 * gradient.norm() + 1e-13 * reference / h;  // rounding / h
      }
      CHECK(gradient_ok);
      // H is symmetrized on construction (0.5 (H + H')), so it should be symmetric exactly, not
      // only to rounding: exact symmetry is what the symmetrization is for.
      const MatrixXd& H = nlp.cost_hessian();
      const double asymmetry = (H - H.transpose()).cwiseAbs().maxCoeff() / H.cwiseAbs().maxCoeff();
      worst_asymmetry = std::max(worst_asymmetry, asymmetry);
      if (asymmetry > 0.0) ++asymmetric;
      CHECK(asymmetry <= 1e-14);  // and in any case symmetric to rounding
    }
  }
  // Known bug (reduced_nlp.cpp, constructor): H_ = 0.5 * (H_ + H_.transpose()) reads H_ while
  // writing it (Eigen aliasing), so the upper triangle becomes 0.75 H + 0.25 H', not the mean.
  std::printf("(b) cost Hessian: %d of %d not exactly symmetric, worst relative asymmetry %.3g\n", asymmetric, cases,
              worst_asymmetry);
  CHECK(asymmetric == 0);
  std::printf("(b) cost: %d cases, worst relative error %.3g (ReducedNlp), %.3g (trajectory_cost)\n", cases, worst,
              worst_cost);

  // At the unconstrained optimum too, where J is smallest against the terms 1/2 z'Hz and g'z, so
  // that the quadratic form cancels most there; random weights (e.g. a rank-1 Q) give optimal
  // paths with boundary layers, the hardest to represent.
  double worst_at_optimum = 0.0;
  for (int degree = 4; degree <= 16; ++degree) {
    for (int trial = 0; trial < 10; ++trial) {
      Problem p = random_problem(degree);
      if (trial % 2) random_weights(p);
      const ReducedNlp nlp(p, 1);
      const VectorXd z = nlp.unconstrained_optimum();
      const double reference = quadrature_cost(p, nlp.trajectory(z));
      worst_at_optimum = std::max(worst_at_optimum, std::abs(nlp.cost(z) - reference) / reference);
    }
  }
  std::printf("(b) cost at the unconstrained optimum, degrees 4..16: worst relative error %.3g\n", worst_at_optimum);
  CHECK(worst_at_optimum <= 1e-10);
}

// ---- (c) slot values and their derivatives against finite differences ----

// A random problem with constraints that bind somewhere: obstacles placed near the unconstrained
// path (so their polynomials have interior minima), limits a little above or below its peaks.
Problem random_constrained_problem() {
  Problem p = random_problem(integer(4, 10));
  const ReducedNlp plain(p, 1);
  const omnitraj::Trajectory path = plain.trajectory(plain.unconstrained_optimum());
  const int obstacles = integer(1, 3);
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector2d near = path.position(uniform(0.2, 0.8) * p.tf);
    const double size = omnitraj::problem_size(p);
    p.obstacles.push_back({near(0) + 0.2 * size * normal(), near(1) + 0.2 * size * normal(), uniform(0.05, 0.3) * size});
  }
  if (integer(0, 3) > 0) p.vmax = uniform(0.7, 1.3) * omnitraj::peak_norm(path, 1);
  if (integer(0, 3) > 0) p.amax = uniform(0.7, 1.3) * omnitraj::peak_norm(path, 2);
  return p;
}

// random_constrained_problem with its world grown: obstacles that move and grow, one that follows
// a path ending within tf, a wall beside the path and bounds around it.
Problem random_world_problem() {
  Problem p = random_constrained_problem();
  const ReducedNlp plain(p, 1);
  const omnitraj::Trajectory path = plain.trajectory(plain.unconstrained_optimum());
  const double size = omnitraj::problem_size(p);
  for (omnitraj::Obstacle& o : p.obstacles) {
    o.vx = 0.1 * size / p.tf * normal();
    o.vy = 0.1 * size / p.tf * normal();
    o.growth = uniform(0.0, 0.05) * o.radius / p.tf;
  }
  VectorXd ox(6), oy(6);  // a path of 0.6 tf near the robot's
  for (int k = 0; k < 6; ++k) {
    ox(k) = k == 0 ? path.position(0.5 * p.tf)(0) : 0.3 * size * normal() / std::pow(p.tf, k);
    oy(k) = k == 0 ? path.position(0.5 * p.tf)(1) : 0.3 * size * normal() / std::pow(p.tf, k);
  }
  p.obstacles.push_back(omnitraj::Obstacle::following(omnitraj::Trajectory(ox, oy, 0.6 * p.tf), uniform(0.05, 0.2) * size));
  const Eigen::Vector2d a = path.position(uniform(0.2, 0.8) * p.tf) + 0.2 * size * Eigen::Vector2d(normal(), normal());
  const Eigen::Vector2d b = a + 0.5 * size * Eigen::Vector2d(normal(), normal());
  p.walls.push_back({a(0), a(1), b(0), b(1), uniform(0.02, 0.1) * size});
  Eigen::Vector2d low = path.position(0.0), high = low;
  for (int i = 0; i <= 20; ++i) {
    low = low.cwiseMin(path.position(p.tf * i / 20.0));
    high = high.cwiseMax(path.position(p.tf * i / 20.0));
  }
  p.bounds = Eigen::Vector4d(low(0) - 0.05 * size, low(1) - 0.05 * size, high(0) + 0.05 * size, high(1) + 0.05 * size);
  return p;
}

struct Probe {
  VectorXd values[5];  // slot values at z + k h d, k = -2..2
};

struct SlotStats {
  int compared = 0, skipped = 0, jacobian_failures = 0, hessian_failures = 0;
  double worst_jacobian = 0.0, worst_hessian = 0.0;
};

// Compares the slot's directional derivative J d and curvature d'Hd with Richardson-extrapolated
// central differences, if the slot's value is smooth over [z - 2h d, z + 2h d]: the second
// differences at steps h and 2h must agree, which fails by orders of magnitude wherever the slot
// changes the minimum it holds (a jump, or a kink where two minima trade places) inside the stencil.
void compare_direction(ReducedNlp& nlp, const VectorXd& z, const VectorXd& d, double h, SlotStats& stats) {
  Probe probe;
  for (int k = -2; k <= 2; ++k) {
    nlp.evaluate(z + (k * h) * d);
    probe.values[k + 2] = nlp.slot_values();
  }
  nlp.evaluate(z);
  const VectorXd v = nlp.slot_values();
  const MatrixXd J = nlp.slot_jacobian();
  std::vector<double> multipliers(nlp.num_slots(), 0.0);
  for (int s = 0; s < nlp.num_slots(); ++s) {
    const double m2 = probe.values[0](s), m1 = probe.values[1](s), p1 = probe.values[3](s), p2 = probe.values[4](s);
    const double v0 = v(s);
    const double d1_h = (p1 - m1) / (2 * h), d1_2h = (p2 - m2) / (4 * h);
    const double d2_h = (p1 - 2 * v0 + m1) / (h * h), d2_2h = (p2 - 2 * v0 + m2) / (4 * h * h);
    // Padding slots (no minimum to hold) are the constant 1 with zero gradient.
    if (v0 == 1.0 && J.row(s).isZero(0.0)) continue;
    // Smoothness: both steps see the same curvature and slope, to what the next Taylor terms allow.
    const double scale = std::abs(v0) + std::abs(d1_h) + std::abs(d2_h) + 1e-12;
    if (std::abs(d2_h - d2_2h) > 1e-3 * scale || std::abs(d1_h - d1_2h) > 1e-4 * scale) {
      ++stats.skipped;
      continue;
    }
    ++stats.compared;
    const double slope = (4 * d1_h - d1_2h) / 3, curvature = (4 * d2_h - d2_2h) / 3;
    const double jacobian_error = std::abs(J.row(s).dot(d) - slope) / (J.row(s).norm() * d.norm() + std::abs(v0) + 1e-12);
    // A wall crossing's slot (value below -1, reduced_nlp.hpp) is first order: no Hessian to compare.
    const bool first_order = v0 < -1.0 - 1e-12;
    std::fill(multipliers.begin(), multipliers.end(), 0.0);
    multipliers[s] = 1.0;
    MatrixXd hessian = MatrixXd::Zero(nlp.num_free(), nlp.num_free());
    nlp.add_slot_hessians(multipliers.data(), hessian);
    const double predicted = d.dot(hessian * d);
    const double hessian_error =
        std::abs(predicted - curvature) / (hessian.norm() * d.squaredNorm() + std::abs(v0) + 1e-12);
    stats.worst_jacobian = std::max(stats.worst_jacobian, jacobian_error);
    stats.worst_hessian = std::max(stats.worst_hessian, hessian_error);
    if (jacobian_error > 1e-7) {
      ++stats.jacobian_failures;
      if (stats.jacobian_failures <= 5)
        std::printf("  slot %d (value %.6g): J d = %.12g, finite differences %.12g (steps h, 2h: %.12g, %.12g)\n", s,
                    v0, J.row(s).dot(d), slope, d1_h, d1_2h);
    }
    if (hessian_error > 1e-4 && !first_order) {
      ++stats.hessian_failures;
      if (stats.hessian_failures <= 5)
        std::printf("  slot %d: d'Hd = %.10g, finite differences %.10g (step %.3g)\n", s, predicted, curvature, h);
    }
  }
}

void test_slot_derivatives() {
  SlotStats stats;
  int problems = 0, points = 0;
  for (int trial = 0; trial < cases(60); ++trial, ++problems) {
    const Problem p = random_constrained_problem();
    const int per_constraint = integer(1, 3);
    ReducedNlp nlp(p, per_constraint);
    const std::vector<omnitraj::ConstraintSpec> specs = omnitraj::constraint_specs(p);
    const bool has_acceleration = p.amax != omnitraj::no_limit;
    CHECK(nlp.num_slots() == static_cast<int>(specs.size()) * per_constraint + (has_acceleration ? 2 : 0));
    const double size = omnitraj::problem_size(p);
    for (int point = 0; point < 4; ++point, ++points) {
      const VectorXd z = nlp.unconstrained_optimum() + random_vector(nlp.num_free(), 0.1 * size);
      const double h = 1e-4 * size;  // Richardson: truncation ~h^4, rounding ~eps / h^2 in the curvature
      // Every coordinate direction (the full gradient, the Hessian's diagonal) and a few random
      // directions (the off-diagonal entries of the Hessian).
      for (int j = 0; j < nlp.num_free(); ++j) compare_direction(nlp, z, VectorXd::Unit(nlp.num_free(), j), h, stats);
      for (int r = 0; r < 3; ++r) compare_direction(nlp, z, random_vector(nlp.num_free(), 1.0).normalized(), h, stats);
    }
  }
  std::printf("(c) slots: %d problems, %d points, %d slot-direction comparisons (%d skipped as non-smooth), "
              "worst relative error: Jacobian %.3g, Hessian %.3g\n",
              problems, points, stats.compared, stats.skipped, stats.worst_jacobian, stats.worst_hessian);
  CHECK(stats.compared >= 300);
  CHECK(stats.jacobian_failures == 0);
  CHECK(stats.hessian_failures == 0);

  // The same for the world's constraints: moving, growing and followed obstacles, walls, bounds;
  // in a third of them the goal position free (its end slots, and the end position's columns).
  SlotStats world;
  for (int trial = 0; trial < cases(40); ++trial) {
    Problem p = random_world_problem();
    p.free_goal_position = trial % 3 == 0;
    ReducedNlp nlp(p, integer(1, 3));
    const double size = omnitraj::problem_size(p);
    for (int point = 0; point < 4; ++point) {
      const VectorXd z = nlp.unconstrained_optimum() + random_vector(nlp.num_free(), 0.1 * size);
      const double h = 1e-4 * size;
      for (int j = 0; j < nlp.num_free(); ++j) compare_direction(nlp, z, VectorXd::Unit(nlp.num_free(), j), h, world);
      for (int r = 0; r < 3; ++r) compare_direction(nlp, z, random_vector(nlp.num_free(), 1.0).normalized(), h, world);
    }
  }
  std::printf("(c) world slots: %d slot-direction comparisons (%d skipped as non-smooth), worst relative error: "
              "Jacobian %.3g, Hessian %.3g\n", world.compared, world.skipped, world.worst_jacobian, world.worst_hessian);
  CHECK(world.compared >= 300);
  CHECK(world.jacobian_failures == 0);
  CHECK(world.hessian_failures == 0);
}

// Slots are the certificate's margins in distance form: for every constraint, its lowest slot is at
// least the exact minimum over [0, 1], and equals it when that minimum is interior. The certificate
// reports m = g / scale = sign (N^2 - rho^2) / rho^2 (N the distance or norm, rho = r, vmax or
// amax); the slot is c = sign (N - rho) / rho, so c = sign (sqrt(1 + sign m) - 1), increasing in m.
double distance_form(const omnitraj::ConstraintMargin& margin) {
  const double sign = margin.kind == omnitraj::ConstraintKind::obstacle ? 1.0 : -1.0;
  return sign * (std::sqrt(std::max(0.0, 1.0 + sign * margin.relative_margin())) - 1.0);
}

void test_slots_against_certificate() {
  int interior = 0;
  for (int trial = 0; trial < cases(100); ++trial) {
    const Problem p = random_constrained_problem();
    const int per_constraint = integer(1, 3);
    ReducedNlp nlp(p, per_constraint);
    const VectorXd z = nlp.unconstrained_optimum() + random_vector(nlp.num_free(), 0.1 * omnitraj::problem_size(p));
    nlp.evaluate(z);
    const VectorXd& values = nlp.slot_values();
    const MatrixXd& jacobian = nlp.slot_jacobian();
    const omnitraj::Trajectory t = nlp.trajectory(z);
    const omnitraj::Certificate certificate = omnitraj::certify(p, t);
    const std::vector<omnitraj::ConstraintSpec> specs = omnitraj::constraint_specs(p);
    int slot = 0;
    for (std::size_t i = 0; i < certificate.constraints.size(); ++i) {
      const omnitraj::ConstraintMargin& margin = certificate.constraints[i];
      const int count = per_constraint + (margin.kind == omnitraj::ConstraintKind::acceleration ? 2 : 0);
      // Padding slots (fewer minima than slots) hold the constant 1, not a value of the constraint.
      double lowest = 1e300;
      for (int s = slot; s < slot + count; ++s)
        if (!(values(s) == 1.0 && jacobian.row(s).isZero(0.0))) lowest = std::min(lowest, values(s));
      slot += count;
      // The certificate evaluates the expanded polynomial g of degree 2(n - k), whose rounding is
      // n eps sum |g_m| rather than eps |g|; the slot evaluates the distance directly. Compare to
      // that error, carried through c = sqrt(1 + m) - 1 (slope 1 / (2 (1 + c))).
      const int n = p.degree, k = specs[i].order;
      const omnitraj::ConstraintPart& part = specs[i].parts.front();  // these problems' constraints have one part each
      VectorXd g(omnitraj::constraint_length(specs[i], part, n + 1 - k));
      omnitraj::constraint_polynomial(specs[i], part, t.x_chebyshev(k), t.y_chebyshev(k), g);
      const double exact = distance_form(margin);
      const double tolerance = 1e-13 + 4e-16 * (n + 1) * g.cwiseAbs().sum() / margin.scale / (2.0 * std::max(1e-3, 1.0 + exact));
      CHECK(lowest >= exact - tolerance);
      const double tau = margin.time / p.tf;
      if (tau > 1e-6 && tau < 1.0 - 1e-6) {
        ++interior;
        CHECK_NEAR(lowest, exact, tolerance);
      }
    }
    CHECK(slot == nlp.num_slots());
  }
  std::printf("slots vs certificate: %d interior minima compared\n", interior);
  CHECK(interior >= cases(100) / 2);
}

void test_hessian_accumulates() {
  const Problem p = random_constrained_problem();
  ReducedNlp nlp(p, 2);
  nlp.evaluate(nlp.unconstrained_optimum());
  const int n = nlp.num_free();
  // add_slot_hessians adds, and is linear in the multipliers.
  std::vector<double> multipliers(nlp.num_slots());
  for (auto& m : multipliers) m = uniform(-2.0, 2.0);
  MatrixXd sum = MatrixXd::Identity(n, n);
  nlp.add_slot_hessians(multipliers.data(), sum);
  MatrixXd parts = MatrixXd::Identity(n, n);
  for (int s = 0; s < nlp.num_slots(); ++s) {
    std::vector<double> one(nlp.num_slots(), 0.0);
    one[s] = multipliers[s];
    nlp.add_slot_hessians(one.data(), parts);
  }
  CHECK((sum - parts).norm() <= 1e-12 * sum.norm());
  CHECK((sum - sum.transpose()).norm() <= 1e-14 * sum.norm());
}

// ---- (d) the unconstrained optimum and from_trajectory ----

// eps sum |a_m| tf^m over both axes [m]: the rounding of the paper's form of a trajectory, the
// accuracy anything passed through x_coeffs() and y_coeffs() can keep.
double monomial_rounding(const omnitraj::Trajectory& t) {
  double sum = 0.0, power = 1.0;
  for (int m = 0; m <= t.degree(); ++m, power *= t.duration())
    sum = std::max(sum, (std::abs(t.x_coeffs()(m)) + std::abs(t.y_coeffs()(m))) * power);
  return 2.2e-16 * (t.degree() + 1) * sum;
}

void test_optimum_and_round_trip() {
  double worst_round_trip = 0.0, worst_embedding = 0.0;
  for (int degree = 4; degree <= 16; ++degree) {
    double worst_gradient = 0.0, worst_excess = -1.0;
    int increases = 0;
    for (int trial = 0; trial < 10; ++trial) {
      Problem p = random_problem(degree);
      if (trial % 2) random_weights(p);
      const ReducedNlp nlp(p, 1);
      const VectorXd z = nlp.unconstrained_optimum();
      VectorXd gradient(nlp.num_free());
      nlp.cost_gradient(z, gradient);
      // Zero up to the rounding of H z + g, i.e. relative to the size of its terms: a backward
      // stable solve achieves that however ill-conditioned H is.
      const double terms = (nlp.cost_hessian().cwiseAbs() * z.cwiseAbs()).norm() + 1e-300;
      worst_gradient = std::max(worst_gradient, gradient.norm() / terms);
      // A degree-n polynomial can be any degree-(n-1) one: the optimum can only get cheaper.
      // Costs by quadrature, independent of the H, g, c under test.
      if (degree > 4) {
        Problem lower = p;
        lower.degree = degree - 1;
        const ReducedNlp lower_nlp(lower, 1);
        const omnitraj::Trajectory lower_t = lower_nlp.trajectory(lower_nlp.unconstrained_optimum());
        const double lower_cost = quadrature_cost(p, lower_t);
        // The lower optimum as z of the degree-n problem: the same trajectory, to rounding.
        const omnitraj::Trajectory embedded = nlp.trajectory(nlp.from_trajectory(lower_t));
        double difference = 0.0;
        for (int i = 0; i <= 20; ++i)
          difference = std::max(difference, (embedded.position(p.tf * i / 20.0) - lower_t.position(p.tf * i / 20.0)).norm());
        worst_embedding = std::max(worst_embedding, difference / omnitraj::problem_size(p));
        CHECK(difference <= 1e-13 * omnitraj::problem_size(p) + 10.0 * monomial_rounding(lower_t));
        const double excess = quadrature_cost(p, nlp.trajectory(z)) / lower_cost - 1.0;
        worst_excess = std::max(worst_excess, excess);
        if (excess > 1e-9) ++increases;
      }

      // A trajectory's own physical coefficients give back the same trajectory. The paper's form
      // (powers of t) is ill-conditioned at high degree: its coefficients grow like 5.8^n against
      // the Chebyshev ones, so the round trip is exact to the rounding of those coefficients.
      const VectorXd w = random_vector(nlp.num_free(), omnitraj::problem_size(p));
      const omnitraj::Trajectory t = nlp.trajectory(w);
      const omnitraj::Trajectory again = nlp.trajectory(nlp.from_trajectory(omnitraj::Trajectory(t.x_coeffs(), t.y_coeffs(), p.tf)));
      double error = 0.0;
      for (int i = 0; i <= 20; ++i) error = std::max(error, (again.position(p.tf * i / 20.0) - t.position(p.tf * i / 20.0)).norm());
      const double bound = 1e-13 * omnitraj::problem_size(p) + 10.0 * monomial_rounding(t);
      worst_round_trip = std::max(worst_round_trip, error / bound);
      CHECK(error <= bound);
    }
    // One check per degree, so that a failure names the degrees it happens at.
    std::printf("(d) degree %2d: unconstrained optimum, worst relative gradient %.3g, %d of 10 costlier than degree %d "
                "(worst by %.3g relative)\n", degree, worst_gradient, increases, degree - 1, worst_excess);
    CHECK(worst_gradient <= 1e-10);
    CHECK(increases == 0);
  }
  std::printf("(d) from_trajectory round trip: worst error %.3g of its bound; lower degrees embedded to %.3g of the size\n",
              worst_round_trip, worst_embedding);

  // Shorter coefficient vectors count the missing ones as zero; a_0..a_3 are replaced by what
  // the boundary conditions fix.
  const Problem p = random_problem(6);
  const ReducedNlp nlp(p, 1);
  const VectorXd x = (VectorXd(6) << 9.0, 9.0, 9.0, 9.0, 0.5, 0.0).finished();
  const VectorXd y = (VectorXd(6) << 9.0, 9.0, 9.0, 9.0, -0.25, 0.125).finished();
  const omnitraj::Trajectory guess(x, y, p.tf);
  const VectorXd z = nlp.from_trajectory(guess);
  CHECK(z.size() == 6);
  const omnitraj::Trajectory t = nlp.trajectory(z);
  // The expected trajectory, built independently in powers of t: the guess's a_4.. (a_6 = 0) plus
  // the cubic that meets the boundary states, from a 4 x 4 solve.
  Eigen::Matrix4d hermite;  // rows: value and slope at 0 and tf of 1, t, t^2, t^3
  const double tf = p.tf;
  hermite << 1, 0, 0, 0, 0, 1, 0, 0, 1, tf, tf * tf, tf * tf * tf, 0, 1, 2 * tf, 3 * tf * tf;
  VectorXd expected[2];
  double guess_size = 0.0;  // sum |a_m| tf^m over both axes [m]
  for (int axis = 0; axis < 2; ++axis) {
    const VectorXd& c = axis == 0 ? x : y;
    VectorXd high = VectorXd::Zero(7);
    high.segment(4, 2) = c.segment(4, 2);
    const omnitraj::Trajectory h(high, VectorXd::Zero(7), tf);
    const Eigen::Vector4d rhs(p.start(axis) - h.position(0.0)(0), p.start(2 + axis) - h.velocity(0.0)(0),
                              p.goal(axis) - h.position(tf)(0), p.goal(2 + axis) - h.velocity(tf)(0));
    expected[axis] = high;
    expected[axis].head(4) += hermite.lu().solve(rhs);
    for (int m = 0; m < c.size(); ++m) guess_size += std::abs(c(m)) * std::pow(tf, m);
  }
  const omnitraj::Trajectory reference(expected[0], expected[1], tf);
  // Equal up to the rounding of the guess's own size: its a_0..a_3 (9 m, 9 m/s, ...) enter the
  // Chebyshev series the NLP computes in and are removed there, which leaves eps times their size.
  double error = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const double at = tf * i / 20.0;
    error = std::max({error, (t.position(at) - reference.position(at)).norm(),
                      tf * (t.velocity(at) - reference.velocity(at)).norm()});
  }
  std::printf("(d) a guess's a_4.. kept, a_0..a_3 replaced: error %.3g of the guess's size\n", error / guess_size);
  CHECK(error <= 1e-13 * guess_size);
  CHECK(omnitraj::certify(p, t).boundary_error <= 1e-12);
}

// The same check on one fixed problem, the paper's scenario without obstacles (Q = I4, R = I2,
// tf = 3), for every degree the library accepts: a failure here is not a matter of random draws.
// (In the monomial basis H was numerically singular from degree 14 on, H.llt() failed unnoticed
// and the "optimum" cost 10 times the degree-13 one.)
void test_unconstrained_optimum_every_degree() {
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 3.0;
  double previous = std::numeric_limits<double>::infinity();
  for (int degree = 4; degree <= Problem::max_degree; ++degree) {
    p.degree = degree;
    const ReducedNlp nlp(p, 1);
    const VectorXd z = nlp.unconstrained_optimum();
    VectorXd gradient(nlp.num_free());
    nlp.cost_gradient(z, gradient);
    const double terms = (nlp.cost_hessian().cwiseAbs() * z.cwiseAbs()).norm();
    const double cost = quadrature_cost(p, nlp.trajectory(z));
    const bool ok = gradient.norm() <= 1e-10 * terms && cost <= previous * (1.0 + 1e-9);
    if (!ok)
      std::printf("  degree %d: J = %.12g (degree %d: %.12g), relative gradient %.3g\n", degree, cost, degree - 1, previous,
                  gradient.norm() / terms);
    CHECK(ok);
    previous = std::min(previous, cost);
  }
}

}  // namespace

// Edges of the certificate: a line (degree 1) still lists every constraint, its acceleration
// limit as the constant amax^2; a trajectory whose squares overflow gets NaN margins, never a proof;
// a negative derivative order is refused.
void test_certificate_edges() {
  Problem p;
  p.start << 0.0, 0.0, 1.0, 0.0;
  p.goal << 1.0, 0.0, 1.0, 0.0;
  p.tf = 1.0;
  p.obstacles = {{0.5, 0.5, 0.1}};
  p.vmax = 2.0;
  p.amax = 3.0;
  const omnitraj::Trajectory line((VectorXd(2) << 0.0, 1.0).finished(), VectorXd::Zero(2), 1.0);
  const omnitraj::Certificate c = omnitraj::certify(p, line);
  CHECK(c.constraints.size() == 3);
  CHECK_NEAR(c.constraints[0].margin, 0.25 - 0.01, 1e-15);  // closest at x = 0.5
  CHECK_NEAR(c.constraints[1].margin, 4.0 - 1.0, 1e-15);
  CHECK(c.constraints[2].margin == 9.0);
  CHECK(c.feasible());

  const omnitraj::Trajectory huge((VectorXd(5) << 0.0, 0.0, 1e200, -1e200, 1e180).finished(), VectorXd::Zero(5), 1.0);
  const omnitraj::Certificate h = omnitraj::certify(p, huge);
  CHECK(!h.feasible());
  CHECK(std::isnan(h.worst()->relative_margin()));
  CHECK(std::isnan(omnitraj::peak_norm(huge, 1)));

  bool threw = false;
  try {
    omnitraj::peak_norm(line, -1);
  } catch (const omnitraj::InvalidInput& e) {
    threw = e.field() == "k";
  }
  CHECK(threw);
}

// A path that crosses a wall's line between its ends: its slot is the crossing's, -(min(w, L - w) + c)
// / c with w where it crosses, with a gradient that moves the crossing toward the nearer end, at
// every crossing point along the wall (the line's distance there, not the rounding of c^2 - c^2 in
// the band's h^2 - c^2, decides that it crosses).
void test_wall_crossings() {
  int crossings = 0;
  for (int k = 0; k < cases(200); ++k) {
    Problem p;
    p.degree = integer(4, 10);
    p.tf = uniform(1.0, 5.0);
    p.goal << 1.0, 1.0, 0.0, 0.0;
    p.robot_radius = uniform(0.0, 0.05);
    // A wall across the straight way, which it crosses where x = y = s: w = s - x1 from its first end.
    const double s = uniform(0.3, 0.7), left = uniform(0.02, 0.3), right = uniform(0.02, 0.3);
    p.walls = {{s - left, s, s + right, s, uniform(0.01, 0.05)}};
    const double c = p.walls[0].clearance + p.robot_radius, length = left + right;
    ReducedNlp nlp(p, 2);
    VectorXd z = VectorXd::Zero(nlp.num_free());  // q = 0: the straight way along the chord
    CHECK(nlp.evaluate(z));
    const omnitraj::Extremum lowest = nlp.lowest(0);
    const double expected = -(std::min(left, length - left) + c) / c;
    CHECK_MESSAGE(std::abs(lowest.value - expected) <= 1e-9 * std::abs(expected),
                  "case " + std::to_string(k) + ": crossing slot " + std::to_string(lowest.value) + ", expected " +
                      std::to_string(expected));
    double gradient = 0.0;
    for (int slot = nlp.first_slot(0); slot < nlp.first_slot(1); ++slot)
      gradient = std::max(gradient, nlp.slot_jacobian().row(slot).norm());
    CHECK(gradient > 1e-3);  // a distance slot at its floor has a gradient of rounding's size (1e-8)
    ++crossings;
  }
  CHECK(crossings == cases(200));
}

int main() {
  test_boundary_conditions();
  test_quadrature_rule();
  test_cost();
  test_slot_derivatives();
  test_slots_against_certificate();
  test_hessian_accumulates();
  test_optimum_and_round_trip();
  test_unconstrained_optimum_every_degree();
  test_certificate_edges();
  test_wall_crossings();  // last: its draws leave the others' random cases as they were
  return check::report();
}
