#pragma once

#include <Eigen/Core>

namespace omnitraj::detail {

/// The solution of a dense convex QP: the step, the constraints' multipliers (>= 0), how many
/// interior point iterations it took and whether it converged.
struct QpSolution {
  Eigen::VectorXd d, multipliers;
  int iterations = 0;
  bool converged = false;
};

/// min 1/2 d'W d + q'd subject to A d >= b, W symmetric positive definite: a primal-dual interior
/// point method (Mehrotra's predictor-corrector) on dense matrices, for the few variables and
/// constraints of a replan, where it takes some ten iterations of an n x n Cholesky factorization.
/// Converged: the residuals of stationarity, of A d - b - s = 0 and the mean complementarity
/// below tolerance relative to the data's size; then polished: the equality-constrained QP on the
/// active constraints solved directly, kept where it is the exact KKT point. An infeasible QP
/// does not converge.
QpSolution solve_dense_qp(const Eigen::MatrixXd& W, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                          const Eigen::VectorXd& b, double tolerance, int max_iterations = 50);

}  // namespace omnitraj::detail
