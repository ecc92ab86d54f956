#include <omnitraj/plan/planner.hpp>
#include <omnitraj/plan/solve.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>

#include "heading_plan.hpp"
#include "local_engine.hpp"
#include "portable_math.hpp"
#include "proofs.hpp"
#include "solve_validated.hpp"
#include "sqp.hpp"
#include "trajectory/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

namespace omnitraj {
namespace {

using Clock = std::chrono::steady_clock;

// SQP steps before a warm replan falls back to a cold solve: from a plan a control period old,
// Newton's method needs one to three; more means the world changed more than a warm start follows.
constexpr int sqp_iterations = 8;

// The options of a solve that must end by `until` (none: no limit).
Options until(Options options, Clock::time_point started, Clock::time_point end) {
  if (end != Clock::time_point::max())
    options.max_time = std::max(1e-6, std::chrono::duration<double>(end - started).count());
  return options;
}

// A fallback's options: until `end`, and no diagnosis, which would take half of a short budget;
// the goal's failure is the one whose reasons are reported.
Options fallback_options(const Options& options, Clock::time_point started, Clock::time_point end) {
  Options o = until(options, started, end);
  o.diagnose = false;
  return o;
}

// The time `share` of max_time after started (none: no limit).
Clock::time_point share_of(const Options& options, Clock::time_point started, double share) {
  const detail::Deadline end = detail::deadline_after(options.max_time, started);
  if (end == detail::Deadline::max()) return end;
  return started + std::chrono::duration_cast<Clock::duration>(share * (end - started));
}

// A trajectory on [0, min(horizon, its duration)]: what the evasive move is judged on.
Trajectory window(const Trajectory& t, double horizon) {
  if (t.duration() <= horizon || t.piece_count() > 1) return t;
  return Trajectory(t.x_coeffs(), t.y_coeffs(), horizon);
}

// The plan followed from `age` on: its tail, or where it has ended (a stop followed to its end) its
// end state continued at its velocity (Trajectory::state's convention; at rest after a stop) for
// `horizon` [s].
Trajectory remainder(const Trajectory& t, double age, double horizon) {
  if (age < t.duration()) return t.tail(age);
  const Eigen::Vector4d end = t.state(t.duration());
  return Trajectory(Eigen::Vector2d(end(0), end(2)), Eigen::Vector2d(end(1), end(3)), horizon);
}

// The problem of an evasive step from the stop's start over `horizon` [s], its end velocity to be
// set: an emergency, so the command may step (an evasive move followed before may have left the
// robot an acceleration beyond amax, from which every plan keeping it is proven infeasible), and
// where the robot has left the field's bounds (the proof of it stands) they yield to the shapes.
Problem emergency_step(const Problem& stop, double horizon) {
  Problem step = stop;
  step.tf = horizon;
  step.goal_acceleration.reset();
  step.start_acceleration.reset();
  const std::vector<Hint> proofs = detail::infeasibility_proofs(step);
  if (std::any_of(proofs.begin(), proofs.end(), [](const Hint& h) { return h.code == HintCode::start_out_of_bounds; }))
    step.bounds.reset();
  return step.heading ? detail::with_simple_heading(std::move(step), 0.0) : step;  // the heading coasts
}

// A result of the problem with the heading its problem planned (Heading::plan), and its cost.
void attach_heading(Result& r, const Problem& p) {
  if (!p.heading || !p.heading->plan || r.trajectory.heading_trajectory()) return;
  r.trajectory = r.trajectory.with_heading(p.heading->plan);
  r.cost += detail::heading_cost(p, *p.heading->plan);
}

// Plans the problem's heading for its tf (Heading::plan), from `guess` where given (the heading
// followed, advanced), with the rate the wheels leave; on failure, its result, the path's at rest.
std::optional<Result> plan_heading(Problem& p, const Options& options, const Trajectory* guess) {
  Result r = detail::solve_heading(p, p.heading->rate_limit(), options, guess, Clock::now());
  if (!r.success()) {
    r.message = "heading: " + r.message;
    r.trajectory = Trajectory(Eigen::Vector2d(p.start(0), 0.0), Eigen::Vector2d(p.start(1), 0.0), p.tf).with_heading(
        std::make_shared<const Trajectory>(r.trajectory));
    r.certificate = certify(p, r.trajectory);
    return r;
  }
  p.heading->plan = std::make_shared<const Trajectory>(r.trajectory);
  return std::nullopt;
}

// The step from the start over `horizon` [s] at the constant acceleration toward `heading` [rad]
// (the command steps to it) of amax, or less where vmax would be passed by the step's end: within
// both limits by construction, |v| being convex along the step.
Trajectory constant_step(const Problem& p, double heading, double horizon) {
  const Eigen::Vector2d v0 = p.start.tail<2>(), e(detail::portable::cos(heading), detail::portable::sin(heading));
  double a = p.amax;
  if (p.vmax != no_limit && (v0 + a * horizon * e).norm() > p.vmax) {
    // |v0 + s e| = vmax at its positive root s = a horizon (|v0| <= vmax: the proofs hold the start).
    const double b = v0.dot(e), c = v0.squaredNorm() - p.vmax * p.vmax;
    a = std::max(0.0, (-b + std::sqrt(std::max(0.0, b * b - c))) / horizon);
  }
  return Trajectory(Eigen::Vector3d(p.start(0), v0(0), 0.5 * a * e(0)), Eigen::Vector3d(p.start(1), v0(1), 0.5 * a * e(1)), horizon);
}

// The heading [rad] from the obstacle nearest the start (its edge, at t = 0) to the start.
double away_from_nearest(const Problem& p) {
  double away = 0.0, nearest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : p.obstacles) {
    const Eigen::Vector2d off = p.start.head<2>() - Eigen::Vector2d(o.x, o.y);
    if (const double gap = off.norm() - o.radius; gap < nearest) {
      nearest = gap;
      away = detail::portable::atan2(off(1), off(0));
    }
  }
  return away;
}

constexpr double two_pi = 2.0 * detail::portable::pi;

// The problem with its bounds widened, where the robot has left them (an evasive move took it
// there), to hold the start and the braking distance of its outward speed at half amax (a
// polynomial brakes more gently than the bang-bang least): the plans back are then not proven
// infeasible from where it is. Elsewhere the problem as given.
Problem around_start(const Problem& p) {
  if (!p.bounds) return p;
  const Eigen::Vector2d x = p.start.head<2>(), v = p.start.tail<2>();
  const auto braking = [&](double outward) { return outward > 0.0 && p.amax != no_limit ? outward * outward / p.amax : 0.0; };
  Eigen::Vector4d b = *p.bounds;
  for (int k = 0; k < 2; ++k) {
    if (x(k) - p.robot_radius < b(k)) b(k) = x(k) - p.robot_radius - braking(-v(k));
    if (x(k) + p.robot_radius > b(k + 2)) b(k + 2) = x(k) + p.robot_radius + braking(v(k));
  }
  Problem q = p;
  q.bounds = b;
  return q;
}

}  // namespace

