#pragma once

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <optional>
#include <utility>

namespace omnitraj {

/// Replanning at control rate: plan() again and again from the robot's measured state as the
/// world moves, each replan warm-started from the last certified plan.
///
/// The first plan() solves cold. Each later one takes the last certified plan advanced to now
/// (Trajectory::tail at the time since it started: the sum of the `elapsed` of the calls since),
/// fitted to the new problem's start state, tf and degree, and refines it by sequential quadratic
/// programming from the last plan's multipliers (a trust region and a dense QP of its own), which
/// near the previous optimum converges in one to three Newton steps. Where it does not converge or
/// certify in a few, the rest of Options::max_time goes to a cold solve of the problem as given
/// (solve(problem): without the start acceleration filled in below, which takes free coefficients
/// and could fail where the given problem solves). Every result passes the same certificate as
/// solve()'s. A start acceleration left unset is filled in from the last plan (when the degree
/// leaves room for it, Problem::min_degree), so the command does not step at each replan. Either
/// horizon is the caller's tf: a fixed arrival time (tf shrinking by elapsed) or a receding one.
/// Keeps the last plan and its multipliers; one Planner per thread.
class Planner {
 public:
  /// The options a Planner uses unless given its own: no diagnosis (a loop needs the answer, not
  /// the reasons) and a wall-time limit of 50 ms per plan, so one bad step cannot stall the loop.
  static Options default_options();

  explicit Planner(Options options = default_options());

  /// Plans for the problem (its start the robot's state now); elapsed [s]: the time since the
  /// previous call (ignored on the first). Throws InvalidInput for misuse; the outcome is the status.
  Result plan(const Problem& problem, double elapsed = 0.0);

  /// The last certified plan: what the robot follows while a replan fails. Empty before one.
  const std::optional<Result>& last_success() const { return last_success_; }
  /// The time since last_success's t = 0 [s].
  double age() const { return age_; }
  const Options& options() const { return options_; }
  /// Options for the plans from now on (for example a longer max_time for the first plan, made
  /// at rest before the robot starts); validated by the next plan().
  void set_options(Options options) { options_ = std::move(options); }
  /// Forgets the last plan: the next plan() solves cold.
  void reset();

 private:
  Options options_;
  std::optional<Result> last_success_;
  Eigen::VectorXd multipliers_;  // of last_success's slots
  double age_ = 0.0;
  bool started_ = false;
};

}  // namespace omnitraj
