#pragma once

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace omnitraj {

/// Which family a constraint of the paper belongs to.
enum class ConstraintKind { obstacle, velocity, acceleration };

/// One constraint g(tau) >= 0 for all tau in [0, 1], each of the paper's three families in one form:
///   g(tau) = weight * |p^(k)(tau) - centre|^2 + offset,  p = (x, y) in normalized time tau,
/// an obstacle (k = 0, weight 1, offset -r^2 with r the obstacle's radius plus the robot's; eq. 11), the speed limit (k = 1, weight -tf^-2,
/// offset vmax^2; eq. 6) or the acceleration limit (k = 2, weight -tf^-4, offset amax^2; eq. 7).
struct ConstraintSpec {
  ConstraintKind kind = ConstraintKind::obstacle;
  int index = -1;          ///< the obstacle's index; -1 for a limit
  int order = 0;           ///< k, the derivative of the position it limits
  double weight = 1.0;     ///< [1 / s^(2k)]
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m / s^k]
  double offset = 0.0;     ///< [m^2 / s^(2k)]
  double scale = 1.0;      ///< r^2, vmax^2 or amax^2: the size margins are judged against

  /// "obstacle 2", "velocity" or "acceleration".
  std::string name() const;
};

/// The constraints of a problem: one per obstacle, then the speed and acceleration limits that are set.
std::vector<ConstraintSpec> constraint_specs(const Problem& problem);

/// Writes g as a Chebyshev series in tau (chebyshev.hpp) into out, sized 2 dx.size() - 1, from the
/// Chebyshev series dx, dy of d^k x / dtau^k and d^k y / dtau^k (k = spec.order), equally long.
void constraint_polynomial(const ConstraintSpec& spec, const Eigen::Ref<const Eigen::VectorXd>& dx,
                           const Eigen::Ref<const Eigen::VectorXd>& dy, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace omnitraj
