// No heap allocation in the solver's inner loop: the promise of reduced_nlp.hpp ("evaluate() and the
// accessors do not allocate"), which every Ipopt iteration relies on. allocation_counter.hpp counts
// every heap call of the process (its controls run in test_allocations).

#include "allocation_counter.hpp"
#include "check.hpp"

#include "plan/reduced_nlp.hpp"
#include "plan/sqp.hpp"
#include "plan/starting_points.hpp"

#include <omnitraj/trajectory/paper.hpp>
#include <omnitraj/trajectory/problem.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

using Eigen::MatrixXd;
using Eigen::VectorXd;
using omnitraj::Problem;

namespace {

// The paper's scenario 1 (obstacles, speed and acceleration limits: every kind of slot) at a degree.
Problem scenario(int degree) {
  Problem p = omnitraj::paper_scenario(1).problem;
  p.degree = degree;
  return p;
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

// ---- (d) the SQP engine's iterations after construction ----

void test_sqp() {
  std::printf("(d) detail::Sqp::run after construction (its workspace and the NLP's made beforehand):\n");
  for (const int degree : {4, 9, 16}) {
    for (const int number : {1, 2}) {
      Problem p = omnitraj::paper_scenario(number).problem;
      p.degree = degree;
      omnitraj::detail::ReducedNlp nlp(p, 2);
      omnitraj::detail::Sqp sqp(nlp);
      omnitraj::detail::StartingPoints starts(nlp);
      const VectorXd z0 = starts.front(), none;
      // A cold run, then a warm one from its optimum with its multipliers (the Planner's replan).
      Count cold;
      const omnitraj::detail::SqpStatus first = sqp.run(nlp, z0, none, false, 1e-8, 100, omnitraj::detail::Deadline::max());
      cold.stop();
      const VectorXd z = sqp.z(), multipliers = sqp.multipliers();
      const int iterations = sqp.iterations();
      Count warm;
      const omnitraj::detail::SqpStatus second = sqp.run(nlp, z, multipliers, true, 1e-8, 100, omnitraj::detail::Deadline::max());
      warm.stop();
      char what[96];
      std::snprintf(what, sizeof what, "scenario %d, degree %2d: cold run, %d iterations", number, degree, iterations);
      CHECK(first == omnitraj::detail::SqpStatus::converged && second == omnitraj::detail::SqpStatus::converged);
      CHECK(report_region(what, cold, 1));
      std::snprintf(what, sizeof what, "scenario %d, degree %2d: warm run from its optimum", number, degree);
      CHECK(report_region(what, warm, 1));
    }
  }
}

}  // namespace

int main() {
  if (const char* why = counting_unavailable()) {
    std::printf("skipped: %s\n", why);
    return 77;
  }
  test_reduced_nlp();
  test_sqp();
  return check::report();
}
