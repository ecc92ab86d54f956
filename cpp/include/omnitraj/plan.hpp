#pragma once

/// omnitraj's planning layer: solve() and Planner on the reduced NLP with the own SQP engine,
/// starting points, proofs of infeasibility, the global search. Eigen only (target omnitraj::plan),
/// so that firmware can plan on board; <omnitraj/omnitraj.hpp> adds the Ipopt engine.

#include <omnitraj/trajectory.hpp>

#include <omnitraj/plan/engine.hpp>
#include <omnitraj/plan/hint.hpp>
#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/planner.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/plan/rung.hpp>
#include <omnitraj/plan/solve.hpp>
#include <omnitraj/plan/start.hpp>
#include <omnitraj/plan/status.hpp>
