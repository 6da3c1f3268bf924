// SPDX-License-Identifier: MIT
// analysis/map: the collision map: a pair's region in (t, s), its box and the low robot's TLVSTC.
// Library-internal: independent pieces of work (a region's blocks of samples, plan's pairs) run
// on several threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace collmap::analysis::internal {

/// Runs f(i) for every i in [0, n) on `jobs` threads (in order on this thread when jobs <= 1),
/// each thread taking the next i as it finishes one. The first exception thrown is rethrown
/// once every thread has ended.
template <class F>
void parallel_for(std::size_t n, unsigned jobs, const F& f) {
  if (jobs <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> threads;
  std::exception_ptr error;
  std::mutex error_mutex;
  for (unsigned t = 0; t < std::min<std::size_t>(jobs, n); ++t) {
    threads.emplace_back([&] {
      for (std::size_t i = next++; i < n; i = next++) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace collmap::analysis::internal
