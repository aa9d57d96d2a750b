// The exact method: a warm-started, safeguarded Halley march on s(t) = L.
#include "splinepace/placement.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <string>

#include "kernels/kernels.hpp"
#include "parallel_ranges.hpp"
#include "sorted_targets.hpp"
#include "splinepace/error.hpp"

namespace splinepace {

template <int D>
ExactPlacer<D>::ExactPlacer(const ArcLengthTable<D>& table) : table_(&table) {}

namespace {

/// a + b as hi + lo exactly (Knuth's two-sum).
inline void two_sum(double a, double b, double& hi, double& lo) {
  hi = a + b;
  const double bb = hi - a;
  lo = (a - (hi - bb)) + (b - bb);
}

}  // namespace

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
    s_hi_ = target;
    s_lo_ = 0.0;
    v_ = -1.0;
    return {seg, t, spline.knots()[seg] + t, end ? spline.path_end_point() : spline.points()[0], target, target};
  }

  // Find the panel holding the target: stay, step forward a little, or search.
  std::size_t p = panel_;
  if (!(target >= tab.panel_length(p) && target < tab.panel_end_length(p))) {
    std::size_t steps = 0;
    if (target >= tab.panel_length(p))
      while (steps < 4 && p + 1 < tab.panel_count() && tab.panel_length(p + 1) <= target) ++p, ++steps;
    if (!(target >= tab.panel_length(p) && target < tab.panel_end_length(p))) p = tab.panel_of_length(target);
  }
  const std::size_t seg_index = tab.panel_segment(p);
  const Segment<D>& seg = spline.segments()[seg_index];
  const double a = tab.panel_start(p), b = tab.panel_end(p), width = b - a;

  // The prediction starts from the previous sample when it lies on the same segment
  // (its Taylor expansion is valid across panels), else from the panel start.
  const bool same_segment = tab.panel_segment(panel_) == seg_index;
  if (!same_segment || (p != panel_ && target < s_hi_)) v_ = -1.0;
  // The quadrature anchor: the previous sample inside the same panel when the target lies
  // ahead of it, else the panel start, whose arc length the table knows.
  // Crossing into the next panel keeps the previous sample as anchor when the step is
  // short against both panels: the integrand is then smooth on the scale of either.
  double anchor_t = t_, anchor_hi = s_hi_, anchor_lo = s_lo_;
  const bool short_crossing = same_segment && p == panel_ + 1 && v_ > 0.0 &&
                              (target - s_hi_) <= 0.0625 * v_ * std::min(width, tab.panel_end(panel_) - tab.panel_start(panel_));
  if ((p != panel_ && !short_crossing) || target < s_hi_) {
    anchor_t = a;
    anchor_hi = tab.panel_length(p);
    anchor_lo = 0.0;
  }
  double base_t = t_, base_hi = s_hi_, base_lo = s_lo_;
  if (v_ < 0.0) {
    base_t = anchor_t;
    base_hi = anchor_hi;
    base_lo = anchor_lo;
    const Vec<D> d1 = seg.first_derivative(base_t);
    v_ = fast_norm(d1);
    dv_ = v_ > 0.0 ? dot(d1, seg.second_derivative(base_t)) / v_ : 0.0;
  }

  // Second-order prediction: t = base + dL/v - v' dL^2 / (2 v^3).
  const double dl_base = (target - base_hi) - base_lo;
  double t = -1.0;
  if (v_ > 0.0) {
    const double inv_v = 1.0 / v_;
    t = base_t + dl_base * inv_v * (1.0 - 0.5 * dv_ * dl_base * inv_v * inv_v);
  }
  if (!(t > a && t < b))
    t = a + width * ((target - tab.panel_length(p)) / (tab.panel_end_length(p) - tab.panel_length(p)));

  // Halley iteration on f(t) = s(t) - L, with f' = v and f'' = v' = P'.P''/v.
  const double dl = (target - anchor_hi) - anchor_lo;  // arc length from the anchor to L
  double lo = a, hi = b, residual = 0.0, v = 0.0, dv = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double span = t - anchor_t;
    const double piece =
        span <= 0.125 * width || anchor_t < a ? gauss4_arc_length(seg, anchor_t, t) : gauss_arc_length(seg, anchor_t, t);
    const double f = piece - dl;
    residual = f;
    if (f == 0.0) break;
    if (f > 0.0) hi = t;
    else lo = t;
    const Vec<D> d1 = seg.first_derivative(t);
    v = fast_norm(d1);
    double next = 0.5 * (lo + hi);
    bool converged = false;
    if (v > 0.0) {
      // Halley's step -f/v (1 - f v'/(2 v^2))^-1, to the same (third) order as
      // -f/v (1 + f v'/(2 v^2)), which needs no second division.
      const double inv_v = 1.0 / v;
      dv = dot(d1, seg.second_derivative(t)) * inv_v;
      const double newton = -f * inv_v;
      // The expansion 1 - x of Halley's 1 / (1 + x) holds for small x only: far from the root
      // (x near 1 it gave a zero step, found by fuzzing) take Newton's step instead.
      const double x = 0.5 * newton * dv * inv_v;
      const double dt = std::fabs(x) < 0.25 ? newton * (1.0 - x) : newton;
      const double halley = t + dt;
      if (halley >= lo && halley <= hi) {
        next = halley;
        // Cubic convergence: the next correction is about |dt|^3 ((v'/v)^2 + 1/width^2).
        // In units of the panel width, so that nothing overflows at huge coordinates.
        const double cw = dv * inv_v * width, r = std::fabs(dt) / width;
        converged = r * r * r * (cw * cw + 1.0) <= DBL_EPSILON * std::max(std::fabs(next), width) / width;
        // The Taylor model of f at `next` (first order after a Newton step: far from the root
        // the second-order term means nothing and can overflow).
        residual = std::fabs(x) < 0.25 ? f + dt * (v + 0.5 * dv * dt) : f + dt * v;
      }
    }
    if (next == t) break;
    t = next;
    if (converged || !(hi - lo > 2.0 * DBL_EPSILON * std::max(std::fabs(t), width))) break;
  }
  // New state: s(t) = anchor + dl + residual, kept compensated.
  double hi_sum, lo_sum;
  two_sum(anchor_hi, dl + residual, hi_sum, lo_sum);
  panel_ = p;
  t_ = t;
  s_hi_ = hi_sum;
  s_lo_ = lo_sum + anchor_lo;
  v_ = v > 0.0 ? v : -1.0;
  dv_ = dv;
  return {seg_index, t, spline.knots()[seg_index] + t, seg.position(t), s_hi_ + s_lo_, target};
}

