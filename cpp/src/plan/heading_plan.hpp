#pragma once

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <chrono>

namespace omnitraj::detail {

/// The heading as a problem of its own: theta as x(t), y(t) = 0, `rate` [rad/s] as vmax and
/// alpha_max as amax, J_theta as J (Q = diag(0, 0, rate_weight, 0), R = acceleration_weight I2), so
/// that its plan and certificate are the paper's own, exact, for |omega| and |alpha|.
Problem heading_problem(const Problem& p, double rate);

/// The heading's plan for the problem: its one-axis problem at `rate` solved from `guess` (null:
/// the default starts), for a call started at `started`.
Result solve_heading(const Problem& p, double rate, const Options& options, const Trajectory* guess,
                     std::chrono::steady_clock::time_point started);

/// J_theta [rad^2 / s^3, weighted] of a heading plan for the problem.
double heading_cost(const Problem& p, const Trajectory& theta);

/// The problem with its heading's plan the polynomial theta0 + omega0 t + alpha t^2 / 2 over tf
/// (theta0, omega0: the heading's start), its goal angle and rate where that plan ends: the heading
/// of a move the Planner makes up (alpha = 0: it coasts; alpha = -omega0 / tf: it comes to rest).
Problem with_simple_heading(Problem p, double alpha);

/// solve() of a validated problem whose heading has no plan yet (Heading): the heading planned
/// first, then the path for it; where the wheels' limit leaves the path no certified plan, the
/// heading again with its turn rate held to a half, then a quarter, of what the wheels allow.
Result solve_with_heading(const Problem& problem, const Options& options, const Trajectory* guess,
                          std::chrono::steady_clock::time_point started);

}  // namespace omnitraj::detail
