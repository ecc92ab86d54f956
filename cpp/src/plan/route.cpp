#include "route.hpp"

#include "distance_bound.hpp"
#include "portable_math.hpp"
#include "shortest_path.hpp"

#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/chebyshev.hpp>
#include <omnitraj/trajectory/cost.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace omnitraj::detail {
namespace {

// The way is kept this part of the smallest grown shape's radius off the shapes, where it can be:
// a first trajectory on the shapes' very edge starts at the boundary of the feasible set.
constexpr double way_margin = 0.25;
// Refining the durations: at most this many steps, each moving time by exp(-step_size (d - mean))
// with d a piece's relative cost sensitivity.
constexpr int refine_steps = 3;
constexpr double step_size = 0.2;
// The fewest iterations a refinement is given (a first solve from anchors may converge in fewer).
constexpr int min_refine_iterations = 20;
// Where a position weight dragged the first solve through walls: the items within this many piece
// lengths of each piece's stretch enter its NLP (a wider set, a larger QP).
constexpr double wide_reach = 3.0;
// Points of the way each piece's cheapest first trajectory passes through.
constexpr int anchors_per_piece = 8;

bool is_static(const Obstacle& o) { return !o.moves(); }

// The smallest radius a static shape keeps the robot's centre from it [m] (infinity: none).
double smallest_radius(const Problem& p) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : p.obstacles)
    if (is_static(o)) smallest = std::min(smallest, o.radius + p.robot_radius);
  for (const Wall& w : p.walls) smallest = std::min(smallest, w.clearance + p.robot_radius);
  return smallest;
}

// The way: the shortest path of the problem with every shape grown by a margin, or without it
// where the margin closes the way.
ShortestPath way_of(const Problem& problem) {
  const double smallest = smallest_radius(problem);
  if (std::isfinite(smallest)) {
    Problem widened = problem;
    widened.robot_radius += way_margin * smallest;
    const bool fits = !widened.bounds || ((*widened.bounds)(0) + 2.0 * widened.robot_radius < (*widened.bounds)(2) &&
                                          (*widened.bounds)(1) + 2.0 * widened.robot_radius < (*widened.bounds)(3));
    if (fits) {
      ShortestPath way = shortest_path(widened);
      if (way.found) return way;
    }
  }
  return shortest_path(problem);
}

// The way as a sequence of elements by arc length: its straight segments and its arcs, with its
// point at s [m] along it and the radius of its curve there.
class Way {
 public:
  explicit Way(const ShortestPath& path) {
    for (std::size_t k = 0; 2 * k + 1 < path.points.size(); ++k) {
      add({path.points[2 * k], path.points[2 * k + 1], Eigen::Vector2d::Zero(), 0.0, 0.0, 0.0});
      if (k < path.arcs.size()) {
        const PathArc& arc = path.arcs[k];
        add({path.points[2 * k + 1], path.points[2 * k + 2], arc.centre, arc.radius, arc.from, arc.sweep});
      }
    }
  }
  double length() const { return ends_.back(); }
  std::size_t elements() const { return elements_.size(); }
  // Where element k ends [m along the way].
  double end(std::size_t k) const { return ends_[k]; }
  Eigen::Vector2d at(double s) const {
    const auto [k, into] = locate(s);
    const Element& e = elements_[k];
    if (e.radius == 0.0) {
      const double span = (e.b - e.a).norm();
      return span > 0.0 ? Eigen::Vector2d(e.a + (into / span) * (e.b - e.a)) : e.a;
    }
    const double angle = e.from + (e.sweep > 0.0 ? 1.0 : -1.0) * into / e.radius;
    return e.centre + e.radius * Eigen::Vector2d(portable::cos(angle), portable::sin(angle));
  }
  Eigen::Vector2d direction(double s) const {
    const double h = 1e-6 * std::max(length(), 1e-300);
    const Eigen::Vector2d d = at(std::min(s + h, length())) - at(std::max(s - h, 0.0));
    return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
  }
  // The radius of the way's curve at s (infinity on a straight segment).
  double curve_radius(double s) const {
    const double r = elements_[locate(s).first].radius;
    return r > 0.0 ? r : std::numeric_limits<double>::infinity();
  }

