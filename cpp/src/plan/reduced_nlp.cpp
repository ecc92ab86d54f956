#include "reduced_nlp.hpp"

#include "distance_bound.hpp"

#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>

#include <Eigen/Cholesky>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace omnitraj::detail {
namespace {

// The least distance (relative to the radius) the distance form resolves: below it the slot's
// value is -1 and its derivative that of the floor.
constexpr double distance_floor = 1e-8;

// How near an end (in tau) a critical point counts as the end itself: the eigenvalues' tolerance
// for the interval (extrema.cpp).
constexpr double end_tolerance = 1e-9;

// The Hermite interpolant h of degree a + b - 1 whose derivatives 0..a-1 at tau = 0 are at0 and
// 0..b-1 at tau = 1 are at1, as a Chebyshev series of n + 1 values: a small solve in powers of tau
// (at most 6 x 6), where d^d/dtau^d tau^m is m! / (m - d)! tau^(m - d).
Eigen::VectorXd hermite(const Eigen::VectorXd& at0, const Eigen::VectorXd& at1, int n) {
  const Eigen::Index count = at0.size() + at1.size();
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(count, count);
  Eigen::VectorXd rhs(count);
  Eigen::Index row = 0;
  for (int side = 0; side < 2; ++side) {
    const Eigen::VectorXd& values = side == 0 ? at0 : at1;
    for (Eigen::Index d = 0; d < values.size(); ++d, ++row) {
      for (Eigen::Index m = d; m < count; ++m) {
        if (side == 0 && m != d) continue;  // tau^(m - d) vanishes at 0
        double falling = 1.0;
        for (Eigen::Index j = 0; j < d; ++j) falling *= static_cast<double>(m - j);
        system(row, m) = falling;
      }
      rhs(row) = values(d);
    }
  }
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 1);
  c.head(count) = cheb::from_monomial(system.fullPivLu().solve(rhs));
  return c;
}

