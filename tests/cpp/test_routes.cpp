// Routes of pieces (Problem::segments): over seeded mazes, warehouses and corridors, (a) every
// success certifies as a whole and piece by piece in its own time window, (b) the pieces join with
// position, velocity and acceleration continuous, (c) the boundary states hold; a wall of circles
// across a room is proven infeasible by the route when its way round is longer than vmax tf, and
// solved in pieces when tf allows it; one segment is the single polynomial it always was.

#include "check.hpp"
#include "floors.hpp"

#include <omnitraj/plan/solve.hpp>
#include <omnitraj/trajectory/certificate.hpp>
#include <omnitraj/trajectory/invalid_input.hpp>
#include <omnitraj/trajectory/paper.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

using namespace omnitraj;
using namespace floors;

namespace {

// OMNITRAJ_QUICK (set by the sanitizer run): one floor of each kind instead of four.
int cases(int count) { return std::getenv("OMNITRAJ_QUICK") ? 1 : count; }

// The state (position, velocity, acceleration) at t [s] of one polynomial, stacked.
Eigen::VectorXd state(const Trajectory& t, double at) {
  Eigen::VectorXd s(6);
  s << t.position(at), t.velocity(at), t.acceleration(at);
  return s;
}

// (a)-(c) for one route's result.
void check_route(const Problem& p, const Result& r, const std::string& name) {
  CHECK_MESSAGE(r.status == Status::solved, name + ": solved (" + r.message + ")");
  if (r.status != Status::solved) return;
  const Trajectory& t = r.trajectory;
  CHECK_MESSAGE(t.piece_count() >= 2, name + ": a route of pieces");
  CHECK_MESSAGE(r.certificate.feasible(), name + ": the whole certifies");
  CHECK_MESSAGE(certify(p, t).feasible(), name + ": certified again from the trajectory alone");
  const std::vector<Trajectory> pieces = t.pieces();
  const Eigen::VectorXd knots = t.knots();
  CHECK(static_cast<int>(pieces.size()) == t.piece_count() && knots.size() == t.piece_count() + 1);
  CHECK_NEAR(knots(knots.size() - 1), p.tf, 1e-12 * p.tf);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Trajectory& piece = pieces[k];
    CHECK_NEAR(knots(k + 1) - knots(k), piece.duration(), 1e-12 * p.tf);
    // The window keeps the route's start and goal: a piece's own ends are judged by the joins below.
    const Certificate own = certify(time_window(p, knots(k), piece.duration()), piece);
    const bool clear = std::all_of(own.constraints.begin(), own.constraints.end(), [](const ConstraintMargin& c) {
      return c.relative_margin() >= -feasibility_tolerance;
    });
    CHECK_MESSAGE(clear, name + ": piece " + std::to_string(k) + " keeps every margin in its window");
    if (k + 1 == pieces.size()) continue;
    const Eigen::VectorXd end = state(piece, piece.duration()), next = state(pieces[k + 1], 0.0);
    const double size = std::max(1.0, end.lpNorm<Eigen::Infinity>());
    CHECK_MESSAGE((end - next).lpNorm<Eigen::Infinity>() <= 1e-9 * size,
                  name + ": pieces " + std::to_string(k) + " and " + std::to_string(k + 1) + " join");
  }
  CHECK_MESSAGE((state(pieces.front(), 0.0).head<4>() - p.start).lpNorm<Eigen::Infinity>() <= 1e-9 * problem_size(p),
                name + ": the start state");
  CHECK_MESSAGE((state(pieces.back(), pieces.back().duration()).head<4>() - p.goal).lpNorm<Eigen::Infinity>() <=
                    1e-9 * problem_size(p),
                name + ": the goal state");
}

void test_floors() {
  Options options;
  options.max_time = 10.0;  // a bound on a failure's wait, not a timing: a route solves in 0.1-0.5 s
  for (int seed = 0; seed < cases(4); ++seed) {
    const std::vector<std::pair<std::string, Floor>> floors = {
        {"maze", maze(seed)}, {"warehouse", warehouse(seed)}, {"corridors", corridors(seed)}};
    for (auto [kind, f] : floors) {
      f.problem.degree = 6;
      f.problem.segments = Problem::automatic_segments;
      check_route(f.problem, solve(f.problem, options), kind + " " + std::to_string(seed));
    }
  }
}

// A room 10 m x 6 m crossed by a wall of overlapping circles with one gap at its top; the way
// round is about 2 m longer than the straight line.
Problem wall_of_circles(double tf) {
  Problem p;
  p.degree = 6;
  p.segments = Problem::automatic_segments;
  p.bounds = Eigen::Vector4d(0.0, 0.0, 10.0, 6.0);
  for (double y = 0.0; y < 4.5; y += 0.6) p.obstacles.push_back({5.0, y, 0.4});
  p.start << 2.0, 2.0, 0.0, 0.0;
  p.goal << 8.0, 2.0, 0.0, 0.0;
  p.vmax = p.amax = 1.0;
  p.tf = tf;
  return p;
}

void test_wall_of_circles() {
  // 6 m apart, the way round over the top about 8 m: 7 s at vmax = 1 m/s cannot reach the goal.
  const Problem closed = wall_of_circles(7.0);
  const Result proof = solve(closed);
  CHECK(proof.status == Status::infeasible);
  const bool route_proof = std::any_of(proof.hints.begin(), proof.hints.end(), [](const Hint& h) {
    return h.code == HintCode::shortest_path_exceeds_vmax_tf;
  });
  CHECK_MESSAGE(route_proof, "the route's length proves it");
  // With twice the least time the proof names, the way round certifies in pieces.
  double least = 0.0;
  for (const Hint& h : proof.hints)
    if (h.code == HintCode::shortest_path_exceeds_vmax_tf) least = h.value;
  CHECK(least > 7.0);
  const Problem open = wall_of_circles(2.0 * least);
  check_route(open, solve(open), "the wall of circles, way round");
}

// One segment is the single polynomial: the paper's scenario gives its result bit for bit whether
// segments is left alone or set to 1.
void test_one_segment() {
  for (int scenario : {1, 2}) {
    Problem p = paper_scenario(scenario).problem;
    const Result plain = solve(p);
    p.segments = 1;
    const Result one = solve(p);
    CHECK(plain.status == Status::solved && one.status == Status::solved);
    CHECK(plain.cost == one.cost && one.trajectory.piece_count() == 1);
    CHECK(plain.trajectory.x_coeffs() == one.trajectory.x_coeffs());
  }
}

void test_misuse() {
  Problem p = paper_scenario(1).problem;
  p.segments = 3;  // degree 4 leaves nothing free at a join's three conditions
  bool refused = false;
  try {
    solve(p);
  } catch (const InvalidInput& e) {
    refused = e.field() == "degree";
  }
  CHECK_MESSAGE(refused, "segments > 1 at degree 4 is refused, naming the degree");
}

}  // namespace

int main() {
  test_floors();
  test_wall_of_circles();
  test_one_segment();
  test_misuse();
  return check::report();
}
