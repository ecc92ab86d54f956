#pragma once

#include "local_solve.hpp"
#include "reduced_nlp.hpp"

#include <Eigen/Core>

namespace omnitraj::detail {

/// Sequential quadratic programming on the reduced NLP from z0, for warm starts near an optimum
/// (the Planner's replans), where Newton's quadratic convergence takes a few steps. Each step
/// solves the dense QP (dense_qp.hpp) of the Lagrangian's Hessian (the cost's plus the slots'
/// curvature times the multipliers, made positive definite) under the linearized slots, in the
/// units Ipopt sees (ReducedNlp::length_scale, cost_scale), within a trust region judged by the
/// l1 merit. multipliers0: the slots' multipliers at z0 (empty: none known). Converged when the step
/// and the violation vanish to Options::tolerance; then Result::status is as a local solve's
/// (solved only with a feasible certificate); a step that fails, or max_iterations spent,
/// returns Status::max_iterations or numerical_error, for the caller to fall back to Ipopt.
LocalSolve solve_sqp(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                     const Eigen::VectorXd& multipliers0, int max_iterations, Deadline deadline);

}  // namespace omnitraj::detail
