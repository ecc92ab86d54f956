// The shortest path among the static shapes (plan/shortest_path.hpp), over seeded random fields,
// mazes, warehouses and corridors: (a) it stays out of every shape, checked exactly piece by piece;
// (b) it is no longer than a collision-free path found on a fine grid; (c) straight where nothing
// blocks; (d) closed forms; (e) the same under translation, rotation and reordering; (f) the proofs.

#include "check.hpp"
#include "floors.hpp"

#include "plan/shortest_path.hpp"
#include "plan/proofs.hpp"

#include <omnitraj/trajectory/invalid_input.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

using namespace omnitraj;
using detail::ShortestPath;
using Eigen::Vector2d;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();

// OMNITRAJ_QUICK (set by the sanitizer run): a quarter of the random cases, the same properties.
int cases(int count) { return std::getenv("OMNITRAJ_QUICK") ? count / 4 : count; }

// ---- Exact geometry, written apart from the implementation ----

double cross(const Vector2d& a, const Vector2d& b) { return a(0) * b(1) - a(1) * b(0); }

double point_segment(const Vector2d& x, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double t = d.squaredNorm() > 0.0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - x).norm();
}

// The closest points of two segments by their clamped parameters (Ericson, Real-Time Collision
// Detection, 5.1.9): exact up to rounding, crossing segments included.
double segment_segment(const Vector2d& p1, const Vector2d& q1, const Vector2d& p2, const Vector2d& q2) {
  const Vector2d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a == 0.0 && e == 0.0) return r.norm();
  if (a == 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1.0) t = 1.0, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).norm();
}

// Whether the angle lies on the arc from `from` through the signed `sweep`.
bool on_arc(double angle, double from, double sweep) {
  double offset = std::remainder(angle - from, 2.0 * pi);  // in [-pi, pi]
  if (sweep >= 0.0) {
    if (offset < 0.0) offset += 2.0 * pi;
    return offset <= sweep;
  }
  if (offset > 0.0) offset -= 2.0 * pi;
  return offset >= sweep;
}

Vector2d arc_point(const detail::PathArc& arc, double angle) { return arc.centre + arc.radius * Vector2d(std::cos(angle), std::sin(angle)); }

double point_arc(const Vector2d& x, const detail::PathArc& arc) {
  double d = std::min((x - arc_point(arc, arc.from)).norm(), (x - arc_point(arc, arc.from + arc.sweep)).norm());
  const Vector2d v = x - arc.centre;
  if (on_arc(std::atan2(v(1), v(0)), arc.from, arc.sweep)) d = std::min(d, std::abs(v.norm() - arc.radius));
  return d;
}

// The distance from an arc to a segment: the least over the ends of either, the circle's points
// nearest the segment's line (radius along the line's normal) and the circle's crossings of the segment.
double arc_segment(const detail::PathArc& arc, const Vector2d& a, const Vector2d& b) {
  double d = std::min({point_arc(a, arc), point_arc(b, arc), point_segment(arc_point(arc, arc.from), a, b),
                       point_segment(arc_point(arc, arc.from + arc.sweep), a, b)});
  const Vector2d along = b - a;
  if (along.squaredNorm() == 0.0) return d;
  const Vector2d u = along.normalized(), n(-u(1), u(0));
  const double h = (arc.centre - a).dot(n), s0 = (arc.centre - a).dot(u);
  for (double sign : {1.0, -1.0}) {  // the circle's points nearest the line
    const Vector2d x = arc.centre + sign * arc.radius * n;
    const double s = (x - a).dot(u);
    if (s >= 0.0 && s <= along.norm() && on_arc(std::atan2(sign * n(1), sign * n(0)), arc.from, arc.sweep))
      d = std::min(d, std::abs((x - a).dot(n)));
  }
  if (std::abs(h) <= arc.radius) {  // the line crosses the circle
    const double half = std::sqrt(arc.radius * arc.radius - h * h);
    for (double sign : {1.0, -1.0}) {
      const double s = s0 + sign * half;
      const Vector2d x = a + s * u, v = x - arc.centre;
      if (s >= 0.0 && s <= along.norm() && on_arc(std::atan2(v(1), v(0)), arc.from, arc.sweep)) d = 0.0;
    }
  }
  return d;
}

// ---- The shapes the path must keep out of, at their true sizes ----

struct Shape {
  Vector2d a, b;  // a disc where a = b
  double radius;
};

std::vector<Shape> static_shapes(const Problem& p) {
  std::vector<Shape> shapes;
  for (const Obstacle& o : p.obstacles)
    if (!o.path && o.vx == 0.0 && o.vy == 0.0) shapes.push_back({{o.x, o.y}, {o.x, o.y}, o.radius + p.robot_radius});
  for (const Wall& w : p.walls) shapes.push_back({{w.x1, w.y1}, {w.x2, w.y2}, w.clearance + p.robot_radius});
  return shapes;
}

