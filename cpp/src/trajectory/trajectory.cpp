#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include "integer_power.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

namespace omnitraj {
namespace {

// c_m * tf^(+-m): between the coefficients in t and those in tau = t / tf.
Eigen::VectorXd rescale(const Eigen::VectorXd& c, double factor) {
  Eigen::VectorXd out(c.size());
  double power = 1.0;
  for (Eigen::Index m = 0; m < c.size(); ++m, power *= factor) out(m) = c(m) * power;
  return out;
}

Eigen::MatrixXd derivative_table(const Eigen::VectorXd& c) {
  Eigen::MatrixXd table = Eigen::MatrixXd::Zero(c.size(), c.size());
  table.col(0) = c;
  for (Eigen::Index k = 1; k < c.size(); ++k)
    cheb::derivative(table.col(k - 1).head(c.size() - k + 1), table.col(k).head(c.size() - k));
  return table;
}

bool require(bool ok, const char* field, const char* reason) {
  if (!ok) detail::reject(field, reason);
  return ok;
}

// What the firmware profile returns for a misused trajectory (invalid_input.hpp): at rest at the
// origin for 1 s.
Trajectory at_rest() { return Trajectory(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), 1.0); }

const std::string too_many = "at most " + std::to_string(Trajectory::max_coefficients) + " coefficients";

}  // namespace

Trajectory::Trajectory(Eigen::VectorXd x_coeffs, Eigen::VectorXd y_coeffs, double tf)
    : Trajectory(x_coeffs, y_coeffs, Eigen::VectorXd(), Eigen::VectorXd(), tf) {}

Trajectory Trajectory::from_chebyshev(Eigen::VectorXd x_chebyshev, Eigen::VectorXd y_chebyshev, double tf) {
  if (!require(std::isfinite(tf) && tf > 0.0, "tf", "must be finite and > 0") ||
      !require(x_chebyshev.size() <= max_coefficients, "x_chebyshev", too_many.c_str()))
    return at_rest();
  Eigen::VectorXd x = rescale(cheb::to_monomial(x_chebyshev), 1.0 / tf);
  Eigen::VectorXd y = rescale(cheb::to_monomial(y_chebyshev), 1.0 / tf);
  return Trajectory(std::move(x), std::move(y), std::move(x_chebyshev), std::move(y_chebyshev), tf);
}

Trajectory::Trajectory(Eigen::VectorXd x_coeffs, Eigen::VectorXd y_coeffs, Eigen::VectorXd x_chebyshev,
                       Eigen::VectorXd y_chebyshev, double tf)
    : x_(std::move(x_coeffs)), y_(std::move(y_coeffs)), tf_(tf) {
  if (!require(std::isfinite(tf) && tf > 0.0, "tf", "must be finite and > 0") ||
      !require(x_.size() > 0 && x_.size() == y_.size(), "y_coeffs", "must have as many coefficients as x_coeffs, at least one") ||
      !require(x_.size() <= max_coefficients, "x_coeffs", too_many.c_str()) ||
      !require(x_.allFinite() && y_.allFinite(), "x_coeffs, y_coeffs", "must be finite")) {
    x_ = y_ = Eigen::VectorXd::Zero(1);  // the firmware profile's placeholder (at_rest)
    tf_ = 1.0;
    x_chebyshev.resize(0);
    y_chebyshev.resize(0);
  }
  // Given Chebyshev series are kept as they are: they are what the solver computed with, and a
  // round trip through the monomial form would round them.
  if (x_chebyshev.size() == 0) x_chebyshev = cheb::from_monomial(rescale(x_, tf_));
  if (y_chebyshev.size() == 0) y_chebyshev = cheb::from_monomial(rescale(y_, tf_));
  x_derivatives_ = derivative_table(x_chebyshev);
  y_derivatives_ = derivative_table(y_chebyshev);
}

Trajectory Trajectory::from_pieces(std::vector<Trajectory> pieces) {
  if (pieces.empty()) {
    detail::reject("pieces", "must hold at least one trajectory");
    return at_rest();
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].pieces_) {
      detail::reject("pieces[" + std::to_string(k) + "]", "must be a single polynomial, not itself pieces");
      return at_rest();
    }
    if (pieces[k].degree() != pieces[0].degree()) {
      detail::reject("pieces[" + std::to_string(k) + "]", "has degree " + std::to_string(pieces[k].degree()) +
                                                            ", the first " + std::to_string(pieces[0].degree()) +
                                                            ": the pieces must be of one degree");
      return at_rest();
    }
  }
  if (pieces.size() == 1) return std::move(pieces.front());
  Trajectory out = pieces.front();
  out.knots_.resize(static_cast<Eigen::Index>(pieces.size()) + 1);
  out.knots_(0) = 0.0;
  for (std::size_t k = 0; k < pieces.size(); ++k) out.knots_(k + 1) = out.knots_(k) + pieces[k].duration();
  out.tf_ = out.knots_(out.knots_.size() - 1);
  out.pieces_ = std::make_shared<const std::vector<Trajectory>>(std::move(pieces));
  return out;
}

