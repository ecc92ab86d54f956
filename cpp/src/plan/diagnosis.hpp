#pragma once

#include "local_solve.hpp"

#include <omnitraj/plan/hint.hpp>
#include <omnitraj/plan/options.hpp>
#include <omnitraj/plan/result.hpp>
#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <string>
#include <vector>

namespace omnitraj::detail {

/// One violated_constraint hint per constraint the certificate shows violated, in physical units:
/// how deep an obstacle is entered, by how much the speed or acceleration exceeds its limit, and when.
std::vector<Hint> violation_hints(const Certificate& certificate);

/// What a failed result's own outcome shows: the limit that stopped it (the engine that ran named;
/// for the time limit, `left`: what it left undone, where known) and every violated constraint.
std::vector<Hint> outcome_hints(const Options& options, const Result& result, const std::string& left = "");

/// What probe solves show would help a failed problem: a higher degree, a longer tf with the
/// smallest one found, within Options::diagnosis_time (HintCode::diagnosis_time_limit where the
/// probes did not conclude in it). The proofs of infeasibility are checked before any solve (proofs.hpp).
std::vector<Hint> probe_hints(const Problem& problem, const Options& options, Deadline deadline);

/// Plain reasons why a route's solve failed: outcome_hints, then, where the time limit did not stop
/// it and Options::diagnosis_time is left before the deadline, probe_hints ending by half of what
/// is left (each probe is a route whose set-up and certificate outlast a short budget: the rest is
/// their room); HintCode::no_plain_reason where neither shows anything.
std::vector<Hint> diagnose(const Problem& problem, const Options& options, const Result& result, Deadline deadline);

/// hints, or where it is empty the one HintCode::no_plain_reason hint for a result.
std::vector<Hint> or_no_plain_reason(std::vector<Hint> hints, const Result& result);

}  // namespace omnitraj::detail