// How far inside the bounds (shrunk by the robot's radius) a point is, negative outside.
double inside_bounds(const Problem& p, const Vector2d& x) {
  if (!p.bounds) return inf;
  const Eigen::Vector4d& b = *p.bounds;
  const double r = p.robot_radius;
  return std::min({x(0) - b(0) - r, b(2) - r - x(0), x(1) - b(1) - r, b(3) - r - x(1)});
}

// The least clearance of a segment: to every shape's boundary and the bounds [m], negative inside.
double segment_clearance(const Problem& p, const std::vector<Shape>& shapes, const Vector2d& x, const Vector2d& y) {
  double c = std::min(inside_bounds(p, x), inside_bounds(p, y));  // the bounds are convex
  for (const Shape& s : shapes) c = std::min(c, segment_segment(x, y, s.a, s.b) - s.radius);
  return c;
}

double arc_clearance(const Problem& p, const std::vector<Shape>& shapes, const detail::PathArc& arc) {
  double c = std::min(inside_bounds(p, arc_point(arc, arc.from)), inside_bounds(p, arc_point(arc, arc.from + arc.sweep)));
  for (int k = 0; k < 4; ++k)  // the arc's extremes in x and y
    if (on_arc(k * pi / 2, arc.from, arc.sweep)) c = std::min(c, inside_bounds(p, arc_point(arc, k * pi / 2)));
  for (const Shape& s : shapes) c = std::min(c, (s.a == s.b ? point_arc(s.a, arc) : arc_segment(arc, s.a, s.b)) - s.radius);
  return c;
}

// The largest coordinate of the field: the unit of rounding.
double scene_size(const Problem& p) {
  double size = std::max(p.start.head<2>().cwiseAbs().maxCoeff(), p.goal.head<2>().cwiseAbs().maxCoeff());
  for (const Shape& s : static_shapes(p)) size = std::max({size, s.a.cwiseAbs().maxCoeff() + s.radius, s.b.cwiseAbs().maxCoeff() + s.radius});
  return size;
}

// (a) The path is well formed and collision-free: it starts and ends at the problem's ends, each arc
// joins its segments where they touch its circle (tangent, on the side it says), the length is the
// sum of its pieces, and no piece comes deeper into a shape or out of the bounds than its slack
// (the search's shrinking, 3e-9 of the field's size; 1e-6 of it for rounding).
void check_path(const Problem& p, const ShortestPath& path, const std::string& name) {
  CHECK_MESSAGE(path.found, name + ": found");
  if (!path.found) return;
  const std::vector<Shape> shapes = static_shapes(p);
  const double size = scene_size(p), close = 1e-12 * size;
  CHECK_MESSAGE(path.points.size() == 2 * path.arcs.size() + 2, name + ": points and arcs alternate");
  CHECK_MESSAGE(path.points.front() == p.start.head<2>() && path.points.back() == p.goal.head<2>(), name + ": the ends");
  CHECK_MESSAGE(path.slack > 0.0 && path.slack <= 3.1e-9 * size, name + ": the slack");
  double length = 0.0, worst = inf;
  for (std::size_t k = 0; k + 1 < path.points.size(); k += 2) {
    const Vector2d &x = path.points[k], &y = path.points[k + 1];
    length += (y - x).norm();
    worst = std::min(worst, segment_clearance(p, shapes, x, y));
  }
  for (std::size_t k = 0; k < path.arcs.size(); ++k) {
    const detail::PathArc& arc = path.arcs[k];
    length += arc.radius * std::abs(arc.sweep);
    worst = std::min(worst, arc_clearance(p, shapes, arc));
    const Vector2d in = path.points[2 * k + 1], out = path.points[2 * k + 2];
    const bool joined = (in - arc_point(arc, arc.from)).norm() <= close && (out - arc_point(arc, arc.from + arc.sweep)).norm() <= close;
    CHECK_MESSAGE(joined, name + ": arc " + std::to_string(k) + " joins its segments");
    // The segment before is tangent at the entry, the one after at the exit, both turning to `side`.
    const Vector2d before = in - path.points[2 * k], after = path.points[2 * k + 3] - out;
    const double r = arc.radius;
    const bool tangent = std::abs(before.dot(in - arc.centre)) <= 1e-7 * before.norm() * r + close * r &&
                         std::abs(after.dot(out - arc.centre)) <= 1e-7 * after.norm() * r + close * r;
    CHECK_MESSAGE(tangent, name + ": arc " + std::to_string(k) + " tangent to its segments");
    const bool sided = (before.norm() <= close || arc.side * cross(before, arc.centre - in) > 0.0) &&
                       (after.norm() <= close || arc.side * cross(after, arc.centre - out) > 0.0) &&
                       (arc.sweep == 0.0 || (arc.sweep > 0.0) == (arc.side > 0));
    CHECK_MESSAGE(sided, name + ": arc " + std::to_string(k) + " on its side");
    const bool shape = arc.kind == ConstraintKind::obstacle
                           ? arc.index >= 0 && arc.index < static_cast<int>(p.obstacles.size())
                           : arc.kind == ConstraintKind::wall && arc.index >= 0 && arc.index < static_cast<int>(p.walls.size());
    CHECK_MESSAGE(shape, name + ": arc " + std::to_string(k) + " names its shape");
  }
  if (!(worst >= -(1.0 + 1e-6) * path.slack)) std::printf("  %s: clearance %.3g, slack %.3g\n", name.c_str(), worst, path.slack);
  CHECK_MESSAGE(worst >= -(1.0 + 1e-6) * path.slack, name + ": collision-free");
  CHECK_MESSAGE(std::abs(length - path.length) <= 1e-12 * (path.length + size), name + ": length is the pieces' sum");
}

