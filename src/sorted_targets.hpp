// A check of a batch's targets in one pass. Internal to the library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace splinepace::detail {

/// Whether the targets lie in [+0, total] and do not decrease, in one pass of integer arithmetic,
/// which vectorizes on every x86-64 (compares of doubles into flags do not on the baseline SSE2,
/// and this pass runs once per sample). For doubles in [+0, total] the bit patterns order as
/// unsigned integers do and stay below 2^63, so a difference that goes negative (top bit set)
/// flags a target past the end or out of order; a set sign bit flags a negative target, and a
/// NaN's pattern lies above any finite total's. -0 is flagged too: on false, the caller's exact
/// checks say what is wrong (or that nothing is).
inline bool sorted_within(std::span<const double> targets, double total) {
  const auto bits = [](double x) {  // (std::bit_cast: not in Emscripten 3.1's libc++)
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  const std::uint64_t end = bits(total);
  if (targets.empty()) return true;
  std::uint64_t flags = bits(targets[0]) | (end - bits(targets[0]));
  for (std::size_t k = 1; k < targets.size(); ++k) {  // (each its own two loads: no recurrence to keep it scalar)
    const std::uint64_t b = bits(targets[k]);
    flags |= b | (end - b) | (b - bits(targets[k - 1]));
  }
  return (flags >> 63) == 0;
}

}  // namespace splinepace::detail
