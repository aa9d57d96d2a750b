// Exact arc length: adaptive Gauss–Legendre panels and the safeguarded Newton inverse.
#include "splinepace/arc_length.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <span>
#include <string>

#include "parallel_ranges.hpp"
#include "poly_roots.hpp"
#include "splinepace/error.hpp"

namespace splinepace {
namespace {

/// Speed minima inside the segment: roots of d|P'|^2/dt = 2 P'.P'' in (0, h), found in
/// x = t / h: with P'(h x) = u + v x + w x^2 (u = a1, v = 2 a2 h, w = 3 a3 h^2) and
/// dP'/dx = v + 2 w x,
///   P'.dP'/dx = u.v + (2 u.w + v.v) x + 3 v.w x^2 + 2 w.w x^3.
/// In x every coefficient is a product of two speeds; in t the higher ones carry 1/h^k and
/// underflowed for long segments (h near 1e148, found by fuzzing), which put the cut at a
/// stop far from the stop, and the table off by 1e-6 there.
template <int D>
detail::Roots<3> speed_critical_points(const Segment<D>& seg) {
  const double h = seg.h;
  const Vec<D> u = seg.a[1], v = seg.a[2] * (2.0 * h), w = seg.a[3] * (3.0 * h * h);
  const std::array<double, 4> c{dot(u, v), 2.0 * dot(u, w) + dot(v, v), 3.0 * dot(v, w), 2.0 * dot(w, w)};
  detail::Roots<3> roots = detail::roots_in(c, 0.0, 1.0);
  for (std::size_t i = 0; i < roots.size; ++i) roots.value[i] = std::min(roots.value[i] * h, h);
  return roots;
}

/// True when |P'| >= floor on the whole segment, by the convex hull of the Bernstein
/// coefficients of |P'|^2 (a quartic): then no speed minimum needs a cut and the root finding
/// is skipped (most segments). With x = t/h, P' = b0 B0 + b1 B1 + b2 B2 (quadratic Bernstein);
/// the product's coefficients are e_k = sum over i + j = k of C(2,i) C(2,j)/C(4,k) b_i.b_j.
template <int D>
bool speed_stays_above(const Segment<D>& seg, double floor) {
  const double h = seg.h;
  const Vec<D> b0 = seg.a[1], b1 = seg.a[1] + seg.a[2] * h, b2 = seg.a[1] + seg.a[2] * (2.0 * h) + seg.a[3] * (3.0 * h * h);
  const double e0 = dot(b0, b0), e1 = dot(b0, b1), e2 = (2.0 * dot(b0, b2) + 4.0 * dot(b1, b1)) / 6.0, e3 = dot(b1, b2),
               e4 = dot(b2, b2);
  const double least = std::min({e0, e1, e2, e3, e4});
  return least >= floor * floor && std::isfinite(least);
}

template <int D>
struct PanelBuilder {
  const Segment<D>& seg;
  double tol;  // absolute tolerance for the whole segment
  LargeVector<double>& starts;
  LargeVector<double>& lengths;
  std::size_t first;  // this segment's first entry in starts
  ArcLengthLimits limits;
  bool unresolved = false;  // a panel was kept at a cap without meeting the tolerance

  /// `whole` is the 8-point rule on [a, b], which the parent computed as one of its halves.
  void adapt(double a, double b, double whole, int depth) {
    const double mid = 0.5 * (a + b);
    const double left = gauss_arc_length(seg, a, mid), right = gauss_arc_length(seg, mid, b);
    const double halves = left + right;
    const double err = std::fabs(whole - halves);
    // (b - a) / h first: tol * (b - a) overflows for coordinates beyond ~1e150.
    const bool resolved = err <= tol * ((b - a) / seg.h) || err <= 4 * DBL_EPSILON * halves;
    // The depth and panel budgets only bound pathological input; smooth or cusped
    // segments resolve far earlier.
    if (resolved || depth >= limits.max_depth || starts.size() - first >= limits.max_panels_per_segment ||
        !(mid > a && mid < b)) {
      unresolved |= !resolved;
      starts.push_back(a);
      lengths.push_back(halves);
      return;
    }
    adapt(a, mid, left, depth + 1);
    adapt(mid, b, right, depth + 1);
  }
};

/// The panels of segments [begin, end): their starts and lengths, and the count per segment.
template <int D>
struct SegmentPanels {
  LargeVector<double> starts, lengths;  // large: huge pages, as fresh memory costs more than the work
  LargeVector<std::size_t> count;
  std::vector<std::size_t> unresolved;  // segments whose refinement stopped at a cap

