#include <omnitraj/invalid_input.hpp>
#include <omnitraj/solver.hpp>

#include "dense_ma27.hpp"
#include "format.hpp"
#include "ipopt_adapter.hpp"
#include "reduced_nlp.hpp"
#include "starting_points.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <stdexcept>

namespace omnitraj {

void validate(const Options& o, const Problem& p) {
  if ((o.initial_x.size() == 0) != (o.initial_y.size() == 0))
    throw InvalidInput(o.initial_x.size() == 0 ? "initial_x" : "initial_y", "give both initial_x and initial_y, or neither");
  for (const auto& [guess, name] : {std::pair{&o.initial_x, "initial_x"}, std::pair{&o.initial_y, "initial_y"}}) {
    if (guess->size() > p.degree + 1)
      throw InvalidInput(name, "has " + std::to_string(guess->size()) + " coefficients, more than degree + 1 = " +
                                   std::to_string(p.degree + 1));
    if (!guess->allFinite()) throw InvalidInput(name, "must be finite");
  }
  if (!std::isfinite(o.tolerance) || !(o.tolerance > 0.0))
    throw InvalidInput("tolerance", "must be finite and > 0 (got " + detail::format(o.tolerance) + ")");
  if (o.max_iterations < 0) throw InvalidInput("max_iterations", "must be >= 0");
  if (o.verbosity < 0 || o.verbosity > 12) throw InvalidInput("verbosity", "must be in [0, 12] (Ipopt's print_level)");
  if (o.minima_per_constraint < 1) throw InvalidInput("minima_per_constraint", "must be >= 1");
}

namespace {

Status status_of(Ipopt::ApplicationReturnStatus ipopt, const Certificate& certificate) {
  const bool feasible = certificate.feasible();
  switch (ipopt) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return feasible ? Status::solved : Status::uncertified;
    case Ipopt::Infeasible_Problem_Detected:
      return Status::infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return Status::max_iterations;
    case Ipopt::Restoration_Failed:
      // The restoration phase stops where it cannot reduce the violation any further.
      return feasible ? Status::numerical_error : Status::infeasible;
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
Result solve_from(const Problem& problem, const Options& options, detail::ReducedNlp& nlp, const Eigen::VectorXd& z0) {
  Ipopt::SmartPtr<detail::IpoptAdapter> adapter = new detail::IpoptAdapter(nlp, z0);
  Ipopt::IpoptApplication& app = thread_application(options.verbosity);
  app.Options()->SetNumericValue("tol", options.tolerance);
  app.Options()->SetIntegerValue("max_iter", options.max_iterations);
  // Debian's sequential MUMPS keeps global state and crashes when two threads factorize at once.
  static std::mutex mumps;
  std::unique_lock<std::mutex> lock(mumps, std::defer_lock);
  if (options.linear_solver == LinearSolver::mumps) {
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
  result.certificate = certify(problem, result.trajectory);
  result.status = status_of(ipopt, result.certificate);
  result.message = message_of(ipopt);
  return result;
}

// Which of two results to return: solved beats unsolved, then the lower cost among solved ones,
// the larger worst margin (less violation) among unsolved ones.
bool better(const Result& a, const Result& b) {
  if (a.success() != b.success()) return a.success();
  if (a.success()) return a.cost < b.cost;
  const auto worst = [](const Result& r) { return r.certificate.worst() ? r.certificate.worst()->relative_margin() : 0.0; };
  return worst(a) > worst(b);
}

}  // namespace

Result solve(const Problem& problem, const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  validate(problem);
  validate(options, problem);
  detail::ReducedNlp nlp(problem, options.minima_per_constraint);

  // A user's guess is honoured alone; without one, further starting points are tried only while
  // none has solved, so the first success (usually the first try) returns at once.
  const std::vector<Eigen::VectorXd> starts =
      options.initial_x.size() > 0 ? std::vector<Eigen::VectorXd>{nlp.free_from_physical(options.initial_x, options.initial_y)}
                                   : detail::starting_points(nlp, problem);
  Result best;
  int iterations = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    Result result = solve_from(problem, options, nlp, starts[i]);
    iterations += result.iterations;
    if (i == 0 || better(result, best)) best = std::move(result);
    if (best.success()) break;
  }
  best.iterations = iterations;
  best.solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return best;
}

std::vector<Result> solve_many(const std::vector<Problem>& problems, const Options& options, int threads) {
  if (threads < 0) throw InvalidInput("threads", "must be >= 0 (0: one per core)");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    try {
      validate(problems[i]);
      validate(options, problems[i]);
    } catch (const InvalidInput& e) {
      throw InvalidInput("problems[" + std::to_string(i) + "]." + e.field(), e.reason());
    }
  }
  const unsigned workers = std::min<std::size_t>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency()),
                                                 std::max<std::size_t>(problems.size(), 1));
  std::vector<Result> results(problems.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t i; (i = next++) < problems.size();) {
      try {
        results[i] = solve(problems[i], options);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace omnitraj
