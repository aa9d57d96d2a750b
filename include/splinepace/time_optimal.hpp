// The fastest motion along a path that keeps within a machine's limits: speed, tangential and
// normal (centripetal) acceleration, and per-axis velocity and acceleration, with given start and
// end speeds (CNC feeds, robot paths, camera moves).
//
// In the phase plane (s, x = v^2) a motion is feasible when x stays under the limit curve (the
// velocity-type limits: v <= V, v^2 kappa <= AN, |v T_i| <= X_i, |v^2 c_i| <= A_i with c the
// curvature vector d^2p/ds^2) and its slope keeps the acceleration limits (x' = 2 a_t,
// |a_t| <= A, |a_t T_i + v^2 c_i| <= A_i). The path is cut into intervals; on each, interval
// arithmetic on the cubic bounds kappa, |T_i| and |c_i| from above and below, which gives two
// problems with a constant cap and a constant symmetric slope bound per interval:
//   - the conservative one (caps and slopes from the upper bounds of the geometry): its optimum
//     is feasible for the path itself, so every limit holds at every instant, not only at
//     samples; it is the profile we use, and its time T is an upper bound of the optimum;
//   - the relaxed one (from the lower bounds): every feasible motion of the path is feasible
//     for it, so its time is a lower bound of the optimum.
// Each problem with piecewise-constant bounds is solved exactly: the largest x under the caps
// whose slope keeps the bounds is the minimum of the forward curve (accelerate at the bound from
// the start speed, cruise under the caps) and the backward one (from the end speed), x linear
// in s on each piece, so a piece has constant tangential acceleration and its time and inverse
// are closed forms. Intervals where the two times differ most are halved until the gap between
// them is below the tolerance: T is then within that relative distance of the true optimum
// (proven, up to rounding, which the bounds are padded against).
//
// With a jerk limit J (|d a_t / dt| <= J) the motion is the moving average, over a window of
// tau seconds, of a plan made as above under tighter bounds (a finite-impulse-response S-curve:
// the averaged acceleration changes by at most the plan's largest change over tau, divided by
// tau, which tau is chosen to keep within J). Averaging over tau mixes the plan's states of tau
// before and after, so the plan keeps, on each interval, the lowest cap and the narrowest
// acceleration range within the distance it can travel in tau on either side (the range valid
// for every x under the caps; that distance from the relaxed problem's profile, which is above
// every feasible motion, then from the plan's own while its own distances stay within the
// ones it was made with): an average of speeds under a cap stays under it, an average of
// accelerations in a range stays in it, so every limit holds at every instant of the averaged
// motion too. The plan stops for 2 A / J at each corner (so the average comes to rest there),
// and holds a start or end speed above 0 over V0 A / J (V1 A / J) of path (so the average starts
// and ends in a cruise, with no acceleration). Not time-optimal (third-order optimality is open
// research): duration() is the plan's time plus tau (less tau/2 for each end that is not at
// rest); free_duration() is the J-free optimum beside it. On a straight line from rest to rest
// that cruises this is the classical S-curve, T = L/V + V/A + A/J.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/motion.hpp"

namespace splinepace {

/// The limits of a machine. Every limit given must be > 0 and finite; v_max and one acceleration
/// limit (a_max or axis_a_max) are needed.
struct MachineLimits {
  double v_max = 0.0;                 ///< |v| <= v_max
  std::optional<double> a_max;        ///< |tangential acceleration| <= a_max
  std::optional<double> a_normal;     ///< v^2 kappa <= a_normal (default: a_max; +inf: no limit)
  std::vector<double> axis_v_max;     ///< |v T_i| <= axis_v_max[i] (empty, or one per axis)
  std::vector<double> axis_a_max;     ///< |a_t T_i + v^2 c_i| <= axis_a_max[i] (empty, or one per axis)
  std::optional<double> j_max;        ///< |d a_t / dt| <= j_max (the moving-average S-curve above)
  double v_start = 0.0, v_end = 0.0;  ///< speeds at the start and the end (>= 0)
  /// Stop refining when (T - lower bound) / T is below this.
  double gap_tolerance = 1e-6;
  /// At most this many intervals (then the gap reached is reported as it is): about 10 s here.
  std::size_t max_intervals = std::size_t{1} << 20;
};

/// Which limit sets the cap or the slope of an interval.
enum class LimitKind { v_max, a_max, a_normal, axis_v, axis_a, stop };
const char* limit_name(LimitKind kind);

/// A piece of the profile: from arc length s0 to s1 (of the travelled distance, laps included),
/// x = v^2 linear from x0 to x1, entered at time t0.
struct ProfilePiece {
  double s0, s1, x0, x1, t0;
  double slope;     ///< dx/ds (twice the tangential acceleration), exactly the limit's
  LimitKind limit;  ///< what holds the motion on this piece (a cap, or the slope's limit)
  int axis = -1;    ///< the axis, for axis_v and axis_a
};

/// Where a different limit takes over, along the travelled distance.
struct SwitchPoint {
  double s;
  LimitKind limit;
  int axis = -1;
};

/// The largest value a quantity reaches on the profile, and where (arc length travelled).
struct LimitPeak {
  double value = 0.0, s = 0.0;
};

/// The limit curve at a point of the path: the largest speed the velocity-type limits allow there
/// with no tangential acceleration, min(v_max, sqrt(a_normal / kappa), axis_v_max_i / |T_i|,
/// sqrt(axis_a_max_i / |c_i|)) with c = d^2p/ds^2 (a term whose limit is not given, or whose
/// geometry vanishes, does not bind). Exact geometry at the point; the profile's speed stays
/// under it at every instant (its caps bound these terms from below over each interval).
/// @throws Error (invalid_argument) for a segment or parameter off the spline.
template <int D>
double speed_limit(const CubicSpline<D>& spline, SegmentParam at, const MachineLimits& limits);

namespace detail {
/// The jerk-limited motion: its plan as pieces of constant acceleration in time (stops
/// included), held before and after (at the start and end speeds), and averaged over tau.
struct TimedPiece {
  double t0, s0, v0, a;
  long double area;  ///< the integral of s over the plan's time before t0
};
struct JerkMotion {
  std::vector<TimedPiece> plan;
  double plan_duration = 0.0, v_start = 0.0, v_end = 0.0;
  double tau = 0.0, shift = 0.0, duration = 0.0;
};
}  // namespace detail

template <int D>
class TimeOptimalProfile {
 public:
  /// The profile over `laps` times the path (laps > 1 needs a closed path: the motion starts and
  /// ends at P_1 with the start and end speeds, at full speed through the seams in between).
  /// @throws Error (invalid_argument) for a missing or bad limit, a closed-path mismatch;
  ///         (computation_failed) for a start or end speed above the limit curve, or a stretch
  ///         where the limits allow no motion (naming the arc length and the limit).
  TimeOptimalProfile(const ArcLengthTable<D>& table, const MachineLimits& limits, std::size_t laps = 1);

