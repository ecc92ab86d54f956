#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include "format.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace omnitraj {
namespace {

const std::string max_text = detail::format(Problem::max_magnitude);

// "must be in [low, high] unit (got value)".
std::string range_reason(double low, double high, const std::string& unit, double value) {
  return "must be in [" + detail::format(low) + ", " + detail::format(high) + "]" + (unit.empty() ? "" : " " + unit) +
         " (got " + detail::format(value) + ")";
}

void require_state(const Eigen::Vector4d& state, const std::string& field) {
  static const char* const names[] = {"x", "y", "vx", "vy"};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(state(i))) detail::reject(field, std::string("must be finite, ") + names[i] + " is " + detail::format(state(i)));
    if (std::abs(state(i)) > Problem::max_magnitude)
      detail::reject(field, std::string(names[i]) + " = " + detail::format(state(i)) + " exceeds " + max_text + " in magnitude");
  }
}

void require_limit(double limit, const std::string& field) {
  if (std::isnan(limit)) detail::reject(field, "is NaN; leave it out (or +infinity) for no limit");
  if (!(limit >= Problem::min_magnitude && limit <= Problem::max_magnitude))
    detail::reject(field, range_reason(Problem::min_magnitude, Problem::max_magnitude, "", limit) +
                              "; leave it out for no limit");
}

// The smallest eigenvalue of a small symmetric matrix, by cyclic Jacobi rotations (quadratically
// convergent, accurate to rounding): a few lines where Eigen's eigensolver, instantiated for the
// weights alone, cost this file most of its compile time and the light layer's image a share.
template <int N>
double smallest_eigenvalue(Eigen::Matrix<double, N, N> a) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) off += a(p, q) * a(p, q);
    if (!(off > 1e-300 * a.squaredNorm())) break;
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) {
        if (a(p, q) == 0.0) continue;
        // The rotation that zeroes a(p, q): t = tan(theta), the smaller root of t^2 + 2 theta t - 1.
        const double theta = (a(q, q) - a(p, p)) / (2.0 * a(p, q));
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < N; ++k) {  // a <- J' a J
          const double kp = a(k, p), kq = a(k, q);
          a(k, p) = c * kp - s * kq;
          a(k, q) = s * kp + c * kq;
        }
        for (int k = 0; k < N; ++k) {
          const double pk = a(p, k), qk = a(q, k);
          a(p, k) = c * pk - s * qk;
          a(q, k) = s * pk + c * qk;
        }
      }
  }
  return a.diagonal().minCoeff();
}

// Symmetry to rounding level, then the smallest eigenvalue against a tolerance relative to the
// matrix's size: weights computed in floating point are rarely exactly symmetric.
template <int N>
void require_symmetric(const Eigen::Matrix<double, N, N>& m, const std::string& field, bool definite) {
  if (!m.allFinite()) detail::reject(field, "must be finite");
  const double size = m.cwiseAbs().maxCoeff();
  if (size > Problem::max_magnitude) detail::reject(field, "entries must be at most " + max_text + " in magnitude");
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * size) detail::reject(field, "must be symmetric");
  const double lowest = smallest_eigenvalue<N>(0.5 * (m + m.transpose()));
  if (definite && !(lowest > 1e-12 * size))
    detail::reject(field, "must be positive definite (smallest eigenvalue " + detail::format(lowest) + ")");
  if (!definite && lowest < -1e-12 * size)
    detail::reject(field, "must be positive semi-definite (smallest eigenvalue " + detail::format(lowest) + ")");
}

