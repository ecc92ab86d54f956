#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/problem.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// Starting points for a solve without a user's guess, least violating first: the unconstrained
/// optimum, that path pushed out of the obstacles it crosses (if any), and that path bent to
/// each side of the motion by a bump 16 tau^2 (1 - tau)^2 h (which keeps all eight boundary
/// conditions), with h just large enough to clear every obstacle it crosses on that side.
std::vector<Eigen::VectorXd> starting_points(const ReducedNlp& nlp, const Problem& problem);

}  // namespace omnitraj::detail
