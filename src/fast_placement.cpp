// Method::fast: per-piece polynomial inverses of the arc length with build-time error bounds.
#include "splinepace/fast_placement.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "kernels/kernels.hpp"
#include "sorted_targets.hpp"
#include "splinepace/error.hpp"

namespace splinepace {
namespace {

constexpr std::size_t kNodes = fast_inverse_terms;

/// Chebyshev–Lobatto points cos(pi j / (n - 1)) on [-1, 1], ascending (the ends included).
const std::array<double, kNodes>& lobatto() {
  static const std::array<double, kNodes> x = [] {
    std::array<double, kNodes> u{};
    for (std::size_t j = 0; j < kNodes; ++j)
      u[j] = -std::cos(M_PI * static_cast<double>(j) / static_cast<double>(kNodes - 1));
    u[0] = -1.0, u[kNodes - 1] = 1.0;
    return u;
  }();
  return x;
}

/// One piece on trial: t at the nodes, their exact arc lengths, the interpolant and its
/// measured error.
struct Trial {
  std::array<double, kNodes> t, s, coeff;
  double mid, inv_half, error;
};

/// Monomial coefficients in u of the polynomial through (u[j], y[j]) (Björck–Pereyra:
/// Newton's divided differences, then the Newton form expanded; O(n^2), accurate for
/// ordered points).
std::array<double, kNodes> interpolate(const std::array<double, kNodes>& u, std::array<double, kNodes> c) {
  // The n (n - 1) / 2 differences u[j] - u[j - k], inverted in one loop (it vectorizes), so
  // the levels below multiply rather than divide.
  std::array<double, kNodes*(kNodes - 1) / 2> inv;
  std::size_t i = 0;
  for (std::size_t k = 1; k < kNodes; ++k)
    for (std::size_t j = k; j < kNodes; ++j) inv[i++] = u[j] - u[j - k];
  for (double& d : inv) d = 1.0 / d;
  // The levels fully unrolled (the sizes are constants): straight-line code the processor
  // overlaps, rather than short loops of varying length.
  i = 0;
#pragma GCC unroll 16
  for (std::size_t k = 1; k < kNodes; ++k) {
    // Descending j: c[j - 1] is still the previous level's value.
#pragma GCC unroll 16
    for (std::size_t j = kNodes - 1; j >= k; --j) c[j] = (c[j] - c[j - 1]) * inv[i + (j - k)];
    i += kNodes - k;
  }
#pragma GCC unroll 16
  for (std::size_t k = kNodes - 1; k-- > 0;)
#pragma GCC unroll 16
    for (std::size_t j = k; j + 1 < kNodes; ++j) c[j] -= u[k] * c[j + 1];
  return c;
}

double horner(const std::array<double, kNodes>& c, double u) {
  double r = c[kNodes - 1];
  for (std::size_t i = kNodes - 1; i-- > 0;) r = r * u + c[i];
  return r;
}

/// Builds the interpolant of t(s) on [t0, t1] of `seg` (s0 = s(t0), exact) and measures it.
/// Nodes: Chebyshev–Lobatto points in t, so no inversion is needed; their arc lengths are
/// running sums of 4-point rules over each half of the gaps between neighbours (a half gap
/// is at most sin(pi / 24) / 2 < 0.07 of the piece, below the 1/8 of a panel where that rule
/// is as accurate as the panel's, see arc_length.hpp; a piece lies in one panel). The
/// images in s of Chebyshev points in t are themselves close to Chebyshev points, as the
/// speed varies little over a piece. Check: midway (in t) between neighbouring nodes, where
/// an interpolant's error peaks, in half of the gaps (below), the exact arc length s* is
/// known the same way; the error
/// there is |s(t(s*)) - s*| = |integral of the speed from t* to t(s*)|, the speed taken at the
/// middle of that tiny interval (exact to third order in it).
/// What rounding alone leaves in a piece's measured error: a few ulps of the arc length and of
/// the parameter (times the mean speed). A tolerance below it cannot be met by splitting, and
/// splitting for it would never end.
double rounding_floor(double t0, double t1, double s0, double s1) {
  const double speed = (s1 - s0) / (t1 - t0);
  return 32.0 * DBL_EPSILON * std::max({std::fabs(s0), std::fabs(s1), std::max(std::fabs(t0), std::fabs(t1)) * speed});
}

template <int D>
Trial build_trial(const Segment<D>& seg, double t0, double t1, double s0) {
  const auto& x = lobatto();
  Trial p{};
  const double mt = 0.5 * (t0 + t1), ht = 0.5 * (t1 - t0);
  // Checks in half of the gaps, one of each pair mirrored about the middle (the gaps' error
  // peaks, those of the Chebyshev–Lobatto nodal polynomial, come in equal pairs and are
  // largest in the middle): gaps 1, 3, 5 and their mirrors 6, 8, 10 for 13 nodes.
  constexpr std::size_t gaps = kNodes - 1, checks = gaps / 2;
  constexpr auto checked = [](std::size_t j) { return std::min(j, gaps - 1 - j) % 2 == 1; };
  std::array<double, checks> check_t, check_s;  // every entry written below (no zeroing: it shows in the build time)
  p.t[0] = t0;
  p.s[0] = s0;
  for (std::size_t j = 1; j < kNodes; ++j) p.t[j] = j + 1 == kNodes ? t1 : mt + ht * x[j];
  // The 4-point rule on each unchecked gap (at most 0.121 of the piece for 13 nodes) and on
  // each half of a checked one: all squared speeds, then their roots, in loops without
  // branches (they vectorize), then the sums.
  constexpr std::size_t intervals = gaps + checks;
  constexpr auto xi = GaussLegendre4::node;
  constexpr auto wt = GaussLegendre4::weight;
  std::array<double, intervals> from, half_gap;
  for (std::size_t j = 0, i = 0, c = 0; j < gaps; ++j) {
    if (checked(j)) {
      check_t[c] = 0.5 * (p.t[j] + p.t[j + 1]);
      from[i] = p.t[j], half_gap[i++] = 0.5 * (check_t[c] - p.t[j]);
      from[i] = check_t[c], half_gap[i++] = 0.5 * (p.t[j + 1] - check_t[c]);
      ++c;
    } else {
      from[i] = p.t[j], half_gap[i++] = 0.5 * (p.t[j + 1] - p.t[j]);
    }
  }
  std::array<double, 4 * intervals> speed;
  for (std::size_t g = 0; g < intervals; ++g)
    for (std::size_t q = 0; q < 4; ++q) {
      const double t = from[g] + half_gap[g] * (1.0 + xi[q]);
      const Vec<D> d = seg.first_derivative(t);
      speed[4 * g + q] = dot(d, d);
    }
  unsigned squares_in_range = 1;  // else (coordinates beyond ~1e145) norm() per node
  for (const double sq : speed)
    squares_in_range &= static_cast<unsigned>(sq > 1e-290) & static_cast<unsigned>(sq < 1e290);
  if (squares_in_range) {
    for (double& v : speed) v = std::sqrt(v);
  } else {
    for (std::size_t g = 0; g < intervals; ++g)
      for (std::size_t q = 0; q < 4; ++q) speed[4 * g + q] = norm(seg.first_derivative(from[g] + half_gap[g] * (1.0 + xi[q])));
  }
  const auto length = [&](std::size_t g) {
    const double* v = &speed[4 * g];
    return half_gap[g] * (wt[0] * (v[0] + v[3]) + wt[1] * (v[1] + v[2]));
  };
  for (std::size_t j = 0, i = 0, c = 0; j < gaps; ++j) {
    if (checked(j)) {
      check_s[c] = p.s[j] + length(i++);
      p.s[j + 1] = check_s[c++] + length(i++);
    } else {
      p.s[j + 1] = p.s[j] + length(i++);
    }
  }
  const double s1 = p.s[kNodes - 1];
  p.mid = 0.5 * (s0 + s1);
  const double half = 0.5 * (s1 - s0);
  if (!(half > 0.0 && half <= DBL_MAX)) {
    // No width in s at double precision (a stretch shorter than an ulp of the arc length,
    // found by fuzzing at coordinates near 1e150): no target falls inside it. One constant.
    p.inv_half = 0.0;
    p.coeff = {};
    p.coeff[0] = 0.5 * (t0 + t1);
    p.error = 0.0;
    return p;
  }
  p.inv_half = 1.0 / half;
  std::array<double, kNodes> u;
  for (std::size_t j = 0; j < kNodes; ++j) u[j] = std::clamp((p.s[j] - p.mid) * p.inv_half, -1.0, 1.0);
  u[0] = -1.0, u[kNodes - 1] = 1.0;
  // The measured error of coefficients c: the largest over the check points, infinite when
  // any is not finite.
  const auto measure = [&](const std::array<double, kNodes>& c) {
    std::array<double, checks> error, delta, between, speed_sq;
    for (std::size_t j = 0; j < checks; ++j) {  // without branches: it vectorizes
      const double t = std::min(std::max(horner(c, (check_s[j] - p.mid) * p.inv_half), t0), t1);
      between[j] = 0.5 * (t + check_t[j]);
      delta[j] = std::fabs(t - check_t[j]);
      const Vec<D> d = seg.first_derivative(between[j]);
      speed_sq[j] = dot(d, d);
    }
    for (std::size_t j = 0; j < checks; ++j) error[j] = delta[j] * std::sqrt(speed_sq[j]);
    if (!squares_in_range)
      for (std::size_t j = 0; j < checks; ++j) error[j] = delta[j] * norm(seg.first_derivative(between[j]));
    double worst = 0.0;
    unsigned finite = 1;
    for (const double e : error) {
      worst = std::max(worst, e);
      finite &= static_cast<unsigned>(e <= DBL_MAX);
    }
    return finite ? worst : INFINITY;
  };
  // Where the speed varies more than sixteenfold over the piece (it vanishes at or near an
  // end: a cusp, a path turning back, where t(s) has a branch point), the nodes crowd together
  // in s and the interpolant may swing between the check points: the chord t(s) linear in s
  // instead, measured the same way (it stays between the nodes); halving shrinks it with the
  // piece. So also where the interpolant is not finite.
  double slowest = INFINITY, fastest = 0.0;
  for (const double v : speed) {
    slowest = std::min(slowest, v);
    fastest = std::max(fastest, v);
  }
  const bool crowded = !(fastest <= 16.0 * slowest);
  if (!crowded) {
    p.coeff = interpolate(u, p.t);
    p.error = measure(p.coeff);
  }
  if (crowded || !(p.error <= DBL_MAX)) {
    p.coeff = {};
    p.coeff[0] = 0.5 * (t0 + t1);
    p.coeff[1] = 0.5 * (t1 - t0);
    p.error = measure(p.coeff);
  }
  return p;
}

}  // namespace

template <int D>
FastInverse<D>::FastInverse(const ArcLengthTable<D>& table, double tolerance) : table_(&table), tolerance_(tolerance) {
  if (!(tolerance > 0.0 && std::isfinite(tolerance)))
    throw Error(ErrorCode::invalid_argument, "fast method tolerance " + std::to_string(tolerance) + " must be > 0");
  const std::size_t panels = table.first_panel(table.spline().path_segment_count());
  // About one piece per panel at the usual tolerances, a tenth more at 1e-7 of the step: room
  // for twice that, so that the arrays are not copied as they grow (reserved memory that is
  // never written costs nothing; a copy costs the new arrays' fresh pages, ~40 % of the build).
  const std::size_t room = 2 * panels + 16;
  piece_budget_ = 64 * panels + 4096;
  start_.reserve(room);
  mid_.reserve(room);
  inv_half_.reserve(room);
  segment_.reserve(room);
  coeff_.reserve(room);
  range_.reserve(room);
  for (std::size_t p = 0; p < panels; ++p) {
    const std::size_t segment = table.panel_segment(p);
    const Segment<D>& seg = table.spline().segments()[segment];
    const double t0 = table.panel_start(p), t1 = table.panel_end(p), s0 = table.panel_length(p);
    if (!(table.panel_end_length(p) > s0)) continue;  // an empty panel (a zero-length stretch) holds no target
    // One trial over the whole panel; its measured error tells how many equal parts (in t)
    // will meet the tolerance: a degree-12 interpolant's error scales as the 13th power of
    // the width, so split at once into that many parts, plus one for safety (the
    // coefficients' decay, seen through the error it leaves), rather than halving.
    const Trial whole = build_trial(seg, t0, t1, s0);
    if (piece_bound(segment, whole.error) <= tolerance_ ||
        2.0 * whole.error <= rounding_floor(t0, t1, s0, whole.s[kNodes - 1])) {
      add_piece(segment, t0, t1, whole.s[0], whole.mid, whole.inv_half, whole.coeff, whole.error);
      continue;
    }
    const double predicted = std::ceil(std::pow(2.0 * whole.error / tolerance_, 1.0 / kNodes)) + 1.0;
    const int parts = static_cast<int>(std::clamp(predicted, 2.0, 64.0));
    double s = s0;
    for (int k = 0; k < parts; ++k) {
      const double a = t0 + (t1 - t0) * k / parts, b = k + 1 == parts ? t1 : t0 + (t1 - t0) * (k + 1) / parts;
      s = build_piece(segment, a, b, s, 0);
    }
  }
  end_ = table.path_length();
  // A path whose length is near the largest double (1e308) overflows the pieces' errors.
  if (!std::isfinite(bound_))
    throw Error(ErrorCode::computation_failed, "the fast method's error bound overflows on this path (length " +
                                                   std::to_string(end_) + "): use the exact method");
}

template <int D>
void FastInverse<D>::add_piece(std::size_t segment, double t0, double t1, double start, double mid, double inv_half,
                               const std::array<double, fast_inverse_terms>& coeff, double error) {
  bound_ = std::max(bound_, piece_bound(segment, error));
  start_.push_back(start);
  mid_.push_back(mid);
  inv_half_.push_back(inv_half);
  segment_.push_back(segment);
  coeff_.push_back(coeff);
  range_.push_back({t0, t1});
}

template <int D>
double FastInverse<D>::build_piece(std::size_t segment, double t0, double t1, double s0, int depth) {
  const Segment<D>& seg = table_->spline().segments()[segment];
  const Trial p = build_trial(seg, t0, t1, s0);
  const double s1 = p.s[kNodes - 1];
  // A piece within the tolerance, or within what rounding leaves, or too short to split
  // further (64 ulps of s), is kept; its bound says what it reached. A piece budget bounds
  // pathological input (a speed that vanishes, where t(s) has a branch point).
  const bool met = piece_bound(segment, p.error) <= tolerance_ || 2.0 * p.error <= rounding_floor(t0, t1, s0, s1);
  if (!met && depth < 40 && start_.size() < piece_budget_ &&
      s1 - s0 > 64.0 * DBL_EPSILON * std::max(std::fabs(s1), 1.0)) {
    const double tm = 0.5 * (t0 + t1);
    return build_piece(segment, tm, t1, build_piece(segment, t0, tm, s0, depth + 1), depth + 1);
  }
  add_piece(segment, t0, t1, s0, p.mid, p.inv_half, p.coeff, p.error);
  return s1;
}

template <int D>
std::size_t FastInverse<D>::piece_of(double s) const {
  auto it = std::upper_bound(start_.begin(), start_.end(), s);
  return it == start_.begin() ? 0 : static_cast<std::size_t>(it - start_.begin()) - 1;
}

template <int D>
kernels::FastPiece<D> FastInverse<D>::piece(std::size_t p) const {
  const CubicSpline<D>& spline = table_->spline();
  return {&spline.segments()[segment_[p]], segment_[p], spline.knots()[segment_[p]], mid_[p], inv_half_[p],
          range_[p][0], range_[p][1], coeff_[p].data()};
}

template <int D>
void FastInverse<D>::place_in_piece(std::size_t p, const double* targets, std::size_t count, Sample<D>* out) const {
  kernels::active().fast<D>()(piece(p), targets, count, out);
}

template <int D>
Sample<D> FastInverse<D>::place_one_in_piece(std::size_t p, double target) const {
  return kernels::active().one<D>()(piece(p), target);
}

template <int D>
void FastInverse<D>::place_sorted(std::span<const double> targets, std::span<Sample<D>> out) const {
  if (out.size() != targets.size()) throw Error(ErrorCode::invalid_argument, "place_sorted: out has the wrong size");
  const CubicSpline<D>& spline = table_->spline();
  const double total = table_->path_length();
  const std::size_t n = targets.size(), pieces = start_.size();
  if (n == 0) return;
  if (!detail::sorted_within(targets, total)) {  // one pass without branches; the exact checks after
    if (!(targets[0] >= 0.0) || !(targets[n - 1] <= total))
      throw Error(ErrorCode::invalid_argument, "place_sorted: targets must lie in [0, path length]");
    for (std::size_t j = 1; j < n; ++j)
      if (!(targets[j] >= targets[j - 1]))
        throw Error(ErrorCode::invalid_argument, "place_sorted: targets must be non-decreasing");
  }
  std::size_t k = 0;
  // From the first target's piece (a binary search): a caller streaming chunks of a long
  // run would otherwise walk the pieces from the start for every chunk.
  for (std::size_t p = pieces ? piece_of(targets[0]) : 0; p < pieces && k < n; ++p) {
    const double end = p + 1 < pieces ? start_[p + 1] : total;
    // The piece's targets: from k up to the first at or past its end, found by galloping.
    std::size_t last = n;
    if (p + 1 < pieces) {
      std::size_t step = 1;
      while (k + step < n && targets[k + step] < end) step *= 2;
      const auto from = targets.begin() + static_cast<std::ptrdiff_t>(k + step / 2);
      const auto to = targets.begin() + static_cast<std::ptrdiff_t>(std::min(n, k + step));
      last = k < n && targets[k] >= end ? k : static_cast<std::size_t>(std::lower_bound(from, to, end) - targets.begin());
    }
    place_in_piece(p, targets.data() + k, last - k, out.data() + k);
    k = last;
  }
  // The ends are the data points themselves (0 can only lead, the total only trail).
  for (std::size_t j = 0; j < n && targets[j] == 0.0; ++j) out[j] = {0, 0.0, 0.0, spline.points()[0], 0.0, 0.0};
  const std::size_t seg = spline.path_segment_count() - 1;
  const double h = spline.segments()[seg].h;
  for (std::size_t j = n; j-- > 0 && targets[j] == total;)
    out[j] = {seg, h, spline.knots()[seg] + h, spline.path_end_point(), total, total};
}

template <int D>
Sample<D> FastPlacer<D>::place(double target) {
  const FastInverse<D>& f = *inverse_;
  const ArcLengthTable<D>& table = f.table();
  const CubicSpline<D>& spline = table.spline();
  const double total = table.path_length();
  if (!(target >= 0.0 && target <= total))
    throw Error(ErrorCode::invalid_argument,
                "target arc length " + std::to_string(target) + " outside [0, " + std::to_string(total) + "]");
  if (target == total || target == 0.0 || f.piece_count() == 0) {
    const bool end = target == total && total > 0.0;
    const std::size_t seg = end ? spline.path_segment_count() - 1 : 0;
    const double t = end ? spline.segments()[seg].h : 0.0;
    return {seg, t, spline.knots()[seg] + t, end ? spline.path_end_point() : spline.points()[0], target, target};
  }
  std::size_t p = piece_;
  // March forward a few pieces (increasing targets), else search.
  for (int steps = 0; steps < 4 && p + 1 < f.piece_count() && target >= f.piece_start(p + 1); ++steps) ++p;
  if (!(target >= f.piece_start(p) && target < f.piece_end(p))) p = f.piece_of(target);
  piece_ = p;
  return f.place_one_in_piece(p, target);
}

template class FastInverse<2>;
template class FastInverse<3>;
template class FastPlacer<2>;
template class FastPlacer<3>;

}  // namespace splinepace
