#pragma once

// x^n for an integer n, by repeated squaring: the powers of tf and of ratios of durations, which
// std::pow computes through exp and log (4-6 kB of tables in a microcontroller's image, and
// thousands of instructions a call where doubles are software).

namespace omnitraj::detail {

inline double integer_power(double x, int n) {
  if (n < 0) return 1.0 / integer_power(x, -n);
  double result = 1.0;
  for (double base = x; n > 0; n >>= 1, base *= base)
    if (n & 1) result *= base;
  return result;
}

}  // namespace omnitraj::detail
