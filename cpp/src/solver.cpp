#include <omnitraj/invalid_input.hpp>
#include <omnitraj/solver.hpp>

#include "diagnosis.hpp"
#include "format.hpp"
#include "global_search.hpp"
#include "local_solve.hpp"
#include "parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace omnitraj {

void validate(const Options& o, const Problem& p) {
  if ((o.initial_x.size() == 0) != (o.initial_y.size() == 0))
    throw InvalidInput(o.initial_x.size() == 0 ? "initial_x" : "initial_y", "give both initial_x and initial_y, or neither");
  for (const auto& [guess, name] : {std::pair{&o.initial_x, "initial_x"}, std::pair{&o.initial_y, "initial_y"}}) {
    if (guess->size() > p.degree + 1)
      throw InvalidInput(name, "has " + std::to_string(guess->size()) + " coefficients, more than degree + 1 = " +
                                   std::to_string(p.degree + 1));
    if (!guess->allFinite()) throw InvalidInput(name, "must be finite");
    // Only a_4.. are used; in normalized time they are a_m tf^m [m]. A bound far above any
    // path within Problem::max_magnitude keeps the squares in the constraint polynomials finite.
    double power = std::pow(p.tf, 4);
    for (Eigen::Index m = 4; m < guess->size(); ++m, power *= p.tf)
      if (std::abs((*guess)(m)) * power > 1e30)
        throw InvalidInput(name, "coefficient " + std::to_string(m) + " times tf^" + std::to_string(m) +
                                     " exceeds 1e30 m: far beyond any path of the problem");
  }
  if (!std::isfinite(o.tolerance) || !(o.tolerance > 0.0))
    throw InvalidInput("tolerance", "must be finite and > 0 (got " + detail::format(o.tolerance) + ")");
  if (o.max_iterations < 0) throw InvalidInput("max_iterations", "must be >= 0");
  if (std::isnan(o.max_time) || !(o.max_time > 0.0))
    throw InvalidInput("max_time", "must be > 0 [s] (infinity: no limit; got " + detail::format(o.max_time) + ")");
  if (o.verbosity < 0 || o.verbosity > 12) throw InvalidInput("verbosity", "must be in [0, 12] (Ipopt's print_level)");
  if (o.minima_per_constraint < 1) throw InvalidInput("minima_per_constraint", "must be >= 1");
  if (o.threads < 0) throw InvalidInput("threads", "must be >= 0 (0: one per core)");
  if (!std::isfinite(o.degree_tolerance) || !(o.degree_tolerance > 0.0))
    throw InvalidInput("degree_tolerance", "must be finite and > 0");
  if (o.auto_degree && (o.max_degree < p.degree || o.max_degree > Problem::max_degree))
    throw InvalidInput("max_degree", "must be in [degree, " + std::to_string(Problem::max_degree) + "] (got " +
                                         std::to_string(o.max_degree) + ")");
}

