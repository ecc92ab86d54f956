#pragma once

// Seeded floors for the shortest-path tests and benchmark, the layouts tests/python/floors.py
// builds for Python (not the same random streams): a maze, a warehouse of racks, corridors with
// doors. Each comes with a witness, a collision-free polyline from the start to the goal.

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace floors {

using Eigen::Vector2d;

/// A problem and a witness: a polyline from its start to its goal that keeps clear of every shape.
struct Floor {
  omnitraj::Problem problem;
  std::vector<Vector2d> witness;
};

/// splitmix64: the same stream on every platform (std's distributions are not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in {0, ..., n - 1}.
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

inline double polyline_length(const std::vector<Vector2d>& points) {
  double length = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
  return length;
}

/// From rest to rest along the polyline, stopping at each vertex, with |v| <= vmax, |a| <= amax [s]:
/// a feasible plan's duration.
inline double stop_and_go_time(const std::vector<Vector2d>& points, double vmax, double amax) {
  double t = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double l = (points[k] - points[k - 1]).norm();
    t += l >= vmax * vmax / amax ? l / vmax + vmax / amax : 2.0 * std::sqrt(l / amax);
  }
  return t;
}

inline void finish(Floor& f) {
  omnitraj::Problem& p = f.problem;
  p.start << f.witness.front(), 0.0, 0.0;
  p.goal << f.witness.back(), 0.0, 0.0;
  p.vmax = 1.0;
  p.amax = 1.0;
  // A robot's weights (README, "What the weights do"): speed and acceleration; a position weight
  // would pull the path back towards the start, through the walls.
  p.Q = Eigen::Matrix4d::Zero();
  p.Q(2, 2) = p.Q(3, 3) = 1.0;
  p.tf = 1.3 * stop_and_go_time(f.witness, p.vmax, p.amax);
}

/// A maze of nx x ny square cells [m] from (0, 0): a random spanning tree of the cells, a wall
/// (clearance 0.1 m) on every side it does not cross, the floor as bounds, robot radius 0.2 m;
/// from the first cell's centre to the last's, the witness through the cells' centres.
inline Floor maze(std::uint64_t seed, int nx = 6, int ny = 4, double cell = 2.0) {
  Random random(seed);
  // Kruskal on shuffled sides: a side joining two parts of the tree opens, the others are walls.
  std::vector<std::pair<int, int>> sides;  // (cell, its right or upper neighbour)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) sides.emplace_back(j * nx + i, j * nx + i + 1);
      if (j + 1 < ny) sides.emplace_back(j * nx + i, (j + 1) * nx + i);
    }
  for (std::size_t k = sides.size(); k > 1; --k) std::swap(sides[k - 1], sides[random.below(static_cast<int>(k))]);
  std::vector<int> part(nx * ny);
  std::iota(part.begin(), part.end(), 0);
  const auto root = [&](int c) {
    while (part[c] != c) c = part[c] = part[part[c]];
    return c;
  };
  std::vector<std::vector<int>> open(nx * ny);
  Floor f;
  f.problem.robot_radius = 0.2;
  f.problem.bounds = Eigen::Vector4d(0.0, 0.0, nx * cell, ny * cell);
  for (const auto& [a, b] : sides) {
    if (root(a) != root(b)) {
      part[root(a)] = root(b);
      open[a].push_back(b);
      open[b].push_back(a);
      continue;
    }
    const double x = (b % nx) * cell, y = (b / nx) * cell;  // the lower left corner of b
    if (b == a + 1) f.problem.walls.push_back({x, y, x, y + cell, 0.1});
    else f.problem.walls.push_back({x, y, x + cell, y, 0.1});
  }
  // The tree's way from the first cell to the last.
  std::vector<int> parent(nx * ny, -1), queue{0};
  parent[0] = 0;
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (int n : open[queue[k]])
      if (parent[n] < 0) parent[n] = queue[k], queue.push_back(n);
  for (int c = nx * ny - 1;; c = parent[c]) {
    f.witness.emplace_back((c % nx + 0.5) * cell, (c / nx + 0.5) * cell);
    if (c == 0) break;
  }
  std::reverse(f.witness.begin(), f.witness.end());
  finish(f);
  return f;
}

/// A warehouse: `racks` racks side by side (each four walls, clearance 0.05 m, 1 m deep, 6-10 m
/// long), aisles 2-3 m wide between them and along the floor's sides, cross aisles of 3 m at both
/// ends, the floor as bounds, robot radius 0.3 m; start and goal in two different aisles, the
/// witness along the aisles' centres and one cross aisle's.
inline Floor warehouse(std::uint64_t seed, int racks = 5) {
  Random random(seed);
  constexpr double depth = 1.0, cross = 3.0, clearance = 0.05;
  Floor f;
  f.problem.robot_radius = 0.3;
  std::vector<double> aisle;  // each aisle's centre x
  double x = 0.0, length = 0.0;
  std::vector<std::pair<double, double>> rack;  // (left x, length)
  for (int k = 0; k <= racks; ++k) {
    const double width = random.uniform(2.0, 3.0);
    aisle.push_back(x + 0.5 * width);
    x += width;
    if (k == racks) break;
    rack.emplace_back(x, random.uniform(6.0, 10.0));
    length = std::max(length, rack.back().second);
    x += depth;
  }
  for (const auto& [left, l] : rack) {
    const double y0 = cross + 0.5 * (length - l), y1 = y0 + l, right = left + depth;
    for (const omnitraj::Wall& w : {omnitraj::Wall{left, y0, right, y0, clearance}, omnitraj::Wall{right, y0, right, y1, clearance},
                                    omnitraj::Wall{right, y1, left, y1, clearance}, omnitraj::Wall{left, y1, left, y0, clearance}})
      f.problem.walls.push_back(w);
  }
  f.problem.bounds = Eigen::Vector4d(0.0, 0.0, x, length + 2.0 * cross);
  const int from = random.below(racks + 1), to = (from + 1 + random.below(racks)) % (racks + 1);
  const double y_cross = random.below(2) == 0 ? 0.5 * cross : length + 1.5 * cross;
  f.witness = {{aisle[from], random.uniform(cross, cross + length)}, {aisle[from], y_cross}, {aisle[to], y_cross},
               {aisle[to], random.uniform(cross, cross + length)}};
  finish(f);
  return f;
}

/// Corridors with doors: a floor 3 m per room wide, 6 m deep, cut by `doors` partitions, each with
/// a door 1.2 m wide at a random height (two walls, clearance 0.05 m), robot radius 0.25 m; from the
/// first room to the last, the witness straight through each door.
inline Floor corridors(std::uint64_t seed, int doors = 4) {
  Random random(seed);
  constexpr double room = 3.0, height = 6.0, door = 1.2, clearance = 0.05, pass = 0.5;
  Floor f;
  f.problem.robot_radius = 0.25;
  f.problem.bounds = Eigen::Vector4d(0.0, 0.0, room * (doors + 1), height);
  f.witness.emplace_back(0.5 * room, random.uniform(1.0, height - 1.0));
  for (int k = 1; k <= doors; ++k) {
    const double x = k * room, y = random.uniform(1.0, height - 1.0);
    f.problem.walls.push_back({x, 0.0, x, y - 0.5 * door, clearance});
    f.problem.walls.push_back({x, y + 0.5 * door, x, height, clearance});
    f.witness.emplace_back(x - pass, y);
    f.witness.emplace_back(x + pass, y);
  }
  f.witness.emplace_back((doors + 0.5) * room, random.uniform(1.0, height - 1.0));
  finish(f);
  return f;
}

}  // namespace floors
