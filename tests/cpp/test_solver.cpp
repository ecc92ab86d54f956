// omnitraj::solve end to end: the paper's scenarios, active speed and acceleration limits, the
// certificate against dense sampling, and the validation of every input field.

#include <cmath>

#include "check.hpp"

#include <omnitraj/omnitraj.hpp>

#include <Eigen/Core>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace omnitraj;
using Eigen::VectorXd;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// The margin of one constraint at time t, from the trajectory's own evaluation (not the
// certificate's polynomials): d^2 - r^2, vmax^2 - |v|^2 or amax^2 - |a|^2, as ConstraintMargin.
double margin_at(const Problem& p, const Trajectory& t, const ConstraintMargin& c, double time) {
  switch (c.kind) {
    case ConstraintKind::obstacle: {
      const Obstacle& o = p.obstacles[c.index];
      return (t.position(time) - Eigen::Vector2d(o.x, o.y)).squaredNorm() - o.radius * o.radius;
    }
    case ConstraintKind::velocity: return p.vmax * p.vmax - t.velocity(time).squaredNorm();
    case ConstraintKind::acceleration: return p.amax * p.amax - t.acceleration(time).squaredNorm();
  }
  return 0.0;
}

// The certificate agrees with dense sampling (20001 times) of the returned trajectory: its exact
// minimum is no higher than any sample (up to rounding, 1e-12 of the scale), and no lower than
// the sampled minimum by more than sampling can miss: with spacing h = tf / 20000 the sampled
// minimum overshoots by at most |g''| h^2 / 8, well below 1e-6 of the scale for these paths.
// It also reports every constraint of the problem, once, and the value at its reported time.
void check_certificate(const Problem& p, const Result& r) {
  const Certificate& cert = r.certificate;
  const std::size_t expected = p.obstacles.size() + (p.vmax != no_limit) + (p.amax != no_limit);
  CHECK(cert.constraints.size() == expected);
  constexpr int samples = 20001;
  for (const ConstraintMargin& c : cert.constraints) {
    double sampled = inf;
    for (int i = 0; i < samples; ++i) sampled = std::min(sampled, margin_at(p, r.trajectory, c, p.tf * i / (samples - 1)));
    CHECK(c.margin <= sampled + 1e-12 * c.scale);
    CHECK(sampled - c.margin <= 1e-6 * c.scale);
    CHECK(c.time >= 0.0 && c.time <= p.tf);
    CHECK_NEAR(margin_at(p, r.trajectory, c, c.time), c.margin, 1e-12 * c.scale);
  }
  // The boundary conditions, from the trajectory itself.
  const Trajectory& t = r.trajectory;
  const double size = problem_size(p);
  CHECK((t.position(0.0) - p.start.head<2>()).norm() <= 1e-9 * size);
  CHECK((t.velocity(0.0) - p.start.tail<2>()).norm() * p.tf <= 1e-9 * size);
  CHECK((t.position(p.tf) - p.goal.head<2>()).norm() <= 1e-9 * size);
  CHECK((t.velocity(p.tf) - p.goal.tail<2>()).norm() * p.tf <= 1e-9 * size);
  CHECK(cert.boundary_error <= 1e-9);
  // The reported cost is the trajectory's.
  CHECK_NEAR(r.cost, trajectory_cost(p, t), 1e-10 * r.cost);
  CHECK(r.success() == (r.status == Status::solved));
  if (r.success()) CHECK(cert.feasible());
}

void print(const char* what, const Result& r) {
  std::printf("%s: %s, J = %.8f, %d iterations, %.3f s\n", what, to_string(r.status).c_str(), r.cost, r.iterations,
              r.solve_time);
}

const ConstraintMargin* find(const Certificate& c, const std::string& name) {
  for (const ConstraintMargin& m : c.constraints)
    if (m.name == name) return &m;
  return nullptr;
}

// ---- the paper's scenarios ----

