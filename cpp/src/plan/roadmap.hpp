#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// Ways through a cluttered field found before the NLP: shortest paths on a grid over the static
/// obstacles, walls and bounds (the robot's radius included), each step's length weighted up near
/// the shapes, so that a way keeps to the middle of its passages. The first is the shortest; each
/// next one avoids the corridors of those before it (another way round). Polylines from the start
/// to the goal position; fewer than `count`, or none, where the grid finds no more (none for a free
/// goal position).
std::vector<std::vector<Eigen::Vector2d>> roadmap_ways(const Problem& problem, int count);

/// A way as a starting point of the NLP: the least squares path of the degree through points
/// along it (ReducedNlp::through_points), each at the time the unconstrained optimum makes the same
/// progress along the chord, so the boundary states stay exact and the timing natural.
Eigen::VectorXd along_way(const ReducedNlp& nlp, const std::vector<Eigen::Vector2d>& way);

}  // namespace omnitraj::detail