Options Planner::default_options() {
  Options o;
  o.diagnose = false;
  o.max_time = 0.05;
  return o;
}

Planner::Planner(Options options) : options_(std::move(options)) {}

void Planner::reset() {
  following_.reset();
  last_success_.reset();
  multipliers_.resize(0);
  age_ = 0.0;
  started_ = false;
}

Problem Planner::stop_problem(const Problem& problem) {
  Problem stop = problem;
  stop.free_goal_position = true;
  stop.segments = 1;
  stop.goal.tail<2>().setZero();
  stop.goal_acceleration = Eigen::Vector2d::Zero();
  if (stop.degree < stop.min_degree()) stop.goal_acceleration.reset();
  const double speed = problem.start.tail<2>().norm();
  const double braking = problem.amax != no_limit ? 2.0 * speed / problem.amax : 0.0;
  stop.tf = std::min(problem.tf, std::max(stop_least, braking));
  // The heading comes to rest too, its rate braked evenly over the stop.
  return stop.heading ? detail::with_simple_heading(std::move(stop), -stop.heading->start_rate / stop.tf) : stop;
}

void Planner::adopt(Result result, Eigen::VectorXd multipliers) {
  if (result.success()) last_success_ = result;
  following_ = std::move(result);
  multipliers_ = std::move(multipliers);
  age_ = 0.0;
}

