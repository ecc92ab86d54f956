// Two robots: A plans first; B plans around A's plan, taken as an obstacle that follows A's
// trajectory (Obstacle::following). B's certificate proves the two never come closer than the sum
// of their radii for all t; sampling both trajectories confirms it.
#include <omnitraj/omnitraj.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

int main() {
  const double ra = 0.25, rb = 0.2;
  omnitraj::Problem a_problem;
  a_problem.start << 0.0, 2.0, 0.0, 0.0;
  a_problem.goal << 4.0, 2.0, 0.0, 0.0;
  a_problem.tf = 4.0;
  a_problem.vmax = 2.0;
  a_problem.amax = 2.0;
  a_problem.degree = 6;
  a_problem.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();  // both cross (2, 2) at t = 2 s
  const omnitraj::Result a = omnitraj::solve(a_problem);

  omnitraj::Problem b_problem = a_problem;
  b_problem.start << 2.0, 0.0, 0.0, 0.0;
  b_problem.goal << 2.0, 4.0, 0.0, 0.0;
  b_problem.degree = 8;
  b_problem.obstacles = {omnitraj::Obstacle::following(a.trajectory, ra + rb)};  // B's radius folded in
  omnitraj::Options global;
  global.search = omnitraj::Search::global;
  const omnitraj::Result b = omnitraj::solve(b_problem, global);

  const omnitraj::ConstraintMargin& m = b.certificate.constraints.front();
  std::printf("A: %s; B: %s, %.1f ms\n", omnitraj::to_string(a.status).c_str(), omnitraj::to_string(b.status).c_str(),
              1e3 * b.solve_time);
  std::printf("certified: the centres never come closer than %.4f m (at t = %.3f s); the radii sum to %.2f m\n",
              std::sqrt(m.margin + m.scale), m.time, ra + rb);
  double closest = 1e300;
  for (int i = 0; i <= 40000; ++i) {
    const double t = b_problem.tf * i / 40000.0;
    closest = std::min(closest, (a.trajectory.position(t) - b.trajectory.position(t)).norm());
  }
  std::printf("sampled every 0.1 ms: %.4f m\n", closest);
  return a.success() && b.success() && closest >= ra + rb - 1e-9 ? 0 : 1;
}
