#include "ipopt_adapter.hpp"
#include "dense_ma27.hpp"

#include "plan/local_engine.hpp"

#include <omnitraj/ipopt.hpp>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <mutex>
#include <stdexcept>

namespace omnitraj::detail {
namespace {

Status status_of(Ipopt::ApplicationReturnStatus ipopt, const Certificate& certificate) {
  const bool feasible = certificate.feasible();
  switch (ipopt) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return feasible ? Status::solved : Status::uncertified;
    case Ipopt::Infeasible_Problem_Detected:  // local infeasibility proves nothing
      return Status::no_solution_found;
    case Ipopt::Maximum_Iterations_Exceeded:
      return Status::max_iterations;
    case Ipopt::User_Requested_Stop:  // only the adapter's deadline asks for it
      return Status::time_limit;
    case Ipopt::Restoration_Failed:
      // The restoration phase stops where it cannot reduce the violation any further.
      return feasible ? Status::numerical_error : Status::no_solution_found;
    default:
      return Status::numerical_error;
  }
}

std::string message_of(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Ipopt: optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level: return "Ipopt: solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected: return "Ipopt: converged to a point of local infeasibility";
    case Ipopt::Maximum_Iterations_Exceeded: return "Ipopt: maximum number of iterations exceeded";
    case Ipopt::User_Requested_Stop: return "stopped at the wall-time limit";
    case Ipopt::Restoration_Failed: return "Ipopt: restoration phase failed";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Ipopt: search direction becomes too small";
    case Ipopt::Error_In_Step_Computation: return "Ipopt: error in step computation";
    case Ipopt::Invalid_Number_Detected: return "Ipopt: invalid number in an evaluation";
    default: return "Ipopt: return status " + std::to_string(static_cast<int>(status));
  }
}

// One IpoptApplication per thread, reused by every solve on it: creating and initializing one
// costs more than a small solve. Options that never change are set once here.
Ipopt::IpoptApplication& thread_application(int verbosity) {
  thread_local Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  thread_local int initialized_for = -1;
  if (Ipopt::IsNull(app)) {
    app = IpoptApplicationFactory();
    Ipopt::OptionsList& o = *app->Options();
    o.SetStringValue("sb", "yes");
    // Constraints are relative (slot_tolerance), and without the default relaxation of bounds by
    // 1e-8 a converged point cannot sit below zero by more.
    o.SetNumericValue("constr_viol_tol", slot_tolerance);
    o.SetNumericValue("bound_relax_factor", 0.0);
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetStringValue("nlp_scaling_method", "user-scaling");
  }
  // The print level is read when the journalist is made, in Initialize; "" reads no options
  // file, so a stray ipopt.opt in the working directory cannot change a solve.
  if (verbosity != initialized_for) {
    app->Options()->SetIntegerValue("print_level", verbosity);
    if (app->Initialize("") != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialize");
    initialized_for = verbosity;
  }
  return *app;
}

// One Ipopt run from z0; the caller sums iterations and sets the wall time.
LocalSolve solve_from(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0, Deadline deadline) {
  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(nlp, z0, deadline);
  Ipopt::IpoptApplication& app = thread_application(options.verbosity);
  app.Options()->SetNumericValue("tol", options.tolerance);
  app.Options()->SetIntegerValue("max_iter", options.max_iterations);
  // Debian's sequential MUMPS keeps global state and crashes when two threads factorize at once.
  static std::mutex mumps;
  std::unique_lock<std::mutex> lock(mumps, std::defer_lock);
  const bool use_mumps =
      options.linear_solver == LinearSolver::mumps ||
      (options.linear_solver == LinearSolver::automatic && nlp.num_free() + nlp.num_slots() > dense_size_limit);
  if (use_mumps) {
    app.Options()->SetStringValue("linear_solver", "mumps");
    lock.lock();
  } else {
    register_dense_ma27();
    app.Options()->SetStringValue("linear_solver", "ma27");
  }

  Result result;
  const Ipopt::ApplicationReturnStatus ipopt = app.OptimizeTNLP(adapter);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app.Statistics(); Ipopt::IsValid(stats))
    result.iterations = stats->IterationCount();
  const Eigen::VectorXd& z = adapter->solution();
  result.trajectory = nlp.trajectory(z);
  result.cost = nlp.cost(z);
  result.certificate = certify(nlp.problem(), result.trajectory);
  result.status = status_of(ipopt, result.certificate);
  result.message = message_of(ipopt);
  return {std::move(result), z, adapter->multipliers()};
}

class IpoptEngine final : public LocalEngine {
 public:
  Engine kind() const override { return Engine::ipopt; }
  LocalSolve minimize(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0, const Eigen::VectorXd&,
                      Deadline deadline) const override {
    return solve_from(options, nlp, z0, deadline);
  }
};

}  // namespace

bool register_ipopt_engine() noexcept {
  static const IpoptEngine engine;
  set_ipopt_engine(&engine);
  return true;
}

}  // namespace omnitraj::detail
