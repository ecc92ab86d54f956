#pragma once

#include <omnitraj/trajectory/heading.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace omnitraj {

/// A limit that is not imposed.
inline constexpr double no_limit = std::numeric_limits<double>::infinity();

/// A circular obstacle (paper Assumption 3, eq. 11, with S_i(X, t) time-varying as eq. 5 allows):
/// at time t its centre is (x + vx t, y + vy t) [m] and its radius radius + growth min(t,
/// growth_until) [m], or, for one that follows a path, its centre is path->position(t) (past the
/// path's duration, its end state continued at its end velocity: Trajectory::position).
struct Obstacle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
  /// Centre velocity [m/s].
  double vx = 0.0;
  double vy = 0.0;
  /// How fast the radius grows [m/s], >= 0: an uncertain prediction widens.
  double growth = 0.0;
  /// Until when the radius grows [s], >= 0; it holds from then on. A robot that replans every
  /// period T among others that may turn keeps out of where one can be by the replan after next
  /// with growth |v| + s (its predicted speed plus the fastest it may go) and growth_until T: a turn
  /// at T moves it at most (|v| + s)(t - T) from its prediction, within the disc until 2T.
  double growth_until = std::numeric_limits<double>::infinity();
  /// The centre's path, for an obstacle that follows one (another robot's plan); null otherwise.
  std::shared_ptr<const Trajectory> path = nullptr;

  /// An obstacle of a radius [m] whose centre follows a trajectory (x, y: its start).
  static Obstacle following(const Trajectory& path, double radius);
  /// Whether the centre or the radius change with time.
  bool moves() const { return path || vx != 0.0 || vy != 0.0 || growth != 0.0; }
  /// The centre at time t [s] -> [m].
  Eigen::Vector2d centre(double t) const;
  /// The radius at time t [s] -> [m].
  double radius_at(double t) const { return radius + growth * std::min(t, growth_until); }
};

/// A line segment from (x1, y1) to (x2, y2) [m] that the robot's centre keeps `clearance` [m] away
/// from (plus the robot's radius); a zero-length wall is a circle of radius clearance.
struct Wall {
  double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0;
  double clearance = 0.0;

  /// The point of the segment nearest p [m] (its one point for a zero-length wall).
  Eigen::Vector2d nearest(const Eigen::Vector2d& p) const;
};

/// The optimal control problem of the paper (eqs. 2-7), to be solved over polynomials of a degree.
struct Problem {
  /// State (x, y, vx, vy) at t = 0 [m, m, m/s, m/s] (eq. 3).
  Eigen::Vector4d start = Eigen::Vector4d::Zero();
  /// State (x, y, vx, vy) at t = tf [m, m, m/s, m/s] (eq. 4).
  Eigen::Vector4d goal = Eigen::Vector4d::Zero();
  /// Duration tf [s].
  double tf = 1.0;
  /// Circles to stay out of at every t in [0, tf] (eq. 11), static or moving.
  std::vector<Obstacle> obstacles;
  /// Segments to keep clear of at every t in [0, tf]: a room's or a corridor's walls.
  std::vector<Wall> walls;
  /// The rectangle (xmin, ymin, xmax, ymax) [m] the robot's centre stays in at every t (shrunk by
  /// the robot's radius); none: no bounds.
  std::optional<Eigen::Vector4d> bounds;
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
  /// The robot's radius [m], >= 0: obstacles grow by it, walls' clearances too, bounds shrink by it.
  double robot_radius = 0.0;
  /// Acceleration (ax, ay) at t = 0 [m/s^2]; none (the default): free, as in the paper. Given, it is
  /// met exactly, which takes one more coefficient per axis.
  std::optional<Eigen::Vector2d> start_acceleration;
  /// Acceleration (ax, ay) at t = tf [m/s^2]; none: free. Given, as start_acceleration.
  std::optional<Eigen::Vector2d> goal_acceleration;
  /// Whether the end position is free: goal's (x, y) is not imposed, only its velocity (and
  /// goal_acceleration where given), and every constraint holds at the end point the plan
  /// chooses as it does along the way (a stop anywhere clear of the shapes). One polynomial only.
  bool free_goal_position = false;
  /// The trajectory's pieces: 1, one polynomial over [0, tf] (the paper's); K >= 2, a route of K
  /// polynomials of the degree, each in its own time, joined with position, velocity and
  /// acceleration continuous (jerk too from degree 7); automatic_segments: as many as the way
  /// round the static shapes needs. More than one needs degree >= 5 (three conditions at each join).
  int segments = 1;
  /// The robot's heading theta(t), planned with the path and certified with its limits and the
  /// wheels' (Heading); none: x(t) and y(t) alone, as in the paper. One polynomial only.
  std::optional<Heading> heading;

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
  /// segments: chosen by the route.
  static constexpr int automatic_segments = 0;
  /// The most pieces accepted.
  static constexpr int max_segments = 256;
};

/// The problem's world from t0 [s] on, for `duration` [s] (tf): every obstacle where and as large as
/// it is at t0 (one that follows a path: the path's tail from t0, or past its end the end state
/// continued), walls, bounds, limits and weights as they are; start and goal as given. What a piece
/// of a route from t0 must keep clear of, in its own time.
Problem time_window(const Problem& problem, double t0, double duration);

/// Throws InvalidInput naming the first field out of its domain; returns if the problem is valid.
/// A start or goal inside an obstacle is valid input, for which a solve returns Status::infeasible.
void validate(const Problem& problem);

}  // namespace omnitraj
