#include <omnitraj/invalid_input.hpp>
#include <omnitraj/solver.hpp>

#include "format.hpp"
#include "ipopt_adapter.hpp"
#include "reduced_nlp.hpp"
#include "starting_points.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <cmath>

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

// One Ipopt run from z0; the caller sums iterations and sets the wall time.
Result solve_from(const Problem& problem, const Options& options, detail::ReducedNlp& nlp, const Eigen::VectorXd& z0) {
  Ipopt::SmartPtr<detail::IpoptAdapter> adapter = new detail::IpoptAdapter(nlp, z0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", options.verbosity);
  o.SetStringValue("sb", "yes");
  o.SetNumericValue("tol", options.tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  // Constraints are g / scale: 1e-10 leaves room below the certificate's 1e-9, and without the
  // default relaxation of bounds by 1e-8 a converged point cannot sit below zero by that much.
  o.SetNumericValue("constr_viol_tol", 1e-10);
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetStringValue("mu_strategy", "adaptive");

  Result result;
  Ipopt::ApplicationReturnStatus ipopt = app->Initialize();
  if (ipopt == Ipopt::Solve_Succeeded) ipopt = app->OptimizeTNLP(adapter);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats))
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

}  // namespace omnitraj
