#include "plan/shortest_path.hpp"

#include "plan/portable_math.hpp"

#include "trajectory/format.hpp"

#include <omnitraj/trajectory/invalid_input.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <tuple>
#include <utility>

namespace omnitraj::detail {
namespace {

using Eigen::Vector2d;

using portable::pi;
constexpr double two_pi = 2.0 * pi;
constexpr double infinity = std::numeric_limits<double>::infinity();
// Rounding errors of tangent points, angles and distances are absolute, some 1e-16 of the scene's
// size S (its largest coordinate), whatever a shape's radius. With tau = 1e-9 S, the search's
// circles are the shapes shrunk by 2 tau and its collision tests take the shapes shrunk by 3 tau:
// a segment tangent to one circle then grazes it tau (millions of rounding errors) outside, so it
// never counts as entering it, and every path that stays out of the shapes shrunk by 2 tau passes
// the tests. The shortest of those is in the graph, so the length found is at most the shortest
// path's among the true shapes: rounding can only make it shorter.
constexpr double relaxation = 1e-9;

// The angle in [0, 2 pi), for angles in [-2 pi, 4 pi) (sums and differences of two in [-pi, 2 pi)).
double wrap(double angle) { return angle < 0.0 ? angle + two_pi : angle >= two_pi ? angle - two_pi : angle; }

double cross(const Vector2d& a, const Vector2d& b) { return a(0) * b(1) - a(1) * b(0); }

double point_segment_squared(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + s * d - p).squaredNorm();
}

// The squared distance between segments pq and ab: 0 where they cross, else the least of each
// end's distance to the other segment (a's to pq alone where ab is a point: the same number).
double segment_segment_squared(const Vector2d& p, const Vector2d& q, const Vector2d& a, const Vector2d& b) {
  if (a == b) return point_segment_squared(a, p, q);
  const double o1 = cross(q - p, a - p), o2 = cross(q - p, b - p), o3 = cross(b - a, p - a), o4 = cross(b - a, q - a);
  if (((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0)) && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))) return 0.0;
  return std::min({point_segment_squared(a, p, q), point_segment_squared(b, p, q), point_segment_squared(p, a, b),
                   point_segment_squared(q, a, b)});
}

struct Box {
  Eigen::Array2d lo, hi;
  bool overlaps(const Box& o) const { return (lo <= o.hi).all() && (o.lo <= hi).all(); }
  bool contains(const Vector2d& x) const { return (x.array() >= lo).all() && (x.array() <= hi).all(); }
};

Box box_of(const Vector2d& a, const Vector2d& b, double r) {
  return {a.array().min(b.array()) - r, a.array().max(b.array()) + r};
}

// A shape at its test size: the points within `radius` of the segment ab (a disc where a = b).
struct Shape {
  Vector2d a, b;
  double radius;
  Box box;
};

// A circle of the graph (an obstacle or a wall's end at its search size): its tangent points are
// the nodes, `free` its arcs outside every shape and inside the bounds as angle intervals
// [lo, hi], lo in [0, 2 pi), hi - lo <= 2 pi.
struct Circle {
  Vector2d centre;
  double radius;
  ConstraintKind kind;
  int index;
  std::vector<int> near;  // the shapes whose boxes overlap the circle's
  std::vector<std::pair<double, double>> free;
  std::vector<std::pair<Vector2d, Vector2d>> ends;  // each free interval's ends, unit vectors
  bool full = false;  // free all round
  bool expanded = false;  // its tangents and arcs are in the graph
  std::vector<std::pair<double, int>> nodes;  // (angle, node)

  // The free interval holding the angle, -1 if none.
  int interval(double angle) const {
    if (full) return 0;
    for (std::size_t k = 0; k < free.size(); ++k)
      if (wrap(angle - free[k].first) <= free[k].second - free[k].first) return static_cast<int>(k);
    return -1;
  }
  // Whether the unit vector n points into a free interval: as interval(), without an angle.
  bool holds(const Vector2d& n) const {
    if (full) return true;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const auto& [from, to] = ends[k];
      const bool in = free[k].second - free[k].first <= pi ? cross(from, n) >= 0.0 && cross(n, to) >= 0.0
                                                            : !(cross(to, n) > 0.0 && cross(n, from) > 0.0);
      if (in) return true;
    }
    return false;
  }
};

