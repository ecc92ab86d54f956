#include "space_time.hpp"

#include "grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitraj::detail {
namespace {

// Cells a side and time steps: 48^2 cells in 32 steps of at most 4 cells keep a search within a
// few milliseconds, fine enough for the doors and the moving circles of a room a few metres wide.
constexpr int max_cells = 48, steps = 32, max_reach = 4;
// The box round the start, the goal and the static shapes, padded by this part of its diagonal:
// a way round a moving obstacle may swing wide of the chord.
constexpr double pad = 0.3;
// Within `band` cells of a shape a step costs up to near_weight cells more; within `tube` cells of
// an earlier way at the same time, used_weight cells more.
constexpr double band = 3.0, near_weight = 2.0, tube = 3.0, used_weight = 6.0;

}  // namespace

std::vector<std::vector<Anchor>> space_time_ways(const Problem& problem, int count) {
  const Grid g = static_grid(problem, max_cells, pad, band);
  const int cells = g.cells();
  const double dt = problem.tf / steps;
  const Eigen::Vector2d start = problem.start.head<2>(), goal = problem.goal.head<2>();
  const double chord = (goal - start).norm();
  // The longest step: vmax dt, or without a limit three times the mean speed's.
  const double longest = problem.vmax < no_limit ? problem.vmax * dt : 3.0 * std::max(chord, g.h) / steps;
  const int reach = std::clamp(static_cast<int>(std::floor(longest / g.h)), 1, max_reach);
  // An even walk along the chord costs its length: its steps' squares over the mean step.
  const double mean_step = std::max(chord / steps, 0.5 * g.h);

  // Per time level, the clearance of every cell: the static shapes', then each moving obstacle
  // where it is at that time, grown by how far it moves in half a step.
  std::vector<std::vector<double>> clear(steps + 1, g.clearance);
  for (int k = 0; k <= steps; ++k)
    for (const Obstacle& o : problem.obstacles) {
      if (!o.moves()) continue;
      const double t = k * dt;
      const Eigen::Vector2d c = o.centre(t);
      const double drift = 0.5 * (o.centre(std::min(problem.tf, t + dt)) - c).norm();
      const double r = o.radius_at(t) + problem.robot_radius + drift;
      const Eigen::Vector2d extent(r, r);
      g.mark(clear[k], c - extent, c + extent, [&](const Eigen::Vector2d& q) { return (q - c).norm() - r; });
    }
  const int from = g.cell_of(start);
  clear[0][from] = std::max(clear[0][from], 0.0);
  if (!problem.free_goal_position) clear[steps][g.cell_of(goal)] = std::max(clear[steps][g.cell_of(goal)], 0.0);

  std::vector<std::pair<int, int>> moves;  // (di, dj) within reach
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di)
      if (di * di + dj * dj <= reach * reach) moves.emplace_back(di, dj);

  constexpr double unreached = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> extra(steps + 1, std::vector<double>(cells, 0.0));
  std::vector<double> cost(cells), next(cells);
  std::vector<std::vector<int>> parent(steps + 1, std::vector<int>(cells, -1));
  std::vector<std::vector<Anchor>> ways;
  for (int w = 0; w < count; ++w) {
    // Dynamic programming over the time levels: the cheapest walk to every cell at each level.
    std::fill(cost.begin(), cost.end(), unreached);
    cost[from] = 0.0;
    for (int k = 0; k < steps; ++k) {
      std::fill(next.begin(), next.end(), unreached);
      const std::vector<double>& free = clear[k + 1];
      for (int c = 0; c < cells; ++c) {
        if (cost[c] == unreached) continue;
        const int i = c % g.nx, j = c / g.nx;
        for (const auto& [di, dj] : moves) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
          const int n = g.index(ni, nj);
          if (free[n] < 0.0) continue;
          const double length = g.h * std::sqrt(static_cast<double>(di * di + dj * dj));
          const double near = near_weight * g.h * std::max(0.0, 1.0 - free[n] / g.cap);
          const double step = cost[c] + length * length / mean_step + near + extra[k + 1][n];
          if (step < next[n]) {
            next[n] = step;
            parent[k + 1][n] = c;
          }
        }
      }
      std::swap(cost, next);
    }
    // The walk ends at the goal, or with a free goal position wherever it costs least.
    const int to = problem.free_goal_position ? static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin())
                                              : g.cell_of(goal);
    if (cost[to] == unreached) break;
    std::vector<int> walk(steps + 1);
    walk[steps] = to;
    for (int k = steps; k > 0; --k) walk[k - 1] = parent[k][walk[k]];
    std::vector<Anchor> way;
    for (int k = 1; k < steps; ++k) way.emplace_back(static_cast<double>(k) / steps, g.centre(walk[k]));
    ways.push_back(std::move(way));
    // The walk's tube: the cells near it at each time level cost more for the next walks.
    const int r = static_cast<int>(tube);
    for (int k = 1; k < steps; ++k)
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di) {
          const int i = walk[k] % g.nx + di, j = walk[k] / g.nx + dj;
          if (i >= 0 && j >= 0 && i < g.nx && j < g.ny) extra[k][g.index(i, j)] = used_weight * g.h;
        }
  }
  return ways;
}

}  // namespace omnitraj::detail
