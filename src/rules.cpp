#include "splinepace/rules.hpp"

#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {

void check_sample_count(std::size_t count) {
  if (count < 2)
    throw Error(ErrorCode::invalid_argument, "sample count " + std::to_string(count) + " is too small; need at least 2");
  if (count > max_sample_count)
    throw Error(ErrorCode::invalid_argument,
                "sample count " + std::to_string(count) + " is absurdly large (at most 10^9)");
}

std::vector<double> uniform_positions(std::size_t count) {
  check_sample_count(count);
  std::vector<double> u(count);
  for (std::size_t k = 0; k < count; ++k) u[k] = static_cast<double>(k);
  return u;
}

std::vector<double> map_to_targets(std::span<const double> u, double length) {
  if (u.size() < 2)
    throw Error(ErrorCode::bad_rule_input, "need at least 2 relative positions, got " + std::to_string(u.size()));
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (!std::isfinite(u[k]))
      throw Error(ErrorCode::bad_rule_input, "relative position " + std::to_string(k + 1) + " is not finite", k);
    if (k > 0 && u[k] < u[k - 1])
      throw Error(ErrorCode::bad_rule_input,
                  "relative position " + std::to_string(k + 1) + " decreases; positions must be non-decreasing", k);
  }
  // Halved so that the span of values near the double range does not overflow.
  const double first = 0.5 * u.front(), span = 0.5 * u.back() - first;
  if (!(span > 0.0))
    throw Error(ErrorCode::bad_rule_input, "all relative positions are equal; the motion covers no distance",
                u.size() - 1);
  std::vector<double> targets(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) targets[k] = length * ((0.5 * u[k] - first) / span);
  targets.back() = length;
  return targets;
}

}  // namespace splinepace