void test_paper_scenarios() {
  // Scenario 1 measured J = 2.06632, scenario 2 J = 2.08425: both the cheaper below-right class
  // (docs/paper-notes.md: about 2.066 and 2.084). A local solver is not promised the global optimum, so the
  // bounds accept the published above-left class too (2.08173, 2.22226: its exact local optima,
  // plus 0.01 of slack) but no worse local optimum, and never below the unconstrained optimum.
  const double bound[3] = {0.0, 2.09, 2.23};
  Problem free_problem = paper_scenario(1).problem;
  free_problem.obstacles.clear();
  free_problem.vmax = free_problem.amax = no_limit;
  const double unconstrained = solve(free_problem).cost;  // 1.89737 for degree 4
  for (int number = 1; number <= 2; ++number) {
    const PaperScenario s = paper_scenario(number);
    const Result r = solve(s.problem);
    print(number == 1 ? "scenario 1" : "scenario 2", r);
    CHECK(r.status == Status::solved);
    CHECK(r.certificate.feasible());
    CHECK(r.cost <= bound[number]);
    CHECK(r.cost >= unconstrained);
    CHECK(r.iterations > 0);
    CHECK(r.solve_time > 0.0);
    CHECK(!r.message.empty());
    CHECK(r.trajectory.degree() == 4);
    CHECK(r.trajectory.duration() == 3.0);
    check_certificate(s.problem, r);
    // Some obstacle is touched: the optimum lies on the constraint boundary, not inside.
    CHECK(r.certificate.worst() != nullptr && std::abs(r.certificate.worst()->relative_margin()) <= 1e-8);
  }
}

void test_published_starting_points() {
  // docs/paper-notes.md: from the published coefficients a local solve must stay in the published class and
  // land on its exact local optimum, (a4, b4) = (-0.03448, 0.01657), J = 2.08173 (scenario 1) and
  // (-0.03673, 0.02918), J = 2.22226 (scenario 2). Those are printed to 4-5 digits, hence 1e-4 on
  // J and 2e-5 on (a4, b4); the published (rounded, slightly infeasible) a4, b4 are within 0.002.
  const double J[3] = {0.0, 2.08173, 2.22226};
  const double a4[3] = {0.0, -0.03448, -0.03673}, b4[3] = {0.0, 0.01657, 0.02918};
  for (int number = 1; number <= 2; ++number) {
    const PaperScenario s = paper_scenario(number);
    const Result r = solve(s.problem, Options{}, Trajectory(s.published_x, s.published_y, s.problem.tf));
    print(number == 1 ? "scenario 1 from the published solution" : "scenario 2 from the published solution", r);
    CHECK(r.status == Status::solved);
    CHECK_NEAR(r.cost, J[number], 1e-4);
    CHECK_NEAR(r.trajectory.x_coeffs()(4), s.published_x(4), 0.002);
    CHECK_NEAR(r.trajectory.y_coeffs()(4), s.published_y(4), 0.002);
    CHECK_NEAR(r.trajectory.x_coeffs()(4), a4[number], 2e-5);
    CHECK_NEAR(r.trajectory.y_coeffs()(4), b4[number], 2e-5);
    check_certificate(s.problem, r);
    // The published class is the costlier one: the default solve is at least as good.
    CHECK(solve(s.problem).cost <= r.cost + 1e-9);
  }
}

// A constraint's margin at tau from the trajectory's Chebyshev series (what the certificate
// works from) by Clenshaw's recurrence in long double, ~2000 times more precise than double and
// independent of the certificate's expanded constraint polynomials.
long double margin_ld(const Problem& p, const Trajectory& t, const ConstraintMargin& c, long double tau) {
  const int k = c.kind == ConstraintKind::obstacle ? 0 : c.kind == ConstraintKind::velocity ? 1 : 2;
  const auto evaluate = [&](const Eigen::Ref<const VectorXd>& series) {
    const long double s = 2.0L * tau - 1.0L;
    long double b1 = 0.0L, b2 = 0.0L;
    for (Eigen::Index j = series.size() - 1; j >= 1; --j) {
      const long double b0 = series(j) + 2.0L * s * b1 - b2;
      b2 = b1;
      b1 = b0;
    }
    long double chain = 1.0L;  // d^k/dt^k = tf^-k d^k/dtau^k
    for (int j = 0; j < k; ++j) chain /= p.tf;
    return (series(0) + s * b1 - b2) * chain;
  };
  long double x = evaluate(t.x_chebyshev(k)), y = evaluate(t.y_chebyshev(k));
  if (k == 0) {
    const Obstacle& o = p.obstacles[c.index];
    x -= o.x;
    y -= o.y;
    return x * x + y * y - static_cast<long double>(o.radius) * o.radius;
  }
  const long double limit = k == 1 ? p.vmax : p.amax;
  return limit * limit - x * x - y * y;
}

