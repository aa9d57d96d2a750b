// CubicSpline<D>: a C2 piecewise cubic through data points P_1..P_n, in 2D or 3D.
//
// Fitted by the classical second-derivative (moment) formulation: the knot second
// derivatives M_i solve a tridiagonal system (cyclic for closed curves) in O(n), and each
// segment is then stored in the power form of [HN] eq. (1).
//
// References:
//   [HN] K. Harada, E. Nakamae, "On an algorithm for locating sample points on cubic spline
//        interpolants" (the paper splinepace implements).
//   [dB] C. de Boor, "A practical guide to splines", Springer 1978, ch. IV (end conditions).
//
// Preconditions (checked, splinepace::Error otherwise): at least 2 points (3 distinct for a
// closed curve), all coordinates finite, consecutive points distinct (farther apart than
// 8 ulps of the coordinate scale).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "splinepace/large_allocator.hpp"
#include "splinepace/vec.hpp"

namespace splinepace {

/// How the knot interval t_i of segment i is chosen from the chord P_{i+1} - P_i.
enum class Parameterization {
  chord,        ///< t_i = |P_{i+1} - P_i| (the paper's; parameter ~ arc length)
  centripetal,  ///< t_i = |P_{i+1} - P_i|^(1/2)
  uniform,      ///< t_i = 1
};

/// The two extra conditions that close the moment system.
enum class EndCondition {
  natural,     ///< zero second derivative at both ends (the paper's)
  clamped,     ///< given first derivatives dP/dtau at both ends
  periodic,    ///< closed curve, C2 at the seam P_1
  not_a_knot,  ///< third derivative continuous at the second and second-to-last knots
};

/// The paper's additional data point after P_n (paper §3-2), so that a sequential method
/// that overshoots P_n still evaluates a real spline segment ("run-out").
enum class ExtraPoint {
  none,     ///< no additional point
  last,     ///< the final input point is the additional one (the paper's figure-eight)
  reflect,  ///< append 2 P_n - P_{n-1} (the paper's text)
};

template <int D>
struct FitOptions {
  Parameterization parameterization = Parameterization::chord;
  EndCondition end = EndCondition::natural;
  /// Clamped ends: dP/dtau at P_1 and at the last fitted point (required for clamped,
  /// rejected otherwise). tau is the global parameter, so these are also dP/dt.
  std::optional<Vec<D>> start_tangent;
  std::optional<Vec<D>> end_tangent;
  ExtraPoint extra = ExtraPoint::none;
};

/// One segment in the power form of [HN] eq. (1):
///   P(t) = a[3] t^3 + a[2] t^2 + a[1] t + a[0],   0 <= t <= h.
template <int D>
struct Segment {
  std::array<Vec<D>, 4> a;  ///< a[k] is the coefficient of t^k, one entry per coordinate
  double h;                 ///< the knot interval t_i (the local parameter length)

  Vec<D> position(double t) const { return ((a[3] * t + a[2]) * t + a[1]) * t + a[0]; }
  Vec<D> first_derivative(double t) const { return (a[3] * (3.0 * t) + a[2] * 2.0) * t + a[1]; }
  Vec<D> second_derivative(double t) const { return a[3] * (6.0 * t) + a[2] * 2.0; }
  Vec<D> third_derivative() const { return a[3] * 6.0; }
};

/// A point on the spline addressed by segment index (0-based) and local parameter t.
struct SegmentParam {
  std::size_t segment;
  double t;
};

template <int D>
class CubicSpline {
 public:
  static constexpr int dimension = D;
  /// All segments, the run-out segment of an additional point included (it is last).
  std::span<const Segment<D>> segments() const { return segments_; }
  /// Segments from P_1 to P_n, the range that samples cover (excludes the run-out).
  std::size_t path_segment_count() const { return path_segments_; }
  /// The points the spline interpolates, in order (the additional point included; for a
  /// closed curve the seam P_1 is repeated at the end).
  std::span<const Vec<D>> points() const { return points_; }
  /// Global parameter tau at each knot: knots()[i] starts segment i; size segments()+1.
  std::span<const double> knots() const { return knots_; }
  /// tau of P_n, the end of the sampled range.
  double path_end() const { return knots_[path_segments_]; }
  /// P_n exactly as given (for a closed curve, P_1).
  const Vec<D>& path_end_point() const { return points_[path_segments_]; }
  bool closed() const { return closed_; }
  /// Largest absolute coordinate of the data: the scale for relative tolerances.
  double scale() const { return scale_; }
  const FitOptions<D>& options() const { return options_; }

