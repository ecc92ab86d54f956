#pragma once

#include "dense_qp.hpp"
#include "local_solve.hpp"
#include "reduced_nlp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// How an SQP run ended.
enum class SqpStatus {
  converged,        ///< a KKT point of the NLP to the tolerance, or a point no step improves (a kink), feasible to slot_tolerance
  infeasible,       ///< a stationary point of the violation that violates a slot: local infeasibility
  iteration_limit,  ///< max_iterations steps without converging
  time_limit,       ///< the deadline came first
  failed,           ///< an evaluation or a QP failed
};

/// Sequential quadratic programming on the reduced NLP (paper eqs. 22-25), in the units Ipopt sees
/// (ReducedNlp::length_scale, cost_scale), so that one tolerance means the same for both engines.
///
/// Each step solves the QP of the Lagrangian's exact Hessian (the cost's and the slots', with the
/// minimizers' motion) under the linearized slots within a box trust region, by the dual
/// active-set method (dense_qp.hpp). Where the Hessian is indefinite it is convexified along the
/// active slots' gradients first (which leaves the QP's solution on those slots unchanged), then
/// by a multiple of the identity. Where the linearization cannot hold within the trust region, the
/// step minimizes the l1 merit's model instead (Fletcher's Sl1QP: elastic variables for the slots).
/// A step is taken where the l1 merit falls by a fair part of what the model predicts, after a
/// second-order correction against the Maratos effect where it does not. Converged as Ipopt
/// judges: dual infeasibility and complementarity within the tolerance (scaled as Ipopt scales
/// them by the multipliers' size), every slot within slot_tolerance; or, as Ipopt's acceptable
/// level, feasible where the trust region has shrunk below any measurable step.
///
/// The constructor sizes the workspace for an NLP's dimensions; run() allocates nothing.
class Sqp {
 public:
  explicit Sqp(const ReducedNlp& nlp);

  /// Minimizes from z0 with the slots' multipliers multipliers0 there (empty: none known); a
  /// first trust radius for a warm start near an optimum (small steps: a control period's change)
  /// or a cold one. The NLP's state is left at z() or at the last trial point.
  SqpStatus run(ReducedNlp& nlp, const Eigen::Ref<const Eigen::VectorXd>& z0, const Eigen::Ref<const Eigen::VectorXd>& multipliers0,
                bool warm, double tolerance, int max_iterations, Deadline deadline);

  /// Prints a line per iteration to stderr (Options::verbosity > 0).
  bool trace = false;

  /// The point reached, its slots' multipliers (lambda >= 0 of f - lambda'c) and the steps taken.
  const Eigen::VectorXd& z() const { return z_; }
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  int iterations() const { return iterations_; }

 private:
  // The model at z_ from the NLP's last evaluation (which must be at z_).
  void build_model(ReducedNlp& nlp);
  // The step's QP at the current radius; false where neither the QP nor its elastic form solves.
  bool step_qp();
  // The l1 merit's penalty for slot values c: per constraint its worst slot's violation, summed.
  // The worst slot is the constraint's minimum over tau, continuous in z, where a sum over its
  // slots would jump as a local minimum enters through an end whose value is a slot already.
  double violation(const Eigen::Ref<const Eigen::VectorXd>& c) const;
  // The penalty's least exact value: per constraint the sum of its slots' multipliers, the largest.
  double multiplier_norm() const;

  int n_, m_;
  std::vector<int> first_slot_;   // per constraint, and num_slots() last
  double L_, sf_;
  Eigen::VectorXd z_, lambda_, trial_, c_, g_, b_, d_, mu_, predicted_c_, trial_c_;
  Eigen::MatrixXd W_, A_;         // the convexified Hessian; A: the slots' rows (scaled), then the box
  int k_;                         // constraints: one elastic variable each
  Eigen::MatrixXd We_, Ae_;       // the elastic QP's
  Eigen::VectorXd qe_, be_;
  Eigen::VectorXi movable_;       // per slot: whether any step moves it (a zero gradient row does not)
  DenseQp qp_, elastic_qp_;
  Eigen::LLT<Eigen::MatrixXd> llt_;  // tests the Hessian's definiteness
  double cost_ = 0.0, radius_ = 0.0, rho_ = 1.0;
  bool elastic_ = false;
  int iterations_ = 0;
};

/// The SQP engine's local solve (local_engine.hpp): an Sqp run from z0 and its Result, solved
/// only with a feasible certificate; local infeasibility is Status::no_solution_found, the limits
/// Status::max_iterations and Status::time_limit, a failure Status::numerical_error.
LocalSolve solve_sqp(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0, const Eigen::VectorXd& multipliers0,
                     int max_iterations, Deadline deadline);

}  // namespace omnitraj::detail
