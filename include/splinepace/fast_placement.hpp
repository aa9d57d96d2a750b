// Method::fast: the inverse arc length t(s) approximated once, per piece of the path, by a
// polynomial in s, with an error bound that is checked at build time; then placing a sample is
// one polynomial and one cubic evaluation, with no root finding.
//
// Build, about 2 us per segment at the default tolerance. A piece lies in one arc-length panel
// (arc_length.hpp: the speed is smooth on it, so t(s) is too). On a piece [t0, t1], t(s) is
// interpolated at the images of the 13 Chebyshev–Lobatto points in t: their arc lengths are
// running sums of short 4-point rules, so no inversion is needed, and they lie close to
// Chebyshev points in s. The interpolant (degree 12) is kept in the power basis of
// u = (2 s - s0 - s1)/(s1 - s0) in [-1, 1] (two cache lines per piece, Horner's rule). Its
// error is then measured, not assumed: midway between neighbouring nodes (where an
// interpolant's error peaks), in one gap of each pair mirrored about the middle (the peaks
// of the nodes' error come in such pairs), the exact arc length of the approximated
// parameter is compared with the requested one; the piece's bound is twice the largest measured error, plus eight
// times the accuracy of the arc lengths themselves (1e-14 of the segment's length). Pieces are
// chosen from a first trial over the whole panel: its error, which the decay of the
// coefficients leaves, predicts how many equal parts meet the tolerance (the error scales as
// the 13th power of the width); a part that still fails is halved.
//
// The tolerance is absolute, in arc length: for M samples over length L at 1e-6 of the ideal
// step, 1e-6 L/(M - 1). error_bound() reports the largest bound over all pieces. A tolerance
// below what rounding leaves (about 32 ulps of the arc length) is not met: pieces stop
// splitting there, and error_bound() says what was reached.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/placement.hpp"

namespace splinepace {

/// Coefficients per piece of FastInverse (degree 12: at 1e-6 of the step nearly every panel is
/// one piece, and a degree-12 piece builds faster than a degree-15 one; measured 12 to 15).
inline constexpr std::size_t fast_inverse_terms = 13;

template <int D>
class FastPlacer;
namespace kernels {
template <int D>
struct FastPiece;
}

template <int D>
class FastInverse {
 public:
  /// Holds a pointer to the table: the table (and its spline) must outlive this.
  /// @throws Error (invalid_argument) unless tolerance > 0 and finite; (computation_failed) where the
  ///         bound overflows (a path about 1e308 long).
  FastInverse(const ArcLengthTable<D>& table, double tolerance);

  const ArcLengthTable<D>& table() const { return *table_; }
  double tolerance() const { return tolerance_; }
  /// The bound on the error |s(t(s)) - s| over the path (arc-length units): estimated from the
  /// errors measured at build time (twice the largest, plus the table's accuracy), not proven.
  double error_bound() const { return bound_; }
  std::size_t piece_count() const { return start_.size(); }

  /// The piece holding arc length s (the last for the path length).
  std::size_t piece_of(double s) const;
  std::size_t segment(std::size_t p) const { return segment_[p]; }
  /// Places non-decreasing targets into `out` (same size) piece by piece: the inner loop over
  /// the targets of one piece has no search and no branches, so it pipelines (and vectorizes).
  /// s in the results is the target.
  /// @throws Error (invalid_argument) if the targets decrease or leave [0, path length].
  void place_sorted(std::span<const double> targets, std::span<Sample<D>> out) const;
  double piece_start(std::size_t p) const { return start_[p]; }
  double piece_end(std::size_t p) const { return p + 1 < start_.size() ? start_[p + 1] : end_; }

 private:
  friend class FastPlacer<D>;
  /// Places `count` targets of piece p with the processor's kernel: place_sorted and FastPlacer
  /// share it, so that a batch and one target at a time give the same bits.
  void place_in_piece(std::size_t p, const double* targets, std::size_t count, Sample<D>* out) const;
  Sample<D> place_one_in_piece(std::size_t p, double target) const;
  kernels::FastPiece<D> piece(std::size_t p) const;  // what the kernels take of piece p
  /// Builds [t0, t1] of a segment (s0 = s(t0)), halving until the tolerance is met; returns
  /// the arc length at t1.
  double build_piece(std::size_t segment, double t0, double t1, double s0, int depth);
  /// A piece's bound from its measured error: twice that (the peaks lie near, not at, the
  /// check points) plus eight times the accuracy of the arc lengths it was measured with (the
  /// table's, relative to the segment's length: the build's sums of 4-point rules and the
  /// table's 8-point rule, each about that accurate, were seen to differ by up to four times
  /// it on extreme curves found by fuzzing).
  double piece_bound(std::size_t segment, double error) const {
    return 2.0 * error + 8.0 * arc_length_relative_accuracy * table_->segment_length(segment);
  }
  void add_piece(std::size_t segment, double t0, double t1, double start, double mid, double inv_half,
                 const std::array<double, fast_inverse_terms>& coeff, double error);

  const ArcLengthTable<D>* table_;
  double tolerance_;
  double bound_ = 0.0;
  std::size_t piece_budget_ = 0;  // pieces beyond which none is split further
  double end_ = 0.0;
  LargeVector<double> start_, mid_, inv_half_;
  LargeVector<std::size_t> segment_;
  LargeVector<std::array<double, fast_inverse_terms>> coeff_;
  LargeVector<std::array<double, 2>> range_;  // each piece's [t0, t1]
};

/// Places targets with a FastInverse, marching through its pieces; s in the result is the
/// target (the exact arc length is within error_bound() of it).
template <int D>
class FastPlacer {
 public:
  explicit FastPlacer(const FastInverse<D>& inverse) : inverse_(&inverse) {}
  /// @throws Error (invalid_argument) for a target outside [0, path length] or not finite.
  Sample<D> place(double target);

 private:
  const FastInverse<D>* inverse_;
  std::size_t piece_ = 0;
};

}  // namespace splinepace
