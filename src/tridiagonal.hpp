// Tridiagonal solves with vector right-hand sides (one column per coordinate).
// Internal to the library.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "splinepace/large_allocator.hpp"

#include "splinepace/error.hpp"

namespace splinepace::detail {

/// Solves a tridiagonal system in place by Gaussian elimination with partial pivoting
/// (the LAPACK gtsv scheme: a row swap brings in a second superdiagonal), so it is stable
/// for the not-a-knot rows, which are not diagonally dominant. O(n).
///   sub[i]  = A(i+1, i),  diag[i] = A(i, i),  super[i] = A(i, i+1)
/// On return rhs holds the solution and sub, diag, super are overwritten. RHS is any type
/// with + - and scaling by double.
template <class RHS>
void solve_tridiagonal(std::span<double> sub, std::span<double> diag, std::span<double> super, std::span<RHS> rhs) {
  const std::size_t n = diag.size();
  if (n == 0) return;
  // The second superdiagonal appears only with a row swap (never for the diagonally dominant
  // natural and clamped systems): allocated at the first one. A step without a swap at row i
  // would read super2[i], which only a swap at row i sets, so it is left out there.
  LargeVector<double> super2;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (std::fabs(diag[i]) >= std::fabs(sub[i])) {
      if (diag[i] == 0.0) break;  // singular; reported below
      const double f = sub[i] / diag[i];
      diag[i + 1] -= f * super[i];
      rhs[i + 1] = rhs[i + 1] - rhs[i] * f;
    } else {
      // Swap rows i and i+1, then eliminate.
      if (super2.empty()) super2.assign(n, 0.0);
      const double f = diag[i] / sub[i];
      const double d_next = diag[i + 1];
      const double s_next = i + 2 < n ? super[i + 1] : 0.0;
      diag[i] = sub[i];
      diag[i + 1] = super[i] - f * d_next;
      super[i] = d_next;
      if (i + 2 < n) {
        super[i + 1] = super2[i] - f * s_next;
        super2[i] = s_next;
      }
      RHS row_i = rhs[i + 1];
      rhs[i + 1] = rhs[i] - rhs[i + 1] * f;
      rhs[i] = row_i;
    }
  }
  for (std::size_t k = n; k-- > 0;) {
    if (!(std::fabs(diag[k]) > 0.0) || !std::isfinite(diag[k]))
      throw Error(ErrorCode::computation_failed, "the spline system is singular");
    RHS v = rhs[k];
    if (k + 1 < n) v = v - rhs[k + 1] * super[k];
    if (k + 2 < n && !super2.empty()) v = v - rhs[k + 2] * super2[k];
    rhs[k] = v * (1.0 / diag[k]);
  }
}

/// Solves a cyclic tridiagonal system (corner entries A(0, n-1) = A(n-1, 0) = corner) by
/// the Sherman–Morrison formula on two ordinary tridiagonal solves. Needs n >= 3.
template <class RHS>
void solve_cyclic_tridiagonal(std::span<const double> sub, std::span<const double> diag_in,
                              std::span<const double> super, double corner, std::span<RHS> rhs) {
  const std::size_t n = diag_in.size();
  // A = T + u v^T with u = (g, 0, .., 0, corner), v = (1, 0, .., 0, corner / g).
  LargeVector<double> diag(diag_in.begin(), diag_in.end());
  const double g = -diag[0];
  diag[0] -= g;
  diag[n - 1] -= corner * corner / g;
  LargeVector<double> u(n, 0.0);
  u[0] = g;
  u[n - 1] = corner;
  // Each solve overwrites the matrix: the second works on fresh copies.
  LargeVector<double> s1(sub.begin(), sub.end()), d1(diag), p1(super.begin(), super.end());
  solve_tridiagonal<RHS>(s1, d1, p1, rhs);
  s1.assign(sub.begin(), sub.end());
  p1.assign(super.begin(), super.end());
  solve_tridiagonal<double>(s1, diag, p1, u);
  const double vz = u[0] + corner / g * u[n - 1];
  RHS vy = rhs[0] + rhs[n - 1] * (corner / g);
  const double denom = 1.0 + vz;
  if (!(std::fabs(denom) > 0.0))
    throw Error(ErrorCode::computation_failed, "the closed-curve spline system is singular");
  for (std::size_t i = 0; i < n; ++i) rhs[i] = rhs[i] - vy * (u[i] / denom);
}

}  // namespace splinepace::detail
