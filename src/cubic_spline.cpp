// Fitting of CubicSpline<D> by the moment (second-derivative) formulation; see the header.
#include "splinepace/cubic_spline.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "splinepace/error.hpp"
#include "tridiagonal.hpp"

namespace splinepace {
namespace {

std::string point_name(std::size_t i) { return "points[" + std::to_string(i) + "]"; }

template <int D>
void check_finite(std::span<const Vec<D>> points) {
  static constexpr char axis[] = {'x', 'y', 'z'};
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t c = 0; c < D; ++c)
      if (!std::isfinite(points[i][c]))
        throw Error(ErrorCode::non_finite_input,
                    point_name(i) + "." + axis[c] + " is " + (std::isnan(points[i][c]) ? "NaN" : "infinite"), i);
}

/// Moments M_i (second derivatives at the knots) for the open end conditions.
/// The interior rows are the C2 conditions
///   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),  d_i = chord_i / h_i.
template <int D>
LargeVector<Vec<D>> open_moments(const LargeVector<Vec<D>>& p, const LargeVector<double>& h,
                                 const FitOptions<D>& opt) {
  const std::size_t n = p.size();
  const std::size_t m = n - 1;  // segments
  LargeVector<Vec<D>> slope(m);
  for (std::size_t i = 0; i < m; ++i) slope[i] = (p[i + 1] - p[i]) / h[i];
  LargeVector<Vec<D>> moments(n, Vec<D>{});
  if (n == 2) {
    if (opt.end == EndCondition::clamped) {
      // Hermite cubic: the two end rows alone.
      LargeVector<double> sub{h[0]}, diag{2 * h[0], 2 * h[0]}, super{h[0]};
      LargeVector<Vec<D>> rhs{(slope[0] - *opt.start_tangent) * 6.0, (*opt.end_tangent - slope[0]) * 6.0};
      detail::solve_tridiagonal<Vec<D>>(sub, diag, super, rhs);
      return rhs;
    }
    return moments;  // natural and not-a-knot: the straight line
  }
  if (opt.end == EndCondition::not_a_knot && n == 3) {
    // Parabola through three points: M_0 = M_1 = M_2, from the single interior row.
    const Vec<D> mom = (slope[1] - slope[0]) * (6.0 / (3.0 * (h[0] + h[1])));
    return {mom, mom, mom};
  }
  const bool clamped = opt.end == EndCondition::clamped;
  // Clamped solves for all n moments; natural and not-a-knot for the n-2 interior ones.
  const std::size_t first = clamped ? 0 : 1;
  const std::size_t size = clamped ? n : n - 2;
  LargeVector<double> sub(size - 1), diag(size), super(size - 1);
  LargeVector<Vec<D>> rhs(size);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const std::size_t r = i - first;
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    if (r > 0) sub[r - 1] = h[i - 1];
    if (r + 1 < size) super[r] = h[i];
    rhs[r] = (slope[i] - slope[i - 1]) * 6.0;
  }
  if (clamped) {
    // 2 h_0 M_0 + h_0 M_1 = 6 (d_0 - P'_1);  h M_{n-2} + 2 h M_{n-1} = 6 (P'_n - d_{n-2}).
    diag[0] = 2.0 * h[0];
    super[0] = h[0];
    rhs[0] = (slope[0] - *opt.start_tangent) * 6.0;
    diag[n - 1] = 2.0 * h[m - 1];
    sub[n - 2] = h[m - 1];
    rhs[n - 1] = (*opt.end_tangent - slope[m - 1]) * 6.0;
  } else if (opt.end == EndCondition::not_a_knot) {
    // Third derivative continuous at knot 1: (M_1 - M_0)/h_0 = (M_2 - M_1)/h_1, so
    // M_0 = ((h_0 + h_1) M_1 - h_0 M_2)/h_1; substituted into row 1 (multiplied by h_1):
    //   (h_0 + h_1)(h_0 + 2 h_1) M_1 + (h_1^2 - h_0^2) M_2 = h_1 rhs_1, and mirrored at the end.
    const double a = h[0], b = h[1];
    diag[0] = (a + b) * (a + 2 * b);
    super[0] = b * b - a * a;
    rhs[0] = rhs[0] * b;
    const double c = h[m - 2], e = h[m - 1];
    diag[size - 1] = (c + e) * (2 * c + e);
    sub[size - 2] = c * c - e * e;
    rhs[size - 1] = rhs[size - 1] * c;
  }
  detail::solve_tridiagonal<Vec<D>>(sub, diag, super, rhs);
  if (clamped) return rhs;
  for (std::size_t r = 0; r < size; ++r) moments[r + 1] = rhs[r];
  if (opt.end == EndCondition::not_a_knot) {
    moments[0] = (moments[1] * (h[0] + h[1]) - moments[2] * h[0]) / h[1];
    moments[n - 1] = (moments[n - 2] * (h[m - 2] + h[m - 1]) - moments[n - 3] * h[m - 1]) / h[m - 2];
  }
  return moments;
}

