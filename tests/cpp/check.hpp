#pragma once

// The C++ tests' harness: CHECK records a failure with its location and goes on, so one run
// reports every broken property; main returns check::report().

#include <cmath>
#include <cstdio>
#include <string>

namespace check {

inline int passed = 0;
inline int failed = 0;

// A const char* (the expression's text), not a std::string: CHECK must not allocate, as the
// allocation tests count every heap call around it.
inline void record(bool ok, const char* what, const char* file, int line) {
  if (ok) {
    ++passed;
  } else {
    ++failed;
    std::printf("%s:%d: CHECK failed: %s\n", file, line, what);
  }
}

inline void record(bool ok, const std::string& what, const char* file, int line) { record(ok, what.c_str(), file, line); }

inline int report() {
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace check

#define CHECK(expression) ::check::record(static_cast<bool>(expression), #expression, __FILE__, __LINE__)
// CHECK with a message built at run time (the case's name and numbers) in place of the expression.
#define CHECK_MESSAGE(expression, message) ::check::record(static_cast<bool>(expression), (message), __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tolerance)                                                                    \
  do {                                                                                                 \
    const double check_a_ = (a), check_b_ = (b);                                                       \
    const bool check_ok_ = std::abs(check_a_ - check_b_) <= (tolerance);                               \
    if (!check_ok_) std::printf("  %s = %.17g, %s = %.17g\n", #a, check_a_, #b, check_b_);             \
    ::check::record(check_ok_, #a " ~ " #b " within " #tolerance, __FILE__, __LINE__);                 \
  } while (false)
