// Across a floor of racks: a route of polynomial pieces (Problem::segments automatic), each
// certified in its own time window and joined with position, velocity and acceleration continuous;
// and a wall of circles too long to go round in tf, proven infeasible by the shortest path.
#include <omnitraj/omnitraj.hpp>

#include <cstdio>
#include <vector>

int main() {
  omnitraj::Problem p;
  p.start << 1.25, 8.0, 0.0, 0.0;
  p.goal << 11.75, 4.0, 0.0, 0.0;
  p.tf = 30.0;
  p.degree = 6;
  p.segments = omnitraj::Problem::automatic_segments;
  p.vmax = p.amax = 1.0;
  p.robot_radius = 0.3;
  p.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  p.bounds = Eigen::Vector4d(0.0, 0.0, 13.0, 12.0);
  // Three racks 1 m deep and 6 m long (four walls each) between aisles 2.5 m wide.
  for (int k = 0; k < 3; ++k) {
    const double x = 2.5 + 3.5 * k, y = 3.0;
    p.walls.push_back({x, y, x + 1, y, 0.05});
    p.walls.push_back({x + 1, y, x + 1, y + 6, 0.05});
    p.walls.push_back({x + 1, y + 6, x, y + 6, 0.05});
    p.walls.push_back({x, y + 6, x, y, 0.05});
  }
  const omnitraj::Result r = omnitraj::solve(p);
  std::printf("%s, J = %.4f, %d pieces, %d iterations, %.0f ms\n", omnitraj::to_string(r.status).c_str(), r.cost,
              r.trajectory.piece_count(), r.iterations, 1e3 * r.solve_time);
  const std::vector<omnitraj::Trajectory> pieces = r.trajectory.pieces();
  const Eigen::VectorXd knots = r.trajectory.knots();
  for (std::size_t k = 0; k < pieces.size(); ++k)
    std::printf("  piece %zu: t = %6.2f s for %5.2f s\n", k, knots(k), pieces[k].duration());

  // A wall of circles from the floor to 4.6 m across a 10 m x 6 m room: the way round is ~8 m.
  omnitraj::Problem closed;
  closed.start << 2.0, 2.0, 0.0, 0.0;
  closed.goal << 8.0, 2.0, 0.0, 0.0;
  closed.tf = 7.0;
  closed.degree = 6;
  closed.segments = omnitraj::Problem::automatic_segments;
  closed.vmax = closed.amax = 1.0;
  closed.bounds = Eigen::Vector4d(0.0, 0.0, 10.0, 6.0);
  for (double y = 0.0; y < 4.5; y += 0.6) closed.obstacles.push_back({5.0, y, 0.4});
  const omnitraj::Result proof = omnitraj::solve(closed);
  std::printf("wall of circles in 7 s: %s: %s\n", omnitraj::to_string(proof.status).c_str(),
              proof.hints.empty() ? "" : proof.hints.front().message.c_str());
  return r.success() && proof.status == omnitraj::Status::infeasible ? 0 : 1;
}
