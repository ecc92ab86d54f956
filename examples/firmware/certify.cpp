// Firmware's side of a plan, with the light layer alone (omnitraj::trajectory): check a trajectory
// against its problem before following it, follow it at 1 kHz, and measure what each step costs.
//
// The problems are the paper's two scenarios (omnitraj::paper_scenario); the trajectories its
// published ones (eqs. 28-29 and 38-39) and, for scenario 1, two of degree 8 and 12: the published
// path bent by tau^2 (1 - tau)^2 q(tau), which keeps its boundary states, at a planner's usual
// degrees. Each problem is validated; each trajectory is built from its coefficients, certified,
// costed (J, eq. 2) and followed; a Certifier set up for it certifies it again without a heap call.
//
// Lines that start with "result" hold what was computed, at full precision (%.17g): every board
// must print them alike, to the last digit (make firmware compares them with the host's). Lines
// that start with "measure" are the board's own: instructions on the emulated boards (nanoseconds
// on the host), heap calls, stack. The exit status is 0 when every certificate could be computed and
// misuse was refused.

#include "board.h"

#include <omnitraj/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>

namespace {

struct Cost {
  uint64_t counted = 0;           // board_counter()'s unit
  unsigned long allocations = 0;  // heap calls
  long stack = -1;                // bytes of stack below the caller's; -1 where not measured
};

long deepest_stack = -1;  // the deepest any measured step took the stack [bytes below its top]

// Runs step() once and measures it.
template <class Step>
Cost measure(Step&& step) {
  board_stack_paint();
  const long depth = board_stack_depth();
  const unsigned long allocations = board_allocations();
  const uint64_t start = board_counter();
  step();
  Cost cost{board_counter() - start, board_allocations() - allocations, -1};
  if (depth >= 0) {
    const long high_water = board_stack_high_water();
    cost.stack = high_water - depth;
    deepest_stack = std::max(deepest_stack, high_water);
  }
  return cost;
}

void print_cost(const char* step, const char* label, const Cost& cost, long per = 1) {
  std::printf("measure %s %s: %lu %s%s, %lu allocations", step, label, static_cast<unsigned long>(cost.counted / per),
              board_counter_unit(), per > 1 ? " per tick" : "", cost.allocations);
  if (cost.stack >= 0) std::printf(", %ld bytes of stack", cost.stack);
  std::printf("\n");
}

// The published path bent by w(tau) q(tau), w = tau^2 (1 - tau)^2 = (3 T0 - 4 T2 + T4) / 128 in the
// Chebyshev basis of tau (chebyshev.hpp), q of degree - 4: the boundary states stay the same.
omnitraj::Trajectory bent(const omnitraj::Trajectory& path, int degree) {
  Eigen::VectorXd w(5), qx(degree - 3), qy(degree - 3);
  w << 3.0 / 128.0, 0.0, -4.0 / 128.0, 0.0, 1.0 / 128.0;
  for (int k = 0; k <= degree - 4; ++k) {
    qx(k) = 0.25 / (k + 1);
    qy(k) = (k % 2 == 0 ? -0.25 : 0.25) / (k + 1);
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(degree + 1), y = Eigen::VectorXd::Zero(degree + 1);
  x.head(path.degree() + 1) = path.x_chebyshev();
  y.head(path.degree() + 1) = path.y_chebyshev();
  omnitraj::cheb::multiply_add(w, qx, 1.0, x);
  omnitraj::cheb::multiply_add(w, qy, 1.0, y);
  return omnitraj::Trajectory::from_chebyshev(x, y, path.duration());
}

// Certifies one trajectory of a problem, prints its results and what each step cost; false when
// a margin could not be computed.
bool run(const char* label, const omnitraj::Problem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
         int bent_degree = 0) {
  const Cost validate = measure([&] { omnitraj::validate(problem); });  // throws InvalidInput for bad input
  omnitraj::Trajectory trajectory;
  const Cost construct = measure([&] {
    trajectory = omnitraj::Trajectory(x, y, problem.tf);
    if (bent_degree > 0) trajectory = bent(trajectory, bent_degree);
  });
  omnitraj::Certificate certificate;
  const Cost certify = measure([&] { certificate = omnitraj::certify(problem, trajectory); });
  // A loop that checks the plan it follows again and again sets a Certifier up once: its
  // certificates are certify()'s and call no allocator.
  omnitraj::Problem of_degree = problem;
  of_degree.degree = trajectory.degree();
  std::optional<omnitraj::Certifier> certifier;
  const Cost set_up = measure([&] { certifier.emplace(of_degree); });
  const omnitraj::Certificate* again = nullptr;
  const Cost recertify = measure([&] { again = &certifier->certify(trajectory); });
  bool same = again->boundary_error == certificate.boundary_error;
  for (std::size_t j = 0; j < certificate.constraints.size(); ++j)
    same = same && again->constraints[j].margin == certificate.constraints[j].margin &&
           again->constraints[j].time == certificate.constraints[j].time;
  double cost = 0.0;
  const Cost cost_cost = measure([&] { cost = omnitraj::trajectory_cost(problem, trajectory); });

  // Following at 1 kHz: position, velocity and acceleration at every tick, the peaks seen.
  const long ticks = std::lround(problem.tf * 1000.0) + 1;
  double speed = 0.0, acceleration = 0.0;
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  const Cost follow = measure([&] {
    for (long i = 0; i < ticks; ++i) {
      const double t = std::min(static_cast<double>(i) / 1000.0, problem.tf);
      end = trajectory.position(t);
      speed = std::max(speed, trajectory.velocity(t).norm());
      acceleration = std::max(acceleration, trajectory.acceleration(t).norm());
    }
  });

  std::printf("result %s: degree %d, feasible %s, boundary error %.17g, J %.17g\n", label, trajectory.degree(),
              certificate.feasible() ? "yes" : "no", certificate.boundary_error, cost);
  bool computed = std::isfinite(certificate.boundary_error);
  for (const omnitraj::ConstraintMargin& c : certificate.constraints) {
    std::printf("result %s %s: margin %.17g, relative %.17g, at t = %.17g s\n", label, c.name.c_str(), c.margin,
                c.relative_margin(), c.time);
    computed = computed && std::isfinite(c.margin);
  }
  std::printf("result %s Certifier: the same certificate %s\n", label, same ? "yes" : "no");
  std::printf("result %s followed at 1 kHz: %ld ticks, peak |v| %.17g m/s, peak |a| %.17g m/s^2, end (%.17g, %.17g) m\n",
              label, ticks, speed, acceleration, end.x(), end.y());
  print_cost("validate", label, validate);
  print_cost("construct", label, construct);
  print_cost("certify", label, certify);
  print_cost("certifier_setup", label, set_up);
  print_cost("certifier", label, recertify);
  print_cost("cost", label, cost_cost);
  print_cost("follow", label, follow, ticks);
  return computed && same;
}

}  // namespace

int main() {
  std::printf("measure board: %s, omnitraj %s light layer, counting %s\n", board_name(), OMNITRAJ_VERSION,
              board_counter_unit());
  bool computed = true;
  for (int number = 1; number <= 2; ++number) {
    const omnitraj::PaperScenario s = omnitraj::paper_scenario(number);
    char label[48];
    std::snprintf(label, sizeof label, "scenario %d published", number);
    computed = run(label, s.problem, s.published_x, s.published_y) && computed;
  }
  const omnitraj::PaperScenario s = omnitraj::paper_scenario(1);
  for (const int degree : {8, 12}) {
    char label[48];
    std::snprintf(label, sizeof label, "scenario 1 bent to degree %d", degree);
    computed = run(label, s.problem, s.published_x, s.published_y, degree) && computed;
  }
  // Misuse is refused with a message naming the field: built without exceptions (the firmware
  // profile), the layer records it for take_misuse() and returns a placeholder (a trajectory at rest).
  const auto refused = [&](const char* what) {
    const omnitraj::Misuse misuse = omnitraj::take_misuse();
    std::printf("result misuse, %s: %s: %s\n", what, misuse ? misuse.field : "accepted", misuse.reason);
    computed = misuse && computed;
  };
  omnitraj::Problem late = s.problem;
  late.tf = -1.0;
  omnitraj::validate(late);
  refused("tf = -1 s in a Problem");
  const omnitraj::Trajectory reversed(s.published_x, s.published_y, -1.0);
  refused("tf = -1 s in a Trajectory");
  std::printf("result misuse, the trajectory returned: degree %d, duration %g s\n", reversed.degree(), reversed.duration());
  std::printf("measure memory: heap high water %ld bytes, stack high water %ld bytes\n", board_heap_high_water(),
              std::max(deepest_stack, board_stack_high_water()));
  return computed ? 0 : 1;
}
