#pragma once

#include "local_solve.hpp"
#include "reduced_nlp.hpp"

#include <omnitraj/plan/options.hpp>

#include <Eigen/Core>

namespace omnitraj::detail {

/// A local NLP engine: minimizes the reduced NLP from z0 within a deadline. Every engine returns
/// the same thing: the point it ended at, the slots' multipliers there (lambda >= 0 of f -
/// lambda'c) and a Result whose status is as a local solve's (solved only with a feasible
/// certificate), iterations and message its own. The strategies above (starting points, the
/// exchange loop, the global search, degrees, minimum time, the diagnosis, the Planner) call
/// minimize() and never know which engine ran.
class LocalEngine {
 public:
  virtual ~LocalEngine() = default;
  /// The engine's name in Options::engine and Result::engine.
  virtual Engine kind() const = 0;
  /// multipliers0: the slots' multipliers at z0 (empty: none known); options.max_iterations
  /// bounds the iterations.
  virtual LocalSolve minimize(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                              const Eigen::VectorXd& multipliers0, Deadline deadline) const = 0;
};

/// The SQP engine (sqp.hpp), in every build.
const LocalEngine& sqp_engine();
/// The Ipopt engine where the Ipopt layer registered it (<omnitraj/ipopt.hpp>), null otherwise.
const LocalEngine* ipopt_engine();
/// Called once by the Ipopt layer's registration.
void set_ipopt_engine(const LocalEngine* engine);

/// The local solve of Options::engine from z0: Engine::sqp or Engine::ipopt alone, or
/// Engine::automatic: the SQP (at most automatic_sqp_iterations) where the NLP is within
/// sqp_size_limit and, where it fails numerically or converges to a point the certificate refutes,
/// Ipopt from z0 in the rest of the time; Ipopt alone beyond the limit; the SQP alone where Ipopt
/// is not built in. Not after local infeasibility or the iteration limit: of 200 random problems
/// Ipopt from the same start solved none of those, and took seconds failing. Result::engine names
/// the engine whose run is returned, and the iterations are those of both.
LocalSolve minimize(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                    const Eigen::VectorXd& multipliers0, Deadline deadline);

}  // namespace omnitraj::detail
