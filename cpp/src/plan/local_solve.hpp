#pragma once

#include "reduced_nlp.hpp"
#include "starting_points.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>

#include <Eigen/Core>

#include <chrono>
#include <vector>

namespace omnitraj::detail {

/// When a call must stop (Options::max_time from its start).
using Deadline = std::chrono::steady_clock::time_point;

/// The deadline max_time [s] after start; Deadline::max() for no limit.
Deadline deadline_after(double max_time, Deadline start);

/// A local solve's result with the point it ended at and the slots' multipliers there (lambda >= 0
/// of the Lagrangian f - lambda'c), for warm starts in the same z-space.
struct LocalSolve {
  Result result;
  Eigen::VectorXd z;
  Eigen::VectorXd multipliers;
};

/// From this many obstacles on, a local solve keeps only those near the path in its NLP and
/// exchanges them as the path moves; exchange_reach: how near, in the largest radius (the robot's
/// included).
inline constexpr int exchange_from = 32;
inline constexpr double exchange_reach = 1.5;

/// In clutter (starting_points.hpp) each start first gets this many iterations.
inline constexpr int race_iterations = 40;

/// The engine (local_engine.hpp) from each start in turn until one solves; the best attempt
/// (better()) is returned, with the iterations of all of them and its start's kind in
/// Result::start. In clutter each start gets race_iterations first and the best of them, where
/// none solved, the rest of max_iterations. No validation, no timing, no hints: the callers add those.
LocalSolve solve_local(const Options& options, ReducedNlp& nlp, StartingPoints& starts, Deadline deadline);
/// solve_local from the listed starts, all of one kind.
LocalSolve solve_local(const Options& options, ReducedNlp& nlp, std::vector<Eigen::VectorXd> starts, Start kind,
                       Deadline deadline);

/// Solved beats unsolved, then the lower cost among solved ones, the larger worst margin (less
/// violation) among unsolved ones.
bool better(const Result& a, const Result& b);

}  // namespace omnitraj::detail
