// Planning on the board, with the planning layer (omnitraj::plan) and its own SQP engine (there is no
// Ipopt on a microcontroller): solve the paper's two scenarios, certify each plan again as the
// firmware would before following it, and replan once with a Planner among moving obstacles.
//
// The scenarios are the paper's (omnitraj::paper_scenario) at its degree 4, and scenario 1 at
// degree 8, by the global search, and with a heading whose wheels' limit binds. The replanning step is examples/08_replanning_loop.cpp's first
// two plans: a cold plan at rest, then one warm-started 20 ms later from the state the first reached.
//
// Every solve runs without a time limit and without the failure diagnosis's time budget: both are
// measured by the clock, which on a board ticks at its own speed (and QEMU's -icount makes it count
// instructions), so with them the result would depend on the machine, not only on the problem.
//
// Lines that start with "result" must be alike on every board to the last digit (%.17g; make
// firmware compares them with the host's); "measure" lines are the board's own, as in certify.cpp.
// The exit status is 0 when every plan solved and certified and its certificate was reproduced, and
// each misuse came back as a status naming its field.

#include "board.h"

#include <omnitraj/plan.hpp>
#include <omnitraj/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

namespace {

long deepest_stack = -1;  // the deepest any measured step took the stack [bytes below its top]

// Runs step() once and prints what it cost: counted units, heap calls, stack.
template <class Step>
void measure(const char* step_name, const char* label, Step&& step) {
  board_stack_paint();
  const long depth = board_stack_depth();
  const unsigned long allocations = board_allocations();
  const uint64_t start = board_counter();
  step();
  const uint64_t counted = board_counter() - start;
  std::printf("measure %s %s: %lu %s, %lu allocations", step_name, label, static_cast<unsigned long>(counted),
              board_counter_unit(), board_allocations() - allocations);
  if (depth >= 0) {
    const long high_water = board_stack_high_water();
    std::printf(", %ld bytes of stack", high_water - depth);
    deepest_stack = std::max(deepest_stack, high_water);
  }
  std::printf("\n");
}

// The options of every solve here: the SQP alone, and nothing that depends on the clock.
omnitraj::Options board_options(omnitraj::Options o) {
  o.engine = omnitraj::Engine::sqp;
  o.max_time = std::numeric_limits<double>::infinity();
  o.diagnose = false;
  return o;
}

// Prints a plan's results; true when it solved, certified, and certify() reproduces its certificate.
bool report(const char* label, const omnitraj::Problem& problem, const omnitraj::Result& result,
            const omnitraj::Certificate& again) {
  const omnitraj::ConstraintMargin* worst = result.certificate.worst();
  std::printf("result %s: status %s, engine %s, degree %d, iterations %d, J %.17g, feasible %s\n", label,
              omnitraj::to_string(result.status).c_str(), omnitraj::to_string(result.engine).c_str(),
              result.trajectory.degree(), result.iterations, result.cost, result.certificate.feasible() ? "yes" : "no");
  if (worst)
    std::printf("result %s worst margin: %s, margin %.17g, relative %.17g, at t = %.17g s\n", label, worst->name.c_str(),
                worst->margin, worst->relative_margin(), worst->time);
  const Eigen::Vector4d end = result.trajectory.state(problem.tf);
  std::printf("result %s ends at (%.17g, %.17g) m, boundary error %.17g\n", label, end(0), end(1),
              result.certificate.boundary_error);
  const omnitraj::ConstraintMargin* worst_again = again.worst();
  const bool reproduced = again.feasible() == result.certificate.feasible() && worst && worst_again &&
                          worst_again->name == worst->name && worst_again->margin == worst->margin;
  std::printf("result %s certified again: %s\n", label, reproduced ? "the same worst margin" : "DIFFERENT");
  return result.success() && reproduced;
}

bool solve_scenario(int number, int degree, omnitraj::Search search = omnitraj::Search::local) {
  omnitraj::Problem problem = omnitraj::paper_scenario(number).problem;
  problem.degree = degree;
  omnitraj::Options options = board_options({});
  options.search = search;
  char label[64];
  std::snprintf(label, sizeof label, "scenario %d degree %d%s", number, degree,
                search == omnitraj::Search::global ? " global search" : "");
  omnitraj::Result result;
  measure("solve", label, [&] { result = omnitraj::solve(problem, options); });
  if (search == omnitraj::Search::global) {
    // %u: newlib-nano's printf has no %zu.
    std::printf("result %s: %u local optima", label, static_cast<unsigned>(result.optima.size()));
    for (const omnitraj::LocalOptimum& o : result.optima) std::printf(", J %.17g", o.cost);
    std::printf("\n");
  }
  omnitraj::Certificate again;
  measure("certify", label, [&] { again = omnitraj::certify(problem, result.trajectory); });
  return report(label, problem, result, again);
}

// examples/11_heading.cpp's: scenario 1 at degree 8 arriving turned by 2.57 rad, the wheels' rim
// speed limit binding.
bool solve_turning() {
  omnitraj::Problem problem = omnitraj::paper_scenario(1).problem;
  problem.degree = 8;
  omnitraj::Heading heading;
  heading.goal = 2.5707963267948966;  // [rad]
  heading.omega_max = 2.0;
  heading.alpha_max = 3.0;
  heading.wheel_speed_max = 1.0;
  heading.base_radius = 0.25;
  problem.heading = heading;
  const char* label = "scenario 1 degree 8 with a heading";
  omnitraj::Result result;
  measure("solve", label, [&] { result = omnitraj::solve(problem, board_options({})); });
  std::printf("result %s turns %.17g -> %.17g rad\n", label, result.trajectory.heading(0.0), result.trajectory.heading(problem.tf));
  omnitraj::Certificate again;
  measure("certify", label, [&] { again = omnitraj::certify(problem, result.trajectory); });
  return report(label, problem, result, again);
}

// examples/08_replanning_loop.cpp's world: to (6, 2) m in 6 s among three robots crossing the way,
// predicted at constant velocity from time t.
constexpr double period = 0.02, arrival = 6.0;
constexpr double others[3][4] = {{2.0, -1.0, 0.1, 0.6}, {3.5, 3.5, -0.2, -0.7}, {5.0, -0.5, -0.3, 0.5}};

omnitraj::Problem moving(const Eigen::Vector4d& state, double t) {
  omnitraj::Problem p;
  p.start = state;
  p.goal << 6.0, 2.0, 0.0, 0.0;
  p.tf = arrival - t;
  p.degree = 6;
  p.vmax = 2.0;
  p.amax = 2.5;
  p.robot_radius = 0.15;
  p.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  for (const auto& o : others) p.obstacles.push_back({o[0] + o[2] * t, o[1] + o[3] * t, 0.2, o[2], o[3]});
  return p;
}

bool replan() {
  omnitraj::Planner planner(board_options(omnitraj::Planner::default_options()));
  bool ok = true;
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  for (int step = 0; step < 2; ++step) {
    const double t = step * period;
    const omnitraj::Problem p = moving(state, t);
    char label[48];
    std::snprintf(label, sizeof label, "replanning %s at t = %g s", step == 0 ? "cold" : "warm", t);
    omnitraj::Result result;
    measure("plan", label, [&] { result = planner.plan(p, step == 0 ? 0.0 : period); });
    omnitraj::Certificate again;
    measure("certify", label, [&] { again = omnitraj::certify(p, result.trajectory); });
    ok = report(label, p, result, again) && ok;
    if (!planner.following()) return false;  // no plan: the robot must not move
    state = planner.following()->trajectory.tail(planner.age()).state(period);
  }
  return ok;
}

// Misuse on the board: the layers are built without exceptions (the firmware profile), so a
// problem out of its domain comes back as Status::invalid_input with the field and the reason, and
// nothing aborts. True when each names its field.
bool misuse() {
  bool ok = true;
  const auto expect = [&](const char* label, const omnitraj::Result& result, const char* field) {
    const bool named = result.status == omnitraj::Status::invalid_input && result.message.rfind(field, 0) == 0;
    std::printf("result misuse %s: status %s, message \"%s\"\n", label, omnitraj::to_string(result.status).c_str(),
                result.message.c_str());
    ok = named && ok;
  };
  omnitraj::Problem negative = omnitraj::paper_scenario(1).problem;
  negative.tf = -1.0;
  expect("negative tf", omnitraj::solve(negative, board_options({})), "tf");
  omnitraj::Problem high = omnitraj::paper_scenario(1).problem;
  high.degree = omnitraj::Problem::max_degree + 1;
  expect("degree over the largest", omnitraj::solve(high, board_options({})), "degree");
  omnitraj::Planner planner(board_options(omnitraj::Planner::default_options()));
  expect("negative elapsed", planner.plan(moving(Eigen::Vector4d::Zero(), 0.0), -1.0), "elapsed");
  return ok && !planner.following();
}

}  // namespace

int main() {
  std::printf("measure board: %s, omnitraj %s planning layer, counting %s\n", board_name(), OMNITRAJ_VERSION,
              board_counter_unit());
  bool ok = solve_scenario(1, 4);
  ok = solve_scenario(2, 4) && ok;
  ok = solve_scenario(1, 8) && ok;
  // The branch and bound over the sides of the obstacles, on the calling thread: a board has no
  // other (cpp/src/plan/parallel.hpp).
  ok = solve_scenario(1, 4, omnitraj::Search::global) && ok;
  ok = solve_turning() && ok;
  ok = replan() && ok;
  ok = misuse() && ok;
  std::printf("measure memory: heap high water %ld bytes, stack high water %ld bytes\n", board_heap_high_water(),
              std::max(deepest_stack, board_stack_high_water()));
  return ok ? 0 : 1;
}
