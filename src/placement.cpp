// The exact method: a warm-started, safeguarded Halley march on s(t) = L.
#include "splinepace/placement.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <string>

#include "parallel_ranges.hpp"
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

namespace {

/// The batch form for one panel: targets [0, count) all lie strictly inside panel p. Marks
/// in `redo` the samples it cannot vouch for, which the caller places with ExactPlacer.
///
/// Seeds: a quintic Hermite interpolant of t(u), u = s - s(a), from t, dt/ds = 1/v and
/// d2t/ds2 = -v'/v^3 at both panel ends (1e-3..1e-6 of the panel width on the benchmark's
/// walk). Arc length at the seeds: each seed's 4-point rule from the previous seed, a sum of
/// short independent integrals, so no sample waits for the one before (the serial march
/// does: its next prediction needs the last result). From the seed, one step solves the
/// fourth-order Taylor model of f(t) = s(t) - L (v = |P'| and its first three derivatives
/// are exact, as P has degree 3), leaving an error of fifth order in the seed's; the step is
/// accepted when that predicted error is below rounding, as ExactPlacer accepts its steps.
constexpr std::size_t max_panel_block = 256;

template <int D>
void place_panel(const ArcLengthTable<D>& tab, std::size_t p, const double* targets, std::size_t count, Sample<D>* out,
                 bool* redo) {
  const CubicSpline<D>& spline = tab.spline();
  const std::size_t seg_index = tab.panel_segment(p);
  const Segment<D>& seg = spline.segments()[seg_index];
  const double a = tab.panel_start(p), b = tab.panel_end(p), width = b - a;
  const double s_a = tab.panel_length(p), ell = tab.panel_end_length(p) - s_a;
  const double knot = spline.knots()[seg_index];
  const auto speed = [&](double t, double& v, double& dv) {
    const Vec<D> d1 = seg.first_derivative(t);
    const double sq = dot(d1, d1);
    v = std::sqrt(sq);
    dv = v > 0.0 ? dot(d1, seg.second_derivative(t)) / v : 0.0;
    return sq > 1e-290 && sq < 1e290;  // squares in range: else norm() is needed (huge coordinates)
  };
  double va, dva, vb, dvb;
  // Products of up to five factors of the width and the length appear below (the second
  // derivative dotted with the third is length^2 / width^5): with both within 1e+-40 none
  // of them under- or overflows. Beyond (coordinates near the 1e+-150 limits), the march,
  // whose tests work in units of the width.
  const auto moderate = [](double x) { return x > 1e-40 && x < 1e40; };
  if (!(moderate(width) && moderate(ell) && speed(a, va, dva) && speed(b, vb, dvb))) {
    std::fill(redo, redo + count, true);
    return;
  }
  // Quintic Hermite in x = u / ell on [0, 1] for y = (t - a) / width: y(0) = 0, y(1) = 1,
  // y' = ell / (width v), y'' = -ell^2 v' / (width v^3) at each end.
  const double m0 = ell / (width * va), m1 = ell / (width * vb);
  const double c0 = -ell * ell * dva / (width * va * va * va), c1 = -ell * ell * dvb / (width * vb * vb * vb);
  // y(x) = m0 x + c0/2 x^2 + q3 x^3 + q4 x^4 + q5 x^5 with the three conditions at x = 1.
  const double r0 = 1.0 - m0 - 0.5 * c0, r1 = m1 - m0 - c0, r2 = c1 - c0;
  const double q2h = 0.5 * c0, q3 = 10.0 * r0 - 4.0 * r1 + 0.5 * r2, q4 = -15.0 * r0 + 7.0 * r1 - r2,
               q5 = 6.0 * r0 - 3.0 * r1 + 0.5 * r2;
  const double inv_ell = 1.0 / ell, inv_width = 1.0 / width;
  // A panel that ends at a stop (speed near zero: a cusp, or a 1D path turning back) has no
  // usable Hermite seed (dt/ds is infinite there): the march takes it.
  const double mean_speed = ell * inv_width;
  if (!(va > 1e-3 * mean_speed && vb > 1e-3 * mean_speed && std::isfinite(q3) && std::isfinite(q4) &&
        std::isfinite(q5) && std::isfinite(c0) && std::isfinite(c1))) {
    std::fill(redo, redo + count, true);
    return;
  }
  // Rounding floor of the step, in units of the width (as in ExactPlacer::place).
  const double floor = DBL_EPSILON * std::max(std::fabs(b), width) * inv_width;
  // P' = p1 + t (p2 + t p3), P'' = q1 + t q2 and the constant third derivative q2, per
  // coordinate, on plain numbers so that the loops below stay short.
  std::array<double, D> p1, p2, p3, q1, q2;
  for (int c = 0; c < D; ++c) {
    p1[c] = seg.a[1][c];
    p2[c] = 2.0 * seg.a[2][c];
    p3[c] = 3.0 * seg.a[3][c];
    q1[c] = 2.0 * seg.a[2][c];
    q2[c] = 6.0 * seg.a[3][c];
  }
  const auto speed_sq = [&](double t) {
    double sq = 0.0;
    for (int c = 0; c < D; ++c) {
      const double d = p1[c] + t * (p2[c] + t * p3[c]);
      sq += d * d;
    }
    return sq;
  };
  constexpr auto xi = GaussLegendre4::node;
  constexpr auto wt = GaussLegendre4::weight;
  // Separate passes over the block, each with independent iterations and no branches, so
  // that they vectorize and the processor overlaps many samples (one pass per sample would
  // be one long chain of dependent steps). Rare cases are flagged and redone after a pass.
  // `knots[i + 1]` is sample i's seed, knots[0] the panel start.
  alignas(64) std::array<double, max_panel_block + 1> knots;
  alignas(64) std::array<double, max_panel_block> local, param, residual;
  alignas(64) std::array<unsigned, max_panel_block> accepted;
  knots[0] = a;
  for (std::size_t i = 0; i < count; ++i) {  // seeds
    const double x = (targets[i] - s_a) * inv_ell;
    const double y = x * (m0 + x * (q2h + x * (q3 + x * (q4 + x * q5))));
    knots[i + 1] = std::min(std::max(a + width * y, a), b);
  }
  // The 4-point rule from the previous seed (a signed length where seeds are out of order).
  // `out_of_range` collects squares that under- or overflow (coordinates beyond ~1e145),
  // `too_long` intervals longer than 1/8 of the panel, where the 8-point rule is needed.
  unsigned out_of_range = 0, too_long = 0;
  const auto in_range = [](double sq) { return static_cast<unsigned>(sq > 1e-290) & static_cast<unsigned>(sq < 1e290); };
  for (std::size_t i = 0; i < count; ++i) {
    const double t0 = knots[i], t1 = knots[i + 1];
    const double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1);
    const double g0 = speed_sq(mid + half * xi[0]), g1 = speed_sq(mid + half * xi[1]);
    const double g2 = speed_sq(mid + half * xi[2]), g3 = speed_sq(mid + half * xi[3]);
    out_of_range |= (in_range(g0) & in_range(g1) & in_range(g2) & in_range(g3)) ^ 1u;
    too_long |= static_cast<unsigned>(std::fabs(t1 - t0) > 0.125 * width);
    local[i] = half * (wt[0] * (std::sqrt(g0) + std::sqrt(g3)) + wt[1] * (std::sqrt(g1) + std::sqrt(g2)));
  }
  if (out_of_range) {  // ExactPlacer, which then uses norm()
    std::fill(redo, redo + count, true);
    return;
  }
  if (too_long)  // few targets in the panel
    for (std::size_t i = 0; i < count; ++i)
      if (std::fabs(knots[i + 1] - knots[i]) > 0.125 * width) local[i] = gauss_arc_length(seg, knots[i], knots[i + 1]);
  for (std::size_t i = 1; i < count; ++i) local[i] += local[i - 1];  // arc length from the panel start
  // One step from (t0, f0 = s(t0) - L): solves the fourth-order Taylor model of f by series
  // reversion; `ok` when the step is short and its predicted error below rounding.
  const auto step = [&](double t0, double f0, double& t, double& res) {
    // v and its derivatives from g = |P'|^2: g' = 2 P'.P'', g'' = 2 (|P''|^2 + P'.P'''),
    // g''' = 6 P''.P'''.
    double sq = 0.0, d12 = 0.0, d22 = 0.0, d13 = 0.0, d23 = 0.0;
    for (int c = 0; c < D; ++c) {
      const double d1 = p1[c] + t0 * (p2[c] + t0 * p3[c]), d2 = q1[c] + t0 * q2[c];
      sq += d1 * d1;
      d12 += d1 * d2;
      d22 += d2 * d2;
      d13 += d1 * q2[c];
      d23 += d2 * q2[c];
    }
    const double v = std::sqrt(sq), inv_v = 1.0 / v;
    const double v1 = d12 * inv_v;
    const double v2 = (d22 + d13 - v1 * v1) * inv_v;
    const double v3 = 3.0 * (d23 - v1 * v2) * inv_v;
    // f0 + v e + v1 e^2/2 + v2 e^3/6 + v3 e^4/24 = 0 by series reversion in z = -f0/v:
    // e = z + c2 z^2 + c3 z^3 + c4 z^4 + O(z^5).
    const double a2 = 0.5 * v1 * inv_v, a3 = v2 * inv_v * (1.0 / 6.0), a4 = v3 * inv_v * (1.0 / 24.0);
    const double c2 = -a2, c3 = 2.0 * a2 * a2 - a3, c4 = 5.0 * a2 * (a3 - a2 * a2) - a4;
    const double z = -f0 * inv_v;
    const double e = z * (1.0 + z * (c2 + z * (c3 + z * c4)));
    // Predicted error: the first neglected term, estimated as the last one times
    // |z| (|c2| + 1/width) (the ratio of consecutive terms). And the step must be short:
    // within 1e-3 of the width the Taylor series converges fast on a panel the 8-point rule
    // resolves (its nearest singularity is several widths away), and a model whose higher
    // coefficients happen to vanish at t0 (P'' = 0 at a natural end) cannot pass a far seed
    // off as converged.
    const double next = std::fabs(c4 * z * z * z * z) * std::fabs(z) * (std::fabs(c2) + inv_width);
    t = t0 + e;
    res = f0 + e * (v + e * (0.5 * v1 + e * (v2 * (1.0 / 6.0) + e * (v3 * (1.0 / 24.0)))));
    return in_range(sq) & static_cast<unsigned>(std::fabs(z) <= 1e-3 * width) &
           static_cast<unsigned>(next * inv_width <= floor) & static_cast<unsigned>(t >= a) &
           static_cast<unsigned>(t <= b);
  };
  unsigned all_accepted = 1;
  for (std::size_t i = 0; i < count; ++i) {  // a step to the root, checked
    accepted[i] = step(knots[i + 1], local[i] - (targets[i] - s_a), param[i], residual[i]);
    all_accepted &= accepted[i];
  }
  if (!all_accepted)
    for (std::size_t i = 0; i < count; ++i) {
      const double t1 = param[i], seed = knots[i + 1];
      if (accepted[i] || !(t1 > a && t1 < b && std::fabs(t1 - seed) <= 0.125 * width)) continue;
      // A seed too far for one step (a few per cent of them): the arc length at the first
      // step's result by a 4-point rule from the seed, then a step from there.
      accepted[i] = step(t1, local[i] + gauss4_arc_length(seg, seed, t1) - (targets[i] - s_a), param[i], residual[i]);
    }
  for (std::size_t i = 0; i < count; ++i) {
    const double t = param[i];
    redo[i] = !accepted[i];
    out[i] = {seg_index, t, knot + t, seg.position(t), s_a + ((targets[i] - s_a) + residual[i]), targets[i]};
  }
}

}  // namespace

