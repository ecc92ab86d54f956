#include "reduced_nlp.hpp"

#include "distance_bound.hpp"
#include "trajectory/integer_power.hpp"

#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/version_config.hpp>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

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
// A path within this part of a wall's clearance from the wall's line, at a minimum of its band's
// constraint, crosses the line there (the minimizer of h^2 is exact to rounding where h changes
// sign, and a path that only touches the line this closely is at the crossing's edge anyway).
constexpr double crossing_tolerance = 1e-7;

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


// tau^a (1 - tau)^b in powers of tau as a Chebyshev series, by the binomial theorem.
Eigen::VectorXd bubble_series(int a, int b) {
  Eigen::VectorXd monomial = Eigen::VectorXd::Zero(a + b + 1);
  for (int k = 0, binomial = 1; k <= b; binomial = binomial * (b - k) / (k + 1), ++k) monomial(a + k) = (k % 2 ? -1.0 : 1.0) * binomial;
  return cheb::from_monomial(monomial);
}

}  // namespace

ReducedNlp::ReducedNlp(Problem problem, int minima_per_constraint)
    : problem_(std::move(problem)),
      n_(problem_.degree),
      tf_(problem_.tf),
      // A constraint polynomial of degree 2n has at most n local minima: more slots stay padding.
      minima_per_constraint_(std::min(minima_per_constraint, problem_.degree)) {
  const Problem& p = problem_;
  Piece piece;
  piece.duration = tf_;
  piece.order0 = p.start_acceleration ? 3 : 2;
  piece.order1 = p.goal_acceleration ? 3 : 2;
  piece.nf = n_ + 1 - piece.order0 - piece.order1;
  // A free goal position is a variable of each axis, after q's: the Hermite polynomial whose value
  // at tau = 1 is 1 and whose other boundary values are 0 (as a route's join position).
  piece.cols = piece.nf + (p.free_goal_position ? 1 : 0);
  const Eigen::VectorXd bubble = bubble_series(piece.order0, piece.order1);
  piece.basis[0] = Eigen::MatrixXd::Zero(n_ + 1, piece.cols);
  for (int j = 0; j < piece.nf; ++j)
    cheb::multiply_add(bubble, Eigen::VectorXd::Unit(j + 1, j), 1.0, piece.basis[0].col(j).head(j + bubble.size()));
  if (p.free_goal_position)
    piece.basis[0].col(piece.nf) = hermite(Eigen::VectorXd::Zero(piece.order0), Eigen::VectorXd::Unit(piece.order1, 0), n_);
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::VectorXd at1 = boundary_values(p.goal, p.goal_acceleration, axis, tf_);
    if (p.free_goal_position) at1(0) = 0.0;
    (axis == 0 ? piece.x_offset[0] : piece.y_offset[0]) = hermite(boundary_values(p.start, p.start_acceleration, axis, tf_), at1, n_);
  }
  piece.specs = constraint_specs(p);
  columns_ = piece.cols;
  add_piece(std::move(piece), true);
  finish();
}