// A uniform grid over the shapes' boxes, each cell listing the shapes whose boxes overlap it: a
// segment meets only the shapes of the cells it passes.
struct Buckets {
  Eigen::Array2d origin = Eigen::Array2d::Zero();
  double h = 1.0;
  int nx = 0, ny = 0;
  std::vector<int> first, items;  // cell k's shapes: items[first[k] .. first[k + 1])

  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - origin(0)) / h)), 0, nx - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - origin(1)) / h)), 0, ny - 1); }
};

Buckets buckets_of(const std::vector<Shape>& shapes) {
  Buckets b;
  if (shapes.empty()) return b;
  Box extent = shapes[0].box;
  for (const Shape& s : shapes) extent = {extent.lo.min(s.box.lo), extent.hi.max(s.box.hi)};
  // About two cells per shape, at most 256 a side.
  const Eigen::Array2d size = (extent.hi - extent.lo).max(1e-300);
  b.h = std::max({std::sqrt(size.prod() / (2.0 * shapes.size())), size.maxCoeff() / 256.0, 1e-300});
  b.origin = extent.lo;
  b.nx = std::min(256, static_cast<int>(std::ceil(size(0) / b.h)) + 1);
  b.ny = std::min(256, static_cast<int>(std::ceil(size(1) / b.h)) + 1);
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(b.nx) * b.ny);
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (int y = b.row(shapes[i].box.lo(1)); y <= b.row(shapes[i].box.hi(1)); ++y)
      for (int x = b.column(shapes[i].box.lo(0)); x <= b.column(shapes[i].box.hi(0)); ++x) cells[y * b.nx + x].push_back(static_cast<int>(i));
  b.first.assign(cells.size() + 1, 0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    b.first[k + 1] = b.first[k] + static_cast<int>(cells[k].size());
    b.items.insert(b.items.end(), cells[k].begin(), cells[k].end());
  }
  return b;
}

struct Edge {
  int from, to;
  double length;
  int circle;    // -1: a segment; else an arc along this circle
  double sweep;  // an arc's signed angle [rad]
};

class Search {
 public:
  explicit Search(const Problem& p);
  ShortestPath run();

 private:
  bool point_free(const Vector2d& x, const std::vector<int>& shapes) const;
  bool segment_free(const Vector2d& p, const Vector2d& q);
  void find_free_arcs(Circle& c) const;
  void add_tangents(int i, int j);
  int add_node(const Vector2d& x, int circle, double angle);
  void add_arcs(int circle);
  bool on_free_arc(int k, const Vector2d& n) const;
  void add_edge(const Edge& e);
  void expand(int k);
  std::vector<std::pair<int, int>> search(double& length);

  Vector2d start_, goal_;
  double tau_ = 0.0;
  Box bounds_;  // at its test size: shrunk by the robot's radius, widened by 3 tau
  std::vector<Shape> shapes_;
  Buckets buckets_;
  std::vector<int> tested_;  // the last segment_free call that tested each shape
  int calls_ = 0;
  std::vector<Circle> circles_;
  std::vector<Vector2d> position_;  // of each node: 0 the start, 1 the goal, then tangent points
  std::vector<int> circle_of_;      // each node's circle, -1 for the start and the goal
  std::vector<std::vector<int>> incident_;  // each node's edges
  std::vector<double> cost_;        // the least cost found to each node
  std::vector<int> via_;            // the edge it came by
  std::vector<Edge> edges_;
};

