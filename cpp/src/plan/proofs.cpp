#include "proofs.hpp"

#include "portable_math.hpp"
#include "shortest_path.hpp"

#include "trajectory/format.hpp"

#include <omnitraj/trajectory/certificate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace omnitraj::detail {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
using portable::pi;

std::string vector_text(const Eigen::Vector2d& v) { return "(" + format(v(0)) + ", " + format(v(1)) + ")"; }

}  // namespace

double largest_displacement(double u0, double u1, double T, double V, double A) {
  if (std::abs(u1 - u0) > A * T || std::max(u0, u1) > V) return -infinity;
  if (A == infinity) return V == infinity ? infinity : V * T;  // the velocity may jump to V and back
  // The two ramps u0 + A t and u1 + A (T - t) cross at t*; above V the profile cruises at V.
  const double crossing = 0.5 * (u1 - u0 + A * T) / A;
  if (u0 + A * crossing <= V)
    return u0 * crossing + 0.5 * A * crossing * crossing + u1 * (T - crossing) + 0.5 * A * (T - crossing) * (T - crossing);
  const double reach = (V - u0) / A, leave = T - (V - u1) / A;
  return 0.5 * (u0 + V) * reach + V * (leave - reach) + 0.5 * (V + u1) * (T - leave);
}