// The minimum over [0, 1] in long double: 20001 samples, each discrete local minimum refined by
// golden section to 1e-15 in tau. Sampling can only overestimate a minimum, refinement removes that.
long double minimum_ld(const Problem& p, const Trajectory& t, const ConstraintMargin& c) {
  constexpr int samples = 20001;
  std::vector<long double> v(samples);
  for (int i = 0; i < samples; ++i) v[i] = margin_ld(p, t, c, static_cast<long double>(i) / (samples - 1));
  long double best = std::min(v.front(), v.back());
  for (int i = 1; i + 1 < samples; ++i) {
    if (v[i] > v[i - 1] || v[i] > v[i + 1]) continue;
    long double a = static_cast<long double>(i - 1) / (samples - 1), b = static_cast<long double>(i + 1) / (samples - 1);
    const long double ratio = 0.6180339887498948482L;
    while (b - a > 1e-15L) {
      const long double c1 = b - ratio * (b - a), c2 = a + ratio * (b - a);
      if (margin_ld(p, t, c, c1) < margin_ld(p, t, c, c2)) b = c2; else a = c1;
    }
    best = std::min(best, margin_ld(p, t, c, 0.5L * (a + b)));
  }
  return best;
}

void test_global_search() {
  // docs/paper-notes.md: passing below-right is the cheaper class (about 2.066 and 2.084); a global search
  // must find it. Measured 2.06632 and 2.08425, the local default's values: 1e-4 on J is the
  // precision docs/paper-notes.md gives them to. Its list of optima is sorted, cheapest first, and for
  // scenario 1 holds the published class too (2.08173), which the bound does not prune there.
  const double cheapest[3] = {0.0, 2.06632, 2.08425};
  for (int number = 1; number <= 2; ++number) {
    const PaperScenario s = paper_scenario(number);
    Options o;
    o.search = Search::global;
    const Result r = solve(s.problem, o);
    print(number == 1 ? "scenario 1, global search" : "scenario 2, global search", r);
    CHECK(r.status == Status::solved);
    CHECK_NEAR(r.cost, cheapest[number], 1e-4);
    CHECK(r.cost <= solve(s.problem).cost + 1e-9);
    CHECK(!r.optima.empty());
    bool sorted = true;
    for (std::size_t i = 1; i < r.optima.size(); ++i) sorted &= r.optima[i - 1].cost <= r.optima[i].cost;
    CHECK(sorted);
    if (!r.optima.empty()) CHECK_NEAR(r.optima.front().cost, r.cost, 1e-12 * r.cost);
    if (number == 1) {
      bool published = false;
      for (const LocalOptimum& optimum : r.optima) published |= std::abs(optimum.cost - 2.08173) <= 1e-4;
      CHECK(published);
    }
    check_certificate(s.problem, r);
  }
}

// ---- active limits ----

void test_speed_limit_active() {
  // From (0, 0) to (1, 1) at rest in tf = 2.2 s, degree 6: unconstrained, the peak speed is 0.9414
  // (measured); vmax = 0.9 cuts it, and the rest-to-rest average speed sqrt(2) / 2.2 = 0.643 leaves
  // a degree-6 path room to flatten its profile, so the limit must be met with equality.
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 2.2;
  p.degree = 6;
  const Result free_result = solve(p);
  CHECK(peak_norm(free_result.trajectory, 1) > 0.94);
  p.vmax = 0.9;
  const Result r = solve(p);
  print("speed limit 0.9 (tf = 2.2, degree 6)", r);
  CHECK(r.status == Status::solved);
  const ConstraintMargin* v = find(r.certificate, "velocity");
  CHECK(v != nullptr);
  if (v) CHECK(std::abs(v->relative_margin()) <= 1e-8);
  CHECK_NEAR(peak_norm(r.trajectory, 1), 0.9, 1e-8);
  CHECK(r.cost > free_result.cost);  // the limit binds, so it costs
  check_certificate(p, r);

  // vmax = +infinity is the same as no limit: no velocity constraint at all.
  p.vmax = inf;
  const Result unlimited = solve(p);
  CHECK(unlimited.status == Status::solved);
  CHECK(find(unlimited.certificate, "velocity") == nullptr);
  CHECK_NEAR(unlimited.cost, free_result.cost, 1e-12 * free_result.cost);
}

