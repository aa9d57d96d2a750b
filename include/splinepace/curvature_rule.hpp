// The curvature rule of [HN] §3-1: consecutive samples enclose equal amounts of K (eq. 5),
// so samples crowd where the curve bends and spread where it is straight.
//
// Sample k of M sits where the running integral of K reaches C_end (k - 1)/(M - 1) (M - 1
// gaps, so the last sample is the path end: paper-notes §5.4). The relative position of a
// sample is its distance along the length axis.
//
// Two realizations:
//   - curvature_positions_polyline is the paper's reading (paper-notes §2 step 3): K at the
//     sample-method-1 points (measures.hpp), integrated by the trapezoid rule against the
//     polyline length Lambda (the Fig. 1 axis), inverted consistently with that rule (K
//     linear within each interval, so the integral is quadratic there). Positions are
//     values of Lambda.
//   - CurvatureIntegral integrates K exactly (adaptive Gauss–Legendre on the arc-length
//     panels) against the exact arc length s; curvature_positions_exact inverts it and
//     returns exact arc lengths.
// CurvatureMeasure::parameter integrates K dtau instead of K ds: the reading of the paper's
// step (a), "integrate in parameter space" (paper-notes §5.4); positions are still lengths.
//
// A curve that does not bend (a straight line: K is rounding noise) has no curvature to
// share out, and the rule refuses it.
#pragma once

#include <cstddef>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"

namespace splinepace {

/// What K is integrated against.
enum class CurvatureMeasure {
  length,     ///< K ds (or K dLambda on the polyline axis): the chosen reading
  parameter,  ///< K dtau: the paper's step (a) read literally
};

/// The paper's curvature rule: positions Lambda_1 = 0 <= ... <= Lambda_M = polyline length
/// on the sample-method-1 axis with m1 points per segment.
/// @throws Error (degenerate_geometry) if the path does not bend; (invalid_argument) for a
///         count or m1 out of range.
template <int D>
std::vector<double> curvature_positions_polyline(const CubicSpline<D>& spline, std::size_t m1, std::size_t count,
                                                 CurvatureMeasure measure = CurvatureMeasure::length);

/// The running integral of K along the exact path P_1..P_n, and its inverse.
/// Holds a pointer to the table: the table (and its spline) must outlive it.
template <int D>
class CurvatureIntegral {
 public:
  /// @throws Error (degenerate_geometry) if the path does not bend or the integral is not finite.
  explicit CurvatureIntegral(const ArcLengthTable<D>& table, CurvatureMeasure measure = CurvatureMeasure::length);

  const ArcLengthTable<D>& table() const { return *table_; }
  CurvatureMeasure measure() const { return measure_; }
  /// The integral of K over the whole path.
  double total() const { return piece_value_.back(); }
  /// The integral of K from P_1 to (segment, t).
  double value_at(SegmentParam at) const;
  /// A point where the integral equals `value` in [0, total()] (the end of the path for
  /// total()); where K vanishes over a stretch, any point of it.
  /// @throws Error (invalid_argument) for a value outside that range or not finite.
  SegmentParam param_at(double value) const;

 private:
  double density(std::size_t segment, double t) const;
  double integrate(std::size_t segment, double t0, double t1) const;
  void add_piece(std::size_t segment, double t0, double t1, double whole, double tolerance, int depth);

  const ArcLengthTable<D>* table_;
  CurvatureMeasure measure_;
  // Pieces on which the 8-point rule is accurate; piece p starts at (segment, t) and the
  // integral up to its start is piece_value_[p] (one more entry: the total).
  std::vector<std::size_t> piece_segment_;
  std::vector<double> piece_t_;
  std::vector<double> piece_end_t_;
  std::vector<double> piece_value_;
};

/// The curvature rule realized exactly: arc lengths s_1 = 0 <= ... <= s_M = path length.
/// @throws Error (invalid_argument) for a count out of range.
template <int D>
std::vector<double> curvature_positions_exact(const CurvatureIntegral<D>& integral, std::size_t count);

}  // namespace splinepace