  /// Segment and local parameter of global parameter tau in [0, knots().back()];
  /// a knot belongs to the segment it starts, except the very end.
  /// @throws Error (invalid_argument) for tau outside that range or not finite.
  SegmentParam locate(double tau) const;

  Vec<D> position(std::size_t segment, double t) const { return segments_[segment].position(t); }
  /// d^order P / dt^order for order 1, 2 or 3 (the same as d/dtau).
  /// @throws Error (invalid_argument) for another order.
  Vec<D> derivative(std::size_t segment, double t, int order) const;
  Vec<D> position(double tau) const;
  Vec<D> derivative(double tau, int order) const;

 private:
  template <int E>
  friend CubicSpline<E> fit_cubic_spline(std::span<const Vec<E>>, const FitOptions<E>&);
  template <int E>
  friend CubicSpline<E> piecewise_cubic(std::vector<Segment<E>>, std::vector<Vec<E>>, bool);
  template <int E>
  friend CubicSpline<E> with_run_out(CubicSpline<E>, ExtraPoint);

  LargeVector<Segment<D>> segments_;
  LargeVector<Vec<D>> points_;
  LargeVector<double> knots_;
  std::size_t path_segments_ = 0;
  bool closed_ = false;
  double scale_ = 0.0;
  FitOptions<D> options_;
};

/// Fits the spline in O(n).
/// @param points the data P_1..P_n (with the additional point last when extra == last).
/// @param options parameterization, end condition, tangents and the additional point.
/// @throws Error too_few_points, non_finite_input, coincident_points (naming the indices),
///         invalid_argument (options that do not fit together, e.g. clamped without
///         tangents, an additional point on a closed curve).
///
/// not-a-knot with n = 3 gives the parabola through the points and with n = 2 the line:
/// the interpolating polynomial of degree n - 1, which is what the condition tends to.
///
/// Example:
///   std::vector<splinepace::Vec2> pts{{{0, 0}}, {{1, 2}}, {{3, 1}}};
///   auto spline = splinepace::fit_cubic_spline<2>(pts, {});
///   splinepace::Vec2 mid = spline.position(spline.path_end() / 2);
template <int D>
CubicSpline<D> fit_cubic_spline(std::span<const Vec<D>> points, const FitOptions<D>& options = {});

/// A spline from ready segments (Catmull–Rom, Kochanek–Bartels, Bézier paths: interpolants.hpp).
/// `points` are the segments' end points exactly as given (segments + 1 of them; for a closed
/// path the last equals the first): the path's ends are these, not polynomial evaluations.
/// @throws Error (coincident_points) for a segment of zero length, (computation_failed) for a
///         segment that is not finite or does not reach its end point (to 1e-9 of the scale),
///         (degenerate_geometry) for coordinates outside the supported range.
template <int D>
CubicSpline<D> piecewise_cubic(std::vector<Segment<D>> segments, std::vector<Vec<D>> points, bool closed);

/// The paper's additional point for any piecewise cubic (the natural spline takes it in
/// fit_cubic_spline): a run-out segment after P_n that sequential methods may step into.
/// The paper fits its spline through the additional point; other interpolants have no such
/// fit, so this is splinepace's extension (docs/paper-notes.md, "other curves"):
///   - ExtraPoint::last: the path's last segment (ending at the final input point) becomes the
///     run-out, the path now ends one point earlier; needs at least two segments;
///   - ExtraPoint::reflect: appends the path continued straight along its end tangent for one
///     more knot interval: P(t) = P_n + P'(P_n) t, C1 at P_n, as long as the last chord or so.
/// @throws Error (invalid_argument) for a closed path, a path that already has a run-out, or
///         ExtraPoint::last on a single segment; (degenerate_geometry) for a zero end tangent
///         with reflect.
template <int D>
CubicSpline<D> with_run_out(CubicSpline<D> path, ExtraPoint extra);

/// Two points closer than this (relative to the coordinate scale) count as coincident.
inline constexpr double coincidence_ulps = 8.0;

/// The largest absolute coordinate of the data must lie in [min_coordinate_scale,
/// max_coordinate_scale]: products of derivatives stay in the double range there.
inline constexpr double min_coordinate_scale = 1e-150;
inline constexpr double max_coordinate_scale = 1e150;

/// A periodic curve's last point within this (relative to the coordinate scale) of its first
/// is the seam itself: exported closed paths carry rounding, and a closing segment shorter
/// than this would be noise, not geometry.
inline constexpr double seam_tolerance = 1e-10;

}  // namespace splinepace