Search::Search(const Problem& p) : start_(p.start.head<2>()), goal_(p.goal.head<2>()) {
  const double r0 = p.robot_radius;
  // The scene's size; the bounds take part only in comparisons, which do not round.
  double size = std::max(start_.cwiseAbs().maxCoeff(), goal_.cwiseAbs().maxCoeff());
  for (const Obstacle& o : p.obstacles)
    if (!o.path && o.vx == 0.0 && o.vy == 0.0) size = std::max(size, std::max(std::abs(o.x), std::abs(o.y)) + o.radius + r0);
  for (const Wall& w : p.walls)
    size = std::max(size, std::max({std::abs(w.x1), std::abs(w.y1), std::abs(w.x2), std::abs(w.y2)}) + w.clearance + r0);
  tau_ = relaxation * size;

  const auto add = [&](const Vector2d& a, const Vector2d& b, double radius, ConstraintKind kind, int index) {
    if (radius - 3.0 * tau_ <= 0.0) return;  // too small to keep: leaving a shape out keeps a lower bound
    shapes_.push_back({a, b, radius - 3.0 * tau_, box_of(a, b, radius - 3.0 * tau_)});
    circles_.push_back({a, radius - 2.0 * tau_, kind, index, {}, {}, {}, false, false, {}});
    if (b != a) circles_.push_back({b, radius - 2.0 * tau_, kind, index, {}, {}, {}, false, false, {}});
  };
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Obstacle& o = p.obstacles[i];
    if (!o.path && o.vx == 0.0 && o.vy == 0.0)  // a growing one at its radius at t = 0
      add(Vector2d(o.x, o.y), Vector2d(o.x, o.y), o.radius + r0, ConstraintKind::obstacle, static_cast<int>(i));
  }
  for (std::size_t i = 0; i < p.walls.size(); ++i) {
    const Wall& w = p.walls[i];
    add(Vector2d(w.x1, w.y1), Vector2d(w.x2, w.y2), w.clearance + r0, ConstraintKind::wall, static_cast<int>(i));
  }
  buckets_ = buckets_of(shapes_);
  tested_.assign(shapes_.size(), -1);

  // Walls meet at corners: the end circles they share count once.
  std::vector<Circle> distinct;
  for (Circle& c : circles_)
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Circle& d) { return d.centre == c.centre && d.radius == c.radius; }))
      distinct.push_back(std::move(c));
  circles_ = std::move(distinct);

  bounds_ = {Eigen::Array2d::Constant(-infinity), Eigen::Array2d::Constant(infinity)};
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    bounds_ = {Eigen::Array2d(b(0), b(1)) + r0 - 3.0 * tau_, Eigen::Array2d(b(2), b(3)) - r0 + 3.0 * tau_};
  }
  for (Circle& c : circles_) find_free_arcs(c);
}

bool Search::point_free(const Vector2d& x, const std::vector<int>& shapes) const {
  if (!bounds_.contains(x)) return false;
  for (int i : shapes) {
    const Shape& s = shapes_[i];
    if (s.box.contains(x) && point_segment_squared(x, s.a, s.b) < s.radius * s.radius) return false;
  }
  return true;
}

// The shapes of the cells the segment passes, column by column from p's, each tested once.
bool Search::segment_free(const Vector2d& p, const Vector2d& q) {
  if (!bounds_.contains(p) || !bounds_.contains(q)) return false;  // the bounds are convex
  if (shapes_.empty()) return true;
  ++calls_;
  const Buckets& b = buckets_;
  const double margin = 1e-6 * b.h;  // rounding in the segment's heights at the columns' sides
  const double x_lo = std::min(p(0), q(0)), x_hi = std::max(p(0), q(0));
  const int last = b.column(q(0)), step = last >= b.column(p(0)) ? 1 : -1;
  for (int x = b.column(p(0));; x += step) {
    // The segment's heights where it enters and leaves the column.
    const double a = std::max(x_lo, b.origin(0) + x * b.h), c = std::min(x_hi, b.origin(0) + (x + 1) * b.h);
    double y_lo = std::min(p(1), q(1)), y_hi = std::max(p(1), q(1));
    if (p(0) != q(0)) {
      const double ya = p(1) + (a - p(0)) / (q(0) - p(0)) * (q(1) - p(1)), yc = p(1) + (c - p(0)) / (q(0) - p(0)) * (q(1) - p(1));
      y_lo = std::max(y_lo, std::min(ya, yc)), y_hi = std::min(y_hi, std::max(ya, yc));
    }
    const int low = b.row(y_lo - margin), high = b.row(y_hi + margin);
    for (int m = 0; m <= high - low; ++m) {
      const int y = q(1) >= p(1) ? low + m : high - m;
      for (int k = b.first[y * b.nx + x]; k < b.first[y * b.nx + x + 1]; ++k) {
        const int i = b.items[k];
        if (tested_[i] == calls_) continue;
        tested_[i] = calls_;
        const Shape& s = shapes_[i];
        if (segment_segment_squared(p, q, s.a, s.b) < s.radius * s.radius) return false;
      }
    }
    if (x == last) break;
  }
  return true;
}

