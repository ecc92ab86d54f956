// The planning layer's own hypot, atan2, acos, sin and cos (cpp/src/plan/portable_math.hpp): near
// the C library's (which is within an ulp of the exact value) over wide ranges of arguments, and
// exact where C fixes the result.
#include "check.hpp"
#include "plan/portable_math.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace p = omnitraj::detail::portable;

namespace {

// |a - b| in units of the last place of b: the C library's result.
double ulps(double a, double b) {
  const double ulp = std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / ulp;
}

void near(const char* name, double ours, double theirs, double x) {
  CHECK_MESSAGE(ulps(ours, theirs) <= 4.0, std::string(name) + "(" + std::to_string(x) + "): " +
                                               std::to_string(ulps(ours, theirs)) + " ulps from the C library's");
}

}  // namespace

int main() {
  std::mt19937_64 random(20);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double a = unit(random) * std::pow(10.0, 6.0 * unit(random));
    const double b = unit(random) * std::pow(10.0, 6.0 * unit(random));
    const double angle = 40.0 * unit(random), c = unit(random);
    near("hypot", p::hypot(a, b), std::hypot(a, b), a);
    near("atan2", p::atan2(a, b), std::atan2(a, b), a);
    near("acos", p::acos(c), std::acos(c), c);
    // sin and cos relative to their size where it is not small: near their zeros the reduction's
    // own rounding of k pi/2 is the measure, an absolute one.
    CHECK(std::abs(p::sin(angle) - std::sin(angle)) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(0.5, std::abs(std::sin(angle))));
    CHECK(std::abs(p::cos(angle) - std::cos(angle)) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(0.5, std::abs(std::cos(angle))));
  }
  const double pi = 3.141592653589793, inf = std::numeric_limits<double>::infinity();
  CHECK(p::hypot(3.0, 4.0) == 5.0);
  CHECK(p::hypot(0.0, -0.0) == 0.0);
  CHECK(p::hypot(1e300, 1e300) == std::hypot(1e300, 1e300));  // scaled: no overflow
  CHECK(p::hypot(3e-310, 4e-310) > 0.0);                       // nor underflow
  CHECK(p::hypot(inf, std::nan("")) == inf);
  CHECK(p::atan2(0.0, -1.0) == pi && p::atan2(-0.0, -1.0) == -pi);
  CHECK(p::atan2(1.0, 0.0) == pi / 2 && p::atan2(-1.0, 0.0) == -pi / 2);
  CHECK(p::atan2(0.0, 0.0) == 0.0 && p::atan2(0.0, -0.0) == pi);
  near("atan2", p::atan2(1.0, 1.0), pi / 4, 1.0);
  near("atan2", p::atan2(-1.0, -1.0), -3 * pi / 4, -1.0);
  CHECK(std::isnan(p::atan2(std::nan(""), 1.0)) && p::atan2(1.0, inf) == 0.0);
  CHECK(p::acos(1.0) == 0.0 && p::acos(-1.0) == pi && p::acos(0.0) == pi / 2);
  CHECK(std::isnan(p::acos(1.5)));
  CHECK(p::sin(0.0) == 0.0 && p::cos(0.0) == 1.0);
  CHECK(p::sin(pi / 2) == 1.0 && p::cos(pi) == -1.0 && p::sin(-pi / 2) == -1.0);
  CHECK(p::sin(1e7) == std::sin(1e7) && std::isnan(p::cos(inf)));  // beyond the reduction: the C library's
  return check::report();
}
