#pragma once

#include <string>

namespace omnitraj {

/// What a hint is about: a stable identifier, as Status is for the outcome.
/// The codes marked "proof" each prove that no trajectory of any degree exists at the problem's tf;
/// only they make a Status::infeasible.
enum class HintCode {
  violated_constraint,                 ///< a constraint the returned trajectory violates: where and by how much
  distance_exceeds_vmax_tf,            ///< proof: the start-goal distance exceeds vmax * tf (value: the least tf [s])
  endpoint_speed_exceeds_vmax,         ///< proof: a boundary speed exceeds vmax (value: the speed [m/s])
  endpoint_acceleration_exceeds_amax,  ///< proof: a given boundary acceleration exceeds amax (value: it [m/s^2])
  rest_to_rest_exceeds_amax,           ///< proof: a rest-to-rest move needs more than amax in tf (value: the least tf [s])
  motion_exceeds_limits,               ///< proof: along some direction vmax and amax cannot bring the start state to the goal's in tf
  start_inside_obstacle,               ///< proof: the start lies inside an obstacle at t = 0 (value: its index)
  goal_inside_obstacle,                ///< proof: the goal lies inside an obstacle at t = tf (value: its index)
  start_inside_wall,                   ///< proof: the start lies within a wall's clearance (value: its index)
  goal_inside_wall,                    ///< proof: the goal lies within a wall's clearance (value: its index)
  start_out_of_bounds,                 ///< proof: the start lies outside the bounds (value: how far [m])
  goal_out_of_bounds,                  ///< proof: the goal lies outside the bounds (value: how far [m])
  shortest_path_exceeds_vmax_tf,       ///< proof: the shortest path around the static shapes exceeds vmax * tf (value: the least tf [s])
  no_path,                             ///< proof: no path around the static shapes joins the start to the goal (the start enclosed)
  endpoint_rim_speed_exceeds_limit,    ///< proof: at the start or goal, |v| + base_radius |omega| exceeds wheel_speed_max (value: it [m/s])
  higher_degree_solves,                ///< a probe at a higher degree solves (value: the degree)
  higher_degree_fails,                 ///< a probe at a higher degree concluded without solving either (value: the degree)
  longer_tf_solves,                    ///< a probe with a longer tf solves (value: the smallest tf found [s])
  iteration_limit,                     ///< Options::max_iterations stopped a local solve
  time_limit,                          ///< Options::max_time stopped the call
  diagnosis_time_limit,                ///< Options::diagnosis_time stopped the probes before they concluded
  search_exhausted,                    ///< every rung of solve()'s portfolio ran without a certified plan (value: the local solves made)
  no_plain_reason,                     ///< none of the above can be shown (the last code)
};

/// True for the codes that prove infeasibility.
bool is_proof(HintCode code);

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
