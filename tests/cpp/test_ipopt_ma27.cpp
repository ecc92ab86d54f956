// Ipopt with MUMPS vs. the dense MA27 stand-in: agreement, thread safety, timings.
#include "check.hpp"

#include "ipopt/dense_ma27.hpp"

#include "HSLLoader.h"
#include "IpIpoptApplication.hpp"
#include "IpSolveStatistics.hpp"
#include "IpTNLP.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

using Ipopt::Index;
using Ipopt::Number;

namespace {

// Stores the solution; the subclasses only describe the problem.
class Problem : public Ipopt::TNLP {
 public:
  std::vector<Number> x;
  Number objective = 0.0;

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x_sol, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(x_sol, x_sol + n);
    objective = obj_value;
  }
};

// Hock-Schittkowski problem 71, the standard Ipopt example. With `duplicate` its equality
// constraint appears twice, so every KKT matrix is singular (exercises MA27's INFO(1)=3 path).
class Hs071 : public Problem {
  Index m_;

 public:
  explicit Hs071(bool duplicate = false) : m_(duplicate ? 3 : 2) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 4;
    m = m_;
    nnz_jac = 4 * m_;
    nnz_h = 10;
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    std::fill(xl, xl + n, 1.0);
    std::fill(xu, xu + n, 5.0);
    gl[0] = 25.0;
    gu[0] = 2e19;
    std::fill(gl + 1, gl + m, 40.0);
    std::fill(gu + 1, gu + m, 40.0);
    return true;
  }
  bool get_starting_point(Index, bool, Number* x0, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x0[0] = 1.0;
    x0[1] = 5.0;
    x0[2] = 5.0;
    x0[3] = 1.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    std::fill(g + 1, g + m, x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* row, Index* col,
                  Number* v) override {
    if (v == nullptr) {
      for (Index k = 0; k < 4 * m; ++k) {
        row[k] = k / 4;
        col[k] = k % 4;
      }
      return true;
    }
    v[0] = x[1] * x[2] * x[3];
    v[1] = x[0] * x[2] * x[3];
    v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (Index k = 4; k < 4 * m; ++k) v[k] = 2 * x[k % 4];
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number s, Index m, const Number* l, bool, Index,
              Index* row, Index* col, Number* v) override {
    if (v == nullptr) {
      Index k = 0;
      for (Index i = 0; i < 4; ++i) {
        for (Index j = 0; j <= i; ++j, ++k) {
          row[k] = i;
          col[k] = j;
        }
      }
      return true;
    }
    const Number l0 = l[0], l1 = std::accumulate(l + 1, l + m, 0.0);
    // Lower triangle, row by row: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    v[0] = s * 2 * x[3] + l1 * 2;
    v[1] = s * x[3] + l0 * x[2] * x[3];
    v[2] = l1 * 2;
    v[3] = s * x[3] + l0 * x[1] * x[3];
    v[4] = l0 * x[0] * x[3];
    v[5] = l1 * 2;
    v[6] = s * (2 * x[0] + x[1] + x[2]) + l0 * x[1] * x[2];
    v[7] = s * x[0] + l0 * x[0] * x[2];
    v[8] = s * x[0] + l0 * x[0] * x[1];
    v[9] = l1 * 2;
    return true;
  }
};

