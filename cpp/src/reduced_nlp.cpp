#include "reduced_nlp.hpp"

#include <omnitraj/cost.hpp>
#include <omnitraj/polynomial.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace omnitraj::detail {
namespace {

// alpha_0..alpha_3 at z = 0 from x(0), x'(0) tf, x(tf), x'(tf) tf: in tau the conditions read
// alpha_0 = p0, alpha_1 = v0 tf, sum alpha_m = pf, sum m alpha_m = vf tf.
Eigen::VectorXd boundary_offset(double p0, double v0, double pf, double vf, double tf, int n) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 1);
  const double a = pf - p0 - v0 * tf;  // alpha_2 + alpha_3
  const double b = (vf - v0) * tf;     // 2 alpha_2 + 3 alpha_3
  c(0) = p0;
  c(1) = v0 * tf;
  c(2) = 3.0 * a - b;
  c(3) = b - 2.0 * a;
  return c;
}

}  // namespace

ReducedNlp::ReducedNlp(const Problem& problem, int minima_per_constraint)
    : n_(problem.degree), nf_(problem.degree - 3), tf_(problem.tf), minima_per_constraint_(minima_per_constraint) {
  // Column j is tau^m with m = j + 4 plus the change of alpha_2, alpha_3 that keeps the four
  // conditions at tau = 1 met: (m - 3) tau^2 + (2 - m) tau^3.
  psi_ = Eigen::MatrixXd::Zero(n_ + 1, nf_);
  for (int j = 0; j < nf_; ++j) {
    const int m = j + 4;
    psi_(m, j) = 1.0;
    psi_(2, j) = m - 3.0;
    psi_(3, j) = 2.0 - m;
  }
  const Eigen::Vector4d& s = problem.start;
  const Eigen::Vector4d& f = problem.goal;
  x_offset_ = boundary_offset(s(0), s(2), f(0), f(2), tf_, n_);
  y_offset_ = boundary_offset(s(1), s(3), f(1), f(3), tf_, n_);

  const Eigen::MatrixXd P = cost_matrix(n_, tf_, problem.Q, problem.R);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * (n_ + 1), 2 * nf_);
  A.topLeftCorner(n_ + 1, nf_) = psi_;
  A.bottomRightCorner(n_ + 1, nf_) = psi_;
  Eigen::VectorXd c0(2 * (n_ + 1));
  c0 << x_offset_, y_offset_;
  H_ = A.transpose() * P * A;
  H_ = 0.5 * (H_ + H_.transpose());
  g_ = A.transpose() * (P * c0);
  c_ = 0.5 * c0.dot(P * c0);

  specs_ = constraint_specs(problem);
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    first_slot_.push_back(static_cast<int>(slots_.size()));
    for (int k = 0; k < minima_per_constraint_; ++k) slots_.push_back({static_cast<int>(j), false, 0.0});
    // Position and velocity at the ends are fixed by the boundary conditions; acceleration is not.
    if (specs_[j].order >= 2) {
      slots_.push_back({static_cast<int>(j), true, 0.0});
      slots_.push_back({static_cast<int>(j), true, 1.0});
    }
  }
  const Eigen::Index count = static_cast<Eigen::Index>(slots_.size());
  values_ = Eigen::VectorXd::Ones(count);
  jacobian_ = Eigen::MatrixXd::Zero(count, 2 * nf_);
  grad_g_ = Eigen::MatrixXd::Zero(count, 2 * nf_);
  u_ = Eigen::MatrixXd::Zero(count, nf_);
  w_ = Eigen::MatrixXd::Zero(count, 2 * nf_);
  x_tau_.resize(n_ + 1);
  y_tau_.resize(n_ + 1);
  work_x_.resize(n_ + 1);
  work_y_.resize(n_ + 1);
  poly_.resize(2 * n_ + 1);
  for (int k = 0; k <= 2; ++k) minimizers_.emplace_back(2 * (n_ - k));
  minima_.reserve(2 * n_ + 2);
}

