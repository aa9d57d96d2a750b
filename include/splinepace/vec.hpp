// Vec<D>: a small fixed-size vector of doubles for D = 2 or 3, with the arithmetic the
// spline code needs (sum, difference, scaling, dot product, Euclidean norm).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace splinepace {

/// A point or direction in D dimensions (D = 2 or 3).
template <int D>
struct Vec {
  static_assert(D == 2 || D == 3, "splinepace supports 2D and 3D curves only");
  std::array<double, D> c{};

  constexpr double& operator[](std::size_t i) { return c[i]; }
  constexpr double operator[](std::size_t i) const { return c[i]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (std::size_t i = 0; i < D; ++i) c[i] += o.c[i];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (std::size_t i = 0; i < D; ++i) c[i] -= o.c[i];
    return *this;
  }
  constexpr Vec& operator*=(double k) {
    for (std::size_t i = 0; i < D; ++i) c[i] *= k;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator*(Vec a, double k) { return a *= k; }
  friend constexpr Vec operator*(double k, Vec a) { return a *= k; }
  friend constexpr Vec operator/(Vec a, double k) { return a *= (1.0 / k); }
  friend constexpr Vec operator-(Vec a) { return a *= -1.0; }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}

/// Euclidean length; std::hypot avoids overflow for coordinates near 1e300.
template <int D>
double norm(const Vec<D>& a) {
  if constexpr (D == 2) {
    return std::hypot(a[0], a[1]);
  } else {
    return std::hypot(a[0], a[1], a[2]);
  }
}

/// Euclidean length by sqrt(dot) where the squares can neither overflow nor underflow,
/// else by norm(): the fast path for quadrature nodes, exact in both ranges.
template <int D>
inline double fast_norm(const Vec<D>& a) {
  const double s = dot(a, a);
  if (s > 1e-290 && s < 1e290) return std::sqrt(s);
  return norm(a);
}

/// Largest absolute coordinate (the max-norm), used for scale-relative tolerances.
template <int D>
double max_abs(const Vec<D>& a) {
  double m = 0.0;
  // std::max, not std::fmax (a library call): the same for a NaN coordinate, which is skipped.
  for (std::size_t i = 0; i < D; ++i) m = std::max(m, std::fabs(a[i]));
  return m;
}

template <int D>
bool all_finite(const Vec<D>& a) {
  for (std::size_t i = 0; i < D; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

}  // namespace splinepace
