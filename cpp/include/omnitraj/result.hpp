#pragma once

#include <omnitraj/certificate.hpp>
#include <omnitraj/status.hpp>
#include <omnitraj/trajectory.hpp>

#include <string>
#include <vector>

namespace omnitraj {

/// A plain reason why a problem failed, found only where it can be shown (Options::diagnose).
struct Hint {
  /// A stable identifier: "violated_constraint", "distance_exceeds_vmax_tf",
  /// "endpoint_speed_exceeds_vmax", "rest_to_rest_exceeds_amax", "higher_degree_solves",
  /// "longer_tf_solves", "iteration_limit", "time_limit"; "no_plain_reason" when none of them applies.
  std::string code;
  /// The reason in words, with its numbers.
  std::string message;
  /// The number the hint is about (a margin, the smallest tf [s], a degree); NaN where none.
  double value = 0.0;
};

/// One distinct local optimum met by the global search.
struct LocalOptimum {
  Status status = Status::numerical_error;
  double cost = 0.0;
  Trajectory trajectory;
  /// Per obstacle: +1 if it lies to the left of the motion at the closest approach, -1 if to the right.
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
  /// Ipopt's iterations, summed over every local solve of the call (starting points, degrees, nodes).
  int iterations = 0;
  /// Wall time of the solve [s], set-up and certificate included.
  double solve_time = 0.0;
  /// Ipopt's own word on how it stopped.
  std::string message;
  /// Why the problem failed, where that can be shown; empty on success.
  std::vector<Hint> hints;
  /// Search::global: every distinct local optimum found, cheapest first.
  std::vector<LocalOptimum> optima;

  /// True only for Status::solved, which implies a feasible certificate.
  bool success() const { return status == Status::solved; }
};

}  // namespace omnitraj