ReducedNlp::ReducedNlp(Problem problem, const std::vector<double>& durations, const std::vector<Items>& near,
                       int minima_per_constraint)
    : problem_(std::move(problem)),
      n_(problem_.degree),
      tf_(problem_.tf),
      minima_per_constraint_(std::min(minima_per_constraint, problem_.degree)) {
  const Problem& p = problem_;
  const int count = static_cast<int>(durations.size());
  // The joins: position, velocity and acceleration continuous, and jerk where a middle piece
  // keeps a free coefficient with four conditions at each end.
  const int joins = n_ >= 7 ? 4 : 3;
  // A join's variables in length units: its state's k-th derivative times tf^k.
  std::vector<int> order0(count), order1(count), free(count);
  int next = 0;
  std::vector<int> join_col(count, 0), free_col(count, 0);
  for (int k = 0; k < count; ++k) {
    order0[k] = k > 0 ? joins : (p.start_acceleration ? 3 : 2);
    order1[k] = k + 1 < count ? joins : (p.goal_acceleration ? 3 : 2);
    free[k] = n_ + 1 - order0[k] - order1[k];
    if (k > 0) {
      join_col[k] = next;
      next += joins;
    }
    free_col[k] = next;
    next += free[k];
  }
  columns_ = next;
  double t0 = 0.0;
  for (int k = 0; k < count; ++k) {
    Piece piece;
    piece.t0 = t0;
    piece.duration = durations[k];
    t0 += durations[k];
    piece.order0 = order0[k];
    piece.order1 = order1[k];
    piece.nf = free[k];
    piece.col = k > 0 ? join_col[k] : free_col[0];
    piece.cols = (k > 0 ? joins : 0) + free[k] + (k + 1 < count ? joins : 0);
    piece.free_col = free_col[k] - piece.col;
    piece.basis[0] = Eigen::MatrixXd::Zero(n_ + 1, piece.cols);
    const Eigen::VectorXd bubble = bubble_series(piece.order0, piece.order1);
    for (int j = 0; j < piece.nf; ++j)
      cheb::multiply_add(bubble, Eigen::VectorXd::Unit(j + 1, j), 1.0,
                         piece.basis[0].col(piece.free_col + j).head(j + bubble.size()));
    // A join's value of derivative d, in this piece's normalized time: the variable times (T / tf)^d.
    const double ratio = piece.duration / tf_;
    for (int d = 0; d < joins; ++d) {
      if (k > 0)
        piece.basis[0].col(d) = detail::integer_power(ratio, d) * hermite(Eigen::VectorXd::Unit(piece.order0, d),
                                                             Eigen::VectorXd::Zero(piece.order1), n_);
      if (k + 1 < count)
        piece.basis[0].col(piece.free_col + piece.nf + d) =
            detail::integer_power(ratio, d) * hermite(Eigen::VectorXd::Zero(piece.order0), Eigen::VectorXd::Unit(piece.order1, d), n_);
    }
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::VectorXd& offset = axis == 0 ? piece.x_offset[0] : piece.y_offset[0];
      offset = Eigen::VectorXd::Zero(n_ + 1);
      if (k == 0) offset += hermite(boundary_values(p.start, p.start_acceleration, axis, piece.duration),
                                    Eigen::VectorXd::Zero(piece.order1), n_);
      if (k + 1 == count) offset += hermite(Eigen::VectorXd::Zero(piece.order0),
                                            boundary_values(p.goal, p.goal_acceleration, axis, piece.duration), n_);
    }
    // Its constraints: its items in its time window, their indices the problem's.
    const Problem whole = time_window(p, piece.t0, piece.duration);
    Problem window = whole;
    window.obstacles.clear();
    window.walls.clear();
    for (int i : near[k].obstacles) window.obstacles.push_back(whole.obstacles[i]);
    for (int i : near[k].walls) window.walls.push_back(whole.walls[i]);
    piece.specs = constraint_specs(window);
    for (ConstraintSpec& spec : piece.specs) {
      if (spec.kind == ConstraintKind::obstacle) spec.index = near[k].obstacles[spec.index];
      if (spec.kind == ConstraintKind::wall) spec.index = near[k].walls[spec.index];
    }
    add_piece(std::move(piece), k + 1 == count);
  }
  finish();
}

