// A check of a batch's targets in one pass. Internal to the library.
#pragma once

#include <bit>
#include <cstdint>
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
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  const std::uint64_t end = bits(total);
  std::uint64_t flags = 0, previous = 0;
  for (const double t : targets) {
    const std::uint64_t b = bits(t);
    flags |= b | (end - b) | (b - previous);
    previous = b;
  }
  return (flags >> 63) == 0;
}

}  // namespace splinepace::detail