// (b) A collision-free path on a grid of about 150 cells across, 16-connected: a step is taken
// only where both its ends clear every shape (and the bounds) by half its length, so every point of
// it clears them. Start and goal join the grid nodes within 2.5 cells by segments whose exact
// clearance is >= 0. Its length is that of a real path, so at least the shortest path's; infinity
// where it finds none. (It exceeds the shortest by the 16-connected grid's detour, up to
// 1/cos(pi/16) - 1 = 2%, plus about a cell at every turn; only the first bound is asserted.)
double grid_path_length(const Problem& p) {
  const std::vector<Shape> shapes = static_shapes(p);
  const Vector2d start = p.start.head<2>(), goal = p.goal.head<2>();
  Eigen::Array2d lo = start.array().min(goal.array()), hi = start.array().max(goal.array());
  for (const Shape& s : shapes) {
    lo = lo.min(s.a.array().min(s.b.array()) - s.radius);
    hi = hi.max(s.a.array().max(s.b.array()) + s.radius);
  }
  lo -= 1.0;
  hi += 1.0;
  if (p.bounds) {
    lo = Eigen::Array2d((*p.bounds)(0), (*p.bounds)(1));
    hi = Eigen::Array2d((*p.bounds)(2), (*p.bounds)(3));
  }
  const double h = (hi - lo).maxCoeff() / 150.0;
  const int nx = static_cast<int>(std::ceil((hi(0) - lo(0)) / h)) + 1, ny = static_cast<int>(std::ceil((hi(1) - lo(1)) / h)) + 1;
  const int cells = nx * ny, source = cells, target = cells + 1;
  const auto at = [&](int k) { return k == source ? start : k == target ? goal : Vector2d(lo(0) + h * (k % nx), lo(1) + h * (k / nx)); };
  std::vector<double> clearance(cells);
  for (int k = 0; k < cells; ++k) clearance[k] = segment_clearance(p, shapes, at(k), at(k));
  std::vector<std::vector<std::pair<int, double>>> link(cells + 2);
  const int steps[16][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                            {1, 2}, {2, 1}, {-1, 2}, {-2, 1}, {1, -2}, {2, -1}, {-1, -2}, {-2, -1}};
  for (int k = 0; k < cells; ++k)
    for (const auto& s : steps) {
      const int i = k % nx + s[0], j = k / nx + s[1];
      if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
      const int n = j * nx + i;
      const double l = h * std::hypot(s[0], s[1]);
      if (clearance[k] >= 0.5 * l && clearance[n] >= 0.5 * l) link[k].emplace_back(n, l);
    }
  for (int end : {source, target}) {
    const Vector2d x = at(end);
    const int i0 = static_cast<int>(std::floor((x(0) - lo(0)) / h)), j0 = static_cast<int>(std::floor((x(1) - lo(1)) / h));
    for (int j = j0 - 2; j <= j0 + 3; ++j)
      for (int i = i0 - 2; i <= i0 + 3; ++i) {
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const int n = j * nx + i;
        if ((at(n) - x).norm() <= 2.5 * h && segment_clearance(p, shapes, x, at(n)) >= 0.0) {
          link[end].emplace_back(n, (at(n) - x).norm());
          link[n].emplace_back(end, (at(n) - x).norm());
        }
      }
  }
  std::vector<double> cost(cells + 2, inf);
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> open;
  cost[source] = 0.0;
  open.emplace(0.0, source);
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (k == target) return c;
    if (c > cost[k]) continue;
    for (const auto& [n, l] : link[k])
      if (c + l < cost[n]) cost[n] = c + l, open.emplace(cost[n], n);
  }
  return inf;
}

// ---- Seeded random fields ----

// A point of the field that clears every static shape and the bounds by at least `margin`.
Vector2d free_point(floors::Random& random, const Problem& p, double margin) {
  const std::vector<Shape> shapes = static_shapes(p);
  for (;;) {
    const Vector2d x(random.uniform(0.0, 10.0), random.uniform(0.0, 6.0));
    if (segment_clearance(p, shapes, x, x) >= margin) return x;
  }
}

