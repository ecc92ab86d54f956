#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitraj {

bool Certificate::feasible(double tolerance) const {
  if (!(boundary_error <= tolerance)) return false;
  return std::all_of(constraints.begin(), constraints.end(),
                     [&](const ConstraintMargin& c) { return c.relative_margin() >= -tolerance; });
}

const ConstraintMargin* Certificate::worst() const {
  // A NaN margin (no proof either way) ranks below every number.
  const auto key = [](const ConstraintMargin& c) {
    const double m = c.relative_margin();
    return std::isnan(m) ? -std::numeric_limits<double>::infinity() : m;
  };
  const auto it = std::min_element(constraints.begin(), constraints.end(),
                                   [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return it == constraints.end() ? nullptr : &*it;
}

double problem_size(const Problem& p) {
  double size = std::max({p.start.head<2>().norm(), p.goal.head<2>().norm(), p.start.tail<2>().norm() * p.tf,
                          p.goal.tail<2>().norm() * p.tf, (p.goal.head<2>() - p.start.head<2>()).norm()});
  for (const auto& a : {p.start_acceleration, p.goal_acceleration})
    if (a) size = std::max(size, a->norm() * p.tf * p.tf);
  return std::max(size, 1e-300);
}

namespace {

// The boundary conditions' residuals in the length units of normalized time: positions, tf times
// velocities and, where given, tf^2 times accelerations.
double boundary_error(const Problem& p, const Trajectory& t) {
  const double tf = t.duration();
  double error = std::max({(t.position(0.0) - p.start.head<2>()).cwiseAbs().maxCoeff(),
                           tf * (t.velocity(0.0) - p.start.tail<2>()).cwiseAbs().maxCoeff(),
                           (t.position(tf) - p.goal.head<2>()).cwiseAbs().maxCoeff(),
                           tf * (t.velocity(tf) - p.goal.tail<2>()).cwiseAbs().maxCoeff()});
  if (p.start_acceleration) error = std::max(error, tf * tf * (t.acceleration(0.0) - *p.start_acceleration).cwiseAbs().maxCoeff());
  if (p.goal_acceleration) error = std::max(error, tf * tf * (t.acceleration(tf) - *p.goal_acceleration).cwiseAbs().maxCoeff());
  return error / problem_size(p);
}

}  // namespace

Certificate certify(const Problem& problem, const Trajectory& trajectory) {
  Certificate certificate;
  certificate.boundary_error = boundary_error(problem, trajectory);
  const int n = trajectory.degree();
  IntervalMinimizer minimizer(2 * n);
  Eigen::VectorXd g(2 * n + 1);
  // The limits are judged on the trajectory's own duration, which is what its speeds follow from.
  Problem judged = problem;
  judged.tf = trajectory.duration();
  for (const ConstraintSpec& spec : constraint_specs(judged)) {
    const int k = spec.order;
    if (k > n) {  // the derivative vanishes: the constraint is the constant offset
      certificate.constraints.push_back({spec.name(), spec.kind, spec.index, spec.offset, spec.scale, 0.0});
      continue;
    }
    auto gk = g.head(2 * (n - k) + 1);
    constraint_polynomial(spec, trajectory.x_chebyshev(k), trajectory.y_chebyshev(k), gk);
    // The expanded g only locates the candidates: its coefficients carry rounding of the size of
    // |p|^2 (a long path past a small obstacle), so each candidate's margin is evaluated from
    // p(tau) itself, weight |p^(k)(tau) - c|^2 + offset, whose rounding is relative to the margin.
    const auto direct = [&](double tau) {
      const Eigen::Vector2d d(cheb::evaluate(trajectory.x_chebyshev(k), tau) - spec.centre(0),
                              cheb::evaluate(trajectory.y_chebyshev(k), tau) - spec.centre(1));
      return spec.weight * d.squaredNorm() + spec.offset;
    };
    Extremum worst{direct(0.0), 0.0};
    if (const double at_one = direct(1.0); at_one < worst.value) worst = {at_one, 1.0};
    const int count = minimizer.find_critical_points(gk);
    if (count < 0) worst = {std::numeric_limits<double>::quiet_NaN(), 0.0};  // no extremum known: no proof
    for (int i = 0; i < count; ++i) {
      const double tau = minimizer.critical_point(i);
      if (const double value = direct(tau); value < worst.value) worst = {value, tau};
    }
    certificate.constraints.push_back(
        {spec.name(), spec.kind, spec.index, worst.value, spec.scale, worst.tau * trajectory.duration()});
  }
  return certificate;
}

double peak_norm(const Trajectory& trajectory, int k) {
  if (k < 0) throw InvalidInput("k", "must be >= 0 (the order of the derivative)");
  const int n = trajectory.degree();
  if (k > n) return 0.0;
  ConstraintSpec spec;
  spec.order = k;
  spec.weight = -std::pow(trajectory.duration(), -2 * k);
  Eigen::VectorXd g(2 * (n - k) + 1);
  constraint_polynomial(spec, trajectory.x_chebyshev(k), trajectory.y_chebyshev(k), g);
  IntervalMinimizer minimizer(2 * (n - k));
  const double peak_squared = -minimizer.minimize(g).value;
  return std::isnan(peak_squared) ? peak_squared : std::sqrt(std::max(0.0, peak_squared));
}

}  // namespace omnitraj
