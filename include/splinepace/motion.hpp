// A motion: where M samples go along a path, as fractions q_k of its length (sample k at
// arc length q_k L), with the time derivatives that a rule defined in time knows exactly.
//
// Sample k is at the time fraction theta_k = (k - 1)/(M - 1). Rules defined by positions
// (curvature, increments, positions: rules.hpp, curvature_rule.hpp) become a motion by the
// linear map of design.md, q_k = (u_k - u_1)/(u_M - u_1), and carry no derivatives. Rules
// defined in time carry dq/dtheta and d2q/dtheta2:
//   uniform  q = theta;
//   accel    constant acceleration from speed v0 to v1 (relative units):
//            u(theta) = v0 theta + (v1 - v0) theta^2 / 2, q = u / u(1);
//   ease     q = easing(theta), CSS easing (easing.hpp); may leave [0, 1] ("back" easings);
//   speed    the object moves with speed v(point); samples are equally spaced in time, the
//            time from s to s + ds being ds / v.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/easing.hpp"

namespace splinepace {

struct Motion {
  std::vector<double> fraction;  ///< q_k
  std::vector<double> rate;      ///< dq/dtheta at sample k; empty when the rule does not define it
  std::vector<double> rate2;     ///< d2q/dtheta2 at sample k; empty likewise
  std::vector<double> time;      ///< seconds at sample k, for rules with their own clock (empty: theta_k x duration)

  std::size_t size() const { return fraction.size(); }
  bool has_rates() const { return !rate.empty(); }
  /// True when the fractions never decrease and run from 0 to 1 (what the paper's method needs).
  bool forward_over_path() const;
};

/// The linear map of positions u_1..u_M onto [0, 1].
/// @throws Error (bad_rule_input) as check_relative_positions.
Motion motion_from_positions(std::span<const double> relative);

/// A user rule: positions u_k = f(theta_k) from any callable double(double).
template <class F>
std::vector<double> positions_from(std::size_t count, F&& f);

Motion uniform_motion(std::size_t count);

/// @throws Error (invalid_argument) unless v0, v1 >= 0, finite and not both 0.
Motion accel_motion(std::size_t count, double v0 = 0.0, double v1 = 1.0);

/// With `rates`, also the speed and its rate from the easing's derivatives.
/// @throws Error (computation_failed) with `rates`, where the easing's speed is unbounded at
///         a sample (a vertical tangent of the curve).
Motion ease_motion(std::size_t count, const Easing& easing, bool rates = true);

/// What a speed function sees at a point of the path.
template <int D>
struct PathPoint {
  SegmentParam at;
  Vec<D> point;
  double s;           ///< arc length from P_1
  double s_fraction;  ///< s / L
  double K;           ///< eq. (5)
  double kappa;       ///< |curvature|
};

template <int D>
using SpeedFunction = std::function<double(const PathPoint<D>&)>;

/// The point of the path at (segment, t), with its arc length and curvatures.
template <int D>
PathPoint<D> path_point(const ArcLengthTable<D>& table, SegmentParam at);

/// Samples equally spaced in time for speed v: the integral of ds / v is shared equally.
/// @throws Error (bad_rule_input) naming the first arc length where v is zero, negative or
///         not finite (the path is scanned at 17 points per segment and at every quadrature
///         node), or where it falls to 1e-10 of its largest or below between the scan's points
///         (found from each local minimum of the scan by a golden-section search: a zero of v
///         makes the time to pass it unbounded); (invalid_argument) for a count out of range.
template <int D>
Motion speed_motion(const ArcLengthTable<D>& table, std::size_t count, const SpeedFunction<D>& speed);

template <class F>
std::vector<double> positions_from(std::size_t count, F&& f) {
  std::vector<double> u(count);
  for (std::size_t k = 0; k < count; ++k)
    u[k] = f(count > 1 ? static_cast<double>(k) / static_cast<double>(count - 1) : 0.0);
  return u;
}

}  // namespace splinepace
