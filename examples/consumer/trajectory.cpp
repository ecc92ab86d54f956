// Evaluates and certifies a trajectory with the light layer alone (omnitraj::trajectory): what
// firmware links to follow a trajectory planned elsewhere. No solver header, no Ipopt.
#include <omnitraj/trajectory.hpp>  // the light layer's umbrella header

#include <Eigen/Core>

#include <cmath>
#include <cstdio>

int main() {
  // Rest to rest from (0, 0) to (1, 0.5) in tf = 2 s: p(t) = p0 + (p1 - p0) (3 s^2 - 2 s^3), s = t / tf.
  const double tf = 2.0;
  Eigen::VectorXd x(5), y(5);
  x << 0.0, 0.0, 3.0 / (tf * tf), -2.0 / (tf * tf * tf), 0.0;
  y = 0.5 * x;
  const omnitraj::Trajectory trajectory(x, y, tf);

  omnitraj::Problem problem;
  problem.start << 0.0, 0.0, 0.0, 0.0;
  problem.goal << 1.0, 0.5, 0.0, 0.0;
  problem.tf = tf;
  problem.obstacles = {{0.5, 0.6, 0.2}};
  problem.vmax = 1.0;  // the peak speed is 1.5 |p1 - p0| / tf = 0.84 m/s
  const omnitraj::Certificate certificate = omnitraj::certify(problem, trajectory);

  const Eigen::Vector2d middle = trajectory.position(0.5 * tf);
  const Eigen::Vector2d speed = trajectory.velocity(0.5 * tf);
  std::printf("omnitraj %s, light layer: p(tf/2) = (%.4f, %.4f) m, v(tf/2) = (%.4f, %.4f) m/s, "
              "peak |v| = %.4f m/s, boundary error %.1e, certified feasible: %s\n",
              OMNITRAJ_VERSION, middle.x(), middle.y(), speed.x(), speed.y(), omnitraj::peak_norm(trajectory, 1),
              certificate.boundary_error, certificate.feasible() ? "yes" : "no");
  const bool expected = std::abs(middle.x() - 0.5) < 1e-12 && std::abs(middle.y() - 0.25) < 1e-12 &&
                        std::abs(omnitraj::peak_norm(trajectory, 1) - 0.75 * std::sqrt(1.25)) < 1e-9;
  return certificate.feasible() && expected ? 0 : 1;
}
