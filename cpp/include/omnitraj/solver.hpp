#pragma once

#include <omnitraj/options.hpp>
#include <omnitraj/problem.hpp>
#include <omnitraj/result.hpp>

#include <vector>

namespace omnitraj {

/// Solves the reduced NLP of a problem (paper eqs. 22-25) with Ipopt, exact derivatives.
///
/// Each constraint polynomial contributes the values at its lowest `minima_per_constraint` local
/// minima over tau in (0, 1) (and, for the acceleration limit, its values at both ends), so the
/// constraint "g(tau) >= 0 for all tau" is met exactly by the first of them. Throws InvalidInput
/// for misuse; every other outcome is a Status in the returned Result.
Result solve(const Problem& problem, const Options& options = {});

/// Solves every problem with the same options on `threads` threads (0: one per core); results in
/// the problems' order, each identical to what solve() returns for it alone. Every problem is
/// validated first, so misuse throws (naming "problems[i]...") before any solve starts.
std::vector<Result> solve_many(const std::vector<Problem>& problems, const Options& options = {}, int threads = 0);

/// Throws InvalidInput naming the first field of the options out of its domain for the problem.
void validate(const Options& options, const Problem& problem);

}  // namespace omnitraj
