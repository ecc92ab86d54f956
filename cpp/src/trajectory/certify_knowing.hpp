#pragma once

#include <omnitraj/trajectory/certificate.hpp>

#include <vector>

namespace omnitraj::detail {

/// certify() of a single polynomial where the exact minima of some constraints are known already,
/// constraint_minimum's of the same trajectory: known[j] for constraint_specs' j, NaN value where it
/// is to be computed (known may be shorter than the specs).
Certificate certify_knowing(const Problem& problem, const Trajectory& trajectory, const std::vector<Extremum>& known);

}  // namespace omnitraj::detail
