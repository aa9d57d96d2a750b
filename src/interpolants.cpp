#include "splinepace/interpolants.hpp"

#include <cfloat>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {
namespace {

/// The cubic Hermite segment from p0 to p1 over [0, h] with tangents m0, m1 (dP/dt).
template <int D>
Segment<D> hermite(const Vec<D>& p0, const Vec<D>& p1, const Vec<D>& m0, const Vec<D>& m1, double h) {
  const Vec<D> slope = (p1 - p0) / h;
  Segment<D> seg;
  seg.h = h;
  seg.a[0] = p0;
  seg.a[1] = m0;
  seg.a[2] = (slope * 3.0 - m0 * 2.0 - m1) / h;
  seg.a[3] = (m0 + m1 - slope * 2.0) / (h * h);
  return seg;
}

template <int D>
std::vector<Vec<D>> checked_points(std::span<const Vec<D>> input, double alpha, bool closed) {
  if (!(alpha >= 0.0 && alpha <= 1.0))
    throw Error(ErrorCode::invalid_argument, "alpha " + std::to_string(alpha) + " must be in [0, 1]");
  std::vector<Vec<D>> p(input.begin(), input.end());
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!all_finite(p[i])) throw Error(ErrorCode::non_finite_input, "points[" + std::to_string(i) + "] is not finite", i);
    scale = std::max(scale, max_abs(p[i]));
  }
  if (closed && p.size() > 1 && norm(p.back() - p.front()) <= seam_tolerance * scale) p.pop_back();  // the seam
  const std::size_t need = closed ? 3 : 2;
  if (p.size() < need)
    throw Error(ErrorCode::too_few_points, std::string(closed ? "a closed" : "an open") + " curve needs at least " +
                                               std::to_string(need) + " points, got " + std::to_string(p.size()));
  const std::size_t m = closed ? p.size() : p.size() - 1;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % p.size();
    if (!(norm(p[j] - p[i]) > coincidence_ulps * DBL_EPSILON * scale))
      throw Error(ErrorCode::coincident_points,
                  "points[" + std::to_string(i) + "] and points[" + std::to_string(j) + "] coincide", j);
  }
  return p;
}

template <int D>
CubicSpline<D> tangent_spline(std::span<const Vec<D>> input, std::span<const Tcb> tcb, double alpha, bool closed) {
  const std::vector<Vec<D>> p = checked_points(input, alpha, closed);
  const std::size_t n = p.size();
  if (!tcb.empty() && tcb.size() != input.size())
    throw Error(ErrorCode::invalid_argument, "tension/continuity/bias: one value per point is needed");
  for (const Tcb& v : tcb)
    if (!std::isfinite(v.tension) || !std::isfinite(v.continuity) || !std::isfinite(v.bias))
      throw Error(ErrorCode::non_finite_input, "tension, continuity and bias must be finite");
  // The neighbours of point i, with phantom ends 2 P_1 - P_2 and 2 P_n - P_{n-1} on an open curve.
  const auto before = [&](std::size_t i) { return i > 0 ? p[i - 1] : closed ? p[n - 1] : p[0] * 2.0 - p[1]; };
  const auto after = [&](std::size_t i) { return i + 1 < n ? p[i + 1] : closed ? p[0] : p[n - 1] * 2.0 - p[n - 2]; };
  const auto interval = [&](const Vec<D>& a, const Vec<D>& b) { return alpha == 0.0 ? 1.0 : std::pow(norm(b - a), alpha); };
  std::vector<Vec<D>> out(n), in(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> prev = before(i), next = after(i);
    const double h0 = interval(prev, p[i]), h1 = interval(p[i], next);
    const Vec<D> a = (p[i] - prev) / h0, b = (next - p[i]) / h1;
    const double wa = h1 / (h0 + h1), wb = h0 / (h0 + h1);
    const Tcb v = tcb.empty() ? Tcb{} : tcb[i];
    const double T = 1.0 - v.tension, C = v.continuity, B = v.bias;
    out[i] = a * (T * (1 + B) * (1 + C) * wa) + b * (T * (1 - B) * (1 - C) * wb);
    in[i] = a * (T * (1 + B) * (1 - C) * wa) + b * (T * (1 - B) * (1 + C) * wb);
  }
  const std::size_t m = closed ? n : n - 1;
  std::vector<Segment<D>> segs;
  std::vector<Vec<D>> pts;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % n;
    segs.push_back(hermite(p[i], p[j], out[i], in[j], interval(p[i], p[j])));
    pts.push_back(p[i]);
  }
  pts.push_back(closed ? p[0] : p[n - 1]);
  return piecewise_cubic<D>(std::move(segs), std::move(pts), closed);
}

}  // namespace

