#pragma once

#include <omnitraj/plan/engine.hpp>

#include <limits>

namespace omnitraj {

/// Variables plus constraints of the NLP up to which LinearSolver::automatic factorizes densely.
/// Measured crossover: below it the dense factorization wins by its lower overhead, above it the
/// sparsity of the constraint rows (1000 obstacles: 51 s dense, 0.08 s MUMPS).
inline constexpr int dense_size_limit = 64;

/// The linear solver Ipopt factorizes its KKT systems with.
enum class LinearSolver {
  automatic,  ///< dense up to dense_size_limit variables plus constraints, MUMPS beyond (where dense costs O(m^3))
  dense,  ///< dense Bunch-Kaufman (LAPACK) behind Ipopt's MA27 interface: fast on small NLPs, reentrant
  mumps,  ///< Debian Ipopt's MUMPS; not reentrant, so solves with it are serialized process-wide
};

/// Which optimum to look for.
enum class Search {
  local,   ///< one local optimum, from the initial guess or the default starting points
  global,  ///< branch and bound over the sides on which the obstacles are passed (solve.hpp)
};

/// How to solve; every field has a default that suits the paper's problems.
struct Options {
  /// The local NLP engine.
  Engine engine = Engine::automatic;
  /// The engines' convergence tolerance (Ipopt's option tol; the SQP's in the same scaled units), > 0.
  double tolerance = 1e-8;
  /// The iteration limit of each local solve, >= 0 (in Engine::automatic, the SQP's is at most
  /// automatic_sqp_iterations).
  int max_iterations = 500;
  /// Wall-time limit of the whole call [s], > 0 (infinity: none); the best point reached returns
  /// with its certificate and Status::time_limit.
  double max_time = std::numeric_limits<double>::infinity();
  /// Ipopt's print_level, 0 (silent) to 12.
  int verbosity = 0;
  /// How many local minima of each constraint polynomial become NLP constraints, >= 1 (solver.hpp).
  int minima_per_constraint = 2;
  /// Ipopt's linear solver.
  LinearSolver linear_solver = LinearSolver::automatic;
  /// Local or global search.
  Search search = Search::local;
  /// Where the first rung (the initial guess, or the default starting points) does not certify,
  /// go on through the portfolio's further rungs within max_time (solve.hpp); false: the first
  /// rung alone, as a single local solve from the guess.
  bool portfolio = true;
  /// Threads for the global search's parallel local solves, >= 0 (0: one per core).
  int search_threads = 0;
  /// Raise the degree from Problem::degree, one at a time, each solve warm-started from the last,
  /// until the cost improves by less than degree_tolerance (relative) or max_auto_degree is reached.
  bool auto_degree = false;
  /// Relative improvement of J below which auto_degree stops, > 0.
  double degree_tolerance = 1e-4;
  /// The highest degree auto_degree tries, in [Problem::degree, Problem::max_degree].
  int max_auto_degree = 16;
  /// On failure, probe for plain reasons (Result::hints), at the price of a few more solves.
  bool diagnose = true;
  /// Wall-time budget of those probes [s], > 0 (within max_time): a probe that does not fit ends
  /// with what it found and a HintCode::diagnosis_time_limit hint.
  double diagnosis_time = 0.1;
};

}  // namespace omnitraj
