#include "splinepace/time_optimal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "splinepace/error.hpp"
#include "splinepace/large_allocator.hpp"

namespace splinepace {

const char* limit_name(LimitKind kind) {
  switch (kind) {
    case LimitKind::v_max: return "v-max";
    case LimitKind::a_max: return "a-max";
    case LimitKind::a_normal: return "a-normal";
    case LimitKind::axis_v: return "axis-v-max";
    case LimitKind::axis_a: return "axis-a-max";
    case LimitKind::stop: return "stop";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The per-interval arrays, rebuilt each round of refinement (hundreds of MB at the cap of
/// intervals): huge-page backed and reused (large_allocator.hpp), since fresh 4 KiB pages cost
/// more than the work (measured: page faults and copies took 70 % of a 10^4-segment profile).
template <class T>
using Big = LargeVector<T>;

[[noreturn]] void bad(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }
[[noreturn]] void infeasible(const std::string& what) { throw Error(ErrorCode::computation_failed, what); }

/// A closed interval of reals, for bounds of the geometry over a piece of a segment. Without
/// directed rounding each operation may be off by an ulp: the results are padded (pad()).
struct Iv {
  double lo, hi;
};
Iv point(double v) { return {v, v}; }
Iv operator+(Iv a, Iv b) { return {a.lo + b.lo, a.hi + b.hi}; }
Iv operator-(Iv a, Iv b) { return {a.lo - b.hi, a.hi - b.lo}; }
Iv operator*(Iv a, Iv b) {
  const double p[] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}
Iv operator*(double k, Iv a) { return k >= 0 ? Iv{k * a.lo, k * a.hi} : Iv{k * a.hi, k * a.lo}; }
Iv sq(Iv a) {
  if (a.lo >= 0) return {a.lo * a.lo, a.hi * a.hi};
  if (a.hi <= 0) return {a.hi * a.hi, a.lo * a.lo};
  return {0.0, std::max(a.lo * a.lo, a.hi * a.hi)};
}
Iv magnitude(Iv a) {  // |a|
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return {-a.hi, -a.lo};
  return {0.0, std::max(-a.lo, a.hi)};
}
Iv root(Iv a) { return {std::sqrt(std::max(0.0, a.lo)), std::sqrt(std::max(0.0, a.hi))}; }
/// a / b for b > 0 (b.lo may be 0: the upper end is then infinite).
Iv over(Iv a, Iv b) {
  const Iv inv{1.0 / b.hi, b.lo > 0 ? 1.0 / b.lo : kInf};
  if (inv.hi == kInf) {
    if (a.lo >= 0) return {a.lo * inv.lo, a.hi > 0 ? kInf : 0.0};
    return {-kInf, kInf};
  }
  return a * inv;
}
/// Outward by 1e-12 relative (and 1e-300 absolute): more than the rounding of the few dozen
/// operations that make a bound.
Iv pad(Iv a) {
  const auto down = [](double v) { return v - std::fabs(v) * 1e-12 - 1e-300; };
  const auto up = [](double v) { return v + std::fabs(v) * 1e-12 + 1e-300; };
  return {down(a.lo), up(a.hi)};
}

/// Bounds of the geometry over the parameters [t0, t1] of a segment: kappa, and per axis |T_i|
/// and |c_i| (c = d^2 p / ds^2, the curvature vector), each from below and from above.
template <int D>
struct Geometry {
  Iv kappa;
  std::array<Iv, D> tangent, curvature;                // |T_i|, |c_i|
  std::array<Iv, D> signed_tangent, signed_curvature;  // T_i, c_i
};

/// p' and p'' of a cubic over [t0, t1], per coordinate, and its constant p''': centred forms in
/// delta = t - tm, |delta| <= r (exact Taylor expansions of the cubic):
/// p'(t) = p'(tm) + p''(tm) delta + p'''/2 delta^2, p''(t) = p''(tm) + p''' delta.
template <int D>
struct Derivatives {
  std::array<Iv, D> p1, p2;
  Vec<D> p3;
};

template <int D>
Derivatives<D> centred_derivatives(const Segment<D>& seg, double t0, double t1) {
  const double tm = 0.5 * (t0 + t1), r = 0.5 * (t1 - t0);
  const Vec<D> d1 = seg.first_derivative(tm), d2 = seg.second_derivative(tm);
  const Iv delta{-r, r}, delta2{0.0, r * r};
  Derivatives<D> out;
  out.p3 = seg.third_derivative();
  for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) {
    out.p1[c] = point(d1[c]) + d2[c] * delta + (0.5 * out.p3[c]) * delta2;
    out.p2[c] = point(d2[c]) + out.p3[c] * delta;
  }
  return out;
}

template <int D>
Geometry<D> bound_geometry(const Segment<D>& seg, double t0, double t1) {
  const Derivatives<D> dv = centred_derivatives(seg, t0, t1);
  const std::array<Iv, D>& p1 = dv.p1;
  const std::array<Iv, D>& p2 = dv.p2;
  Iv speed2{0.0, 0.0}, dot{0.0, 0.0};
  for (int i = 0; i < D; ++i) {
    const auto c = static_cast<std::size_t>(i);
    speed2 = speed2 + sq(p1[c]);
    dot = dot + p1[c] * p2[c];
  }
  const Iv speed = root(speed2);
  Iv cross2{0.0, 0.0};
  if constexpr (D == 2) {
    cross2 = sq(p1[0] * p2[1] - p1[1] * p2[0]);
  } else {
    cross2 = sq(p1[1] * p2[2] - p1[2] * p2[1]) + sq(p1[2] * p2[0] - p1[0] * p2[2]) + sq(p1[0] * p2[1] - p1[1] * p2[0]);
  }
  Geometry<D> g;
  const Iv speed3 = speed2 * speed, speed4 = speed2 * speed2;
  g.kappa = pad(magnitude(over(root(cross2), speed3)));
  for (int i = 0; i < D; ++i) {
    const auto c = static_cast<std::size_t>(i);
    g.signed_tangent[c] = pad(over(p1[c], speed));
    // c = (p'' |p'|^2 - (p' . p'') p') / |p'|^4
    g.signed_curvature[c] = pad(over(p2[c] * speed2 - dot * p1[c], speed4));
    g.tangent[c] = magnitude(g.signed_tangent[c]);
    g.curvature[c] = magnitude(g.signed_curvature[c]);
  }
  return g;
}

/// A function with its first two derivatives in t, each bounded over an interval of t: for
/// bounds of the second derivative in s of the limit curve (second-order automatic
/// differentiation over intervals).
struct Jet {
  Iv v, d1, d2;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * (a.d1 * b.d1) + a.v * b.d2}; }
Jet operator*(double k, Jet a) { return {k * a.v, k * a.d1, k * a.d2}; }
bool nonzero(Iv a) { return a.lo > 0 || a.hi < 0; }
Iv divide(Iv a, Iv b) { return a * Iv{std::min(1.0 / b.lo, 1.0 / b.hi), std::max(1.0 / b.lo, 1.0 / b.hi)}; }
std::optional<Jet> divide(Jet f, Jet g) {
  if (!nonzero(g.v)) return std::nullopt;
  Jet h;
  h.v = divide(f.v, g.v);
  h.d1 = divide(f.d1 - h.v * g.d1, g.v);
  h.d2 = divide(f.d2 - 2.0 * (h.d1 * g.d1) - h.v * g.d2, g.v);
  return h;
}
std::optional<Jet> root(Jet f) {
  if (!(f.v.lo > 0)) return std::nullopt;
  Jet r;
  r.v = root(f.v);
  const Iv twice = 2.0 * r.v;
  r.d1 = divide(f.d1, twice);
  r.d2 = divide(f.d2 - 2.0 * (r.d1 * r.d1), twice);
  return r;
}

/// x <= value + slope (s - s0) over the interval [s0, s1].
struct CapLine {
  double value, slope;
  LimitKind kind;
  int axis;
};
constexpr std::size_t kMaxLines = 8;  // v-max, a-normal, axis-v and axis-a per axis

/// What one interval allows in one of the two problems: x = v^2 under the lines, |dx/ds| <= slope.
struct Allowed {
  std::array<CapLine, kMaxLines> lines;
  std::size_t count = 0;
  /// (conservative) A constant under the limit curve on the whole interval: per term the better
  /// of its chord's lower end and its bound from the geometry's range, the least over the terms.
  double level = kInf;
  /// The slopes of x allowed on the interval while x stays in [xl, xh]: rising (twice the
  /// largest acceleration) and falling (twice the largest deceleration), from a-max and, per
  /// axis, -A_i <= a_t T_i + x c_i <= A_i with T_i, c_i in their signed ranges: the conservative
  /// problem keeps it for every T_i, c_i and x of the ranges, the relaxed one for some.
  std::optional<double> a_max;
  std::array<double, 3> axis_a{};
  std::array<Iv, 3> axis_t{}, axis_c{};
  std::size_t axes = 0;
  bool conservative = true;

  struct Slopes {
    double rise, fall;
    LimitKind rise_by = LimitKind::a_max, fall_by = LimitKind::a_max;
    int rise_axis = -1, fall_axis = -1;
  };
  Slopes slopes(double xl, double xh) const {
    Slopes out{a_max ? 2.0 * *a_max : kInf, a_max ? 2.0 * *a_max : kInf};
    const auto lower = [](double& bound, LimitKind& by, int& axis, double v, int i) {
      if (v < bound) bound = std::max(0.0, v), by = LimitKind::axis_a, axis = i;
    };
    for (std::size_t i = 0; i < axes; ++i) {
      const Iv t = axis_t[i], c = axis_c[i];
      const double xc[] = {xl * c.lo, xl * c.hi, xh * c.lo, xh * c.hi};
      const double most = *std::max_element(xc, xc + 4), least = *std::min_element(xc, xc + 4);
      const double A = axis_a[i];
      const int ax = static_cast<int>(i);
      if (conservative) {
        // rising y: y/2 T + x c <= A for T up to t.hi, >= -A for T down to t.lo
        if (t.hi > 0) lower(out.rise, out.rise_by, out.rise_axis, 2.0 * (A - most) / t.hi, ax);
        if (t.lo < 0) lower(out.rise, out.rise_by, out.rise_axis, 2.0 * (A + least) / -t.lo, ax);
        // falling w (y = -w): -w/2 T + x c <= A for T down to t.lo, >= -A for T up to t.hi
        if (t.lo < 0) lower(out.fall, out.fall_by, out.fall_axis, 2.0 * (A - most) / -t.lo, ax);
        if (t.hi > 0) lower(out.fall, out.fall_by, out.fall_axis, 2.0 * (A + least) / t.hi, ax);
      } else {
        // implied for some T, c, x of the ranges: only sign-definite T constrains
        if (t.lo > 0) lower(out.rise, out.rise_by, out.rise_axis, 2.0 * (A - least) / t.lo, ax);
        if (t.hi < 0) lower(out.rise, out.rise_by, out.rise_axis, 2.0 * (A + most) / -t.hi, ax);
        if (t.hi < 0) lower(out.fall, out.fall_by, out.fall_axis, 2.0 * (A - least) / -t.hi, ax);
        if (t.lo > 0) lower(out.fall, out.fall_by, out.fall_axis, 2.0 * (A + most) / t.lo, ax);
      }
    }
    return out;
  }
  double cap(double ds) const {
    double c = kInf;
    for (std::size_t k = 0; k < count; ++k) c = std::min(c, lines[k].value + lines[k].slope * ds);
    return c;
  }
  /// The line lowest at ds (the limit that holds there).
  const CapLine& holding(double ds) const {
    std::size_t best = 0;
    for (std::size_t k = 1; k < count; ++k)
      if (lines[k].value + lines[k].slope * ds < lines[best].value + lines[best].slope * ds) best = k;
    return lines[best];
  }
  /// The largest x the lines allow on [0, h].
  double top(double h) const {
    double t = kInf;
    for (std::size_t k = 0; k < count; ++k) t = std::min(t, std::max(lines[k].value, lines[k].value + lines[k].slope * h));
    return t;
  }
  /// The lowest x the lines allow on [0, h].
  double bottom(double h) const {
    double b = kInf;
    for (std::size_t k = 0; k < count; ++k) b = std::min(b, std::min(lines[k].value, lines[k].value + lines[k].slope * h));
    return b;
  }
  /// Each line within the slopes: its envelope on [0, h] (a motion under the line whose slope
  /// keeps them stays under it), pivoted at the line's lower end.
  void clip(double h, const Slopes& sl) {
    for (std::size_t k = 0; k < count; ++k) {
      CapLine& l = lines[k];
      if (l.slope > sl.rise) l.slope = sl.rise;
      else if (l.slope < -sl.fall) l.value += (l.slope + sl.fall) * h, l.slope = -sl.fall;
    }
  }
};

/// The normal-acceleration limit in force: a_normal, else a_max, else none (infinite).
double normal_limit(const MachineLimits& m) { return m.a_normal ? *m.a_normal : (m.a_max ? *m.a_max : kInf); }

/// The limit curve's velocity-type terms at one point of a segment (exact geometry): v-max^2,
/// a-normal / kappa, axis-v_i^2 / T_i^2, axis-a_i / |c_i| (infinite where a term does not bind).
template <int D>
std::array<double, kMaxLines> terms_at(const Segment<D>& seg, double t, const MachineLimits& m, double an) {
  const Geometry<D> g = bound_geometry(seg, t, t);
  std::array<double, kMaxLines> out;
  out.fill(kInf);
  out[0] = m.v_max * m.v_max;
  const double kappa = 0.5 * (g.kappa.lo + g.kappa.hi);
  if (an < kInf && kappa > 0) out[1] = an / kappa;
  for (std::size_t i = 0; i < m.axis_v_max.size(); ++i) {
    const double tt = 0.5 * (g.tangent[i].lo + g.tangent[i].hi);
    if (tt > 0) out[2 + i] = (m.axis_v_max[i] / tt) * (m.axis_v_max[i] / tt);
  }
  for (std::size_t i = 0; i < m.axis_a_max.size(); ++i) {
    const double c = 0.5 * (g.curvature[i].lo + g.curvature[i].hi);
    if (c > 0) out[2 + D + i] = m.axis_a_max[i] / c;
  }
  return out;
}

/// Bounds over [t0, t1] of d^2/ds^2 of the terms a-normal / kappa and axis-v_i^2 / T_i^2 (the
/// others: nullopt, where a bound cannot be had: a term without its limit, an inflection, a
/// tangent component through 0).
template <int D>
std::array<std::optional<Iv>, kMaxLines> second_derivatives(const Segment<D>& seg, double t0, double t1,
                                                            const MachineLimits& m, double an) {
  const Derivatives<D> dv = centred_derivatives(seg, t0, t1);
  std::array<Jet, D> p1, p2;
  for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) {
    p1[c] = {dv.p1[c], dv.p2[c], point(dv.p3[c])};
    p2[c] = {dv.p2[c], point(dv.p3[c]), point(0.0)};
  }
  Jet speed2{point(0.0), point(0.0), point(0.0)};
  for (const Jet& c : p1) speed2 = speed2 + c * c;
  std::array<std::optional<Iv>, kMaxLines> out{};
  const std::optional<Jet> speed = root(speed2);
  if (!speed) return out;
  // d^2 f / ds^2 = (f_tt sigma - f_t sigma_t) / sigma^3, sigma = |p'|.
  const auto in_s = [&](const Jet& f) {
    const Iv s3 = speed->v * speed->v * speed->v;
    return divide(f.d2 * speed->v - f.d1 * speed->d1, s3);
  };
  out[0] = point(0.0);  // v-max^2
  if (an < kInf) {
    std::optional<Jet> cross;
    if constexpr (D == 2) {
      const Jet c = p1[0] * p2[1] - p1[1] * p2[0];
      if (c.v.lo > 0) cross = c;
      else if (c.v.hi < 0) cross = -1.0 * c;
    } else {
      const Jet cx = p1[1] * p2[2] - p1[2] * p2[1], cy = p1[2] * p2[0] - p1[0] * p2[2], cz = p1[0] * p2[1] - p1[1] * p2[0];
      cross = root(cx * cx + cy * cy + cz * cz);
    }
    if (cross)
      if (const auto f = divide(an * (speed2 * *speed), *cross)) out[1] = in_s(*f);
  }
  for (std::size_t i = 0; i < m.axis_v_max.size(); ++i)
    if (nonzero(p1[i].v))
      if (const auto f = divide((m.axis_v_max[i] * m.axis_v_max[i]) * speed2, p1[i] * p1[i])) out[2 + i] = in_s(*f);
  return out;
}

/// The two problems' allowances on one interval [t0, t1] ([s0, s1] in arc length): for each
/// term, the chord of its values at the ends, moved by h^2/8 times its second derivative's bound
/// (down, for the conservative problem: under the term on the whole interval; up for the relaxed
/// one), or, without such a bound, the constant bound from the geometry's range; each line then
/// within the slope bound (its g-Lipschitz envelope on the interval, pivoted at its lower end).
template <int D>
std::pair<Allowed, Allowed> allowances(const Segment<D>& seg, double t0, double t1, double s0, double s1,
                                       const MachineLimits& m) {
  const double an = normal_limit(m);
  const Geometry<D> g = bound_geometry(seg, t0, t1);
  const auto at0 = terms_at(seg, t0, m, an), at1 = terms_at(seg, t1, m, an);
  const auto bend = second_derivatives(seg, t0, t1, m, an);
  const double h = s1 - s0, quarter = 0.125 * h * h;
  std::pair<Allowed, Allowed> out;
  for (const bool conservative : {true, false}) {
    Allowed& a = conservative ? out.first : out.second;
    // Constant bounds from the geometry's range, as the fallback of each term.
    std::array<double, kMaxLines> flat;
    flat.fill(kInf);
    flat[0] = m.v_max * m.v_max;
    const double kappa = conservative ? g.kappa.hi : g.kappa.lo;
    if (an < kInf && kappa > 0) flat[1] = an / kappa;  // 0 for an unbounded curvature: a stop
    for (std::size_t i = 0; i < m.axis_v_max.size(); ++i) {
      const double t = conservative ? g.tangent[i].hi : g.tangent[i].lo;
      if (t > 0) flat[2 + i] = (m.axis_v_max[i] / t) * (m.axis_v_max[i] / t);
    }
    for (std::size_t i = 0; i < m.axis_a_max.size(); ++i) {
      const double c = conservative ? g.curvature[i].hi : g.curvature[i].lo;
      if (c > 0) flat[2 + D + i] = m.axis_a_max[i] / c;
    }
    double top = kInf;  // the largest x the interval allows: for the axis-a slope bounds
    for (std::size_t k = 0; k < kMaxLines; ++k) {
      const LimitKind kind = k == 0 ? LimitKind::v_max : k == 1 ? LimitKind::a_normal
                             : k < 2 + D              ? LimitKind::axis_v
                                                      : LimitKind::axis_a;
      const int axis = k < 2 ? -1 : static_cast<int>(k < 2 + D ? k - 2 : k - 2 - D);
      CapLine line{flat[k], 0.0, kind, axis};
      if (bend[k] && std::isfinite(at0[k]) && std::isfinite(at1[k]) && std::isfinite(bend[k]->lo) &&
          std::isfinite(bend[k]->hi) && h > 0) {
        const double shift = conservative ? -quarter * std::max(0.0, bend[k]->hi) : quarter * std::max(0.0, -bend[k]->lo);
        const CapLine chord{at0[k] + shift, (at1[k] - at0[k]) / h, kind, axis};
        // Both are valid bounds: the chord where it is the tighter at both ends (near an
        // inflection the curvature term's chord may fall below 0 at one end).
        const double c0 = chord.value, c1 = chord.value + chord.slope * h;
        const double mean = 0.5 * (c0 + c1);
        if (conservative ? std::min(c0, c1) >= 0.0 && mean >= line.value : !(line.value < kInf) || mean <= line.value)
          line = chord;
      }
      if (!(line.value < kInf)) continue;
      a.lines[a.count++] = line;
      a.level = std::min(a.level, std::max(flat[k], std::min(line.value, line.value + line.slope * h)));
      top = std::min(top, std::max(line.value, line.value + line.slope * h));
    }
    // |a_t T_i + v^2 c_i| <= A_i: conservative |a_t| T_hi + x c_hi <= A_i; relaxed
    // |a_t| T_lo <= A_i + x c_hi. The conservative slope is set by the solver for the x the
    // motion can reach on the interval; the relaxed one for any x under the caps.
    a.a_max = m.a_max;
    a.conservative = conservative;
    a.axes = m.axis_a_max.size();
    for (std::size_t i = 0; i < a.axes; ++i) {
      a.axis_a[i] = m.axis_a_max[i];
      a.axis_t[i] = g.signed_tangent[i];
      a.axis_c[i] = g.signed_curvature[i];
    }
    (void)top;
  }
  return out;
}

/// The time of a piece of length ds with x linear from xa to xb (constant acceleration).
double piece_time(double ds, double xa, double xb) {
  if (ds <= 0) return 0.0;
  const double sum = std::sqrt(xa) + std::sqrt(xb);
  return sum > 0 ? 2.0 * ds / sum : kInf;
}

struct Interval {
  std::size_t segment;
  double t0, t1, s0, s1;  // parameters and arc lengths on the path (one lap)
  Allowed conservative, relaxed;
};

/// The exact optimum of a problem with constant caps and slopes per interval: the minimum of the
/// forward and the backward curves. `knot_cap[j]` caps x at the start of interval j (and
/// knot_cap[n] at the end): the corners, the start and end speeds. Returns the pieces (times
/// from 0) and, per interval, the time spent in it.
struct Solution {
  Big<ProfilePiece> pieces;
  Big<double> interval_time, interval_low;  // time in, and lowest x on, each interval
  double total = 0.0;
  bool feasible = true;
};

/// `floor[j]`: a lower bound of the optimal motion on interval j (the conservative solution's
/// lowest x there), for the relaxed problem's axis ranges; empty for the conservative problem.
Solution solve(const Big<double>& s, const Big<Interval>& intervals, bool conservative, const Big<double>& knot_cap,
               const Big<double>& floor, bool keep_pieces) {
  const std::size_t n = s.size() - 1, per_lap = intervals.size();
  // Each interval's allowance with its caps clipped to the slopes for their own range, made
  // where it is needed (each pass over the intervals) rather than kept: an array of them is
  // hundreds of MB of fresh memory per solve at the cap of intervals, slower than the clipping.
  const auto allowed = [&](std::size_t j) {
    const double h = s[j + 1] - s[j];
    Allowed al = conservative ? intervals[j % per_lap].conservative : intervals[j % per_lap].relaxed;
    const double top = al.top(h), low = conservative ? std::max(0.0, al.bottom(h)) : (floor.empty() ? 0.0 : floor[j]);
    al.clip(h, al.slopes(low, top));
    return al;
  };
  // Each curve takes the slope allowed for the x it can reach on the interval: from where it
  // enters (`enter`) up to that plus the largest slope there times the length, so the ranges of
  // the axis limits hold (the curve never leaves them).
  const auto curve_slopes = [&](const Allowed& al, std::size_t j, double enter, bool rising) {
    const double h = s[j + 1] - s[j];
    const double top = al.top(h), low = conservative ? std::min(enter, top) : (floor.empty() ? 0.0 : floor[j]);
    const Allowed::Slopes widest = al.slopes(low, conservative ? low : top);
    const double reach = std::min(top, enter + (rising ? widest.rise : widest.fall) * h);
    return al.slopes(low, reach);
  };
  Big<double> forward(n + 1), backward(n + 1);
  Big<Allowed::Slopes> rise(n), fall(n);
  forward[0] = knot_cap[0];
  for (std::size_t j = 0; j < n; ++j) {
    const double h = s[j + 1] - s[j];
    const Allowed al = allowed(j);
    rise[j] = curve_slopes(al, j, forward[j], true);
    forward[j + 1] = std::min({forward[j] + rise[j].rise * h, al.cap(h), knot_cap[j + 1]});
  }
  backward[n] = knot_cap[n];
  for (std::size_t j = n; j-- > 0;) {
    const double h = s[j + 1] - s[j];
    const Allowed al = allowed(j);
    fall[j] = curve_slopes(al, j, backward[j + 1], false);
    backward[j] = std::min({backward[j + 1] + fall[j].fall * h, al.cap(0.0), knot_cap[j]});
  }
  Solution out;
  out.interval_time.resize(n);
  out.interval_low.assign(n, kInf);
  double t = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double a = s[j], h = s[j + 1] - s[j], g = std::max(rise[j].rise, fall[j].fall);
    const Allowed al = allowed(j);
    // The lines over ds in [0, h]: the caps, the rise from the forward value, the fall to the
    // backward one; x is their minimum, linear between their crossings.
    std::array<CapLine, kMaxLines + 2> lines;
    std::size_t count = al.count;
    std::copy(al.lines.begin(), al.lines.begin() + static_cast<std::ptrdiff_t>(al.count), lines.begin());
    const bool bounded = std::isfinite(g);
    if (bounded) {
      lines[count++] = {forward[j], rise[j].rise, rise[j].rise_by, rise[j].rise_axis};
      lines[count++] = {backward[j + 1] + fall[j].fall * h, -fall[j].fall, fall[j].fall_by, fall[j].fall_axis};
    } else {  // no slope limit (a relaxed problem without one): only the ends are held
      lines[count++] = {std::min(forward[j], backward[j + 1]), 0.0, LimitKind::a_max, -1};
    }
    const auto x_at = [&](double ds) {
      double x = kInf;
      for (std::size_t k = 0; k < count; ++k) x = std::min(x, lines[k].value + lines[k].slope * ds);
      return std::max(0.0, x);
    };
    std::array<double, 2 + (kMaxLines + 2) * (kMaxLines + 1) / 2> cuts;
    std::size_t m = 0;
    cuts[m++] = 0.0;
    cuts[m++] = h;
    for (std::size_t p = 0; p < count; ++p)
      for (std::size_t q = p + 1; q < count; ++q)
        if (lines[p].slope != lines[q].slope) {
          const double c = (lines[q].value - lines[p].value) / (lines[p].slope - lines[q].slope);
          if (c > 0.0 && c < h) cuts[m++] = c;
        }
    std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(m));
    double time_in = 0.0;
    for (std::size_t q = 0; q + 1 < m; ++q) {
      const double d0 = cuts[q], d1 = cuts[q + 1];
      if (!(d1 > d0)) continue;
      // At the interval's ends x is also under the knot's cap: the line from the backward value
      // may miss it by a rounding (5e-17 for a stop, which sqrt makes a speed of 7e-9).
      const double x0 = d0 == 0.0 ? std::min(x_at(d0), knot_cap[j]) : x_at(d0);
      const double x1 = d1 == h ? std::min(x_at(d1), knot_cap[j + 1]) : x_at(d1);
      const double dt = piece_time(d1 - d0, x0, x1);
      out.interval_low[j] = std::min({out.interval_low[j], x0, x1});
      if (keep_pieces) {
        // The line that holds the piece (lowest at its middle) gives its slope, exactly.
        const double mid = 0.5 * (d0 + d1);
        std::size_t best = 0;
        for (std::size_t k = 1; k < count; ++k)
          if (lines[k].value + lines[k].slope * mid < lines[best].value + lines[best].slope * mid) best = k;
        const bool stopped = x0 == 0.0 && x1 == 0.0;
        out.pieces.push_back({a + d0, a + d1, x0, x1, t + time_in, stopped ? 0.0 : lines[best].slope,
                              stopped ? LimitKind::stop : lines[best].kind, lines[best].axis});
      }
      time_in += dt;
    }
    out.interval_time[j] = time_in;
    t += time_in;
  }
  out.total = t;
  out.feasible = std::isfinite(t);
  return out;
}

