// The exact method: a warm-started, safeguarded Halley march on s(t) = L.
#include "splinepace/placement.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {

template <int D>
ExactPlacer<D>::ExactPlacer(const ArcLengthTable<D>& table) : table_(&table) {}

template <int D>
Sample<D> ExactPlacer<D>::place(double target) {
  const ArcLengthTable<D>& tab = *table_;
  const CubicSpline<D>& spline = tab.spline();
  const double total = tab.path_length();
  if (!(target >= 0.0 && target <= total))
    throw Error(ErrorCode::invalid_argument,
                "target arc length " + std::to_string(target) + " outside [0, " + std::to_string(total) + "]");

  if (target == total || target == 0.0) {
    // The ends are the data points themselves, not polynomial evaluations.
    const bool end = target == total && total > 0.0;
    const std::size_t seg = end ? spline.path_segment_count() - 1 : 0;
    const double t = end ? spline.segments()[seg].h : 0.0;
    panel_ = end ? tab.panel_of_param(seg, t) : 0;
    t_ = t;
    s_ = target;
    return {seg, t, spline.knots()[seg] + t, end ? spline.path_end_point() : spline.points()[0], target, target};
  }

  // Find the panel holding the target: stay, step forward a little, or search.
  std::size_t p = panel_;
  if (!(target >= tab.panel_length(p) && target < tab.panel_end_length(p))) {
    std::size_t steps = 0;
    if (target >= tab.panel_length(p)) {
      while (steps < 4 && p + 1 < tab.panel_count() && tab.panel_length(p + 1) <= target) ++p, ++steps;
    }
    if (!(target >= tab.panel_length(p) && target < tab.panel_end_length(p))) p = tab.panel_of_length(target);
    if (p != panel_) {
      panel_ = p;
      t_ = tab.panel_start(p);
      s_ = tab.panel_length(p);
    }
  }
  const std::size_t seg_index = tab.panel_segment(p);
  const Segment<D>& seg = spline.segments()[seg_index];
  const double a = tab.panel_start(p), b = tab.panel_end(p), s_a = tab.panel_length(p);

  // Second-order prediction from the previous sample: t = t_ + dL/v - v' dL^2 / (2 v^3).
  double t;
  {
    const Vec<D> d1 = seg.first_derivative(t_);
    const double v = norm(d1);
    const double dl = target - s_;
    if (v > 0.0) {
      const double dv = dot(d1, seg.second_derivative(t_)) / v;
      t = t_ + dl / v - dv * dl * dl / (2.0 * v * v * v);
    } else {
      t = a + (b - a) * ((target - s_a) / (tab.panel_end_length(p) - s_a));
    }
    if (!(t > a && t < b)) t = a + (b - a) * ((target - s_a) / (tab.panel_end_length(p) - s_a));
  }

  double lo = a, hi = b, s = target;
  const double width = b - a;
  for (int it = 0; it < 100; ++it) {
    const double f = s_a + gauss_arc_length(seg, a, t) - target;
    s = target + f;
    if (f == 0.0) break;
    if (f > 0.0) hi = t;
    else lo = t;
    const Vec<D> d1 = seg.first_derivative(t);
    const double v = norm(d1);
    double next;
    double dt = 0.0;
    bool converged = false;
    if (v > 0.0) {
      // Halley's step for f(t) = s(t) - L with f' = v and f'' = v' = P'.P''/v.
      const double dv = dot(d1, seg.second_derivative(t)) / v;
      dt = -2.0 * f * v / (2.0 * v * v - f * dv);
      next = t + dt;
      // Cubic convergence: the next correction is about |dt|^3 ((v'/v)^2 + 1/width^2).
      const double curv = dv / v;
      const double predicted = std::fabs(dt) * dt * dt * (curv * curv + 1.0 / (width * width));
      converged = predicted <= DBL_EPSILON * std::max(std::fabs(next), width);
      if (!(next >= lo && next <= hi)) {
        next = 0.5 * (lo + hi);
        converged = false;
      } else {
        s = target + f + dt * (v + 0.5 * dv * dt);  // the Taylor model of s at `next`
      }
    } else {
      next = 0.5 * (lo + hi);
    }
    if (next == t) break;
    t = next;
    if (converged || !(hi - lo > 2.0 * DBL_EPSILON * std::max(std::fabs(t), width))) break;
  }
  t_ = t;
  s_ = s;
  return {seg_index, t, spline.knots()[seg_index] + t, seg.position(t), s, target};
}

template <int D>
std::vector<Sample<D>> place_exact(const ArcLengthTable<D>& table, std::span<const double> targets) {
  ExactPlacer<D> placer(table);
  std::vector<Sample<D>> out;
  out.reserve(targets.size());
  for (double target : targets) out.push_back(placer.place(target));
  return out;
}

template class ExactPlacer<2>;
template class ExactPlacer<3>;
template std::vector<Sample<2>> place_exact<2>(const ArcLengthTable<2>&, std::span<const double>);
template std::vector<Sample<3>> place_exact<3>(const ArcLengthTable<3>&, std::span<const double>);

}  // namespace splinepace
