// Solves the paper's two scenarios and prints our solution beside the published one.
#include <omnitraj/omnitraj.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace {

// Smallest distance to an obstacle's boundary, d - r [m], exact, and which obstacle.
std::pair<double, std::string> clearance(const omnitraj::Problem& problem, const omnitraj::Trajectory& trajectory) {
  std::pair<double, std::string> least{std::numeric_limits<double>::infinity(), ""};
  for (const auto& c : omnitraj::certify(problem, trajectory).constraints) {
    const double gap = std::sqrt(c.margin + c.scale) - std::sqrt(c.scale);
    if (c.index >= 0 && gap < least.first) least = {gap, c.name};
  }
  return least;
}

bool report(int number) {
  const omnitraj::PaperScenario scenario = omnitraj::paper_scenario(number);
  const omnitraj::Problem& problem = scenario.problem;
  const omnitraj::Result result = omnitraj::solve(problem);
  const omnitraj::Trajectory& ours = result.trajectory;
  const omnitraj::Trajectory published(scenario.published_x, scenario.published_y, problem.tf);

  std::printf("Scenario %d: %s, %d iterations, %.2f ms\n", number, omnitraj::to_string(result.status).c_str(),
              result.iterations, 1e3 * result.solve_time);
  std::printf("  %-24s%12s%12s\n", "", "ours", "published");
  for (int m = 2; m <= 4; ++m) {
    std::printf("  a_%d%21s%12.5f%12.4f\n", m, "", ours.x_coeffs()(m), published.x_coeffs()(m));
    std::printf("  b_%d%21s%12.5f%12.4f\n", m, "", ours.y_coeffs()(m), published.y_coeffs()(m));
  }
  std::printf("  %-24s%12.5f%12.5f\n", "J (eq. 8)", result.cost, omnitraj::trajectory_cost(problem, published));
  const auto [ours_gap, ours_at] = clearance(problem, ours);
  const auto [published_gap, published_at] = clearance(problem, published);
  std::printf("  %-24s%12.2e%12.2e   (%s / %s)\n", "min clearance d - r [m]", ours_gap, published_gap, ours_at.c_str(),
              published_at.c_str());
  std::printf("  %-24s%12.4f%12.4f\n", "peak |v| [m/s]", omnitraj::peak_norm(ours, 1), omnitraj::peak_norm(published, 1));
  std::printf("  %-24s%12.4f%12.4f\n", "peak |a| [m/s^2]", omnitraj::peak_norm(ours, 2),
              omnitraj::peak_norm(published, 2));
  std::printf("  certified feasible: ours %s, published %s\n", result.certificate.feasible() ? "True" : "False",
              omnitraj::certify(problem, published).feasible() ? "True" : "False");
  return result.success();
}

}  // namespace

int main() {
  const bool first = report(1);
  const bool second = report(2);
  return first && second ? 0 : 1;
}