/// Where a piece of constant acceleration is `dt` after its start, and at what speed: the
/// distance is the mean speed times the time (held at its end, at rest if it brakes to 0).
struct Along {
  double s, v, a;
};
Along along(const ProfilePiece& p, double dt) {
  const double va = std::sqrt(p.x0), a = 0.5 * p.slope, v = std::max(0.0, va + a * dt);
  return {std::min(p.s1, p.s0 + 0.5 * (va + v) * dt), v, a};
}

/// The plan of a jerk-limited motion at time u: the integral of s from time 0, s, v, a (held at
/// the start speed before 0, at the end speed after the plan's end).
struct PlanState {
  long double area;
  double s, v, a;
};
PlanState plan_at(const detail::JerkMotion& j, double u) {
  if (u <= 0.0) return {0.5L * j.v_start * u * u, j.v_start * u, j.v_start, 0.0};
  const auto it = std::upper_bound(j.plan.begin(), j.plan.end(), u, [](double v, const detail::TimedPiece& p) { return v < p.t0; });
  const detail::TimedPiece& p = *(it - 1);
  const double d = u - p.t0;
  const long double ld = d;
  return {p.area + p.s0 * ld + 0.5L * p.v0 * ld * ld + p.a * ld * ld * ld / 6.0L, p.s0 + d * (p.v0 + 0.5 * p.a * d),
          p.v0 + p.a * d, p.a};
}

