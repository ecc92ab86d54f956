#include <omnitraj/polynomial.hpp>
#include <omnitraj/trajectory.hpp>

#include <cmath>
#include <stdexcept>

namespace omnitraj {
namespace {

// c_m * tf^(+-m): between the physical coefficients and those in tau = t / tf.
Eigen::VectorXd rescale(const Eigen::VectorXd& c, double factor) {
  Eigen::VectorXd out(c.size());
  double power = 1.0;
  for (Eigen::Index m = 0; m < c.size(); ++m, power *= factor) out(m) = c(m) * power;
  return out;
}

}  // namespace

Trajectory::Trajectory(Eigen::VectorXd x_coeffs, Eigen::VectorXd y_coeffs, double tf)
    : x_(std::move(x_coeffs)), y_(std::move(y_coeffs)), tf_(tf) {
  if (!(tf > 0.0) || !std::isfinite(tf)) throw std::invalid_argument("tf: must be finite and > 0");
  if (x_.size() == 0 || x_.size() != y_.size())
    throw std::invalid_argument("y_coeffs: must have as many coefficients as x_coeffs, at least one");
  x_tau_ = rescale(x_, tf);
  y_tau_ = rescale(y_, tf);
}

Trajectory Trajectory::from_normalized(const Eigen::VectorXd& x_tau, const Eigen::VectorXd& y_tau, double tf) {
  Trajectory trajectory(rescale(x_tau, 1.0 / tf), rescale(y_tau, 1.0 / tf), tf);
  // Keep the normalized coefficients as given: rescaling them twice would round them.
  trajectory.x_tau_ = x_tau;
  trajectory.y_tau_ = y_tau;
  return trajectory;
}

Eigen::Vector2d Trajectory::derivative(double t, int k) const {
  const double tau = t / tf_;
  const double chain = std::pow(tf_, -k);  // d^k/dt^k = tf^-k d^k/dtau^k
  return {chain * poly::evaluate_derivative(x_tau_, tau, k), chain * poly::evaluate_derivative(y_tau_, tau, k)};
}

Eigen::MatrixX2d Trajectory::derivative(const Eigen::Ref<const Eigen::VectorXd>& t, int k) const {
  Eigen::MatrixX2d out(t.size(), 2);
  for (Eigen::Index i = 0; i < t.size(); ++i) out.row(i) = derivative(t(i), k).transpose();
  return out;
}

}  // namespace omnitraj