template <int D>
void place_exact_sorted(const ArcLengthTable<D>& table, std::span<const double> targets, std::span<Sample<D>> out) {
  if (out.size() != targets.size()) throw Error(ErrorCode::invalid_argument, "place_exact_sorted: out has the wrong size");
  const double total = table.path_length();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    if (!(targets[k] >= 0.0 && targets[k] <= total))
      throw Error(ErrorCode::invalid_argument, "target arc length " + std::to_string(targets[k]) + " outside [0, " +
                                                   std::to_string(total) + "]");
    if (k > 0 && targets[k] < targets[k - 1])
      throw Error(ErrorCode::invalid_argument, "place_exact_sorted: targets must not decrease (target " +
                                                   std::to_string(k + 1) + ")");
  }
  // A panel needs this many targets before its seeds pay off (and its seeds' intervals are
  // short enough for the 4-point rule); fewer go to the march.
  constexpr std::size_t min_batch = 4, block = max_panel_block;
  ExactPlacer<D> march(table);
  std::array<bool, block> redo{};
  // From the first target's panel (a binary search), not the path's start: callers stream
  // chunks of a long run.
  std::size_t p = targets.empty() ? 0 : table.panel_of_length(targets[0]), k = 0;
  const std::size_t n = targets.size();
  while (k < n) {
    const double L = targets[k];
    if (L == 0.0 || L == total) {  // the ends are the data points themselves
      out[k] = march.place(L);
      ++k;
      continue;
    }
    while (table.panel_end_length(p) <= L && p + 1 < table.panel_count()) ++p;
    const double end = std::min(table.panel_end_length(p), total);
    std::size_t e = k;
    while (e < n && targets[e] < end && targets[e] > table.panel_length(p)) ++e;
    if (e - k < min_batch) {
      for (const std::size_t stop = std::max(e, k + 1); k < stop; ++k) out[k] = march.place(targets[k]);
      continue;
    }
    for (; k < e; k += std::min(block, e - k)) {
      const std::size_t m = std::min(block, e - k);
      place_panel(table, p, targets.data() + k, m, out.data() + k, redo.data());
      for (std::size_t i = 0; i < m; ++i)
        if (redo[i]) out[k + i] = march.place(targets[k + i]);
    }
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
