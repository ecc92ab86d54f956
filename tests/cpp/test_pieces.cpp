// Trajectories of pieces (Trajectory::from_pieces): a polynomial cut into pieces at random knots is
// the same function everywhere, its certificate the same minima, its cost the same integral; the
// certificate's boundary error sees a broken join; time windows move the world to a piece's start.

#include "check.hpp"

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using Eigen::VectorXd;
using omnitraj::Trajectory;

namespace {

// The whole on [a, b] of its time, as a trajectory of its own (exact: a polynomial restricted).
Trajectory segment(const Trajectory& whole, double a, double b) {
  const double tf = whole.duration();
  const Eigen::MatrixXd restrict = omnitraj::cheb::restriction(whole.degree() + 1, a / tf, b / tf);
  return Trajectory::from_chebyshev(restrict * whole.x_chebyshev(), restrict * whole.y_chebyshev(), b - a);
}

Trajectory random_trajectory(std::mt19937& rng, int degree, double tf) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorXd x(degree + 1), y(degree + 1);
  for (int k = 0; k <= degree; ++k) {
    x(k) = unit(rng);
    y(k) = unit(rng);
  }
  return Trajectory::from_chebyshev(x, y, tf);
}

// Cut into `count` pieces at random knots.
Trajectory cut(const Trajectory& whole, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> fraction(0.05, 0.95);
  std::vector<double> knots{0.0, whole.duration()};
  for (int i = 1; i < count; ++i) knots.push_back(fraction(rng) * whole.duration());
  std::sort(knots.begin(), knots.end());
  std::vector<Trajectory> pieces;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) pieces.push_back(segment(whole, knots[k], knots[k + 1]));
  return Trajectory::from_pieces(std::move(pieces));
}

void test_pieces_are_the_whole() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int degree = 4 + trial % 9, count = 2 + trial % 7;
    const double tf = 0.5 + 9.5 * fraction(rng);
    const Trajectory whole = random_trajectory(rng, degree, tf), route = cut(whole, count, rng);
    CHECK(route.piece_count() == count && route.degree() == degree);
    CHECK_NEAR(route.duration(), tf, 1e-12 * tf);
    const VectorXd knots = route.knots();
    CHECK(knots.size() == count + 1 && knots(0) == 0.0 && std::abs(knots(count) - tf) <= 1e-12 * tf);
    for (int i = 0; i < 40; ++i) {
      const double t = (1.2 * fraction(rng) - 0.1) * tf;  // and outside [0, tf]: the ends continued
      for (int k = 0; k <= 3; ++k) {
        const Eigen::Vector2d a = whole.derivative(t, k), b = route.derivative(t, k);
        const double size = 1.0 + std::abs(whole.derivative(0.0, k).norm()) + whole.derivative(tf, k).norm() +
                            whole.derivative(0.5 * tf, k).norm();
        CHECK((a - b).norm() <= 1e-9 * size * std::pow(1.0 + 1.0 / tf, k) * std::pow(count, k));
      }
    }
    // A tail of pieces is the whole's tail.
    const double t0 = 0.9 * fraction(rng) * tf;
    const Trajectory tail = route.tail(t0), whole_tail = whole.tail(t0);
    CHECK_NEAR(tail.duration(), tf - t0, 1e-12 * tf);
    for (int i = 0; i < 10; ++i) {
      const double t = fraction(rng) * (tf - t0);
      CHECK((tail.position(t) - whole_tail.position(t)).norm() <= 1e-9 * (1.0 + whole.position(t0 + t).norm()));
    }
  }
}