// The circle's free arcs: it is cut where it crosses a shape's boundary (a disc's circle, a
// capsule's end circles and side lines) or the bounds' sides; each piece between cuts is free or
// not as its midpoint is.
void Search::find_free_arcs(Circle& c) const {
  const Box reach = box_of(c.centre, c.centre, c.radius);
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (shapes_[i].box.overlaps(reach)) c.near.push_back(static_cast<int>(i));
  std::vector<double> cuts;
  const auto circle_cuts = [&](const Vector2d& centre, double radius) {
    const Vector2d v = centre - c.centre;
    const double d = v.norm();
    if (d >= c.radius + radius || d <= std::abs(c.radius - radius)) return;
    const double phi = portable::atan2(v(1), v(0));
    const double alpha = portable::acos(std::clamp((c.radius * c.radius + d * d - radius * radius) / (2.0 * c.radius * d), -1.0, 1.0));
    cuts.push_back(wrap(phi - alpha));
    cuts.push_back(wrap(phi + alpha));
  };
  const auto line_cuts = [&](const Vector2d& normal, double offset) {  // the line normal . x = offset
    const double cosine = (offset - normal.dot(c.centre)) / c.radius;
    if (!(std::abs(cosine) < 1.0)) return;
    const double psi = portable::atan2(normal(1), normal(0)), alpha = portable::acos(cosine);
    cuts.push_back(wrap(psi - alpha));
    cuts.push_back(wrap(psi + alpha));
  };
  for (int i : c.near) {
    const Shape& s = shapes_[i];
    circle_cuts(s.a, s.radius);
    if (s.a == s.b) continue;
    circle_cuts(s.b, s.radius);
    const Vector2d normal = Vector2d(s.a(1) - s.b(1), s.b(0) - s.a(0)).normalized();
    line_cuts(normal, normal.dot(s.a) + s.radius);
    line_cuts(normal, normal.dot(s.a) - s.radius);
  }
  for (int axis = 0; axis < 2; ++axis) {
    line_cuts(Vector2d::Unit(axis), bounds_.lo(axis));
    line_cuts(Vector2d::Unit(axis), bounds_.hi(axis));
  }
  const auto at = [&](double angle) { return Vector2d(c.centre + c.radius * Vector2d(portable::cos(angle), portable::sin(angle))); };
  if (cuts.empty()) {
    c.full = point_free(at(0.0), c.near);
    if (c.full) c.free = {{0.0, two_pi}};
    return;
  }
  std::sort(cuts.begin(), cuts.end());
  c.full = true;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const double lo = cuts[k], hi = k + 1 < cuts.size() ? cuts[k + 1] : cuts[0] + two_pi;
    if (!point_free(at(0.5 * (lo + hi)), c.near)) {
      c.full = false;
      continue;
    }
    if (!c.free.empty() && c.free.back().second == lo) c.free.back().second = hi;
    else c.free.emplace_back(lo, hi);
  }
  // The piece that ends at the first cut joins the one that starts there.
  if (c.free.size() > 1 && c.free.front().first == cuts[0] && c.free.back().second == cuts[0] + two_pi) {
    c.free.front() = {c.free.back().first, c.free.front().second + two_pi};
    c.free.pop_back();
  }
  for (const auto& [lo, hi] : c.free)
    c.ends.emplace_back(Vector2d(portable::cos(lo), portable::sin(lo)), Vector2d(portable::cos(hi), portable::sin(hi)));
}

// Whether the point of graph disc k in the direction n lies on a free arc (the start and the goal: yes).
bool Search::on_free_arc(int k, const Vector2d& n) const {
  return k < 0 || circles_[k].holds(n);
}

void Search::add_edge(const Edge& e) {
  edges_.push_back(e);
  incident_[e.from].push_back(static_cast<int>(edges_.size()) - 1);
  incident_[e.to].push_back(static_cast<int>(edges_.size()) - 1);
}

int Search::add_node(const Vector2d& x, int circle, double angle) {
  position_.push_back(x);
  circle_of_.push_back(circle);
  incident_.emplace_back();
  cost_.push_back(infinity);
  via_.push_back(-1);
  const int node = static_cast<int>(position_.size()) - 1;
  if (circle >= 0) circles_[circle].nodes.emplace_back(angle, node);
  return node;
}

