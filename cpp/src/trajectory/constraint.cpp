#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/constraint.hpp>

#include "integer_power.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace omnitraj {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// The Chebyshev series in sigma of a + b sigma.
Eigen::VectorXd line(double a, double b) { return (Eigen::VectorXd(2) << a + 0.5 * b, 0.5 * b).finished(); }

// -(a + b sigma)^2 in sigma: a circle's offset for a radius that grows linearly.
Eigen::VectorXd minus_square(double a, double b) {
  Eigen::VectorXd monomial(3);
  monomial << -a * a, -2.0 * a * b, -b * b;
  return cheb::from_monomial(monomial);
}

// A circle part on [lo, hi] of tau for an obstacle of radius r0 + growth min(t, growth_until) (the
// robot's included), where [lo, hi] lies on one side of growth_until.
ConstraintPart circle(const Obstacle& o, double r0, double tf, double lo, double hi) {
  ConstraintPart part;
  part.lo = lo;
  part.hi = hi;
  const double t0 = lo * tf, span = (hi - lo) * tf;  // t = t0 + span sigma
  const bool growing = t0 + 0.5 * span < o.growth_until;
  part.offset = minus_square(r0 + o.growth * std::min(t0, o.growth_until), growing ? o.growth * span : 0.0);
  if (!o.path) {
    part.centre_x = line(o.x + o.vx * t0, o.vx * span);
    part.centre_y = line(o.y + o.vy * t0, o.vy * span);
    return part;
  }
  const Trajectory& path = *o.path;
  if (t0 >= path.duration()) {  // past the path's end: its end state at its end velocity
    const Eigen::Vector2d p = path.position(path.duration()), v = path.velocity(path.duration());
    part.centre_x = line(p(0) + v(0) * (t0 - path.duration()), v(0) * span);
    part.centre_y = line(p(1) + v(1) * (t0 - path.duration()), v(1) * span);
    return part;
  }
  // Within the path's duration its position is a polynomial of its degree: interpolation at that
  // many Chebyshev points of [lo, hi] is exact.
  const Eigen::VectorXd sigma = cheb::nodes(path.degree());
  Eigen::VectorXd x(sigma.size()), y(sigma.size());
  for (Eigen::Index j = 0; j < sigma.size(); ++j) {
    const Eigen::Vector2d p = path.position(t0 + span * sigma(j));
    x(j) = p(0);
    y(j) = p(1);
  }
  part.centre_x = cheb::interpolate(x);
  part.centre_y = cheb::interpolate(y);
  return part;
}

// Adds scale * u v into out over the product T_i T_j = (T_{i+j} + T_{|i-j|}) / 2, where u(i) and
// v(j) are computed on the fly: the difference of two series is never stored.
template <class U, class V>
void add_product(Eigen::Index length, const U& u, const V& v, double scale, Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index i = 0; i < length; ++i) {
    const double ui = 0.5 * scale * u(i);
    if (ui == 0.0) continue;
    for (Eigen::Index j = 0; j < length; ++j) {
      out(i + j) += ui * v(j);
      out(std::abs(i - j)) += ui * v(j);
    }
  }
}

double at(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Index i) { return i < c.size() ? c(i) : 0.0; }

// The Chebyshev series of (a + b u)^2 for a series u.
Eigen::VectorXd square_of(double a, double b, const Eigen::VectorXd& u) {
  Eigen::VectorXd w = b * u;
  w(0) += a;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(2 * w.size() - 1);
  add_product(w.size(), w, w, 1.0, out);
  return out;
}