void test_acceleration_limit_active() {
  // Same motion in tf = 2 s, degree 8: unconstrained, the peak acceleration is 2.533 (measured);
  // amax = 2 must bind. (Degree 4 could not meet it at all: a rest-to-rest quartic over this
  // distance needs |a| >= 6 sqrt(2) / tf^2 = 2.12 at one of its ends.)
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 2.0;
  p.degree = 8;
  const Result free_result = solve(p);
  CHECK(peak_norm(free_result.trajectory, 2) > 2.5);
  p.amax = 2.0;
  const Result r = solve(p);
  print("acceleration limit 2.0 (tf = 2, degree 8)", r);
  CHECK(r.status == Status::solved);
  const ConstraintMargin* a = find(r.certificate, "acceleration");
  CHECK(a != nullptr);
  if (a) CHECK(std::abs(a->relative_margin()) <= 1e-8);
  CHECK_NEAR(peak_norm(r.trajectory, 2), 2.0, 1e-8);
  CHECK(r.cost > free_result.cost);
  check_certificate(p, r);

  // Both limits and the obstacles of scenario 1, degree 6: amax = 1 binds (measured 2.08197).
  PaperScenario s = paper_scenario(1);
  s.problem.degree = 6;
  s.problem.amax = 1.0;
  const Result both = solve(s.problem);
  print("scenario 1, degree 6, amax = 1", both);
  CHECK(both.status == Status::solved);
  const ConstraintMargin* b = find(both.certificate, "acceleration");
  if (b) CHECK(std::abs(b->relative_margin()) <= 1e-8);
  check_certificate(s.problem, both);
}

void test_infeasible_limit() {
  // sqrt(2) m in 1 s cannot be done at 1 m/s: the average speed alone is 1.41. The solver must
  // say so, not claim a solution; the returned trajectory is the least violating one it found.
  Problem p;
  p.goal << 1.0, 1.0, 0.0, 0.0;
  p.tf = 1.0;
  p.vmax = 1.0;
  const Result r = solve(p);
  print("infeasible speed limit", r);
  CHECK(r.status != Status::solved);
  CHECK(!r.success());
  CHECK(!r.certificate.feasible());
  CHECK(peak_norm(r.trajectory, 1) >= std::sqrt(2.0) * (1.0 - 1e-12));  // no path beats the average
  // Options::diagnose (on by default) names the reason: the distance exceeds vmax tf.
  bool hinted = false;
  for (const Hint& h : r.hints) {
    std::printf("  hint %s: %s\n", to_string(h.code).c_str(), h.message.c_str());
    hinted |= h.code == HintCode::distance_exceeds_vmax_tf;
  }
  CHECK(hinted);
  check_certificate(p, r);
}

// The paper's scenario 1 at higher degrees. Every degree up to the library's maximum is accepted,
// and a degree-n polynomial can be any lower-degree one, so each must solve, at no more than the
// degree-4 bound. And the certificate, which the library calls exact up to max_degree, must agree
// with the long double minima of the same trajectory: never claim more margin than there is by
// over 1e-10 of the scale (a tenth of the 1e-9 that feasible() forgives), and so give the same
// feasible() verdict as the exact minima. (With monomial coefficients, before the Chebyshev
// basis, this failed from degree 9 on: uncertified and max_iterations solves, certificates off
// by up to 8e-6.)
// OMNITRAJ_QUICK (set by the sanitizer run, where every solve is ~20x slower) keeps a few degrees.
void test_scenario_one_higher_degrees() {
  int solved = 0, tried = 0;
  const std::vector<int> all{5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 20, 24, 32}, quick{5, 12, 32};
  for (int degree : std::getenv("OMNITRAJ_QUICK") ? quick : all) {
    ++tried;
    PaperScenario s = paper_scenario(1);
    s.problem.degree = degree;
    const Result r = solve(s.problem);
    const ConstraintMargin* worst = r.certificate.worst();
    std::printf("  scenario 1, degree %2d: %-15s J = %.6f, %4d iterations, worst %s %.3g\n", degree,
                to_string(r.status).c_str(), r.cost, r.iterations, worst ? worst->name.c_str() : "-",
                worst ? worst->relative_margin() : 0.0);
    double optimism = 0.0;  // (certificate - exact) / scale, at its largest
    bool exactly_feasible = r.certificate.boundary_error <= 1e-9;
    for (const ConstraintMargin& c : r.certificate.constraints) {
      const long double exact = minimum_ld(s.problem, r.trajectory, c);
      const double difference = static_cast<double>((c.margin - exact) / c.scale);
      optimism = std::max(optimism, difference);
      exactly_feasible &= exact / c.scale >= -1e-9L;
      if (std::abs(difference) > 1e-10)
        std::printf("    %s: certificate %.9e at t = %.6f, exact %.9e (%+.2g of the scale)\n", c.name.c_str(), c.margin,
                    c.time, static_cast<double>(exact), difference);
    }
    const bool ok = r.status == Status::solved && r.cost <= 2.09;
    if (ok) ++solved;
    CHECK(ok);
    CHECK(optimism <= 1e-10);
    if (r.certificate.feasible() != exactly_feasible)
      std::printf("    certificate says %s, the exact minima say %s\n", r.certificate.feasible() ? "feasible" : "infeasible",
                  exactly_feasible ? "feasible" : "infeasible");
    CHECK(r.certificate.feasible() == exactly_feasible);
  }
  std::printf("scenario 1 at degrees 5..32: %d of %d solved\n", solved, tried);
}

