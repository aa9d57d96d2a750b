// Realization of target arc lengths on the curve ([HN] §3-2): find the point at arc length
// L_k from P_1 for each target.
//
// Method::exact inverts the exact arc length of arc_length.hpp by a march. It keeps the
// previous sample's parameter and its arc length as an unevaluated sum of two doubles, so
// that s(t) for the next target is that sum plus the arc length of the short interval
// between the two samples: errors then scale with the step, not with the total length,
// and nothing drifts. The interval is integrated by a 4-point Gauss–Legendre rule when it
// is at most 1/8 of its panel (there the 8-point rule's panel accuracy implies the
// 4-point rule's, see arc_length.hpp), else by the 8-point rule from the panel start.
// Each target starts from a second-order Taylor prediction t_prev + dL/v - v' dL^2/(2 v^3)
// and takes Halley steps, safeguarded by bisection on the panel, stopping when the
// predicted next correction is below rounding (one step in the usual case). Targets may
// come in any order; increasing ones cost amortized O(1).
// Deviation from [HN]: the paper's method replaces arc length by a linearization of
// eq. (7) and a Euclidean distance; this method is exact to rounding instead.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"

namespace splinepace {

enum class Method {
  exact,  ///< exact arc-length inversion (to rounding)
};

/// One placed sample.
template <int D>
struct Sample {
  std::size_t segment;  ///< 0-based segment index (printed 1-based)
  double t;             ///< local parameter in [0, h_segment]
  double tau;           ///< global parameter
  Vec<D> point;
  double s;       ///< exact arc length from P_1 at the sample
  double target;  ///< the requested arc length L_k
};

/// Places targets one at a time, keeping the state of the march between calls.
/// Holds a pointer to the table: the table (and its spline) must outlive the placer.
template <int D>
class ExactPlacer {
 public:
  explicit ExactPlacer(const ArcLengthTable<D>& table);

  /// The sample at arc length `target` in [0, path length]. The target 0 gives P_1 and the
  /// path length gives P_n exactly (for a closed curve, P_1 as the end of the last segment).
  /// @throws Error (invalid_argument) for a target outside that range or not finite.
  Sample<D> place(double target);

 private:
  const ArcLengthTable<D>* table_;
  std::size_t panel_ = 0;  // panel of the previous sample
  double t_ = 0.0;         // its local parameter
  double s_hi_ = 0.0;      // its arc length, s_hi_ + s_lo_ (compensated)
  double s_lo_ = 0.0;
  double v_ = -1.0;        // speed and its derivative at the last Halley point, within one
                           // tiny step of t_: the next prediction (v_ < 0: not known)
  double dv_ = 0.0;
};

/// The exact method for targets that do not decrease (every rule's), in batches (the kernels of
/// kernels.hpp): per panel of the arc-length table, each target starts from a quintic Hermite
/// seed of t(s); its arc length is the previous seed's plus the two-point Hermite rule on the
/// speed and its first four derivatives at both seeds (the 8-point rule on gaps longer than 1/8
/// of the panel), and one step that solves the fourth-order Taylor model of s(t) - L (two for a
/// far seed) finishes it, accepted when the step is within 1e-3 of the panel width and its
/// predicted error below rounding. No sample waits for the one before, and each stage is a loop
/// without branches over whole vectors (rare cases are flagged and redone after it), so the
/// stages vectorize. The ends, panels that end where the speed nearly vanishes, coordinates near
/// the 1e+-150 limits and any sample whose test fails go to ExactPlacer. The results agree with
/// ExactPlacer's to rounding.
/// @throws Error (invalid_argument) for a target outside [0, path length], a decreasing
///         target, or an `out` of another size.
template <int D>
void place_exact_sorted(const ArcLengthTable<D>& table, std::span<const double> targets, std::span<Sample<D>> out);

/// Places every target with the exact method (place_exact_sorted when they do not decrease,
/// else ExactPlacer one at a time).
template <int D>
std::vector<Sample<D>> place_exact(const ArcLengthTable<D>& table, std::span<const double> targets);

/// Places targets into `out` (same size) with `threads` workers (0: one per core), each
/// marching a contiguous range with its own ExactPlacer. The results agree with place_exact's
/// to rounding (each range starts its march afresh).
/// @throws Error as ExactPlacer::place (the first error of any worker), (invalid_argument) for
///         an `out` of the wrong size.
template <int D>
void place_exact_parallel(const ArcLengthTable<D>& table, std::span<const double> targets, std::span<Sample<D>> out,
                          unsigned threads = 0);

}  // namespace splinepace
