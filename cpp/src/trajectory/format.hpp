#pragma once

#include <cstdio>
#include <string>

namespace omnitraj::detail {

/// A number for an error message: %g keeps small and large values readable, unlike std::to_string.
inline std::string format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace omnitraj::detail
