#include "dense_qp.hpp"

#include "portable_math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitraj::detail {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

// A constraint counts as violated below this, relative to the size of its terms (|b| and |a| |d|):
// rounding leaves a satisfied constraint a few ulps short, and at a degenerate vertex (more
// constraints active than variables, as an SQP's near-duplicate slots make) exchanges driven by
// such residues cycle instead of ending.
constexpr double violation_tolerance = 1e-10;

// The Givens rotation (c, s) with c a + s b = hypot(a, b) and -s a + c b = 0.
void rotation(double a, double b, double& c, double& s, double& h) {
  h = portable::hypot(a, b);
  c = a / h;
  s = b / h;
}

}  // namespace

DenseQp::DenseQp(int max_variables, int max_constraints)
    : L_(max_variables, max_variables),
      J_(max_variables, max_variables),
      R_(max_variables, max_variables),
      x_(max_variables),
      d_(max_variables),
      z_(max_variables),
      r_(max_variables),
      u_(max_variables + 1),
      multipliers_(std::max(1, max_constraints)),
      row_norms_(std::max(1, max_constraints)),
      ax_(std::max(1, max_constraints)),
      active_(max_variables + 1) {}

void DenseQp::add_constraint() {
  // Zero d's tail into d(active_count_) by rotations of J's columns, which keeps d = J' a_p.
  for (int i = n_ - 1; i > active_count_; --i) {
    if (d_(i) == 0.0) continue;
    double c, s, h;
    rotation(d_(i - 1), d_(i), c, s, h);
    d_(i - 1) = h;
    d_(i) = 0.0;
    for (int row = 0; row < n_; ++row) {
      const double a = J_(row, i - 1), b = J_(row, i);
      J_(row, i - 1) = c * a + s * b;
      J_(row, i) = -s * a + c * b;
    }
  }
  R_.col(active_count_).head(active_count_ + 1) = d_.head(active_count_ + 1);
  ++active_count_;
}

void DenseQp::drop_constraint(int k) {
  // R without column k is upper Hessenberg from there: rotations of its rows (and J's columns)
  // restore the triangle.
  for (int j = k; j + 1 < active_count_; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    u_(j) = u_(j + 1);
    active_(j) = active_(j + 1);
  }
  u_(active_count_ - 1) = u_(active_count_);  // the entering constraint's multiplier moves down
  --active_count_;
  for (int j = k; j < active_count_; ++j) {
    double c, s, h;
    rotation(R_(j, j), R_(j + 1, j), c, s, h);
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < active_count_; ++col) {
      const double a = R_(j, col), b = R_(j + 1, col);
      R_(j, col) = c * a + s * b;
      R_(j + 1, col) = -s * a + c * b;
    }
    for (int row = 0; row < n_; ++row) {
      const double a = J_(row, j), b = J_(row, j + 1);
      J_(row, j) = c * a + s * b;
      J_(row, j + 1) = -s * a + c * b;
    }
  }
}

QpStatus DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& W, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b) {
  n_ = static_cast<int>(W.rows());
  m_ = static_cast<int>(A.rows());
  active_count_ = 0;
  iterations_ = 0;
  multipliers_.head(m_).setZero();
  // W = L L' (Cholesky, in place); J = L^-T.
  auto L = L_.topLeftCorner(n_, n_);
  for (int j = 0; j < n_; ++j) {
    double diagonal = W(j, j) - L.row(j).head(j).squaredNorm();
    if (!(diagonal > 0.0)) return QpStatus::not_convex;
    diagonal = std::sqrt(diagonal);
    L(j, j) = diagonal;
    for (int i = j + 1; i < n_; ++i) L(i, j) = (W(i, j) - L.row(i).head(j).dot(L.row(j).head(j))) / diagonal;
  }
  auto J = J_.topLeftCorner(n_, n_);
  J.setIdentity();
  L.transpose().triangularView<Eigen::Upper>().solveInPlace(J);  // L' J = I: J = L^-T, upper triangular
  // The unconstrained minimum x = -W^-1 q = -J J' q.
  auto x = x_.head(n_);
  z_.head(n_).noalias() = J.transpose() * q;
  x.noalias() = -J * z_.head(n_);
  // A is column-major: its rows' norms and A x are summed column by column (contiguous), not row by
  // row (a stride of m), which made the scan below most of a large QP's time.
  auto row_norms = row_norms_.head(m_);
  row_norms.setZero();
  for (int j = 0; j < n_; ++j) row_norms += A.col(j).cwiseAbs2();
  row_norms = row_norms.cwiseSqrt();
  auto ax = ax_.head(m_);

  const int max_iterations = 10 * (n_ + m_) + 50;
  for (;;) {
    // The most violated constraint, relative to its row's norm.
    int p = -1;
    double worst = 0.0;
    const double size = x.cwiseAbs().maxCoeff();
    ax.noalias() = A * x;
    for (int i = 0; i < m_; ++i) {
      if (row_norms_(i) == 0.0) {
        if (b(i) > 0.0) return QpStatus::infeasible;  // 0 >= b(i) > 0
        continue;
      }
      const double slack = ax(i) - b(i);
      if (slack >= -violation_tolerance * (row_norms_(i) * size + std::abs(b(i)))) continue;
      if (slack / row_norms_(i) < worst) {
        worst = slack / row_norms_(i);
        p = i;
      }
    }
    if (p < 0) break;
    u_(active_count_) = 0.0;  // the entering constraint's multiplier
    for (;;) {
      if (++iterations_ > max_iterations) return QpStatus::failed;
      const auto a = A.row(p).transpose();
      d_.head(n_).noalias() = J.transpose() * a;
      // The primal step z = J2 d2 (in the null space of the active normals) and the dual one r = R^-1 d1.
      auto z = z_.head(n_);
      z.noalias() = J.rightCols(n_ - active_count_) * d_.segment(active_count_, n_ - active_count_);
      auto r = r_.head(active_count_);
      r = d_.head(active_count_);
      R_.topLeftCorner(active_count_, active_count_).triangularView<Eigen::Upper>().solveInPlace(r);
      // The largest dual step that keeps the active multipliers >= 0, and the full primal step.
      double partial = infinity;
      int leaving = -1;
      for (int j = 0; j < active_count_; ++j)
        if (r(j) > 0.0 && u_(j) / r(j) < partial) {
          partial = u_(j) / r(j);
          leaving = j;
        }
      // z'a = |d2|^2, which vanishes (to rounding) where a is a combination of the active normals.
      const double d2 = d_.segment(active_count_, n_ - active_count_).norm(), slack = a.dot(x) - b(p);
      const bool dependent = d2 <= 1e3 * eps * d_.head(n_).norm();
      const double full = dependent ? infinity : -slack / (d2 * d2);
      const double step = std::min(partial, full);
      if (step == infinity) return QpStatus::infeasible;
      if (!dependent) x += step * z;
      u_.head(active_count_) -= step * r;
      u_(active_count_) += step;
      if (step == full) {
        active_(active_count_) = p;
        add_constraint();
        break;
      }
      drop_constraint(leaving);  // then the same constraint again, from the new active set
    }
  }
  for (int j = 0; j < active_count_; ++j) multipliers_(active_(j)) = u_(j);
  return QpStatus::solved;
}

}  // namespace omnitraj::detail
