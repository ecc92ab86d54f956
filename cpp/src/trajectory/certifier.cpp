#include <omnitraj/trajectory/certifier.hpp>

#include "certify_knowing.hpp"
#include "minimum_work.hpp"

#include <omnitraj/trajectory/invalid_input.hpp>

#include <limits>

namespace omnitraj {

Certifier::Certifier(const Problem& problem) : problem_(problem), specs_(constraint_specs(problem)) {
  // certify() takes a heading's constraints from the trajectory's heading; set up once, they are the plan's.
  if (problem.heading && !problem.heading->plan)
    detail::reject("problem.heading.plan", "a Certifier needs the heading's plan: its constraints are set up from it once");
  for (const ConstraintSpec& spec : specs_) {
    work_.emplace_back(spec, problem.degree);
    certificate_.constraints.push_back({spec.name(), spec.kind, spec.index, 0.0, spec.scale, 0.0});
  }
}

Certifier::~Certifier() = default;
Certifier::Certifier(Certifier&&) noexcept = default;
Certifier& Certifier::operator=(Certifier&&) noexcept = default;

const Certificate& Certifier::certify(const Trajectory& trajectory) {
  // The set-up is of the problem's degree and tf: what certify() would judge another one on differs.
  if (trajectory.piece_count() != 1 || trajectory.degree() != problem_.degree || trajectory.duration() != problem_.tf) {
    detail::reject("trajectory", "must be a single polynomial of the Certifier's degree and duration");
    for (ConstraintMargin& c : certificate_.constraints) c.margin = std::numeric_limits<double>::quiet_NaN();
    return certificate_;
  }
  certificate_.boundary_error = detail::boundary_error(problem_, trajectory);
  for (std::size_t j = 0; j < specs_.size(); ++j) {
    const Extremum worst = detail::constraint_minimum(specs_[j], trajectory, work_[j]);
    ConstraintMargin& c = certificate_.constraints[j];
    c.margin = worst.value;
    c.time = 0.0 + worst.tau * trajectory.duration();  // as certify() places it in the first piece
  }
  return certificate_;
}

}  // namespace omnitraj