// Moving the whole problem (start, goal, obstacles) and the trajectory by a vector changes no
// distance, so no margin. With Q weighting only the velocities, the cost is translation invariant
// too, and so is the solve. Coordinates of hundreds of metres are ordinary for a mobile robot;
// what rounding allows: positions of size L keep ~eps L absolute accuracy, which moves
// (d^2 - r^2) / r^2 by ~2 d eps L / r^2, below 1e-11 for L = 1e4, d ~ r = 0.1.
void test_translation_invariance() {
  PaperScenario s = paper_scenario(1);
  s.problem.Q = Eigen::Vector4d(0.0, 0.0, 1.0, 1.0).asDiagonal();
  const Result r = solve(s.problem);
  CHECK(r.status == Status::solved);
  for (double shift : {10.0, 100.0, 1000.0, 10000.0}) {
    Problem moved = s.problem;
    moved.start.head<2>() += Eigen::Vector2d::Constant(shift);
    moved.goal.head<2>() += Eigen::Vector2d::Constant(shift);
    for (Obstacle& o : moved.obstacles) {
      o.x += shift;
      o.y += shift;
    }
    VectorXd x = r.trajectory.x_coeffs(), y = r.trajectory.y_coeffs();
    x(0) += shift;
    y(0) += shift;
    const Certificate here = r.certificate, there = certify(moved, Trajectory(x, y, moved.tf));
    double difference = 0.0;
    for (std::size_t i = 0; i < here.constraints.size(); ++i)
      difference = std::max(difference, std::abs(here.constraints[i].relative_margin() - there.constraints[i].relative_margin()));
    std::printf("translated by %g: certificate margins move by %.3g (relative)%s\n", shift, difference,
                there.feasible() == here.feasible() ? "" : ", feasible() flips");
    CHECK(difference <= 1e-10);
    CHECK(there.feasible() == here.feasible());
    // Solving the moved problem is certified by margins that are really there, and (where the
    // solve's own rounding stays small, up to 100 m) lands on the same optimum.
    const Result solved_there = solve(moved);
    std::printf("  solved at +%g: %s, J = %.10f (unmoved %.10f)\n", shift, to_string(solved_there.status).c_str(),
                solved_there.cost, r.cost);
    CHECK(solved_there.status == Status::solved);
    if (shift <= 100.0) CHECK_NEAR(solved_there.cost, r.cost, 1e-8 * r.cost);
    for (const ConstraintMargin& c : solved_there.certificate.constraints) {
      const double exact = static_cast<double>(minimum_ld(moved, solved_there.trajectory, c) / c.scale);
      if (c.relative_margin() - exact > 1e-10)
        std::printf("    %s certified at %.10g, exactly %.10g\n", c.name.c_str(), c.relative_margin(), exact);
      CHECK(c.relative_margin() - exact <= 1e-10);
    }
  }
}

// ---- validation ----

// Runs solve() and expects InvalidInput naming `field`; prints what happened otherwise.
void expect_invalid(const char* what, const Problem& p, const Options& o, const std::string& field) {
  std::string got = "no exception";
  try {
    solve(p, o);
  } catch (const InvalidInput& e) {
    got = e.field();
    if (e.field() == field) {
      // The message reads "field: reason".
      CHECK(std::string(e.what()).rfind(field + ": ", 0) == 0);
      CHECK(!e.reason().empty());
      ++check::passed;
      return;
    }
  } catch (const std::exception& e) {
    got = std::string("another exception: ") + e.what();
  }
  std::printf("  %s: expected InvalidInput(%s), got %s\n", what, field.c_str(), got.c_str());
  ++check::failed;
}

