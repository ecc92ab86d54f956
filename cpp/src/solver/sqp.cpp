#include "sqp.hpp"

#include "dense_qp.hpp"

#include <omnitraj/trajectory/certificate.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace omnitraj::detail {
namespace {

// The first trust radius, in units of the motion's size (ReducedNlp::length_scale): a replan
// starts a control period from its optimum, so its steps are small; a step of the whole motion's
// size follows a model that no longer holds (a constraint's minimum moves or splits).
constexpr double initial_radius = 0.05;

// The total violation of the slots c >= 0: the l1 merit's penalty term.
double violation(const Eigen::VectorXd& c) { return (-c).cwiseMax(0.0).sum(); }

// Where the linearized slots (the first m rows of A d >= b) cannot hold within the trust region: the
// step that minimizes the l1 merit's model instead, min 1/2 d'Wd + q'd + rho sum t under
// A_slots d + t >= b_slots, t >= 0 and the trust region (Fletcher's Sl1QP), always feasible.
QpSolution elastic_step(const Eigen::MatrixXd& W, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                        const Eigen::VectorXd& b, Eigen::Index m, double rho) {
  const Eigen::Index n = W.rows(), rows = A.rows();
  Eigen::MatrixXd We = Eigen::MatrixXd::Zero(n + m, n + m), Ae = Eigen::MatrixXd::Zero(rows + m, n + m);
  We.topLeftCorner(n, n) = W;
  Ae.topLeftCorner(rows, n) = A;
  Ae.block(0, n, m, m).setIdentity();
  Ae.bottomRightCorner(m, m).setIdentity();
  Eigen::VectorXd qe(n + m), be = Eigen::VectorXd::Zero(rows + m);
  qe << q, Eigen::VectorXd::Constant(m, rho);
  be.head(rows) = b;
  QpSolution qp = solve_dense_qp(We, qe, Ae, be, 1e-9);
  qp.d.conservativeResize(n);
  return qp;
}

}  // namespace

LocalSolve solve_sqp(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                     const Eigen::VectorXd& multipliers0, int max_iterations, Deadline deadline) {
  const double L = nlp.length_scale(), sf = nlp.cost_scale();
  const Eigen::Index n = nlp.num_free(), m = nlp.num_slots();
  LocalSolve out;
  out.z = z0;
  Eigen::VectorXd lambda = multipliers0.size() == m ? multipliers0 : Eigen::VectorXd::Zero(m);
  // The QP: min 1/2 d'Wd + q'd under J d >= -c and the trust region |d_i| <= radius, as rows of A.
  Eigen::MatrixXd W(n, n), A(m + 2 * n, n);
  Eigen::VectorXd q(n), b(m + 2 * n), c(m), trial(n);
  A.bottomRows(2 * n) << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  const auto J = A.topRows(m);
  // The linearized slots' right-hand side for slot values v: J d >= -v, except where no step moves
  // a slot (fixed by the boundary states), left out as J d >= -1.
  const auto linearize = [&](const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < m; ++i) b(i) = J.row(i).squaredNorm() > 0.0 ? -v(i) : -1.0;
  };
  double rho = 1.0, radius = initial_radius, cost = 0.0;
  int iterations = 0;
  bool converged = false, failed = false, evaluated = false;
  for (; iterations < max_iterations && std::chrono::steady_clock::now() < deadline; ++iterations) {
    if (!evaluated) {  // the model at z: kept while rejected steps shrink the radius
      if (!nlp.evaluate(out.z)) {
        failed = true;
        break;
      }
      c = nlp.slot_values();
      A.topRows(m) = L * nlp.slot_jacobian();  // per scaled variable z / L
      nlp.cost_gradient(out.z, q);
      q *= sf * L;
      cost = sf * nlp.cost(out.z);
      // The Lagrangian's Hessian f - lambda'c in the scaled variables, made positive definite.
      W = nlp.cost_hessian();
      const Eigen::VectorXd minus = -lambda;
      nlp.add_slot_hessians(minus.data(), W);
      W *= sf * L * L;
      const double size = W.diagonal().cwiseAbs().maxCoeff();
      for (double shift = 0.0; Eigen::LLT<Eigen::MatrixXd>(W).info() != Eigen::Success;) {
        const double next = shift == 0.0 ? 1e-8 * size : 100.0 * shift;
        W.diagonal().array() += next - shift;
        shift = next;
      }
      linearize(c);
      evaluated = true;
    }
    b.tail(2 * n).setConstant(-radius);
    QpSolution qp = solve_dense_qp(W, q, A, b, 1e-9);
    if (!qp.converged) qp = elastic_step(W, q, A, b, m, std::max(rho, 10.0));
    if (!qp.converged) {
      failed = true;
      break;
    }
    const Eigen::VectorXd& d = qp.d;
    const auto mu = qp.multipliers.head(m);
    const double step = d.cwiseAbs().maxCoeff();
    // Converged where Ipopt would be: inside the trust region W d is the Lagrangian's gradient at z
    // with the QP's multipliers, judged against the tolerance as Ipopt scales its dual infeasibility.
    const double dual_scale = std::max(1.0, mu.cwiseAbs().mean() / 100.0);
    if (step < 0.99 * radius && (W * d).cwiseAbs().maxCoeff() <= options.tolerance * dual_scale &&
        (-c).maxCoeff() <= options.tolerance) {
      lambda = mu / sf;
      converged = true;
      break;
    }
    // The l1 merit, rho above the multipliers so that the QP step is a descent direction; the step
    // is taken where the merit falls by a fair part of what the model predicts.
    rho = std::max(rho, 1.5 * mu.cwiseAbs().maxCoeff() + 1e-6);
    const double predicted = -(q.dot(d) + 0.5 * d.dot(W * d)) + rho * (violation(c) - violation(c + J * d));
    const double here = cost + rho * violation(c);
    trial = out.z + L * d;
    bool ok = nlp.evaluate(trial);
    double actual = here - (sf * nlp.cost(trial) + rho * violation(nlp.slot_values()));
    if (ok && predicted > 0.0 && actual < 0.1 * predicted) {
      // The Maratos effect: the slots' curvature makes a good step look bad in the merit. A second
      // order correction: the same QP with the slots' error at the trial point, J d' >= -(c(z + d) - J d).
      linearize(nlp.slot_values() - J * d);
      const QpSolution correction = solve_dense_qp(W, q, A, b, 1e-9);
      linearize(c);
      if (correction.converged) {
        trial = out.z + L * correction.d;
        ok = nlp.evaluate(trial);
        actual = here - (sf * nlp.cost(trial) + rho * violation(nlp.slot_values()));
      }
    }
    if (ok && predicted > 0.0 && actual >= 0.1 * predicted) {
      out.z = trial;
      lambda = mu / sf;  // the QP's are the scaled cost's: back to f - lambda'c
      evaluated = false;
      if (actual >= 0.75 * predicted && step >= 0.99 * radius) radius *= 2.0;
    } else {
      radius = 0.25 * step;
    }
  }
  Result& r = out.result;
  r.iterations = iterations;
  r.trajectory = nlp.trajectory(out.z);
  r.cost = nlp.cost(out.z);
  r.certificate = certify(nlp.problem(), r.trajectory);
  out.multipliers = lambda;
  if (converged) {
    r.status = r.certificate.feasible() ? Status::solved : Status::uncertified;
    r.message = "SQP: converged in " + std::to_string(iterations) + " iterations";
  } else {
    r.status = failed ? Status::numerical_error : Status::max_iterations;
    r.message = failed ? "SQP: a step failed" : "SQP: iteration limit";
  }
  return out;
}

}  // namespace omnitraj::detail