void validate_heading(const Problem& p) {
  const Heading& h = *p.heading;
  for (const auto& [value, name, unit] : {std::tuple{h.start, "heading.start", "rad"}, std::tuple{h.goal, "heading.goal", "rad"},
                                          std::tuple{h.start_rate, "heading.start_rate", "rad/s"},
                                          std::tuple{h.goal_rate, "heading.goal_rate", "rad/s"}})
    if (!(std::abs(value) <= Problem::max_magnitude))
      detail::reject(name, "must be finite and at most " + max_text + " " + unit + " in magnitude (got " + detail::format(value) + ")");
  if (std::abs(h.winding) > 1000000) detail::reject("heading.winding", "must be at most 1e6 turns in magnitude");
  if (h.omega_max != no_limit) require_limit(h.omega_max, "heading.omega_max");
  if (h.alpha_max != no_limit) require_limit(h.alpha_max, "heading.alpha_max");
  if (h.wheel_speed_max != no_limit) require_limit(h.wheel_speed_max, "heading.wheel_speed_max");
  if (!(h.base_radius >= 0.0 && h.base_radius <= Problem::max_magnitude))
    detail::reject("heading.base_radius", range_reason(0.0, Problem::max_magnitude, "m", h.base_radius));
  if (!(h.rate_weight >= 0.0 && h.rate_weight <= Problem::max_magnitude))
    detail::reject("heading.rate_weight", range_reason(0.0, Problem::max_magnitude, "", h.rate_weight));
  if (!(h.acceleration_weight >= Problem::min_magnitude && h.acceleration_weight <= Problem::max_magnitude))
    detail::reject("heading.acceleration_weight",
                   range_reason(Problem::min_magnitude, Problem::max_magnitude, "", h.acceleration_weight) +
                       ": theta's cost must be positive definite in alpha, as R is in the acceleration");
  for (std::size_t i = 0; i < h.wheel_angles.size(); ++i)
    if (!(std::abs(h.wheel_angles[i]) <= Problem::max_magnitude))
      detail::reject("heading.wheel_angles[" + std::to_string(i) + "]", "must be finite [rad] (got " + detail::format(h.wheel_angles[i]) + ")");
  if (!h.wheel_angles.empty() && h.wheel_speed_max == no_limit)
    detail::reject("heading.wheel_angles", "need wheel_speed_max: the limit each wheel's rim speed keeps");
  if (!h.wheel_angles.empty() && !(h.goal == h.start && h.start_rate == 0.0 && h.goal_rate == 0.0 && h.winding == 0))
    detail::reject("heading.wheel_angles", "need a constant heading (goal == start, both rates 0, winding 0): a wheel's rim speed "
                                           "is polynomial in t only where its direction does not turn");
  if (p.segments != 1)
    detail::reject("heading", "needs segments = 1: a route of pieces does not plan a heading (got segments " +
                                  std::to_string(p.segments) + ")");
  if (h.plan && h.plan->degree() < 2)
    detail::reject("heading.plan", "must be of degree >= 2: its acceleration is constrained (got " + std::to_string(h.plan->degree()) + ")");
  if (h.plan && (h.plan->piece_count() > 1 || std::abs(h.plan->duration() - p.tf) > 1e-12 * p.tf))
    detail::reject("heading.plan", "must be a single polynomial over tf = " + detail::format(p.tf) + " s (got " +
                                       detail::format(h.plan->duration()) + " s)");
}

}  // namespace

double Heading::goal_unwrapped() const {
  constexpr double turn = 6.283185307179586;
  double d = std::remainder(goal - start, turn);  // in [-pi, pi]
  if (d == -0.5 * turn) d = 0.5 * turn;           // (-pi, pi]
  return start + d + turn * winding;
}

double Heading::rate_limit() const {
  return base_radius > 0.0 ? std::min(omega_max, wheel_speed_max / base_radius) : omega_max;
}

Eigen::Vector2d Heading::wheel_direction(std::size_t i) const {
  return Eigen::Vector2d(-std::sin(wheel_angles[i] + start), std::cos(wheel_angles[i] + start));
}

Obstacle Obstacle::following(const Trajectory& path, double radius) {
  Obstacle o;
  const Eigen::Vector2d start = path.position(0.0);
  o.x = start(0);
  o.y = start(1);
  o.radius = radius;
  o.path = std::make_shared<const Trajectory>(path);
  return o;
}

Eigen::Vector2d Obstacle::centre(double t) const {
  return path ? path->position(t) : Eigen::Vector2d(x + vx * t, y + vy * t);
}

Eigen::Vector2d Wall::nearest(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d a(x1, y1), d(x2 - x1, y2 - y1);
  const double s = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return a + s * d;
}

Problem time_window(const Problem& problem, double t0, double duration) {
  Problem out = problem;
  out.tf = duration;
  for (Obstacle& o : out.obstacles) {
    if (o.path) {
      const Trajectory& path = *o.path;
      if (t0 < path.duration()) {
        o.path = std::make_shared<const Trajectory>(path.tail(t0));
      } else {  // past the path's end: its end state continued at its end velocity
        const Eigen::Vector2d v = path.velocity(path.duration());
        o.vx = v(0);
        o.vy = v(1);
        o.path = nullptr;
      }
      const Eigen::Vector2d at = path.position(t0);
      o.x = at(0);
      o.y = at(1);
    } else {
      o.x += o.vx * t0;
      o.y += o.vy * t0;
    }
    o.radius = o.radius_at(t0);
    o.growth_until = std::max(0.0, o.growth_until - t0);
  }
  return out;
}