// A 10 m x 6 m field: 0-12 circles of radius 0.1-0.7 m (now and then a chain of overlapping
// ones), 0-8 walls 0.5-3 m long (half of them starting where the one before ends: corners), the
// robot's radius 0-0.2 m, bounds half of the time, one or two moving obstacles, which the path
// ignores; start and goal at least 1 mm clear of every static shape.
Problem random_field(std::uint64_t seed) {
  floors::Random random(seed);
  Problem p;
  p.robot_radius = random.below(3) == 0 ? 0.0 : random.uniform(0.0, 0.2);
  const int circles = random.below(13);
  for (int k = 0; k < circles; ++k) {
    const Vector2d c(random.uniform(0.0, 10.0), random.uniform(0.0, 6.0));
    const double r = random.uniform(0.1, 0.7);
    if (random.below(4) == 0) {
      const double angle = random.uniform(0.0, pi);
      for (int m = 0; m < 4; ++m) p.obstacles.push_back({c(0) + 1.5 * r * m * std::cos(angle), c(1) + 1.5 * r * m * std::sin(angle), r});
    } else {
      p.obstacles.push_back({c(0), c(1), r});
    }
  }
  const int walls = random.below(9);
  Vector2d end(random.uniform(0.0, 10.0), random.uniform(0.0, 6.0));
  for (int k = 0; k < walls; ++k) {
    const Vector2d a = random.below(2) == 0 ? end : Vector2d(random.uniform(0.0, 10.0), random.uniform(0.0, 6.0));
    const double length = random.uniform(0.5, 3.0), angle = random.uniform(0.0, 2.0 * pi);
    end = a + length * Vector2d(std::cos(angle), std::sin(angle));
    p.walls.push_back({a(0), a(1), end(0), end(1), random.uniform(0.02, 0.15)});
  }
  if (random.below(2) == 0) p.bounds = Eigen::Vector4d(-0.5, -0.5, 10.5, 6.5);
  p.start.head<2>() = free_point(random, p, 1e-3);
  p.goal.head<2>() = free_point(random, p, 1e-3);
  for (int k = random.below(3); k > 0; --k) p.obstacles.push_back({random.uniform(0.0, 10.0), random.uniform(0.0, 6.0), 0.5, 0.1, -0.2});
  return p;
}

// The problem moved by `shift` and turned by `angle` about the origin (bounds, axis-aligned, only
// by multiples of pi / 2).
Problem transformed(const Problem& p, const Vector2d& shift, double angle) {
  Eigen::Matrix2d turn;
  turn << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const auto map = [&](double x, double y) { return Vector2d(turn * Vector2d(x, y) + shift); };
  Problem q = p;
  q.start.head<2>() = map(p.start(0), p.start(1));
  q.goal.head<2>() = map(p.goal(0), p.goal(1));
  for (Obstacle& o : q.obstacles) {
    const Vector2d c = map(o.x, o.y), v = turn * Vector2d(o.vx, o.vy);
    o.x = c(0), o.y = c(1), o.vx = v(0), o.vy = v(1);
  }
  for (Wall& w : q.walls) {
    const Vector2d a = map(w.x1, w.y1), b = map(w.x2, w.y2);
    w = {a(0), a(1), b(0), b(1), w.clearance};
  }
  if (p.bounds) {
    const Eigen::Vector4d& b = *p.bounds;
    const Vector2d c1 = map(b(0), b(1)), c2 = map(b(2), b(3));
    q.bounds = Eigen::Vector4d(std::min(c1(0), c2(0)), std::min(c1(1), c2(1)), std::max(c1(0), c2(0)), std::max(c1(1), c2(1)));
  }
  return q;
}

// The problem scaled by s about the origin: every length, the robot's radius included.
Problem scaled(const Problem& p, double s) {
  Problem q = p;
  q.start.head<2>() *= s;
  q.goal.head<2>() *= s;
  q.robot_radius *= s;
  for (Obstacle& o : q.obstacles) o.x *= s, o.y *= s, o.radius *= s;
  for (Wall& w : q.walls) w = {s * w.x1, s * w.y1, s * w.x2, s * w.y2, s * w.clearance};
  if (p.bounds) q.bounds = s * *p.bounds;
  return q;
}

// The one-circle closed form: from distance a on one side of a circle of radius R to distance a on
// the other, two tangents of sqrt(a^2 - R^2) and the arc between their points, R (pi - 2 acos(R / a)).
double around_one(double a, double R) { return 2.0 * std::sqrt(a * a - R * R) + R * (pi - 2.0 * std::acos(R / a)); }

// ---- The properties ----

