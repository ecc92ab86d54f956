// No heap allocation after set-up in the light layer: the promise of trajectory.hpp ("evaluation at
// a single time never does") and extrema.hpp ("the constructor is the only function that
// allocates"), which firmware relies on. allocation_counter.hpp counts every heap call of the
// process; controls show it sees allocations made inside the library, so a zero is not a blind spot.

#include "allocation_counter.hpp"
#include "check.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/certifier.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/paper.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Eigen::VectorXd;

namespace {

// A trajectory of a degree over the paper's tf = 3 s: random Chebyshev series of about 1 m.
omnitraj::Trajectory random_trajectory(int degree, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  VectorXd x(degree + 1), y(degree + 1);
  for (int k = 0; k <= degree; ++k) {
    x(k) = normal(rng) / (1.0 + k * k);
    y(k) = normal(rng) / (1.0 + k * k);
  }
  return omnitraj::Trajectory::from_chebyshev(x, y, 3.0);
}

// ---- controls: the counter sees allocations, in this file and inside the library ----

void test_counter_sees_allocations() {
  std::printf("controls (each must allocate):\n");
  std::mt19937 rng(3);
  const omnitraj::Trajectory trajectory = random_trajectory(6, rng);
  const VectorXd times = VectorXd::LinSpaced(50, 0.0, trajectory.duration());
  long a = 0;
  {
    Count count;
    std::vector<double>* v = new std::vector<double>(100, 1.0);
    sink = sink + v->back();
    delete v;
    a = count.allocations_made();
    CHECK(a >= 2);
    CHECK(count.frees_made() >= 2);
  }
  std::printf("  %-58s %ld allocations\n", "new std::vector<double>(100) here", a);
  {
    Count count;
    const Eigen::MatrixX2d rows = trajectory.position(times);  // documented to allocate its result
    sink = sink + rows(0, 0);
    a = count.allocations_made();
    CHECK(a >= 1);
  }
  std::printf("  %-58s %ld allocations\n", "Trajectory::position(times) in libomnitraj_trajectory.a", a);
  {
    Count count;
    const std::vector<omnitraj::ConstraintSpec> specs = omnitraj::constraint_specs(omnitraj::paper_scenario(1).problem);
    sink = sink + specs.front().scale;
    a = count.allocations_made();
    CHECK(a >= 1);
  }
  std::printf("  %-58s %ld allocations\n", "constraint_specs(problem) (std::vector, operator new)", a);
}

// ---- (a) a 1 kHz control loop over a trajectory ----

void test_trajectory_loop() {
  std::printf("(a) 1 kHz loop over trajectories:\n");
  std::mt19937 rng(4);
  for (const int degree : {4, 12, 24}) {
    const omnitraj::Trajectory trajectory = random_trajectory(degree, rng);
    const long ticks = static_cast<long>(std::floor(trajectory.duration() * 1000.0)) + 1;
    double peak_speed = 0.0;
    Count count;
    for (long i = 0; i < ticks; ++i) {
      const double t = 1e-3 * static_cast<double>(i);
      const Eigen::Vector2d position = trajectory.position(t);
      const Eigen::Vector2d velocity = trajectory.velocity(t);
      const Eigen::Vector2d acceleration = trajectory.acceleration(t);
      const Eigen::Vector2d jerk = trajectory.derivative(t, 3);
      peak_speed = std::max(peak_speed, velocity.norm());
      sink = sink + position.x() + acceleration.y() + jerk.x();
    }
    char what[80];
    count.stop();
    std::snprintf(what, sizeof what, "degree %d: position, velocity, acceleration, jerk (t)", degree);
    CHECK(report_region(what, count, 4 * ticks));
    // Sampled, so at most the exact peak.
    CHECK(peak_speed > 0.0 && peak_speed <= omnitraj::peak_norm(trajectory, 1) * (1.0 + 1e-12));
  }
}

// ---- (b) IntervalMinimizer::minimize on a preallocated instance ----

void test_interval_minimizer() {
  std::printf("(b) IntervalMinimizer::minimize, preallocated:\n");
  constexpr int max_degree = 64;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::vector<VectorXd> polynomials;
  for (int degree = 0; degree <= max_degree; ++degree) {
    for (int trial = 0; trial < 8; ++trial) {
      VectorXd p(degree + 1);
      for (auto& c : p) c = normal(rng);
      polynomials.push_back(p);
    }
  }
  // Degenerate shapes too: a double root of p' and a negligible leading coefficient.
  VectorXd square = VectorXd::Zero(5);
  square(0) = 3.0 / 8.0;
  square(2) = 0.5;
  square(4) = 1.0 / 8.0;  // (2 tau - 1)^4: p' has a triple root at tau = 1/2
  polynomials.push_back(square);
  VectorXd tiny_lead = VectorXd::Ones(max_degree + 1);
  tiny_lead(max_degree) = 1e-300;
  polynomials.push_back(tiny_lead);

  omnitraj::IntervalMinimizer minimizer(max_degree);
  std::vector<omnitraj::Extremum> minima(polynomials.size());
  long calls = 0, critical = 0;
  Count count;
  for (int repeat = 0; repeat < 3; ++repeat) {
    for (std::size_t i = 0; i < polynomials.size(); ++i, ++calls) {
      minima[i] = minimizer.minimize(polynomials[i]);
      critical += minimizer.find_critical_points(polynomials[i]);
    }
  }
  sink = sink + static_cast<double>(critical);
  CHECK(report_region("minimize + find_critical_points, degree 0..64", count, 2 * calls));
  // The minimum is no larger than either end value.
  for (std::size_t i = 0; i < polynomials.size(); ++i) {
    const VectorXd& p = polynomials[i];
    const double ends = std::min(omnitraj::cheb::evaluate(p, 0.0), omnitraj::cheb::evaluate(p, 1.0));
    CHECK(minima[i].value <= ends);
  }
}

// ---- (c) Certifier::certify after construction ----

// Its certificate is certify()'s to the last bit, names included.
bool same(const omnitraj::Certificate& a, const omnitraj::Certificate& b) {
  if (a.boundary_error != b.boundary_error || a.constraints.size() != b.constraints.size()) return false;
  for (std::size_t j = 0; j < a.constraints.size(); ++j) {
    const omnitraj::ConstraintMargin &p = a.constraints[j], &q = b.constraints[j];
    if (p.name != q.name || p.kind != q.kind || p.index != q.index || p.margin != q.margin || p.time != q.time ||
        p.scale != q.scale)
      return false;
  }
  return true;
}

void test_certifier() {
  std::printf("(c) Certifier::certify after construction:\n");
  std::mt19937 rng(7);
  for (const int number : {1, 2}) {
    const omnitraj::PaperScenario s = omnitraj::paper_scenario(number);
    const omnitraj::Trajectory published(s.published_x, s.published_y, s.problem.tf);
    omnitraj::Certifier certifier(s.problem);
    Count count;
    const omnitraj::Certificate& c = certifier.certify(published);
    count.stop();
    char what[80];
    std::snprintf(what, sizeof what, "scenario %d, the published trajectory", number);
    CHECK(report_region(what, count, 1));
    CHECK(same(c, omnitraj::certify(s.problem, published)));
  }
  // Every kind of constraint (moving, growing and path-following circles, walls, bounds, both
  // limits, boundary accelerations) over degrees whose extrema take one matrix and pieces.
  for (const int degree : {4, 7, 12, 20}) {
    omnitraj::Problem p = omnitraj::paper_scenario(1).problem;
    p.degree = degree;
    p.obstacles.push_back({0.5, 0.2, 0.1, 0.05, -0.02, 0.01});
    p.obstacles.push_back(omnitraj::Obstacle::following(random_trajectory(5, rng), 0.08));
    p.walls.push_back({-0.5, 1.2, 0.8, 1.5, 0.03});
    p.bounds = Eigen::Vector4d(-2.0, -2.0, 2.0, 2.0);
    p.start_acceleration = Eigen::Vector2d(0.1, -0.2);
    p.goal_acceleration = Eigen::Vector2d(0.0, 0.1);
    p.robot_radius = 0.02;
    omnitraj::Certifier certifier(p);
    std::vector<omnitraj::Trajectory> trajectories;
    for (int k = 0; k < 20; ++k) trajectories.push_back(random_trajectory(degree, rng));
    bool equal = true;
    long heap_calls = 0;
    for (const omnitraj::Trajectory& t : trajectories) {
      Count count;
      const omnitraj::Certificate& c = certifier.certify(t);
      count.stop();
      heap_calls += count.allocations_made() + count.frees_made();
      equal &= same(c, omnitraj::certify(p, t));  // outside the region: certify() allocates
    }
    std::printf("  %-58s %8d calls: %ld heap calls\n", ("degree " + std::to_string(degree) + ", every kind of constraint").c_str(),
                20, heap_calls);
    CHECK(heap_calls == 0);
    CHECK(equal);
  }
  // A heading's constraints, set up from its plan: certify()'s for a trajectory carrying that heading.
  {
    omnitraj::Problem p = omnitraj::paper_scenario(1).problem;
    p.degree = 6;
    omnitraj::Heading h;
    h.goal = 2.0;
    h.omega_max = 1.2;
    h.alpha_max = 2.0;
    h.wheel_speed_max = 1.0;
    h.base_radius = 0.25;
    h.plan = std::make_shared<const omnitraj::Trajectory>(random_trajectory(6, rng));
    p.heading = h;
    omnitraj::Certifier certifier(p);
    const omnitraj::Trajectory t = random_trajectory(6, rng).with_heading(h.plan);
    Count count;
    const omnitraj::Certificate& c = certifier.certify(t);
    count.stop();
    CHECK(report_region("a heading's rate, acceleration and wheels", count, 1));
    CHECK(same(c, omnitraj::certify(p, t)) && c.constraints.size() == omnitraj::certify(p, t).constraints.size());
    // Without its plan the heading's constraints are the trajectory's: a Certifier cannot set them up.
    p.heading->plan = nullptr;
    std::string named;
    try {
      omnitraj::Certifier unplanned(p);
    } catch (const omnitraj::InvalidInput& e) {
      named = e.field();
    }
    CHECK(named == "problem.heading.plan");
  }
  // Misuse named: a trajectory of another duration than the set-up's.
  omnitraj::Certifier certifier(omnitraj::paper_scenario(1).problem);
  const omnitraj::Trajectory longer = omnitraj::Trajectory::from_chebyshev(VectorXd::Ones(5), VectorXd::Ones(5), 4.0);
  std::string field;
  try {
    certifier.certify(longer);
  } catch (const omnitraj::InvalidInput& e) {
    field = e.field();
  }
  CHECK(field == "trajectory");
}

}  // namespace

int main() {
  if (const char* why = counting_unavailable()) {
    std::printf("skipped: %s\n", why);
    return 77;
  }
  test_counter_sees_allocations();
  test_trajectory_loop();
  test_interval_minimizer();
  test_certifier();
  return check::report();
}
