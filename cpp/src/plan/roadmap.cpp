#include "roadmap.hpp"

#include "grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace omnitraj::detail {
namespace {

// Cells per side of the grid at most: A* over 160^2 cells takes a few milliseconds.
constexpr int max_cells = 160;
// Within `band` cells of a shape a step costs up to (1 + near_weight) times its length, so that a
// way keeps to the middle of a passage where it can; a way used before costs `used_weight` times
// more within its corridor, which sends the next one round another way.
constexpr double band = 4.0, near_weight = 2.0, used_weight = 20.0;
// The straight-line distance to the goal counted this many times in A*'s estimate: a way at most
// that much longer than the cheapest, found with a fraction of the cells expanded (a starting
// point needs a passage, not the shortest one).
constexpr double greed = 2.0;

// A* from start to goal over the free cells (8 neighbours), each step's length weighted by
// nearness and by `extra` (the corridors of earlier ways), toward each cell's estimate `remaining`
// (greed times its straight-line distance to the goal); the cells of the way, goal first.
std::vector<int> shortest(const Grid& g, int from, int to, const std::vector<double>& remaining,
                          const std::vector<double>& extra) {
  const int cells = g.cells();
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<int> parent(cells, -1);
  std::vector<char> closed(cells, 0);  // expanded once: the estimate is inflated, not consistent
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<double> weight(cells);
  for (int k = 0; k < cells; ++k) weight[k] = 1.0 + near_weight * std::max(0.0, 1.0 - g.clearance[k] / (band * g.h)) + extra[k];
  const double diagonal = g.h * std::sqrt(2.0);
  cost[from] = 0.0;
  open.emplace(remaining[from], from);
  while (!open.empty()) {
    const int k = open.top().second;
    open.pop();
    if (k == to) break;
    if (closed[k]) continue;
    closed[k] = 1;
    const int i = k % g.nx, j = k / g.nx;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
        const int n = g.index(ni, nj);
        if (closed[n] || (g.clearance[n] < 0.0 && n != to)) continue;
        const double step = (di != 0 && dj != 0 ? diagonal : g.h) * 0.5 * (weight[k] + weight[n]);
        if (cost[k] + step < cost[n]) {
          cost[n] = cost[k] + step;
          parent[n] = k;
          open.emplace(cost[n] + remaining[n], n);
        }
      }
  }
  std::vector<int> way;
  if (parent[to] < 0 && to != from) return way;
  for (int k = to; k >= 0; k = parent[k]) way.push_back(k);
  return way;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> roadmap_ways(const Problem& problem, int count) {
  if (problem.free_goal_position) return {};  // no goal to find a way to
  Grid g = static_grid(problem, max_cells, 0.1, band);
  const Eigen::Vector2d start = problem.start.head<2>(), goal = problem.goal.head<2>();
  const int from = g.cell_of(start), to = g.cell_of(goal);
  // The robot starts and ends where it is, whatever the grid's rounding says of those cells.
  g.clearance[from] = std::max(g.clearance[from], 0.0);
  g.clearance[to] = std::max(g.clearance[to], 0.0);
  std::vector<double> remaining(g.clearance.size()), extra(g.clearance.size(), 0.0);
  for (int k = 0; k < g.cells(); ++k) remaining[k] = greed * (g.centre(k) - g.centre(to)).norm();
  std::vector<std::vector<Eigen::Vector2d>> ways;
  for (int w = 0; w < count; ++w) {
    const std::vector<int> cells = shortest(g, from, to, remaining, extra);
    if (cells.empty()) break;
    std::vector<Eigen::Vector2d> way{start};
    for (auto k = cells.rbegin() + 1; k + 1 < cells.rend(); ++k) way.push_back(g.centre(*k));
    way.push_back(goal);
    ways.push_back(std::move(way));
    // The corridor of this way: its cells and their neighbours out to the band.
    const int reach = static_cast<int>(band);
    for (int k : cells)
      for (int dj = -reach; dj <= reach; ++dj)
        for (int di = -reach; di <= reach; ++di) {
          const int i = k % g.nx + di, j = k / g.nx + dj;
          if (i >= 0 && j >= 0 && i < g.nx && j < g.ny) extra[g.index(i, j)] = used_weight;
        }
    extra[from] = extra[to] = 0.0;
  }
  return ways;
}

Eigen::VectorXd along_way(const ReducedNlp& nlp, const std::vector<Eigen::Vector2d>& way) {
  const Problem& p = nlp.problem();
  // The unconstrained optimum's progress along the chord, made monotone: the clock of the way.
  const Trajectory free = nlp.trajectory(nlp.unconstrained_optimum());
  const Eigen::Vector2d start = p.start.head<2>(), chord = p.goal.head<2>() - start;
  constexpr int samples = 200;
  std::vector<double> progress(samples + 1, 0.0);
  for (int i = 1; i <= samples; ++i) {
    const double s = chord.squaredNorm() > 0.0 ? (free.position(p.tf * i / samples) - start).dot(chord) / chord.squaredNorm()
                                               : static_cast<double>(i) / samples;
    progress[i] = std::max(progress[i - 1], s);
  }
  const double last = progress.back() > 0.0 ? progress.back() : 1.0;
  // Points every few percent of the way's length, each at the time of the same progress.
  std::vector<double> length(way.size(), 0.0);
  for (std::size_t i = 1; i < way.size(); ++i) length[i] = length[i - 1] + (way[i] - way[i - 1]).norm();
  std::vector<Anchor> anchors;
  const int points = std::max(8, 4 * (p.degree - 3));
  for (int k = 1; k < points && length.back() > 0.0; ++k) {
    const double sigma = static_cast<double>(k) / points, at = sigma * length.back();
    const std::size_t i = std::upper_bound(length.begin(), length.end(), at) - length.begin();
    const std::size_t a = std::min(i, way.size() - 1) - 1;
    const double piece = length[a + 1] - length[a], f = piece > 0.0 ? (at - length[a]) / piece : 0.0;
    const Eigen::Vector2d point = way[a] + f * (way[a + 1] - way[a]);
    const std::size_t t = std::lower_bound(progress.begin(), progress.end(), sigma * last) - progress.begin();
    anchors.emplace_back(static_cast<double>(std::min<std::size_t>(t, samples)) / samples, point);
  }
  return nlp.through_points(anchors);
}

}  // namespace omnitraj::detail
