#pragma once

#include <string>

namespace omnitraj {

/// In Engine::automatic, the SQP's iterations before Ipopt takes over: from a usual starting point
/// it converges in some ten, and one that wanders longer is a search Ipopt does better.
inline constexpr int automatic_sqp_iterations = 60;

/// The local NLP engine: the same reduced NLP (paper eqs. 22-25), minimized by one of two methods.
enum class Engine {
  automatic,  ///< the SQP first where the NLP is within dense_size_limit; where it does not solve, Ipopt from the same start in the rest of max_time; Ipopt alone beyond the limit (the SQP alone in a build without Ipopt)
  sqp,        ///< omnitraj's own dense SQP (trust region, exact Hessians, no allocation per iteration): no Ipopt needed
  ipopt,      ///< Ipopt with exact derivatives (the Ipopt layer, omnitraj::omnitraj)
};

/// The engine's name: "auto", "sqp" or "ipopt".
std::string to_string(Engine engine);

}  // namespace omnitraj
