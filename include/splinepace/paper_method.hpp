// The paper's own realization of target distances, [HN] §3-2 "sample method 2", faithfully,
// with the errata of eq. (11) corrected as docs/paper-notes.md §1 and §2 describe.
//
// From P_1, each step looks for the point at curve distance T_k = L_{k+1} - L_k from the
// previous sample (p, q) on segment i at local parameter t_p:
//   - the gradient (F_x, F_y) of the implicit form (eq. 9) at (p, q) gives the slope
//     dy/dx = -F_x/F_y (eq. 6); if |F_x| <= |F_y| the step is taken in x by eq. (8), else in
//     y by eq. (10), with r = F_x/F_y (or F_y/F_x);
//   - the coordinate step is |M| = T_k / sqrt(1 + r^2) (eq. 11; the paper prints
//     T_k sqrt(1 + r^2): erratum, paper-notes §1), in the direction of travel
//     sigma = sign(c'(t_p)) (the paper's "- |M_i| = 0" assumes c increases: erratum);
//   - eq. (11), sigma (c(t_p + dt) - c(t_p)) - |M| = 0, a cubic in dt, is solved by
//     bisection, bracketed from [0, min(T_k, rest of segment)] by doubling;
//   - if even the segment end falls short, the remaining distance is carried past the
//     data point P_{i+1} (minus the Euclidean chord, or its linear estimate) and the step
//     restarts there; a remainder <= 0 makes P_{i+1} the sample;
//   - past the last segment the last cubic is extrapolated (counted, not hidden).
// Finally the linear end correction in parameter space sends the last sample to P_n:
// tau_k <- tau_k tau(P_n) / tau_M (or spread over the index, or none).
// Where grad F vanishes (a3 = b3 = 0 makes F identically 0; a double point) the step falls
// back to the parametric normal (y', -x'), and counts it.
//
// Planar curves only. First order: the per-step relative error is O(kappa T) (paper-notes
// §1, "Error order"); that error is what this method shows.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/placement.hpp"

namespace splinepace {

/// Which length axis gives L_total ([HN] §3-1 uses the sample method 1 polyline).
enum class LengthAxis { polyline, exact };
/// How the distance past a data point is carried when a step leaves its segment.
enum class Carry {
  euclid,  ///< subtract the chord from the sample to P_{i+1} (the paper: distances are Euclidean)
  linear,  ///< subtract the eq. (8) linear estimate |c(h) - c(t_p)| sqrt(1 + r^2)
};
/// The end correction that sends the last sample to P_n.
enum class Correction {
  param,  ///< tau_k <- tau_k tau(P_n)/tau_M (paper-notes §5.11)
  index,  ///< tau_k <- tau_k + (tau(P_n) - tau_M)(k - 1)/(M - 1)
  none,   ///< no correction (the raw walk)
};
/// Where the slope comes from.
enum class Gradient {
  implicit,        ///< eq. (9) on the paper's global A..J
  implicit_local,  ///< eq. (9) on the segment-local A..J (segment start at the origin)
  parametric,      ///< the normal (y', -x') directly, which eq. (9) is parallel to
};

struct PaperOptions {
  std::size_t m1 = 9;  ///< sample method 1 points per segment (the polyline length axis)
  LengthAxis length = LengthAxis::polyline;
  Carry carry = Carry::euclid;
  Correction correction = Correction::param;
  Gradient gradient = Gradient::implicit;
};

/// Counts of what the walk did.
struct PaperStats {
  std::size_t steps = 0;         ///< eq. (11) solves that produced a sample
  std::size_t carries = 0;       ///< crossings of a data point
  std::size_t x_steps = 0;       ///< steps taken in x (eq. 8)
  std::size_t y_steps = 0;       ///< steps taken in y (eq. 10)
  std::size_t fallbacks = 0;     ///< steps where grad F vanished: (y', -x') used instead
  std::size_t extrapolated = 0;  ///< steps that evaluated the last cubic past its end
  std::size_t on_data_point = 0; ///< samples that collapsed onto a data point (remainder <= 0)
};

struct PaperResult {
  std::vector<Sample<2>> samples;  ///< after the end correction; s is the exact arc length
  double total_length = 0;         ///< L_total on the chosen axis (L_M)
  double raw_end_tau = 0;          ///< tau of the last sample before the correction
  double raw_end_overshoot = 0;    ///< (s(raw last) - L_exact) / L_exact (arc length, relative)
  PaperStats stats;
};

/// Runs the paper's method for relative positions u (any rule; finite, non-decreasing, not
/// all equal).
/// @throws Error (bad_rule_input) for unusable positions; (invalid_argument) for m1 out of range.
PaperResult place_paper(const ArcLengthTable<2>& table, std::span<const double> relative,
                        const PaperOptions& options = {});

}  // namespace splinepace

namespace splinepace {

/// How far a paper-method run is from the exact realization of the same rule, all measured
/// with the exact arc length (paper-notes §4).
struct PaperAccuracy {
  double max_rel_spacing_error = 0;  ///< max |ds_k / T_k - 1|, T_k the exact ideal step
  double rms_rel_spacing_error = 0;
  double max_distance_to_exact = 0;  ///< max |p_k - exact p_k| (same coordinates as the data)
};

PaperAccuracy paper_accuracy(const ArcLengthTable<2>& table, std::span<const double> relative,
                             const PaperResult& result);

}  // namespace splinepace
