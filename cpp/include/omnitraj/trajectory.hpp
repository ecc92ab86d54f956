#pragma once

/// omnitraj's light layer: polynomials, exact extrema, trajectories, problems and certificates.
/// Eigen only (target omnitraj::trajectory): what firmware links to follow and check a plan.

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/certifier.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/cost.hpp>
#include <omnitraj/trajectory/extrema.hpp>
#include <omnitraj/trajectory/heading.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/paper.hpp>
#include <omnitraj/trajectory/polynomial.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>
#include <omnitraj/version.hpp>
