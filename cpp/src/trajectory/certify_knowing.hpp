#pragma once

#include <omnitraj/trajectory/certificate.hpp>

#include <limits>
#include <vector>

namespace omnitraj::detail {

/// A constraint's exact minimum on a single polynomial as its certificate entry holds it: the
/// minimum's value and the time [s] where it lies (constraint_minimum's tau times the duration).
struct KnownMinimum {
  double margin = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not known, to be computed
  double time = 0.0;
};

/// certify() of a single polynomial where the exact minima of some constraints are known already,
/// of the same trajectory: known[j] for constraint_specs' j (known may be shorter than the specs).
Certificate certify_knowing(const Problem& problem, const Trajectory& trajectory, const std::vector<KnownMinimum>& known);

/// The boundary conditions' residual of Certificate::boundary_error, for the problem's trajectory.
double boundary_error(const Problem& problem, const Trajectory& trajectory);

}  // namespace omnitraj::detail
