// No heap allocation after set-up: the promise of trajectory.hpp ("evaluation at a single time never
// does"), extrema.hpp ("the constructor is the only function that allocates") and reduced_nlp.hpp
// ("evaluate() and the accessors do not allocate"), which firmware and the solver's inner loop rely on.
//
// This executable replaces malloc, calloc, realloc, free, the aligned allocators and every global
// operator new / delete with counting versions that forward to glibc (__libc_malloc, ...). The
// library is linked statically, and the executable's definitions interpose on every shared library
// too, so any allocation anywhere in the process during a measured region is counted. Controls
// show the counter sees allocations made inside the library, so a zero is not a blind spot.

#include <cmath>

#include "check.hpp"

#include "reduced_nlp.hpp"

#include <omnitraj/chebyshev.hpp>
#include <omnitraj/constraint.hpp>
#include <omnitraj/extrema.hpp>
#include <omnitraj/paper.hpp>
#include <omnitraj/problem.hpp>
#include <omnitraj/solver.hpp>
#include <omnitraj/trajectory.hpp>

#include <Eigen/Core>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <vector>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_MEMORY__)
#define OMNITRAJ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define OMNITRAJ_SANITIZED 1
#endif
#endif

namespace {
// Constant-initialized, so they work before main and in the loader's first allocations.
std::atomic<long> allocations{0};
std::atomic<long> frees{0};
std::atomic<bool> measuring{false};
}  // namespace

// Called for every heap call inside a measured region: to see who allocates, run
//   gdb -ex 'break omnitraj_test_heap_call_in_region' -ex run -ex bt test_allocations
extern "C" __attribute__((noinline)) void omnitraj_test_heap_call_in_region() { asm volatile(""); }

namespace {
void counted(std::atomic<long>& counter) {
  counter.fetch_add(1, std::memory_order_relaxed);
  if (measuring.load(std::memory_order_relaxed)) omnitraj_test_heap_call_in_region();
}
}  // namespace

#ifndef OMNITRAJ_SANITIZED
// ---- the counting allocator (glibc) ----
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  counted(allocations);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  counted(allocations);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  counted(allocations);
  return __libc_realloc(pointer, size);
}
void free(void* pointer) {
  if (pointer != nullptr) counted(frees);
  __libc_free(pointer);
}
void* memalign(std::size_t alignment, std::size_t size) {
  counted(allocations);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* pointer = memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}
}  // extern "C"

