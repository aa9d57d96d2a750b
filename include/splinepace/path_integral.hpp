// The running integral along the path P_1..P_n of a non-negative density, and its inverse:
// the machinery behind every rule that shares something out equally between samples (the
// curvature rule: equal integral of K ds; the speed rule: equal time, the integral of ds/v).
//
// The density is given per unit of the global parameter tau (so an arc-length density f(s)
// is passed as f |P'|). The path is cut at the arc-length panels (arc_length.hpp), where the
// speed is smooth, and each panel is split adaptively until the 8-point Gauss–Legendre rule
// agrees with its two halves to `relative_tolerance` of the total (spread over tau). Values
// inside a piece are one 8-point rule from the piece start; the inverse is Newton on the
// piece, safeguarded by bisection.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "splinepace/arc_length.hpp"

namespace splinepace {

template <int D>
class PathIntegral {
 public:
  /// Density per unit tau at (segment, t); must be finite and >= 0.
  using Density = std::function<double(std::size_t segment, double t)>;

  /// Holds a pointer to the table: the table (and its spline) must outlive the integral.
  /// @throws Error (computation_failed) naming the arc length where the density is negative
  ///         or not finite, or if the total is not finite; what the density throws.
  PathIntegral(const ArcLengthTable<D>& table, Density density, double relative_tolerance = 1e-14);

  const ArcLengthTable<D>& table() const { return *table_; }
  double total() const { return piece_value_.back(); }
  double density(std::size_t segment, double t) const;
  /// The integral from P_1 to (segment, t).
  double value_at(SegmentParam at) const;
  /// A point where the integral equals `value` in [0, total()] (the path end for total());
  /// where the density vanishes over a stretch, a point of that stretch.
  /// @throws Error (invalid_argument) for a value outside that range or not finite.
  SegmentParam param_at(double value) const;

 private:
  double integrate(std::size_t segment, double t0, double t1) const;
  void add_piece(std::size_t segment, double t0, double t1, double whole, double tolerance, int depth);

  const ArcLengthTable<D>* table_;
  Density density_;
  // Piece p spans [piece_t_[p], piece_end_t_[p]] of segment piece_segment_[p]; the integral
  // up to its start is piece_value_[p] (one more entry: the total).
  std::vector<std::size_t> piece_segment_;
  std::vector<double> piece_t_;
  std::vector<double> piece_end_t_;
  std::vector<double> piece_value_;
  std::size_t piece_budget_ = 0;  // most pieces the adaptive split may make
};

/// Arc lengths s_1 = 0 <= ... <= s_M = path length at which the integral reaches
/// total (k - 1)/(M - 1): M samples sharing the integral equally.
/// @throws Error (invalid_argument) for a count out of range.
template <int D>
std::vector<double> equal_share_lengths(const PathIntegral<D>& integral, std::size_t count);

}  // namespace splinepace
