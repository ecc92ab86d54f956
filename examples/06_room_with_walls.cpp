// Leaves a room through its door: the room a polygon of walls, furniture as circles, the field's
// bounds around it, the robot's radius growing every shape. The distance to a wall's segment is a
// piecewise polynomial in t, so the certificate's worst margin for each wall is exact.
#include <omnitraj/omnitraj.hpp>

#include <cmath>
#include <cstdio>

int main() {
  omnitraj::Problem p;
  p.start << 1.0, 1.0, 0.0, 0.0;
  p.goal << 7.0, 2.0, 0.0, 0.0;
  p.tf = 9.0;
  p.degree = 12;
  p.vmax = 1.2;
  p.amax = 1.0;
  p.robot_radius = 0.2;
  p.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  // A 5 m x 4 m room, its door 1 m wide in the right-hand wall, and a partition.
  p.walls = {{0, 0, 5, 0, 0.05}, {5, 0, 5, 1.5, 0.05}, {5, 2.5, 5, 4, 0.05}, {5, 4, 0, 4, 0.05}, {0, 4, 0, 0, 0.05},
             {2.5, 0, 2.5, 2.2, 0.05}};
  p.obstacles = {{1.2, 2.8, 0.35}, {3.6, 1.0, 0.4}, {3.8, 3.1, 0.3}};
  p.bounds = Eigen::Vector4d(-0.5, -0.5, 8.0, 4.5);
  const omnitraj::Result r = omnitraj::solve(p);
  std::printf("%s, J = %.4f, %d iterations, %.1f ms\n", omnitraj::to_string(r.status).c_str(), r.cost, r.iterations,
              1e3 * r.solve_time);
  for (const omnitraj::ConstraintMargin& c : r.certificate.constraints)
    std::printf("  %-12s relative margin %10.3e at t = %.3f s\n", c.name.c_str(), c.relative_margin(), c.time);
  // Where the path crosses the door's line x = 5.
  double crossing = 0.0, best = 1e300;
  for (int i = 0; i <= 9000; ++i) {
    const double t = p.tf * i / 9000.0, gap = std::abs(r.trajectory.position(t)(0) - 5.0);
    if (gap < best) best = gap, crossing = t;
  }
  const double y = r.trajectory.position(crossing)(1);
  std::printf("through the door at t = %.2f s, y = %.3f m (the door spans 1.5-2.5 m)\n", crossing, y);
  return r.success() && y > 1.5 && y < 2.5 ? 0 : 1;
}