/// The largest |a(u) - a(u - tau)| of the plan (a piecewise constant, 0 outside): at the middle
/// of each stretch between the times where either term changes.
double largest_change(const detail::JerkMotion& j, double tau) {
  std::vector<double> times;
  times.reserve(2 * j.plan.size() + 2);
  for (const detail::TimedPiece& p : j.plan) times.push_back(p.t0), times.push_back(p.t0 + tau);
  std::sort(times.begin(), times.end());
  double most = 0.0;
  for (std::size_t k = 0; k + 1 < times.size(); ++k)
    if (times[k + 1] > times[k]) {
      const double mid = 0.5 * (times[k] + times[k + 1]);
      most = std::max(most, std::fabs(plan_at(j, mid).a - plan_at(j, mid - tau).a));
    }
  return most;
}

/// For each j, the least value[k] over k in [lo[j], hi[j]] (both non-decreasing in j, with
/// lo[j] <= j <= hi[j]): a sliding window's minima.
Big<double> window_minima(const Big<double>& value, const Big<std::size_t>& lo, const Big<std::size_t>& hi) {
  Big<double> out(value.size());
  std::deque<std::size_t> q;
  std::size_t next = 0;
  for (std::size_t j = 0; j < value.size(); ++j) {
    for (; next <= hi[j]; ++next) {
      while (!q.empty() && value[q.back()] >= value[next]) q.pop_back();
      q.push_back(next);
    }
    while (q.front() < lo[j]) q.pop_front();
    out[j] = value[q.front()];
  }
  return out;
}