/// [HN] eq. (1) coefficients of segment i from the moments M_i = m0, M_{i+1} = m1:
///   a0 = P_i, a1 = (P_{i+1} - P_i)/h - h (2 M_i + M_{i+1})/6, a2 = M_i/2, a3 = (M_{i+1} - M_i)/(6h).
/// Returns 1 when the segment fails its check (then the caller finds it again for the
/// message): the coefficients must be finite and the cubic must reach P_{i+1}. At extreme
/// magnitudes (chord length beyond about 1e150 or below 1e-150) a3 ~ scale/h^3 under- or
/// overflows and it would not; such a curve, missing its own data, is refused. Normal fits
/// meet this to about 1e-15 of the scale (the largest coordinate: no sqrt).
template <int D>
unsigned set_coefficients(Segment<D>& seg, const Vec<D>& p0, const Vec<D>& p1, double h, const Vec<D>& m0,
                          const Vec<D>& m1, double scale) {
  seg.h = h;
  seg.a[0] = p0;
  const double inv_h = 1.0 / h;  // one division per segment
  seg.a[1] = (p1 - p0) * inv_h - (m0 * 2.0 + m1) * (h / 6.0);
  seg.a[2] = m0 * 0.5;
  seg.a[3] = (m1 - m0) * (inv_h / 6.0);
  const double miss = max_abs(seg.position(h) - p1);
  const double size = max_abs(seg.a[1]) + max_abs(seg.a[2]) + max_abs(seg.a[3]);
  return static_cast<unsigned>(!(miss <= 1e-9 * scale)) | static_cast<unsigned>(!(size <= DBL_MAX));
}

