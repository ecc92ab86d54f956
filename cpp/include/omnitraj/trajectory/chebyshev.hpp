#pragma once

#include <Eigen/Core>

/// Polynomials on tau in [0, 1] as Chebyshev series: p(tau) = sum_k c(k) T_k(2 tau - 1).
///
/// The basis the library computes in: |T_k| <= 1 on the interval, so coefficients are as large as
/// the polynomial itself and products, derivatives and roots keep their accuracy at high degree,
/// where monomial coefficients grow like 6^n and lose it. Functions taking Ref outputs never allocate.
namespace omnitraj::cheb {

using ConstRef = Eigen::Ref<const Eigen::VectorXd>;

/// p(tau) by Clenshaw's recurrence.
double evaluate(ConstRef c, double tau);

/// Writes the coefficients of dp/dtau into out, which must hold max(1, c.size() - 1) values.
void derivative(ConstRef c, Eigen::Ref<Eigen::VectorXd> out);

/// Adds scale * p * q into out, which must hold at least p.size() + q.size() - 1 values.
void multiply_add(ConstRef p, ConstRef q, double scale, Eigen::Ref<Eigen::VectorXd> out);

/// The Chebyshev coefficients of a polynomial given in ascending powers of tau.
Eigen::VectorXd from_monomial(const Eigen::VectorXd& monomial);

/// The n + 1 Chebyshev points of the first kind on [0, 1], where interpolate() samples.
Eigen::VectorXd nodes(int degree);

/// The Chebyshev series of degree n through values at nodes(n): exact to rounding for the values
/// of a polynomial of degree <= n, a near-best approximation otherwise; well conditioned at any degree.
Eigen::VectorXd interpolate(const Eigen::VectorXd& values_at_nodes);

/// The matrix taking a series of `size` values on [0, 1] to the series, in sigma, of its restriction
/// to [lo, hi], tau = lo + (hi - lo) sigma (exact: a polynomial stays one of its degree).
Eigen::MatrixXd restriction(Eigen::Index size, double lo, double hi);

/// The coefficients in ascending powers of tau of a Chebyshev series (ill-conditioned at high
/// degree, as the monomial form itself is: for reporting, not for computing).
Eigen::VectorXd to_monomial(const Eigen::VectorXd& chebyshev);

}  // namespace omnitraj::cheb