void ReducedNlp::add_piece(Piece piece, bool last) {
  const Problem& p = problem_;
  const int index = static_cast<int>(pieces_.size());
  for (int k = 1; k < 4; ++k) {
    piece.basis[k].resize(n_ + 1, piece.cols);
    for (int j = 0; j < piece.cols; ++j) differentiate(piece.basis[k - 1].col(j), piece.basis[k].col(j));
    piece.x_offset[k].resize(n_ + 1);
    piece.y_offset[k].resize(n_ + 1);
    differentiate(piece.x_offset[k - 1], piece.x_offset[k]);
    differentiate(piece.y_offset[k - 1], piece.y_offset[k]);
  }
  // The least-squares map from a series to q's coefficients, by a rank-revealing QR, formed once
  // here (its template kept out of the header, which a dozen files include).
  const Eigen::MatrixXd bubble = piece.basis[0].middleCols(piece.free_col, piece.nf);
  piece.bubble_fit = bubble.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(n_ + 1, n_ + 1));
  for (int k = 0; k < 4; ++k) {
    piece.x[k].resize(n_ + 1);
    piece.y[k].resize(n_ + 1);
  }
  // A piece's ends: the route's start and goal fix position and velocity there, and an
  // acceleration unless it is free; a join's state is free, a slot of every constraint there, and
  // so is a free goal position of every shape's and bound's.
  const bool first = index == 0;
  for (std::size_t j = 0; j < piece.specs.size(); ++j) {
    const ConstraintSpec& spec = piece.specs[j];
    constraints_.push_back({index, static_cast<int>(j), static_cast<int>(slots_.size())});
    for (int k = 0; k < minima_per_constraint_; ++k) slots_.push_back({static_cast<int>(j), false, 0.0, index});
    if (!first || (spec.order >= 2 && !p.start_acceleration)) slots_.push_back({static_cast<int>(j), true, 0.0, index});
    if (last && ((spec.order >= 2 && !p.goal_acceleration) || (spec.order == 0 && p.free_goal_position)))
      slots_.push_back({static_cast<int>(j), true, 1.0, index});
    piece.parts.emplace_back();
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
      if (std::find(minimizer_degree_.begin(), minimizer_degree_.end(), cache.degree) == minimizer_degree_.end())
        minimizer_degree_.push_back(cache.degree);
      piece.parts.back().push_back(std::move(cache));
    }
  }
  pieces_.push_back(std::move(piece));
}

void ReducedNlp::finish() {
  const Problem& p = problem_;
  // The cost, the pieces' sum: each piece's Chebyshev coefficients are A_k z + c0_k, and the cost
  // measures the position from the start (cost.hpp): c0 is the offset less the start.
  const int N = columns_;
  H_ = Eigen::MatrixXd::Zero(2 * N, 2 * N);
  g_ = Eigen::VectorXd::Zero(2 * N);
  c_ = 0.0;
  for (const Piece& piece : pieces_) {
    const Eigen::MatrixXd P = cost_matrix(n_, piece.duration, p.Q, p.R);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * (n_ + 1), 2 * N);
    A.block(0, piece.col, n_ + 1, piece.cols) = piece.basis[0];
    A.block(n_ + 1, N + piece.col, n_ + 1, piece.cols) = piece.basis[0];
    Eigen::VectorXd c0(2 * (n_ + 1));
    c0 << piece.x_offset[0], piece.y_offset[0];
    c0(0) -= p.start(0);
    c0(n_ + 1) -= p.start(1);
    H_ += A.transpose() * P * A;
    g_ += A.transpose() * (P * c0);
    c_ += 0.5 * c0.dot(P * c0);
  }
  H_ = (0.5 * (H_ + H_.transpose())).eval();  // eval: H_ is read and written in one expression
  hz_.resize(2 * N);

  const double chord = p.free_goal_position ? 0.0 : (p.goal.head<2>() - p.start.head<2>()).norm();
  const double motion = std::max({chord, p.start.tail<2>().norm() * tf_, p.goal.tail<2>().norm() * tf_});
  double largest_radius = 0.0;
  for (const Obstacle& o : problem_.obstacles) largest_radius = std::max(largest_radius, o.radius);
  length_scale_ = motion > 0.0 ? motion : largest_radius > 0.0 ? largest_radius : 1.0;

  int largest = 1, widest = 1;
  for (int degree : minimizer_degree_) largest = std::max(largest, degree);
  for (const Piece& piece : pieces_) widest = std::max(widest, piece.cols);
  const Eigen::Index count = static_cast<Eigen::Index>(slots_.size());
  values_ = Eigen::VectorXd::Ones(count);
  jacobian_ = Eigen::MatrixXd::Zero(count, 2 * N);
  grad_g_ = Eigen::MatrixXd::Zero(count, 2 * N);
  u_ = Eigen::MatrixXd::Zero(count, widest);
  w_ = Eigen::MatrixXd::Zero(count, 2 * N);
  x_part_.resize(n_ + 1);
  y_part_.resize(n_ + 1);
  poly_.resize(largest + 1);
  poly_d1_.resize(largest + 1);
  poly_d2_.resize(largest + 1);
  minimizers_.reserve(minimizer_degree_.size());
  for (int degree : minimizer_degree_) minimizers_.emplace_back(degree);
  candidates_.reserve(4 * (largest + 2));
}

