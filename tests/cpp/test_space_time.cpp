// The ways through space and time (cpp/src/plan/space_time.hpp), over seeded random worlds of
// moving and static circles, walls and bounds: every way keeps clear of every shape at its own
// times (to the grid's resolution), takes no step longer than vmax allows, and the later ways
// differ from the first; as starting points they certify a world where the moving circle stands
// in the straight way at the robot's time.

#include "check.hpp"

#include "plan/reduced_nlp.hpp"
#include "plan/space_time.hpp"

#include <omnitraj/omnitraj.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

using namespace omnitraj;

namespace {

// From (0, 0) to (1, 1) at rest in 3 s: circles that cross the chord where an even walk is
// then, static circles beside it, a wall, bounds in half the cases.
Problem random_world(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 3.0;
  p.degree = 6;
  p.vmax = 1.0;
  p.robot_radius = 0.03 * unit(rng);
  const int moving = 2 + static_cast<int>(4 * unit(rng));
  for (int i = 0; i < moving; ++i) {
    const double t = (0.2 + 0.6 * unit(rng)) * p.tf, speed = 0.2 + 0.6 * unit(rng);
    const Eigen::Vector2d at(t / p.tf, t / p.tf), velocity = speed * Eigen::Vector2d(1.0, -1.0).normalized() * (unit(rng) < 0.5 ? 1 : -1);
    const Eigen::Vector2d centre = at - velocity * (t + 0.4 * (unit(rng) - 0.5));
    p.obstacles.push_back({centre(0), centre(1), 0.05 + 0.08 * unit(rng), velocity(0), velocity(1)});
  }
  for (int i = 0; i < 3; ++i) {
    const double s = 0.2 + 0.6 * unit(rng), side = unit(rng) < 0.5 ? 0.25 : -0.25;
    p.obstacles.push_back({s + side, s - side, 0.04 + 0.04 * unit(rng)});
  }
  p.walls.push_back({0.6, 0.1, 0.9, 0.1, 0.01});
  if (unit(rng) < 0.5) p.bounds = Eigen::Vector4d(-0.4, -0.4, 1.4, 1.4);
  return p;
}

// The least clearance [m] of a point at time t from every shape, the robot's radius included.
double clearance(const Problem& p, const Eigen::Vector2d& q, double t) {
  double least = INFINITY;
  for (const Obstacle& o : p.obstacles)
    least = std::min(least, (q - o.centre(t)).norm() - o.radius - o.growth * t - p.robot_radius);
  for (const Wall& w : p.walls) least = std::min(least, (q - w.nearest(q)).norm() - w.clearance - p.robot_radius);
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    least = std::min(least, std::min({q(0) - b(0), b(2) - q(0), q(1) - b(1), b(3) - q(1)}) - p.robot_radius);
  }
  return least;
}

void ways_keep_clear_and_in_reach() {
  std::mt19937 rng(20261221);
  int worlds_with_several = 0;
  for (int k = 0; k < 40; ++k) {
    const Problem p = random_world(rng);
    const std::vector<std::vector<detail::Anchor>> ways = detail::space_time_ways(p, 4);
    CHECK(!ways.empty());
    // The grid's cell (48 a side over the box of the shapes, padded): a way's point is a cell's
    // centre, clear of every shape, a moving one grown by half its step; between the centres
    // the robot may cut a corner by half a cell.
    const double cell = 2.6 / 48.0, dt = p.tf / 32.0;
    for (const auto& way : ways) {
      CHECK(way.size() == 31);
      Eigen::Vector2d last = p.start.head<2>();
      double last_tau = 0.0;
      for (const auto& [tau, point] : way) {
        CHECK(tau > last_tau && tau < 1.0);
        CHECK_MESSAGE(clearance(p, point, tau * p.tf) >= -1e-12,
                      "world " + std::to_string(k) + ": a way enters a shape at tau " + std::to_string(tau));
        // The first step is from the start itself, not its cell's centre.
        CHECK((point - last).norm() <= p.vmax * dt + (last_tau == 0.0 ? cell : 1e-12));
        last = point;
        last_tau = tau;
      }
      CHECK((p.goal.head<2>() - last).norm() <= p.vmax * dt + cell);
    }
    if (ways.size() > 1) {
      ++worlds_with_several;
      double apart = 0.0;  // how far the second way goes from the first, at the same times
      for (std::size_t i = 0; i < ways[0].size(); ++i) apart = std::max(apart, (ways[0][i].second - ways[1][i].second).norm());
      CHECK(apart > 2.0 * cell);
    }
  }
  CHECK(worlds_with_several >= 35);
}

// A circle that stands on the straight way when the robot is there, and a planted path around it:
// the first way, as a starting point, certifies.
void a_way_past_a_moving_circle_certifies() {
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 3.0;
  p.degree = 6;
  p.vmax = 1.0;
  p.amax = 2.0;
  // At (0.5, 0.5) at t = 1.5 s, moving across the chord at 0.4 m/s.
  const Eigen::Vector2d velocity = 0.4 * Eigen::Vector2d(1.0, -1.0).normalized();
  const Eigen::Vector2d centre = Eigen::Vector2d(0.5, 0.5) - 1.5 * velocity;
  p.obstacles.push_back({centre(0), centre(1), 0.15, velocity(0), velocity(1)});
  const std::vector<std::vector<detail::Anchor>> ways = detail::space_time_ways(p, 1);
  CHECK(ways.size() == 1);
  detail::ReducedNlp nlp(p, 2);
  Options o;
  o.engine = Engine::sqp;
  const Result r = solve(p, o, nlp.trajectory(nlp.through_points(ways.front())));
  CHECK(r.success());
  CHECK(r.start == Start::guess);
}

}  // namespace

int main() {
  ways_keep_clear_and_in_reach();
  a_way_past_a_moving_circle_certifies();
  return check::report();
}