 private:
  struct Element {
    Eigen::Vector2d a, b, centre;
    double radius, from, sweep;
  };
  void add(const Element& e) {
    const double length = e.radius > 0.0 ? e.radius * std::abs(e.sweep) : (e.b - e.a).norm();
    if (!(length > 0.0) && !elements_.empty()) return;  // a way of no length keeps its one element
    elements_.push_back(e);
    ends_.push_back((ends_.empty() ? 0.0 : ends_.back()) + length);
  }
  std::pair<std::size_t, double> locate(double s) const {
    const std::size_t k =
        std::min(static_cast<std::size_t>(std::lower_bound(ends_.begin(), ends_.end(), s) - ends_.begin()), elements_.size() - 1);
    const double begin = k > 0 ? ends_[k - 1] : 0.0;
    return {k, std::clamp(s - begin, 0.0, ends_[k] - begin)};
  }
  std::vector<Element> elements_;
  std::vector<double> ends_;
};

// A timing of the way, s(t): the speed the robot can keep along it (below vmax and, on a curve of
// radius r, sqrt(a r) with a part of amax for the sideways acceleration), reached and left with a
// part of amax from the boundary speeds along the way (a forward and a backward pass), then slowed
// or hastened uniformly to take tf.
class Timing {
 public:
  Timing(const Way& way, const Problem& p) : s_(samples + 1), t_(samples + 1, 0.0) {
    const double length = way.length();
    const double vmax = p.vmax != no_limit ? p.vmax : std::numeric_limits<double>::infinity();
    const double amax = p.amax != no_limit ? p.amax : std::numeric_limits<double>::infinity();
    std::vector<double> v(samples + 1);
    for (int i = 0; i <= samples; ++i) {
      s_[i] = length * i / samples;
      v[i] = std::min(0.9 * vmax, std::sqrt(lateral * amax * way.curve_radius(s_[i])));
    }
    v.front() = std::min(v.front(), std::max(0.0, p.start.tail<2>().dot(way.direction(0.0))));
    v.back() = std::min(v.back(), std::max(0.0, p.goal.tail<2>().dot(way.direction(length))));
    const double ds = length / samples, along = tangential * amax;
    for (int i = 1; i <= samples; ++i) v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * along * ds));
    for (int i = samples - 1; i >= 0; --i) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * along * ds));
    for (double& speed : v)
      if (!std::isfinite(speed)) speed = length / p.tf;  // neither limit set: a constant speed
    for (int i = 1; i <= samples; ++i) {
      const double mean = 0.5 * (v[i - 1] + v[i]);
      t_[i] = t_[i - 1] + (mean > 0.0 ? ds / mean : 0.0);
    }
    const double total = t_.back();
    for (int i = 0; i <= samples; ++i) t_[i] = total > 0.0 ? t_[i] * p.tf / total : p.tf * i / samples;
  }
  // Arc length [m] at time t [s], and the time at arc length s.
  double s_at(double t) const { return interpolate(t_, s_, t); }
  double t_at(double s) const { return interpolate(s_, t_, s); }

 private:
  static constexpr int samples = 400;
  // The parts of amax the timing leaves to the curves' sideways acceleration and to speeding up.
  static constexpr double lateral = 0.7, tangential = 0.5;
  static double interpolate(const std::vector<double>& from, const std::vector<double>& to, double x) {
    if (x <= from.front()) return to.front();
    if (x >= from.back()) return to.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(from.begin(), from.end(), x) - from.begin());
    const double span = from[k] - from[k - 1];
    return to[k - 1] + (span > 0.0 ? (x - from[k - 1]) / span : 0.0) * (to[k] - to[k - 1]);
  }
  std::vector<double> s_, t_;
};

// A static item as a segment from a to b (a circle: its centre twice) and the radius it keeps the
// robot's centre off it [m]; none for a moving obstacle, which may come anywhere.
struct StaticShape {
  Eigen::Vector2d a, b;
  double radius;
};
std::optional<StaticShape> static_shape(const Problem& problem, ConstraintKind kind, int index) {
  if (kind == ConstraintKind::obstacle) {
    const Obstacle& o = problem.obstacles[index];
    if (!is_static(o)) return std::nullopt;
    const Eigen::Vector2d c(o.x, o.y);
    return StaticShape{c, c, problem.robot_radius + o.radius};
  }
  const Wall& w = problem.walls[index];
  return StaticShape{Eigen::Vector2d(w.x1, w.y1), Eigen::Vector2d(w.x2, w.y2), problem.robot_radius + w.clearance};
}