IntervalMinimizer& ReducedNlp::minimizer(int degree) {
  std::size_t i = 0;
  while (minimizer_degree_[i] != degree) ++i;
  return minimizers_[i];
}

const ReducedNlp::Piece& ReducedNlp::piece_at(double tau, double& local) const {
  const double t = tau * tf_;
  std::size_t k = 0;
  while (k + 1 < pieces_.size() && t >= pieces_[k + 1].t0) ++k;
  const Piece& piece = pieces_[k];
  local = pieces_.size() == 1 ? tau : (t - piece.t0) / piece.duration;
  return piece;
}

int ReducedNlp::part_at(const Piece& piece, const ConstraintSpec& spec, double tau) const {
  const Eigen::Vector2d position(cheb::evaluate(piece.x[0], tau), cheb::evaluate(piece.y[0], tau));
  for (std::size_t q = 0; q < spec.parts.size(); ++q)
    if (spec.parts[q].applies(tau, position)) return static_cast<int>(q);
  return 0;
}

Trajectory ReducedNlp::trajectory(const Eigen::Ref<const Eigen::VectorXd>& z) const {
  std::vector<Trajectory> out;
  for (const Piece& piece : pieces_) {
    Eigen::VectorXd x(n_ + 1), y(n_ + 1);
    x.noalias() = piece.x_offset[0] + piece.basis[0] * z.segment(piece.col, piece.cols);
    y.noalias() = piece.y_offset[0] + piece.basis[0] * z.segment(columns_ + piece.col, piece.cols);
    out.push_back(Trajectory::from_chebyshev(std::move(x), std::move(y), piece.duration));
  }
  return Trajectory::from_pieces(std::move(out));
}

Eigen::VectorXd ReducedNlp::from_trajectory(const Trajectory& guess) const {
  const Eigen::VectorXd nodes = cheb::nodes(n_);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * columns_);
  for (const Piece& piece : pieces_) {
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::VectorXd f(n_ + 1);
      for (int j = 0; j <= n_; ++j) f(j) = guess.position(piece.t0 + nodes(j) * piece.duration)(axis);
      f = cheb::interpolate(f);
      // The boundary values the piece's h meets: f's own at a route's start and goal (as many as
      // the boundary conditions fix), the guess's state at a join, where it is a variable too.
      Eigen::VectorXd at0(piece.order0), at1(piece.order1), d = f;
      const bool first = piece.t0 == 0.0, last = &piece == &pieces_.back();
      for (int k = 0; k < std::max(piece.order0, piece.order1); ++k) {
        const double chain = detail::integer_power(piece.duration, k);  // d^k/dtau^k = T^k d^k/dt^k
        if (k < piece.order0) at0(k) = first ? cheb::evaluate(d, 0.0) : chain * guess.derivative(piece.t0, k)(axis);
        if (k < piece.order1)
          at1(k) = last ? cheb::evaluate(d, 1.0) : chain * guess.derivative(piece.t0 + piece.duration, k)(axis);
        Eigen::VectorXd next(std::max<Eigen::Index>(1, d.size() - 1));
        cheb::derivative(d, next);
        d = next;
      }
      auto block = z.segment(axis * columns_ + piece.col, piece.cols);
      block.segment(piece.free_col, piece.nf).noalias() = piece.bubble_fit * (f - hermite(at0, at1, n_));
      // A join's variables: its k-th derivative times tf^k (its piece's value times (tf / T)^k).
      const double ratio = tf_ / piece.duration;
      for (int k = 0; k < piece.order0 && !first; ++k) block(k) = detail::integer_power(ratio, k) * at0(k);
      for (int k = 0; k < piece.order1 && !last; ++k) block(piece.free_col + piece.nf + k) = detail::integer_power(ratio, k) * at1(k);
      if (last && problem_.free_goal_position) block(piece.free_col + piece.nf) = at1(0);
    }
  }
  return z;
}

