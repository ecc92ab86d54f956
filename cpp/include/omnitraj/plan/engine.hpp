#pragma once

#include <string>

namespace omnitraj {

/// In Engine::automatic, the SQP's iterations per local solve: from a usual starting point it
/// converges in some ten; of 200 random problems (tests/benchmarks/bench_engine.py) a limit of 100
/// solves as many as 500 do, in a fifth of the worst time.
inline constexpr int automatic_sqp_iterations = 100;

/// Variables plus slots of the NLP up to which Engine::automatic uses the SQP: its dense QP's
/// cost grows as their product, and beyond this Ipopt's sparse factorization is faster.
inline constexpr int sqp_size_limit = 1024;

/// The local NLP engine: the same reduced NLP (paper eqs. 22-25), minimized by one of two methods.
enum class Engine {
  automatic,  ///< the SQP where the NLP is within sqp_size_limit, Ipopt from the same start in the rest of max_time where the SQP fails numerically or converges uncertified; Ipopt alone beyond the limit (the SQP alone in a build without Ipopt)
  sqp,        ///< omnitraj's own dense SQP (trust region, exact Hessians, no allocation per iteration): no Ipopt needed
  ipopt,      ///< Ipopt with exact derivatives (the Ipopt layer, omnitraj::omnitraj)
};

/// The engine's name: "auto", "sqp" or "ipopt".
std::string to_string(Engine engine);

}  // namespace omnitraj