// Whether the item comes within `reach` [m] of a stretch of the way (a polyline of its points),
// its radius and the robot's included; a moving obstacle always may.
bool near_stretch(const Problem& problem, const std::vector<Eigen::Vector2d>& stretch, ConstraintKind kind, int index,
                  double reach) {
  const std::optional<StaticShape> shape = static_shape(problem, kind, index);
  if (!shape) return true;
  const Eigen::Vector2d a = shape->a, b = shape->b;
  const double radius = shape->radius;
  const Wall item{a(0), a(1), b(0), b(1), 0.0};
  for (std::size_t j = 1; j < stretch.size(); ++j) {
    // The distance between two segments is at one of the four end points' distances to the other.
    const Eigen::Vector2d p = stretch[j - 1], q = stretch[j];
    const Wall piece{p(0), p(1), q(0), q(1), 0.0};
    const double d = std::min({(p - item.nearest(p)).norm(), (q - item.nearest(q)).norm(), (a - piece.nearest(a)).norm(),
                               (b - piece.nearest(b)).norm()});
    const bool crossing = ((q - p).x() * (a - p).y() - (q - p).y() * (a - p).x()) *
                              ((q - p).x() * (b - p).y() - (q - p).y() * (b - p).x()) < 0.0 &&
                          ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) *
                              ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) < 0.0;
    if (crossing || d < radius + reach) return true;
  }
  return false;
}

// Whether item `index` of `kind` (a static obstacle or a wall) may come within `reach` [m] of the
// piece (a bound that cannot clear it); a moving obstacle always may.
bool may_come_near(const Problem& problem, const Trajectory& piece, ConstraintKind kind, int index, double reach) {
  const std::optional<StaticShape> shape = static_shape(problem, kind, index);
  if (!shape) return true;
  const Eigen::Vector2d a = shape->a, b = shape->b;
  const double radius = shape->radius;
  return !stays_farther(piece.x_chebyshev(0), piece.y_chebyshev(0), piece.x_chebyshev(1), piece.y_chebyshev(1), a, b,
                        radius + reach);
}

// Adds to near[k] the items piece k of the trajectory comes within `reach` of (its exact closest
// approach, in its time window) that it does not hold yet; whether any was added.
bool add_near_items(const Problem& problem, const Trajectory& trajectory, std::vector<Items>& near, double reach) {
  const std::vector<Trajectory> pieces = trajectory.pieces();
  const Eigen::VectorXd knots = trajectory.knots();
  bool added = false;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const std::vector<ConstraintSpec> specs = constraint_specs(time_window(problem, knots(k), pieces[k].duration()));
    for (const ConstraintSpec& spec : specs) {
      const bool obstacle = spec.kind == ConstraintKind::obstacle;
      if (!obstacle && spec.kind != ConstraintKind::wall) continue;
      std::vector<int>& held = obstacle ? near[k].obstacles : near[k].walls;
      if (std::find(held.begin(), held.end(), spec.index) != held.end()) continue;
      if (!may_come_near(problem, pieces[k], spec.kind, spec.index, reach)) continue;
      // d^2 - r^2 < (r + reach)^2 - r^2: within reach.
      const double r = std::sqrt(spec.scale);
      if (constraint_minimum(spec, pieces[k]).value < reach * (2.0 * r + reach)) {
        held.push_back(spec.index);
        std::sort(held.begin(), held.end());
        added = true;
      }
    }
  }
  return added;
}

// The cost's sensitivity to each piece's duration at its path's shape, relative to the mean
// piece's cost: d J_k / d ln T_k = J_position - J_speed - 3 J_acceleration (time scaled by 1 + e
// scales speeds by 1 / (1 + e), accelerations by its square, and the integral's dt by it).
std::vector<double> duration_sensitivities(const Problem& problem, const Trajectory& trajectory) {
  Problem position = problem, speed = problem, acceleration = problem;
  position.Q.bottomRightCorner<2, 2>().setZero();
  position.Q.topRightCorner<2, 2>().setZero();
  position.Q.bottomLeftCorner<2, 2>().setZero();
  position.R.setZero();
  speed.Q.topLeftCorner<2, 2>().setZero();
  speed.Q.topRightCorner<2, 2>().setZero();
  speed.Q.bottomLeftCorner<2, 2>().setZero();
  speed.R.setZero();
  acceleration.Q.setZero();
  const std::vector<Trajectory> pieces = trajectory.pieces();
  std::vector<double> out;
  double total = 0.0;
  for (const Trajectory& piece : pieces) {
    out.push_back(trajectory_cost(position, piece) - trajectory_cost(speed, piece) - 3.0 * trajectory_cost(acceleration, piece));
    total += trajectory_cost(problem, piece);
  }
  const double mean = std::max(std::abs(total) / static_cast<double>(pieces.size()), 1e-300);
  for (double& d : out) d /= mean;
  return out;
}

