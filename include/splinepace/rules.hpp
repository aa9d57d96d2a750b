// Relative-position rules ([HN] §3-1) and the linear map to target arc lengths.
//
// A rule gives numbers u_1 <= u_2 <= ... <= u_M (any units). The map of design.md,
//   L_k = L (u_k - u_1) / (u_M - u_1),
// sends u_1 to the start of the curve and u_M to its end; the realization methods then
// place sample k at arc length L_k.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace splinepace {

/// Largest sample count accepted anywhere (a guard against absurd requests).
inline constexpr std::size_t max_sample_count = 1'000'000'000;

/// @throws Error (invalid_argument) unless 2 <= count <= max_sample_count.
void check_sample_count(std::size_t count);

/// Constant speed: u_k = k - 1.
/// @throws Error (invalid_argument) for a count out of range.
std::vector<double> uniform_positions(std::size_t count);

/// Target of sample k (1-based) of M at constant speed over length L: L (k - 1)/(M - 1),
/// exactly L for k = M.
inline double uniform_target(std::size_t k, std::size_t count, double length) {
  return length * (static_cast<double>(k - 1) / static_cast<double>(count - 1));
}

/// Positions from increments ([HN] Fig. 6): u_1 = 0, u_{k+1} = u_k + d_k, so M = d.size() + 1.
/// The sum is compensated, so long runs of small increments do not drift.
/// @throws Error (bad_rule_input, item = index of the increment) for an increment that is
///         negative or not finite, or a sum that overflows; (invalid_argument) for no increments.
std::vector<double> increments_positions(std::span<const double> increments);

/// @throws Error (bad_rule_input, item = index of the first bad value) unless the u are
///         finite, non-decreasing and not all equal, and there are at least 2.
void check_relative_positions(std::span<const double> relative);

/// The linear map L_k = L (u_k - u_1)/(u_M - u_1); the last target is exactly L.
/// @throws Error (bad_rule_input) as check_relative_positions.
std::vector<double> map_to_targets(std::span<const double> relative, double length);

}  // namespace splinepace
