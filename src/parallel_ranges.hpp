// Work split into contiguous ranges, one per thread. Internal to the library.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace splinepace::detail {

/// The number of ranges to split `n` items into for `threads` workers (0: one per core), so
/// that each range holds at least `least` items (below that a thread costs more than it saves).
inline unsigned range_count(std::size_t n, unsigned threads, std::size_t least) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / least)));
}

/// Runs work(w, begin, end) for the `ranges` contiguous ranges of [0, n), on as many threads
/// (on the caller's alone for one range); rethrows the first range's exception, if any.
template <class Work>
void run_ranges(std::size_t n, unsigned ranges, Work work) {
  if (ranges <= 1) {
    work(0u, std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(ranges);
  for (unsigned w = 0; w < ranges; ++w)
    pool.emplace_back([&, w] {
      try {
        work(w, n * w / ranges, n * (w + 1) / ranges);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace splinepace::detail
