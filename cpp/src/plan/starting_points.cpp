#include "starting_points.hpp"

#include "roadmap.hpp"
#include "space_time.hpp"

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/constraint.hpp>
#include <omnitraj/trajectory/extrema.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace omnitraj::detail {
namespace {

// A pushing round is worth another where it left at most this part of the violation.
constexpr double push_progress = 0.9;

}  // namespace

Closest approach(const Problem& problem, ConstraintKind kind, int index, double tau, const Eigen::Vector2d& p) {
  const double t = tau * problem.tf;
  Closest c{kind, index, tau, 0.0, p, Eigen::Vector2d::Zero(), 0.0, {}};
  if (kind == ConstraintKind::obstacle) {
    const Obstacle& o = problem.obstacles[index];
    c.centre = c.ends[0] = c.ends[1] = o.centre(t);
    c.radius = o.radius_at(t) + problem.robot_radius;
  } else {
    const Wall& w = problem.walls[index];
    c.centre = w.nearest(p);
    c.ends[0] = Eigen::Vector2d(w.x1, w.y1);
    c.ends[1] = Eigen::Vector2d(w.x2, w.y2);
    c.radius = w.clearance + problem.robot_radius;
  }
  c.distance = (p - c.centre).norm();
  return c;
}

std::vector<Closest> closest_approaches(const Trajectory& path, const Problem& problem) {
  return closest_approaches(certify(problem, path), path, problem);
}

std::vector<Closest> closest_approaches(const Certificate& certificate, const Trajectory& path, const Problem& problem) {
  std::vector<Closest> out;
  for (const ConstraintMargin& c : certificate.constraints)
    if (c.kind == ConstraintKind::obstacle || c.kind == ConstraintKind::wall)
      out.push_back(approach(problem, c.kind, c.index, c.time / path.duration(), path.position(c.time)));
  return out;
}

Crossings crossings(ReducedNlp& nlp, const Eigen::VectorXd& z) {
  Crossings out;
  if (!nlp.evaluate(z, Skip::met)) {
    out.violation = std::numeric_limits<double>::infinity();
    return out;
  }
  const Problem& problem = nlp.problem();
  const int obstacles = static_cast<int>(problem.obstacles.size()), walls = static_cast<int>(problem.walls.size());
  for (int j = 0; j < nlp.num_constraints(); ++j) {
    const Extremum lowest = nlp.lowest(j);
    if (!(lowest.value < 0.0)) continue;
    out.violation -= lowest.value;
    // constraint_specs' order: the obstacles, then the walls, then bounds and limits.
    if (j < obstacles + walls) {
      const bool obstacle = j < obstacles;
      out.items.push_back(approach(problem, obstacle ? ConstraintKind::obstacle : ConstraintKind::wall,
                                   obstacle ? j : j - obstacles, lowest.tau, nlp.position(lowest.tau)));
      out.motion.push_back(nlp.position_tau(lowest.tau));
    }
  }
  return out;
}

bool Closest::crosses_between_ends() const {
  const Eigen::Vector2d d = ends[1] - ends[0];
  if (d.squaredNorm() == 0.0) return false;
  const double s = (centre - ends[0]).dot(d) / d.squaredNorm();
  return distance < radius && s > 0.0 && s < 1.0;
}

Eigen::Vector2d Closest::passing_point(const Eigen::Vector2d& left, int side) const {
  if (crosses_between_ends()) {
    // The end that lies on the other side of the motion than the wall is to: past it, outward.
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d outward = (ends[e] - ends[1 - e]).normalized();
      if (side * left.dot(ends[e] - centre) < 0.0) return ends[e] + anchor_clearance * radius * outward;
    }
  }
  return centre - side * anchor_clearance * radius * left;
}

Problem with_items(const Problem& problem, const std::vector<Closest>& items) {
  Problem sub = problem;
  sub.obstacles.clear();
  sub.walls.clear();
  for (const Closest& c : items) {
    if (c.kind == ConstraintKind::obstacle) sub.obstacles.push_back(problem.obstacles[c.index]);
    else sub.walls.push_back(problem.walls[c.index]);
  }
  return sub;
}

Problem with_obstacles(const Problem& problem, const std::vector<char>& kept) {
  Problem sub = problem;
  sub.obstacles.clear();
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (kept[i]) sub.obstacles.push_back(problem.obstacles[i]);
  return sub;
}

