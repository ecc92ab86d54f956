// Crosses a field among obstacles that move at constant velocity, one of them growing: each kept
// for every t, exactly (the clearance to a moving circle is a polynomial in t), then checked by
// sampling the motion of both every millisecond.
#include <omnitraj/omnitraj.hpp>

#include <algorithm>
#include <cstdio>

int main() {
  omnitraj::Problem p;
  p.goal << 6.0, 0.0, 0.0, 0.0;
  p.tf = 6.0;
  p.degree = 8;
  p.vmax = 2.0;
  p.amax = 2.0;
  p.robot_radius = 0.1;
  p.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  p.obstacles = {{3.0, -3.0, 0.3, 0.0, 1.0}, {2.0, 2.0, 0.25, 0.2, -0.6}, {5.5, 1.0, 0.2, -0.3, 0.0}};
  p.obstacles[2].growth = 0.05;  // an uncertain prediction: 5 cm/s wider
  const omnitraj::Result r = omnitraj::solve(p);
  std::printf("%s, J = %.4f, %d iterations, %.1f ms\n", omnitraj::to_string(r.status).c_str(), r.cost, r.iterations,
              1e3 * r.solve_time);
  for (const omnitraj::ConstraintMargin& c : r.certificate.constraints)
    std::printf("  %-12s relative margin %10.3e at t = %.3f s\n", c.name.c_str(), c.relative_margin(), c.time);
  double worst = 1e300;
  for (int i = 0; i <= 6000; ++i) {
    const double t = p.tf * i / 6000.0;
    for (const omnitraj::Obstacle& o : p.obstacles)
      worst = std::min(worst, (r.trajectory.position(t) - o.centre(t)).norm() - (o.radius + o.growth * t + p.robot_radius));
  }
  std::printf("sampled every ms: the least clearance to a moving obstacle is %.3e m\n", worst);
  return r.success() && worst >= -1e-9 ? 0 : 1;
}
