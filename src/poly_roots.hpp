// Real roots of low-degree polynomials inside an interval, found by splitting the interval
// at the derivative's roots (so each piece is monotone) and bisecting each sign change.
// Slower than closed forms but never loses a root to cancellation. Internal.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace splinepace::detail {

/// p(t) = c[0] + c[1] t + ... + c[N-1] t^(N-1), evaluated by Horner's rule.
template <std::size_t N>
double horner(const std::array<double, N>& c, double t) {
  double v = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) v = v * t + c[k];
  return v;
}

/// Root of a monotone p on [lo, hi] where p(lo), p(hi) differ in sign: Newton steps kept
/// inside the shrinking bracket, bisection when a step would leave it.
template <std::size_t N>
double bisect_root(const std::array<double, N>& c, double lo, double hi) {
  std::array<double, (N > 1 ? N - 1 : 1)> d{};
  for (std::size_t k = 1; k < N; ++k) d[k - 1] = c[k] * static_cast<double>(k);
  const bool rising = horner(c, lo) < 0;
  // Converged to rounding of the interval's scale, not of the root: a root at or near 0 would
  // otherwise be refined to the last subnormal (about a hundred bisections).
  const double scale = std::max({std::fabs(lo), std::fabs(hi), hi - lo});
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double px = horner(c, x);
    if (px == 0.0) return x;
    if ((px < 0) == rising) lo = x;
    else hi = x;
    const double dpx = horner(d, x);
    double next = dpx != 0.0 ? x - px / dpx : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == x || !(hi - lo > 4 * 2.220446049250313e-16 * scale)) return next;
    if (std::fabs(next - x) <= 2.220446049250313e-16 * std::max(std::fabs(x), 1e-3 * scale)) return next;
    x = next;
  }
  return x;
}

/// Up to N roots, in a fixed array: the root finding allocates nothing.
template <std::size_t N>
struct Roots {
  std::array<double, N> value{};
  std::size_t size = 0;
  const double* begin() const { return value.data(); }
  const double* end() const { return value.data() + size; }
};

/// Real roots of the polynomial with coefficients c (ascending powers) in the open
/// interval (lo, hi), in increasing order. A root of even multiplicity is found only where
/// the polynomial is exactly 0 at a critical point.
template <std::size_t N>
Roots<(N > 1 ? N - 1 : 1)> roots_in(const std::array<double, N>& c, double lo, double hi) {
  // The derivative's roots cut (lo, hi) into pieces where c is monotone.
  std::array<double, N + 1> cuts{};
  std::size_t n_cuts = 0;
  cuts[n_cuts++] = lo;
  if constexpr (N > 2) {
    std::array<double, N - 1> d{};
    for (std::size_t k = 1; k < N; ++k) d[k - 1] = c[k] * static_cast<double>(k);
    for (double r : roots_in(d, lo, hi)) cuts[n_cuts++] = r;
  }
  cuts[n_cuts++] = hi;
  Roots<(N > 1 ? N - 1 : 1)> out;
  for (std::size_t i = 0; i + 1 < n_cuts && out.size < out.value.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    const double pa = horner(c, a), pb = horner(c, b);
    double root = 0.0;
    if (pa == 0.0 && a > lo) root = a;
    else if ((pa < 0) != (pb < 0) && pb != 0.0) root = bisect_root(c, a, b);
    else continue;
    if (out.size == 0 || out.value[out.size - 1] < root) out.value[out.size++] = root;  // increasing, no repeats
  }
  return out;
}

}  // namespace splinepace::detail
