#pragma once

#include <string>

namespace omnitraj {

/// Which rung of the Planner's ladder produced the plan a robot follows (Result::rung): the goal
/// first; where no plan to the goal certifies within the budget, a certified fallback from the
/// same start, in this order; solve() plans for the goal alone.
enum class Rung {
  goal,          ///< the problem as given: the goal at tf
  slipped,       ///< the goal reached later: tf extended, a slipping arrival (certified)
  stop,          ///< a stop at rest anywhere clear of every shape, within a short horizon (certified)
  nominal_goal,  ///< the goal certified against the shapes without their growth (Obstacle::growth)
  nominal_stop,  ///< a stop certified against the shapes without their growth
  evasive,       ///< nothing certified: the move that keeps the largest exact clearance of the predicted shapes
  last_success,  ///< nothing certified, and the plan followed so far keeps the most clearance: it goes on
};

/// The rung's name: "goal", "slipped", "stop", "nominal_goal", "nominal_stop", "evasive", "last_success".
std::string to_string(Rung rung);

}  // namespace omnitraj
