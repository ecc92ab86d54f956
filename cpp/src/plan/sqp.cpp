#include "sqp.hpp"

#include <omnitraj/trajectory/certificate.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>

namespace omnitraj::detail {
namespace {

// The first trust radius, in units of the motion's size (ReducedNlp::length_scale): a warm start
// a control period from its optimum takes small steps, and one of the whole motion's size would
// follow a model that no longer holds (a constraint's minimum moves or splits); a cold start may
// need to cross the motion's size, which a radius that doubles on each very good step reaches in
// a few. A larger first radius lets the first step leap from a feasible start deep into shapes
// the slots' model does not see yet (a minimum that appears elsewhere in time): of 300 planted
// moving worlds, a first radius of 100 left 12 uncertified where 1 leaves 6.
constexpr double warm_radius = 0.05, cold_radius = 1.0;
// The radius below which a step cannot change the path measurably: the run ends there.
constexpr double stall_radius = 1e-8;
// A step is taken where the merit falls by this part of the model's prediction; the radius grows
// where it falls by the larger part and the step reached the radius.
constexpr double accepted = 0.1, very_good = 0.75;
// The elastic variables' curvature relative to the Hessian's size: just enough to make the
// elastic QP strictly convex, far below what would change its solution.
constexpr double elastic_curvature = 1e-4;
// The elastic step's penalty: at least min_penalty, raised tenfold (at most max_raises times) until
// the step removes `steering` of the linearized violation.
constexpr double min_penalty = 10.0, max_penalty = 1e8, steering = 0.1;
constexpr int max_raises = 3;

}  // namespace

Sqp::Sqp(const ReducedNlp& nlp)
    : n_(nlp.num_free()),
      m_(nlp.num_slots()),
      L_(nlp.length_scale()),
      sf_(nlp.cost_scale()),
      z_(n_),
      lambda_(m_),
      trial_(n_),
      c_(m_),
      g_(n_),
      b_(m_ + 2 * n_),
      d_(n_),
      mu_(m_),
      predicted_c_(m_),
      trial_c_(m_),
      W_(n_, n_),
      A_(m_ + 2 * n_, n_),
      k_(nlp.num_constraints()),
      We_(Eigen::MatrixXd::Zero(n_ + k_, n_ + k_)),
      Ae_(Eigen::MatrixXd::Zero(m_ + k_ + 2 * n_, n_ + k_)),
      qe_(n_ + k_),
      be_(m_ + k_ + 2 * n_),
      movable_(m_),
      qp_(n_, m_ + 2 * n_),
      elastic_qp_(n_ + k_, m_ + k_ + 2 * n_),
      llt_(n_) {
  for (int j = 0; j <= k_; ++j) first_slot_.push_back(nlp.first_slot(j));
  // The box |d_i| <= radius as rows d_i >= -radius and -d_i >= -radius; in the elastic QP each
  // slot's row takes its constraint's +t_j, and t >= 0.
  A_.bottomRows(2 * n_) << Eigen::MatrixXd::Identity(n_, n_), -Eigen::MatrixXd::Identity(n_, n_);
  for (int j = 0; j < k_; ++j)
    for (int s = first_slot_[j]; s < first_slot_[j + 1]; ++s) Ae_(s, n_ + j) = 1.0;
  Ae_.block(m_, n_, k_, k_).setIdentity();
  Ae_.bottomLeftCorner(2 * n_, n_) = A_.bottomRows(2 * n_);
}

double Sqp::violation(const Eigen::Ref<const Eigen::VectorXd>& c) const {
  double total = 0.0;
  for (std::size_t j = 0; j + 1 < first_slot_.size(); ++j) {
    double worst = 0.0;
    for (int s = first_slot_[j]; s < first_slot_[j + 1]; ++s) worst = std::max(worst, -c(s));
    total += worst;
  }
  return total;
}

double Sqp::multiplier_norm() const {
  double largest = 0.0;
  for (std::size_t j = 0; j + 1 < first_slot_.size(); ++j)
    largest = std::max(largest, mu_.segment(first_slot_[j], first_slot_[j + 1] - first_slot_[j]).cwiseAbs().sum());
  return largest;
}

void Sqp::build_model(ReducedNlp& nlp) {
  c_ = nlp.slot_values();
  A_.topRows(m_) = L_ * nlp.slot_jacobian();  // per scaled variable z / L
  for (int i = 0; i < m_; ++i) movable_(i) = A_.row(i).squaredNorm() > 0.0;
  nlp.cost_gradient(z_, g_);
  g_ *= sf_ * L_;
  cost_ = sf_ * nlp.cost(z_);
  // The Lagrangian's Hessian f - lambda'c in the scaled variables.
  W_ = nlp.cost_hessian();
  mu_ = -lambda_;
  nlp.add_slot_hessians(mu_.data(), W_);
  W_ *= sf_ * L_ * L_;
  llt_.compute(W_);
  if (llt_.info() == Eigen::Success) return;
  // Indefinite: curvature along the gradients of the slots active at the last step first, which
  // leaves the QP's solution unchanged where they stay active, then a multiple of the identity.
  const double size = std::max(W_.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  for (int i = 0; i < m_; ++i) {
    const double norm2 = A_.row(i).squaredNorm();
    if (lambda_(i) > 0.0 && norm2 > 0.0) W_.noalias() += (10.0 * size / norm2) * A_.row(i).transpose() * A_.row(i);
  }
  llt_.compute(W_);
  for (double shift = 0.0; llt_.info() != Eigen::Success;) {
    const double next = shift == 0.0 ? 1e-8 * size : 10.0 * shift;
    W_.diagonal().array() += next - shift;
    shift = next;
    llt_.compute(W_);
  }
}

bool Sqp::step_qp() {
  for (int i = 0; i < m_; ++i) b_(i) = movable_(i) ? -c_(i) : -1.0;  // a slot no step moves is left out
  b_.tail(2 * n_).setConstant(-radius_);
  if (qp_.solve(W_, g_, A_, b_) == QpStatus::solved) {
    d_ = qp_.d();
    mu_ = qp_.multipliers().head(m_);
    elastic_ = false;
    return true;
  }
  // The linearized slots cannot hold within the radius: min 1/2 d'Wd + g'd + nu sum_j t_j under
  // A_s d + t_j >= b_s for each slot s of constraint j, t >= 0 and the box: the model of the merit
  // (Fletcher's Sl1QP), always feasible, with nu steered up until the step removes a fair part of
  // the linearized violation or cannot.
  We_.topLeftCorner(n_, n_) = W_;
  We_.bottomRightCorner(k_, k_).diagonal().setConstant(elastic_curvature * std::max(1.0, W_.diagonal().maxCoeff()));
  Ae_.topLeftCorner(m_, n_) = A_.topRows(m_);
  be_ << b_.head(m_), Eigen::VectorXd::Zero(k_), b_.tail(2 * n_);
  const double before = violation(c_);
  double nu = std::max(rho_, min_penalty);
  for (int raise = 0;; ++raise, nu *= 10.0) {
    qe_ << g_, Eigen::VectorXd::Constant(k_, nu);
    if (const QpStatus st = elastic_qp_.solve(We_, qe_, Ae_, be_); st != QpStatus::solved) {
      if (trace) std::fprintf(stderr, "sqp: elastic QP %d after %d iterations\n", static_cast<int>(st), elastic_qp_.iterations());
      return false;
    }
    d_ = elastic_qp_.d().head(n_);
    predicted_c_ = c_;
    for (int i = 0; i < m_; ++i)
      if (movable_(i)) predicted_c_(i) += A_.row(i).dot(d_);
    if (violation(predicted_c_) <= (1.0 - steering) * before || raise == max_raises || nu >= max_penalty) break;
  }
  mu_ = elastic_qp_.multipliers().head(m_);
  rho_ = std::max(rho_, nu);  // the merit's penalty is the QP's
  elastic_ = true;
  return true;
}

SqpStatus Sqp::run(ReducedNlp& nlp, const Eigen::Ref<const Eigen::VectorXd>& z0,
                   const Eigen::Ref<const Eigen::VectorXd>& multipliers0, bool warm, double tolerance, int max_iterations,
                   Deadline deadline) {
  z_ = z0;
  if (multipliers0.size() == m_) lambda_ = multipliers0.cwiseMax(0.0);
  else lambda_.setZero();
  radius_ = warm ? warm_radius : cold_radius;
  rho_ = 1.0;
  iterations_ = 0;
  if (!nlp.evaluate(z_, Skip::slack)) return SqpStatus::failed;
  build_model(nlp);
  for (;;) {
    if (iterations_ >= max_iterations) return SqpStatus::iteration_limit;
    if (std::chrono::steady_clock::now() >= deadline) return SqpStatus::time_limit;
    ++iterations_;
    const double infeasibility = m_ > 0 ? (-c_).maxCoeff() : 0.0;
    // Where the trust region has shrunk to nothing, no step of the model improves the merit: a kink
    // of the slots the model cannot see (two minima of one constraint merging at the optimum), as
    // Ipopt's acceptable level; converged where feasible, locally infeasible otherwise.
    if (radius_ < stall_radius) return infeasibility <= slot_tolerance ? SqpStatus::converged : SqpStatus::infeasible;
    if (!step_qp()) {  // a degenerate QP: a smaller box often is not
      radius_ *= 0.25;
      continue;
    }
    const double step = d_.cwiseAbs().maxCoeff();
    // Converged where Ipopt would be: inside the trust region W d is the Lagrangian's gradient at
    // z with the QP's multipliers; its size and the complementarity are judged against the
    // tolerance as Ipopt scales them by the multipliers' mean.
    if (!elastic_ && step < 0.99 * radius_) {
      const double scale = std::max(1.0, (m_ > 0 ? mu_.cwiseAbs().mean() : 0.0) / 100.0);
      trial_.noalias() = W_ * d_;
      double complementarity = 0.0;
      for (int i = 0; i < m_; ++i) complementarity = std::max(complementarity, mu_(i) * std::abs(c_(i)));
      if (trial_.cwiseAbs().maxCoeff() <= tolerance * scale && infeasibility <= slot_tolerance &&
          complementarity <= tolerance * scale) {
        lambda_ = mu_ / sf_;  // the QP's are the scaled cost's: back to f - lambda'c
        return SqpStatus::converged;
      }
    }
    // The l1 merit, rho above the multipliers so that the QP's step is a descent direction (in
    // elastic mode the multipliers are the penalty's own, bounded by it). It follows them down
    // by halves: a degenerate QP's transient multipliers (nearly dependent slots) would
    // otherwise leave a penalty that forbids every step that trades violation for cost.
    if (!elastic_) rho_ = std::min(max_penalty, std::max(1.5 * multiplier_norm() + 1e-6, 0.5 * rho_));
    predicted_c_ = c_;
    for (int i = 0; i < m_; ++i)
      if (movable_(i)) predicted_c_(i) += A_.row(i).dot(d_);
    trial_.noalias() = W_ * d_;
    const double predicted = -(g_.dot(d_) + 0.5 * d_.dot(trial_)) + rho_ * (violation(c_) - violation(predicted_c_));
    if (!(predicted > 1e-15 * (std::abs(cost_) + rho_ * violation(c_) + 1.0))) {
      // No step promises progress: a stationary point of the merit, where the test above asks for
      // more than rounding allows; locally infeasible where a slot is violated.
      return infeasibility > slot_tolerance ? SqpStatus::infeasible : SqpStatus::converged;
    }
    const double here = cost_ + rho_ * violation(c_);

    trial_ = z_ + L_ * d_;
    bool ok = nlp.evaluate(trial_, Skip::slack);
    double actual = ok ? here - (sf_ * nlp.cost(trial_) + rho_ * violation(nlp.slot_values())) : 0.0;
    if (ok && !elastic_ && actual < accepted * predicted) {
      // The Maratos effect: the slots' curvature makes a good step look bad in the merit. A
      // second-order correction: the same QP with the slots' error at the trial point,
      // A d' >= -(c(z + d) - A d).
      trial_c_ = nlp.slot_values();
      for (int i = 0; i < m_; ++i)
        if (movable_(i)) b_(i) = -(trial_c_(i) - (predicted_c_(i) - c_(i)));
      if (qp_.solve(W_, g_, A_, b_) == QpStatus::solved) {
        trial_ = z_ + L_ * qp_.d();
        ok = nlp.evaluate(trial_, Skip::slack);
        actual = ok ? here - (sf_ * nlp.cost(trial_) + rho_ * violation(nlp.slot_values())) : 0.0;
      }
    }
    if (trace)
      std::fprintf(stderr, "sqp %3d  f %+.6e  viol %.2e  step %.2e  radius %.2e  pred %.2e  actual %.2e  rho %.2e%s\n",
                   iterations_, cost_, violation(c_), step, radius_, predicted, actual, rho_, elastic_ ? "  elastic" : "");
    if (ok && actual >= accepted * predicted) {
      z_ = trial_;
      lambda_ = mu_ / sf_;
      build_model(nlp);  // the NLP was last evaluated at the point taken
      if (actual >= very_good * predicted && step >= 0.99 * radius_) radius_ = std::min(2.0 * radius_, 1e6);
    } else {
      radius_ = 0.25 * step;
    }
  }
}

LocalSolve solve_sqp(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0, const Eigen::VectorXd& multipliers0,
                     int max_iterations, Deadline deadline) {
  Sqp sqp(nlp);
  sqp.trace = options.verbosity > 0;
  // Small first steps from near an optimum (a replan's multipliers) and along a route, whose first
  // trajectory follows the way through corridors much narrower than the motion.
  const bool warm = (multipliers0.size() == nlp.num_slots() && multipliers0.size() > 0) || nlp.num_pieces() > 1;
  const SqpStatus status = sqp.run(nlp, z0, multipliers0, warm, options.tolerance, max_iterations, deadline);
  LocalSolve out;
  out.z = sqp.z();
  out.multipliers = sqp.multipliers();
  Result& r = out.result;
  r.iterations = sqp.iterations();
  r.trajectory = nlp.trajectory(out.z);
  r.cost = nlp.cost(out.z);
  r.certificate = certify(nlp.problem(), r.trajectory);
  const std::string its = " after " + std::to_string(r.iterations) + " iterations";
  switch (status) {
    case SqpStatus::converged:
      r.status = r.certificate.feasible() ? Status::solved : Status::uncertified;
      r.message = "SQP: converged in " + std::to_string(r.iterations) + " iterations";
      break;
    case SqpStatus::infeasible:
      r.status = Status::no_solution_found;
      r.message = "SQP: converged to a point of local infeasibility" + its;
      break;
    case SqpStatus::iteration_limit:
      r.status = Status::max_iterations;
      r.message = "SQP: iteration limit" + its;
      break;
    case SqpStatus::time_limit:
      r.status = Status::time_limit;
      r.message = "stopped at the wall-time limit" + its;
      break;
    case SqpStatus::failed:
      r.status = Status::numerical_error;
      r.message = "SQP: a step failed" + its;
      break;
  }
  return out;
}

}  // namespace omnitraj::detail
