#pragma once

#include "plan/reduced_nlp.hpp"

#include <IpTNLP.hpp>

#include <Eigen/Core>

#include <chrono>

namespace omnitraj::detail {

/// The reduced NLP as Ipopt's TNLP: dense Jacobian and Hessian, constraints g / scale >= 0.
/// Evaluations at one point are computed once and shared by eval_g, eval_jac_g and eval_h.
class IpoptAdapter : public Ipopt::TNLP {
 public:
  /// Ipopt stops (User_Requested_Stop) at its first iteration after the deadline.
  IpoptAdapter(ReducedNlp& nlp, Eigen::VectorXd start, std::chrono::steady_clock::time_point deadline);

  /// The last point Ipopt reported in finalize_solution.
  const Eigen::VectorXd& solution() const { return solution_; }
  /// The slots' multipliers there, lambda >= 0 of the Lagrangian f - lambda'c (Ipopt's, negated).
  const Eigen::VectorXd& multipliers() const { return multipliers_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n, Ipopt::Number* x_scaling,
                              bool& use_g_scaling, Ipopt::Index m, Ipopt::Number* g_scaling) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  // Evaluates the slots at x unless they already are; false if the root finder failed.
  bool ensure(const Ipopt::Number* x);

  ReducedNlp& nlp_;
  Eigen::VectorXd start_, solution_, multipliers_, last_x_;
  std::chrono::steady_clock::time_point deadline_;
  bool evaluated_ = false;
  Eigen::MatrixXd hessian_;
};

}  // namespace omnitraj::detail
