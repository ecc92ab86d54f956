#pragma once

/// omnitraj: optimal, collision-free polynomial trajectories for omni-directional robots.
/// Three layers: trajectories and certificates (<omnitraj/trajectory.hpp>, omnitraj::trajectory),
/// planning with the own SQP engine (<omnitraj/plan.hpp>, omnitraj::plan) and the Ipopt engine
/// (target omnitraj::omnitraj), which this header registers.

#include <omnitraj/ipopt.hpp>
#include <omnitraj/plan.hpp>
