// The exact method: a warm-started, safeguarded Halley march on s(t) = L.
#include "splinepace/placement.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <string>
#include <thread>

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
      const double dt = newton * (1.0 - 0.5 * newton * dv * inv_v);
      const double halley = t + dt;
      if (halley >= lo && halley <= hi) {
        next = halley;
        // Cubic convergence: the next correction is about |dt|^3 ((v'/v)^2 + 1/width^2).
        // In units of the panel width, so that nothing overflows at huge coordinates.
        const double cw = dv * inv_v * width, r = std::fabs(dt) / width;
        converged = r * r * r * (cw * cw + 1.0) <= DBL_EPSILON * std::max(std::fabs(next), width) / width;
        residual = f + dt * (v + 0.5 * dv * dt);  // the Taylor model of f at `next`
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
std::vector<Sample<D>> place_exact(const ArcLengthTable<D>& table, std::span<const double> targets) {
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
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Below a few thousand targets a thread costs more than it saves.
  const std::size_t n = targets.size();
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / 4096)));
  const auto work = [&](std::size_t begin, std::size_t end) {
    ExactPlacer<D> placer(table);
    for (std::size_t k = begin; k < end; ++k) out[k] = placer.place(targets[k]);
  };
  if (threads <= 1) {
    work(0, n);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  for (unsigned w = 0; w < threads; ++w) {
    const std::size_t begin = n * w / threads, end = n * (w + 1) / threads;
    pool.emplace_back([&, w, begin, end] {
      try {
        work(begin, end);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

template void place_exact_parallel<2>(const ArcLengthTable<2>&, std::span<const double>, std::span<Sample<2>>, unsigned);
template void place_exact_parallel<3>(const ArcLengthTable<3>&, std::span<const double>, std::span<Sample<3>>, unsigned);
template class ExactPlacer<2>;
template class ExactPlacer<3>;
template std::vector<Sample<2>> place_exact<2>(const ArcLengthTable<2>&, std::span<const double>);
template std::vector<Sample<3>> place_exact<3>(const ArcLengthTable<3>&, std::span<const double>);

}  // namespace splinepace
