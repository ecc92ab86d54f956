#pragma once

#include <omnitraj/plan/hint.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <vector>

namespace omnitraj::detail {

/// Facts of the problem's data that no trajectory of any degree can satisfy at its tf, each a
/// Hint whose code is a proof (is_proof): a boundary speed above vmax or a given boundary
/// acceleration above amax; the start or goal inside an obstacle or a wall's clearance (at t = 0
/// and tf, with the robot's radius) or outside the bounds;
/// the distance beyond vmax tf; the shortest way round the static shapes beyond vmax tf, or none
/// at all (shortest_path.hpp); a rest-to-rest move beyond what amax allows in tf; and, along each
/// of a set of directions, the start state that cannot reach the goal's in tf with |v| <= vmax and
/// |a| <= amax. Empty where none holds. Runs before any solve: microseconds among a few shapes, a
/// few milliseconds among hundreds.
std::vector<Hint> infeasibility_proofs(const Problem& problem);

/// The largest displacement [m] of a motion along a line in time T [s] from velocity u0 to u1
/// [m/s] with |velocity| <= V and |acceleration| <= A (either may be infinite): the integral of
/// min(V, u0 + A t, u1 + A (T - t)), the pointwise largest velocity profile that can still turn to
/// u1 at T, itself feasible. -infinity if |u1 - u0| > A T: no motion connects them.
double largest_displacement(double u0, double u1, double T, double V, double A);

}  // namespace omnitraj::detail
