#include "diagnosis.hpp"

#include "minimum_time.hpp"
#include "starting_points.hpp"
#include "trajectory/format.hpp"

#include <omnitraj/plan/engine.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace omnitraj::detail {
namespace {

// A probe solve: local, quiet, without hints of its own.
bool solves(const Problem& problem, const Options& options, Deadline deadline) {
  ReducedNlp nlp(problem, options.minima_per_constraint);
  StartingPoints starts(nlp);
  return solve_local(options, nlp, starts, deadline).result.success();
}

}  // namespace

std::vector<Hint> violation_hints(const Certificate& certificate) {
  std::vector<Hint> hints;
  for (const ConstraintMargin& c : certificate.constraints) {
    if (!(c.relative_margin() < -feasibility_tolerance)) continue;
    // margin = d^2 - r^2, or limit^2 - |v|^2 (|a|^2): back to distances and magnitudes.
    const double limit = std::sqrt(c.scale);
    std::string what;
    switch (c.kind) {
      case ConstraintKind::obstacle:
        what = "the path enters " + c.name + " (radius " + format(limit) + " m) " +
               format(limit - std::sqrt(std::max(0.0, c.margin + c.scale))) + " m deep";
        break;
      case ConstraintKind::velocity:
        what = "speed " + format(std::sqrt(c.scale - c.margin)) + " m/s exceeds vmax " + format(limit) + " m/s";
        break;
      case ConstraintKind::acceleration:
        what = "acceleration " + format(std::sqrt(c.scale - c.margin)) + " m/s^2 exceeds amax " + format(limit) + " m/s^2";
        break;
      case ConstraintKind::wall:
        what = "the path comes within " + format(std::sqrt(std::max(0.0, c.margin + c.scale))) + " m of " + c.name +
               ", whose clearance is " + format(limit) + " m";
        break;
      case ConstraintKind::bound:
        what = "the path leaves the bounds by " + format(-c.margin) + " m (" + c.name + ")";
        break;
      case ConstraintKind::heading_rate:
        what = "turn rate " + format(std::sqrt(c.scale - c.margin)) + " rad/s exceeds the heading's limit " + format(limit) + " rad/s";
        break;
      case ConstraintKind::heading_acceleration:
        what = "turn acceleration " + format(std::sqrt(c.scale - c.margin)) + " rad/s^2 exceeds alpha_max " + format(limit) +
               " rad/s^2";
        break;
      case ConstraintKind::wheel_speed:
        what = "a wheel's rim speed exceeds wheel_speed_max " + format(limit) + " m/s (|v| + base_radius |omega|)";
        break;
    }
    hints.push_back({HintCode::violated_constraint, what + " at t = " + format(c.time) + " s", c.relative_margin()});
  }
  return hints;
}

std::vector<Hint> outcome_hints(const Options& options, const Result& result, const std::string& left) {
  std::vector<Hint> hints;
  if (result.status == Status::max_iterations) {
    // Engine::automatic caps the SQP's iterations below Options::max_iterations.
    const bool capped = result.engine == Engine::sqp && options.engine == Engine::automatic;
    const int limit = capped ? std::min(options.max_iterations, automatic_sqp_iterations) : options.max_iterations;
    const std::string engine = result.engine == Engine::ipopt ? "Ipopt" : "the SQP engine";
    hints.push_back({HintCode::iteration_limit,
                     engine + " reached its iteration limit of " + std::to_string(limit) +
                         (capped ? " per start (engine auto; engine sqp takes Options.max_iterations)"
                                 : " (Options.max_iterations)") +
                         " in a local solve without converging; raise it or give an initial guess",
                     double(limit)});
  }
  if (result.status == Status::time_limit)
    hints.push_back({HintCode::time_limit,
                     "stopped at Options.max_time = " + format(options.max_time) + " s" +
                         (left.empty() ? std::string() : " before it tried " + left),
                     options.max_time});
  for (Hint& h : violation_hints(result.certificate)) hints.push_back(std::move(h));
  return hints;
}

std::vector<Hint> probe_hints(const Problem& problem, const Options& options, Deadline deadline) {
  std::vector<Hint> hints;
  // Probes: solves of a changed problem within the diagnosis's own budget.
  const Deadline budget = std::min(deadline, deadline_after(options.diagnosis_time, std::chrono::steady_clock::now()));
  const auto out_of_time = [&] { return std::chrono::steady_clock::now() >= budget; };
  Options probe = options;
  probe.search = Search::local;
  probe.auto_degree = false;
  probe.diagnose = false;
  bool stopped = false;
  if (problem.degree < Problem::max_degree) {
    Problem higher = problem;
    higher.degree = std::min(Problem::max_degree, problem.degree + 4);
    if (solves(higher, probe, budget))
      hints.push_back({HintCode::higher_degree_solves, "degree " + std::to_string(higher.degree) + " solves", double(higher.degree)});
    else if (out_of_time())
      stopped = true;
    else  // measured: more freedom did not find a way either (a maze one polynomial may not pass)
      hints.push_back({HintCode::higher_degree_fails,
                       "degree " + std::to_string(higher.degree) +
                           " does not solve either: one polynomial path may not pass this field; try a route "
                           "through waypoints (one plan per leg) or a longer tf",
                       double(higher.degree)});
  }
  if ((problem.vmax != no_limit || problem.amax != no_limit) && 2.0 * problem.tf <= Problem::max_tf && !out_of_time()) {
    Problem longer = problem;
    longer.tf = 2.0 * problem.tf;
    if (solves(longer, probe, budget)) {
      const MinimumTime shortest = shortest_tf(longer, probe, 1e-2, budget, problem.tf);
      const bool concluded = !out_of_time();
      hints.push_back({HintCode::longer_tf_solves,
                       "a longer tf solves; the smallest found is tf = " + format(shortest.tf) + " s" +
                           (concluded ? " (within 1%)" : " (the diagnosis's budget ended the search: a shorter one may solve)"),
                       shortest.tf});
      stopped |= !concluded;
    } else {
      stopped |= out_of_time();
    }
  }
  if (stopped)
    hints.push_back({HintCode::diagnosis_time_limit,
                     "the probes stopped at Options.diagnosis_time = " + format(options.diagnosis_time) +
                         " s before they concluded; a longer budget may find more",
                     options.diagnosis_time});
  return hints;
}

std::vector<Hint> or_no_plain_reason(std::vector<Hint> hints, const Result& result) {
  if (hints.empty())
    hints.push_back({HintCode::no_plain_reason, result.message + "; no constraint is violated at the point returned and no probe solves",
                     std::numeric_limits<double>::quiet_NaN()});
  return hints;
}

std::vector<Hint> diagnose(const Problem& problem, const Options& options, const Result& result, Deadline deadline) {
  std::vector<Hint> hints = outcome_hints(options, result);
  const auto now = std::chrono::steady_clock::now();
  const bool room = deadline == Deadline::max() || deadline - now >= std::chrono::duration<double>(options.diagnosis_time);
  if (result.status != Status::time_limit && room)
    for (Hint& h : probe_hints(problem, options, deadline == Deadline::max() ? deadline : now + (deadline - now) / 2))
      hints.push_back(std::move(h));
  return or_no_plain_reason(std::move(hints), result);
}

}  // namespace omnitraj::detail
