#pragma once

#include "local_solve.hpp"
#include "reduced_nlp.hpp"
#include "starting_points.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <chrono>
#include <optional>
#include <string>

namespace omnitraj::detail {

/// Ipopt's rung of the portfolio starts from this many of the least violating starting points,
/// each run for at most portfolio_ipopt_iterations: where Ipopt solves what the SQP did not, it
/// converges in tens of iterations, and a run that wanders takes a second of a budget.
inline constexpr int portfolio_ipopt_starts = 3;
inline constexpr int portfolio_ipopt_iterations = 100;

/// solve()'s search for a certified plan of one polynomial (documented at solve() in solve.hpp):
/// rungs of local solves, cheapest first, each tried only where those before it certified nothing:
///   1. the caller's guess, where one is given;
///   2. the engine from the default starting points (starting_points.hpp), and for Search::global
///      the branch and bound (global_search.hpp) after it;
///   3. the engine from the further starting points (further_starting_points), one at a time, each
///      for at most race_iterations (a good start converges in some ten);
///   4. in Engine::automatic with Ipopt built in, where the SQP ran: Ipopt from the
///      portfolio_ipopt_starts least violating of the starts of rungs 2 and 3;
///   5. for Search::local, the global search.
/// Options::portfolio false: the first of 1 and 2 alone.
/// Each rung is a finite list of attempts, so that without a deadline the portfolio ends. run()
/// makes the attempts in turn until one certifies, every one has run or the deadline comes, and a
/// later run() with a later deadline goes on from the next attempt.
class Portfolio {
 public:
  /// The NLP (and the guess, if any) must outlive the portfolio.
  Portfolio(const Options& options, ReducedNlp& nlp, const Trajectory* guess);

  void run(Deadline deadline);

  bool solved() const { return best_.result.success(); }
  /// Whether every attempt of every rung has run (of the first alone, for Options::portfolio false).
  bool exhausted() const { return rung_ >= last_; }
  /// The local solves made so far.
  int attempts() const { return attempts_; }
  /// What is left, in words ("Ipopt from the least violating starts, the global search"); empty
  /// where exhausted.
  std::string rungs_left() const;
  /// The best attempt so far (better()), with the iterations of every attempt in Result::iterations.
  LocalSolve& best() { return best_; }

 private:
  enum Rung { guess, usual, further, ipopt, global, rungs };
  // Makes the next attempt of the current rung; false where the rung has none left.
  bool attempt(Deadline deadline);
  void record(LocalSolve s);
  // The usual and further starting points, least violating first, for Ipopt's rung.
  std::vector<std::pair<Eigen::VectorXd, Start>> least_violating(std::size_t count);

  Options options_;
  ReducedNlp& nlp_;
  const Trajectory* guess_;
  bool ipopt_rung_;
  int rung_, last_;  // the current rung, and the one after the last to run
  std::size_t next_ = 0;  // the next attempt in the rung
  std::optional<StartingPoints> usual_, further_;
  std::vector<std::pair<Eigen::VectorXd, Start>> ipopt_starts_;
  std::chrono::steady_clock::duration usual_time_{};
  LocalSolve best_;
  bool any_ = false;
  int iterations_ = 0, attempts_ = 0;
};

}  // namespace omnitraj::detail
