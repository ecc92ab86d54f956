// Concurrency: solve_many over several threads, solves from raw std::threads, the global search's
// parallel nodes and MUMPS (serialized) beside the dense solver give bit-identical results to the
// same solves run one after another. Built also under ThreadSanitizer (`make tsan`).

#include <cmath>

#include "check.hpp"

#include <omnitraj/omnitraj.hpp>

#include <Eigen/Core>

#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

using namespace omnitraj;

namespace {

// Seeded problems from the start (0, 0) to (1, 1): 6 obstacles clear of both ends, degrees 4..9.
std::vector<Problem> random_problems(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(0.1, 0.9), radius(0.03, 0.1);
  std::uniform_int_distribution<int> degree(4, 9);
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    Problem p;
    p.goal << 1.0, 1.0, 0.0, 0.0;
    p.tf = 3.0;
    p.vmax = 1.0;
    p.amax = 1.5;
    p.degree = degree(rng);
    while (p.obstacles.size() < 6) {
      const Obstacle o{position(rng), position(rng), radius(rng)};
      if (std::hypot(o.x, o.y) > o.radius + 0.01 && std::hypot(o.x - 1.0, o.y - 1.0) > o.radius + 0.01)
        p.obstacles.push_back(o);
    }
    problems.push_back(p);
  }
  return problems;
}

bool same(const Result& a, const Result& b) {
  return a.status == b.status && a.iterations == b.iterations && a.cost == b.cost &&
         a.trajectory.x_coeffs() == b.trajectory.x_coeffs() && a.trajectory.y_coeffs() == b.trajectory.y_coeffs();
}

int count_same(const std::vector<Result>& a, const std::vector<Result>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += same(a[i], b[i]);
  return n;
}

void test_solve_many(const std::vector<Problem>& problems, const std::vector<Result>& sequential) {
  for (int threads : {2, 4}) {
    const std::vector<Result> parallel = solve_many(problems, Options{}, threads);
    CHECK(parallel.size() == problems.size());
    CHECK(count_same(sequential, parallel) == static_cast<int>(problems.size()));
  }
}

// Each thread takes every fourth problem; dense and MUMPS alternate, so MUMPS's lock is contended.
void test_raw_threads(const std::vector<Problem>& problems, const std::vector<Result>& sequential) {
  std::vector<Result> threaded(problems.size());
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&, w] {
      for (std::size_t i = w; i < problems.size(); i += 4) threaded[i] = solve(problems[i]);
    });
  for (auto& t : workers) t.join();
  CHECK(count_same(sequential, threaded) == static_cast<int>(problems.size()));

  Options mumps;
  mumps.linear_solver = LinearSolver::mumps;
  std::vector<Result> mixed(problems.size()), mixed_sequential(problems.size());
  for (std::size_t i = 0; i < problems.size(); ++i) mixed_sequential[i] = solve(problems[i], i % 2 ? mumps : Options{});
  workers.clear();
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&, w] {
      for (std::size_t i = w; i < problems.size(); i += 4) mixed[i] = solve(problems[i], i % 2 ? mumps : Options{});
    });
  for (auto& t : workers) t.join();
  CHECK(count_same(mixed_sequential, mixed) == static_cast<int>(problems.size()));
}

void test_global_search_threads() {
  Options one, four;
  one.search = four.search = Search::global;
  one.search_threads = 1;
  four.search_threads = 4;
  for (int number : {1, 2}) {
    const Problem p = paper_scenario(number).problem;
    const Result a = solve(p, one), b = solve(p, four);
    CHECK(a.success() && b.success());
    CHECK(a.cost == b.cost);
    CHECK(a.trajectory.x_coeffs() == b.trajectory.x_coeffs());
    CHECK(a.optima.size() == b.optima.size());
  }
}

}  // namespace

int main() {
  // OMNITRAJ_QUICK (sanitizer builds): fewer problems, the same properties.
  const int count = std::getenv("OMNITRAJ_QUICK") ? 8 : 24;
  const std::vector<Problem> problems = random_problems(count, 7);
  std::vector<Result> sequential;
  int solved = 0;
  for (const Problem& p : problems) {
    sequential.push_back(solve(p));
    solved += sequential.back().success();
  }
  CHECK(solved >= count * 3 / 4);  // the comparisons cover solved cases, not only failures
  test_solve_many(problems, sequential);
  test_raw_threads(problems, sequential);
  test_global_search_threads();
  return check::report();
}