// The tangent segments between graph discs i and j (-1: the start, -2: the goal, a point each;
// else a circle) that stay free: the two outer ones and, between two disjoint circles, the two inner ones.
void Search::add_tangents(int i, int j) {
  const auto disc = [&](int k) {
    return k == -1 ? std::pair{start_, 0.0} : k == -2 ? std::pair{goal_, 0.0} : std::pair{circles_[k].centre, circles_[k].radius};
  };
  const auto [ci, ri] = disc(i);
  const auto [cj, rj] = disc(j);
  const Vector2d v = cj - ci;
  const double d = v.norm();
  if (d == 0.0) return;
  const Vector2d u = v / d;
  // The tangent points ci + ri n and cj + sign rj n, n at an angle acos(k) either side of u.
  const auto along = [&](double k, double sign) {
    if (!(std::abs(k) <= 1.0)) return;
    const double s = std::sqrt(std::max(0.0, 1.0 - k * k));
    const int count = s == 0.0 || (ri == 0.0 && rj == 0.0) ? 1 : 2;  // one where the two coincide
    for (int m = 0; m < count; ++m) {
      const double turn = m == 0 ? 1.0 : -1.0;
      const Vector2d n(k * u(0) - turn * s * u(1), k * u(1) + turn * s * u(0));
      const Vector2d p = ci + ri * n, q = cj + sign * rj * n;
      if (!on_free_arc(i, n) || !on_free_arc(j, sign * n) || !segment_free(p, q)) continue;
      const int a = i >= 0 ? add_node(p, i, wrap(portable::atan2(n(1), n(0)))) : (i == -1 ? 0 : 1);
      const int b = j >= 0 ? add_node(q, j, wrap(portable::atan2(sign * n(1), sign * n(0)))) : (j == -1 ? 0 : 1);
      add_edge({a, b, (q - p).norm(), -1, 0.0});
    }
  };
  along((ri - rj) / d, 1.0);
  if (ri > 0.0 && rj > 0.0) along((ri + rj) / d, -1.0);
}

// Arcs between the circle's neighbouring nodes (counterclockwise) that lie within one free interval.
void Search::add_arcs(int index) {
  Circle& c = circles_[index];
  std::sort(c.nodes.begin(), c.nodes.end());
  const std::size_t count = c.nodes.size();
  if (count < 2) return;
  for (std::size_t k = 0; k < count; ++k) {
    const auto [angle_a, a] = c.nodes[k];
    const auto [angle_b, b] = c.nodes[(k + 1) % count];
    const int m = c.interval(angle_a);
    if (m < 0 || c.interval(angle_b) != m) continue;
    const double lo = c.free[m].first;
    if (!c.full && wrap(angle_a - lo) > wrap(angle_b - lo)) continue;  // the way round leaves the interval
    const double sweep = k + 1 < count ? angle_b - angle_a : angle_b + two_pi - angle_a;
    add_edge({a, b, c.radius * sweep, index, sweep});
  }
}

// Circle k's part of the graph (k = -1: the start's), built the first time the search reaches it:
// its tangents to the goal and to every circle not built yet (those built have theirs to it
// already), then the arcs between its tangent points, which are all there now.
void Search::expand(int k) {
  if (k >= 0) {
    if (circles_[k].expanded) return;
    circles_[k].expanded = true;
  }
  add_tangents(k, -2);
  for (int j = 0; j < static_cast<int>(circles_.size()); ++j)
    if (j != k && !circles_[j].free.empty() && !circles_[j].expanded) add_tangents(k, j);
  if (k >= 0) add_arcs(k);
}

