// Exact arc length of a CubicSpline<D>: s(tau) = integral of |P'(t)| dt, and its inverse.
//
// Each segment is cut into panels on which the 8-point Gauss–Legendre rule is accurate to
// about 1e-14 of the segment length. Panels are found once, adaptively (a panel is kept
// when the rule over it agrees with the rule over its two halves), after first cutting
// at the minima of the speed |P'(t)|: at a cusp the speed has a kink there (|P'| ~ |t - t0|),
// and on either side it is smooth again. Panel-start arc lengths are summed with
// compensation. Any length inside a panel is then one 8-point rule from the panel start,
// which is at least as accurate as the panel's own rule. The total error is estimated (not
// proven) at <= 1e-14 L: the panels' test compares the rule with itself on halves, and a segment
// whose refinement stops at a cap instead is listed by unresolved_segments().
//
// Why shorter intervals are safe with fewer points: the n-point rule's error on an
// interval of width w, for an integrand analytic in a Bernstein ellipse of half-width
// rho, behaves like (w / 2 rho)^(2n). A panel accepted at relative 1e-14 by the 8-point
// rule has (w / 2 rho)^16 <= 1e-14, so on any sub-interval of width <= w/8 the 4-point
// rule errs by about (1/8)^8 (1e-14)^(1/2) ~ 6e-15 relative to that sub-interval's length.
//
// The inverse tau(s) finds the panel by binary search and solves s(t) = s by a Newton
// iteration safeguarded by bisection on the panel's bracket.
//
// Complexity: build O(n) (times the panels per segment, 1 for most segments); s(tau) and
// tau(s) O(log n).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "splinepace/cubic_spline.hpp"

namespace splinepace {

/// The accuracy panels are built to, relative to their segment's length (see above).
inline constexpr double arc_length_relative_accuracy = 1e-14;

/// The 8-point Gauss–Legendre rule on [-1, 1] (nodes ascending; exact for degree 15).
struct GaussLegendre8 {
  static constexpr std::array<double, 8> node{
      -0.96028985649753623168, -0.79666647741362673959, -0.52553240991632898582, -0.18343464249564980494,
      0.18343464249564980494,  0.52553240991632898582,  0.79666647741362673959,  0.96028985649753623168};
  static constexpr std::array<double, 8> weight{
      0.10122853629037625915, 0.22238103445337447054, 0.31370664587788728734, 0.36268378337836198297,
      0.36268378337836198297, 0.31370664587788728734, 0.22238103445337447054, 0.10122853629037625915};
};

/// The 4-point Gauss–Legendre rule on [-1, 1] (exact for degree 7), for short intervals.
struct GaussLegendre4 {
  static constexpr std::array<double, 4> node{-0.86113631159405257522, -0.33998104358485626480,
                                              0.33998104358485626480, 0.86113631159405257522};
  static constexpr std::array<double, 4> weight{0.34785484513745385737, 0.65214515486254614263,
                                                0.65214515486254614263, 0.34785484513745385737};
};

/// n-point Gauss–Legendre arc length of `seg` over [t0, t1]. The squared speeds are
/// formed first and square-rooted together, so the loop vectorizes; where a square could
/// overflow or underflow (coordinates beyond ~1e145), norm() is used instead.
template <class Rule, int D>
inline double gauss_rule_arc_length(const Segment<D>& seg, double t0, double t1) {
  constexpr std::size_t n = Rule::node.size();
  const double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1);
  std::array<double, n> sq;
  unsigned safe = 1;  // bitwise, not &&: no branch per node, so the loop vectorizes
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> d = seg.first_derivative(mid + half * Rule::node[i]);
    sq[i] = dot(d, d);
    safe &= static_cast<unsigned>(sq[i] > 1e-290) & static_cast<unsigned>(sq[i] < 1e290);
  }
  double sum = 0.0;
  if (safe) {
    for (std::size_t i = 0; i < n; ++i) sum += Rule::weight[i] * std::sqrt(sq[i]);
  } else {
    for (std::size_t i = 0; i < n; ++i) sum += Rule::weight[i] * norm(seg.first_derivative(mid + half * Rule::node[i]));
  }
  return sum * half;
}

/// Arc length of segment `seg` over [t0, t1] by one 4-point rule.
template <int D>
inline double gauss4_arc_length(const Segment<D>& seg, double t0, double t1) {
  return gauss_rule_arc_length<GaussLegendre4>(seg, t0, t1);
}

