// The curvature rule of [HN] §3-1: consecutive samples enclose equal amounts of K (eq. 5),
// so samples crowd where the curve bends and spread where it is straight.
//
// The measure m is K or, as a variant, the true curvature |kappa|.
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
//   - curvature_positions_exact integrates K exactly (path_integral.hpp) against the exact
//     arc length s, inverts that and returns exact arc lengths.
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
#include "splinepace/path_integral.hpp"

namespace splinepace {

/// Which bending measure m is shared out.
enum class CurvatureQuantity {
  K,      ///< the paper's K = |P''| (eq. 5)
  kappa,  ///< the true curvature magnitude |kappa|
};

/// What m is integrated against.
enum class CurvatureMeasure {
  length,     ///< m ds (or m dLambda on the polyline axis): the chosen reading
  parameter,  ///< m dtau: the paper's step (a) read literally
};

struct CurvatureOptions {
  CurvatureQuantity quantity = CurvatureQuantity::K;
  CurvatureMeasure measure = CurvatureMeasure::length;
  /// Density m / mean(m) + floor (mean over the measure in use), so straight runs are not
  /// crossed in one jump; 0 is the paper's rule. On a straight path the floor alone
  /// remains: constant speed.
  double floor = 0.0;
};

/// The paper's curvature rule: positions Lambda_1 = 0 <= ... <= Lambda_M = polyline length
/// on the sample-method-1 axis with m1 points per segment.
/// @throws Error (degenerate_geometry) if the path does not bend and there is no floor;
///         (invalid_argument) for a count, m1 or floor out of range.
template <int D>
std::vector<double> curvature_positions_polyline(const CubicSpline<D>& spline, std::size_t m1, std::size_t count,
                                                 const CurvatureOptions& options = {});

/// The running integral of the rule's density (m, or m / mean(m) + floor) along the exact
/// path, against ds or dtau.
/// @throws Error (degenerate_geometry) if the path does not bend and there is no floor.
template <int D>
PathIntegral<D> curvature_integral(const ArcLengthTable<D>& table, const CurvatureOptions& options = {});

/// The curvature rule realized exactly: arc lengths s_1 = 0 <= ... <= s_M = path length.
/// @throws Error as curvature_integral; (invalid_argument) for a count out of range.
template <int D>
std::vector<double> curvature_positions_exact(const ArcLengthTable<D>& table, std::size_t count,
                                              const CurvatureOptions& options = {});

}  // namespace splinepace