Result Planner::plan(const Problem& asked, double elapsed) {
  const auto started = Clock::now();
  if (!(std::isfinite(elapsed) && elapsed >= 0.0)) {
    detail::reject("elapsed", "must be finite and >= 0 [s] (got " + detail::format(elapsed) + ")");
    return detail::misuse_result();
  }
  validate(asked);
  if (detail::rejected()) return detail::misuse_result();
  Problem given = around_start(asked);
  const bool warm = following_ && started_ && age_ + elapsed < following_->trajectory.duration();
  const Clock::time_point goal_end = share_of(options_, started, goal_share);
  // The heading first, for the goal's tf, warm from the heading followed; the path then for it.
  std::optional<Result> heading_failed;
  if (given.heading && !given.heading->plan) {
    const std::shared_ptr<const Trajectory>& followed = following_ ? following_->trajectory.heading_trajectory() : nullptr;
    const std::optional<Trajectory> tail =
        warm && followed ? std::optional<Trajectory>(followed->tail(age_ + elapsed)) : std::nullopt;
    heading_failed = plan_heading(given, fallback_options(options_, started, goal_end), tail ? &*tail : nullptr);
  }
  Problem problem = given;
  // The command's continuity: start with the acceleration the robot has, where the degree allows.
  if (warm && !problem.start_acceleration && problem.degree > problem.min_degree())
    problem.start_acceleration = following_->trajectory.acceleration(age_ + elapsed);
  validate(problem);
  validate(options_, problem);
  if (detail::rejected()) return detail::misuse_result();  // the firmware profile's misuse: nothing changes
  if (started_) age_ += elapsed;
  started_ = true;

  const Options goal_options = until(options_, started, goal_end);
  detail::LocalSolve s;
  if (heading_failed) {
    s.result = std::move(*heading_failed);
  } else if (warm && detail::infeasibility_proofs(problem).empty()) {
    detail::ReducedNlp nlp(problem, options_.minima_per_constraint);
    const Eigen::VectorXd z0 = nlp.from_trajectory(following_->trajectory.tail(age_));
    const detail::Deadline deadline = detail::deadline_after(goal_options.max_time, started);
    if (options_.engine == Engine::ipopt) {
      s = detail::minimize(options_, nlp, z0, multipliers_, deadline);
    } else {
      s = detail::solve_sqp(options_, nlp, z0, multipliers_, sqp_iterations, deadline);
      s.result.engine = Engine::sqp;
    }
    s.result.start = Start::last_plan;
    // Not converged in a few steps: the world changed more than a warm start follows (or a
    // constraint's contact degenerated); the rest of the goal's budget goes to a cold solve of the
    // problem as given: the start acceleration filled in above takes free coefficients (a third of
    // them at degree 6), and the filled-in problem can fail where the given one solves.
    if (!s.result.success()) {
      const int iterations = s.result.iterations;
      s = detail::solve_validated(given, goal_options, nullptr, started);
      s.result.iterations += iterations;
    }
  } else {
    s = detail::solve_validated(given, goal_options, nullptr, started);
  }
  attach_heading(s.result, problem);
  Result result;
  if (s.result.success()) {
    result = s.result;
    adopt(std::move(s.result), std::move(s.multipliers));
  } else {
    result = fall_back(given, std::move(s.result), started, elapsed);
  }
  result.solve_time = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

Result Planner::fall_back(const Problem& given, Result goal, Clock::time_point started, double elapsed) {
  const Problem stop = stop_problem(given);
  const std::optional<Trajectory> tail =
      following_ ? std::optional<Trajectory>(remainder(following_->trajectory, age_, stop.tf)) : std::nullopt;
  const Trajectory* guess = tail ? &*tail : nullptr;
  // A proven infeasibility of the goal (a start inside a shape, out of bounds, too fast) would
  // prove the fallbacks from the same start infeasible too, or be about the goal alone (its position
  // inside a shape at tf, the way too long for tf): the slipped arrival and the stop try anyway.
  std::vector<Result> tried{std::move(goal)};
  const auto attempt = [&](const Problem& problem, double share, Rung rung) -> std::optional<Result> {
    const Clock::time_point now = Clock::now(), end = share_of(options_, started, share);
    if (now >= end) return std::nullopt;
    validate(problem);
    detail::LocalSolve s = detail::solve_validated(problem, fallback_options(options_, now, end), guess, now);
    attach_heading(s.result, problem);
    s.result.rung = rung;
    tried.push_back(s.result);
    if (!s.result.success()) return std::nullopt;
    adopt(s.result, Eigen::VectorXd());  // its slots are not the goal's
    return std::move(s.result);
  };
  Problem slipped = given;
  slipped.tf = std::min(Problem::max_tf, std::max(slip_factor * given.tf, given.tf + slip_least));
  if (slipped.heading) {  // the heading planned again for the later arrival
    slipped.heading->plan.reset();
    if (Clock::now() < share_of(options_, started, slip_share) &&
        plan_heading(slipped, fallback_options(options_, started, share_of(options_, started, slip_share)), nullptr))
      slipped.heading.reset();  // no heading fits: the rung is left out
  }
  if (std::optional<Result> r = slipped.heading || !given.heading ? attempt(slipped, slip_share, Rung::slipped) : std::nullopt)
    return std::move(*r);
  if (std::optional<Result> r = attempt(stop, stop_share, Rung::stop)) return std::move(*r);
  // Nothing keeps out of where the others may be by then (their growth): the goal, then a stop,
  // that keep out of where they are predicted; the steps below keep out of that too.
  Problem nominal = given;
  for (Obstacle& o : nominal.obstacles) o.growth = 0.0;
  const Problem nominal_stop = stop_problem(nominal);
  if (std::any_of(given.obstacles.begin(), given.obstacles.end(), [](const Obstacle& o) { return o.growth > 0.0; })) {
    if (std::optional<Result> r = attempt(nominal, nominal_goal_share, Rung::nominal_goal)) return std::move(*r);
    if (std::optional<Result> r = attempt(nominal_stop, nominal_stop_share, Rung::nominal_stop)) return std::move(*r);
  }
  // No stop: moves clear of every shape (without its growth) until the next replan (in `elapsed`,
  // the time since the last), each ending its step at full acceleration in one of step_directions headings, the end
  // point free: candidates for the evasive move, which such a step, certified over its own
  // horizon, wins against the failed solves (their least violating points enter shapes).
  if (elapsed > 0.0 && elapsed < stop.tf && given.amax != no_limit) {
    Problem step = emergency_step(nominal_stop, elapsed);
    const double away = away_from_nearest(given);
    for (int k = 0; k < step_directions; ++k) {
      const Clock::time_point now = Clock::now(), end = share_of(options_, started, step_share);
      if (now >= end) break;
      const int turn = (k + 1) / 2 * (k % 2 == 0 ? -1 : 1);  // 0, +1, -1, +2, -2, ...
      const double heading = away + two_pi * turn / step_directions;
      Eigen::Vector2d v = given.start.tail<2>() +
                          given.amax * elapsed * Eigen::Vector2d(detail::portable::cos(heading), detail::portable::sin(heading));
      if (given.vmax != no_limit && v.norm() > given.vmax) v *= given.vmax / v.norm();
      step.goal.tail<2>() = v;
      Result r = detail::solve_validated(step, fallback_options(options_, now, end), nullptr, now).result;
      attach_heading(r, step);
      const bool clear = r.success();
      tried.push_back(std::move(r));
      if (clear) break;
    }
    // Steps at constant acceleration toward the headings, within vmax and amax by construction and
    // each certified against the step's problem: whatever the solves' budget left, the robot has a
    // move it can make (a least violating point a little over a limit, once followed, would leave
    // every later plan proven infeasible).
    if (given.start.tail<2>().norm() <= given.vmax)
      for (int k = 0; k < step_directions; ++k) {
        Result r;
        r.trajectory = constant_step(given, away + two_pi * k / step_directions, elapsed);
        step.goal.tail<2>() = r.trajectory.velocity(elapsed);
        r.certificate = certify(step, r.trajectory);
        r.status = r.certificate.feasible() ? Status::solved : Status::uncertified;
        r.message = "a step at constant acceleration";
        attach_heading(r, step);
        tried.push_back(std::move(r));
      }
  }

  // Nothing certified: of the moves tried and the plan followed so far, the one that keeps out of
  // where the shapes are predicted until the next replan (without their growth: where a step
  // can), first among those within the robot's own limits (velocity and acceleration), then whose
  // exact certificate against the stop's world, over the stop's horizon, keeps the largest worst
  // margin.
  Problem shapes = stop;  // the moves are judged by the path's constraints: the headings are theirs
  shapes.heading.reset();
  Problem next = nominal_stop;
  next.heading.reset();
  next.tf = elapsed > 0.0 ? std::min(elapsed, stop.tf) : stop.tf;
  const auto clearance = [&](const Trajectory& t) {
    const Certificate c = certify(shapes, window(t, stop.tf));
    const bool within = std::all_of(c.constraints.begin(), c.constraints.end(), [](const ConstraintMargin& m) {
      return (m.kind != ConstraintKind::velocity && m.kind != ConstraintKind::acceleration) ||
             m.relative_margin() >= -feasibility_tolerance;
    });
    const Certificate until_next = certify(next, window(t, next.tf));
    const ConstraintMargin* soon = until_next.worst();
    return std::tuple(within, !soon || soon->relative_margin() >= -feasibility_tolerance,
                      c.worst() ? c.worst()->relative_margin() : std::numeric_limits<double>::infinity());
  };
  using Clearance = std::tuple<bool, bool, double>;
  constexpr Clearance none{false, false, -std::numeric_limits<double>::infinity()};
  const Clearance followed = tail ? clearance(*tail) : none;
  std::size_t best = 0;
  Clearance most = none;
  for (std::size_t i = 0; i < tried.size(); ++i)
    if (const Clearance c = clearance(tried[i].trajectory); c > most) {
      most = c;
      best = i;
    }
  if (tail && !(most > followed)) {
    tried.front().rung = Rung::last_success;
    return std::move(tried.front());
  }
  Result evasive = std::move(tried[best]);
  evasive.rung = Rung::evasive;
  adopt(evasive, Eigen::VectorXd());
  return evasive;
}

}  // namespace omnitraj