// The heading's constraints for its plan (Heading): limit^2 - omega^2, alpha_max^2 - alpha^2 and
// the rim speed's pair, each a polynomial in sigma = tau = t / tf of the plan's degree.
void add_heading(const Problem& p, std::vector<ConstraintSpec>& specs) {
  const Heading& h = *p.heading;
  const Trajectory& theta = *h.plan;
  const double tf = theta.duration();  // the problem's (validate)
  const Eigen::VectorXd omega = theta.x_chebyshev(1) / tf, alpha = theta.x_chebyshev(2) / (tf * tf);
  const auto add = [&](ConstraintKind kind, int index, int order, double weight, double scale, Eigen::VectorXd offset) {
    ConstraintSpec spec{kind, index, order, weight, Eigen::Vector2d::Zero(), scale, {ConstraintPart{}}};
    spec.parts[0].offset = std::move(offset);
    specs.push_back(std::move(spec));
  };
  const double rate = h.rate_limit();
  if (rate != no_limit) {
    Eigen::VectorXd g = -square_of(0.0, 1.0, omega);
    g(0) += rate * rate;
    add(ConstraintKind::heading_rate, -1, 0, 0.0, rate * rate, std::move(g));
  }
  if (h.alpha_max != no_limit) {
    Eigen::VectorXd g = -square_of(0.0, 1.0, alpha);
    g(0) += h.alpha_max * h.alpha_max;
    add(ConstraintKind::heading_acceleration, -1, 0, 0.0, h.alpha_max * h.alpha_max, std::move(g));
  }
  if (h.wheel_speed_max == no_limit) return;
  const double s = h.wheel_speed_max, weight = -detail::integer_power(p.tf, -2);
  if (h.wheel_angles.empty()) {  // any layout: |v| + rho |omega| <= s
    add(ConstraintKind::wheel_speed, -1, 1, weight, s * s, square_of(s, -h.base_radius, omega));
    add(ConstraintKind::wheel_speed, -2, 1, weight, s * s, square_of(s, h.base_radius, omega));
    return;
  }
  for (std::size_t i = 0; i < h.wheel_angles.size(); ++i) {  // s^2 - (d_i . v)^2 >= 0, the heading constant
    const Eigen::Vector2d d = h.wheel_direction(i);
    add(ConstraintKind::wheel_speed, static_cast<int>(i), 1, weight, s * s, Eigen::VectorXd::Constant(1, s * s));
    specs.back().parts[0].metric = d * d.transpose();
  }
}

}  // namespace

bool ConstraintPart::applies(double tau, const Eigen::Vector2d& position) const {
  if (tau < lo || tau > hi) return false;
  const double length2 = segment_direction.squaredNorm();
  if (length2 == 0.0) return true;
  const double s = (position - segment_start).dot(segment_direction) / length2;
  return s >= s_low && s <= s_high;
}

std::string ConstraintSpec::name() const {
  static const char* const sides[] = {"xmin", "ymin", "xmax", "ymax"};
  switch (kind) {
    case ConstraintKind::obstacle: return "obstacle " + std::to_string(index);
    case ConstraintKind::velocity: return "velocity";
    case ConstraintKind::acceleration: return "acceleration";
    case ConstraintKind::wall: return "wall " + std::to_string(index);
    case ConstraintKind::bound: return std::string("bound ") + sides[index];
    case ConstraintKind::heading_rate: return "heading rate";
    case ConstraintKind::heading_acceleration: return "heading acceleration";
    case ConstraintKind::wheel_speed: return index < 0 ? "wheel speed" : "wheel " + std::to_string(index);
  }
  return "?";
}

double ConstraintSpec::value(double tau, const Eigen::Vector2d& q, const Eigen::Vector2d& position) const {
  const ConstraintPart* part = &parts.front();
  for (const ConstraintPart& p : parts)
    if (p.applies(tau, position)) {
      part = &p;
      break;
    }
  const double sigma = part->hi > part->lo ? (tau - part->lo) / (part->hi - part->lo) : 0.0;
  const Eigen::Vector2d e = q - Eigen::Vector2d(cheb::evaluate(part->centre_x, sigma), cheb::evaluate(part->centre_y, sigma));
  return weight * e.dot(part->metric * e) + linear.dot(q) + cheb::evaluate(part->offset, sigma);
}

