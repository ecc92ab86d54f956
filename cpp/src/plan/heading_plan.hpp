#pragma once

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <chrono>

namespace omnitraj::detail {

/// solve() of a validated problem whose heading has no plan yet (Heading): the heading planned
/// first, then the path for it; where the wheels' limit leaves the path no certified plan, the
/// heading again with its turn rate held to a half, then a quarter, of what the wheels allow.
Result solve_with_heading(const Problem& problem, const Options& options, const Trajectory* guess,
                          std::chrono::steady_clock::time_point started);

}  // namespace omnitraj::detail
