#pragma once

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <limits>
#include <string>
#include <vector>

namespace omnitraj {

/// Which family a constraint belongs to; the last three are the heading's (Heading): |omega| within
/// the rate limit, |alpha| within alpha_max, and the rim speed |v| + rho |omega| within the wheels'.
enum class ConstraintKind { obstacle, velocity, acceleration, wall, bound, heading_rate, heading_acceleration, wheel_speed };

/// One part of a constraint: where it applies and its time-varying terms, as Chebyshev series in
/// sigma = (tau - lo) / (hi - lo) on [0, 1] (chebyshev.hpp).
struct ConstraintPart {
  /// The part applies for tau in [lo, hi] (a path that an obstacle follows ends inside [0, 1]).
  double lo = 0.0, hi = 1.0;
  /// S of the quadratic term: the identity for a circle, n n' (n the unit normal) for a wall's line.
  Eigen::Matrix2d metric = Eigen::Matrix2d::Identity();
  /// The centre c(sigma) [m / s^k], a moving obstacle's, and the offset o(sigma) (-r(sigma)^2 [m^2]
  /// for a circle of radius r, vmax^2 for the speed limit, ...).
  Eigen::VectorXd centre_x = Eigen::VectorXd::Zero(1), centre_y = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(1);
  /// A wall's parts apply only where the position's projection on its line a + s d has s in
  /// [s_low, s_high]: the line in [0, 1] between its end circles at s <= 0 and s >= 1.
  Eigen::Vector2d segment_start = Eigen::Vector2d::Zero(), segment_direction = Eigen::Vector2d::Zero();
  double s_low = -std::numeric_limits<double>::infinity(), s_high = std::numeric_limits<double>::infinity();

  /// Whether the part applies at tau for the robot's position there [m].
  bool applies(double tau, const Eigen::Vector2d& position) const;
};

/// One constraint g(tau) >= 0 for all tau in [0, 1], in one form for every family:
///   g(tau) = weight (q - c)' S (q - c) + linear . q + offset,  q = d^k p / dtau^k at tau,
/// with c, S and offset those of the part that applies at tau; p = (x, y) in normalized time. An
/// obstacle (k = 0, weight 1, offset -r^2, r its radius plus the robot's, growing with t; eq. 11 with
/// the centre moving, eq. 5); the speed limit (k = 1, weight -tf^-2, offset vmax^2; eq. 6) and
/// the acceleration limit (k = 2, weight -tf^-4, offset amax^2; eq. 7); a wall (k = 0, its line
/// with S = n n' and its two end circles, offset -(clearance + robot radius)^2); a side of the
/// bounds (k = 0, weight 0, linear +-e, offset -+ the bound shrunk by the robot's radius); the
/// heading's rate and acceleration limits (weight 0, offset limit^2 - omega(t)^2 or - alpha(t)^2:
/// the planned heading's alone) and the wheels' (k = 1, weight -tf^-2, offset (s -+ rho omega(t))^2).
/// The heading's appear where Problem::heading has its plan.
struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::obstacle;
  int index = -1;          ///< the obstacle's or wall's index, the bound side's (0..3: xmin, ymin, xmax, ymax); -1 for a limit
  int order = 0;           ///< k, the derivative of the position it constrains
  double weight = 1.0;     ///< [1 / s^(2k)]
  Eigen::Vector2d linear = Eigen::Vector2d::Zero();
  /// r^2 (a growing obstacle's largest, at tf), vmax^2, amax^2, (clearance + robot radius)^2 or, for a
  /// bound side, the bounds' larger side [m]: the size margins are judged against.
  double scale = 1.0;
  std::vector<ConstraintPart> parts;

  /// "obstacle 2", "velocity", "acceleration", "wall 1", "bound xmin", "heading rate", "heading
  /// acceleration", "wheel speed" (any layout; index -1: s - rho omega, -2: s + rho omega) or "wheel 0"
  /// (a layout's, Heading::wheel_angles).
  std::string name() const;
  /// g(tau) from q = d^k p / dtau^k at tau, by the part that applies there (position: p(tau) [m]).
  double value(double tau, const Eigen::Vector2d& q, const Eigen::Vector2d& position) const;
};

/// The constraints of a problem: one per obstacle, one per wall, one per side of the bounds, then
/// the speed and acceleration limits that are set.
std::vector<ConstraintSpec> constraint_specs(const Problem& problem);

/// The length of constraint_polynomial's series for k-th derivative series of `length` values.
Eigen::Index constraint_length(const ConstraintSpec& spec, const ConstraintPart& part, Eigen::Index length);

/// Writes one part's g as a Chebyshev series in sigma into out (constraint_length values) from the
/// series dx, dy of d^k x / dtau^k and d^k y / dtau^k in sigma, equally long (the derivatives
/// restricted to the part's interval). Never allocates.
void constraint_polynomial(const ConstraintSpec& spec, const ConstraintPart& part, const Eigen::Ref<const Eigen::VectorXd>& dx,
                           const Eigen::Ref<const Eigen::VectorXd>& dy, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace omnitraj