Eigen::VectorXd ReducedNlp::through_points(const std::vector<Anchor>& points) const {
  const double mu = 1e3 * H_.diagonal().maxCoeff();
  Eigen::MatrixXd system = H_;
  Eigen::VectorXd rhs = -g_;
  Eigen::VectorXd basis(columns_);
  Eigen::Vector2d offset;
  for (const auto& [tau, point] : points) {
    position_map(tau, basis, offset);
    const Eigen::MatrixXd outer = mu * basis * basis.transpose();
    system.topLeftCorner(columns_, columns_) += outer;
    system.bottomRightCorner(columns_, columns_) += outer;
    rhs.head(columns_) += mu * (point(0) - offset(0)) * basis;
    rhs.tail(columns_) += mu * (point(1) - offset(1)) * basis;
  }
  return system.ldlt().solve(rhs);
}

// The first basis function is tau^a (1 - tau)^b T_0, with its peak at tau = a / (a + b).
double ReducedNlp::bump_shape(double tau) const {
  const Piece& piece = pieces_.front();
  const auto bubble = [&](double t) { return detail::integer_power(t, piece.order0) * detail::integer_power(1.0 - t, piece.order1); };
  return bubble(tau) / bubble(static_cast<double>(piece.order0) / (piece.order0 + piece.order1));
}

Eigen::VectorXd ReducedNlp::bend(const Eigen::Ref<const Eigen::VectorXd>& z, const Eigen::Vector2d& height) const {
  const Piece& piece = pieces_.front();
  const double peak = static_cast<double>(piece.order0) / (piece.order0 + piece.order1);
  const double bubble = detail::integer_power(peak, piece.order0) * detail::integer_power(1.0 - peak, piece.order1);
  Eigen::VectorXd bent = z;
  bent(piece.free_col) += height(0) / bubble;
  bent(columns_ + piece.free_col) += height(1) / bubble;
  return bent;
}

void ReducedNlp::position_map(double tau, Eigen::Ref<Eigen::VectorXd> basis, Eigen::Vector2d& offset) const {
  double local = 0.0;
  const Piece& piece = piece_at(tau, local);
  basis.setZero();
  for (int j = 0; j < piece.cols; ++j) basis(piece.col + j) = cheb::evaluate(piece.basis[0].col(j), local);
  offset << cheb::evaluate(piece.x_offset[0], local), cheb::evaluate(piece.y_offset[0], local);
}

