#include "ipopt_adapter.hpp"

#include <exception>

namespace omnitraj::detail {

using Ipopt::Index;
using Ipopt::Number;

IpoptAdapter::IpoptAdapter(ReducedNlp& nlp, Eigen::VectorXd start, std::chrono::steady_clock::time_point deadline)
    : nlp_(nlp),
      start_(std::move(start)),
      solution_(start_),
      last_x_(start_.size()),
      deadline_(deadline),
      hessian_(nlp.num_free(), nlp.num_free()) {}

bool IpoptAdapter::ensure(const Number* x) {
  const Eigen::Map<const Eigen::VectorXd> z(x, nlp_.num_free());
  // Compared by value, not by Ipopt's new_x flags: the slots are a function of the point alone.
  if (evaluated_ && z == last_x_) return true;
  if (!nlp_.evaluate(z)) {
    evaluated_ = false;
    return false;  // Ipopt treats a failed evaluation by cutting the step
  }
  last_x_ = z;
  evaluated_ = true;
  return true;
}

bool IpoptAdapter::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_.num_free();
  m = nlp_.num_slots();
  nnz_jac_g = n * m;
  nnz_h_lag = n * (n + 1) / 2;
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  for (Index i = 0; i < n; ++i) {
    x_l[i] = -2e19;  // Ipopt's default nlp_lower_bound_inf: no bound
    x_u[i] = 2e19;
  }
  for (Index j = 0; j < m; ++j) {
    g_l[j] = 0.0;
    g_u[j] = 2e19;
  }
  return true;
}

// Ipopt's tolerances are absolute: it sees z in units of the motion's size and the cost in units
// of its curvature there (ReducedNlp::cost_scale). The slots are relative already.
bool IpoptAdapter::get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                                          bool& use_g_scaling, Index, Number*) {
  obj_scaling = nlp_.cost_scale();
  use_x_scaling = true;
  for (Index i = 0; i < n; ++i) x_scaling[i] = 1.0 / nlp_.length_scale();
  use_g_scaling = false;
  return true;
}

bool IpoptAdapter::get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) {
  Eigen::Map<Eigen::VectorXd>(x, n) = start_;
  return true;
}

bool IpoptAdapter::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  obj_value = nlp_.cost(Eigen::Map<const Eigen::VectorXd>(x, n));
  return true;
}

bool IpoptAdapter::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  nlp_.cost_gradient(Eigen::Map<const Eigen::VectorXd>(x, n), Eigen::Map<Eigen::VectorXd>(grad_f, n));
  return true;
}

bool IpoptAdapter::eval_g(Index, const Number* x, bool, Index m, Number* g) {
  if (!ensure(x)) return false;
  Eigen::Map<Eigen::VectorXd>(g, m) = nlp_.slot_values();
  return true;
}

bool IpoptAdapter::eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    for (Index j = 0, k = 0; j < m; ++j)
      for (Index i = 0; i < n; ++i, ++k) {
        iRow[k] = j;
        jCol[k] = i;
      }
    return true;
  }
  if (!ensure(x)) return false;
  const Eigen::MatrixXd& jacobian = nlp_.slot_jacobian();
  for (Index j = 0, k = 0; j < m; ++j)
    for (Index i = 0; i < n; ++i, ++k) values[k] = jacobian(j, i);
  return true;
}

bool IpoptAdapter::eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
                          Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    for (Index i = 0, k = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j, ++k) {
        iRow[k] = i;
        jCol[k] = j;
      }
    return true;
  }
  if (!ensure(x)) return false;
  hessian_ = obj_factor * nlp_.cost_hessian();
  nlp_.add_slot_hessians(lambda, hessian_);
  for (Index i = 0, k = 0; i < n; ++i)
    for (Index j = 0; j <= i; ++j, ++k) values[k] = hessian_(i, j);
  return true;
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                                     const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  multipliers_ = lambda ? Eigen::VectorXd(-Eigen::Map<const Eigen::VectorXd>(lambda, m)) : Eigen::VectorXd::Zero(m);
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                                         Number, Number, Index, const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  return std::chrono::steady_clock::now() < deadline_;
}

}  // namespace omnitraj::detail
