#include "global_search.hpp"

#include "parallel.hpp"
#include "roadmap.hpp"
#include "starting_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace omnitraj::detail {
namespace {

// A node fixes the sides of the first sides.size() crossed obstacles; the cost of its solve, the
// local optimum of its subproblem (only those and the cleared obstacles), bounds its leaves' costs.
struct Node {
  std::vector<int> sides;
  LocalSolve solve;
};

Eigen::Vector2d left_normal(const Trajectory& path, double t, const Problem& problem) {
  Eigen::Vector2d v = path.velocity(t);
  if (v.norm() <= 1e-12 * (1.0 + problem_size(problem) / problem.tf)) v = problem.goal.head<2>() - problem.start.head<2>();
  if (v.norm() == 0.0) v = Eigen::Vector2d::UnitX();
  return Eigen::Vector2d(-v(1), v(0)).normalized();
}

bool same_optimum(const LocalOptimum& a, const LocalOptimum& b) {
  return a.sides == b.sides && std::abs(a.cost - b.cost) <= 1e-7 * std::max(1.0, std::abs(a.cost));
}

// A solved result among the distinct local optima met so far.
void record(std::vector<LocalOptimum>& optima, const Problem& problem, const Result& r) {
  if (!r.success()) return;
  LocalOptimum optimum{r.cost, r.trajectory, passing_sides(problem, r.trajectory)};
  if (std::none_of(optima.begin(), optima.end(), [&](const LocalOptimum& o) { return same_optimum(o, optimum); }))
    optima.push_back(std::move(optimum));
}

// The search's answer: its best solve, with every optimum met (cheapest first) and the iterations of all.
LocalSolve finished(LocalSolve best, std::vector<LocalOptimum> optima, int iterations) {
  std::sort(optima.begin(), optima.end(), [](const LocalOptimum& a, const LocalOptimum& b) { return a.cost < b.cost; });
  best.result.optima = std::move(optima);
  best.result.iterations = iterations;
  return best;
}

}  // namespace

std::vector<int> passing_sides(const Problem& problem, const Trajectory& trajectory) {
  std::vector<int> sides;
  for (const Closest& c : closest_approaches(trajectory, problem)) {
    const double t = c.tau * problem.tf;
    const Eigen::Vector2d v = trajectory.velocity(t);
    const Eigen::Vector2d to_centre = c.centre - trajectory.position(t);
    sides.push_back(v(0) * to_centre(1) - v(1) * to_centre(0) > 0.0 ? 1 : -1);
  }
  return sides;
}

namespace {

// The global search in clutter, where the side assignments are too many to enumerate: `first`
// (from starts that begin with the first ways of roadmap_ways), then local solves from the further
// ways in parallel, each given as long as that first solve took; the cheapest certified kept.
LocalSolve roadmap_search(ReducedNlp& nlp, const Options& options, LocalSolve first,
                          std::chrono::steady_clock::duration first_time, Deadline deadline) {
  const Problem& problem = nlp.problem();
  std::vector<LocalSolve> solved(1);
  solved[0] = std::move(first);
  const std::vector<std::vector<Eigen::Vector2d>> ways = roadmap_ways(problem, clutter_ways);
  const Deadline budget = std::min(deadline, std::chrono::steady_clock::now() + first_time);
  solved.resize(std::max<std::size_t>(1, ways.size()));
  parallel_for(solved.size() - 1, options.search_threads, [&](std::size_t i) {
    ReducedNlp own(problem, options.minima_per_constraint);  // an NLP per thread: evaluate() writes to it
    solved[i + 1] = solve_local(options, own, {along_way(own, ways[i + 1])}, Start::roadmap, budget);
  });
  std::vector<LocalOptimum> optima;
  std::size_t best = 0;
  int iterations = 0;
  for (std::size_t i = 0; i < solved.size(); ++i) {
    iterations += solved[i].result.iterations;
    record(optima, problem, solved[i].result);
    const Result& r = solved[i].result;
    if (r.success() && (!solved[best].result.success() || r.cost < solved[best].result.cost)) best = i;
  }
  return finished(std::move(solved[best]), std::move(optima), iterations);
}

}  // namespace