std::vector<ConstraintSpec> constraint_specs(const Problem& p) {
  std::vector<ConstraintSpec> specs;
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    const double r0 = o.radius + p.robot_radius;
    // Judged against the largest radius, at tf: d^2 - r(t)^2 + scale >= d^2 >= 0 then, which the
    // NLP's distance form needs.
    const double largest = r0 + o.radius_at(p.tf) - o.radius;
    ConstraintSpec spec{ConstraintKind::obstacle, static_cast<int>(i), 0, 1.0, Eigen::Vector2d::Zero(), largest * largest, {}};
    // A followed path: a part for each of its pieces within tf (each a polynomial of its degree),
    // then, if it ends within tf, its continuation; a growth that stops within tf, a part on
    // either side of its end.
    std::vector<double> cuts{0.0};
    if (o.path) {
      const Eigen::VectorXd knots = o.path->knots();
      for (Eigen::Index i = 1; i < knots.size() && knots(i) < p.tf; ++i) cuts.push_back(knots(i) / p.tf);
    }
    if (o.growth > 0.0 && o.growth_until > 0.0 && o.growth_until < p.tf) cuts.push_back(o.growth_until / p.tf);
    std::sort(cuts.begin(), cuts.end());
    cuts.push_back(1.0);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) spec.parts.push_back(circle(o, r0, p.tf, cuts[c], cuts[c + 1]));
    specs.push_back(std::move(spec));
  }
  for (std::size_t i = 0; i < p.walls.size(); ++i) {
    const Wall& w = p.walls[i];
    const double c = w.clearance + p.robot_radius;
    const Eigen::Vector2d a(w.x1, w.y1), d(w.x2 - w.x1, w.y2 - w.y1);
    ConstraintSpec spec{ConstraintKind::wall, static_cast<int>(i), 0, 1.0, Eigen::Vector2d::Zero(), c * c, {}};
    const auto end_circle = [&](const Eigen::Vector2d& centre, double s_low, double s_high) {
      ConstraintPart part;
      part.centre_x(0) = centre(0);
      part.centre_y(0) = centre(1);
      part.offset(0) = -c * c;
      part.segment_start = a;
      part.segment_direction = d;
      part.s_low = s_low;
      part.s_high = s_high;
      return part;
    };
    if (d.squaredNorm() == 0.0) {
      spec.parts = {end_circle(a, -infinity, infinity)};
    } else {
      ConstraintPart band = end_circle(a, 0.0, 1.0);
      const Eigen::Vector2d normal = Eigen::Vector2d(-d(1), d(0)).normalized();
      band.metric = normal * normal.transpose();
      spec.parts = {band, end_circle(a, -infinity, 0.0), end_circle(a + d, 1.0, infinity)};
    }
    specs.push_back(std::move(spec));
  }
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    const double size = std::max(b(2) - b(0), b(3) - b(1));
    for (int side = 0; side < 4; ++side) {
      const int axis = side % 2;
      const double sign = side < 2 ? 1.0 : -1.0;  // x - (xmin + r) >= 0, (xmax - r) - x >= 0
      ConstraintSpec spec{ConstraintKind::bound, side, 0, 0.0, sign * Eigen::Vector2d::Unit(axis), size, {ConstraintPart{}}};
      spec.parts[0].metric.setZero();
      spec.parts[0].offset(0) = side < 2 ? -(b(side) + p.robot_radius) : b(side) - p.robot_radius;
      specs.push_back(std::move(spec));
    }
  }
  if (p.vmax != no_limit) {
    const double v2 = p.vmax * p.vmax;
    ConstraintSpec spec{ConstraintKind::velocity, -1, 1, -detail::integer_power(p.tf, -2), Eigen::Vector2d::Zero(), v2, {ConstraintPart{}}};
    spec.parts[0].offset(0) = v2;
    specs.push_back(std::move(spec));
  }
  if (p.amax != no_limit) {
    const double a2 = p.amax * p.amax;
    ConstraintSpec spec{ConstraintKind::acceleration, -1, 2, -detail::integer_power(p.tf, -4), Eigen::Vector2d::Zero(), a2, {ConstraintPart{}}};
    spec.parts[0].offset(0) = a2;
    specs.push_back(std::move(spec));
  }
  if (p.heading && p.heading->plan) add_heading(p, specs);
  return specs;
}

Eigen::Index constraint_length(const ConstraintSpec& spec, const ConstraintPart& part, Eigen::Index length) {
  if (spec.weight == 0.0) return std::max(length, part.offset.size());
  const Eigen::Index terms = std::max({length, part.centre_x.size(), part.centre_y.size()});
  return std::max(2 * terms - 1, part.offset.size());
}

void constraint_polynomial(const ConstraintSpec& spec, const ConstraintPart& part, const Eigen::Ref<const Eigen::VectorXd>& dx,
                           const Eigen::Ref<const Eigen::VectorXd>& dy, Eigen::Ref<Eigen::VectorXd> out) {
  out.setZero();
  if (spec.weight != 0.0) {
    // The centre is subtracted coefficient by coefficient before squaring: expanding |q|^2 - 2 c.q
    // + |c|^2 instead cancels like eps |c|^2 / r^2 far from the origin.
    const Eigen::Index terms = std::max({dx.size(), part.centre_x.size(), part.centre_y.size()});
    const auto ex = [&](Eigen::Index i) { return at(dx, i) - at(part.centre_x, i); };
    const auto ey = [&](Eigen::Index i) { return at(dy, i) - at(part.centre_y, i); };
    const Eigen::Matrix2d& S = part.metric;
    if (S(0, 0) != 0.0) add_product(terms, ex, ex, spec.weight * S(0, 0), out);
    if (S(1, 1) != 0.0) add_product(terms, ey, ey, spec.weight * S(1, 1), out);
    if (S(0, 1) != 0.0) add_product(terms, ex, ey, 2.0 * spec.weight * S(0, 1), out);
  }
  for (Eigen::Index i = 0; i < dx.size(); ++i) out(i) += spec.linear(0) * dx(i) + spec.linear(1) * dy(i);
  out.head(part.offset.size()) += part.offset;
}

}  // namespace omnitraj
