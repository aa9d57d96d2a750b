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

std::vector<double> increments_positions(std::span<const double> d) {
  if (d.empty()) throw Error(ErrorCode::invalid_argument, "no increments given; need at least 1 (2 samples)");
  check_sample_count(d.size() + 1);
  std::vector<double> u(d.size() + 1);
  double sum = 0.0, carry = 0.0;  // Neumaier summation: sum + carry is the exact running sum
  u[0] = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i]))
      throw Error(ErrorCode::bad_rule_input, "increment " + std::to_string(i + 1) + " is not finite", i);
    if (d[i] < 0.0)
      throw Error(ErrorCode::bad_rule_input,
                  "increment " + std::to_string(i + 1) + " is negative; positions must be non-decreasing", i);
    const double next = sum + d[i];
    carry += std::fabs(sum) >= d[i] ? (sum - next) + d[i] : (d[i] - next) + sum;
    sum = next;
    u[i + 1] = sum + carry;
    if (!std::isfinite(u[i + 1]))
      throw Error(ErrorCode::bad_rule_input,
                  "increments overflow at increment " + std::to_string(i + 1) + "; their sum must be finite", i);
  }
  return u;
}

void check_relative_positions(std::span<const double> u) {
  if (u.size() < 2)
    throw Error(ErrorCode::bad_rule_input, "need at least 2 relative positions, got " + std::to_string(u.size()));
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (!std::isfinite(u[k]))
      throw Error(ErrorCode::bad_rule_input, "relative position " + std::to_string(k + 1) + " is not finite", k);
    if (k > 0 && u[k] < u[k - 1])
      throw Error(ErrorCode::bad_rule_input,
                  "relative position " + std::to_string(k + 1) + " decreases; positions must be non-decreasing", k);
  }
  if (!(u.back() > u.front()))
    throw Error(ErrorCode::bad_rule_input, "all relative positions are equal; the motion covers no distance",
                u.size() - 1);
}

std::vector<double> map_to_targets(std::span<const double> u, double length) {
  check_relative_positions(u);
  // Halved near the top of the double range, so that the span does not overflow (and only
  // there, so that a span of a few subnormals does not halve to zero).
  const double half = std::fmax(std::fabs(u.front()), std::fabs(u.back())) > 1e300 ? 0.5 : 1.0;
  const double first = half * u.front(), span = half * u.back() - first;
  std::vector<double> targets(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) targets[k] = length * ((half * u[k] - first) / span);
  targets.back() = length;
  return targets;
}

}  // namespace splinepace
