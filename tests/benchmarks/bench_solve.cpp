// Times omnitraj::solve on the paper's scenarios from C++: median wall time over repeated solves.
// Prints one line per case: scenario, start, runs, median [ms], iterations, status.
#include <omnitraj/omnitraj.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 100;
  for (int number : {1, 2}) {
    const omnitraj::PaperScenario scenario = omnitraj::paper_scenario(number);
    const omnitraj::Trajectory guess(scenario.published_x, scenario.published_y, scenario.problem.tf);
    for (bool published : {false, true}) {
      std::vector<double> times;
      omnitraj::Result result;
      for (int i = 0; i < runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        result = published ? omnitraj::solve(scenario.problem, omnitraj::Options{}, guess)
                           : omnitraj::solve(scenario.problem);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
      std::nth_element(times.begin(), times.begin() + runs / 2, times.end());
      std::printf("%d %s %d %.4f %d %s\n", number, published ? "published" : "default", runs, times[runs / 2],
                  result.iterations, omnitraj::to_string(result.status).c_str());
    }
  }
  return 0;
}
