#pragma once

#include <omnitraj/certificate.hpp>
#include <omnitraj/status.hpp>
#include <omnitraj/trajectory.hpp>

#include <string>

namespace omnitraj {

/// What a solve returns: always a trajectory (the best point reached) and its certificate.
struct Result {
  Status status = Status::numerical_error;
  /// The trajectory; its x_coeffs() and y_coeffs() are the paper's a_m and b_m (eqs. 12-13).
  Trajectory trajectory;
  /// J (eq. 2) of the trajectory, exact.
  double cost = 0.0;
  /// Exact worst margins of every constraint over [0, tf] and the boundary residual.
  Certificate certificate;
  /// Ipopt's iteration count.
  int iterations = 0;
  /// Wall time of the solve [s], set-up and certificate included.
  double solve_time = 0.0;
  /// Ipopt's own word on how it stopped.
  std::string message;

  /// True only for Status::solved, which implies a feasible certificate.
  bool success() const { return status == Status::solved; }
};

}  // namespace omnitraj
