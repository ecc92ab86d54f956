#pragma once

#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

namespace omnitraj {

/// One of the paper's two simulation scenarios (Table I) with its published solution.
struct PaperScenario {
  int number = 0;
  /// Table I, with r = 0.1 for every obstacle and vmax = 1, amax = 1.5 (not printed in the paper).
  Problem problem;
  /// Published a_0..a_4 (eq. 28 or 38), ascending powers of t.
  Eigen::VectorXd published_x;
  /// Published b_0..b_4 (eq. 29 or 39), ascending powers of t.
  Eigen::VectorXd published_y;
};

/// Scenario 1 or 2 of the paper; throws InvalidInput for any other number.
PaperScenario paper_scenario(int number);

}  // namespace omnitraj