void ReducedNlp::coefficients(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> x_tau,
                              Eigen::Ref<Eigen::VectorXd> y_tau) const {
  x_tau.noalias() = x_offset_ + psi_ * z.head(nf_);
  y_tau.noalias() = y_offset_ + psi_ * z.tail(nf_);
}

Trajectory ReducedNlp::trajectory(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  Eigen::VectorXd x(n_ + 1), y(n_ + 1);
  coefficients(z, x, y);
  return Trajectory::from_normalized(x, y, tf_);
}

Eigen::VectorXd ReducedNlp::free_from_physical(const Eigen::VectorXd& x, const Eigen::VectorXd& y) const {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * nf_);
  for (int j = 0; j < nf_; ++j) {
    const double power = std::pow(tf_, j + 4);
    if (j + 4 < x.size()) z(j) = x(j + 4) * power;
    if (j + 4 < y.size()) z(nf_ + j) = y(j + 4) * power;
  }
  return z;
}

void ReducedNlp::position_map(double tau, Eigen::Ref<Eigen::VectorXd> basis, Eigen::Vector2d& offset) const {
  for (int j = 0; j < nf_; ++j) basis(j) = poly::evaluate(psi_.col(j), tau);
  offset << poly::evaluate(x_offset_, tau), poly::evaluate(y_offset_, tau);
}

Eigen::VectorXd ReducedNlp::unconstrained_optimum() const { return H_.llt().solve(-g_); }

double ReducedNlp::cost(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  return 0.5 * z.dot(H_ * z) + g_.dot(z) + c_;
}

void ReducedNlp::cost_gradient(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> gradient) const {
  gradient.noalias() = H_ * z;
  gradient += g_;
}

void ReducedNlp::evaluate(const Eigen::Ref<const Eigen::VectorXd>& z) {
  coefficients(z, x_tau_, y_tau_);
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    const ConstraintSpec& spec = specs_[j];
    const int k = spec.order;
    const Eigen::Index length = 2 * (n_ - k) + 1;
    auto g = poly_.head(length);
    constraint_polynomial(spec, x_tau_, y_tau_, work_x_.head(n_ + 1 - k), work_y_.head(n_ + 1 - k), g);
    IntervalMinimizer& minimizer = minimizers_[k];
    const int count = minimizer.find_critical_points(g);
    // Strict local minima, plus the lowest critical point if it is a degenerate minimum below
    // both ends: that one decides feasibility even where g_tautau vanishes.
    const double at_ends = std::min(g(0), g.sum());
    minima_.clear();
    int lowest = -1;
    double lowest_value = at_ends;
    for (int i = 0; i < count; ++i) {
      const double tau = minimizer.critical_point(i);
      const double value = poly::evaluate(g, tau);
      if (poly::evaluate_derivative(g, tau, 2) > 0.0) minima_.push_back({value, tau});
      else if (value < lowest_value) { lowest = i; lowest_value = value; }
    }
    if (lowest >= 0 && (minima_.empty() || lowest_value < std::min_element(minima_.begin(), minima_.end())->first))
      minima_.push_back({lowest_value, minimizer.critical_point(lowest)});
    std::sort(minima_.begin(), minima_.end());
    int kept = 0;
    for (std::size_t i = 0; i < minima_.size() && kept < minima_per_constraint_; ++i) {
      // Two eigenvalues of a near-double root polish to one point: one constraint, not two.
      bool duplicate = false;
      for (int q = 0; q < kept; ++q) duplicate |= std::abs(minima_[i].second - minima_[q].second) < 1e-9;
      if (duplicate) continue;
      minima_[kept] = minima_[i];
      const double tau = minima_[kept].second;
      fill_slot(first_slot_[j] + kept, tau, x_tau_, y_tau_, poly::evaluate_derivative(g, tau, 2) / spec.scale);
      ++kept;
    }
    for (int q = kept; q < minima_per_constraint_; ++q) {
      const int s = first_slot_[j] + q;
      slots_[s].active = false;
      values_(s) = 1.0;
      jacobian_.row(s).setZero();
    }
    for (int e = 0; k >= 2 && e < 2; ++e) {
      const int s = first_slot_[j] + minima_per_constraint_ + e;
      fill_slot(s, slots_[s].end_tau, x_tau_, y_tau_, 0.0);
    }
  }
}

