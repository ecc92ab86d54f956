#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <chrono>
#include <vector>

namespace omnitraj::detail {

/// Search::global (documented at solve() in solve.hpp): the best certified local optimum over the
/// side assignments of the obstacles and walls the unconstrained optimum crosses, with every distinct one
/// in Result::optima; `first`, a local solve made before (from the default starting points), which
/// took first_time, is one more candidate. At most max_global_solves local solves. In clutter
/// (starting_points.hpp) the candidates are instead `first` and local solves from further ways
/// through the field found on a grid (roadmap.hpp, clutter_ways in all), each given first_time, so
/// that the search costs about two local solves however many obstacles there are.
LocalSolve global_search(ReducedNlp& nlp, const Options& options, LocalSolve first,
                         std::chrono::steady_clock::duration first_time, Deadline deadline);

inline constexpr int max_global_solves = 512;
inline constexpr int clutter_ways = 3;

/// Per obstacle, then per wall: +1 if it lies to the left of the motion at the closest approach (a
/// wall's nearest point then), -1 if to the right.
std::vector<int> passing_sides(const Problem& problem, const Trajectory& trajectory);

}  // namespace omnitraj::detail
