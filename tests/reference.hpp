// Independent reference implementations for the tests, deliberately built another way than
// the library: the spline from the full 4(n-1)-unknown linear system of its defining
// conditions (dense Gaussian elimination in long double), arc length by adaptive Simpson
// quadrature with Richardson extrapolation in long double. Slow and simple on purpose.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <vector>

namespace reference {

using Real = long double;

enum class Ends { natural, clamped, periodic, not_a_knot };
enum class Param { chord, centripetal, uniform };

/// Solves A x = b (dense, partial pivoting).
inline std::vector<Real> solve_dense(std::vector<std::vector<Real>> a, std::vector<Real> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    std::swap(a[c], a[piv]);
    std::swap(b[c], b[piv]);
    if (a[c][c] == 0) throw std::runtime_error("reference: singular system");
    for (std::size_t r = c + 1; r < n; ++r) {
      const Real f = a[r][c] / a[c][c];
      if (f == 0) continue;
      for (std::size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  std::vector<Real> x(n);
  for (std::size_t r = n; r-- > 0;) {
    Real v = b[r];
    for (std::size_t k = r + 1; k < n; ++k) v -= a[r][k] * x[k];
    x[r] = v / a[r][r];
  }
  return x;
}

/// A piecewise cubic in one coordinate per dimension; segment i is
/// sum_k c[i][k] t^k, 0 <= t <= h[i].
struct Spline {
  int dim = 2;
  std::vector<Real> h;
  std::vector<std::vector<std::array<Real, 4>>> coef;  // [dim][segment]

  std::size_t segments() const { return h.size(); }
  Real knot(std::size_t i) const {
    Real s = 0;
    for (std::size_t k = 0; k < i; ++k) s += h[k];
    return s;
  }
  Real value(int d, std::size_t i, Real t, int order = 0) const {
    const auto& c = coef[static_cast<std::size_t>(d)][i];
    switch (order) {
      case 0: return ((c[3] * t + c[2]) * t + c[1]) * t + c[0];
      case 1: return (3 * c[3] * t + 2 * c[2]) * t + c[1];
      case 2: return 6 * c[3] * t + 2 * c[2];
      default: return 6 * c[3];
    }
  }
  /// Segment and local t of global tau.
  std::pair<std::size_t, Real> locate(Real tau) const {
    Real start = 0;
    for (std::size_t i = 0; i < segments(); ++i) {
      if (tau <= start + h[i] || i + 1 == segments()) return {i, std::min(std::max(tau - start, Real(0)), h[i])};
      start += h[i];
    }
    return {0, 0};
  }
  Real speed(std::size_t i, Real t) const {
    Real s = 0;
    for (int d = 0; d < dim; ++d) {
      const Real v = value(d, i, t, 1);
      s += v * v;
    }
    return std::sqrt(s);
  }
};

/// Fits through pts (each of size dim) with the given ends, from the defining conditions.
/// For periodic, pts must not repeat the first point; the curve closes back to it.
inline Spline fit(std::vector<std::vector<double>> pts, Param param, Ends ends,
                  std::vector<double> start_tangent = {}, std::vector<double> end_tangent = {}) {
  Spline s;
  s.dim = static_cast<int>(pts[0].size());
  if (ends == Ends::periodic) pts.push_back(pts[0]);
  const std::size_t m = pts.size() - 1;
  for (std::size_t i = 0; i < m; ++i) {
    Real d2 = 0;
    for (int d = 0; d < s.dim; ++d) {
      const Real diff = static_cast<Real>(pts[i + 1][static_cast<std::size_t>(d)]) - pts[i][static_cast<std::size_t>(d)];
      d2 += diff * diff;
    }
    const Real chord = std::sqrt(d2);
    s.h.push_back(param == Param::chord ? chord : param == Param::centripetal ? std::sqrt(chord) : Real(1));
  }
  s.coef.resize(static_cast<std::size_t>(s.dim));
  for (int d = 0; d < s.dim; ++d) {
    const std::size_t n = 4 * m;
    std::vector<std::vector<Real>> a;
    std::vector<Real> b;
    auto row = [&]() -> std::vector<Real>& {
      a.emplace_back(n, Real(0));
      b.push_back(0);
      return a.back();
    };
    // Derivative-of-order k row of t^p at t: coefficient p!/(p-k)! t^(p-k).
    auto basis = [](int p, int k, Real t) -> Real {
      if (p < k) return 0;
      Real f = 1;
      for (int j = 0; j < k; ++j) f *= static_cast<Real>(p - j);
      return f * std::pow(t, static_cast<Real>(p - k));
    };
    const auto D = static_cast<std::size_t>(d);
    for (std::size_t i = 0; i < m; ++i) {
      auto& r0 = row();
      r0[4 * i] = 1;
      b.back() = pts[i][D];
      auto& r1 = row();
      for (int p = 0; p < 4; ++p) r1[4 * i + static_cast<std::size_t>(p)] = basis(p, 0, s.h[i]);
      b.back() = pts[i + 1][D];
    }
    const std::size_t joins = ends == Ends::periodic ? m : m - 1;
    for (std::size_t i = 0; i < joins; ++i) {
      const std::size_t j = (i + 1) % m;
      for (int k = 1; k <= 2; ++k) {
        auto& r = row();
        for (int p = 0; p < 4; ++p) {
          r[4 * i + static_cast<std::size_t>(p)] += basis(p, k, s.h[i]);
          r[4 * j + static_cast<std::size_t>(p)] -= basis(p, k, 0);
        }
      }
    }
    if (ends == Ends::natural || ends == Ends::clamped) {
      const int k = ends == Ends::natural ? 2 : 1;
      auto& r = row();
      for (int p = 0; p < 4; ++p) r[static_cast<std::size_t>(p)] = basis(p, k, 0);
      if (ends == Ends::clamped) b.back() = start_tangent[D];
      auto& q = row();
      for (int p = 0; p < 4; ++p) q[4 * (m - 1) + static_cast<std::size_t>(p)] = basis(p, k, s.h[m - 1]);
      if (ends == Ends::clamped) b.back() = end_tangent[D];
    } else if (ends == Ends::not_a_knot) {
      for (std::size_t i : {std::size_t{0}, m - 2}) {
        auto& r = row();
        r[4 * i + 3] = 6;
        r[4 * (i + 1) + 3] = -6;
      }
    }
    const std::vector<Real> x = solve_dense(a, b);
    for (std::size_t i = 0; i < m; ++i) s.coef[D].push_back({x[4 * i], x[4 * i + 1], x[4 * i + 2], x[4 * i + 3]});
  }
  return s;
}

/// Adaptive Simpson on [a, b] given f at a, the midpoint and b and the whole-interval estimate;
/// absolute tolerance tol, with Richardson's correction.
template <class F>
Real adaptive_simpson(const F& f, Real a, Real b, Real fa, Real fm, Real fb, Real whole,
                             Real tol, int depth) {
  const Real m = (a + b) / 2, lm = (a + m) / 2, rm = (m + b) / 2;
  const Real flm = f(lm), frm = f(rm);
  const Real left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  const Real diff = left + right - whole;
  if (depth >= 40 || std::fabs(diff) <= 15 * tol) return left + right + diff / 15;
  return adaptive_simpson(f, a, m, fa, flm, fm, left, tol / 2, depth + 1) +
         adaptive_simpson(f, m, b, fm, frm, fb, right, tol / 2, depth + 1);
}

/// The integral of f over [a, b] (0 for b <= a) to absolute tolerance tol, in long double: an
/// integrator independent of the library's Gauss–Legendre rules.
template <class F>
Real integrate(const F& f, Real a, Real b, Real tol) {
  if (b <= a) return 0;
  const Real fa = f(a), fm = f((a + b) / 2), fb = f(b);
  return adaptive_simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), tol, 0);
}

/// Arc length of segment i over [a, b] by adaptive Simpson with absolute tolerance tol.
inline Real arc_length(const Spline& s, std::size_t i, Real a, Real b, Real tol) {
  if (b <= a) return 0;
  // Start from 16 pieces so that no feature hides between the first nodes.
  Real total = 0;
  const int pieces = 16;
  for (int k = 0; k < pieces; ++k) {
    const Real x0 = a + (b - a) * k / pieces, x1 = a + (b - a) * (k + 1) / pieces;
    total += integrate([&](Real t) { return s.speed(i, t); }, x0, x1, tol / pieces);
  }
  return total;
}

/// Arc length from the start of the curve to global tau.
inline Real arc_length_to(const Spline& s, Real tau, Real rel_tol = 1e-17L) {
  const auto [seg, t] = s.locate(tau);
  Real total = 0;
  for (std::size_t i = 0; i < seg; ++i) total += arc_length(s, i, 0, s.h[i], rel_tol * s.h[i]);
  return total + arc_length(s, seg, 0, t, rel_tol * s.h[seg]);
}

/// The library's own spline in long double (the same coefficients, segment by segment, t in
/// [0, h]): for checking the library's quadrature and placement on exactly its curve, apart
/// from the fit's rounding. `Segments` is a range of splinepace::Segment<D>.
template <class Segments>
inline Spline from_segments(const Segments& segments, int dim) {
  Spline s;
  s.dim = dim;
  s.coef.resize(static_cast<std::size_t>(dim));
  for (const auto& seg : segments) {
    s.h.push_back(seg.h);
    for (std::size_t c = 0; c < static_cast<std::size_t>(dim); ++c)
      s.coef[c].push_back({seg.a[0][c], seg.a[1][c], seg.a[2][c], seg.a[3][c]});
  }
  return s;
}

/// Arc lengths from the start of the curve to points (segment, t) taken in increasing order,
/// each an increment from the previous point by adaptive Simpson in long double, to about
/// `rel` of each segment's length in all (the increments' tolerances are shares of it).
class ArcLengthAlong {
 public:
  ArcLengthAlong(const Spline& s, Real rel) : s_(s), rel_(rel), start_(s.segments() + 1, 0), length_(s.segments()) {
    for (std::size_t i = 0; i < s.segments(); ++i) {
      // The tolerance from the chord, which the arc length is at least (the midpoint rule's
      // estimate where the segment closes on itself).
      Real chord2 = 0;
      for (int d = 0; d < s.dim; ++d) {
        const Real c = s.value(d, i, s.h[i]) - s.value(d, i, 0);
        chord2 += c * c;
      }
      const Real scale = chord2 > 0 ? std::sqrt(chord2) : s.h[i] * s.speed(i, s.h[i] / 2);
      length_[i] = arc_length(s, i, 0, s.h[i], rel * scale);
      start_[i + 1] = start_[i] + length_[i];
    }
  }
  Real segment_length(std::size_t i) const { return length_[i]; }
  Real total() const { return start_.back(); }
  /// s at (segment i, local t); a point before the previous one restarts from its segment.
  Real at(std::size_t i, Real t) {
    if (i != seg_ || t < t_) seg_ = i, t_ = 0, s_at_ = start_[i];
    s_at_ += arc_length(s_, i, t_, t, rel_ * length_[i] * (t - t_) / s_.h[i]);
    t_ = t;
    return s_at_;
  }

 private:
  const Spline& s_;
  Real rel_;
  std::vector<Real> start_, length_;
  std::size_t seg_ = 0;
  Real t_ = 0, s_at_ = 0;
};

/// Random-walk points: n points in dim dimensions with step lengths in [0.2, 1.8] * scale.
inline std::vector<std::vector<double>> random_walk(std::size_t n, int dim, unsigned seed, double scale = 1.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.2, 1.8);
  std::vector<std::vector<double>> pts;
  std::vector<double> p(static_cast<std::size_t>(dim), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back(p);
    std::vector<double> step(static_cast<std::size_t>(dim));
    double nrm = 0;
    for (auto& c : step) {
      c = u(rng);
      nrm += c * c;
    }
    nrm = std::sqrt(nrm);
    const double l = len(rng) * scale;
    for (std::size_t c = 0; c < step.size(); ++c) p[c] += step[c] / nrm * l;
  }
  return pts;
}

}  // namespace reference
