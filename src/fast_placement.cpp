// Method::fast: per-piece polynomial inverses of the arc length with build-time error bounds.
#include "splinepace/fast_placement.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"

namespace splinepace {
namespace {

constexpr int kNodes = 8;

/// Chebyshev points of the first kind on [-1, 1], descending.
const std::array<double, kNodes>& cheb_nodes() {
  static const std::array<double, kNodes> u = [] {
    std::array<double, kNodes> x{};
    for (int j = 0; j < kNodes; ++j) x[static_cast<std::size_t>(j)] = std::cos(M_PI * (j + 0.5) / kNodes);
    return x;
  }();
  return u;
}

/// cos(pi k (j + 1/2) / 8): the discrete cosine transform from node values to coefficients.
const std::array<std::array<double, kNodes>, kNodes>& dct() {
  static const auto C = [] {
    std::array<std::array<double, kNodes>, kNodes> c{};
    for (std::size_t k = 0; k < kNodes; ++k)
      for (std::size_t j = 0; j < kNodes; ++j)
        c[k][j] = std::cos(M_PI * static_cast<double>(k) * (static_cast<double>(j) + 0.5) / kNodes);
    return c;
  }();
  return C;
}

/// Power-basis coefficients of T_0..T_7.
const std::array<std::array<double, kNodes>, kNodes>& cheb_power() {
  static const auto T = [] {
    std::array<std::array<double, kNodes>, kNodes> t{};
    t[0][0] = 1;
    t[1][1] = 1;
    for (std::size_t k = 1; k + 1 < kNodes; ++k)
      for (std::size_t i = 0; i < kNodes; ++i)
        t[k + 1][i] = (i > 0 ? 2.0 * t[k][i - 1] : 0.0) - t[k - 1][i];
    return t;
  }();
  return T;
}

/// t in [t0, t1] with s0 + (arc length from t0 to t) = s: Newton on the 8-point rule,
/// safeguarded by bisection.
template <int D>
double invert(const Segment<D>& seg, double t0, double t1, double s0, double s1, double s) {
  double lo = t0, hi = t1;
  double t = t0 + (t1 - t0) * std::clamp((s - s0) / (s1 - s0), 0.0, 1.0);
  for (int it = 0; it < 60; ++it) {
    const double f = s0 + gauss_arc_length(seg, t0, t) - s;
    // Rounding of s itself: nothing below it can be resolved.
    if (std::fabs(f) <= 2.0 * DBL_EPSILON * std::max(std::fabs(s), std::fabs(s1 - s0))) break;
    (f > 0.0 ? hi : lo) = t;
    const double v = fast_norm(seg.first_derivative(t));
    double next = v > 0.0 ? t - f / v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::fabs(next - t) <= 4.0 * DBL_EPSILON * std::max(std::fabs(t), t1 - t0);
    t = next;
    if (done) break;
  }
  return t;
}

}  // namespace

template <int D>
FastInverse<D>::FastInverse(const ArcLengthTable<D>& table, double tolerance) : table_(&table), tolerance_(tolerance) {
  if (!(tolerance > 0.0 && std::isfinite(tolerance)))
    throw Error(ErrorCode::invalid_argument, "fast method tolerance " + std::to_string(tolerance) + " must be > 0");
  const std::size_t panels = table.first_panel(table.spline().path_segment_count());
  start_.reserve(panels);
  for (std::size_t p = 0; p < panels; ++p)
    build_piece(table.panel_segment(p), table.panel_start(p), table.panel_end(p), table.panel_length(p),
                table.panel_end_length(p), 0);
  end_ = table.path_length();
}

template <int D>
void FastInverse<D>::build_piece(std::size_t segment, double t0, double t1, double s0, double s1, int depth) {
  const Segment<D>& seg = table_->spline().segments()[segment];
  const double mid = 0.5 * (s0 + s1), half = 0.5 * (s1 - s0);
  if (!(half > 0.0)) return;  // an empty panel (a zero-length stretch) holds no target
  const auto& u = cheb_nodes();
  std::array<double, kNodes> t{};
  double vmax = 0.0;
  for (std::size_t j = 0; j < kNodes; ++j) {
    t[j] = invert(seg, t0, t1, s0, s1, mid + half * u[j]);
    vmax = std::max(vmax, fast_norm(seg.first_derivative(t[j])));
  }
  // Chebyshev coefficients (a discrete cosine transform of the node values), then the power basis.
  std::array<double, kNodes> c{}, power{};
  const auto& C = dct();
  for (std::size_t k = 0; k < kNodes; ++k) {
    double sum = 0.0;
    for (std::size_t j = 0; j < kNodes; ++j) sum += t[j] * C[k][j];
    c[k] = sum * (k == 0 ? 1.0 : 2.0) / kNodes;
  }
  const auto& T = cheb_power();
  for (std::size_t k = 0; k < kNodes; ++k)
    for (std::size_t i = 0; i < kNodes; ++i) power[i] += c[k] * T[k][i];
  const auto eval = [&](double x) {
    double r = 0.0;
    for (std::size_t i = kNodes; i-- > 0;) r = r * x + power[i];
    return std::clamp(r, t0, t1);
  };
  // The measured error between and beyond the nodes, and the tail estimate.
  double measured = 0.0;
  static const std::array<double, kNodes + 1> checks = [] {
    std::array<double, kNodes + 1> x{};
    for (int j = 0; j <= kNodes; ++j) x[static_cast<std::size_t>(j)] = std::cos(M_PI * j / kNodes);
    return x;
  }();
  for (const double x : checks) {
    const double s = mid + half * x;
    measured = std::max(measured, std::fabs(s0 + gauss_arc_length(seg, t0, eval(x)) - s));
  }
  const double bound = 2.0 * measured + (std::fabs(c[kNodes - 2]) + std::fabs(c[kNodes - 1])) * vmax;
  if (bound > tolerance_ && depth < 40 && half > 64.0 * DBL_EPSILON * std::max(std::fabs(s1), 1.0)) {
    // A degree-7 interpolant's error scales as the 8th power of the width: split at once into
    // as many equal parts (in s) as that predicts, plus one for safety, rather than halving.
    const double predicted = std::ceil(std::pow(bound / tolerance_, 1.0 / kNodes)) + 1.0;
    const int parts = static_cast<int>(std::clamp(predicted, 2.0, 64.0));
    double ta = t0, sa = s0;
    for (int k = 1; k <= parts; ++k) {
      const double sb = k == parts ? s1 : s0 + (s1 - s0) * k / parts;
      const double tb = k == parts ? t1 : invert(seg, t0, t1, s0, s1, sb);
      const double sb_exact = k == parts ? s1 : s0 + gauss_arc_length(seg, t0, tb);
      build_piece(segment, ta, tb, sa, sb_exact, depth + 1);
      ta = tb;
      sa = sb_exact;
    }
    return;
  }
  bound_ = std::max(bound_, bound);
  start_.push_back(s0);
  mid_.push_back(mid);
  inv_half_.push_back(1.0 / half);
  segment_.push_back(segment);
  coeff_.push_back(power);
}

template <int D>
std::size_t FastInverse<D>::piece_of(double s) const {
  auto it = std::upper_bound(start_.begin(), start_.end(), s);
  return it == start_.begin() ? 0 : static_cast<std::size_t>(it - start_.begin()) - 1;
}

template <int D>
void FastInverse<D>::place_sorted(std::span<const double> targets, std::span<Sample<D>> out) const {
  if (out.size() != targets.size()) throw Error(ErrorCode::invalid_argument, "place_sorted: out has the wrong size");
  const CubicSpline<D>& spline = table_->spline();
  const double total = table_->path_length();
  const std::size_t n = targets.size(), pieces = start_.size();
  if (n == 0) return;
  if (!(targets[0] >= 0.0) || !(targets[n - 1] <= total))
    throw Error(ErrorCode::invalid_argument, "place_sorted: targets must lie in [0, path length]");
  std::size_t k = 0;
  for (std::size_t p = 0; p < pieces && k < n; ++p) {
    const double end = p + 1 < pieces ? start_[p + 1] : total;
    std::size_t last = k;
    while (last < n && (targets[last] < end || p + 1 == pieces)) {
      if (last > 0 && !(targets[last] >= targets[last - 1]))
        throw Error(ErrorCode::invalid_argument, "place_sorted: targets must be non-decreasing");
      ++last;
    }
    const Segment<D>& seg = spline.segments()[segment_[p]];
    const double m = mid_[p], ih = inv_half_[p], knot = spline.knots()[segment_[p]], h = seg.h;
    const double* c = coeff_[p].data();
    for (std::size_t j = k; j < last; ++j) {
      const double u = (targets[j] - m) * ih;
      double t = ((((((c[7] * u + c[6]) * u + c[5]) * u + c[4]) * u + c[3]) * u + c[2]) * u + c[1]) * u + c[0];
      t = std::min(std::max(t, 0.0), h);
      out[j] = {segment_[p], t, knot + t, seg.position(t), targets[j], targets[j]};
    }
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
  const std::size_t i = f.segment(p);
  const Segment<D>& seg = spline.segments()[i];
  const double t = std::clamp(f.param(p, target), 0.0, seg.h);
  return {i, t, spline.knots()[i] + t, seg.position(t), target, target};
}

template class FastInverse<2>;
template class FastInverse<3>;
template class FastPlacer<2>;
template class FastPlacer<3>;

}  // namespace splinepace