template <int D>
CubicSpline<D> fit_catmull_rom(std::span<const Vec<D>> points, double alpha, bool closed) {
  return tangent_spline<D>(points, {}, alpha, closed);
}

template <int D>
CubicSpline<D> fit_kochanek_bartels(std::span<const Vec<D>> points, std::span<const Tcb> tcb, double alpha,
                                    bool closed) {
  return tangent_spline<D>(points, tcb, alpha, closed);
}

template <int D>
CubicSpline<D> bezier_path(std::span<const BezierSegment<D>> segments) {
  std::vector<Segment<D>> segs;
  std::vector<Vec<D>> pts;
  double scale = 0.0;
  for (const auto& b : segments)
    for (const auto& q : b.p) {
      if (!all_finite(q)) throw Error(ErrorCode::non_finite_input, "a Bézier control point is not finite");
      scale = std::max(scale, max_abs(q));
    }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& q = segments[i].p;
    if (q[0] == q[1] && q[1] == q[2] && q[2] == q[3]) continue;  // zero length: no segment
    if (!pts.empty() && !(norm(q[0] - pts.back()) <= 1e-9 * scale))
      throw Error(ErrorCode::invalid_argument,
                  "Bézier segment " + std::to_string(i + 1) + " does not start where the previous one ends", i);
    Segment<D> seg;
    seg.h = 1.0;
    seg.a[0] = q[0];
    seg.a[1] = (q[1] - q[0]) * 3.0;
    seg.a[2] = (q[0] - q[1] * 2.0 + q[2]) * 3.0;
    seg.a[3] = q[3] - q[0] + (q[1] - q[2]) * 3.0;
    if (pts.empty()) pts.push_back(q[0]);
    segs.push_back(seg);
    pts.push_back(q[3]);
  }
  if (segs.empty()) throw Error(ErrorCode::too_few_points, "the Bézier path has no segment of non-zero length");
  const bool closed = norm(pts.back() - pts.front()) <= seam_tolerance * scale && segs.size() > 1;
  if (closed) pts.back() = pts.front();
  return piecewise_cubic<D>(std::move(segs), std::move(pts), closed);
}

template <int D>
std::vector<BezierSegment<D>> bezier_segments(std::span<const Vec<D>> c) {
  if (c.size() < 4 || (c.size() - 1) % 3 != 0)
    throw Error(ErrorCode::too_few_points,  // bad input (exit 1), not bad usage
                "a Bézier control polygon has 3k + 1 points (P0, C, C, P1, C, C, P2, ...), got " + std::to_string(c.size()),
                c.size() - 1);
  std::vector<BezierSegment<D>> out;
  for (std::size_t i = 0; i + 3 < c.size(); i += 3) out.push_back({{c[i], c[i + 1], c[i + 2], c[i + 3]}});
  return out;
}

template CubicSpline<2> fit_catmull_rom<2>(std::span<const Vec2>, double, bool);
template CubicSpline<3> fit_catmull_rom<3>(std::span<const Vec3>, double, bool);
template CubicSpline<2> fit_kochanek_bartels<2>(std::span<const Vec2>, std::span<const Tcb>, double, bool);
template CubicSpline<3> fit_kochanek_bartels<3>(std::span<const Vec3>, std::span<const Tcb>, double, bool);
template CubicSpline<2> bezier_path<2>(std::span<const BezierSegment<2>>);
template CubicSpline<3> bezier_path<3>(std::span<const BezierSegment<3>>);
template std::vector<BezierSegment<2>> bezier_segments<2>(std::span<const Vec2>);
template std::vector<BezierSegment<3>> bezier_segments<3>(std::span<const Vec3>);

}  // namespace splinepace
