#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace omnitraj {

/// A planar polynomial trajectory x(t), y(t) of degree n on [0, tf] (paper eqs. 12-17), or a
/// sequence of such pieces, one after the other (from_pieces): a route.
///
/// A piece is stored both in the paper's form (ascending powers of physical time t) and as
/// Chebyshev series in normalized time tau = t / tf (chebyshev.hpp), with every derivative, in
/// which it is evaluated because high degrees stay well conditioned there. Construction is the
/// only function that allocates; evaluation at a single time never does.
class Trajectory {
 public:
  Trajectory() = default;

  /// The most coefficients per axis accepted: the derivative tables take O(n^2) memory.
  static constexpr int max_coefficients = 1024;

  /// From coefficients in ascending powers of physical time t [m / s^m] and the duration tf [s].
  Trajectory(Eigen::VectorXd x_coeffs, Eigen::VectorXd y_coeffs, double tf);

  /// From Chebyshev series in tau = t / tf [m] and the duration tf [s].
  static Trajectory from_chebyshev(Eigen::VectorXd x_chebyshev, Eigen::VectorXd y_chebyshev, double tf);

  /// The pieces one after the other, each on its own time from 0 (InvalidInput unless each is a
  /// single polynomial, all of one degree, and there is at least one). One piece is that piece.
  /// The joins are the data's: certify() reports their residuals.
  static Trajectory from_pieces(std::vector<Trajectory> pieces);

  int degree() const { return static_cast<int>(x_.size()) - 1; }
  /// The duration tf [s] (of all the pieces).
  double duration() const { return tf_; }
  /// The number of pieces: 1 for a single polynomial.
  int piece_count() const { return pieces_ ? static_cast<int>(pieces_->size()) : 1; }
  /// The pieces in order, each a single polynomial of its own duration (this one alone, if one).
  std::vector<Trajectory> pieces() const;
  /// Where the pieces meet, from 0 to the duration (piece_count() + 1 times) [s].
  Eigen::VectorXd knots() const;
  /// Coefficients a_0..a_n of x(t) in ascending powers of t (paper eq. 12); of a trajectory of
  /// several pieces, those of the first (pieces() has each).
  const Eigen::VectorXd& x_coeffs() const { return x_; }
  /// Coefficients b_0..b_n of y(t) in ascending powers of t (paper eq. 13), as x_coeffs.
  const Eigen::VectorXd& y_coeffs() const { return y_; }
  /// d^k x / dtau^k as a Chebyshev series in tau = t / tf [m], degree - k + 1 values, 0 <= k <= degree
  /// (of a single polynomial: of several pieces, the first's, in its own tau).
  Eigen::Ref<const Eigen::VectorXd> x_chebyshev(int k = 0) const { return x_derivatives_.col(k).head(x_.size() - k); }
  /// d^k y / dtau^k as a Chebyshev series in tau = t / tf [m], degree - k + 1 values, 0 <= k <= degree.
  Eigen::Ref<const Eigen::VectorXd> y_chebyshev(int k = 0) const { return y_derivatives_.col(k).head(y_.size() - k); }

  /// (x, y) at time t [s] -> [m] (eqs. 12-13). Outside [0, tf] a trajectory continues from its end
  /// state at its end velocity with zero acceleration: before 0 the start state, after tf the
  /// final one (at rest for a plan that ends at rest), never the polynomial's own extrapolation.
  Eigen::Vector2d position(double t) const { return derivative(t, 0); }
  /// (vx, vy) at time t [s] -> [m/s] (eqs. 14-15).
  Eigen::Vector2d velocity(double t) const { return derivative(t, 1); }
  /// (ax, ay) at time t [s] -> [m/s^2] (eqs. 16-17).
  Eigen::Vector2d acceleration(double t) const { return derivative(t, 2); }
  /// The k-th time derivative of (x, y) at time t [s] -> [m/s^k]; zero for k > degree, and for
  /// k >= 2 outside [0, tf] (see position).
  Eigen::Vector2d derivative(double t, int k) const;

  /// (x, y, vx, vy) at time t [s] -> [m, m/s]: the state a planner starts from.
  Eigen::Vector4d state(double t) const;
  /// The part from t0 to the end as a trajectory of its own, its t = 0 at the old t0 [s]: the same
  /// polynomial re-expanded on [t0, tf] (exact to rounding), duration tf - t0 (of pieces: the
  /// piece at t0 so re-expanded, then the rest). t0 in [0, tf) (InvalidInput otherwise); allocates.
  Trajectory tail(double t0) const;

  /// The robot's heading planned with the path (Heading): a trajectory of the same duration whose
  /// x(t) is theta(t) [rad]; null without one.
  const std::shared_ptr<const Trajectory>& heading_trajectory() const { return heading_; }
  /// This trajectory with the heading theta(t) = x(t) of `theta`, a single polynomial of the same
  /// duration (InvalidInput otherwise); null: without a heading.
  Trajectory with_heading(std::shared_ptr<const Trajectory> theta) const;
  /// theta [rad], omega = theta' [rad/s] (k = 1) or alpha = theta'' [rad/s^2] (k = 2) at time t [s],
  /// continued outside [0, tf] as position() is; InvalidInput (NaN) without a heading.
  double heading(double t, int k = 0) const;

  /// Rows (x, y) at each of the times t [s]; allocates the returned matrix.
  Eigen::MatrixX2d position(const Eigen::Ref<const Eigen::VectorXd>& t) const { return derivative(t, 0); }
  Eigen::MatrixX2d velocity(const Eigen::Ref<const Eigen::VectorXd>& t) const { return derivative(t, 1); }
  Eigen::MatrixX2d acceleration(const Eigen::Ref<const Eigen::VectorXd>& t) const { return derivative(t, 2); }
  Eigen::MatrixX2d derivative(const Eigen::Ref<const Eigen::VectorXd>& t, int k) const;

 private:
  Trajectory(Eigen::VectorXd x_coeffs, Eigen::VectorXd y_coeffs, Eigen::VectorXd x_chebyshev,
             Eigen::VectorXd y_chebyshev, double tf);

  // The piece at t [s] and t's offset into it (a single polynomial: itself, at t).
  const Trajectory& piece_at(double t, double& local) const;

  Eigen::VectorXd x_, y_;
  // Column k: the k-th derivative in tau as a Chebyshev series, k = 0..degree.
  Eigen::MatrixXd x_derivatives_, y_derivatives_;
  double tf_ = 0.0;
  // Of two or more pieces: the pieces (x_, y_ and the tables above are the first's) and the
  // knots; null for a single polynomial.
  std::shared_ptr<const std::vector<Trajectory>> pieces_;
  Eigen::VectorXd knots_;
  std::shared_ptr<const Trajectory> heading_;
};

}  // namespace omnitraj
