#pragma once

/// omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots.
/// The light layer (<omnitraj/trajectory.hpp>) and the solver layer on Ipopt (target omnitraj::omnitraj).

#include <omnitraj/trajectory.hpp>

#include <omnitraj/solver/hint.hpp>
#include <omnitraj/solver/options.hpp>
#include <omnitraj/solver/planner.hpp>
#include <omnitraj/solver/result.hpp>
#include <omnitraj/solver/solver.hpp>
#include <omnitraj/solver/status.hpp>
