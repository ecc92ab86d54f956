// Global search: every way of passing the obstacles, and the cheapest certified one.
//
// The paper's scenario 2 has one local optimum per way of passing its obstacles; a local solve from
// the published coefficients stays in the published class, the global search finds the cheaper one.
#include <omnitraj/omnitraj.hpp>

#include <cstdio>
#include <string>

int main() {
  const omnitraj::PaperScenario scenario = omnitraj::paper_scenario(2);
  const omnitraj::Trajectory published(scenario.published_x, scenario.published_y, scenario.problem.tf);
  const omnitraj::Result local = omnitraj::solve(scenario.problem, omnitraj::Options{}, published);

  omnitraj::Options global;
  global.search = omnitraj::Search::global;
  const omnitraj::Result best = omnitraj::solve(scenario.problem, global);
  std::printf("local from the published coefficients: %s, J = %.5f\n", omnitraj::to_string(local.status).c_str(),
              local.cost);
  std::printf("global: %s, J = %.5f, %d iterations, %.1f ms\n", omnitraj::to_string(best.status).c_str(), best.cost,
              best.iterations, 1e3 * best.solve_time);
  for (const omnitraj::LocalOptimum& optimum : best.optima) {
    std::string sides;
    for (int side : optimum.sides) sides += side > 0 ? " L" : " R";
    std::printf("  local optimum J = %.5f, obstacles on the%s of the motion\n", optimum.cost, sides.c_str());
  }
  return best.success() && best.cost <= local.cost ? 0 : 1;
}
