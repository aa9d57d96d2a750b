// Real roots of low-degree polynomials inside an interval, found by splitting the interval
// at the derivative's roots (so each piece is monotone) and bisecting each sign change.
// Slower than closed forms but never loses a root to cancellation. Internal.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace splinepace::detail {

/// p(t) = c[0] + c[1] t + ... + c[N-1] t^(N-1), evaluated by Horner's rule.
template <std::size_t N>
double horner(const std::array<double, N>& c, double t) {
  double v = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) v = v * t + c[k];
  return v;
}

/// Root of a monotone p on [lo, hi] where p(lo), p(hi) differ in sign, by bisection to
/// adjacent doubles.
template <std::size_t N>
double bisect_root(const std::array<double, N>& c, double lo, double hi) {
  double plo = horner(c, lo);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double pm = horner(c, mid);
    if (pm == 0.0) return mid;
    if ((pm < 0) == (plo < 0)) {
      lo = mid;
      plo = pm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// Real roots of the polynomial with coefficients c (ascending powers) in the open
/// interval (lo, hi), in increasing order. A root of even multiplicity is found only where
/// the polynomial is exactly 0 at a critical point.
template <std::size_t N>
std::vector<double> roots_in(const std::array<double, N>& c, double lo, double hi) {
  std::vector<double> cuts{lo};
  if constexpr (N > 2) {
    std::array<double, N - 1> d{};
    for (std::size_t k = 1; k < N; ++k) d[k - 1] = c[k] * static_cast<double>(k);
    for (double r : roots_in(d, lo, hi)) cuts.push_back(r);
  }
  cuts.push_back(hi);
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    const double pa = horner(c, a), pb = horner(c, b);
    if (pa == 0.0 && a > lo) {
      if (out.empty() || out.back() != a) out.push_back(a);
    } else if ((pa < 0) != (pb < 0) && pb != 0.0) {
      out.push_back(bisect_root(c, a, b));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace splinepace::detail
