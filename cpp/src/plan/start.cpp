#include <omnitraj/plan/start.hpp>

namespace omnitraj {

std::string to_string(Start start) {
  switch (start) {
    case Start::none: return "none";
    case Start::guess: return "guess";
    case Start::unconstrained: return "unconstrained";
    case Start::pushed: return "pushed";
    case Start::bent: return "bent";
    case Start::roadmap: return "roadmap";
    case Start::other_side: return "other_side";
    case Start::space_time: return "space_time";
    case Start::global_search: return "global_search";
    case Start::last_plan: return "last_plan";
    case Start::route: return "route";
  }
  return "unknown";
}

}  // namespace omnitraj
