#pragma once

#include <string>

namespace omnitraj {

/// The outcome of a solve. Only `solved` promises a certified feasible, locally optimal trajectory.
enum class Status {
  solved,           ///< converged, and the exact certificate shows every constraint holds
  infeasible,         ///< proven: a hint carries the proof (Result::hints); the result holds the least-violating trajectory
  no_solution_found,  ///< the engine stopped at a point of local infeasibility and nothing proves the problem infeasible
  max_iterations,   ///< the iteration limit was reached first
  time_limit,       ///< the wall-time limit (Options::max_time) was reached first
  uncertified,      ///< the optimizer converged, but the exact certificate found a violation
  numerical_error,  ///< the optimizer stopped on a numerical failure
  invalid_input,    ///< misuse, in the firmware profile alone (elsewhere InvalidInput is thrown): Result::message names the field and the reason
};

/// The status's name: "solved", "infeasible", "no_solution_found", "max_iterations", ...
std::string to_string(Status status);

}  // namespace omnitraj