  void build(std::span<const Segment<D>> segs, std::size_t begin, std::size_t end, ArcLengthLimits limits) {
    for (std::size_t i = begin; i < end; ++i) {
      const Segment<D>& seg = segs[i];
      // Cut at the speed minima that come near zero (below 1/8 of the larger end speed):
      // there sqrt(|P'|^2) has nearby complex singularities (a kink at a true cusp). Other
      // critical points leave the integrand analytic nearby and need no cut.
      std::array<double, 5> cuts{0.0};  // the ends and at most 3 critical points
      std::size_t n_cuts = 1;
      const double end_speed = std::max(fast_norm(seg.first_derivative(0.0)), fast_norm(seg.first_derivative(seg.h)));
      if (!speed_stays_above(seg, 0.125 * end_speed))
        for (double r : speed_critical_points(seg))
          if (fast_norm(seg.first_derivative(r)) < 0.125 * end_speed) cuts[n_cuts++] = r;
      cuts[n_cuts++] = seg.h;
      double rough = 0.0;
      std::array<double, 4> pieces{};
      for (std::size_t k = 0; k + 1 < n_cuts; ++k) {
        pieces[k] = gauss_arc_length(seg, cuts[k], cuts[k + 1]);
        rough += pieces[k];
      }
      const std::size_t before = starts.size();
      PanelBuilder<D> builder{seg, arc_length_relative_accuracy * rough, starts, lengths, before, limits};
      for (std::size_t k = 0; k + 1 < n_cuts; ++k) builder.adapt(cuts[k], cuts[k + 1], pieces[k], 0);
      count.push_back(starts.size() - before);
      if (builder.unresolved) unresolved.push_back(i);
    }
  }
};

}  // namespace

template <int D>
ArcLengthTable<D>::ArcLengthTable(const CubicSpline<D>& spline, unsigned threads, ArcLengthLimits limits)
    : spline_(&spline) {
  const auto segs = spline.segments();
  const std::size_t n = segs.size();
  const unsigned ranges = detail::range_count(n, threads, 2048);
  std::vector<SegmentPanels<D>> parts(ranges);
  for (auto& part : parts) {  // several panels per segment are usual (about 6 on a random walk)
    part.starts.reserve(8 * n / ranges);
    part.lengths.reserve(8 * n / ranges);
  }
  detail::run_ranges(n, ranges, [&](unsigned w, std::size_t begin, std::size_t end) { parts[w].build(segs, begin, end, limits); });
  std::size_t panels = 0;
  for (const auto& part : parts) {
    panels += part.starts.size();
    unresolved_.insert(unresolved_.end(), part.unresolved.begin(), part.unresolved.end());
  }
  knot_length_.assign(n + 1, 0.0);
  segment_length_.assign(n, 0.0);
  segment_panel_.assign(n + 1, 0);
  panel_seg_.reserve(panels);
  panel_t_.reserve(panels);
  panel_s_.reserve(panels);
  // Neumaier-compensated running sum of the panel lengths, in path order.
  double sum = 0.0, comp = 0.0;
  std::size_t i = 0;
  for (const auto& part : parts) {
    std::size_t k = 0;
    for (const std::size_t count : part.count) {
      segment_panel_[i] = panel_t_.size();
      knot_length_[i] = sum + comp;
      double own = 0.0, own_comp = 0.0;  // the segment's own sum: short segments late in a long path keep their digits
      for (const std::size_t stop = k + count; k < stop; ++k) {
        panel_seg_.push_back(i);
        panel_t_.push_back(part.starts[k]);
        panel_s_.push_back(sum + comp);
        const double x = part.lengths[k];
        const double t = sum + x;
        comp += std::fabs(sum) >= std::fabs(x) ? (sum - t) + x : (x - t) + sum;
        sum = t;
        const double o = own + x;
        own_comp += own >= x ? (own - o) + x : (x - o) + own;  // Neumaier again (both >= 0)
        own = o;
      }
      segment_length_[i] = own + own_comp;
      if (!std::isfinite(sum))
        throw Error(ErrorCode::degenerate_geometry,
                    "the arc length of segment " + std::to_string(i + 1) + " is not finite; rescale the data");
      ++i;
    }
  }
  knot_length_[n] = sum + comp;
  segment_panel_[n] = panel_t_.size();
}

template <int D>
std::size_t ArcLengthTable<D>::panel_of_length(double s) const {
  auto it = std::upper_bound(panel_s_.begin(), panel_s_.end(), s);
  return it == panel_s_.begin() ? 0 : static_cast<std::size_t>(it - panel_s_.begin()) - 1;
}

template <int D>
std::size_t ArcLengthTable<D>::panel_of_param(std::size_t segment, double t) const {
  const auto first = panel_t_.begin() + static_cast<std::ptrdiff_t>(segment_panel_[segment]);
  const auto last = panel_t_.begin() + static_cast<std::ptrdiff_t>(segment_panel_[segment + 1]);
  auto it = std::upper_bound(first, last, t);
  return it == first ? segment_panel_[segment] : static_cast<std::size_t>(it - panel_t_.begin()) - 1;
}

template <int D>
double ArcLengthTable<D>::length_at(SegmentParam at) const {
  const Segment<D>& seg = spline_->segments()[at.segment];
  if (at.t >= seg.h) return knot_length_[at.segment + 1];
  if (at.t <= 0.0) return knot_length_[at.segment];
  const std::size_t p = panel_of_param(at.segment, at.t);
  return panel_s_[p] + gauss_arc_length(seg, panel_t_[p], at.t);
}

template <int D>
SegmentParam ArcLengthTable<D>::param_at(double s) const {
  if (!(s >= 0.0 && s <= total_length()))
    throw Error(ErrorCode::invalid_argument,
                "arc length " + std::to_string(s) + " outside [0, " + std::to_string(total_length()) + "]");
  const std::size_t p = panel_of_length(s);
  const std::size_t i = panel_seg_[p];
  const Segment<D>& seg = spline_->segments()[i];
  double lo = panel_t_[p], hi = panel_end(p);
  const double s_lo = panel_s_[p], s_hi = panel_end_length(p);
  if (s >= s_hi) return {i, hi};
  if (s <= s_lo) return {i, lo};
  const double a = lo;
  double t = lo + (hi - lo) * ((s - s_lo) / (s_hi - s_lo));
  for (int it = 0; it < 100; ++it) {
    const double f = s_lo + gauss_arc_length(seg, a, t) - s;
    if (f == 0.0) break;
    if (f > 0) hi = t;
    else lo = t;
    const double speed = fast_norm(seg.first_derivative(t));
    double next = speed > 0 ? t - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::fabs(next - t);
    t = next;
    if (step <= 2 * DBL_EPSILON * std::max(std::fabs(t), seg.h) || !(hi > lo)) break;
  }
  return {i, t};
}

template class ArcLengthTable<2>;
template class ArcLengthTable<3>;

}  // namespace splinepace
