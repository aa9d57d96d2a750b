// The Boost.Math baseline a user would write for the exact method's job (bench/baselines_bench.cpp,
// and the program boost_walk.cpp that scripts/end-to-end times from outside): a per-segment
// arc-length table by gauss_kronrod<double, 15> (adaptive), then a march over increasing targets,
// newton_raphson_iterate from the previous sample, each s(t) the previous arc length plus an
// adaptive 15-point Gauss-Kronrod integral over the short interval (adaptive: where the speed
// nearly vanishes a single rule errs by a few per cent of a step on this curve). The curve is splinepace's spline, so both measure the same.
#pragma once

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cstdint>
#include <vector>

#include "splinepace/cubic_spline.hpp"

namespace bench {

struct BoostComposite {
  const splinepace::CubicSpline<2>& spline;
  std::vector<double> cumulative;  // arc length at each knot
  // The march: the previous sample's segment, parameter and arc length within the segment.
  std::size_t seg_index = 0;
  double t_prev = 0.0, s_prev = 0.0;

  static double speed(const splinepace::Segment<2>& seg, double t) { return splinepace::norm(seg.first_derivative(t)); }
  static double length(const splinepace::Segment<2>& seg, double a, double b, unsigned depth) {
    return boost::math::quadrature::gauss_kronrod<double, 15>::integrate([&](double x) { return speed(seg, x); }, a, b,
                                                                          depth, 1e-10);
  }
  explicit BoostComposite(const splinepace::CubicSpline<2>& s) : spline(s), cumulative{0.0} {
    for (std::size_t i = 0; i < s.path_segment_count(); ++i)
      cumulative.push_back(cumulative.back() + length(s.segments()[i], 0.0, s.segments()[i].h, 15));
  }
  double path_length() const { return cumulative.back(); }
  /// Targets in increasing order: Newton from the previous sample, each s(t) the previous
  /// arc length plus the integral over the short interval.
  double tau_at(double target) {
    if (target >= cumulative[seg_index + 1] || target < cumulative[seg_index]) {
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end() - 1, target);
      seg_index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - cumulative.begin() - 1));
      t_prev = 0.0;
      s_prev = 0.0;
    }
    const splinepace::Segment<2>& seg = spline.segments()[seg_index];
    const double r = target - cumulative[seg_index];
    const double guess = std::min(seg.h, t_prev + (r - s_prev) / std::max(speed(seg, t_prev), 1e-300));
    std::uintmax_t iterations = 50;
    const double a = t_prev, sa = s_prev;
    // Newton converges quadratically: once a step is below 2^-26 of t the next error is near
    // 2^-52, so 26 digits give full accuracy one iteration sooner; the arc length at the last
    // point evaluated is kept for the next target.
    double last_t = -1.0, last_s = 0.0;
    const double t = boost::math::tools::newton_raphson_iterate(
        [&](double x) {
          last_t = x;
          last_s = sa + length(seg, a, x, 5);
          return std::make_pair(last_s - r, speed(seg, x));
        },
        guess, a, seg.h, 26, iterations);
    t_prev = t;
    s_prev = t == last_t ? last_s : sa + length(seg, a, t, 5);
    return spline.knots()[seg_index] + t;
  }
};

}  // namespace bench