Eigen::VectorXd ReducedNlp::unconstrained_optimum() const {
  // H is positive definite (R is, and no nonzero z has a zero second derivative); a failed
  // Cholesky factorization would be a numerical breakdown, not a property of the problem.
  const Eigen::LLT<Eigen::MatrixXd> llt(H_);
  if (llt.info() != Eigen::Success) {
#if OMNITRAJ_EXCEPTIONS
    throw std::runtime_error("cost Hessian is not numerically positive definite");
#else  // the firmware profile: a point no engine accepts, which ends the solve as a numerical error
    return Eigen::VectorXd::Constant(g_.size(), std::numeric_limits<double>::quiet_NaN());
#endif
  }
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

bool ReducedNlp::evaluate(const Eigen::Ref<const Eigen::VectorXd>& z, Skip skip) {
  const bool skipping = skip != Skip::none;
  const double room = skip == Skip::met ? 0.0 : slack_bound;
  for (Piece& piece : pieces_)
    for (int k = 0; k < 4; ++k) {
      piece.x[k].noalias() = piece.x_offset[k] + piece.basis[k] * z.segment(piece.col, piece.cols);
      piece.y[k].noalias() = piece.y_offset[k] + piece.basis[k] * z.segment(columns_ + piece.col, piece.cols);
    }
  for (std::size_t index = 0; index < constraints_.size(); ++index) {
    const Piece& piece = pieces_[constraints_[index].piece];
    const std::size_t j = constraints_[index].spec;
    const int first = constraints_[index].first_slot;
    const ConstraintSpec& spec = piece.specs[j];
    const int k = spec.order;
    const Eigen::Index length = n_ + 1 - k;
    // Candidates from every part where it applies: strict local minima, plus the lowest critical
    // point if it is a degenerate minimum below the ends, which decides feasibility even where
    // g_tautau vanishes.
    candidates_.clear();
    double at_ends = std::numeric_limits<double>::infinity();
    Candidate lowest{at_ends, 0.0, -1, 0.0};
    const bool far = skipping && far_from_path(piece, spec, room);
    for (std::size_t q = 0; q < spec.parts.size() && !far; ++q) {
      const ConstraintPart& part = spec.parts[q];
      const PartCache& cache = piece.parts[j][q];
      auto px = x_part_.head(length), py = y_part_.head(length);
      if (cache.restrict.size() > 0) {
        px.noalias() = cache.restrict * piece.x[k].head(length);
        py.noalias() = cache.restrict * piece.y[k].head(length);
      } else {
        px = piece.x[k].head(length);
        py = piece.y[k].head(length);
      }
      auto g = poly_.head(cache.degree + 1);
      constraint_polynomial(spec, part, px, py, g);
      // |T_k| <= 1: g >= c_0 - sum_k |c_k| over the whole part.
      if (skipping && g(0) - g.tail(cache.degree).cwiseAbs().sum() >= room * spec.scale) continue;
      auto g1 = poly_d1_.head(std::max(1, cache.degree));
      cheb::derivative(g, g1);
      auto g2 = poly_d2_.head(std::max(1, cache.degree - 1));
      cheb::derivative(g1, g2);
      IntervalMinimizer& m = minimizer(cache.degree);
      const int count = skipping ? m.find_critical_points_below(g, room * spec.scale) : m.find_critical_points(g);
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
        const Eigen::Vector2d at(cheb::evaluate(piece.x[0], tau), cheb::evaluate(piece.y[0], tau));
        if (part.segment_direction.squaredNorm() > 0.0 && !part.applies(tau, at)) continue;
        Candidate c{cheb::evaluate(g, sigma), tau, static_cast<int>(q), cheb::evaluate(g2, sigma) / (span * span)};
        // A crossing, where the path is on the wall's line: fill_crossing, whatever g_tautau is.
        // Judged by the line's signed distance itself, not by g = h^2 - c^2, whose value there
        // carries the rounding of c^2 - c^2: its square root, sqrt(eps) c, would hide a crossing.
        if (cache.band) {
          const Eigen::Vector2d normal(-part.segment_direction(1), part.segment_direction(0));
          if (std::abs(normal.dot(at - part.segment_start)) < crossing_tolerance * normal.norm() * std::sqrt(spec.scale))
            c.curvature = -1.0;
        }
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
      if (c.curvature == -1.0) fill_crossing(first + kept, c.tau, c.part);
      else fill_slot(first + kept, c.tau, c.part, c.curvature / spec.scale);
      ++kept;
    }
    for (int q = kept; q < minima_per_constraint_; ++q) {
      const int s = first + q;
      slots_[s].active = false;
      values_(s) = 1.0;
      jacobian_.row(s).setZero();
    }
    const int end = first_slot(static_cast<int>(index) + 1);
    for (int s = first + minima_per_constraint_; s < end; ++s)
      fill_slot(s, slots_[s].end_tau, part_at(piece, spec, slots_[s].end_tau), 0.0);
  }
  return values_.allFinite() && jacobian_.allFinite();
}

void ReducedNlp::fill_slot(int s, double tau, int part_index, double curvature) {
  Slot& slot = slots_[s];
  const Piece& piece = pieces_[slot.piece];
  const ConstraintSpec& spec = piece.specs[slot.spec];
  const ConstraintPart& part = spec.parts[part_index];
  const PartCache& cache = piece.parts[slot.spec][part_index];
  const int k = spec.order;
  // e = q - c(tau) and its tau-derivative, with c's series in sigma = (tau - lo) / (hi - lo).
  const double span = part.hi - part.lo, sigma = (tau - part.lo) / span;
  const Eigen::Vector2d q(cheb::evaluate(piece.x[k], tau), cheb::evaluate(piece.y[k], tau));
  const Eigen::Vector2d e = q - Eigen::Vector2d(cheb::evaluate(part.centre_x, sigma), cheb::evaluate(part.centre_y, sigma));
  const Eigen::Vector2d e_tau = Eigen::Vector2d(cheb::evaluate(piece.x[k + 1], tau), cheb::evaluate(piece.y[k + 1], tau)) -
                                Eigen::Vector2d(cheb::evaluate(cache.centre_x_sigma, sigma), cheb::evaluate(cache.centre_y_sigma, sigma)) / span;
  // dg/dq = 2 w S e + l and d g_tau / dq, d g_tau / dq_tau, per axis, scaled by 1 / scale.
  const Eigen::Vector2d dg = (2.0 * spec.weight * (part.metric * e) + spec.linear) / spec.scale;
  const Eigen::Vector2d dg_tau = 2.0 * spec.weight * (part.metric * e_tau) / spec.scale;
  for (int j = 0; j < piece.cols; ++j) {
    const double u = cheb::evaluate(piece.basis[k].col(j), tau);
    const double u_tau = cheb::evaluate(piece.basis[k + 1].col(j), tau);
    u_(s, j) = u;
    for (int axis = 0; axis < 2; ++axis) {
      grad_g_(s, axis * columns_ + piece.col + j) = dg(axis) * u;
      w_(s, axis * columns_ + piece.col + j) = dg_tau(axis) * u + dg(axis) * u_tau;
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
    slot.second = -sign * detail::integer_power(rho / norm, 3) / 4.0;
    values_(s) = sign * (norm - rho) / rho;
  }
  jacobian_.row(s) = slot.first * grad_g_.row(s);
}

void ReducedNlp::fill_crossing(int s, double tau, int part_index) {
  Slot& slot = slots_[s];
  const Piece& piece = pieces_[slot.piece];
  const ConstraintPart& part = piece.specs[slot.spec].parts[part_index];
  const double length = part.segment_direction.norm(), clearance = std::sqrt(piece.specs[slot.spec].scale);
  const Eigen::Vector2d along = part.segment_direction / length, normal(-along(1), along(0));
  const Eigen::Vector2d p(cheb::evaluate(piece.x[0], tau), cheb::evaluate(piece.y[0], tau));
  const Eigen::Vector2d p_tau(cheb::evaluate(piece.x[1], tau), cheb::evaluate(piece.y[1], tau));
  const double w = along.dot(p - part.segment_start);
  // dw/dz = along.u + (along.p_tau) dtau*/dz, dtau*/dz = -(normal.u) / (normal.p_tau).
  const double drift = normal.dot(p_tau) != 0.0 ? along.dot(p_tau) / normal.dot(p_tau) : 0.0;
  const double sign = w < 0.5 * length ? -1.0 : 1.0;  // toward the nearer end
  for (int j = 0; j < piece.cols; ++j) {
    const double u = cheb::evaluate(piece.basis[0].col(j), tau);
    for (int axis = 0; axis < 2; ++axis)
      jacobian_(s, axis * columns_ + piece.col + j) = sign * (along(axis) - drift * normal(axis)) * u / clearance;
  }
  slot.part = part_index;
  slot.tau = tau;
  slot.active = true;
  slot.crossing = true;
  values_(s) = -(std::min(w, length - w) + clearance) / clearance;
}

bool ReducedNlp::far_from_path(const Piece& piece, const ConstraintSpec& spec, double room) const {
  if (spec.kind != ConstraintKind::obstacle && spec.kind != ConstraintKind::wall) return false;
  const ConstraintPart& part = spec.parts.front();
  if (spec.kind == ConstraintKind::obstacle)
    for (const ConstraintPart& p : spec.parts)
      if ((p.centre_x.tail(p.centre_x.size() - 1).array() != 0.0).any() ||
          (p.centre_y.tail(p.centre_y.size() - 1).array() != 0.0).any())
        return false;  // a moving centre
  const Eigen::Vector2d a = spec.kind == ConstraintKind::wall ? part.segment_start : Eigen::Vector2d(part.centre_x(0), part.centre_y(0));
  const Eigen::Vector2d b = spec.kind == ConstraintKind::wall ? Eigen::Vector2d(a + part.segment_direction) : a;
  // The SQP's model keeps the constraints of the one-pass bound: dropping nearer ones lets a step
  // leap past a circle to its other side (the paper's field at degree 7 and up then ends at J 2.5).
  return stays_farther(piece.x[0], piece.y[0], piece.x[1], piece.y[1], a, b, std::sqrt((1.0 + room) * spec.scale), 16,
                       room == 0.0 ? max_halvings : 0);
}

Extremum ReducedNlp::lowest(int constraint) const {
  Extremum out{std::numeric_limits<double>::infinity(), 0.0};
  const Piece& piece = pieces_[constraints_[constraint].piece];
  for (int s = first_slot(constraint); s < first_slot(constraint + 1); ++s)
    if (slots_[s].active && values_(s) < out.value)
      out = {values_(s), pieces_.size() == 1 ? slots_[s].tau : (piece.t0 + slots_[s].tau * piece.duration) / tf_};
  return out;
}

Eigen::Vector2d ReducedNlp::position(double tau) const {
  double local = 0.0;
  const Piece& piece = piece_at(tau, local);
  return Eigen::Vector2d(cheb::evaluate(piece.x[0], local), cheb::evaluate(piece.y[0], local));
}

Eigen::Vector2d ReducedNlp::position_tau(double tau) const {
  double local = 0.0;
  const Piece& piece = piece_at(tau, local);
  const double chain = tf_ / piece.duration;  // d/dtau of the whole = tf / T d/dtau of the piece
  return chain * Eigen::Vector2d(cheb::evaluate(piece.x[1], local), cheb::evaluate(piece.y[1], local));
}

void ReducedNlp::add_slot_hessians(const double* multipliers, Eigen::Ref<Eigen::MatrixXd> hessian) const {
  for (int s = 0; s < num_slots(); ++s) {
    const Slot& slot = slots_[s];
    if (!slot.active || slot.crossing || multipliers[s] == 0.0) continue;  // a crossing's Hessian: none (first order)
    const Piece& piece = pieces_[slot.piece];
    const ConstraintSpec& spec = piece.specs[slot.spec];
    // Only the piece's columns of each axis are nonzero: the blocks (a, b) of those.
    const int cols = piece.cols;
    const auto block = [&](int a, int b) { return hessian.block(a * columns_ + piece.col, b * columns_ + piece.col, cols, cols); };
    const auto outer = [&](const Eigen::MatrixXd& rows, double scale) {
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const auto left = rows.row(s).segment(a * columns_ + piece.col, cols).transpose();
          const auto right = rows.row(s).segment(b * columns_ + piece.col, cols);
          block(a, b).noalias() += (scale * left) * right;
        }
    };
    // Chain rule through c(g): c' times the Hessian of g / scale, plus c'' (grad g)(grad g)'.
    const double lambda = multipliers[s] * slot.first;
    if (slot.second != 0.0) outer(grad_g_, multipliers[s] * slot.second);
    // g is a quadratic in z at fixed tau: 2 weight S_ab u u' in block (a, b).
    const double a = lambda * 2.0 * spec.weight / spec.scale;
    const Eigen::Matrix2d& S = spec.parts[slot.part].metric;
    const auto u = u_.row(s).head(cols).transpose();
    for (int row = 0; row < 2 && a != 0.0; ++row)
      for (int col = 0; col < 2; ++col)
        if (S(row, col) != 0.0) block(row, col).noalias() += (a * S(row, col)) * u * u.transpose();
    // The minimizer tau*(z) moves with z (g_tau = 0 there): d^2/dz^2 g(tau*(z), z) adds
    // -g_ztau g_ztau' / g_tautau. Skipped where the minimum is degenerate, whose curvature is noise.
    if (!slot.at_end && slot.curvature > 1e-10) outer(w_, -lambda / slot.curvature);
  }
}

}  // namespace omnitraj::detail
