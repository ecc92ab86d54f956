// Solves the paper's scenario 1 with an installed omnitraj (omnitraj::omnitraj).
#include <omnitraj/omnitraj.hpp>

#include <cstdio>

int main() {
  const omnitraj::Result result = omnitraj::solve(omnitraj::paper_scenario(1).problem);
  std::printf("omnitraj %s, paper scenario 1: %s, J = %.6f, %d iterations, certified feasible: %s\n",
              OMNITRAJ_VERSION, omnitraj::to_string(result.status).c_str(), result.cost, result.iterations,
              result.certificate.feasible() ? "yes" : "no");
  return result.success() ? 0 : 1;
}