/// The natural spline (M_0 = M_{n-1} = 0), n >= 3: its moments from the interior rows above,
/// which are strictly diagonally dominant (2 (h_{i-1} + h_i) > h_{i-1} + h_i), so elimination
/// without pivoting is stable in either direction, then the segments' coefficients. A
/// dedicated solve because it is the default and the common case: the off-diagonals are the
/// h_i themselves, the slopes are formed on the way, and it works in the output itself: the
/// eliminated right-hand sides go to segs[i].a[2], the pivots to segs[i].a[3][0], and the back
/// substitution writes each segment as soon as both its moments are known. No other array
/// (the general path keeps six; a compact array of rows measured no faster at 2^20 points).
/// Returns the segments' check (set_coefficients).
/// Elimination runs from both ends at once toward the middle row (a twisted factorization):
/// each direction is a chain of dependent divisions, and two independent chains run in about
/// the time of one.
template <int D>
unsigned fit_natural_in_place(const LargeVector<Vec<D>>& p, const LargeVector<double>& h, std::span<Segment<D>> segs,
                              double scale) {
  const std::size_t n = p.size();
  const std::size_t last = n - 2, middle = (1 + last) / 2;  // interior knots 1..last
  // The right-hand sides, eliminated, then the moments; and the pivots.
  const auto mom = [&](std::size_t i) -> Vec<D>& { return segs[i].a[2]; };
  const auto pivot = [&](std::size_t i) -> double& { return segs[i].a[3][0]; };
  // Slopes of the chords, one division per segment: each chain carries the one it shares
  // with its next row.
  const auto slope = [&](std::size_t i) { return (p[i + 1] - p[i]) * (1.0 / h[i]); };
  Vec<D> top_slope = slope(0), bottom_slope = slope(last);
  // Row i loses its term in M_j (j = i - 1 or i + 1, already eliminated; off-diagonal h_k,
  // k = min(i, j)): its pivot d and right-hand side r change.
  const auto eliminate = [&](double& d, Vec<D>& r, std::size_t j, std::size_t k) {
    const double f = h[k] / pivot(j);
    d -= f * h[k];
    r = r - mom(j) * f;
  };
  // Row i: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = rhs_i. From the top, row i
  // loses its M_{i-1} term (i = 1 .. middle - 1); from the bottom, its M_{i+1} term
  // (i = last .. middle + 1).
  for (std::size_t top = 1, bottom = last; top < middle || bottom > middle; ++top, --bottom) {
    if (top < middle) {
      double d = 2.0 * (h[top - 1] + h[top]);
      const Vec<D> next = slope(top);
      Vec<D> r = (next - top_slope) * 6.0;
      top_slope = next;
      if (top > 1) eliminate(d, r, top - 1, top - 1);
      pivot(top) = d;
      mom(top) = r;
    }
    if (bottom > middle) {
      double d = 2.0 * (h[bottom - 1] + h[bottom]);
      const Vec<D> before = slope(bottom - 1);
      Vec<D> r = (bottom_slope - before) * 6.0;
      bottom_slope = before;
      if (bottom < last) eliminate(d, r, bottom + 1, bottom);
      pivot(bottom) = d;
      mom(bottom) = r;
    }
  }
  // The middle row loses both neighbours and is solved; then outward in both directions.
  {
    const std::size_t i = middle;  // between the two chains' slopes
    double d = 2.0 * (h[i - 1] + h[i]);
    Vec<D> r = (bottom_slope - top_slope) * 6.0;
    if (i > 1) eliminate(d, r, i - 1, i - 1);
    if (i < last) eliminate(d, r, i + 1, i);
    pivot(i) = d;
    mom(i) = r;
  }
  // Outward from the middle row: M_up from M_{up+1}, M_down from M_{down-1}; segment up and
  // segment down - 1 then have both their moments. M_0 = M_m = 0 close the two ends.
  unsigned singular = 0, failed = 0;
  const auto solved = [&](std::size_t i, const Vec<D>& neighbour_term) {
    const double d = pivot(i);
    singular |= static_cast<unsigned>(!(d > 0.0)) | static_cast<unsigned>(!(d <= DBL_MAX));
    return (mom(i) - neighbour_term) * (1.0 / d);
  };
  const auto set = [&](std::size_t i, const Vec<D>& m0, const Vec<D>& m1) {
    failed |= set_coefficients(segs[i], p[i], p[i + 1], h[i], m0, m1, scale);
  };
  const Vec<D> middle_moment = solved(middle, Vec<D>{});
  Vec<D> above = middle_moment, below = middle_moment;  // M_{up+1} and M_{down-1}
  for (std::size_t up = middle, down = middle; up > 1 || down < last;) {
    if (up > 1) {
      --up;
      const Vec<D> moment = solved(up, above * h[up]);
      set(up, moment, above);
      above = moment;
    }
    if (down < last) {
      ++down;
      const Vec<D> moment = solved(down, below * h[down - 1]);
      set(down - 1, below, moment);
      below = moment;
    }
  }
  set(0, Vec<D>{}, above);
  set(last, below, Vec<D>{});
  if (singular) throw Error(ErrorCode::computation_failed, "the spline system is singular");
  return failed;
}

/// Moments of a closed curve: p holds the m distinct points and the seam p[m] = p[0].
template <int D>
LargeVector<Vec<D>> periodic_moments(const LargeVector<Vec<D>>& p, const LargeVector<double>& h) {
  const std::size_t m = h.size();
  LargeVector<double> sub(m - 1), diag(m), super(m - 1);
  LargeVector<Vec<D>> rhs(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t prev = (i + m - 1) % m;
    const Vec<D> s_prev = (p[i] - p[prev == m - 1 ? m - 1 : prev]) / h[prev];
    const Vec<D> s_here = (p[i + 1] - p[i]) / h[i];
    diag[i] = 2.0 * (h[prev] + h[i]);
    if (i > 0) sub[i - 1] = h[prev];
    if (i + 1 < m) super[i] = h[i];
    rhs[i] = (s_here - s_prev) * 6.0;
  }
  // Row 0 reaches M_{m-1} through h_{m-1}; row m-1 reaches M_0 through h_{m-1}.
  detail::solve_cyclic_tridiagonal<Vec<D>>(sub, diag, super, h[m - 1], rhs);
  rhs.push_back(rhs[0]);
  return rhs;
}

}  // namespace

