#include "grid.hpp"

namespace omnitraj::detail {

Grid static_grid(const Problem& p, int max_cells, double pad, double cap_cells) {
  const Eigen::Vector2d start = p.start.head<2>(), goal = p.goal.head<2>();
  Eigen::Vector2d lo = start.cwiseMin(goal), hi = start.cwiseMax(goal);
  for (const Obstacle& o : p.obstacles) {
    if (o.moves()) continue;
    lo = lo.cwiseMin(Eigen::Vector2d(o.x - o.radius, o.y - o.radius));
    hi = hi.cwiseMax(Eigen::Vector2d(o.x + o.radius, o.y + o.radius));
  }
  for (const Wall& w : p.walls) {
    lo = lo.cwiseMin(Eigen::Vector2d(std::min(w.x1, w.x2), std::min(w.y1, w.y2)));
    hi = hi.cwiseMax(Eigen::Vector2d(std::max(w.x1, w.x2), std::max(w.y1, w.y2)));
  }
  const double margin = pad * (hi - lo).norm() + 1e-9;
  lo.array() -= margin;
  hi.array() += margin;
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    lo = lo.cwiseMax(Eigen::Vector2d(b(0), b(1)));
    hi = hi.cwiseMin(Eigen::Vector2d(b(2), b(3)));
  }
  Grid g;
  g.origin = lo;
  g.h = std::max(hi(0) - lo(0), hi(1) - lo(1)) / max_cells;
  g.nx = std::max(1, static_cast<int>(std::ceil((hi(0) - lo(0)) / g.h)));
  g.ny = std::max(1, static_cast<int>(std::ceil((hi(1) - lo(1)) / g.h)));
  g.cap = cap_cells * g.h;
  g.clearance.assign(static_cast<std::size_t>(g.cells()), g.cap);
  const double r0 = p.robot_radius;
  for (const Obstacle& o : p.obstacles) {
    if (o.moves()) continue;
    const Eigen::Vector2d c(o.x, o.y), extent(o.radius, o.radius);
    g.mark(g.clearance, c - extent, c + extent, [&](const Eigen::Vector2d& q) { return (q - c).norm() - o.radius - r0; });
  }
  for (const Wall& w : p.walls) {
    const Eigen::Vector2d a(w.x1, w.y1), b(w.x2, w.y2), extent(w.clearance, w.clearance);
    g.mark(g.clearance, a.cwiseMin(b) - extent, a.cwiseMax(b) + extent,
           [&](const Eigen::Vector2d& q) { return (q - w.nearest(q)).norm() - w.clearance - r0; });
  }
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    for (int k = 0; k < g.cells(); ++k) {
      const Eigen::Vector2d q = g.centre(k);
      const double inside = std::min({q(0) - b(0), b(2) - q(0), q(1) - b(1), b(3) - q(1)}) - r0;
      g.clearance[k] = std::min(g.clearance[k], inside);
    }
  }
  return g;
}

}  // namespace omnitraj::detail
