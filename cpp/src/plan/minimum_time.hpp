#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/solve.hpp>
#include <omnitraj/trajectory/problem.hpp>

namespace omnitraj::detail {

/// minimum_time() (solver.hpp) without validation, stopping at a deadline: the bisection on tf
/// that the public function and the diagnosis share.
MinimumTime shortest_tf(const Problem& problem, const Options& options, double tf_tolerance, Deadline deadline);

}  // namespace omnitraj::detail
