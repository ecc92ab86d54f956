#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include "certify_knowing.hpp"
#include "minimum_work.hpp"
#include "integer_power.hpp"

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

Extremum constraint_minimum(const ConstraintSpec& spec, const Trajectory& trajectory) {
  if (trajectory.piece_count() > 1) {
    detail::reject("trajectory", "must be a single polynomial: a constraint of pieces is of each piece's time window");
    return {std::numeric_limits<double>::quiet_NaN(), 0.0};
  }
  detail::MinimumWork work(spec, trajectory.degree());
  return detail::constraint_minimum(spec, trajectory, work);
}

namespace detail {

// The boundary conditions' residuals in the length units of normalized time: positions, tf times
// velocities and, where given, tf^2 times accelerations; for pieces, those of their joins too
// (position, velocity and acceleration continuous), each in the normalized time of the shorter of
// the two pieces that meet there, in which the join is made.
double boundary_error(const Problem& p, const Trajectory& t) {
  const double tf = t.duration();
  // A single polynomial is its own first and last piece: no copies (Certifier allocates nothing).
  const std::vector<Trajectory> pieces = t.piece_count() > 1 ? t.pieces() : std::vector<Trajectory>();
  const Trajectory &first = pieces.empty() ? t : pieces.front(), &last = pieces.empty() ? t : pieces.back();
  const double end = last.duration();
  double error = std::max({(first.position(0.0) - p.start.head<2>()).cwiseAbs().maxCoeff(),
                           tf * (first.velocity(0.0) - p.start.tail<2>()).cwiseAbs().maxCoeff(),
                           tf * (last.velocity(end) - p.goal.tail<2>()).cwiseAbs().maxCoeff()});
  if (!p.free_goal_position) error = std::max(error, (last.position(end) - p.goal.head<2>()).cwiseAbs().maxCoeff());
  if (p.start_acceleration) error = std::max(error, tf * tf * (first.acceleration(0.0) - *p.start_acceleration).cwiseAbs().maxCoeff());
  if (p.goal_acceleration) error = std::max(error, tf * tf * (last.acceleration(end) - *p.goal_acceleration).cwiseAbs().maxCoeff());
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    const Trajectory &before = pieces[k - 1], &after = pieces[k];
    const double span = std::min(before.duration(), after.duration());
    double scale = 1.0;
    for (int d = 0; d <= 2; ++d, scale *= span)
      error = std::max(error, scale * (before.derivative(before.duration(), d) - after.derivative(0.0, d)).cwiseAbs().maxCoeff());
  }
  error /= problem_size(p);
  if (!p.heading) return error;
  // The heading's, in radians (and tf times rad/s) relative to the turn, at least one radian.
  const Trajectory* theta = t.heading_trajectory() ? t.heading_trajectory().get() : p.heading->plan.get();
  if (!theta) return std::numeric_limits<double>::infinity();  // the problem's heading is not met at all
  const Heading& h = *p.heading;
  const double turn = h.goal_unwrapped();
  const double heading_error = std::max({std::abs(theta->position(0.0)(0) - h.start), tf * std::abs(theta->velocity(0.0)(0) - h.start_rate),
                                         std::abs(theta->position(tf)(0) - turn), tf * std::abs(theta->velocity(tf)(0) - h.goal_rate)});
  return std::max(error, heading_error / std::max(1.0, std::abs(turn - h.start)));
}

MinimumWork::MinimumWork(const ConstraintSpec& spec, int degree) {
  const Eigen::Index length = std::max(0, degree + 1 - spec.order);
  Eigen::Index longest = 1;
  for (const ConstraintPart& part : spec.parts) {
    const bool whole = part.lo == 0.0 && part.hi == 1.0;
    restrict.push_back(whole || length == 0 ? Eigen::MatrixXd() : cheb::restriction(length, part.lo, part.hi));
    longest = std::max(longest, constraint_length(spec, part, length));
  }
  px.resize(length);
  py.resize(length);
  g.resize(longest);
  minimizers.resize(longest);
  if (length == 0) return;  // the derivative vanishes: nothing to minimize
  for (const ConstraintPart& part : spec.parts) {
    const Eigen::Index size = constraint_length(spec, part, length);
    if (!minimizers[size - 1]) minimizers[size - 1] = std::make_unique<IntervalMinimizer>(static_cast<int>(size) - 1);
  }
}

