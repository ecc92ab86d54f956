#pragma once

#include "reduced_nlp.hpp"

#include <omnitraj/plan/start.hpp>

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/problem.hpp>
#include <omnitraj/trajectory/trajectory.hpp>

#include <Eigen/Core>

#include <vector>

namespace omnitraj::detail {

/// How far from an obstacle's centre a starting path is sent past it, in radii: outside, with room
/// for the path's bend between such points.
inline constexpr double anchor_clearance = 1.2;

/// The closest approach of a path to an obstacle or a wall (an "item"), where its constraint is
/// least met: at tau, at distance [m] from the nearest point of the item then (an obstacle's centre,
/// a wall's nearest point), whose radius [m] (the obstacle's or the clearance, the robot's included)
/// the path must keep.
struct Closest {
  ConstraintKind kind;  // obstacle or wall
  int index;
  double tau, distance;
  Eigen::Vector2d point;  // the path's position at tau [m]
  Eigen::Vector2d centre;
  double radius;
  Eigen::Vector2d ends[2];  // a wall's ends (an obstacle's: its centre twice)

  /// Whether the path crosses a wall between its ends there: it must go around an end instead.
  bool crosses_between_ends() const;
  /// The point to steer the path through at tau so that the item lies on `side` of the motion
  /// (+1: left of `left`, the motion's left normal; -1: right): beside an obstacle, past a crossed
  /// wall's end on the other side.
  Eigen::Vector2d passing_point(const Eigen::Vector2d& left, int side) const;
};

/// The item's closest approach where the path is at p [m] at tau.
Closest approach(const Problem& problem, ConstraintKind kind, int index, double tau, const Eigen::Vector2d& p);

/// Every obstacle's, then every wall's closest approach along the path, exact.
std::vector<Closest> closest_approaches(const Trajectory& path, const Problem& problem);
/// The same from the path's certificate for the problem, where it is known already.
std::vector<Closest> closest_approaches(const Certificate& certificate, const Trajectory& path, const Problem& problem);

/// What the path of z enters, from the NLP's own evaluation (its slots' exact minima, constraints
/// proven slack skipped): the obstacles and walls crossed with the path's dp/dtau there, and the
/// violation, the sum over every constraint of its worst slot's (distance form; infinity where the
/// evaluation fails).
struct Crossings {
  std::vector<Closest> items;
  std::vector<Eigen::Vector2d> motion;
  double violation = 0.0;
};
Crossings crossings(ReducedNlp& nlp, const Eigen::VectorXd& z);

/// The problem with only the listed obstacles and walls (bounds and limits kept), in that order.
Problem with_items(const Problem& problem, const std::vector<Closest>& items);
/// The problem with only the obstacles flagged in `kept` (walls, bounds and limits kept).
Problem with_obstacles(const Problem& problem, const std::vector<char>& kept);

/// From this many obstacles and walls on, a field is clutter: the starting points include the
/// ways of roadmap_ways.
inline constexpr int clutter = 32;
inline bool is_clutter(const Problem& p) { return static_cast<int>(p.obstacles.size() + p.walls.size()) >= clutter; }

/// Starting points in the order a local solve tries them, least violating first. The default ones
/// (for a solve without a user's guess): the unconstrained optimum, that path pushed out of the
/// obstacles it crosses (if any), that path bent to each side of the motion (ReducedNlp::bend),
/// just far enough to clear every obstacle it crosses on that side, and in clutter, where none of
/// those is feasible, three ways through the field found on a grid (roadmap.hpp). They are made as
/// they are needed: the first one tried (the pushed path, or the unconstrained one where nothing is
/// crossed) comes first without the others wherever it is feasible, since a feasible start is the
/// least violating; the others are made and sorted when a second one is asked for.
class StartingPoints {
 public:
  /// A given list of points and their kinds, tried in its order.
  StartingPoints(std::vector<Eigen::VectorXd> points, std::vector<Start> kinds);
  /// The default starting points of the NLP, which must outlive this (evaluated in place).
  explicit StartingPoints(ReducedNlp& nlp);

  bool empty() const { return points_.empty(); }
  const Eigen::VectorXd& front() { return points_.front(); }
  const Eigen::VectorXd& operator[](std::size_t i);
  /// Where point i comes from.
  Start kind(std::size_t i);
  /// How many there are, all of them made.
  std::size_t size();

 private:
  void complete();

  ReducedNlp* nlp_ = nullptr;  // null: complete
  std::vector<Eigen::VectorXd> points_;
  std::vector<Start> kinds_;
  Eigen::VectorXd straight_;
  Crossings crossed_;
  double first_violation_ = 0.0;
  bool pushed_ = false;
};

/// The portfolio's further starting points (solve.hpp): the ways through space and time of
/// space_time_ways (Start::space_time), then the unconstrained optimum pushed out of the shapes it
/// enters with one of them, in turn, passed on its other side (Start::other_side: each obstacle's
/// other side, a crossed wall's other end), for the first max_other_sides of them along the path;
/// each kind least violating first.
StartingPoints further_starting_points(ReducedNlp& nlp);

inline constexpr int space_time_count = 4;
inline constexpr int max_other_sides = 8;

}  // namespace omnitraj::detail