template <int D>
void place_exact_sorted(const ArcLengthTable<D>& table, std::span<const double> targets, std::span<Sample<D>> out) {
  if (out.size() != targets.size()) throw Error(ErrorCode::invalid_argument, "place_exact_sorted: out has the wrong size");
  const double total = table.path_length();
  // One pass without branches; the exact checks, for the message, only when it fails.
  if (!detail::sorted_within(targets, total))
    for (std::size_t k = 0; k < targets.size(); ++k) {
      if (!(targets[k] >= 0.0 && targets[k] <= total))
        throw Error(ErrorCode::invalid_argument, "target arc length " + std::to_string(targets[k]) + " outside [0, " +
                                                     std::to_string(total) + "]");
      if (k > 0 && targets[k] < targets[k - 1])
        throw Error(ErrorCode::invalid_argument, "place_exact_sorted: targets must not decrease (target " +
                                                     std::to_string(k + 1) + ")");
    }
  // The batch in blocks, then the march for what it leaves (the ends, sparse panels, stops).
  const kernels::BlockKernel<D> place_block = kernels::active().block<D>();
  ExactPlacer<D> march(table);
  std::array<bool, kernels::max_block> redo;
  for (std::size_t k = 0; k < targets.size(); k += kernels::max_block) {
    const std::size_t m = std::min(kernels::max_block, targets.size() - k);
    place_block(table, targets.data() + k, m, out.data() + k, redo.data());
    for (std::size_t i = 0; i < m; ++i)
      if (redo[i]) out[k + i] = march.place(targets[k + i]);
  }
}

template <int D>
std::vector<Sample<D>> place_exact(const ArcLengthTable<D>& table, std::span<const double> targets) {
  if (std::is_sorted(targets.begin(), targets.end())) {
    std::vector<Sample<D>> out(targets.size());
    place_exact_sorted<D>(table, targets, out);
    return out;
  }
  ExactPlacer<D> placer(table);
  std::vector<Sample<D>> out;
  out.reserve(targets.size());
  for (double target : targets) out.push_back(placer.place(target));
  return out;
}

template <int D>
void place_exact_parallel(const ArcLengthTable<D>& table, std::span<const double> targets, std::span<Sample<D>> out,
                          unsigned threads) {
  if (out.size() != targets.size()) throw Error(ErrorCode::invalid_argument, "place_exact_parallel: out has the wrong size");
  const std::size_t n = targets.size();
  const bool sorted = std::is_sorted(targets.begin(), targets.end());
  detail::run_ranges(n, detail::range_count(n, threads, 4096), [&](unsigned, std::size_t begin, std::size_t end) {
    if (sorted) {
      place_exact_sorted<D>(table, targets.subspan(begin, end - begin), out.subspan(begin, end - begin));
      return;
    }
    ExactPlacer<D> placer(table);
    for (std::size_t k = begin; k < end; ++k) out[k] = placer.place(targets[k]);
  });
}

template void place_exact_parallel<2>(const ArcLengthTable<2>&, std::span<const double>, std::span<Sample<2>>, unsigned);
template void place_exact_parallel<3>(const ArcLengthTable<3>&, std::span<const double>, std::span<Sample<3>>, unsigned);
template class ExactPlacer<2>;
template class ExactPlacer<3>;
template void place_exact_sorted<2>(const ArcLengthTable<2>&, std::span<const double>, std::span<Sample<2>>);
template void place_exact_sorted<3>(const ArcLengthTable<3>&, std::span<const double>, std::span<Sample<3>>);
template std::vector<Sample<2>> place_exact<2>(const ArcLengthTable<2>&, std::span<const double>);
template std::vector<Sample<3>> place_exact<3>(const ArcLengthTable<3>&, std::span<const double>);

}  // namespace splinepace
