#pragma once

#include "local_solve.hpp"

#include <omnitraj/solver/options.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/solver/result.hpp>

#include <vector>

namespace omnitraj::detail {

/// Plain reasons why a solve failed: every violated constraint; what the problem's data prove
/// impossible (the distance against vmax * tf, the end speeds against vmax, a rest-to-rest move
/// against amax * tf^2 / 4); and what a probe solve shows would help (a higher degree, a longer
/// tf with the smallest one found). Call it for failed results only.
std::vector<Hint> diagnose(const Problem& problem, const Options& options, const Result& result, Deadline deadline);

}  // namespace omnitraj::detail
