#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/solve.hpp>
#include <omnitraj/trajectory/problem.hpp>

namespace omnitraj::detail {

/// minimum_time() (solve.hpp) without validation, stopping at a deadline: the bisection on tf
/// that the public function and the diagnosis share; `above` [s]: a tf known to fail, below which
/// none is tried (the diagnosis's failed tf: in a moving world a shorter one may solve, which is
/// not what a longer_tf_solves hint reports).
MinimumTime shortest_tf(const Problem& problem, const Options& options, double tf_tolerance, Deadline deadline,
                        double above = 0.0);

}  // namespace omnitraj::detail
