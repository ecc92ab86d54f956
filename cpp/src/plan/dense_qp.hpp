#pragma once

#include <Eigen/Core>

namespace omnitraj::detail {

/// How a dense QP ended.
enum class QpStatus {
  solved,      ///< the exact KKT point (to rounding) of the QP
  infeasible,  ///< the constraints admit no point: a combination of them with multipliers >= 0 is contradictory
  not_convex,  ///< W is not numerically positive definite (its Cholesky factorization failed)
  failed,      ///< the iteration limit, or an active set grown past the variables (rounding)
};

/// min 1/2 d'W d + q'd subject to A d >= b for W symmetric positive definite: Goldfarb and
/// Idnani's dual active-set method. From the unconstrained minimum, the most violated constraint
/// (relative to its row's norm) joins the active set and those whose multiplier would turn
/// negative leave it, each change a Givens update of the QR factors of L^-1 A_active' (W = L L');
/// every iterate is dual feasible, and the last is the exact KKT point. For the few variables and
/// constraints of an SQP step it needs a handful of O(n^2) updates instead of an interior point
/// method's ten factorizations. The constructor is the only function that allocates.
class DenseQp {
 public:
  /// Workspace for up to max_variables variables and max_constraints rows of A.
  DenseQp(int max_variables, int max_constraints);

  /// Solves the QP; W n x n (its lower triangle is read), q n, A m x n, b m, within the capacity.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& W, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b);

  /// The solution d (n values) of the last solve.
  Eigen::Ref<const Eigen::VectorXd> d() const { return x_.head(n_); }
  /// The constraints' multipliers (m values, >= 0, zero for the inactive) of the last solve.
  Eigen::Ref<const Eigen::VectorXd> multipliers() const { return multipliers_.head(m_); }
  /// Active-set changes of the last solve.
  int iterations() const { return iterations_; }

 private:
  void add_constraint();         // the constraint of d_ (J' a_p) joins the active set
  void drop_constraint(int k);   // the k-th active constraint leaves it

  int n_ = 0, m_ = 0, active_count_ = 0, iterations_ = 0;
  Eigen::MatrixXd L_, J_, R_;    // W = L L'; J = L^-T Q; R: the active normals' triangular factor
  Eigen::VectorXd x_, d_, z_, r_, u_, multipliers_, row_norms_, ax_;  // ax_: A x
  Eigen::VectorXi active_;       // the active constraints' rows, in the order of R's columns
};

}  // namespace omnitraj::detail