template <int D>
CubicSpline<D> fit_cubic_spline(std::span<const Vec<D>> input, const FitOptions<D>& opt) {
  const bool periodic = opt.end == EndCondition::periodic;
  const bool clamped = opt.end == EndCondition::clamped;
  if (clamped && (!opt.start_tangent || !opt.end_tangent))
    throw Error(ErrorCode::invalid_argument, "clamped ends need both a start and an end tangent");
  if (!clamped && (opt.start_tangent || opt.end_tangent))
    throw Error(ErrorCode::invalid_argument, "end tangents are only used with clamped ends");
  if (periodic && opt.extra != ExtraPoint::none)
    throw Error(ErrorCode::invalid_argument, "an additional point makes no sense on a closed (periodic) curve");
  if (clamped && !(all_finite(*opt.start_tangent) && all_finite(*opt.end_tangent)))
    throw Error(ErrorCode::non_finite_input, "end tangents must be finite");
  // One pass copies the points and finds their scale and whether all are finite; only a
  // failure looks again, for the message. Room for the point a run-out or a seam may add.
  LargeVector<Vec<D>> p;
  p.reserve(input.size() + 1);
  p.resize(input.size());
  double scale = 0.0;
  unsigned not_finite = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    p[i] = input[i];
    for (std::size_t c = 0; c < D; ++c) {
      const double a = std::fabs(input[i][c]);
      scale = std::max(scale, a);
      not_finite |= static_cast<unsigned>(!(a <= DBL_MAX));
    }
  }
  if (not_finite) check_finite(input);

  const std::size_t needed = opt.extra == ExtraPoint::last ? 3 : 2;
  if (input.size() < needed)
    throw Error(ErrorCode::too_few_points,
                "need at least " + std::to_string(needed) + " points" +
                    (opt.extra == ExtraPoint::last ? " (2 and the additional one)" : "") + ", got " +
                    std::to_string(input.size()));

  CubicSpline<D> s;
  s.options_ = opt;
  // The arc length and curvature work with products of derivatives (|P'|^2, P'.P''), which
  // leave the double range when coordinates leave about 1e-150..1e150 (fuzzing found several
  // ways): refuse such data rather than compute with overflow or subnormal noise.
  if (scale == 0.0)  // every point is the origin: that they coincide is the news, not the scale
    throw Error(ErrorCode::coincident_points,
                point_name(0) + " and " + point_name(1) + " coincide (every coordinate is 0); consecutive points must differ", 1);
  if (scale < min_coordinate_scale || scale > max_coordinate_scale)
    throw Error(ErrorCode::degenerate_geometry,
                std::string("the largest coordinate is ") + (scale < 1.0 ? "below 1e-150" : "above 1e150") +
                    " in magnitude, outside the range this library computes in; rescale the data (to coordinates near 1)");
  const double coincident = coincidence_ulps * DBL_EPSILON * scale;
  if (opt.extra == ExtraPoint::reflect) p.push_back(p.back() * 2.0 - p[p.size() - 2]);
  if (periodic) {
    if (norm(p.back() - p.front()) <= seam_tolerance * scale) p.back() = p.front();  // the seam is given
    else p.push_back(p.front());                                          // close the curve
    if (p.size() < 4)
      throw Error(ErrorCode::too_few_points,
                  "a closed (periodic) curve needs at least 3 distinct points, got " + std::to_string(p.size() - 1));
  }
  scale = std::max(scale, max_abs(p.back()));  // a reflected run-out point may reach further

  const std::size_t m = p.size() - 1;
  // Each loop below computes without branches and collects its failures in a flag, so that
  // it vectorizes; only when the flag is set does a second pass find the first failing
  // segment for the error message.
  LargeVector<double> h(m);
  unsigned failed = 0;
  unsigned tiny = 0;  // a square below the normal range (chords under ~1e-145): norm() there
  for (std::size_t i = 0; i < m; ++i) {
    const Vec<D> chord = p[i + 1] - p[i];
    const double sq = dot(chord, chord);  // no overflow: coordinates are below 1e150
    h[i] = std::sqrt(sq);
    tiny |= static_cast<unsigned>(!(sq > 1e-290));
  }
  if (tiny)
    for (std::size_t i = 0; i < m; ++i) h[i] = norm(p[i + 1] - p[i]);
  for (std::size_t i = 0; i < m; ++i)
    failed |= static_cast<unsigned>(!(h[i] > coincident)) | static_cast<unsigned>(!(h[i] <= DBL_MAX));
  // The knot intervals from the chords (checked below, before they are used).
  switch (opt.parameterization) {
    case Parameterization::chord: break;
    case Parameterization::centripetal:
      for (double& x : h) x = std::sqrt(x);
      break;
    case Parameterization::uniform: std::fill(h.begin(), h.end(), 1.0); break;
  }
  for (std::size_t i = 0; failed && i < m; ++i) {
    const double d = norm(p[i + 1] - p[i]);
    if (!(d > coincident)) {
      const std::size_t j = (periodic && i + 1 == m) ? 0 : i + 1;
      throw Error(ErrorCode::coincident_points,
                  point_name(i) + " and " + point_name(j) + " coincide" +
                      (d > 0 ? " to within rounding" : "") + "; consecutive points must differ",
                  j);
    }
    if (!std::isfinite(h[i]) || !std::isfinite(d))
      throw Error(ErrorCode::non_finite_input, "the distance from " + point_name(i) + " to " +
                                                   point_name(i + 1) + " overflows a double", i);
  }

  s.segments_.resize(m);
  if (!periodic && opt.end == EndCondition::natural && p.size() >= 3) {
    failed |= fit_natural_in_place<D>(p, h, s.segments_, scale);
  } else {
    const LargeVector<Vec<D>> mom = periodic ? periodic_moments(p, h) : open_moments(p, h, opt);
    for (std::size_t i = 0; i < m; ++i)
      failed |= set_coefficients(s.segments_[i], p[i], p[i + 1], h[i], mom[i], mom[i + 1], scale);
  }
  for (std::size_t i = 0; failed && i < m; ++i) {
    const Segment<D>& seg = s.segments_[i];
    for (const auto& c : seg.a)
      if (!all_finite(c))
        throw Error(ErrorCode::computation_failed,
                    "the spline coefficients of segment " + std::to_string(i + 1) + " overflow; rescale the data");
    if (!(max_abs(seg.position(h[i]) - p[i + 1]) <= 1e-9 * scale))
      throw Error(ErrorCode::computation_failed,
                  "segment " + std::to_string(i + 1) +
                      " cannot be represented in double at this magnitude (its cubic coefficients under- or "
                      "overflow); rescale the data (to coordinates near 1) or use --param centripetal or uniform");
  }
  s.knots_.resize(m + 1);
  s.knots_[0] = 0.0;
  for (std::size_t i = 0; i < m; ++i) s.knots_[i + 1] = s.knots_[i] + h[i];
  s.points_ = std::move(p);
  s.path_segments_ = opt.extra == ExtraPoint::none ? m : m - 1;
  s.closed_ = periodic;
  s.scale_ = scale;
  return s;
}

