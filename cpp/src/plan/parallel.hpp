#pragma once

#include <omnitraj/version_config.hpp>

#include <algorithm>
#include <cstddef>
#include <exception>

// OMNITRAJ_THREADS: 1 where the standard library has std::thread, 0 where it has none (bare metal:
// GCC's libstdc++ for newlib is built without gthreads and declares no std::mutex), so that the
// planning layer builds for firmware and runs there on the calling thread alone. -DOMNITRAJ_THREADS=0
// forces the sequential path elsewhere too.
#ifndef OMNITRAJ_THREADS
#if defined(__GLIBCXX__) && !defined(_GLIBCXX_HAS_GTHREADS)
#define OMNITRAJ_THREADS 0
#else
#define OMNITRAJ_THREADS 1
#endif
#endif

#if OMNITRAJ_THREADS
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>
#endif

namespace omnitraj::detail {

/// The threads a machine runs at once (at least 1; 1 without threads).
inline std::size_t hardware_threads() {
#if OMNITRAJ_THREADS
  return std::max(1u, std::thread::hardware_concurrency());
#else
  return 1;
#endif
}

/// Calls work(i) for i in [0, count) on up to `threads` threads (0: one per core), the calling
/// thread among them; rethrows the first exception after all have finished. Without threads, on
/// the calling thread in the order of i, with the same outcome (the work items are independent).
template <class Work>
void parallel_for(std::size_t count, int threads, const Work& work) {
#if OMNITRAJ_EXCEPTIONS
  std::exception_ptr failure;
#endif
#if OMNITRAJ_THREADS
  std::mutex failure_mutex;
#endif
  // work(i), the first exception kept for the caller (the firmware profile has none).
  const auto guarded = [&](std::size_t i) {
#if OMNITRAJ_EXCEPTIONS
    try {
      work(i);
    } catch (...) {
#if OMNITRAJ_THREADS
      const std::lock_guard<std::mutex> lock(failure_mutex);
#endif
      if (!failure) failure = std::current_exception();
    }
#else
    work(i);
#endif
  };
#if OMNITRAJ_THREADS
  const std::size_t workers = std::min<std::size_t>(threads > 0 ? static_cast<std::size_t>(threads) : hardware_threads(),
                                                    std::max<std::size_t>(count, 1));
  std::atomic<std::size_t> next{0};
  auto run = [&] {
    for (std::size_t i; (i = next++) < count;) guarded(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
#else
  (void)threads;
  for (std::size_t i = 0; i < count; ++i) guarded(i);
#endif
#if OMNITRAJ_EXCEPTIONS
  if (failure) std::rethrow_exception(failure);
#endif
}

}  // namespace omnitraj::detail
