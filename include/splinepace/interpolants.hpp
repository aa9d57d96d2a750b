// Other piecewise cubics than the natural spline, as CubicSpline<D> (so every rule, method and
// output works on them): Catmull–Rom, Kochanek–Bartels (TCB) and cubic Bézier paths.
//
// Catmull–Rom with parameter exponent alpha (0 uniform, 0.5 centripetal, 1 chordal): knot
// intervals h_i = |P_{i+1} - P_i|^alpha; the tangent at P_i (dP/dt) is the blend of the
// one-sided slopes a = (P_i - P_{i-1})/h_{i-1} and b = (P_{i+1} - P_i)/h_i,
//   m_i = (h_i a + h_{i-1} b) / (h_{i-1} + h_i),
// which is the Barry–Goldman pyramid's tangent (for alpha = 0: (P_{i+1} - P_{i-1})/2); each
// segment is the cubic Hermite between P_i and P_{i+1} with those tangents. Open curves use the
// phantom points 2 P_1 - P_2 and 2 P_n - P_{n-1}; closed ones wrap around.
//
// Kochanek–Bartels (1984) with tension T, continuity C and bias B per point: the outgoing and
// incoming tangents at P_i are
//   out = (1 - T) [(1 + B)(1 + C) w_a a + (1 - B)(1 - C) w_b b],
//   in  = (1 - T) [(1 + B)(1 - C) w_a a + (1 - B)(1 + C) w_b b],
// with w_a = h_i/(h_{i-1} + h_i), w_b = h_{i-1}/(h_{i-1} + h_i). For alpha = 0 these are the
// paper's formulas ((1 - T)(1 + B)(1 + C)/2 (P_i - P_{i-1}) + ...); for alpha > 0 the slopes are
// blended with the knot-interval weights, so that T = C = B = 0 is Catmull–Rom for every alpha.
//
// Cubic Bézier segments (control points P0, P1, P2, P3, local parameter 0..1) in the power form
// of [HN] eq. (1): a0 = P0, a1 = 3 (P1 - P0), a2 = 3 (P0 - 2 P1 + P2), a3 = P3 - P0 + 3 (P1 - P2).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "splinepace/cubic_spline.hpp"

namespace splinepace {

struct Tcb {
  double tension = 0.0, continuity = 0.0, bias = 0.0;
};

template <int D>
struct BezierSegment {
  std::array<Vec<D>, 4> p;  ///< start, two control points, end
};

/// @throws Error for fewer than 2 points (3 when closed), coincident consecutive points,
///         non-finite input, alpha outside [0, 1].
template <int D>
CubicSpline<D> fit_catmull_rom(std::span<const Vec<D>> points, double alpha = 0.5, bool closed = false);

/// `tcb` has one entry per point (empty: all zero, i.e. Catmull–Rom).
/// @throws Error as fit_catmull_rom, and for a tcb of the wrong size or not finite.
template <int D>
CubicSpline<D> fit_kochanek_bartels(std::span<const Vec<D>> points, std::span<const Tcb> tcb, double alpha = 0.5,
                                    bool closed = false);

/// The path of Bézier segments, each starting where the previous ends (to 1e-9 of the scale).
/// Segments whose four control points coincide (zero length) are dropped.
/// @throws Error for no segments left, a gap between segments, non-finite points.
template <int D>
CubicSpline<D> bezier_path(std::span<const BezierSegment<D>> segments);

/// Segments from a control polygon P0, C, C, P1, C, C, P2, ... (3k + 1 points).
/// @throws Error (invalid_argument) for a count that is not 3k + 1 with k >= 1.
template <int D>
std::vector<BezierSegment<D>> bezier_segments(std::span<const Vec<D>> control_points);

}  // namespace splinepace
