#pragma once

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace omnitraj::detail {

/// A square grid over a rectangle of the plane, for the searches that find starting ways before
/// the NLP (roadmap.hpp, space_time.hpp): cell (i, j) is centred at origin + h (i + 1/2, j + 1/2),
/// and clearance holds, per cell, its centre's distance [m] to the nearest shape (negative inside),
/// capped at `cap`.
struct Grid {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double h = 1.0;
  int nx = 0, ny = 0;
  double cap = 0.0;
  std::vector<double> clearance;

  int cells() const { return nx * ny; }
  int index(int i, int j) const { return j * nx + i; }
  Eigen::Vector2d centre(int k) const { return origin + h * Eigen::Vector2d(k % nx + 0.5, k / nx + 0.5); }
  int cell_of(const Eigen::Vector2d& p) const {
    const int i = std::clamp(static_cast<int>(std::floor((p(0) - origin(0)) / h)), 0, nx - 1);
    const int j = std::clamp(static_cast<int>(std::floor((p(1) - origin(1)) / h)), 0, ny - 1);
    return index(i, j);
  }
  /// Lowers the clearance in `field` (one value per cell) of the cells within cap of the box
  /// [lo, hi] to distance(centre) [m].
  template <class Distance>
  void mark(std::vector<double>& field, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Distance& distance) const {
    const int i0 = std::max(0, static_cast<int>(std::floor((lo(0) - cap - origin(0)) / h)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::ceil((hi(0) + cap - origin(0)) / h)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo(1) - cap - origin(1)) / h)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((hi(1) + cap - origin(1)) / h)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        double& c = field[index(i, j)];
        c = std::min(c, distance(centre(index(i, j))));
      }
  }
};

/// The grid of at most max_cells a side over the start, the goal and the static shapes, the box
/// padded by `pad` times its diagonal and cut to the bounds, with the clearance of the static
/// obstacles, walls and bounds (the robot's radius included) capped at cap_cells cells. Moving
/// obstacles are left out: the NLP, or a search over time, keeps them.
Grid static_grid(const Problem& problem, int max_cells, double pad, double cap_cells);

}  // namespace omnitraj::detail