void test_certificate_and_cost_of_pieces() {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 60; ++trial) {
    const int degree = 4 + trial % 6;
    omnitraj::Problem p;
    const Trajectory whole = random_trajectory(rng, degree, 3.0 + trial % 3);
    p.tf = whole.duration();
    p.degree = degree;
    p.start << whole.state(0.0);
    p.goal << whole.state(p.tf);
    p.vmax = 0.5;
    p.amax = 0.7;
    p.obstacles = {{0.1, 0.2, 0.3}, {-0.4, 0.1, 0.2, 0.05, -0.02}, {0.3, -0.3, 0.1, 0.0, 0.0, 0.01}};
    p.walls = {{-0.5, 0.5, 0.5, 0.6, 0.05}};
    p.bounds = Eigen::Vector4d(-3.0, -3.0, 3.0, 3.0);
    const Trajectory route = cut(whole, 2 + trial % 5, rng);
    const omnitraj::Certificate a = omnitraj::certify(p, whole), b = omnitraj::certify(p, route);
    CHECK(a.constraints.size() == b.constraints.size());
    for (std::size_t j = 0; j < a.constraints.size(); ++j) {
      CHECK(a.constraints[j].name == b.constraints[j].name);
      CHECK_NEAR(a.constraints[j].margin, b.constraints[j].margin, 1e-9 * (1.0 + std::abs(a.constraints[j].margin)));
    }
    CHECK_MESSAGE(b.boundary_error <= 1e-9, "joins of exact pieces: " + std::to_string(1e12 * b.boundary_error) + "e-12");
    CHECK_NEAR(omnitraj::trajectory_cost(p, route), omnitraj::trajectory_cost(p, whole),
               1e-9 * (1.0 + omnitraj::trajectory_cost(p, whole)));
    // A broken join: the second piece moved.
    std::vector<Trajectory> pieces = route.pieces();
    const Trajectory& second = pieces[1];
    VectorXd x = second.x_coeffs();
    x(0) += 1e-3 * omnitraj::problem_size(p);
    pieces[1] = Trajectory(x, second.y_coeffs(), second.duration());
    CHECK(omnitraj::certify(p, Trajectory::from_pieces(pieces)).boundary_error >= 0.9e-3);
  }
}

void test_time_window() {
  omnitraj::Problem p;
  p.tf = 4.0;
  p.obstacles = {{1.0, 2.0, 0.3, 0.5, -0.25, 0.1}};
  std::mt19937 rng(5);
  const Trajectory path = cut(random_trajectory(rng, 5, 3.0), 3, rng);
  p.obstacles.push_back(omnitraj::Obstacle::following(path, 0.2));
  for (const double t0 : {0.0, 1.0, 2.5, 3.5}) {
    const omnitraj::Problem w = omnitraj::time_window(p, t0, 0.5);
    CHECK(w.tf == 0.5);
    for (std::size_t i = 0; i < p.obstacles.size(); ++i)
      for (const double t : {0.0, 0.2, 0.5})
        CHECK((w.obstacles[i].centre(t) - p.obstacles[i].centre(t0 + t)).norm() <= 1e-9);
    CHECK_NEAR(w.obstacles[0].radius, 0.3 + 0.1 * t0, 1e-12);
  }
}

// Whether make() throws InvalidInput naming `field`.
template <class Make>
bool refused(Make make, const std::string& field) {
  try {
    make();
  } catch (const omnitraj::InvalidInput& e) {
    return e.field() == field;
  }
  return false;
}

void test_misuse() {
  std::mt19937 rng(6);
  const Trajectory a = random_trajectory(rng, 4, 1.0), b = random_trajectory(rng, 5, 1.0);
  const Trajectory route = Trajectory::from_pieces({a, a});
  CHECK(refused([] { return Trajectory::from_pieces({}); }, "pieces"));
  CHECK(refused([&] { return Trajectory::from_pieces({a, b}); }, "pieces[1]"));
  CHECK(refused([&] { return Trajectory::from_pieces({route, a}); }, "pieces[0]"));
  omnitraj::Problem limited;
  limited.vmax = 1.0;
  const std::vector<omnitraj::ConstraintSpec> specs = omnitraj::constraint_specs(limited);
  CHECK(specs.size() == 1);
  CHECK(!specs.empty() && refused([&] { return omnitraj::constraint_minimum(specs.front(), route); }, "trajectory"));
  CHECK(Trajectory::from_pieces({a}).piece_count() == 1);
}

}  // namespace

int main() {
  test_pieces_are_the_whole();
  test_certificate_and_cost_of_pieces();
  test_time_window();
  test_misuse();
  return check::report();
}
