#pragma once

#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <string>
#include <vector>

namespace omnitraj {

/// The relative margin (of r^2, vmax^2, amax^2) and boundary residual (of the problem's size) down
/// to which a constraint counts as met: Ipopt converges to 1e-10, leaving room for rounding.
inline constexpr double feasibility_tolerance = 1e-9;

/// The worst value of one constraint over the whole interval [0, tf], from its exact extrema.
struct ConstraintMargin {
  std::string name;                                   ///< "obstacle 0", "wall 1", "bound xmin", "velocity", ...
  ConstraintKind kind = ConstraintKind::obstacle;
  int index = -1;                                     ///< the obstacle's, wall's or bound side's index; -1 for a limit
  /// min over t of d^2 - r^2 [m^2] (eq. 11; d to a wall's segment, r its clearance), vmax^2 - |v|^2
  /// [m^2/s^2] (eq. 6), amax^2 - |a|^2 [m^2/s^4] (eq. 7) or the distance inside a bound [m]; the
  /// radii and clearances include the robot's. NaN where the extrema cannot be computed (a
  /// trajectory too large for double precision).
  double margin = 0.0;
  double scale = 1.0;                                 ///< r^2 (largest over [0, tf]), vmax^2, amax^2 or the bounds' size [m]: the margin's unit
  double time = 0.0;                                  ///< where the minimum is taken [s]
  /// margin / scale: >= 0 where the constraint holds.
  double relative_margin() const { return margin / scale; }
};

/// Proof of feasibility (or its refutation) for a trajectory: every constraint's exact worst
/// margin over [0, tf] and the boundary conditions' residual.
struct Certificate {
  std::vector<ConstraintMargin> constraints;
  /// Largest residual of the boundary conditions (eqs. 3-4, and the boundary accelerations where
  /// given), relative to the problem's size.
  double boundary_error = 0.0;

  /// True when every relative margin is >= -tolerance and the boundary error is <= tolerance.
  bool feasible(double tolerance = feasibility_tolerance) const;
  /// The constraint with the smallest relative margin (a NaN one first), or nullptr when there are none.
  const ConstraintMargin* worst() const;
};

/// The certificate of a trajectory for a problem: exact minima over [0, tf] of every constraint
/// polynomial, from the real roots of its derivative (IntervalMinimizer).
Certificate certify(const Problem& problem, const Trajectory& trajectory);

/// The exact minimum of one constraint's g over tau in [0, 1] for a trajectory (its candidates:
/// each part's critical points where the part applies, and the parts' ends): value NaN where the
/// extrema cannot be computed.
Extremum constraint_minimum(const ConstraintSpec& spec, const Trajectory& trajectory);

/// The size the boundary error is relative to: the largest of the positions, velocity * tf,
/// acceleration * tf^2 and the start-goal distance [m], at least 1e-300 so that a motionless
/// problem still divides.
double problem_size(const Problem& problem);

/// max over t in [0, tf] of |d^k/dt^k (x, y)| [m/s^k], exact: k = 1 gives the peak speed; k >= 0
/// (InvalidInput otherwise).
double peak_norm(const Trajectory& trajectory, int k);

}  // namespace omnitraj
