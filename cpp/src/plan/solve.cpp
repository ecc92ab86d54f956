#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/plan/solve.hpp>

#include "diagnosis.hpp"
#include "global_search.hpp"
#include "heading_plan.hpp"
#include "local_engine.hpp"
#include "local_solve.hpp"
#include "solve_validated.hpp"
#include "parallel.hpp"
#include "portfolio.hpp"
#include "proofs.hpp"
#include "route.hpp"
#include "starting_points.hpp"
#include "trajectory/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace omnitraj {

void validate_guess(const Eigen::VectorXd& x_coeffs, const Eigen::VectorXd& y_coeffs, const Problem& p) {
  for (const auto& [guess, name] : {std::pair{&x_coeffs, "initial_x"}, std::pair{&y_coeffs, "initial_y"}}) {
    if (guess->size() > p.degree + 1)
      detail::reject(name, "has " + std::to_string(guess->size()) + " coefficients, more than degree + 1 = " +
                               std::to_string(p.degree + 1));
    if (!guess->allFinite()) detail::reject(name, "must be finite");
    // In normalized time the coefficients are a_m tf^m [m]. A bound far above any path within
    // Problem::max_magnitude keeps the squares in the constraint polynomials finite.
    double power = 1.0;
    for (Eigen::Index m = 0; m < guess->size(); ++m, power *= p.tf)
      if (std::abs((*guess)(m)) * power > 1e30)
        detail::reject(name, "coefficient " + std::to_string(m) + " times tf^" + std::to_string(m) +
                                 " exceeds 1e30 m: far beyond any path of the problem");
  }
  if (x_coeffs.size() != y_coeffs.size())
    detail::reject("initial_y", "has " + std::to_string(y_coeffs.size()) + " coefficients, initial_x has " +
                                    std::to_string(x_coeffs.size()) + ": give both the same length");
}

void validate(const Options& o, const Problem& p) {
  if (!std::isfinite(o.tolerance) || !(o.tolerance > 0.0))
    detail::reject("tolerance", "must be finite and > 0 (got " + detail::format(o.tolerance) + ")");
  if (o.max_iterations < 0) detail::reject("max_iterations", "must be >= 0");
  if (std::isnan(o.max_time) || !(o.max_time > 0.0))
    detail::reject("max_time", "must be > 0 [s] (infinity: no limit; got " + detail::format(o.max_time) + ")");
  if (o.engine == Engine::ipopt && !detail::ipopt_engine())
    detail::reject("engine", "ipopt is not in this build (link omnitraj::omnitraj and include <omnitraj/omnitraj.hpp>); "
                             "sqp and auto work without it");
  if (o.verbosity < 0 || o.verbosity > 12) detail::reject("verbosity", "must be in [0, 12] (Ipopt's print_level)");
  if (o.minima_per_constraint < 1) detail::reject("minima_per_constraint", "must be >= 1");
  if (o.search_threads < 0) detail::reject("search_threads", "must be >= 0 (0: one per core)");
  if (!std::isfinite(o.degree_tolerance) || !(o.degree_tolerance > 0.0))
    detail::reject("degree_tolerance", "must be finite and > 0");
  if (!(o.diagnosis_time > 0.0))
    detail::reject("diagnosis_time", "must be > 0 [s] (got " + detail::format(o.diagnosis_time) + ")");
  if (o.auto_degree && (o.max_auto_degree < p.degree || o.max_auto_degree > Problem::max_degree))
    detail::reject("max_auto_degree", "must be in [degree, " + std::to_string(Problem::max_degree) + "] (got " +
                                          std::to_string(o.max_auto_degree) + ")");
}