/// The jerk-limited motion (time_optimal.hpp): the plan under the bounds tightened over the
/// longest window, on the J-free profile's final intervals `s` (laps laid out), and its window.
detail::JerkMotion jerk_limited(const Big<double>& s, const Big<Interval>& intervals, const Big<double>& knot_cons,
                                const Big<ProfilePiece>& above, const MachineLimits& m, double travelled) {
  const double J = *m.j_max;
  // The largest |a_t| the limits allow: a-max, and |a_t| <= |a| <= |(A_1, .., A_D)| from the
  // axes (the acceleration is a_t T + v^2 c, c normal to T). The window is at most twice that
  // over J, and the states it mixes at most V times that apart.
  double reach = m.a_max ? *m.a_max : kInf;
  if (!m.axis_a_max.empty()) {
    double q = 0.0;
    for (const double A : m.axis_a_max) q += A * A;
    reach = std::min(reach, std::sqrt(q));
  }
  const double tau_most = 2.0 * reach / J;
  const std::size_t n = intervals.size(), count = s.size() - 1;
  // Per interval: the lowest x its caps allow, and the accelerations allowed for every x up to
  // that (with axis-a limits a little under it, so that the range does not close at the cap).
  const double keep = m.axis_a_max.empty() ? 1.0 : 0.95;
  Big<double> bottom(count), rise(count), fall(count);
  for (std::size_t j = 0; j < count; ++j) {
    const Allowed& al = intervals[j % n].conservative;
    bottom[j] = std::max(0.0, al.level);
    const Allowed::Slopes band = al.slopes(0.0, keep * bottom[j]);
    rise[j] = band.rise;
    fall[j] = band.fall;
  }
  // Each interval's window: the intervals the averaged motion can be on while the plan is on
  // this one, i.e. within the distance the plan travels in tau_most before and after. Taken
  // from a profile that covers at least the plan's distances: first the relaxed problem's
  // profile `above` (the plan is a feasible motion of the path, so it is under the optimum,
  // which is under `above`, whose problem admits every feasible motion: so it covers less
  // distance in any time from any place); then, while it holds, the plan's own (a plan whose
  // own distances stay within the windows it was made with is valid as it is).
  struct Reach {
    Big<double> from, to;  // per interval: the arc lengths reached tau_most before its start and after its end
  };
  const auto reach_of = [&](const Big<ProfilePiece>& prof) {
    const auto time_at = [&](std::size_t& k, double at) {  // the profile's time at arc length `at`
      while (k + 1 < prof.size() && prof[k].s1 <= at) ++k;
      const ProfilePiece& p = prof[k];
      const double ds = std::clamp(at - p.s0, 0.0, p.s1 - p.s0);
      return p.t0 + piece_time(ds, p.x0, std::max(0.0, p.x0 + p.slope * ds));
    };
    const auto place_at = [&](std::size_t& k, double t) {  // and its arc length at time t (clipped to the path)
      if (t <= 0.0) return 0.0;  // (before the start: the path's start)
      while (k + 1 < prof.size() && prof[k + 1].t0 <= t) ++k;
      return along(prof[k], t - prof[k].t0).s;
    };
    Reach r{Big<double>(count), Big<double>(count)};
    std::size_t k0 = 0, k1 = 0, p0 = 0, p1 = 0;
    for (std::size_t j = 0; j < count; ++j) {
      r.from[j] = prof.empty() ? 0.0 : place_at(p0, time_at(k0, s[j]) - tau_most);
      r.to[j] = prof.empty() ? travelled : place_at(p1, time_at(k1, s[j + 1]) + tau_most);
    }
    return r;
  };
  const double start2 = m.v_start * m.v_start, end2 = m.v_end * m.v_end;
  // The plan for windows reaching `r`: constant caps and symmetric accelerations per interval,
  // the least of the intervals reached.
  const auto plan_within = [&](const Reach& r) {
    Big<std::size_t> lo(count), hi(count);
    for (std::size_t j = 0, a = 0, b = 0; j < count; ++j) {
      while (a < j && s[a + 1] <= r.from[j]) ++a;
      while (b + 1 < count && s[b + 1] < r.to[j]) ++b;
      lo[j] = a;
      hi[j] = std::max(b, j);
    }
    const auto low_cap = window_minima(bottom, lo, hi), low_rise = window_minima(rise, lo, hi),
               low_fall = window_minima(fall, lo, hi);
    Big<Interval> plan(count);
    Big<double> knot(count + 1);
    for (std::size_t j = 0; j < count; ++j) {
      const Interval& iv = intervals[j % n];
      Allowed al;
      al.count = 1;
      double cap = keep * low_cap[j];
      // A start (end) speed is held over V0 (V1) times half the longest window: the average
      // starts (ends) in a cruise. The window's lowest cap covers the hold before the start.
      const bool holds_start = m.v_start > 0 && s[j] < 0.5 * m.v_start * tau_most;
      const bool holds_end = m.v_end > 0 && s[j + 1] > travelled - 0.5 * m.v_end * tau_most;
      for (const auto& [holds, x, option, v] : {std::tuple{holds_start, start2, "--v-start", m.v_start},
                                                std::tuple{holds_end, end2, "--v-end", m.v_end}})
        if (holds) {
          if (cap < x * (1 - 1e-12))
            infeasible(std::string("with --j-max, ") + option + " " + std::to_string(v) + " must be allowed over " +
                       std::to_string(0.5 * v * tau_most) + " of path (the S-curve starts and ends in a cruise), but " +
                       "within reach of arc length " + std::to_string(s[j]) + " the limits allow at most " +
                       std::to_string(std::sqrt(cap)) + ": lower it, or raise --j-max");
          cap = std::min(cap, x);
        }
      al.lines[0] = {cap, 0.0, iv.conservative.holding(0.0).kind, iv.conservative.holding(0.0).axis};
      al.a_max = 0.5 * std::min(low_rise[j], low_fall[j]);
      plan[j] = Interval{iv.segment, iv.t0, iv.t1, s[j], s[j + 1], al, al};
    }
    for (std::size_t at = 0; at <= count; ++at) {
      const double before = at > 0 ? plan[at - 1].conservative.lines[0].value : kInf;
      const double after = at < count ? plan[at].conservative.lines[0].value : kInf;
      knot[at] = at > 0 && at < count && knot_cons[at] == 0.0 ? 0.0 : std::min(before, after);  // corners stop
    }
    knot[0] = std::min(knot[0], start2);
    knot[count] = std::min(knot[count], end2);
    Solution solved = solve(s, plan, true, knot, {}, true);
    if (!solved.feasible) {
      std::size_t j = 0;
      while (j < count && std::isfinite(solved.interval_time[j])) ++j;
      infeasible("with --j-max, no motion within the limits found near arc length " + std::to_string(s[std::min(j, count - 1)]));
    }
    return solved;
  };
  // First the windows of `above`; then windows between those a plan was made with and the plan's
  // own reach (which is less), kept when the new plan's reach stays within them and it is faster:
  // halfway, else closer to the windows that held (a few solves in all).
  Reach made = reach_of(above);
  Solution solved = plan_within(made);
  double keep_share = 0.5;  // of the windows that held, the rest from the plan's own reach
  Reach own = reach_of(solved.pieces);
  for (int round = 0; round < 6; ++round) {
    Reach trial{Big<double>(count), Big<double>(count)};
    for (std::size_t j = 0; j < count; ++j) {
      trial.from[j] = own.from[j] + keep_share * (made.from[j] - own.from[j]);
      trial.to[j] = own.to[j] + keep_share * (made.to[j] - own.to[j]);
    }
    Solution next = plan_within(trial);
    Reach covered = reach_of(next.pieces);
    bool holds = next.total < solved.total;
    for (std::size_t j = 0; j < count && holds; ++j) holds = covered.from[j] >= trial.from[j] && covered.to[j] <= trial.to[j];
    if (holds) {
      solved = std::move(next);
      made = std::move(trial);
      own = std::move(covered);
    } else {
      keep_share = 0.5 * (1.0 + keep_share);
    }
  }
  // The ends must be cruises at V0, V1 for half of the longest window.
  const auto cruises = [&](double from, double to, double v) {
    for (const ProfilePiece& p : solved.pieces)
      if (p.s0 < to && p.s1 > from && !(p.slope == 0.0 && std::fabs(std::sqrt(p.x0) - v) <= 1e-12 * v)) return false;
    return true;
  };
  if (m.v_start > 0 && !cruises(0.0, 0.5 * m.v_start * tau_most, m.v_start))
    infeasible("with --j-max, --v-start " + std::to_string(m.v_start) + " cannot be held for the first " +
               std::to_string(0.5 * m.v_start * tau_most) + " of path (the S-curve starts in a cruise): the motion must brake there");
  if (m.v_end > 0 && !cruises(travelled - 0.5 * m.v_end * tau_most, travelled, m.v_end))
    infeasible("with --j-max, --v-end " + std::to_string(m.v_end) + " cannot be held for the last " +
               std::to_string(0.5 * m.v_end * tau_most) + " of path (the S-curve ends in a cruise)");
  // The plan in time: constant acceleration per piece, a stop of the longest window at each
  // corner (so that the average comes to rest there).
  detail::JerkMotion j;
  double t = 0.0;
  long double area = 0.0L;
  const auto add = [&](double s0, double v0, double a, double dt) {
    j.plan.push_back({t, s0, v0, a, area});
    area += static_cast<long double>(s0) * dt + 0.5L * v0 * dt * dt + a * static_cast<long double>(dt) * dt * dt / 6.0L;
    t += dt;
  };
  for (std::size_t k = 0; k < solved.pieces.size(); ++k) {
    const ProfilePiece& p = solved.pieces[k];
    const double v0 = std::sqrt(p.x0), v1 = std::sqrt(p.x1), ds = p.s1 - p.s0;
    if (ds > 0) add(p.s0, v0, 0.5 * p.slope, 2.0 * ds / (v0 + v1));
    if (p.x1 == 0.0 && k + 1 < solved.pieces.size()) add(p.s1, 0.0, 0.0, tau_most);
  }
  j.plan.push_back({t, travelled, m.v_end, 0.0, area});  // the hold after the end
  j.plan_duration = t;
  j.v_start = m.v_start;
  j.v_end = m.v_end;
  // The window: the least tau whose largest change of the plan's acceleration over tau is at
  // most J tau. The plan's whole range of accelerations over J always serves (<= tau_most); a
  // cruise between the changes lets a shorter one serve (tried from there, three times).
  double a_hi = 0.0, a_lo = 0.0;
  for (const detail::TimedPiece& p : j.plan) a_hi = std::max(a_hi, p.a), a_lo = std::min(a_lo, p.a);
  double tau = (a_hi - a_lo) / J;
  for (int round = 0; round < 3 && tau > 0; ++round) {
    const double shorter = largest_change(j, tau) / J;
    if (!(shorter > 0 && shorter < tau) || !(largest_change(j, shorter) <= J * shorter)) break;
    tau = shorter;
  }
  j.tau = tau;
  j.shift = m.v_start > 0 ? 0.5 * tau : 0.0;
  j.duration = j.plan_duration + tau - j.shift - (m.v_end > 0 ? 0.5 * tau : 0.0);
  return j;
}

}  // namespace

