// ImplicitCubic: the implicit form F(x, y) = 0 of a planar cubic segment ([HN] §2).
//
// [HN] eq. (2): F(x, y) is the 6x6 Sylvester determinant (the resultant in t) of
//   a3 t^3 + a2 t^2 + a1 t + (a0 - x)   and   b3 t^3 + b2 t^2 + b1 t + (b0 - y),
// taken exactly as printed, x-rows first:
//
//   | a3 a2 a1 a0-x  0    0   |
//   | 0  a3 a2 a1    a0-x 0   |
//   | 0  0  a3 a2    a1   a0-x|
//   | b3 b2 b1 b0-y  0    0   |  = A x^3 + B y^3 + C x^2 y + D x y^2 + E x^2 + F y^2
//   | 0  b3 b2 b1    b0-y 0   |    + G x y + H x + I y + J.
//   | 0  0  b3 b2    b1   b0-y|
//
// The coefficients A..J are polynomials in a0..a3, b0..b3 with integer coefficients. The
// library expands the determinant itself, symbolically, once (Laplace expansion over
// polynomials); [HN] Table 1 gives the number of terms of each (1, 1, 1, 1, 7, 7, 8, 21, 21,
// 34: 102 in all), which `implicit_term_counts()` reproduces from that expansion. Each
// segment's A..J are then evaluated from the expansion in the segment's local parameter.
//
// The global form (the paper's) loses accuracy as the data move away from the origin (its
// coefficients mix powers of a0, b0 that cancel); `implicitize_local` moves the segment
// start to the origin first (a0 = b0 = 0, 34 terms in all) and evaluates F at (x - a0, y - b0),
// which is far better conditioned (paper-notes.md §1, item 5).
//
// On the curve the gradient is parallel to the normal (y', -x') (paper-notes.md §1); it
// vanishes only at the cubic's double point, and F vanishes identically when a3 = b3 = 0
// (the segment is a parabola or a line).
#pragma once

#include <array>
#include <cstddef>

#include "splinepace/cubic_spline.hpp"
#include "splinepace/vec.hpp"

namespace splinepace {

/// F(x, y) and its gradient (eq. 9) for one segment.
struct ImplicitCubic {
  /// A, B, C, D, E, F, G, H, I, J in that order (the paper's names).
  std::array<double, 10> coeff{};
  /// The point subtracted from (x, y) before evaluation: (0, 0) for the paper's global form,
  /// the segment start for the local form.
  Vec2 origin{};

  double A() const { return coeff[0]; }
  double B() const { return coeff[1]; }
  double C() const { return coeff[2]; }
  double D() const { return coeff[3]; }
  double E() const { return coeff[4]; }
  double F() const { return coeff[5]; }
  double G() const { return coeff[6]; }
  double H() const { return coeff[7]; }
  double I() const { return coeff[8]; }
  double J() const { return coeff[9]; }

  /// F(x, y) = A x^3 + B y^3 + C x^2 y + D x y^2 + E x^2 + F y^2 + G x y + H x + I y + J.
  double value(const Vec2& p) const;
  /// [HN] eq. (9):  F_x = 3A x^2 + 2C x y + D y^2 + 2E x + G y + H,
  ///                F_y = 3B y^2 + C x^2 + 2D x y + 2F y + G x + I.
  Vec2 gradient(const Vec2& p) const;
};

/// The paper's implicit form of a segment, in global coordinates.
ImplicitCubic implicitize(const Segment<2>& segment);
/// The same curve with the segment start moved to the origin (better conditioned).
ImplicitCubic implicitize_local(const Segment<2>& segment);

/// Number of terms of A..J in the full symbolic expansion of eq. (2) (generic a0..b3):
/// [HN] Table 1. With `local`, a0 = b0 = 0 (1, 1, 1, 1, 5, 5, 6, 7, 7, 0).
std::array<std::size_t, 10> implicit_term_counts(bool local = false);

/// The 6x6 Sylvester matrix of eq. (2) at (x, y), for checking the expansion numerically.
std::array<std::array<double, 6>, 6> sylvester_matrix(const Segment<2>& segment, const Vec2& p);

}  // namespace splinepace
