#include "splinepace/motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/path_integral.hpp"
#include "splinepace/rules.hpp"

namespace splinepace {
namespace {

double theta_of(std::size_t k, std::size_t count) {
  return static_cast<double>(k) / static_cast<double>(count - 1);
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace

bool Motion::forward_over_path() const {
  if (fraction.empty() || fraction.front() != 0.0 || fraction.back() != 1.0) return false;
  for (std::size_t k = 1; k < fraction.size(); ++k)
    if (fraction[k] < fraction[k - 1]) return false;
  return true;
}

Motion motion_from_positions(std::span<const double> relative) {
  Motion m;
  m.fraction = map_to_targets(relative, 1.0);
  return m;
}

Motion uniform_motion(std::size_t count) {
  check_sample_count(count);
  Motion m;
  m.fraction.resize(count);
  for (std::size_t k = 0; k < count; ++k) m.fraction[k] = theta_of(k, count);
  m.rate.assign(count, 1.0);
  m.rate2.assign(count, 0.0);
  return m;
}

Motion accel_motion(std::size_t count, double v0, double v1) {
  check_sample_count(count);
  if (!(v0 >= 0.0 && v1 >= 0.0 && std::isfinite(v0) && std::isfinite(v1)))
    throw Error(ErrorCode::invalid_argument, "accel: the speeds v0 and v1 must be finite and >= 0");
  if (v0 == 0.0 && v1 == 0.0) throw Error(ErrorCode::invalid_argument, "accel: v0 and v1 are both 0; nothing moves");
  // u(theta) = v0 theta + (v1 - v0) theta^2 / 2, normalized by u(1) = (v0 + v1) / 2.
  const double end = 0.5 * (v0 + v1);
  Motion m;
  m.fraction.resize(count);
  m.rate.resize(count);
  m.rate2.assign(count, (v1 - v0) / end);
  for (std::size_t k = 0; k < count; ++k) {
    const double th = theta_of(k, count);
    m.fraction[k] = (v0 * th + 0.5 * (v1 - v0) * th * th) / end;
    m.rate[k] = (v0 + (v1 - v0) * th) / end;
  }
  m.fraction.back() = 1.0;
  return m;
}

Motion ease_motion(std::size_t count, const Easing& easing, bool rates) {
  check_sample_count(count);
  Motion m;
  m.fraction.resize(count);
  for (std::size_t k = 0; k < count; ++k) m.fraction[k] = easing(theta_of(k, count));
  if (!rates) return m;
  m.rate.resize(count);
  m.rate2.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    m.rate[k] = easing.slope(theta_of(k, count));
    m.rate2[k] = easing.slope_rate(theta_of(k, count));
  }
  return m;
}

template <int D>
PathPoint<D> path_point(const ArcLengthTable<D>& table, SegmentParam at) {
  const CubicSpline<D>& spline = table.spline();
  const double s = table.length_at(at);
  return {at, spline.position(at.segment, at.t), s, s / table.path_length(), practical_curvature(spline, at),
          curvature(spline, at)};
}

template <int D>
Motion speed_motion(const ArcLengthTable<D>& table, std::size_t count, const SpeedFunction<D>& speed) {
  check_sample_count(count);
  const CubicSpline<D>& spline = table.spline();
  const auto checked = [&](SegmentParam at) {
    const PathPoint<D> p = path_point(table, at);
    const double v = speed(p);
    if (!(v > 0.0 && std::isfinite(v)))
      throw Error(ErrorCode::bad_rule_input, "the speed is " + (std::isnan(v) ? std::string("NaN") : number(v)) +
                                                 " at arc length " + number(p.s) + " (fraction " +
                                                 number(p.s_fraction) + "); it must be finite and > 0 everywhere");
    return v;
  };
  // In the search below a speed of exactly 0 is what is being looked for: it is reported as a
  // zero found near a place (the same message whether rounding lands on 0 or just above it).
  const auto searched = [&](SegmentParam at) {
    const double v = speed(path_point(table, at));
    return v == 0.0 ? 0.0 : checked(at);
  };
  // Scan in path order first, so that an error names the first place where v goes bad.
  const std::size_t n = spline.path_segment_count();
  constexpr int scan = 16;
  std::vector<double> scanned(n * (scan + 1));
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j <= scan; ++j) {
      const double v = checked({i, spline.segments()[i].h * j / scan});
      scanned[i * (scan + 1) + static_cast<std::size_t>(j)] = v;
      largest = std::max(largest, v);
    }
  // A zero between the scan's points: from each local minimum of the scan, golden-section search
  // to the bottom (80 steps: the bracket shrinks below the parameter's rounding); a speed within
  // 1e-10 of its largest there is 0 in practice (the time to pass a zero of v, the integral of
  // 1/v, is unbounded where v vanishes linearly or faster).
  for (std::size_t i = 0; i < n; ++i) {
    const double h = spline.segments()[i].h;
    const double* v = scanned.data() + i * (scan + 1);
    for (int j = 0; j <= scan; ++j) {
      if ((j > 0 && v[j] > v[j - 1]) || (j < scan && v[j] > v[j + 1])) continue;
      double lo = h * std::max(j - 1, 0) / scan, hi = h * std::min(j + 1, scan) / scan;
      constexpr double g = 0.6180339887498949;
      double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
      double f1 = searched({i, x1}), f2 = searched({i, x2}), best = std::min({v[j], f1, f2});
      double at = f1 < f2 ? x1 : x2;
      for (int it = 0; it < 80 && hi - lo > 0.0; ++it) {
        if (f1 < f2) {
          hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = searched({i, x1});
        } else {
          lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = searched({i, x2});
        }
        if (std::min(f1, f2) < best) best = std::min(f1, f2), at = f1 < f2 ? x1 : x2;
      }
      if (best <= 1e-10 * largest) {
        const double s = table.length_at(SegmentParam{i, at});
        throw Error(ErrorCode::bad_rule_input,
                    "the speed falls to " + number(best) + " near arc length " + number(s) + " (fraction " +
                        number(s / table.path_length()) + "), 1e-10 of its largest (" + number(largest) +
                        ") or less: where it reaches 0 the time to pass is unbounded; it must stay above 0");
      }
    }
  }
  const auto segments = spline.segments();
  const PathIntegral<D> time(table, [&](std::size_t i, double t) {
    return norm(segments[i].first_derivative(t)) / checked({i, t});
  });
  const double length = table.path_length(), total = time.total();
  Motion m;
  m.fraction = equal_share_lengths(time, count);
  m.rate.resize(count);
  m.rate2.resize(count);
  const double delta = 1e-6 * length;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = m.fraction[k];
    const double v = checked(table.param_at(s));
    // theta = time / total, so ds/dtheta = v total and d2s/dtheta2 = total^2 v dv/ds (dv/ds
    // by a central difference, one-sided at the ends).
    const double a = std::max(0.0, s - delta), b = std::min(length, s + delta);
    const double dv = (checked(table.param_at(b)) - checked(table.param_at(a))) / (b - a);
    m.fraction[k] = s / length;
    m.rate[k] = v * total / length;
    m.rate2[k] = total * total * v * dv / length;
  }
  m.fraction.back() = 1.0;
  return m;
}

template PathPoint<2> path_point<2>(const ArcLengthTable<2>&, SegmentParam);
template PathPoint<3> path_point<3>(const ArcLengthTable<3>&, SegmentParam);
template Motion speed_motion<2>(const ArcLengthTable<2>&, std::size_t, const SpeedFunction<2>&);
template Motion speed_motion<3>(const ArcLengthTable<3>&, std::size_t, const SpeedFunction<3>&);

}  // namespace splinepace
