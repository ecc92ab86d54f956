#include <omnitraj/plan/rung.hpp>

namespace omnitraj {

std::string to_string(Rung rung) {
  switch (rung) {
    case Rung::goal: return "goal";
    case Rung::slipped: return "slipped";
    case Rung::stop: return "stop";
    case Rung::nominal_goal: return "nominal_goal";
    case Rung::nominal_stop: return "nominal_stop";
    case Rung::evasive: return "evasive";
    case Rung::last_success: return "last_success";
  }
  return "unknown";
}

}  // namespace omnitraj
