#include "local_solve.hpp"

#include "local_engine.hpp"
#include "starting_points.hpp"

namespace omnitraj::detail {
namespace {

// In clutter only the obstacles near the path are in the NLP (the exchange of an active-set
// method): those within exchange_reach of the start, then after each solve those the certificate
// of the whole problem finds within exchange_reach / 2 of the new path (every violated one among
// them), the solve resumed from where it ended, until none is added. The result is certified
// against every obstacle, so solved keeps its meaning.
LocalSolve solve_exchanging(const Options& options, const ReducedNlp& nlp, const Eigen::VectorXd& z0, Deadline deadline) {
  const Problem& problem = nlp.problem();
  double largest = 0.0;
  for (const Obstacle& o : problem.obstacles) largest = std::max(largest, o.radius + o.growth * problem.tf);
  const double reach = exchange_reach * (largest + problem.robot_radius);
  std::vector<char> kept(problem.obstacles.size(), 0);
  LocalSolve s;
  s.z = z0;
  int iterations = 0;
  for (int round = 0;; ++round) {
    bool added = false;
    std::vector<Closest> near;  // every wall, and the obstacles kept so far
    for (const Closest& c : closest_approaches(nlp.trajectory(s.z), problem)) {
      const bool obstacle = c.kind == ConstraintKind::obstacle;
      if (obstacle && !kept[c.index] && c.distance - c.radius < (round ? 0.5 : 1.0) * reach) {
        kept[c.index] = 1;
        added = true;
      }
      if (!obstacle || kept[c.index]) near.push_back(c);
    }
    if (round > 0 && !added) break;
    ReducedNlp sub(with_items(problem, near), options.minima_per_constraint);
    s = minimize(options, sub, s.z, Eigen::VectorXd(), deadline);
    iterations += s.result.iterations;
    // Converged on its part of the field: judged against the whole, and resumed if it falls short.
    const bool converged = s.result.status == Status::solved || s.result.status == Status::uncertified;
    s.result.certificate = certify(problem, s.result.trajectory);
    if (converged) s.result.status = s.result.certificate.feasible() ? Status::solved : Status::uncertified;
    if (!converged || s.result.status == Status::solved || std::chrono::steady_clock::now() >= deadline) break;
  }
  s.result.iterations = iterations;
  s.multipliers.resize(0);  // of the last subproblem's slots, not of nlp's
  return s;
}

}  // namespace

bool better(const Result& a, const Result& b) {
  if (a.success() != b.success()) return a.success();
  if (a.success()) return a.cost < b.cost;
  const auto worst = [](const Result& r) { return r.certificate.worst() ? r.certificate.worst()->relative_margin() : 0.0; };
  return worst(a) > worst(b);
}

Deadline deadline_after(double max_time, Deadline start) {
  if (!(max_time < 1e9)) return Deadline::max();  // beyond 30 years is no limit
  return start + std::chrono::duration_cast<Deadline::duration>(std::chrono::duration<double>(max_time));
}

LocalSolve solve_local(const Options& options, ReducedNlp& nlp, std::vector<Eigen::VectorXd> starts, Deadline deadline) {
  StartingPoints list(std::move(starts));
  return solve_local(options, nlp, list, deadline);
}

LocalSolve solve_local(const Options& options, ReducedNlp& nlp, StartingPoints& starts, Deadline deadline) {
  const Problem& problem = nlp.problem();
  const bool exchanging = static_cast<int>(problem.obstacles.size()) >= exchange_from;
  // In clutter a good start converges in some ten iterations and a poor one wanders for hundreds:
  // every start gets a short run first, and the best of them the rest of the iterations.
  const bool racing = is_clutter(problem) && starts.size() > 1;
  Options first = options;
  if (racing) first.max_iterations = std::min(options.max_iterations, race_iterations);
  const auto attempt = [&](const Options& o, const Eigen::VectorXd& z0) {
    return exchanging ? solve_exchanging(o, nlp, z0, deadline) : minimize(o, nlp, z0, Eigen::VectorXd(), deadline);
  };
  LocalSolve best;
  int iterations = 0;
  // The rest of the starts are made only where the first does not solve.
  for (std::size_t i = 0; !starts.empty() && (i == 0 || i < starts.size()); ++i) {
    if (i > 0 && std::chrono::steady_clock::now() >= deadline) break;
    LocalSolve tried = attempt(first, starts[i]);
    iterations += tried.result.iterations;
    if (i == 0 || better(tried.result, best.result)) best = std::move(tried);
    if (best.result.success()) break;
  }
  if (racing && !best.result.success() && best.result.status == Status::max_iterations &&
      std::chrono::steady_clock::now() < deadline) {
    LocalSolve resumed = attempt(options, best.z);
    iterations += resumed.result.iterations;
    best = std::move(resumed);
  }
  best.result.iterations = iterations;
  return best;
}

}  // namespace omnitraj::detail