std::vector<Hint> infeasibility_proofs(const Problem& p) {
  std::vector<Hint> proofs;
  const double vmax = p.vmax, amax = p.amax, tf = p.tf;
  // A boundary speed or acceleration over its limit proves infeasibility only beyond what the
  // certificate tolerates (a relative margin down to -feasibility_tolerance): a robot at vmax,
  // rounded a few ulps above it, can still follow a certified plan.
  const double over = 1.0 + feasibility_tolerance;
  for (const auto& [state, name] : {std::pair{&p.start, "start"}, std::pair{&p.goal, "goal"}}) {
    const double speed = state->tail<2>().norm();
    if (speed * speed > vmax * vmax * over)
      proofs.push_back({HintCode::endpoint_speed_exceeds_vmax,
                        std::string("the ") + name + " speed " + format(speed) + " m/s exceeds vmax = " + format(vmax) + " m/s",
                        speed});
  }
  if (p.heading && p.heading->wheel_speed_max != no_limit) {
    const Heading& h = *p.heading;
    for (const auto& [state, rate, name] : {std::tuple{&p.start, h.start_rate, "start"}, std::tuple{&p.goal, h.goal_rate, "goal"}}) {
      // Any layout: |v| + rho |omega|; a layout's wheels (the heading constant): the largest |d_i . v|.
      double rim = h.wheel_angles.empty() ? state->tail<2>().norm() + h.base_radius * std::abs(rate) : 0.0;
      for (std::size_t i = 0; i < h.wheel_angles.size(); ++i) rim = std::max(rim, std::abs(h.wheel_direction(i).dot(state->tail<2>())));
      if (rim > h.wheel_speed_max * over)
        proofs.push_back({HintCode::endpoint_rim_speed_exceeds_limit,
                          std::string("at the ") + name + ", " + (h.wheel_angles.empty() ? "|v| + base_radius |omega|" : "a wheel's rim speed") + " = " + format(rim) +
                              " m/s exceeds wheel_speed_max = " + format(h.wheel_speed_max) + " m/s",
                          rim});
    }
  }
  for (const auto& [acceleration, name] :
       {std::pair{&p.start_acceleration, "start"}, std::pair{&p.goal_acceleration, "goal"}}) {
    if (*acceleration && (*acceleration)->squaredNorm() > amax * amax * over)
      proofs.push_back({HintCode::endpoint_acceleration_exceeds_amax,
                        std::string("the given ") + name + " acceleration " + format((*acceleration)->norm()) +
                            " m/s^2 exceeds amax = " + format(amax) + " m/s^2",
                        (*acceleration)->norm()});
  }
  // The ends where the robot is at t = 0 and t = tf, against every shape at that time.
  for (const auto& [state, t, name] : {std::tuple{&p.start, 0.0, "start"}, std::tuple{&p.goal, tf, "goal"}}) {
    const bool start = t == 0.0;
    if (!start && p.free_goal_position) continue;  // the end point is the plan's to choose
    const Eigen::Vector2d at = state->head<2>();
    for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
      const Obstacle& o = p.obstacles[i];
      const double radius = o.radius_at(t) + p.robot_radius;
      const double depth = radius - (at - o.centre(t)).norm();
      if (depth > 1e-12 * radius)
        proofs.push_back({start ? HintCode::start_inside_obstacle : HintCode::goal_inside_obstacle,
                          std::string("the ") + name + " position " + vector_text(at) + " lies " + format(depth) +
                              " m inside obstacle " + std::to_string(i) + " (centre " + vector_text(o.centre(t)) +
                              (o.moves() ? " at t = " + format(t) + " s" : std::string()) + ", radius " + format(radius) +
                              " m" + (p.robot_radius > 0.0 ? " with the robot's " + format(p.robot_radius) : std::string()) + ")",
                          static_cast<double>(i)});
    }
    for (std::size_t i = 0; i < p.walls.size(); ++i) {
      const Wall& w = p.walls[i];
      const double clearance = w.clearance + p.robot_radius, depth = clearance - (at - w.nearest(at)).norm();
      if (depth > 1e-12 * clearance)
        proofs.push_back({start ? HintCode::start_inside_wall : HintCode::goal_inside_wall,
                          std::string("the ") + name + " position " + vector_text(at) + " lies " + format(depth) +
                              " m within the clearance " + format(clearance) + " m of wall " + std::to_string(i) + " from " +
                              vector_text(Eigen::Vector2d(w.x1, w.y1)) + " to " + vector_text(Eigen::Vector2d(w.x2, w.y2)),
                          static_cast<double>(i)});
    }
    if (p.bounds) {
      const Eigen::Vector4d& b = *p.bounds;
      const double r = p.robot_radius;
      const double outside = std::max({b(0) + r - at(0), b(1) + r - at(1), at(0) - (b(2) - r), at(1) - (b(3) - r)});
      if (outside > 1e-12 * std::max({1.0, b.cwiseAbs().maxCoeff()}))
        proofs.push_back({start ? HintCode::start_out_of_bounds : HintCode::goal_out_of_bounds,
                          std::string("the ") + name + " position " + vector_text(at) + " lies " + format(outside) +
                              " m outside the bounds x in [" + format(b(0) + r) + ", " + format(b(2) - r) + "], y in [" +
                              format(b(1) + r) + ", " + format(b(3) - r) + "]" +
                              (r > 0.0 ? " (shrunk by the robot's radius)" : ""),
                          outside});
    }
  }

  // The motion checks below assume boundary speeds within vmax; above it, that proof stands alone.
  // They measure the way to the goal position: with a free one, there is none.
  if (!proofs.empty() && proofs.front().code == HintCode::endpoint_speed_exceeds_vmax) return proofs;
  if (p.free_goal_position) return proofs;
  const Eigen::Vector2d chord = p.goal.head<2>() - p.start.head<2>();
  const double distance = chord.norm();
  const bool at_rest = p.start.tail<2>().isZero() && p.goal.tail<2>().isZero();
  // Rounding must never make a proof: a displacement counts as out of reach only beyond this.
  const double slack = 1e-9 * problem_size(p);
  if (distance > vmax * tf + slack) {
    proofs.push_back({HintCode::distance_exceeds_vmax_tf,
                      "the straight distance " + format(distance) + " m exceeds vmax * tf = " + format(vmax * tf) +
                          " m; tf must be at least " + format(distance / vmax) + " s",
                      distance / vmax});
    return proofs;
  }
  // The shortest way round the static shapes is no shorter than any collision-free path.
  if (const std::optional<Hint> proof = shortest_path_proof(p)) {
    proofs.push_back(*proof);
    return proofs;
  }
  // From rest to rest the motion along the chord is a double integrator with |a| <= amax: it
  // covers d in at least 2 sqrt(d / amax).
  if (at_rest && distance > 0.25 * amax * tf * tf + slack) {
    const double least = 2.0 * std::sqrt(distance / amax);
    proofs.push_back({HintCode::rest_to_rest_exceeds_amax,
                      "from rest to rest over " + format(distance) + " m with |a| <= " + format(amax) +
                          " m/s^2 takes at least " + format(least) + " s, more than tf = " + format(tf) + " s",
                      least});
    return proofs;
  }
  if (vmax == infinity && amax == infinity) return proofs;
  // Along any unit direction e, e.x(t) is a motion on a line with |e.v| <= vmax and |e.a| <= amax:
  // its displacement e.(goal - start) must lie within what such motions reach. The chord, the
  // velocity change and 64 directions between them are checked; the most violated one is told.
  std::vector<Eigen::Vector2d> directions;
  if (distance > 0.0) directions.push_back(chord / distance);
  if (const Eigen::Vector2d change = p.goal.tail<2>() - p.start.tail<2>(); change.norm() > 0.0)
    directions.push_back(change.normalized());
  for (int k = 0; k < 64; ++k) directions.emplace_back(portable::cos(pi * k / 32.0), portable::sin(pi * k / 32.0));
  double worst = 0.0;
  Hint proof{HintCode::motion_exceeds_limits, "", std::numeric_limits<double>::quiet_NaN()};
  for (const Eigen::Vector2d& e : directions) {
    const double d = e.dot(chord), u0 = e.dot(p.start.tail<2>()), u1 = e.dot(p.goal.tail<2>());
    const double most = largest_displacement(u0, u1, tf, vmax, amax);
    const double least = -largest_displacement(-u0, -u1, tf, vmax, amax);
    const double excess = std::max(d - most, least - d);
    if (!(excess > slack) || excess <= worst) continue;
    worst = excess;
    proof.message = most == -infinity
                        ? "along " + vector_text(e) + " the velocity must change from " + format(u0) + " to " + format(u1) +
                              " m/s, more than amax * tf = " + format(amax * tf) + " m/s allows"
                        : "along " + vector_text(e) + ", from " + format(u0) + " to " + format(u1) + " m/s with |v| <= " +
                              format(vmax) + " m/s and |a| <= " + format(amax) + " m/s^2, the robot moves between " +
                              format(least) + " and " + format(most) + " m in tf = " + format(tf) +
                              " s; the goal is " + format(d) + " m away along it";
    proof.value = d;
  }
  if (worst > 0.0) proofs.push_back(proof);
  return proofs;
}

}  // namespace omnitraj::detail
