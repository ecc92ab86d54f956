#pragma once

/// omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots.

#include <omnitraj/certificate.hpp>
#include <omnitraj/chebyshev.hpp>
#include <omnitraj/constraint.hpp>
#include <omnitraj/cost.hpp>
#include <omnitraj/extrema.hpp>
#include <omnitraj/invalid_input.hpp>
#include <omnitraj/options.hpp>
#include <omnitraj/paper.hpp>
#include <omnitraj/polynomial.hpp>
#include <omnitraj/problem.hpp>
#include <omnitraj/result.hpp>
#include <omnitraj/solver.hpp>
#include <omnitraj/status.hpp>
#include <omnitraj/trajectory.hpp>
#include <omnitraj/version.hpp>
