#pragma once

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <chrono>
#include <optional>
#include <utility>

namespace omnitraj {

/// Replanning at control rate: plan() again and again from the robot's measured state as the
/// world moves, each replan warm-started from the plan the robot follows.
///
/// The first plan() solves cold. Each later one takes the plan followed advanced to now
/// (Trajectory::tail at the time since it started: the sum of the `elapsed` of the calls since),
/// fitted to the new problem's start state, tf and degree, and refines it by sequential quadratic
/// programming from the last plan's multipliers (a trust region and a dense QP of its own), which
/// near the previous optimum converges in one to three Newton steps. Where it does not converge or
/// certify in a few, a cold solve of the problem as given (solve(problem): without the start
/// acceleration filled in below, which takes free coefficients and could fail where the given
/// problem solves) takes the rest of the goal's share of Options::max_time (goal_share).
///
/// Where no plan to the goal certifies, a ladder of fallbacks from the same start, each certified
/// against the same predicted world, in what is left (Result::rung says which one the plan is):
/// the goal reached later (Rung::slipped: tf extended by slip_factor, within slip_share of the
/// budget); a stop at rest anywhere clear of every shape (Rung::stop: Problem::free_goal_position,
/// the end velocity and, where the degree leaves room, acceleration zero, within stop_horizon,
/// within stop_share); where a shape's radius grows (Obstacle::growth: where another robot may be
/// by the next replan), the goal and then the stop against the shapes without their growth
/// (Rung::nominal_goal, Rung::nominal_stop: certified against where the others are predicted); and
/// where none certifies, the move among those tried (with the steps of step_directions, solved
/// and at constant acceleration, each clear of the shapes without their growth until the next
/// replan) and the plan followed so far that keeps the largest exact clearance of the predicted
/// shapes over that horizon, first among those within vmax and amax, then among those clear of
/// the shapes without their growth until the next replan (Rung::evasive: a step's certificate
/// covers the step alone, a failed solve's none; or Rung::last_success where it is the plan
/// followed so far, which goes on). A start outside the problem's bounds (where an evasive move
/// took the robot) widens them to hold it and its braking room, so that the plans back are not
/// proven infeasible. Every certified result passes the same certificate as solve()'s. A start acceleration
/// left unset is filled in from the plan followed (when the degree leaves room for it,
/// Problem::min_degree), so the command does not step at each replan. A problem with a heading
/// (Heading; its start the robot's angle and rate now) has it planned first, warm from the heading
/// followed, and the path for it (solve()'s order); a slipped arrival plans it again for its tf, a
/// stop brakes its rate evenly to rest and an evasive step lets it coast, each certified with the
/// heading's limits and the wheels'. Either horizon is the
/// caller's tf: a fixed arrival time (tf shrinking by elapsed) or a receding one. Keeps the plan
/// followed and its multipliers; one Planner per thread.
class Planner {
 public:
  /// The options a Planner uses unless given its own: no diagnosis (a loop needs the answer, not
  /// the reasons) and a wall-time limit of 50 ms per plan, so one bad step cannot stall the loop.
  static Options default_options();

  /// Of a plan's budget (Options::max_time), the part by which the goal's solves end, then the
  /// slipped arrival's, then the stop's, the nominal goal's and stop's (where a shape grows), then
  /// the evasive steps'; the evasive move is chosen in the rest. The fallbacks run without diagnosis.
  static constexpr double goal_share = 0.45, slip_share = 0.6, stop_share = 0.75, nominal_goal_share = 0.82,
                          nominal_stop_share = 0.88, step_share = 0.95;
  /// Where no stop certifies: steps clear of every shape over the time since the last plan (the
  /// next replan's, presumably), the end point free and the command free to step, at full
  /// acceleration toward one of this many headings, away from the nearest obstacle first; a step
  /// certified over its own horizon is a candidate for the evasive move like the failed solves.
  static constexpr int step_directions = 8;
  /// A slipped arrival's tf: the problem's times this, at least slip_least [s] more.
  static constexpr double slip_factor = 1.5, slip_least = 1.0;
  /// A stop's horizon [s]: twice the time amax needs to stop the start's speed, at least
  /// stop_least [s], at most the problem's tf.
  static constexpr double stop_least = 1.0;

  explicit Planner(Options options = default_options());

  /// Plans for the problem (its start the robot's state now); elapsed [s]: the time since the
  /// previous call (ignored on the first). Throws InvalidInput for misuse; the outcome is the
  /// status and Result::rung.
  Result plan(const Problem& problem, double elapsed = 0.0);

  /// The plan the robot follows: the last certified plan (rung goal, slipped or stop), or an
  /// evasive move adopted after it (Rung::evasive). Empty before the first plan.
  const std::optional<Result>& following() const { return following_; }
  /// The last certified plan. Empty before one.
  const std::optional<Result>& last_success() const { return last_success_; }
  /// The time since following's t = 0 [s].
  double age() const { return age_; }
  const Options& options() const { return options_; }
  /// Options for the plans from now on (for example a longer max_time for the first plan, made
  /// at rest before the robot starts); validated by the next plan().
  void set_options(Options options) { options_ = std::move(options); }
  /// Forgets the plans: the next plan() solves cold.
  void reset();

  /// The stop a plan's ladder tries for a problem: the same start and world, the end position
  /// free, at rest (and at zero acceleration where the degree leaves room), over the stop's horizon;
  /// a heading's rate braked evenly to rest over it.
  static Problem stop_problem(const Problem& problem);

 private:
  // The ladder after the goal failed: the result to return, adopted where it is certified or evasive.
  Result fall_back(const Problem& given, Result goal, std::chrono::steady_clock::time_point started, double elapsed);
  void adopt(Result result, Eigen::VectorXd multipliers);

  Options options_;
  std::optional<Result> following_, last_success_;
  Eigen::VectorXd multipliers_;  // of following's slots, where it is a plan to the goal
  double age_ = 0.0;
  bool started_ = false;
};

}  // namespace omnitraj
