#include "local_engine.hpp"

#include "sqp.hpp"

#include <omnitraj/plan/engine.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace omnitraj {

std::string to_string(Engine engine) {
  switch (engine) {
    case Engine::automatic: return "auto";
    case Engine::sqp: return "sqp";
    case Engine::ipopt: return "ipopt";
  }
  return "unknown";
}

namespace detail {
namespace {

class SqpEngine final : public LocalEngine {
 public:
  Engine kind() const override { return Engine::sqp; }
  LocalSolve minimize(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                      const Eigen::VectorXd& multipliers0, Deadline deadline) const override {
    return solve_sqp(options, nlp, z0, multipliers0, options.max_iterations, deadline);
  }
};

std::atomic<const LocalEngine*> registered_ipopt{nullptr};

LocalSolve run(const LocalEngine& engine, const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
               const Eigen::VectorXd& multipliers0, Deadline deadline) {
  LocalSolve s = engine.minimize(options, nlp, z0, multipliers0, deadline);
  s.result.engine = engine.kind();
  return s;
}

}  // namespace

const LocalEngine& sqp_engine() {
  static const SqpEngine engine;
  return engine;
}

const LocalEngine* ipopt_engine() { return registered_ipopt.load(std::memory_order_acquire); }

void set_ipopt_engine(const LocalEngine* engine) { registered_ipopt.store(engine, std::memory_order_release); }

LocalSolve minimize(const Options& options, ReducedNlp& nlp, const Eigen::VectorXd& z0,
                    const Eigen::VectorXd& multipliers0, Deadline deadline) {
  const LocalEngine* ipopt = ipopt_engine();
  switch (options.engine) {
    case Engine::sqp: return run(sqp_engine(), options, nlp, z0, multipliers0, deadline);
    case Engine::ipopt: return run(*ipopt, options, nlp, z0, multipliers0, deadline);  // validate() checked it is there
    case Engine::automatic: break;
  }
  if (ipopt && nlp.num_free() + nlp.num_slots() > sqp_size_limit) return run(*ipopt, options, nlp, z0, multipliers0, deadline);
  Options first = options;
  // A route's pieces take more steps to settle than one polynomial: its SQP keeps the whole limit.
  if (nlp.num_pieces() == 1) first.max_iterations = std::min(options.max_iterations, automatic_sqp_iterations);
  LocalSolve s = run(sqp_engine(), first, nlp, z0, multipliers0, deadline);
  // A route's NLP holds only the items near each piece: its certificate, of them all, is the
  // exchange's to answer (route.hpp), not Ipopt's.
  const Status status = s.result.status;
  const bool refuted = status == Status::uncertified && nlp.num_pieces() == 1;
  if ((status != Status::numerical_error && !refuted) || !ipopt || std::chrono::steady_clock::now() >= deadline) return s;
  // Ipopt from the same start (the SQP's end point may have wandered), in what is left.
  LocalSolve fallback = run(*ipopt, options, nlp, z0, multipliers0, deadline);
  fallback.result.iterations += s.result.iterations;
  return fallback;
}

}  // namespace detail
}  // namespace omnitraj