namespace {

Problem at_degree(const Problem& problem, int degree) {
  Problem p = problem;
  p.degree = degree;
  return p;
}

// Degree continuation: the solution at degree n is a point of degree n + 1, so each solve starts
// where the last ended and the cost cannot rise: a higher degree whose solve fails or costs more
// ends the continuation at the lower one.
detail::LocalSolve continue_degree(const Problem& problem, const Options& options, detail::LocalSolve current,
                                   detail::Deadline deadline) {
  for (int degree = current.result.trajectory.degree() + 1; degree <= options.max_auto_degree; ++degree) {
    detail::ReducedNlp nlp(at_degree(problem, degree), options.minima_per_constraint);
    detail::LocalSolve attempt = detail::solve_local(options, nlp, {nlp.from_trajectory(current.result.trajectory)},
                                                     current.result.start, deadline);
    attempt.result.iterations += current.result.iterations;
    if (!attempt.result.success() || attempt.result.cost > current.result.cost) break;
    const double gain = current.result.cost - attempt.result.cost;
    current = std::move(attempt);
    if (gain <= options.degree_tolerance * std::max(1.0, std::abs(current.result.cost))) break;
  }
  return current;
}

// Options::auto_degree: from a failed first degree, climb in growing steps (+1, +2, +4, ...) up to
// max_auto_degree until one solves, each a probe from two points only (the last attempt's path
// and the least violating default start) of at most climb_iterations Ipopt iterations each, so that
// a climb that never succeeds costs a few short failed solves; then continue upward while the cost
// improves; last, a cold solve at the degree reached, which may find a cheaper way past the
// obstacles than the continuation followed from the lower degree.
constexpr int climb_iterations = 100;

detail::LocalSolve auto_degree(const Problem& problem, const Options& options, detail::LocalSolve first,
                               detail::Deadline deadline) {
  detail::LocalSolve s = std::move(first);
  Options climb = options;
  climb.max_iterations = std::min(options.max_iterations, climb_iterations);
  for (int step = 1, degree = problem.degree; !s.result.success() && degree < options.max_auto_degree; step *= 2) {
    if (std::chrono::steady_clock::now() >= deadline) return s;
    degree = std::min(degree + step, options.max_auto_degree);
    detail::ReducedNlp nlp(at_degree(problem, degree), options.minima_per_constraint);
    detail::LocalSolve attempt = detail::solve_local(
        climb, nlp, {nlp.from_trajectory(s.result.trajectory), detail::StartingPoints(nlp).front()}, s.result.start, deadline);
    attempt.result.iterations += s.result.iterations;
    s = std::move(attempt);
  }
  if (!s.result.success()) return s;
  s = continue_degree(problem, options, std::move(s), deadline);
  detail::ReducedNlp nlp(at_degree(problem, s.result.trajectory.degree()), options.minima_per_constraint);
  detail::StartingPoints starts(nlp);
  detail::LocalSolve cold = detail::solve_local(options, nlp, starts, deadline);
  cold.result.iterations += s.result.iterations;
  if (cold.result.success() && cold.result.cost < s.result.cost) return cold;
  s.result.iterations = cold.result.iterations;
  return s;
}

// What a solve proven infeasible by the problem's data returns at once, without Ipopt: the least
// violating default starting point, its certificate, the proofs and the violations.
detail::LocalSolve proven_infeasible(detail::ReducedNlp& nlp, std::vector<Hint> proofs, const Trajectory* guess) {
  detail::LocalSolve s;
  s.z = guess ? nlp.from_trajectory(*guess) : detail::StartingPoints(nlp).front();
  Result& r = s.result;
  r.status = Status::infeasible;
  r.trajectory = nlp.trajectory(s.z);
  r.cost = nlp.cost(s.z);
  r.certificate = certify(nlp.problem(), r.trajectory);
  r.message = "infeasible by the problem's data alone; no solve was needed";
  r.hints = std::move(proofs);
  for (Hint& h : detail::violation_hints(r.certificate)) r.hints.push_back(std::move(h));
  return s;
}

// solve() after validation and the guess's, with the problem's own deadline.
Result solve_from(const Problem& problem, const Options& options, const Trajectory* guess) {
  const auto started = std::chrono::steady_clock::now();
  validate(problem);
  validate(options, problem);
  if (guess) validate_guess(guess->x_coeffs(), guess->y_coeffs(), problem);
  if (detail::rejected()) return detail::misuse_result();
  if (problem.heading && !problem.heading->plan) return detail::solve_with_heading(problem, options, guess, started);
  return detail::solve_validated(problem, options, guess, started).result;
}

}  // namespace

