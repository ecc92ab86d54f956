#include "local_solve.hpp"

#include "dense_ma27.hpp"
#include "ipopt_adapter.hpp"
#include "starting_points.hpp"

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
    // Constraints are relative: 1e-10 leaves room below the certificate's 1e-9, and without the
    // default relaxation of bounds by 1e-8 a converged point cannot sit below zero by that much.
    o.SetNumericValue("constr_viol_tol", 1e-10);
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

// In clutter only the obstacles near the path are in the NLP (the exchange of an active-set
// method): those within exchange_reach of the start, then after each solve those the certificate
// of the whole problem finds within exchange_reach / 2 of the new path (every violated one among
// them), the solve resumed from where it ended, until none is added. The result is certified
// against every obstacle, so solved keeps its meaning.
LocalSolve solve_exchanging(const Options& options, const ReducedNlp& nlp, const Eigen::VectorXd& z0, Deadline deadline) {
  const Problem& problem = nlp.problem();
  double largest = 0.0;
  for (const Obstacle& o : problem.obstacles) largest = std::max(largest, o.radius + o.growth * problem.tf);
  const double reach = exchange_reach * (largest + problem.robot_radius);
  std::vector<char> kept(problem.obstacles.size(), 0);
  LocalSolve s;
  s.z = z0;
  int iterations = 0;
  for (int round = 0;; ++round) {
    bool added = false;
    std::vector<Closest> near;  // every wall, and the obstacles kept so far
    for (const Closest& c : closest_approaches(nlp.trajectory(s.z), problem)) {
      const bool obstacle = c.kind == ConstraintKind::obstacle;
      if (obstacle && !kept[c.index] && c.distance - c.radius < (round ? 0.5 : 1.0) * reach) {
        kept[c.index] = 1;
        added = true;
      }
      if (!obstacle || kept[c.index]) near.push_back(c);
    }
    if (round > 0 && !added) break;
    ReducedNlp sub(with_items(problem, near), options.minima_per_constraint);
    s = solve_from(options, sub, s.z, deadline);
    iterations += s.result.iterations;
    // Converged on its part of the field: judged against the whole, and resumed if it falls short.
    const bool converged = s.result.status == Status::solved || s.result.status == Status::uncertified;
    s.result.certificate = certify(problem, s.result.trajectory);
    if (converged) s.result.status = s.result.certificate.feasible() ? Status::solved : Status::uncertified;
    if (!converged || s.result.status == Status::solved || std::chrono::steady_clock::now() >= deadline) break;
  }
  s.result.iterations = iterations;
  s.multipliers.resize(0);  // of the last subproblem's slots, not of nlp's
  return s;
}

}  // namespace

bool better(const Result& a, const Result& b) {
  if (a.success() != b.success()) return a.success();
  if (a.success()) return a.cost < b.cost;
  const auto worst = [](const Result& r) { return r.certificate.worst() ? r.certificate.worst()->relative_margin() : 0.0; };
  return worst(a) > worst(b);
}

Deadline deadline_after(double max_time, Deadline start) {
  if (!(max_time < 1e9)) return Deadline::max();  // beyond 30 years is no limit
  return start + std::chrono::duration_cast<Deadline::duration>(std::chrono::duration<double>(max_time));
}

LocalSolve solve_local(const Options& options, ReducedNlp& nlp, const std::vector<Eigen::VectorXd>& starts,
                       Deadline deadline) {
  const Problem& problem = nlp.problem();
  const bool exchanging = static_cast<int>(problem.obstacles.size()) >= exchange_from;
  // In clutter a good start converges in some ten iterations and a poor one wanders for hundreds:
  // every start gets a short run first, and the best of them the rest of the iterations.
  const bool racing = starts.size() > 1 && is_clutter(problem);
  Options first = options;
  if (racing) first.max_iterations = std::min(options.max_iterations, race_iterations);
  const auto attempt = [&](const Options& o, const Eigen::VectorXd& z0) {
    return exchanging ? solve_exchanging(o, nlp, z0, deadline) : solve_from(o, nlp, z0, deadline);
  };
  LocalSolve best;
  int iterations = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (i > 0 && std::chrono::steady_clock::now() >= deadline) break;
    LocalSolve tried = attempt(first, starts[i]);
    iterations += tried.result.iterations;
    if (i == 0 || better(tried.result, best.result)) best = std::move(tried);
    if (best.result.success()) break;
  }
  if (racing && !best.result.success() && best.result.status == Status::max_iterations &&
      std::chrono::steady_clock::now() < deadline) {
    LocalSolve resumed = attempt(options, best.z);
    iterations += resumed.result.iterations;
    best = std::move(resumed);
  }
  best.result.iterations = iterations;
  return best;
}

}  // namespace omnitraj::detail
