#include <omnitraj/constraint.hpp>
#include <omnitraj/chebyshev.hpp>

#include <cmath>

namespace omnitraj {

std::string ConstraintSpec::name() const {
  switch (kind) {
    case ConstraintKind::obstacle: return "obstacle " + std::to_string(index);
    case ConstraintKind::velocity: return "velocity";
    case ConstraintKind::acceleration: return "acceleration";
  }
  return "?";
}

std::vector<ConstraintSpec> constraint_specs(const Problem& p) {
  std::vector<ConstraintSpec> specs;
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    const double r2 = o.radius * o.radius;
    specs.push_back({ConstraintKind::obstacle, static_cast<int>(i), 0, 1.0, {o.x, o.y}, -r2, r2});
  }
  if (p.vmax != no_limit) {
    const double v2 = p.vmax * p.vmax;
    specs.push_back({ConstraintKind::velocity, -1, 1, -std::pow(p.tf, -2), Eigen::Vector2d::Zero(), v2, v2});
  }
  if (p.amax != no_limit) {
    const double a2 = p.amax * p.amax;
    specs.push_back({ConstraintKind::acceleration, -1, 2, -std::pow(p.tf, -4), Eigen::Vector2d::Zero(), a2, a2});
  }
  return specs;
}

void constraint_polynomial(const ConstraintSpec& spec, const Eigen::Ref<const Eigen::VectorXd>& dx,
                           const Eigen::Ref<const Eigen::VectorXd>& dy, Eigen::Ref<Eigen::VectorXd> out) {
  // |p - c|^2 = |p|^2 - 2 c.p + |c|^2, so the centre needs no copy of p.
  out.setZero();
  cheb::multiply_add(dx, dx, spec.weight, out);
  cheb::multiply_add(dy, dy, spec.weight, out);
  out.head(dx.size()) -= (2.0 * spec.weight * spec.centre(0)) * dx + (2.0 * spec.weight * spec.centre(1)) * dy;
  out(0) += spec.weight * spec.centre.squaredNorm() + spec.offset;
}

}  // namespace omnitraj
