#include "heading_plan.hpp"

#include "solve_validated.hpp"

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/cost.hpp>

#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

namespace omnitraj::detail {

Problem heading_problem(const Problem& p, double rate) {
  const Heading& h = *p.heading;
  Problem q;
  q.start << h.start, 0.0, h.start_rate, 0.0;
  q.goal << h.goal_unwrapped(), 0.0, h.goal_rate, 0.0;
  q.tf = p.tf;
  q.degree = p.degree;
  q.vmax = rate;
  q.amax = h.alpha_max;
  q.Q = Eigen::Vector4d(0.0, 0.0, h.rate_weight, 0.0).asDiagonal();
  q.R = h.acceleration_weight * Eigen::Matrix2d::Identity();
  return q;
}

Result solve_heading(const Problem& p, double rate, const Options& options, const Trajectory* guess,
                     std::chrono::steady_clock::time_point started) {
  return solve_validated(heading_problem(p, rate), options, guess, started).result;
}

double heading_cost(const Problem& p, const Trajectory& theta) { return trajectory_cost(heading_problem(p, no_limit), theta); }

Problem with_simple_heading(Problem p, double alpha) {
  Heading& h = *p.heading;
  const double tf = p.tf, turn = h.start_rate * tf + 0.5 * alpha * tf * tf;
  constexpr double full = 6.283185307179586;
  h.goal = h.start + turn;
  h.winding = static_cast<int>(std::lround((turn - std::remainder(turn, full)) / full));
  h.goal_rate = h.start_rate + alpha * tf;
  h.plan = std::make_shared<const Trajectory>(Eigen::Vector3d(h.start, h.start_rate, 0.5 * alpha), Eigen::Vector3d::Zero(), tf);
  return p;
}

namespace {

// Each message says it is about the heading.
void about_heading(Result& r) {
  r.message = "heading: " + r.message;
  for (Hint& hint : r.hints) hint.message = "heading (theta as x, its rate limit as vmax, alpha_max as amax): " + hint.message;
}

}  // namespace

Result solve_with_heading(const Problem& problem, const Options& options, const Trajectory* guess,
                          std::chrono::steady_clock::time_point started) {
  const Heading& h = *problem.heading;
  const bool wheels = h.wheel_speed_max != no_limit && h.base_radius > 0.0;
  Result result;
  for (const double share : {1.0, 0.5, 0.25}) {
    const double rate = share == 1.0 ? h.rate_limit() : std::min(h.omega_max, share * h.wheel_speed_max / h.base_radius);
    Result theta = solve_heading(problem, rate, options, nullptr, started);
    auto plan = std::make_shared<const Trajectory>(theta.trajectory);
    if (!theta.success()) {
      if (share < 1.0) break;  // a slower turn does not fit tf: the last attempt stands
      // No heading within its limits: the path without one, judged with the least violating heading.
      Problem path = problem;
      path.heading.reset();
      result = solve_validated(path, options, guess, started).result;
      result.trajectory = result.trajectory.with_heading(plan);
      result.certificate = certify(problem, result.trajectory);
      result.cost += theta.cost;
      result.status = theta.status;
      result.message = theta.message;
      result.hints = std::move(theta.hints);
      about_heading(result);
      return result;
    }
    Problem path = problem;
    path.heading = Heading(h);
    path.heading->plan = plan;
    result = solve_validated(path, options, guess, started).result;
    result.trajectory = result.trajectory.with_heading(std::move(plan));
    result.cost += theta.cost;
    if (result.success() || !wheels || std::chrono::steady_clock::now() >= deadline_after(options.max_time, started)) break;
  }
  return result;
}

}  // namespace omnitraj::detail