template <int D>
TimeOptimalProfile<D>::TimeOptimalProfile(const ArcLengthTable<D>& table, const MachineLimits& limits, std::size_t laps)
    : table_(&table), limits_(limits), laps_(laps) {
  const auto positive = [](const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v)) bad(std::string("--") + name + " must be a number > 0 (got " + std::to_string(v) + ")");
  };
  positive("v-max", limits.v_max);
  if (!limits.a_max && limits.axis_a_max.empty())
    bad("the limits rule needs an acceleration limit: --a-max, or --axis-a-max");
  if (limits.a_max) positive("a-max", *limits.a_max);
  if (limits.a_normal) positive("a-normal", *limits.a_normal);
  if (limits.j_max) positive("j-max", *limits.j_max);
  for (const auto* axis : {&limits.axis_v_max, &limits.axis_a_max}) {
    if (!axis->empty() && axis->size() != static_cast<std::size_t>(D))
      bad(std::string(axis == &limits.axis_v_max ? "--axis-v-max" : "--axis-a-max") + " needs one value per axis (" +
          std::to_string(D) + ")");
    for (const double v : *axis) positive(axis == &limits.axis_v_max ? "axis-v-max" : "axis-a-max", v);
  }
  for (const auto& [name, v] : {std::pair{"v-start", limits.v_start}, std::pair{"v-end", limits.v_end}})
    if (!(v >= 0) || !std::isfinite(v)) bad(std::string("--") + name + " must be a number >= 0");
  if (laps < 1) bad("laps must be at least 1");
  const CubicSpline<D>& spline = table.spline();
  if (laps > 1 && !spline.closed()) bad("--laps needs a closed path (--end periodic)");
  const double length = table.path_length();
  travelled_ = length * static_cast<double>(laps);
  const std::size_t segments = spline.path_segment_count();

  // The limit curve at a point, from the exact geometry there: the start and end speeds must be
  // under it.
  const double an = normal_limit(limits);
  const auto under_limit_curve = [&](double v, std::size_t seg, double t, double where, const char* option) {
    const auto terms = terms_at(spline.segments()[seg], t, limits, an);
    const auto lowest = std::min_element(terms.begin(), terms.end()) - terms.begin();
    const char* names[] = {"--v-max", "--a-normal", "--axis-v-max", "--axis-v-max", "--axis-v-max",
                           "--axis-a-max", "--axis-a-max", "--axis-a-max"};
    const double cap = terms[static_cast<std::size_t>(lowest)];
    if (v * v > cap * (1 + 1e-12))
      infeasible(std::string(option) + " " + std::to_string(v) + " is above the limit curve at arc length " +
                 std::to_string(where) + ": " + names[lowest < 2 ? lowest : lowest < 2 + D ? 2 : 5] + " allows at most " +
                 std::to_string(std::sqrt(cap)) + " there");
  };
  under_limit_curve(limits.v_start, 0, 0.0, 0.0, "--v-start");
  under_limit_curve(limits.v_end, segments - 1, spline.segments()[segments - 1].h, travelled_, "--v-end");

  // Corners: where the tangent turns at a knot the motion stops (the normal acceleration of a
  // turn in no time is unbounded).
  std::vector<char> corner(segments + 1, 0);
  for (std::size_t i = 0; i + 1 < segments || (spline.closed() && i + 1 == segments && laps > 1); ++i) {
    const std::size_t next = (i + 1) % segments;
    const Vec<D> a = spline.segments()[i].first_derivative(spline.segments()[i].h), b = spline.segments()[next].first_derivative(0.0);
    const double cosine = dot(a, b) / (norm(a) * norm(b));
    if (!(cosine > 1.0 - 1e-12)) corner[i + 1] = 1;
  }

  Big<Interval> intervals;