Extremum constraint_minimum(const ConstraintSpec& spec, const Trajectory& trajectory, MinimumWork& work) {
  const int n = trajectory.degree(), k = spec.order;
  const double tf = trajectory.duration();
  if (k > n) return {spec.value(0.0, Eigen::Vector2d::Zero(), trajectory.position(0.0)), 0.0};  // the derivative vanishes
  const auto dx = trajectory.x_chebyshev(k), dy = trajectory.y_chebyshev(k);
  // Each part's expanded g only locates the candidates: its coefficients carry rounding of the size
  // of |p|^2 (a long path past a small obstacle), so each candidate's margin is evaluated from
  // p(tau) itself, whose rounding is relative to the margin.
  const auto direct = [&](double tau) {
    const Eigen::Vector2d q(cheb::evaluate(dx, tau), cheb::evaluate(dy, tau));
    return spec.value(tau, q, trajectory.position(tau * tf));
  };
  Extremum worst{direct(0.0), 0.0};
  const auto consider = [&](double tau) {
    if (const double value = direct(tau); value < worst.value) worst = {value, tau};
  };
  for (std::size_t q = 0; q < spec.parts.size(); ++q) {
    const ConstraintPart& part = spec.parts[q];
    const Eigen::MatrixXd& restrict = work.restrict[q];
    if (restrict.size() > 0) {
      work.px.noalias() = restrict * dx;
      work.py.noalias() = restrict * dy;
    } else {
      work.px = dx;
      work.py = dy;
    }
    auto g = work.g.head(constraint_length(spec, part, work.px.size()));
    constraint_polynomial(spec, part, work.px, work.py, g);
    IntervalMinimizer& minimizer = *work.minimizers[g.size() - 1];
    // A wall's part applies only where the position projects within its range: the lowest g
    // elsewhere in [lo, hi] bounds nothing, so every critical point is a candidate there.
    const bool everywhere = std::isinf(part.s_low) && std::isinf(part.s_high);
    const int count = everywhere ? minimizer.find_minimum_candidates(g) : minimizer.find_critical_points(g);
    if (count < 0) return {std::numeric_limits<double>::quiet_NaN(), 0.0};  // no extremum known: no proof
    consider(part.lo);
    consider(part.hi);
    for (int i = 0; i < count; ++i) {
      const double tau = part.lo + (part.hi - part.lo) * minimizer.critical_point(i);
      if (part.applies(tau, trajectory.position(tau * tf))) consider(tau);
    }
  }
  return worst;
}

namespace {

// The sum of a Chebyshev series' terms past the constant: how far it can stray from that over [0, 1].
double spread(const Eigen::Ref<const Eigen::VectorXd>& c) { return c.size() > 1 ? c.tail(c.size() - 1).cwiseAbs().sum() : 0.0; }

// A lower bound of g over a piece whose position series are x, y (on its own [0, 1]), for a
// constraint on the position with a circle's or a band's metric: from the boxes that hold the
// position and each part's centre (|T_k| <= 1); -infinity for any other constraint.
double lower_bound(const ConstraintSpec& spec, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (spec.order != 0 || spec.weight < 0.0 || spec.linear != Eigen::Vector2d::Zero()) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector2d mid(x(0), y(0)), half(spread(x), spread(y));
  double least = std::numeric_limits<double>::infinity();
  for (const ConstraintPart& part : spec.parts) {
    // e = q - c lies in the box e_mid +- e_half.
    const Eigen::Vector2d e_mid = mid - Eigen::Vector2d(part.centre_x(0), part.centre_y(0));
    const Eigen::Vector2d e_half = half + Eigen::Vector2d(spread(part.centre_x), spread(part.centre_y));
    const auto gap_squared = [](double m, double h) {
      const double gap = std::max(0.0, std::abs(m) - h);
      return gap * gap;
    };
    const Eigen::Matrix2d& S = part.metric;
    double quadratic = 0.0;  // of e' S e >= 0
    if (S.isIdentity(0.0)) {
      quadratic = gap_squared(e_mid(0), e_half(0)) + gap_squared(e_mid(1), e_half(1));
    } else if (std::abs(S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0)) <= 1e-12 * S.trace()) {  // n n': (n . e)^2
      const Eigen::Vector2d n(std::sqrt(S(0, 0)), std::copysign(std::sqrt(S(1, 1)), S(0, 1)));
      quadratic = gap_squared(n.dot(e_mid), n.cwiseAbs().dot(e_half));
    }
    least = std::min(least, spec.weight * quadratic + part.offset(0) - spread(part.offset));
  }
  // Rounding of the series' sums: a bound a hair above the exact minimum skips nothing of weight.
  return least - 1e-12 * (std::abs(least) + spec.scale);
}

}  // namespace