LocalSolve global_search(ReducedNlp& nlp, const Options& options, LocalSolve first,
                         std::chrono::steady_clock::duration first_time, Deadline deadline) {
  const Problem& problem = nlp.problem();
  if (is_clutter(problem)) return roadmap_search(nlp, options, std::move(first), first_time, deadline);
  const Trajectory path = nlp.trajectory(nlp.unconstrained_optimum());
  const std::vector<Closest> approaches = closest_approaches(path, problem);
  std::vector<int> crossed, cleared;
  for (std::size_t i = 0; i < approaches.size(); ++i)
    (approaches[i].distance < approaches[i].radius ? crossed : cleared).push_back(static_cast<int>(i));
  std::sort(crossed.begin(), crossed.end(), [&](int a, int b) { return approaches[a].tau < approaches[b].tau; });

  // The default local solve is one more candidate, so the search is never worse than solve().
  LocalSolve best = std::move(first);
  std::vector<LocalOptimum> optima;
  int iterations = best.result.iterations, solves = 1;
  record(optima, problem, best.result);
  double best_cost = best.result.success() ? best.result.cost : std::numeric_limits<double>::infinity();

  // The subproblem of a node: the cleared items (obstacles and walls) and the first j crossed ones,
  // solved from the cheapest path through a point beside each crossed item, on its assigned side.
  const auto solve_node = [&](const std::vector<int>& sides) -> std::optional<LocalSolve> {
    std::vector<Closest> items;
    for (int i : cleared) items.push_back(approaches[i]);
    std::vector<Anchor> anchors;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      const Closest& c = approaches[crossed[k]];
      items.push_back(c);
      anchors.emplace_back(c.tau, c.passing_point(left_normal(path, c.tau * problem.tf, problem), sides[k]));
    }
    ReducedNlp sub_nlp(with_items(problem, items), options.minima_per_constraint);
    LocalSolve s = solve_local(options, sub_nlp, {sub_nlp.through_points(anchors)}, Start::global_search, deadline);
    if (!s.result.success()) return std::nullopt;
    return s;
  };

  std::vector<Node> frontier;
  if (!crossed.empty()) {
    frontier.push_back(Node{{}, LocalSolve{}});
    frontier.front().solve.result.cost = -std::numeric_limits<double>::infinity();
  }
  const std::size_t batch = std::max<std::size_t>(1, (options.search_threads > 0 ? options.search_threads : static_cast<int>(hardware_threads()) + 1) / 2);
  while (!frontier.empty() && solves < max_global_solves && std::chrono::steady_clock::now() < deadline) {
    // Best-first: expand the nodes of lowest bound; drop those no leaf below can improve on.
    std::sort(frontier.begin(), frontier.end(), [](const Node& a, const Node& b) { return a.solve.result.cost > b.solve.result.cost; });
    std::vector<std::vector<int>> children;
    while (!frontier.empty() && children.size() < 2 * batch) {
      Node node = std::move(frontier.back());
      frontier.pop_back();
      if (node.solve.result.cost >= best_cost) continue;
      for (int side : {1, -1}) {
        children.push_back(node.sides);
        children.back().push_back(side);
      }
    }
    std::vector<std::optional<LocalSolve>> solved(children.size());
    parallel_for(children.size(), options.search_threads, [&](std::size_t i) { solved[i] = solve_node(children[i]); });
    solves += static_cast<int>(children.size());
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!solved[i]) continue;
      LocalSolve& s = *solved[i];
      iterations += s.result.iterations;
      if (children[i].size() == crossed.size()) {  // a leaf: every obstacle is in its subproblem
        // The subproblem lists the items in another order: certify against the problem's.
        s.result.certificate = certify(problem, s.result.trajectory);
        if (!s.result.certificate.feasible()) s.result.status = Status::uncertified;
        record(optima, problem, s.result);
        if (s.result.success() && s.result.cost < best_cost) {
          best_cost = s.result.cost;
          best = std::move(s);
        }
      } else if (s.result.cost < best_cost) {
        frontier.push_back(Node{std::move(children[i]), std::move(s)});
      }
    }
  }
  // Stopped by the deadline with nodes left: the best is only the best found so far.
  if (!frontier.empty() && std::chrono::steady_clock::now() >= deadline) best.result.status = Status::time_limit;
  return finished(std::move(best), std::move(optima), iterations);
}

}  // namespace omnitraj::detail