void ReducedNlp::fill_slot(int s, double tau, const Eigen::VectorXd& x_tau, const Eigen::VectorXd& y_tau,
                           double curvature) {
  Slot& slot = slots_[s];
  const ConstraintSpec& spec = specs_[slot.spec];
  const int k = spec.order;
  const double px = poly::evaluate_derivative(x_tau, tau, k) - spec.centre(0);
  const double py = poly::evaluate_derivative(y_tau, tau, k) - spec.centre(1);
  const double px_tau = poly::evaluate_derivative(x_tau, tau, k + 1);
  const double py_tau = poly::evaluate_derivative(y_tau, tau, k + 1);
  const double factor = 2.0 * spec.weight / spec.scale;
  for (int j = 0; j < nf_; ++j) {
    const double u = poly::evaluate_derivative(psi_.col(j), tau, k);
    const double u_tau = poly::evaluate_derivative(psi_.col(j), tau, k + 1);
    u_(s, j) = u;
    grad_g_(s, j) = factor * px * u;
    grad_g_(s, nf_ + j) = factor * py * u;
    w_(s, j) = factor * (px_tau * u + px * u_tau);
    w_(s, nf_ + j) = factor * (py_tau * u + py * u_tau);
  }
  // The slot is the distance form c = sign (N - rho) / rho of g = sign (N^2 - rho^2): the
  // clearance (d - r) / r, or (vmax - |v|) / vmax. Same sign and minimizer as g, but nearly
  // linear in z near the boundary, where g's linearization overshoots by r^2 / d from inside an
  // obstacle (its gradient vanishes at the centre). c' = 1 / (2 rho N), c'' = -sign / (4 rho N^3).
  const double sign = spec.weight > 0.0 ? 1.0 : -1.0;
  const double rho = std::sqrt(spec.scale);
  const double norm = std::max(std::sqrt(std::abs(spec.weight) * (px * px + py * py)), 1e-8 * rho);
  slot.active = true;
  slot.curvature = curvature;
  slot.first = rho / (2.0 * norm);
  slot.second = -sign * std::pow(rho / norm, 3) / 4.0;
  values_(s) = sign * (norm - rho) / rho;
  jacobian_.row(s) = slot.first * grad_g_.row(s);
}

void ReducedNlp::add_slot_hessians(const double* multipliers, Eigen::Ref<Eigen::MatrixXd> hessian) const {
  for (int s = 0; s < num_slots(); ++s) {
    const Slot& slot = slots_[s];
    if (!slot.active || multipliers[s] == 0.0) continue;
    const ConstraintSpec& spec = specs_[slot.spec];
    // Chain rule through c(g): c' times the Hessian of g / scale, plus c'' (grad g)(grad g)'.
    const double lambda = multipliers[s] * slot.first;
    const auto grad = grad_g_.row(s).transpose();
    hessian.noalias() += (multipliers[s] * slot.second) * grad * grad.transpose();
    // g is a quadratic in z at fixed tau: 2 weight u u' on each axis' block.
    const double a = lambda * 2.0 * spec.weight / spec.scale;
    const auto u = u_.row(s).transpose();
    hessian.topLeftCorner(nf_, nf_).noalias() += a * u * u.transpose();
    hessian.bottomRightCorner(nf_, nf_).noalias() += a * u * u.transpose();
    // The minimizer tau*(z) moves with z (g_tau = 0 there): d^2/dz^2 g(tau*(z), z) adds
    // -g_ztau g_ztau' / g_tautau. Skipped where the minimum is degenerate, whose curvature is noise.
    if (!slot.at_end && slot.curvature > 1e-10) {
      const auto w = w_.row(s).transpose();
      hessian.noalias() -= (lambda / slot.curvature) * w * w.transpose();
    }
  }
}

}  // namespace omnitraj::detail
