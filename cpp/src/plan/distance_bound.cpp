#include "distance_bound.hpp"

#include "portable_math.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>

#include <algorithm>
#include <cmath>

namespace omnitraj::detail {

bool stays_farther(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                   const Eigen::Ref<const Eigen::VectorXd>& x1, const Eigen::Ref<const Eigen::VectorXd>& y1,
                   const Eigen::Vector2d& a, const Eigen::Vector2d& b, double distance, int pieces, int halvings) {
  const double speed = portable::hypot(x1.cwiseAbs().sum(), y1.cwiseAbs().sum());
  const Eigen::Vector2d d = b - a;
  const auto gap = [&](double tau) {  // the path's distance at tau
    const Eigen::Vector2d p(cheb::evaluate(x, tau), cheb::evaluate(y, tau));
    const double s = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - a - s * d).norm();
  };
  // Each piece [centre - half, centre + half] clears where its centre's distance less how far the
  // path moves in half a piece exceeds `distance`; one that does not is halved while its centre
  // lies beyond `distance` (a centre within proves the bound fails), depth first.
  struct Piece {
    double centre, half;
    int halvings;
  };
  Piece stack[max_halvings + 1];  // depth first: one pending half a level, two at the deepest
  halvings = std::min(halvings, max_halvings);
  for (int i = 0; i < pieces; ++i) {
    int top = 0;
    stack[top++] = {(i + 0.5) / pieces, 0.5 / pieces, 0};
    while (top > 0) {
      const Piece piece = stack[--top];
      const double at = gap(piece.centre);
      if (at - speed * piece.half > distance) continue;
      if (!(at > distance) || piece.halvings == halvings) return false;
      const double quarter = 0.5 * piece.half;
      stack[top++] = {piece.centre + quarter, quarter, piece.halvings + 1};
      stack[top++] = {piece.centre - quarter, quarter, piece.halvings + 1};
    }
  }
  return true;
}

}  // namespace omnitraj::detail
