#include <omnitraj/trajectory/invalid_input.hpp>

#include <algorithm>
#include <cstring>

namespace omnitraj {
namespace {

#if !OMNITRAJ_EXCEPTIONS
Misuse recorded;

void copy(char* to, std::size_t size, const std::string& from) {
  const std::size_t n = std::min(size - 1, from.size());
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}
#endif

}  // namespace

#if !OMNITRAJ_EXCEPTIONS
Misuse take_misuse() {
  const Misuse taken = recorded;
  recorded = Misuse{};
  return taken;
}
#endif

namespace detail {

void reject(const std::string& field, const std::string& reason) {
#if OMNITRAJ_EXCEPTIONS
  throw InvalidInput(field, reason);
#else
  if (recorded) return;  // the first misuse is the one to report: the others may follow from it
  copy(recorded.field, sizeof recorded.field, field.empty() ? std::string("?") : field);
  copy(recorded.reason, sizeof recorded.reason, reason);
#endif
}

bool rejected() {
#if OMNITRAJ_EXCEPTIONS
  return false;
#else
  return static_cast<bool>(recorded);
#endif
}

}  // namespace detail
}  // namespace omnitraj
