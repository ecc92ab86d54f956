#include <omnitraj/plan/planner.hpp>
#include <omnitraj/plan/solve.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include "local_engine.hpp"
#include "proofs.hpp"
#include "solve_validated.hpp"
#include "sqp.hpp"
#include "trajectory/format.hpp"

#include <chrono>
#include <cmath>
#include <utility>

namespace omnitraj {
namespace {

// SQP steps before a warm replan falls back to a cold solve: from a plan a control period old,
// Newton's method needs one to three; more means the world changed more than a warm start follows.
constexpr int sqp_iterations = 8;

}  // namespace

Options Planner::default_options() {
  Options o;
  o.diagnose = false;
  o.max_time = 0.05;
  return o;
}

Planner::Planner(Options options) : options_(std::move(options)) {}

void Planner::reset() {
  last_success_.reset();
  multipliers_.resize(0);
  age_ = 0.0;
  started_ = false;
}

Result Planner::plan(const Problem& given, double elapsed) {
  const auto started = std::chrono::steady_clock::now();
  if (!(std::isfinite(elapsed) && elapsed >= 0.0))
    throw InvalidInput("elapsed", "must be finite and >= 0 [s] (got " + detail::format(elapsed) + ")");
  Problem problem = given;
  const bool warm = last_success_ && started_ && age_ + elapsed < last_success_->trajectory.duration();
  // The command's continuity: start with the acceleration the robot has, where the degree allows.
  if (warm && !problem.start_acceleration && problem.degree > problem.min_degree())
    problem.start_acceleration = last_success_->trajectory.acceleration(age_ + elapsed);
  validate(given);
  validate(problem);
  validate(options_, problem);
  if (started_) age_ += elapsed;
  started_ = true;

  detail::LocalSolve s;
  if (warm && detail::infeasibility_proofs(problem).empty()) {
    detail::ReducedNlp nlp(problem, options_.minima_per_constraint);
    const Eigen::VectorXd z0 = nlp.from_trajectory(last_success_->trajectory.tail(age_));
    const detail::Deadline deadline = detail::deadline_after(options_.max_time, started);
    if (options_.engine == Engine::ipopt) {
      s = detail::minimize(options_, nlp, z0, multipliers_, deadline);
    } else {
      s = detail::solve_sqp(options_, nlp, z0, multipliers_, sqp_iterations, deadline);
      s.result.engine = Engine::sqp;
    }
    s.result.start = Start::last_plan;
    // Not converged in a few steps: the world changed more than a warm start follows (or a
    // constraint's contact degenerated); the rest of the budget goes to a cold solve of the problem
    // as given: the start acceleration filled in above takes free coefficients (a third of them at
    // degree 6), and the filled-in problem can fail where the given one solves.
    if (!s.result.success()) {
      const int iterations = s.result.iterations;
      s = detail::solve_validated(given, options_, nullptr, started);
      s.result.iterations += iterations;
    }
  } else {
    s = detail::solve_validated(given, options_, nullptr, started);
  }
  s.result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (s.result.success()) {
    last_success_ = s.result;
    multipliers_ = s.multipliers;
    age_ = 0.0;
  }
  return std::move(s.result);
}

}  // namespace omnitraj
