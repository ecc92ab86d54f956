// The parts of the module omnitraj._core, one per bound concept; core.cpp calls them in order.
#pragma once

#include <nanobind/nanobind.h>

namespace omnitraj::python {

void bind_problem(nanobind::module_& m);    // Obstacle, Problem
void bind_options(nanobind::module_& m);    // Engine, LinearSolver, Search, Options
void bind_results(nanobind::module_& m);    // Trajectory, the certificate, hints, Result
void bind_functions(nanobind::module_& m);  // solve, solve_many, minimum_time, certify, ...
void bind_planner(nanobind::module_& m);    // Planner

}  // namespace omnitraj::python
