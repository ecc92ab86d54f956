#include "reduced_nlp.hpp"

#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omnitraj::detail {
namespace {

// The cubic h with h(0) = p0, h'(0) = d0, h(1) = p1, h'(1) = d1 in tau, as a Chebyshev series of
// n + 1 values. In powers of tau: p0 + d0 tau + (3a - b) tau^2 + (b - 2a) tau^3 with
// a = p1 - p0 - d0 and b = d1 - d0.
Eigen::VectorXd boundary_cubic(double p0, double d0, double p1, double d1, int n) {
  const double a = p1 - p0 - d0;
  const double b = d1 - d0;
  Eigen::VectorXd monomial(4);
  monomial << p0, d0, 3.0 * a - b, b - 2.0 * a;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 1);
  c.head(4) = cheb::from_monomial(monomial);
  return c;
}

// Columns of successive derivatives, zero-padded to the same length.
void differentiate(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  cheb::derivative(c, out.head(std::max<Eigen::Index>(1, c.size() - 1)));
}

}  // namespace

ReducedNlp::ReducedNlp(Problem problem, int minima_per_constraint)
    : problem_(std::move(problem)),
      n_(problem_.degree),
      nf_(problem_.degree - 3),
      tf_(problem_.tf),
      // A constraint polynomial of degree 2n has at most n local minima: more slots stay padding.
      minima_per_constraint_(std::min(minima_per_constraint, problem_.degree)) {
  Eigen::VectorXd bubble_monomial(5);  // tau^2 (1 - tau)^2
  bubble_monomial << 0.0, 0.0, 1.0, -2.0, 1.0;
  const Eigen::VectorXd bubble = cheb::from_monomial(bubble_monomial);
  basis_[0] = Eigen::MatrixXd::Zero(n_ + 1, nf_);
  for (int j = 0; j < nf_; ++j)
    cheb::multiply_add(bubble, Eigen::VectorXd::Unit(j + 1, j), 1.0, basis_[0].col(j).head(j + 5));
  const Eigen::Vector4d& s = problem_.start;
  const Eigen::Vector4d& f = problem_.goal;
  x_offset_[0] = boundary_cubic(s(0), s(2) * tf_, f(0), f(2) * tf_, n_);
  y_offset_[0] = boundary_cubic(s(1), s(3) * tf_, f(1), f(3) * tf_, n_);
  basis_qr_.compute(basis_[0]);
  for (int k = 1; k < 4; ++k) {
    basis_[k].resize(n_ + 1, nf_);
    for (int j = 0; j < nf_; ++j) differentiate(basis_[k - 1].col(j), basis_[k].col(j));
    x_offset_[k].resize(n_ + 1);
    y_offset_[k].resize(n_ + 1);
    differentiate(x_offset_[k - 1], x_offset_[k]);
    differentiate(y_offset_[k - 1], y_offset_[k]);
  }

  const Eigen::MatrixXd P = cost_matrix(n_, tf_, problem_.Q, problem_.R);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * (n_ + 1), 2 * nf_);
  A.topLeftCorner(n_ + 1, nf_) = basis_[0];
  A.bottomRightCorner(n_ + 1, nf_) = basis_[0];
  Eigen::VectorXd c0(2 * (n_ + 1));
  c0 << x_offset_[0], y_offset_[0];
  H_ = A.transpose() * P * A;
  H_ = (0.5 * (H_ + H_.transpose())).eval();  // eval: H_ is read and written in one expression
  g_ = A.transpose() * (P * c0);
  c_ = 0.5 * c0.dot(P * c0);
  hz_.resize(2 * nf_);

  const double motion = std::max({(f.head<2>() - s.head<2>()).norm(), s.tail<2>().norm() * tf_, f.tail<2>().norm() * tf_});
  double largest_radius = 0.0;
  for (const Obstacle& o : problem_.obstacles) largest_radius = std::max(largest_radius, o.radius);
  length_scale_ = motion > 0.0 ? motion : largest_radius > 0.0 ? largest_radius : 1.0;

  specs_ = constraint_specs(problem_);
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
  for (int k = 0; k < 4; ++k) {
    x_[k].resize(n_ + 1);
    y_[k].resize(n_ + 1);
  }
  poly_.resize(2 * n_ + 1);
  poly_d1_.resize(2 * n_ + 1);
  poly_d2_.resize(2 * n_ + 1);
  minimizers_.reserve(3);  // constructed in place: RealSchur's copy reads its unset status
  for (int k = 0; k <= 2; ++k) minimizers_.emplace_back(2 * (n_ - k));
  minima_.reserve(2 * n_ + 2);
}

void ReducedNlp::coefficients(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> x,
                              Eigen::Ref<Eigen::VectorXd> y) const {
  x.noalias() = x_offset_[0] + basis_[0] * z.head(nf_);
  y.noalias() = y_offset_[0] + basis_[0] * z.tail(nf_);
}

Trajectory ReducedNlp::trajectory(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  Eigen::VectorXd x(n_ + 1), y(n_ + 1);
  coefficients(z, x, y);
  return Trajectory::from_chebyshev(std::move(x), std::move(y), tf_);
}

