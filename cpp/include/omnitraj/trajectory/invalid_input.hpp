#pragma once

#include <stdexcept>
#include <string>

namespace omnitraj {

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

}  // namespace omnitraj
