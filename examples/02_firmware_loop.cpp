// Firmware style: plan once at set-up, then follow the plan in a 1 kHz control loop.
//
// Set-up is the only phase that allocates (solve() and copying the Trajectory). The loop evaluates
// the reference position, velocity and acceleration every tick with omnitraj::Trajectory alone,
// the light layer (omnitraj::trajectory, no Ipopt) that a controller links, and never touches the
// heap: samples go to a fixed array and are printed after the loop (tests/cpp/test_allocations.cpp
// checks the no-allocation promise). Time is simulated: tick i is at t = i / 1000 s, no sleeping.
#include <omnitraj/omnitraj.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace {

constexpr double rate = 1000.0;  // control rate [Hz]

// Ticks in [0, tf]: at 0, 1 / rate, ..., and one more, clamped to tf, if tf is not a whole tick.
long ticks_to(double tf) { return static_cast<long>(std::ceil(tf * rate - 1e-9)) + 1; }

struct Sample {
  double t = 0.0;
  Eigen::Vector2d position, velocity, acceleration;
};

// What the loop reports: a few samples, and the largest quantities the controller tracked.
struct LoopLog {
  std::array<Sample, 5> samples;  // at t = 0, tf/4, tf/2, 3 tf/4, tf
  long ticks = 0;
  double peak_speed = 0.0;         // max |v| over the ticks [m/s]
  double peak_acceleration = 0.0;  // max |a| over the ticks [m/s^2]
  double peak_step = 0.0;          // max |p(t_i) - p(t_{i-1})|, the largest set-point jump [m]
  double nearest_obstacle = std::numeric_limits<double>::infinity();  // min over ticks of d - r [m]
  double seconds = 0.0;            // wall time of the whole loop [s]
};

// The control loop: only the light layer, and nothing here allocates.
void control_loop(const omnitraj::Trajectory& reference, const omnitraj::Problem& problem, LoopLog& log) {
  const double tf = reference.duration();
  const long last = ticks_to(tf) - 1;  // ticks 0..last: the last one is clamped to tf
  std::size_t next_sample = 0;
  const auto sample_tick = [&](std::size_t k) {
    const double spacing = static_cast<double>(last) / static_cast<double>(log.samples.size() - 1);
    return std::lround(static_cast<double>(k) * spacing);
  };
  Eigen::Vector2d previous = reference.position(0.0);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i <= last; ++i) {
    const double t = std::min(static_cast<double>(i) / rate, tf);  // from the tick count: no drift
    const Eigen::Vector2d p = reference.position(t);
    const Eigen::Vector2d v = reference.velocity(t);
    const Eigen::Vector2d a = reference.acceleration(t);
    // ... a controller would send (p, v, a) to its feedback and feed-forward terms here ...
    log.peak_speed = std::max(log.peak_speed, v.norm());
    log.peak_acceleration = std::max(log.peak_acceleration, a.norm());
    log.peak_step = std::max(log.peak_step, (p - previous).norm());
    previous = p;
    for (const omnitraj::Obstacle& o : problem.obstacles)
      log.nearest_obstacle = std::min(log.nearest_obstacle, std::hypot(p.x() - o.x, p.y() - o.y) - o.radius);
    if (next_sample < log.samples.size() && i == sample_tick(next_sample)) log.samples[next_sample++] = {t, p, v, a};
    ++log.ticks;
  }
  log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
  // ---- set-up: the only phase that allocates ----
  const omnitraj::Problem problem = omnitraj::paper_scenario(1).problem;
  const omnitraj::Result result = omnitraj::solve(problem);
  std::printf("set-up: paper scenario 1, degree %d, tf = %.3g s: %s in %.2f ms\n", problem.degree, problem.tf,
              omnitraj::to_string(result.status).c_str(), 1e3 * result.solve_time);
  if (!result.success()) return 1;
  const omnitraj::Trajectory reference = result.trajectory;
  LoopLog log;

  // ---- run: 1 kHz over [0, tf] ----
  control_loop(reference, problem, log);

  std::printf("loop: %ld ticks at %.0f Hz, %.3f us per tick (position, velocity, acceleration)\n", log.ticks, rate,
              1e6 * log.seconds / static_cast<double>(log.ticks));
  std::printf("  %8s %21s %21s %21s\n", "t [s]", "position [m]", "velocity [m/s]", "accel. [m/s^2]");
  for (const Sample& s : log.samples)
    std::printf("  %8.3f (%9.5f,%9.5f) (%9.5f,%9.5f) (%9.5f,%9.5f)\n", s.t, s.position.x(), s.position.y(),
                s.velocity.x(), s.velocity.y(), s.acceleration.x(), s.acceleration.y());
  // Sampled at 1 kHz, so at most the exact peaks over [0, tf] (certificate.hpp), which the limits bound.
  const double exact_speed = omnitraj::peak_norm(reference, 1), exact_acceleration = omnitraj::peak_norm(reference, 2);
  std::printf("  max |v| %.5f m/s (exact %.5f, limit %.3g)\n", log.peak_speed, exact_speed, problem.vmax);
  std::printf("  max |a| %.5f m/s^2 (exact %.5f, limit %.3g)\n", log.peak_acceleration, exact_acceleration,
              problem.amax);
  std::printf("  max set-point step %.3e m per tick, nearest obstacle d - r = %.3e m\n", log.peak_step,
              log.nearest_obstacle);
  const Sample& end = log.samples.back();
  const double goal_error = std::max((end.position - problem.goal.head<2>()).norm(),
                                     (end.velocity - problem.goal.tail<2>()).norm());
  std::printf("  state at tf vs goal: %.1e\n", goal_error);

  const double slack = 1e-9;
  const bool ok = log.ticks == ticks_to(problem.tf) && log.peak_speed <= exact_speed + slack &&
                  log.peak_acceleration <= exact_acceleration + slack && exact_speed <= problem.vmax + slack &&
                  exact_acceleration <= problem.amax + slack && log.nearest_obstacle >= -slack && goal_error < 1e-9;
  return ok ? 0 : 1;
}
