#include "diagnosis.hpp"

#include "trajectory/format.hpp"
#include "minimum_time.hpp"
#include "starting_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace omnitraj::detail {
namespace {

bool solves(const Problem& problem, const Options& options, Deadline deadline) {
  ReducedNlp nlp(problem, options.minima_per_constraint);
  return solve_local(options, nlp, starting_points(nlp), deadline).result.success();
}

}  // namespace

std::vector<Hint> diagnose(const Problem& problem, const Options& options, const Result& result, Deadline deadline) {
  std::vector<Hint> hints;
  if (result.status == Status::max_iterations)
    hints.push_back({HintCode::iteration_limit,
                     "Ipopt reached Options.max_iterations = " + std::to_string(options.max_iterations) +
                         " in a local solve without converging; raise it or give an initial guess",
                     double(options.max_iterations)});
  if (result.status == Status::time_limit)
    hints.push_back({HintCode::time_limit, "stopped at Options.max_time = " + format(options.max_time) + " s", options.max_time});
  for (const ConstraintMargin& c : result.certificate.constraints) {
    if (c.relative_margin() >= -feasibility_tolerance) continue;
    std::string what = c.name + " violated by " + format(-c.margin) + " (relative " + format(-c.relative_margin()) + ")";
    if (c.kind == ConstraintKind::obstacle)
      what = c.name + " entered " + format(std::sqrt(c.scale) - std::sqrt(std::max(0.0, c.margin + c.scale))) + " m deep";
    hints.push_back({HintCode::violated_constraint, what + " at t = " + format(c.time) + " s", c.relative_margin()});
  }

  // Facts of the data, each a proof that no trajectory of any degree exists at this tf.
  const double distance = (problem.goal.head<2>() - problem.start.head<2>()).norm();
  const bool at_rest = problem.start.tail<2>().isZero() && problem.goal.tail<2>().isZero();
  bool proven = false;
  double needed_tf = problem.tf;  // the shortest tf the facts below leave possible
  if (problem.vmax != no_limit && distance > problem.vmax * problem.tf) {
    hints.push_back({HintCode::distance_exceeds_vmax_tf,
                     "the straight distance " + format(distance) + " m exceeds vmax * tf = " +
                         format(problem.vmax * problem.tf) + " m; tf must be at least " + format(distance / problem.vmax) + " s",
                     distance / problem.vmax});
    proven = true;
    needed_tf = std::max(needed_tf, distance / problem.vmax);
  }
  for (const auto& [state, name] : {std::pair{&problem.start, "start"}, std::pair{&problem.goal, "goal"}}) {
    const double speed = state->tail<2>().norm();
    if (problem.vmax != no_limit && speed > problem.vmax) {
      hints.push_back({HintCode::endpoint_speed_exceeds_vmax,
                       std::string("the ") + name + " speed " + format(speed) + " m/s exceeds vmax = " + format(problem.vmax),
                       speed});
      proven = true;
    }
  }
  // Moving a distance d from rest to rest with |a| <= amax takes at least 2 sqrt(d / amax): the
  // motion projected on the line from start to goal is a double integrator with the same bound.
  if (problem.amax != no_limit && at_rest && distance > problem.amax * problem.tf * problem.tf / 4.0) {
    const double least = 2.0 * std::sqrt(distance / problem.amax);
    hints.push_back({HintCode::rest_to_rest_exceeds_amax,
                     "from rest to rest over " + format(distance) + " m with |a| <= " + format(problem.amax) +
                         " m/s^2 takes at least " + format(least) + " s, more than tf = " + format(problem.tf) + " s",
                     least});
    proven = true;
    needed_tf = std::max(needed_tf, least);
  }

  // Probes: solves of a changed problem, quiet and without hints of their own.
  Options probe = options;
  probe.search = Search::local;
  probe.auto_degree = false;
  probe.diagnose = false;
  if (result.status == Status::time_limit) return hints;  // no time left for probes
  if (!proven && problem.degree < Problem::max_degree) {
    Problem higher = problem;
    higher.degree = std::min(Problem::max_degree, problem.degree + 4);
    if (solves(higher, probe, deadline))
      hints.push_back({HintCode::higher_degree_solves, "degree " + std::to_string(higher.degree) + " solves", double(higher.degree)});
  }
  if ((problem.vmax != no_limit || problem.amax != no_limit) && 2.0 * needed_tf <= Problem::max_tf) {
    Problem longer = problem;
    longer.tf = 2.0 * needed_tf;
    if (std::chrono::steady_clock::now() < deadline && solves(longer, probe, deadline)) {
      const MinimumTime shortest = shortest_tf(longer, probe, 1e-2, deadline);
      hints.push_back({HintCode::longer_tf_solves,
                       "a longer tf solves; the smallest found is tf = " + format(shortest.tf) + " s (within 1%)",
                       shortest.tf});
    }
  }
  if (hints.empty())
    hints.push_back({HintCode::no_plain_reason, result.message + "; no constraint is violated at the point returned and no probe solves",
                     std::numeric_limits<double>::quiet_NaN()});
  return hints;
}

}  // namespace omnitraj::detail