StartingPoints::StartingPoints(std::vector<Eigen::VectorXd> points, std::vector<Start> kinds)
    : points_(std::move(points)), kinds_(std::move(kinds)) {}

StartingPoints::StartingPoints(ReducedNlp& nlp) : nlp_(&nlp), straight_(nlp.unconstrained_optimum()), crossed_(crossings(nlp, straight_)) {
  // First: the unconstrained path pushed out of every obstacle it enters, each on the side it
  // already leans to. Anchors on the line from the centre through the closest point accumulate
  // over rounds, as pushing one obstacle's crossing may create another's, while a round removes a
  // fair part of the violation (a low degree cannot follow many anchors: more rounds only cost).
  std::vector<Anchor> anchors;
  Eigen::VectorXd pushed;
  double pushed_violation = std::numeric_limits<double>::infinity();
  for (Crossings current = crossed_; !current.items.empty() && anchors.size() < 4 * crossed_.items.size();) {
    for (std::size_t i = 0; i < current.items.size(); ++i) {
      const Closest& c = current.items[i];
      const Eigen::Vector2d& v = current.motion[i];
      const Eigen::Vector2d left = v.norm() > 0.0 ? Eigen::Vector2d(-v(1), v(0)).normalized() : Eigen::Vector2d::UnitY();
      if (c.crosses_between_ends()) {
        // Around the nearer end, which keeps the wall on the side its farther end lies.
        const bool first = (c.centre - c.ends[0]).norm() < (c.centre - c.ends[1]).norm();
        anchors.emplace_back(c.tau, c.passing_point(left, left.dot(c.ends[first ? 1 : 0] - c.centre) > 0.0 ? 1 : -1));
        continue;
      }
      Eigen::Vector2d direction = c.point - c.centre;
      if (direction.norm() < 1e-9 * c.radius) direction = left;
      anchors.emplace_back(c.tau, c.centre + anchor_clearance * c.radius * direction.normalized());
    }
    Eigen::VectorXd next = nlp.through_points(anchors);
    current = crossings(nlp, next);
    const bool fair = current.violation <= push_progress * pushed_violation;
    if (current.violation < pushed_violation) {
      pushed = std::move(next);
      pushed_violation = current.violation;
    }
    if (!fair) break;
  }
  pushed_ = pushed.size() > 0;
  points_.push_back(pushed_ ? pushed : straight_);
  kinds_.push_back(pushed_ ? Start::pushed : Start::unconstrained);
  first_violation_ = pushed_ ? pushed_violation : crossed_.violation;
  if (first_violation_ > 0.0) complete();
}

const Eigen::VectorXd& StartingPoints::operator[](std::size_t i) {
  if (i > 0) complete();
  return points_[i];
}

Start StartingPoints::kind(std::size_t i) {
  if (i > 0) complete();
  return kinds_[i];
}

std::size_t StartingPoints::size() {
  complete();
  return points_.size();
}

void StartingPoints::complete() {
  if (!nlp_) return;
  ReducedNlp& nlp = *nlp_;
  nlp_ = nullptr;
  const Problem& problem = nlp.problem();
  struct Candidate {
    double violation;
    Eigen::VectorXd point;
    Start kind;
  };
  std::vector<Candidate> candidates;
  candidates.push_back({first_violation_, points_.front(), kinds_.front()});
  if (pushed_) candidates.push_back({crossed_.violation, straight_, Start::unconstrained});

  // Then the unconstrained path bent to either side of the motion as a whole.
  const Eigen::Vector2d chord = problem.goal.head<2>() - problem.start.head<2>();
  const Eigen::Vector2d along = chord.norm() > 0.0 ? Eigen::Vector2d(chord.normalized()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d normal(-along(1), along(0));
  double height[2] = {0.0, 0.0};  // bump needed on the side of +normal and of -normal
  for (const Closest& c : crossed_.items) {
    // How far the item reaches to either side (a wall's ends, an obstacle's centre), from the path.
    const double reach_plus = std::max((c.ends[0] - c.point).dot(normal), (c.ends[1] - c.point).dot(normal));
    const double reach_minus = std::min((c.ends[0] - c.point).dot(normal), (c.ends[1] - c.point).dot(normal));
    // The bend at the closest approach is the bump's shape there times its height; at least a
    // tenth of it, so that obstacles near an end do not ask for an unbounded bend.
    const double shape = std::max(0.1, nlp.bump_shape(c.tau));
    height[0] = std::max(height[0], anchor_clearance * (reach_plus + c.radius) / shape);
    height[1] = std::max(height[1], anchor_clearance * (c.radius - reach_minus) / shape);
  }
  for (int side = 0; side < 2; ++side)
    if (height[side] > 0.0) {
      Eigen::VectorXd bent = nlp.bend(straight_, (side == 0 ? 1.0 : -1.0) * height[side] * normal);
      const double violation = crossings(nlp, bent).violation;
      candidates.push_back({violation, std::move(bent), Start::bent});
    }
  // In clutter, where pushing and bending a straight path seldom finds the passages (none of
  // those starts is feasible): the ways a grid search finds through the field.
  const bool feasible_start = std::any_of(candidates.begin(), candidates.end(), [](const auto& c) { return c.violation == 0.0; });
  if (is_clutter(problem) && !feasible_start)
    for (const std::vector<Eigen::Vector2d>& way : roadmap_ways(problem, 3)) {
      Eigen::VectorXd start = along_way(nlp, way);
      const double violation = crossings(nlp, start).violation;
      candidates.push_back({violation, std::move(start), Start::roadmap});
    }
  // Least violation first: an engine converges in a few iterations from a nearly feasible point,
  // but from deep inside an obstacle its linearized constraints conflict and it needs many.
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.violation < b.violation; });
  points_.clear();
  kinds_.clear();
  for (Candidate& c : candidates) {
    points_.push_back(std::move(c.point));
    kinds_.push_back(c.kind);
  }
}

}  // namespace omnitraj::detail