// (a), (b) and (c) over random fields, (a) and (b) over the floors.
void test_random_fields() {
  double ratio_sum = 0.0;
  int compared = 0, found = 0;
  for (int seed = 0; seed < cases(120); ++seed) {
    const Problem p = random_field(seed);
    const std::string name = "field " + std::to_string(seed);
    const ShortestPath path = detail::shortest_path(p);
    if (path.found) {
      ++found;
      check_path(p, path, name);
    }
    if (seed % 3 != 0) continue;  // the grid for a third of them: it costs a few milliseconds
    const double grid = grid_path_length(p);
    if (grid == inf) continue;
    CHECK_MESSAGE(path.found, name + ": a path where the grid finds one");
    if (!(path.length <= grid * (1.0 + 1e-12))) std::printf("  %s: %.12g > grid %.12g\n", name.c_str(), path.length, grid);
    CHECK_MESSAGE(path.length <= grid * (1.0 + 1e-12), name + ": no longer than the grid's");
    ratio_sum += grid / path.length;
    ++compared;
  }
  std::printf("random fields: %d of %d found; the grid's path %.4f times as long on average over %d\n", found, cases(120),
              ratio_sum / std::max(compared, 1), compared);
  CHECK(found > cases(120) / 2);
}

void test_floors() {
  for (int seed = 0; seed < cases(24); ++seed) {
    const floors::Floor floors[] = {floors::maze(seed), floors::maze(seed, 12, 8, 1.0), floors::warehouse(seed), floors::corridors(seed)};
    const char* kinds[] = {"maze 6x4", "maze 12x8", "warehouse", "corridors"};
    for (int k = 0; k < 4; ++k) {
      const Problem& p = floors[k].problem;
      const std::string name = std::string(kinds[k]) + " " + std::to_string(seed);
      const std::vector<Shape> shapes = static_shapes(p);
      double witness = 0.0;
      for (std::size_t m = 1; m < floors[k].witness.size(); ++m) {
        witness += (floors[k].witness[m] - floors[k].witness[m - 1]).norm();
        CHECK_MESSAGE(segment_clearance(p, shapes, floors[k].witness[m - 1], floors[k].witness[m]) >= 0.0, name + ": the witness is free");
      }
      const ShortestPath path = detail::shortest_path(p);
      check_path(p, path, name);
      CHECK_MESSAGE(path.length <= witness * (1.0 + 1e-12), name + ": no longer than the witness");
      CHECK_MESSAGE(path.length >= (p.goal - p.start).head<2>().norm(), name + ": no shorter than the straight distance");
      if (seed % 6 == 0) {
        const double grid = grid_path_length(p);
        CHECK_MESSAGE(grid == inf || path.length <= grid * (1.0 + 1e-12), name + ": no longer than the grid's");
      }
    }
  }
}

// (c) Where the straight segment clears every shape by a millimetre, the path is that segment.
void test_straight() {
  int tried = 0;
  for (int seed = 0; tried < cases(60); ++seed) {
    Problem p = random_field(1000 + seed);
    const std::vector<Shape> all = static_shapes(p);
    const Vector2d s = p.start.head<2>(), g = p.goal.head<2>();
    // Keep the static shapes the segment clears by 1 mm (the moving ones, which may cross it, stay).
    std::vector<Obstacle> obstacles;
    for (const Obstacle& o : p.obstacles)
      if (o.vx != 0.0 || point_segment(Vector2d(o.x, o.y), s, g) >= o.radius + p.robot_radius + 1e-3) obstacles.push_back(o);
    std::vector<Wall> walls;
    for (const Wall& w : p.walls)
      if (segment_segment(s, g, Vector2d(w.x1, w.y1), Vector2d(w.x2, w.y2)) >= w.clearance + p.robot_radius + 1e-3) walls.push_back(w);
    p.obstacles = obstacles;
    p.walls = walls;
    if (static_shapes(p).empty()) continue;
    ++tried;
    const ShortestPath path = detail::shortest_path(p);
    CHECK(path.found && path.arcs.empty() && path.points.size() == 2);
    CHECK_NEAR(path.length, (g - s).norm(), 1e-12 * scene_size(p));
  }
  Problem same;
  same.obstacles = {{3.0, 3.0, 1.0}};
  same.start.head<2>() = same.goal.head<2>() = Vector2d(1.0, 1.0);
  const ShortestPath none = detail::shortest_path(same);
  CHECK(none.found && none.length == 0.0 && none.points.size() == 2);
}

