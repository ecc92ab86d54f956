// Replanning: Trajectory::tail against direct evaluation, the dense QP against its KKT conditions
// over seeded random problems, and Planner on a moving scene (warm plans certified and equal to
// cold solves; last_success kept through a failing step).

#include "check.hpp"
#include "plan/dense_qp.hpp"

#include <omnitraj/omnitraj.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace omnitraj;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// tail(t0) is the same polynomial from t0: every derivative agrees at every time, relative to the
// derivative's size over the trajectory.
void test_tail() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int degree = 4 + trial % 12;
    const double tf = 0.5 + 9.5 * fraction(rng);
    VectorXd x(degree + 1), y(degree + 1);
    for (int k = 0; k <= degree; ++k) {
      x(k) = unit(rng) / std::pow(tf, k);
      y(k) = unit(rng) / std::pow(tf, k);
    }
    const Trajectory whole(x, y, tf);
    const double t0 = trial % 10 == 0 ? 0.0 : 0.999 * tf * fraction(rng);
    const Trajectory tail = whole.tail(t0);
    CHECK_NEAR(tail.duration(), tf - t0, 1e-12 * tf);
    CHECK((tail.state(0.0) - whole.state(t0)).norm() <= 1e-9 * (1.0 + whole.state(t0).norm()));
    for (int k = 0; k <= 3; ++k) {
      double size = 0.0, error = 0.0;
      for (int i = 0; i <= 20; ++i) {
        // Both times inside [0, tf] of their trajectory: past its end a trajectory coasts.
        const double t = std::min((tf - t0) * i / 20.0, tail.duration()), at = std::min(t0 + t, tf);
        size = std::max(size, whole.derivative(at, k).norm());
        error = std::max(error, (tail.derivative(t, k) - whole.derivative(at, k)).norm());
      }
      CHECK_MESSAGE(error <= 1e-9 * (1.0 + size), "tail, trial " + std::to_string(trial) + ", derivative " + std::to_string(k));
    }
  }
  const Trajectory t(VectorXd::Ones(5), VectorXd::Ones(5), 2.0);
  for (const double bad : {-0.1, 2.0, 3.0, std::nan("")}) {
    bool thrown = false;
    try {
      (void)t.tail(bad);
    } catch (const InvalidInput& e) {
      thrown = e.field() == "t0";
    }
    CHECK(thrown);
  }
}

// min 1/2 d'Wd + q'd, A d >= b over seeded random strictly convex QPs, feasible by construction:
// the solution meets stationarity, feasibility and complementarity, with multipliers >= 0.
void test_dense_qp() {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 12, m = trial % 40;
    MatrixXd G(n, n), A(m, n);
    VectorXd q(n), feasible(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) G(i, j) = normal(rng);
      q(i) = normal(rng);
      feasible(i) = normal(rng);
    }
    const MatrixXd W = G * G.transpose() + 0.1 * MatrixXd::Identity(n, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = normal(rng);
    // b at or below A times a feasible point: some constraints active there, the rest slack.
    VectorXd b = A * feasible;
    for (int i = 0; i < m; ++i) b(i) -= fraction(rng) < 0.3 ? 0.0 : fraction(rng);
    detail::DenseQp qp(n, m);
    const bool converged = qp.solve(W, q, A, b) == detail::QpStatus::solved;
    struct { bool converged; VectorXd d, multipliers; } s{converged, qp.d(), qp.multipliers()};
    CHECK_MESSAGE(s.converged, "dense QP converged, trial " + std::to_string(trial));
    if (!s.converged) continue;
    const double size = 1.0 + std::max({q.cwiseAbs().maxCoeff(), W.cwiseAbs().maxCoeff(), b.size() ? b.cwiseAbs().maxCoeff() : 0.0});
    const VectorXd slack = A * s.d - b;
    CHECK((W * s.d + q - A.transpose() * s.multipliers).cwiseAbs().maxCoeff() <= 1e-7 * size);
    if (m == 0) continue;
    CHECK(slack.minCoeff() >= -1e-8 * size);
    CHECK(s.multipliers.minCoeff() >= 0.0);
    CHECK(slack.cwiseProduct(s.multipliers).cwiseAbs().maxCoeff() <= 1e-7 * size);
  }
}

// A scene: from (0, 0) to (6, 2) in 6 s with three robots crossing at constant velocity; the robot
// follows each plan for 20 ms and plans again from that plan's state.
Problem scene(const Eigen::Vector4d& start, const Eigen::Vector2d& acceleration, double t, double tf) {
  Problem p;
  p.start = start;
  p.start_acceleration = acceleration;
  p.goal << 6.0, 2.0, 0.0, 0.0;
  p.tf = tf - t;
  p.degree = 7;
  p.vmax = 2.0;
  p.amax = 2.5;
  p.Q.diagonal() << 0.0, 0.0, 1.0, 1.0;
  p.robot_radius = 0.15;
  const double others[3][4] = {{2.0, -1.0, 0.1, 0.6}, {3.5, 3.5, -0.2, -0.7}, {5.0, -0.5, -0.3, 0.5}};
  for (const auto& o : others) {
    Obstacle obstacle;
    obstacle.x = o[0] + o[2] * t;
    obstacle.y = o[1] + o[3] * t;
    obstacle.radius = 0.2;
    obstacle.vx = o[2];
    obstacle.vy = o[3];
    p.obstacles.push_back(obstacle);
  }
  return p;
}

