#pragma once

#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj {

/// Solves the reduced NLP of a problem (paper eqs. 22-25) with exact derivatives, by the engine of
/// Options::engine (the SQP, Ipopt, or the SQP first and Ipopt where it does not solve).
///
/// A portfolio of local solves, cheapest first, each rung tried only while none before it has
/// certified a plan and Options::max_time (less Options::diagnosis_time, kept for the diagnosis;
/// what the diagnosis leaves goes back to the search) leaves time: (1) the caller's guess, where
/// given; (2) the engine from the default starting points (the unconstrained optimum, pushed out
/// of the shapes it enters, bent to either side, ways through clutter), and for Search::global the
/// branch and bound below; (3) the engine from further starting points: ways through space and time
/// on a grid (past each moving obstacle before or after it, either side of the static shapes) and
/// the pushed path with each shape it entered passed on its other side; (4) in Engine::automatic,
/// Ipopt from the three least violating starting points; (5) for Search::local, the global search.
/// The first certified result returns, Result::engine and Result::start saying which run produced
/// it. Every rung is finite, so without a time limit the portfolio ends; a failure that ran every
/// rung says so (HintCode::search_exhausted), one the time limit stopped is Status::time_limit with
/// what it had not tried yet in its hint.
///
/// Each constraint polynomial contributes its values at its lowest `minima_per_constraint` local
/// minima over tau in (0, 1) (and, for the acceleration limit, at both ends), so the constraint
/// "g(tau) >= 0 for all tau" is met exactly when the first of them is. A problem with a heading
/// (Problem::heading, no plan given) has it planned first and the path then for it (Heading), the
/// result's trajectory carrying it and J adding J_theta. Throws InvalidInput for misuse; every
/// other outcome is a Status in the returned Result.
///
/// Search::global explores the ways of passing the obstacles that the unconstrained optimum
/// crosses: a branch and bound over their sides (left or right of the motion), in their order
/// along the path. A node fixes the sides of the first j of them and is solved locally with only
/// those and the obstacles the path already clears, from a guess through points beside each
/// fixed obstacle; dropping obstacles can only lower the cost, so a node whose cost is not below
/// the best complete solution is not expanded. It guarantees that every side assignment is either
/// solved or pruned by such a bound; it does not guarantee the global optimum, since each node's
/// local solve may miss its class's best point or leave its class.
Result solve(const Problem& problem, const Options& options = {});

/// solve() from an initial guess first (the portfolio's first rung): the guess's position over
/// [0, problem.tf] at the problem's degree, with the boundary states imposed by a polynomial of the
/// lowest degree that meets them. A guess that is a polynomial of the degree in t keeps its
/// coefficients a_4.. (b_4..), so rounded published coefficients serve; a lower-degree solution
/// is a guess for any higher degree. Where the solve from the guess does not certify, the
/// portfolio's other rungs follow (Result::start says which certified). Throws InvalidInput
/// (validate_guess) for misuse.
Result solve(const Problem& problem, const Options& options, const Trajectory& initial_guess);

/// Solves every problem with the same options on `threads` threads (0: one per core); results in
/// the problems' order, each identical to what solve() returns for it alone. Every problem is
/// validated first, so misuse throws (naming "problems[i]...") before any solve starts.
std::vector<Result> solve_many(const std::vector<Problem>& problems, const Options& options = {}, int threads = 0);

/// The shortest duration found for a problem, with its certified trajectory.
struct MinimumTime {
  /// The smallest tf [s] (within the tolerance) for which a certified trajectory was found; NaN if none.
  double tf = 0.0;
  /// The solve at that tf (or, without success, the last one tried).
  Result result;
  /// How many tf were tried.
  int solves = 0;
};

/// Bisection on tf with the exact certificate: the smallest tf at which the problem (its degree,
/// obstacles and limits) solves, to a relative tolerance; problem.tf is the first upper bracket,
/// doubled until it solves (up to Problem::max_tf; tf NaN if none does), and the bisection stops
/// at tf_tolerance or where the bracket is one rounding step wide. Bisection rather than tf as a
/// variable: every bracket end is then a certified solve or a failed one, and the NLP keeps its
/// fixed, well-scaled time normalization.
/// Throws InvalidInput without vmax or amax, or with a free goal position, where every tf > 0 may work.
MinimumTime minimum_time(const Problem& problem, const Options& options = {}, double tf_tolerance = 1e-3);

/// Throws InvalidInput naming the first field of the options out of its domain for the problem.
void validate(const Options& options, const Problem& problem);

/// Throws InvalidInput ("initial_x", "initial_y") for guess coefficients in ascending powers of t
/// that do not fit the problem: of different lengths, more than degree + 1, not finite, or so large
/// (a_m tf^m beyond 1e30 m) that the constraint polynomials' squares would overflow.
void validate_guess(const Eigen::VectorXd& x_coeffs, const Eigen::VectorXd& y_coeffs, const Problem& problem);

}  // namespace omnitraj
