#include "starting_points.hpp"

#include <omnitraj/constraint.hpp>
#include <omnitraj/extrema.hpp>

#include <algorithm>
#include <cmath>

namespace omnitraj::detail {

std::vector<Eigen::VectorXd> starting_points(const ReducedNlp& nlp, const Problem& problem) {
  const Eigen::VectorXd straight = nlp.unconstrained_optimum();
  std::vector<Eigen::VectorXd> points{straight};
  if (problem.obstacles.empty()) return points;

  const Trajectory path = nlp.trajectory(straight);
  const Eigen::Vector2d chord = problem.goal.head<2>() - problem.start.head<2>();
  const Eigen::Vector2d along = chord.norm() > 0.0 ? Eigen::Vector2d(chord.normalized()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d normal(-along(1), along(0));

  const int n = path.degree();
  IntervalMinimizer minimizer(2 * n);
  Eigen::VectorXd work_x(n + 1), work_y(n + 1), g(2 * n + 1);
  double height[2] = {0.0, 0.0};  // bump needed on the side of +normal and of -normal
  for (const ConstraintSpec& spec : constraint_specs(problem)) {
    if (spec.kind != ConstraintKind::obstacle) continue;
    constraint_polynomial(spec, path.x_normalized(), path.y_normalized(), work_x, work_y, g);
    const Extremum closest = minimizer.minimize(g);
    const double radius = std::sqrt(spec.scale);
    if (closest.value > 0.0) continue;  // the path already clears it
    const double offset = (spec.centre - path.position(closest.tau * problem.tf)).dot(normal);
    // The bump is 16 tau^2 (1 - tau)^2 h at the closest approach; at least a tenth of its peak
    // there, so that obstacles near an end do not ask for an unbounded bend.
    const double shape = std::max(0.1, 16.0 * std::pow(closest.tau * (1.0 - closest.tau), 2));
    height[0] = std::max(height[0], 1.2 * (offset + radius) / shape);
    height[1] = std::max(height[1], 1.2 * (radius - offset) / shape);
  }
  const int nf = nlp.num_free() / 2;
  for (int side = 0; side < 2; ++side) {
    if (height[side] == 0.0) continue;
    Eigen::VectorXd z = straight;
    const Eigen::Vector2d bump = (side == 0 ? 16.0 : -16.0) * height[side] * normal;
    z(0) += bump(0);   // alpha_4: with alpha_2, alpha_3 from the boundary conditions this adds
    z(nf) += bump(1);  // exactly 16 tau^2 (1 - tau)^2 times the bump vector
    points.push_back(z);
  }
  return points;
}

}  // namespace omnitraj::detail