#if !defined(__EMSCRIPTEN__)  // (WebAssembly's memory is not reserved lazily)
  // Room for the cap (reserved memory that is never written costs nothing): no copy as it grows.
  intervals.reserve(std::min<std::size_t>(limits.max_intervals, std::size_t{1} << 22) + 4 * segments);
#endif
  const auto make = [&](std::size_t seg, double t0, double t1, double s0, double s1) {
    const auto [cons, relax] = allowances(spline.segments()[seg], t0, t1, s0, s1, limits);
    return Interval{seg, t0, t1, s0, s1, cons, relax};
  };
  for (std::size_t seg = 0; seg < segments; ++seg) {
    const double h = spline.segments()[seg].h;
    constexpr int start_pieces = 4;
    double s_prev = table.knot_lengths()[seg];
    for (int q = 0; q < start_pieces; ++q) {
      const double t0 = h * q / start_pieces, t1 = q + 1 == start_pieces ? h : h * (q + 1) / start_pieces;
      const double s1 = q + 1 == start_pieces ? table.knot_lengths()[seg + 1] : table.length_at(SegmentParam{seg, t1});
      intervals.push_back(make(seg, t0, t1, s_prev, s1));
      s_prev = s1;
    }
  }

  Solution best;
  Big<double> s, knot_cons, knot_relax;  // the last round's, for the jerk-limited plan
  Big<ProfilePiece> above;                // and the relaxed problem's profile (above every feasible motion)
  for (;;) {
    // The intervals over every lap, their knots and caps.
    const std::size_t n = intervals.size();
    s.assign(n * laps + 1, 0.0);
    knot_cons.assign(n * laps + 1, 0.0);
    knot_relax.assign(n * laps + 1, 0.0);
    for (std::size_t lap = 0; lap < laps; ++lap)
      for (std::size_t j = 0; j < n; ++j) s[lap * n + j] = intervals[j].s0 + length * static_cast<double>(lap);
    s[n * laps] = travelled_;
    for (std::size_t at = 0; at <= n * laps; ++at) {
      const std::size_t j = at % n, before = (at + n - 1) % n;
      const double h_before = at > 0 ? s[at] - s[at - 1] : 0.0;
      const double before_c = at > 0 ? intervals[before].conservative.cap(h_before) : kInf;
      const double after_c = at < n * laps ? intervals[j].conservative.cap(0.0) : kInf;
      const double before_r = at > 0 ? intervals[before].relaxed.cap(h_before) : kInf;
      const double after_r = at < n * laps ? intervals[j].relaxed.cap(0.0) : kInf;
      knot_cons[at] = std::min(before_c, after_c);
      knot_relax[at] = std::min(before_r, after_r);
      const bool at_knot = at == n * laps || (j == 0 ? true : intervals[j].segment != intervals[j - 1].segment);
      if (at_knot && at > 0 && at < n * laps) {
        const std::size_t knot = j == 0 ? segments : intervals[j].segment;
        if (corner[knot]) knot_cons[at] = knot_relax[at] = 0.0;
      }
    }
    knot_cons[0] = std::min(knot_cons[0], limits.v_start * limits.v_start);
    knot_relax[0] = std::min(knot_relax[0], limits.v_start * limits.v_start);
    knot_cons[n * laps] = std::min(knot_cons[n * laps], limits.v_end * limits.v_end);
    knot_relax[n * laps] = std::min(knot_relax[n * laps], limits.v_end * limits.v_end);

    const Solution upper = solve(s, intervals, true, knot_cons, {}, false);
    // The optimum is at least the conservative motion (the feasible motions' pointwise maximum
    // is feasible and optimal): its lowest x on each interval bounds the relaxed axis ranges.
    Big<double> floor = upper.interval_low;
    for (double& f : floor)
      if (!std::isfinite(f) || !upper.feasible) f = 0.0;
    const Solution lower = solve(s, intervals, false, knot_relax, floor, false);
    if (!lower.feasible) {
      // The relaxed problem stops on a stretch: so must every motion of the path.
      std::size_t j = 0;
      while (j < n * laps && std::isfinite(lower.interval_time[j])) ++j;
      const std::size_t at = std::min(j, n * laps - 1);
      infeasible("the limits allow no motion near arc length " + std::to_string(s[at]) + " (" +
                 limit_name(intervals[at % n].relaxed.holding(0.0).kind) + " is 0 there: a cusp of the path?)");
    }
    const double gap = upper.total - lower.total;
    const bool done = upper.feasible && gap <= limits.gap_tolerance * upper.total;
    if (done || n * 2 > limits.max_intervals) {
      if (!upper.feasible) {
        std::size_t j = 0;
        while (j < n * laps && std::isfinite(upper.interval_time[j])) ++j;
        infeasible("no motion within the limits found near arc length " + std::to_string(s[std::min(j, n * laps - 1)]) +
                   " after " + std::to_string(n) + " intervals: the path turns too sharply there for the limits");
      }
      best = solve(s, intervals, true, knot_cons, {}, true);
      if (limits.j_max) above = solve(s, intervals, false, knot_relax, floor, true).pieces;
      lower_bound_ = lower.total;
      intervals_ = n;
      break;
    }
    // Halve the intervals that hold most of the gap (an infeasible one holds all of it).
    Big<double> share(n, 0.0);
    for (std::size_t at = 0; at < n * laps; ++at) {
      const double d = upper.interval_time[at] - lower.interval_time[at];
      share[at % n] += std::isfinite(d) ? std::max(0.0, d) : kInf;
    }
    const double threshold = std::isfinite(gap) ? 0.5 * gap / static_cast<double>(n) : 0.0;
    Big<char> split(n);
    std::size_t splits = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const Interval& iv = intervals[j];
      split[j] = (std::isfinite(gap) ? share[j] > threshold : !std::isfinite(share[j])) &&
                 iv.t1 - iv.t0 > 1e-14 * spline.segments()[iv.segment].h;
      splits += static_cast<std::size_t>(split[j]);
    }
    if (splits == 0) {  // nothing left to split: the gap is what it is
      intervals_ = n;
      best = solve(s, intervals, true, knot_cons, {}, true);
      if (limits.j_max) above = solve(s, intervals, false, knot_relax, floor, true).pieces;
      lower_bound_ = lower.total;
      if (!best.feasible) infeasible("no motion within the limits found: the path turns too sharply for them");
      break;
    }
    // In place, from the last interval back: each becomes one or two, so none is overwritten
    // before it is read (no second array of intervals to fill with fresh memory).
    intervals.resize(n + splits);
    for (std::size_t j = n, w = n + splits; j-- > 0;) {
      const Interval iv = intervals[j];
      if (!split[j]) {
        intervals[--w] = iv;
        continue;
      }
      const double tm = 0.5 * (iv.t0 + iv.t1), sm = table.length_at(SegmentParam{iv.segment, tm});
      intervals[--w] = make(iv.segment, tm, iv.t1, sm, iv.s1);
      intervals[--w] = make(iv.segment, iv.t0, tm, iv.s0, sm);
    }
  }
  pieces_.assign(best.pieces.begin(), best.pieces.end());
  duration_ = best.total;
  if (limits.j_max) jerk_ = jerk_limited(s, intervals, knot_cons, above, limits, travelled_);
}

