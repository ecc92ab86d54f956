#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/hint.hpp>
#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <vector>

namespace omnitraj::detail {

/// One violated_constraint hint per constraint the certificate shows violated, in physical units:
/// how deep an obstacle is entered, by how much the speed or acceleration exceeds its limit, and when.
std::vector<Hint> violation_hints(const Certificate& certificate);

/// Plain reasons why a solve failed, for failed results: the limit that stopped it, every violated
/// constraint, and what probe solves show would help (a higher degree, a longer tf with the
/// smallest one found), within Options::diagnosis_time (HintCode::diagnosis_time_limit where the
/// probes did not conclude in it). The proofs of infeasibility are checked before any solve (proofs.hpp).
std::vector<Hint> diagnose(const Problem& problem, const Options& options, const Result& result, Deadline deadline);

}  // namespace omnitraj::detail
