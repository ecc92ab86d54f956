// Crosses the paper's field (scenario 1, at degree 8) and arrives facing a given direction: the
// heading theta(t) planned with the path, every wheel on a circle of radius rho within its rim speed,
// |v| + rho |omega| <= s for every t, certified exactly.
#include <omnitraj/omnitraj.hpp>

#include <cmath>
#include <cstdio>

int main() {
  omnitraj::Problem problem = omnitraj::paper_scenario(1).problem;
  problem.degree = 8;  // at degree 4 one coefficient per axis is free: too few to slow down where it turns
  omnitraj::Heading heading;
  heading.goal = 3.14159265358979 / 2 + 1.0;  // [rad], reached by the shorter turn
  heading.omega_max = 2.0;                    // [rad/s]
  heading.alpha_max = 3.0;                    // [rad/s^2]
  heading.wheel_speed_max = 1.0;              // [m/s]
  heading.base_radius = 0.25;                 // [m]
  problem.heading = heading;

  const omnitraj::Result result = omnitraj::solve(problem);
  const omnitraj::Trajectory& t = result.trajectory;
  std::printf("%s, J = %.5f, %.2f ms; heading %.4f -> %.4f rad\n", omnitraj::to_string(result.status).c_str(), result.cost,
              1e3 * result.solve_time, t.heading(0.0), t.heading(problem.tf));
  for (const omnitraj::ConstraintMargin& c : result.certificate.constraints)
    std::printf("  %-22s least relative margin %+.2e at t = %.3f s\n", c.name.c_str(), c.relative_margin(), c.time);
  // The rim speed sampled every millisecond, beside the certificate.
  double rim = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    const double at = problem.tf * i / 3000.0;
    rim = std::fmax(rim, t.velocity(at).norm() + heading.base_radius * std::abs(t.heading(at, 1)));
  }
  std::printf("sampled peak rim speed %.6f m/s (limit %.1f m/s)\n", rim, heading.wheel_speed_max);
  return result.success() && rim <= heading.wheel_speed_max * (1 + 1e-9) ? 0 : 1;
}