void validate(const Problem& p) {
  require_state(p.start, "start");
  require_state(p.goal, "goal");
  if (!(p.tf >= Problem::min_tf && p.tf <= Problem::max_tf))
    detail::reject("tf", range_reason(Problem::min_tf, Problem::max_tf, "s", p.tf));
  if (p.degree < 4 || p.degree > Problem::max_degree)
    detail::reject("degree", "must be in [4, " + std::to_string(Problem::max_degree) + "] (got " + std::to_string(p.degree) +
                                 "); eight boundary conditions fix four coefficients per axis");
  for (const auto& [acceleration, name] :
       {std::pair{&p.start_acceleration, "start_acceleration"}, std::pair{&p.goal_acceleration, "goal_acceleration"}}) {
    if (!*acceleration) continue;
    if (!(*acceleration)->allFinite()) detail::reject(name, "must be finite");
    if ((*acceleration)->cwiseAbs().maxCoeff() > Problem::max_magnitude)
      detail::reject(name, "exceeds " + max_text + " m/s^2 in magnitude");
  }
  if (p.degree < p.min_degree())
    detail::reject("degree", "must be at least " + std::to_string(p.min_degree()) + " with " +
                                 (p.start_acceleration && p.goal_acceleration ? "both boundary accelerations"
                                  : p.start_acceleration                       ? "start_acceleration"
                                                                               : "goal_acceleration") +
                                 " given: each takes one more coefficient per axis (got " + std::to_string(p.degree) + ")");
  if (p.segments < 0 || p.segments > Problem::max_segments)
    detail::reject("segments", "must be in [1, " + std::to_string(Problem::max_segments) +
                                   "], or automatic (0): the route chooses (got " + std::to_string(p.segments) + ")");
  if (p.free_goal_position && p.segments != 1)
    detail::reject("free_goal_position", "needs segments = 1: a route of pieces runs along the way to a given goal "
                                         "position (got segments " + std::to_string(p.segments) + ")");
  if (p.segments != 1 && p.degree < 5)
    detail::reject("degree", "must be at least 5 for a route of pieces: each join fixes position, velocity and "
                             "acceleration at both its pieces' ends (got " + std::to_string(p.degree) + ")");
  if (!(p.robot_radius >= 0.0 && p.robot_radius <= Problem::max_magnitude))
    detail::reject("robot_radius", range_reason(0.0, Problem::max_magnitude, "m", p.robot_radius));
  if (p.vmax != no_limit) require_limit(p.vmax, "vmax");
  if (p.amax != no_limit) require_limit(p.amax, "amax");
  require_symmetric<4>(p.Q, "Q", false);
  require_symmetric<2>(p.R, "R", true);
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) detail::reject(field, "centre must be finite");
    if (std::max(std::abs(o.x), std::abs(o.y)) > Problem::max_magnitude)
      detail::reject(field, "centre exceeds " + max_text + " m in magnitude");
    if (!(o.radius >= Problem::min_magnitude && o.radius <= Problem::max_magnitude))
      detail::reject(field + ".radius", range_reason(Problem::min_magnitude, Problem::max_magnitude, "m", o.radius));
    for (const auto& [value, name] : {std::pair{o.vx, ".vx"}, std::pair{o.vy, ".vy"}})
      if (!(std::abs(value) <= Problem::max_magnitude))
        detail::reject(field + name, "must be finite and at most " + max_text + " m/s in magnitude (got " +
                                         detail::format(value) + ")");
    if (!(o.growth >= 0.0 && o.growth <= Problem::max_magnitude))
      detail::reject(field + ".growth", range_reason(0.0, Problem::max_magnitude, "m/s", o.growth));
    if (!(o.growth_until >= 0.0))
      detail::reject(field + ".growth_until", "must be at least 0 s, or infinity (got " + detail::format(o.growth_until) + ")");
    if (o.path && o.path->degree() > Problem::max_degree)
      detail::reject(field + ".path", "degree " + std::to_string(o.path->degree()) + " exceeds " +
                                          std::to_string(Problem::max_degree) + ", the largest the constraints take");
  }
  for (std::size_t i = 0; i < p.walls.size(); ++i) {
    const Wall& w = p.walls[i];
    const std::string field = "walls[" + std::to_string(i) + "]";
    for (const double v : {w.x1, w.y1, w.x2, w.y2})
      if (!(std::abs(v) <= Problem::max_magnitude))
        detail::reject(field, "end points must be finite and at most " + max_text + " m in magnitude");
    if (!(w.clearance >= 0.0 && w.clearance <= Problem::max_magnitude))
      detail::reject(field + ".clearance", range_reason(0.0, Problem::max_magnitude, "m", w.clearance));
    if (w.clearance + p.robot_radius < Problem::min_magnitude)
      detail::reject(field + ".clearance", "must be > 0 where robot_radius is 0: with none, nothing keeps a path "
                                           "from crossing the wall");
  }
  if (p.heading) validate_heading(p);
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    if (!(b.cwiseAbs().maxCoeff() <= Problem::max_magnitude))
      detail::reject("bounds", "must be finite and at most " + max_text + " m in magnitude");
    if (!(b(0) + 2.0 * p.robot_radius < b(2)) || !(b(1) + 2.0 * p.robot_radius < b(3)))
      detail::reject("bounds", "must be (xmin, ymin, xmax, ymax) with xmin < xmax and ymin < ymax, wider than the "
                               "robot (robot_radius " + detail::format(p.robot_radius) + " m on each side)");
  }
}

}  // namespace omnitraj
