#include <omnitraj/cost.hpp>

#include <cmath>

namespace omnitraj {

Eigen::MatrixXd cost_matrix(int degree, double tf, const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R) {
  const int m = degree + 1;
  // Signals in the order of (X, U): x, y, vx, vy, ax, ay; signal i is tf^-k D^k of one axis.
  Eigen::Matrix<double, 6, 6> W = Eigen::Matrix<double, 6, 6>::Zero();
  W.topLeftCorner<4, 4>() = Q;
  W.bottomRightCorner<2, 2>() = R;
  const int order[6] = {0, 0, 1, 1, 2, 2};
  const int axis[6] = {0, 1, 0, 1, 0, 1};
  Eigen::MatrixXd gram(m, m);  // integral_0^1 tau^k tau^l dtau
  for (int k = 0; k < m; ++k)
    for (int l = 0; l < m; ++l) gram(k, l) = 1.0 / (k + l + 1);
  Eigen::MatrixXd L[6];
  for (int i = 0; i < 6; ++i) {
    L[i] = Eigen::MatrixXd::Zero(m, 2 * m);
    const double chain = std::pow(tf, -order[i]);
    for (int p = order[i]; p < m; ++p) {
      double falling = 1.0;
      for (int j = 0; j < order[i]; ++j) falling *= p - j;
      L[i](p - order[i], axis[i] * m + p) = chain * falling;
    }
  }
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (W(i, j) != 0.0) P += (tf * W(i, j)) * (L[i].transpose() * gram * L[j]);
  return 0.5 * (P + P.transpose());
}

double trajectory_cost(const Problem& problem, const Trajectory& trajectory) {
  const Eigen::MatrixXd P = cost_matrix(trajectory.degree(), trajectory.duration(), problem.Q, problem.R);
  Eigen::VectorXd c(2 * (trajectory.degree() + 1));
  c << trajectory.x_normalized(), trajectory.y_normalized();
  return 0.5 * c.dot(P * c);
}

}  // namespace omnitraj
