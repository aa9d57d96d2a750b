#include "splinepace/curvature_rule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/rules.hpp"

namespace splinepace {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// Rounding in the data (eps * scale) becomes a second derivative of about eps scale / h^2
/// on a segment of knot interval h; the moment solve amplifies it by a small factor. An
/// integral of K no larger than this (with a wide margin) is noise: the path is straight.
constexpr double noise_margin = 1e4;

[[noreturn]] void straight_path() {
  throw Error(ErrorCode::degenerate_geometry,
              "the curvature rule needs a path that bends: K (eq. 5) is zero along it (a straight line); "
              "use another rule");
}

template <int D>
double noise_density(const CubicSpline<D>& spline, std::size_t segment) {
  const double h = spline.segments()[segment].h;
  return noise_margin * eps * spline.scale() / (h * h);
}

/// Running sum with Neumaier compensation.
struct CompensatedSum {
  double sum = 0.0, carry = 0.0;
  void add(double x) {
    const double next = sum + x;
    carry += std::fabs(sum) >= std::fabs(x) ? (sum - next) + x : (x - next) + sum;
    sum = next;
  }
  double value() const { return sum + carry; }
};

}  // namespace

template <int D>
std::vector<double> curvature_positions_polyline(const CubicSpline<D>& spline, std::size_t m1, std::size_t count,
                                                 CurvatureMeasure measure) {
  check_sample_count(count);
  const std::vector<PolylineVertex<D>> poly = method1_polyline(spline, m1);
  const std::size_t nv = poly.size();
  // K (eq. 5) at the method-1 points; cumulative trapezoid C of K dLambda (or K dtau).
  std::vector<double> k(nv), weight(nv - 1), c(nv);
  for (std::size_t j = 0; j < nv; ++j) k[j] = practical_curvature(spline, poly[j].at);
  CompensatedSum sum, noise;
  c[0] = 0.0;
  for (std::size_t j = 0; j + 1 < nv; ++j) {
    // The last interval ends at P_n, which the polyline addresses as (last segment, h).
    const double dtau = poly[j + 1].at.segment == poly[j].at.segment
                            ? poly[j + 1].at.t - poly[j].at.t
                            : spline.segments()[poly[j].at.segment].h - poly[j].at.t;
    weight[j] = measure == CurvatureMeasure::length ? poly[j + 1].length - poly[j].length : dtau;
    sum.add(0.5 * weight[j] * (k[j] + k[j + 1]));
    noise.add(weight[j] * noise_density(spline, poly[j].at.segment));
    c[j + 1] = sum.value();
  }
  const double total = c.back();
  if (!std::isfinite(total))
    throw Error(ErrorCode::degenerate_geometry, "the integral of K along the path is not finite");
  if (!(total > noise.value())) straight_path();

  std::vector<double> u(count);
  u[0] = 0.0;
  std::size_t j = 0;
  for (std::size_t s = 1; s + 1 < count; ++s) {
    const double target = total * (static_cast<double>(s) / static_cast<double>(count - 1));
    while (j + 2 < nv && c[j + 1] < target) ++j;  // targets increase: march
    // In interval j, K(f) = k0 + f (k1 - k0) for f in [0, 1], so
    // C = c_j + w (k0 f + (k1 - k0) f^2 / 2): solve that quadratic for f, stably.
    const double k0 = k[j], k1 = k[j + 1];
    const double r = std::max(0.0, target - c[j]) / weight[j];
    const double root = k0 * k0 + 2.0 * (k1 - k0) * r;
    const double den = k0 + std::sqrt(std::max(0.0, root));
    const double f = den > 0.0 ? std::clamp(2.0 * r / den, 0.0, 1.0) : 0.0;
    u[s] = poly[j].length + f * (poly[j + 1].length - poly[j].length);
  }
  u[count - 1] = poly.back().length;
  return u;
}

template <int D>
CurvatureIntegral<D>::CurvatureIntegral(const ArcLengthTable<D>& table, CurvatureMeasure measure)
    : table_(&table), measure_(measure) {
  const CubicSpline<D>& spline = table.spline();
  const std::size_t segs = spline.path_segment_count();
  // A first estimate of the total, one 8-point rule per arc-length panel, sets the absolute
  // tolerance; panels are then split until the rule agrees with its two halves.
  double rough = 0.0, noise = 0.0;
  const std::size_t panels = table.first_panel(segs);
  for (std::size_t p = 0; p < panels; ++p) {
    const std::size_t seg = table.panel_segment(p);
    const double t0 = table.panel_start(p), t1 = table.panel_end(p);
    rough += integrate(seg, t0, t1);
    const double w = measure == CurvatureMeasure::length ? table.panel_end_length(p) - table.panel_length(p) : t1 - t0;
    noise += w * noise_density(spline, seg);
  }
  if (!std::isfinite(rough)) throw Error(ErrorCode::degenerate_geometry, "the integral of K along the path is not finite");
  if (!(rough > noise)) straight_path();
  const double tolerance = 1e-14 * rough / spline.path_end();  // per unit of tau
  piece_value_.push_back(0.0);
  for (std::size_t p = 0; p < panels; ++p) {
    const std::size_t seg = table.panel_segment(p);
    const double t0 = table.panel_start(p), t1 = table.panel_end(p);
    add_piece(seg, t0, t1, integrate(seg, t0, t1), tolerance, 0);
  }
  // Cumulative values, compensated.
  CompensatedSum sum;
  for (std::size_t p = 1; p < piece_value_.size(); ++p) {
    sum.add(piece_value_[p]);
    piece_value_[p] = sum.value();
  }
}