// A boundary's values in normalized time: position, velocity * tf and, if given, acceleration * tf^2.
Eigen::VectorXd boundary_values(const Eigen::Vector4d& state, const std::optional<Eigen::Vector2d>& acceleration,
                                int axis, double tf) {
  Eigen::VectorXd values(acceleration ? 3 : 2);
  values(0) = state(axis);
  values(1) = state(2 + axis) * tf;
  if (acceleration) values(2) = (*acceleration)(axis) * tf * tf;
  return values;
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
      order0_(problem_.start_acceleration ? 3 : 2),
      order1_(problem_.goal_acceleration ? 3 : 2),
      nf_(problem_.degree + 1 - order0_ - order1_),
      tf_(problem_.tf),
      // A constraint polynomial of degree 2n has at most n local minima: more slots stay padding.
      minima_per_constraint_(std::min(minima_per_constraint, problem_.degree)) {
  // tau^a (1 - tau)^b in powers of tau, by the binomial theorem.
  Eigen::VectorXd bubble_monomial = Eigen::VectorXd::Zero(order0_ + order1_ + 1);
  for (int k = 0, binomial = 1; k <= order1_; binomial = binomial * (order1_ - k) / (k + 1), ++k)
    bubble_monomial(order0_ + k) = (k % 2 ? -1.0 : 1.0) * binomial;
  const Eigen::VectorXd bubble = cheb::from_monomial(bubble_monomial);
  basis_[0] = Eigen::MatrixXd::Zero(n_ + 1, nf_);
  for (int j = 0; j < nf_; ++j)
    cheb::multiply_add(bubble, Eigen::VectorXd::Unit(j + 1, j), 1.0, basis_[0].col(j).head(j + bubble.size()));
  const Problem& p = problem_;
  x_offset_[0] = hermite(boundary_values(p.start, p.start_acceleration, 0, tf_),
                         boundary_values(p.goal, p.goal_acceleration, 0, tf_), n_);
  y_offset_[0] = hermite(boundary_values(p.start, p.start_acceleration, 1, tf_),
                         boundary_values(p.goal, p.goal_acceleration, 1, tf_), n_);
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
  // The cost measures the position from the start (cost.hpp): c0 is the offset less the start.
  Eigen::VectorXd c0(2 * (n_ + 1));
  c0 << x_offset_[0], y_offset_[0];
  c0(0) -= p.start(0);
  c0(n_ + 1) -= p.start(1);
  H_ = A.transpose() * P * A;
  H_ = (0.5 * (H_ + H_.transpose())).eval();  // eval: H_ is read and written in one expression
  g_ = A.transpose() * (P * c0);
  c_ = 0.5 * c0.dot(P * c0);
  hz_.resize(2 * nf_);

  const double motion = std::max({(p.goal.head<2>() - p.start.head<2>()).norm(), p.start.tail<2>().norm() * tf_,
                                  p.goal.tail<2>().norm() * tf_});
  double largest_radius = 0.0;
  for (const Obstacle& o : problem_.obstacles) largest_radius = std::max(largest_radius, o.radius);
  length_scale_ = motion > 0.0 ? motion : largest_radius > 0.0 ? largest_radius : 1.0;

  specs_ = constraint_specs(problem_);
  int largest = 1;
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    const ConstraintSpec& spec = specs_[j];
    first_slot_.push_back(static_cast<int>(slots_.size()));
    for (int k = 0; k < minima_per_constraint_; ++k) slots_.push_back({static_cast<int>(j), false, 0.0});
    // Position and velocity at the ends are fixed by the boundary conditions; an acceleration is
    // free unless given.
    if (spec.order >= 2) {
      if (!p.start_acceleration) slots_.push_back({static_cast<int>(j), true, 0.0});
      if (!p.goal_acceleration) slots_.push_back({static_cast<int>(j), true, 1.0});
    }
    parts_.emplace_back();
    const Eigen::Index length = n_ + 1 - spec.order;
    for (const ConstraintPart& part : spec.parts) {
      PartCache cache;
      if (part.lo != 0.0 || part.hi != 1.0) cache.restrict = cheb::restriction(length, part.lo, part.hi);
      cache.centre_x_sigma = Eigen::VectorXd::Zero(std::max<Eigen::Index>(1, part.centre_x.size() - 1));
      cache.centre_y_sigma = Eigen::VectorXd::Zero(std::max<Eigen::Index>(1, part.centre_y.size() - 1));
      cheb::derivative(part.centre_x, cache.centre_x_sigma);
      cheb::derivative(part.centre_y, cache.centre_y_sigma);
      cache.degree = static_cast<int>(constraint_length(spec, part, length)) - 1;
      cache.band = part.segment_direction.squaredNorm() > 0.0 && part.s_low == 0.0 && part.s_high == 1.0;
      largest = std::max(largest, cache.degree);
      if (std::find(minimizer_degree_.begin(), minimizer_degree_.end(), cache.degree) == minimizer_degree_.end())
        minimizer_degree_.push_back(cache.degree);
      parts_.back().push_back(std::move(cache));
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
  x_part_.resize(n_ + 1);
  y_part_.resize(n_ + 1);
  poly_.resize(largest + 1);
  poly_d1_.resize(largest + 1);
  poly_d2_.resize(largest + 1);
  minimizers_.reserve(minimizer_degree_.size());  // constructed in place: RealSchur's copy reads its unset status
  for (int degree : minimizer_degree_) minimizers_.emplace_back(degree);
  candidates_.reserve(4 * (largest + 2));
}

IntervalMinimizer& ReducedNlp::minimizer(int degree) {
  std::size_t i = 0;
  while (minimizer_degree_[i] != degree) ++i;
  return minimizers_[i];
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
  Eigen::VectorXd z(2 * nf_);
  const auto fit = [&](const Eigen::VectorXd& f, Eigen::Ref<Eigen::VectorXd> out) {
    // f's own boundary values, as many as the boundary conditions fix at each end.
    Eigen::VectorXd at0(order0_), at1(order1_), d = f;
    for (int k = 0; k < std::max(order0_, order1_); ++k) {
      if (k < order0_) at0(k) = cheb::evaluate(d, 0.0);
      if (k < order1_) at1(k) = cheb::evaluate(d, 1.0);
      Eigen::VectorXd next(std::max<Eigen::Index>(1, d.size() - 1));
      cheb::derivative(d, next);
      d = next;
    }
    out = basis_qr_.solve(f - hermite(at0, at1, n_));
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

// The first basis function is tau^a (1 - tau)^b T_0, with its peak at tau = a / (a + b).
double ReducedNlp::bubble(double tau) const { return std::pow(tau, order0_) * std::pow(1.0 - tau, order1_); }

double ReducedNlp::bump_shape(double tau) const {
  return bubble(tau) / bubble(static_cast<double>(order0_) / (order0_ + order1_));
}

Eigen::VectorXd ReducedNlp::bend(const Eigen::Ref<const Eigen::VectorXd>& z, const Eigen::Vector2d& height) const {
  const double peak = bubble(static_cast<double>(order0_) / (order0_ + order1_));
  Eigen::VectorXd bent = z;
  bent(0) += height(0) / peak;
  bent(nf_) += height(1) / peak;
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

bool ReducedNlp::evaluate(const Eigen::Ref<const Eigen::VectorXd>& z, bool skip_slack) {
  for (int k = 0; k < 4; ++k) {
    x_[k].noalias() = x_offset_[k] + basis_[k] * z.head(nf_);
    y_[k].noalias() = y_offset_[k] + basis_[k] * z.tail(nf_);
  }
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    const ConstraintSpec& spec = specs_[j];
    const int k = spec.order;
    const Eigen::Index length = n_ + 1 - k;
    // Candidates from every part where it applies: strict local minima, plus the lowest critical
    // point if it is a degenerate minimum below the ends, which decides feasibility even where
    // g_tautau vanishes.
    candidates_.clear();
    double at_ends = std::numeric_limits<double>::infinity();
    Candidate lowest{at_ends, 0.0, -1, 0.0};
    const bool far = skip_slack && far_from_path(spec);
    for (std::size_t q = 0; q < spec.parts.size() && !far; ++q) {
      const ConstraintPart& part = spec.parts[q];
      const PartCache& cache = parts_[j][q];
      auto px = x_part_.head(length), py = y_part_.head(length);
      if (cache.restrict.size() > 0) {
        px.noalias() = cache.restrict * x_[k].head(length);
        py.noalias() = cache.restrict * y_[k].head(length);
      } else {
        px = x_[k].head(length);
        py = y_[k].head(length);
      }
      auto g = poly_.head(cache.degree + 1);
      constraint_polynomial(spec, part, px, py, g);
      // |T_k| <= 1: g >= c_0 - sum_k |c_k| over the whole part.
      if (skip_slack && g(0) - g.tail(cache.degree).cwiseAbs().sum() >= slack_bound * spec.scale) continue;
      auto g1 = poly_d1_.head(std::max(1, cache.degree));
      cheb::derivative(g, g1);
      auto g2 = poly_d2_.head(std::max(1, cache.degree - 1));
      cheb::derivative(g1, g2);
      IntervalMinimizer& m = minimizer(cache.degree);
      const int count = m.find_critical_points(g);
      if (count < 0) return false;
      const double span = part.hi - part.lo;
      if (part.lo == 0.0) at_ends = std::min(at_ends, cheb::evaluate(g, 0.0));
      if (part.hi == 1.0) at_ends = std::min(at_ends, cheb::evaluate(g, 1.0));
      for (int i = 0; i < count; ++i) {
        const double sigma = m.critical_point(i), tau = part.lo + span * sigma;
        // A critical point at an end is no slot: the value there is a slot of its own already (a
        // free boundary acceleration), which would count twice and make a merit jump where
        // rounding puts the eigenvalue on either side of the end, or the boundary states fix it
        // (a position, a velocity), which no step moves: a row of rounding-level gradient that
        // asks for an impossible step (a start that touches an obstacle).
        if (tau <= end_tolerance || tau >= 1.0 - end_tolerance) continue;
        if (part.segment_direction.squaredNorm() > 0.0 &&
            !part.applies(tau, Eigen::Vector2d(cheb::evaluate(x_[0], tau), cheb::evaluate(y_[0], tau))))
          continue;
        Candidate c{cheb::evaluate(g, sigma), tau, static_cast<int>(q), cheb::evaluate(g2, sigma) / (span * span)};
        // A crossing, where the line's distance is 0 to within the least fill_slot resolves (its
        // norm's floor): fill_crossing, whatever g_tautau is.
        if (cache.band && std::sqrt(std::max(0.0, c.value + spec.scale)) < distance_floor * std::sqrt(spec.scale))
          c.curvature = -1.0;
        if (c.curvature > 0.0 || c.curvature == -1.0) candidates_.push_back(c);
        else if (c.value < lowest.value) lowest = c;
      }
    }
    if (lowest.part >= 0 && lowest.value < at_ends &&
        (candidates_.empty() || lowest.value < std::min_element(candidates_.begin(), candidates_.end())->value))
      candidates_.push_back(lowest);
    std::sort(candidates_.begin(), candidates_.end());
    int kept = 0;
    for (std::size_t i = 0; i < candidates_.size() && kept < minima_per_constraint_; ++i) {
      // Two eigenvalues of a near-double root polish to one point: one constraint, not two.
      bool duplicate = false;
      for (int q = 0; q < kept; ++q) duplicate |= std::abs(candidates_[i].tau - candidates_[q].tau) < 1e-9;
      if (duplicate) continue;
      candidates_[kept] = candidates_[i];
      const Candidate& c = candidates_[kept];
      if (c.curvature == -1.0) fill_crossing(first_slot_[j] + kept, c.tau, c.part);
      else fill_slot(first_slot_[j] + kept, c.tau, c.part, c.curvature / spec.scale);
      ++kept;
    }
    for (int q = kept; q < minima_per_constraint_; ++q) {
      const int s = first_slot_[j] + q;
      slots_[s].active = false;
      values_(s) = 1.0;
      jacobian_.row(s).setZero();
    }
    const int end = j + 1 < specs_.size() ? first_slot_[j + 1] : num_slots();
    for (int s = first_slot_[j] + minima_per_constraint_; s < end; ++s) fill_slot(s, slots_[s].end_tau, 0, 0.0);
  }
  return values_.allFinite() && jacobian_.allFinite();
}

void ReducedNlp::fill_slot(int s, double tau, int part_index, double curvature) {
  Slot& slot = slots_[s];
  const ConstraintSpec& spec = specs_[slot.spec];
  const ConstraintPart& part = spec.parts[part_index];
  const PartCache& cache = parts_[slot.spec][part_index];
  const int k = spec.order;
  // e = q - c(tau) and its tau-derivative, with c's series in sigma = (tau - lo) / (hi - lo).
  const double span = part.hi - part.lo, sigma = (tau - part.lo) / span;
  const Eigen::Vector2d q(cheb::evaluate(x_[k], tau), cheb::evaluate(y_[k], tau));
  const Eigen::Vector2d e = q - Eigen::Vector2d(cheb::evaluate(part.centre_x, sigma), cheb::evaluate(part.centre_y, sigma));
  const Eigen::Vector2d e_tau = Eigen::Vector2d(cheb::evaluate(x_[k + 1], tau), cheb::evaluate(y_[k + 1], tau)) -
                                Eigen::Vector2d(cheb::evaluate(cache.centre_x_sigma, sigma), cheb::evaluate(cache.centre_y_sigma, sigma)) / span;
  // dg/dq = 2 w S e + l and d g_tau / dq, d g_tau / dq_tau, per axis, scaled by 1 / scale.
  const Eigen::Vector2d dg = (2.0 * spec.weight * (part.metric * e) + spec.linear) / spec.scale;
  const Eigen::Vector2d dg_tau = 2.0 * spec.weight * (part.metric * e_tau) / spec.scale;
  for (int j = 0; j < nf_; ++j) {
    const double u = cheb::evaluate(basis_[k].col(j), tau);
    const double u_tau = cheb::evaluate(basis_[k + 1].col(j), tau);
    u_(s, j) = u;
    for (int axis = 0; axis < 2; ++axis) {
      grad_g_(s, axis * nf_ + j) = dg(axis) * u;
      w_(s, axis * nf_ + j) = dg_tau(axis) * u + dg(axis) * u_tau;
    }
  }
  slot.part = part_index;
  slot.tau = tau;
  slot.active = true;
  slot.crossing = false;
  slot.curvature = curvature;
  const double g = spec.weight * e.dot(part.metric * e) + spec.linear.dot(q) + cheb::evaluate(part.offset, sigma);
  if (spec.weight == 0.0) {  // linear in q (a bound): the slot is g / scale itself
    slot.first = 1.0;
    slot.second = 0.0;
    values_(s) = g / spec.scale;
  } else {
    // The slot is the distance form c = sign (N - rho) / rho of g = sign (N^2 - rho^2), N^2 =
    // rho^2 + sign g: the clearance (d - r) / r, or (vmax - |v|) / vmax. Same sign and minimizer
    // as g, but nearly linear in z near the boundary, where g's linearization overshoots by r^2 / d
    // from inside an obstacle (its gradient vanishes at the centre). c' = 1 / (2 rho N),
    // c'' = -sign / (4 rho N^3).
    const double sign = spec.weight > 0.0 ? 1.0 : -1.0;
    const double rho = std::sqrt(spec.scale);
    const double norm = std::max(std::sqrt(std::max(0.0, spec.scale + sign * g)), distance_floor * rho);
    slot.first = rho / (2.0 * norm);
    slot.second = -sign * std::pow(rho / norm, 3) / 4.0;
    values_(s) = sign * (norm - rho) / rho;
  }
  jacobian_.row(s) = slot.first * grad_g_.row(s);
}

void ReducedNlp::fill_crossing(int s, double tau, int part_index) {
  Slot& slot = slots_[s];
  const ConstraintPart& part = specs_[slot.spec].parts[part_index];
  const double length = part.segment_direction.norm(), clearance = std::sqrt(specs_[slot.spec].scale);
  const Eigen::Vector2d along = part.segment_direction / length, normal(-along(1), along(0));
  const Eigen::Vector2d p(cheb::evaluate(x_[0], tau), cheb::evaluate(y_[0], tau));
  const Eigen::Vector2d p_tau(cheb::evaluate(x_[1], tau), cheb::evaluate(y_[1], tau));
  const double w = along.dot(p - part.segment_start);
  // dw/dz = along.u + (along.p_tau) dtau*/dz, dtau*/dz = -(normal.u) / (normal.p_tau).
  const double drift = normal.dot(p_tau) != 0.0 ? along.dot(p_tau) / normal.dot(p_tau) : 0.0;
  const double sign = w < 0.5 * length ? -1.0 : 1.0;  // toward the nearer end
  for (int j = 0; j < nf_; ++j) {
    const double u = cheb::evaluate(basis_[0].col(j), tau);
    for (int axis = 0; axis < 2; ++axis) jacobian_(s, axis * nf_ + j) = sign * (along(axis) - drift * normal(axis)) * u / clearance;
  }
  slot.part = part_index;
  slot.tau = tau;
  slot.active = true;
  slot.crossing = true;
  values_(s) = -(std::min(w, length - w) + clearance) / clearance;
}

bool ReducedNlp::far_from_path(const ConstraintSpec& spec) const {
  if (spec.kind != ConstraintKind::obstacle && spec.kind != ConstraintKind::wall) return false;
  const ConstraintPart& part = spec.parts.front();
  if (spec.kind == ConstraintKind::obstacle)
    for (const ConstraintPart& p : spec.parts)
      if ((p.centre_x.tail(p.centre_x.size() - 1).array() != 0.0).any() ||
          (p.centre_y.tail(p.centre_y.size() - 1).array() != 0.0).any())
        return false;  // a moving centre
  const Eigen::Vector2d a = spec.kind == ConstraintKind::wall ? part.segment_start : Eigen::Vector2d(part.centre_x(0), part.centre_y(0));
  const Eigen::Vector2d b = spec.kind == ConstraintKind::wall ? Eigen::Vector2d(a + part.segment_direction) : a;
  return stays_farther(x_[0], y_[0], x_[1], y_[1], a, b, std::sqrt((1.0 + slack_bound) * spec.scale));
}

Extremum ReducedNlp::lowest(int constraint) const {
  Extremum out{std::numeric_limits<double>::infinity(), 0.0};
  for (int s = first_slot(constraint); s < first_slot(constraint + 1); ++s)
    if (slots_[s].active && values_(s) < out.value) out = {values_(s), slots_[s].tau};
  return out;
}

Eigen::Vector2d ReducedNlp::position(double tau) const {
  return Eigen::Vector2d(cheb::evaluate(x_[0], tau), cheb::evaluate(y_[0], tau));
}

Eigen::Vector2d ReducedNlp::position_tau(double tau) const {
  return Eigen::Vector2d(cheb::evaluate(x_[1], tau), cheb::evaluate(y_[1], tau));
}

void ReducedNlp::add_slot_hessians(const double* multipliers, Eigen::Ref<Eigen::MatrixXd> hessian) const {
  for (int s = 0; s < num_slots(); ++s) {
    const Slot& slot = slots_[s];
    if (!slot.active || slot.crossing || multipliers[s] == 0.0) continue;  // a crossing's Hessian: none (first order)
    const ConstraintSpec& spec = specs_[slot.spec];
    // Chain rule through c(g): c' times the Hessian of g / scale, plus c'' (grad g)(grad g)'.
    const double lambda = multipliers[s] * slot.first;
    const auto grad = grad_g_.row(s).transpose();
    if (slot.second != 0.0) hessian.noalias() += (multipliers[s] * slot.second) * grad * grad.transpose();
    // g is a quadratic in z at fixed tau: 2 weight S_ab u u' in block (a, b).
    const double a = lambda * 2.0 * spec.weight / spec.scale;
    const Eigen::Matrix2d& S = spec.parts[slot.part].metric;
    const auto u = u_.row(s).transpose();
    for (int row = 0; row < 2 && a != 0.0; ++row)
      for (int col = 0; col < 2; ++col)
        if (S(row, col) != 0.0) hessian.block(row * nf_, col * nf_, nf_, nf_).noalias() += (a * S(row, col)) * u * u.transpose();
    // The minimizer tau*(z) moves with z (g_tau = 0 there): d^2/dz^2 g(tau*(z), z) adds
    // -g_ztau g_ztau' / g_tautau. Skipped where the minimum is degenerate, whose curvature is noise.
    if (!slot.at_end && slot.curvature > 1e-10) {
      const auto w = w_.row(s).transpose();
      hessian.noalias() -= (lambda / slot.curvature) * w * w.transpose();
    }
  }
}

}  // namespace omnitraj::detail
