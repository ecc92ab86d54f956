#pragma once

#include "local_solve.hpp"
#include "reduced_nlp.hpp"

#include <omnitraj/plan/options.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <optional>
#include <vector>

namespace omnitraj::detail {

/// A route for a problem of pieces (Problem::segments other than 1), from the exact shortest way
/// round the static shapes (shortest_path.hpp), kept a margin off them where the way allows, timed
/// by the speed the robot can keep along it (vmax, and on its arcs what a part of amax allows
/// sideways, reached and left at a part of amax, then slowed uniformly to take tf): the pieces'
/// durations (Problem::segments at equal times, or where automatic one piece per element of the
/// way, its straight segments and its arcs), the items near each piece's stretch of the way, and
/// points of the way at times (anchors) for a first trajectory.
struct Route {
  std::vector<double> durations;
  std::vector<Items> near;
  std::vector<Anchor> anchors;
};

/// The route, or none where no way leads round the static shapes (which the proofs report); its
/// items near each piece those within `reach` times a piece's length of the piece's stretch.
std::optional<Route> plan_route(const Problem& problem, double reach = 1.0);

/// The local solve of a problem of pieces: the route's NLP from the cheapest trajectory of its
/// pieces through the anchors (or the caller's guess, fitted to the pieces); after each solve the
/// certificate of the whole (every item, every piece) adds to a piece the items it comes near or
/// violates, and the solve resumes from where it ended; then the durations are refined while the
/// cost falls (time moves to the pieces whose cost its lack raises: an acceleration's cost falls as
/// T^-3, a speed's as T^-1, a position's rises as T), each step certified.
LocalSolve solve_route(const Problem& problem, const Options& options, const Trajectory* guess, Deadline deadline);

}  // namespace omnitraj::detail
