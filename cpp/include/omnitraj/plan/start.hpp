#pragma once

#include <string>

namespace omnitraj {

/// Where the local solve that produced a result started (Result::start): the rungs of solve()'s
/// portfolio, in the order it tries them (solve.hpp).
enum class Start {
  none,           ///< no solve ran: proven infeasible from the data alone
  guess,          ///< the caller's initial guess
  unconstrained,  ///< the optimum of the cost without constraints
  pushed,         ///< the unconstrained optimum pushed out of the shapes it enters
  bent,           ///< the unconstrained optimum bent to one side of the motion
  roadmap,        ///< a way through clutter on a grid of the static shapes
  other_side,     ///< the pushed path with one of the shapes it entered passed on its other side
  space_time,     ///< a way through space and time: past each moving shape before or after it, on either side of the static ones
  global_search,  ///< a node of the global search: the shapes passed on assigned sides
  last_plan,      ///< the Planner's last certified plan, advanced to now
  route,          ///< a route of pieces along the shortest way round the static shapes
};

/// The start's name: "none", "guess", "unconstrained", "pushed", ...
std::string to_string(Start start);

}  // namespace omnitraj