  /// Traversal time of the motion: without a jerk limit the profile's (an upper bound of the
  /// optimum, within the gap of the proven lower bound); with one the S-curve's.
  double duration() const { return jerk_ ? jerk_->duration : duration_; }
  /// The J-free profile's time, and the proven lower bound of the J-free optimum.
  double free_duration() const { return duration_; }
  double lower_bound() const { return lower_bound_; }
  /// The averaging window of the jerk-limited motion (seconds; 0 without a jerk limit).
  double jerk_window() const { return jerk_ ? jerk_->tau : 0.0; }
  double travelled() const { return travelled_; }
  std::size_t interval_count() const { return intervals_; }

  struct State {
    double s;      ///< arc length travelled
    double speed;  ///< v
    double accel;  ///< tangential acceleration
  };
  /// The state of the motion at time t in [0, duration()].
  /// @throws Error (invalid_argument) for t outside.
  State at(double t) const;

  /// The J-free profile's pieces and where a different limit takes over on it.
  const std::vector<ProfilePiece>& pieces() const { return pieces_; }
  std::vector<SwitchPoint> switch_points() const;

  /// Largest values the motion reaches: speed, |tangential acceleration|, normal acceleration,
  /// per axis |velocity| and |acceleration|, and |jerk| (measured at each piece's ends and middle
  /// with the path's own geometry, the jerk exactly; the bounds hold everywhere by construction).
  struct Peaks {
    LimitPeak speed, accel, a_normal, jerk;
    std::vector<LimitPeak> axis_v, axis_a;
  };
  Peaks peaks() const;

 private:
  const ArcLengthTable<D>* table_;
  MachineLimits limits_;
  std::size_t laps_;
  double travelled_ = 0.0, duration_ = 0.0, lower_bound_ = 0.0;
  std::size_t intervals_ = 0;
  std::vector<ProfilePiece> pieces_;

  std::optional<detail::JerkMotion> jerk_;
};

/// How a limits motion is sampled: at a controller's rate (`fps`: times k / fps while before the
/// traversal time T, then the last sample at T exactly, so the last interval may be shorter), or
/// `count` samples spaced evenly over T (first at 0, last at T).
struct TimeGrid {
  std::optional<double> fps;
  std::optional<std::size_t> count;
};

/// The samples of `fps` over `duration` seconds: the times k / fps below it, then the duration.
/// @throws Error (invalid_argument) unless fps > 0 and finite, or for more than 10^9.
std::size_t fps_sample_count(double duration, double fps);

/// The motion as a rule's Motion, as the other rules give it, so every method places it:
/// fractions of the distance travelled, the rates in theta = t / T, and each sample's time.
/// @throws Error (invalid_argument) unless the grid has exactly one of fps and count (>= 2).
template <int D>
Motion limits_motion(const TimeOptimalProfile<D>& profile, const TimeGrid& grid);

/// The same from the path's table and the machine's limits (the profile made on the way).
/// @throws Error as TimeOptimalProfile and the overload above.
template <int D>
Motion limits_motion(const ArcLengthTable<D>& table, const MachineLimits& limits, const TimeGrid& grid,
                     std::size_t laps = 1);

}  // namespace splinepace
