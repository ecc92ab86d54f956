#include "distance_bound.hpp"

#include "portable_math.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>

#include <algorithm>
#include <cmath>

namespace omnitraj::detail {

bool stays_farther(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                   const Eigen::Ref<const Eigen::VectorXd>& x1, const Eigen::Ref<const Eigen::VectorXd>& y1,
                   const Eigen::Vector2d& a, const Eigen::Vector2d& b, double distance, int pieces) {
  const double reach = 0.5 * portable::hypot(x1.cwiseAbs().sum(), y1.cwiseAbs().sum()) / pieces;
  const Eigen::Vector2d d = b - a;
  for (int i = 0; i < pieces; ++i) {
    const double tau = (i + 0.5) / pieces;
    const Eigen::Vector2d p(cheb::evaluate(x, tau), cheb::evaluate(y, tau));
    const double s = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    if (!((p - a - s * d).norm() - reach > distance)) return false;
  }
  return true;
}

}  // namespace omnitraj::detail
