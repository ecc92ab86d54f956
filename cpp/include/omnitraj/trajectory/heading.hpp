#pragma once

#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace omnitraj {

/// The robot's heading theta(t) [rad], planned with x(t) and y(t): a polynomial of the problem's
/// degree whose four lowest coefficients the boundary angles and rates eliminate (as eqs. 18-21 do
/// for x and y), at the least of its own cost J_theta = 1/2 int (rate_weight omega^2 +
/// acceleration_weight alpha^2) dt, omega = theta' [rad/s], alpha = theta'' [rad/s^2], with
/// |omega| <= omega_max and |alpha| <= alpha_max at every t, and the rim speed of any wheel on a
/// circle of radius base_radius around the centre within wheel_speed_max:
/// |v(t)| + base_radius |omega(t)| <= wheel_speed_max, exactly (s - rho omega)^2 - |v|^2 >= 0 and
/// (s + rho omega)^2 - |v|^2 >= 0 with rho |omega| <= s. The heading is planned first (the rim
/// speed it leaves bounds the translation), each limit certified over [0, tf] like every other.
struct Heading {
  /// theta at t = 0 and the angle to face at t = tf [rad]; the goal is reached by the shorter turn
  /// (a difference wrapped into (-pi, pi]) plus `winding` full turns (their sign: the direction).
  double start = 0.0, goal = 0.0;
  /// omega at t = 0 and at t = tf [rad/s].
  double start_rate = 0.0, goal_rate = 0.0;
  int winding = 0;
  /// |omega| <= omega_max [rad/s], |alpha| <= alpha_max [rad/s^2]; infinity: no limit.
  double omega_max = std::numeric_limits<double>::infinity();
  double alpha_max = std::numeric_limits<double>::infinity();
  /// J_theta's weights on omega^2 [1/rad^2 ...] and alpha^2 (> 0); J_theta adds to the problem's J.
  double rate_weight = 0.0, acceleration_weight = 1.0;
  /// The rim speed limit s [m/s] of every wheel (infinity: none) on the circle of radius rho [m]
  /// around the centre where the wheels sit, whatever their angles.
  double wheel_speed_max = std::numeric_limits<double>::infinity();
  double base_radius = 0.0;
  /// The layout, where the heading is held constant (goal == start, both rates 0, winding 0): the
  /// angles beta_i [rad] of the wheels on that circle from the robot's forward axis, each driving
  /// along the circle's tangent, d_i = (-sin(beta_i + theta), cos(beta_i + theta)): each wheel's
  /// exact rim speed |d_i . v| <= wheel_speed_max replaces the bound for any layout. Empty: any.
  std::vector<double> wheel_angles;
  /// The heading the translation is planned and certified for (x(t) of this trajectory is theta(t),
  /// y(t) unused); empty: solve() plans it.
  std::shared_ptr<const Trajectory> plan;

  /// theta(tf) reached: goal by the shorter turn from start, plus `winding` turns [rad].
  double goal_unwrapped() const;
  /// The largest |omega| the wheels leave [rad/s]: min(omega_max, wheel_speed_max / base_radius).
  double rate_limit() const;
  /// Wheel i's drive direction d_i at the constant heading `start` (wheel_angles).
  Eigen::Vector2d wheel_direction(std::size_t i) const;
};

}  // namespace omnitraj
