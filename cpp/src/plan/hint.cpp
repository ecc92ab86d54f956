#include <omnitraj/plan/hint.hpp>

namespace omnitraj {

std::string to_string(HintCode code) {
  switch (code) {
    case HintCode::violated_constraint: return "violated_constraint";
    case HintCode::distance_exceeds_vmax_tf: return "distance_exceeds_vmax_tf";
    case HintCode::endpoint_speed_exceeds_vmax: return "endpoint_speed_exceeds_vmax";
    case HintCode::endpoint_acceleration_exceeds_amax: return "endpoint_acceleration_exceeds_amax";
    case HintCode::rest_to_rest_exceeds_amax: return "rest_to_rest_exceeds_amax";
    case HintCode::motion_exceeds_limits: return "motion_exceeds_limits";
    case HintCode::start_inside_obstacle: return "start_inside_obstacle";
    case HintCode::goal_inside_obstacle: return "goal_inside_obstacle";
    case HintCode::start_inside_wall: return "start_inside_wall";
    case HintCode::goal_inside_wall: return "goal_inside_wall";
    case HintCode::start_out_of_bounds: return "start_out_of_bounds";
    case HintCode::goal_out_of_bounds: return "goal_out_of_bounds";
    case HintCode::shortest_path_exceeds_vmax_tf: return "shortest_path_exceeds_vmax_tf";
    case HintCode::no_path: return "no_path";
    case HintCode::endpoint_rim_speed_exceeds_limit: return "endpoint_rim_speed_exceeds_limit";
    case HintCode::higher_degree_solves: return "higher_degree_solves";
    case HintCode::higher_degree_fails: return "higher_degree_fails";
    case HintCode::longer_tf_solves: return "longer_tf_solves";
    case HintCode::iteration_limit: return "iteration_limit";
    case HintCode::time_limit: return "time_limit";
    case HintCode::diagnosis_time_limit: return "diagnosis_time_limit";
    case HintCode::search_exhausted: return "search_exhausted";
    case HintCode::no_plain_reason: return "no_plain_reason";
  }
  return "unknown";
}

bool is_proof(HintCode code) {
  switch (code) {
    case HintCode::distance_exceeds_vmax_tf:
    case HintCode::endpoint_speed_exceeds_vmax:
    case HintCode::endpoint_acceleration_exceeds_amax:
    case HintCode::rest_to_rest_exceeds_amax:
    case HintCode::motion_exceeds_limits:
    case HintCode::start_inside_obstacle:
    case HintCode::goal_inside_obstacle:
    case HintCode::start_inside_wall:
    case HintCode::goal_inside_wall:
    case HintCode::start_out_of_bounds:
    case HintCode::goal_out_of_bounds:
    case HintCode::shortest_path_exceeds_vmax_tf:
    case HintCode::no_path:
    case HintCode::endpoint_rim_speed_exceeds_limit: return true;
    default: return false;
  }
}

}  // namespace omnitraj
