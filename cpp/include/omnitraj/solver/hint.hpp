#pragma once

#include <string>

namespace omnitraj {

/// What a hint is about: a stable identifier, as Status is for the outcome.
enum class HintCode {
  violated_constraint,          ///< a constraint the returned trajectory violates, with where and by how much
  distance_exceeds_vmax_tf,     ///< the start-goal distance exceeds vmax * tf: no trajectory exists
  endpoint_speed_exceeds_vmax,  ///< a boundary speed exceeds vmax: no trajectory exists
  rest_to_rest_exceeds_amax,    ///< a rest-to-rest move needs more than amax in tf: no trajectory exists
  higher_degree_solves,         ///< a probe at a higher degree solves (value: the degree)
  longer_tf_solves,             ///< a probe with a longer tf solves (value: the smallest tf found [s])
  iteration_limit,              ///< Options::max_iterations stopped a local solve
  time_limit,                   ///< Options::max_time stopped the call
  no_plain_reason,              ///< none of the above can be shown
};

/// The code's name, as listed above ("violated_constraint", ...).
std::string to_string(HintCode code);

/// A plain reason why a problem failed, found only where it can be shown (Options::diagnose).
struct Hint {
  HintCode code = HintCode::no_plain_reason;
  /// The reason in words, with its numbers.
  std::string message;
  /// The number the hint is about (a margin, the smallest tf [s], a degree); NaN where none.
  double value = 0.0;
};

}  // namespace omnitraj