template <int D>
double CurvatureIntegral<D>::density(std::size_t segment, double t) const {
  const Segment<D>& seg = table_->spline().segments()[segment];
  const double k = norm(seg.second_derivative(t));  // eq. (5)
  return measure_ == CurvatureMeasure::length ? k * norm(seg.first_derivative(t)) : k;
}

template <int D>
double CurvatureIntegral<D>::integrate(std::size_t segment, double t0, double t1) const {
  const double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1);
  double sum = 0.0;
  for (std::size_t i = 0; i < GaussLegendre8::node.size(); ++i)
    sum += GaussLegendre8::weight[i] * density(segment, mid + half * GaussLegendre8::node[i]);
  return sum * half;
}

template <int D>
void CurvatureIntegral<D>::add_piece(std::size_t segment, double t0, double t1, double whole, double tolerance,
                                     int depth) {
  const double mid = 0.5 * (t0 + t1);
  const double left = integrate(segment, t0, mid), right = integrate(segment, mid, t1);
  // K has a kink only where P'' = 0; the depth limit stops there at a negligible piece.
  if (depth >= 40 || std::fabs(left + right - whole) <= tolerance * (t1 - t0)) {
    piece_segment_.push_back(segment);
    piece_t_.push_back(t0);
    piece_end_t_.push_back(t1);
    piece_value_.push_back(whole);  // the piece's integral; made cumulative by the constructor
    return;
  }
  add_piece(segment, t0, mid, left, tolerance, depth + 1);
  add_piece(segment, mid, t1, right, tolerance, depth + 1);
}

template <int D>
double CurvatureIntegral<D>::value_at(SegmentParam at) const {
  // The last piece that starts at or before (segment, t).
  const auto key = [&](std::size_t p) { return piece_segment_[p] < at.segment || (piece_segment_[p] == at.segment && piece_t_[p] <= at.t); };
  std::size_t lo = 0, hi = piece_t_.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (key(mid) ? lo : hi) = mid;
  }
  if (piece_segment_[lo] != at.segment) return piece_value_[lo + 1];  // past the last path segment
  const double t = std::min(at.t, piece_end_t_[lo]);
  return piece_value_[lo] + integrate(at.segment, piece_t_[lo], t);
}

template <int D>
SegmentParam CurvatureIntegral<D>::param_at(double value) const {
  if (!(value >= 0.0 && value <= total()))
    throw Error(ErrorCode::invalid_argument,
                "curvature integral " + std::to_string(value) + " is outside [0, " + std::to_string(total()) + "]");
  const std::size_t pieces = piece_t_.size();
  if (value == total()) return {piece_segment_[pieces - 1], piece_end_t_[pieces - 1]};
  const std::size_t p = static_cast<std::size_t>(
      std::upper_bound(piece_value_.begin(), piece_value_.end() - 1, value) - piece_value_.begin() - 1);
  const std::size_t seg = piece_segment_[p];
  double lo = piece_t_[p], hi = piece_end_t_[p];
  const double base = piece_value_[p], span = piece_value_[p + 1] - base;
  if (!(span > 0.0)) return {seg, lo};
  double t = lo + (hi - lo) * ((value - base) / span);
  // Newton on g(t) = base + integral(lo, t) - value (g' = the density >= 0), safeguarded
  // by bisection on the bracket [lo, hi].
  const double t_start = lo;
  for (int it = 0; it < 100; ++it) {
    const double g = base + integrate(seg, t_start, t) - value;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = t;
    const double d = density(seg, t);
    double next = d > 0.0 ? t - g / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::fabs(next - t) <= 2.0 * eps * std::max(std::fabs(t), piece_end_t_[p] - t_start);
    t = next;
    if (done || hi - lo <= 2.0 * eps * std::fabs(hi)) break;
  }
  return {seg, t};
}

template <int D>
std::vector<double> curvature_positions_exact(const CurvatureIntegral<D>& integral, std::size_t count) {
  check_sample_count(count);
  const ArcLengthTable<D>& table = integral.table();
  std::vector<double> u(count);
  u[0] = 0.0;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const double value = integral.total() * (static_cast<double>(k) / static_cast<double>(count - 1));
    // Each inversion is accurate to rounding; max() keeps rounding from reordering neighbours.
    u[k] = std::clamp(table.length_at(integral.param_at(value)), u[k - 1], table.path_length());
  }
  u[count - 1] = table.path_length();
  return u;
}

template std::vector<double> curvature_positions_polyline<2>(const CubicSpline<2>&, std::size_t, std::size_t,
                                                             CurvatureMeasure);
template std::vector<double> curvature_positions_polyline<3>(const CubicSpline<3>&, std::size_t, std::size_t,
                                                             CurvatureMeasure);
template class CurvatureIntegral<2>;
template class CurvatureIntegral<3>;
template std::vector<double> curvature_positions_exact<2>(const CurvatureIntegral<2>&, std::size_t);
template std::vector<double> curvature_positions_exact<3>(const CurvatureIntegral<3>&, std::size_t);

}  // namespace splinepace