// A* from the start to the goal over the graph as it is built, each edge both ways; the heuristic,
// the straight distance to the goal, is consistent, so a node's cost is final when it is taken.
// The path's edges in order, each with the node it leaves; empty if none.
std::vector<std::pair<int, int>> Search::search(double& length) {
  add_node(start_, -1, 0.0);
  add_node(goal_, -1, 0.0);
  using Entry = std::tuple<double, double, int>;  // estimate, cost, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto estimate = [&](int k) { return (position_[k] - goal_).norm(); };
  cost_[0] = 0.0;
  open.emplace(estimate(0), 0.0, 0);
  expand(-1);
  while (!open.empty()) {
    const auto [f, g, k] = open.top();
    open.pop();
    if (k == 1) break;
    if (g > cost_[k]) continue;  // a stale entry
    if (circle_of_[k] >= 0) expand(circle_of_[k]);
    for (int edge : incident_[k]) {
      const Edge& e = edges_[edge];
      const int n = e.from == k ? e.to : e.from;
      if (cost_[k] + e.length < cost_[n]) {
        cost_[n] = cost_[k] + e.length;
        via_[n] = edge;
        open.emplace(cost_[n] + estimate(n), cost_[n], n);
      }
    }
  }
  length = cost_[1];
  std::vector<std::pair<int, int>> steps;
  if (length == infinity) return steps;
  for (int k = 1; k != 0;) {
    const Edge& e = edges_[via_[k]];
    const int from = e.from == k ? e.to : e.from;
    steps.emplace_back(via_[k], from);
    k = from;
  }
  std::reverse(steps.begin(), steps.end());
  return steps;
}

ShortestPath Search::run() {
  ShortestPath path;
  path.slack = 3.0 * tau_;
  if (!segment_free(start_, start_) || !segment_free(goal_, goal_)) return path;
  if (start_ == goal_) {
    path.found = true;
    path.length = 0.0;
    path.points = {start_, goal_};
    return path;
  }
  double length = infinity;
  const std::vector<std::pair<int, int>> steps = search(length);
  path.graph_nodes = static_cast<int>(position_.size());
  path.graph_edges = static_cast<int>(edges_.size());
  if (steps.empty()) return path;
  path.found = true;
  path.length = length;
  // Segments and arcs alternate: every node but the start and the goal ends one segment, the
  // tangent point of one circle, which the path follows (zero or more arcs) to the next segment.
  path.points = {start_};
  for (const auto& [edge, from] : steps) {
    const Edge& e = edges_[edge];
    const int to = e.from == from ? e.to : e.from;
    if (e.circle >= 0) {
      path.arcs.back().sweep += e.from == from ? e.sweep : -e.sweep;
      continue;
    }
    if (from != 0) path.points.push_back(position_[from]);  // the exit of the arc before
    path.points.push_back(position_[to]);
    if (to == 1) break;
    const Circle& c = circles_[circle_of_[to]];
    const Vector2d at = position_[to], direction = at - position_[from];
    const double angle = portable::atan2(at(1) - c.centre(1), at(0) - c.centre(0));
    path.arcs.push_back({c.centre, c.radius, angle, 0.0, cross(direction, c.centre - at) > 0.0 ? 1 : -1, c.kind, c.index});
  }
  for (PathArc& arc : path.arcs)
    if (arc.sweep != 0.0) arc.side = arc.sweep > 0.0 ? 1 : -1;
  return path;
}

}  // namespace

std::vector<Eigen::Vector2d> ShortestPath::polyline(double max_chord_error) const {
  std::vector<Eigen::Vector2d> out;
  if (!(max_chord_error > 0.0 && max_chord_error < infinity))
    detail::reject("max_chord_error", "must be a positive finite length [m], not " + format(max_chord_error));
  if (!found || detail::rejected()) return out;
  out.push_back(points.front());
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const PathArc& arc = arcs[k];
    out.push_back(points[2 * k + 1]);
    // A chord over the angle h strays r (1 - cos(h / 2)) from its arc.
    const double step = max_chord_error >= arc.radius ? pi : 2.0 * portable::acos(1.0 - max_chord_error / arc.radius);
    const int pieces = static_cast<int>(std::ceil(std::abs(arc.sweep) / step));
    for (int m = 1; m < pieces; ++m) {
      const double angle = arc.from + arc.sweep * m / pieces;
      out.push_back(arc.centre + arc.radius * Eigen::Vector2d(portable::cos(angle), portable::sin(angle)));
    }
    out.push_back(points[2 * k + 2]);
  }
  out.push_back(points.back());
  return out;
}

ShortestPath shortest_path(const Problem& problem) { return Search(problem).run(); }