// (d) Closed forms: one circle across the way; a wall of overlapping circles (or a wall) across a
// room, with no way round inside the bounds or the way round its free end; a ring enclosing the start.
void test_closed_forms() {
  floors::Random random(7);
  for (int k = 0; k < cases(40); ++k) {
    const double R = random.uniform(0.1, 2.0), r0 = random.below(2) == 0 ? 0.0 : random.uniform(0.0, 0.5);
    // Now and then start and goal on the grown circle itself: the path is half of it.
    const double a = (R + r0) * (k % 5 == 0 ? 1.0 : random.uniform(1.01, 6.0)), angle = random.uniform(0.0, 2.0 * pi);
    const Vector2d c(random.uniform(-50.0, 50.0), random.uniform(-50.0, 50.0)), e(std::cos(angle), std::sin(angle));
    Problem p;
    p.robot_radius = r0;
    if (k % 2 == 0) p.obstacles = {{c(0), c(1), R}};
    else p.walls = {{c(0), c(1), c(0), c(1), R}};  // a wall of zero length: the same circle
    p.start.head<2>() = c - a * e;
    p.goal.head<2>() = c + a * e;
    const ShortestPath path = detail::shortest_path(p);
    check_path(p, path, "one circle " + std::to_string(k));
    // The radius the search shrank changes the length by at most pi per unit of shrinking
    // (d/dR of the closed form is pi - 2 acos(R / a)).
    CHECK_NEAR(path.length, around_one(a, R + r0), pi * path.slack + 1e-12 * a);
    // From a start on the circle, the tangents to the shrunk circle (2/3 of the slack smaller) touch
    // it sqrt(4/3 slack / R) away: the arc is short by twice that.
    const double turn = k % 5 == 0 ? 3.0 * std::sqrt(path.slack / (R + r0)) : 1e-6;
    CHECK(path.arcs.size() == 1 && std::abs(std::abs(path.arcs[0].sweep) - (pi - 2.0 * std::acos((R + r0) / a))) <= turn);
  }

  // A room 10 m x 6 m, a wall of circles of radius 0.4 spaced 0.6 m at x = 5 up from the floor.
  for (int k = 0; k < cases(24); ++k) {
    const double r = 0.4, r0 = random.uniform(0.0, 0.2), R = r + r0, top = random.uniform(2.0, 4.5);
    const bool circles = k % 2 == 0;
    Problem p;
    p.robot_radius = r0;
    p.bounds = Eigen::Vector4d(0.0, 0.0, 10.0, 6.0);
    if (circles) {
      for (double y = top; y > -0.5; y -= 1.5 * r) p.obstacles.push_back({5.0, y, r});
    } else {
      p.walls = {{5.0, -1.0, 5.0, top, r}};
    }
    const double a = random.uniform(1.0, 4.5 - r0);  // start and goal at the height of the top's centre
    p.start.head<2>() = Vector2d(5.0 - a, top);
    p.goal.head<2>() = Vector2d(5.0 + a, top);
    const std::string name = std::string(circles ? "circles" : "a wall") + " with a gap " + std::to_string(k);
    const ShortestPath path = detail::shortest_path(p);
    check_path(p, path, name);
    CHECK_NEAR(path.length, around_one(a, R), pi * path.slack + 1e-12 * a);
    // Raised to the ceiling, the wall leaves no way round inside the bounds.
    if (circles) {
      for (double y = top + 1.5 * r; y < 6.5; y += 1.5 * r) p.obstacles.push_back({5.0, y, r});
    } else {
      p.walls[0].y2 = 7.0;
    }
    CHECK_MESSAGE(!detail::shortest_path(p).found, name + ", closed: no path");
    // Without the bounds, the way round the closed wall's top (or bottom) exists.
    p.bounds.reset();
    check_path(p, detail::shortest_path(p), name + ", closed, unbounded");
  }

  // A wall standing on a circle up through the ceiling, start and goal either side of it just above
  // the circle: the way goes under the circle, though the arc over it (through the wall) is shorter.
  for (int k = 0; k < cases(12); ++k) {
    const double R = random.uniform(0.5, 2.0);
    const Vector2d c(random.uniform(-10.0, 10.0), random.uniform(-10.0, 10.0)), s(-0.3, 1.3), g(0.3, 1.3);
    Problem p;
    p.obstacles = {{c(0), c(1), R}};
    p.walls = {{c(0), c(1) + 0.5 * R, c(0), c(1) + 10.0 * R, 0.05 * R}};
    p.bounds = Eigen::Vector4d(c(0) - 5.0 * R, c(1) - 5.0 * R, c(0) + 5.0 * R, c(1) + 3.0 * R);
    p.start.head<2>() = c + R * s;
    p.goal.head<2>() = c + R * g;
    const ShortestPath path = detail::shortest_path(p);
    check_path(p, path, "under a circle " + std::to_string(k));
    // Tangent at angles atan2(s) + acos(1 / |s|) and atan2(g) - acos(1 / |g|), the arc the long way between.
    const double alpha = std::acos(1.0 / s.norm());
    const double sweep = 2.0 * pi - (std::atan2(s(1), s(0)) + alpha - std::atan2(g(1), g(0)) + alpha);
    CHECK_NEAR(path.length, R * (2.0 * std::sqrt(s.squaredNorm() - 1.0) + sweep), pi * path.slack + 1e-12 * R);
  }

  // Overlapping circles in a ring around the start: enclosed, whatever lies outside.
  for (int k = 0; k < cases(12); ++k) {
    Problem p;
    const Vector2d c(random.uniform(-5.0, 5.0), random.uniform(-5.0, 5.0));
    const double ring = random.uniform(1.0, 3.0);
    const int count = 12 + random.below(12);
    const double r = 1.2 * ring * std::sin(pi / count);  // neighbours overlap
    for (int m = 0; m < count; ++m)
      p.obstacles.push_back({c(0) + ring * std::cos(2.0 * pi * m / count), c(1) + ring * std::sin(2.0 * pi * m / count), r});
    p.start.head<2>() = c + Vector2d(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3)) * ring;
    p.goal.head<2>() = c + Vector2d(2.0 * ring, 0.5);
    CHECK(!detail::shortest_path(p).found);
    // A gap: the neighbours of the circle taken out lie 2 ring sin(2 pi / count) apart, more than 2 r.
    p.obstacles.erase(p.obstacles.begin() + random.below(count));
    check_path(p, detail::shortest_path(p), "ring with a gap " + std::to_string(k));
  }
}

