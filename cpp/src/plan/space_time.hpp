#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/trajectory/problem.hpp>

#include <vector>

namespace omnitraj::detail {

/// Ways through space and time, found before the NLP: the cheapest walks on a grid of the plane
/// from the start at t = 0 to the goal at tf (anywhere, with a free goal position) in equal time steps, each step at most vmax long,
/// every cell they stand on clear of every shape at that time (moving obstacles where they are
/// then, grown by how far they move in half a step). A walk's cost is its kinetic
/// energy (the sum of its squared steps, in metres: the chord's length for an even straight walk)
/// plus a weight near the shapes, so that it keeps to the middle of its passages. The first is the
/// cheapest; each next one costs more within the space-time tubes of those before it, so it passes
/// some shape another way: on its other side, or before a moving one instead of after it. Each is
/// a list of timed points (tau in (0, 1), position [m]) for ReducedNlp::through_points; fewer than
/// `count`, or none, where the grid finds no more.
std::vector<std::vector<Anchor>> space_time_ways(const Problem& problem, int count);

}  // namespace omnitraj::detail