// The trajectory's pieces given new durations, each keeping its shape in its own normalized time.
Trajectory retimed(const Trajectory& trajectory, const std::vector<double>& durations) {
  std::vector<Trajectory> pieces = trajectory.pieces();
  for (std::size_t k = 0; k < pieces.size(); ++k)
    pieces[k] = Trajectory::from_chebyshev(pieces[k].x_chebyshev(), pieces[k].y_chebyshev(), durations[k]);
  return Trajectory::from_pieces(std::move(pieces));
}

}  // namespace

std::optional<Route> plan_route(const Problem& problem, double reach_factor) {
  const ShortestPath path = way_of(problem);
  if (!path.found) return std::nullopt;
  const Way way(path);
  const Timing timing(way, problem);
  const double tf = problem.tf, length = way.length();
  // The knots: automatic, where the way's elements (its straight segments and its arcs) meet,
  // those shorter than a twentieth of the mean joined to the next; a count given, at equal times.
  std::vector<double> knots{0.0};
  if (problem.segments == Problem::automatic_segments) {
    const double shortest = 0.05 * length / static_cast<double>(way.elements());
    for (std::size_t k = 0; k + 1 < way.elements() && static_cast<int>(knots.size()) < Problem::max_segments; ++k)
      if (way.end(k) - timing.s_at(knots.back()) >= shortest && length - way.end(k) >= shortest)
        knots.push_back(timing.t_at(way.end(k)));
    if (knots.size() == 1) knots.push_back(0.5 * tf);  // a straight way: two pieces
  } else {
    for (int k = 1; k < problem.segments; ++k) knots.push_back(tf * k / problem.segments);
  }
  knots.push_back(tf);
  const int count = static_cast<int>(knots.size()) - 1;
  Route route;
  double before = 0.0;
  for (int k = 0; k < count; ++k) {
    // The durations sum to tf exactly: the last one takes the rounding.
    route.durations.push_back(k + 1 < count ? knots[k + 1] - knots[k] : tf - before);
    before += route.durations.back();
  }
  // Anchors along each piece's stretch, and the items within reach_factor piece lengths of it.
  const double reach = reach_factor * length / count;
  route.near.resize(count);
  for (int k = 0; k < count; ++k) {
    std::vector<Eigen::Vector2d> stretch;
    for (int j = 0; j <= anchors_per_piece; ++j) {
      const double t = knots[k] + (knots[k + 1] - knots[k]) * j / anchors_per_piece;
      stretch.push_back(way.at(timing.s_at(t)));
      if (j < anchors_per_piece && (k > 0 || j > 0)) route.anchors.emplace_back(t / tf, stretch.back());
    }
    for (std::size_t i = 0; i < problem.obstacles.size(); ++i)
      if (near_stretch(problem, stretch, ConstraintKind::obstacle, static_cast<int>(i), reach))
        route.near[k].obstacles.push_back(static_cast<int>(i));
    for (std::size_t i = 0; i < problem.walls.size(); ++i)
      if (near_stretch(problem, stretch, ConstraintKind::wall, static_cast<int>(i), reach))
        route.near[k].walls.push_back(static_cast<int>(i));
  }
  return route;
}

