#pragma once

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/plan/engine.hpp>
#include <omnitraj/plan/hint.hpp>
#include <omnitraj/plan/rung.hpp>
#include <omnitraj/plan/start.hpp>
#include <omnitraj/plan/status.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <string>
#include <vector>

namespace omnitraj {

/// One distinct certified local optimum met by the global search.
struct LocalOptimum {
  double cost = 0.0;
  Trajectory trajectory;
  /// Per obstacle, then per wall: +1 if it lies to the left of the motion at the closest approach, -1 if to the right.
  std::vector<int> sides;
};

/// What a solve returns: always a trajectory (the best point reached) and its certificate.
struct Result {
  Status status = Status::numerical_error;
  /// The trajectory; its x_coeffs() and y_coeffs() are the paper's a_m and b_m (eqs. 12-13).
  Trajectory trajectory;
  /// J (eq. 2) of the trajectory, exact.
  double cost = 0.0;
  /// Exact worst margins of every constraint over [0, tf] and the boundary residual.
  Certificate certificate;
  /// The engine whose local solve produced the trajectory (Engine::sqp or Engine::ipopt);
  /// Engine::automatic where none ran (proven infeasible before any solve).
  Engine engine = Engine::automatic;
  /// Where that local solve started (Start::none where none ran).
  Start start = Start::none;
  /// Which rung of the Planner's ladder the plan is of (Planner::plan); Rung::goal for solve().
  Rung rung = Rung::goal;
  /// The engines' iterations, summed over every local solve of the call (starting points, degrees,
  /// nodes, an SQP run before Ipopt took over).
  int iterations = 0;
  /// Wall time of the solve [s], set-up and certificate included.
  double solve_time = 0.0;
  /// The engine's own word on how it stopped.
  std::string message;
  /// Why the problem failed, where that can be shown; empty on success.
  std::vector<Hint> hints;
  /// Search::global: every distinct local optimum found, cheapest first.
  std::vector<LocalOptimum> optima;

  /// True only for Status::solved, which implies a feasible certificate.
  bool success() const { return status == Status::solved; }
};

}  // namespace omnitraj
