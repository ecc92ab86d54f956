#pragma once

// hypot, atan2, acos, sin and cos computed from +, -, *, / and sqrt alone, which IEEE 754 rounds
// correctly on every machine: so that a plan is the same to the last bit wherever it is computed.
// The C libraries' own are not correctly rounded and differ in the last bit for some arguments
// (glibc's atan2 and hypot from newlib's, on the Cortex-M boards of examples/firmware, e.g.
// atan2(0.9487, -0.3162)); through the starting points, the routes and the QP's rotations that
// difference reaches the SQP's last iterate, and so J's last digits. (exp and pow need no
// replacement: glibc and newlib compute them with the same code, Arm's optimized-routines.)
//
// Accurate to a few ulps, which is all their callers need: starting points, routes and Givens
// rotations, whose results the certificate checks exactly. Non-finite arguments, and sin and cos of
// |x| beyond 1e6, go to the C library, whose results there C's Annex F fixes or which no caller
// passes.

#include <cmath>

namespace omnitraj::detail::portable {

inline constexpr double pi = 3.14159265358979323846;

inline double hypot(double a, double b) {
  a = std::abs(a);
  b = std::abs(b);
  const double m = a > b ? a : b;
  if (!std::isfinite(a) || !std::isfinite(b) || m == 0.0) return std::hypot(a, b);
  int e = 0;
  std::frexp(m, &e);  // a, b scaled by 2^-e (exact): no overflow or underflow in the squares
  a = std::ldexp(a, -e);
  b = std::ldexp(b, -e);
  return std::ldexp(std::sqrt(a * a + b * b), e);
}

// atan(t) for 0 <= t <= 1: t halved in angle once, t / (1 + sqrt(1 + t^2)) <= tan(pi/8), then its
// Taylor series, whose terms fall by t^2 <= 0.172 each: 24 of them are below 1e-18.
inline double atan_unit(double t) {
  t = t / (1.0 + std::sqrt(1.0 + t * t));
  const double t2 = t * t;
  double sum = 0.0;
  for (int k = 23; k >= 0; --k) sum = (k % 2 == 0 ? 1.0 : -1.0) / (2 * k + 1) + t2 * sum;
  return 2.0 * t * sum;
}

inline double atan2(double y, double x) {
  if (!std::isfinite(x) || !std::isfinite(y) || (x == 0.0 && y == 0.0)) return std::atan2(y, x);
  constexpr double half_pi = 0.5 * pi;
  const double ay = std::abs(y), ax = std::abs(x);
  double angle = ay <= ax ? atan_unit(ay / ax) : half_pi - atan_unit(ax / ay);
  if (std::signbit(x)) angle = pi - angle;
  return std::signbit(y) ? -angle : angle;
}

inline double acos(double x) {
  if (!(std::abs(x) <= 1.0)) return std::acos(x);
  return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

// sin(r) and cos(r) for |r| <= pi/4 (a little more after rounding): Taylor series in Horner form,
// the coefficients 1/n! rounded to double; the first term left out is below 1e-19.
inline double sin_reduced(double r) {
  constexpr double c[] = {-0.16666666666666666, 0.008333333333333333, -0.0001984126984126984,
                          2.7557319223985893e-06, -2.505210838544172e-08, 1.6059043836821613e-10,
                          -7.647163731819816e-13, 2.8114572543455206e-15, -8.22063524662433e-18};
  const double r2 = r * r;
  double sum = 0.0;
  for (int k = 8; k >= 0; --k) sum = c[k] + r2 * sum;
  return r + r * r2 * sum;
}

inline double cos_reduced(double r) {
  constexpr double c[] = {-0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-05,
                          -2.755731922398589e-07, 2.08767569878681e-09, -1.1470745597729725e-11,
                          4.779477332387385e-14, -1.5619206968586225e-16, 4.110317623312165e-19};
  const double r2 = r * r;
  double sum = 0.0;
  for (int k = 9; k >= 0; --k) sum = c[k] + r2 * sum;
  return 1.0 + r2 * sum;
}

// x = k pi/2 + r: k rounded from x 2/pi, r by Cody and Waite's subtraction of pi/2 in three parts,
// the first two of 33 bits so that k times them is exact for |k| < 2^20.
inline bool reduce(double x, long& k, double& r) {
  if (!(std::abs(x) <= 1e6)) return false;
  constexpr double two_over_pi = 0.6366197723675814, pio2_1 = 1.5707963267341256, pio2_2 = 6.077100506303966e-11,
                   pio2_3 = 2.0222662487959506e-21;
  const double q = std::nearbyint(x * two_over_pi);
  r = ((x - q * pio2_1) - q * pio2_2) - q * pio2_3;
  k = static_cast<long>(q);
  return true;
}

inline double sin(double x) {
  long k = 0;
  double r = 0.0;
  if (!reduce(x, k, r)) return std::sin(x);
  switch (k & 3) {
    case 0: return sin_reduced(r);
    case 1: return cos_reduced(r);
    case 2: return -sin_reduced(r);
    default: return -cos_reduced(r);
  }
}

inline double cos(double x) {
  long k = 0;
  double r = 0.0;
  if (!reduce(x, k, r)) return std::cos(x);
  switch (k & 3) {
    case 0: return cos_reduced(r);
    case 1: return -sin_reduced(r);
    case 2: return -cos_reduced(r);
    default: return sin_reduced(r);
  }
}

}  // namespace omnitraj::detail::portable