namespace detail {

Result misuse_result() {
  Result r;
  r.status = Status::invalid_input;
  r.trajectory = Trajectory(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 1.0);
#if !OMNITRAJ_EXCEPTIONS
  const Misuse misuse = take_misuse();
  r.message = std::string(misuse.field) + ": " + misuse.reason;
#endif
  return r;
}

LocalSolve solve_validated(const Problem& problem, const Options& options, const Trajectory* guess,
                           std::chrono::steady_clock::time_point started) {
  const Deadline deadline = deadline_after(options.max_time, started);
  ReducedNlp nlp(problem, options.minima_per_constraint);
  LocalSolve s;
  if (std::vector<Hint> proofs = infeasibility_proofs(problem); !proofs.empty()) {
    s = proven_infeasible(nlp, std::move(proofs), guess);
  } else if (problem.segments != 1) {  // a route of pieces: its way round the shapes fixes the sides
    s = solve_route(problem, options, guess, deadline);
    if (options.diagnose && !s.result.success()) s.result.hints = diagnose(problem, options, s.result, deadline);
  } else {
    // The diagnosis's budget is kept out of the search's, and what it leaves goes back to the search.
    const Deadline searching = options.diagnose && deadline != Deadline::max()
                                   ? deadline - std::chrono::duration_cast<Deadline::duration>(std::chrono::duration<double>(
                                                    std::min(options.diagnosis_time, 0.5 * options.max_time)))
                                   : deadline;
    Portfolio search(options, nlp, guess);
    search.run(searching);
    s = search.best();
    if (options.auto_degree) s = auto_degree(problem, options, std::move(s), searching);
    if (!s.result.success() && options.diagnose) {
      std::vector<Hint> probes = probe_hints(problem, options, deadline);
      if (!options.auto_degree) {
        search.run(deadline);
        s = search.best();
      }
      if (!s.result.success()) {
        if (!search.exhausted()) s.result.status = Status::time_limit;
        std::vector<Hint> hints = outcome_hints(options, s.result, search.rungs_left());
        for (Hint& h : probes) hints.push_back(std::move(h));
        if (search.exhausted())
          hints.push_back({HintCode::search_exhausted,
                           (options.portfolio ? "every rung of the search ran (" : "its first rung ran alone, Options.portfolio off (") +
                               std::to_string(search.attempts()) + " local solves) without a certified plan",
                           double(search.attempts())});
        s.result.hints = or_no_plain_reason(std::move(hints), s.result);
      }
    } else if (!s.result.success() && !search.exhausted()) {
      s.result.status = Status::time_limit;
    }
  }
  s.result.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return s;
}

}  // namespace detail

Result solve(const Problem& problem, const Options& options) { return solve_from(problem, options, nullptr); }

Result solve(const Problem& problem, const Options& options, const Trajectory& initial_guess) {
  return solve_from(problem, options, &initial_guess);
}

std::vector<Result> solve_many(const std::vector<Problem>& problems, const Options& options, int threads) {
  if (threads < 0) detail::reject("threads", "must be >= 0 (0: one per core)");
  for (std::size_t i = 0; i < problems.size() && !detail::rejected(); ++i) {
#if OMNITRAJ_EXCEPTIONS
    try {
      validate(problems[i]);
      validate(options, problems[i]);
    } catch (const InvalidInput& e) {
      throw InvalidInput("problems[" + std::to_string(i) + "]." + e.field(), e.reason());
    }
#else
    validate(problems[i]);
    validate(options, problems[i]);
    if (detail::rejected()) {
      const Misuse misuse = take_misuse();
      detail::reject("problems[" + std::to_string(i) + "]." + misuse.field, misuse.reason);
    }
#endif
  }
  // Misuse in the firmware profile: every result says so, none solves.
  if (detail::rejected()) return std::vector<Result>(std::max<std::size_t>(problems.size(), 1), detail::misuse_result());
  std::vector<Result> results(problems.size());
  detail::parallel_for(problems.size(), threads, [&](std::size_t i) { results[i] = solve(problems[i], options); });
  return results;
}

}  // namespace omnitraj
