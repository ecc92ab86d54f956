#pragma once

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace omnitraj {

/// A limit that is not imposed.
inline constexpr double no_limit = std::numeric_limits<double>::infinity();

/// A circular obstacle: centre (x, y) [m] and radius [m] (paper Assumption 3, eq. 11).
struct Obstacle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/// The optimal control problem of the paper (eqs. 2-7), to be solved over polynomials of a degree.
struct Problem {
  /// State (x, y, vx, vy) at t = 0 [m, m, m/s, m/s] (eq. 3).
  Eigen::Vector4d start = Eigen::Vector4d::Zero();
  /// State (x, y, vx, vy) at t = tf [m, m, m/s, m/s] (eq. 4).
  Eigen::Vector4d goal = Eigen::Vector4d::Zero();
  /// Duration tf [s].
  double tf = 1.0;
  /// Circles to stay out of at every t in [0, tf] (eq. 11).
  std::vector<Obstacle> obstacles;
  /// Speed limit |v| <= vmax [m/s] (eq. 6); no_limit to leave it out.
  double vmax = no_limit;
  /// Acceleration limit |a| <= amax [m/s^2] (eq. 7); no_limit to leave it out.
  double amax = no_limit;
  /// State weight in J (eq. 2), symmetric positive semi-definite; the paper's I4 (eq. 8). It weighs
  /// X - X_ref with X_ref = (start position, 0, 0): the position is measured from the start, so a
  /// plan does not depend on where the map's origin is (the paper starts at the origin, Assumption 2).
  Eigen::Matrix4d Q = Eigen::Matrix4d::Identity();
  /// Control weight in J (eq. 2), symmetric positive definite; the paper's I2 (eq. 8).
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  /// Polynomial degree n of x(t) and y(t) (eqs. 12-13), min_degree() <= n <= max_degree.
  int degree = 4;
  /// The robot's radius [m], >= 0: every obstacle counts as its radius plus this one.
  double robot_radius = 0.0;
  /// Acceleration (ax, ay) at t = 0 [m/s^2]; none (the default): free, as in the paper. Given, it is
  /// met exactly, which takes one more coefficient per axis.
  std::optional<Eigen::Vector2d> start_acceleration;
  /// Acceleration (ax, ay) at t = tf [m/s^2]; none: free. Given, as start_acceleration.
  std::optional<Eigen::Vector2d> goal_acceleration;

  /// The lowest degree the boundary conditions leave a free coefficient at: 4, plus one for each
  /// boundary acceleration given.
  int min_degree() const { return 4 + start_acceleration.has_value() + goal_acceleration.has_value(); }

  /// The largest degree accepted: the reported coefficients a_m = alpha_m / tf^m stay within double
  /// range for every tf in [min_tf, max_tf], and the colleague matrices (order 2n - 1) stay small.
  static constexpr int max_degree = 32;
  /// The magnitudes accepted, in SI units: positions, velocities, radii, limits and weights at
  /// most max_magnitude, radii and limits at least min_magnitude, tf in [min_tf, max_tf] [s]. Within
  /// them, squares and the powers tf^(+-2n) in the NLP stay far from overflow and underflow.
  static constexpr double max_magnitude = 1e9;
  static constexpr double min_magnitude = 1e-9;
  static constexpr double min_tf = 1e-3;
  static constexpr double max_tf = 1e6;
};

/// Throws InvalidInput naming the first field out of its domain; returns if the problem is valid.
/// A start or goal inside an obstacle is valid input, for which a solve returns Status::infeasible.
void validate(const Problem& problem);

}  // namespace omnitraj
