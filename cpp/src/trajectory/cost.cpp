#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/cost.hpp>

#include "integer_power.hpp"

#include <cmath>
#include <cstdlib>

namespace omnitraj {

Eigen::MatrixXd cost_matrix(int degree, double tf, const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R) {
  const int m = degree + 1;
  // Signals in the order of (X, U): x, y, vx, vy, ax, ay; signal i is tf^-k d^k/dtau^k of one axis.
  Eigen::Matrix<double, 6, 6> W = Eigen::Matrix<double, 6, 6>::Zero();
  W.topLeftCorner<4, 4>() = Q;
  W.bottomRightCorner<2, 2>() = R;
  const int order[6] = {0, 0, 1, 1, 2, 2};
  const int axis[6] = {0, 1, 0, 1, 0, 1};
  // integral_0^1 T_k T_l dtau = (I(k + l) + I(|k - l|)) / 4 with I(j) = integral_-1^1 T_j ds,
  // 2 / (1 - j^2) for even j and 0 for odd j.
  const auto integral = [](int j) { return j % 2 == 1 ? 0.0 : 2.0 / (1.0 - double(j) * j); };
  Eigen::MatrixXd gram(m, m);
  for (int k = 0; k < m; ++k)
    for (int l = 0; l < m; ++l) gram(k, l) = 0.25 * (integral(k + l) + integral(std::abs(k - l)));
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(m, m);  // d/dtau on Chebyshev coefficients
  for (int j = 0; j < m; ++j)
    cheb::derivative(Eigen::VectorXd::Unit(m, j), D.col(j).head(std::max(1, m - 1)));
  const Eigen::MatrixXd power[3] = {Eigen::MatrixXd::Identity(m, m), D, D * D};
  Eigen::MatrixXd L[6];
  for (int i = 0; i < 6; ++i) {
    L[i] = Eigen::MatrixXd::Zero(m, 2 * m);
    L[i].middleCols(axis[i] * m, m) = detail::integer_power(tf, -order[i]) * power[order[i]];
  }
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (W(i, j) != 0.0) P += (tf * W(i, j)) * (L[i].transpose() * gram * L[j]);
  return 0.5 * (P + P.transpose());
}

double trajectory_cost(const Problem& problem, const Trajectory& trajectory) {
  if (trajectory.piece_count() > 1) {  // the pieces' costs, each measured from the same start
    double cost = 0.0;
    for (const Trajectory& piece : trajectory.pieces()) cost += trajectory_cost(problem, piece);
    return cost;
  }
  const Eigen::MatrixXd P = cost_matrix(trajectory.degree(), trajectory.duration(), problem.Q, problem.R);
  const int m = trajectory.degree() + 1;
  Eigen::VectorXd c(2 * m);
  c << trajectory.x_chebyshev(), trajectory.y_chebyshev();
  // X - X_ref: the position is measured from the start; T_0 = 1 carries the constant.
  c(0) -= problem.start(0);
  c(m) -= problem.start(1);
  return 0.5 * c.dot(P * c);
}

}  // namespace omnitraj