template <int D>
SegmentParam CubicSpline<D>::locate(double tau) const {
  if (!(tau >= 0.0 && tau <= knots_.back()))
    throw Error(ErrorCode::invalid_argument,
                "tau = " + std::to_string(tau) + " outside [0, " + std::to_string(knots_.back()) + "]");
  // The first knot strictly greater than tau closes tau's segment.
  auto it = std::upper_bound(knots_.begin(), knots_.end(), tau);
  std::size_t seg = static_cast<std::size_t>(it - knots_.begin());
  seg = seg == 0 ? 0 : seg - 1;
  if (seg >= segments_.size()) seg = segments_.size() - 1;
  return {seg, std::min(tau - knots_[seg], segments_[seg].h)};
}

template <int D>
Vec<D> CubicSpline<D>::derivative(std::size_t segment, double t, int order) const {
  const Segment<D>& seg = segments_[segment];
  switch (order) {
    case 1: return seg.first_derivative(t);
    case 2: return seg.second_derivative(t);
    case 3: return seg.third_derivative();
    default: throw Error(ErrorCode::invalid_argument, "derivative order " + std::to_string(order) + " not in 1..3");
  }
}

template <int D>
Vec<D> CubicSpline<D>::position(double tau) const {
  const SegmentParam at = locate(tau);
  return position(at.segment, at.t);
}

template <int D>
Vec<D> CubicSpline<D>::derivative(double tau, int order) const {
  const SegmentParam at = locate(tau);
  return derivative(at.segment, at.t, order);
}

