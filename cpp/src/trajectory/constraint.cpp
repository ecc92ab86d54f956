#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>

#include <cmath>
#include <cstdlib>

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
    const double r = o.radius + p.robot_radius;
    const double r2 = r * r;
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

namespace {

// Adds scale * (p - c)^2 with c taken from p's constant coefficient before squaring: expanding
// |p|^2 - 2 c.p + |c|^2 instead cancels like eps |c|^2 / r^2 far from the origin. T_i T_j =
// (T_{i+j} + T_{|i-j|}) / 2, as in cheb::multiply_add, which would need a shifted copy of p.
void add_square(const Eigen::Ref<const Eigen::VectorXd>& p, double c, double scale, Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double pi = 0.5 * scale * (i == 0 ? p(0) - c : p(i));
    for (Eigen::Index j = 0; j < p.size(); ++j) {
      const double pj = j == 0 ? p(0) - c : p(j);
      out(i + j) += pi * pj;
      out(std::abs(i - j)) += pi * pj;
    }
  }
}

}  // namespace

void constraint_polynomial(const ConstraintSpec& spec, const Eigen::Ref<const Eigen::VectorXd>& dx,
                           const Eigen::Ref<const Eigen::VectorXd>& dy, Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  add_square(dx, spec.centre(0), spec.weight, out);
  add_square(dy, spec.centre(1), spec.weight, out);
  out(0) += spec.offset;
}

}  // namespace omnitraj
