#pragma once

#include "local_solve.hpp"

#include <omnitraj/solver/options.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// Search::global (documented at solve() in solver.hpp): the best certified local optimum over the
/// side assignments of the obstacles and walls the unconstrained optimum crosses, with every distinct one
/// in Result::optima; the local solve from `starts` is one more candidate. At most
/// max_global_solves local solves.
LocalSolve global_search(ReducedNlp& nlp, const Options& options, const std::vector<Eigen::VectorXd>& starts,
                         Deadline deadline);

inline constexpr int max_global_solves = 512;

/// Per obstacle, then per wall: +1 if it lies to the left of the motion at the closest approach (a
/// wall's nearest point then), -1 if to the right.
std::vector<int> passing_sides(const Problem& problem, const Trajectory& trajectory);

}  // namespace omnitraj::detail