// (e) The length does not depend on where the field is, how it is turned or in what order its
// shapes come. The search's slack grows with the coordinates, and each circle a path wraps round
// changes its length by at most 2 pi per unit of shrinking.
void test_invariance() {
  floors::Random random(11);
  for (int seed = 0; seed < cases(60); ++seed) {
    const Problem p = seed % 4 == 0 ? floors::maze(seed).problem : random_field(2000 + seed);
    const ShortestPath path = detail::shortest_path(p);
    const bool quarter = p.bounds.has_value();
    const double angle = quarter ? (pi / 2) * random.below(4) : random.uniform(0.0, 2.0 * pi);
    const Vector2d shift(random.uniform(-100.0, 100.0), random.uniform(-100.0, 100.0));
    const Problem q = transformed(p, shift, angle);
    const double s = std::pow(10.0, random.uniform(-3.0, 3.0));
    const ShortestPath large = detail::shortest_path(scaled(p, s));
    Problem shuffled = p;
    std::reverse(shuffled.obstacles.begin(), shuffled.obstacles.end());
    std::reverse(shuffled.walls.begin(), shuffled.walls.end());
    const ShortestPath moved = detail::shortest_path(q), reordered = detail::shortest_path(shuffled);
    const std::string name = "invariance " + std::to_string(seed);
    CHECK_MESSAGE(moved.found == path.found && reordered.found == path.found && large.found == path.found, name + ": found alike");
    if (!path.found || !moved.found || !reordered.found || !large.found) continue;
    const double wraps = static_cast<double>(std::max(path.arcs.size(), moved.arcs.size()) + 1);
    // Rounding of the turned coordinates, 1e-15 of the larger field, counts as much as the slack.
    const double tolerance = 2.0 * pi * wraps * (path.slack + moved.slack) + 1e-12 * path.length;
    if (!(std::abs(moved.length - path.length) <= tolerance))
      std::printf("  %s: %.15g moved %.15g\n", name.c_str(), path.length, moved.length);
    CHECK_MESSAGE(std::abs(moved.length - path.length) <= tolerance, name + ": moved and turned");
    CHECK_MESSAGE(std::abs(reordered.length - path.length) <= 1e-12 * (path.length + scene_size(p)), name + ": reordered");
    const double wraps_scaled = static_cast<double>(std::max(path.arcs.size(), large.arcs.size()) + 1);
    CHECK_MESSAGE(std::abs(large.length - s * path.length) <= 2.0 * pi * wraps_scaled * (s * path.slack + large.slack) + 1e-12 * s * path.length,
                  name + ": scaled");
    check_path(q, moved, name + " moved");
  }
}

// (f) The proofs: the way round a circle longer than vmax tf though the straight distance is not;
// no proof with a little more time, from a moving obstacle, or without a speed limit; no path.
void test_proofs() {
  Problem p;
  p.obstacles = {{0.0, 0.0, 1.0}};
  p.start.head<2>() = Vector2d(-2.0, 0.0);
  p.goal.head<2>() = Vector2d(2.0, 0.0);
  p.vmax = 1.0;
  const double around = around_one(2.0, 1.0);  // 4.5113 m, the straight distance 4 m
  p.tf = 0.5 * (4.0 + around);
  // The straight distance and the limits prove nothing (the proofs may hold this one, none other).
  for (const Hint& h : detail::infeasibility_proofs(p)) CHECK(h.code == HintCode::shortest_path_exceeds_vmax_tf);
  const std::optional<Hint> proof = detail::shortest_path_proof(p);
  CHECK(proof && proof->code == HintCode::shortest_path_exceeds_vmax_tf && is_proof(proof->code));
  if (proof) {
    CHECK_NEAR(proof->value, around / p.vmax, 1e-8);
    CHECK(proof->message.find("tf must be at least 4.5113 s") != std::string::npos);
  }
  p.tf = around / p.vmax * (1.0 + 1e-6);
  CHECK(!detail::shortest_path_proof(p));
  p.tf = around / p.vmax * (1.0 - 1e-6);
  CHECK(detail::shortest_path_proof(p).has_value());
  Problem moving = p;
  moving.obstacles[0].vx = 0.1;  // left out: only the straight distance counts
  CHECK(!detail::shortest_path_proof(moving));
  Problem growing = p;
  growing.obstacles[0].growth = 0.1;  // kept at its radius at t = 0
  CHECK(detail::shortest_path_proof(growing).has_value());
  Problem unlimited = p;
  unlimited.vmax = no_limit;
  CHECK(!detail::shortest_path_proof(unlimited));

  // The start boxed in by four walls: no path, for any tf and any vmax.
  Problem boxed = unlimited;
  boxed.obstacles.clear();
  boxed.walls = {{-3, -1, -1, -1, 0.05}, {-1, -1, -1, 1, 0.05}, {-1, 1, -3, 1, 0.05}, {-3, 1, -3, -1, 0.05}};
  const std::optional<Hint> none = detail::shortest_path_proof(boxed);
  CHECK(none && none->code == HintCode::no_path && is_proof(none->code) && std::isnan(none->value));
  CHECK(to_string(HintCode::no_path) == "no_path" && to_string(HintCode::shortest_path_exceeds_vmax_tf) == "shortest_path_exceeds_vmax_tf");
  boxed.walls.pop_back();  // open on the left
  CHECK(!detail::shortest_path_proof(boxed));

  // A feasible floor proves nothing: its tf exceeds the witness's stop-and-go time.
  for (int seed = 0; seed < cases(8); ++seed) {
    CHECK(!detail::shortest_path_proof(floors::maze(seed).problem));
    CHECK(!detail::shortest_path_proof(floors::warehouse(seed).problem));
  }
}

