#pragma once

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <vector>

namespace omnitraj {

namespace detail {
struct MinimumWork;
}

/// certify() with every allocation made at construction, for a loop that certifies trajectories of
/// one problem again and again (a plan followed, checked against the world each tick, on a
/// microcontroller): the problem's constraint polynomials set up at its tf, each constraint's work
/// space (its parts' restrictions, an IntervalMinimizer per degree) and the certificate with every
/// constraint's name, made once; certify() then calls no allocator.
class Certifier {
 public:
  /// For trajectories of the problem's degree and duration tf; the problem must be valid (validate()),
  /// and a heading's plan given (Heading::plan: the heading judged), else InvalidInput.
  explicit Certifier(const Problem& problem);
  ~Certifier();
  Certifier(Certifier&&) noexcept;
  Certifier& operator=(Certifier&&) noexcept;

  /// The certificate of a single polynomial of the problem's degree and duration, equal to
  /// certify(problem, trajectory) to the last bit, without a heap call. Misuse (pieces, another
  /// degree or duration) is InvalidInput, or in the firmware profile recorded (take_misuse) with
  /// every margin NaN.
  const Certificate& certify(const Trajectory& trajectory);

 private:
  Problem problem_;
  std::vector<ConstraintSpec> specs_;
  std::vector<detail::MinimumWork> work_;
  Certificate certificate_;
};

}  // namespace omnitraj