// operator new goes through the counting malloc (counted once there); std::align_val_t through memalign.
namespace {
void* allocate(std::size_t size) {
  void* pointer = malloc(size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
void* allocate(std::size_t size, std::align_val_t alignment) {
  void* pointer = memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new(std::size_t size, std::align_val_t alignment) { return allocate(size, alignment); }
void* operator new[](std::size_t size, std::align_val_t alignment) { return allocate(size, alignment); }
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void operator delete(void* pointer) noexcept { free(pointer); }
void operator delete[](void* pointer) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete(void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }
#endif  // OMNITRAJ_SANITIZED

using Eigen::MatrixXd;
using Eigen::VectorXd;
using omnitraj::Problem;

namespace {

// Heap calls made from construction to stop(). Nothing in between may print: stdio allocates its
// buffer on first use.
class Count {
 public:
  Count() : allocations_(allocations.load()), frees_(frees.load()) { measuring = true; }
  ~Count() { stop(); }
  void stop() {
    if (!measuring.exchange(false)) return;
    allocations_ = allocations.load() - allocations_;
    frees_ = frees.load() - frees_;
  }
  long allocations_made() {
    stop();
    return allocations_;
  }
  long frees_made() {
    stop();
    return frees_;
  }

 private:
  long allocations_, frees_;
};

// Keeps results alive so no evaluation can be optimized away.
volatile double sink = 0.0;

bool report_region(const char* what, Count& count, long calls) {
  const long a = count.allocations_made(), f = count.frees_made();
  std::printf("  %-58s %8ld calls: %ld allocations, %ld frees\n", what, calls, a, f);
  return a == 0 && f == 0;
}

// The paper's scenario 1 (obstacles, speed and acceleration limits: every kind of slot) at a degree.
Problem scenario(int degree) {
  Problem p = omnitraj::paper_scenario(1).problem;
  p.degree = degree;
  return p;
}

// ---- controls: the counter sees allocations, in this file and inside the library ----

void test_counter_sees_allocations() {
  std::printf("controls (each must allocate):\n");
  const Problem p = scenario(6);
  const omnitraj::Trajectory trajectory = omnitraj::solve(p).trajectory;
  const VectorXd times = VectorXd::LinSpaced(50, 0.0, p.tf);
  long a = 0;
  {
    Count count;
    std::vector<double>* v = new std::vector<double>(100, 1.0);
    sink = sink + v->back();
    delete v;
    a = count.allocations_made();
    CHECK(a >= 2);
    CHECK(count.frees_made() >= 2);
  }
  std::printf("  %-58s %ld allocations\n", "new std::vector<double>(100) here", a);
  {
    Count count;
    const Eigen::MatrixX2d rows = trajectory.position(times);  // documented to allocate its result
    sink = sink + rows(0, 0);
    a = count.allocations_made();
    CHECK(a >= 1);
  }
  std::printf("  %-58s %ld allocations\n", "Trajectory::position(times) in libomnitraj_trajectory.a", a);
  {
    Count count;
    const std::vector<omnitraj::ConstraintSpec> specs = omnitraj::constraint_specs(p);
    sink = sink + specs.front().scale;
    a = count.allocations_made();
    CHECK(a >= 1);
  }
  std::printf("  %-58s %ld allocations\n", "constraint_specs(problem) (std::vector, operator new)", a);
}

// ---- (a) a 1 kHz control loop over a solved trajectory ----

void test_trajectory_loop() {
  std::printf("(a) 1 kHz loop over solved trajectories:\n");
  for (const int degree : {4, 12, 24}) {
    const Problem p = scenario(degree);
    const omnitraj::Result result = omnitraj::solve(p);
    CHECK(result.trajectory.degree() == degree);
    const omnitraj::Trajectory& trajectory = result.trajectory;
    const long ticks = static_cast<long>(std::floor(p.tf * 1000.0)) + 1;
    double peak_speed = 0.0;
    Count count;
    for (long i = 0; i < ticks; ++i) {
      const double t = 1e-3 * static_cast<double>(i);
      const Eigen::Vector2d position = trajectory.position(t);
      const Eigen::Vector2d velocity = trajectory.velocity(t);
      const Eigen::Vector2d acceleration = trajectory.acceleration(t);
      const Eigen::Vector2d jerk = trajectory.derivative(t, 3);
      peak_speed = std::max(peak_speed, velocity.norm());
      sink = sink + position.x() + acceleration.y() + jerk.x();
    }
    char what[80];
    count.stop();
    std::snprintf(what, sizeof what, "degree %d: position, velocity, acceleration, jerk (t)", degree);
    CHECK(report_region(what, count, 4 * ticks));
    CHECK(peak_speed > 0.0);
    if (result.success()) CHECK(peak_speed <= p.vmax * (1.0 + 1e-6));
  }
}

// ---- (b) IntervalMinimizer::minimize on a preallocated instance ----

void test_interval_minimizer() {
  std::printf("(b) IntervalMinimizer::minimize, preallocated:\n");
  constexpr int max_degree = 64;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::vector<VectorXd> polynomials;
  for (int degree = 0; degree <= max_degree; ++degree) {
    for (int trial = 0; trial < 8; ++trial) {
      VectorXd p(degree + 1);
      for (auto& c : p) c = normal(rng);
      polynomials.push_back(p);
    }
  }
  // Degenerate shapes too: a double root of p' and a negligible leading coefficient.
  VectorXd square = VectorXd::Zero(5);
  square(0) = 3.0 / 8.0;
  square(2) = 0.5;
  square(4) = 1.0 / 8.0;  // (2 tau - 1)^4: p' has a triple root at tau = 1/2
  polynomials.push_back(square);
  VectorXd tiny_lead = VectorXd::Ones(max_degree + 1);
  tiny_lead(max_degree) = 1e-300;
  polynomials.push_back(tiny_lead);

  omnitraj::IntervalMinimizer minimizer(max_degree);
  std::vector<omnitraj::Extremum> minima(polynomials.size());
  long calls = 0, critical = 0;
  Count count;
  for (int repeat = 0; repeat < 3; ++repeat) {
    for (std::size_t i = 0; i < polynomials.size(); ++i, ++calls) {
      minima[i] = minimizer.minimize(polynomials[i]);
      critical += minimizer.find_critical_points(polynomials[i]);
    }
  }
  sink = sink + static_cast<double>(critical);
  CHECK(report_region("minimize + find_critical_points, degree 0..64", count, 2 * calls));
  // The minimum is no larger than either end value.
  for (std::size_t i = 0; i < polynomials.size(); ++i) {
    const VectorXd& p = polynomials[i];
    const double ends = std::min(omnitraj::cheb::evaluate(p, 0.0), omnitraj::cheb::evaluate(p, 1.0));
    CHECK(minima[i].value <= ends);
  }
}

// ---- (c) the solver's NLP evaluations after construction ----

void test_reduced_nlp() {
  std::printf("(c) detail::ReducedNlp after construction (points and multipliers made beforehand):\n");
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (const int degree : {4, 9, 16, 32}) {
    for (const int minima : {1, 2, 3}) {
      const Problem p = scenario(degree);
      omnitraj::detail::ReducedNlp nlp(p, minima);
      const int n = nlp.num_free(), m = nlp.num_slots();
      // Points as Ipopt would visit them: the unconstrained optimum, perturbations of it, and far away.
      const VectorXd centre = nlp.unconstrained_optimum();
      std::vector<VectorXd> points{centre};
      for (int i = 0; i < 20; ++i) {
        VectorXd z = centre;
        const double scale = i < 15 ? 0.05 * (i + 1) : 10.0;
        for (auto& v : z) v += scale * normal(rng);
        points.push_back(z);
      }
      VectorXd multipliers(m);
      for (auto& v : multipliers) v = std::abs(normal(rng));
      MatrixXd hessian(n, n);
      VectorXd gradient(n), g(m);
      MatrixXd jacobian(m, n);
      char what[80];

      // What the brief promises: evaluate, the slot accessors, add_slot_hessians.
      {
        Count count;
        for (const VectorXd& z : points) {
          // Ipopt hands over a raw pointer, which the adapter maps.
          const Eigen::Map<const VectorXd> x(z.data(), n);
          nlp.evaluate(x);
          g = nlp.slot_values();
          jacobian = nlp.slot_jacobian();
          hessian.setZero();
          nlp.add_slot_hessians(multipliers.data(), hessian);
          sink = sink + g.sum() + jacobian(0, 0) + hessian(0, 0);
        }
        count.stop();
        std::snprintf(what, sizeof what, "degree %2d, %d minima: evaluate, slots, add_slot_hessians", degree, minima);
        CHECK(report_region(what, count, static_cast<long>(4 * points.size())));
      }
      // The rest of Ipopt's eval_* path (eval_f, eval_grad_f, the Hessian's cost part), reported
      // apart so a failure says which call allocates.
      {
        Count count;
        for (const VectorXd& z : points) {
          nlp.cost_gradient(Eigen::Map<const VectorXd>(z.data(), n), gradient);
          hessian = 2.0 * nlp.cost_hessian();
          sink = sink + gradient(0) + hessian(0, 0);
        }
        count.stop();
        std::snprintf(what, sizeof what, "degree %2d, %d minima: cost_gradient, cost_hessian", degree, minima);
        CHECK(report_region(what, count, static_cast<long>(2 * points.size())));
      }
      {
        Count count;
        for (const VectorXd& z : points) sink = sink + nlp.cost(Eigen::Map<const VectorXd>(z.data(), n));
        count.stop();
        std::snprintf(what, sizeof what, "degree %2d, %d minima: cost", degree, minima);
        CHECK(report_region(what, count, static_cast<long>(points.size())));
      }
    }
  }
}

}  // namespace

int main() {
#ifdef OMNITRAJ_SANITIZED
  std::printf("skipped: a sanitizer owns malloc in this build\n");
  return 77;
#else
  // Valgrind preloads its own allocator and redirects part of this file's to it: the counts would
  // be partial (the controls fail) and memcheck reports mismatched new / free.
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload != nullptr && std::strstr(preload, "vgpreload") != nullptr) {
    std::printf("skipped: valgrind replaces the allocator this test counts with\n");
    return 77;
  }
  test_counter_sees_allocations();
  test_trajectory_loop();
  test_interval_minimizer();
  test_reduced_nlp();
  return check::report();
#endif
}