// Minimum-effort swing-up of a pendulum to angle 1 in K steps: 32 variables, 24 equality and
// 9 inequality constraints; the bound |u| <= 0.5 and the path constraint omega^2 <= 0.25 are
// active at the solution.
class Pendulum : public Problem {
  static constexpr Index K = 10;
  static constexpr Number h = 0.3;
  static Index th(Index k) { return k; }
  static Index om(Index k) { return K + 1 + k; }
  static Index u(Index k) { return 2 * K + 2 + k; }

 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 3 * K + 2;
    m = 2 * K + 4 + (K - 1);
    nnz_jac = 8 * K + 4 + (K - 1);
    nnz_h = K + K + (K - 1);
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    std::fill(xl, xl + n, -1e20);
    std::fill(xu, xu + n, 1e20);
    for (Index k = 0; k < K; ++k) {
      xl[u(k)] = -0.5;
      xu[u(k)] = 0.5;
    }
    std::fill(gl, gl + m, 0.0);
    std::fill(gu, gu + m, 0.0);
    gl[2 * K + 2] = gu[2 * K + 2] = 1.0;  // final angle
    for (Index k = 1; k < K; ++k) {
      gl[2 * K + 3 + k] = -1e20;
      gu[2 * K + 3 + k] = 0.25;
    }
    return true;
  }
  bool get_starting_point(Index, bool, Number* x0, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index k = 0; k <= K; ++k) {
      x0[th(k)] = Number(k) / K;
      x0[om(k)] = 1.0 / (K * h);
    }
    for (Index k = 0; k < K; ++k) x0[u(k)] = 0.1;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (Index k = 0; k < K; ++k) f += h * x[u(k)] * x[u(k)];
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    std::fill(g, g + n, 0.0);
    for (Index k = 0; k < K; ++k) g[u(k)] = 2 * h * x[u(k)];
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    for (Index k = 0; k < K; ++k) {
      g[k] = x[th(k + 1)] - x[th(k)] - 0.5 * h * (x[om(k)] + x[om(k + 1)]);
      g[K + k] = x[om(k + 1)] - x[om(k)] - h * (x[u(k)] - std::sin(x[th(k)]));
    }
    g[2 * K] = x[th(0)];
    g[2 * K + 1] = x[om(0)];
    g[2 * K + 2] = x[th(K)];
    g[2 * K + 3] = x[om(K)];
    for (Index k = 1; k < K; ++k) g[2 * K + 3 + k] = x[om(k)] * x[om(k)];
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* row, Index* col,
                  Number* v) override {
    Index e = 0;
    auto put = [&](Index r, Index c, Number val) {
      if (v == nullptr) {
        row[e] = r;
        col[e] = c;
      } else {
        v[e] = val;
      }
      ++e;
    };
    for (Index k = 0; k < K; ++k) {
      put(k, th(k + 1), 1.0);
      put(k, th(k), -1.0);
      put(k, om(k), -0.5 * h);
      put(k, om(k + 1), -0.5 * h);
      put(K + k, om(k + 1), 1.0);
      put(K + k, om(k), -1.0);
      put(K + k, u(k), -h);
      put(K + k, th(k), x ? h * std::cos(x[th(k)]) : 0.0);
    }
    put(2 * K, th(0), 1.0);
    put(2 * K + 1, om(0), 1.0);
    put(2 * K + 2, th(K), 1.0);
    put(2 * K + 3, om(K), 1.0);
    for (Index k = 1; k < K; ++k) put(2 * K + 3 + k, om(k), x ? 2 * x[om(k)] : 0.0);
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number s, Index, const Number* l, bool, Index,
              Index* row, Index* col, Number* v) override {
    Index e = 0;
    auto put = [&](Index i, Number val) {
      if (v == nullptr) {
        row[e] = col[e] = i;
      } else {
        v[e] = val;
      }
      ++e;
    };
    for (Index k = 0; k < K; ++k) put(u(k), 2 * h * s);
    for (Index k = 0; k < K; ++k) put(th(k), x ? -h * std::sin(x[th(k)]) * l[K + k] : 0.0);
    for (Index k = 1; k < K; ++k) put(om(k), l ? 2 * l[2 * K + 3 + k] : 0.0);
    return true;
  }
};

struct Result {
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  Index iterations = -1;
  std::vector<Number> x;
};

// One configured IpoptApplication, reused for repeated solves like a trajectory optimizer would.
class Runner {
 public:
  explicit Runner(const std::string& linear_solver, const char* scaling = nullptr)
      : app_(IpoptApplicationFactory()) {
    app_->Options()->SetIntegerValue("print_level", 0);
    app_->Options()->SetStringValue("sb", "yes");
    app_->Options()->SetStringValue("linear_solver", linear_solver);
    if (scaling) app_->Options()->SetStringValue("linear_system_scaling", scaling);
    app_->Initialize();
  }

  Result solve(const Ipopt::SmartPtr<Problem>& problem) {
    Result r;
    r.status = app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(problem)));
    if (Ipopt::IsValid(app_->Statistics())) r.iterations = app_->Statistics()->IterationCount();
    r.x = problem->x;
    return r;
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