void test_validation() {
  const Problem base = paper_scenario(1).problem;  // valid: obstacles, both limits
  const Options none;
  const auto problem_case = [&](const char* what, const std::function<void(Problem&)>& change, const std::string& field) {
    Problem p = base;
    change(p);
    expect_invalid(what, p, none, field);
  };
  const auto options_case = [&](const char* what, const std::function<void(Options&)>& change, const std::string& field) {
    Options o;
    change(o);
    expect_invalid(what, base, o, field);
  };

  problem_case("tf = 0", [](Problem& p) { p.tf = 0.0; }, "tf");
  problem_case("tf < 0", [](Problem& p) { p.tf = -1.0; }, "tf");
  problem_case("tf NaN", [](Problem& p) { p.tf = nan; }, "tf");
  problem_case("tf inf", [](Problem& p) { p.tf = inf; }, "tf");
  problem_case("degree 3", [](Problem& p) { p.degree = 3; }, "degree");
  problem_case("degree 33", [](Problem& p) { p.degree = 33; }, "degree");
  problem_case("radius 0", [](Problem& p) { p.obstacles[1].radius = 0.0; }, "obstacles[1].radius");
  problem_case("radius < 0", [](Problem& p) { p.obstacles[0].radius = -0.1; }, "obstacles[0].radius");
  problem_case("radius NaN", [](Problem& p) { p.obstacles[2].radius = nan; }, "obstacles[2].radius");
  for (const char* limit : {"vmax", "amax"}) {
    const auto set = [limit](Problem& p, double value) { (std::string(limit) == "vmax" ? p.vmax : p.amax) = value; };
    problem_case((std::string(limit) + " = 0").c_str(), [&](Problem& p) { set(p, 0.0); }, limit);
    problem_case((std::string(limit) + " = -1").c_str(), [&](Problem& p) { set(p, -1.0); }, limit);
    problem_case((std::string(limit) + " NaN").c_str(), [&](Problem& p) { set(p, nan); }, limit);
    problem_case((std::string(limit) + " = -inf").c_str(), [&](Problem& p) { set(p, -inf); }, limit);
  }
  problem_case("Q non-symmetric", [](Problem& p) { p.Q(0, 1) = 0.5; }, "Q");
  problem_case("Q not PSD", [](Problem& p) { p.Q(2, 2) = -0.1; }, "Q");
  problem_case("Q NaN", [](Problem& p) { p.Q(3, 3) = nan; }, "Q");
  problem_case("R singular", [](Problem& p) { p.R(1, 1) = 0.0; }, "R");
  problem_case("R indefinite", [](Problem& p) { p.R << 1.0, 2.0, 2.0, 1.0; }, "R");
  problem_case("R non-symmetric", [](Problem& p) { p.R(0, 1) = 0.3; }, "R");
  problem_case("start x NaN", [](Problem& p) { p.start(0) = nan; }, "start");
  problem_case("start vy NaN", [](Problem& p) { p.start(3) = nan; }, "start");
  problem_case("goal vx inf", [](Problem& p) { p.goal(2) = inf; }, "goal");
  problem_case("goal y NaN", [](Problem& p) { p.goal(1) = nan; }, "goal");
  problem_case("obstacle centre NaN", [](Problem& p) { p.obstacles[0].x = nan; }, "obstacles[0]");
  problem_case("obstacle centre inf", [](Problem& p) { p.obstacles[1].y = inf; }, "obstacles[1]");
  // Finite but beyond the magnitudes whose squares and tf powers stay representable (problem.hpp).
  problem_case("tf 1e-300", [](Problem& p) { p.tf = 1e-300; }, "tf");
  problem_case("tf 1e308", [](Problem& p) { p.tf = 1e308; }, "tf");
  problem_case("start x 1e300", [](Problem& p) { p.start(0) = 1e300; }, "start");
  problem_case("goal vy -1e10", [](Problem& p) { p.goal(3) = -1e10; }, "goal");
  problem_case("vmax 1e300", [](Problem& p) { p.vmax = 1e300; }, "vmax");
  problem_case("amax 1e-300", [](Problem& p) { p.amax = 1e-300; }, "amax");
  problem_case("radius 1e-200", [](Problem& p) { p.obstacles[0].radius = 1e-200; }, "obstacles[0].radius");
  problem_case("radius 1e10", [](Problem& p) { p.obstacles[0].radius = 1e10; }, "obstacles[0].radius");
  problem_case("obstacle centre 1e300", [](Problem& p) { p.obstacles[2].x = 1e300; }, "obstacles[2]");
  problem_case("R 1e300", [](Problem& p) { p.R *= 1e300; }, "R");

  options_case("tolerance = 0", [](Options& o) { o.tolerance = 0.0; }, "tolerance");
  options_case("tolerance < 0", [](Options& o) { o.tolerance = -1e-8; }, "tolerance");
  options_case("tolerance NaN", [](Options& o) { o.tolerance = nan; }, "tolerance");
  options_case("max_iterations < 0", [](Options& o) { o.max_iterations = -1; }, "max_iterations");
  options_case("verbosity 13", [](Options& o) { o.verbosity = 13; }, "verbosity");
  options_case("minima_per_constraint 0", [](Options& o) { o.minima_per_constraint = 0; }, "minima_per_constraint");
  options_case("search_threads < 0", [](Options& o) { o.search_threads = -1; }, "search_threads");
  options_case("degree_tolerance 0", [](Options& o) { o.degree_tolerance = 0.0; }, "degree_tolerance");
  options_case("degree_tolerance NaN", [](Options& o) { o.degree_tolerance = nan; }, "degree_tolerance");
  options_case("max_auto_degree below degree", [](Options& o) {
    o.auto_degree = true;
    o.max_auto_degree = 3;
  }, "max_auto_degree");
  options_case("max_auto_degree 33", [](Options& o) {
    o.auto_degree = true;
    o.max_auto_degree = 33;
  }, "max_auto_degree");

  // Guesses: coefficients in ascending powers of t, checked against the problem (degree 4).
  const auto guess_case = [&](const char* what, const VectorXd& x, const VectorXd& y, const std::string& field) {
    std::string got = "no exception";
    try {
      validate_guess(x, y, base);
    } catch (const InvalidInput& e) {
      got = e.field();
    }
    if (got != field) std::printf("  %s: expected InvalidInput(%s), got %s\n", what, field.c_str(), got.c_str());
    CHECK(got == field);
  };
  VectorXd with_nan = VectorXd::Zero(5), huge = VectorXd::Zero(5);
  with_nan(4) = nan;
  huge(4) = 1e300;
  guess_case("initial_x too long", VectorXd::Zero(6), VectorXd::Zero(5), "initial_x");  // at most degree + 1
  guess_case("initial_y too long", VectorXd::Zero(5), VectorXd::Zero(7), "initial_y");
  guess_case("lengths differ", VectorXd::Zero(5), VectorXd::Zero(3), "initial_y");
  guess_case("initial_x NaN", with_nan, VectorXd::Zero(5), "initial_x");
  guess_case("initial_y 1e300", VectorXd::Zero(5), huge, "initial_y");
  guess_case("a valid guess", VectorXd::Zero(3), VectorXd::Zero(3), "no exception");
  std::string field_of_guess = "no exception";
  try {
    solve(base, none, Trajectory(huge, VectorXd::Zero(5), base.tf));
  } catch (const InvalidInput& e) {
    field_of_guess = e.field();
  }
  CHECK(field_of_guess == "initial_x");

  // The edges of the domains are accepted: degree 4 and 32, vmax = amax = +inf, Q = 0 (PSD),
  // max_iterations = 0, and a start exactly on an obstacle's circle.
  const auto accepted = [&](const char* what, const Problem& p, const Options& o) {
    bool ok = true;
    try {
      validate(p);
      validate(o, p);
    } catch (const InvalidInput& e) {
      ok = false;
      std::printf("  %s: unexpected InvalidInput(%s)\n", what, e.what());
    }
    CHECK(ok);
  };
  Problem p = base;
  p.degree = Problem::max_degree;
  accepted("degree 32", p, none);
  p = base;
  p.vmax = inf;
  p.amax = inf;
  accepted("limits +inf", p, none);
  p = base;
  p.Q.setZero();
  accepted("Q = 0", p, none);
  Options zero_iterations;
  zero_iterations.max_iterations = 0;
  accepted("max_iterations 0", base, zero_iterations);
  p = base;
  p.start.head<2>() << 0.3, 0.3;  // on obstacle 0's circle, centre (0.3, 0.4), r = 0.1
  accepted("start on a circle", p, none);
  p = base;
  p.tf = Problem::max_tf;
  p.vmax = Problem::min_magnitude;
  p.amax = Problem::max_magnitude;
  p.obstacles[0].radius = Problem::min_magnitude;
  accepted("magnitudes at their bounds", p, none);
  Options many_minima;
  many_minima.minima_per_constraint = 1000000;  // more than a degree-2n polynomial has: padding
  accepted("minima_per_constraint 10^6", base, many_minima);

  // solve_many names the problem; paper_scenario rejects unknown numbers.
  std::vector<Problem> many = {base, base};
  many[1].tf = -2.0;
  std::string field;
  try {
    solve_many(many);
  } catch (const InvalidInput& e) {
    field = e.field();
  }
  CHECK(field == "problems[1].tf");
  field.clear();
  try {
    paper_scenario(3);
  } catch (const InvalidInput& e) {
    field = e.field();
  }
  CHECK(field == "number");
}

