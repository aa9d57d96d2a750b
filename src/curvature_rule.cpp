#include "splinepace/curvature_rule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "compensated_sum.hpp"
#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/rules.hpp"

namespace splinepace {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// Rounding in the data (eps * scale) becomes a second derivative of about eps scale / h^2
/// on a segment of knot interval h (and a curvature of about eps scale / chord^2); the
/// moment solve amplifies it by a small factor. An integral no larger than this (with a wide
/// margin) is noise: the path is straight.
constexpr double noise_margin = 1e4;

template <int D>
double noise_density(const CubicSpline<D>& spline, std::size_t segment, CurvatureQuantity quantity) {
  const double h = quantity == CurvatureQuantity::K
                       ? spline.segments()[segment].h
                       : norm(spline.points()[segment + 1] - spline.points()[segment]);
  return noise_margin * eps * spline.scale() / (h * h);
}

[[noreturn]] void straight_path() {
  throw Error(ErrorCode::degenerate_geometry,
              "the curvature rule needs a path that bends: the curvature is zero along it (a straight line); "
              "give it a floor (--floor F) or use another rule");
}

void check_options(const CurvatureOptions& o) {
  if (!(o.floor >= 0.0 && o.floor <= 1e12))
    throw Error(ErrorCode::invalid_argument, "curvature floor " + std::to_string(o.floor) + " must be in [0, 1e12]");
}

/// The measure m at a point of a segment (per unit tau when against the parameter, per
/// unit tau times |P'| when against length).
template <int D>
double bending_density(const Segment<D>& seg, double t, const CurvatureOptions& o) {
  const Vec<D> d2 = seg.second_derivative(t);
  if (o.quantity == CurvatureQuantity::K) {
    const double k = norm(d2);  // eq. (5)
    return o.measure == CurvatureMeasure::length ? k * norm(seg.first_derivative(t)) : k;
  }
  const Vec<D> d1 = seg.first_derivative(t);
  const double speed = norm(d1);
  if (!(speed > 0.0)) return 0.0;  // a cusp: the curvature convention of measures.hpp
  const Vec<D> tangent = d1 / speed;
  const double normal = norm(d2 - tangent * dot(d2, tangent));  // |kappa| |P'|^2
  return o.measure == CurvatureMeasure::length ? normal / speed : normal / (speed * speed);
}

}  // namespace

template <int D>
std::vector<double> curvature_positions_polyline(const CubicSpline<D>& spline, std::size_t m1, std::size_t count,
                                                 const CurvatureOptions& options) {
  check_sample_count(count);
  check_options(options);
  const std::vector<PolylineVertex<D>> poly = method1_polyline(spline, m1);
  const std::size_t nv = poly.size();
  // m at the method-1 points; cumulative trapezoid C of m dLambda (or m dtau).
  std::vector<double> m(nv), weight(nv - 1), c(nv);
  for (std::size_t j = 0; j < nv; ++j)
    m[j] = options.quantity == CurvatureQuantity::K ? practical_curvature(spline, poly[j].at)
                                                     : curvature(spline, poly[j].at);
  detail::CompensatedSum noise;
  double axis = 0.0;
  for (std::size_t j = 0; j + 1 < nv; ++j) {
    // The last interval ends at P_n, which the polyline addresses as (last segment, h).
    const double dtau = poly[j + 1].at.segment == poly[j].at.segment
                            ? poly[j + 1].at.t - poly[j].at.t
                            : spline.segments()[poly[j].at.segment].h - poly[j].at.t;
    weight[j] = options.measure == CurvatureMeasure::length ? poly[j + 1].length - poly[j].length : dtau;
    axis += weight[j];
    noise.add(weight[j] * noise_density(spline, poly[j].at.segment, options.quantity));
  }
  const auto accumulate = [&] {
    detail::CompensatedSum sum;
    c[0] = 0.0;
    for (std::size_t j = 0; j + 1 < nv; ++j) {
      sum.add(0.5 * weight[j] * (m[j] + m[j + 1]));
      c[j + 1] = sum.value();
    }
  };
  accumulate();
  if (!std::isfinite(c.back()))
    throw Error(ErrorCode::degenerate_geometry, "the integral of the curvature along the path is not finite");
  const bool straight = !(c.back() > noise.value());
  if (straight && options.floor == 0.0) straight_path();
  if (options.floor > 0.0) {
    const double mean = c.back() / axis;
    for (double& x : m) x = (straight ? 0.0 : x / mean) + options.floor;
    accumulate();
  }
  const double total = c.back();

  std::vector<double> u(count);
  u[0] = 0.0;
  std::size_t j = 0;
  for (std::size_t s = 1; s + 1 < count; ++s) {
    const double target = total * (static_cast<double>(s) / static_cast<double>(count - 1));
    while (j + 2 < nv && c[j + 1] < target) ++j;  // targets increase: march
    // In interval j, m(f) = m0 + f (m1 - m0) for f in [0, 1], so
    // C = c_j + w (m0 f + (m1 - m0) f^2 / 2): solve that quadratic for f, stably.
    const double m0 = m[j], m1v = m[j + 1];
    const double r = std::max(0.0, target - c[j]) / weight[j];
    const double root = m0 * m0 + 2.0 * (m1v - m0) * r;
    const double den = m0 + std::sqrt(std::max(0.0, root));
    const double f = den > 0.0 ? std::clamp(2.0 * r / den, 0.0, 1.0) : 0.0;
    u[s] = std::max(u[s - 1], poly[j].length + f * (poly[j + 1].length - poly[j].length));
  }
  u[count - 1] = poly.back().length;
  return u;
}

