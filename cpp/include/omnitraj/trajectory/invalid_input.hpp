#pragma once

#include <omnitraj/version_config.hpp>

#include <string>
#if OMNITRAJ_EXCEPTIONS
#include <stdexcept>
#endif

namespace omnitraj {

/// Misuse as plain data: the offending field (e.g. "obstacles[2].radius") and why it is rejected,
/// each in a fixed buffer (longer text is cut at its end).
struct Misuse {
  char field[64] = {};
  char reason[256] = {};
  /// Whether a misuse was recorded.
  explicit operator bool() const { return field[0] != '\0'; }
};

#if OMNITRAJ_EXCEPTIONS
/// Thrown for misuse: a field of Problem or Options that is out of its domain.
/// The message reads "field: reason"; the outcome of a valid solve is a Status instead.
class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string field, const std::string& reason)
      : std::invalid_argument(field + ": " + reason), field_(std::move(field)), reason_(reason) {}
  /// The offending field, e.g. "obstacles[2].radius".
  const std::string& field() const { return field_; }
  /// Why it is rejected.
  const std::string& reason() const { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};
#else
/// Built without exceptions (OMNITRAJ_EXCEPTIONS off, the firmware profile): the first misuse
/// since the last call, then forgotten (empty where there was none). Where the host's API throws
/// InvalidInput, this profile records the misuse and returns: solve, minimum_time and
/// Planner::plan a Result of Status::invalid_input whose message reads "field: reason", the others
/// an empty value (a Certificate that is not feasible, a Trajectory of degree 0). Not thread-safe:
/// bare metal runs one thread.
Misuse take_misuse();
#endif

namespace detail {
/// Rejects misuse of `field`: throws InvalidInput where the build has exceptions; without them,
/// records it (the first since take_misuse) and returns, so that the caller returns a value that
/// says so.
void reject(const std::string& field, const std::string& reason);
/// Whether a misuse is recorded and not yet taken (always false where misuse throws).
bool rejected();
}  // namespace detail

}  // namespace omnitraj