// ---- infeasibility proven from the data, before any solve ----

// Each case is infeasible for every degree, and says why: Status::infeasible, no Ipopt iteration,
// a proof hint of the expected code (and value), the least-violating trajectory with its certificate.
void test_infeasibility_proofs() {
  const Problem base = paper_scenario(1).problem;  // r = 0.1, vmax = 1, amax = 1.5, tf = 3
  struct Case {
    const char* what;
    std::function<void(Problem&)> change;
    HintCode code;
    double value;  // NaN: not checked
  };
  const std::vector<Case> cases = {
      {"start inside obstacle 0", [](Problem& p) { p.start.head<2>() << 0.3, 0.35; }, HintCode::start_inside_obstacle, 0.0},
      {"goal inside obstacle 2", [](Problem& p) { p.goal.head<2>() << 0.65, 0.75; }, HintCode::goal_inside_obstacle, 2.0},
      {"start inside obstacle 0 grown by the robot",
       [](Problem& p) {
         p.start.head<2>() << 0.3, 0.25;  // 0.15 from the centre: outside r = 0.1, inside r + 0.1
         p.robot_radius = 0.1;
       },
       HintCode::start_inside_obstacle, 0.0},
      {"start speed 1.2 > vmax", [](Problem& p) { p.start(2) = 1.2; }, HintCode::endpoint_speed_exceeds_vmax, 1.2},
      {"distance sqrt 2 > vmax tf", [](Problem& p) { p.tf = 1.2; }, HintCode::distance_exceeds_vmax_tf, std::sqrt(2.0)},
      {"rest to rest beyond amax",
       [](Problem& p) {
         p.vmax = no_limit;
         p.tf = 1.5;  // needs 2 sqrt(sqrt 2 / 1.5) = 1.94 s
       },
       HintCode::rest_to_rest_exceeds_amax, 2.0 * std::sqrt(std::sqrt(2.0) / 1.5)},
      {"moving start: vmax and amax together fall short",
       [](Problem& p) {
         p.start.tail<2>() << -0.5, -0.5;  // moving away from the goal
         p.tf = 2.5;
       },
       HintCode::motion_exceeds_limits, nan},
      {"start acceleration above amax",
       [](Problem& p) {
         p.degree = 5;
         p.start_acceleration = Eigen::Vector2d(2.0, 0.0);
       },
       HintCode::endpoint_acceleration_exceeds_amax, 2.0},
  };
  for (const Case& c : cases) {
    Problem p = base;
    c.change(p);
    const Result r = solve(p);
    const Hint* proof = nullptr;
    for (const Hint& h : r.hints)
      if (h.code == c.code) proof = &h;
    std::printf("  %s: %s, %d iterations, %.2f ms: %s\n", c.what, to_string(r.status).c_str(), r.iterations, 1e3 * r.solve_time,
                proof ? proof->message.c_str() : "no proof");
    CHECK_MESSAGE(r.status == Status::infeasible && r.iterations == 0 && proof != nullptr, c.what);
    if (proof && !std::isnan(c.value)) CHECK_NEAR(proof->value, c.value, 1e-12 * (1.0 + c.value));
    CHECK(r.certificate.constraints.size() == p.obstacles.size() + (p.vmax != no_limit) + (p.amax != no_limit));
  }
  // Not the other way round: a problem just inside the limits is not called infeasible.
  Problem close = base;
  close.amax = no_limit;
  close.obstacles.clear();  // with them the way round is longer than vmax tf, which is proven
  close.tf = std::sqrt(2.0) / base.vmax * 1.001;  // the distance at 99.9% of vmax tf: not proven
  CHECK(solve(close).status != Status::infeasible);
}

}  // namespace

int main() {
  test_paper_scenarios();
  test_published_starting_points();
  test_global_search();
  test_speed_limit_active();
  test_acceleration_limit_active();
  test_infeasible_limit();
  test_translation_invariance();
  test_validation();
  test_infeasibility_proofs();
  test_scenario_one_higher_degrees();
  return check::report();
}
