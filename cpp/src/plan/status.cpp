#include <omnitraj/plan/status.hpp>

namespace omnitraj {

std::string to_string(Status status) {
  switch (status) {
    case Status::solved: return "solved";
    case Status::infeasible: return "infeasible";
    case Status::no_solution_found: return "no_solution_found";
    case Status::max_iterations: return "max_iterations";
    case Status::time_limit: return "time_limit";
    case Status::uncertified: return "uncertified";
    case Status::numerical_error: return "numerical_error";
    case Status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

}  // namespace omnitraj
