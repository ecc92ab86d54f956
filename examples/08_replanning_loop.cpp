// A control loop: the robot plans again every 20 ms from the state its plan gives, among three
// robots crossing its route, and follows each new plan. omnitraj::Planner warm-starts each replan
// from the plan it follows advanced by the time since and fills in the robot's acceleration,
// so that the command does not step; each executed 20 ms piece is certified exactly.
#include <omnitraj/omnitraj.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double period = 0.02, arrival = 6.0;  // a replan every 20 ms; the arrival fixed at 6 s
constexpr double others[3][4] = {{2.0, -1.0, 0.1, 0.6}, {3.5, 3.5, -0.2, -0.7}, {5.0, -0.5, -0.3, 0.5}};

// What the robot knows at time t: its state, and the others predicted at constant velocity.
omnitraj::Problem problem(const Eigen::Vector4d& state, double t) {
  omnitraj::Problem p;
  p.start = state;
  p.goal << 6.0, 2.0, 0.0, 0.0;
  p.tf = arrival - t;
  p.degree = 6;
  p.vmax = 2.0;
  p.amax = 2.5;
  p.robot_radius = 0.15;
  p.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  for (const auto& o : others) p.obstacles.push_back({o[0] + o[2] * t, o[1] + o[3] * t, 0.2, o[2], o[3]});
  return p;
}

}  // namespace

int main() {
  omnitraj::Planner planner;
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  std::vector<double> latencies;
  double clearance = 1e300;
  for (double t = 0.0; arrival - t > 0.1; t += period) {
    const omnitraj::Problem p = problem(state, t);
    const auto begin = std::chrono::steady_clock::now();
    planner.plan(p, t == 0.0 ? 0.0 : period);
    latencies.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    if (!planner.following()) return 1;  // no plan at all: the robot must not start
    // The plan to follow, and its executed piece certified against the others' motion.
    const omnitraj::Trajectory plan = planner.following()->trajectory.tail(planner.age());
    const omnitraj::Trajectory piece(plan.x_coeffs(), plan.y_coeffs(), period);
    omnitraj::Problem check = p;
    check.start = piece.state(0.0);
    check.goal = piece.state(period);
    check.tf = period;
    const omnitraj::Certificate c = omnitraj::certify(check, piece);
    if (!c.feasible()) return 1;
    for (const omnitraj::ConstraintMargin& m : c.constraints)
      if (m.kind == omnitraj::ConstraintKind::obstacle)
        clearance = std::min(clearance, std::sqrt(m.margin + m.scale) - std::sqrt(m.scale));
    state = plan.state(period);
  }
  std::vector<double> warm(latencies.begin() + 1, latencies.end());
  std::sort(warm.begin(), warm.end());
  const omnitraj::Trajectory& last = planner.following()->trajectory;
  const Eigen::Vector4d end = last.state(last.duration());
  std::printf("%zu plans; warm replans: median %.2f ms, p99 %.2f ms (the first, cold: %.2f ms)\n", latencies.size(),
              1e3 * warm[warm.size() / 2], 1e3 * warm[warm.size() * 99 / 100], 1e3 * latencies[0]);
  std::printf("least clearance of the executed path to the others: %.3g m; last plan ends at (%.6f, %.6f)\n", clearance,
              end(0), end(1));
  return (end - Eigen::Vector4d(6.0, 2.0, 0.0, 0.0)).norm() < 1e-6 && clearance >= -1e-9 ? 0 : 1;
}
