#include "splinepace/path_integral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "compensated_sum.hpp"
#include "splinepace/error.hpp"
#include "splinepace/rules.hpp"

namespace splinepace {
namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
}  // namespace

template <int D>
PathIntegral<D>::PathIntegral(const ArcLengthTable<D>& table, Density density, double relative_tolerance)
    : table_(&table), density_(std::move(density)) {
  const std::size_t panels = table.first_panel(table.spline().path_segment_count());
  // A first estimate of the total, one 8-point rule per arc-length panel, sets the absolute
  // tolerance; panels are then split until the rule agrees with its two halves.
  std::vector<double> whole(panels);
  double rough = 0.0;
  for (std::size_t p = 0; p < panels; ++p) {
    whole[p] = integrate(table.panel_segment(p), table.panel_start(p), table.panel_end(p));
    rough += whole[p];
  }
  if (!std::isfinite(rough)) throw Error(ErrorCode::computation_failed, "the integral along the path is not finite");
  const double tolerance = relative_tolerance * rough / table.spline().path_end();  // per unit of tau
  piece_budget_ = 256 * panels + 4096;
  piece_value_.push_back(0.0);
  for (std::size_t p = 0; p < panels; ++p)
    add_piece(table.panel_segment(p), table.panel_start(p), table.panel_end(p), whole[p], tolerance, 0);
  detail::CompensatedSum sum;
  for (std::size_t p = 1; p < piece_value_.size(); ++p) {
    sum.add(piece_value_[p]);
    piece_value_[p] = sum.value();
  }
  if (!std::isfinite(total())) throw Error(ErrorCode::computation_failed, "the integral along the path is not finite");
}

template <int D>
double PathIntegral<D>::density(std::size_t segment, double t) const {
  const double f = density_(segment, t);
  if (!(f >= 0.0 && f < std::numeric_limits<double>::infinity()))
    throw Error(ErrorCode::computation_failed,
                "the integrand is " + std::string(std::isnan(f) ? "NaN" : f < 0 ? "negative" : "infinite") +
                    " at arc length " + std::to_string(table_->length_at(SegmentParam{segment, t})));
  return f;
}

template <int D>
double PathIntegral<D>::integrate(std::size_t segment, double t0, double t1) const {
  const double half = 0.5 * (t1 - t0), mid = 0.5 * (t0 + t1);
  double sum = 0.0;
  for (std::size_t i = 0; i < GaussLegendre8::node.size(); ++i)
    sum += GaussLegendre8::weight[i] * density(segment, mid + half * GaussLegendre8::node[i]);
  return sum * half;
}

template <int D>
void PathIntegral<D>::add_piece(std::size_t segment, double t0, double t1, double whole, double tolerance,
                                int depth) {
  const double mid = 0.5 * (t0 + t1);
  const double left = integrate(segment, t0, mid), right = integrate(segment, mid, t1);
  // Accepted when the halves agree to the tolerance, or to rounding (a density whose values
  // dwarf the total cannot be integrated more finely than that). A density with a kink
  // (|P''| where P'' = 0) stops at the depth limit on a negligible piece; the piece budget
  // bounds the work whatever the density does.
  const double rounding = 64.0 * eps * (std::fabs(left) + std::fabs(right));
  if (depth >= 40 || piece_t_.size() >= piece_budget_ ||
      std::fabs(left + right - whole) <= std::max(tolerance * (t1 - t0), rounding)) {
    piece_segment_.push_back(segment);
    piece_t_.push_back(t0);
    piece_end_t_.push_back(t1);
    piece_value_.push_back(whole);  // the piece's own integral; made cumulative by the constructor
    return;
  }
  add_piece(segment, t0, mid, left, tolerance, depth + 1);
  add_piece(segment, mid, t1, right, tolerance, depth + 1);
}

template <int D>
double PathIntegral<D>::value_at(SegmentParam at) const {
  // The last piece that starts at or before (segment, t).
  const auto before = [&](std::size_t p) {
    return piece_segment_[p] < at.segment || (piece_segment_[p] == at.segment && piece_t_[p] <= at.t);
  };
  std::size_t lo = 0, hi = piece_t_.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (before(mid) ? lo : hi) = mid;
  }
  if (piece_segment_[lo] != at.segment) return piece_value_[lo + 1];  // past the last path segment
  return piece_value_[lo] + integrate(at.segment, piece_t_[lo], std::min(at.t, piece_end_t_[lo]));
}

template <int D>
SegmentParam PathIntegral<D>::param_at(double value) const {
  if (!(value >= 0.0 && value <= total()))
    throw Error(ErrorCode::invalid_argument,
                "integral value " + std::to_string(value) + " is outside [0, " + std::to_string(total()) + "]");
  const std::size_t pieces = piece_t_.size();
  if (value == total()) return {piece_segment_[pieces - 1], piece_end_t_[pieces - 1]};
  const std::size_t p = static_cast<std::size_t>(
      std::upper_bound(piece_value_.begin(), piece_value_.end() - 1, value) - piece_value_.begin() - 1);
  const std::size_t seg = piece_segment_[p];
  const double start = piece_t_[p], base = piece_value_[p], span = piece_value_[p + 1] - base;
  double lo = start, hi = piece_end_t_[p];
  if (!(span > 0.0)) return {seg, lo};
  double t = lo + (hi - lo) * ((value - base) / span);
  // Newton on g(t) = base + integral(start, t) - value (g' = the density >= 0), safeguarded
  // by bisection on the bracket [lo, hi].
  for (int it = 0; it < 100; ++it) {
    const double g = base + integrate(seg, start, t) - value;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = t;
    const double d = density(seg, t);
    double next = d > 0.0 ? t - g / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::fabs(next - t) <= 2.0 * eps * std::max(std::fabs(t), piece_end_t_[p] - start);
    t = next;
    if (done || hi - lo <= 2.0 * eps * std::fabs(hi)) break;
  }
  return {seg, t};
}

template <int D>
std::vector<double> equal_share_lengths(const PathIntegral<D>& integral, std::size_t count) {
  check_sample_count(count);
  const ArcLengthTable<D>& table = integral.table();
  std::vector<double> u(count);
  u[0] = 0.0;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const double value = integral.total() * (static_cast<double>(k) / static_cast<double>(count - 1));
    // Each inversion is accurate to rounding; the clamp keeps rounding from reordering neighbours.
    u[k] = std::clamp(table.length_at(integral.param_at(value)), u[k - 1], table.path_length());
  }
  u[count - 1] = table.path_length();
  return u;
}

template class PathIntegral<2>;
template class PathIntegral<3>;
template std::vector<double> equal_share_lengths<2>(const PathIntegral<2>&, std::size_t);
template std::vector<double> equal_share_lengths<3>(const PathIntegral<3>&, std::size_t);

}  // namespace splinepace