template <int D>
PathIntegral<D> curvature_integral(const ArcLengthTable<D>& table, const CurvatureOptions& options) {
  check_options(options);
  const CubicSpline<D>& spline = table.spline();
  const auto segments = spline.segments();
  PathIntegral<D> raw(table, [segments, options](std::size_t i, double t) {
    return bending_density(segments[i], t, options);
  });
  double noise = 0.0;
  const std::size_t panels = table.first_panel(spline.path_segment_count());
  for (std::size_t p = 0; p < panels; ++p) {
    const double w = options.measure == CurvatureMeasure::length ? table.panel_end_length(p) - table.panel_length(p)
                                                                 : table.panel_end(p) - table.panel_start(p);
    noise += w * noise_density(spline, table.panel_segment(p), options.quantity);
  }
  const bool straight = !(raw.total() > noise);
  if (straight && options.floor == 0.0) straight_path();
  if (options.floor == 0.0) return raw;
  // The measure's own element: |P'| per unit tau against length, 1 against the parameter.
  const bool by_length = options.measure == CurvatureMeasure::length;
  const double axis = by_length ? table.path_length() : spline.path_end();
  const double scale = straight ? 0.0 : axis / raw.total();  // 1 / mean(m)
  const double floor = options.floor;
  return PathIntegral<D>(table, [segments, options, scale, floor, by_length](std::size_t i, double t) {
    const double element = by_length ? norm(segments[i].first_derivative(t)) : 1.0;
    return (scale > 0.0 ? scale * bending_density(segments[i], t, options) : 0.0) + floor * element;
  });
}

template <int D>
std::vector<double> curvature_positions_exact(const ArcLengthTable<D>& table, std::size_t count,
                                              const CurvatureOptions& options) {
  check_sample_count(count);
  return equal_share_lengths(curvature_integral(table, options), count);
}

template std::vector<double> curvature_positions_polyline<2>(const CubicSpline<2>&, std::size_t, std::size_t,
                                                             const CurvatureOptions&);
template std::vector<double> curvature_positions_polyline<3>(const CubicSpline<3>&, std::size_t, std::size_t,
                                                             const CurvatureOptions&);
template PathIntegral<2> curvature_integral<2>(const ArcLengthTable<2>&, const CurvatureOptions&);
template PathIntegral<3> curvature_integral<3>(const ArcLengthTable<3>&, const CurvatureOptions&);
template std::vector<double> curvature_positions_exact<2>(const ArcLengthTable<2>&, std::size_t,
                                                          const CurvatureOptions&);
template std::vector<double> curvature_positions_exact<3>(const ArcLengthTable<3>&, std::size_t,
                                                          const CurvatureOptions&);

}  // namespace splinepace
