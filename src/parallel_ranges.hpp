// Work split into contiguous ranges, one per thread. Internal to the library.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace splinepace::detail {

/// The number of ranges to split `n` items into for `threads` workers (0: one per core), so
/// that each range holds at least `least` items (below that a thread costs more than it saves).
inline unsigned range_count(std::size_t n, unsigned threads, std::size_t least) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / least)));
}

/// Runs work(w, begin, end) for the `ranges` contiguous ranges of [0, n): range 0 on the caller's
/// thread, each other on a thread of its own (a thread's start costs a millisecond or more on a
/// virtual machine whose other core sleeps: the caller works meanwhile); rethrows the first
/// range's exception, if any.
template <class Work>
void run_ranges(std::size_t n, unsigned ranges, Work work) {
  if (ranges <= 1) {
    work(0u, std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(ranges);
  const auto run = [&](unsigned w) {
    try {
      work(w, n * w / ranges, n * (w + 1) / ranges);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < ranges; ++w) {
    try {
      pool.emplace_back(run, w);
    } catch (const std::system_error&) {  // no more threads (or none, as in a browser): the caller's
      run(w);
    }
  }
  run(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace splinepace::detail