double max_diff(const std::vector<Number>& a, const std::vector<Number>& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

double median_ms(Runner& runner, const Ipopt::SmartPtr<Problem>& problem, int solves) {
  std::vector<double> ms;
  for (int i = 0; i < solves; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    runner.solve(problem);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                     .count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

struct Case {
  const char* name;
  std::function<Ipopt::SmartPtr<Problem>()> make;
};

}  // namespace

int main() {
  const std::vector<Case> cases = {
      {"hs071", [] { return Ipopt::SmartPtr<Problem>(new Hs071); }},
      {"pendulum", [] { return Ipopt::SmartPtr<Problem>(new Pendulum); }},
  };
  omnitraj::register_dense_ma27();
  omnitraj::register_dense_ma27();  // idempotent
  Runner mumps("mumps"), ma27("ma27");

  std::vector<Result> reference;
  for (const Case& c : cases) {
    const Result rm = mumps.solve(c.make());
    const Result ra = ma27.solve(c.make());
    const std::string name = c.name;
    CHECK_MESSAGE(rm.status == Ipopt::Solve_Succeeded, name + ": mumps " + std::to_string(rm.status));
    CHECK_MESSAGE(ra.status == Ipopt::Solve_Succeeded, name + ": ma27 " + std::to_string(ra.status));
    CHECK_MESSAGE(rm.iterations == ra.iterations, name + ": iterations mumps " +
                                              std::to_string(rm.iterations) + " vs ma27 " +
                                              std::to_string(ra.iterations));
    CHECK_MESSAGE(max_diff(rm.x, ra.x) < 1e-8, name + ": solutions differ by " +
                                           std::to_string(max_diff(rm.x, ra.x)));
    reference.push_back(ra);
  }
  // A duplicated equality makes every KKT matrix singular; both solvers must still converge
  // (to "acceptable": the multipliers are not unique).
  for (Runner* runner : {&mumps, &ma27}) {
    const Result r = runner->solve(new Hs071(true));
    CHECK_MESSAGE((r.status == Ipopt::Solve_Succeeded || r.status == Ipopt::Solved_To_Acceptable_Level) &&
              max_diff(r.x, reference[0].x) < 1e-5,
          "duplicated constraint: status " + std::to_string(r.status) + ", " +
              std::to_string(r.iterations) + " iterations");
  }
  CHECK_MESSAGE(LSL_isHSLLoaded() == 0, "no HSL library was loaded");
  // MC19 scaling would still need libhsl (not the default, which is none in this build).
  CHECK_MESSAGE(Runner("ma27", "mc19").solve(cases[0].make()).status == Ipopt::Invalid_Option,
        "linear_system_scaling=mc19 is rejected without libhsl");

  // Concurrent solves, each thread with its own application; results must be bit-identical.
  const int solves_per_thread = 50;
  std::vector<std::vector<std::vector<Result>>> results(2);
  std::vector<std::thread> threads;
  for (auto& mine : results) {
    threads.emplace_back([&cases, &mine, solves_per_thread] {
      Runner runner("ma27");
      mine.resize(cases.size());
      for (int i = 0; i < solves_per_thread; ++i) {
        for (std::size_t c = 0; c < cases.size(); ++c) {
          mine[c].push_back(runner.solve(cases[c].make()));
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (std::size_t t = 0; t < results.size(); ++t) {
    for (std::size_t c = 0; c < cases.size(); ++c) {
      int identical = 0;
      for (const Result& r : results[t][c]) {
        identical += r.status == reference[c].status && r.iterations == reference[c].iterations &&
                     r.x == reference[c].x;
      }
      CHECK_MESSAGE(identical == solves_per_thread,
            std::string(cases[c].name) + ": thread " + std::to_string(t) + " identical results " +
                std::to_string(identical) + "/" + std::to_string(solves_per_thread));
    }
  }

  const int solves = 200;
  std::printf("%-10s %6s %12s %12s %8s\n", "problem", "iters", "mumps [ms]", "ma27 [ms]",
              "speedup");
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Ipopt::SmartPtr<Problem> problem = cases[c].make();
    const double tm = median_ms(mumps, problem, solves);
    const double ta = median_ms(ma27, problem, solves);
    std::printf("%-10s %6d %12.3f %12.3f %7.1fx\n", cases[c].name, int(reference[c].iterations), tm,
                ta, tm / ta);
  }
  return check::report();
}