std::vector<Trajectory> Trajectory::pieces() const {
  if (pieces_) return *pieces_;
  Trajectory one = *this;
  return {std::move(one)};
}

Eigen::VectorXd Trajectory::knots() const {
  if (pieces_) return knots_;
  return (Eigen::VectorXd(2) << 0.0, tf_).finished();
}

const Trajectory& Trajectory::piece_at(double t, double& local) const {
  if (!pieces_) {
    local = t;
    return *this;
  }
  // The last knot at or before t; before 0 and after tf the end pieces continue their ends.
  const Eigen::Index interior = knots_.size() - 2;
  const Eigen::Index k = std::upper_bound(knots_.data() + 1, knots_.data() + 1 + interior, t) - (knots_.data() + 1);
  local = t - knots_(k);
  return (*pieces_)[static_cast<std::size_t>(k)];
}

Eigen::Vector2d Trajectory::derivative(double t, int k) const {
  if (pieces_) {
    double local = 0.0;
    const Trajectory& piece = piece_at(t, local);
    return piece.derivative(local, k);
  }
  if (k < 0 || k > degree()) return Eigen::Vector2d::Zero();
  if (t < 0.0 || t > tf_) {  // the end state continued at its velocity
    const double end = t < 0.0 ? 0.0 : tf_;
    if (k >= 2) return Eigen::Vector2d::Zero();
    const Eigen::Vector2d velocity = derivative(end, 1);
    return k == 1 ? velocity : Eigen::Vector2d(derivative(end, 0) + (t - end) * velocity);
  }
  const double tau = t / tf_;
  const double chain = detail::integer_power(tf_, -k);  // d^k/dt^k = tf^-k d^k/dtau^k
  return {chain * cheb::evaluate(x_derivatives_.col(k), tau), chain * cheb::evaluate(y_derivatives_.col(k), tau)};
}

Eigen::Vector4d Trajectory::state(double t) const {
  Eigen::Vector4d s;
  s << derivative(t, 0), derivative(t, 1);
  return s;
}

Trajectory Trajectory::tail(double t0) const {
  if (!(t0 >= 0.0 && t0 < tf_)) {
    detail::reject("t0", "must be in [0, tf) = [0, " + std::to_string(tf_) + ") s (got " + std::to_string(t0) + ")");
    return at_rest();
  }
  if (pieces_) {
    double local = 0.0;
    const Trajectory& first = piece_at(t0, local);
    std::vector<Trajectory> rest;
    // A tail that starts within rounding of its piece's end begins with the next piece.
    const bool last = &first == &pieces_->back();
    if (last || local < first.duration() * (1.0 - 1e-12)) rest.push_back(first.tail(std::min(local, first.duration() * (1.0 - 1e-12))));
    for (const Trajectory* piece = &first + 1; piece != pieces_->data() + pieces_->size(); ++piece) rest.push_back(*piece);
    return from_pieces(std::move(rest));
  }
  const Eigen::MatrixXd restrict = cheb::restriction(x_.size(), t0 / tf_, 1.0);
  Trajectory out = from_chebyshev(restrict * x_derivatives_.col(0), restrict * y_derivatives_.col(0), tf_ - t0);
  // Each derivative restricted from this trajectory's own series (d/dsigma = span d/dtau), not
  // differentiated from the restricted position: on a short tail that would amplify the position's
  // rounding by span^-k.
  const double span = 1.0 - t0 / tf_;
  double power = 1.0;
  for (Eigen::Index k = 1; k < x_derivatives_.cols(); ++k) {
    power *= span;
    out.x_derivatives_.col(k) = power * (restrict * x_derivatives_.col(k));
    out.y_derivatives_.col(k) = power * (restrict * y_derivatives_.col(k));
  }
  if (heading_) out.heading_ = std::make_shared<const Trajectory>(heading_->tail(t0));
  return out;
}

Trajectory Trajectory::with_heading(std::shared_ptr<const Trajectory> theta) const {
  Trajectory out = *this;
  if (theta && (theta->piece_count() > 1 || std::abs(theta->duration() - tf_) > 1e-12 * tf_)) {
    detail::reject("heading", "must be a single polynomial of the trajectory's duration " + std::to_string(tf_) + " s (got " +
                                  std::to_string(theta->piece_count()) + " piece(s) of " + std::to_string(theta->duration()) + " s)");
    return out;
  }
  out.heading_ = std::move(theta);
  return out;
}

double Trajectory::heading(double t, int k) const {
  if (!heading_) {
    detail::reject("heading", "this trajectory has none (Problem.heading plans one)");
    return std::numeric_limits<double>::quiet_NaN();
  }
  return heading_->derivative(t, k)(0);
}

Eigen::MatrixX2d Trajectory::derivative(const Eigen::Ref<const Eigen::VectorXd>& t, int k) const {
  Eigen::MatrixX2d out(t.size(), 2);
  for (Eigen::Index i = 0; i < t.size(); ++i) out.row(i) = derivative(t(i), k).transpose();
  return out;
}

}  // namespace omnitraj
