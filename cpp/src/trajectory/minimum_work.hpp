#pragma once

#include <omnitraj/trajectory/certificate.hpp>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace omnitraj::detail {

/// What constraint_minimum works in, made before it runs: each part's restriction to its window
/// (empty for a part over the whole of [0, 1]), the restricted derivatives, g, and an
/// IntervalMinimizer per degree of g. constraint_minimum() makes one for each call; Certifier
/// keeps one per constraint, so that certifying allocates nothing.
struct MinimumWork {
  std::vector<Eigen::MatrixXd> restrict;  // per part
  Eigen::VectorXd px, py, g;
  std::vector<std::unique_ptr<IntervalMinimizer>> minimizers;  // by g's degree, made where needed

  /// For the spec's parts and trajectories of `degree`.
  MinimumWork(const ConstraintSpec& spec, int degree);
};

/// constraint_minimum in the work space made for the spec and the trajectory's degree.
Extremum constraint_minimum(const ConstraintSpec& spec, const Trajectory& trajectory, MinimumWork& work);

}  // namespace omnitraj::detail
