#pragma once

// A minimal test harness: CHECK records a failure with its location and goes on, so one run
// reports every broken property; main returns report().

#include <cstdio>

namespace check {

inline int passed = 0;
inline int failed = 0;

inline void record(bool ok, const char* expression, const char* file, int line) {
  if (ok) {
    ++passed;
  } else {
    ++failed;
    std::printf("%s:%d: CHECK failed: %s\n", file, line, expression);
  }
}

inline int report() {
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace check

#define CHECK(expression) ::check::record(static_cast<bool>(expression), #expression, __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tolerance)                                                                    \
  do {                                                                                                 \
    const double check_a_ = (a), check_b_ = (b);                                                       \
    const bool check_ok_ = std::abs(check_a_ - check_b_) <= (tolerance);                               \
    if (!check_ok_) std::printf("  %s = %.17g, %s = %.17g\n", #a, check_a_, #b, check_b_);             \
    ::check::record(check_ok_, #a " ~ " #b " within " #tolerance, __FILE__, __LINE__);                 \
  } while (false)
