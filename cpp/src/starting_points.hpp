#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/problem.hpp>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace omnitraj::detail {

/// An obstacle's closest approach along a path: at tau, at distance from its centre [m].
struct Closest {
  double tau, distance;
  Eigen::Vector2d centre;
  double radius;
};

/// Each obstacle's closest approach along the path, exact, in the order of problem.obstacles.
std::vector<Closest> closest_approaches(const Trajectory& path, const Problem& problem);

/// A point the path should pass through at a normalized time: (tau, point [m]).
using Anchor = std::pair<double, Eigen::Vector2d>;

/// The optimum of cost + mu/2 sum |p(tau_i) - w_i|^2: the cheapest path through anchor points,
/// softly, so that too many anchors for a low degree still give a least-squares compromise.
Eigen::VectorXd through_anchors(const ReducedNlp& nlp, const std::vector<Anchor>& anchors);

/// Starting points for a solve without a user's guess, least violating first: the unconstrained
/// optimum, that path pushed out of the obstacles it crosses (if any), and that path bent to
/// each side of the motion by a bump 16 tau^2 (1 - tau)^2 h (which keeps all eight boundary
/// conditions), with h just large enough to clear every obstacle it crosses on that side.
std::vector<Eigen::VectorXd> starting_points(const ReducedNlp& nlp, const Problem& problem);

}  // namespace omnitraj::detail
