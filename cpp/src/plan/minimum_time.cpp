#include "minimum_time.hpp"

#include "heading_plan.hpp"
#include "route.hpp"
#include "shortest_path.hpp"
#include "portfolio.hpp"
#include "solve_validated.hpp"
#include "starting_points.hpp"

#include <omnitraj/trajectory/invalid_input.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace omnitraj {
namespace detail {

MinimumTime shortest_tf(const Problem& problem, const Options& options, double tf_tolerance, Deadline deadline,
                        double above) {
  const auto started = std::chrono::steady_clock::now();
  Options quiet = options;
  quiet.diagnose = false;
  MinimumTime out;
  LocalSolve best;
  // The upper bracket's tf are solved as solve() solves them (the portfolio), so that where solve()
  // certifies the problem's own tf the result is no longer; the bisection below it tries each tf
  // from the last success's path (the same path in tau), then the default starting points.
  const auto attempt = [&](double tf, bool bracket) {
    Problem q = problem;
    q.tf = tf;
    ++out.solves;
    if (problem.segments != 1) return solve_route(q, quiet, nullptr, deadline);  // a route: planned afresh for each tf
    if (q.heading && !q.heading->plan) {  // the heading planned for each tf, then the path, as solve() does
      Options until = quiet;
      until.max_time = std::max(1e-6, std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
      LocalSolve s;
      s.result = solve_with_heading(q, deadline == Deadline::max() ? quiet : until, nullptr, std::chrono::steady_clock::now());
      return s;
    }
    ReducedNlp nlp(std::move(q), quiet.minima_per_constraint);
    if (bracket) {
      Portfolio search(quiet, nlp, nullptr);
      search.run(deadline);
      return std::move(search.best());
    }
    StartingPoints defaults(nlp);
    std::vector<Eigen::VectorXd> points{best.z};
    std::vector<Start> kinds{best.result.start};
    for (std::size_t i = 0; i < defaults.size(); ++i) {
      points.push_back(defaults[i]);
      kinds.push_back(defaults.kind(i));
    }
    StartingPoints starts(std::move(points), std::move(kinds));
    return solve_local(quiet, nlp, starts, deadline);
  };
  const auto finish = [&](Result result, double tf) {
    out.tf = tf;
    out.result = std::move(result);
    out.result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
  };
  // No trajectory is shorter than the distance at vmax or, from rest to rest, 2 sqrt(d / amax); a
  // route's distance is its way's, the shortest path round the static shapes.
  double distance = (problem.goal.head<2>() - problem.start.head<2>()).norm();
  if (problem.segments != 1) {
    const ShortestPath way = shortest_path(problem);
    if (way.found) distance = way.length;
  }
  double low = problem.vmax != no_limit ? distance / problem.vmax : 0.0;
  if (problem.amax != no_limit && problem.start.tail<2>().isZero() && problem.goal.tail<2>().isZero())
    low = std::max(low, 2.0 * std::sqrt(distance / problem.amax));
  low = std::max(low, above);
  double high = std::min(problem.tf > low ? problem.tf : 2.0 * low, Problem::max_tf);
  for (;; high *= 2.0) {
    LocalSolve s = attempt(high, true);
    if (s.result.success()) {
      best = std::move(s);
      break;
    }
    low = high;
    if (2.0 * high > Problem::max_tf || s.result.status == Status::time_limit)
      return finish(std::move(s.result), std::numeric_limits<double>::quiet_NaN());
  }
  while (high - low > tf_tolerance * high && std::chrono::steady_clock::now() < deadline) {
    const double middle = low > 0.0 ? 0.5 * (low + high) : 0.5 * high;
    if (!(middle > low && middle < high)) break;  // the bracket is one rounding step wide
    LocalSolve s = attempt(middle, false);
    if (s.result.success()) {
      high = middle;
      best = std::move(s);
    } else {
      low = middle;
    }
  }
  return finish(std::move(best.result), high);
}

}  // namespace detail

MinimumTime minimum_time(const Problem& problem, const Options& options, double tf_tolerance) {
  const auto started = std::chrono::steady_clock::now();
  validate(problem);
  validate(options, problem);
  if (!(tf_tolerance > 0.0 && tf_tolerance < 1.0)) detail::reject("tf_tolerance", "must be in (0, 1)");
  if (problem.vmax == no_limit && problem.amax == no_limit)
    detail::reject("vmax", "minimum_time needs vmax or amax: without limits every tf > 0 may work");
  if (problem.free_goal_position)
    detail::reject("free_goal_position", "minimum_time needs a goal position to reach: with a free one, every tf > 0 "
                                         "may work");
  if (detail::rejected()) return {std::numeric_limits<double>::quiet_NaN(), detail::misuse_result(), 0};
  return detail::shortest_tf(problem, options, tf_tolerance, detail::deadline_after(options.max_time, started));
}

}  // namespace omnitraj
