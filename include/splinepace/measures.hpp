// Pointwise measures along a spline and the paper's sample method 1 polyline.
//
//   practical_curvature  [HN] eq. (5): K = sqrt(x''(t)^2 + y''(t)^2) = |P''(t)|. Not a
//                        curvature: it approximates |kappa| only where |P'| ~ 1, which chord
//                        length parameterization makes roughly true.
//   curvature            the true curvature magnitude |P' x P''| / |P'|^3 (0 where P' = 0).
//   signed_curvature     2D only: (x' y'' - y' x'') / |P'|^3.
//   method1_polyline     [HN] §2, sample method 1: on each segment, t = j h_i / (m1 + 1) for
//                        j = 0..m1, plus P_n. Its length is the paper's length axis (Fig. 1).
#pragma once

#include <cstddef>
#include <vector>

#include "splinepace/cubic_spline.hpp"

namespace splinepace {

/// [HN] eq. (5) at (segment, t).
template <int D>
double practical_curvature(const CubicSpline<D>& spline, SegmentParam at);

/// |kappa| at (segment, t); 0 where the speed vanishes (a cusp).
template <int D>
double curvature(const CubicSpline<D>& spline, SegmentParam at);

/// Signed curvature of a planar curve (positive turning left).
double signed_curvature(const CubicSpline<2>& spline, SegmentParam at);

/// One vertex of the sample method 1 polyline.
template <int D>
struct PolylineVertex {
  SegmentParam at;
  Vec<D> point;
  double length;  ///< polyline length from P_1 (the Fig. 1 abscissa)
};

/// [HN] sample method 1 over the sampled range P_1..P_n with m1 points per segment
/// (m1 + 1 intervals each). The last vertex is P_n exactly.
/// @throws Error (invalid_argument) for m1 > 10^6.
template <int D>
std::vector<PolylineVertex<D>> method1_polyline(const CubicSpline<D>& spline, std::size_t m1);

/// Total length of method1_polyline(spline, m1).
template <int D>
double method1_length(const CubicSpline<D>& spline, std::size_t m1);

}  // namespace splinepace
