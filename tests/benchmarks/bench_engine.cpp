// The engines side by side from C++: omnitraj::solve on the paper's scenarios at degrees 4, 8 and
// 12 with Engine::automatic (the SQP, Ipopt where it does not solve) and Engine::ipopt, interleaved
// (one of each in turn, so that both see the same machine), median wall time of each.
// Prints one line per case: scenario, degree, runs, auto median [ms], ipopt median [ms], J of each,
// auto's engine and iterations, ipopt's iterations.
#include <omnitraj/omnitraj.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 200;
  omnitraj::Options automatic, ipopt;
  automatic.engine = omnitraj::Engine::automatic;
  ipopt.engine = omnitraj::Engine::ipopt;
  for (const int degree : {4, 8, 12})
    for (const int number : {1, 2}) {
      omnitraj::Problem problem = omnitraj::paper_scenario(number).problem;
      problem.degree = degree;
      std::vector<double> times[2];
      omnitraj::Result results[2];
      for (int i = 0; i < runs; ++i)
        for (int e = 0; e < 2; ++e) {
          const auto start = std::chrono::steady_clock::now();
          results[e] = omnitraj::solve(problem, e == 0 ? automatic : ipopt);
          times[e].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
      std::printf("%d %d %d %.5f %.5f %.10f %.10f %s %d %d %s %s\n", number, degree, runs, median(times[0]), median(times[1]),
                  results[0].cost, results[1].cost, omnitraj::to_string(results[0].engine).c_str(), results[0].iterations,
                  results[1].iterations, omnitraj::to_string(results[0].status).c_str(),
                  omnitraj::to_string(results[1].status).c_str());
    }
  return 0;
}