LocalSolve solve_route(const Problem& problem, const Options& options, const Trajectory* guess, Deadline deadline) {
  const auto begun = std::chrono::steady_clock::now();
  std::optional<Route> route = plan_route(problem);
  if (!route) {  // the proofs report no way; a straight start shows the violations
    Problem one = problem;
    one.segments = 1;
    ReducedNlp nlp(one, options.minima_per_constraint);
    LocalSolve s;
    s.z = nlp.unconstrained_optimum();
    s.result.status = Status::no_solution_found;
    s.result.trajectory = nlp.trajectory(s.z);
    s.result.cost = nlp.cost(s.z);
    s.result.certificate = certify(problem, s.result.trajectory);
    s.result.message = "no way round the static shapes";
    return s;
  }
  std::vector<double> durations = route->durations;
  std::vector<Items> near = route->near;
  const double reach = 0.5 * shortest_path(problem).length / static_cast<double>(durations.size());
  // The pieces' NLP from a start; its items exchanged until the certificate of the whole holds or
  // nothing more comes near.
  const auto solve_pieces = [&](std::optional<Trajectory> from, const Options& settings, const Problem& weighed) {
    LocalSolve s;
    int iterations = 0;
    for (;;) {
      ReducedNlp nlp(weighed, durations, near, settings.minima_per_constraint);
      s = solve_local(settings, nlp, {from ? nlp.from_trajectory(*from) : nlp.through_points(route->anchors)},
                      guess ? Start::guess : Start::route, deadline);
      iterations += s.result.iterations;
      const bool converged = s.result.status == Status::solved || s.result.status == Status::uncertified;
      if (!converged || s.result.success() || std::chrono::steady_clock::now() >= deadline) break;
      if (!add_near_items(problem, s.result.trajectory, near, reach)) break;
      from = s.result.trajectory;
    }
    s.result.iterations = iterations;
    return s;
  };
  LocalSolve best = solve_pieces(guess ? std::optional<Trajectory>(*guess) : std::nullopt, options, problem);
  int iterations = best.result.iterations;
  // A position weight pulls the pieces toward the start, through walls the way went round, which the
  // pieces' NLP does not hold yet: where that failed, each piece holds the items within wide_reach
  // of its stretch, and the route solved without the position weight (speed and acceleration only)
  // starts the problem's own cost. Its set-up and solves outlast what is left where less is left
  // than the first solve took.
  const auto now = std::chrono::steady_clock::now();
  if (!best.result.success() && problem.Q.topLeftCorner<2, 2>().cwiseAbs().maxCoeff() > 0.0 && now + (now - begun) < deadline) {
    Problem speeds = problem;
    speeds.Q.topLeftCorner<2, 2>().setZero();
    speeds.Q.topRightCorner<2, 2>().setZero();
    speeds.Q.bottomLeftCorner<2, 2>().setZero();
    const std::vector<Items> kept = near;
    near = plan_route(problem, wide_reach)->near;
    // Its larger NLP is the SQP's: Ipopt's set-up of it alone can outlast a short budget.
    Options wide = options;
    if (wide.engine == Engine::automatic) wide.engine = Engine::sqp;
    LocalSolve bare = solve_pieces(std::nullopt, wide, speeds);
    iterations += bare.result.iterations;
    if (bare.result.success() && std::chrono::steady_clock::now() < deadline) {
      LocalSolve tried = solve_pieces(bare.result.trajectory, wide, problem);
      iterations += tried.result.iterations;
      if (tried.result.success()) best = std::move(tried);
    }
    if (!best.result.success()) near = kept;
  }
  best.result.iterations = iterations;
  // A refinement starts at the last optimum, retimed: where it needs more iterations than the
  // route's first solve took, it is wandering, and the optimum in hand is kept (no fallback to
  // Ipopt for what is only a better cost).
  Options refine = options;
  refine.max_iterations = std::min(options.max_iterations, std::max(iterations, min_refine_iterations));
  if (refine.engine == Engine::automatic) refine.engine = Engine::sqp;
  for (int step = 0; step < refine_steps && best.result.success() && std::chrono::steady_clock::now() < deadline; ++step) {
    const std::vector<double> sensitivity = duration_sensitivities(problem, best.result.trajectory);
    double mean = 0.0;
    for (double d : sensitivity) mean += d / static_cast<double>(sensitivity.size());
    std::vector<double> next = durations;
    double sum = 0.0;
    for (std::size_t k = 0; k < next.size(); ++k) sum += next[k] *= std::exp(-step_size * (sensitivity[k] - mean));
    double before = 0.0;  // the durations sum to tf exactly: the last one takes the rounding
    for (std::size_t k = 0; k + 1 < next.size(); ++k) before += next[k] *= problem.tf / sum;
    next.back() = problem.tf - before;
    const std::vector<double> kept = durations;
    durations = std::move(next);
    LocalSolve tried = solve_pieces(retimed(best.result.trajectory, durations), refine, problem);
    iterations += tried.result.iterations;
    if (!tried.result.success() || !(tried.result.cost < best.result.cost)) {
      durations = kept;
      break;
    }
    best = std::move(tried);
  }
  best.result.iterations = iterations;
  best.multipliers.resize(0);  // of the last NLP's slots, whose pieces may have changed
  return best;
}

}  // namespace omnitraj::detail
