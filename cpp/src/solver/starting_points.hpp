#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// How far from an obstacle's centre a starting path is sent past it, in radii: outside, with room
/// for the path's bend between such points.
inline constexpr double anchor_clearance = 1.2;

/// An obstacle's closest approach along a path: at tau, at distance from its centre [m].
struct Closest {
  double tau, distance;
  Eigen::Vector2d centre;
  double radius;
};

/// Each obstacle's closest approach along the path, exact, in the order of problem.obstacles.
std::vector<Closest> closest_approaches(const Trajectory& path, const Problem& problem);

/// Starting points for a solve without a user's guess, least violating first: the unconstrained
/// optimum, that path pushed out of the obstacles it crosses (if any), and that path bent to
/// each side of the motion (ReducedNlp::bend), just far enough to clear every obstacle it crosses
/// on that side.
std::vector<Eigen::VectorXd> starting_points(const ReducedNlp& nlp);

}  // namespace omnitraj::detail