namespace {

// Whether vmax * tf is at least an upper bound on the shortest way's length, so that no way can
// prove the problem infeasible (no walls, no bounds). The static circles (the robot's radius
// included; a growing one at its radius at t = 0) fall into clusters, the connected parts of their
// union. Where the chord meets a cluster, a way leaves the chord at the cluster's first point on it
// and follows the cluster's outer boundary, the shorter way round, to its last: no longer than half
// that boundary, so than pi times the cluster's radii, and clear of every other cluster, which lies
// apart. Such a way exists where the start and the goal lie outside the cluster's box (so outside
// its union and its holes; any point outside a lone circle) and the chord's stretches of the
// clusters do not interleave.
bool ample_time(const Problem& p) {
  if (!p.walls.empty() || p.bounds || p.vmax == no_limit) return false;
  struct Disc {
    Vector2d centre;
    double radius;
  };
  std::vector<Disc> discs;
  for (const Obstacle& o : p.obstacles)
    if (!o.path && o.vx == 0.0 && o.vy == 0.0) discs.push_back({Vector2d(o.x, o.y), o.radius + p.robot_radius});
  std::vector<int> parent(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) parent[i] = static_cast<int>(i);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < discs.size(); ++i)
    for (std::size_t j = i + 1; j < discs.size(); ++j) {
      const double apart = discs[i].radius + discs[j].radius;
      if ((discs[i].centre - discs[j].centre).squaredNorm() <= apart * apart) parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
    }
  // Per cluster (at its root): its box, its radii, its discs, and its stretch [first, last] of the chord.
  struct Cluster {
    Box box{Eigen::Array2d::Constant(infinity), Eigen::Array2d::Constant(-infinity)};
    double radii = 0.0, first = infinity, last = -infinity;
    int discs = 0;
  };
  std::vector<Cluster> clusters(discs.size());
  const Vector2d start = p.start.head<2>(), chord = p.goal.head<2>() - start;
  const double length = chord.norm();  // the ends lie outside every circle (proofs.cpp checks first)
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Disc& d = discs[i];
    Cluster& c = clusters[root(static_cast<int>(i))];
    c.box = {c.box.lo.min(d.centre.array() - d.radius), c.box.hi.max(d.centre.array() + d.radius)};
    c.radii += d.radius;
    ++c.discs;
    if (length == 0.0) continue;
    const double along = (d.centre - start).dot(chord) / length;
    const double off2 = (d.centre - start - along * chord / length).squaredNorm();
    if (off2 >= d.radius * d.radius) continue;
    const double half = std::sqrt(d.radius * d.radius - off2);
    const double first = std::max(0.0, along - half), last = std::min(length, along + half);
    if (first > last) continue;
    c.first = std::min(c.first, first);
    c.last = std::max(c.last, last);
  }
  double longest = length;
  std::vector<std::pair<double, double>> stretches;
  for (const Cluster& c : clusters) {
    if (c.first > c.last) continue;  // the chord passes it by
    if (c.discs > 1 && (c.box.contains(start) || c.box.contains(p.goal.head<2>()))) return false;
    longest += pi * c.radii;
    stretches.emplace_back(c.first, c.last);
  }
  std::sort(stretches.begin(), stretches.end());
  for (std::size_t k = 1; k < stretches.size(); ++k)
    if (stretches[k].first <= stretches[k - 1].second) return false;
  return p.vmax * p.tf >= longest * (1.0 + 1e-9);  // the margin: the sums' rounding
}

}  // namespace

std::optional<Hint> shortest_path_proof(const Problem& p) {
  if (ample_time(p)) return std::nullopt;
  const ShortestPath path = shortest_path(p);
  const std::string ends = "from the start (" + format(p.start(0)) + ", " + format(p.start(1)) + ") to the goal (" +
                           format(p.goal(0)) + ", " + format(p.goal(1)) + ")";
  if (!path.found)
    return Hint{HintCode::no_path,
                "no path " + ends + " stays clear of the static obstacles, walls and bounds (the robot's radius included)",
                std::numeric_limits<double>::quiet_NaN()};
  // The length is a lower bound up to rounding far below the slack; the margin covers vmax * tf's.
  if (path.length > p.vmax * p.tf * (1.0 + 1e-9) + path.slack)
    return Hint{HintCode::shortest_path_exceeds_vmax_tf,
                "the shortest path " + ends + " around the static shapes is " + format(path.length) +
                    " m long, more than vmax * tf = " + format(p.vmax * p.tf) + " m; tf must be at least " +
                    format(path.length / p.vmax) + " s",
                path.length / p.vmax};
  return std::nullopt;
}

}  // namespace omnitraj::detail