template <int D>
typename TimeOptimalProfile<D>::State TimeOptimalProfile<D>::at(double t) const {
  const double T = duration();
  if (!(t >= 0.0 && t <= T)) bad("time " + std::to_string(t) + " is outside the motion [0, " + std::to_string(T) + "]");
  if (t == T || pieces_.empty()) return {travelled_, limits_.v_end, 0.0};
  if (jerk_) {
    // The moving average of the plan over [u - tau, u]: s, v and a each the mean of the one
    // below (a window of 0: the plan itself, which then has no acceleration to change).
    const detail::JerkMotion& j = *jerk_;
    const double u = t + j.shift;
    const PlanState now = plan_at(j, u);
    if (!(j.tau > 0)) return {now.s, now.v, now.a};
    const PlanState then = plan_at(j, u - j.tau);
    // The mean of s as the window's first s plus the mean distance beyond it (small: a rest
    // keeps its s exactly).
    const double s = then.s + static_cast<double>((now.area - then.area - static_cast<long double>(then.s) * j.tau) / j.tau);
    return {std::clamp(s, 0.0, travelled_), std::max(0.0, (now.s - then.s) / j.tau), (now.v - then.v) / j.tau};
  }
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double v, const ProfilePiece& p) { return v < p.t0; });
  const ProfilePiece& p = *(it - 1);
  const Along x = along(p, t - p.t0);
  return {x.s, x.v, x.a};
}