namespace {

// Degree continuation: the solution at degree n is a point of degree n + 1 (its Chebyshev series
// of q with a zero appended), so each solve starts where the last ended and the cost cannot rise:
// a higher degree whose solve fails or costs more ends the continuation at the lower one.
detail::LocalSolve continue_degree(const Problem& problem, const Options& options, detail::LocalSolve current,
                                   detail::Deadline deadline) {
  Options next = options;
  next.initial_x.resize(0);
  next.initial_y.resize(0);
  for (int degree = problem.degree + 1; degree <= options.max_degree; ++degree) {
    Problem higher = problem;
    higher.degree = degree;
    const Eigen::Index nf = current.z.size() / 2;
    Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * nf + 2);
    z.head(nf) = current.z.head(nf);
    z.segment(nf + 1, nf) = current.z.tail(nf);
    detail::ReducedNlp nlp(higher, options.minima_per_constraint);
    detail::LocalSolve attempt = detail::solve_local(higher, next, nlp, {z}, deadline);
    attempt.result.iterations += current.result.iterations;
    if (!attempt.result.success() || attempt.result.cost > current.result.cost) break;
    const double gain = current.result.cost - attempt.result.cost;
    current = std::move(attempt);
    if (gain <= options.degree_tolerance * std::max(1.0, std::abs(current.result.cost))) break;
  }
  return current;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Result solve(const Problem& problem, const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  validate(problem);
  validate(options, problem);
  const detail::Deadline deadline = detail::deadline_of(options, started);
  detail::LocalSolve s;
  if (options.search == Search::global) {
    s = detail::global_search(problem, options, deadline);
  } else {
    detail::ReducedNlp nlp(problem, options.minima_per_constraint);
    s = detail::solve_local(problem, options, nlp, detail::default_starts(problem, options, nlp), deadline);
  }
  if (options.auto_degree && s.result.success()) s = continue_degree(problem, options, std::move(s), deadline);
  if (options.diagnose && !s.result.success()) s.result.hints = detail::diagnose(problem, options, s.result, deadline);
  s.result.solve_time = seconds_since(started);
  return std::move(s.result);
}

std::vector<Result> solve_many(const std::vector<Problem>& problems, const Options& options, int threads) {
  if (threads < 0) throw InvalidInput("threads", "must be >= 0 (0: one per core)");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    try {
      validate(problems[i]);
      validate(options, problems[i]);
    } catch (const InvalidInput& e) {
      throw InvalidInput("problems[" + std::to_string(i) + "]." + e.field(), e.reason());
    }
  }
  std::vector<Result> results(problems.size());
  detail::parallel_for(problems.size(), threads, [&](std::size_t i) { results[i] = solve(problems[i], options); });
  return results;
}

MinimumTime minimum_time(const Problem& problem, const Options& options, double tolerance) {
  const auto started = std::chrono::steady_clock::now();
  validate(problem);
  validate(options, problem);
  if (!(tolerance > 0.0 && tolerance < 1.0)) throw InvalidInput("tolerance", "must be in (0, 1)");
  if (problem.vmax == no_limit && problem.amax == no_limit)
    throw InvalidInput("vmax", "minimum_time needs vmax or amax: without limits every tf > 0 may work");
  Options quiet = options;
  quiet.diagnose = false;
  const detail::Deadline deadline = detail::deadline_of(options, started);

  MinimumTime out;
  detail::LocalSolve best;
  // Each tf is tried from the last success's z (the same path in tau) and then the usual starts.
  const auto attempt = [&](double tf) {
    Problem q = problem;
    q.tf = tf;
    detail::ReducedNlp nlp(q, quiet.minima_per_constraint);
    std::vector<Eigen::VectorXd> starts = detail::default_starts(q, quiet, nlp);
    if (best.z.size() > 0) starts.insert(starts.begin(), best.z);
    ++out.solves;
    return detail::solve_local(q, quiet, nlp, starts, deadline);
  };
  // No trajectory is shorter than the distance at vmax or, from rest to rest, 2 sqrt(d / amax).
  const double distance = (problem.goal.head<2>() - problem.start.head<2>()).norm();
  double low = problem.vmax != no_limit ? distance / problem.vmax : 0.0;
  if (problem.amax != no_limit && problem.start.tail<2>().isZero() && problem.goal.tail<2>().isZero())
    low = std::max(low, 2.0 * std::sqrt(distance / problem.amax));
  double high = std::min(std::max(problem.tf, 2.0 * low), Problem::max_tf);
  for (;; high *= 2.0) {
    detail::LocalSolve s = attempt(high);
    if (s.result.success()) {
      best = std::move(s);
      break;
    }
    low = high;
    if (2.0 * high > Problem::max_tf || s.result.status == Status::time_limit) {
      out.tf = std::numeric_limits<double>::quiet_NaN();
      out.result = std::move(s.result);
      out.result.solve_time = seconds_since(started);
      return out;
    }
  }
  while (high - low > tolerance * high && std::chrono::steady_clock::now() < deadline) {
    const double middle = low > 0.0 ? 0.5 * (low + high) : 0.5 * high;
    if (!(middle > low && middle < high)) break;  // the bracket is one rounding step wide
    detail::LocalSolve s = attempt(middle);
    if (s.result.success()) {
      high = middle;
      best = std::move(s);
    } else {
      low = middle;
    }
  }
  out.tf = high;
  out.result = std::move(best.result);
  out.result.solve_time = seconds_since(started);
  return out;
}

}  // namespace omnitraj
