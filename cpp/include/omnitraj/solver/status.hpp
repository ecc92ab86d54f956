#pragma once

#include <string>

namespace omnitraj {

/// The outcome of a solve. Only `solved` promises a certified feasible, locally optimal trajectory.
enum class Status {
  solved,           ///< converged, and the exact certificate shows every constraint holds
  infeasible,       ///< no feasible point found: the result holds the least-violating trajectory
  max_iterations,   ///< the iteration limit was reached first
  time_limit,       ///< the wall-time limit (Options::max_time) was reached first
  uncertified,      ///< the optimizer converged, but the exact certificate found a violation
  numerical_error,  ///< the optimizer stopped on a numerical failure
};

/// "solved", "infeasible", "max_iterations", "time_limit", "uncertified" or "numerical_error".
std::string to_string(Status status);

}  // namespace omnitraj
