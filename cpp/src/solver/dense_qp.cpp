#include "dense_qp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

namespace omnitraj::detail {
namespace {

// The largest step in (0, 1] along dv that keeps v + step dv >= 0, shortened by 0.995.
double step_to_boundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double step = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (dv(i) < 0.0) step = std::min(step, -v(i) / dv(i));
  return std::min(1.0, 0.995 * step);
}

// The interior point's solution made exact, as OSQP polishes its own: the constraints whose
// multiplier exceeds their slack are taken as active and the equality-constrained QP on them is
// solved directly, [W -A_a'; A_a 0] (d, y) = (-q, b_a). Kept where it is a KKT point (y >= 0, every
// constraint holds to the tolerance); the interior point stops short of it by its barrier.
bool polish(const Eigen::MatrixXd& W, const Eigen::VectorXd& q, const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
            const Eigen::VectorXd& s, double tolerance, QpSolution& out) {
  const Eigen::Index n = W.rows();
  std::vector<Eigen::Index> active;
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    if (out.multipliers(i) > s(i)) active.push_back(i);
  const auto k = static_cast<Eigen::Index>(active.size());
  if (k > n) return false;  // more active constraints than variables: degenerate, left as it is
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
  Eigen::VectorXd rhs(n + k);
  K.topLeftCorner(n, n) = W;
  rhs.head(n) = -q;
  for (Eigen::Index j = 0; j < k; ++j) {
    K.block(0, n + j, n, 1) = -A.row(active[j]).transpose();
    K.block(n + j, 0, 1, n) = A.row(active[j]);
    rhs(n + j) = b(active[j]);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (!lu.isInvertible()) return false;
  const Eigen::VectorXd x = lu.solve(rhs);
  const double size = 1.0 + b.cwiseAbs().maxCoeff();
  if (!x.allFinite() || (x.tail(k).array() < 0.0).any() ||
      ((A * x.head(n) - b).array() < -tolerance * size).any())
    return false;
  out.d = x.head(n);
  out.multipliers.setZero();
  for (Eigen::Index j = 0; j < k; ++j) out.multipliers(active[j]) = x(n + j);
  return true;
}

}  // namespace

QpSolution solve_dense_qp(const Eigen::MatrixXd& W, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                          const Eigen::VectorXd& b, double tolerance, int max_iterations) {
  const Eigen::Index n = W.rows(), m = A.rows();
  QpSolution out;
  out.d = Eigen::VectorXd::Zero(n);
  if (m == 0) {  // unconstrained: one solve
    out.d = W.llt().solve(-q);
    out.multipliers.resize(0);
    out.converged = true;
    return out;
  }
  // Slacks s = A d - b and multipliers z, both positive, start at 1 or the slack of d = 0.
  Eigen::VectorXd s = (-b).cwiseMax(1.0), z = Eigen::VectorXd::Ones(m);
  const double data = 1.0 + std::max({q.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), W.cwiseAbs().maxCoeff()});
  Eigen::MatrixXd M(n, n);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  Eigen::VectorXd rd(n), rp(m), dd(n), ds(m), dz(m);
  // The Newton step for the complementarity target rc (s .* z + ds .* z + s .* dz = rc).
  const auto newton = [&](const Eigen::VectorXd& rc) {
    dd = llt.solve(-rd + A.transpose() * (rc - z.cwiseProduct(rp)).cwiseQuotient(s));
    ds = A * dd + rp;
    dz = (rc - z.cwiseProduct(ds)).cwiseQuotient(s);
  };
  bool resolved = false;  // complementarity resolved, converged or not
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    rd = W * out.d + q - A.transpose() * z;
    rp = A * out.d - s - b;
    const double mu = s.dot(z) / m;
    const bool feasible = rp.cwiseAbs().maxCoeff() <= tolerance * data;
    if (feasible && mu <= tolerance * data && rd.cwiseAbs().maxCoeff() <= tolerance * data) {
      out.converged = resolved = true;
      break;
    }
    // z/s grows like 1/mu on the active constraints, so rounding puts a floor under the
    // stationarity residual: far below the tolerance in mu, the polish below decides.
    if (feasible && mu <= tolerance * tolerance * data) {
      resolved = true;
      break;
    }
    M = W;
    M.noalias() += A.transpose() * z.cwiseQuotient(s).asDiagonal() * A;
    llt.compute(M);
    // Near the solution M loses definiteness to rounding; a shift at rounding's size restores it.
    const double diagonal = M.diagonal().maxCoeff();
    for (double shift = 1e-14 * diagonal; llt.info() != Eigen::Success && shift < 1e-6 * diagonal; shift *= 100.0) {
      M.diagonal().array() += shift;
      llt.compute(M);
    }
    if (llt.info() != Eigen::Success) break;
    // Predictor (affine scaling), then the corrector aimed at sigma mu with Mehrotra's sigma.
    newton(-s.cwiseProduct(z));
    const double primal = step_to_boundary(s, ds), dual = step_to_boundary(z, dz);
    const double mu_affine = (s + primal * ds).dot(z + dual * dz) / m;
    const double sigma = std::pow(mu_affine / mu, 3);
    newton(-s.cwiseProduct(z) - ds.cwiseProduct(dz) + Eigen::VectorXd::Constant(m, sigma * mu));
    const double step_primal = step_to_boundary(s, ds), step_dual = step_to_boundary(z, dz);
    out.d += step_primal * dd;
    s += step_primal * ds;
    z += step_dual * dz;
  }
  out.multipliers = z;
  if (resolved && polish(W, q, A, b, s, tolerance, out)) out.converged = true;
  return out;
}

}  // namespace omnitraj::detail
