// Solves the paper's two scenarios and prints our solution beside the published one.
#include <omnitraj/omnitraj.hpp>

#include <cstdio>

int main() {
  for (int number : {1, 2}) {
    const omnitraj::PaperScenario scenario = omnitraj::paper_scenario(number);
    const omnitraj::Problem& problem = scenario.problem;
    const omnitraj::Result result = omnitraj::solve(problem);
    const omnitraj::Trajectory published(scenario.published_x, scenario.published_y, problem.tf);

    std::printf("scenario %d: %s in %d iterations, %.2f ms\n", number, omnitraj::to_string(result.status).c_str(),
                result.iterations, 1e3 * result.solve_time);
    std::printf("  %-5s %10s %10s\n", "", "ours", "published");
    for (int m = 2; m <= 4; ++m) {
      std::printf("  a_%d   %10.5f %10.4f\n", m, result.trajectory.x_coeffs()(m), scenario.published_x(m));
      std::printf("  b_%d   %10.5f %10.4f\n", m, result.trajectory.y_coeffs()(m), scenario.published_y(m));
    }
    std::printf("  J     %10.5f %10.5f  (eq. 8)\n", result.cost, omnitraj::trajectory_cost(problem, published));
    const omnitraj::Certificate theirs = omnitraj::certify(problem, published);
    for (std::size_t i = 0; i < result.certificate.constraints.size(); ++i) {
      const auto& a = result.certificate.constraints[i];
      const auto& b = theirs.constraints[i];
      std::printf("  %-13s margin %+.3e at t = %.3f s | published %+.3e at t = %.3f s\n", a.name.c_str(),
                  a.relative_margin(), a.time, b.relative_margin(), b.time);
    }
  }
  return 0;
}