namespace omnitraj::detail {

StartingPoints further_starting_points(ReducedNlp& nlp) {
  std::vector<Eigen::VectorXd> points;
  std::vector<Start> kinds;
  for (const std::vector<Anchor>& way : space_time_ways(nlp.problem(), space_time_count)) {
    points.push_back(nlp.through_points(way));
    kinds.push_back(Start::space_time);
  }
  // Each item the unconstrained optimum enters, passed on the side it leans to (as the pushed
  // start's first round), but one of them on its other side.
  const Crossings crossed = crossings(nlp, nlp.unconstrained_optimum());
  std::vector<Anchor> anchors;
  std::vector<Anchor> flipped;
  for (std::size_t i = 0; i < crossed.items.size(); ++i) {
    const Closest& c = crossed.items[i];
    const Eigen::Vector2d& v = crossed.motion[i];
    const Eigen::Vector2d left = v.norm() > 0.0 ? Eigen::Vector2d(-v(1), v(0)).normalized() : Eigen::Vector2d::UnitY();
    // The side the item lies on (+1: left of the motion): a crossed wall's farther end's, an
    // obstacle's opposite the path's offset from its centre.
    const bool first = (c.centre - c.ends[0]).norm() < (c.centre - c.ends[1]).norm();
    const int side = c.crosses_between_ends() ? (left.dot(c.ends[first ? 1 : 0] - c.centre) > 0.0 ? 1 : -1)
                                              : (left.dot(c.point - c.centre) > 0.0 ? -1 : 1);
    anchors.emplace_back(c.tau, c.passing_point(left, side));
    flipped.emplace_back(c.tau, c.passing_point(left, -side));
  }
  std::vector<std::size_t> along(anchors.size());
  for (std::size_t i = 0; i < along.size(); ++i) along[i] = i;
  std::sort(along.begin(), along.end(), [&](std::size_t a, std::size_t b) { return anchors[a].first < anchors[b].first; });
  for (std::size_t k = 0; k < along.size() && static_cast<int>(k) < max_other_sides; ++k) {
    std::vector<Anchor> other = anchors;
    other[along[k]] = flipped[along[k]];
    points.push_back(nlp.through_points(other));
    kinds.push_back(Start::other_side);
  }
  // The ways through space and time first (of the further starts they certify most often), each
  // kind least violating first, as the default starting points.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < points.size(); ++i) order.emplace_back(crossings(nlp, points[i]).violation, i);
  std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return std::pair(kinds[a.second] != Start::space_time, a.first) < std::pair(kinds[b.second] != Start::space_time, b.first);
  });
  std::vector<Eigen::VectorXd> sorted;
  std::vector<Start> sorted_kinds;
  for (const auto& [violation, i] : order) {
    sorted.push_back(std::move(points[i]));
    sorted_kinds.push_back(kinds[i]);
  }
  return StartingPoints(std::move(sorted), std::move(sorted_kinds));
}

}  // namespace omnitraj::detail