Eigen::VectorXd ReducedNlp::from_trajectory(const Trajectory& guess) const {
  const Eigen::VectorXd tau = cheb::nodes(n_);
  Eigen::VectorXd x(n_ + 1), y(n_ + 1);
  for (int j = 0; j <= n_; ++j) {
    const Eigen::Vector2d p = guess.position(tau(j) * tf_);
    x(j) = p(0);
    y(j) = p(1);
  }
  Eigen::VectorXd z(2 * nf_), slope(n_);
  const auto fit = [&](const Eigen::VectorXd& f, Eigen::Ref<Eigen::VectorXd> out) {
    cheb::derivative(f, slope);
    const Eigen::VectorXd h = boundary_cubic(cheb::evaluate(f, 0.0), cheb::evaluate(slope, 0.0),
                                             cheb::evaluate(f, 1.0), cheb::evaluate(slope, 1.0), n_);
    out = basis_qr_.solve(f - h);
  };
  fit(cheb::interpolate(x), z.head(nf_));
  fit(cheb::interpolate(y), z.tail(nf_));
  return z;
}

Eigen::VectorXd ReducedNlp::through_points(const std::vector<Anchor>& points) const {
  const double mu = 1e3 * H_.diagonal().maxCoeff();
  Eigen::MatrixXd system = H_;
  Eigen::VectorXd rhs = -g_;
  Eigen::VectorXd basis(nf_);
  Eigen::Vector2d offset;
  for (const auto& [tau, point] : points) {
    position_map(tau, basis, offset);
    const Eigen::MatrixXd outer = mu * basis * basis.transpose();
    system.topLeftCorner(nf_, nf_) += outer;
    system.bottomRightCorner(nf_, nf_) += outer;
    rhs.head(nf_) += mu * (point(0) - offset(0)) * basis;
    rhs.tail(nf_) += mu * (point(1) - offset(1)) * basis;
  }
  return system.ldlt().solve(rhs);
}

Eigen::VectorXd ReducedNlp::bend(const Eigen::Ref<const Eigen::VectorXd>& z, const Eigen::Vector2d& height) const {
  // The first basis function is tau^2 (1 - tau)^2 T_0 = bump_shape / 16.
  Eigen::VectorXd bent = z;
  bent(0) += 16.0 * height(0);
  bent(nf_) += 16.0 * height(1);
  return bent;
}

void ReducedNlp::position_map(double tau, Eigen::Ref<Eigen::VectorXd> basis, Eigen::Vector2d& offset) const {
  for (int j = 0; j < nf_; ++j) basis(j) = cheb::evaluate(basis_[0].col(j), tau);
  offset << cheb::evaluate(x_offset_[0], tau), cheb::evaluate(y_offset_[0], tau);
}

Eigen::VectorXd ReducedNlp::unconstrained_optimum() const {
  // H is positive definite (R is, and no nonzero z has a zero second derivative); a failed
  // Cholesky factorization would be a numerical breakdown, not a property of the problem.
  const Eigen::LLT<Eigen::MatrixXd> llt(H_);
  if (llt.info() != Eigen::Success) throw std::runtime_error("cost Hessian is not numerically positive definite");
  return llt.solve(-g_);
}

double ReducedNlp::cost(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  hz_.noalias() = H_ * z;
  return 0.5 * z.dot(hz_) + g_.dot(z) + c_;
}

void ReducedNlp::cost_gradient(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> gradient) const {
  gradient.noalias() = H_ * z;
  gradient += g_;
}

bool ReducedNlp::evaluate(const Eigen::Ref<const Eigen::VectorXd>& z) {
  for (int k = 0; k < 4; ++k) {
    x_[k].noalias() = x_offset_[k] + basis_[k] * z.head(nf_);
    y_[k].noalias() = y_offset_[k] + basis_[k] * z.tail(nf_);
  }
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    const ConstraintSpec& spec = specs_[j];
    const int k = spec.order;
    const Eigen::Index length = 2 * (n_ - k) + 1;
    auto g = poly_.head(length);
    constraint_polynomial(spec, x_[k].head(n_ + 1 - k), y_[k].head(n_ + 1 - k), g);
    auto g1 = poly_d1_.head(length - 1);
    cheb::derivative(g, g1);
    auto g2 = poly_d2_.head(std::max<Eigen::Index>(1, length - 2));
    cheb::derivative(g1, g2);
    IntervalMinimizer& minimizer = minimizers_[k];
    const int count = minimizer.find_critical_points(g);
    if (count < 0) return false;
    // Strict local minima, plus the lowest critical point if it is a degenerate minimum below
    // both ends: that one decides feasibility even where g_tautau vanishes.
    const double at_ends = std::min(cheb::evaluate(g, 0.0), cheb::evaluate(g, 1.0));
    minima_.clear();
    int lowest = -1;
    double lowest_value = at_ends;
    for (int i = 0; i < count; ++i) {
      const double tau = minimizer.critical_point(i);
      const double value = cheb::evaluate(g, tau);
      if (cheb::evaluate(g2, tau) > 0.0) minima_.push_back({value, tau});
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
      fill_slot(first_slot_[j] + kept, tau, cheb::evaluate(g2, tau) / spec.scale);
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
      fill_slot(s, slots_[s].end_tau, 0.0);
    }
  }
  return values_.allFinite() && jacobian_.allFinite();
}

void ReducedNlp::fill_slot(int s, double tau, double curvature) {
  Slot& slot = slots_[s];
  const ConstraintSpec& spec = specs_[slot.spec];
  const int k = spec.order;
  const double px = cheb::evaluate(x_[k], tau) - spec.centre(0);
  const double py = cheb::evaluate(y_[k], tau) - spec.centre(1);
  const double px_tau = cheb::evaluate(x_[k + 1], tau);
  const double py_tau = cheb::evaluate(y_[k + 1], tau);
  const double factor = 2.0 * spec.weight / spec.scale;
  for (int j = 0; j < nf_; ++j) {
    const double u = cheb::evaluate(basis_[k].col(j), tau);
    const double u_tau = cheb::evaluate(basis_[k + 1].col(j), tau);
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
