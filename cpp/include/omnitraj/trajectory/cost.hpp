#pragma once

#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

namespace omnitraj {

/// The matrix P of J = 1/2 c' P c (eq. 2) for c = (x, y), the 2(n + 1) Chebyshev coefficients in
/// tau = t / tf of a degree-n trajectory (chebyshev.hpp), with weights Q and R over tf [s].
/// Exact: every product of two polynomials is integrated in closed form, cross terms of Q included.
Eigen::MatrixXd cost_matrix(int degree, double tf, const Eigen::Matrix4d& Q, const Eigen::Matrix2d& R);

/// J = 1/2 integral_0^tf ((X - X_ref)'Q(X - X_ref) + U'RU) dt of a trajectory, X_ref = (start
/// position, 0, 0) (eq. 2; eq. 8 with the default weights and the paper's start at the origin).
double trajectory_cost(const Problem& problem, const Trajectory& trajectory);

}  // namespace omnitraj