Certificate certify_knowing(const Problem& problem, const Trajectory& trajectory, const std::vector<KnownMinimum>& known) {
  Certificate certificate;
  certificate.boundary_error = boundary_error(problem, trajectory);
  // The limits are judged on the trajectory's own duration, which is what its speeds follow from.
  Problem judged = problem;
  judged.tf = trajectory.duration();
  if (judged.heading && trajectory.heading_trajectory()) judged.heading->plan = trajectory.heading_trajectory();
  const std::vector<ConstraintSpec> specs = constraint_specs(judged);
  for (const ConstraintSpec& spec : specs)
    certificate.constraints.push_back({spec.name(), spec.kind, spec.index, std::numeric_limits<double>::infinity(),
                                       spec.scale, 0.0});
  const std::vector<Trajectory> pieces = trajectory.pieces();
  if (pieces.size() == 1) {
    for (std::size_t j = 0; j < specs.size(); ++j) {
      ConstraintMargin& c = certificate.constraints[j];
      if (j < known.size() && !std::isnan(known[j].margin)) {
        c.margin = known[j].margin;
        c.time = known[j].time;
        continue;
      }
      const Extremum worst = constraint_minimum(specs[j], trajectory);
      c.margin = worst.value;
      c.time = worst.tau * judged.tf;
    }
    return certificate;
  }
  // Pieces: each constraint's worst over every piece, each judged in its own time window (where
  // the obstacles are then); margins are absolute, relative to the whole's scale. Per constraint
  // the pieces come nearest first, and a piece whose bound lies above the worst found is skipped:
  // of a floor's walls, most are far from most pieces.
  const Eigen::VectorXd knots = trajectory.knots();
  std::vector<std::vector<ConstraintSpec>> windows;
  for (std::size_t k = 0; k < pieces.size(); ++k)
    windows.push_back(constraint_specs(time_window(judged, knots(k), pieces[k].duration())));
  std::vector<std::pair<double, std::size_t>> order(pieces.size());
  for (std::size_t j = 0; j < specs.size(); ++j) {
    for (std::size_t k = 0; k < pieces.size(); ++k)
      order[k] = {lower_bound(windows[k][j], pieces[k].x_chebyshev(), pieces[k].y_chebyshev()), k};
    std::sort(order.begin(), order.end());
    ConstraintMargin& c = certificate.constraints[j];
    for (const auto& [bound, k] : order) {
      if (bound >= c.margin) break;  // false for a NaN margin: no proof, every piece tried
      const Extremum worst = constraint_minimum(windows[k][j], pieces[k]);
      if (worst.value < c.margin || std::isnan(worst.value)) {
        c.margin = worst.value;
        c.time = knots(k) + worst.tau * pieces[k].duration();
      }
    }
  }
  return certificate;
}

}  // namespace detail

Certificate certify(const Problem& problem, const Trajectory& trajectory) { return detail::certify_knowing(problem, trajectory, {}); }

double peak_norm(const Trajectory& trajectory, int k) {
  if (k < 0) {
    detail::reject("k", "must be >= 0 (the order of the derivative)");
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (k > trajectory.degree()) return 0.0;
  // max |p^(k)|^2 = -min of g = -tf^-2k |d^k p / dtau^k|^2.
  ConstraintSpec spec{ConstraintKind::velocity, -1, k, -detail::integer_power(trajectory.duration(), -2 * k), Eigen::Vector2d::Zero(), 1.0,
                      {ConstraintPart{}}};
  const double peak_squared = -constraint_minimum(spec, trajectory).value;
  return std::isnan(peak_squared) ? peak_squared : std::sqrt(std::max(0.0, peak_squared));
}

}  // namespace omnitraj
