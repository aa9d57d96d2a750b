#include "splinepace/measures.hpp"

#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {

template <int D>
double practical_curvature(const CubicSpline<D>& spline, SegmentParam at) {
  // [HN] eq. (5): K = sqrt(x''^2 + y''^2) (and z''^2 in 3D), derivatives by t.
  return norm(spline.derivative(at.segment, at.t, 2));
}

template <int D>
double curvature(const CubicSpline<D>& spline, SegmentParam at) {
  const Vec<D> d1 = spline.derivative(at.segment, at.t, 1);
  const Vec<D> d2 = spline.derivative(at.segment, at.t, 2);
  const double speed = norm(d1);
  if (!(speed > 0.0)) return 0.0;
  // |P' x P''| = sqrt(|P'|^2 |P''|^2 - (P'.P'')^2), computed through the unit tangent to
  // avoid cancellation: |P'' - (P''.T) T| / |P'|^2.
  const Vec<D> tangent = d1 / speed;
  const Vec<D> normal_part = d2 - tangent * dot(d2, tangent);
  return norm(normal_part) / (speed * speed);
}

double signed_curvature(const CubicSpline<2>& spline, SegmentParam at) {
  const Vec2 d1 = spline.derivative(at.segment, at.t, 1);
  const Vec2 d2 = spline.derivative(at.segment, at.t, 2);
  const double speed = norm(d1);
  if (!(speed > 0.0)) return 0.0;
  return (d1[0] * d2[1] - d1[1] * d2[0]) / (speed * speed * speed);
}

template <int D>
std::vector<PolylineVertex<D>> method1_polyline(const CubicSpline<D>& spline, std::size_t m1) {
  if (m1 > 1000000)
    throw Error(ErrorCode::invalid_argument, "m1 = " + std::to_string(m1) + " is absurdly large (at most 10^6)");
  const std::size_t segs = spline.path_segment_count();
  std::vector<PolylineVertex<D>> out;
  out.reserve(segs * (m1 + 1) + 1);
  double length = 0.0;
  Vec<D> prev = spline.points()[0];
  for (std::size_t i = 0; i < segs; ++i) {
    const double h = spline.segments()[i].h;
    for (std::size_t j = 0; j <= m1; ++j) {
      // [HN] sample method 1: t = j t_i / (m + 1), j = 0..m (paper-notes §5.2).
      const double t = h * static_cast<double>(j) / static_cast<double>(m1 + 1);
      const Vec<D> p = spline.position(i, t);
      length += norm(p - prev);
      out.push_back({{i, t}, p, length});
      prev = p;
    }
  }
  const Vec<D> end = spline.path_end_point();
  length += norm(end - prev);
  out.push_back({{segs - 1, spline.segments()[segs - 1].h}, end, length});
  return out;
}

template <int D>
double method1_length(const CubicSpline<D>& spline, std::size_t m1) {
  return method1_polyline(spline, m1).back().length;
}

template double practical_curvature<2>(const CubicSpline<2>&, SegmentParam);
template double practical_curvature<3>(const CubicSpline<3>&, SegmentParam);
template double curvature<2>(const CubicSpline<2>&, SegmentParam);
template double curvature<3>(const CubicSpline<3>&, SegmentParam);
template std::vector<PolylineVertex<2>> method1_polyline<2>(const CubicSpline<2>&, std::size_t);
template std::vector<PolylineVertex<3>> method1_polyline<3>(const CubicSpline<3>&, std::size_t);
template double method1_length<2>(const CubicSpline<2>&, std::size_t);
template double method1_length<3>(const CubicSpline<3>&, std::size_t);

}  // namespace splinepace