/// Arc length of segment `seg` over its local interval [t0, t1] by one 8-point rule.
template <int D>
inline double gauss_arc_length(const Segment<D>& seg, double t0, double t1) {
  return gauss_rule_arc_length<GaussLegendre8>(seg, t0, t1);
}

/// The caps of the table's refinement, which only bound pathological input (smooth or cusped
/// segments resolve far earlier): a segment that reaches one is listed by
/// ArcLengthTable::unresolved_segments(). Lower caps are for tests and for trading accuracy
/// for a bounded build.
struct ArcLengthLimits {
  int max_depth = 60;                          ///< halvings of a segment's interval
  std::size_t max_panels_per_segment = 4096;   ///< panels of one segment
};

/// Arc-length table of a spline. Holds a pointer to the spline: the spline must outlive it.
template <int D>
class ArcLengthTable {
 public:
  /// `threads` workers find the panels of contiguous ranges of segments (0: one per core);
  /// the table is the same for any number of them (the sums run in one order afterwards).
  /// @throws Error (degenerate_geometry) if a length is not finite.
  explicit ArcLengthTable(const CubicSpline<D>& spline, unsigned threads = 1, ArcLengthLimits limits = {});

  const CubicSpline<D>& spline() const { return *spline_; }
  /// Length of the sampled range P_1..P_n (the run-out of an additional point excluded).
  double path_length() const { return knot_length_[spline_->path_segment_count()]; }
  /// Length of every segment, run-out included.
  double total_length() const { return knot_length_.back(); }
  /// Arc length from P_1 to the start of each segment (size segments + 1).
  std::span<const double> knot_lengths() const { return knot_length_; }
  /// Length of one segment: the sum of its own panels (not a difference of running sums, which
  /// would lose the digits of a short segment late in a long path).
  double segment_length(std::size_t segment) const { return segment_length_[segment]; }
  std::size_t panel_count() const { return panel_t_.size(); }
  /// Segments (0-based, ascending) whose refinement stopped at a cap (ArcLengthLimits, or a
  /// panel too narrow to halve) before the panels agreed with their halves: their lengths are
  /// not known to the table's accuracy. Empty for any curve but pathological ones.
  std::span<const std::size_t> unresolved_segments() const { return unresolved_; }

  /// s at (segment, t).
  double length_at(SegmentParam at) const;
  /// s(tau) for tau in [0, knots().back()].
  double length_at(double tau) const { return length_at(spline_->locate(tau)); }
  /// The point at arc length s in [0, total_length()]: tau(s) as (segment, t).
  /// @throws Error (invalid_argument) for s outside that range or not finite.
  SegmentParam param_at(double s) const;

  // Panel access for the placement methods: panel p lies in segment panel_segment(p),
  // spans local [panel_start(p), panel_end(p)] and starts at arc length panel_length(p).
  std::size_t first_panel(std::size_t segment) const { return segment_panel_[segment]; }
  std::size_t panel_segment(std::size_t p) const { return panel_seg_[p]; }
  double panel_start(std::size_t p) const { return panel_t_[p]; }
  double panel_end(std::size_t p) const {
    return p + 1 < panel_t_.size() && panel_seg_[p + 1] == panel_seg_[p] ? panel_t_[p + 1]
                                                                         : spline_->segments()[panel_seg_[p]].h;
  }
  double panel_length(std::size_t p) const { return panel_s_[p]; }
  double panel_end_length(std::size_t p) const {
    return p + 1 < panel_s_.size() ? panel_s_[p + 1] : knot_length_.back();
  }
  /// The panel whose arc-length range holds s (the last one for s = total_length()).
  std::size_t panel_of_length(double s) const;
  /// The panel of segment `segment` whose parameter range holds t.
  std::size_t panel_of_param(std::size_t segment, double t) const;

 private:
  const CubicSpline<D>* spline_;
  LargeVector<double> knot_length_;
  LargeVector<double> segment_length_;
  std::vector<std::size_t> unresolved_;
  LargeVector<std::size_t> segment_panel_;  // first panel of each segment (+ sentinel)
  LargeVector<std::size_t> panel_seg_;
  LargeVector<double> panel_t_;
  LargeVector<double> panel_s_;
};

}  // namespace splinepace
