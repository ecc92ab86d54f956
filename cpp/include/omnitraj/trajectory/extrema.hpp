#pragma once

#include <Eigen/Core>

/// Exact extrema of a polynomial over the normalized interval tau in [0, 1] (paper eqs. 23-25).
namespace omnitraj {

/// A value of a polynomial and the normalized time tau in [0, 1] where it is taken.
struct Extremum {
  double value = 0.0;
  double tau = 0.0;
};

/// Finds the critical points and the minimum of polynomials given as Chebyshev series on [0, 1]
/// (chebyshev.hpp).
///
/// Critical points are the real roots of p', the eigenvalues of its colleague matrix (the
/// companion matrix of the Chebyshev basis, upper Hessenberg as it is built; balanced, then
/// Francis's double-shift QR iteration, eigenvalues only), then polished by Newton steps on p'
/// itself. The constructor is the only function that allocates; one instance serves one thread
/// and every degree up to its max_degree.
class IntervalMinimizer {
 public:
  /// Workspace for polynomials of degree <= max_degree (>= 0).
  explicit IntervalMinimizer(int max_degree);

  /// Computes the critical points of p inside [0, 1]; returns how many, or -1 when p is not
  /// finite or the eigenvalue iteration fails (no extremum is known then); read them with
  /// critical_point(i) until the next call.
  int find_critical_points(const Eigen::Ref<const Eigen::VectorXd>& p);
  double critical_point(int i) const { return critical_(i); }

  /// The critical points of p inside [0, 1] where p may lie below `below`, as find_critical_points
  /// (returns their count or -1), from smaller eigenvalue problems where p is of degree >= 15:
  /// [0, 1] is cut into equal pieces; a piece where the Chebyshev lower bound c_0 - sum_k |c_k| of
  /// p restricted to it is at least `below`, or where p' keeps its sign, holds none of them, and
  /// each other piece's are the roots of p restricted to it, whose series decays fast: a colleague
  /// matrix of a much lower order. Exact: only points proven at or above `below` are left out.
  int find_critical_points_below(const Eigen::Ref<const Eigen::VectorXd>& p, double below);
  /// The candidates for the lowest value of p over [0, 1] besides its ends: the lowest of the
  /// pieces' centres and find_critical_points_below its value there. Returns their count or -1.
  int find_minimum_candidates(const Eigen::Ref<const Eigen::VectorXd>& p);

  /// min over tau in [0, 1] of p(tau): the smaller of both end points and every candidate of
  /// find_minimum_candidates; value NaN where it fails.
  Extremum minimize(const Eigen::Ref<const Eigen::VectorXd>& p);

  int max_degree() const { return max_degree_; }

 private:
  // find_critical_points on [lo, hi], appended: p is the series of the restriction there.
  int append_critical_points(const Eigen::Ref<const Eigen::VectorXd>& p, double lo, double hi);
  // Whether p is cut into pieces (its degree at least 15): p restricted to each, into pieces_.
  bool restrict_to_pieces(const Eigen::Ref<const Eigen::VectorXd>& p);
  // The pieces' critical points where p (restricted by restrict_to_pieces) may lie below `below`, appended.
  int append_pieces_below(const Eigen::Ref<const Eigen::VectorXd>& p, double below);

  int max_degree_;
  Eigen::MatrixXd pieces_;       // p restricted to each piece, a column each
  Eigen::VectorXd clenshaw_[2];  // the restriction's recurrence terms
  Eigen::VectorXd derivative_;   // p'
  Eigen::VectorXd curvature_;    // p'', for Newton's method on p'
  Eigen::VectorXd deflated_, quotient_;  // p' with its roots at the ends divided out
  Eigen::MatrixXd colleague_;    // its top-left m x m block holds the matrix of a p' of degree m
  Eigen::VectorXd real_, imaginary_;  // the eigenvalues
  Eigen::VectorXd critical_;
  int count_ = 0;
};

}  // namespace omnitraj
