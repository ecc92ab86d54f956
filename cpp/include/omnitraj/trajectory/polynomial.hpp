#pragma once

#include <Eigen/Core>

/// Polynomials as coefficient vectors in ascending powers: c(0) + c(1) x + ... + c(d) x^d.
/// The functions here never allocate; outputs are written into caller-sized storage.
namespace omnitraj::poly {

using ConstRef = Eigen::Ref<const Eigen::VectorXd>;

/// p(x) by Horner's rule.
double evaluate(ConstRef c, double x);

/// p^(k)(x), the k-th derivative at x (paper eqs. 14-17 for k = 1, 2).
double evaluate_derivative(ConstRef c, double x, int k);

/// Writes the coefficients of p^(k) into out, which must hold max(1, c.size() - k) values.
void derivative(ConstRef c, int k, Eigen::Ref<Eigen::VectorXd> out);

/// Adds scale * p * q into out, which must hold at least p.size() + q.size() - 1 values.
void multiply_add(ConstRef p, ConstRef q, double scale, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace omnitraj::poly
