#include "local_solve.hpp"

#include "distance_bound.hpp"
#include "local_engine.hpp"
#include "starting_points.hpp"

#include "trajectory/certify_knowing.hpp"

#include <cmath>

namespace omnitraj::detail {
namespace {

// Whether a bound places the path beyond `reach` [m] of obstacle i (its radius and the robot's
// included): stays_farther, for a static one.
bool cleared(const Problem& problem, const Trajectory& path, std::size_t i, double reach) {
  const Obstacle& o = problem.obstacles[i];
  const Eigen::Vector2d centre(o.x, o.y);
  return !o.moves() && stays_farther(path.x_chebyshev(0), path.y_chebyshev(0), path.x_chebyshev(1), path.y_chebyshev(1), centre,
                                     centre, o.radius + problem.robot_radius + reach, 16, max_halvings);
}

// Per obstacle, whether the path comes within `reach` [m] of it: 0 farther, else close or
// violated, by its exact minimum where cleared() does not decide. The exact minima known of the
// path, of constraint_specs' order: those given and those found here (NaN where none was needed).
struct Nearness {
  static constexpr char close = 1, violated = 2;
  std::vector<char> verdict;
  std::vector<KnownMinimum> minima;
};

Nearness near_obstacles(const Problem& problem, const std::vector<ConstraintSpec>& specs, const Trajectory& path, double reach,
                        std::vector<KnownMinimum> known) {
  known.resize(specs.size());
  Nearness out{std::vector<char>(problem.obstacles.size(), 0), std::move(known)};
  for (std::size_t i = 0; i < out.verdict.size(); ++i) {
    if (cleared(problem, path, i, reach)) continue;
    KnownMinimum& m = out.minima[i];  // constraint_specs lists the obstacles first
    if (std::isnan(m.margin)) {
      const Extremum e = constraint_minimum(specs[i], path);
      m = {e.value, e.tau * path.duration()};
    }
    const Closest c = approach(problem, ConstraintKind::obstacle, static_cast<int>(i), m.time / path.duration(), path.position(m.time));
    if (c.distance - c.radius < reach) out.verdict[i] = c.distance < c.radius ? Nearness::violated : Nearness::close;
  }
  return out;
}

// The exact minima a subproblem's certificate holds (with_obstacles(problem, kept), of the same
// path), in the problem's constraint_specs order: the kept obstacles' and every other item's, which
// the subproblem lists after its obstacles as the problem does. Empty where it certified nothing.
std::vector<KnownMinimum> minima_of(const Certificate& sub, const std::vector<char>& kept, std::size_t specs) {
  std::vector<KnownMinimum> out;
  std::vector<std::size_t> index;  // the problem's constraint of each of the subproblem's
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (kept[i]) index.push_back(i);
  if (sub.constraints.size() + kept.size() != specs + index.size()) return out;
  const std::size_t obstacles = index.size();
  for (std::size_t j = obstacles; j < sub.constraints.size(); ++j) index.push_back(j - obstacles + kept.size());
  out.resize(specs);
  for (std::size_t j = 0; j < sub.constraints.size(); ++j) out[index[j]] = {sub.constraints[j].margin, sub.constraints[j].time};
  return out;
}

// In clutter only the obstacles near the path are in the NLP (the exchange of an active-set
// method): those the bound does not place beyond exchange_reach of the start, then after each
// solve that leaves one of the others violated, those within exchange_reach / 2 of the new path,
// the solve resumed from where it ended, until none is violated. Each round judges the obstacles
// left out by bounds and their exact minima where the bounds do not clear them; the result is
// certified against every obstacle once, reusing the exact minima the last round found, so solved
// keeps its meaning.
LocalSolve solve_exchanging(const Options& options, const ReducedNlp& nlp, const Eigen::VectorXd& z0, Deadline deadline) {
  const Problem& problem = nlp.problem();
  double largest = 0.0;
  for (const Obstacle& o : problem.obstacles) largest = std::max(largest, o.radius_at(problem.tf));
  const double reach = exchange_reach * (largest + problem.robot_radius);
  const std::vector<ConstraintSpec> specs = constraint_specs(problem);
  LocalSolve s;
  s.z = z0;
  // The first part of the field: what the bound does not clear (within reach, or within a
  // little beyond it), which needs no exact minimum.
  const Trajectory first = nlp.trajectory(z0);
  std::vector<char> kept(problem.obstacles.size());
  for (std::size_t i = 0; i < kept.size(); ++i) kept[i] = !cleared(problem, first, i, reach);
  int iterations = 0;
  bool converged = false;
  Nearness near;  // of the last path: its exact minima are the certificate's
  for (;;) {
    ReducedNlp sub(with_obstacles(problem, kept), options.minima_per_constraint);
    s = minimize(options, sub, s.z, Eigen::VectorXd(), deadline);
    iterations += s.result.iterations;
    converged = s.result.status == Status::solved || s.result.status == Status::uncertified;
    near.minima = minima_of(s.result.certificate, kept, specs.size());
    if (!converged || std::chrono::steady_clock::now() >= deadline) break;
    // Converged on its part of the field: resumed where an obstacle left out is violated.
    near = near_obstacles(problem, specs, s.result.trajectory, 0.5 * reach, std::move(near.minima));
    bool violated_left_out = false;
    for (std::size_t i = 0; i < kept.size(); ++i) violated_left_out |= !kept[i] && near.verdict[i] == Nearness::violated;
    if (!violated_left_out) break;
    for (std::size_t i = 0; i < kept.size(); ++i) kept[i] |= near.verdict[i];
  }
  s.result.certificate = certify_knowing(problem, s.result.trajectory, near.minima);
  if (converged) s.result.status = s.result.certificate.feasible() ? Status::solved : Status::uncertified;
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

LocalSolve solve_local(const Options& options, ReducedNlp& nlp, std::vector<Eigen::VectorXd> starts, Start kind,
                       Deadline deadline) {
  std::vector<Start> kinds(starts.size(), kind);
  StartingPoints list(std::move(starts), std::move(kinds));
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
  std::size_t best_start = 0;
  int iterations = 0;
  // The rest of the starts are made only where the first does not solve.
  for (std::size_t i = 0; !starts.empty() && (i == 0 || i < starts.size()); ++i) {
    if (i > 0 && std::chrono::steady_clock::now() >= deadline) break;
    LocalSolve tried = attempt(first, starts[i]);
    iterations += tried.result.iterations;
    if (i == 0 || better(tried.result, best.result)) {
      best = std::move(tried);
      best_start = i;
    }
    if (best.result.success()) break;
  }
  if (racing && !best.result.success() && best.result.status == Status::max_iterations &&
      std::chrono::steady_clock::now() < deadline) {
    LocalSolve resumed = attempt(options, best.z);
    iterations += resumed.result.iterations;
    best = std::move(resumed);
  }
  best.result.iterations = iterations;
  if (!starts.empty()) best.result.start = starts.kind(best_start);
  return best;
}

}  // namespace omnitraj::detail