// (g) The proof decides as the search does, where a cheap bound on the way (round clusters of
// overlapping circles, no walls, no bounds) may spare the search: over fields of many overlapping
// circles and tf each side of the search's least, a proof exactly where the search's way is longer
// than vmax tf.
void test_proofs_in_clutter() {
  int proven = 0, spared = 0;
  for (int seed = 0; seed < cases(200); ++seed) {
    floors::Random random(1000 + seed);
    Problem p;
    p.robot_radius = random.below(2) == 0 ? 0.0 : random.uniform(0.0, 0.05);
    const int circles = 8 + static_cast<int>(random.below(57));
    for (int k = 0; k < circles; ++k) p.obstacles.push_back({random.uniform(0.0, 1.0), random.uniform(0.0, 1.0), random.uniform(0.02, 0.09)});
    p.start.head<2>() = free_point(random, p, 1e-3);
    p.goal.head<2>() = free_point(random, p, 1e-3);
    const ShortestPath path = detail::shortest_path(p);
    if (!path.found) continue;
    const double factor[] = {0.99, 1.0 + 1e-6, 1.01, 1.1, 1.5, 3.0, 10.0};
    p.vmax = 1.0;
    p.tf = path.length * factor[seed % 7];
    const bool longer = path.length > p.vmax * p.tf * (1.0 + 1e-9) + path.slack;
    const std::optional<Hint> proof = detail::shortest_path_proof(p);
    CHECK_MESSAGE(proof.has_value() == longer, "clutter " + std::to_string(seed) + ": the proof as the search decides");
    proven += longer;
    spared += !longer;
  }
  std::printf("proofs in clutter: %d proven, %d not\n", proven, spared);
  CHECK(proven > 0 && spared > proven);
}

// The polyline: from start to goal through the path's points, every chord within the error of its arc.
void test_polyline() {
  Problem p;
  p.obstacles = {{0.0, 0.0, 1.0}, {3.0, 0.5, 0.8}};
  p.start.head<2>() = Vector2d(-3.0, 0.1);
  p.goal.head<2>() = Vector2d(6.0, 0.0);
  const ShortestPath path = detail::shortest_path(p);
  check_path(p, path, "polyline");
  for (double error : {1e-1, 1e-3, 1e-6}) {
    const std::vector<Vector2d> line = path.polyline(error);
    CHECK(line.front() == path.points.front() && line.back() == path.points.back());
    double length = 0.0, worst = 0.0;
    for (std::size_t k = 1; k < line.size(); ++k) {
      length += (line[k] - line[k - 1]).norm();
      const Vector2d middle = 0.5 * (line[k] + line[k - 1]);
      double off = inf;  // the chord's middle from the path: from the nearest arc or segment
      for (const detail::PathArc& arc : path.arcs) off = std::min(off, point_arc(middle, arc));
      for (std::size_t m = 0; m + 1 < path.points.size(); m += 2) off = std::min(off, point_segment(middle, path.points[m], path.points[m + 1]));
      worst = std::max(worst, off);
    }
    CHECK(worst <= error * (1.0 + 1e-9));
    CHECK(length <= path.length * (1.0 + 1e-12) && length >= path.length * (1.0 - 2.0 * error));
  }
  bool refused = false;
  try {
    path.polyline(0.0);
  } catch (const InvalidInput& e) {
    refused = e.field() == "max_chord_error";
  }
  CHECK(refused);
}

}  // namespace

int main() {
  test_random_fields();
  test_floors();
  test_straight();
  test_closed_forms();
  test_invariance();
  test_proofs();
  test_proofs_in_clutter();
  test_polyline();
  return check::report();
}
