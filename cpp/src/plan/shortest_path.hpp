#pragma once

#include <omnitraj/plan/hint.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace omnitraj::detail {

/// Where the shortest path wraps around a circle: a static obstacle or a wall's end, grown by the
/// robot's radius.
struct PathArc {
  Eigen::Vector2d centre;  ///< [m]
  double radius = 0.0;     ///< [m]: the grown radius less 2/3 of ShortestPath::slack (the search's circle)
  double from = 0.0;       ///< the angle [rad] about the centre where the path meets the circle
  double sweep = 0.0;      ///< the signed angle [rad] it turns through, > 0 counterclockwise; 0 where it only touches
  int side = 1;            ///< +1: the circle lies on the left of the motion (passed counterclockwise), -1: on the right
  ConstraintKind kind = ConstraintKind::obstacle;  ///< the shape: obstacle or wall (one of its ends)
  int index = -1;          ///< the obstacle's or the wall's index in the problem
};

/// The shortest path of the robot's centre from the start to the goal position among the static
/// shapes: straight segments tangent to circles and arcs along them.
struct ShortestPath {
  /// False where no path exists (the start or goal enclosed, or inside a shape).
  bool found = false;
  /// The path's length [m], a lower bound on the length of every collision-free path; infinity if none.
  double length = std::numeric_limits<double>::infinity();
  /// The segments' ends: the start, each arc's entry and exit point, the goal. Segment k runs from
  /// points[2k] to points[2k + 1], arc k from points[2k + 1] to points[2k + 2].
  std::vector<Eigen::Vector2d> points;
  std::vector<PathArc> arcs;
  /// How far [m] the path may enter a shape or leave the bounds: 3e-9 of the field's largest
  /// coordinate. The search's collision tests take every shape shrunk by this much (the bounds
  /// widened), its circles by 2/3 of it, so that rounding can only make the path shorter.
  double slack = 0.0;
  /// The size of the graph built, as far as the search reached: nodes (start, goal, tangent
  /// points) and edges (segments, arcs).
  int graph_nodes = 0, graph_edges = 0;

  /// The path as points with the arcs flattened to chords that stray at most max_chord_error [m]
  /// from them (inward), the start first; InvalidInput unless max_chord_error > 0.
  std::vector<Eigen::Vector2d> polyline(double max_chord_error) const;
};

/// The exact shortest path among the problem's static shapes, each grown by the robot's radius:
/// circles of the obstacles that do not move (a growing one at its radius at t = 0), walls as
/// capsules of radius clearance + robot_radius, the bounds shrunk by robot_radius. Obstacles that
/// move are left out, so the length stays a lower bound on any feasible trajectory's path. A*
/// runs over the tangent (visibility) graph, built as it reaches each circle: the start, the goal
/// and the tangent points of the circles (obstacles and walls' ends), joined by collision-free
/// tangent segments and by arcs where they stay free. The problem must be valid (validate).
ShortestPath shortest_path(const Problem& problem);

/// A proof that no trajectory reaches the goal in tf, from the shortest path: no path at all
/// (HintCode::no_path) or one longer than vmax * tf (HintCode::shortest_path_exceeds_vmax_tf,
/// value: the least tf = length / vmax [s]). None where neither holds.
std::optional<Hint> shortest_path_proof(const Problem& problem);

}  // namespace omnitraj::detail
