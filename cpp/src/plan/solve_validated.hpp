#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <chrono>

namespace omnitraj::detail {

/// solve() (solver.hpp) of a problem, options and guess already validated, for a call started at
/// `started` (Options::max_time counts from it): the proofs of infeasibility, then the local or
/// global search from the guess (null: the default starting points), the degree continuation and
/// the diagnosis; with the point and multipliers it ended at, for warm starts.
LocalSolve solve_validated(const Problem& problem, const Options& options, const Trajectory* guess,
                           std::chrono::steady_clock::time_point started);

/// The result of a call whose input was rejected, in the firmware profile (invalid_input.hpp):
/// Status::invalid_input, the message "field: reason" (the misuse taken), a trajectory at rest.
Result misuse_result();

}  // namespace omnitraj::detail