// The loop's budget: what is tested is which plans the ladder returns, not that they come within the
// default 50 ms, which a sanitizer's build on a loaded machine can exceed at the first, cold, plan.
Options unhurried() {
  Options o = Planner::default_options();
  o.max_time = 10.0;
  return o;
}

void test_planner_loop() {
  Planner planner(unhurried());
  CHECK(!planner.last_success());
  const double period = 0.02, tf = 6.0;
  Eigen::Vector4d state(0.0, 0.0, 0.0, 0.0);
  Eigen::Vector2d acceleration(0.0, 0.0);
  int sqp = 0;
  for (int step = 0; step < 50; ++step) {
    const double t = step * period;
    const Problem p = scene(state, acceleration, t, tf);
    const Result warm = planner.plan(p, step == 0 ? 0.0 : period);
    const Result cold = solve(p, unhurried());
    const std::string at = "plan " + std::to_string(step);
    CHECK_MESSAGE(warm.success() && warm.certificate.feasible(), at + ": warm plan certified");
    CHECK_MESSAGE(cold.success(), at + ": cold solve");
    if (!warm.success() || !cold.success()) break;
    // The same local optimum: the same cost, the same path.
    CHECK_MESSAGE(std::abs(warm.cost - cold.cost) <= 1e-6 * std::abs(cold.cost), at + ": warm cost = cold cost");
    double gap = 0.0;
    for (int i = 0; i <= 50; ++i) {
      const double s = p.tf * i / 50.0;
      gap = std::max(gap, (warm.trajectory.position(s) - cold.trajectory.position(s)).norm());
    }
    CHECK_MESSAGE(gap <= 1e-5, at + ": warm path = cold path");
    CHECK(planner.last_success() && planner.last_success()->trajectory.x_chebyshev() == warm.trajectory.x_chebyshev());
    CHECK(planner.age() == 0.0);
    sqp += warm.message.rfind("SQP", 0) == 0;
    // The executed piece: the plan's first 20 ms, certified against the obstacles' motion over it.
    Problem piece = p;
    piece.tf = period;
    piece.goal = warm.trajectory.state(period);
    piece.start_acceleration.reset();
    const Certificate c = certify(piece, Trajectory(warm.trajectory.x_coeffs(), warm.trajectory.y_coeffs(), period));
    CHECK_MESSAGE(c.feasible(), at + ": executed piece certified");
    state = warm.trajectory.state(period);
    acceleration = warm.trajectory.acceleration(period);
  }
  CHECK_MESSAGE(sqp >= 40, "warm plans by SQP: " + std::to_string(sqp) + " of 49");

  // A step whose goal is proven infeasible (inside an obstacle at tf, at every tf) falls back to a
  // certified stop from the same start: at rest at its end, wherever the stop's problem, the same
  // world over a short horizon, is met; the plan followed and the last success are the stop.
  Problem blocked = scene(state, acceleration, 1.0, tf);
  Obstacle on_goal;
  on_goal.x = 6.0;
  on_goal.y = 2.0;
  on_goal.radius = 0.3;
  blocked.obstacles.push_back(on_goal);
  const Result stop = planner.plan(blocked, period);
  CHECK(stop.success() && stop.rung == Rung::stop);
  const Problem stopping = Planner::stop_problem(blocked);
  CHECK(stopping.free_goal_position && stopping.tf < blocked.tf);
  CHECK(certify(stopping, stop.trajectory).feasible());
  CHECK(stop.trajectory.velocity(stop.trajectory.duration()).norm() <= 1e-9 * stopping.vmax);
  CHECK(planner.following() && planner.following()->rung == Rung::stop);
  CHECK(planner.last_success() && planner.last_success()->rung == Rung::stop);
  CHECK_NEAR(planner.age(), 0.0, 0.0);
  // The goal again, the obstacle gone: from the stop's tail, a plan to the goal.
  const Result next = planner.plan(scene(stop.trajectory.state(period), stop.trajectory.acceleration(period), 1.02, tf), period);
  CHECK(next.success() && next.rung == Rung::goal);
  CHECK_NEAR(planner.age(), 0.0, 0.0);

  // Nothing certifies (an obstacle on the robot itself: every rung from this start is proven
  // infeasible) and no move tried keeps more clearance than the plan followed: it goes on, the
  // age grows by the step, and the result says so.
  const Result kept = *planner.following();
  Problem engulfed = scene(kept.trajectory.state(period), kept.trajectory.acceleration(period), 1.04, tf);
  Obstacle on_robot;
  on_robot.x = engulfed.start(0);
  on_robot.y = engulfed.start(1);
  on_robot.radius = 0.3;
  engulfed.obstacles.push_back(on_robot);
  const Result failed = planner.plan(engulfed, period);
  CHECK(failed.status == Status::infeasible && failed.rung == Rung::last_success);
  CHECK(planner.following() && planner.following()->trajectory.x_chebyshev() == kept.trajectory.x_chebyshev());
  CHECK_NEAR(planner.age(), period, 1e-15);

  bool thrown = false;
  try {
    planner.plan(blocked, -1.0);
  } catch (const InvalidInput& e) {
    thrown = e.field() == "elapsed";
  }
  CHECK(thrown);
  planner.reset();
  CHECK(!planner.last_success());
}

}  // namespace

int main() {
  test_tail();
  test_dense_qp();
  test_planner_loop();
  return check::report();
}