template <int D>
std::vector<SwitchPoint> TimeOptimalProfile<D>::switch_points() const {
  // Runs of one limit; a run shorter than 1e-6 of the distance (the dip of a cap at an interval's
  // end, the short climb back) belongs to the run before it.
  struct Run {
    SwitchPoint start;
    double length;
  };
  std::vector<Run> runs;
  const double shortest = 1e-6 * travelled_;
  for (const ProfilePiece& p : pieces_) {
    const double len = p.s1 - p.s0;
    if (!runs.empty() && runs.back().start.limit == p.limit && runs.back().start.axis == p.axis) runs.back().length += len;
    else if (!runs.empty() && len < shortest) runs.back().length += len;
    else runs.push_back({{p.s0, p.limit, p.axis}, len});
  }
  std::vector<SwitchPoint> out;
  for (const Run& r : runs)
    if (out.empty() || out.back().limit != r.start.limit || out.back().axis != r.start.axis) out.push_back(r.start);
  return out;
}

template <int D>
typename TimeOptimalProfile<D>::Peaks TimeOptimalProfile<D>::peaks() const {
  Peaks k;
  k.axis_v.resize(limits_.axis_v_max.size());
  k.axis_a.resize(limits_.axis_a_max.size());
  const double length = table_->path_length();
  const CubicSpline<D>& spline = table_->spline();
  const auto bump = [](LimitPeak& peak, double value, double s) {
    if (value > peak.value) peak = {value, s};
  };
  // One state of the motion: s travelled, x = v^2, the tangential acceleration.
  const auto record = [&](double s, double x, double accel) {
    bump(k.speed, std::sqrt(x), s);
    bump(k.accel, std::fabs(accel), s);
    double within = std::fmod(s, length);
    if (s >= length && within == 0.0 && s == travelled_) within = length;
    const SegmentParam at = table_->param_at(std::min(within, length));
    const Vec<D> d1 = spline.derivative(at.segment, at.t, 1), d2 = spline.derivative(at.segment, at.t, 2);
    const double speed = norm(d1);
    if (!(speed > 0)) return;
    const Vec<D> tangent = d1 * (1.0 / speed);
    const Vec<D> curvature = (d2 - tangent * dot(d2, tangent)) * (1.0 / (speed * speed));
    bump(k.a_normal, x * norm(curvature), s);
    for (std::size_t i = 0; i < k.axis_v.size(); ++i) bump(k.axis_v[i], std::sqrt(x) * std::fabs(tangent[i]), s);
    for (std::size_t i = 0; i < k.axis_a.size(); ++i) bump(k.axis_a[i], std::fabs(accel * tangent[i] + x * curvature[i]), s);
  };
  if (!jerk_) {
    for (const ProfilePiece& p : pieces_)
      for (const double w : {0.0, 0.5, 1.0}) record(p.s0 + w * (p.s1 - p.s0), p.x0 + w * (p.x1 - p.x0), 0.5 * p.slope);
    return k;
  }
  // The averaged motion: between the times where the plan changes at either end of the window
  // the jerk is constant (exact at the middle), the acceleration linear, the speed quadratic.
  const detail::JerkMotion& j = *jerk_;
  std::vector<double> times{0.0, j.duration};
  for (const detail::TimedPiece& p : j.plan)
    for (const double t : {p.t0 - j.shift, p.t0 + j.tau - j.shift})
      if (t > 0.0 && t < j.duration) times.push_back(t);
  std::sort(times.begin(), times.end());
  for (std::size_t q = 0; q + 1 < times.size(); ++q) {
    if (!(times[q + 1] > times[q])) continue;
    const double mid = 0.5 * (times[q] + times[q + 1]);
    for (const double t : {times[q], mid, times[q + 1]}) {
      const State st = at(t);
      record(st.s, st.speed * st.speed, st.accel);
      if (t == mid && j.tau > 0) {
        const double u = mid + j.shift;
        bump(k.jerk, std::fabs(plan_at(j, u).a - plan_at(j, u - j.tau).a) / j.tau, st.s);
      }
    }
  }
  return k;
}

template <int D>
double speed_limit(const CubicSpline<D>& spline, SegmentParam at, const MachineLimits& limits) {
  if (!(at.segment < spline.segments().size() && at.t >= 0.0 && at.t <= spline.segments()[at.segment].h))
    throw Error(ErrorCode::invalid_argument, "speed_limit: segment " + std::to_string(at.segment) + ", t = " +
                                                 std::to_string(at.t) + " is not on the spline");
  const std::array<double, kMaxLines> terms = terms_at(spline.segments()[at.segment], at.t, limits, normal_limit(limits));
  return std::sqrt(*std::min_element(terms.begin(), terms.end()));
}

std::size_t fps_sample_count(double duration, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) bad("--fps must be a number > 0 (got " + std::to_string(fps) + ")");
  const double frames = std::ceil(duration * fps);
  if (!(frames < 999999998.0)) bad("--fps gives more than 10^9 samples over the traversal time");
  auto k = static_cast<std::size_t>(frames);
  while (k > 1 && static_cast<double>(k - 1) / fps >= duration) --k;  // the times before T, then T
  return std::max<std::size_t>(k, 1) + 1;
}

template <int D>
Motion limits_motion(const TimeOptimalProfile<D>& profile, const TimeGrid& grid) {
  if (grid.fps.has_value() == grid.count.has_value()) bad("limits_motion: give the grid's fps or its count, one of them");
  if (grid.count && *grid.count < 2) bad("limits_motion: at least 2 samples (got " + std::to_string(*grid.count) + ")");
  const double T = profile.duration(), travelled = profile.travelled();
  const std::size_t m = grid.count ? *grid.count : fps_sample_count(T, *grid.fps);
  Motion out;
  out.fraction.resize(m);
  out.rate.resize(m);
  out.rate2.resize(m);
  out.time.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double t = k + 1 == m ? T
                     : grid.fps ? std::min(T, static_cast<double>(k) / *grid.fps)
                                : T * static_cast<double>(k) / static_cast<double>(m - 1);
    const auto state = profile.at(t);
    out.time[k] = t;
    out.fraction[k] = k + 1 == m ? 1.0 : std::min(1.0, state.s / travelled);
    out.rate[k] = state.speed * T / travelled;  // dq/dtheta with theta = t / T
    out.rate2[k] = state.accel * T * T / travelled;
  }
  return out;
}

template <int D>
Motion limits_motion(const ArcLengthTable<D>& table, const MachineLimits& limits, const TimeGrid& grid, std::size_t laps) {
  return limits_motion(TimeOptimalProfile<D>(table, limits, laps), grid);
}

template class TimeOptimalProfile<2>;
template class TimeOptimalProfile<3>;
template double speed_limit<2>(const CubicSpline<2>&, SegmentParam, const MachineLimits&);
template double speed_limit<3>(const CubicSpline<3>&, SegmentParam, const MachineLimits&);

template Motion limits_motion<2>(const TimeOptimalProfile<2>&, const TimeGrid&);
template Motion limits_motion<3>(const TimeOptimalProfile<3>&, const TimeGrid&);
template Motion limits_motion<2>(const ArcLengthTable<2>&, const MachineLimits&, const TimeGrid&, std::size_t);
template Motion limits_motion<3>(const ArcLengthTable<3>&, const MachineLimits&, const TimeGrid&, std::size_t);

}  // namespace splinepace
