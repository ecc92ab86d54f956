#pragma once

#include <Eigen/Core>

namespace omnitraj::detail {

/// Halvings stays_farther may make of a piece, each halving the part of the motion's bound it
/// subtracts: 5 take a piece of 16 down to a 512th of [0, 1].
inline constexpr int max_halvings = 5;

/// Whether the path (x(tau), y(tau)), Chebyshev series on [0, 1] with their derivatives (x1, y1),
/// stays farther than `distance` [m] from the segment from a to b (the point a where a == b) over
/// the whole of [0, 1]. A bound, true only where that holds: on each of `pieces` equal pieces the
/// path's distance at the middle less how far it can move over half a piece, with
/// |p'| <= |(sum_k |x1_k|, sum_k |y1_k|)|, a piece where that does not clear halved (at most
/// `halvings` <= max_halvings times) while its middle lies farther. It costs some evaluations of
/// p, against a root finding for the exact minimum; one pass clears shapes a few radii from the
/// path, the halvings those that pass within a fraction of a radius.
bool stays_farther(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                   const Eigen::Ref<const Eigen::VectorXd>& x1, const Eigen::Ref<const Eigen::VectorXd>& y1,
                   const Eigen::Vector2d& a, const Eigen::Vector2d& b, double distance, int pieces = 16,
                   int halvings = 0);

}  // namespace omnitraj::detail
