#include "portfolio.hpp"

#include "global_search.hpp"
#include "local_engine.hpp"

#include <algorithm>

namespace omnitraj::detail {

Portfolio::Portfolio(const Options& options, ReducedNlp& nlp, const Trajectory* guess)
    : options_(options),
      nlp_(nlp),
      guess_(guess),
      // Ipopt's rung only where Engine::automatic runs the SQP: an explicit engine is the caller's
      // choice, and beyond sqp_size_limit every rung runs Ipopt already.
      ipopt_rung_(options.engine == Engine::automatic && ipopt_engine() &&
                  nlp.num_free() + nlp.num_slots() <= sqp_size_limit),
      rung_(guess ? Rung::guess : Rung::usual),
      last_(options.portfolio ? Rung::rungs : rung_ + 1) {}

void Portfolio::run(Deadline deadline) {
  while (!solved() && rung_ < last_ && std::chrono::steady_clock::now() < deadline) {
    if (!attempt(deadline)) {
      ++rung_;
      next_ = 0;
    }
  }
}

void Portfolio::record(LocalSolve s) {
  iterations_ += s.result.iterations;
  ++attempts_;
  if (!any_ || better(s.result, best_.result)) best_ = std::move(s);
  any_ = true;
  best_.result.iterations = iterations_;
}

bool Portfolio::attempt(Deadline deadline) {
  const std::size_t i = next_++;
  switch (rung_) {
    case guess:
      if (i > 0) return false;
      record(solve_local(options_, nlp_, {nlp_.from_trajectory(*guess_)}, Start::guess, deadline));
      return true;
    case usual: {
      if (i > 0) return false;
      const auto begin = std::chrono::steady_clock::now();
      usual_.emplace(nlp_);
      LocalSolve s = solve_local(options_, nlp_, *usual_, deadline);
      usual_time_ = std::chrono::steady_clock::now() - begin;
      if (options_.search == Search::global) s = global_search(nlp_, options_, std::move(s), usual_time_, deadline);
      record(std::move(s));
      return true;
    }
    case further:
      if (i == 0) further_.emplace(further_starting_points(nlp_));
      if (i >= further_->size()) return false;
      {
        Options o = options_;
        o.max_iterations = std::min(options_.max_iterations, race_iterations);
        record(solve_local(o, nlp_, {(*further_)[i]}, further_->kind(i), deadline));
      }
      return true;
    case ipopt: {
      if (!ipopt_rung_) return false;
      if (i == 0) ipopt_starts_ = least_violating(portfolio_ipopt_starts);
      if (i >= ipopt_starts_.size()) return false;
      Options o = options_;
      o.engine = Engine::ipopt;
      o.max_iterations = std::min(options_.max_iterations, portfolio_ipopt_iterations);
      record(solve_local(o, nlp_, {ipopt_starts_[i].first}, ipopt_starts_[i].second, deadline));
      return true;
    }
    case global:
      if (i > 0 || options_.search == Search::global) return false;
      {
        LocalSolve incumbent = best_;
        incumbent.result.iterations = 0;  // counted already
        record(global_search(nlp_, options_, std::move(incumbent), usual_time_, deadline));
      }
      return true;
    default: return false;
  }
}

std::vector<std::pair<Eigen::VectorXd, Start>> Portfolio::least_violating(std::size_t count) {
  std::vector<std::pair<double, std::pair<Eigen::VectorXd, Start>>> pool;
  for (std::optional<StartingPoints>* list : {&usual_, &further_}) {
    if (!*list) continue;
    StartingPoints& starts = **list;
    for (std::size_t k = 0; k < starts.size(); ++k)
      pool.push_back({crossings(nlp_, starts[k]).violation, {starts[k], starts.kind(k)}});
  }
  std::stable_sort(pool.begin(), pool.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<Eigen::VectorXd, Start>> out;
  for (std::size_t k = 0; k < pool.size() && k < count; ++k) out.push_back(std::move(pool[k].second));
  return out;
}

std::string Portfolio::rungs_left() const {
  static const char* const names[] = {"the guess", "the default starting points", "the further starting points",
                                      "Ipopt from the least violating starts", "the global search"};
  std::string out;
  for (int r = rung_; r < last_; ++r) {
    if ((r == global && options_.search == Search::global) || (r == ipopt && !ipopt_rung_)) continue;
    out += (out.empty() ? "" : ", ") + std::string(names[r]);
  }
  return out;
}

}  // namespace omnitraj::detail