template class CubicSpline<2>;
template class CubicSpline<3>;
template <int D>
CubicSpline<D> piecewise_cubic(std::vector<Segment<D>> segments, std::vector<Vec<D>> points, bool closed) {
  if (segments.empty()) throw Error(ErrorCode::too_few_points, "the path has no segments");
  if (points.size() != segments.size() + 1)
    throw Error(ErrorCode::invalid_argument, "piecewise_cubic needs one more point than segments");
  double scale = 0.0;
  for (const auto& q : points) {
    if (!all_finite(q)) throw Error(ErrorCode::non_finite_input, "a point of the path is not finite");
    scale = std::max(scale, max_abs(q));
  }
  if (scale == 0.0)
    throw Error(ErrorCode::coincident_points, "every point of the path is the origin: they coincide", 0);
  if (scale < min_coordinate_scale || scale > max_coordinate_scale)
    throw Error(ErrorCode::degenerate_geometry,
                "the largest coordinate is outside 1e-150..1e150 in magnitude; rescale the data");
  CubicSpline<D> s;
  s.knots_.resize(segments.size() + 1);
  s.knots_[0] = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment<D>& seg = segments[i];
    for (const auto& c : seg.a)
      if (!all_finite(c)) throw Error(ErrorCode::computation_failed, "segment " + std::to_string(i + 1) + " is not finite");
    if (!(seg.h > 0.0 && std::isfinite(seg.h)))
      throw Error(ErrorCode::invalid_argument, "segment " + std::to_string(i + 1) + " has no parameter length");
    if (!(norm(points[i + 1] - points[i]) > 0.0) && !(norm(seg.a[1]) + norm(seg.a[2]) + norm(seg.a[3]) > 0.0))
      throw Error(ErrorCode::coincident_points, "segment " + std::to_string(i + 1) + " has zero length", i);
    if (!(norm(seg.position(0.0) - points[i]) <= 1e-9 * scale && norm(seg.position(seg.h) - points[i + 1]) <= 1e-9 * scale))
      throw Error(ErrorCode::computation_failed,
                  "segment " + std::to_string(i + 1) + " does not run from its start point to its end point");
    s.knots_[i + 1] = s.knots_[i] + seg.h;
  }
  s.segments_.assign(segments.begin(), segments.end());
  s.points_.assign(points.begin(), points.end());
  s.path_segments_ = s.segments_.size();
  s.closed_ = closed;
  s.scale_ = scale;
  return s;
}

template <int D>
CubicSpline<D> with_run_out(CubicSpline<D> path, ExtraPoint extra) {
  if (extra == ExtraPoint::none) return path;
  if (path.closed_) throw Error(ErrorCode::invalid_argument, "a closed path takes no additional point");
  if (path.path_segments_ != path.segments_.size())
    throw Error(ErrorCode::invalid_argument, "the path already has an additional point");
  if (extra == ExtraPoint::last) {
    if (path.segments_.size() < 2)
      throw Error(ErrorCode::too_few_points, "the additional point (the last one) needs at least 3 points on the path");
    path.path_segments_ = path.segments_.size() - 1;
    path.options_.extra = extra;
    return path;
  }
  const Segment<D>& last = path.segments_.back();
  const Vec<D> tangent = last.first_derivative(last.h);
  if (!(norm(tangent) > 0.0))
    throw Error(ErrorCode::degenerate_geometry, "the path has no direction at its end (a zero end tangent): no run-out");
  Segment<D> run{};
  run.a[0] = path.points_.back();
  run.a[1] = tangent;
  run.h = last.h;
  path.segments_.push_back(run);
  path.points_.push_back(run.position(run.h));
  path.knots_.push_back(path.knots_.back() + run.h);
  path.options_.extra = extra;
  return path;
}

template CubicSpline<2> with_run_out<2>(CubicSpline<2>, ExtraPoint);
template CubicSpline<3> with_run_out<3>(CubicSpline<3>, ExtraPoint);
template CubicSpline<2> piecewise_cubic<2>(std::vector<Segment<2>>, std::vector<Vec2>, bool);
template CubicSpline<3> piecewise_cubic<3>(std::vector<Segment<3>>, std::vector<Vec3>, bool);
template CubicSpline<2> fit_cubic_spline<2>(std::span<const Vec<2>>, const FitOptions<2>&);
template CubicSpline<3> fit_cubic_spline<3>(std::span<const Vec<3>>, const FitOptions<3>&);

}  // namespace splinepace
