// Times the exact shortest path (plan/shortest_path.hpp) on the seeded floors of tests/cpp/floors.hpp,
// beside the grid search the solver's starting points use (solver/roadmap.hpp, one way), in one
// process. Per floor kind over `seeds` floors, each timed as the median of `runs` calls: the median
// and the 95th percentile of those [ms], the graph's size, and the grid way's length over the exact one.
// Usage: bench_shortest_path [seeds = 20] [runs = 21]
#include "floors.hpp"

#include "plan/shortest_path.hpp"
#include "plan/roadmap.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

double median_ms(const std::function<void()>& call, int runs) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    call();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + runs / 2, times.end());
  return times[runs / 2];
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * (values.size() - 1) + 0.5)];
}

// Clutter as in bench_clutter.py: `count` static circles of radius 2-8 cm in the unit square,
// from (0, 0) to (1, 1), each at least 1 cm clear of both ends.
floors::Floor clutter(std::uint64_t seed, int count) {
  floors::Random random(seed);
  floors::Floor f;
  f.problem.goal << 1.0, 1.0, 0.0, 0.0;
  while (static_cast<int>(f.problem.obstacles.size()) < count) {
    const Eigen::Vector2d c(random.uniform(-0.15, 1.15), random.uniform(-0.15, 1.15));
    const double r = random.uniform(0.02, 0.08);
    if (c.norm() > r + 0.01 && (c - Eigen::Vector2d(1.0, 1.0)).norm() > r + 0.01) f.problem.obstacles.push_back({c(0), c(1), r});
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20, runs = argc > 2 ? std::atoi(argv[2]) : 21;
  struct Kind {
    const char* name;
    std::function<floors::Floor(std::uint64_t)> make;
  };
  const Kind kinds[] = {
      {"maze 12 x 8 m, 2 m cells", [](std::uint64_t s) { return floors::maze(s); }},
      {"maze 12 x 8 m, 1 m cells", [](std::uint64_t s) { return floors::maze(s, 12, 8, 1.0); }},
      {"maze 24 x 16 m, 2 m cells", [](std::uint64_t s) { return floors::maze(s, 12, 8, 2.0); }},
      {"warehouse, 5 racks", [](std::uint64_t s) { return floors::warehouse(s); }},
      {"warehouse, 10 racks", [](std::uint64_t s) { return floors::warehouse(s, 10); }},
      {"corridors, 4 doors", [](std::uint64_t s) { return floors::corridors(s); }},
      {"clutter, 32 circles", [](std::uint64_t s) { return clutter(s, 32); }},
      {"clutter, 64 circles", [](std::uint64_t s) { return clutter(s, 64); }},
      {"clutter, 128 circles", [](std::uint64_t s) { return clutter(s, 128); }},
      {"clutter, 256 circles", [](std::uint64_t s) { return clutter(s, 256); }},
  };
  std::printf("| floors (%d each, median of %d calls) | shapes | graph nodes | graph edges | exact median [ms] | exact p95 [ms] "
              "| grid median [ms] | grid way / exact length |\n|---|---|---|---|---|---|---|---|\n",
              seeds, runs);
  for (const Kind& kind : kinds) {
    std::vector<double> exact, grid, ratio, walls, nodes, edges;
    for (int seed = 0; seed < seeds; ++seed) {
      const omnitraj::Problem p = kind.make(seed).problem;
      omnitraj::detail::ShortestPath path;
      exact.push_back(median_ms([&] { path = omnitraj::detail::shortest_path(p); }, runs));
      std::vector<std::vector<Eigen::Vector2d>> ways;
      grid.push_back(median_ms([&] { ways = omnitraj::detail::roadmap_ways(p, 1); }, runs));
      if (!path.found) std::printf("seed %d: no path\n", seed);
      if (!ways.empty() && path.found) ratio.push_back(floors::polyline_length(ways[0]) / path.length);
      walls.push_back(static_cast<double>(p.walls.size() + p.obstacles.size()));
      nodes.push_back(path.graph_nodes);
      edges.push_back(path.graph_edges);
    }
    std::printf("| %s | %.0f | %.0f | %.0f | %.2f | %.2f | %.2f | %.3f |\n", kind.name, quantile(walls, 0.5), quantile(nodes, 0.5),
                quantile(edges, 0.5), quantile(exact, 0.5), quantile(exact, 0.95), quantile(grid, 0.5),
                ratio.empty() ? 0.0 : quantile(ratio, 0.5));
  }
  return 0;
}
